//! The capped buffers a live run's views draw from: a ring per plotted quantity, the trail
//! on the sphere and the outputs of the last step that flew, one [`RunBuffers`] per run,
//! filled from that run's [`RunDelta`]s. Memory never grows past the caps.

use crate::sim::live::{Averages, RunDelta, SAMPLE_CAP};
use crate::sim::{Crash, StepOutput};
use egui_plot::PlotPoint;
use std::collections::VecDeque;

/// Trail points kept (15 s at one per [`crate::sim::live::SAMPLE_EVERY_S`], about two loops).
pub const TRAIL_CAP: usize = 300;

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
    /// Drop the newest `n` items (all of them if there are fewer).
    pub fn drop_newest(&mut self, n: usize) {
        self.buf.truncate(self.buf.len().saturating_sub(n));
    }
}

/// One point of the kite's trail: position (m) and traction (N).
#[derive(Clone, Copy, Debug)]
pub struct TrailPoint {
    pub pos: [f32; 3],
    pub traction_n: f32,
}

impl TrailPoint {
    /// The position, m.
    pub fn pos_m(&self) -> glam::DVec3 {
        glam::Vec3::from_array(self.pos).as_dvec3()
    }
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
    /// True wind speed at the kite (gusts included), m/s.
    pub wind_at_kite: Ring<PlotPoint>,
    /// Roll angle, deg.
    pub roll_deg: Ring<PlotPoint>,
    /// Full step outputs at the same instants (for the CSV export).
    pub outputs: Ring<StepOutput>,
}

impl Series {
    pub(super) fn new() -> Self {
        Self {
            traction_kn: Ring::new(SAMPLE_CAP),
            mean_kn: Ring::new(SAMPLE_CAP),
            apparent_wind: Ring::new(SAMPLE_CAP),
            wind_at_kite: Ring::new(SAMPLE_CAP),
            roll_deg: Ring::new(SAMPLE_CAP),
            outputs: Ring::new(SAMPLE_CAP),
        }
    }
}

/// One run of a live run, as buffers for the views.
#[derive(Clone, Debug)]
pub struct RunBuffers {
    pub series: Series,
    pub trail: Ring<TrailPoint>,
    /// The phase averages as of the latest completed loop.
    pub avg: Averages,
    pub(super) output: StepOutput,
    pub(super) steps: u64,
    pub(super) running_mean_n: f64,
    pub(super) crashed: Option<Crash>,
    pub(super) gust_time_s: Option<f64>,
}

impl RunBuffers {
    pub(super) fn new(output: StepOutput) -> Self {
        Self {
            series: Series::new(),
            trail: Ring::new(TRAIL_CAP),
            avg: Averages::default(),
            output,
            steps: 0,
            running_mean_n: 0.0,
            crashed: None,
            gust_time_s: None,
        }
    }
    /// The latest outputs that flew: while the run flies, its latest; after a crash, the
    /// last sample taken before it. The crashing step's own outputs are those of a state the
    /// core's checks refused (with eq. 5's drag negative the traction reads −3000 kN), so
    /// no readout, arrow or sentence shows them. A run that crashed at its start keeps the
    /// start's outputs here; [`RunBuffers::flown`] says there are none that flew.
    pub fn output(&self) -> &StepOutput {
        &self.output
    }
    /// [`RunBuffers::output`], or None for a run that could not start (nothing flew).
    pub fn flown(&self) -> Option<&StepOutput> {
        let at_start = self.crashed.as_ref().is_some_and(|c| c.at_start);
        (!at_start).then_some(&self.output)
    }
    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Mean traction since the start of the run, N (0 before the first step).
    pub fn running_mean_n(&self) -> f64 {
        self.running_mean_n
    }
    /// The crash that stopped the run.
    pub fn crashed(&self) -> Option<&Crash> {
        self.crashed.as_ref()
    }
    /// When the run's operating gust starts (from its parameters or fired live), s.
    pub fn gust_time_s(&self) -> Option<f64> {
        self.gust_time_s
    }

    pub(super) fn apply(&mut self, d: RunDelta) {
        for s in &d.samples {
            let o = &s.out;
            let t = o.time_s;
            let sr = &mut self.series;
            sr.traction_kn.push(PlotPoint::new(t, o.traction_n / 1e3));
            sr.mean_kn.push(PlotPoint::new(t, s.mean_n.max(0.0) / 1e3));
            sr.apparent_wind
                .push(PlotPoint::new(t, o.apparent_wind_m_s));
            sr.wind_at_kite.push(PlotPoint::new(t, o.wind_at_kite_m_s));
            sr.roll_deg.push(PlotPoint::new(t, o.roll_rad.to_degrees()));
            sr.outputs.push(*o);
            self.trail.push(TrailPoint {
                pos: o.position.as_vec3().to_array(),
                traction_n: o.traction_n as f32,
            });
        }
        match &d.crashed {
            // It crashed in this delta: its last sample flew (samples are taken of steps
            // that passed the checks), else the previous delta's outputs did.
            Some(c) if !c.at_start => {
                if let (None, Some(s)) = (&self.crashed, d.samples.last()) {
                    self.output = s.out;
                }
            }
            _ => self.output = d.output,
        }
        self.steps = d.steps;
        self.running_mean_n = d.running_mean_n;
        self.crashed = d.crashed;
        self.gust_time_s = d.gust_time_s;
        if let Some(a) = d.avg {
            self.avg = a;
        }
    }

    /// Forget the samples from `t_s` on (a run resumed at simulated time `t_s` sends them
    /// again: its next step's outputs are those of the state at `t_s`).
    pub(super) fn drop_from(&mut self, t_s: f64) {
        let n = self
            .series
            .outputs
            .iter()
            .rev()
            .take_while(|o| o.time_s > t_s - 1e-9)
            .count();
        let sr = &mut self.series;
        for r in [
            &mut sr.traction_kn,
            &mut sr.mean_kn,
            &mut sr.apparent_wind,
            &mut sr.roll_deg,
        ] {
            r.drop_newest(n);
        }
        sr.outputs.drop_newest(n);
        self.trail.drop_newest(n);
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
        assert_eq!(r.iter().copied().collect::<Vec<_>>(), [7, 8, 9]);
        assert_eq!(r.capacity(), 3);
    }

    /// A delta that crashed carries the refused state's outputs (a blown-up step can read
    /// −3000 kN): the buffers keep the last sample that flew, and nothing at a failed start.
    #[test]
    fn after_a_crash_the_outputs_are_the_last_that_flew() {
        use crate::sim::live::Sample;
        use crate::sim::CrashReason;
        let out = |t: f64, traction_n: f64| StepOutput {
            time_s: t,
            traction_n,
            forward_n: traction_n,
            ..StepOutput::default()
        };
        let crash = |at_start| Crash {
            time_s: 2.0,
            at_start,
            reason: CrashReason::NonFiniteTraction,
        };
        let mut b = RunBuffers::new(out(0.0, 1500.0));
        b.apply(RunDelta {
            output: out(1.0, 1600.0),
            ..RunDelta::default()
        });
        assert_eq!(b.output().traction_n, 1600.0);
        let sample = Sample {
            out: out(1.95, 1700.0),
            mean_n: 1600.0,
        };
        b.apply(RunDelta {
            samples: vec![sample],
            output: out(2.0, -3.0e6),
            crashed: Some(crash(false)),
            ..RunDelta::default()
        });
        assert_eq!(b.output().traction_n, 1700.0);
        assert_eq!(b.flown().map(|o| o.forward_n), Some(1700.0));
        // Later deltas of the stopped run change nothing.
        b.apply(RunDelta {
            output: out(2.0, -3.0e6),
            crashed: Some(crash(false)),
            ..RunDelta::default()
        });
        assert_eq!(b.output().traction_n, 1700.0);
        // No sample in the crashing delta: the previous delta's outputs flew.
        let mut b = RunBuffers::new(out(0.0, 1500.0));
        b.apply(RunDelta {
            output: out(2.0, -3.0e6),
            crashed: Some(crash(false)),
            ..RunDelta::default()
        });
        assert_eq!(b.output().traction_n, 1500.0);
        // A start that could not fly has nothing that flew.
        let mut b = RunBuffers::new(out(0.0, f64::NAN));
        b.apply(RunDelta {
            output: out(0.0, f64::NAN),
            crashed: Some(crash(true)),
            ..RunDelta::default()
        });
        assert!(b.flown().is_none());
    }
}
