//! A grid of sweep points as one [`Job`]: the points whose parameters validate are its items,
//! and every point ends as a [`SweepRow`], the row its run gives (as `kiteloop sweep` builds
//! it from the run's report, bit for bit) or a failed row saying why (its parameters were
//! refused, or its worker failed). The Explore tab's sweeps and the Towing tab's polar keep
//! their rows from here; how the rows are gathered and shown is theirs.

use super::{Job, JobState, JobTiming};
use crate::sim::protocol::BatchItem;
use crate::sim::sweep::{SweepPoint, SweepRow};
use web_time::Instant;

/// The points, the job running the valid ones, and the rows not yet handed out.
pub struct PointRuns {
    keys: Vec<String>,
    points: Vec<SweepPoint>,
    /// Position in `points` of each job item (the valid points, in order).
    item_point: Vec<usize>,
    job: Job,
    /// Rows ended but not yet taken (the invalid points' at the start).
    ended: Vec<(usize, SweepRow)>,
}

impl PointRuns {
    /// Start the valid points of `points` (rows keyed by `keys`, the varied keys in order).
    pub fn start(points: Vec<SweepPoint>, keys: Vec<String>) -> Self {
        let mut ended = Vec::new();
        let mut item_point = Vec::new();
        let mut items = Vec::new();
        for (i, p) in points.iter().enumerate() {
            match &p.params {
                Ok(params) => {
                    item_point.push(i);
                    items.push(BatchItem::fly(params.clone(), None));
                }
                Err(e) => {
                    let why = format!("invalid parameters: {e}");
                    ended.push((i, SweepRow::failed(p, &keys, why)));
                }
            }
        }
        Self {
            keys,
            points,
            item_point,
            job: Job::start(items),
            ended,
        }
    }

    /// The varied keys, in order.
    pub fn keys(&self) -> &[String] {
        &self.keys
    }

    pub fn points(&self) -> &[SweepPoint] {
        &self.points
    }

    /// Collect the job's outcomes, stepping it until `deadline` if it runs on the page.
    pub fn advance(&mut self, deadline: Instant) {
        self.job.advance(deadline);
    }

    /// The rows that ended since the previous call, with their point's position in
    /// [`PointRuns::points`].
    pub fn take_rows(&mut self) -> Vec<(usize, SweepRow)> {
        let mut out = std::mem::take(&mut self.ended);
        for i in self.job.take_arrived() {
            let (Some(&pt), Some(o)) = (self.item_point.get(i), self.job.outcome(i)) else {
                continue;
            };
            let row = match o {
                Ok(r) => SweepRow::of_report(&self.points[pt], &self.keys, &r.report),
                Err(why) => SweepRow::failed(&self.points[pt], &self.keys, why.clone()),
            };
            out.push((pt, row));
        }
        out
    }

    /// Overall progress in [0, 1]: invalid points count whole, runs by their share.
    pub fn progress(&self) -> f64 {
        let all = self.points.len().max(1) as f64;
        let invalid = (self.points.len() - self.item_point.len()) as f64;
        ((invalid + self.job.progress() * self.item_point.len() as f64) / all).min(1.0)
    }

    pub fn state(&self) -> JobState {
        self.job.state()
    }

    /// Seconds of wall time since the start (to the end once finished).
    pub fn elapsed_s(&self) -> f64 {
        self.job.elapsed_s()
    }

    /// The clock taken apart (startup, computing).
    pub fn timing(&self) -> JobTiming {
        self.job.timing()
    }

    /// Estimated wall time left, s (None before there is anything to go by).
    pub fn eta_s(&self) -> Option<f64> {
        self.job.eta_s()
    }

    /// Workers the runs go to (0: on the page).
    pub fn workers(&self) -> usize {
        self.job.workers()
    }

    /// Stop: the rows so far are kept.
    pub fn cancel(&mut self) {
        self.job.cancel();
    }
}
