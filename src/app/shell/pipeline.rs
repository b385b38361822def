//! The run pipeline: the live runs the tabs fly, and the clock that steps them.
//!
//! Each distinct set of runs a tab flies (the Flight tab's run and its baseline; the Compare
//! tab's down- and up-loops) keeps its own [`LiveRun`], so showing another tab, or coming
//! back, never restarts a run: a run restarts only when its parameters change. The run of
//! the showing tab steps at the chosen speed. A hidden run keeps flying at that speed while
//! it steps in a Web Worker (the worker's core, not the page's) and pauses otherwise (on the
//! page's own thread, natively and with `?worker=0`, so it costs the frame nothing); either
//! way it resumes exactly where it was. At "max" hidden runs pause too, so the showing
//! run gets the machine.
//!
//! **A hidden page pauses the clock.** While the page is hidden (a background tab, a
//! minimised window, a closed lid) no run steps, and the first frame after it shows adds no
//! time; any other gap between frames adds at most a second ([`MAX_FRAME_S`]: a laptop
//! waking from sleep, a tab the browser froze). So a run never jumps ahead by the time the class was away, and
//! never falls behind either: it is where it was left, with its averages, and nothing is
//! said on return because nothing was lost (the status counts the time hidden,
//! `hidden_s`). A worker is not declared dead while the page is hidden or on waking
//! (`engine/heartbeat.rs`); if the browser did stop it meanwhile, the run goes on from its
//! checkpoint and the status bar says so in one sentence. Batch jobs keep going in their
//! workers while the page is hidden (their replies arrive all the same); on the page's
//! own thread they pause with it.

use crate::app::engine::heartbeat::Replaced;
use crate::app::engine::live::{LiveRun, Speed, WorkerLost};
use crate::app::tab::{DEFAULT_SPEED, MAX_BUDGET_CAP_MS, MAX_BUDGET_MS};
use crate::sim::{Crash, CrashCause, ParamErrors, Params};
use std::time::Duration;
use web_time::Instant;

/// Live run sets kept at once (the showing one and those of tabs shown before).
const SLOTS: usize = 3;
/// The most wall time one frame adds to the clock, s: a slow laptop drawing two frames a
/// second (software WebGL at 4× throttling) still flies in real time, and a gap longer than
/// this is a sleep or a frozen tab, not time to catch up on.
const MAX_FRAME_S: f64 = 1.0;

/// The live runs and their clock.
pub struct Pipeline {
    /// The live runs, each with the parameter sets it flies; `slots[0]` is the showing one.
    slots: Vec<LiveRun>,
    /// True while the simulation plays.
    pub running: bool,
    pub speed: Speed,
    step_debt: f64,
    last_frame: Option<Instant>,
    /// Smoothed wall time between frames, ms.
    frame_interval_ms: f64,
    /// Current simulation budget per frame at "max", ms.
    pub max_budget_ms: f64,
    /// Times a run was restarted (parameter changes, presets, restarts).
    pub restarts: u64,
    /// Times the live run lost its worker (and went on from its checkpoint).
    pub worker_restarts: u64,
    /// Why the live run last lost its worker (None: it never did).
    pub worker_replaced: Option<Replaced>,
    /// The page was hidden at the previous frame.
    was_hidden: bool,
    /// The simulated time the live run last went on from after losing its worker, s.
    pub resumed_from_s: Option<f64>,
    /// The crash that paused the clock, and its likely cause, until it plays again: a tab
    /// shown after it (Compare's runs at t = 0) says why it is paused.
    pub stopped_by: Option<(Crash, CrashCause)>,
}

/// What one frame's stepping saw.
pub struct Stepped {
    /// The showing run's worker was replaced (the run went on from its checkpoint).
    pub worker_lost: Option<WorkerLost>,
    /// The showing run crashed just now.
    pub crashed: bool,
}

impl Pipeline {
    /// A pipeline flying `runs`.
    pub fn new(runs: &[Params]) -> Result<Self, ParamErrors> {
        Ok(Self {
            slots: vec![LiveRun::of_runs(runs)?],
            running: true,
            speed: DEFAULT_SPEED,
            step_debt: 0.0,
            last_frame: None,
            frame_interval_ms: 16.7,
            max_budget_ms: MAX_BUDGET_MS,
            restarts: 0,
            worker_restarts: 0,
            worker_replaced: None,
            was_hidden: false,
            resumed_from_s: None,
            stopped_by: None,
        })
    }

    /// The status sentence of the showing runs ([`super::sentence::sentence`]).
    pub fn sentence(&self) -> String {
        super::sentence::sentence(self.live(), self.running, self.stopped_by.as_ref())
    }

    /// The showing run.
    pub fn live(&self) -> &LiveRun {
        &self.slots[0]
    }

    /// The showing run, to change.
    pub fn live_mut(&mut self) -> &mut LiveRun {
        &mut self.slots[0]
    }

    /// The kept run that flies `runs`, showing or not.
    pub fn find(&self, runs: &[Params]) -> Option<&LiveRun> {
        self.slots.iter().find(|r| r.flies(runs))
    }

    /// Show the run that flies `runs`: a kept one if there is one (Ok(false)), else a new
    /// one (Ok(true): it starts from t = 0).
    pub fn show(&mut self, runs: &[Params]) -> Result<bool, ParamErrors> {
        if let Some(i) = self.slots.iter().position(|r| r.flies(runs)) {
            // Two tabs may fly the same runs (Flight and Towing): the showing one stays.
            if i == 0 {
                return Ok(false);
            }
            self.pause_hidden_front();
            let r = self.slots.remove(i);
            self.slots.insert(0, r);
            return Ok(false);
        }
        let r = LiveRun::of_runs(runs)?;
        self.pause_hidden_front();
        self.slots.insert(0, r);
        self.slots.truncate(SLOTS);
        self.step_debt = 0.0;
        Ok(true)
    }

    /// Fly `runs` from t = 0 and forget every other run (their parameters changed).
    pub fn restart(&mut self, runs: &[Params]) -> Result<(), ParamErrors> {
        let r = LiveRun::of_runs(runs)?;
        if self.slots[0].crashed().is_some() {
            self.running = true;
            self.stopped_by = None;
        }
        self.slots = vec![r];
        self.restarts += 1;
        self.step_debt = 0.0;
        Ok(())
    }

    /// The showing run stops free-running before another takes its place.
    fn pause_hidden_front(&mut self) {
        self.slots[0].set_free(false);
    }

    /// Pause or play (never plays a crashed run).
    pub fn set_running(&mut self, on: bool) {
        self.running = on && self.live().crashed().is_none();
        if self.running {
            self.stopped_by = None;
        }
        self.step_debt = 0.0;
        if !self.running {
            self.slots[0].pause();
        }
    }

    /// Take `dt_s` of simulated time at once while paused (the Step control); nothing while
    /// playing or crashed.
    pub fn step_paused(&mut self, dt_s: f64) {
        let paused = !self.running;
        let run = self.live_mut();
        if paused && run.crashed().is_none() {
            let n = (dt_s / run.params().sim.dt_s).round() as u64;
            run.advance(n, || false);
        }
    }

    /// A new speed.
    pub fn set_speed(&mut self, s: Speed) {
        self.speed = s;
        self.step_debt = 0.0;
    }

    /// Advance the runs by the speed's share of the wall time since the last frame (or for
    /// the frame's budget at "max"). `held`: a batch job has the page in front, so the runs
    /// wait; `busy`: a batch job runs behind, so the page-thread budget is small.
    pub fn simulate(&mut self, now: Instant, held: bool, busy: bool) -> Stepped {
        self.simulate_seen(now, held, busy, page_hidden())
    }

    /// [`Pipeline::simulate`] with the page `hidden` or not (the module doc's clock rule).
    fn simulate_seen(&mut self, now: Instant, held: bool, busy: bool, hidden: bool) -> Stepped {
        let dt_wall = self
            .last_frame
            .filter(|_| !hidden && !self.was_hidden)
            .map_or(0.0, |t| now.duration_since(t).as_secs_f64())
            .min(MAX_FRAME_S);
        self.last_frame = Some(now);
        self.was_hidden = hidden;
        let dt = self.live().params().sim.dt_s;
        let play = self.running && self.live().crashed().is_none() && !held && !hidden;
        let worker_lost = self.slots[0].poll();
        for hidden in self.slots.iter_mut().skip(1) {
            hidden.poll();
        }
        if self.live().in_worker() {
            self.step_in_workers(play, dt_wall, dt);
        } else if play {
            self.step_here(now, dt_wall, dt, busy);
        }
        let crashed = self.live().crashed().is_some() && self.running;
        if crashed {
            self.running = false;
            let run = self.live();
            self.stopped_by = run.crashed().cloned().zip(run.crash_cause());
        }
        Stepped {
            worker_lost,
            crashed,
        }
    }

    /// The workers step; this thread only tells them how much. Hidden runs in workers get
    /// the same steps at a multiple of real time and none at "max".
    fn step_in_workers(&mut self, play: bool, dt_wall: f64, dt: f64) {
        if !play {
            for r in &mut self.slots {
                r.set_free(false);
            }
            return;
        }
        if self.speed == Speed::Max {
            self.slots[0].set_free(true);
            for r in self.slots.iter_mut().skip(1) {
                r.set_free(false);
            }
            return;
        }
        let f = self.speed.factor().unwrap_or(1.0);
        self.step_debt += f * dt_wall / dt;
        let n = self.step_debt.floor();
        self.step_debt -= n;
        for r in &mut self.slots {
            r.set_free(false);
            // Could not keep up: drop the steps instead of spiralling. The backlog is the
            // latest delta's, which may predate the previous frame's steps: on a slow page
            // (frames half a second apart) up to two frames' steps are not a spiral.
            let room = f / dt * (0.25f64).max(2.0 * dt_wall);
            if r.in_worker() && r.crashed().is_none() && (r.backlog() as f64) < room {
                r.advance(n as u64, || true);
            }
        }
    }

    /// Step the showing run on this thread, within the frame's budget.
    fn step_here(&mut self, now: Instant, dt_wall: f64, dt: f64, busy: bool) {
        let budget_ms = if busy {
            4.0
        } else if self.speed == Speed::Max {
            self.max_budget_ms(dt_wall)
        } else {
            // Multiples of real time: a cap so a slow machine stays responsive.
            MAX_BUDGET_MS + 2.0
        };
        let deadline = now + Duration::from_secs_f64(budget_ms / 1e3);
        let max_steps = match self.speed.factor() {
            Some(f) => {
                self.step_debt += f * dt_wall / dt;
                let n = self.step_debt.floor();
                self.step_debt -= n;
                n as u64
            }
            None => u64::MAX,
        };
        let steps = self.slots[0].advance(max_steps, || Instant::now() >= deadline);
        if steps < max_steps && self.speed.factor().is_some() {
            // Could not keep up: drop the backlog instead of spiralling.
            self.step_debt = 0.0;
        }
    }

    /// The simulation budget of a frame at "max": at least [`MAX_BUDGET_MS`]; grown (up to
    /// [`MAX_BUDGET_CAP_MS`]) while frames come faster than 30 per second and shrunk when they
    /// come slower, so "max" uses the time a 30 fps frame leaves.
    fn max_budget_ms(&mut self, dt_wall: f64) -> f64 {
        if dt_wall > 0.0 {
            self.frame_interval_ms += 0.2 * (dt_wall * 1e3 - self.frame_interval_ms);
        }
        if self.frame_interval_ms < 31.0 {
            self.max_budget_ms += 0.5;
        } else if self.frame_interval_ms > 35.0 {
            self.max_budget_ms -= 1.0;
        }
        self.max_budget_ms = self.max_budget_ms.clamp(MAX_BUDGET_MS, MAX_BUDGET_CAP_MS);
        self.max_budget_ms
    }
}

/// Whether the page is hidden (never natively).
fn page_hidden() -> bool {
    #[cfg(target_arch = "wasm32")]
    {
        crate::app::engine::visibility::page_hidden()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simulated seconds after `frames` frames 50 ms apart at `speed` (natively the run
    /// steps on this thread).
    fn flown(speed: Speed, frames: u32) -> f64 {
        let mut p = Pipeline::new(&[Params::default()]).expect("defaults");
        p.set_speed(speed);
        let t0 = Instant::now();
        for i in 0..=frames {
            p.simulate(t0 + Duration::from_millis(50 * u64::from(i)), false, false);
        }
        p.live().output().time_s
    }

    #[test]
    fn slow_motion_flies_a_quarter_and_a_half_of_real_time() {
        // 20 frames of 50 ms: one wall second.
        let (quarter, half, one) = (
            flown(Speed::X0_25, 20),
            flown(Speed::X0_5, 20),
            flown(Speed::X1, 20),
        );
        assert!((one - 1.0).abs() < 0.01, "×1 flew {one} s");
        assert!((half - 0.5).abs() < 0.01, "×0.5 flew {half} s");
        assert!((quarter - 0.25).abs() < 0.01, "×0.25 flew {quarter} s");
    }

    #[test]
    fn a_hidden_page_and_a_sleep_pause_the_clock() {
        let mut p = Pipeline::new(&[Params::default()]).expect("defaults");
        let t0 = Instant::now();
        let ms = |m: u64| t0 + Duration::from_millis(m);
        // One second shown, 50 ms frames.
        for i in 0..=20 {
            p.simulate_seen(ms(50 * i), false, false, false);
        }
        let shown = p.live().output().time_s;
        // Ten minutes hidden, a frame a second (a background tab's timers).
        for i in 1..=600 {
            p.simulate_seen(ms(1000 + 1000 * i), false, false, true);
        }
        assert_eq!(p.live().output().time_s, shown, "no step while hidden");
        // Shown again: the first frame adds nothing, then real time again.
        p.simulate_seen(ms(601_500), false, false, false);
        assert_eq!(p.live().output().time_s, shown, "the return adds no time");
        for i in 1..=20 {
            p.simulate_seen(ms(601_500 + 50 * i), false, false, false);
        }
        let back = p.live().output().time_s;
        assert!((back - shown - 1.0).abs() < 0.01, "one more second: {back}");
        // A laptop asleep for an hour between two frames: at most a second.
        p.simulate_seen(ms(601_500 + 1000 + 3_600_000), false, false, false);
        let woke = p.live().output().time_s;
        assert!(
            woke - back <= MAX_FRAME_S + 1e-9,
            "the sleep added {} s",
            woke - back
        );
    }
}
