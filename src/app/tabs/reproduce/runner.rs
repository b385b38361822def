//! The paper's study in progress: the eight runs of [`crate::sim::study::paper_cases`]
//! stepped a few milliseconds per frame on this thread, or on a pool of Web Workers, and the
//! finished study with each run's flown path (drawn by `study_view`).

use crate::app::engine::live::Ring;
use crate::app::i18n::explore::Ex;
use crate::app::i18n::reproduce::Rp;
use crate::app::i18n::study::case_row;
use crate::sim::report::RunReport;
use crate::sim::study::{self, CaseResult, StudyResult};
use crate::sim::study::{FLOWN_PATH_EVERY_S as PATH_EVERY_S, FLOWN_PATH_KEEP_S as PATH_KEEP_S};
use crate::sim::{ParamErrors, Params, Simulation};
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

/// The eight runs in progress.
pub struct StudyRunner {
    cases: Vec<(String, Params)>,
    idx: usize,
    sim: Simulation,
    case_steps: u64,
    case_started: Instant,
    started: Instant,
    results: Vec<CaseResult>,
    paths: Vec<FlownPath>,
    trail: Ring<DVec3>,
    next_trail_t: f64,
    base: Params,
    /// On the web: the cases run as a batch job on the worker pool.
    #[cfg(target_arch = "wasm32")]
    pool: Option<crate::app::engine::worker::BatchPool>,
    #[cfg(target_arch = "wasm32")]
    pooled: Vec<Option<(CaseResult, FlownPath)>>,
}

/// The batch job number of the study (its only job on its pool).
#[cfg(target_arch = "wasm32")]
const STUDY_JOB: u64 = 1;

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
    /// Set up the eight runs on top of `base` (the paper's parameters by default).
    pub fn new(base: &Params) -> Result<Self, ParamErrors> {
        let cases = study::paper_cases(base);
        let first = Simulation::new(cases[0].1.clone())?;
        // Validate all up front so a bad base fails now, not after minutes.
        for (_, p) in &cases[1..] {
            crate::sim::keys::validate(p)?;
        }
        let steps = (cases[0].1.sim.duration_s / cases[0].1.sim.dt_s).round() as u64;
        let n = cases.len();
        let now = Instant::now();
        Ok(Self {
            cases,
            idx: 0,
            sim: first,
            case_steps: steps,
            case_started: now,
            started: now,
            results: Vec::with_capacity(n),
            paths: Vec::with_capacity(n),
            trail: Ring::new((PATH_KEEP_S / PATH_EVERY_S) as usize),
            next_trail_t: 0.0,
            base: base.clone(),
            #[cfg(target_arch = "wasm32")]
            pool: crate::app::engine::worker::BatchPool::start(study::paper_batch(base, STUDY_JOB)),
            #[cfg(target_arch = "wasm32")]
            pooled: vec![None; n],
        })
    }

    /// Workers the study runs on (0: on the page).
    pub fn workers(&self) -> usize {
        #[cfg(target_arch = "wasm32")]
        if let Some(p) = &self.pool {
            return p.size();
        }
        0
    }

    /// True when the cases run on worker threads.
    pub fn in_workers(&self) -> bool {
        #[cfg(target_arch = "wasm32")]
        {
            self.pool.is_some()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            false
        }
    }

    /// Collect what the workers finished; the study once all are in. A failed pool is
    /// dropped and the study restarts on this thread.
    #[cfg(target_arch = "wasm32")]
    fn poll_pool(&mut self) -> Option<StudyDone> {
        let pool = self.pool.as_ref()?;
        let (results, error) = pool.take();
        for r in results {
            let Some((case, _)) = self.cases.get(r.index) else {
                continue;
            };
            let result = CaseResult {
                case: case.clone(),
                run: r.report,
            };
            let path = FlownPath {
                case: case.clone(),
                direction: result.run.direction.clone(),
                model: result.run.model.clone(),
                points: r.path,
            };
            if let Some(slot) = self.pooled.get_mut(r.index) {
                *slot = Some((result, path));
            }
        }
        if let Some(e) = error {
            web_sys::console::warn_1(
                &format!("kiteloop: {e}; running the study on the page").into(),
            );
            self.pool = None;
            return None;
        }
        if self.pooled.iter().all(Option::is_some) {
            let (results, paths): (Vec<_>, Vec<_>) = self
                .pooled
                .iter_mut()
                .map(|x| x.take().expect("all in"))
                .unzip();
            self.pool = None;
            return Some(StudyDone {
                result: study::assemble(results),
                paths,
                wall_s: self.started.elapsed().as_secs_f64(),
                base: self.base.clone(),
            });
        }
        None
    }

    /// Overall progress in [0, 1].
    pub fn progress(&self) -> f64 {
        #[cfg(target_arch = "wasm32")]
        if let Some(p) = &self.pool {
            return p.progress();
        }
        let n = self.cases.len() as f64;
        (self.idx as f64 + self.sim.steps() as f64 / self.case_steps.max(1) as f64) / n
    }

    /// Index and description of the run in progress.
    pub fn current(&self) -> (usize, String) {
        #[cfg(target_arch = "wasm32")]
        if let Some(pool) = &self.pool {
            let now = pool.in_progress();
            let done = self.pooled.iter().filter(|x| x.is_some()).count();
            let names: Vec<String> = now
                .iter()
                .map(|&i| run_name(&self.cases[i].0, &self.cases[i].1))
                .collect();
            return (
                done.min(self.cases.len() - 1),
                Rp::WorkersRunning.fill(&[
                    ("done", &done),
                    ("names", &names.join(Rp::And.t())),
                    ("n", &pool.size()),
                ]),
            );
        }
        (
            self.idx,
            run_name(&self.cases[self.idx].0, self.sim.params()),
        )
    }

    /// Step until `deadline`; returns the finished study after the last run.
    pub fn advance(&mut self, deadline: Instant) -> Option<StudyDone> {
        #[cfg(target_arch = "wasm32")]
        if self.pool.is_some() {
            return self.poll_pool();
        }
        loop {
            let keep_from = self.sim.params().sim.duration_s - PATH_KEEP_S;
            let mut finished = false;
            for _ in 0..500 {
                if self.sim.steps() >= self.case_steps {
                    finished = true;
                    break;
                }
                match self.sim.step() {
                    Ok(o) => {
                        if o.time_s >= keep_from && o.time_s >= self.next_trail_t {
                            self.next_trail_t = o.time_s + PATH_EVERY_S - 1e-9;
                            self.trail.push(o.position);
                        }
                    }
                    Err(_) => {
                        finished = true;
                        break;
                    }
                }
            }
            if finished && self.finish_case() {
                return Some(StudyDone {
                    result: study::assemble(std::mem::take(&mut self.results)),
                    paths: std::mem::take(&mut self.paths),
                    wall_s: self.started.elapsed().as_secs_f64(),
                    base: self.base.clone(),
                });
            }
            if Instant::now() >= deadline {
                return None;
            }
        }
    }

    /// Record the finished run and start the next. True when all are done.
    fn finish_case(&mut self) -> bool {
        let p = self.sim.params().clone();
        let summary = self.sim.summary();
        let wall = self.case_started.elapsed().as_secs_f64();
        self.results.push(CaseResult {
            case: self.cases[self.idx].0.clone(),
            run: RunReport::new(&p, &summary, wall),
        });
        self.paths.push(FlownPath {
            case: self.cases[self.idx].0.clone(),
            direction: p.path.direction.as_str().into(),
            model: p.model.as_str().into(),
            points: self.trail.iter().copied().collect(),
        });
        self.trail.clear();
        self.next_trail_t = 0.0;
        self.idx += 1;
        if self.idx >= self.cases.len() {
            return true;
        }
        let next = self.cases[self.idx].1.clone();
        self.case_steps = (next.sim.duration_s / next.sim.dt_s).round() as u64;
        // Validated in `new`.
        self.sim = Simulation::new(next).expect("validated study case");
        self.case_started = Instant::now();
        false
    }
}

/// A run of the study in the current language: "centred down-loops, seed".
fn run_name(case: &str, p: &Params) -> String {
    Rp::RunName.fill(&[
        ("row", &case_row(case, p.path.direction.as_str())),
        ("model", &Ex::model(p.model).t()),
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
