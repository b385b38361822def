//! The Compare tab: the paper's question side by side. Down-loops and up-loops fly in
//! lockstep with otherwise identical parameters (optionally each with its Houska–Diehl
//! baseline), on one flight sphere; their phase-averaged curves are overlaid with ±1σ bands,
//! a verdict with its uncertainty says which pulls more ([`crate::sim::compare`]), and a
//! table gives each run's Table-4 numbers.

use super::controls::ControlsPanel;
use super::layout::{controls_side, panel_frames, warnings_banner};
use super::plots::{phase_plot, PhaseCurve};
use super::sphere::{self, Camera, RunScene, SphereGeometry};
use super::state::{LiveRun, RunBuffers};
use super::{theme, Action, Shared, View};
use crate::sim::compare::{self, Verdict};
use crate::sim::live::other_model;
use crate::sim::{Direction, Model, Params};
use egui::{Color32, RichText, Ui};

/// The Compare tab's own state.
pub struct CompareView {
    pub camera: Camera,
    geom: SphereGeometry,
    /// Fly each direction's Houska–Diehl baseline too (four runs).
    pub show_baselines: bool,
    controls: ControlsPanel,
}

/// What a run of the compare set is, for its labels and colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunRole {
    pub direction: Direction,
    pub model: Model,
}

impl RunRole {
    fn of(p: &Params) -> Self {
        Self {
            direction: p.path.direction,
            model: p.model,
        }
    }
    /// "down-loops" / "up-loops, Houska–Diehl" (the main model is not named).
    pub fn label(&self, main_model: Model) -> String {
        let d = format!("{}-loops", self.direction.as_str());
        if self.model == main_model {
            d
        } else {
            format!("{d}, {}", theme::model_name(self.model))
        }
    }
    /// The direction's colour; a baseline's is dimmed.
    pub fn colour(&self, main_model: Model) -> Color32 {
        let c = theme::direction_colour(self.direction);
        if self.model == main_model {
            c
        } else {
            c.gamma_multiply(0.55)
        }
    }
}

impl CompareView {
    pub fn new(params: &Params) -> Self {
        Self {
            camera: Camera::default(),
            geom: SphereGeometry::new(params.cable.length_m, params.ship.attach_height_m),
            show_baselines: false,
            controls: ControlsPanel::default(),
        }
    }

    /// The runs this tab flies: `p` as down-loops and as up-loops, and with
    /// [`CompareView::show_baselines`] each again with the other model.
    pub fn runs(&self, p: &Params) -> Vec<Params> {
        let mut runs = compare::directions(p).to_vec();
        if self.show_baselines {
            for i in 0..2 {
                let mut b = runs[i].clone();
                b.model = other_model(p.model);
                runs.push(b);
            }
        }
        runs
    }

    fn controls(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let mut on = self.show_baselines;
        self.controls.ui(ui, shared, actions, |ui| {
            ui.checkbox(&mut on, "each direction's Houska–Diehl baseline too")
                .on_hover_text("Four runs instead of two: restarts the comparison");
            ui.label(
                RichText::new(
                    "Both directions fly every setting here; changing one restarts both. \
                     The direction choice above only matters on the Flight tab.",
                )
                .small(),
            );
        });
        if on != self.show_baselines {
            actions.push(Action::SetCompareBaselines(on));
        }
    }

    /// The sphere on top (`share` of the height), the verdict, curves and table below.
    fn body(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>, share: f32) {
        warnings_banner(ui, shared, actions);
        let h = (ui.available_height() * share).clamp(200.0, 520.0);
        let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), h));
        let mut child = ui.new_child(egui::UiBuilder::new().max_rect(rect));
        self.sphere(&mut child, rect, shared.run);
        ui.advance_cursor_after_rect(rect);
        egui::ScrollArea::vertical()
            .id_salt("compare_scroll")
            .show(ui, |ui| results(ui, shared, actions));
    }

    fn sphere(&mut self, ui: &mut Ui, rect: egui::Rect, run: &LiveRun) {
        let p = run.params();
        let (r, h) = (p.cable.length_m, p.ship.attach_height_m);
        if self.geom.r != r || self.geom.h_a != h {
            self.geom = SphereGeometry::new(r, h);
        }
        let main_model = p.model;
        let scenes: Vec<RunScene> = (0..run.len())
            .map(|i| {
                let sim = run.sim_of(i);
                RunScene {
                    path_points: &sim.path().points,
                    phase_origin: sim.path().phase_origin,
                    out: run.run(i).output(),
                    trail: &run.run(i).trail,
                    colour: RunRole::of(sim.params()).colour(main_model),
                }
            })
            .collect();
        sphere::compare_view(ui, rect, &mut self.camera, &self.geom, p, &scenes);
    }
}

/// The verdict of the live compare run (runs 0 and 1 are down and up).
pub fn live_verdict(run: &LiveRun) -> Verdict {
    compare::verdict(run.run(0).avg.stats.as_ref(), run.run(1).avg.stats.as_ref())
}

/// Verdict, overlaid curves and the side-by-side table.
fn results(ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
    let run = shared.run;
    let main_model = run.params().model;
    let v = live_verdict(run);
    let big = if shared.narrow { 15.0 } else { 17.0 };
    ui.add_space(4.0);
    ui.label(RichText::new(&v.verdict).size(big).strong())
        .on_hover_text(
            "The uncertainty is the standard error of the difference of the two means, from \
             the spread of the per-loop means (docs/MODEL.md, \"Comparing two runs\"). A winner \
             is named only once the difference exceeds twice it.",
        );
    let t = run.output().time_s;
    let left = (run.discard_s() - t).max(0.0);
    if v.loops == 0 && left > 0.0 {
        ui.label(format!(
            "Averaging starts after {:.0} s of flight: {left:.1} s to go.",
            run.discard_s()
        ));
    }
    for i in 0..run.len() {
        if let Some(c) = run.run(i).crashed() {
            let role = RunRole::of(run.sim_of(i).params());
            ui.colored_label(
                theme::BAD,
                format!(
                    "The {} run crashed at {:.1} s: {}",
                    role.label(main_model),
                    c.time_s,
                    c.reason
                ),
            );
        }
    }
    if ui.button("Restart both").clicked() {
        actions.push(Action::Restart);
    }
    ui.separator();
    ui.strong("Phase-averaged traction over the period (band: ±1σ of the loops)");
    let labels: Vec<String> = (0..run.len())
        .map(|i| RunRole::of(run.sim_of(i).params()).label(main_model))
        .collect();
    let curves: Vec<PhaseCurve> = (0..run.len())
        .map(|i| {
            let b: &RunBuffers = run.run(i);
            PhaseCurve {
                name: &labels[i],
                colour: RunRole::of(run.sim_of(i).params()).colour(main_model),
                curve: &b.avg.curve,
                spread: &b.avg.spread,
            }
        })
        .collect();
    phase_plot(ui, "compare_phase", 190.0, &curves);
    ui.separator();
    table(ui, run, &labels);
}

/// Each run's Table-4 numbers side by side.
fn table(ui: &mut Ui, run: &LiveRun, labels: &[String]) {
    let main_model = run.params().model;
    type Cell = fn(&crate::sim::PhaseStats) -> String;
    let rows: [(&str, Cell); 8] = [
        ("mean (kN)", |s| format!("{:.3}", s.mean_n / 1e3)),
        ("max (kN)", |s| format!("{:.3}", s.max_n / 1e3)),
        ("min (kN)", |s| format!("{:.3}", s.min_n / 1e3)),
        ("amplitude (kN)", |s| format!("{:.3}", s.amplitude_n / 1e3)),
        ("amplitude (% of mean)", |s| {
            format!("{:.1}", s.amplitude_pct)
        }),
        ("period (s)", |s| format!("{:.2}", s.period_s)),
        ("loops averaged", |s| format!("{}", s.cycles)),
        ("line fatigue, DEL (kN)", |s| {
            format!("{:.3}", s.del_n / 1e3)
        }),
    ];
    egui::Grid::new("compare_table")
        .striped(true)
        .num_columns(run.len() + 1)
        .spacing([14.0, 3.0])
        .show(ui, |ui| {
            ui.strong("Table 4");
            for (i, l) in labels.iter().enumerate() {
                let c = RunRole::of(run.sim_of(i).params()).colour(main_model);
                ui.strong(RichText::new(l).color(c));
            }
            ui.end_row();
            for (name, cell) in rows {
                ui.label(name);
                for i in 0..run.len() {
                    ui.label(run.run(i).avg.stats.as_ref().map_or("–".into(), cell));
                }
                ui.end_row();
            }
        });
}

impl View for CompareView {
    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let (_, central) = panel_frames(ui);
        let mut open = self.controls.open;
        controls_side(ui, shared, &mut open, |ui| {
            self.controls(ui, shared, actions)
        });
        self.controls.open = open;
        egui::CentralPanel::default()
            .frame(central)
            .show(ui, |ui| self.body(ui, shared, actions, 0.5));
    }

    fn top_bar(&mut self, ui: &mut Ui, shared: &Shared, _actions: &mut Vec<Action>) {
        self.controls.toggle(ui, shared);
    }

    fn live_runs(&self, params: &Params) -> Option<Vec<Params>> {
        Some(self.runs(params))
    }
}
