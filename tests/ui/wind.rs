//! The real wind on the page, in both languages: the wind at the kite in the status, the
//! Flight tab's wind plot (its two lines and their key) and the text layer's readout.

use crate::common::{paused_at, shown};
use kiteloop::app::i18n::access::Ax;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::flight::KEY;
use kiteloop::app::{Action, KiteApp};

const GUSTY: &str = "wind.turbulence_intensity=0.15&wind.seed=4";

fn speed_at_kite(app: &KiteApp) -> f64 {
    app.status_json()["wind"]["speed_at_kite_m_s"]
        .as_f64()
        .expect("wind.speed_at_kite_m_s")
}

/// The status gives the true wind at the kite, and in gusts it moves by more than the
/// kite's climb and fall through the profile would move it.
#[test]
fn the_status_follows_the_gusty_wind_at_the_kite() {
    let mut app = KiteApp::new_with_hash(GUSTY);
    app.set_running(false);
    let mut seen = Vec::new();
    for _ in 0..60 {
        app.advance_live(1000);
        seen.push(speed_at_kite(&app));
    }
    let lo = seen.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = seen.iter().copied().fold(0.0, f64::max);
    assert!(lo > 3.0 && hi < 12.0 && hi - lo > 1.5, "{lo}–{hi} m/s");
    let mut steady = KiteApp::default();
    steady.set_running(false);
    steady.advance_live(5000);
    let w = speed_at_kite(&steady);
    assert!((5.0..8.0).contains(&w), "steady {w} m/s");
}

/// The wind plot draws the true wind at the kite beside the apparent wind with a key naming
/// both, and the text layer reads the wind at the kite, in the page's language.
#[test]
fn the_wind_plot_and_its_readout_speak_both_languages() {
    for lang in Lang::ALL {
        let mut h = paused_at(GUSTY, [1280.0, 720.0]);
        h.state_mut().advance_live(3000);
        h.state_mut().push_action(Action::SetLang(lang));
        h.state_mut().push_action(Action::Press {
            tab: KEY,
            id: "second",
            arg: 1.into(),
        });
        h.run();
        h.run();
        let title = Fl::WindTitle.text_in(lang).split(',').next().unwrap();
        for text in [
            title,
            Fl::WindAtKiteName.text_in(lang),
            Fl::ApparentWindName.text_in(lang),
        ] {
            assert!(shown(&h, text), "{text:?} ({lang:?})");
        }
        let c = h.state().a11y_content();
        let r = c
            .readouts
            .iter()
            .find(|r| r.id == "wind-at-kite")
            .expect("the wind readout");
        assert_eq!(r.label, Ax::WindAtKite.text_in(lang));
        let v = speed_at_kite(h.state());
        let written = kiteloop::app::i18n::num(v, 1);
        assert!(
            r.value.contains(&written) && r.value.ends_with("m/s"),
            "{}",
            r.value
        );
    }
}

/// "Gust now" is one control in both layers, named in the page's language with the IEC
/// gust in its help; its button, its text-layer twin and the key G each fire the gust at the
/// live run's time now without restarting it, and the wind at the kite then rises.
#[test]
fn gust_now_fires_the_operating_gust_from_either_layer_and_the_key() {
    use egui_kittest::kittest::Queryable;
    use kiteloop::app::i18n::controls::Ctl;
    for lang in Lang::ALL {
        let mut h = paused_at("", [1280.0, 720.0]);
        h.state_mut().push_action(Action::SetLang(lang));
        h.state_mut().advance_live(4000);
        h.run();
        h.run();
        let name = Ctl::GustNow.text_in(lang);
        let c = h.state().a11y_content();
        let twin = c.control("gust-now").expect("the text layer's twin");
        assert_eq!(twin.label, name);
        assert!(
            twin.help.contains("61400-1") && twin.help.contains("10"),
            "{}",
            twin.help
        );
        assert!(h.state().status_json()["wind"]["gust_time_s"].is_null());
        h.get_by_label(name).scroll_to_me();
        h.run();
        h.get_by_label(name).click();
        h.run();
        let s = h.state().status_json();
        assert_eq!(
            s["wind"]["gust_time_s"], 4.0,
            "at the run's time now ({lang:?})"
        );
        assert_eq!(s["restarts"], 0, "not restarted: {s}");
        assert!(s["sim_time_s"].as_f64().unwrap() > 3.9, "{s}");
    }
    // The text layer's button and the key, and the wind at the kite 5.25 s later.
    let mut app = KiteApp::default();
    app.set_running(false);
    app.advance_live(10_000);
    let before = speed_at_kite(&app);
    let a = app
        .a11y_content()
        .control("gust-now")
        .unwrap()
        .action(None, app.params())
        .unwrap();
    app.push_action(a);
    app.apply_actions(&egui::Context::default());
    assert_eq!(app.status_json()["wind"]["gust_time_s"], 10.0);
    app.advance_live(5250);
    let peak = speed_at_kite(&app);
    assert!(peak > before + 2.0, "{before} → {peak} m/s");
    let mut h = paused_at("", [1280.0, 720.0]);
    h.state_mut().advance_live(2000);
    h.key_press(egui::Key::G);
    h.run();
    assert_eq!(h.state().status_json()["wind"]["gust_time_s"], 2.0, "key G");
}

/// Compare flies both directions in the same gusts and says so, in both languages; in the
/// steady wind it says nothing of gusts.
#[test]
fn compare_says_both_directions_fly_the_same_gusts() {
    for lang in Lang::ALL {
        let mut h = paused_at(&format!("view=compare&{GUSTY}"), [1280.0, 720.0]);
        h.state_mut().push_action(Action::SetLang(lang));
        // The language's frame, then the sphere's room for the results (it settles).
        h.run_steps(8);
        let run = h.state().live();
        assert_eq!(run.len(), 2);
        let (a, b) = (run.sim_of(0).params(), run.sim_of(1).params());
        assert_ne!(a.path.direction, b.path.direction);
        assert_eq!(a.wind, b.wind, "one wind for both");
        let said = Fl::SameGusts
            .text_in(lang)
            .split('(')
            .next()
            .unwrap()
            .trim();
        assert!(shown(&h, said), "{said:?} ({lang:?})");
        let c = h.state().a11y_content();
        assert!(c.readouts.iter().any(|r| r.id == "same-gusts"));
    }
    let h = paused_at("view=compare", [1280.0, 720.0]);
    let said = Fl::SameGusts.text_in(Lang::En).split('(').next().unwrap();
    assert!(!shown(&h, said.trim()), "no gusts, no word of them");
}

/// Explore sweeps gustiness over gust patterns: a link with `seeds=1:3` flies every point
/// once per seed (the seed a column of the rows, as `kiteloop sweep --seeds` writes it),
/// keeps the seeds in its link, and the plots' key names the band, in both languages.
#[test]
fn explore_sweeps_gustiness_over_gust_patterns_with_a_band() {
    use egui_kittest::Harness;
    use kiteloop::app::i18n::explore::Ex;
    let hash = "#view=explore&vary=wind.turbulence_intensity:0:0.1:2&seeds=1:3\
                &directions=down&sim.duration_s=20&sim.discard_s=5";
    for lang in Lang::ALL {
        let mut app = KiteApp::new_with_hash(hash);
        assert!(app.warnings().is_empty(), "{:?}", app.warnings());
        app.push_action(Action::SetLang(lang));
        let mut h = Harness::builder()
            .with_size([1280.0, 720.0])
            .with_max_steps(1)
            .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
        for _ in 0..2000 {
            h.step();
            if h.state().status_json()["explore"]["state"] == "done" {
                break;
            }
        }
        h.step();
        let st = h.state().status_json();
        assert_eq!(st["explore"]["state"], "done");
        let rows = st["explore"]["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 2 * 3, "2 points × 3 gust patterns");
        let seeds: Vec<f64> = rows
            .iter()
            .map(|r| r["values"]["wind.seed"].as_f64().unwrap())
            .collect();
        assert_eq!(seeds, [1.0, 2.0, 3.0, 1.0, 2.0, 3.0]);
        // At gustiness 0 the seed draws nothing: the three rows are one run.
        assert_eq!(rows[0]["mean_traction_n"], rows[1]["mean_traction_n"]);
        assert_ne!(rows[3]["mean_traction_n"], rows[4]["mean_traction_n"]);
        assert!(h.state().permalink().contains("seeds=1:3"));
        let band = Ex::BandKey.text_in(lang).replace("{n}", "3");
        assert!(shown(&h, &band), "{band:?} ({lang:?})");
        let c = h.state().a11y_content();
        let field = c
            .control("explore-seeds")
            .expect("the form's gust patterns");
        assert!(matches!(
            field.kind,
            kiteloop::app::control::Kind::Number { value, .. } if value == 3.0
        ));
    }
    let bad =
        KiteApp::new_with_hash("#view=explore&vary=wind.turbulence_intensity:0:0.1:2&seeds=1:99");
    let w = bad.warnings().join(" | ");
    assert!(w.contains("seeds=1:99") && w.contains("20"), "{w}");
    assert_eq!(bad.status_json()["explore"]["state"], "idle");
}

/// The gusts lesson opens Compare in its seeded gusty wind, in both languages; its answer
/// quotes the verdict exactly as the Compare tab shows it on screen.
#[test]
fn the_gusts_lesson_sets_up_compare_and_answers_in_the_screen_s_words() {
    use kiteloop::app::i18n::learn::L;
    for lang in Lang::ALL {
        let mut app = KiteApp::new_with_hash("#lesson=9");
        assert!(app.warnings().is_empty(), "{:?}", app.warnings());
        assert_eq!(app.tab(), "compare");
        assert_eq!(app.params().wind.turbulence_intensity, 0.1);
        assert_eq!(app.params().wind.seed, 1);
        app.set_running(false);
        app.advance_live(120_000);
        app.push_action(Action::SetLang(lang));
        app.push_action(Action::ShowAnswer(true));
        let mut h = crate::common::harness(app);
        h.state_mut().set_running(false);
        h.run();
        h.run();
        assert!(shown(&h, L::T9.text_in(lang)), "the title ({lang:?})");
        let c = h.state().a11y_content();
        let answer = c
            .readouts
            .iter()
            .find(|r| r.id == "answer")
            .expect("the answer shows");
        let verdict = c.readouts.iter().find(|r| r.id == "verdict").unwrap();
        assert!(
            answer.value.contains(&verdict.value),
            "{}\n{}",
            answer.value,
            verdict.value
        );
        assert!(
            shown(&h, &verdict.value),
            "the verdict on screen ({lang:?})"
        );
        let same = c.readouts.iter().find(|r| r.id == "same-gusts").unwrap();
        assert!(shown(&h, &same.value), "the same gusts, said ({lang:?})");
    }
}

/// Bad real wind in a link: a negative gustiness, a seed that is not an unsigned integer and a
/// gust after the run's end are each named (key, value, allowed range) in the page's
/// warnings, and the defaults are kept.
#[test]
fn a_link_with_bad_real_wind_warns_and_keeps_the_defaults() {
    for (hash, key, value, range) in [
        (
            "wind.turbulence_intensity=-0.1",
            "wind.turbulence_intensity",
            "-0.1",
            "[0, 0.3]",
        ),
        ("wind.seed=2.5", "wind.seed", "2.5", "[0, 4294967295]"),
        (
            "wind.gust_time_s=5000",
            "wind.gust_time_s",
            "5000",
            "[0, 1000)",
        ),
    ] {
        let app = KiteApp::new_with_hash(hash);
        let w = app.warnings().join(" | ");
        assert!(
            w.contains(key) && w.contains(value) && w.contains(range),
            "{hash}: {w}"
        );
        assert_eq!(
            app.params().wind,
            kiteloop::sim::Params::default().wind,
            "{hash}"
        );
        assert!(app.status_json()["crashed"].is_null());
    }
}
