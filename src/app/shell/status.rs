//! The status line: a sentence for people and screen readers, and a JSON state for tests,
//! both written to the page's `#kite-status` element (see `web.rs`) about four times a
//! second (the frame-rate and simulation-rate meter it reports is `engine/meter.rs`).

use super::page::{Page, StatusKey};
use super::pipeline::Pipeline;
use super::registry::Registry;
pub use super::sentence::sentence;
use super::state::AppState;
use crate::sim::{Crash, Params};
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;

/// The machine-readable state of the app: the `data-state` attribute of `#kite-status`,
/// read by the end-to-end tests (e2e/run.mjs). Every key is part of that contract.
/// What the status depends on that writes it at once when it changes (else it is written
/// four times a second): playing, crashed, direction, warnings, restarts, tab.
pub(crate) fn key(runs: &Pipeline, state: &AppState, tabs: &Registry) -> StatusKey {
    (
        runs.running,
        runs.live().crashed().is_some(),
        state.params.path.direction,
        state.warnings.len(),
        runs.restarts,
        tabs.current_key(),
    )
}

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
    /// Who steers the live run's main run: "autopilot" or "manual" (the Flight tab's "Fly
    /// it yourself").
    pub steering: &'static str,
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
    /// The current tab ([`crate::app::Tab::key`]).
    pub tab: &'static str,
    /// "dark" or "light".
    pub theme: &'static str,
    /// Large-text projector mode.
    pub projector: bool,
    /// The smallest text style as drawn, px: its size (points) × pixels per point (which
    /// includes the projector zoom and the screen's device pixel ratio). The e2e test holds
    /// projector mode to at least 18 px at 1920×1080.
    pub text_px_min: f32,
    /// Workers of the pool for batch jobs such as the paper's study (0 when the page
    /// simulates itself).
    pub workers: usize,
    /// Times the live run lost its worker (and went on from its latest checkpoint).
    pub worker_restarts: u64,
    /// Why the live run last lost its worker: null, "stalled" (it stopped advancing) or
    /// "crashed" (an `error` event).
    pub worker_replaced_reason: Option<crate::app::engine::heartbeat::Replaced>,
    /// The simulated time the live run last went on from after losing its worker, s (null:
    /// it never lost one; 0: it had to start again).
    pub resumed_from_s: Option<f64>,
    /// Seconds the page spent hidden since it loaded (0 natively).
    pub hidden_s: f64,
    /// How long the live worker may go without advancing before it is replaced now, ms
    /// (it adapts to the round trips seen; null without a worker).
    pub worker_deadline_ms: Option<f64>,
    /// The open lesson step (1-based) and the number of steps, or null.
    pub lesson: Option<LessonStatus>,
    /// The page's language ("en", "fr").
    pub lang: crate::app::i18n::Lang,
    /// Phase of the live run's current loop in [0, 1): where the "you are here" marker is.
    pub phase_now: f64,
    /// RMS distance of the kite from the target figure since the discarded start, m (null
    /// before).
    pub tracking_rms_m: Option<f64>,
    /// The live run's wind: its gustiness and the seed of its gusts (the same seed and
    /// intensity give every page the same gusts).
    pub wind: WindStatus,
    /// The class log.
    pub log: LogStatus<'a>,
    /// The link's challenge, or null.
    pub challenge: Option<super::challenge::ChallengeStatus>,
    /// The teacher's settings of the link.
    pub class: ClassStatus<'a>,
    /// Each tab's own part, under its key (`study`, `explore`, `compare`, …).
    #[serde(flatten)]
    pub tabs: BTreeMap<&'static str, Value>,
}

/// The teacher's settings of the link in the status.
#[derive(Serialize)]
pub struct ClassStatus<'a> {
    /// The tabs shown (null: all).
    pub tabs: Option<&'a [String]>,
    /// The sound kept off.
    pub muted: bool,
    pub locks: &'a [String],
    pub group: Option<u32>,
}

/// The class log in the status.
#[derive(Serialize)]
pub struct LogStatus<'a> {
    /// Rows recorded (kept by the browser).
    pub rows: usize,
    /// Its window: "closed", "open" or "asking" (whether to clear every row).
    pub window: &'static str,
    /// The newest row, as the JSON export writes it.
    pub last: Option<&'a crate::app::formats::class_log::LogRow>,
}

/// The live run's wind in the status.
#[derive(Serialize)]
pub struct WindStatus {
    /// `wind.turbulence_intensity` (0: steady).
    pub turbulence_intensity: f64,
    /// `wind.seed`.
    pub seed: u32,
    /// The true wind speed at the kite now, gusts included, m/s (the wind plot's line).
    pub speed_at_kite_m_s: f64,
    /// When the live run's IEC operating gust starts (from `wind.gust_time_s` or fired by
    /// "Gust now"), s, or null.
    pub gust_time_s: Option<f64>,
}

/// The open lesson in the status.
#[derive(Serialize)]
pub struct LessonStatus {
    pub step: usize,
    pub of: usize,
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
    /// The likely cause ([`crate::sim::CrashCause::kind`]: `too_little_wind`,
    /// `too_little_apparent_wind`, `spun_too_fast`, `too_low`, `too_large`, `too_tight`,
    /// `flown_by_hand`, `other`), as explained on screen.
    pub cause: crate::sim::CrashCause,
}

impl CrashStatus {
    /// The crash `c` of a run of `p` steered by `steering` when it crashed.
    fn of(p: &crate::sim::Params, c: &Crash, steering: crate::sim::Steering) -> Self {
        Self {
            time_s: c.time_s,
            reason: c.reason_english(),
            what: c.reason,
            cause: crate::sim::crash_cause_steered(p, c, steering),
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

impl<'a> Status<'a> {
    /// The machine-readable state of the app (the `data-state` attribute): its runs, what
    /// the tabs share, the page's side, the tabs and the open lesson step.
    pub fn of(
        runs: &'a Pipeline,
        c: &'a AppState,
        page: &'a Page,
        tabs: &'a Registry,
        lesson: Option<usize>,
    ) -> Self {
        let m = &page.meter;
        let run = runs.live();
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
            running: runs.running,
            cycles,
            mean_traction_n: mean,
            running_mean_traction_n: run.running_mean_n(),
            crashed: run
                .crashed()
                .map(|c| CrashStatus::of(run.params(), c, run.steering())),
            steering: run.steering().key(),
            warnings: &c.warnings,
            frames: page.frames,
            steps: run.steps(),
            speed: runs.speed.key(),
            sim_rate_x: m.sim_rate_x,
            fps: m.fps,
            wasm_memory_bytes: wasm_memory_bytes(),
            worker: run.in_worker(),
            worker_memory_bytes: run.worker_memory_bytes(),
            worker_backlog_steps: run.backlog(),
            worker_settled: run.worker_settled(),
            baseline_steps: run.run(1).steps(),
            frame_ms: FrameMs {
                sim: m.sim_ms,
                ui: m.ui_ms,
                eframe: m.cpu_ms,
                max_budget: runs.max_budget_ms,
            },
            discard_s: run.discard_s(),
            baseline: BaselineStatus::of(run),
            restarts: runs.restarts,
            permalink: &page.hash,
            tab: tabs.current_key(),
            theme: if c.dark { "dark" } else { "light" },
            projector: c.projector,
            text_px_min: c.text_px_min,
            workers: pool_workers(),
            worker_restarts: runs.worker_restarts,
            worker_replaced_reason: runs.worker_replaced,
            resumed_from_s: runs.resumed_from_s,
            hidden_s: hidden_s(),
            worker_deadline_ms: run.worker_deadline_ms(),
            lesson: lesson.map(|step| LessonStatus {
                step: step + 1,
                of: crate::app::shell::learn::STEP_COUNT,
            }),
            lang: c.lang,
            phase_now: o.phase,
            tracking_rms_m: (o.time_s > run.discard_s()).then_some(o.tracking_rms_m),
            wind: WindStatus {
                turbulence_intensity: run.params().wind.turbulence_intensity,
                seed: run.params().wind.seed,
                speed_at_kite_m_s: o.wind_at_kite_m_s,
                gust_time_s: run.run(0).gust_time_s(),
            },
            log: LogStatus {
                rows: c.log.rows.len(),
                window: match c.log.window {
                    crate::app::tab::LogWindow::Closed => "closed",
                    crate::app::tab::LogWindow::Open => "open",
                    crate::app::tab::LogWindow::AskingToClear => "asking",
                },
                last: c.log.rows.last(),
            },
            challenge: c
                .challenge
                .as_ref()
                .map(|a| super::challenge::ChallengeStatus::of(a, c.challenge_answer)),
            class: ClassStatus {
                tabs: c.class.tabs.as_deref(),
                muted: c.class.muted,
                locks: &c.class.locks,
                group: c.class.group,
            },
            tabs: tab_parts(tabs, &c.params, runs),
        }
    }
}

impl<'a> BaselineStatus<'a> {
    fn of(run: &'a crate::app::engine::live::LiveRun) -> Self {
        BaselineStatus {
            model: run.baseline().params().model.as_str(),
            cycles: run.run(1).avg.cycles(),
            mean_traction_n: run.run(1).avg.stats.as_ref().map(|s| s.mean_n),
            crashed: run
                .run(1)
                .crashed()
                .map(|c| CrashStatus::of(run.baseline().params(), c, Default::default())),
        }
    }
}

/// Each tab's part under its key, and the parts tabs give under names of their own
/// ([`crate::app::Tab::status_parts`]), all at the status's top level.
fn tab_parts(tabs: &Registry, params: &Params, runs: &Pipeline) -> BTreeMap<&'static str, Value> {
    let mut parts = BTreeMap::new();
    for t in tabs.iter() {
        let own = t.live_runs(params);
        let run = own.and_then(|r| runs.find(&r));
        parts.extend(t.status(run).map(|v| (t.key(), v)));
    }
    for t in tabs.iter() {
        for (name, v) in t.status_parts() {
            let clash = parts.insert(name, v).is_some();
            debug_assert!(!clash, "two status parts are named {name}");
        }
    }
    parts
}

/// Workers a batch job (the paper's eight runs) gets (0 natively or without workers).
fn pool_workers() -> usize {
    crate::app::engine::job::workers_for(crate::sim::study::paper_cases(&Default::default()).len())
}

/// Seconds the page spent hidden (0 natively).
fn hidden_s() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        crate::app::engine::visibility::hidden_s()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        0.0
    }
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
    use crate::app::shell::KiteApp;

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
        let json = app.status_json().to_string();
        let v: Value = serde_json::from_str(&json).unwrap();
        for k in E2E_KEYS {
            assert!(v.get(k).is_some(), "no {k} in {json}");
        }
        assert!(v["crashed"].is_null());
        assert!(v["warnings"].is_array());
        assert_eq!(v["tab"], "flight");
        assert_eq!(v["reproduce"]["state"], "idle");
        assert_eq!(v["explore"]["state"], "idle");
        // The Reproduce tab's Validation section, under its own name.
        assert_eq!(v["validation"]["state"], "idle");
        assert!(v["validation"]["acado"].is_null());
        assert!(v["reproduce"].get("validation").is_none());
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
