//! The text layer's content and announcements, natively (the page only writes them).

use super::content::Kind;
use crate::app::i18n;
use crate::app::shell::KiteApp;
use crate::app::tab::Action;

fn content(app: &KiteApp) -> super::Content {
    app.a11y_content()
}

#[test]
fn the_first_slider_comes_after_play_and_the_two_directions() {
    let app = KiteApp::default();
    let c = content(&app);
    let ids = c.control_ids();
    assert_eq!(
        &ids[..4],
        &["play", "dir-down", "dir-up", "slider-size"],
        "{ids:?}"
    );
    let play = c.control("play").unwrap();
    assert_eq!(play.label, "Pause", "the run plays on load");
    let down = c.control("dir-down").unwrap();
    assert_eq!(
        down.kind,
        Kind::Button {
            pressed: Some(true),
            disabled: false
        }
    );
    match &c.control("slider-size").unwrap().kind {
        Kind::Range { value, text, .. } => {
            assert_eq!(*value, app.params().path.width_deg);
            assert!(text.ends_with(" deg"), "{text}");
        }
        k => panic!("{k:?}"),
    }
    for tab in app.tab_keys() {
        assert!(ids.contains(&format!("tab-{tab}").as_str()), "{ids:?}");
    }
    assert!(
        ids.contains(&"copy-link") && ids.contains(&"reset-all") && ids.contains(&"advanced"),
        "{ids:?}"
    );
}

#[test]
fn the_controls_dispatch_the_same_actions_as_the_widgets() {
    let mut app = KiteApp::default();
    let ctx = egui::Context::default();
    let c = content(&app);
    let up = c
        .control("dir-up")
        .unwrap()
        .action(None, app.params())
        .unwrap();
    assert!(matches!(up, Action::Set("path.direction", _)), "{up:?}");
    app.push_action(up);
    let size = c.control("slider-size").unwrap();
    app.push_action(size.action(Some(50.0), app.params()).unwrap());
    let play = c
        .control("play")
        .unwrap()
        .action(None, app.params())
        .unwrap();
    app.push_action(play);
    app.apply_actions(&ctx);
    assert_eq!(app.params().path.direction, crate::sim::Direction::Up);
    assert_eq!(app.params().path.width_deg, 50.0);
    assert!(!app.running());
    let c = content(&app);
    assert_eq!(c.control("play").unwrap().label, "Play");
    assert_eq!(
        c.control("dir-up").unwrap().kind,
        Kind::Button {
            pressed: Some(true),
            disabled: false
        }
    );
}

#[test]
fn the_readouts_carry_the_verdict_on_compare_and_the_lesson_with_its_answer() {
    let mut app = KiteApp::new_with_hash("#view=compare");
    let c = content(&app);
    let verdict = c
        .readouts
        .iter()
        .find(|r| r.id == "verdict")
        .expect("verdict");
    assert!(!verdict.value.is_empty());
    let app2 = KiteApp::default();
    assert!(content(&app2).readouts.iter().all(|r| r.id != "verdict"));

    let ctx = egui::Context::default();
    app.push_action(Action::Lesson(Some(4)));
    app.apply_actions(&ctx);
    let c = content(&app);
    let lesson = c
        .readouts
        .iter()
        .find(|r| r.id == "lesson")
        .expect("lesson");
    let step5 = format!("Step 5 of {}", crate::app::shell::learn::STEP_COUNT);
    assert!(lesson.value.starts_with(&step5), "{}", lesson.value);
    assert!(c.readouts.iter().any(|r| r.id == "question"));
    assert!(
        c.readouts.iter().all(|r| r.id != "answer"),
        "not yet revealed"
    );
    let reveal = c.control("lesson-answer").unwrap();
    app.push_action(reveal.action(None, app.params()).unwrap());
    app.apply_actions(&ctx);
    let c = content(&app);
    assert!(c.readouts.iter().any(|r| r.id == "answer"));
    assert_eq!(c.control("lesson-answer").unwrap().label, "Hide the answer");
}

#[test]
fn the_layer_speaks_french_with_the_page() {
    let mut app = KiteApp::default();
    let ctx = egui::Context::default();
    app.push_action(Action::SetLang(i18n::Lang::Fr));
    app.apply_actions(&ctx);
    let c = content(&app);
    assert_eq!(c.lang, "fr");
    assert_eq!(c.skip, "Aller aux réglages");
    assert_eq!(c.control("dir-down").unwrap().label, "Boucles descendantes");
    i18n::set_lang(i18n::Lang::En);
}

#[test]
fn pausing_and_playing_are_announced_and_merged_at_most_every_two_seconds() {
    let mut app = KiteApp::default();
    let ctx = egui::Context::default();
    let t0 = web_time::Instant::now();
    app.a11y_frame(&ctx, t0);
    assert_eq!(app.access().announcements, 0, "nothing to say on load");
    app.push_action(Action::TogglePause);
    app.apply_actions(&ctx);
    app.a11y_frame(&ctx, t0 + std::time::Duration::from_millis(100));
    assert_eq!(app.access().announcements, 1);
    assert!(
        app.access().live_text().starts_with("Paused at"),
        "{}",
        app.access().live_text()
    );
    // Play, pause, play within the next second: one announcement, after the 2 s.
    for ms in [300, 500, 700] {
        app.push_action(Action::TogglePause);
        app.apply_actions(&ctx);
        app.a11y_frame(&ctx, t0 + std::time::Duration::from_millis(ms));
    }
    assert_eq!(app.access().announcements, 1);
    app.a11y_frame(&ctx, t0 + std::time::Duration::from_millis(2200));
    assert_eq!(app.access().announcements, 2);
    assert_eq!(app.access().live_text(), "Playing.");
}

#[test]
fn a_crash_is_announced_with_its_reason_and_read_out() {
    let mut app = KiteApp::new_with_hash("#path.width_deg=110");
    let ctx = egui::Context::default();
    let t0 = web_time::Instant::now();
    app.a11y_frame(&ctx, t0);
    let mut t = t0;
    for _ in 0..60 {
        if app.live().crashed().is_some() {
            break;
        }
        app.advance_live(1000);
        t += std::time::Duration::from_millis(100);
        app.a11y_frame(&ctx, t);
    }
    assert!(app.live().crashed().is_some(), "the link crashes");
    app.a11y_frame(&ctx, t + std::time::Duration::from_secs(3));
    let said = app.access().live_text();
    assert!(said.starts_with("Crashed at"), "{said}");
    let c = app.a11y_content();
    let crash = c
        .readouts
        .iter()
        .find(|r| r.id == "crash")
        .expect("a crash readout");
    assert!(crash.value.starts_with("Crashed at"), "{}", crash.value);
    match c.control("play").unwrap().kind {
        Kind::Button { disabled, .. } => assert!(disabled, "play waits for a restart"),
        ref k => panic!("{k:?}"),
    }
}

#[test]
fn compare_offers_no_direction_and_explore_its_run_and_cancel() {
    let app = KiteApp::new_with_hash("#view=compare");
    let compare = content(&app);
    let ids = compare.control_ids();
    assert!(
        !ids.iter().any(|i| i.starts_with("dir-")),
        "Compare flies both directions: {ids:?}"
    );
    let flight = content(&KiteApp::default());
    assert!(flight.control("sweep-run").is_none());

    let mut app = KiteApp::new_with_hash("#view=explore");
    let ctx = egui::Context::default();
    let c = content(&app);
    let run = c
        .control("sweep-run")
        .expect("Explore's Run in the text layer");
    assert_eq!(run.label, "Run sweep");
    assert_eq!(
        c.control("sweep-cancel").unwrap().kind,
        Kind::Button {
            pressed: None,
            disabled: true
        },
        "nothing to cancel before a sweep runs"
    );
    app.push_action(run.action(None, app.params()).unwrap());
    app.apply_actions(&ctx);
    let c = content(&app);
    let disabled = |id| match c.control(id).unwrap().kind {
        Kind::Button { disabled, .. } => disabled,
        _ => panic!("{id} is a button"),
    };
    assert!(
        disabled("sweep-run") && !disabled("sweep-cancel"),
        "the sweep runs"
    );
}
