//! The Towing tab: it renders in both languages, a drag of the wind arrow sets the wind angle
//! and restarts the run once (on release), the arrow keys turn it too, and the polar runs to
//! its end as a background job with "no flight" never a number.

use crate::common::shown;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::towing::plan;
use kiteloop::app::{Action, KiteApp};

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

fn paused(hash: &str) -> Harness<'static, KiteApp> {
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    let mut h = harness(app);
    frames(&mut h, 3);
    h
}

#[test]
fn the_towing_tab_renders_in_english_and_french() {
    for (lang, words) in [
        (
            Lang::En,
            [
                "Towing",
                "Wind and ship",
                "Pull at the ship",
                "Compute the polar",
                "course",
            ],
        ),
        (
            Lang::Fr,
            [
                "Remorquage",
                "Vent et navire",
                "Traction sur le navire",
                "Calculer la polaire",
                "route",
            ],
        ),
    ] {
        let mut app = KiteApp::default();
        app.set_running(false);
        app.push_action(Action::SetLang(lang));
        app.push_action(Action::SetTab("towing"));
        let mut h = harness(app);
        frames(&mut h, 4);
        assert_eq!(h.state().tab(), "towing");
        for w in words.iter().filter(|w| **w != "course" && **w != "route") {
            assert!(shown(&h, w), "{lang:?}: no {w:?}");
        }
        let s = h.state().status_json();
        let t = &s["towing"];
        assert_eq!(t["wind_angle_deg"], 0.0, "{t}");
        assert_eq!(t["polar"]["state"], "idle");
        assert!(t["forward_mean_n"].is_null(), "no mean before a loop: {t}");
        for k in ["forward_now_n", "side_now_n", "theory_now_n"] {
            assert!(t[k].is_number(), "{k}: {t}");
        }
    }
}

#[test]
fn a_link_sets_the_angle_and_the_mean_follows_the_run() {
    let mut app = KiteApp::new_with_hash("#view=towing&wind.angle_deg=60");
    app.advance_live(40_000);
    let mut h = harness(app);
    frames(&mut h, 2);
    let t = h.state().status_json()["towing"].clone();
    assert_eq!(t["wind_angle_deg"], 60.0);
    let fwd = t["forward_mean_n"].as_f64().expect("a mean after 40 s");
    let tension = t["mean_traction_n"].as_f64().unwrap();
    // At 60° the pull is partly sideways: forward less than the tension, sideways to port.
    assert!(fwd > 0.0 && fwd < tension, "{fwd} vs {tension}");
    assert!(t["side_mean_n"].as_f64().unwrap() > 0.0, "{t}");
    assert!(t["heel_moment_nm"].as_f64().unwrap() > 0.0, "{t}");
    assert_eq!(t["thrust_power_w"], 0.0, "zero at ship speed 0");
}

#[test]
fn dragging_the_wind_arrow_sets_the_angle_and_restarts_once_on_release() {
    let mut h = paused("#view=towing");
    let restarts = h.state().restarts();
    let rect = h.get_by_label_contains("View from above").rect();
    let from = plan::wind_handle(rect, 0.0);
    let to = plan::wind_handle(rect, 60.0);
    h.hover_at(from);
    h.step();
    h.step();
    h.drag_at(from);
    h.step();
    h.step();
    for k in 1..=8 {
        let q = from + (to - from) * (k as f32 / 8.0);
        // Along the chord, then out to the handle's circle: the angle of each point.
        h.hover_at(q);
        h.step();
        h.step();
        assert_eq!(h.state().restarts(), restarts, "restarted mid-drag");
    }
    h.drop_at(to);
    h.step();
    h.step();
    let app = h.state();
    assert_eq!(app.restarts(), restarts + 1, "one restart, on release");
    assert_eq!(app.params().wind.angle_deg, 60.0);
    assert_eq!(app.live().params().wind.angle_deg, 60.0);
    // The view keeps the focus: the right arrow turns the wind 5° further.
    h.key_press(egui::Key::ArrowRight);
    h.step();
    h.step();
    assert_eq!(h.state().params().wind.angle_deg, 65.0);
    assert_eq!(h.state().restarts(), restarts + 2);
    // A drag that does not start on the arrow does not turn the wind.
    let c = rect.center() + egui::vec2(0.0, -rect.height() * 0.2);
    h.drag_at(c);
    h.step();
    h.step();
    h.hover_at(c + egui::vec2(60.0, 0.0));
    h.step();
    h.step();
    h.drop_at(c + egui::vec2(60.0, 0.0));
    h.step();
    h.step();
    assert_eq!(h.state().params().wind.angle_deg, 65.0);
}

#[test]
fn the_polar_runs_to_its_end_and_no_flight_is_never_a_number() {
    let mut h = paused("#view=towing&polar=on");
    assert_eq!(crate::common::polar_finished(&mut h), "done");
    let s = h.state().status_json();
    let polar = &s["towing"]["polar"];
    assert_eq!(polar["progress"], 1.0);
    let rows = polar["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 32, "16 angles × 2 directions");
    for r in rows {
        if r["flew"] == false {
            assert!(r["forward_mean_n"].is_null(), "a number for no flight: {r}");
        } else {
            assert!(r["forward_mean_n"].is_number(), "{r}");
        }
    }
    // Full downwind the kite pulls forward; at 150° it holds the ship back.
    assert!(rows[0]["forward_mean_n"].as_f64().unwrap() > 1000.0);
    assert!(rows[31]["forward_mean_n"].as_f64().unwrap() < 0.0);
    // The rows are listed for the keyboard too (each number a button that flies it).
    assert!(shown(&h, "The polar's points"));
    assert_eq!(rows[13]["wind_angle_deg"], 60.0);
    assert_eq!(rows[13]["direction"], "up");
}

#[test]
fn the_simple_theory_toggle_draws_the_law_dashed_on_the_traction_plot() {
    use kiteloop::app::i18n::flight::Fl;
    let mut app = KiteApp::default();
    app.advance_live(5_000);
    app.set_running(false);
    let mut h = harness(app);
    frames(&mut h, 3);
    let f = h.state().status_json()["flight"].clone();
    assert_eq!(f["theory_shown"], false, "{f}");
    assert_eq!(f["theory_points"], 0, "no line while it is off: {f}");
    assert!(f["theory_now_n"].is_null(), "{f}");
    assert!(
        f["forward_now_n"].is_number() && f["side_now_n"].is_number(),
        "{f}"
    );
    assert!(!shown(&h, Fl::TheoryKey.t()));
    assert_eq!(theory_dashes(&h), 0);
    h.get_by_label(Fl::TheoryToggle.t()).click();
    frames(&mut h, 3);
    // Drawn dashed (egui draws a dashed line as separate segments) in the theory's colour.
    let dashes = theory_dashes(&h);
    assert!(dashes > 20, "{dashes} dashes in the theory's colour");
    let f = h.state().status_json()["flight"].clone();
    assert_eq!(f["theory_shown"], true, "{f}");
    // 5 s of flight in the window: the law's line has as many points as the traction's.
    let points = f["theory_points"].as_u64().unwrap();
    assert!(points > 20, "the dashed line has {points} points");
    let law = f["theory_now_n"].as_f64().unwrap();
    let traction = h.state().status_json()["traction_n"].as_f64().unwrap();
    assert!(
        law > 0.0 && law < 10.0 * traction,
        "law {law} N, traction {traction} N"
    );
    assert!(
        shown(&h, Fl::TheoryKey.t()),
        "the key names the dashed line"
    );
    // Off again: the line goes.
    h.get_by_label(Fl::TheoryToggle.t()).click();
    frames(&mut h, 2);
    assert_eq!(h.state().status_json()["flight"]["theory_points"], 0);
    assert_eq!(theory_dashes(&h), 0);
}

/// Line segments in the simple theory's colour in the last frame's shapes.
fn theory_dashes(h: &Harness<'static, KiteApp>) -> usize {
    fn count(s: &egui::Shape) -> usize {
        match s {
            egui::Shape::Vec(v) => v.iter().map(count).sum(),
            egui::Shape::LineSegment { stroke, .. } => {
                usize::from(stroke.color == kiteloop::app::widgets::theme::THEORY)
            }
            _ => 0,
        }
    }
    h.output().shapes.iter().map(|c| count(&c.shape)).sum()
}

#[test]
fn off_downwind_the_compare_verdict_is_on_the_forward_pull_and_says_so() {
    for (hash, quantity) in [
        ("#view=compare&wind.angle_deg=60", "forward"),
        ("#view=compare", "traction"),
    ] {
        let mut app = KiteApp::new_with_hash(hash);
        app.advance_live(60_000);
        app.set_running(false);
        let mut h = harness(app);
        frames(&mut h, 3);
        let c = h.state().status_json()["compare"].clone();
        assert_eq!(c["quantity"], quantity, "{hash}: {c}");
        let verdict = c["verdict"].as_str().unwrap();
        let forward = quantity == "forward";
        assert_eq!(verdict.contains("kN forward"), forward, "{verdict}");
        assert_eq!(shown(&h, "Compared: the forward pull"), forward, "{hash}");
        // The page's sentence is the status's (the CLI's English).
        assert!(
            shown(&h, verdict),
            "{hash}: the page does not show «{verdict}»"
        );
    }
}

/// Step the page until `done` says so of the status's `towing` part (at most `n` frames).
fn until(h: &mut Harness<'static, KiteApp>, n: usize, done: impl Fn(&serde_json::Value) -> bool) {
    for _ in 0..n {
        h.step();
        if done(&h.state().status_json()["towing"]) {
            return;
        }
    }
    panic!(
        "not reached in {n} frames: {}",
        h.state().status_json()["towing"]
    );
}

#[test]
fn every_glyph_of_the_ship_panel_and_the_matrix_is_drawn() {
    use kiteloop::app::i18n::ship::Sh;
    for lang in [Lang::En, Lang::Fr] {
        for m in Sh::ALL {
            let missing = crate::common::missing_glyphs(m.text_in(lang));
            assert!(missing.is_empty(), "{lang:?} {m:?}: {missing:?}");
        }
    }
}

/// A page tall enough to show the ship panel and the matrix below the view from above.
fn tall(hash: &str) -> Harness<'static, KiteApp> {
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    let mut h = Harness::builder()
        .with_size([1280.0, 2000.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    frames(&mut h, 3);
    h
}

#[test]
fn the_ship_panel_saves_fuel_then_finds_the_speed_in_both_languages() {
    use kiteloop::app::i18n::ship::Sh;
    for lang in [Lang::En, Lang::Fr] {
        // The paper's kite on its small boat at 3 m/s in a 14 m/s wind: it flies at every
        // speed of speed mode's bracket (4 to 7.5 m/s).
        let hash = "#view=towing&ship.speed_m_s=3&wind.speed_ref_m_s=14&sim.duration_s=120&sim.discard_s=40";
        let mut h = tall(hash);
        h.state_mut().push_action(Action::SetLang(lang));
        h.state_mut().advance_live(80_000);
        frames(&mut h, 3);
        for w in [
            Sh::Title,
            Sh::ModeFuel,
            Sh::PowerSaved,
            Sh::FuelSaved,
            Sh::Share,
        ] {
            assert!(
                shown(
                    &h,
                    kiteloop::app::i18n::controls::capitalised(w.t()).as_str()
                ) || shown(&h, w.t()),
                "{lang:?}: no {w:?}"
            );
        }
        let s = h.state().status_json()["towing"]["ship"].clone();
        assert_eq!(s["mode"], "fuel", "{s}");
        assert_eq!(s["preset"], "paper", "{s}");
        let f = s["forward_mean_n"].as_f64().expect("a mean after 80 s");
        // R = R₀ (V/V₀)² = 2000 (3/5)²; power saved F·V/η_T; fuel × SFOC 190 g/kWh × 24 h.
        assert!(
            (s["resistance_n"].as_f64().unwrap() - 720.0).abs() < 1e-9,
            "{s}"
        );
        let saved = f * 3.0 / 0.7;
        assert!(
            (s["power_saved_w"].as_f64().unwrap() - saved).abs() < 1e-6,
            "{s}"
        );
        let kg_day = saved / 1e3 * 190.0 / 1e3 * 24.0;
        assert!(
            (s["fuel_saved_kg_per_day"].as_f64().unwrap() - kg_day).abs() < 1e-9,
            "{s}"
        );
        assert!(s["speed_with_kite_kn"].is_null(), "{s}");
        // Go faster: the engine's power, and the search as a background job.
        h.get_by_label(Sh::ModeSpeed.t()).click();
        frames(&mut h, 2);
        assert_eq!(h.state().status_json()["towing"]["ship"]["mode"], "speed");
        assert!(shown(
            &h,
            &format!(
                "{} (kW)",
                kiteloop::app::i18n::controls::capitalised(Sh::EnginePower.t())
            )
        ));
        h.get_by_label(Sh::Find.t()).click();
        until(&mut h, 20_000, |t| t["ship"]["search"] != "running");
        let s = h.state().status_json()["towing"]["ship"].clone();
        assert_eq!(s["search"], "done", "{s}");
        assert!(s["search_error"].is_null(), "{s}");
        let (v0, v) = (
            s["speed_kn"].as_f64().unwrap(),
            s["speed_with_kite_kn"].as_f64().unwrap(),
        );
        assert!(
            (v0 - 5.0 / 0.514_444_444).abs() < 1e-3,
            "the engine alone drives the boat at 5 m/s: {s}"
        );
        assert!(v > v0 + 0.5, "{s}");
        assert!(s["search_runs"].as_u64().unwrap() >= 3, "{s}");
        assert!(shown(
            &h,
            kiteloop::app::i18n::controls::capitalised(Sh::SpeedKite.t()).as_str()
        ));
        // Fly the answer: the ship's speed becomes it.
        h.get_by_label(Sh::FlyFound.t()).click();
        frames(&mut h, 2);
        let flown = h.state().params().ship.speed_m_s / 0.514_444_444_444_444_4;
        assert!((flown - v).abs() < 1e-6, "{flown} kn, found {v} kn");
    }
}

#[test]
fn the_matrix_link_runs_the_heat_map_and_a_bad_wind_matrix_is_refused() {
    use kiteloop::app::i18n::ship::Sh;
    use kiteloop::app::tabs::towing::TowingView;
    let mut h = tall("#view=towing&matrix=on");
    let t = h.state().status_json()["towing"]["matrix"].clone();
    assert_eq!(t["state"], "running", "{t}");
    assert_eq!(t["runs"], 182, "7 × 13 cells × 2 directions: {t}");
    assert_eq!(t["duration_s"], 30.0, "{t}");
    until(&mut h, 200_000, |t| t["matrix"]["state"] != "running");
    let t = h.state().status_json()["towing"]["matrix"].clone();
    assert_eq!(t["state"], "done", "{t}");
    assert_eq!(t["cells"], 91, "{t}");
    let flown = t["flown"].as_u64().unwrap();
    assert!(
        flown > 20 && flown < 91,
        "the wind from ahead does not fly: {t}"
    );
    // At ship speed 0, f_eff·P_eff = 0.5144 · 0 kn / η_T · Σ F W = 0.
    assert_eq!(t["feff_peff_kw"], 0.0, "{t}");
    let view = h.state().tab_of::<TowingView>();
    let job = view.matrix.as_ref().unwrap();
    let csv = job.csv();
    assert!(csv.starts_with("wind_speed_m_s,0,15,30,"), "{csv}");
    assert!(csv.contains("no-flight"), "{csv}");
    // Every cell's number in words for the text layer, and the legend and axes on screen.
    assert!(shown(&h, Sh::MatrixTitle.t()));
    assert!(shown(&h, Sh::AxisSpeedUp.t()));
    // At 12 m/s the wind from astern pulls the ship forward and the wind from ahead holds it
    // back; at 4 m/s the kite loops too slowly for 30 s: no number, never a zero.
    let (astern, ahead, calm) = (
        &job.cells()[4 * 13 + 12],
        &job.cells()[4 * 13],
        &job.cells()[0],
    );
    assert!(astern.force_kn.is_some_and(|f| f > 0.0), "{astern:?}");
    assert!(ahead.force_kn.is_some_and(|f| f < 0.0), "{ahead:?}");
    assert!(!calm.flew && calm.force_kn.is_none(), "{calm:?}");
    h.state_mut().push_action(Action::Press {
        tab: "towing",
        id: "wind-file",
        arg: serde_json::json!({"name": "bad.csv", "text": "wind_speed_m_s,0,90\n4,0.5,0.6\n"}),
    });
    frames(&mut h, 2);
    let t = h.state().status_json()["towing"]["matrix"].clone();
    let why = t["wind_refused"].as_str().expect("refused");
    assert!(why.contains("wind matrix") && why.contains("1.1"), "{why}");
    assert!(
        t["wind_file"].is_null(),
        "the illustrative one is kept: {t}"
    );
    assert_eq!(t["feff_peff_kw"], 0.0, "{t}");
}

/// A ship running with the wind crashes on the Towing tab too: the same card (its cause,
/// "Back to the last settings that flew"), readouts and ship panel with the last values
/// that flew, in both languages and on three screens (the card in sight on each); the
/// button flies the paper's settings again.
#[test]
fn a_crash_on_the_towing_tab_gets_the_card_and_the_last_values_that_flew() {
    use crate::common::{crashed_at, last_flown};
    use kiteloop::app::i18n::controls::Ctl;
    use kiteloop::app::i18n::crash::crash_explanation_in;
    use kiteloop::app::i18n::kn;
    use kiteloop::sim::crash_cause;
    for (lang, size) in [
        (Lang::En, [1280.0, 720.0]),
        (Lang::Fr, [1280.0, 720.0]),
        (Lang::Fr, [390.0, 844.0]),
        (Lang::En, [1920.0, 1080.0]),
    ] {
        let mut h = crashed_at("#view=towing&ship.speed_m_s=5", lang, size);
        assert_eq!(h.state().tab(), "towing");
        let c = h.state().live().crashed().unwrap().clone();
        let cause = crash_cause(h.state().live().params(), &c);
        let text = crash_explanation_in(lang, cause, &c);
        for t in [&text.what, &text.why, &text.try_this] {
            assert!(
                crate::common::shown_exactly(&h, t),
                "{lang:?}: {t:?} not shown"
            );
        }
        let last = last_flown(&h);
        let read = h.state().a11y_content();
        let value = |id: &str| {
            read.readouts
                .iter()
                .find(|r| r.id == id)
                .unwrap_or_else(|| panic!("no readout {id}"))
                .value
                .clone()
        };
        assert_eq!(value("forward-now"), kn(last.forward_n), "{lang:?}");
        assert_eq!(value("side-now"), kn(last.side_n), "{lang:?}");
        assert_eq!(value("theory-now"), kn(last.theory_n), "{lang:?}");
        assert!(
            value("ship-pull").starts_with(&kn(last.forward_n)),
            "{lang:?}: {}",
            value("ship-pull")
        );
        // The panel draws the same values.
        assert!(shown(&h, &kn(last.forward_n)), "{lang:?}");
        // The card is on screen, above the view from above.
        let back = h.get_by_label(Ctl::BackToGood.text_in(lang)).rect();
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(size[0], size[1]));
        assert!(screen.contains_rect(back), "{lang:?} {size:?}: {back:?}");
        h.get_by_label(Ctl::BackToGood.text_in(lang)).click();
        frames(&mut h, 2);
        assert_eq!(h.state().params().ship.speed_m_s, 0.0);
        assert!(h.state().live().crashed().is_none());
    }
    kiteloop::app::i18n::set_lang(Lang::En);
}
