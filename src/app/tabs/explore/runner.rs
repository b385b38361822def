//! A parameter sweep in progress (the Explore tab): its points as one job ([`PointRuns`]: on
//! the worker pool, or stepped on this thread a few milliseconds per frame), as the paper's
//! study is. Rows are kept by row index as they finish, so the view can show them while the
//! rest still run.

use crate::app::engine::job::{JobTiming, PointRuns};
use crate::sim::sweep::{SweepError, SweepReport, SweepRow, SweepSpec};
use crate::sim::sweep_seeds::{Seeds, SEED_KEY};
use crate::sim::{keys, Params};
use std::collections::BTreeMap;
use web_time::Instant;

/// What became of a sweep (its job's state).
pub use crate::app::engine::job::JobState as Phase;

/// A sweep: its spec and base, its points run as a job, and the rows known so far.
pub struct SweepRun {
    pub spec: SweepSpec,
    /// The parameters every point starts from (the run duration included).
    pub base: Params,
    /// The gust patterns each point flies in (None: the base's own).
    pub seeds: Option<Seeds>,
    runs: PointRuns,
    rows: Vec<Option<SweepRow>>,
}

impl SweepRun {
    /// Expand `spec` on `base` (each point once per seed of `seeds`, the seed the last
    /// varied key, as `kiteloop sweep --seeds` does) and start it; points whose parameters do
    /// not validate get their (failed) rows at once.
    pub fn new(spec: SweepSpec, base: Params, seeds: Option<Seeds>) -> Result<Self, SweepError> {
        let mut points = spec.points(&base)?;
        let mut keys = spec.keys();
        if let Some(s) = seeds {
            points = s.expand(points);
            keys.push(SEED_KEY.into());
        }
        let rows = vec![None; points.len()];
        let runs = PointRuns::start(points, keys);
        let mut run = Self {
            spec,
            base,
            seeds,
            runs,
            rows,
        };
        run.collect();
        Ok(run)
    }

    pub fn phase(&self) -> Phase {
        self.runs.state()
    }

    /// The varied keys, in order.
    pub fn keys(&self) -> &[String] {
        self.runs.keys()
    }

    /// The rows known so far, in row order.
    pub fn rows(&self) -> impl Iterator<Item = &SweepRow> {
        self.rows.iter().flatten()
    }

    /// Rows known / rows in all.
    pub fn counts(&self) -> (usize, usize) {
        (self.rows.iter().flatten().count(), self.rows.len())
    }

    /// The parameters of the row with this index (None for an invalid point).
    pub fn params_of(&self, index: usize) -> Option<&Params> {
        self.runs.points().get(index)?.params.as_ref().ok()
    }

    /// Workers the sweep runs on (0: on the page).
    pub fn workers(&self) -> usize {
        self.runs.workers()
    }

    /// Overall progress in [0, 1]: rows count whole, runs in progress by their share.
    pub fn progress(&self) -> f64 {
        self.runs.progress()
    }

    /// Seconds of wall time since the start (to the end once finished).
    pub fn elapsed_s(&self) -> f64 {
        self.runs.elapsed_s()
    }

    /// The sweep's clock taken apart (startup, computing).
    pub fn timing(&self) -> JobTiming {
        self.runs.timing()
    }

    /// Estimated wall time left, s (None before there is anything to go by).
    pub fn eta_s(&self) -> Option<f64> {
        self.runs.eta_s()
    }

    /// Stop: the rows so far are kept.
    pub fn cancel(&mut self) {
        self.runs.cancel();
    }

    /// Collect what the job finished, stepping it until `deadline` if it runs on the page.
    pub fn advance(&mut self, deadline: Instant) {
        self.runs.advance(deadline);
        self.collect();
    }

    /// Keep the rows that ended, by row index.
    fn collect(&mut self) {
        for (i, row) in self.runs.take_rows() {
            self.rows[i] = Some(row);
        }
    }

    /// The sweep as `kiteloop sweep --format json` writes it: the rows known so far.
    pub fn report(&self) -> SweepReport {
        let mut changed = BTreeMap::new();
        for (k, v) in keys::non_default(&self.base) {
            if !self.keys().iter().any(|x| x == k) && k != "path.direction" && k != "model" {
                changed.insert(k.to_string(), v);
            }
        }
        SweepReport {
            spec: self.spec.clone(),
            shard: None,
            changed,
            rows: self.rows().cloned().collect(),
        }
    }
}
