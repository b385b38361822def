//! The live run: the simulation of the current parameters and, in lockstep, the baseline with
//! the other aerodynamic model, plus the capped buffers the views draw from.
//!
//! No physics here: everything comes from [`crate::sim::Simulation`]; this module only
//! steps it, samples its outputs into ring buffers and caches its phase averages.

use crate::sim::{Crash, Model, Params, PhaseStats, Simulation, StepOutput};
use egui_plot::PlotPoint;
use std::collections::VecDeque;

/// Initial part of each live run excluded from the phase averages, s (the batch default is
/// 200 s; the live app shows statistics sooner). Used unless `sim.discard_s` is set.
pub const LIVE_DISCARD_S: f64 = 20.0;
/// Width of the rolling time-series window, s of simulated time.
pub const WINDOW_S: f64 = 30.0;
/// Sampling interval of the time series, s of simulated time.
pub const SAMPLE_EVERY_S: f64 = 0.05;
/// Samples kept: one window.
pub const SAMPLE_CAP: usize = (WINDOW_S / SAMPLE_EVERY_S) as usize;
/// Sampling interval of the kite trail, s of simulated time.
pub const TRAIL_EVERY_S: f64 = 0.05;
/// Trail points kept (15 s, about two loops).
pub const TRAIL_CAP: usize = 300;

/// Simulation speed (PhET conventions): multiples of real time, or as fast as fits in the
/// frame budget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Speed {
    X1,
    X10,
    X100,
    Max,
}

impl Speed {
    pub const ALL: [Speed; 4] = [Speed::X1, Speed::X10, Speed::X100, Speed::Max];
    /// Button label.
    pub fn label(self) -> &'static str {
        match self {
            Speed::X1 => "×1",
            Speed::X10 => "×10",
            Speed::X100 => "×100",
            Speed::Max => "max",
        }
    }
    /// Name in the status element.
    pub fn key(self) -> &'static str {
        match self {
            Speed::X1 => "x1",
            Speed::X10 => "x10",
            Speed::X100 => "x100",
            Speed::Max => "max",
        }
    }
    /// Simulated seconds per wall second (None: as fast as the frame budget allows).
    pub fn factor(self) -> Option<f64> {
        match self {
            Speed::X1 => Some(1.0),
            Speed::X10 => Some(10.0),
            Speed::X100 => Some(100.0),
            Speed::Max => None,
        }
    }
}

/// A fixed-capacity FIFO: pushing onto a full buffer drops the oldest item. Memory never
/// grows past the capacity given at construction.
#[derive(Clone, Debug)]
pub struct Ring<T> {
    buf: VecDeque<T>,
    cap: usize,
}

impl<T> Ring<T> {
    /// An empty ring holding at most `cap` (≥ 1) items.
    pub fn new(cap: usize) -> Self {
        let cap = cap.max(1);
        Self {
            buf: VecDeque::with_capacity(cap),
            cap,
        }
    }
    /// Append, dropping the oldest item when full.
    #[inline]
    pub fn push(&mut self, x: T) {
        if self.buf.len() == self.cap {
            self.buf.pop_front();
        }
        self.buf.push_back(x);
    }
    /// Remove everything (keeps the allocation).
    pub fn clear(&mut self) {
        self.buf.clear();
    }
    pub fn len(&self) -> usize {
        self.buf.len()
    }
    pub fn is_empty(&self) -> bool {
        self.buf.is_empty()
    }
    pub fn capacity(&self) -> usize {
        self.cap
    }
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = &T> + ExactSizeIterator + '_ {
        self.buf.iter()
    }
    pub fn back(&self) -> Option<&T> {
        self.buf.back()
    }
    /// The items oldest first as one slice (rotates the storage in place; no allocation).
    pub fn as_slice(&mut self) -> &[T] {
        self.buf.make_contiguous()
    }
}

/// One point of the kite's trail: position (m) and traction (N).
#[derive(Clone, Copy, Debug)]
pub struct TrailPoint {
    pub pos: [f32; 3],
    pub traction_n: f32,
}

/// The rolling time series (x: simulated time in s).
#[derive(Clone, Debug)]
pub struct Series {
    /// Traction, kN.
    pub traction_kn: Ring<PlotPoint>,
    /// Running mean of the traction since the run's start, kN.
    pub mean_kn: Ring<PlotPoint>,
    /// Apparent wind speed, m/s.
    pub apparent_wind: Ring<PlotPoint>,
    /// Roll angle, deg.
    pub roll_deg: Ring<PlotPoint>,
    /// Full step outputs at the same instants (for the CSV export).
    pub outputs: Ring<StepOutput>,
}

impl Series {
    fn new() -> Self {
        Self {
            traction_kn: Ring::new(SAMPLE_CAP),
            mean_kn: Ring::new(SAMPLE_CAP),
            apparent_wind: Ring::new(SAMPLE_CAP),
            roll_deg: Ring::new(SAMPLE_CAP),
            outputs: Ring::new(SAMPLE_CAP),
        }
    }
}

/// Cached phase averages of one simulation, refreshed after each completed loop.
#[derive(Clone, Debug, Default)]
pub struct Averages {
    pub stats: Option<PhaseStats>,
    /// Phase-averaged traction, one value per bin from phase 0, N.
    pub curve: Vec<f64>,
    cycles_seen: usize,
}

impl Averages {
    /// Re-read the averager if a loop completed since the last call. True when refreshed.
    fn refresh(&mut self, sim: &Simulation) -> bool {
        let c = sim.averager().cycles();
        if c == self.cycles_seen {
            return false;
        }
        self.cycles_seen = c;
        let s = sim.summary();
        self.stats = s.stats;
        self.curve = s.curve;
        true
    }
    /// Loops averaged.
    pub fn cycles(&self) -> usize {
        self.stats.as_ref().map_or(0, |s| s.cycles)
    }
}

/// The other model: the baseline runs Houska–Diehl, or the seed model if the current run is
/// Houska–Diehl.
pub fn other_model(m: Model) -> Model {
    match m {
        Model::Seed => Model::HouskaDiehl,
        Model::HouskaDiehl => Model::Seed,
    }
}

/// The parameters a live run actually uses: the user's, with the live discard time unless
/// `sim.discard_s` was changed from its default.
pub fn live_params(p: &Params) -> Params {
    let mut q = p.clone();
    if q.sim.discard_s == Params::default().sim.discard_s {
        q.sim.discard_s = LIVE_DISCARD_S.min(q.sim.duration_s * 0.5);
    }
    q
}

/// The live simulation and its lockstep baseline.
pub struct LiveRun {
    sim: Simulation,
    baseline: Simulation,
    pub series: Series,
    pub trail: Ring<TrailPoint>,
    pub main_avg: Averages,
    pub base_avg: Averages,
    next_sample_t: f64,
    next_trail_t: f64,
    sum_traction: f64,
    n_traction: u64,
}

/// Steps between wall-clock checks when running against a deadline.
const CHUNK: u64 = 200;

impl LiveRun {
    /// Start both runs. Fails only if the parameters are invalid.
    pub fn new(params: &Params) -> Result<Self, crate::sim::ParamErrors> {
        let p = live_params(params);
        let mut b = p.clone();
        b.model = other_model(p.model);
        let sim = Simulation::new(p)?;
        let baseline = Simulation::new(b)?;
        let mut run = Self {
            sim,
            baseline,
            series: Series::new(),
            trail: Ring::new(TRAIL_CAP),
            main_avg: Averages::default(),
            base_avg: Averages::default(),
            next_sample_t: 0.0,
            next_trail_t: 0.0,
            sum_traction: 0.0,
            n_traction: 0,
        };
        let o = *run.sim.output();
        run.record(&o);
        Ok(run)
    }

    /// The current model's simulation.
    pub fn sim(&self) -> &Simulation {
        &self.sim
    }
    /// The baseline simulation (the other model, same settings).
    pub fn baseline(&self) -> &Simulation {
        &self.baseline
    }
    /// The parameters the run uses (with the live discard time).
    pub fn params(&self) -> &Params {
        self.sim.params()
    }
    /// Latest outputs.
    pub fn output(&self) -> &StepOutput {
        self.sim.output()
    }
    /// The crash that stopped the run.
    pub fn crashed(&self) -> Option<&Crash> {
        self.sim.crashed()
    }
    /// Mean traction since the start of the run, N (0 before the first step).
    pub fn running_mean_n(&self) -> f64 {
        if self.n_traction == 0 {
            0.0
        } else {
            self.sum_traction / self.n_traction as f64
        }
    }
    /// The averaging start time, s.
    pub fn discard_s(&self) -> f64 {
        self.sim.params().sim.discard_s
    }

    /// Take up to `max_steps` steps of both runs, stopping early once `deadline` returns
    /// true (checked every few hundred steps) or the main run crashes. Returns the steps taken.
    pub fn advance(&mut self, max_steps: u64, mut deadline: impl FnMut() -> bool) -> u64 {
        let mut done = 0;
        while done < max_steps {
            let n = CHUNK.min(max_steps - done);
            for _ in 0..n {
                let o = match self.sim.step() {
                    Ok(o) => *o,
                    Err(_) => {
                        self.refresh();
                        return done;
                    }
                };
                // The baseline may crash on its own; it then simply stops.
                let _ = self.baseline.step();
                self.sum_traction += o.traction_n;
                self.n_traction += 1;
                self.record(&o);
                done += 1;
            }
            if deadline() {
                break;
            }
        }
        self.refresh();
        done
    }

    fn refresh(&mut self) {
        self.main_avg.refresh(&self.sim);
        self.base_avg.refresh(&self.baseline);
    }

    #[inline]
    fn record(&mut self, o: &StepOutput) {
        let t = o.time_s;
        if t >= self.next_sample_t {
            self.next_sample_t = t + SAMPLE_EVERY_S - 1e-9;
            let mean = self.running_mean_n();
            let s = &mut self.series;
            s.traction_kn.push(PlotPoint::new(t, o.traction_n / 1e3));
            s.mean_kn.push(PlotPoint::new(t, mean.max(0.0) / 1e3));
            s.apparent_wind.push(PlotPoint::new(t, o.apparent_wind_m_s));
            s.roll_deg.push(PlotPoint::new(t, o.roll_rad.to_degrees()));
            s.outputs.push(*o);
        }
        if t >= self.next_trail_t {
            self.next_trail_t = t + TRAIL_EVERY_S - 1e-9;
            self.trail.push(TrailPoint {
                pos: [
                    o.position.x as f32,
                    o.position.y as f32,
                    o.position.z as f32,
                ],
                traction_n: o.traction_n as f32,
            });
        }
    }

    /// Restart the phase averaging of both runs now.
    pub fn reset_averaging(&mut self) {
        self.sim.reset_averaging();
        self.baseline.reset_averaging();
        self.main_avg = Averages::default();
        self.base_avg = Averages::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_is_capped() {
        let mut r = Ring::new(3);
        for i in 0..10 {
            r.push(i);
        }
        assert_eq!(r.len(), 3);
        assert_eq!(r.as_slice(), &[7, 8, 9]);
        assert_eq!(r.capacity(), 3);
    }

    #[test]
    fn live_run_samples_and_baseline_in_lockstep() {
        let mut run = LiveRun::new(&Params::default()).unwrap();
        assert_eq!(run.baseline().params().model, Model::HouskaDiehl);
        assert_eq!(run.params().sim.discard_s, LIVE_DISCARD_S);
        let n = run.advance(5000, || false);
        assert_eq!(n, 5000);
        assert_eq!(run.sim().steps(), run.baseline().steps());
        // 5 s at 20 Hz, plus the initial sample.
        assert!((100..=102).contains(&run.series.traction_kn.len()));
        assert!((100..=101).contains(&run.trail.len()));
        assert!(run.running_mean_n() > 100.0);
    }

    #[test]
    fn user_discard_is_kept() {
        let mut p = Params::default();
        p.sim.discard_s = 50.0;
        assert_eq!(live_params(&p).sim.discard_s, 50.0);
    }
}
