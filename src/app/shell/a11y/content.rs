//! What the page's parallel text layer says, as plain data: the summary, the readouts and
//! the controls with the [`Action`] each one dispatches. Built natively and in the page
//! alike (so it is tested without a browser); `dom.rs` only writes it into HTML and hands
//! the controls' clicks and values back.

use crate::app::i18n::controls::{capitalised, Ctl};
use crate::app::i18n::explore::field_text;
use crate::app::i18n::params::param_text;
use crate::app::i18n::{unit_name, unit_suffix};
use crate::app::widgets::sliders::{size_change, MainSlider, Shown, SIZE_RANGE};
use crate::app::Action;
use crate::sim::{keys, Params};
use serde_json::Value;

/// The text layer at one moment.
#[derive(Clone, Debug, Default)]
pub struct Content {
    /// `<html lang>` of the text (`en`, `fr`).
    pub lang: &'static str,
    /// The skip link's text.
    pub skip: String,
    /// The page's title (the browser tab, the window list, a screen reader's first words).
    pub title: String,
    /// The canvas's accessible name, and the one of egui's hidden text box.
    pub canvas_label: String,
    pub agent_label: String,
    pub summary_heading: String,
    /// The screen summary: what the simulation shows, its state in one sentence, a hint.
    pub summary: Vec<String>,
    pub readouts_heading: String,
    pub readouts: Vec<Readout>,
    pub controls_heading: String,
    pub groups: Vec<Group>,
}

/// A readout: read on demand, never announced.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    /// Its id in the page (`a11y-r-` and this).
    pub id: &'static str,
    pub label: String,
    pub value: String,
}

impl Readout {
    /// Its line as the page writes it ("Verdict: …", "Verdict : …" in French).
    pub fn line(&self) -> String {
        crate::app::i18n::access::Ax::ReadoutLine
            .fill(&[("label", &self.label), ("value", &self.value)])
    }
}

/// A group of controls under a name (a `<fieldset>`).
#[derive(Clone, Debug)]
pub struct Group {
    pub id: &'static str,
    pub label: String,
    pub controls: Vec<Control>,
}

/// One HTML control: its id, accessible name, help text, what it looks like now and what
/// it does.
#[derive(Clone, Debug)]
pub struct Control {
    /// Its id in the page (`a11y-c-` and this); the id its events come back with.
    pub id: String,
    pub label: String,
    pub help: String,
    pub kind: Kind,
    pub does: Does,
}

/// What a control looks like.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// A `<button>`: `pressed` for a toggle (`aria-pressed`), None for a plain one.
    Button {
        pressed: Option<bool>,
        disabled: bool,
    },
    /// An `<input type=range>` with its range, step, value and the value in words (with its
    /// unit, `aria-valuetext`).
    Range {
        min: f64,
        max: f64,
        step: f64,
        value: f64,
        text: String,
    },
}

/// What a control does when used.
#[derive(Clone, Debug)]
pub enum Does {
    /// A button: this action.
    Act(Action),
    /// A main slider: set this key from the shown value.
    Set(&'static str, Shown),
    /// The figure-size slider: width and height together.
    Size,
}

impl Control {
    /// The figure-size slider at width `width_deg` (width and height together, keeping the
    /// shape), as the panel's "size" slider.
    pub fn size_slider(width_deg: f64) -> Self {
        Self {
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
            does: Does::Size,
        }
    }

    /// A main slider of the panel's tables as a range input: its plain name with the unit,
    /// the shown value (None for a key without words or a non-numeric value).
    pub fn main_slider(p: &Params, m: &MainSlider) -> Option<Self> {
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
        Some(Self {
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

    /// A plain button.
    pub fn button(id: impl Into<String>, label: String, help: String, a: Action) -> Self {
        Self {
            id: id.into(),
            label,
            help,
            kind: Kind::Button {
                pressed: None,
                disabled: false,
            },
            does: Does::Act(a),
        }
    }

    /// A toggle button, pressed or not.
    pub fn toggle(
        id: impl Into<String>,
        label: String,
        help: String,
        pressed: bool,
        a: Action,
    ) -> Self {
        Self {
            kind: Kind::Button {
                pressed: Some(pressed),
                disabled: false,
            },
            ..Self::button(id, label, help, a)
        }
    }

    /// The same control, disabled when `off`.
    pub fn disabled_if(mut self, off: bool) -> Self {
        if let Kind::Button { disabled, .. } = &mut self.kind {
            *disabled = off;
        }
        self
    }

    /// The action of using it (a slider's with its new shown `value`); None for a disabled
    /// button or a slider without a number.
    pub fn action(&self, value: Option<f64>, params: &Params) -> Option<Action> {
        match (&self.does, &self.kind) {
            (Does::Act(_), Kind::Button { disabled: true, .. }) => None,
            (Does::Act(a), _) => Some(a.clone()),
            (Does::Set(key, shown), _) => {
                let v = value.filter(|v| v.is_finite())?;
                Some(Action::Set(key, Value::from(shown.to_param(v))))
            }
            (Does::Size, _) => {
                let v = value.filter(|v| v.is_finite())?;
                let why = crate::app::i18n::controls::Ctl::SizeWhy.t().into();
                Some(Action::SetMany(size_change(params, v), why))
            }
        }
    }

    /// True when the two look alike (same name, help and state): the page needs no write.
    pub fn looks_like(&self, other: &Control) -> bool {
        self.id == other.id
            && self.label == other.label
            && self.help == other.help
            && self.kind == other.kind
    }
}

impl Content {
    /// The control with this id, if any.
    pub fn control(&self, id: &str) -> Option<&Control> {
        self.groups
            .iter()
            .flat_map(|g| &g.controls)
            .find(|c| c.id == id)
    }

    /// Every control id in order (what the page's structure is built of).
    pub fn control_ids(&self) -> Vec<&str> {
        self.groups
            .iter()
            .flat_map(|g| g.controls.iter().map(|c| c.id.as_str()))
            .collect()
    }
}

/// A range input's step for a slider from `lo` to `hi`: about a hundredth of the range,
/// rounded to 1, 2 or 5 times a power of ten, so a key press moves a readable amount.
pub fn nice_step(lo: f64, hi: f64) -> f64 {
    use crate::sim::numbers::{nice_step, Round};
    nice_step(((hi - lo) / 100.0).abs(), Round::Nearest)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round_and_about_a_hundredth() {
        assert_eq!(nice_step(10.0, 100.0), 1.0);
        assert_eq!(nice_step(-60.0, 60.0), 1.0);
        assert_eq!(nice_step(-180.0, 180.0), 5.0);
        assert!((nice_step(0.0, 25.0) - 0.2).abs() < 1e-12);
        assert!((nice_step(0.0, 2.0) - 0.02).abs() < 1e-12);
        assert_eq!(nice_step(1.0, 1.0), 1.0);
    }

    #[test]
    fn a_slider_sets_its_key_from_the_shown_value_and_a_disabled_button_does_nothing() {
        let c = Control {
            id: "slider".into(),
            label: "height".into(),
            help: String::new(),
            kind: Kind::Range {
                min: 5.0,
                max: 50.0,
                step: 1.0,
                value: 30.0,
                text: "30 deg".into(),
            },
            does: Does::Set("path.centre_colatitude_deg", Shown::AboveHorizon),
        };
        let p = Params::default();
        match c.action(Some(30.0), &p) {
            Some(Action::Set(k, v)) => {
                assert_eq!(k, "path.centre_colatitude_deg");
                assert_eq!(v.as_f64(), Some(60.0));
            }
            a => panic!("{a:?}"),
        }
        assert!(c.action(None, &p).is_none());
        assert!(c.action(Some(f64::NAN), &p).is_none());
        let b = Control::button("x", "x".into(), String::new(), Action::Step).disabled_if(true);
        assert!(b.action(None, &p).is_none());
    }
}
