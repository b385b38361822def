//! The Explore form as controls of the page's text layer: each key's choice among the
//! common keys, its range and points, the second key's switch, the directions and models,
//! the run length, and the presets, Run and Cancel. Each comes back to the tab as an
//! [`Action::Press`] with its field's name ([`Form::set`]), so the two layers edit one
//! form.

use super::form::{axis_label, Form, COMMON_KEYS, PRESETS};
use super::{ExploreView, KEY};
use crate::app::control::{Control, Kind};
use crate::app::i18n::common::Common;
use crate::app::i18n::explore::Ex;
use crate::app::i18n::numbers::field_text;
use crate::app::i18n::unit_suffix;
use crate::app::tab::{Action, Shared};
use crate::sim::sweep::{MAX_AXIS_POINTS, MIN_AXIS_POINTS};
use crate::sim::{Model, Params};
use serde_json::Value;

/// The fields of one axis: (id of from, to, points, key choice).
const AXIS_FIELDS: [[&str; 4]; 2] = [
    ["axis1-lo", "axis1-hi", "axis1-n", "axis1-key"],
    ["axis2-lo", "axis2-hi", "axis2-n", "axis2-key"],
];

fn number(id: &'static str, label: String, help: String, min: f64, max: f64, v: f64) -> Control {
    let mut c = Control::tab_range(KEY, id, label, help, (min, max, 1.0), v, String::new());
    c.kind = Kind::Number { min, max, value: v };
    c
}

fn toggle(id: &'static str, label: String, help: String, on: bool, arg: Value) -> Control {
    let a = Action::Press { tab: KEY, id, arg };
    Control::toggle(format!("{KEY}-{id}"), label, help, on, a)
}

impl ExploreView {
    /// The form, presets, Run and Cancel as the text layer offers them.
    pub(super) fn form_controls(&self, shared: &Shared) -> Vec<Control> {
        let f = &self.form;
        let running = self.is_running();
        let mut out: Vec<Control> = PRESETS
            .iter()
            .enumerate()
            .map(|(i, (name, tip, _))| {
                let a = Action::Press {
                    tab: KEY,
                    id: "preset",
                    arg: i.into(),
                };
                Control::button(
                    format!("sweep-preset-{i}"),
                    name.t().into(),
                    tip.t().into(),
                    a,
                )
                .disabled_if(running)
            })
            .collect();
        out.extend(axis_controls(f, 0));
        out.push(toggle(
            "two",
            Ex::SecondKey.t().into(),
            Ex::SecondKeyTip.t().into(),
            f.two,
            Value::from(!f.two),
        ));
        if f.two {
            out.extend(axis_controls(f, 1));
        }
        out.extend(choice_controls(f));
        let max = super::seeds::MAX_FORM_SEEDS;
        out.push(number(
            "seeds",
            Ex::GustPatterns.t().into(),
            Ex::GustPatternsTip.fill(&[("max", &max)]),
            1.0,
            f64::from(max),
            f64::from(f.seeds),
        ));
        out.push(number(
            "duration",
            Ex::EachRun.t().into(),
            String::new(),
            1.0,
            1e6,
            f.duration_s,
        ));
        out.push(number(
            "discard",
            Ex::Discarding.t().into(),
            String::new(),
            0.0,
            1e6,
            f.discard_s,
        ));
        let problem = f.problem(shared.params);
        let run = Control::button(
            "sweep-run",
            Ex::Run.t().into(),
            Ex::RunTip.t().into(),
            Action::press(KEY, "run"),
        );
        out.push(match problem {
            Some(p) => run.disabled_because(true, &p),
            None => run.disabled_because(running, Ex::RunDisabledTip.t()),
        });
        out.push(
            Control::button(
                "sweep-cancel",
                Ex::Cancel.t().into(),
                Ex::CancelTip.t().into(),
                Action::press(KEY, "cancel"),
            )
            .disabled_if(!running),
        );
        out
    }
}

/// One axis: its key among the common ones, from, to, points.
fn axis_controls(f: &Form, i: usize) -> Vec<Control> {
    let axis = &f.axes[i];
    let [lo, hi, n, key] = AXIS_FIELDS[i];
    let head = if i == 0 {
        Ex::FirstKey.t()
    } else {
        Ex::SecondKey.t()
    };
    let mut out: Vec<Control> = COMMON_KEYS
        .iter()
        .enumerate()
        .map(|(j, (k, ..))| {
            let c = toggle(
                key,
                format!("{head}: {}", axis_label(k)),
                Ex::KeyTip.t().into(),
                axis.key == *k,
                j.into(),
            );
            Control {
                id: format!("{KEY}-{key}-{j}"),
                ..c
            }
        })
        .collect();
    let unit = unit_suffix(axis.unit());
    let text = |v: f64| format!("{}{unit}", field_text(v, 0..=3));
    let (min, max) = bounds(&axis.key);
    out.push(number(
        lo,
        format!("{} {}", axis_label(&axis.key), Ex::From.t()),
        text(axis.lo),
        min,
        max,
        axis.lo,
    ));
    out.push(number(
        hi,
        format!("{} {}", axis_label(&axis.key), Ex::To.t()),
        text(axis.hi),
        min,
        max,
        axis.hi,
    ));
    let (pmin, pmax) = (MIN_AXIS_POINTS as f64, MAX_AXIS_POINTS as f64);
    out.push(number(
        n,
        format!("{} {}", axis_label(&axis.key), Ex::Points.t()),
        Ex::PointsTip.fill(&[("min", &MIN_AXIS_POINTS), ("max", &MAX_AXIS_POINTS)]),
        pmin,
        pmax,
        axis.n as f64,
    ));
    out
}

/// The allowed range of a key (a form field's bounds).
fn bounds(key: &str) -> (f64, f64) {
    match crate::sim::keys::spec(key).map(|s| s.kind) {
        Some(crate::sim::keys::Kind::Real { lo, hi, .. }) => (lo, hi),
        _ => (f64::MIN, f64::MAX),
    }
}

/// The directions and models to fly.
fn choice_controls(f: &Form) -> Vec<Control> {
    let dirs = [
        ("down", Common::DirDown, Ex::DownTip),
        ("up", Common::DirUp, Ex::UpTip),
    ];
    let models = [
        ("seed", Model::Seed, Ex::SeedTip),
        ("hd", Model::HouskaDiehl, Ex::HdTip),
    ];
    let mut out = Vec::new();
    for (i, (id, name, tip)) in dirs.into_iter().enumerate() {
        let on = f.directions[i];
        let label = format!("{} {}", Ex::Directions.t(), name.t());
        out.push(toggle(
            if id == "down" { "fly-down" } else { "fly-up" },
            label,
            tip.t().into(),
            on,
            Value::from(!on),
        ));
    }
    for (i, (id, m, tip)) in models.into_iter().enumerate() {
        let on = f.models[i];
        let label = format!("{} {}", Ex::Models.t(), Common::model(m).t());
        out.push(toggle(
            if id == "seed" { "fly-seed" } else { "fly-hd" },
            label,
            tip.t().into(),
            on,
            Value::from(!on),
        ));
    }
    out
}

impl Form {
    /// Set the field `id` of the text layer's form to `arg` (see [`ExploreView::form_controls`]);
    /// false when `id` is none of its fields.
    pub fn set(&mut self, id: &str, arg: &Value, _params: &Params) -> bool {
        let num = arg.as_f64();
        let flag = arg.as_bool();
        match id {
            "two" => self.two = flag.unwrap_or(!self.two),
            "fly-down" => self.directions[0] = flag.unwrap_or(true),
            "fly-up" => self.directions[1] = flag.unwrap_or(true),
            "fly-seed" => self.models[0] = flag.unwrap_or(true),
            "fly-hd" => self.models[1] = flag.unwrap_or(true),
            "duration" => self.duration_s = num.unwrap_or(self.duration_s),
            "discard" => self.discard_s = num.unwrap_or(self.discard_s),
            "seeds" => {
                let max = f64::from(super::seeds::MAX_FORM_SEEDS);
                self.seeds = num.map_or(self.seeds, |v| v.round().clamp(1.0, max) as u32);
            }
            _ => return self.set_axis(id, arg),
        }
        true
    }

    fn set_axis(&mut self, id: &str, arg: &Value) -> bool {
        let Some(i) = AXIS_FIELDS.iter().position(|f| f.contains(&id)) else {
            return false;
        };
        let [lo, hi, n, key] = AXIS_FIELDS[i];
        let axis = &mut self.axes[i];
        let v = arg.as_f64();
        match id {
            _ if id == lo => axis.lo = v.unwrap_or(axis.lo),
            _ if id == hi => axis.hi = v.unwrap_or(axis.hi),
            _ if id == n => axis.n = v.map_or(axis.n, |v| v.round().max(0.0) as usize),
            _ if id == key => {
                if let Some(k) = arg.as_u64().and_then(|j| COMMON_KEYS.get(j as usize)) {
                    *axis = super::form::default_axis(k.0);
                }
            }
            _ => return false,
        }
        true
    }
}
