//! UI tests of the Flight tab's controls in French, headless with egui_kittest: the control
//! panel, the top and status bars, the shortcuts list and the crash box draw their texts from
//! the catalogues (`params`, `controls`, `common`, `crash`), none of their always-drawn English
//! labels is left, and their number fields carry a decimal comma.

use crate::common;
use crate::common::french;
use crate::common::{shown, shown_exactly};

use egui_kittest::kittest::{NodeT, Queryable};
use kiteloop::app::i18n::controls::{capitalised, Ctl};
use kiteloop::app::i18n::crash::crash_explanation_in;
use kiteloop::app::i18n::params::param_text_in;
use kiteloop::app::i18n::{self, common::Common, Lang};
use kiteloop::app::shell::shortcuts::SHORTCUTS;
use kiteloop::sim::crash_cause;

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
fn every_controls_character_has_a_glyph() {
    let mut text = String::new();
    for lang in Lang::ALL {
        for m in Ctl::ALL {
            text += m.text_in(lang);
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}
