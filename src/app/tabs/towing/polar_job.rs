//! The Towing tab's polar as a background [`Job`]: its runs are plain parameter sets
//! ([`polar_batch`], the same points `kiteloop polar` flies), run on the warm pool of batch
//! workers (or stepped on this thread a slice per frame where there is none), each to its end
//! as `kiteloop polar` runs it, so a row equals the CLI's bit for bit. Runs are gathered by
//! polar row (angle and direction): a row appears once every placement of it has ended, and a
//! row none of whose runs flew is marked "no flight" by [`polar_rows`], never a zero.

use crate::app::engine::job::PointRuns;
use crate::sim::polar::{polar_rows, PolarRow, PolarSpec, ANGLE_KEY};
use crate::sim::sweep::{
    Axis, SweepError, SweepPoint, SweepRow, SLOW_LOOPS_DISCARD_S, SLOW_LOOPS_DURATION_S,
};
use crate::sim::{Direction, Params};
use web_time::Instant;

/// What the polar's job is doing (its job's state).
pub use crate::app::engine::job::JobState as Phase;

/// The wind angles of the page's polar: 0° to 150° in 16 points (as STUDIES.md's).
pub const ANGLES: (f64, f64, usize) = (0.0, 150.0, 16);
/// The placements tried with "best placement": the figure's offset from the apparent wind.
pub const BEST: (&str, f64, f64, usize) = ("path.offset_azimuth_deg", -60.0, 60.0, 13);

/// The polar the page flies for `p`: 16 angles, both directions, the model of `p`, and with
/// `best` the 13 placements at each angle.
pub fn polar_spec(p: &Params, best: bool) -> PolarSpec {
    PolarSpec {
        angles: Axis {
            key: ANGLE_KEY.into(),
            lo: ANGLES.0,
            hi: ANGLES.1,
            n: ANGLES.2,
        },
        best: best.then(|| Axis {
            key: BEST.0.into(),
            lo: BEST.1,
            hi: BEST.2,
            n: BEST.3,
        }),
        directions: vec![Direction::Down, Direction::Up],
        models: vec![p.model],
    }
}

/// The runs' base: the user's parameters with the run that counts a placement's loops whole
/// (120 s, the first 40 s not averaged: [`SLOW_LOOPS_DURATION_S`]), as `kiteloop polar
/// --set sim.duration_s=120 --set sim.discard_s=40`.
pub fn polar_base(p: &Params) -> Params {
    let mut b = p.clone();
    b.sim.duration_s = SLOW_LOOPS_DURATION_S;
    b.sim.discard_s = SLOW_LOOPS_DISCARD_S;
    b
}

/// Every run of the page's polar for `p`, as plain parameter sets.
pub fn polar_batch(p: &Params, best: bool) -> Result<(PolarSpec, Vec<SweepPoint>), SweepError> {
    let spec = polar_spec(p, best);
    let points = spec.points(&polar_base(p), None)?;
    Ok((spec, points))
}

/// The polar in progress: its runs, the rows of the angles whose runs all ended, and the
/// job running the valid points.
pub struct PolarJob {
    pub spec: PolarSpec,
    /// The parameters it was started for (the user's, before the quick run length).
    pub params: Params,
    runs: PointRuns,
    /// Each point's row, once its run ended.
    got: Vec<Option<SweepRow>>,
    /// Runs ended per polar row (group).
    ended: Vec<usize>,
    rows: Vec<PolarRow>,
}

impl PolarJob {
    /// Start the polar of `p` (with `best`, every placement at each angle).
    pub fn new(p: &Params, best: bool) -> Result<Self, SweepError> {
        let (spec, points) = polar_batch(p, best)?;
        Ok(Self::of_points(spec, p, points))
    }

    /// Start the runs `points` of `spec`: the valid ones as one job, the invalid ones ended
    /// at once with their reason.
    fn of_points(spec: PolarSpec, p: &Params, points: Vec<SweepPoint>) -> Self {
        let keys = spec.sweep().keys();
        let mut job = Self {
            ended: vec![0; spec.groups()],
            got: vec![None; points.len()],
            spec,
            params: p.clone(),
            rows: Vec::new(),
            runs: PointRuns::start(points, keys),
        };
        job.collect();
        job
    }

    pub fn phase(&self) -> Phase {
        self.runs.state()
    }

    /// The rows of the angles whose runs have all ended, in row order.
    pub fn rows(&self) -> &[PolarRow] {
        &self.rows
    }

    /// Runs ended / runs in all.
    pub fn counts(&self) -> (usize, usize) {
        (self.got.iter().flatten().count(), self.got.len())
    }

    /// Share of the steps taken, in [0, 1] (ended runs count whole, runs in progress by
    /// their share).
    pub fn progress(&self) -> f64 {
        self.runs.progress()
    }

    /// Seconds of wall time since the start (to the end once finished).
    pub fn elapsed_s(&self) -> f64 {
        self.runs.elapsed_s()
    }

    /// Workers it runs on (0: on the page).
    pub fn workers(&self) -> usize {
        self.runs.workers()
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

    /// Turn the job's new outcomes into the runs' rows.
    fn collect(&mut self) {
        for (i, row) in self.runs.take_rows() {
            self.record(i, row);
        }
    }

    /// Keep run `i`'s row; once every run of its polar row ended, the polar's rows follow.
    fn record(&mut self, i: usize, row: SweepRow) {
        if self.got[i].is_some() {
            return;
        }
        self.got[i] = Some(row);
        let g = self.spec.group_of(self.runs.points()[i].index);
        self.ended[g] += 1;
        if self.ended[g] == self.spec.placements() {
            let complete: Vec<SweepRow> = self
                .got
                .iter()
                .flatten()
                .filter(|r| self.ended[self.spec.group_of(r.index)] == self.spec.placements())
                .cloned()
                .collect();
            self.rows = polar_rows(&self.spec, &complete);
        }
    }

    /// True when this polar was computed for `p` as it flies now (another angle, direction
    /// or, with best placement, offset do not count: the polar varies them itself).
    pub fn fits(&self, p: &Params) -> bool {
        let norm = |q: &Params| {
            let mut q = polar_base(q);
            q.wind.angle_deg = 0.0;
            q.path.direction = Direction::Down;
            if self.spec.best.is_some() {
                q.path.offset_azimuth_deg = 0.0;
            }
            q
        };
        norm(p) == norm(&self.params)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::sweep::run_point;

    fn run_out(job: &mut PolarJob) {
        for _ in 0..1_000_000 {
            if job.phase() != Phase::Running {
                return;
            }
            job.advance(Instant::now() + std::time::Duration::from_millis(5));
        }
        panic!("the polar did not end");
    }

    #[test]
    fn the_batch_is_the_clis_polar_and_a_page_row_equals_its_run() {
        let p = Params::default();
        let (spec, points) = polar_batch(&p, false).unwrap();
        assert_eq!(points.len(), 32);
        assert_eq!(spec.groups(), 32);
        let (_, best) = polar_batch(&p, true).unwrap();
        assert_eq!(best.len(), 416);
        // A short polar (shorter runs than the page's, for the test) run as the job runs
        // it, against `kiteloop polar`'s own run of a point.
        let mut points = points;
        for pt in &mut points {
            if let Ok(pp) = &mut pt.params {
                pp.sim.duration_s = 30.0;
                pp.sim.discard_s = 4.0;
            }
        }
        points.truncate(4);
        let mut job = PolarJob::of_points(spec, &p, points);
        assert_eq!(job.phase(), Phase::Running);
        assert_eq!(job.progress(), 0.0);
        run_out(&mut job);
        assert_eq!(job.phase(), Phase::Done);
        assert_eq!(job.counts(), (4, 4));
        assert_eq!(job.rows().len(), 4);
        let want = run_point(&job.runs.points()[3], job.runs.keys());
        assert_eq!(job.got[3].as_ref(), Some(&want));
        assert!(job.rows()[3].flew, "{:?}", job.rows()[3]);
        assert_eq!(job.rows()[3].forward_mean_n, Some(want.forward_mean_n));
        assert_eq!(job.progress(), 1.0);
    }

    #[test]
    fn a_row_whose_every_placement_crashes_is_no_flight_and_never_a_zero() {
        let p = Params::default();
        let (spec, mut points) = polar_batch(&p, true).unwrap();
        // The first row's 13 placements (angle 0°, down), without wind: each falls.
        let first: Vec<usize> = (points.iter())
            .filter(|pt| spec.group_of(pt.index) == 0)
            .map(|pt| pt.index)
            .collect();
        assert_eq!(first.len(), 13);
        points.retain(|pt| first.contains(&pt.index));
        for pt in &mut points {
            if let Ok(pp) = &mut pt.params {
                pp.wind.speed_ref_m_s = 0.0;
            }
        }
        let mut job = PolarJob::of_points(spec, &p, points);
        run_out(&mut job);
        let rows = job.rows();
        assert_eq!(rows.len(), 1, "{rows:?}");
        assert!(!rows[0].flew, "{:?}", rows[0]);
        assert_eq!(rows[0].forward_mean_n, None);
        assert_eq!(rows[0].failed_runs, 13);
        assert_eq!(rows[0].status, crate::sim::sweep_row::Standing::Crashed);
    }

    #[test]
    fn another_angle_keeps_the_polar_and_another_ship_speed_does_not() {
        let p = Params::default();
        let mut job = PolarJob::new(&p, false).unwrap();
        job.cancel();
        let mut q = p.clone();
        q.wind.angle_deg = 60.0;
        q.path.direction = Direction::Up;
        assert!(job.fits(&q));
        q.ship.speed_m_s = 3.0;
        assert!(!job.fits(&q));
    }
}
