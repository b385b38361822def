//! The live run as the views see it: the capped buffers they draw from, filled from the
//! [`Delta`]s of a [`LiveCore`] — stepped in a Web Worker on the web (see `worker.rs`), or
//! in-process natively, in tests, and on the web if the worker cannot start.
//!
//! No physics here: everything comes from [`crate::sim::live`]; this module only feeds it
//! to the buffers ([`super::buffers`]) and takes the run up again from its latest
//! checkpoint when its worker is lost ([`LiveRun::replace_worker`]).

pub use super::buffers::{Ring, RunBuffers, Series, TrailPoint, TRAIL_CAP};
use crate::app::engine::heartbeat::Replaced;
pub use crate::sim::live::{
    live_params, other_model, Averages, LIVE_DISCARD_S, SAMPLE_CAP, SAMPLE_EVERY_S, WINDOW_S,
};
use crate::sim::live::{Checkpoint, Delta, LiveCore};
use crate::sim::{Crash, CrashCause, Params, Simulation, Steering, StepOutput};

/// Simulation speed (PhET conventions): multiples of real time, or as fast as fits in the
/// frame budget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Speed {
    /// Slow motion: a quarter of real time (to watch one turn in a lab).
    X0_25,
    /// Slow motion: half of real time.
    X0_5,
    X1,
    X10,
    X100,
    Max,
}

impl Speed {
    /// In the order of the buttons, slowest first.
    pub const ALL: [Speed; 6] = [
        Speed::X0_25,
        Speed::X0_5,
        Speed::X1,
        Speed::X10,
        Speed::X100,
        Speed::Max,
    ];
    /// Button label.
    pub fn label(self) -> &'static str {
        match self {
            Speed::X0_25 => "×0.25",
            Speed::X0_5 => "×0.5",
            Speed::X1 => "×1",
            Speed::X10 => "×10",
            Speed::X100 => "×100",
            Speed::Max => "max",
        }
    }
    /// Name in the status element.
    pub fn key(self) -> &'static str {
        match self {
            Speed::X0_25 => "x0.25",
            Speed::X0_5 => "x0.5",
            Speed::X1 => "x1",
            Speed::X10 => "x10",
            Speed::X100 => "x100",
            Speed::Max => "max",
        }
    }
    /// The digit key that selects it (1 to 4 as before slow motion existed; 5 and 6 the
    /// slow ones, so that no key a class has learnt changes).
    pub fn digit(self) -> u8 {
        match self {
            Speed::X1 => 1,
            Speed::X10 => 2,
            Speed::X100 => 3,
            Speed::Max => 4,
            Speed::X0_5 => 5,
            Speed::X0_25 => 6,
        }
    }
    /// Simulated seconds per wall second (None: as fast as the frame budget allows).
    pub fn factor(self) -> Option<f64> {
        match self {
            Speed::X0_25 => Some(0.25),
            Speed::X0_5 => Some(0.5),
            Speed::X1 => Some(1.0),
            Speed::X10 => Some(10.0),
            Speed::X100 => Some(100.0),
            Speed::Max => None,
        }
    }
}

/// A live run lost its worker and went on: why, and the simulated time it went on from, s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorkerLost {
    pub why: Replaced,
    pub resumed_from_s: f64,
}

/// A live run (a main run and its companions in lockstep, see [`LiveCore`]) as buffers for
/// the views.
pub struct LiveRun {
    /// Stepped here in local mode; in worker mode only its parameters and paths are read.
    core: LiveCore,
    #[cfg(target_arch = "wasm32")]
    remote: Option<crate::app::engine::worker::Remote>,
    /// One per run, in the order given (0: the main run).
    runs: Vec<RunBuffers>,
    /// Simulated time gained since [`LiveRun::take_progress_s`] was last called, s.
    progress_s: f64,
    /// Who steers the main run, as last set here (the worker steps it so from its next
    /// step on; a press's count-down is the core's, [`Steering::tick`]).
    steering: Steering,
}

/// The run's memory to go on from when its worker is lost: the worker's latest checkpoint,
/// else (none came yet, or the run steps here) `core` as it is (in worker mode its start).
fn latest(core: &LiveCore, kept: Option<Checkpoint>) -> Checkpoint {
    kept.unwrap_or_else(|| core.checkpoint())
}

impl LiveRun {
    /// The Flight view's run: `params` and, in lockstep, the baseline with the other model.
    pub fn new(params: &Params) -> Result<Self, crate::sim::ParamErrors> {
        let mut b = params.clone();
        b.model = other_model(params.model);
        Self::of_runs(&[params.clone(), b])
    }

    /// Start the runs (in the Web Worker when one is available): `runs[0]` is the main run.
    /// Fails only if some parameters are invalid.
    pub fn of_runs(runs: &[Params]) -> Result<Self, crate::sim::ParamErrors> {
        let core = LiveCore::new(runs)?;
        let mut run = Self {
            runs: (0..core.len())
                .map(|i| RunBuffers::new(*core.run(i).output()))
                .collect(),
            core,
            #[cfg(target_arch = "wasm32")]
            remote: None,
            progress_s: 0.0,
            steering: Steering::Autopilot,
        };
        #[cfg(target_arch = "wasm32")]
        {
            run.remote = run.start_remote();
        }
        let d = run.core.drain();
        run.apply(d);
        run.progress_s = 0.0;
        Ok(run)
    }

    #[cfg(target_arch = "wasm32")]
    fn start_remote(&self) -> Option<crate::app::engine::worker::Remote> {
        let params: Vec<Params> = (0..self.core.len())
            .map(|i| self.core.run(i).params().clone())
            .collect();
        crate::app::engine::worker::Remote::start(&params)
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.runs.len()
    }
    /// True if this live run flies exactly `runs` (after [`live_params`]).
    pub fn flies(&self, runs: &[Params]) -> bool {
        runs.len() == self.core.len()
            && runs
                .iter()
                .enumerate()
                .all(|(i, p)| &live_params(p) == self.core.run(i).params())
    }
    /// Never true: a live run has its main run.
    pub fn is_empty(&self) -> bool {
        self.runs.is_empty()
    }
    /// Run `i`'s buffers (0: the main run).
    pub fn run(&self, i: usize) -> &RunBuffers {
        &self.runs[i]
    }
    /// Run `i`'s simulation at its start (parameters and target path; in local mode also
    /// its live state).
    pub fn sim_of(&self, i: usize) -> &Simulation {
        self.core.run(i)
    }
    /// The main run's simulation (see [`LiveRun::sim_of`]).
    pub fn sim(&self) -> &Simulation {
        self.core.sim()
    }
    /// The Flight view's baseline simulation (run 1: the other model, same settings).
    pub fn baseline(&self) -> &Simulation {
        self.core.run(1)
    }
    /// The parameters the main run uses (with the live discard time).
    pub fn params(&self) -> &Params {
        self.core.sim().params()
    }
    /// The main run's latest outputs that flew ([`RunBuffers::output`]).
    pub fn output(&self) -> &StepOutput {
        self.runs[0].output()
    }
    /// The main run's latest outputs that flew, None if it could not start.
    pub fn flown(&self) -> Option<&StepOutput> {
        self.runs[0].flown()
    }
    /// Steps taken by the main run.
    pub fn steps(&self) -> u64 {
        self.runs[0].steps
    }
    /// The crash that stopped the main run (and so the live run).
    pub fn crashed(&self) -> Option<&Crash> {
        self.runs[0].crashed()
    }
    /// Mean traction of the main run since its start, N (0 before the first step).
    pub fn running_mean_n(&self) -> f64 {
        self.runs[0].running_mean_n
    }
    /// The averaging start time, s.
    pub fn discard_s(&self) -> f64 {
        self.params().sim.discard_s
    }
    /// True when a Web Worker steps the run.
    pub fn in_worker(&self) -> bool {
        #[cfg(target_arch = "wasm32")]
        {
            self.remote.is_some()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            false
        }
    }
    /// Simulated time gained since the previous call, s.
    pub fn take_progress_s(&mut self) -> f64 {
        std::mem::take(&mut self.progress_s)
    }

    /// Take up to `max_steps` steps of every run, stopping early once `deadline` returns
    /// true (checked every few hundred steps) or the main run crashes. Returns the steps taken.
    /// In worker mode the steps are queued for the worker and 0 is returned (progress arrives
    /// with the deltas: [`LiveRun::poll`]).
    pub fn advance(&mut self, max_steps: u64, deadline: impl FnMut() -> bool) -> u64 {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            r.steps(max_steps);
            return 0;
        }
        let done = self.core.advance(max_steps, deadline);
        let d = self.core.drain();
        self.apply(d);
        done
    }

    /// Worker mode: let the worker step freely (`on`) or only the queued steps. Local mode:
    /// no effect (the app steps against its frame budget).
    pub fn set_free(&mut self, _on: bool) {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            r.set_free(_on);
        }
    }

    /// Worker mode: stop stepping and drop the queued steps.
    pub fn pause(&mut self) {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            r.pause();
        }
    }

    /// Worker mode: steps queued but not yet taken by the worker (0 in local mode).
    pub fn backlog(&self) -> u64 {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &self.remote {
            return r.backlog();
        }
        0
    }

    /// Worker mode: how long the worker may go without advancing before it is taken for dead
    /// now, ms (None in local mode).
    pub fn worker_deadline_ms(&self) -> Option<f64> {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &self.remote {
            return Some(r.deadline_ms());
        }
        None
    }

    /// Worker mode: whether the worker confirmed the last pause (None in local mode, where a
    /// pause takes effect at once).
    pub fn worker_settled(&self) -> Option<bool> {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &self.remote {
            return Some(r.settled());
        }
        None
    }

    /// Worker mode: bytes of the worker's wasm memory (None in local mode).
    pub fn worker_memory_bytes(&self) -> Option<f64> {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &self.remote {
            return Some(r.memory_bytes());
        }
        None
    }

    /// Worker mode: apply the deltas that arrived and ask for the next, or say why the
    /// worker was replaced (`engine/worker.rs` says when): it crashed, and the run falls back
    /// to stepping in-process, or it stalled, and a fresh worker takes over. Either way the
    /// caller restarts the run.
    pub fn poll(&mut self) -> Option<WorkerLost> {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            match r.poll() {
                Ok(deltas) => deltas.into_iter().for_each(|d| self.apply(d)),
                Err(lost) => {
                    if let crate::app::engine::worker::Lost::Failed(why) = &lost {
                        web_sys::console::warn_1(&format!("kiteloop: {why}").into());
                    }
                    return Some(self.replace_worker(lost.reason()));
                }
            }
        }
        None
    }

    /// The worker was lost (`why`): take the run up from its latest checkpoint, on a fresh
    /// worker if it stalled (or if none can start, or it crashed, here on the page), with
    /// its averages; the buffers forget what came after the checkpoint (the run sends it
    /// again, the same bits). A checkpoint that cannot be read restarts the run from t = 0.
    /// Public so that the tests replay a loss natively (the run then goes on from now).
    pub fn replace_worker(&mut self, why: Replaced) -> WorkerLost {
        #[cfg(target_arch = "wasm32")]
        let kept = self.remote.take().and_then(|mut r| r.take_checkpoint());
        #[cfg(not(target_arch = "wasm32"))]
        let kept = None;
        let c = latest(&self.core, kept);
        let resumed_from_s = match LiveCore::resume(&c) {
            Ok(core) => {
                self.core = core;
                c.time_s
            }
            Err(e) => {
                log_warning(&format!("kiteloop: no resuming the run ({e}); it restarts"));
                let runs: Vec<Params> = c.runs.clone();
                if let Ok(core) = LiveCore::new(&runs) {
                    self.core = core;
                }
                0.0
            }
        };
        // The checkpoint's steering is of its time: the page's is the newer.
        let same =
            |a: Steering, b: Steering| (a.is_manual(), a.input()) == (b.is_manual(), b.input());
        if !same(self.core.steering(), self.steering) {
            self.core.set_steering(self.steering);
        }
        for r in &mut self.runs {
            r.drop_from(resumed_from_s);
        }
        #[cfg(target_arch = "wasm32")]
        if why == Replaced::Stalled {
            self.remote = crate::app::engine::worker::Remote::resume(&self.core.checkpoint());
        }
        let d = self.core.drain();
        self.apply(d);
        self.progress_s = 0.0;
        WorkerLost {
            why,
            resumed_from_s,
        }
    }

    fn apply(&mut self, d: Delta) {
        if let Some(first) = d.runs.first() {
            self.progress_s += (first.output.time_s - self.runs[0].output.time_s).max(0.0);
        }
        for (buf, rd) in self.runs.iter_mut().zip(d.runs) {
            buf.apply(rd);
        }
    }

    /// Fire the IEC operating gust now in every run; returns its start time, s, when the run
    /// is stepped here (in a worker it fires at the worker's time now, which the next delta
    /// carries: None).
    pub fn fire_gust(&mut self) -> Option<f64> {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            r.fire_gust();
            return None;
        }
        let t0 = self.core.fire_gust();
        let d = self.core.drain();
        self.apply(d);
        t0
    }

    /// Who steers the main run (as last set: [`LiveRun::set_steering`]).
    pub fn steering(&self) -> Steering {
        self.steering
    }

    /// Hand the main run's steering to `s`, live (no restart): the worker, or the core here,
    /// steers so from its next step on. A crashed run keeps the steering it crashed with
    /// (its crash card names the hand), so this does nothing then.
    pub fn set_steering(&mut self, s: Steering) {
        if self.crashed().is_some() {
            return;
        }
        self.steering = s;
        // Here the core flies it; in worker mode it is what a lost worker's run resumes
        // with if no checkpoint came yet.
        self.core.set_steering(s);
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            r.steer(s);
            return;
        }
        let d = self.core.drain();
        self.apply(d);
    }

    /// The likely cause of the main run's crash ([`crate::sim::crash_cause_steered`]: a
    /// kite the student flew is the hand's crash), None while it flies.
    pub fn crash_cause(&self) -> Option<CrashCause> {
        let c = self.crashed()?;
        Some(crate::sim::crash_cause_steered(
            self.params(),
            c,
            self.steering,
        ))
    }

    /// Restart the phase averaging of every run now.
    pub fn reset_averaging(&mut self) {
        #[cfg(target_arch = "wasm32")]
        if let Some(r) = &mut self.remote {
            r.reset_averaging();
            return;
        }
        self.core.reset_averaging();
        let d = self.core.drain();
        self.apply(d);
    }
}

/// A warning in the browser's console (nothing natively: the tests see the outcome).
fn log_warning(_m: &str) {
    #[cfg(target_arch = "wasm32")]
    web_sys::console::warn_1(&_m.into());
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Model;

    #[test]
    fn live_run_samples_and_baseline_in_lockstep() {
        let mut run = LiveRun::new(&Params::default()).unwrap();
        assert_eq!(run.baseline().params().model, Model::HouskaDiehl);
        assert_eq!(run.params().sim.discard_s, LIVE_DISCARD_S);
        let n = run.advance(5000, || false);
        assert_eq!(n, 5000);
        assert_eq!((run.steps(), run.run(1).steps()), (5000, 5000));
        // Outputs describe the state before the latest step: 4.999 s after 5000 steps.
        assert!((run.take_progress_s() - 4.999).abs() < 1e-9);
        // 5 s at 20 Hz, plus the initial sample.
        for i in 0..run.len() {
            assert!((100..=102).contains(&run.run(i).series.traction_kn.len()));
            assert!((100..=101).contains(&run.run(i).trail.len()));
        }
        assert!(run.running_mean_n() > 100.0);
    }

    #[test]
    fn user_discard_is_kept() {
        let mut p = Params::default();
        p.sim.discard_s = 50.0;
        assert_eq!(live_params(&p).sim.discard_s, 50.0);
    }
}
