//! The Flight tab, in both languages: its view's switches and the plots' choices answer the
//! same presses from either layer (egui's widget or the text layer's button); the direction,
//! the model, the sliders (a drag restarts once, a value beyond the slider is kept, the
//! size keeps the shape), the keyboard's orbit of the view, a crash and its card; and its
//! controls, labels and crash card in French.

use crate::common::{
    both, both_s, french, french_after, french_not_english, harness, paused, paused_at, shown,
    shown_exactly,
};
use egui_kittest::kittest::{NodeT, Queryable};
use kiteloop::app::engine::live::Speed;
use kiteloop::app::i18n::common::Common;
use kiteloop::app::i18n::controls::{capitalised, Ctl};
use kiteloop::app::i18n::crash::crash_explanation_in;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::params::param_text_in;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::flight::{FlightView, KEY};
use kiteloop::app::{i18n, Action, KiteApp};
use kiteloop::sim::{crash_cause, Direction, Model, Params};

/// Press the text layer's control `id` as a screen reader would.
fn press(app: &mut KiteApp, id: &str) {
    let c = app.a11y_content();
    let control = c
        .control(id)
        .unwrap_or_else(|| panic!("no {id}: {:?}", c.control_ids()));
    let a = control.action(None, app.params()).expect("an action");
    app.push_action(a);
    app.apply_actions(&egui::Context::default());
}

#[test]
fn the_view_s_switches_and_the_plot_choices_answer_the_text_layer() {
    let mut app = KiteApp::default();
    assert!(!app.tab_of::<FlightView>().show_forces);
    press(&mut app, &format!("{KEY}-forces"));
    assert!(
        app.tab_of::<FlightView>().show_forces,
        "the force arrows from the text layer"
    );
    press(&mut app, &format!("{KEY}-forces"));
    assert!(!app.tab_of::<FlightView>().show_forces, "and off again");
    press(&mut app, &format!("{KEY}-theory"));
    assert!(app.tab_of::<FlightView>().plots.theory);
    press(&mut app, &format!("{KEY}-second-2"));
    let c = app.a11y_content();
    let roll = c.control(&format!("{KEY}-second-2")).unwrap();
    assert!(roll.pressed(), "the second plot's choice shows pressed");
    assert!(!c.control(&format!("{KEY}-second-0")).unwrap().pressed());
}

#[test]
fn the_force_arrows_switch_is_one_control_drawn_on_the_view_and_in_french() {
    for lang in Lang::ALL {
        let mut h = paused_at("", [1280.0, 720.0]);
        h.state_mut().push_action(Action::SetLang(lang));
        h.run();
        h.run();
        let name = Fl::Forces.text_in(lang);
        assert!(shown(&h, name), "{name:?} on the view ({lang:?})");
        h.get_by_label(name).click();
        h.run();
        assert!(
            h.state().tab_of::<FlightView>().show_forces,
            "the view's switch ({lang:?})"
        );
        let c = h.state().a11y_content();
        let twin = c.control(&format!("{KEY}-forces")).unwrap();
        assert_eq!(twin.label, name, "one name in both layers");
        assert!(twin.pressed());
    }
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

/// The messages of the controls and bars always drawn on a paused Flight tab (wide screen,
/// dark theme, sections as they open).
const ALWAYS: [Ctl; 22] = [
    Ctl::Play,
    Ctl::Step,
    Ctl::Speed,
    Ctl::Restart,
    Ctl::ResetAll,
    Ctl::FigureEight,
    Ctl::Shape,
    Ctl::Autopilot,
    Ctl::WindShip,
    Ctl::View,
    Ctl::Advanced,
    Ctl::Flight,
    Ctl::Presets,
    Ctl::SizeLabel,
    Ctl::TabFlight,
    Ctl::TabCompareWide,
    Ctl::TabExplore,
    Ctl::TabReproduceWide,
    Ctl::LightTheme,
    Ctl::LargeText,
    Ctl::KeysButton,
    Ctl::Dismiss,
];

#[test]
fn the_flight_controls_are_in_french() {
    // A bad link parameter shows the warnings banner (and its Dismiss button).
    let h = french("#bogus.key=1");
    assert_eq!(h.state().status_json()["lang"], "fr");
    for m in ALWAYS {
        let (en, fr) = (m.text_in(Lang::En), m.text_in(Lang::Fr));
        assert!(shown_exactly(&h, fr), "{m:?}: {fr:?} not shown");
        if en != fr {
            assert!(!shown_exactly(&h, en), "{m:?}: English {en:?} still shown");
        }
    }
    assert!(shown(&h, Ctl::Warning.text_in(Lang::Fr)));
    assert!(!shown(&h, Ctl::Warning.text_in(Lang::En)));
    // The direction buttons: the common names, capitalised.
    h.get_by_label("Boucles descendantes");
    h.get_by_label("Boucles montantes");
    for d in [Common::DirDown, Common::DirUp] {
        assert!(
            !shown_exactly(&h, &capitalised(d.text_in(Lang::En))),
            "{d:?}"
        );
    }
    // The model buttons.
    h.get_by_label("Le modèle de l'article (avec pénalité de lacet)");
    h.get_by_label("Houska–Diehl (sans)");
    assert!(!shown(&h, "with yaw penalty") && !shown(&h, "(without)"));
    // The labels of the choices and the sliders are the keys' words of params.rs.
    for key in ["path.direction", "model"] {
        let fr = param_text_in(Lang::Fr, key).unwrap().name;
        assert!(shown_exactly(&h, fr), "{key}: {fr:?}");
        let en = param_text_in(Lang::En, key).unwrap().name;
        assert!(!shown_exactly(&h, en), "{key}: {en:?}");
    }
    for key in [
        "path.offset_azimuth_deg",
        "path.centre_colatitude_deg",
        "controller.kp",
        "controller.tr_s",
        "wind.speed_ref_m_s",
        "ship.speed_m_s",
    ] {
        let fr = param_text_in(Lang::Fr, key).unwrap().name;
        h.get_by_role_and_label(egui::Role::Slider, fr);
        let en = param_text_in(Lang::En, key).unwrap().name;
        assert!(
            h.query_by_role_and_label(egui::Role::Slider, en).is_none(),
            "{key}: {en:?}"
        );
    }
    h.get_by_role_and_label(egui::Role::Slider, "taille de la figure");
    // The presets.
    h.get_by_label("centrée · descendantes");
    h.get_by_label("décentrée · montantes");
    assert!(!shown_exactly(&h, "centred · down"));
    // The tracking readout: measured once the discarded start has passed.
    assert!(shown(
        &h,
        "suivi\u{a0}: mesuré une fois les 20 premières secondes écoulées"
    ));
    assert!(!shown(&h, "tracking:"));
    // The status bar's rates.
    assert!(shown(&h, "vitesse ×1 · "));
    i18n::set_lang(Lang::En);
}

#[test]
fn a_crash_is_explained_in_french() {
    let mut h = french("#path.width_deg=110");
    h.state_mut().set_running(true);
    let mut n = 0;
    while h.state().live().crashed().is_none() && n < 100 {
        h.state_mut().advance_live(2_000);
        h.step();
        n += 1;
    }
    h.step();
    let c = h
        .state()
        .live()
        .crashed()
        .expect("a 110° figure crashes")
        .clone();
    let cause = crash_cause(h.state().live().params(), &c);
    let fr = crash_explanation_in(Lang::Fr, cause, &c);
    let en = crash_explanation_in(Lang::En, cause, &c);
    assert!(
        fr.what.starts_with("Le cerf-volant s'est écrasé à "),
        "{}",
        fr.what
    );
    assert!(fr.what.contains(','), "a decimal comma: {}", fr.what);
    for text in [&fr.what, &fr.why, &fr.try_this] {
        assert!(shown_exactly(&h, text), "{text:?} not shown");
    }
    assert!(fr.why.starts_with("Cause probable\u{a0}: "), "{}", fr.why);
    for text in [&en.why, &en.try_this] {
        assert!(!shown(&h, text), "English {text:?} still shown");
    }
    // The core's reason, in French, in its sentence.
    let did = i18n::fill(Ctl::KiteDid.text_in(Lang::Fr), &[("reason", &fr.reason)]);
    assert!(shown_exactly(&h, &did), "{did:?}");
    let en = c.reason_english();
    assert_ne!(fr.reason, en, "the reason «{en}» has no French");
    h.get_by_label(Ctl::BackToGood.text_in(Lang::Fr));
    assert!(h
        .query_by_label(Ctl::BackToGood.text_in(Lang::En))
        .is_none());
    i18n::set_lang(Lang::En);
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

/// A ship at 5 m/s with the wind from astern leaves 2 m/s of apparent wind. The
/// card names that cause, in both languages, and no readout shows the blown-up last step:
/// the pull now is the last sample's that flew.
#[test]
fn a_ship_running_with_the_wind_crashes_for_want_of_apparent_wind() {
    use crate::common::{crashed_in, last_flown};
    for lang in Lang::ALL {
        let h = crashed_in("#ship.speed_m_s=5", lang);
        let st = h.state().status_json();
        assert_eq!(st["crashed"]["cause"], "too_little_apparent_wind", "{st}");
        let c = h.state().live().crashed().unwrap().clone();
        let cause = crash_cause(h.state().live().params(), &c);
        let text = crash_explanation_in(lang, cause, &c);
        assert!(
            shown_exactly(&h, &text.why),
            "{lang:?}: {:?} not shown",
            text.why
        );
        let apparent = if lang == Lang::En {
            "too little apparent wind"
        } else {
            "pas assez de vent apparent"
        };
        assert!(text.why.contains(apparent), "{}", text.why);
        // 7 m/s at 40 m is about 6.9 m/s at the figure's 35 m: 1.9 m/s over the ship.
        assert!(
            text.why.contains(&i18n::num_in(lang, 1.9, 1)),
            "{}",
            text.why
        );
        let lost = if lang == Lang::En {
            "lost the figure"
        } else {
            "a perdu la figure"
        };
        assert!(!shown(&h, lost), "{lang:?}: still blames the autopilot");
        let last = last_flown(&h);
        assert!(last.traction_n.abs() < 20e3, "{}", last.traction_n);
        let mean = Fl::NoValue.text_in(lang);
        let pull = i18n::fill(
            Fl::PullForward.text_in(lang),
            &[("now", &i18n::kn(last.forward_n)), ("mean", &mean)],
        );
        assert!(shown_exactly(&h, &pull), "{lang:?}: {pull:?} not shown");
        // The longer cause still leaves the card's way out on screen.
        let back = h.get_by_label(Ctl::BackToGood.text_in(lang)).rect();
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 720.0));
        assert!(screen.contains_rect(back), "{lang:?}: {back:?}");
        let read = h.state().a11y_content();
        let traction = read.readouts.iter().find(|r| r.id == "traction").unwrap();
        assert_eq!(traction.value, i18n::kn(last.traction_n));
    }
    i18n::set_lang(Lang::En);
}
