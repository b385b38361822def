//! The live run without a UI: the simulation of the current parameters and, in lockstep, the
//! baseline with the other aerodynamic model, sampled for display.
//!
//! The browser app steps a [`LiveCore`] in a Web Worker (or in-process natively and in tests)
//! and receives [`Delta`]s: the samples taken since the previous delta, the latest outputs,
//! and the phase averages when a loop completed. A delta crosses the worker boundary as a
//! small JSON header plus one `f64` array ([`Delta::encode`] / [`Delta::decode`]).

use super::crash::Crash;
use super::loop_clock::Turns;
use super::output::{Forces, StepOutput};
use super::params::{Model, Params};
use super::phase::PhaseStats;
use super::simulation::Simulation;
use super::steering::Steering;
use super::towing::TowingStats;
use super::ParamErrors;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

mod resume;
pub use resume::Checkpoint;

/// Initial part of each live run excluded from the phase averages, s (the batch default is
/// 200 s; the live app shows statistics sooner). Used unless `sim.discard_s` is set.
pub const LIVE_DISCARD_S: f64 = 20.0;
/// Width of the rolling time-series window, s of simulated time.
pub const WINDOW_S: f64 = 30.0;
/// Sampling interval of the time series and of the kite trail, s of simulated time.
pub const SAMPLE_EVERY_S: f64 = 0.05;
/// Samples kept: one window.
pub const SAMPLE_CAP: usize = (WINDOW_S / SAMPLE_EVERY_S) as usize;
/// Steps between deadline checks when running against a deadline.
const CHUNK: u64 = 200;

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

/// One sample of a live run: the step's outputs and the running mean traction since the
/// start of the run (N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    pub out: StepOutput,
    pub mean_n: f64,
}

/// Phase averages of one simulation after a completed loop.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Averages {
    pub stats: Option<PhaseStats>,
    /// Phase-averaged traction, one value per bin from phase 0, N.
    pub curve: Vec<f64>,
    /// Per bin, the standard deviation over the loops averaged, N (the ±1σ band).
    pub spread: Vec<f64>,
    /// Where the turns lie on the phase axis (None before a loop was averaged).
    #[serde(default)]
    pub turns: Option<Turns>,
    /// The pull at the ship and the quasi-steady law over the same loops
    /// ([`super::towing`]; None before a loop was averaged).
    #[serde(default)]
    pub towing: Option<TowingStats>,
    /// Phase-averaged forward pull on the ship, one value per bin, N.
    #[serde(default)]
    pub forward_curve: Vec<f64>,
    /// Phase-averaged tension of the quasi-steady crosswind law, one value per bin, N.
    #[serde(default)]
    pub theory_curve: Vec<f64>,
}

impl Averages {
    /// Loops averaged.
    pub fn cycles(&self) -> usize {
        self.stats.as_ref().map_or(0, |s| s.cycles)
    }
    fn of(s: &Simulation) -> Self {
        let r = s.summary();
        Self {
            stats: r.stats,
            curve: r.curve,
            spread: r.spread,
            turns: r.turns,
            towing: r.towing,
            forward_curve: s.towing().forward_curve(),
            theory_curve: s.towing().theory_curve(),
        }
    }
}

/// What changed in one run of a live run since the previous [`LiveCore::drain`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunDelta {
    /// Samples taken since the previous delta, oldest first (at most [`SAMPLE_CAP`]: older
    /// ones fell out of the window anyway). Carried as numbers ([`Delta::encode_numbers`]).
    #[serde(skip)]
    pub samples: Vec<Sample>,
    /// Outputs of the latest state. Carried as numbers.
    #[serde(skip)]
    pub output: StepOutput,
    pub steps: u64,
    /// Mean traction since the start of the run, N.
    pub running_mean_n: f64,
    pub crashed: Option<Crash>,
    /// The run's averages, if a loop completed (or the averaging restarted) since the
    /// previous delta.
    pub avg: Option<Averages>,
    /// When the run's operating gust starts (from its parameters or fired live), s.
    #[serde(default)]
    pub gust_time_s: Option<f64>,
}

/// What changed in a live run since the previous [`LiveCore::drain`]: one [`RunDelta`] per
/// run, in the order the runs were given.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Delta {
    pub runs: Vec<RunDelta>,
}

/// One run of a live run and its sampling.
#[derive(Clone, Debug)]
struct Track {
    sim: Simulation,
    pending: VecDeque<Sample>,
    next_sample_t: f64,
    sum_traction: f64,
    n_traction: u64,
    cycles: usize,
    avg_dirty: bool,
}

impl Track {
    fn new(p: Params) -> Result<Self, ParamErrors> {
        let mut t = Self {
            sim: Simulation::new(p)?,
            pending: VecDeque::with_capacity(SAMPLE_CAP),
            next_sample_t: 0.0,
            sum_traction: 0.0,
            n_traction: 0,
            cycles: 0,
            avg_dirty: false,
        };
        let t0 = t.sim.output().time_s;
        t.record(t0);
        Ok(t)
    }

    fn running_mean_n(&self) -> f64 {
        if self.n_traction == 0 {
            0.0
        } else {
            self.sum_traction / self.n_traction as f64
        }
    }

    /// Up to `n` steps (fewer if the run crashes). Returns the steps taken.
    #[inline]
    fn step_n(&mut self, n: u64) -> u64 {
        for k in 0..n {
            // Two numbers of the step's outputs, not a copy of them (the sample takes one).
            let (time_s, traction_n) = match self.sim.step() {
                Ok(o) => (o.time_s, o.traction_n),
                Err(_) => return k,
            };
            self.sum_traction += traction_n;
            self.n_traction += 1;
            if time_s >= self.next_sample_t {
                self.record(time_s);
            }
        }
        n
    }

    /// Sample the run's current outputs (due at `time_s`).
    fn record(&mut self, time_s: f64) {
        self.next_sample_t = time_s + SAMPLE_EVERY_S - 1e-9;
        if self.pending.len() == SAMPLE_CAP {
            self.pending.pop_front();
        }
        let mean_n = self.running_mean_n();
        self.pending.push_back(Sample {
            out: *self.sim.output(),
            mean_n,
        });
    }

    fn note_cycles(&mut self) {
        let c = self.sim.averager().cycles();
        if c != self.cycles {
            self.cycles = c;
            self.avg_dirty = true;
        }
    }

    fn drain(&mut self) -> RunDelta {
        let d = RunDelta {
            samples: self.pending.drain(..).collect(),
            output: *self.sim.output(),
            steps: self.sim.steps(),
            running_mean_n: self.running_mean_n(),
            crashed: self.sim.crashed().cloned(),
            avg: self.avg_dirty.then(|| Averages::of(&self.sim)),
            gust_time_s: self.sim.gust_time_s(),
        };
        self.avg_dirty = false;
        d
    }
}

/// A live run: a main run and its companions (another direction, another model), stepped in
/// lockstep and sampled for the views.
///
/// The main run (the first) sets the pace: when it crashes the live run stops. A companion
/// that crashes simply stops where it crashed.
#[derive(Clone, Debug)]
pub struct LiveCore {
    tracks: Vec<Track>,
}

impl LiveCore {
    /// Start the runs `runs[0]` (the main run) and its companions, each with
    /// [`live_params`]. Fails if any parameters are invalid or the list is empty.
    pub fn new(runs: &[Params]) -> Result<Self, ParamErrors> {
        if runs.is_empty() {
            return Err(ParamErrors(vec![super::keys::ParamError {
                key: "runs".into(),
                value: "[]".into(),
                message: "a live run needs at least one run".into(),
            }]));
        }
        let tracks = runs
            .iter()
            .map(|p| Track::new(live_params(p)))
            .collect::<Result<_, _>>()?;
        Ok(Self { tracks })
    }

    /// The Flight view's runs: the user's parameters and the baseline with the other model.
    pub fn with_baseline(p: &Params) -> Result<Self, ParamErrors> {
        let mut b = p.clone();
        b.model = other_model(p.model);
        Self::new(&[p.clone(), b])
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.tracks.len()
    }
    /// Always false (a live run has a main run).
    pub fn is_empty(&self) -> bool {
        self.tracks.is_empty()
    }
    /// Run `i` (0: the main run).
    pub fn run(&self, i: usize) -> &Simulation {
        &self.tracks[i].sim
    }
    /// The main run.
    pub fn sim(&self) -> &Simulation {
        self.run(0)
    }
    /// Mean traction of run `i` since its start, N (0 before the first step).
    pub fn running_mean_n(&self, i: usize) -> f64 {
        self.tracks[i].running_mean_n()
    }

    /// Take up to `max_steps` steps of every run, stopping early once `deadline` returns
    /// true (checked every [`CHUNK`] steps) or the main run crashes. Returns the steps taken.
    ///
    /// The runs advance a chunk at a time, each in turn (lockstep to within one chunk, so a
    /// run's state stays in cache while it steps).
    pub fn advance(&mut self, max_steps: u64, mut deadline: impl FnMut() -> bool) -> u64 {
        let mut done = 0;
        let Some((main, companions)) = self.tracks.split_first_mut() else {
            return 0;
        };
        while done < max_steps {
            let n = CHUNK.min(max_steps - done);
            let taken = main.step_n(n);
            for c in companions.iter_mut() {
                c.step_n(taken);
            }
            done += taken;
            if taken < n || deadline() {
                break;
            }
        }
        self.tracks.iter_mut().for_each(Track::note_cycles);
        done
    }

    /// Fire the IEC operating gust now in every run (they share one time: [`Self::advance`]
    /// leaves them in step); returns its start time, s (None: no gust to fire).
    pub fn fire_gust(&mut self) -> Option<f64> {
        let mut t0 = None;
        for (i, t) in self.tracks.iter_mut().enumerate() {
            let fired = t.sim.fire_gust();
            if i == 0 {
                t0 = fired;
            }
        }
        t0
    }

    /// Who steers the main run now.
    pub fn steering(&self) -> Steering {
        self.sim().steering()
    }

    /// Hand the main run's steering to `s` from the next step on, live (no restart; its
    /// companions fly on under their autopilots: the baseline the student races). Taking the
    /// steering or giving it back restarts the averaging of every run, so that a run's phase
    /// averages are of one pilot's loops, never a blend; a new input of the same hand
    /// changes only the roll rate.
    pub fn set_steering(&mut self, s: Steering) {
        let Some(main) = self.tracks.first_mut() else {
            return;
        };
        let handed_over = main.sim.steering().is_manual() != s.is_manual();
        main.sim.set_steering(s);
        if handed_over {
            self.reset_averaging();
        }
    }

    /// Restart the phase averaging of every run now (the next delta carries empty averages).
    pub fn reset_averaging(&mut self) {
        for t in &mut self.tracks {
            t.sim.reset_averaging();
            t.cycles = 0;
            t.avg_dirty = true;
        }
    }

    /// Everything new since the previous call.
    pub fn drain(&mut self) -> Delta {
        Delta {
            runs: self.tracks.iter_mut().map(Track::drain).collect(),
        }
    }
}

/// Numbers per encoded [`StepOutput`].
pub const OUTPUT_LEN: usize = 18 + 8 * 3 + 5;
/// Numbers per encoded [`Sample`].
pub const SAMPLE_LEN: usize = OUTPUT_LEN + 1;

/// Append `o` to `buf` as [`OUTPUT_LEN`] numbers.
pub fn encode_output(o: &StepOutput, buf: &mut Vec<f64>) {
    buf.extend_from_slice(&[
        o.time_s,
        o.theta_rad,
        o.phi_rad,
        o.height_m,
        o.traction_n,
        o.apparent_wind_m_s,
        o.kite_speed_m_s,
        o.cl,
        o.cd,
        o.roll_rad,
        o.yaw_rate_rad_s,
        o.drift_angle_rad,
        o.target_index as f64,
        o.tracking_error_m,
        o.heading_error_rad,
        o.roll_rate_rad_s,
        o.phase,
        o.tracking_rms_m,
    ]);
    for v in [o.position, o.velocity]
        .iter()
        .chain(o.forces.to_array().iter())
        .chain(std::iter::once(&o.apparent_wind))
    {
        buf.extend_from_slice(&v.to_array());
    }
    buf.extend_from_slice(&[
        o.forward_n,
        o.side_n,
        o.up_n,
        o.theory_n,
        o.wind_at_kite_m_s,
    ]);
}

/// Read a [`StepOutput`] written by [`encode_output`] (`x` holds at least [`OUTPUT_LEN`]).
pub fn decode_output(x: &[f64]) -> StepOutput {
    let v = |i: usize| DVec3::new(x[18 + 3 * i], x[19 + 3 * i], x[20 + 3 * i]);
    StepOutput {
        time_s: x[0],
        theta_rad: x[1],
        phi_rad: x[2],
        height_m: x[3],
        traction_n: x[4],
        apparent_wind_m_s: x[5],
        kite_speed_m_s: x[6],
        cl: x[7],
        cd: x[8],
        roll_rad: x[9],
        yaw_rate_rad_s: x[10],
        drift_angle_rad: x[11],
        target_index: x[12] as usize,
        tracking_error_m: x[13],
        heading_error_rad: x[14],
        roll_rate_rad_s: x[15],
        phase: x[16],
        tracking_rms_m: x[17],
        forward_n: x[42],
        side_n: x[43],
        up_n: x[44],
        theory_n: x[45],
        wind_at_kite_m_s: x[46],
        position: v(0),
        velocity: v(1),
        forces: Forces::from_array([v(2), v(3), v(4), v(5), v(6)]),
        apparent_wind: v(7),
    }
}

impl Delta {
    /// The numbers the JSON header leaves out: per run, its latest output, the number of
    /// samples, then the samples (each [`SAMPLE_LEN`] numbers).
    pub fn encode_numbers(&self) -> Vec<f64> {
        let n: usize = self
            .runs
            .iter()
            .map(|r| OUTPUT_LEN + 1 + SAMPLE_LEN * r.samples.len())
            .sum();
        let mut data = Vec::with_capacity(n);
        for r in &self.runs {
            encode_output(&r.output, &mut data);
            data.push(r.samples.len() as f64);
            for s in &r.samples {
                encode_output(&s.out, &mut data);
                data.push(s.mean_n);
            }
        }
        data
    }

    /// Fill in the numbers written by [`Delta::encode_numbers`] (into a delta decoded from
    /// its header); false if they do not match the header's runs.
    pub fn decode_numbers(&mut self, mut data: &[f64]) -> bool {
        for r in &mut self.runs {
            if data.len() < OUTPUT_LEN + 1 {
                return false;
            }
            r.output = decode_output(data);
            let count = data[OUTPUT_LEN];
            data = &data[OUTPUT_LEN + 1..];
            if !(count >= 0.0 && count.fract() == 0.0 && count as usize * SAMPLE_LEN <= data.len())
            {
                return false;
            }
            let (samples, rest) = data.split_at(count as usize * SAMPLE_LEN);
            r.samples = samples
                .chunks_exact(SAMPLE_LEN)
                .map(|c| Sample {
                    out: decode_output(c),
                    mean_n: c[OUTPUT_LEN],
                })
                .collect();
            data = rest;
        }
        data.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Direction;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn samples_every_50_ms_and_baseline_in_lockstep() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        assert_eq!(core.run(1).params().model, Model::HouskaDiehl);
        assert_eq!(core.sim().params().sim.discard_s, LIVE_DISCARD_S);
        assert_eq!(core.advance(5000, || false), 5000);
        assert_eq!(core.sim().steps(), core.run(1).steps());
        let d = core.drain();
        assert_eq!(d.runs.len(), 2);
        for r in &d.runs {
            // 5 s at 20 Hz, plus the initial sample.
            assert!(
                (100..=102).contains(&r.samples.len()),
                "{}",
                r.samples.len()
            );
            assert_eq!(r.steps, 5000);
            assert!(r.running_mean_n > 100.0);
            assert!(r.avg.is_none(), "no loop averaged before the discard time");
        }
        assert!(core.drain().runs.iter().all(|r| r.samples.is_empty()));
    }

    #[test]
    fn each_run_equals_its_own_simulation() {
        // Lockstep in chunks changes nothing: every run is the simulation it would be alone.
        let mut up = Params::default();
        up.path.direction = Direction::Up;
        let mut core = LiveCore::new(&[Params::default(), up.clone()]).unwrap();
        core.advance(3000, || false);
        let mut alone = Simulation::new(live_params(&up)).unwrap();
        alone.run_for(3.0, |_| {}).unwrap();
        assert_eq!(core.run(1).output(), alone.output());
        assert!(LiveCore::new(&[]).is_err());
    }

    #[test]
    fn the_hand_steers_the_main_run_only_and_a_handover_restarts_the_averages() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(30_000, || false);
        assert!(core.drain().runs[0].avg.is_some(), "loops averaged at 30 s");
        core.set_steering(Steering::manual(-1.0));
        assert_eq!(core.steering(), Steering::manual(-1.0));
        assert_eq!(core.run(1).steering(), Steering::Autopilot, "the baseline");
        core.advance(200, || false);
        let d = core.drain();
        assert_eq!(
            d.runs[0].output.roll_rate_rad_s, -0.4,
            "the hand, at the limit"
        );
        for r in &d.runs {
            assert_eq!(
                r.avg.as_ref().map(Averages::cycles),
                Some(0),
                "averages restart"
            );
        }
        // A new input of the same hand is no handover.
        core.set_steering(Steering::manual(0.0));
        assert!(core.drain().runs[0].avg.is_none());
    }

    #[test]
    fn pending_samples_are_capped_at_one_window() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(40_000, || false);
        let d = core.drain();
        let r = &d.runs[0];
        assert_eq!(r.samples.len(), SAMPLE_CAP);
        assert!((r.samples[SAMPLE_CAP - 1].out.time_s - 39.95).abs() < 0.01);
        // After the discard time (20 s) loops complete, so the averages come along, with
        // their spread.
        let avg = r.avg.as_ref().expect("averages");
        assert!(avg.stats.is_some());
        assert_eq!(avg.spread.len(), avg.curve.len());
    }

    #[test]
    fn delta_numbers_round_trip_bit_exactly() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(30_000, || false);
        let d = core.drain();
        let data = d.encode_numbers();
        let header = serde_json::to_string(&d).unwrap();
        let mut back: Delta = serde_json::from_str(&header).unwrap();
        assert!(back.decode_numbers(&data));
        assert_eq!(back, d);
        let mut short: Delta = serde_json::from_str(&header).unwrap();
        assert!(!short.decode_numbers(&data[..data.len() - 1]));
        let mut long: Delta = serde_json::from_str(&header).unwrap();
        let mut more = data.clone();
        more.push(0.0);
        assert!(!long.decode_numbers(&more));
    }
}
