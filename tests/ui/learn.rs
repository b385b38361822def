//! UI tests of the Learn panel and the two languages, headless with egui_kittest.

use crate::common;
use crate::common::shown;
use crate::common::{answered, read};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::engine::live::Speed;
use kiteloop::app::i18n::common::Common;
use kiteloop::app::i18n::learn::L;
use kiteloop::app::i18n::Lang;
use kiteloop::app::shell::learn;
use kiteloop::app::shell::learn::STEP_COUNT;
use kiteloop::app::tabs::explore::ExploreView;
use kiteloop::app::tabs::flight::FlightView;
use kiteloop::app::{i18n, Action, KiteApp, Spot};

fn harness(app: KiteApp) -> Harness<'static, KiteApp> {
    Harness::builder()
        .with_size([1280.0, 720.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app)
}

/// Frames of a running app (it repaints continuously, so `run()` would not settle).
fn frames(h: &mut Harness<'static, KiteApp>, n: usize) {
    for _ in 0..n {
        h.step();
    }
}

#[test]
fn a_lesson_link_opens_its_step_set_up() {
    for n in 1..=STEP_COUNT {
        let app = KiteApp::new_with_hash(&format!("#lesson={n}&path.width_deg=60"));
        let want = learn::setup(n - 1);
        assert_eq!(app.lesson(), Some(n - 1), "step {n}");
        assert_eq!(app.tab(), want.tab, "step {n}");
        assert_eq!(
            app.params(),
            &want.params,
            "step {n} starts from its setup (the defaults, the gusts step's wind, the ship steps' ships)"
        );
        assert_eq!(app.speed(), want.speed, "step {n}");
        assert_eq!(
            app.tab_of::<FlightView>().show_forces,
            want.spot == Spot::Forces,
            "step {n}"
        );
        let status = app.status_json();
        assert_eq!(status["lesson"]["step"], n);
        assert_eq!(status["lesson"]["of"], STEP_COUNT);
        assert!(
            app.permalink().starts_with(&format!("lesson={n}")),
            "{}",
            app.permalink()
        );
        if n == 6 {
            assert!(
                app.tab_of::<ExploreView>().is_running(),
                "step 6 runs the figure-size preset"
            );
        }
    }
    let past = STEP_COUNT + 1;
    let app = KiteApp::new_with_hash(&format!("#lesson={past}"));
    assert_eq!(app.lesson(), None);
    assert!(
        app.warnings()
            .iter()
            .any(|w| w.contains(&format!("lesson = {past}"))),
        "{:?}",
        app.warnings()
    );
}

#[test]
fn keys_open_step_through_and_close_the_lessons() {
    let mut h = harness(KiteApp::default());
    frames(&mut h, 2);
    assert_eq!(h.state().lesson(), None);
    h.key_press(egui::Key::L);
    frames(&mut h, 2);
    assert_eq!(h.state().lesson(), Some(0));
    h.get_by_label(L::T1.t());
    h.key_press(egui::Key::PageDown);
    frames(&mut h, 2);
    assert_eq!(h.state().lesson(), Some(1));
    h.key_press(egui::Key::PageUp);
    frames(&mut h, 2);
    assert_eq!(h.state().lesson(), Some(0));
    h.get_by_label(L::Next.t()).click();
    frames(&mut h, 2);
    assert_eq!(h.state().lesson(), Some(1));
    h.key_press(egui::Key::L);
    frames(&mut h, 2);
    assert_eq!(h.state().lesson(), None);
    assert!(h.state().status_json()["lesson"].is_null());
}

#[test]
fn the_answer_quotes_the_apps_own_numbers() {
    let mut app = KiteApp::new_with_hash("#lesson=2");
    app.advance_live(30_000); // 30 s: past the 20 s the live run discards
    app.set_running(false);
    let mut h = harness(app);
    frames(&mut h, 6);
    let rms = h.state().status_json()["tracking_rms_m"]
        .as_f64()
        .expect("tracking RMS after the discarded start");
    h.get_by_label(L::ShowAnswer.t()).click();
    frames(&mut h, 2);
    assert!(
        h.query_by_label(L::HideAnswer.t()).is_some(),
        "the answer opened"
    );
    assert!(
        h.query_by_label_contains(L::Answer.t()).is_some(),
        "the answer's heading"
    );
    let want = format!("{rms:.2} m");
    assert!(shown(&h, &want), "no answer quoting {want}");
}

#[test]
fn french_status_sentence_has_decimal_commas() {
    let mut app = KiteApp::default();
    app.push_action(Action::SetLang(Lang::Fr));
    let mut h = harness(app);
    frames(&mut h, 3);
    let text = h.state().status_text();
    assert!(text.starts_with("En vol"), "{text}");
    assert!(text.contains(" kN") && text.contains(','), "{text}");
    assert_eq!(h.state().status_json()["lang"], "fr");
    assert!(h.query_by_label(Common::Learn.text_in(Lang::Fr)).is_some());
    i18n::set_lang(Lang::En);
}

#[test]
fn every_catalogue_character_has_a_glyph() {
    let mut text = String::new();
    for lang in Lang::ALL {
        for m in Common::ALL {
            text += m.text_in(lang);
        }
        for m in L::ALL {
            text += m.text_in(lang);
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}

#[test]
fn the_compare_step_answers_from_the_verdict() {
    let mut app = KiteApp::new_with_hash("#lesson=5");
    assert_eq!(app.tab(), "compare");
    app.advance_live(60_000);
    let mut h = harness(app);
    h.state_mut().set_running(false);
    frames(&mut h, 2);
    h.get_by_label(L::ShowAnswer.t()).click();
    frames(&mut h, 2);
    assert!(
        shown(&h, "% more than"),
        "the answer names which direction pulls more"
    );
}

#[test]
fn the_forces_step_answers_from_the_phase_averaged_traction_and_its_printed_parts() {
    let mut app = KiteApp::new_with_hash("#lesson=3");
    app.advance_live(60_000);
    app.set_running(false);
    let mut h = harness(app);
    frames(&mut h, 3);
    let mean_kn = h
        .state()
        .live()
        .run(0)
        .avg
        .stats
        .as_ref()
        .expect("loops")
        .mean_n
        / 1e3;
    h.get_by_label(L::ShowAnswer.t()).click();
    frames(&mut h, 2);
    let want = format!("pulls with {mean_kn:.2} kN");
    assert!(shown(&h, &want), "no answer quoting the mean {want}");
    // The ratio is that of the printed numbers: 1.71 kN / 25.3 N = 68.
    let weight = h.state().live().output().forces.gravity.length();
    let ratio = (format!("{mean_kn:.2}").parse::<f64>().unwrap() * 1e3
        / format!("{weight:.1}").parse::<f64>().unwrap())
    .round();
    assert!(
        shown(
            &h,
            &format!("{ratio} times the kite's weight in the air ({weight:.1} N")
        ),
        "ratio {ratio}"
    );
}

#[test]
fn the_compare_step_shows_the_sketch_it_names_with_the_lessons_open() {
    let app = KiteApp::new_with_hash("#lesson=5");
    let mut h = harness(app);
    h.state_mut().set_running(false);
    frames(&mut h, 3);
    assert!(L::B5.t().contains("sketch"));
    assert!(
        h.query_by_label(kiteloop::app::i18n::flight::Fl::SketchName.t())
            .is_some(),
        "lesson 5 names a sketch that is not drawn"
    );
}

#[test]
fn the_sailing_step_answers_from_the_polar_and_the_crosswind_step_from_the_law() {
    // Step 7: the Towing tab with its polar started; the answer waits for it.
    let mut app = KiteApp::new_with_hash("#lesson=7");
    assert_eq!(app.tab(), "towing");
    app.advance_live(40_000);
    let mut h = harness(app);
    h.state_mut().set_running(false);
    frames(&mut h, 2);
    assert_eq!(
        h.state().status_json()["towing"]["polar"]["state"],
        "running"
    );
    h.get_by_label(L::ShowAnswer.t()).click();
    frames(&mut h, 2);
    assert!(shown(&h, "The polar is still running"), "the answer waits");
    crate::common::polar_finished(&mut h);
    frames(&mut h, 2);
    let s = h.state().status_json();
    let rows = s["towing"]["polar"]["rows"].as_array().unwrap().clone();
    // The last angle with forward pull, down-loops, as the polar says.
    let last = rows
        .iter()
        .filter(|r| r["direction"] == "down" && r["forward_mean_n"].as_f64().unwrap_or(-1.0) > 0.0)
        .map(|r| r["wind_angle_deg"].as_f64().unwrap())
        .fold(f64::NAN, f64::max);
    let want = format!("with down-loops from 0° to {last:.0}°");
    assert!(shown(&h, &want), "no {want:?}");
    assert!(shown(&h, "T sinΘ sinΦ, pushes it sideways"));

    // Step 8: the Flight tab with the simple theory drawn; the answer quotes its mean.
    let mut app = KiteApp::new_with_hash("#lesson=8");
    assert_eq!(app.tab(), "flight");
    app.advance_live(60_000);
    let mut h = harness(app);
    h.state_mut().set_running(false);
    frames(&mut h, 2);
    let f = h.state().status_json()["flight"].clone();
    assert_eq!(f["theory_shown"], true, "{f}");
    let law = f["theory_mean_n"]
        .as_f64()
        .expect("the law's mean after 60 s");
    h.get_by_label(L::ShowAnswer.t()).click();
    frames(&mut h, 2);
    let want = format!("the simple theory's mean of {}", i18n::kn(law));
    assert!(shown(&h, &want), "no {want:?}");
    assert!(shown(&h, "multiplies that by 1 + (C_L/C_D)²"));
}

/// Lesson 8 answers from whole loops: the answer it first gives already agrees, to every
/// digit it prints, with the one after 300 s of flight (the teacher's sheet's run), in
/// both languages.
#[test]
fn the_crosswind_answer_agrees_with_the_long_run_when_it_first_shows() {
    for lang in Lang::ALL {
        let mut h = answered("#lesson=8", lang);
        let mut first = String::new();
        for _ in 0..120 {
            h.state_mut().advance_live(1_000);
            frames(&mut h, 1);
            first = read(&h, "answer");
            if first != L::NotYet.text_in(lang) {
                break;
            }
        }
        let t_first = h.state().status_json()["sim_time_s"].as_f64().unwrap();
        while h.state().status_json()["sim_time_s"].as_f64().unwrap() < 300.0 {
            h.state_mut().advance_live(20_000);
        }
        frames(&mut h, 2);
        let last = read(&h, "answer");
        // The same words after the loop count.
        let after = |a: &str| a.split_once(' ').map(|x| x.1.to_string()).unwrap();
        let tail = |a: &str| after(&after(&after(&after(a))));
        assert_eq!(tail(&first), tail(&last), "{lang:?}: first at {t_first} s");
        eprintln!("{lang:?}: first answer at {t_first} s: {first}");
    }
    i18n::set_lang(Lang::En);
}

#[test]
fn a_lesson_highlight_draws_in_both_languages() {
    for lang in Lang::ALL {
        let mut app = KiteApp::new_with_hash("#lesson=4");
        app.set_running(false);
        app.push_action(Action::SetLang(lang));
        assert_eq!(app.status_json()["lesson"]["step"], 4);
        let mut h = Harness::builder()
            .with_size([1280.0, 720.0])
            .with_max_steps(1)
            .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
        for _ in 0..4 {
            h.step();
        }
        assert_eq!(h.state().status_json()["lesson"]["step"], 4);
        assert_eq!(h.state().tab(), "flight");
        assert!(h.state().status_json()["frames"].as_u64().unwrap() >= 4);
    }
    // The other highlighted views draw too: the sphere with forces, Compare and Explore.
    for n in [1, 3, 5, 6] {
        let mut app = KiteApp::new_with_hash(&format!("#lesson={n}"));
        app.set_running(false);
        let mut h = Harness::builder()
            .with_size([1280.0, 720.0])
            .with_max_steps(1)
            .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
        for _ in 0..3 {
            h.step();
        }
        assert_eq!(h.state().status_json()["lesson"]["step"], n);
    }
    i18n::set_lang(Lang::En);
}

/// The fuel step flies the Beluga preset at ×10 on the Towing tab and waits for two whole
/// loops; its answer then quotes the ship panel's own means (the fuel a day, the share), in
/// both languages.
#[test]
fn the_fuel_lesson_answers_with_the_ship_panel_s_means() {
    for lang in Lang::ALL {
        let mut h = answered("#lesson=10", lang);
        assert_eq!(h.state().tab(), "towing");
        assert_eq!(h.state().speed(), Speed::X10);
        assert_eq!(
            h.state().status_json()["towing"]["ship"]["preset"],
            "beluga"
        );
        assert_eq!(read(&h, "answer"), L::NotYet.text_in(lang));
        for _ in 0..40 {
            h.state_mut().advance_live(10_000);
            if h.state().status_json()["towing"]["cycles"].as_u64() >= Some(2) {
                break;
            }
        }
        frames(&mut h, 3);
        let answer = read(&h, "answer");
        for id in ["ship-fuel-saved", "ship-share", "ship-pull"] {
            let mean = read(&h, id);
            let mean = mean.split(" · ").nth(1).expect("now · mean");
            assert!(
                answer.contains(mean),
                "{lang:?} {id}: {mean} not in {answer}"
            );
        }
        assert!(shown(&h, L::T10.text_in(lang)), "{lang:?}");
    }
    i18n::set_lang(Lang::En);
}

/// The fast-ship step computes the polar of the paper's kite on a ship at 5 m/s; its answer
/// quotes the apparent wind the status gives and the polar's best row.
#[test]
fn the_fast_ship_lesson_answers_with_the_moving_polar() {
    for lang in Lang::ALL {
        let mut h = answered("#lesson=11", lang);
        assert_eq!(h.state().tab(), "towing");
        assert_eq!(h.state().params().ship.speed_m_s, 5.0);
        assert_eq!(crate::common::polar_finished(&mut h), "done");
        frames(&mut h, 2);
        let s = h.state().status_json();
        let rows = s["towing"]["polar"]["rows"].as_array().unwrap().clone();
        let best = rows
            .iter()
            .filter_map(|r| r["forward_mean_n"].as_f64())
            .fold(f64::MIN, f64::max);
        let answer = read(&h, "answer");
        assert!(
            answer.contains(&i18n::kn(best)),
            "{lang:?}: {} not in {answer}",
            i18n::kn(best)
        );
        let grounded = rows.iter().filter(|r| r["flew"] == false).count();
        assert!(
            grounded > 0,
            "from astern the ship leaves the kite too little wind"
        );
        assert!(
            answer.contains(&format!(" {grounded} ")),
            "{lang:?}: {answer}"
        );
    }
    i18n::set_lang(Lang::En);
}
