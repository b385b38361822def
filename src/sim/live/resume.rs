//! A live run written down and taken up again: the page keeps a [`Checkpoint`] of the run
//! its worker steps, about once a second, and a fresh worker (or the page itself) resumes
//! from it when the worker is lost, with its averages.
//!
//! Stepping is deterministic and a checkpoint holds everything stepping changes (the state,
//! the controller's memory, the phase averagers with their loop in progress, the rainflow
//! counter, the loop clock, the running mean, the sampling clock; [`super::super::checkpoint`]),
//! so a resumed run reaches the same bits as one never interrupted. Only the samples not yet
//! sent are not kept: the page already has those up to the checkpoint, and drops the ones it
//! received after it.

use super::{LiveCore, Track};
use crate::sim::checkpoint::{saved, Reader, Saved};
use crate::sim::output::StepOutput;
use crate::sim::{Crash, Params, Steering};
use serde::{Deserialize, Serialize};

/// A live run as of one moment: its runs' parameters (as flown, [`super::live_params`]
/// applied) and crashes in the JSON header, and the rest of their memory as numbers (carried
/// beside the header, [`crate::sim::protocol::Wire`]).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Checkpoint {
    pub runs: Vec<Params>,
    /// Per run, the crash that stopped it.
    pub crashed: Vec<Option<Crash>>,
    /// The main run's simulated time, s.
    pub time_s: f64,
    /// Who steered the main run (an input, not memory: a resumed run goes on steered the
    /// same way, the hand's input as it last was).
    #[serde(default)]
    pub steering: Steering,
    /// Everything else, run after run ([`Saved`]).
    #[serde(skip)]
    pub numbers: Vec<f64>,
}

impl Checkpoint {
    /// The numbers' bits (NaN included): two checkpoints are the same run if these and the
    /// header are equal.
    pub fn bits(&self) -> Vec<u64> {
        self.numbers.iter().map(|x| x.to_bits()).collect()
    }
}

impl PartialEq for Checkpoint {
    fn eq(&self, o: &Self) -> bool {
        (
            &self.runs,
            &self.crashed,
            self.time_s.to_bits(),
            self.steering,
            self.bits(),
        ) == (
            &o.runs,
            &o.crashed,
            o.time_s.to_bits(),
            o.steering,
            o.bits(),
        )
    }
}

impl Saved for StepOutput {
    fn save(&self, out: &mut Vec<f64>) {
        super::encode_output(self, out);
    }
    fn load(&mut self, r: &mut Reader) -> Result<(), crate::sim::checkpoint::Bad> {
        let mut x = [0.0; super::OUTPUT_LEN];
        for v in &mut x {
            *v = r.number()?;
        }
        *self = super::decode_output(&x);
        Ok(())
    }
}

// The pending samples are left out (see the module doc).
saved!(Track {
    sim,
    next_sample_t,
    sum_traction,
    n_traction,
    cycles
});

impl LiveCore {
    /// Everything needed to take the run up again where it is now.
    pub fn checkpoint(&self) -> Checkpoint {
        let mut numbers = Vec::new();
        self.tracks.iter().for_each(|t| t.save(&mut numbers));
        Checkpoint {
            runs: self.tracks.iter().map(|t| t.sim.params().clone()).collect(),
            crashed: self
                .tracks
                .iter()
                .map(|t| t.sim.crashed().cloned())
                .collect(),
            time_s: self.sim().time(),
            steering: self.steering(),
            numbers,
        }
    }

    /// The live run `c` was written from, as it was then; its next delta carries the
    /// averages. Fails, saying why, on a checkpoint that does not fit its parameters.
    pub fn resume(c: &Checkpoint) -> Result<Self, String> {
        if c.runs.is_empty() || c.crashed.len() != c.runs.len() {
            return Err("a checkpoint without its runs".into());
        }
        let mut r = Reader::new(&c.numbers);
        let mut tracks = Vec::with_capacity(c.runs.len());
        for (p, crashed) in c.runs.iter().zip(&c.crashed) {
            let mut t = Track::new(p.clone()).map_err(|e| e.to_string())?;
            t.pending.clear();
            t.load(&mut r).map_err(|e| e.to_string())?;
            t.sim.set_crashed(crashed.clone());
            t.avg_dirty = true;
            tracks.push(t);
        }
        if r.left() > 0 {
            return Err(format!("{} numbers too many in a checkpoint", r.left()));
        }
        // Straight into the main run: handing it over again would restart its averaging.
        tracks[0].sim.set_steering(c.steering);
        Ok(Self { tracks })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::live::Delta;
    use crate::sim::protocol::{Command, Reply};
    use crate::sim::Direction;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Steps of `s` seconds at the default 1 ms step.
    fn steps(s: f64) -> u64 {
        (s * 1000.0).round() as u64
    }

    /// A checkpoint as the page keeps it and hands it to a fresh worker: from the worker's
    /// reply to the page, then in the page's command to the next worker.
    fn through_the_wire(c: Checkpoint) -> Checkpoint {
        let reply = Reply::Checkpoint {
            gen: 4,
            checkpoint: c,
        }
        .to_wire();
        let Ok(Reply::Checkpoint { checkpoint, .. }) = Reply::from_wire(&reply) else {
            panic!("a checkpoint reply")
        };
        let cmd = Command::Resume { gen: 5, checkpoint }.to_wire();
        match Command::from_wire(&cmd) {
            Ok(Command::Resume { checkpoint, .. }) => checkpoint,
            other => panic!("a resume command, not {other:?}"),
        }
    }

    /// One run flown to 100 s without a stop, and the same run whose worker is lost at 37 s:
    /// the page's last checkpoint is from 36.4 s (they come about once a second), a fresh
    /// worker resumes from it and flies on to 100 s. The two end in the same bits: the whole
    /// memory, and the delta the page receives (samples, running mean, averages).
    fn killed_at_37_s_ends_as_if_never_stopped(runs: &[Params]) {
        let mut whole = LiveCore::new(runs).unwrap();
        whole.advance(steps(36.4), || false);
        let _ = whole.drain();
        whole.advance(steps(100.0 - 36.4), || false);
        let whole_delta = whole.drain();

        let mut lost = LiveCore::new(runs).unwrap();
        lost.advance(steps(36.4), || false);
        let _ = lost.drain();
        let kept = through_the_wire(lost.checkpoint());
        assert_eq!(kept, lost.checkpoint());
        // The worker flew on to 37 s and was lost: what it did after the checkpoint is gone.
        lost.advance(steps(0.6), || false);
        drop(lost);
        let mut resumed = LiveCore::resume(&kept).unwrap();
        assert!((resumed.sim().time() - 36.4).abs() < 1e-9);
        resumed.advance(steps(100.0 - 36.4), || false);
        assert_eq!(resumed.checkpoint(), whole.checkpoint(), "the whole memory");
        let resumed_delta: Delta = resumed.drain();
        assert_eq!(resumed_delta, whole_delta, "what the page receives");
        let avg = whole_delta.runs[0].avg.as_ref().expect("averages at 100 s");
        assert!(avg.cycles() >= 5, "loops averaged across the stop");
        let summary = |c: &LiveCore| serde_json::to_string(&c.sim().summary()).unwrap();
        assert_eq!(summary(&resumed), summary(&whole), "the run's report");
    }

    #[test]
    fn a_flight_killed_at_37_s_reports_the_same_bits_at_100_s() {
        let p = Params::default();
        let mut b = p.clone();
        b.model = crate::sim::live::other_model(p.model);
        killed_at_37_s_ends_as_if_never_stopped(&[p, b]);
    }

    #[test]
    fn a_gusty_comparison_killed_at_37_s_reports_the_same_bits_at_100_s() {
        // Turbulence (the wind's series rebuilt from its seed), an operating gust after the
        // stop, and both directions.
        let mut down = Params::default();
        down.wind.turbulence_intensity = 0.15;
        down.wind.seed = 7;
        down.wind.gust_time_s = 50.0;
        let mut up = down.clone();
        up.path.direction = Direction::Up;
        killed_at_37_s_ends_as_if_never_stopped(&[down, up]);
    }

    #[test]
    fn a_run_steered_by_hand_resumes_steered_by_hand_to_the_bit() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(steps(25.0), || false);
        core.set_steering(Steering::manual(0.5));
        core.advance(steps(0.3), || false);
        let kept = through_the_wire(core.checkpoint());
        let mut resumed = LiveCore::resume(&kept).unwrap();
        assert_eq!(resumed.steering(), Steering::manual(0.5));
        assert_eq!(resumed.run(1).steering(), Steering::Autopilot);
        core.advance(steps(1.0), || false);
        resumed.advance(steps(1.0), || false);
        assert_eq!(resumed.checkpoint(), core.checkpoint());
    }

    #[test]
    fn a_restarted_averaging_and_a_crashed_companion_are_kept() {
        let mut crashing = Params::default();
        crashing.wind.speed_ref_m_s = 2.0;
        let mut core = LiveCore::new(&[Params::default(), crashing]).unwrap();
        core.advance(steps(30.0), || false);
        core.reset_averaging();
        core.advance(steps(5.0), || false);
        assert!(core.run(1).crashed().is_some(), "too little wind crashes");
        let c = through_the_wire(core.checkpoint());
        let mut back = LiveCore::resume(&c).unwrap();
        assert_eq!(back.run(1).crashed(), core.run(1).crashed());
        core.advance(steps(30.0), || false);
        back.advance(steps(30.0), || false);
        assert_eq!(back.checkpoint(), core.checkpoint());
    }

    #[test]
    fn a_checkpoint_that_does_not_fit_its_runs_is_refused() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(steps(25.0), || false);
        let good = core.checkpoint();
        let mut short = good.clone();
        short.numbers.pop();
        assert!(LiveCore::resume(&short).is_err());
        let mut long = good.clone();
        long.numbers.push(0.0);
        assert!(LiveCore::resume(&long).unwrap_err().contains("too many"));
        let mut other = good.clone();
        other.runs[0].sim.phase_bins = 50;
        assert!(LiveCore::resume(&other).is_err(), "bins that do not fit");
        let none = Checkpoint::default();
        assert!(LiveCore::resume(&none).is_err());
    }
}
