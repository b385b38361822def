//! One batch item run to its end: what a worker does with a [`Command::Batch`], and what the
//! page's own runner does a slice at a time with the same [`PathSampler`]. The messages
//! themselves are [`super::protocol`]'s; this module runs them.

use super::protocol::{BatchItem, BatchResult, PathKeep, Task};
use super::report::RunReport;
use super::simulation::Simulation;
use super::study::{paper_cases, FLOWN_PATH_EVERY_S, FLOWN_PATH_KEEP_S};
use super::validation::acado_replay;
use super::ParamErrors;
use super::Params;
use glam::DVec3;

#[cfg(doc)]
use super::protocol::Command;

/// A batch run's flown path as its [`PathKeep`] asks, fed every step: the worker's run and
/// the page's sliced one keep the same positions.
#[derive(Clone, Debug)]
pub struct PathSampler {
    keep: Option<PathKeep>,
    next_t: f64,
    path: Vec<DVec3>,
}

impl PathSampler {
    /// For a run of `duration_s` seconds.
    pub fn new(keep: Option<PathKeep>, duration_s: f64) -> Self {
        let (next_t, cap) = keep.map_or((f64::INFINITY, 0), |k| {
            let n = (k.keep_s / k.every_s).max(0.0) as usize + 2;
            (duration_s - k.keep_s, n)
        });
        Self {
            keep,
            next_t,
            path: Vec::with_capacity(cap),
        }
    }

    /// One step's time and position.
    pub fn observe(&mut self, time_s: f64, position: DVec3) {
        if let Some(k) = self.keep {
            if time_s >= self.next_t {
                self.next_t = time_s + k.every_s - 1e-9;
                self.path.push(position);
            }
        }
    }

    /// The positions kept.
    pub fn into_path(self) -> Vec<DVec3> {
        self.path
    }
}

/// Run a batch item to its end, reporting progress in [0, 1] about 100 times. The report's
/// `wall_time_s` is left 0 for the caller (who owns a clock) to fill in.
pub fn run_batch_item(
    item: &BatchItem,
    progress: impl FnMut(f64),
) -> Result<BatchResult, ParamErrors> {
    let p = &item.params;
    let mut sim = Simulation::new(p.clone())?;
    if item.task == Task::AcadoReplay {
        let mut progress = progress;
        let replay = Box::new(acado_replay());
        progress(1.0);
        return Ok(BatchResult {
            job: item.job,
            index: item.index,
            report: RunReport::new(p, &sim.summary(), 0.0),
            path: Vec::new(),
            replay: Some(replay),
        });
    }
    let mut path = PathSampler::new(item.path, p.sim.duration_s);
    let summary = sim.run_to_end(|o| path.observe(o.time_s, o.position), progress);
    Ok(BatchResult {
        job: item.job,
        index: item.index,
        report: RunReport::new(p, &summary, 0.0),
        path: path.into_path(),
        replay: None,
    })
}

/// What a study run keeps of its flown path (the page draws the paths).
pub const FLOWN_PATH: PathKeep = PathKeep {
    keep_s: FLOWN_PATH_KEEP_S,
    every_s: FLOWN_PATH_EVERY_S,
};

/// The study as a batch job: the eight runs of [`paper_cases`]`(base)`, each keeping its
/// flown path ([`FLOWN_PATH`]), tagged `job`.
pub fn paper_batch(base: &Params, job: u64) -> Vec<BatchItem> {
    paper_cases(base)
        .into_iter()
        .enumerate()
        .map(|(index, (_, params))| BatchItem {
            job,
            index,
            ..BatchItem::fly(params, Some(FLOWN_PATH))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::live::LiveCore;
    use crate::sim::params::tests::short;
    use crate::sim::protocol::Reply;
    use crate::sim::study::run_many;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn every_reply_round_trips_bit_exactly() {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(40_000, || false);
        let delta = core.drain();
        assert!(delta.runs[0].avg.is_some(), "a delta with averages");
        let item = BatchItem {
            job: 1,
            index: 2,
            ..BatchItem::fly(
                short(),
                Some(PathKeep {
                    keep_s: 2.0,
                    every_s: 0.5,
                }),
            )
        };
        let finished = run_batch_item(&item, |_| {}).unwrap();
        assert_eq!(finished.path.len(), 4);
        let all = [
            Reply::Ready,
            Reply::Delta {
                gen: 4,
                pending: 99,
                paused: true,
                memory_bytes: 3.0e6,
                stepped: 123_456_789,
                delta,
            },
            Reply::Progress {
                job: 1,
                index: 2,
                fraction: 0.25,
            },
            Reply::Finished(finished),
            Reply::Failed {
                job: Some(1),
                message: "sim.dt_s = 0: must be > 0".into(),
            },
            Reply::Failed {
                job: None,
                message: "x".into(),
            },
        ];
        for r in all {
            let w = r.to_wire();
            assert_eq!(Reply::from_wire(&w).unwrap(), r, "{}", w.header);
        }
    }

    #[test]
    fn a_batch_item_is_the_same_run_as_the_cli_s() {
        let item = BatchItem {
            job: 0,
            index: 0,
            ..BatchItem::fly(short(), None)
        };
        let r = run_batch_item(&item, |_| {}).unwrap();
        let mut sim = Simulation::new(short()).unwrap();
        let s = sim.run_to_end(|_| {}, |_| {});
        assert_eq!(
            r.report.mean_traction_n.to_bits(),
            RunReport::new(&short(), &s, 0.0).mean_traction_n.to_bits()
        );
        assert!(r.path.is_empty());
    }

    #[test]
    fn a_paper_batch_item_with_its_path_matches_run_many() {
        let mut base = Params::default();
        base.sim.duration_s = 60.0;
        base.sim.discard_s = 20.0;
        let items = paper_batch(&base, 9);
        assert_eq!(items.len(), 8);
        let mut seen = 0.0;
        let r = run_batch_item(&items[3], |f| seen = f).unwrap();
        assert_eq!((r.job, r.index), (9, 3));
        assert_eq!(
            (r.report.direction.as_str(), r.report.model.as_str()),
            ("up", "houska-diehl")
        );
        assert_eq!(paper_cases(&base)[3].0, "centred");
        assert!((279..=281).contains(&r.path.len()), "{}", r.path.len());
        assert!(seen > 0.9);
        let p = &paper_cases(&base)[3].1;
        let m = &run_many(std::slice::from_ref(p), 1, |_| {}).unwrap()[0];
        assert_eq!(
            m.mean_traction_n, r.report.mean_traction_n,
            "same run, same numbers"
        );
    }
}
