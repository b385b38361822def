//! The status line: a sentence for people and screen readers, and a JSON state for tests,
//! both written to the page's `#kite-status` element (see `web.rs`) about four times a
//! second; plus the frame-rate and simulation-rate meter.

use super::explore_view::ExploreStatus;
use super::i18n::common::Common;
use super::i18n::{kn, num};
use super::state::LiveRun;
use super::study_view::StudyStatus;
use super::KiteApp;
use crate::sim::{Crash, Direction, Model};
use serde::Serialize;
use serde_json::Value;
use web_time::Instant;

/// Frames per second and simulated seconds per wall second, over windows of about 1 s.
#[derive(Clone, Debug)]
pub struct Meter {
    start: Instant,
    frames: u32,
    sim_s: f64,
    work: [f64; 3],
    pub fps: f64,
    pub sim_rate_x: f64,
    /// Mean per frame over the last window, ms: simulating, building the UI (without
    /// simulating), and eframe's whole frame (logic + tessellation + paint; the previous frame).
    pub sim_ms: f64,
    pub ui_ms: f64,
    pub cpu_ms: f64,
}

impl Meter {
    pub fn new(now: Instant) -> Self {
        Self {
            start: now,
            frames: 0,
            sim_s: 0.0,
            work: [0.0; 3],
            fps: 0.0,
            sim_rate_x: 0.0,
            sim_ms: 0.0,
            ui_ms: 0.0,
            cpu_ms: 0.0,
        }
    }
    /// Add one frame's work: simulating, building the UI, and eframe's total (ms).
    pub fn work(&mut self, sim_ms: f64, ui_ms: f64, cpu_ms: f64) {
        self.work[0] += sim_ms;
        self.work[1] += ui_ms;
        self.work[2] += cpu_ms;
    }
    /// Count one frame that advanced the simulation by `sim_s` seconds.
    pub fn tick(&mut self, now: Instant, sim_s: f64) {
        self.frames += 1;
        self.sim_s += sim_s;
        let dt = now.duration_since(self.start).as_secs_f64();
        if dt >= 1.0 {
            self.fps = self.frames as f64 / dt;
            self.sim_rate_x = self.sim_s / dt;
            let n = self.frames.max(1) as f64;
            self.sim_ms = self.work[0] / n;
            self.ui_ms = self.work[1] / n;
            self.cpu_ms = self.work[2] / n;
            self.work = [0.0; 3];
            self.frames = 0;
            self.sim_s = 0.0;
            self.start = now;
        }
    }
}

/// The status sentence in the page's language, e.g. "Flying down-loops (the paper's model)
/// at t = 35.5 s; traction 1.57 kN; mean 1.71 kN over 2 loops".
pub fn sentence(run: &LiveRun, running: bool) -> String {
    let p = run.params();
    let o = run.output();
    if let Some(c) = run.crashed() {
        let reason = super::i18n::crash::reason_text(c);
        return Common::StatusCrashed.fill(&[("t", &num(c.time_s, 1)), ("reason", &reason)]);
    }
    let dir = match p.path.direction {
        Direction::Down => Common::DirDown,
        Direction::Up => Common::DirUp,
    };
    let model = match p.model {
        Model::Seed => Common::ModelSeed,
        Model::HouskaDiehl => Common::ModelHd,
    };
    let avg = match &run.run(0).avg.stats {
        Some(s) => Common::StatusAveraged.fill(&[("mean", &kn(s.mean_n)), ("n", &s.cycles)]),
        None => Common::StatusNotYet.fill(&[("t", &num(run.discard_s(), 0))]),
    };
    let msg = if running {
        Common::StatusFlying
    } else {
        Common::StatusPaused
    };
    msg.fill(&[
        ("dir", &dir.t()),
        ("model", &model.t()),
        ("t", &num(o.time_s, 1)),
        ("traction", &kn(o.traction_n)),
        ("avg", &avg),
    ])
}

/// The machine-readable state of the app: the `data-state` attribute of `#kite-status`,
/// read by the end-to-end tests (e2e/run.mjs). Every key is part of that contract.
#[derive(Serialize)]
pub struct Status<'a> {
    /// Simulated time of the live run, s.
    pub sim_time_s: f64,
    /// Cable traction now, N.
    pub traction_n: f64,
    /// Loop direction of the live run ("down", "up").
    pub direction: &'a str,
    /// Aerodynamic model of the live run ("seed", "houska-diehl").
    pub model: &'a str,
    /// True while the simulation plays.
    pub running: bool,
    /// Loops in the phase average (0 before the first).
    pub cycles: usize,
    /// Phase-averaged mean traction, N; the running mean until a loop is averaged.
    pub mean_traction_n: f64,
    /// Mean traction since the run's start, N.
    pub running_mean_traction_n: f64,
    /// The live run's crash, or null.
    pub crashed: Option<CrashStatus>,
    /// Warnings about the permalink or an import (each names the bad key).
    pub warnings: &'a [String],
    /// Frames drawn since the app started.
    pub frames: u64,
    /// Simulation steps of the live run.
    pub steps: u64,
    /// The speed setting ("x1", "x10", "x100", "max").
    pub speed: &'static str,
    /// Simulated seconds per wall second, over the last second.
    pub sim_rate_x: f64,
    /// Frames per second, over the last second.
    pub fps: f64,
    /// Size of the page's wasm memory, bytes (null natively).
    pub wasm_memory_bytes: Option<u64>,
    /// True when the live run steps in a Web Worker.
    pub worker: bool,
    /// Size of the worker's wasm memory, bytes (null without a worker).
    pub worker_memory_bytes: Option<f64>,
    /// Steps the worker has been asked for and not yet sent back.
    pub worker_backlog_steps: u64,
    /// Whether the worker has caught up after a pause (null without a worker).
    pub worker_settled: Option<bool>,
    /// Simulation steps of the baseline run.
    pub baseline_steps: u64,
    /// Where a frame's time goes.
    pub frame_ms: FrameMs,
    /// Flight time before averaging starts, s.
    pub discard_s: f64,
    /// The baseline run (the other model, flying alongside).
    pub baseline: BaselineStatus<'a>,
    /// Times the run was restarted.
    pub restarts: u64,
    /// The permalink of the current parameters (without `#`).
    pub permalink: &'a str,
    /// The current tab ([`super::Tab::key`]).
    pub tab: &'static str,
    /// The paper's study.
    pub study: StudyStatus<'a>,
    /// The Explore tab's sweep: state, progress and the rows known so far.
    pub explore: ExploreStatus<'a>,
    /// "dark" or "light".
    pub theme: &'static str,
    /// Large-text projector mode.
    pub projector: bool,
    /// The smallest text style as drawn, px: its size (points) × pixels per point (which
    /// includes the projector zoom and the screen's device pixel ratio). The e2e test holds
    /// projector mode to at least 18 px at 1920×1080.
    pub text_px_min: f32,
    /// The Compare tab's runs and verdict (null on the other tabs).
    pub compare: Option<CompareStatus>,
    /// Workers of the pool for batch jobs such as the paper's study (0 when the page
    /// simulates itself).
    pub workers: usize,
    /// Times the live run lost its worker and was restarted.
    pub worker_restarts: u64,
    /// The open lesson step (1-based) and the number of steps, or null.
    pub lesson: Option<LessonStatus>,
    /// The page's language ("en", "fr").
    pub lang: super::i18n::Lang,
    /// Phase of the live run's current loop in [0, 1): where the "you are here" marker is.
    pub phase_now: f64,
    /// RMS distance of the kite from the target figure since the discarded start, m (null
    /// before).
    pub tracking_rms_m: Option<f64>,
}

/// The open lesson in the status.
#[derive(Serialize)]
pub struct LessonStatus {
    pub step: usize,
    pub of: usize,
}

/// The Compare tab in the status: each direction's numbers and the verdict.
#[derive(Serialize)]
pub struct CompareStatus {
    pub down: crate::sim::compare::Side,
    pub up: crate::sim::compare::Side,
    /// (mean_down − mean_up)/mean_up · 100, %.
    pub difference_pct: f64,
    /// Its standard error, % (null before two loops each).
    pub standard_error_pct: Option<f64>,
    /// The verdict, as shown.
    pub verdict: String,
    /// Simulated time of the main (down-loop) run, s.
    pub sim_time_s: f64,
    /// Steps of each run (down, up): equal while both fly.
    pub steps: [u64; 2],
}

/// A crash: when and why.
#[derive(Serialize)]
pub struct CrashStatus {
    /// Simulated time of the crash, s.
    pub time_s: f64,
    /// What the kite did, in English (the CLI's words).
    pub reason: String,
    /// What the kite did, as data (`kind` and its number).
    pub what: crate::sim::CrashReason,
    /// The likely cause (`too_tight`, `too_large`, `too_low`, `other`), as explained on screen.
    pub cause: crate::sim::CrashCause,
}

impl CrashStatus {
    fn of(p: &crate::sim::Params, c: &Crash) -> Self {
        Self {
            time_s: c.time_s,
            reason: c.reason_english(),
            what: c.reason,
            cause: crate::sim::crash_cause(p, c),
        }
    }
}

/// Mean time per frame over the last second, ms.
#[derive(Serialize)]
pub struct FrameMs {
    /// Simulating.
    pub sim: f64,
    /// Building the UI (without simulating).
    pub ui: f64,
    /// eframe's whole frame (logic, tessellation, paint; the previous frame).
    pub eframe: f64,
    /// The simulation budget of a frame at "max".
    pub max_budget: f64,
}

/// The baseline run in the status.
#[derive(Serialize)]
pub struct BaselineStatus<'a> {
    /// Its model ("seed", "houska-diehl").
    pub model: &'a str,
    /// Loops in its phase average.
    pub cycles: usize,
    /// Its phase-averaged mean traction, N (null before its first loop).
    pub mean_traction_n: Option<f64>,
    /// Its crash, or null.
    pub crashed: Option<CrashStatus>,
}

impl KiteApp {
    /// The status sentence (see [`sentence`]).
    pub fn status_text(&self) -> String {
        sentence(&self.run, self.running)
    }

    /// The machine-readable state (the `data-state` attribute).
    pub fn status(&self) -> Status<'_> {
        let run = &self.run;
        let o = run.output();
        let (cycles, mean) = match &run.run(0).avg.stats {
            Some(s) => (s.cycles, s.mean_n),
            None => (0, run.running_mean_n()),
        };
        Status {
            sim_time_s: o.time_s,
            traction_n: o.traction_n,
            direction: run.params().path.direction.as_str(),
            model: run.params().model.as_str(),
            running: self.running,
            cycles,
            mean_traction_n: mean,
            running_mean_traction_n: run.running_mean_n(),
            crashed: run.crashed().map(|c| CrashStatus::of(run.params(), c)),
            warnings: &self.warnings,
            frames: self.frames,
            steps: run.steps(),
            speed: self.speed.key(),
            sim_rate_x: self.meter.sim_rate_x,
            fps: self.meter.fps,
            wasm_memory_bytes: wasm_memory_bytes(),
            worker: run.in_worker(),
            worker_memory_bytes: run.worker_memory_bytes(),
            worker_backlog_steps: run.backlog(),
            worker_settled: run.worker_settled(),
            baseline_steps: run.run(1).steps(),
            frame_ms: FrameMs {
                sim: self.meter.sim_ms,
                ui: self.meter.ui_ms,
                eframe: self.meter.cpu_ms,
                max_budget: self.max_budget_ms,
            },
            discard_s: run.discard_s(),
            baseline: BaselineStatus {
                model: run.baseline().params().model.as_str(),
                cycles: run.run(1).avg.cycles(),
                mean_traction_n: run.run(1).avg.stats.as_ref().map(|s| s.mean_n),
                crashed: run
                    .run(1)
                    .crashed()
                    .map(|c| CrashStatus::of(run.baseline().params(), c)),
            },
            restarts: self.restarts,
            permalink: &self.hash,
            tab: self.tab.key(),
            study: self.study.state.status(),
            explore: self.explore.status(),
            theme: if self.dark { "dark" } else { "light" },
            projector: self.projector,
            text_px_min: self.text_px_min(),
            compare: (self.tab == super::Tab::Compare).then(|| {
                let v = super::compare_view::live_verdict(run);
                let verdict = v.english();
                CompareStatus {
                    down: v.down,
                    up: v.up,
                    difference_pct: v.difference_pct,
                    standard_error_pct: v.standard_error_pct,
                    verdict,
                    sim_time_s: o.time_s,
                    steps: [run.run(0).steps(), run.run(1).steps()],
                }
            }),
            workers: pool_workers(),
            worker_restarts: self.worker_restarts,
            lesson: self.lesson().map(|step| LessonStatus {
                step: step + 1,
                of: super::learn::STEP_COUNT,
            }),
            lang: self.lang,
            phase_now: o.phase,
            tracking_rms_m: (o.time_s > run.discard_s()).then_some(o.tracking_rms_m),
        }
    }

    /// The status as a JSON value (tests).
    pub fn status_json(&self) -> Value {
        serde_json::to_value(self.status()).expect("the status serialises")
    }
}

/// Workers a batch job (the paper's eight runs) gets (0 natively or without workers).
fn pool_workers() -> usize {
    #[cfg(target_arch = "wasm32")]
    {
        if super::worker::workers_enabled() {
            return super::worker::pool_size(
                crate::sim::study::paper_cases(&Default::default()).len(),
            );
        }
    }
    0
}

/// Size of the wasm linear memory in bytes (None natively).
fn wasm_memory_bytes() -> Option<u64> {
    #[cfg(target_arch = "wasm32")]
    {
        Some(core::arch::wasm32::memory_size(0) as u64 * 65_536)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The keys e2e/run.mjs requires (its REQUIRED_KEYS) and the ones it reads elsewhere.
    const E2E_KEYS: [&str; 10] = [
        "sim_time_s",
        "traction_n",
        "direction",
        "model",
        "running",
        "cycles",
        "mean_traction_n",
        "crashed",
        "warnings",
        "frames",
    ];

    #[test]
    fn the_status_json_has_every_key_the_e2e_tests_read() {
        let app = KiteApp::default();
        let json = serde_json::to_string(&app.status()).unwrap();
        let v: Value = serde_json::from_str(&json).unwrap();
        for k in E2E_KEYS {
            assert!(v.get(k).is_some(), "no {k} in {json}");
        }
        assert!(v["crashed"].is_null());
        assert!(v["warnings"].is_array());
        assert_eq!(v["tab"], "flight");
        assert_eq!(v["study"]["state"], "idle");
        assert_eq!(v["explore"]["state"], "idle");
        assert!(v["explore"]["rows"].as_array().unwrap().is_empty());
        assert_eq!(v["theme"], "dark");
        for k in ["sim", "ui", "eframe", "max_budget"] {
            assert!(v["frame_ms"][k].is_number(), "frame_ms.{k}");
        }
        for k in ["model", "cycles", "mean_traction_n", "crashed"] {
            assert!(v["baseline"].get(k).is_some(), "baseline.{k}");
        }
    }
}
