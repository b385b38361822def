//! The Reproduce tab's Validation section: `#view=reproduce&validate` runs both checks on
//! open, a slice per frame, and they pass, in English and in French; the button starts them;
//! the status has them at its top level (`validation`).

use crate::common::{self, shown};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::validation::Va;
use kiteloop::app::i18n::{self, Lang};
use kiteloop::app::{Action, KiteApp};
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

    h.state_mut().push_action(Action::SetLang(Lang::Fr));
    for _ in 0..3 {
        h.step();
    }
    assert!(shown(&h, &acado(Lang::Fr)), "no {:?}", acado(Lang::Fr));
    assert!(shown(&h, &bits(Lang::Fr)), "no {:?}", bits(Lang::Fr));
    assert!(shown(&h, Va::Same.text_in(Lang::Fr)));
    assert!(shown(&h, "1,06e-6"), "French decimal comma");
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
