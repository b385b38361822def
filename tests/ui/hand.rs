//! The Flight tab's "Fly it yourself", in both languages: the switch on the view and its
//! twin in the text layer, the arrows flying loops under a scripted key sequence, the text
//! layer's presses, a focused slider keeping its arrows, the link's `steering=manual`, and
//! a crash by hand named on the crash card.

use crate::common::{paused_at, shown};
use egui::Key;
use egui_kittest::kittest::{by, Queryable};
use egui_kittest::Harness;
use kiteloop::app::i18n::crash::Cr;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::flight::{FlightView, KEY};
use kiteloop::app::{Action, KiteApp};
use kiteloop::sim::physics::{local_triad, wrap_angle};
use kiteloop::sim::Steering;

/// The app of `hash` in `lang`, paused (the tests step the run themselves), at 1280×720.
fn app(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    let mut h = paused_at(hash, [1280.0, 720.0]);
    h.state_mut().push_action(Action::SetLang(lang));
    h.run();
    h.run();
    h
}

fn steering(h: &Harness<'static, KiteApp>) -> String {
    h.state().status_json()["steering"]
        .as_str()
        .unwrap()
        .to_string()
}

/// Press the text layer's control `id` as a screen reader would: the press is applied at
/// the end of a frame, and the next frame sends the hand's input to the run (the page draws
/// it at once while the run plays, within half a second while paused).
fn press(h: &mut Harness<'static, KiteApp>, id: &str) {
    let c = h.state().a11y_content();
    let control = c
        .control(id)
        .unwrap_or_else(|| panic!("no {id}: {:?}", c.control_ids()));
    let a = control.action(None, h.state().params()).expect("an action");
    h.state_mut().push_action(a);
    h.run();
    h.step();
}

/// The flight direction's net turns over the samples after `from_s`, clockwise as seen from
/// the ship positive (γ = atan2(v·e_Φ, v·e_Θ), eq. 12's), and the last sample's time.
fn turns_since(h: &Harness<'static, KiteApp>, from_s: f64, last: &mut Option<f64>) -> f64 {
    let mut net = 0.0;
    for o in h.state().live().run(0).series.outputs.iter() {
        if o.time_s <= from_s {
            continue;
        }
        let [_, ep, et] = local_triad(o.theta_rad, o.phi_rad);
        let g = o.velocity.dot(ep).atan2(o.velocity.dot(et));
        if let Some(g0) = *last {
            net -= wrap_angle(g - g0);
        }
        *last = Some(g);
    }
    net / std::f64::consts::TAU
}

#[test]
fn the_switch_is_one_control_on_the_view_and_in_the_text_layer_in_both_languages() {
    for lang in Lang::ALL {
        let mut h = app("", lang);
        let name = Fl::FlyYourself.text_in(lang);
        assert!(shown(&h, name), "{name:?} on the view ({lang:?})");
        assert_eq!(steering(&h), "autopilot");
        let c = h.state().a11y_content();
        assert_eq!(c.control(&format!("{KEY}-steer")).unwrap().label, name);
        assert!(
            c.control(&format!("{KEY}-steer-left")).is_none(),
            "no steering yet"
        );
        h.get_by_label(name).click();
        h.run();
        assert!(h.state().tab_of::<FlightView>().hand.on, "{lang:?}");
        assert_eq!(steering(&h), "manual", "{lang:?}");
        let c = h.state().a11y_content();
        assert!(c.control(&format!("{KEY}-steer")).unwrap().pressed());
        for (id, m) in [
            ("steer-left", Fl::SteerLeft),
            ("steer-right", Fl::SteerRight),
        ] {
            let b = c.control(&format!("{KEY}-{id}")).unwrap();
            assert_eq!(b.label, m.text_in(lang));
        }
        // And back to the autopilot from the text layer.
        press(&mut h, &format!("{KEY}-steer"));
        assert_eq!(steering(&h), "autopilot", "{lang:?}");
    }
}

#[test]
fn manual_steering_flies_loops_under_a_scripted_key_sequence() {
    let mut h = app("", Lang::En);
    h.get_by_label(Fl::FlyYourself.text_in(Lang::En)).click();
    h.run();
    assert_eq!(steering(&h), "manual");
    // A hand's rhythm (the core's `steering` test flies it for a minute): right 0.4 s, then
    // right 1 s, let go 1.5 s, left 2 s, let go 1.5 s, right 1 s, over and over: 35.4 s.
    let beat = [
        (Some(Key::ArrowRight), 1.0),
        (None, 1.5),
        (Some(Key::ArrowLeft), 2.0),
        (None, 1.5),
        (Some(Key::ArrowRight), 1.0),
    ];
    let mut script = vec![(Some(Key::ArrowRight), 0.4)];
    (0..5).for_each(|_| script.extend_from_slice(&beat));
    let (mut last, mut turns, mut t) = (None, 0.0, 0.0);
    for (key, seconds) in script {
        if let Some(k) = key {
            h.key_down(k);
        }
        h.step();
        let want = key.map_or(0.0, |k| if k == Key::ArrowRight { 1.0 } else { -1.0 });
        assert_eq!(
            h.state().live().steering(),
            Steering::manual(want),
            "{key:?}"
        );
        h.state_mut()
            .advance_live((seconds * 1000.0_f64).round() as u64);
        if let Some(k) = key {
            h.key_up(k);
        }
        h.step();
        turns += turns_since(&h, t, &mut last);
        t = h.state().live().output().time_s;
        assert!(h.state().live().crashed().is_none(), "crashed by {t} s");
    }
    assert!(t > 35.0, "{t} s flown");
    assert!(turns > 2.0, "{turns} clockwise loops");
    assert_eq!(steering(&h), "manual");
    assert!(h.state().status_json()["crashed"].is_null());
}

#[test]
fn each_text_layer_press_steers_for_a_quarter_second() {
    let mut h = app("", Lang::Fr);
    press(&mut h, &format!("{KEY}-steer"));
    press(&mut h, &format!("{KEY}-steer-right"));
    press(&mut h, &format!("{KEY}-steer-right"));
    // The second press restarted the first's quarter second: 0.25 s at 0.4 rad/s.
    h.state_mut().advance_live(1000);
    let roll = h.state().live().output().roll_rad;
    assert!((roll - 0.1).abs() < 1e-9, "{roll}");
    // What a screen reader hears of it (0.1 rad is 6°).
    h.step();
    let c = h.state().a11y_content();
    let said = Fl::HandRollRight.text_in(Lang::Fr).replace("{roll}", "6");
    assert!(
        c.readouts.iter().any(|r| r.value == said),
        "{said:?} not among {:?}",
        c.readouts
    );
    press(&mut h, &format!("{KEY}-steer-left"));
    h.state_mut().advance_live(300);
    press(&mut h, &format!("{KEY}-steer-left"));
    h.state_mut().advance_live(1000);
    let roll = h.state().live().output().roll_rad;
    assert!((roll + 0.1).abs() < 1e-9, "two presses left: {roll}");
}

#[test]
fn a_focused_slider_keeps_its_arrows() {
    let mut h = app("", Lang::En);
    press(&mut h, &format!("{KEY}-steer"));
    let slider = h
        .query_all(by().role(egui::accesskit::Role::Slider))
        .next()
        .expect("a slider in the controls");
    slider.focus();
    h.run();
    h.key_down(Key::ArrowRight);
    h.step();
    // The slider moved (its parameter restarted the run, which the hand then takes again
    // with no input: the arrow was the slider's).
    h.step();
    assert_ne!(
        h.state().params(),
        &kiteloop::sim::Params::default(),
        "the slider moved"
    );
    assert_eq!(
        h.state().live().steering(),
        Steering::manual(0.0),
        "the slider's arrow, not the hand's"
    );
    h.key_up(Key::ArrowRight);
    h.step();
}

#[test]
fn the_link_holds_the_mode() {
    let h = app("steering=manual", Lang::En);
    assert!(h.state().tab_of::<FlightView>().hand.on);
    assert_eq!(steering(&h), "manual");
    assert!(
        h.state().permalink().contains("steering=manual"),
        "{}",
        h.state().permalink()
    );
    let h = app("steering=sideways", Lang::En);
    assert_eq!(steering(&h), "autopilot");
    assert!(
        h.state()
            .warnings()
            .iter()
            .any(|w| w.contains("steering=sideways")),
        "{:?}",
        h.state().warnings()
    );
}

#[test]
fn a_kite_flown_into_the_ground_by_hand_gets_the_hand_s_crash_card_in_both_languages() {
    for lang in Lang::ALL {
        let mut h = app("steering=manual", lang);
        // No input from the start: the roll stays 0 and the kite flies out of the window
        // within about 6 s.
        for _ in 0..10 {
            h.state_mut().advance_live(1000);
            h.step();
        }
        assert!(h.state().live().crashed().is_some(), "{lang:?}");
        h.run();
        let s = h.state().status_json();
        assert_eq!(s["crashed"]["cause"], "flown_by_hand", "{lang:?}");
        assert_eq!(s["steering"], "manual");
        let why = Cr::WhyHandLow.text_in(lang);
        assert!(shown(&h, why), "{why:?} on the card ({lang:?})");
    }
}

#[test]
fn a_finger_held_on_either_half_of_the_view_steers_that_way() {
    let mut h = app("steering=manual", Lang::En);
    let view = h
        .get_by_label_contains(Fl::FlightSphere.text_in(Lang::En))
        .rect();
    for (x, want) in [(view.left() + 40.0, -1.0), (view.right() - 40.0, 1.0)] {
        let pos = egui::pos2(x, view.center().y + 60.0);
        let button = |pressed| egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        };
        h.event(egui::Event::PointerMoved(pos));
        h.event(button(true));
        h.step();
        assert_eq!(
            h.state().live().steering(),
            Steering::manual(want),
            "at x = {x}"
        );
        // Held and dragged a little: the camera stays put (the pointer is the hand's).
        h.state_mut().advance_live(100);
        h.event(egui::Event::PointerMoved(pos + egui::vec2(30.0, 0.0)));
        h.step();
        h.event(button(false));
        h.step();
        assert_eq!(h.state().live().steering(), Steering::manual(0.0));
    }
    let cam = h.state().tab_of::<FlightView>().camera;
    assert_eq!(
        cam,
        kiteloop::app::widgets::sphere::Camera::default(),
        "no orbit"
    );
}
