//! The Compare tab, in both languages: its heading, both directions flown in lockstep, the
//! verdict its numbers give, and the French verdict.

use crate::common::{both, french_after, french_not_english, paused, shown_exactly};
use egui_kittest::kittest::Queryable;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::verdict::verdict_text_in;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::compare::live_verdict;
use kiteloop::app::{i18n, Action};
use kiteloop::sim::{Direction, Model};

#[test]
fn compare_has_its_own_heading_no_direction_toggle_and_a_status_naming_both_runs() {
    let mut h = paused("#view=compare");
    h.run_steps(2);
    assert!(h
        .query_by_label("Compare: down-loops and up-loops")
        .is_some());
    assert!(
        h.query_by_label("Up-loops").is_none(),
        "a direction toggle on Compare"
    );
    let text = h.state().status_text();
    assert!(
        text.contains("down-loops and up-loops side by side"),
        "{text}"
    );
    h.state_mut().advance_live(40_000);
    h.run_steps(2);
    let text = h.state().status_text();
    assert!(
        text.contains("(down-loops) and ") && text.contains("(up-loops) over"),
        "{text}"
    );
    let mut h = paused("");
    h.run_steps(2);
    assert!(
        h.query_by_label("Up-loops").is_some(),
        "the Flight tab keeps its toggle"
    );
}

#[test]
fn key_c_opens_compare_which_flies_both_directions_in_lockstep() {
    let mut h = paused("");
    h.key_press(egui::Key::C);
    h.step();
    let app = h.state();
    assert_eq!(app.tab(), "compare");
    let run = app.live();
    assert_eq!(run.len(), 2);
    assert_eq!(run.sim_of(0).params().path.direction, Direction::Down);
    assert_eq!(run.sim_of(1).params().path.direction, Direction::Up);
    assert_eq!(app.status_json()["tab"], "compare");
    assert_eq!(app.permalink(), "view=compare");
    // The baselines toggle makes it four runs, the other model's.
    h.state_mut().push_action(Action::Press {
        tab: kiteloop::app::tabs::compare::KEY,
        id: "baselines",
        arg: true.into(),
    });
    h.run();
    let run = h.state().live();
    assert_eq!(run.len(), 4);
    assert_eq!(run.sim_of(3).params().model, Model::HouskaDiehl);
    assert_eq!(run.sim_of(3).params().path.direction, Direction::Up);
}

#[test]
fn compare_tab_shows_the_verdict_its_numbers_give() {
    let mut h = paused("#view=compare&sim.discard_s=10");
    assert_eq!(h.state().tab(), "compare");
    // Before a loop: the verdict says so.
    assert!(h.query_by_label_contains("Not a single loop").is_some());
    h.state_mut().advance_live(45_000);
    h.run();
    let app = h.state();
    let run = app.live();
    let (d, u) = (
        run.run(0).avg.stats.clone().expect("down-loops averaged"),
        run.run(1).avg.stats.clone().expect("up-loops averaged"),
    );
    assert!(d.cycles >= 2 && u.cycles >= 2, "{} {}", d.cycles, u.cycles);
    let v = kiteloop::sim::compare::verdict(Some(&d), Some(&u));
    let st = app.status_json();
    assert_eq!(st["compare"]["verdict"], v.english().as_str());
    assert_eq!(st["compare"]["down"]["cycles"], d.cycles);
    assert_eq!(st["compare"]["up"]["mean_traction_n"], u.mean_n);
    let want = (d.mean_n / u.mean_n - 1.0) * 100.0;
    assert_eq!(st["compare"]["difference_pct"].as_f64().unwrap(), want);
    // The shown verdict is the one the numbers give.
    let shown = v.english();
    assert!(h.query_by_label(&shown).is_some(), "{shown}");
    // The table lists both runs' loops.
    assert!(h.query_by_label("loops averaged").is_some());
}

#[test]
fn the_compare_tab_shows_the_french_verdict() {
    let h = french_after("#view=compare", 60_000);
    assert_eq!(h.state().tab(), "compare");
    let v = live_verdict(h.state().live());
    let en = v.english();
    assert!(v.loops > 0, "the runs flew loops: {en}");
    let fr = verdict_text_in(Lang::Fr, &v);
    assert_ne!(fr, en);
    assert!(shown_exactly(&h, &fr), "{fr:?} not shown");
    assert!(!shown_exactly(&h, &en), "the English verdict is shown");
    let always: Vec<(String, String)> = [
        Fl::RestartBoth,
        Fl::CompareTitle,
        Fl::Table4,
        Fl::RowAmplitudeOfMean,
        Fl::RowLoops,
    ]
    .into_iter()
    .map(both)
    .collect();
    french_not_english(&h, &always);
    // The runs' names are the French directions, the Table-4 numbers carry a comma.
    assert!(shown_exactly(&h, "boucles descendantes"));
    assert!(!shown_exactly(&h, "down-loops"));
    let mean = h.state().live().run(0).avg.stats.as_ref().unwrap().mean_n;
    assert!(shown_exactly(&h, &i18n::num_in(Lang::Fr, mean / 1e3, 3)));
    i18n::set_lang(Lang::En);
}

/// A crash stops the clock; Compare shown after it starts its runs paused at t = 0 and
/// says why: the crash, its time and its likely cause, in both languages. Play clears it.
#[test]
fn compare_after_a_crash_says_why_it_is_paused() {
    use kiteloop::app::i18n::common::Common;
    use kiteloop::app::i18n::crash::cause_words_in;
    use kiteloop::sim::crash_cause;
    for lang in Lang::ALL {
        let mut h = crate::common::crashed_in("#ship.speed_m_s=5", lang);
        let c = h.state().live().crashed().unwrap().clone();
        let cause = crash_cause(h.state().live().params(), &c);
        h.state_mut().push_action(Action::SetTab("compare"));
        h.step();
        h.step();
        assert_eq!(h.state().tab(), "compare");
        assert!(h.state().live().crashed().is_none(), "Compare's own runs");
        let said = h.state().status_text();
        let stopped = Common::StatusBothStopped.text_in(lang);
        let head = &stopped[..stopped.find("{tc}").unwrap()];
        let head = head.replace("{t}", &i18n::num_in(lang, 0.0, 1));
        assert!(said.starts_with(&head), "{lang:?}: {said}");
        assert!(said.contains(&i18n::num_in(lang, c.time_s, 1)), "{said}");
        assert!(said.contains(&cause_words_in(lang, cause, &c)), "{said}");
        assert!(shown_exactly(&h, &said), "{lang:?}: the status bar");
        h.state_mut().set_running(true);
        assert!(!h.state().status_text().contains(&head));
    }
    i18n::set_lang(Lang::En);
}

/// Compare off downwind compares one quantity, the forward pull, and names it the same in
/// the headline, the plot's title and the status sentence; the plot draws it. Downwind all
/// three are the traction's.
#[test]
fn off_downwind_compare_headline_plot_and_status_are_of_the_forward_pull() {
    use kiteloop::app::i18n::common::Common;
    use kiteloop::app::i18n::flight::Fl;
    use kiteloop::app::i18n::verdict::key_message_in;
    use kiteloop::app::KiteApp;
    for lang in Lang::ALL {
        for (hash, forward) in [
            ("#view=compare&wind.angle_deg=60", true),
            ("#view=compare", false),
        ] {
            let mut app = KiteApp::new_with_hash(hash);
            app.advance_live(60_000);
            app.set_running(false);
            app.push_action(Action::SetLang(lang));
            let mut h = egui_kittest::Harness::builder()
                .with_size([1280.0, 720.0])
                .with_max_steps(1)
                .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
            for _ in 0..3 {
                h.step();
            }
            let words = if lang == Lang::En {
                "forward pull"
            } else {
                "traction vers l'avant"
            };
            let v = live_verdict(h.state().live());
            let key = key_message_in(lang, &v).expect("a headline after 40 s of loops");
            assert_eq!(key.contains(words), forward, "{lang:?} {hash}: {key}");
            assert!(crate::common::shown(&h, &key), "{lang:?}: {key} not shown");
            let title = if forward {
                Fl::CompareTitleFwd
            } else {
                Fl::CompareTitle
            };
            assert!(
                crate::common::shown(&h, title.text_in(lang)),
                "{lang:?} {hash}: title"
            );
            let c = h.state().status_json()["compare"].clone();
            let q = if forward { "forward" } else { "traction" };
            assert_eq!(c["plotted"], q, "{hash}: {c}");
            let said = h.state().status_text();
            let mean = Common::StatusBothForward.text_in(lang);
            let mean = &mean[..mean.find('{').unwrap()];
            assert_eq!(said.contains(mean), forward, "{lang:?} {hash}: {said}");
            if forward {
                // The sentence's means are the headline's (the verdict's sides).
                let d = kiteloop::app::i18n::num(v.down.mean_traction_n / 1e3, 3);
                assert!(said.contains(&d), "{said} lacks {d}");
            }
        }
    }
    kiteloop::app::i18n::set_lang(Lang::En);
}

/// Two settings from the link (`a=`, `b=`) fly in lockstep, each exactly as a run of the
/// core alone flies it (what `kiteloop run` does), and the verdict names what it compares.
#[test]
fn any_two_settings_fly_in_lockstep_and_equal_two_runs_of_the_core() {
    use kiteloop::sim::live::live_params;
    use kiteloop::sim::Simulation;
    for lang in [Lang::En, Lang::Fr] {
        let hash = "#view=compare&wind.angle_deg=60&a=ship.speed_m_s:0&b=ship.speed_m_s:3";
        let mut h = paused(hash);
        h.state_mut().push_action(Action::SetLang(lang));
        h.run();
        let app = h.state();
        assert_eq!(app.tab(), "compare");
        assert!(app.warnings().is_empty(), "{:?}", app.warnings());
        assert!(
            app.permalink()
                .contains("a=ship.speed_m_s:0&b=ship.speed_m_s:3"),
            "{}",
            app.permalink()
        );
        h.state_mut().advance_live(40_000);
        h.run();
        let app = h.state();
        let run = app.live();
        assert_eq!(run.len(), 2, "no baselines beside A and B");
        let c = &app.status_json()["compare"];
        assert_eq!(c["a"], "ship.speed_m_s:0");
        assert_eq!(c["b"], "ship.speed_m_s:3");
        assert_eq!(c["quantity"], "forward", "off downwind: the forward pull");
        for (i, side, speed) in [(0, "down", 0.0), (1, "up", 3.0)] {
            let mut p = kiteloop::sim::Params::default();
            p.wind.angle_deg = 60.0;
            p.ship.speed_m_s = speed;
            let mut sim = Simulation::new(live_params(&p)).unwrap();
            for _ in 0..run.run(i).steps() {
                sim.step().expect("it flies");
            }
            let s = sim.summary();
            let tow = s.towing.as_ref().expect("loops averaged");
            assert_eq!(
                run.run(i).avg.stats.as_ref().unwrap().mean_n,
                s.stats.as_ref().unwrap().mean_n
            );
            let shown = c[side]["mean_traction_n"].as_f64().unwrap();
            assert!(
                (shown - tow.forward.mean_n).abs() < 1e-9,
                "{side}: {shown} vs {}",
                tow.forward.mean_n
            );
        }
        i18n::set_lang(lang);
        let words = kiteloop::app::tabs::compare::pair::Ab::Forward.t();
        let verdict = c["verdict"].as_str().unwrap();
        assert!(
            verdict.contains(words) || verdict.contains("A"),
            "{verdict}"
        );
        // Back to the two directions.
        // Through the accessibility tree (kittest's pointer clicks miss buttons inside a
        // scroll area; a screen reader's press is the same action).
        h.get_by_label(kiteloop::app::tabs::compare::pair::Ab::Back.t())
            .click_accesskit();
        h.run();
        assert!(h.state().status_json()["compare"]["a"].is_null());
        assert!(
            !h.state().permalink().contains("a="),
            "{}",
            h.state().permalink()
        );
    }
}

#[test]
fn a_bad_side_of_a_pair_is_named_and_the_directions_are_compared() {
    let h = paused("#view=compare&a=wind.speed:3&b=");
    let w = h.state().warnings().join(" ");
    assert!(w.contains("wind.speed") || w.contains("a="), "{w}");
    assert!(h.state().status_json()["compare"]["a"].is_null());
    assert_eq!(h.state().tab(), "compare");
}

/// The phase plot lesson 5 is about lies wholly in sight below the sphere, its x axis (the
/// phase ticks and title) and its y title included: on a laptop's 1280×720 (also a
/// projector's 1920×1080 pixels with large text, the same points), on a 1920×1080-point
/// screen (large text on from the start there), on a phone, in both languages, downwind and
/// off it.
#[test]
fn the_compare_phase_plot_is_in_sight_down_to_its_x_axis_at_every_screen_size() {
    use kiteloop::app::tabs::compare::CompareView;
    use kiteloop::app::KiteApp;
    for lang in Lang::ALL {
        for hash in ["#view=compare", "#view=compare&wind.angle_deg=60"] {
            for size in [[1280.0, 720.0], [1920.0, 1080.0], [390.0, 844.0]] {
                let mut app = KiteApp::new_with_hash(hash);
                app.advance_live(60_000);
                app.set_running(false);
                app.push_action(Action::SetLang(lang));
                let mut h = egui_kittest::Harness::builder()
                    .with_size(size)
                    .with_max_steps(1)
                    .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
                for _ in 0..4 {
                    h.step();
                }
                let at = format!("{lang:?} {hash} at {size:?}");
                let drawn = h.state().tab_of::<CompareView>().drawn;
                let (plot, view) = (drawn.plot.unwrap(), drawn.view.unwrap());
                let screen = h.ctx.content_rect();
                assert!(
                    view.contains_rect(plot.shrink(0.5)) && screen.contains_rect(plot),
                    "{at}: the plot at {plot:?}, its view {view:?}, the screen {screen:?}"
                );
                assert!(plot.height() >= 150.0, "{at}: {plot:?}");
            }
        }
    }
    i18n::set_lang(Lang::En);
}
