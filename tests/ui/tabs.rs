//! The registry of tabs: every tab renders in both languages, and the runs survive what
//! does not change their parameters (showing another tab, the Learn panel, a lesson step
//! with the same setup); "Fly this" restarts exactly once.

use crate::common::shown;
use egui_kittest::Harness;
use kiteloop::app::i18n::Lang;
use kiteloop::app::{Action, KiteApp};
use kiteloop::sim::Params;

fn harness(app: KiteApp) -> Harness<'static, KiteApp> {
    Harness::builder()
        .with_size([1280.0, 720.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app)
}

fn frames(h: &mut Harness<'static, KiteApp>, n: usize) {
    for _ in 0..n {
        h.step();
    }
}

/// The tabs' keys, in the top bar's order: the registry's, so a new tab is walked too.
fn tab_keys() -> Vec<&'static str> {
    KiteApp::default().tab_keys()
}

#[test]
fn every_registered_tab_renders_in_english_and_french() {
    for lang in [Lang::En, Lang::Fr] {
        for key in tab_keys() {
            let mut app = KiteApp::default();
            app.set_running(false);
            app.push_action(Action::SetLang(lang));
            app.push_action(Action::SetTab(key));
            let mut h = harness(app);
            frames(&mut h, 4);
            assert_eq!(h.state().tab(), key, "{lang:?}");
            assert_eq!(h.state().status_json()["tab"], key);
            // Its label stands in the top bar, selected.
            let label = match (key, lang) {
                ("flight", Lang::En) => "Flight",
                ("flight", Lang::Fr) => "Vol",
                ("compare", Lang::En) => "Compare down/up",
                ("compare", Lang::Fr) => "Comparer",
                ("explore", Lang::En) => "Explore",
                ("explore", Lang::Fr) => "Explorer",
                ("towing", Lang::En) => "Towing",
                ("towing", Lang::Fr) => "Remorquage",
                (_, Lang::En) => "Reproduce the paper",
                (_, Lang::Fr) => "Reproduire l'article",
            };
            assert!(shown(&h, label), "{key} in {lang:?}: no {label:?}");
        }
    }
}

/// `(sim_time_s, cycles, restarts)` of the showing run.
fn clock(h: &Harness<'static, KiteApp>) -> (f64, u64, u64) {
    let s = h.state().status_json();
    (
        s["sim_time_s"].as_f64().unwrap(),
        s["cycles"].as_u64().unwrap(),
        s["restarts"].as_u64().unwrap(),
    )
}

#[test]
fn a_tab_change_the_learn_panel_and_a_same_setup_lesson_step_keep_the_run() {
    let mut app = KiteApp::default();
    app.advance_live(40_000); // 40 s: past the discard, loops averaged
    let mut h = harness(app);
    frames(&mut h, 2);
    let (t0, c0, r0) = clock(&h);
    assert!(c0 >= 1, "loops averaged after 40 s: {c0}");
    let mut t = t0;
    let steps: [(&str, Action); 5] = [
        ("show Compare", Action::SetTab("compare")),
        ("back to Flight", Action::SetTab("flight")),
        ("open Learn", Action::ToggleLearn),
        ("lesson step 2 (same setup)", Action::LessonStep(1)),
        ("close Learn", Action::ToggleLearn),
    ];
    for (what, a) in steps {
        h.state_mut().push_action(a);
        frames(&mut h, 2);
        h.state_mut().advance_live(2_000);
        frames(&mut h, 1);
        let (t1, c1, r1) = clock(&h);
        if h.state().tab() == "flight" {
            assert!(t1 > t, "{what}: sim_time_s {t} -> {t1} did not grow");
            assert!(c1 >= c0, "{what}: cycles {c0} -> {c1}");
            t = t1;
        }
        assert_eq!(r1, r0, "{what} restarted the run");
    }
    assert!(t > t0 + 5.0, "the Flight run flew on: {t0} -> {t}");
}

#[test]
fn the_compare_run_resumes_where_it_was_after_the_flight_tab() {
    let mut app = KiteApp::new_with_hash("#view=compare");
    app.advance_live(30_000);
    let mut h = harness(app);
    frames(&mut h, 2);
    let before = h.state().status_json()["compare"]["sim_time_s"]
        .as_f64()
        .unwrap();
    h.state_mut().push_action(Action::SetTab("flight"));
    frames(&mut h, 2);
    h.state_mut().push_action(Action::SetTab("compare"));
    frames(&mut h, 2);
    let after = h.state().status_json()["compare"]["sim_time_s"]
        .as_f64()
        .unwrap();
    assert!(after >= before, "compare went back: {before} -> {after}");
    assert_eq!(h.state().restarts(), 0);
}

#[test]
fn fly_this_restarts_exactly_once() {
    let mut app = KiteApp::new_with_hash("#view=explore");
    app.set_running(false);
    let mut h = harness(app);
    frames(&mut h, 2);
    let r0 = h.state().restarts();
    let mut p = Params::default();
    p.path.width_deg += 5.0;
    h.state_mut()
        .push_action(Action::FlyThis(Box::new(p.clone())));
    frames(&mut h, 3);
    assert_eq!(h.state().tab(), "flight");
    assert_eq!(h.state().params(), &p);
    assert_eq!(h.state().restarts(), r0 + 1, "one restart, not two");
    // The notice names the parameter in plain words, never its dotted key.
    assert!(!shown(&h, "path.width_deg"), "a dotted key on screen");
}
