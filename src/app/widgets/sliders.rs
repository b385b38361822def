//! The control panel's main sliders: plain words first (the label and the tooltip's first
//! line say what the setting does, for a student), the symbol, equation, key, range and
//! default second (the tooltip's small line, for a researcher). Some sliders show a derived
//! quantity — the figure's height above the horizon instead of the colatitude Θc, one
//! "size" for width and height together — converted both ways here; the parameter keys
//! never change. A drag applies once, on release (each change restarts the run).

pub use crate::app::control::Shown;
use crate::app::control::{nice_step, Control, Does, Kind};
use crate::app::i18n::controls::{allowed, capitalised, value_text, Ctl};
use crate::app::i18n::params::param_text;
use crate::app::i18n::{num, numbers::field_text, numbers::parse_field};
use crate::app::i18n::{unit_name, unit_suffix};
use crate::app::tab::{Action, Shared};
use crate::sim::keys::{self, ParamSpec};
use crate::sim::Params;
use egui::{RichText, Ui};
use serde_json::Value;

/// Text from the core made drawable with egui's bundled fonts: a combining dot (time
/// derivative, as in `ψ̇`) becomes a `-dot` suffix.
pub fn displayable(s: &str) -> String {
    s.replace('\u{307}', "-dot")
}

/// A main slider: the key it sets, the slider's range (of the shown value), and how the
/// shown value relates to the key's. Its label and tooltip are the key's words in
/// [`param_text`].
pub struct MainSlider {
    pub key: &'static str,
    pub lo: f64,
    pub hi: f64,
    pub shown: Shown,
}

const fn s(key: &'static str, lo: f64, hi: f64) -> MainSlider {
    MainSlider {
        key,
        lo,
        hi,
        shown: Shown::Same,
    }
}

/// The id of the figure-size slider (it sets two keys, see [`size_change`]).
pub const SIZE_ID: &str = "figure size";
/// The figure-size slider's range: the width, deg.
pub const SIZE_RANGE: (f64, f64) = (10.0, 100.0);

/// Where the figure sits: sideways and above the horizon.
pub const POSITION_SLIDERS: &[MainSlider] = &[
    s("path.offset_azimuth_deg", -60.0, 60.0),
    MainSlider {
        key: "path.centre_colatitude_deg",
        lo: 5.0,
        hi: 50.0,
        shown: Shown::AboveHorizon,
    },
];
/// The figure's shape: width and height separately (the "shape" section).
pub const SHAPE_SLIDERS: &[MainSlider] = &[
    s("path.width_deg", 10.0, 100.0),
    s("path.height_deg", 4.0, 40.0),
];
pub const CONTROLLER_SLIDERS: &[MainSlider] = &[
    s("controller.kp", 0.0, 15.0),
    s("controller.ki", 0.0, 2.0),
    s("controller.kd", 0.0, 5.0),
    s("controller.tr_s", 0.05, 2.0),
    s("controller.roll_rate_limit_rad_s", 0.05, 2.0),
];
pub const WIND_SLIDERS: &[MainSlider] = &[
    s("wind.speed_ref_m_s", 0.0, 25.0),
    s("wind.angle_deg", -180.0, 180.0),
    s("ship.speed_m_s", -10.0, 15.0),
    s(
        "wind.turbulence_intensity",
        0.0,
        crate::sim::keys::SLIDER_TURBULENCE_INTENSITY,
    ),
];

/// Every main slider's key (the "every parameter" section lists the others).
pub fn main_keys() -> impl Iterator<Item = &'static str> {
    POSITION_SLIDERS
        .iter()
        .chain(SHAPE_SLIDERS)
        .chain(CONTROLLER_SLIDERS)
        .chain(WIND_SLIDERS)
        .map(|m| m.key)
}

/// The technical line of a key's tooltip in the page's language: the core's description
/// (symbol, equation, table; its translation in French), then key, allowed range and
/// default.
pub fn technical(spec: &ParamSpec) -> String {
    let d = keys::get_text(&Params::default(), spec.key).unwrap_or_default();
    let unit = crate::app::i18n::unit_suffix(spec.unit);
    let doc = param_text(spec.key).map_or(spec.doc, |t| t.technical);
    Ctl::Technical.fill(&[
        ("doc", &displayable(doc)),
        ("key", &spec.key),
        ("range", &allowed(&spec.kind)),
        ("unit", &unit),
        ("default", &value_text(&d)),
    ])
}

/// A two-line tooltip: the idea for everyone, then the technical line small and weak.
pub fn hover(r: egui::Response, idea: &str, tech: &str) -> egui::Response {
    r.on_hover_ui(|ui| {
        ui.set_max_width(360.0);
        ui.label(idea);
        ui.label(RichText::new(tech).small().weak());
    })
}

/// What a slider's frame does: the held value (while the pointer is down on it) and the
/// value to apply now. A drag is held and applied once, on release, so a drag restarts the
/// run once instead of every frame; a change without the pointer down (arrow keys, a typed
/// number) applies at once.
pub fn slider_step(
    held: Option<f64>,
    pointer_down: bool,
    changed: bool,
    v: f64,
) -> (Option<f64>, Option<f64>) {
    match (pointer_down, held) {
        (true, _) if changed => (Some(v), None),
        (true, h) => (h, None),
        (false, Some(h)) => (None, Some(if changed { v } else { h })),
        (false, None) => (None, changed.then_some(v)),
    }
}

/// The keys the figure-size slider sets for size `size`: the width is the size, the height
/// keeps the current height-to-width ratio (so the shape stays), both clamped to their keys'
/// ranges by validation in the app (a refused value is named with its range).
pub fn size_change(p: &Params, size: f64) -> Vec<(&'static str, Value)> {
    let ratio = p.path.height_deg / p.path.width_deg;
    vec![
        ("path.width_deg", Value::from(size)),
        ("path.height_deg", Value::from(size * ratio)),
    ]
}

/// How a slider looks: its id (for the held drag), label, range, unit and tooltip lines.
#[derive(Clone, Copy)]
pub struct Look<'a> {
    pub id: &'static str,
    pub label: &'a str,
    pub range: (f64, f64),
    pub unit: &'a str,
    pub idea: &'a str,
    pub tech: &'a str,
}

/// The slider's state across frames: the value held during a drag, by slider id.
#[derive(Default)]
pub struct Held(Option<(&'static str, f64)>);

impl Held {
    /// Draw a slider of `shown` (the value in force, shown as is even outside the slider's
    /// range: a link may set a width of 110 and the number says 110, the handle sits at the
    /// end and nothing is written back) and return the value to apply, if any.
    pub fn slider(&mut self, ui: &mut Ui, look: &Look, shown: f64) -> Option<f64> {
        let Look {
            id,
            label,
            range,
            unit,
            idea,
            tech,
        } = *look;
        let held = self.0.filter(|(k, _)| *k == id).map(|(_, v)| v);
        let mut v = held.unwrap_or(shown);
        let before = v;
        let mut slider = egui::Slider::new(&mut v, range.0..=range.1)
            .text(label)
            .clamping(egui::SliderClamping::Edits)
            .custom_formatter(field_text)
            .custom_parser(parse_field);
        if !unit.is_empty() {
            slider = slider.suffix(crate::app::i18n::unit_suffix(unit));
        }
        let r = hover(ui.add(slider), idea, tech);
        let changed = r.changed() && v != before;
        let (held, apply) = slider_step(held, r.is_pointer_button_down_on(), changed, v);
        match held {
            Some(h) => self.0 = Some((id, h)),
            None if self.0.is_some_and(|(k, _)| k == id) => self.0 = None,
            None => {}
        }
        apply
    }

    /// The main sliders of `list`, each queuing an [`Action::Set`] of its key.
    pub fn list(
        &mut self,
        ui: &mut Ui,
        p: &keys::Snapshot,
        list: &[MainSlider],
        actions: &mut Vec<Action>,
    ) {
        for m in list {
            let Some(spec) = keys::spec(m.key) else {
                continue;
            };
            let cur = p.real(m.key).unwrap_or(0.0);
            let Some(words) = param_text(m.key) else {
                continue;
            };
            let tech = match m.shown {
                Shown::Same => technical(spec),
                Shown::AboveHorizon => Ctl::AboveHorizon.fill(&[("tech", &technical(spec))]),
            };
            let shown = m.shown.from_param(cur);
            let look = Look {
                id: m.key,
                label: words.name,
                range: (m.lo, m.hi),
                unit: spec.unit,
                idea: words.idea,
                tech: &tech,
            };
            if let Some(v) = self.slider(ui, &look, shown) {
                actions.push(Action::Set(m.key, Value::from(m.shown.to_param(v))));
            }
        }
    }

    /// The figure-size slider: width and height together, keeping the shape.
    pub fn size(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let p = shared.params;
        let ratio = num(p.path.height_deg / p.path.width_deg, 3);
        let tech = Ctl::SizeTech.fill(&[("ratio", &ratio)]);
        let look = Look {
            id: SIZE_ID,
            label: Ctl::SizeLabel.t(),
            range: SIZE_RANGE,
            unit: "deg",
            idea: Ctl::SizeIdea.t(),
            tech: &tech,
        };
        if let Some(v) = self.slider(ui, &look, p.path.width_deg) {
            actions.push(Action::SetMany(size_change(p, v), Ctl::SizeWhy.t().into()));
        }
    }
}

/// The figure-size slider at width `width_deg` (width and height together, keeping the
/// shape), as the panel's "size" slider.
pub fn size_control(width_deg: f64) -> Control {
    Control {
        id: "slider-size".into(),
        label: format!("{} ({})", capitalised(Ctl::SizeLabel.t()), unit_name("deg")),
        help: Ctl::SizeIdea.t().into(),
        kind: Kind::Range {
            min: SIZE_RANGE.0,
            max: SIZE_RANGE.1,
            step: nice_step(SIZE_RANGE.0, SIZE_RANGE.1),
            value: width_deg,
            text: format!("{}{}", field_text(width_deg, 0..=3), unit_suffix("deg")),
        },
        does: Does::SetMany(size_change, Ctl::SizeWhy.t().into()),
    }
}

/// A main slider of the panel's tables as a range input: its plain name with the unit,
/// the shown value (None for a key without words or a non-numeric value).
pub fn main_control(p: &Params, m: &MainSlider) -> Option<Control> {
    let spec = keys::spec(m.key)?;
    let words = param_text(m.key)?;
    let v = m.shown.from_param(keys::get(p, m.key)?.as_f64()?);
    let unit = spec.unit;
    let (label, text) = if unit.is_empty() {
        (capitalised(words.name), field_text(v, 0..=3))
    } else {
        (
            format!("{} ({})", capitalised(words.name), unit_name(unit)),
            format!("{}{}", field_text(v, 0..=3), unit_suffix(unit)),
        )
    };
    Some(Control {
        id: format!("slider-{}", m.key),
        label,
        help: words.idea.to_string(),
        kind: Kind::Range {
            min: m.lo,
            max: m.hi,
            step: nice_step(m.lo, m.hi),
            value: v,
            text,
        },
        does: Does::Set(m.key, m.shown),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn above_the_horizon_converts_both_ways() {
        let m = &POSITION_SLIDERS[1];
        assert_eq!(m.key, "path.centre_colatitude_deg");
        let d = Params::default().path.centre_colatitude_deg;
        let shown = m.shown.from_param(d);
        assert_eq!(shown, 90.0 - d);
        assert_eq!(m.shown.to_param(shown), d);
        // The slider's ends are valid colatitudes.
        for s in [m.lo, m.hi] {
            keys::check_value(m.key, &Value::from(m.shown.to_param(s))).unwrap();
        }
        assert!(shown >= m.lo && shown <= m.hi);
    }

    #[test]
    fn a_drag_applies_once_on_release_and_keys_apply_at_once() {
        // Press and drag over three frames, then release: one value applied, the last.
        let mut held = None;
        let mut applied = Vec::new();
        for (down, changed, v) in [
            (true, true, 31.0),
            (true, true, 35.0),
            (true, false, 35.0),
            (true, true, 40.0),
            (false, false, 40.0),
        ] {
            let (h, a) = slider_step(held, down, changed, v);
            held = h;
            applied.extend(a);
        }
        assert_eq!(applied, vec![40.0]);
        assert_eq!(held, None);
        // An arrow key: applied on its frame.
        assert_eq!(slider_step(None, false, true, 41.0), (None, Some(41.0)));
        assert_eq!(slider_step(None, false, false, 41.0), (None, None));
    }

    #[test]
    fn the_size_keeps_the_shape() {
        let p = Params::default();
        let ch = size_change(&p, 2.0 * p.path.width_deg);
        assert_eq!(
            ch[0],
            ("path.width_deg", Value::from(2.0 * p.path.width_deg))
        );
        let h = ch[1].1.as_f64().unwrap();
        assert!((h - 2.0 * p.path.height_deg).abs() < 1e-9, "{h}");
    }

    #[test]
    fn slider_ranges_lie_inside_the_key_ranges() {
        for m in POSITION_SLIDERS
            .iter()
            .chain(SHAPE_SLIDERS)
            .chain(CONTROLLER_SLIDERS)
            .chain(WIND_SLIDERS)
        {
            let spec = keys::spec(m.key).unwrap_or_else(|| panic!("{} is a key", m.key));
            assert!(matches!(spec.kind, keys::Kind::Real { .. }));
            let d = keys::get(&Params::default(), m.key)
                .and_then(|v| v.as_f64())
                .unwrap();
            for v in [m.shown.to_param(m.lo), m.shown.to_param(m.hi), d] {
                keys::check_value(m.key, &Value::from(v)).unwrap_or_else(|e| panic!("{e}"));
            }
            let shown = m.shown.from_param(d);
            assert!(
                shown >= m.lo && shown <= m.hi,
                "{}: default {shown} outside the slider",
                m.key
            );
        }
        let w = Params::default().path.width_deg;
        assert!(w >= SIZE_RANGE.0 && w <= SIZE_RANGE.1);
    }
}
