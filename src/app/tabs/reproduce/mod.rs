//! "Reproduce the paper": the study tab — start the eight runs of
//! [`crate::sim::study::paper_cases`] (one batch job, in `runner`), follow their progress,
//! then, for a student, the answer in plain words (`study_summary`, the only text in colour),
//! and for a researcher Table 4 (published vs simulated) and the findings (collapsed), the
//! phase-averaged curves (Figs. 3–4) and the flown paths on the sphere; below, the
//! Validation section (`validation`), the core's checks against outside evidence run in the
//! user's browser.

pub mod orbit;
mod results;
pub mod runner;
pub mod summary;
pub mod validation;
use results::*;

pub use crate::app::tabs::reproduce::runner::{FlownPath, Study, StudyDone, StudyRunner};

use crate::app::i18n::flight::{signed, Fl};
use crate::app::i18n::num;
use crate::app::i18n::reproduce::Rp;
use crate::app::i18n::study::{case_row, evidence_text, finding_text, mark};

use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::formats::export;
use crate::app::formats::permalink::to_permalink;
use crate::app::i18n::controls::Ctl;
use crate::app::tab::{Action, File, Reply, Shared, Tab, TabInfo, Work};
use crate::app::widgets::panels::panel_frames;
use crate::app::widgets::plots::{phase_plot, PhaseCurve};
use crate::app::widgets::sphere::{
    paint_frame, paint_polyline, Camera, Palette, Projector, SphereGeometry,
};
use crate::app::widgets::theme;
use crate::sim::study::{self, StudyResult, FLOWN_PATH_KEEP_S, WITHIN_PCT};
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Sense, Stroke, Ui};
use serde::Serialize;
use serde_json::Value;
use summary as study_summary;
use web_time::Instant;

/// The tab's key: its name in the link (`view=`), the status and its [`Action::Press`]es.
pub const KEY: &str = "reproduce";

/// The study tab: the study's state and the camera of its paths view, and the Validation
/// section.
pub struct ReproduceView {
    pub state: Study,
    pub validation: validation::Validation,
    camera: Camera,
    /// The pass this tab was last drawn in: a gap means the tab was just opened, and the
    /// run button takes the keyboard focus (P, then Enter or Space, runs the study).
    last_pass: u64,
}

impl Default for ReproduceView {
    fn default() -> Self {
        Self {
            state: Study::Idle,
            validation: validation::Validation::default(),
            camera: Camera {
                yaw_deg: -20.0,
                pitch_deg: 12.0,
                // At 1 the whole wind window fits its view (Projector::new): more cut the
                // sphere's top and left, the ship's label with them.
                zoom: 1.0,
            },
            last_pass: 0,
        }
    }
}

impl ReproduceView {
    /// The camera of the flown paths' sphere (tests: it frames the whole sphere).
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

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

    /// The study's results as a file: the curves (CSV) or everything (JSON).
    fn export(&self, csv: bool) -> Reply {
        let Study::Done(d) = &self.state else {
            return Reply {
                flash: Some(Ctl::StudyFirst.t().into()),
                ..Reply::default()
            };
        };
        let file = if csv {
            let csv = export::study_csv(&d.result);
            File::new("kiteloop-study-curves.csv", "text/csv", csv)
        } else {
            let json = export::study_json(&d.result);
            File::new("kiteloop-study.json", "application/json", json)
        };
        Reply {
            save: Some(file),
            ..Reply::default()
        }
    }

    /// Advance a running study by up to `budget_ms` of wall time.
    pub fn advance(&mut self, budget_ms: f64) {
        let Study::Running(r) = &mut self.state else {
            return;
        };
        let deadline = Instant::now() + std::time::Duration::from_secs_f64(budget_ms / 1e3);
        match r.advance(deadline) {
            Some(Ok(done)) => self.state = Study::Done(Box::new(done)),
            Some(Err(why)) => self.state = Study::Failed(why),
            None => {}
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
    fn header(&mut self, ui: &mut Ui, actions: &mut Vec<Action>) {
        ui.heading(Rp::Heading.t());
        let sim = Params::default().sim;
        let n = study::paper_cases(&Params::default()).len();
        let pass = ui.ctx().cumulative_pass_nr();
        let just_opened = pass > self.last_pass + 1;
        self.last_pass = pass;
        match &self.state {
            Study::Idle | Study::Failed(_) => {
                ui.label(Rp::Intro.fill(&[("n", &(n / 2)), ("s", &num(sim.duration_s, 0))]));
                ui.add_space(4.0);
                if let Study::Failed(e) = &self.state {
                    ui.colored_label(theme::ink(theme::BAD), e);
                }
                let r =
                    ui.button(Rp::RunCases.fill(&[("n", &n)]))
                        .on_hover_text(Rp::RunCasesTip.fill(&[
                            ("n", &n),
                            ("s", &num(sim.duration_s, 0)),
                            ("dt", &crate::app::i18n::numbers::value(sim.dt_s * 1e3)),
                            ("discard", &num(sim.discard_s, 0)),
                        ]));
                if just_opened {
                    r.request_focus();
                }
                if r.clicked() {
                    actions.push(Action::press(KEY, "run"));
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
                    ui.label(Rp::FlightsWhat.fill(&[("n", &n), ("what", &what)]));
                } else {
                    ui.label(Rp::FlightOf.fill(&[("i", &(i + 1)), ("n", &n), ("what", &what)]));
                }
                ui.weak(Rp::LiveWaits.t());
                if ui.button(Rp::Cancel.t()).clicked() {
                    actions.push(Action::press(KEY, "cancel"));
                }
            }
            Study::Done(d) => {
                summary_ui(ui, &d.result);
                ui.add_space(6.0);
                ui.horizontal_wrapped(|ui| {
                    ui.weak(Rp::DoneIn.fill(&[("s", &num(d.wall_s, 1))]));
                    if ui.button(Rp::RunAgain.t()).clicked() {
                        actions.push(Action::press(KEY, "run"));
                    }
                    if ui.button(Rp::ExportCurves.t()).clicked() {
                        actions.push(Action::press(KEY, "export-csv"));
                    }
                    if ui.button(Rp::ExportResults.t()).clicked() {
                        actions.push(Action::press(KEY, "export-json"));
                    }
                });
            }
        }
    }
}

/// The plain-language answer: the verdict (the tab's one coloured text), then the reasons.
fn summary_ui(ui: &mut Ui, r: &StudyResult) {
    let Some(s) = study_summary::summary(r) else {
        ui.label(Rp::NoSummary.t());
        return;
    };
    let col = if s.all_agree {
        theme::ink(theme::GOOD)
    } else {
        theme::ink(theme::CAUTION)
    };
    ui.label(
        RichText::new(&s.verdict)
            .strong()
            .size(ui.text_style_height(&egui::TextStyle::Heading) * 0.85)
            .color(col),
    );
    for line in &s.sentences {
        ui.label(line);
    }
}

impl Tab for ReproduceView {
    /// `view=study`, its older name, still opens it.
    fn info(&self) -> TabInfo {
        TabInfo {
            key: KEY,
            link_names: &["study"],
            label: Ctl::TabReproduceWide.t(),
            short_label: Ctl::TabReproduce.t(),
            tooltip: Ctl::TabReproduceTip.t(),
            shortcut: (egui::Key::P, Ctl::ScReproduce.t()),
            runs_jobs: true,
            chooses_direction: true,
        }
    }

    /// Its link holds only the parameters (the study always flies the paper's).
    fn link(&self, params: &Params) -> String {
        to_permalink(params)
    }

    fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        self.validation.take_link(rest)
    }

    fn link_opened(&mut self, _params: &Params) {
        self.validation.link_opened();
    }

    fn own_controls(&self, _shared: &Shared) -> Vec<Control> {
        let n = study::paper_cases(&Params::default()).len();
        let b = |id: &'static str, label: String, help: String| {
            Control::button(format!("{KEY}-{id}"), label, help, Action::press(KEY, id))
        };
        let mut out = match &self.state {
            Study::Idle | Study::Failed(_) => {
                vec![b("run", Rp::RunCases.fill(&[("n", &n)]), String::new())]
            }
            Study::Running(_) => vec![b("cancel", Rp::Cancel.t().into(), String::new())],
            Study::Done(_) => vec![
                b("run", Rp::RunAgain.t().into(), String::new()),
                b("export-csv", Rp::ExportCurves.t().into(), String::new()),
                b("export-json", Rp::ExportResults.t().into(), String::new()),
            ],
        };
        out.extend(self.validation.control());
        out
    }

    fn on_action(&mut self, action: &Action, _params: &Params) -> Option<Reply> {
        let Action::Press { id, .. } = action else {
            return None;
        };
        match *id {
            "run" => Some(Reply {
                show: self.start(),
                ..Reply::default()
            }),
            "cancel" => {
                self.state = Study::Idle;
                Some(Reply {
                    flash: Some(Ctl::StudyCancelled.t().into()),
                    ..Reply::default()
                })
            }
            "export-csv" | "export-json" => Some(self.export(*id == "export-csv")),
            "checks" => {
                self.validation.start();
                Some(Reply::default())
            }
            _ => None,
        }
    }

    /// The study or the checks while either runs; on workers only if every job under way
    /// is (a job stepped on this thread needs the frames).
    fn work(&self) -> Option<Work> {
        let progress = ReproduceView::progress(self).or_else(|| self.validation.progress())?;
        let study = self.state.in_workers();
        let checks = self.validation.in_workers();
        let in_workers = match (self.state.is_running(), self.validation.running()) {
            (true, true) => study && checks,
            (true, false) => study,
            (false, true) => checks,
            (false, false) => false,
        };
        Some(Work {
            progress,
            in_workers,
        })
    }

    /// The checks first (a few frames), then the study with what is left of the budget.
    fn advance(&mut self, budget_ms: f64, _front: bool) {
        let t0 = Instant::now();
        self.validation.advance(budget_ms);
        let left = budget_ms - t0.elapsed().as_secs_f64() * 1e3;
        ReproduceView::advance(self, left.max(1.0));
    }

    fn status(&self, _run: Option<&LiveRun>) -> Option<Value> {
        serde_json::to_value(self.state.status()).ok()
    }

    /// The Validation section at the top level (`validation`), as its contract names it.
    fn status_parts(&self) -> Vec<(&'static str, Value)> {
        vec![("validation", self.validation.status())]
    }

    fn ui(&mut self, ui: &mut Ui, _shared: &Shared, actions: &mut Vec<Action>) {
        let (_, central) = panel_frames(ui);
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            egui::ScrollArea::vertical()
                .id_salt("study_scroll")
                .show(ui, |ui| {
                    self.header(ui, actions);
                    if let Study::Done(d) = &self.state {
                        ui.separator();
                        egui::CollapsingHeader::new(Rp::NumbersSection.t())
                            .id_salt("table4_section")
                            .default_open(false)
                            .show(ui, |ui| results_table(ui, &d.result));
                        egui::CollapsingHeader::new(Rp::FindingsSection.t())
                            .id_salt("findings_section")
                            .default_open(false)
                            .show(ui, |ui| findings(ui, &d.result));
                        ui.separator();
                        ui.strong(Rp::CurvesTitle.t());
                        curves_grid(ui, &d.result);
                        ui.separator();
                        ui.strong(Rp::PathsTitle.fill(&[("s", &num(FLOWN_PATH_KEEP_S, 0))]));
                        paths_view(ui, &mut self.camera, d);
                    }
                    ui.separator();
                    self.validation.ui(ui);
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
