//! The control panel: loop direction and kite model, presets of the paper's four cases, the
//! main sliders in plain words (`sliders`), the autopilot's tracking readout, view options,
//! and an "every parameter" section generated from [`crate::sim::keys::specs`]; plus the
//! time controls. Every change is queued as an [`Action`] and applied by the app (which
//! restarts the run). The presets are the core's [`study::paper_case`]s.

use crate::app::engine::live::Speed;
use crate::app::i18n::common::Common;
use crate::app::i18n::controls::{capitalised, value_text, Ctl};
use crate::app::i18n::explore::{field_text, parse_field};
use crate::app::i18n::num;
use crate::app::i18n::params::param_text;
use crate::app::tab::{Action, Shared, MAX_BUDGET_MS, STEP_S};
use crate::app::widgets::sliders::{
    hover, main_keys, technical, Held, CONTROLLER_SLIDERS, POSITION_SLIDERS, SHAPE_SLIDERS,
    WIND_SLIDERS,
};
use crate::sim::keys::{self, Kind, ParamSpec};
use crate::sim::study;
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Ui};
use serde_json::Value;

fn is_main(key: &str) -> bool {
    key == "model" || key == "path.direction" || main_keys().any(|k| k == key)
}

/// The tooltip of a key (the Explore form and the "every parameter" list): the core's
/// description (citing the paper), then key, allowed range and default.
pub fn tooltip(spec: &ParamSpec) -> String {
    technical(spec)
}

/// A speed's factor as the page writes it ("0.25", "0,25" in French; "10").
fn factor_text(f: f64) -> String {
    let decimals = if f >= 1.0 {
        0
    } else if f >= 0.5 {
        1
    } else {
        2
    };
    num(f, decimals)
}

/// A speed's button label in the page's language: "×0.25" ("×0,25"), "×10", "max".
pub fn speed_label(sp: Speed) -> String {
    match sp.factor() {
        Some(f) => format!("×{}", factor_text(f)),
        None => sp.label().to_string(),
    }
}

/// The Step button's tooltip: how much simulated time one press advances, and in how many
/// integration steps of `dt_s`.
pub fn step_tip(dt_s: f64) -> String {
    Ctl::StepTip.fill(&[
        ("s", &num(STEP_S, 1)),
        ("n", &(STEP_S / dt_s).round()),
        ("dt", &{
            let ms = dt_s * 1e3;
            num(ms, if (ms - ms.round()).abs() < 1e-9 { 0 } else { 2 })
        }),
    ])
}

/// The time controls: play/pause, step, speed, restart, Reset All (not on a phone).
///
/// `compact` (an app embedded in a small frame): play and the speed only, so that the bar
/// keeps to one line; [`step_restart`] then goes in the "More" menu.
pub fn time_controls(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, compact: bool) {
    let crashed = shared.run.crashed().is_some();
    let (label, tip) = if shared.running {
        (Ctl::Pause, Ctl::PauseTip)
    } else {
        (Ctl::Play, Ctl::PlayTip)
    };
    if ui
        .add_enabled(!crashed, egui::Button::new(label.t()))
        .on_hover_text(tip.t())
        .on_disabled_hover_text(Ctl::CrashedFirst.t())
        .clicked()
    {
        actions.push(Action::TogglePause);
    }
    if !compact {
        step_button(ui, shared, actions);
    }
    let speed_label_id = if compact {
        None
    } else {
        Some(ui.label(Ctl::Speed.t()).id)
    };
    let mut speed_button = |ui: &mut Ui, sp: Speed| {
        let key = sp.digit();
        let tip = match sp.factor() {
            Some(f) if f < 1.0 => Ctl::SlowTip.fill(&[("f", &factor_text(f)), ("n", &key)]),
            Some(f) => Ctl::SpeedTip.fill(&[("f", &factor_text(f)), ("n", &key)]),
            None => Ctl::SpeedMaxTip.fill(&[("ms", &num(MAX_BUDGET_MS, 0)), ("n", &key)]),
        };
        if ui
            .selectable_label(shared.speed == sp, speed_label(sp))
            .on_hover_text(tip)
            .clicked()
        {
            actions.push(Action::Speed(sp));
        }
    };
    if shared.narrow {
        // Seven speeds take a line of their own on a phone: one menu instead.
        let r = egui::ComboBox::from_id_salt("speed")
            .selected_text(speed_label(shared.speed))
            .width(0.0)
            .show_ui(ui, |ui| {
                for sp in Speed::ALL {
                    speed_button(ui, sp);
                }
            })
            .response;
        match speed_label_id {
            Some(id) => {
                r.labelled_by(id);
            }
            None => {
                r.on_hover_text(Ctl::Speed.t());
            }
        }
    } else {
        for sp in Speed::ALL {
            speed_button(ui, sp);
        }
    }
    if !compact {
        restart_button(ui, actions);
    }
    if !shared.narrow {
        reset_all_button(ui, actions);
    }
}

/// Step and Restart, for the "More" menu of a compact bar.
pub fn step_restart(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    step_button(ui, shared, actions);
    restart_button(ui, actions);
}

/// One step of [`STEP_S`] while paused.
fn step_button(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    let crashed = shared.run.crashed().is_some();
    if ui
        .add_enabled(
            !shared.running && !crashed,
            egui::Button::new(Ctl::Step.t()),
        )
        .on_hover_text(step_tip(shared.run.params().sim.dt_s))
        .clicked()
    {
        actions.push(Action::Step);
    }
}

fn restart_button(ui: &mut Ui, actions: &mut Vec<Action>) {
    if ui
        .button(Ctl::Restart.t())
        .on_hover_text(Ctl::RestartTip.t())
        .clicked()
    {
        actions.push(Action::Restart);
    }
}

/// Reset All (in the top bar; on a phone in its "More" menu, so that the time controls keep
/// to one line).
pub fn reset_all_button(ui: &mut Ui, actions: &mut Vec<Action>) {
    if ui
        .button(Ctl::ResetAll.t())
        .on_hover_text(Ctl::ResetAllTip.t())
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
    /// The parameters as the sliders read them, renewed when they change.
    snapshot: Option<keys::Snapshot>,
}

impl ControlsPanel {
    /// The top bar's "Controls" toggle of the phone layout (nothing on wider screens, where
    /// the controls are a side panel).
    pub fn toggle(&mut self, ui: &mut Ui, shared: &Shared) {
        if shared.narrow
            && ui
                .selectable_label(self.open, Ctl::Controls.t())
                .on_hover_text(Ctl::ControlsTip.t())
                .clicked()
        {
            self.open = !self.open;
        }
    }

    /// The control panel contents, headed "Flight", with the loop direction.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        shared: &Shared,
        actions: &mut Vec<Action>,
        view_options: impl FnOnce(&mut Ui),
    ) {
        self.ui_for(ui, shared, actions, Choices::FLIGHT, view_options);
    }

    /// The control panel contents under `choices`' heading; without the loop direction for
    /// a view that flies both directions (a toggle there would do nothing).
    pub fn ui_for(
        &mut self,
        ui: &mut Ui,
        shared: &Shared,
        actions: &mut Vec<Action>,
        choices: Choices,
        view_options: impl FnOnce(&mut Ui),
    ) {
        let p = shared.params;
        let tree = self.snapshot.get_or_insert_with(|| keys::Snapshot::of(p));
        tree.follow(p);
        let tree = &*tree;

        flight_choices(ui, p, actions, choices);
        presets(ui, p, actions);

        ui.add_space(4.0);
        egui::CollapsingHeader::new(Ctl::FigureEight.t())
            .id_salt("path")
            .default_open(true)
            .show(ui, |ui| {
                self.held.size(ui, shared, actions);
                self.held.list(ui, tree, POSITION_SLIDERS, actions);
                egui::CollapsingHeader::new(Ctl::Shape.t())
                    .id_salt("shape")
                    .default_open(false)
                    .show(ui, |ui| self.held.list(ui, tree, SHAPE_SLIDERS, actions));
            });
        egui::CollapsingHeader::new(Ctl::Autopilot.t())
            .id_salt("controller")
            .default_open(true)
            .show(ui, |ui| {
                crate::app::widgets::crash_help::tracking(ui, shared);
                self.held.list(ui, tree, CONTROLLER_SLIDERS, actions);
            });
        egui::CollapsingHeader::new(Ctl::WindShip.t())
            .id_salt("wind")
            .default_open(true)
            .show(ui, |ui| self.held.list(ui, tree, WIND_SLIDERS, actions));

        ui.add_space(4.0);
        egui::CollapsingHeader::new(Ctl::View.t())
            .id_salt("view")
            .default_open(false)
            .show(ui, view_options);

        egui::CollapsingHeader::new(Ctl::Advanced.t())
            .id_salt("advanced")
            .default_open(false)
            .show(ui, |ui| advanced(ui, tree, actions));
    }
}

/// What the control panel heads with: its heading, and whether the loop direction is a
/// choice there.
#[derive(Clone, Copy, Debug)]
pub struct Choices {
    pub heading: Ctl,
    pub direction: bool,
}

impl Choices {
    /// The Flight tab's (and those that fly one direction).
    pub const FLIGHT: Choices = Choices {
        heading: Ctl::Flight,
        direction: true,
    };
    /// The Compare tab's: both directions fly, so there is none to choose.
    pub const COMPARE: Choices = Choices {
        heading: Ctl::CompareHeading,
        direction: false,
    };
}

/// Loop direction and kite model, in plain words (the keys and the paper's terms in the
/// tooltips' second line): the keys' words of [`param_text`], the names of [`Common`].
fn flight_choices(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>, choices: Choices) {
    ui.heading(choices.heading.t());
    let words = |key| param_text(key).expect("a key with words");
    if choices.direction {
        let dir = words("path.direction");
        let dir_tech = technical(keys::spec("path.direction").expect("key"));
        hover(ui.label(dir.name), dir.idea, &dir_tech);
        ui.horizontal(|ui| {
            for (d, name) in [
                (Direction::Down, Common::DirDown),
                (Direction::Up, Common::DirUp),
            ] {
                let r = ui.selectable_label(p.path.direction == d, capitalised(name.t()));
                if hover(r, dir.idea, &dir_tech).clicked() && p.path.direction != d {
                    actions.push(Action::Set("path.direction", Value::from(d.as_str())));
                }
            }
        });
    } else {
        ui.label(RichText::new(Ctl::BothFly.t()).small());
    }
    let model = words("model");
    let model_idea = format!("{} {}", model.idea, Ctl::Alongside.t());
    let model_tech = technical(keys::spec("model").expect("key"));
    hover(ui.label(model.name), &model_idea, &model_tech);
    ui.horizontal_wrapped(|ui| {
        for (m, label) in [
            (
                Model::Seed,
                Ctl::WithPenalty.fill(&[("model", &Common::ModelSeed)]),
            ),
            (
                Model::HouskaDiehl,
                Ctl::WithoutPenalty.fill(&[("model", &Common::ModelHd)]),
            ),
        ] {
            let r = ui.selectable_label(p.model == m, label);
            if hover(r, &model_idea, &model_tech).clicked() && p.model != m {
                actions.push(Action::Set("model", Value::from(m.as_str())));
            }
        }
    });
}

/// The paper's Table-4 cases as presets (keeping the model).
fn presets(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    ui.add_space(4.0);
    ui.label(RichText::new(Ctl::Presets.t()).strong());
    egui::Grid::new("presets").num_columns(2).show(ui, |ui| {
        for row in preset_choices(p).chunks(2) {
            for (name, action) in row {
                if ui.button(name).on_hover_text(Ctl::PresetTip.t()).clicked() {
                    actions.push(action.clone());
                }
            }
            ui.end_row();
        }
    });
}

/// The presets' names and what each does, in the grid's order (two per row): the egui
/// grid and the page's HTML controls offer the same ones.
pub fn preset_choices(p: &Params) -> Vec<(String, Action)> {
    let mut out = Vec::new();
    for (_, off) in study::FIGURE_POSITIONS {
        for d in study::DIRECTIONS {
            let place = if off { Ctl::OffCentre } else { Ctl::Centred };
            let way = if d == Direction::Up {
                Ctl::Up
            } else {
                Ctl::Down
            };
            let name = format!("{place} · {way}");
            let q = study::paper_case(&Params::default(), off, d, p.model);
            let why = Ctl::PresetWhy.fill(&[("name", &name)]);
            out.push((name, Action::Replace(Box::new(q), why)));
        }
    }
    out
}

/// The tooltip of an "every parameter" row: the key's plain name and idea, then the
/// technical line small and weak.
fn key_hover(r: egui::Response, spec: &ParamSpec) -> egui::Response {
    match param_text(spec.key) {
        Some(w) => r.on_hover_ui(|ui| {
            ui.set_max_width(360.0);
            ui.label(RichText::new(capitalised(w.name)).strong());
            ui.label(w.idea);
            ui.label(RichText::new(tooltip(spec)).small().weak());
        }),
        None => r.on_hover_text(tooltip(spec)),
    }
}

fn advanced(ui: &mut Ui, tree: &keys::Snapshot, actions: &mut Vec<Action>) {
    ui.label(RichText::new(Ctl::AdvancedNote.t()).small());
    static DEFAULTS: std::sync::OnceLock<keys::Snapshot> = std::sync::OnceLock::new();
    let defaults = DEFAULTS.get_or_init(|| keys::Snapshot::of(&Params::default()));
    egui::Grid::new("advanced_grid")
        .num_columns(3)
        .striped(true)
        .show(ui, |ui| {
            for spec in keys::specs()
                .iter()
                .filter(|s| !is_main(s.key) && !s.key.starts_with(keys::WINCH_PREFIX))
            {
                let cur = tree.get(spec.key).cloned().unwrap_or(Value::Null);
                let def = defaults.get(spec.key).cloned().unwrap_or(Value::Null);
                let label = if spec.unit.is_empty() {
                    spec.key.to_string()
                } else {
                    format!("{} ({})", spec.key, crate::app::i18n::unit_name(spec.unit))
                };
                key_hover(ui.label(RichText::new(label).monospace().small()), spec);
                let new = match spec.kind {
                    Kind::Real { lo, hi, .. } => {
                        let mut v = cur.as_f64().unwrap_or(0.0);
                        let speed = (v.abs() * 0.005).max((hi - lo).min(1e3) * 1e-4);
                        let r = ui.add(
                            egui::DragValue::new(&mut v)
                                .custom_formatter(field_text)
                                .custom_parser(parse_field)
                                .range(lo..=hi)
                                .speed(speed)
                                .max_decimals(6),
                        );
                        let r = key_hover(r, spec);
                        (r.changed() && Some(v) != cur.as_f64()).then(|| Value::from(v))
                    }
                    Kind::Int { lo, hi } => {
                        let mut v = cur.as_u64().unwrap_or(0) as u32;
                        let r = ui.add(egui::DragValue::new(&mut v).range(lo..=hi));
                        let r = key_hover(r, spec);
                        (r.changed() && Some(v as u64) != cur.as_u64()).then(|| Value::from(v))
                    }
                    Kind::Bool => {
                        let mut b = cur.as_bool().unwrap_or(false);
                        let r = key_hover(ui.checkbox(&mut b, ""), spec);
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
                        .small_button(Ctl::Default.t())
                        .on_hover_text(
                            Ctl::BackTo.fill(&[("value", &value_text(&def.to_string()))]),
                        )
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
