//! A control as data: its id, accessible name, help, look and what it does. The page's two
//! layers draw the same values — egui's widgets ([`Control::show`]) and the text layer's
//! HTML elements (`shell/a11y/dom.rs`) — so a control written once in a table appears in
//! both, and its click or new value comes back as the same [`Action`].

use crate::app::action::Action;
use crate::sim::Params;
use serde_json::Value;

/// How a slider's shown value relates to its parameter's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shown {
    /// The parameter itself.
    Same,
    /// 90° − the parameter: an angle above the horizon for a colatitude.
    AboveHorizon,
    /// The parameter (m/s) in knots: a ship's speed as its crew gives it.
    Knots,
    /// The parameter divided by 1000: kW of a power in W.
    Kilo,
}

impl Shown {
    /// The shown value of parameter value `v`.
    pub fn from_param(self, v: f64) -> f64 {
        match self {
            Shown::Same => v,
            Shown::AboveHorizon => 90.0 - v,
            Shown::Knots => v / crate::sim::ship::KNOT_M_S,
            Shown::Kilo => v / 1e3,
        }
    }
    /// The parameter value of shown value `s`.
    pub fn to_param(self, s: f64) -> f64 {
        match self {
            Shown::Same => s,
            Shown::AboveHorizon => 90.0 - s,
            Shown::Knots => s * crate::sim::ship::KNOT_M_S,
            Shown::Kilo => s * 1e3,
        }
    }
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
    /// An `<input type=number>` (a value typed, from any range): its bounds and value.
    Number { min: f64, max: f64, value: f64 },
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
    /// A main slider or a number field: set this key from the shown value.
    Set(&'static str, Shown),
    /// A whole-number field: set this key to the value, rounded.
    SetInt(&'static str),
    /// A slider that sets several keys at once from its value (the figure's size sets its
    /// width and height together), for this reason.
    SetMany(fn(&Params, f64) -> Vec<(&'static str, Value)>, String),
    /// A tab's own range (a form field): [`Action::Press`] with the new value as its `arg`.
    Press(&'static str, &'static str),
    /// Opens or closes a part of the text layer itself (its list of every parameter): the
    /// layer handles it, the app never sees it.
    Expand(&'static str),
}

impl Control {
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

    /// The same control, disabled when `off`, its help then saying `why`.
    pub fn disabled_because(self, off: bool, why: &str) -> Self {
        let mut c = self.disabled_if(off);
        if off {
            c.help = why.to_string();
        }
        c
    }

    /// A toggle of a tab's own, answered by the tab ([`Action::Press`] with the new state,
    /// `!on`); its id is `{tab}-{id}`.
    pub fn tab_toggle(
        tab: &'static str,
        id: &'static str,
        label: &str,
        help: &str,
        on: bool,
    ) -> Self {
        let a = Action::Press {
            tab,
            id,
            arg: Value::from(!on),
        };
        Self::toggle(format!("{tab}-{id}"), label.into(), help.into(), on, a)
    }

    /// A range of a tab's own (a form field), answered by the tab as [`Action::Press`].
    #[allow(clippy::too_many_arguments)]
    pub fn tab_range(
        tab: &'static str,
        id: &'static str,
        label: String,
        help: String,
        (min, max, step): (f64, f64, f64),
        value: f64,
        text: String,
    ) -> Self {
        Self {
            id: format!("{tab}-{id}"),
            label,
            help,
            kind: Kind::Range {
                min,
                max,
                step,
                value,
                text,
            },
            does: Does::Press(tab, id),
        }
    }

    /// A toggle that opens or closes a part of the text layer (`part`), open or not.
    pub fn expander(id: &'static str, label: String, help: String, open: bool) -> Self {
        Self {
            id: id.into(),
            label,
            help,
            kind: Kind::Button {
                pressed: Some(open),
                disabled: false,
            },
            does: Does::Expand(id),
        }
    }

    /// Pressed now (a toggle's state; false for a plain button or a range).
    pub fn pressed(&self) -> bool {
        matches!(
            self.kind,
            Kind::Button {
                pressed: Some(true),
                ..
            }
        )
    }

    /// Disabled now.
    pub fn disabled(&self) -> bool {
        matches!(self.kind, Kind::Button { disabled: true, .. })
    }

    /// The button as egui draws it (a selectable label for a toggle), without its tooltip.
    pub fn widget(&self, ui: &mut egui::Ui) -> egui::Response {
        let enabled = !self.disabled();
        match self.kind {
            Kind::Button {
                pressed: Some(on), ..
            } => ui.add_enabled(enabled, egui::Button::selectable(on, &self.label)),
            _ => ui.add_enabled(enabled, egui::Button::new(&self.label)),
        }
    }

    /// Draw the button in egui with its help as tooltip, and queue its action when clicked:
    /// the same control the text layer offers.
    pub fn show(&self, ui: &mut egui::Ui, actions: &mut Vec<Action>) -> egui::Response {
        let r = self.widget(ui);
        let r = if self.help.is_empty() {
            r
        } else if self.disabled() {
            r.on_disabled_hover_text(&self.help)
        } else {
            r.on_hover_text(&self.help)
        };
        if r.clicked() {
            if let Does::Act(a) = &self.does {
                actions.push(a.clone());
            }
        }
        r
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
            (Does::SetMany(change, why), _) => {
                let v = value.filter(|v| v.is_finite())?;
                Some(Action::SetMany(change(params, v), why.clone()))
            }
            (Does::SetInt(key), _) => {
                let v = value.filter(|v| v.is_finite() && *v >= 0.0)?;
                Some(Action::Set(key, Value::from(v.round() as u64)))
            }
            (Does::Press(tab, id), _) => {
                let v = value.filter(|v| v.is_finite())?;
                Some(Action::Press {
                    tab,
                    id,
                    arg: Value::from(v),
                })
            }
            (Does::Expand(_), _) => None,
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
