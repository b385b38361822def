//! UI tests of the Flight, Compare and Reproduce tabs in French, headless with egui_kittest:
//! their labels come from the catalogue (`i18n::flight`, `i18n::reproduce`), none of their
//! always-drawn English labels is left, the Compare tab shows the French verdict, the
//! Reproduce tab's summary is worded in French from the numbers, and a lesson's highlight
//! draws.

use crate::common;
use crate::common::french_after;
use crate::common::{shown, shown_exactly};

use egui_kittest::Harness;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::reproduce::Rp;
use kiteloop::app::i18n::verdict::verdict_text_in;
use kiteloop::app::i18n::{self, Lang};
use kiteloop::app::tabs::compare::live_verdict;
use kiteloop::app::{Action, KiteApp};
use kiteloop::sim::report::RunReport;
use kiteloop::sim::study::{self, CaseResult};

/// Each message is shown in French and, where the two differ, not in English.
fn french_not_english(h: &Harness<'static, KiteApp>, texts: &[(String, String)]) {
    for (en, fr) in texts {
        assert!(shown_exactly(h, fr), "{fr:?} not shown");
        if en != fr {
            assert!(!shown_exactly(h, en), "English {en:?} still shown");
        }
    }
}

fn both(m: Fl) -> (String, String) {
    (m.text_in(Lang::En).into(), m.text_in(Lang::Fr).into())
}

/// The English and French of a message with `{s}` filled.
fn both_s(m: Fl, s: &str) -> (String, String) {
    let f = |l| i18n::fill(m.text_in(l), &[("s", &s)]);
    (f(Lang::En), f(Lang::Fr))
}

#[test]
fn the_flight_tab_is_in_french() {
    let h = french_after("", 0);
    assert_eq!(h.state().status_json()["lang"], "fr");
    assert_eq!(h.state().tab(), "flight");
    let mut always: Vec<(String, String)> = [
        Fl::SecondPlot,
        Fl::SecondNone,
        Fl::SecondWind,
        Fl::SecondRoll,
        Fl::PhaseTitle,
        Fl::Table4,
        Fl::RowMean,
        Fl::RowPeriod,
        Fl::RowLoops,
        Fl::RowDel,
        Fl::ResetView,
        Fl::Forces,
        Fl::Traction,
        Fl::RunningMeanKey,
    ]
    .into_iter()
    .map(both)
    .collect();
    always.push(both_s(Fl::CableTraction, "30"));
    french_not_english(&h, &always);
    // The sphere's label for screen readers, and the averaging sentence with a decimal comma.
    let sphere_fr = i18n::fill(
        Fl::SphereHelp.text_in(Lang::Fr),
        &[("what", &Fl::FlightSphere.text_in(Lang::Fr))],
    );
    assert!(shown_exactly(&h, &sphere_fr), "{sphere_fr:?}");
    assert!(!shown(&h, "Flight sphere"));
    assert!(shown(&h, "La moyenne commence après"));
    assert!(shown(&h, "En attente de la première boucle"));
    assert!(shown(&h, "(t = 0,0 s)"));
    i18n::set_lang(Lang::En);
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

#[test]
fn the_reproduce_tab_is_in_french() {
    let h = french_after("#view=study", 0);
    let n = study::paper_cases(&Default::default()).len();
    let run = |l| i18n::fill(Rp::RunCases.text_in(l), &[("n", &n)]);
    let texts = vec![
        (
            Rp::Heading.text_in(Lang::En).to_string(),
            Rp::Heading.text_in(Lang::Fr).to_string(),
        ),
        (run(Lang::En), run(Lang::Fr)),
    ];
    french_not_english(&h, &texts);
    assert!(shown(&h, "L'article a fait voler son cerf-volant"));
    i18n::set_lang(Lang::En);
}

/// A study of eight made-up runs: (case, direction, model, mean N, amplitude N).
fn made_up(runs: &[(&str, &str, &str, f64, f64)]) -> study::StudyResult {
    let cases = runs
        .iter()
        .map(|&(case, direction, model, mean, amp)| {
            let run: RunReport = serde_json::from_value(serde_json::json!({
                "model": model, "direction": direction, "mean_traction_n": mean,
                "max_traction_n": mean + amp / 2.0, "min_traction_n": mean - amp / 2.0,
                "amplitude_n": amp, "amplitude_pct": amp / mean * 100.0, "period_s": 7.0,
                "cycles": 100, "crashed": null, "phase_curve_n": [mean],
                "steps": 1, "sim_time_s": 1000.0, "wall_time_s": 1.0, "changed": {}
            }))
            .expect("a run report");
            CaseResult {
                case: case.into(),
                run,
            }
        })
        .collect();
    study::assemble(cases)
}

#[test]
fn the_reproduce_summary_is_worded_in_french() {
    let r = made_up(&[
        ("centred", "down", "seed", 1805.0, 800.0),
        ("centred", "up", "seed", 1800.0, 900.0),
        ("centred", "down", "houska-diehl", 2900.0, 700.0),
        ("centred", "up", "houska-diehl", 2950.0, 700.0),
        ("off-centre", "down", "seed", 1650.0, 1000.0),
        ("off-centre", "up", "seed", 1645.0, 1100.0),
        ("off-centre", "down", "houska-diehl", 2700.0, 900.0),
        ("off-centre", "up", "houska-diehl", 2720.0, 900.0),
    ]);
    i18n::set_lang(Lang::Fr);
    let s = kiteloop::app::tabs::reproduce::summary::summary(&r).expect("every run flew loops");
    i18n::set_lang(Lang::En);
    let en = kiteloop::app::tabs::reproduce::summary::summary(&r).unwrap();
    assert_eq!(s.agrees, en.agrees);
    assert!(
        s.verdict
            .starts_with("La simulation est d'accord avec l'article")
            && s.verdict
                .contains("les boucles descendantes tirent plus fort"),
        "{}",
        s.verdict
    );
    let all = s.sentences.join(" ");
    assert!(
        all.contains("Avec la figure centrée, la simulation trouve un écart bien plus petit"),
        "{all}"
    );
    assert!(all.contains("tirent 0,3\u{a0}% de plus"), "{all}");
    assert!(all.contains("Pourquoi\u{a0}?"), "{all}");
    for english in ["down-loops", "up-loops", "the paper", "centred", "pull"] {
        assert!(!all.contains(english), "{english:?} in {all}");
    }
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
        assert!(h.state().frames() >= 4);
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

/// Every character of the two catalogues, in both languages, exists in egui's fonts.
#[test]
fn every_character_of_the_catalogues_has_a_glyph() {
    let mut text = String::new();
    for l in Lang::ALL {
        for m in Fl::ALL {
            text.push_str(m.text_in(l));
        }
        for m in Rp::ALL {
            text.push_str(m.text_in(l));
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}
