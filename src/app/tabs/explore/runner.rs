//! A parameter sweep in progress (the Explore tab): its valid points as one [`Job`] (on the
//! worker pool, or stepped on this thread a few milliseconds per frame), as the paper's
//! study is. Rows are kept by row index as they finish, so the view can show them while the
//! rest still run.

use crate::app::engine::job::{Job, JobTiming};
use crate::sim::protocol::BatchItem;
use crate::sim::sweep::{SweepError, SweepPoint, SweepReport, SweepRow, SweepSpec};
use crate::sim::{keys, Params};
use std::collections::BTreeMap;
use web_time::Instant;

/// What became of a sweep (its job's state).
pub use crate::app::engine::job::JobState as Phase;

/// A sweep: its spec and base, every point, the rows known so far and the job running the
/// valid points.
pub struct SweepRun {
    pub spec: SweepSpec,
    /// The parameters every point starts from (the run duration included).
    pub base: Params,
    keys: Vec<String>,
    points: Vec<SweepPoint>,
    rows: Vec<Option<SweepRow>>,
    /// Point index of each job item (items are the valid points, in order).
    item_point: Vec<usize>,
    job: Job,
}

impl SweepRun {
    /// Expand `spec` on `base` and start it; points whose parameters do not validate get
    /// their (failed) rows at once.
    pub fn new(spec: SweepSpec, base: Params) -> Result<Self, SweepError> {
        let points = spec.points(&base)?;
        let keys = spec.keys();
        let rows: Vec<Option<SweepRow>> = points
            .iter()
            .map(|p| match &p.params {
                Err(e) => Some(SweepRow::failed(
                    p,
                    &keys,
                    format!("invalid parameters: {e}"),
                )),
                Ok(_) => None,
            })
            .collect();
        let (item_point, items): (Vec<usize>, Vec<BatchItem>) = points
            .iter()
            .filter_map(|p| {
                let params = p.params.as_ref().ok()?.clone();
                let item = BatchItem::fly(params, None);
                Some((p.index, item))
            })
            .unzip();
        let mut run = Self {
            spec,
            base,
            keys,
            points,
            rows,
            item_point,
            job: Job::start(items),
        };
        run.collect();
        Ok(run)
    }

    pub fn phase(&self) -> Phase {
        self.job.state()
    }

    /// The varied keys, in order.
    pub fn keys(&self) -> &[String] {
        &self.keys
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
        self.points.get(index)?.params.as_ref().ok()
    }

    /// Workers the sweep runs on (0: on the page).
    pub fn workers(&self) -> usize {
        self.job.workers()
    }

    /// Overall progress in [0, 1]: rows count whole, runs in progress by their share.
    pub fn progress(&self) -> f64 {
        let n = self.rows.len().max(1) as f64;
        let invalid = self.rows.len() - self.item_point.len();
        ((invalid as f64 + self.job.progress() * self.item_point.len() as f64) / n).min(1.0)
    }

    /// Seconds of wall time since the start (to the end once finished).
    pub fn elapsed_s(&self) -> f64 {
        self.job.elapsed_s()
    }

    /// The sweep's clock taken apart (startup, computing).
    pub fn timing(&self) -> JobTiming {
        self.job.timing()
    }

    /// Estimated wall time left, s (None before there is anything to go by).
    pub fn eta_s(&self) -> Option<f64> {
        self.job.eta_s()
    }

    /// Stop: the rows so far are kept.
    pub fn cancel(&mut self) {
        self.job.cancel();
    }

    /// Collect what the job finished, stepping it until `deadline` if it runs on the page.
    pub fn advance(&mut self, deadline: Instant) {
        self.job.advance(deadline);
        self.collect();
    }

    /// Turn the job's new outcomes into rows.
    fn collect(&mut self) {
        for i in self.job.take_arrived() {
            let (Some(&pt), Some(o)) = (self.item_point.get(i), self.job.outcome(i)) else {
                continue;
            };
            let row = match o {
                Ok(r) => SweepRow::of_report(&self.points[pt], &self.keys, &r.report),
                Err(why) => SweepRow::failed(&self.points[pt], &self.keys, why.clone()),
            };
            self.rows[pt] = Some(row);
        }
    }

    /// The sweep as `kiteloop sweep --format json` writes it: the rows known so far.
    pub fn report(&self) -> SweepReport {
        let mut changed = BTreeMap::new();
        for (k, v) in keys::non_default(&self.base) {
            if !self.keys.iter().any(|x| x == k) && k != "path.direction" && k != "model" {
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
