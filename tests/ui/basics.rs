//! UI tests of the egui app, headless with egui_kittest: the controls change the app's state
//! as expected.

use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use kiteloop::app::engine::live::Speed;
use kiteloop::app::{Action, KiteApp};
use kiteloop::sim::{Direction, Model, Params};

fn harness(app: KiteApp) -> Harness<'static, KiteApp> {
    Harness::builder()
        .with_size([1280.0, 720.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app)
}

/// A paused app, so that `harness.run()` settles (a running app repaints continuously).
fn paused(hash: &str) -> Harness<'static, KiteApp> {
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    let mut h = harness(app);
    h.run();
    h
}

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

#[test]
fn narrow_layout_has_a_controls_toggle() {
    let mut h = crate::common::paused_at("", [390.0, 844.0]);
    assert!(
        h.query_by_label("Up-loops").is_none(),
        "controls hidden on a phone"
    );
    h.get_by_label("Controls").click();
    h.run();
    h.get_by_label("Up-loops").click();
    h.run();
    assert_eq!(h.state().params().path.direction, Direction::Up);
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
    let cam0 = h.state().camera();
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
    let cam = h.state().camera();
    assert_ne!(cam.yaw_deg, cam0.yaw_deg, "arrow orbits");
    assert!(cam.zoom > cam0.zoom, "plus zooms in");
    h.get_by_label("Reset view").click();
    h.run();
    assert_eq!(h.state().camera(), cam0);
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
    assert_eq!(h.state().status_json()["study"]["state"], "idle");
    assert_eq!(h.state().status_json()["tab"], "study");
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
    let tip = kiteloop::app::widgets::controls::step_tip(0.001);
    assert!(
        tip.contains("0.1 s of simulated time (100 steps of 1 ms)"),
        "{tip}"
    );
}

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
    h.state_mut().push_action(Action::SetCompareBaselines(true));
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

/// The Explore tab from a link: the sweep starts at once (stepped on the page: no workers
/// natively), its rows show in the table and the status as each run finishes, the progress
/// grows, and every row equals the core's `run_point` for the same point bit for bit.
#[test]
fn a_sweep_link_runs_and_its_rows_appear_as_they_finish() {
    use kiteloop::sim::sweep::{self, SweepRow};
    // Runs of 300 s (3·10⁵ steps each): the harness's first frames, which step for ~0.1 s,
    // cannot finish the sweep, so partly done states are seen on any machine up to several
    // times faster than this one (at 60 s they sometimes were not).
    let hash = "#view=explore&vary=path.width_deg:30:50:3&directions=down,up\
                &sim.duration_s=300&sim.discard_s=20";
    let app = KiteApp::new_with_hash(hash);
    assert!(app.warnings().is_empty(), "{:?}", app.warnings());
    assert_eq!(app.tab(), "explore");
    let st = app.status_json();
    assert_eq!(st["explore"]["state"], "running");
    assert_eq!(st["explore"]["rows"].as_array().unwrap().len(), 0);
    // Few frames at build (the harness settles for up to max_steps): the sweep must still run.
    let mut h = Harness::builder()
        .with_size([1280.0, 720.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    let mut seen_partial = false;
    let mut last_progress = 0.0;
    for _ in 0..400 {
        h.step();
        let st = h.state().status_json();
        let ex = &st["explore"];
        let progress = ex["progress"].as_f64().unwrap();
        assert!(
            progress >= last_progress,
            "progress fell: {last_progress} -> {progress}"
        );
        last_progress = progress;
        let n = ex["rows"].as_array().unwrap().len();
        if ex["state"] == "running" && (1..6).contains(&n) {
            // This frame drew the rows known so far (the sweep advances before drawing).
            seen_partial = true;
            assert!(h.query_by_label(&format!("Rows ({n} of 6)")).is_some());
            let first = &ex["rows"][0];
            let mean = format!("{:.3}", first["mean_traction_n"].as_f64().unwrap() / 1e3);
            assert!(
                h.query_by_label(&mean).is_some(),
                "row 0's mean {mean} not shown"
            );
            assert!(h
                .query_by_label_contains(&format!("{n} of 6 runs done on the page"))
                .is_some());
        }
        if ex["state"] == "done" {
            break;
        }
    }
    assert!(seen_partial, "never saw a partly done sweep");
    h.step();
    let app = h.state();
    let st = app.status_json();
    assert_eq!(st["explore"]["state"], "done");
    assert_eq!(st["explore"]["progress"], 1.0);
    let rows: Vec<SweepRow> = serde_json::from_value(st["explore"]["rows"].clone()).unwrap();
    assert_eq!(rows.len(), 6);
    // The same rows as the core (and so `kiteloop sweep`) computes.
    let run = app.explore_view().run.as_ref().unwrap();
    let keys = run.spec.keys();
    let points = run.spec.points(&run.base).unwrap();
    for (row, point) in rows.iter().zip(&points) {
        assert_eq!(row, &sweep::run_point(point, &keys), "row {}", row.index);
        assert!(
            row.usable(),
            "row {} crashed: {:?}",
            row.index,
            row.crash_reason
        );
    }
    assert_eq!(
        (rows[0].direction.as_str(), rows[1].direction.as_str()),
        ("down", "up")
    );
    assert_eq!(rows[4].values["path.width_deg"], 50.0);
    // The best point is named, and "Fly this" flies it on the Flight tab.
    let best = sweep::best(&rows, sweep::Metric::Mean).unwrap().clone();
    assert!(h
        .query_by_label_contains("Best: figure width (side to side) = ")
        .is_some());
    h.get_by_label("Fly this").click();
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.tab(), "flight");
    assert_eq!(app.params().path.width_deg, best.values["path.width_deg"]);
    assert_eq!(app.params().path.direction.as_str(), best.direction);
    // The rest as the user had them (the link's run length), not the sweep's.
    assert_eq!(app.params().sim.duration_s, 300.0);
}

#[test]
fn a_malformed_vary_link_is_named_in_the_warnings_and_starts_no_sweep() {
    for (hash, names) in [
        (
            "#view=explore&vary=path.width_deg:30:50:1",
            "N = 1 points; allowed 2 to 200",
        ),
        (
            "#vary=path.widht_deg:30:50:3",
            "did you mean path.width_deg?",
        ),
        (
            "#view=explore&vary=path.width_deg:30:500:3",
            "path.width_deg = 500 (the sweep's last value): out of range; allowed (0, 120] deg",
        ),
        (
            "#view=explore&vary=path.width_deg:30:50:3&directions=sideways",
            "\"sideways\"",
        ),
    ] {
        let app = KiteApp::new_with_hash(hash);
        let w = app.warnings().join("\n");
        assert!(
            w.contains(names) && w.contains("no sweep started"),
            "{hash}: {w}"
        );
        assert_eq!(app.status_json()["explore"]["state"], "idle", "{hash}");
    }
}

#[test]
fn key_e_opens_explore_where_a_preset_runs_and_cancel_stops_it() {
    let mut h = paused("");
    h.key_press(egui::Key::E);
    h.run();
    assert_eq!(h.state().tab(), "explore");
    // No sweep yet: the link names the tab only.
    assert_eq!(h.state().permalink(), "view=explore");
    h.get_by_label("Figure size").click();
    h.run_steps(2);
    let st = h.state().status_json();
    assert_eq!(st["explore"]["state"], "running");
    let run = h.state().explore_view().run.as_ref().unwrap();
    assert_eq!(run.counts().1, 9 * 5 * 2);
    assert_eq!(
        run.base.sim.duration_s,
        kiteloop::sim::sweep::QUICK_DURATION_S
    );
    let link = h.state().permalink().to_string();
    assert!(
        link.starts_with("view=explore&vary=path.width_deg:20:60:9&vary=path.height_deg:5:25:5"),
        "{link}"
    );
    // The link runs the same sweep again.
    let again = KiteApp::new_with_hash(&link);
    assert_eq!(again.explore_view().run.as_ref().unwrap().spec, run.spec);
    h.get_all_by_label("Cancel").next().unwrap().click();
    h.run_steps(2);
    assert_eq!(h.state().status_json()["explore"]["state"], "cancelled");
    // A two-key sweep draws a heat map, with its choice of direction.
    assert!(h.query_by_label("heat map of").is_some());
    assert!(
        h.query_all_by_label("up-loops").count() >= 2,
        "form and heat map"
    );
}

#[test]
fn on_a_phone_the_explore_form_is_behind_the_controls_toggle() {
    let mut app = KiteApp::new_with_hash("#view=explore");
    app.set_running(false);
    let mut h = Harness::builder()
        .with_size([390.0, 844.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    h.run();
    assert_eq!(h.state().tab(), "explore");
    assert!(
        h.query_by_label("Controller gains").is_none(),
        "form hidden on a phone"
    );
    h.get_by_label("Controls").click();
    h.run();
    h.get_by_label("Controller gains").click();
    h.run_steps(2);
    let run = h.state().explore_view().run.as_ref().unwrap();
    assert_eq!(run.counts().1, 5 * 4 * 2);
    assert_eq!(run.spec.keys(), ["controller.kp", "controller.kd"]);
    assert_eq!(h.state().status_json()["explore"]["state"], "running");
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
    assert_eq!(st["tab"], "study");
    assert_eq!(st["study"]["state"], "idle");
    assert!(h.state().running(), "P paused the flight");
    // The tab's button starts them; it has the keyboard focus, so Enter presses it.
    assert!(h.get_by_label_contains("Run the 8 cases").is_focused());
    h.key_press(egui::Key::Enter);
    h.step();
    assert_eq!(h.state().status_json()["study"]["state"], "running");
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

/// Projector mode draws the smallest text at least 18 px on a 1920×1080 screen, where it is
/// on from the start (a screen 1600 px wide or more, which the status bar says); "Large
/// text" turns it off. On a
/// 1280×720 screen it starts off.
#[test]
fn projector_mode_makes_the_smallest_text_18_px() {
    let text_px = |size: [f32; 2], click: bool| {
        let mut app = KiteApp::default();
        app.set_running(false);
        let mut h = Harness::builder()
            .with_size(size)
            .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
        h.run();
        if click {
            h.get_by_label("Large text").click();
            h.run();
        }
        let s = h.state().status_json();
        let note = h
            .query_by_label_contains("Large text is on for this wide screen")
            .is_some();
        (
            s["text_px_min"].as_f64().unwrap(),
            s["projector"].as_bool().unwrap(),
            note,
        )
    };
    let (big, on, note) = text_px([1920.0, 1080.0], false);
    assert!(
        on && big >= 18.0,
        "1920×1080 at the start: {big} px, projector {on}"
    );
    assert!(
        note,
        "the status bar says why the text is large, and how to undo it"
    );
    let (normal, on, _) = text_px([1920.0, 1080.0], true);
    assert!(
        !on && (12.0..big).contains(&normal),
        "after the click: {normal} px, {on}"
    );
    let (small, on, note) = text_px([1280.0, 720.0], false);
    assert!(
        !on && (12.0..18.0).contains(&small) && !note,
        "1280×720: {small} px, {on}, note {note}"
    );
}

/// On a phone the shortcuts list fits the screen's width.
#[test]
fn the_shortcuts_list_fits_a_phone() {
    let mut h = crate::common::paused_at("", [390.0, 844.0]);
    h.key_press(egui::Key::Questionmark);
    h.run();
    for s in kiteloop::app::shell::shortcuts::SHORTCUTS {
        let r = h.get_by_label(s.what).rect();
        assert!(r.left() >= 0.0 && r.right() <= 390.0, "{} at {r:?}", s.what);
    }
}

/// On a phone the speeds are one menu and Reset All sits in "More", so that the time controls
/// keep to one line of the top bar (seven buttons took a line of their own, French's "Tout
/// réinitialiser" another); choosing from the menu sets the speed.
#[test]
fn on_a_phone_the_speeds_are_a_menu_beside_the_other_time_controls() {
    let mut h = crate::common::paused_at("", [390.0, 844.0]);
    assert!(h.query_by_label("×10").is_none(), "no row of speed buttons");
    let step = h.get_by_label("Step").rect();
    let restart = h.get_by_label("Restart run").rect();
    assert!(
        restart.top() < step.bottom(),
        "Restart on the Step line: {step:?} {restart:?}"
    );
    assert!(h.query_by_label("Reset All").is_none());
    h.get_by_label("More").click();
    h.run();
    assert!(h.query_by_label("Reset All").is_some(), "in the More menu");
    h.key_press(egui::Key::Escape);
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "speed")
        .click();
    h.run();
    h.get_by_label("×10").click();
    h.run();
    assert_eq!(h.state().speed(), Speed::X10);
}
