//! The control panel: loop direction and kite model, presets of the paper's four cases, the
//! main sliders in plain words (`sliders`), the autopilot's tracking readout, view options,
//! and an "every parameter" section generated from [`crate::sim::keys::specs`]; plus the
//! time controls. Every change is queued as an [`Action`] and applied by the app (which
//! restarts the run). The presets are the core's [`study::paper_case`]s.

use crate::app::control::Control;
use crate::app::i18n::controls::{capitalised, value_text, Ctl};
use crate::app::i18n::numbers::{field_text, parse_field};
use crate::app::i18n::params::param_text;
use crate::app::tab::{Action, Shared};
use crate::app::widgets::control_sets::{
    case_controls, direction_controls, gust_now_control, is_main, model_controls, play_control,
    reset_all_control, restart_control, seed_control, speed_controls, speed_label, step_control,
};
use crate::app::widgets::sliders::{
    hover, technical, Held, CONTROLLER_SLIDERS, POSITION_SLIDERS, SHAPE_SLIDERS, WIND_SLIDERS,
};
use crate::sim::keys::{self, Kind, ParamSpec};
use crate::sim::Params;
use egui::{RichText, Ui};
use serde_json::Value;

/// The tooltip of a key (the Explore form and the "every parameter" list): the core's
/// description (citing the paper), then key, allowed range and default.
pub fn tooltip(spec: &ParamSpec) -> String {
    technical(spec)
}

/// The time controls: play/pause, step, speed, restart, Reset All (not on a phone).
///
/// `compact` (an app embedded in a small frame): play only, so that the bar keeps to one
/// row; [`step_restart`] puts step, restart and the speeds in the "More" menu.
pub fn time_controls(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, compact: bool) {
    play_control(shared).show(ui, actions);
    if compact {
        return;
    }
    step_control(shared).show(ui, actions);
    let speed_name = ui.label(Ctl::Speed.t()).id;
    let speeds = speed_controls(shared);
    if shared.narrow {
        // Seven speeds take a line of their own on a phone: one menu instead.
        egui::ComboBox::from_id_salt("speed")
            .selected_text(speed_label(shared.speed))
            .width(0.0)
            .show_ui(ui, |ui| {
                for c in &speeds {
                    c.show(ui, actions);
                }
            })
            .response
            .labelled_by(speed_name);
    } else {
        for c in &speeds {
            c.show(ui, actions);
        }
    }
    restart_control().show(ui, actions);
    if !shared.narrow {
        reset_all_control().show(ui, actions);
    }
}

/// Step, Restart and the speeds, for the "More" menu of a compact bar.
pub fn step_restart(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    step_control(shared).show(ui, actions);
    restart_control().show(ui, actions);
    ui.label(Ctl::Speed.t());
    for c in speed_controls(shared) {
        c.show(ui, actions);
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
            .show(ui, |ui| {
                self.held.list(ui, tree, WIND_SLIDERS, actions);
                seed_field(ui, p, actions);
                gust_now_control(p, shared.run.crashed().is_some()).show(ui, actions);
            });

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
    /// What flies, where no direction is offered.
    pub note: Ctl,
}

impl Choices {
    /// The Flight tab's (and those that fly one direction).
    pub const FLIGHT: Choices = Choices {
        heading: Ctl::Flight,
        direction: true,
        note: Ctl::BothFly,
    };
    /// The Compare tab's: both directions fly, so there is none to choose.
    pub const COMPARE: Choices = Choices {
        heading: Ctl::CompareHeading,
        direction: false,
        note: Ctl::BothFly,
    };
    /// The Compare tab's with two settings (A and B) instead of the two directions.
    pub const PAIR: Choices = Choices {
        heading: Ctl::ComparePairHeading,
        direction: false,
        note: Ctl::PairFly,
    };
}

/// Loop direction and kite model, in plain words (the keys and the paper's terms in the
/// tooltips' second line): the controls of [`direction_controls`] and [`model_controls`].
fn flight_choices(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>, choices: Choices) {
    ui.heading(choices.heading.t());
    let words = |key| param_text(key).expect("a key with words");
    let choice = |ui: &mut Ui, c: &Control, tech: &str, actions: &mut Vec<Action>| {
        if hover(c.widget(ui), &c.help, tech).clicked() && !c.pressed() {
            actions.extend(c.action(None, p));
        }
    };
    if choices.direction {
        let dir = words("path.direction");
        let dir_tech = technical(keys::spec("path.direction").expect("key"));
        hover(ui.label(dir.name), dir.idea, &dir_tech);
        ui.horizontal(|ui| {
            for c in direction_controls(p) {
                choice(ui, &c, &dir_tech, actions);
            }
        });
    } else {
        ui.label(RichText::new(choices.note.t()).small());
    }
    let model = words("model");
    let model_idea = format!("{} {}", model.idea, Ctl::Alongside.t());
    let model_tech = technical(keys::spec("model").expect("key"));
    hover(ui.label(model.name), &model_idea, &model_tech);
    ui.horizontal_wrapped(|ui| {
        for c in model_controls(p) {
            choice(ui, &c, &model_tech, actions);
        }
    });
}

/// The paper's Table-4 cases as presets (keeping the model), two per row.
fn presets(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    ui.add_space(4.0);
    ui.label(RichText::new(Ctl::Presets.t()).strong());
    egui::Grid::new("presets").num_columns(2).show(ui, |ui| {
        for row in case_controls(p).chunks(2) {
            for c in row {
                c.show(ui, actions);
            }
            ui.end_row();
        }
    });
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

/// [`seed_control`] in egui: a number field and its name after it, as the sliders have.
fn seed_field(ui: &mut Ui, p: &Params, actions: &mut Vec<Action>) {
    let c = seed_control(p);
    let name = param_text("wind.seed").map_or("wind.seed", |w| w.name);
    let tech = technical(keys::spec("wind.seed").expect("key"));
    ui.horizontal(|ui| {
        let mut seed = p.wind.seed;
        let r = ui.add(egui::DragValue::new(&mut seed).speed(0.2));
        let label = hover(ui.label(name), &c.help, &tech);
        if hover(r.labelled_by(label.id), &c.help, &tech).changed() && seed != p.wind.seed {
            actions.push(Action::Set("wind.seed", Value::from(seed)));
        }
    });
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
