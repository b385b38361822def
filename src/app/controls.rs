//! The control panel: loop direction and kite model, presets of the paper's four cases, the
//! main sliders in plain words (`sliders`), the autopilot's tracking readout, view options,
//! and an "every parameter" section generated from [`crate::sim::keys::specs`]; plus the
//! time controls. Every change is queued as an [`Action`] and applied by the app (which
//! restarts the run). The presets are the core's [`study::paper_case`]s.

use super::sliders::{
    hover, main_keys, technical, Held, CONTROLLER_SLIDERS, POSITION_SLIDERS, SHAPE_SLIDERS,
    WIND_SLIDERS,
};
use super::state::Speed;
use super::{Action, Shared, MAX_BUDGET_MS, STEP_S};
use crate::sim::keys::{self, Kind, ParamSpec};
use crate::sim::study;
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Ui};
use serde_json::Value;

fn is_main(key: &str) -> bool {
    key == "model" || key == "path.direction" || main_keys().any(|k| k == key)
}

/// Text from the core made drawable with egui's bundled fonts: a combining dot (time
/// derivative, as in `ψ̇`) becomes a `-dot` suffix.
pub fn displayable(s: &str) -> String {
    s.replace('\u{307}', "-dot")
}

/// The tooltip of a key (the Explore form and the "every parameter" list): the core's
/// description (citing the paper), then key, allowed range and default.
pub fn tooltip(spec: &ParamSpec) -> String {
    technical(spec)
}

fn pointer(key: &str) -> String {
    format!("/{}", key.replace('.', "/"))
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
    /// The "Controls" window is shown (narrow layout only; it starts closed so nothing
    /// covers the kite on a phone).
    pub open: bool,
    /// The slider being dragged and its value so far (applied on release).
    held: Held,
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
        egui::CollapsingHeader::new("The figure-eight")
            .id_salt("path")
            .default_open(true)
            .show(ui, |ui| {
                self.held.size(ui, shared, actions);
                self.held.list(ui, &tree, POSITION_SLIDERS, actions);
                egui::CollapsingHeader::new("shape: width and height separately")
                    .id_salt("shape")
                    .default_open(false)
                    .show(ui, |ui| self.held.list(ui, &tree, SHAPE_SLIDERS, actions));
            });
        egui::CollapsingHeader::new("The autopilot (steering controller)")
            .id_salt("controller")
            .default_open(true)
            .show(ui, |ui| {
                super::crash_help::tracking(ui, shared);
                self.held.list(ui, &tree, CONTROLLER_SLIDERS, actions);
            });
        egui::CollapsingHeader::new("Wind and ship")
            .id_salt("wind")
            .default_open(true)
            .show(ui, |ui| self.held.list(ui, &tree, WIND_SLIDERS, actions));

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

/// Loop direction and kite model, in plain words (the keys and the paper's terms in the
/// tooltips' second line).
fn flight_choices(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    ui.heading("Flight");
    let dir_idea = "Which way the kite turns at the two ends of the figure: downwards (down-loops) or upwards (up-loops). The paper asks which of the two pulls the ship harder.";
    let dir_tech = technical(keys::spec("path.direction").expect("key"));
    hover(ui.label("loop direction"), dir_idea, &dir_tech);
    ui.horizontal(|ui| {
        for (d, label) in [(Direction::Down, "Down-loops"), (Direction::Up, "Up-loops")] {
            let r = ui.selectable_label(p.path.direction == d, label);
            if hover(r, dir_idea, &dir_tech).clicked() && p.path.direction != d {
                actions.push(Action::Set("path.direction", Value::from(d.as_str())));
            }
        }
    });
    let model_idea = "How the kite's lift and drag are computed. The paper's model makes a turning kite lose lift and gain drag (the yaw penalty); the older Houska–Diehl model does not. The app flies the other one alongside, for comparison.";
    let model_tech = technical(keys::spec("model").expect("key"));
    hover(ui.label("kite model"), model_idea, &model_tech);
    ui.horizontal_wrapped(|ui| {
        for (m, label) in [
            (Model::Seed, "the paper's model (with yaw penalty)"),
            (Model::HouskaDiehl, "Houska–Diehl (without)"),
        ] {
            let r = ui.selectable_label(p.model == m, label);
            if hover(r, model_idea, &model_tech).clicked() && p.model != m {
                actions.push(Action::Set("model", Value::from(m.as_str())));
            }
        }
    });
}

/// The paper's Table-4 cases as presets (keeping the model).
fn presets(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    ui.add_space(4.0);
    ui.label(RichText::new("The paper's four flights").strong());
    egui::Grid::new("presets").num_columns(2).show(ui, |ui| {
        for (case, off) in study::FIGURE_POSITIONS {
            for d in study::DIRECTIONS {
                let name = format!("{case} · {}", d.as_str());
                if ui
                    .button(&name)
                    .on_hover_text("Fly one of the paper's four cases: every setting at the paper's value, with this position of the figure and loop direction (Table 4; keeps the kite model)")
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
