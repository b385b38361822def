//! "Reproduce the paper": the study tab — start the eight runs of
//! [`crate::sim::study::paper_cases`] (stepped in `study_runner`), follow their progress,
//! then Table 4 (published vs simulated), the findings, the phase-averaged curves
//! (Figs. 3–4) and the flown paths on the sphere.

pub use super::study_runner::{FlownPath, Study, StudyDone, StudyRunner};
use crate::sim::fatigue::DEL_TIP;

use super::layout::panel_frames;
use super::plots::{phase_plot, PhaseCurve};
use super::sphere::{paint_frame, paint_polyline, Camera, Palette, Projector, SphereGeometry};
use super::{theme, Action, ExportKind, Shared, View};
use crate::sim::study::{self, StudyResult, FLOWN_PATH_KEEP_S, WITHIN_PCT};
use crate::sim::{Direction, Model, Params};
use egui::{Color32, RichText, Sense, Stroke, Ui};
use serde::Serialize;
use web_time::Instant;

/// A deviation up to this from the published value is amber (beyond it red), %.
pub const NEAR_PCT: f64 = 10.0;

/// Colour of a deviation from the published value: within [`WITHIN_PCT`] green,
/// [`NEAR_PCT`] amber, else red.
pub fn deviation_colour(dev_pct: f64) -> Color32 {
    let d = dev_pct.abs();
    if d <= WITHIN_PCT {
        theme::GOOD
    } else if d <= NEAR_PCT {
        theme::CAUTION
    } else {
        theme::BAD
    }
}

/// The study tab: the study's state and the camera of its paths view.
pub struct StudyView {
    pub state: Study,
    camera: Camera,
}

impl Default for StudyView {
    fn default() -> Self {
        Self {
            state: Study::Idle,
            camera: Camera {
                yaw_deg: -20.0,
                pitch_deg: 12.0,
                zoom: 1.3,
            },
        }
    }
}

impl StudyView {
    /// Start the eight runs on the paper's parameters. False (and the error shown) if
    /// they cannot start.
    pub fn start(&mut self) -> bool {
        match StudyRunner::new(&Params::default()) {
            Ok(r) => {
                self.state = Study::Running(Box::new(r));
                true
            }
            Err(e) => {
                self.state = Study::Failed(e.to_string());
                false
            }
        }
    }

    /// Advance a running study by up to `budget_ms` of wall time.
    pub fn advance(&mut self, budget_ms: f64) {
        let Study::Running(r) = &mut self.state else {
            return;
        };
        let deadline = Instant::now() + std::time::Duration::from_secs_f64(budget_ms / 1e3);
        if let Some(done) = r.advance(deadline) {
            self.state = Study::Done(Box::new(done));
        }
    }

    /// Progress of a running study in [0, 1] (None unless one runs).
    pub fn progress(&self) -> Option<f64> {
        match &self.state {
            Study::Running(r) => Some(r.progress()),
            _ => None,
        }
    }

    /// The intro, the start/cancel/export buttons and the progress.
    fn header(&self, ui: &mut Ui, actions: &mut Vec<Action>) {
        ui.heading("Reproduce the paper: Table 4 and Figs. 3–4");
        let sim = Params::default().sim;
        let n = study::paper_cases(&Params::default()).len();
        ui.label(format!(
            "Runs the paper's {n} cases — centred and off-centre figure, down- and up-loops, \
             each with the seed model and the Houska–Diehl baseline — for {:.0} s each at dt = {} ms \
             (the first {:.0} s discarded), with the paper's parameters (Tables 1–3). In the browser \
             the runs share a pool of worker threads, one per core but one (otherwise they take a \
             few milliseconds of each frame); the app stays usable.",
            sim.duration_s,
            sim.dt_s * 1e3,
            sim.discard_s,
        ));
        ui.add_space(6.0);
        match &self.state {
            Study::Idle | Study::Failed(_) => {
                if let Study::Failed(e) = &self.state {
                    ui.colored_label(theme::BAD, e);
                }
                if ui
                    .button(format!("Run the {n} cases"))
                    .on_hover_text(format!(
                        "{n} × {:.0} s of simulated flight (key P)",
                        sim.duration_s
                    ))
                    .clicked()
                {
                    actions.push(Action::StartStudy);
                }
            }
            Study::Running(r) => {
                let (i, what) = r.current();
                ui.add(
                    egui::ProgressBar::new(r.progress() as f32)
                        .show_percentage()
                        .desired_width(ui.available_width().min(500.0)),
                );
                if r.in_workers() {
                    ui.label(format!("{n} runs: {what}"));
                } else {
                    ui.label(format!("Run {} of {n}: {what}", i + 1));
                }
                ui.weak("The live flight waits while the study runs on this tab.");
                if ui.button("Cancel").clicked() {
                    actions.push(Action::CancelStudy);
                }
            }
            Study::Done(d) => {
                ui.horizontal_wrapped(|ui| {
                    ui.label(format!("Done in {:.1} s of wall time.", d.wall_s));
                    if ui.button("Run again").clicked() {
                        actions.push(Action::StartStudy);
                    }
                    if ui.button("Export curves (CSV)").clicked() {
                        actions.push(Action::Export(ExportKind::StudyCsv));
                    }
                    if ui.button("Export results (JSON)").clicked() {
                        actions.push(Action::Export(ExportKind::StudyJson));
                    }
                });
            }
        }
    }
}

impl View for StudyView {
    fn ui(&mut self, ui: &mut Ui, _shared: &Shared, actions: &mut Vec<Action>) {
        let (_, central) = panel_frames(ui);
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("study_scroll")
                .show(ui, |ui| {
                    self.header(ui, actions);
                    if let Study::Done(d) = &self.state {
                        ui.separator();
                        results_table(ui, &d.result);
                        ui.separator();
                        findings(ui, &d.result);
                        ui.separator();
                        ui.strong(
                            "Phase-averaged traction over the period (Figs. 3–4): seed vs Houska–Diehl",
                        );
                        curves_grid(ui, &d.result);
                        ui.separator();
                        ui.strong(format!(
                            "Flown paths on the sphere (last {FLOWN_PATH_KEEP_S:.0} s of each seed-model run)"
                        ));
                        paths_view(ui, &mut self.camera, d);
                    }
                });
        });
    }
}

/// The study's part of the status element (`study`).
#[derive(Serialize)]
#[serde(tag = "state", rename_all = "lowercase")]
pub enum StudyStatus<'a> {
    /// Not started (or cancelled).
    Idle,
    Running {
        /// Overall progress in [0, 1].
        progress: f64,
        /// Index of the case in progress in [`study::paper_cases`]' order.
        case: usize,
        /// True when the cases run on worker threads.
        in_workers: bool,
    },
    Done {
        /// Wall time of the whole study, s.
        wall_s: f64,
        /// Table-4 rows whose mean traction is within [`WITHIN_PCT`] of the paper's.
        rows_within_3pct: usize,
        /// The paper's findings this study reproduced.
        findings_reproduced: usize,
        /// Each run's phase-averaged mean traction, in the study's order.
        runs: Vec<StudyRunStatus<'a>>,
    },
    Failed {
        /// Why the study could not start.
        error: &'a str,
    },
}

/// One finished study run in the status element.
#[derive(Serialize)]
pub struct StudyRunStatus<'a> {
    /// Case name ("centred", "off-centre").
    pub case: &'a str,
    /// Loop direction ("down", "up").
    pub direction: &'a str,
    /// Aerodynamic model ("seed", "houska-diehl").
    pub model: &'a str,
    /// Phase-averaged mean traction, N.
    pub mean_traction_n: f64,
    /// The run's exact bits (to compare with native and Node runs, tests/core.rs).
    pub fingerprint: study::Fingerprint,
}

impl Study {
    /// For the status element.
    pub fn status(&self) -> StudyStatus<'_> {
        match self {
            Study::Idle => StudyStatus::Idle,
            Study::Running(r) => StudyStatus::Running {
                progress: r.progress(),
                case: r.current().0,
                in_workers: r.in_workers(),
            },
            Study::Done(d) => StudyStatus::Done {
                wall_s: d.wall_s,
                rows_within_3pct: d
                    .result
                    .comparison
                    .iter()
                    .filter(|c| c.mean_dev_pct.abs() <= WITHIN_PCT)
                    .count(),
                findings_reproduced: d.result.findings.iter().filter(|f| f.reproduced).count(),
                runs: d
                    .result
                    .cases
                    .iter()
                    .map(|c| StudyRunStatus {
                        case: &c.case,
                        direction: &c.run.direction,
                        model: &c.run.model,
                        mean_traction_n: c.run.mean_traction_n,
                        fingerprint: study::fingerprint_of(
                            (c.run.cycles > 0).then_some(c.run.mean_traction_n),
                            &c.run.phase_curve_n,
                        ),
                    })
                    .collect(),
            },
            Study::Failed(e) => StudyStatus::Failed { error: e },
        }
    }
}

fn results_table(ui: &mut Ui, r: &StudyResult) {
    ui.strong("Table 4: phase-averaged cable traction, paper vs simulation (seed model)");
    ui.label(format!("Each cell: published / simulated (deviation). Green within {WITHIN_PCT} %, amber within {NEAR_PCT} %, red beyond."));
    egui::ScrollArea::horizontal()
        .id_salt("table4_scroll")
        .show(ui, |ui| {
            egui::Grid::new("table4")
                .striped(true)
                .spacing([14.0, 4.0])
                .show(ui, |ui| {
                    for h in [
                        "case",
                        "mean (kN)",
                        "max (kN)",
                        "min (kN)",
                        "amplitude (kN)",
                        "amplitude (%)",
                        "H–D mean (kN)",
                        "period (s)",
                        "loops",
                        "DEL (kN)",
                    ] {
                        ui.strong(h);
                    }
                    ui.end_row();
                    for c in &r.comparison {
                        let Some(run) = r.run(&c.case, &c.direction, "seed") else {
                            continue;
                        };
                        let hd = r.run(&c.case, &c.direction, "houska-diehl");
                        let p = &c.published;
                        ui.label(format!("{} {}-loops", c.case, c.direction));
                        let cell = |ui: &mut Ui, published: f64, sim: f64, dev: f64| {
                            ui.label(
                                RichText::new(format!("{published:.3} / {sim:.3} ({dev:+.1} %)"))
                                    .color(deviation_colour(dev)),
                            );
                        };
                        cell(ui, p.mean_kn, run.mean_traction_n / 1e3, c.mean_dev_pct);
                        cell(ui, p.max_kn, run.max_traction_n / 1e3, c.max_dev_pct);
                        cell(ui, p.min_kn, run.min_traction_n / 1e3, c.min_dev_pct);
                        cell(
                            ui,
                            p.amplitude_kn,
                            run.amplitude_n / 1e3,
                            c.amplitude_dev_pct,
                        );
                        ui.label(format!("{:.1} / {:.1}", p.amplitude_pct, run.amplitude_pct));
                        ui.label(
                            hd.map_or("–".into(), |h| format!("{:.3}", h.mean_traction_n / 1e3)),
                        );
                        ui.label(format!("{:.2}", run.period_s));
                        ui.label(format!("{}", run.cycles));
                        ui.label(format!("{:.3}", run.del_n / 1e3))
                            .on_hover_text(DEL_TIP);
                        ui.end_row();
                        if let Some(cr) = &run.crashed {
                            ui.colored_label(theme::BAD, format!("crashed: {cr}"));
                            ui.end_row();
                        }
                    }
                });
        });
    let within = r
        .comparison
        .iter()
        .filter(|c| c.mean_dev_pct.abs() <= WITHIN_PCT)
        .count();
    ui.label(format!(
        "Mean traction within {WITHIN_PCT} % of the paper: {within} of {} rows.",
        r.comparison.len()
    ));
}

fn findings(ui: &mut Ui, r: &StudyResult) {
    ui.strong("The paper's findings");
    for f in &r.findings {
        ui.horizontal_wrapped(|ui| {
            let (mark, col) = if f.reproduced {
                ("reproduced", theme::GOOD)
            } else {
                ("NOT reproduced", theme::BAD)
            };
            ui.label(RichText::new(mark).color(col).strong());
            ui.label(&f.finding);
        })
        .response
        .on_hover_text(&f.evidence);
        ui.label(RichText::new(&f.evidence).small().weak());
    }
}

fn curves_grid(ui: &mut Ui, r: &StudyResult) {
    let w = ui.available_width();
    let cols = if w > 700.0 { 2 } else { 1 };
    let pw = (w / cols as f32 - 12.0).max(200.0);
    egui::Grid::new("study_curves")
        .num_columns(cols)
        .show(ui, |ui| {
            let mut k = 0;
            for (case, _) in study::FIGURE_POSITIONS {
                for dir in study::DIRECTIONS.map(Direction::as_str) {
                    ui.vertical(|ui| {
                        ui.set_width(pw);
                        ui.label(format!("{case}, {dir}-loops"));
                        let (s, h) = r.curves(case, dir);
                        phase_plot(
                            ui,
                            &format!("study_{case}_{dir}"),
                            170.0,
                            &[
                                PhaseCurve {
                                    name: theme::model_name(Model::Seed),
                                    colour: theme::MODEL_SEED,
                                    curve: s,
                                    spread: &[],
                                },
                                PhaseCurve {
                                    name: theme::model_name(Model::HouskaDiehl),
                                    colour: theme::MODEL_HD,
                                    curve: h,
                                    spread: &[],
                                },
                            ],
                        );
                    });
                    k += 1;
                    if k % cols == 0 {
                        ui.end_row();
                    }
                }
            }
        });
}

fn paths_view(ui: &mut Ui, cam: &mut Camera, d: &StudyDone) {
    let w = ui.available_width().min(700.0);
    let (rect, resp) = ui.allocate_exact_size(egui::vec2(w, w * 0.6), Sense::drag());
    if resp.dragged() {
        cam.orbit(resp.drag_delta(), 1.0);
    }
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    let r = d.base.cable.length_m;
    let h_a = d.base.ship.attach_height_m;
    let geom = SphereGeometry::new(r, h_a);
    let pr = Projector::new(cam, rect, r, h_a);
    paint_frame(&painter, &pr, &geom, &pal, None);
    let mut legend = Vec::new();
    for (k, p) in d.paths.iter().filter(|p| p.model == "seed").enumerate() {
        let col = theme::CASE_COLOURS[k % theme::CASE_COLOURS.len()];
        paint_polyline(
            &painter,
            &pr,
            p.points.iter().copied(),
            false,
            Stroke::new(2.0, col),
        );
        legend.push((format!("{} {}-loops", p.case, p.direction), col));
    }
    let mut y = rect.top() + 8.0;
    for (name, col) in legend {
        painter.line_segment(
            [
                egui::pos2(rect.left() + 10.0, y + 6.0),
                egui::pos2(rect.left() + 28.0, y + 6.0),
            ],
            Stroke::new(3.0, col),
        );
        painter.text(
            egui::pos2(rect.left() + 34.0, y),
            egui::Align2::LEFT_TOP,
            name,
            egui::FontId::proportional(12.0),
            pal.text,
        );
        y += 16.0;
    }
}
