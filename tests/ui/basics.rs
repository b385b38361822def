//! UI tests of the egui app, headless with egui_kittest: the controls change the app's state
//! as expected.

use crate::common::{harness, paused};
use egui_kittest::kittest::{NodeT, Queryable};
use kiteloop::app::engine::live::Speed;
use kiteloop::app::tabs::flight::FlightView;
use kiteloop::app::{Action, KiteApp};
use kiteloop::sim::{Direction, Model, Params};

#[test]
fn default_app_runs_at_x1_with_defaults() {
    let app = KiteApp::default();
    assert!(app.running());
    // Real time: one loop takes its ~7 s, so a class can follow the kite.
    assert_eq!(app.speed(), Speed::X1);
    assert_eq!(app.speed(), kiteloop::app::DEFAULT_SPEED);
    assert_eq!(app.status_json()["speed"], "x1");
    assert_eq!(app.params(), &Params::default());
    assert!(app.warnings().is_empty());
    let mut h = harness(app);
    // Frames of a running app advance the simulation.
    for _ in 0..5 {
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(h.state().sim_time() > 0.0, "time did not advance");
    assert!(h.state().frames() >= 5);
}

#[test]
fn toggling_the_direction_restarts_with_up_loops() {
    let mut h = paused("");
    let restarts = h.state().restarts();
    h.get_by_label("Up-loops").click();
    h.run();
    let app = h.state();
    assert_eq!(app.params().path.direction, Direction::Up);
    assert_eq!(app.live().params().path.direction, Direction::Up);
    assert_eq!(app.restarts(), restarts + 1);
    assert_eq!(app.permalink(), "path.direction=up");
    assert_eq!(app.status_json()["direction"], "up");
    h.get_by_label("Down-loops").click();
    h.run();
    assert_eq!(h.state().params().path.direction, Direction::Down);
    assert_eq!(h.state().permalink(), "");
}

#[test]
fn model_switch_swaps_the_baseline() {
    let mut h = paused("");
    h.get_by_label("Houska–Diehl (without)").click();
    h.run();
    let app = h.state();
    assert_eq!(app.params().model, Model::HouskaDiehl);
    assert_eq!(app.live().baseline().params().model, Model::Seed);
}

#[test]
fn moving_a_slider_changes_the_parameter_and_restarts() {
    let mut h = paused("");
    let before = h.state().params().controller.kp;
    let restarts = h.state().restarts();
    let slider = h.get_by_role_and_label(egui::Role::Slider, "steering strength");
    slider.focus();
    h.run();
    h.key_press(egui::Key::ArrowRight);
    h.run();
    let app = h.state();
    assert!(
        app.params().controller.kp > before,
        "kp {} -> {}",
        before,
        app.params().controller.kp
    );
    assert_eq!(
        app.live().params().controller.kp,
        app.params().controller.kp
    );
    assert!(app.restarts() > restarts);
    assert!(
        app.permalink().starts_with("controller.kp="),
        "{}",
        app.permalink()
    );
}

#[test]
fn reset_all_restores_defaults() {
    let mut h = paused("#path.direction=up&wind.speed_ref_m_s=9&bogus=1");
    assert_eq!(h.state().warnings().len(), 1);
    h.state_mut().push_action(Action::Speed(Speed::Max));
    h.run();
    assert_eq!(h.state().speed(), Speed::Max);
    h.state_mut().set_running(false);
    h.get_by_label("Reset All").click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.params(), &Params::default());
    assert_eq!(app.speed(), Speed::X1);
    assert!(app.warnings().is_empty());
    assert!(app.running(), "Reset All plays");
    assert!(app.sim_time() < 1.0, "restarted: t = {}", app.sim_time());
}

#[test]
fn loading_a_permalink_sets_the_parameters() {
    let app = KiteApp::new_with_hash("#path.direction=up&wind.speed_ref_m_s=9");
    assert!(app.warnings().is_empty(), "{:?}", app.warnings());
    assert_eq!(app.params().path.direction, Direction::Up);
    assert_eq!(app.params().wind.speed_ref_m_s, 9.0);
    assert_eq!(app.live().params().wind.speed_ref_m_s, 9.0);
    assert_eq!(app.permalink(), "path.direction=up&wind.speed_ref_m_s=9.0");
    let s = app.status_json();
    assert_eq!(s["direction"], "up");
    assert_eq!(s["warnings"].as_array().unwrap().len(), 0);
    assert!(s["crashed"].is_null());
}

#[test]
fn bad_permalink_shows_warnings_and_keeps_defaults() {
    let mut h = paused("#bogus.key=1&path.width_deg=banana&wind.speed_ref_m_s=9999");
    let app = h.state();
    assert_eq!(app.params(), &Params::default());
    assert_eq!(app.warnings().len(), 3, "{:?}", app.warnings());
    let s = app.status_json();
    let all = s["warnings"].to_string();
    for k in ["bogus.key", "path.width_deg", "wind.speed_ref_m_s"] {
        assert!(all.contains(k), "{all}");
    }
    // Visible on screen, and dismissable.
    h.get_by_label_contains("bogus.key");
    h.get_by_label("Dismiss").click();
    h.run();
    assert!(h.state().warnings().is_empty());
}

#[test]
fn space_pauses_and_step_advances() {
    let mut h = harness(KiteApp::default());
    h.step();
    assert!(h.state().running());
    h.key_press(egui::Key::Space);
    h.step();
    assert!(!h.state().running());
    let t = h.state().sim_time();
    h.run();
    assert_eq!(h.state().sim_time(), t, "paused time moved");
    h.get_by_label("Step").click();
    h.run();
    let dt = h.state().sim_time() - t;
    assert!((dt - 0.1).abs() < 1e-6, "step advanced {dt} s");
    h.key_press(egui::Key::Space);
    h.step();
    assert!(h.state().running());
}

#[test]
fn crash_stops_the_run_and_restart_recovers() {
    // With the controller off the kite soon leaves the wind window.
    let mut app = KiteApp::new_with_hash("#controller.enabled=false");
    app.push_action(Action::Speed(Speed::Max));
    let mut h = harness(app);
    let mut frames = 0;
    while h.state().live().crashed().is_none() && frames < 400 {
        h.step();
        frames += 1;
    }
    let app = h.state();
    let c = app
        .live()
        .crashed()
        .expect("the uncontrolled kite crashes")
        .clone();
    assert!(!app.running());
    assert!(
        app.status_text().starts_with("Crashed at"),
        "{}",
        app.status_text()
    );
    let st = app.status_json();
    assert_eq!(st["crashed"]["reason"], c.reason_english().as_str());
    assert_eq!(
        st["crashed"]["what"],
        serde_json::to_value(c.reason).unwrap()
    );
    h.run();
    h.get_all_by_label("Restart run")
        .last()
        .expect("button")
        .click();
    h.run_steps(1);
    assert!(h.state().live().crashed().is_none());
    assert!(h.state().running());
}

/// Every non-ASCII character the app can show (its own strings, the core's parameter docs
/// and units, crash reasons) exists in egui's bundled fonts — otherwise it would draw a box.
#[test]
fn every_shown_character_has_a_glyph() {
    let sources = [
        include_str!("../../src/app/mod.rs"),
        include_str!("../../src/app/shell/mod.rs"),
        include_str!("../../src/app/shell/actions.rs"),
        include_str!("../../src/app/widgets/panels.rs"),
        include_str!("../../src/app/widgets/controls.rs"),
        include_str!("../../src/app/widgets/crash_help.rs"),
        include_str!("../../src/app/shell/shortcuts.rs"),
        include_str!("../../src/app/widgets/sliders.rs"),
        include_str!("../../src/app/tabs/explore/plots.rs"),
        include_str!("../../src/app/tabs/explore/runner.rs"),
        include_str!("../../src/app/tabs/explore/mod.rs"),
        include_str!("../../src/app/tabs/flight/mod.rs"),
        include_str!("../../src/app/shell/import_export.rs"),
        include_str!("../../src/app/shell/layout.rs"),
        include_str!("../../src/app/widgets/plots.rs"),
        include_str!("../../src/app/widgets/sphere.rs"),
        include_str!("../../src/app/engine/live.rs"),
        include_str!("../../src/app/shell/status.rs"),
        include_str!("../../src/app/tabs/reproduce/runner.rs"),
        include_str!("../../src/app/tabs/reproduce/mod.rs"),
        include_str!("../../src/app/widgets/summary.rs"),
        include_str!("../../src/sim/simulation.rs"),
    ];
    let mut text = String::new();
    for s in sources {
        for line in s.lines() {
            let t = line.trim_start();
            if !t.starts_with("//") {
                text.push_str(t);
            }
        }
    }
    for s in kiteloop::sim::keys::specs() {
        text.push_str(&kiteloop::app::widgets::sliders::displayable(s.doc));
        text.push_str(s.unit);
    }
    let missing = crate::common::missing_glyphs_in(
        &text,
        &[
            egui::FontId::proportional(12.0),
            egui::FontId::monospace(12.0),
        ],
    );
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}

#[test]
fn the_view_orbits_with_the_keyboard_and_resets() {
    let mut h = paused("");
    let cam0 = h.state().tab_of::<FlightView>().camera;
    h.get_by_label_contains("Flight sphere").click();
    h.run();
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    h.key_press(egui::Key::Plus);
    h.run();
    // Space still pauses/plays while the view has the focus.
    assert!(!h.state().running());
    h.key_press(egui::Key::Space);
    h.run_steps(1);
    assert!(h.state().running());
    h.state_mut().set_running(false);
    let cam = h.state().tab_of::<FlightView>().camera;
    assert_ne!(cam.yaw_deg, cam0.yaw_deg, "arrow orbits");
    assert!(cam.zoom > cam0.zoom, "plus zooms in");
    h.get_by_label("Reset view").click();
    h.run();
    assert_eq!(h.state().tab_of::<FlightView>().camera, cam0);
}

#[test]
fn number_keys_pick_the_speed_and_p_shows_the_study_tab() {
    let mut h = paused("");
    for (key, speed) in [
        (egui::Key::Num4, Speed::Max),
        (egui::Key::Num1, Speed::X1),
        (egui::Key::Num3, Speed::X100),
        (egui::Key::Num2, Speed::X10),
        (egui::Key::Num5, Speed::X0_5),
        (egui::Key::Num6, Speed::X0_25),
    ] {
        h.key_press(key);
        h.step();
        assert_eq!(h.state().speed(), speed, "{key:?}");
    }
    h.key_press(egui::Key::P);
    h.step();
    assert_eq!(h.state().status_json()["reproduce"]["state"], "idle");
    assert_eq!(h.state().status_json()["tab"], "reproduce");
}

#[test]
fn slow_motion_buttons_sit_beside_x1_and_step_says_how_much_it_advances() {
    let mut h = paused("");
    h.get_by_label("×0.25").click();
    h.run();
    assert_eq!(h.state().speed(), Speed::X0_25);
    assert_eq!(h.state().status_json()["speed"], "x0.25");
    h.get_by_label("×0.5").click();
    h.run();
    assert_eq!(h.state().speed(), Speed::X0_5);
    let tip = kiteloop::app::widgets::control_sets::step_tip(0.001);
    assert!(
        tip.contains("0.1 s of simulated time (100 steps of 1 ms)"),
        "{tip}"
    );
}

/// A value the model cannot use, typed into a control (here a time step that once crashed
/// the integrator), is refused with a warning naming the key, the value and the allowed range;
/// the run and its parameters are untouched.
#[test]
fn an_unusable_value_from_a_control_is_refused_with_its_key_and_range() {
    let mut h = paused("");
    let restarts = h.state().restarts();
    h.state_mut()
        .push_action(Action::Set("sim.dt_s", serde_json::json!(1e-320)));
    // The action applies at the end of a frame; the next frame shows its message.
    h.run_steps(2);
    assert_eq!(h.state().params(), &Params::default());
    assert_eq!(h.state().restarts(), restarts);
    // One label holds the key, the value and the range (ParamError's Display).
    h.get_by_label_contains(
        "Not applied: sim.dt_s = 1e-320: out of range; allowed [0.00001, 0.01] s",
    );
}

/// P on the Flight tab only shows the Reproduce tab: the eight runs start from its button
/// (before, P started them from anywhere and the flight stopped to wait for them).
#[test]
fn p_from_the_flight_tab_shows_the_study_without_starting_it() {
    let mut app = KiteApp::default();
    app.set_running(true);
    let mut h = harness(app);
    h.step();
    h.key_press(egui::Key::P);
    h.step();
    h.step();
    let st = h.state().status_json();
    assert_eq!(st["tab"], "reproduce");
    assert_eq!(st["reproduce"]["state"], "idle");
    assert!(h.state().running(), "P paused the flight");
    // The tab's button starts them; it has the keyboard focus, so Enter presses it.
    assert!(h.get_by_label_contains("Run the 8 cases").is_focused());
    h.key_press(egui::Key::Enter);
    h.step();
    assert_eq!(h.state().status_json()["reproduce"]["state"], "running");
}

/// Space on a focused button presses the button (as in any page) and does not pause.
#[test]
fn space_on_a_focused_button_presses_it_instead_of_pausing() {
    let mut h = paused("");
    h.get_by_label("Up-loops").focus();
    h.run();
    h.key_press(egui::Key::Space);
    h.run();
    assert_eq!(h.state().params().path.direction, Direction::Up);
    assert!(!h.state().running(), "Space paused/played instead");
}

/// `?` lists every shortcut of the one table the keys use; Escape closes the list.
#[test]
fn question_mark_lists_every_shortcut_and_escape_closes_it() {
    use kiteloop::app::shell::shortcuts::SHORTCUTS;
    let mut h = paused("");
    assert!(h.query_by_label("Keyboard shortcuts").is_none());
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::Questionmark);
    h.run();
    h.get_by_label("Keyboard shortcuts");
    for s in SHORTCUTS {
        assert!(
            h.query_by_label(s.keys).is_some(),
            "key {} not listed",
            s.keys
        );
        assert!(h.query_by_label(s.what).is_some(), "{} not listed", s.what);
    }
    h.key_press(egui::Key::Escape);
    h.run();
    assert!(h.query_by_label("Keyboard shortcuts").is_none());
    // The top bar's button opens it too.
    h.get_by_label("Keys ?").click();
    h.run();
    h.get_by_label("Keyboard shortcuts");
}

/// A drag of a slider across many frames restarts the run once, on release, with the
/// value where the pointer let go.
#[test]
fn a_slider_drag_restarts_the_run_once_on_release() {
    let mut h = paused("");
    let restarts = h.state().restarts();
    let r = h
        .get_by_role_and_label(egui::Role::Slider, "steering strength")
        .rect();
    let y = r.center().y;
    let x0 = r.left() + r.width() * 0.2;
    h.hover_at(egui::pos2(x0, y));
    h.run();
    h.drag_at(egui::pos2(x0, y));
    h.run();
    for k in 1..=8 {
        h.hover_at(egui::pos2(x0 + 6.0 * k as f32, y));
        h.run();
        assert_eq!(h.state().restarts(), restarts, "restarted mid-drag");
    }
    h.drop_at(egui::pos2(x0 + 48.0, y));
    h.run();
    let app = h.state();
    assert_eq!(app.restarts(), restarts + 1);
    assert_ne!(app.params().controller.kp, Params::default().controller.kp);
    assert_eq!(
        app.live().params().controller.kp,
        app.params().controller.kp
    );
}

/// A link's width of 110 (beyond the slider's 100) is shown as 110 and stays 110.
#[test]
fn a_value_beyond_the_slider_is_shown_as_it_is_and_kept() {
    let mut h = paused("#path.width_deg=110");
    h.run();
    let node = h.get_by_role_and_label(egui::Role::Slider, "size of the figure");
    assert_eq!(node.accesskit_node().numeric_value(), Some(110.0));
    // The number beside the slider says 110 too.
    assert!(
        h.query_all_by_role(egui::Role::SpinButton)
            .any(|n| n.accesskit_node().numeric_value() == Some(110.0)),
        "no number field shows 110"
    );
    assert_eq!(h.state().params().path.width_deg, 110.0);
    assert_eq!(h.state().permalink(), "path.width_deg=110.0");
}

/// The figure-size slider scales width and height together (one restart), keeping the shape.
#[test]
fn the_size_slider_keeps_the_figure_s_shape() {
    let mut h = paused("");
    let p0 = h.state().params().path.clone();
    let restarts = h.state().restarts();
    h.get_by_role_and_label(egui::Role::Slider, "size of the figure")
        .focus();
    h.run();
    h.key_press(egui::Key::ArrowRight);
    h.run();
    let p = h.state().params().path.clone();
    assert!(p.width_deg > p0.width_deg);
    let (r0, r) = (p0.height_deg / p0.width_deg, p.height_deg / p.width_deg);
    assert!((r - r0).abs() < 1e-9, "ratio {r0} -> {r}");
    assert_eq!(h.state().restarts(), restarts + 1);
}

/// The height above the horizon is 90° − the colatitude, both ways.
#[test]
fn the_height_above_the_horizon_is_the_colatitude_s_complement() {
    let mut h = paused("#path.centre_colatitude_deg=70");
    let node =
        h.get_by_role_and_label(egui::Role::Slider, "height of the figure above the horizon");
    assert_eq!(node.accesskit_node().numeric_value(), Some(20.0));
    node.focus();
    h.run();
    h.key_press(egui::Key::ArrowRight);
    h.run();
    let c = h.state().params().path.centre_colatitude_deg;
    assert!(
        c < 70.0,
        "higher above the horizon is a smaller colatitude: {c}"
    );
}

/// A figure too large for the autopilot: the crash names the cause and the button flies
/// the last settings that completed a loop.
#[test]
fn a_crash_is_explained_and_back_to_the_last_good_settings_flies_again() {
    let mut h = paused("#path.width_deg=50");
    // Fly a loop with width 50 (the live averaging starts after 20 s).
    h.state_mut().advance_live(40_000);
    h.run();
    assert!(h.state().live().run(0).avg.cycles() >= 1);
    h.state_mut()
        .push_action(Action::Set("path.width_deg", serde_json::json!(110.0)));
    h.run();
    h.state_mut().set_running(true);
    let mut n = 0;
    while h.state().live().crashed().is_none() && n < 60 {
        h.state_mut().advance_live(2_000);
        h.step();
        n += 1;
    }
    h.step();
    let st = h.state().status_json();
    assert_eq!(st["crashed"]["cause"], "too_large", "{}", st["crashed"]);
    assert!(h
        .query_by_label_contains("the figure is too large for this autopilot")
        .is_some());
    h.get_by_label("Back to the last settings that flew")
        .click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.params().path.width_deg, 50.0);
    assert!(app.live().crashed().is_none());
    assert!(app.running());
}

/// A teacher's link gives a whole class the same gusty wind: its gustiness and seed reach the
/// run, the status and both layers' controls.
#[test]
fn a_link_with_gusts_sets_the_wind_for_everyone() {
    let app = KiteApp::new_with_hash("wind.turbulence_intensity=0.1&wind.seed=7");
    assert!(app.warnings().is_empty(), "{:?}", app.warnings());
    let s = app.status_json();
    assert_eq!(s["wind"]["turbulence_intensity"], 0.1);
    assert_eq!(s["wind"]["seed"], 7);
    let c = app.a11y_content();
    let gusts = c
        .control("slider-wind.turbulence_intensity")
        .expect("the gusts slider");
    let seed = c.control("field-wind.seed").expect("the seed field");
    assert!(
        matches!(seed.kind, kiteloop::app::control::Kind::Number { value, .. } if value == 7.0)
    );
    match &gusts.kind {
        kiteloop::app::control::Kind::Range { value, max, .. } => {
            assert_eq!(
                (*value, *max),
                (0.1, kiteloop::sim::keys::SLIDER_TURBULENCE_INTENSITY)
            );
        }
        k => panic!("{k:?}"),
    }
    let bad = KiteApp::new_with_hash("wind.turbulence_intensity=0.5&wind.seed=-3");
    let w = bad.warnings().join(" | ");
    assert!(
        w.contains("wind.turbulence_intensity") && w.contains("wind.seed"),
        "{w}"
    );
    assert_eq!(
        bad.params().wind.turbulence_intensity,
        0.0,
        "the default is kept"
    );
}
