//! The paper's study in progress: the eight runs of [`crate::sim::study::paper_cases`] as
//! one [`Job`] (on the worker pool, or stepped a few milliseconds per frame on this thread),
//! and the finished study with each run's flown path (drawn by the study view).

use crate::app::engine::job::{Job, JobState};
use crate::app::i18n::common::Common;
use crate::app::i18n::reproduce::Rp;
use crate::app::i18n::study::case_row;
use crate::sim::study::{self, CaseResult, StudyResult};
use crate::sim::{ParamErrors, Params};
use glam::DVec3;
use web_time::Instant;

/// One flown path: case, direction, model and positions (m).
#[derive(Clone, Debug)]
pub struct FlownPath {
    pub case: String,
    pub direction: String,
    pub model: String,
    pub points: Vec<DVec3>,
}

/// The eight runs in progress: a [`Job`] of the study's batch, and what the study view
/// needs of them once they are all in.
pub struct StudyRunner {
    cases: Vec<(String, Params)>,
    job: Job,
    base: Params,
}

/// The finished study.
pub struct StudyDone {
    pub result: StudyResult,
    pub paths: Vec<FlownPath>,
    pub wall_s: f64,
    pub base: Params,
}

/// State of the study.
#[derive(Default)]
pub enum Study {
    #[default]
    Idle,
    Running(Box<StudyRunner>),
    Done(Box<StudyDone>),
    Failed(String),
}

impl StudyRunner {
    /// Start the eight runs on top of `base` (the paper's parameters by default).
    pub fn new(base: &Params) -> Result<Self, ParamErrors> {
        let cases = study::paper_cases(base);
        // Validate all up front so a bad base fails now, not after minutes.
        for (_, p) in &cases {
            crate::sim::keys::validate(p)?;
        }
        Ok(Self {
            cases,
            job: Job::start(crate::sim::batch::paper_batch(base, 0)),
            base: base.clone(),
        })
    }

    /// Workers the study runs on (0: on the page).
    pub fn workers(&self) -> usize {
        self.job.workers()
    }

    /// True when the cases run on worker threads.
    pub fn in_workers(&self) -> bool {
        self.workers() > 0
    }

    /// Overall progress in [0, 1].
    pub fn progress(&self) -> f64 {
        self.job.progress()
    }

    /// Index and description of the run in progress (on workers: of the runs in progress).
    pub fn current(&self) -> (usize, String) {
        let now = self.job.in_progress();
        let done = self.job.finished();
        let last = self.cases.len() - 1;
        if self.in_workers() {
            let names: Vec<String> = now
                .iter()
                .map(|&i| run_name(&self.cases[i].0, &self.cases[i].1))
                .collect();
            return (
                done.min(last),
                Rp::WorkersRunning.fill(&[
                    ("done", &done),
                    ("names", &names.join(Rp::And.t())),
                    ("n", &self.workers()),
                ]),
            );
        }
        let i = now.first().copied().unwrap_or(done).min(last);
        (i, run_name(&self.cases[i].0, &self.cases[i].1))
    }

    /// Run until `deadline`; the finished study after the last run, or why a run failed.
    pub fn advance(&mut self, deadline: Instant) -> Option<Result<StudyDone, String>> {
        self.job.advance(deadline);
        if let Some(why) = self
            .job
            .outcomes()
            .iter()
            .flatten()
            .find_map(|o| o.as_ref().err())
        {
            return Some(Err(why.clone()));
        }
        if self.job.state() != JobState::Done {
            return None;
        }
        let wall_s = self.job.elapsed_s();
        let (results, paths): (Vec<_>, Vec<_>) =
            (self.job.take_outcomes().into_iter().zip(&self.cases))
                .map(|(o, (case, _))| {
                    let r = o.and_then(Result::ok).expect("every run finished");
                    let path = FlownPath {
                        case: case.clone(),
                        direction: r.report.direction.clone(),
                        model: r.report.model.clone(),
                        points: r.path,
                    };
                    let result = CaseResult {
                        case: case.clone(),
                        run: r.report,
                    };
                    (result, path)
                })
                .unzip();
        Some(Ok(StudyDone {
            result: study::assemble(results),
            paths,
            wall_s,
            base: self.base.clone(),
        }))
    }
}

/// A run of the study in the current language: "centred down-loops, seed".
fn run_name(case: &str, p: &Params) -> String {
    Rp::RunName.fill(&[
        ("row", &case_row(case, p.path.direction.as_str())),
        ("model", &Common::model(p.model).t()),
    ])
}

impl Study {
    pub fn is_running(&self) -> bool {
        matches!(self, Study::Running(_))
    }
    /// True while the study runs on worker threads.
    pub fn in_workers(&self) -> bool {
        matches!(self, Study::Running(r) if r.in_workers())
    }
}
