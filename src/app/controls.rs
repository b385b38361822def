//! The control panel: the main sliders (each with unit, range and a tooltip citing the paper
//! from the core's key specs), presets of the paper's four cases, view options, and an
//! "Advanced" section generated from [`crate::sim::keys::specs`]; plus the time controls.
//! Every change is queued as an [`Action`] and applied by the app (which restarts the run).
//! The presets are the core's [`study::paper_case`]s.

use super::state::Speed;
use super::{Action, Shared, MAX_BUDGET_MS, STEP_S};
use crate::sim::keys::{self, Kind, ParamSpec};
use crate::sim::study;
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Ui};
use serde_json::Value;

/// A main slider: key, label, and the slider's range (inside the key's allowed range).
struct MainSlider {
    key: &'static str,
    label: &'static str,
    lo: f64,
    hi: f64,
}

const fn s(key: &'static str, label: &'static str, lo: f64, hi: f64) -> MainSlider {
    MainSlider { key, label, lo, hi }
}

const PATH_SLIDERS: &[MainSlider] = &[
    s("path.offset_azimuth_deg", "offset: azimuth Φ", -60.0, 60.0),
    s(
        "path.centre_colatitude_deg",
        "offset: colatitude Θc",
        40.0,
        85.0,
    ),
    s("path.width_deg", "figure width R1", 10.0, 100.0),
    s("path.height_deg", "figure height R2", 4.0, 40.0),
];
const CONTROLLER_SLIDERS: &[MainSlider] = &[
    s("controller.kp", "Kp (proportional gain)", 0.0, 15.0),
    s("controller.ki", "Ki (integral gain)", 0.0, 2.0),
    s("controller.kd", "Kd (derivative gain)", 0.0, 5.0),
    s("controller.tr_s", "TR (validation time)", 0.05, 2.0),
    s(
        "controller.roll_rate_limit_rad_s",
        "roll-rate limit",
        0.05,
        2.0,
    ),
];
const WIND_SLIDERS: &[MainSlider] = &[
    s("wind.speed_ref_m_s", "reference wind speed w0", 0.0, 25.0),
    s("wind.angle_deg", "wind angle δ", -180.0, 180.0),
    s("ship.speed_m_s", "ship speed vs", -10.0, 15.0),
];

fn is_main(key: &str) -> bool {
    key == "model"
        || key == "path.direction"
        || PATH_SLIDERS
            .iter()
            .chain(CONTROLLER_SLIDERS)
            .chain(WIND_SLIDERS)
            .any(|m| m.key == key)
}

/// Text from the core made drawable with egui's bundled fonts: a combining dot (time
/// derivative, as in `ψ̇`) becomes a `-dot` suffix.
pub fn displayable(s: &str) -> String {
    s.replace('\u{307}', "-dot")
}

/// The tooltip of a key: the core's description (citing the paper), unit, range, default.
pub fn tooltip(spec: &ParamSpec) -> String {
    let d = keys::get_text(&Params::default(), spec.key).unwrap_or_default();
    let unit = if spec.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", spec.unit)
    };
    format!(
        "{}\n\nkey: {}\nallowed: {}{unit}\ndefault: {d}{unit}",
        displayable(spec.doc),
        spec.key,
        spec.kind.describe()
    )
}

fn pointer(key: &str) -> String {
    format!("/{}", key.replace('.', "/"))
}

fn value_f64(tree: &Value, key: &str) -> f64 {
    tree.pointer(&pointer(key))
        .and_then(Value::as_f64)
        .unwrap_or(0.0)
}

/// The time controls: play/pause, step, speed, restart, Reset All.
pub fn time_controls(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    let crashed = shared.run.crashed().is_some();
    let (label, tip) = if shared.running {
        ("Pause", "Pause the simulation (Space)")
    } else {
        ("Play", "Run the simulation (Space)")
    };
    if ui
        .add_enabled(!crashed, egui::Button::new(label))
        .on_hover_text(tip)
        .on_disabled_hover_text("The kite crashed: restart the run first")
        .clicked()
    {
        actions.push(Action::TogglePause);
    }
    if ui
        .add_enabled(!shared.running && !crashed, egui::Button::new("Step"))
        .on_hover_text(format!(
            "Advance {STEP_S} s of simulated time ({} steps) while paused",
            (STEP_S / shared.run.params().sim.dt_s).round()
        ))
        .clicked()
    {
        actions.push(Action::Step);
    }
    ui.label("speed");
    for (n, sp) in Speed::ALL.into_iter().enumerate() {
        let tip = match sp.factor() {
            Some(f) => format!("{f:.0}× real time (key {})", n + 1),
            None => format!(
                "as fast as possible: about {MAX_BUDGET_MS:.0} ms of computing per frame (key {})",
                n + 1
            ),
        };
        if ui
            .selectable_label(shared.speed == sp, sp.label())
            .on_hover_text(tip)
            .clicked()
        {
            actions.push(Action::Speed(sp));
        }
    }
    if ui
        .button("Restart run")
        .on_hover_text("Start the flight again with the same parameters")
        .clicked()
    {
        actions.push(Action::Restart);
    }
    if ui
        .button("Reset All")
        .on_hover_text("Every parameter, the view and the speed back to their defaults")
        .clicked()
    {
        actions.push(Action::ResetAll);
    }
}

/// The control panel: direction, model, the paper's presets, the main sliders, the view's
/// options and every parameter. No state but whether its window is open on a phone.
#[derive(Default)]
pub struct ControlsPanel {
    /// The "Controls" window is shown (narrow layout only).
    pub open: bool,
}

impl ControlsPanel {
    /// The top bar's "Controls" toggle of the phone layout (nothing on wider screens, where
    /// the controls are a side panel).
    pub fn toggle(&mut self, ui: &mut Ui, shared: &Shared) {
        if shared.narrow
            && ui
                .selectable_label(self.open, "Controls")
                .on_hover_text("Show or hide the parameter controls")
                .clicked()
        {
            self.open = !self.open;
        }
    }

    /// The control panel contents.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        shared: &Shared,
        actions: &mut Vec<Action>,
        view_options: impl FnOnce(&mut Ui),
    ) {
        let tree = serde_json::to_value(shared.params).expect("params serialise");
        let p = shared.params;

        flight_choices(ui, p, actions);
        presets(ui, p, actions);

        ui.add_space(4.0);
        egui::CollapsingHeader::new("Figure-eight path (eq. 15)")
            .default_open(true)
            .show(ui, |ui| sliders(ui, &tree, PATH_SLIDERS, actions));
        egui::CollapsingHeader::new("Controller (eqs. 12–14, Table 2)")
            .default_open(true)
            .show(ui, |ui| sliders(ui, &tree, CONTROLLER_SLIDERS, actions));
        egui::CollapsingHeader::new("Wind and ship (eqs. 7–8)")
            .default_open(true)
            .show(ui, |ui| sliders(ui, &tree, WIND_SLIDERS, actions));

        ui.add_space(4.0);
        egui::CollapsingHeader::new("View")
            .default_open(false)
            .show(ui, view_options);

        egui::CollapsingHeader::new("Advanced: every parameter")
            .id_salt("advanced")
            .default_open(false)
            .show(ui, |ui| advanced(ui, &tree, actions));
    }
}

/// Loop direction and aerodynamic model.
fn flight_choices(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    ui.heading("Flight");
    ui.label("loop direction")
        .on_hover_text(tooltip(keys::spec("path.direction").expect("key")));
    ui.horizontal(|ui| {
        for (d, label) in [(Direction::Down, "Down-loops"), (Direction::Up, "Up-loops")] {
            if ui
                .selectable_label(p.path.direction == d, label)
                .on_hover_text(tooltip(keys::spec("path.direction").expect("key")))
                .clicked()
                && p.path.direction != d
            {
                actions.push(Action::Set("path.direction", Value::from(d.as_str())));
            }
        }
    });
    ui.label("aerodynamic model")
        .on_hover_text(tooltip(keys::spec("model").expect("key")));
    ui.horizontal(|ui| {
        for (m, label) in [
            (Model::Seed, "seed model (paper)"),
            (Model::HouskaDiehl, "Houska–Diehl model"),
        ] {
            if ui
                .selectable_label(p.model == m, label)
                .on_hover_text(tooltip(keys::spec("model").expect("key")))
                .clicked()
                && p.model != m
            {
                actions.push(Action::Set("model", Value::from(m.as_str())));
            }
        }
    });
}

/// The paper's Table-4 cases as presets (keeping the model).
fn presets(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    ui.add_space(4.0);
    ui.label(RichText::new("Presets: the paper's four cases").strong());
    egui::Grid::new("presets").num_columns(2).show(ui, |ui| {
        for (case, off) in study::FIGURE_POSITIONS {
            for d in study::DIRECTIONS {
                let name = format!("{case} · {}", d.as_str());
                if ui
                    .button(&name)
                    .on_hover_text("Table 4 case: all parameters at the paper's values, this figure position and loop direction (keeps the model)")
                    .clicked()
                {
                    let q = study::paper_case(&Params::default(), off, d, p.model);
                    actions.push(Action::Replace(Box::new(q), format!("preset {name}")));
                }
            }
            ui.end_row();
        }
    });
}

fn sliders(ui: &mut Ui, tree: &Value, list: &[MainSlider], actions: &mut Vec<Action>) {
    for m in list {
        let Some(spec) = keys::spec(m.key) else {
            continue;
        };
        let mut v = value_f64(tree, m.key);
        let before = v;
        let mut slider = egui::Slider::new(&mut v, m.lo..=m.hi).text(m.label);
        if !spec.unit.is_empty() {
            slider = slider.suffix(format!(" {}", spec.unit));
        }
        let r = ui.add(slider).on_hover_text(tooltip(spec));
        if r.changed() && v != before {
            actions.push(Action::Set(m.key, Value::from(v)));
        }
    }
}

fn advanced(ui: &mut Ui, tree: &Value, actions: &mut Vec<Action>) {
    ui.label(
        RichText::new(
            "The core's dotted keys, as in the permalink, JSON configs and the CLI's --set.",
        )
        .small(),
    );
    let defaults = serde_json::to_value(Params::default()).expect("serialise");
    egui::Grid::new("advanced_grid")
        .num_columns(3)
        .striped(true)
        .show(ui, |ui| {
            for spec in keys::specs().iter().filter(|s| !is_main(s.key)) {
                let ptr = pointer(spec.key);
                let cur = tree.pointer(&ptr).cloned().unwrap_or(Value::Null);
                let def = defaults.pointer(&ptr).cloned().unwrap_or(Value::Null);
                let label = if spec.unit.is_empty() {
                    spec.key.to_string()
                } else {
                    format!("{} ({})", spec.key, spec.unit)
                };
                ui.label(RichText::new(label).monospace().small())
                    .on_hover_text(tooltip(spec));
                let new = match spec.kind {
                    Kind::Real { lo, hi, .. } => {
                        let mut v = cur.as_f64().unwrap_or(0.0);
                        let speed = (v.abs() * 0.005).max((hi - lo).min(1e3) * 1e-4);
                        let r = ui
                            .add(
                                egui::DragValue::new(&mut v)
                                    .range(lo..=hi)
                                    .speed(speed)
                                    .max_decimals(6),
                            )
                            .on_hover_text(tooltip(spec));
                        (r.changed() && Some(v) != cur.as_f64()).then(|| Value::from(v))
                    }
                    Kind::Int { lo, hi } => {
                        let mut v = cur.as_u64().unwrap_or(0) as u32;
                        let r = ui
                            .add(egui::DragValue::new(&mut v).range(lo..=hi))
                            .on_hover_text(tooltip(spec));
                        (r.changed() && Some(v as u64) != cur.as_u64()).then(|| Value::from(v))
                    }
                    Kind::Bool => {
                        let mut b = cur.as_bool().unwrap_or(false);
                        let r = ui.checkbox(&mut b, "").on_hover_text(tooltip(spec));
                        r.changed().then(|| Value::from(b))
                    }
                    Kind::Choice(options) => {
                        let mut out = None;
                        ui.horizontal(|ui| {
                            for o in options {
                                if ui.selectable_label(cur.as_str() == Some(o), *o).clicked()
                                    && cur.as_str() != Some(o)
                                {
                                    out = Some(Value::from(*o));
                                }
                            }
                        });
                        out
                    }
                };
                if cur != def {
                    if ui
                        .small_button("default")
                        .on_hover_text(format!("Back to {def}"))
                        .clicked()
                    {
                        actions.push(Action::Set(spec.key, def.clone()));
                    }
                } else {
                    ui.label("");
                }
                ui.end_row();
                if let Some(v) = new {
                    actions.push(Action::Set(spec.key, v));
                }
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slider_ranges_lie_inside_the_key_ranges() {
        for m in PATH_SLIDERS
            .iter()
            .chain(CONTROLLER_SLIDERS)
            .chain(WIND_SLIDERS)
        {
            let spec = keys::spec(m.key).unwrap_or_else(|| panic!("{} is a key", m.key));
            for v in [m.lo, m.hi, Params::default_value(m.key)] {
                keys::check_value(m.key, &Value::from(v)).unwrap_or_else(|e| panic!("{e}"));
            }
            assert!(matches!(spec.kind, Kind::Real { .. }));
            let d = Params::default_value(m.key);
            assert!(
                d >= m.lo && d <= m.hi,
                "{}: default {d} outside the slider",
                m.key
            );
        }
    }

    trait DefaultValue {
        fn default_value(key: &str) -> f64;
    }
    impl DefaultValue for Params {
        fn default_value(key: &str) -> f64 {
            keys::get(&Params::default(), key)
                .and_then(|v| v.as_f64())
                .unwrap()
        }
    }
}
