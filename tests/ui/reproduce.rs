//! The Reproduce tab, in both languages: its labels and the summary worded from the study's
//! numbers in French; its Validation section: `#view=reproduce&validate` runs both checks on
//! open, a slice per frame, and they pass, in English and in French; the button starts them;
//! the status has them at its top level (`validation`).

use crate::common;
use crate::common::{french_after, french_not_english, shown};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::reproduce::Rp;
use kiteloop::app::i18n::validation::Va;
use kiteloop::app::i18n::Lang;
use kiteloop::app::{i18n, Action, KiteApp};
use kiteloop::sim::report::RunReport;
use kiteloop::sim::study;
use kiteloop::sim::study::CaseResult;
use serde_json::Value;
use std::time::{Duration, Instant};

fn harness(app: KiteApp) -> Harness<'static, KiteApp> {
    Harness::builder()
        .with_size([1280.0, 720.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app)
}

fn validation(h: &Harness<'static, KiteApp>) -> Value {
    h.state().status_json()["validation"].clone()
}

/// The verdict line of a check as the section writes it, in `lang`.
fn verdict(lang: Lang, what: Va, passed: Va) -> String {
    i18n::fill(
        Va::Verdict.text_in(lang),
        &[
            ("what", &what.text_in(lang)),
            ("verdict", &passed.text_in(lang)),
        ],
    )
}

#[test]
fn view_reproduce_validate_runs_both_checks_on_open_and_they_pass_in_both_languages() {
    let app = KiteApp::new_with_hash("#view=reproduce&validate");
    assert!(app.warnings().is_empty(), "{:?}", app.warnings());
    let mut h = harness(app);
    h.step();
    assert_eq!(
        h.state().tab(),
        "reproduce",
        "view=reproduce shows the Reproduce tab"
    );
    let v = validation(&h);
    assert_eq!(v["state"], "running", "{v}");
    // The replay ran in the first frame's slice; the fingerprint goes on over frames.
    assert_eq!(v["acado"]["passed"], true, "{v}");
    assert!(v["fingerprint"].is_null(), "{v}");
    let t0 = Instant::now();
    let mut frames = 1;
    let mut last = 0.0;
    while validation(&h)["state"] == "running" {
        assert!(
            t0.elapsed() < Duration::from_secs(300),
            "not done after {frames} frames"
        );
        h.step();
        frames += 1;
        let p = validation(&h)["progress"].as_f64().unwrap();
        assert!(p >= last, "progress went back: {last} -> {p}");
        last = p;
    }
    assert!(
        frames > 3,
        "the fingerprint took {frames} frames: not sliced"
    );
    let v = validation(&h);
    assert_eq!(v["state"], "done");
    assert_eq!(v["passed"], true, "{v}");
    assert_eq!(v["acado"]["passed"], true);
    assert!(v["acado"]["max_abs_dev"]["phi_rad"].as_f64().unwrap() <= 1e-5);
    assert!(v["acado"]["max_abs_dev"]["r_m"].as_f64().unwrap() <= 1e-3);
    let mw = v["acado"]["mean_power_nodes_w"].as_f64().unwrap() / 1e6;
    assert!((6.5..6.7).contains(&mw), "mean power {mw} MW");
    let f = &v["fingerprint"];
    assert_eq!(f["passed"], true, "{f}");
    assert_eq!(f["computed"]["mean_bits"], "409abc1d002d99b4");
    assert_eq!(f["computed"], f["expected"]);
    assert_eq!(f["steps"], 1_000_000);
    // The study's own part is untouched.
    assert_eq!(h.state().status_json()["reproduce"]["state"], "idle");
    h.step();

    let acado = |l| verdict(l, Va::AcadoName, Va::Passed);
    let bits = |l| verdict(l, Va::FingerprintName, Va::Passed);
    assert!(shown(&h, &acado(Lang::En)), "no {:?}", acado(Lang::En));
    assert!(shown(&h, &bits(Lang::En)), "no {:?}", bits(Lang::En));
    assert!(shown(&h, Va::Same.text_in(Lang::En)));
    assert!(shown(&h, "409abc1d002d99b4"));
    assert!(shown(&h, "1.06e-6"), "the worst |Δφ| as a number");
    assert!(shown(&h, Va::RunAgain.text_in(Lang::En)));
    assert!(
        shown(&h, Va::AllPassed.text_in(Lang::En)),
        "the outcome in a plain sentence first"
    );

    h.state_mut().push_action(Action::SetLang(Lang::Fr));
    for _ in 0..3 {
        h.step();
    }
    assert!(shown(&h, &acado(Lang::Fr)), "no {:?}", acado(Lang::Fr));
    assert!(shown(&h, &bits(Lang::Fr)), "no {:?}", bits(Lang::Fr));
    assert!(shown(&h, Va::Same.text_in(Lang::Fr)));
    assert!(shown(&h, "1,06e-6"), "French decimal comma");
    assert!(shown(&h, Va::AllPassed.text_in(Lang::Fr)));
    assert!(
        !shown(&h, &acado(Lang::En)),
        "English left on the French page"
    );
    assert!(!shown(&h, Va::Same.text_in(Lang::En)));
    i18n::set_lang(Lang::En);
}

#[test]
fn the_button_starts_the_checks_and_the_study_tab_answers_to_both_names() {
    for hash in ["#view=reproduce", "#view=study"] {
        let mut h = harness(KiteApp::new_with_hash(hash));
        h.step();
        assert_eq!(h.state().tab(), "reproduce", "{hash}");
        assert_eq!(
            validation(&h)["state"],
            "idle",
            "{hash}: a link without validate"
        );
        h.get_by_label(Va::Run.text_in(Lang::En)).click();
        h.step();
        h.step();
        let v = validation(&h);
        assert_eq!(v["state"], "running", "{hash}: {v}");
        assert_eq!(v["acado"]["passed"], true, "{hash}: {v}");
    }
}

#[test]
fn a_malformed_validate_entry_is_named_and_runs_nothing() {
    let h = harness(KiteApp::new_with_hash("#view=reproduce&validate=soon"));
    let w = h.state().warnings();
    assert!(
        w.len() == 1 && w[0].contains("validate") && w[0].contains("soon"),
        "{w:?}"
    );
    assert_eq!(validation(&h)["state"], "idle");
}

/// Every character of the section's messages, in both languages, exists in egui's fonts.
#[test]
fn every_character_of_the_validation_messages_has_a_glyph() {
    let mut text = String::new();
    for l in Lang::ALL {
        for m in Va::ALL {
            text.push_str(m.text_in(l));
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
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

/// The Reproduce tab with a finished study of made-up runs, on a screen of `size` in `lang`.
fn finished_study(lang: Lang, size: [f32; 2]) -> Harness<'static, KiteApp> {
    use kiteloop::app::tabs::reproduce::{ReproduceView, Study, StudyDone};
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
    let mut view = ReproduceView::default();
    view.state = Study::Done(Box::new(StudyDone {
        result: r,
        paths: Vec::new(),
        wall_s: 1.0,
        base: Default::default(),
    }));
    let mut tabs = kiteloop::app::tabs::all();
    let i = tabs.iter().position(|t| t.key() == "reproduce").unwrap();
    tabs[i] = Box::new(view);
    let mut app = KiteApp::with_tabs(tabs, "#view=reproduce");
    app.set_running(false);
    app.push_action(Action::SetLang(lang));
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    for _ in 0..3 {
        h.step();
    }
    h
}

/// Table 4 keeps its last column, the DEL, inside the window at 1280×720 in both languages
/// (the French headers are the longer).
#[test]
fn table_4_keeps_its_del_column_in_sight_at_1280_by_720() {
    for lang in Lang::ALL {
        let mut h = finished_study(lang, [1280.0, 720.0]);
        h.get_by_label(Rp::NumbersSection.text_in(lang)).click();
        for _ in 0..3 {
            h.step();
        }
        let del = h.get_by_label(Rp::ColDel.text_in(lang)).rect();
        assert!(
            del.left() >= 0.0 && del.right() <= 1280.0 - 8.0,
            "{lang:?}: the DEL column's header at {del:?}"
        );
    }
    i18n::set_lang(Lang::En);
}

/// The flown paths' sphere frames the whole wind window, the ship with its label at the
/// left and the zenith at the top, in its view on a laptop and on a phone.
#[test]
fn the_flown_paths_sphere_is_not_cut_at_its_view_s_edges() {
    use egui::{pos2, vec2, Rect};
    use kiteloop::app::tabs::reproduce::ReproduceView;
    use kiteloop::app::widgets::projection::Projector;
    use kiteloop::sim::physics::kite_position;
    let view = ReproduceView::default();
    let p = kiteloop::sim::Params::default();
    let (r, h_a) = (p.cable.length_m, p.ship.attach_height_m);
    for w in [700.0, 358.0] {
        let rect = Rect::from_min_size(pos2(0.0, 0.0), vec2(w, w * 0.6));
        let pr = Projector::new(view.camera(), rect, r, h_a);
        let ship = pr.project(glam::DVec3::ZERO);
        let zenith = pr.project(kite_position(r, h_a, 0.0, 0.0));
        // The ship's label ("ship", "navire") ends 6 points left of it, about 40 wide.
        assert!(
            ship.x - 46.0 >= rect.left() && rect.contains(ship),
            "{w}: the ship at {ship:?} in {rect:?}"
        );
        assert!(
            zenith.y - 14.0 >= rect.top(),
            "{w}: the zenith at {zenith:?} in {rect:?}"
        );
    }
}
