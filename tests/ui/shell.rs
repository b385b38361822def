//! The shell, in both languages: the app's defaults, links and Reset All, the time controls
//! and the number keys, the tab keys, Space on a focused button, the shortcuts list (`?`,
//! and its French), refused values and French number fields with a decimal comma.

use crate::common::{french, harness, paused, shown_exactly};
use egui_kittest::kittest::{NodeT, Queryable};
use kiteloop::app::engine::live::Speed;
use kiteloop::app::i18n::controls::Ctl;
use kiteloop::app::i18n::Lang;
use kiteloop::app::shell::shortcuts::SHORTCUTS;
use kiteloop::app::{i18n, Action, KiteApp};
use kiteloop::sim::{Direction, Params};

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
    assert!(
        h.state().live().output().time_s > 0.0,
        "time did not advance"
    );
    assert!(h.state().status_json()["frames"].as_u64().unwrap() >= 5);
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
    assert!(
        app.live().output().time_s < 1.0,
        "restarted: t = {}",
        app.live().output().time_s
    );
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
    let t = h.state().live().output().time_s;
    h.run();
    assert_eq!(h.state().live().output().time_s, t, "paused time moved");
    h.get_by_label("Step").click();
    h.run();
    let dt = h.state().live().output().time_s - t;
    assert!((dt - 0.1).abs() < 1e-6, "step advanced {dt} s");
    h.key_press(egui::Key::Space);
    h.step();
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

#[test]
fn french_number_fields_have_a_decimal_comma() {
    let mut h = french("#controller.tr_s=0.25");
    // The slider's own field.
    let fields: Vec<String> = h
        .query_all_by_role(egui::Role::SpinButton)
        .filter_map(|n| n.accesskit_node().value())
        .collect();
    assert!(fields.iter().any(|v| v == "0,25 s"), "{fields:?}");
    // The "every parameter" section's fields.
    h.get_by_label(Ctl::Advanced.text_in(Lang::Fr)).click();
    for _ in 0..3 {
        h.step();
    }
    let fields: Vec<String> = h
        .query_all_by_role(egui::Role::SpinButton)
        .filter_map(|n| n.accesskit_node().value())
        .collect();
    let decimal = |v: &String, sep: char| {
        let c: Vec<char> = v.chars().collect();
        c.windows(3)
            .any(|w| w[0].is_ascii_digit() && w[1] == sep && w[2].is_ascii_digit())
    };
    assert!(fields.iter().any(|v| decimal(v, ',')), "{fields:?}");
    assert!(!fields.iter().any(|v| decimal(v, '.')), "{fields:?}");
    assert!(!shown_exactly(&h, "default"));
    i18n::set_lang(Lang::En);
}

#[test]
fn the_shortcuts_list_is_in_french() {
    let mut h = french("");
    h.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::Questionmark);
    for _ in 0..3 {
        h.step();
    }
    h.get_by_label(Ctl::Shortcuts.text_in(Lang::Fr));
    assert!(h.query_by_label(Ctl::Shortcuts.text_in(Lang::En)).is_none());
    assert!(shown_exactly(&h, Ctl::ClickFirst.text_in(Lang::Fr)));
    for s in SHORTCUTS {
        let fr = s.says.text_in(Lang::Fr);
        assert!(shown_exactly(&h, fr), "{fr:?} not listed");
        assert!(
            !shown_exactly(&h, s.what),
            "English {:?} still listed",
            s.what
        );
        let keys = s.named.map_or(s.keys, |n| n.text_in(Lang::Fr));
        assert!(shown_exactly(&h, keys), "key {keys:?} not listed");
    }
    h.get_by_label("Espace");
    h.get_by_label("Échap");
    i18n::set_lang(Lang::En);
}

/// A link's warnings name each parameter as the controls panel does, in the page's
/// language, the dotted key only in the tooltip (the banner) or after the name (the text
/// layer); the core's value and allowed range stay.
#[test]
fn link_warnings_name_parameters_plainly_with_the_key_kept() {
    use kiteloop::app::i18n::params::param_text_in;
    let hash = "#view=explore&vary=path.width_deg:30:150:3&wind.speed_ref_m_s=99";
    for lang in Lang::ALL {
        let mut app = KiteApp::new_with_hash(hash);
        app.set_running(false);
        app.push_action(Action::SetLang(lang));
        let mut h = harness(app);
        h.run();
        assert_eq!(h.state().warnings().len(), 2, "{:?}", h.state().warnings());
        let mut bullets: Vec<String> = crate::common::texts(&h)
            .into_iter()
            .filter(|l| l.starts_with("• "))
            .collect();
        // A label with a tooltip is named twice in the tree.
        bullets.sort();
        bullets.dedup();
        assert_eq!(bullets.len(), 2, "{lang:?}: {bullets:?}");
        for (key, value) in [("path.width_deg", "150"), ("wind.speed_ref_m_s", "99.0")] {
            let name = param_text_in(lang, key).unwrap().name;
            let line = bullets
                .iter()
                .find(|b| b.contains(name))
                .unwrap_or_else(|| panic!("{lang:?}: {name} not in {bullets:?}"));
            assert!(line.starts_with(&format!("• {name} = {value}")), "{line}");
            assert!(!line.contains(key), "{lang:?}: the key shows: {line}");
            let read = h.state().a11y_content();
            let read = read.readouts.iter().find(|r| r.id == "warnings").unwrap();
            assert!(
                read.value.contains(&format!("{name} ({key}) = {value}")),
                "{lang:?}: {}",
                read.value
            );
        }
        // The allowed range is still there.
        assert!(bullets.iter().any(|b| b.contains("allowed (0, 120] deg")));
    }
    i18n::set_lang(Lang::En);
}

/// With no theme chosen (no `?theme=`, none remembered) the page follows the system's light
/// or dark setting, and keeps to it as it changes; the theme switch's choice then wins.
#[test]
fn the_theme_follows_the_system_until_one_is_chosen() {
    let mut h = paused("");
    assert_eq!(
        h.state().status_json()["theme"],
        "dark",
        "no system theme: dark"
    );
    for (system, shown) in [(egui::Theme::Light, "light"), (egui::Theme::Dark, "dark")] {
        h.input_mut().system_theme = Some(system);
        h.run();
        assert_eq!(h.state().status_json()["theme"], shown, "{system:?}");
        assert_eq!(h.ctx.theme(), system);
    }
    h.state_mut().push_action(Action::SetDark(true));
    h.input_mut().system_theme = Some(egui::Theme::Light);
    h.run();
    assert_eq!(
        h.state().status_json()["theme"],
        "dark",
        "the switch's choice"
    );
}
