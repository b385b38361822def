//! The Towing tab's polar as a background job: its runs are plain parameter sets
//! ([`polar_batch`], the same points `kiteloop polar` flies), stepped one after another on
//! this thread a slice per frame, each to its end exactly as `kiteloop polar` runs it, so a
//! row equals the CLI's bit for bit. The batch is built apart from the stepping so that a
//! pool of workers can take the same list of points unchanged.

use crate::sim::polar::{polar_rows, PolarRow, PolarSpec, ANGLE_KEY};
use crate::sim::report::RunReport;
use crate::sim::sweep::{
    Axis, SweepError, SweepPoint, SweepRow, QUICK_DISCARD_S, QUICK_DURATION_S,
};
use crate::sim::{Direction, Params, Simulation};
use web_time::Instant;

/// The wind angles of the page's polar: 0° to 150° in 16 points (as STUDIES.md's).
pub const ANGLES: (f64, f64, usize) = (0.0, 150.0, 16);
/// The placements tried with "best placement": the figure's offset from the apparent wind.
pub const BEST: (&str, f64, f64, usize) = ("path.offset_azimuth_deg", -60.0, 60.0, 13);
/// Steps between deadline checks.
const STEP_CHUNK: u64 = 500;

/// What the polar's job is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Running,
    Done,
    Cancelled,
}

impl Phase {
    /// The status element's word.
    pub fn key(self) -> &'static str {
        match self {
            Phase::Running => "running",
            Phase::Done => "done",
            Phase::Cancelled => "cancelled",
        }
    }
}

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

/// The runs' base: the user's parameters with the quick run length (30 s, the first 10 s
/// not averaged), as `kiteloop polar --set sim.duration_s=30 --set sim.discard_s=10`.
pub fn polar_base(p: &Params) -> Params {
    let mut b = p.clone();
    b.sim.duration_s = QUICK_DURATION_S;
    b.sim.discard_s = QUICK_DISCARD_S;
    b
}

/// Every run of the page's polar for `p`, as plain parameter sets: what a batch job on a
/// pool of workers would take.
pub fn polar_batch(p: &Params, best: bool) -> Result<(PolarSpec, Vec<SweepPoint>), SweepError> {
    let spec = polar_spec(p, best);
    let points = spec.points(&polar_base(p), None)?;
    Ok((spec, points))
}

/// The run being stepped: its point, its simulation and its step count.
struct Current {
    point: usize,
    sim: Simulation,
    total: u64,
}

/// The polar in progress: its runs, the rows of the angles whose runs all ended, and how far
/// it got.
pub struct PolarJob {
    pub spec: PolarSpec,
    /// The parameters it was started for (the user's, before the quick run length).
    pub params: Params,
    keys: Vec<String>,
    points: Vec<SweepPoint>,
    runs: Vec<Option<SweepRow>>,
    /// Runs ended per polar row (group).
    ended: Vec<usize>,
    rows: Vec<PolarRow>,
    current: Option<Current>,
    next: usize,
    phase: Phase,
    started: Instant,
    wall_s: Option<f64>,
}

impl PolarJob {
    /// Start the polar of `p` (with `best`, every placement at each angle).
    pub fn new(p: &Params, best: bool) -> Result<Self, SweepError> {
        let (spec, points) = polar_batch(p, best)?;
        let keys = spec.sweep().keys();
        let mut job = Self {
            ended: vec![0; spec.groups()],
            runs: vec![None; points.len()],
            spec,
            params: p.clone(),
            keys,
            points,
            rows: Vec::new(),
            current: None,
            next: 0,
            phase: Phase::Running,
            started: Instant::now(),
            wall_s: None,
        };
        job.finish_if_complete();
        Ok(job)
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The rows of the angles whose runs have all ended, in row order.
    pub fn rows(&self) -> &[PolarRow] {
        &self.rows
    }

    /// Runs ended / runs in all.
    pub fn counts(&self) -> (usize, usize) {
        (self.runs.iter().flatten().count(), self.runs.len())
    }

    /// Share of the steps taken, in [0, 1] (ended runs count whole).
    pub fn progress(&self) -> f64 {
        let (done, all) = self.counts();
        let part = self
            .current
            .as_ref()
            .map_or(0.0, |c| c.sim.steps() as f64 / c.total.max(1) as f64);
        ((done as f64 + part) / all.max(1) as f64).min(1.0)
    }

    /// Wall time since the start (to the end once it ended), s.
    pub fn elapsed_s(&self) -> f64 {
        self.wall_s
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Stop; the rows so far stay.
    pub fn cancel(&mut self) {
        if self.phase == Phase::Running {
            self.phase = Phase::Cancelled;
            self.stop();
        }
    }

    fn stop(&mut self) {
        self.wall_s = Some(self.started.elapsed().as_secs_f64());
        self.current = None;
    }

    fn finish_if_complete(&mut self) {
        if self.phase == Phase::Running && self.runs.iter().all(Option::is_some) {
            self.phase = Phase::Done;
            self.stop();
        }
    }

    /// Step the runs until `deadline` (checked every few hundred steps).
    pub fn advance(&mut self, deadline: Instant) {
        while self.phase == Phase::Running {
            if self.current.is_none() && !self.start_next() {
                break;
            }
            let c = self.current.as_mut().expect("a run");
            let mut ended = false;
            for _ in 0..STEP_CHUNK {
                // As `Simulation::run_to_end`: to the step count, or to the crash.
                if c.sim.steps() >= c.total || c.sim.step().is_err() {
                    ended = true;
                    break;
                }
            }
            if ended {
                let c = self.current.take().expect("a run");
                let report = RunReport::new(c.sim.params(), &c.sim.summary(), 0.0);
                let row = SweepRow::of_report(&self.points[c.point], &self.keys, &report);
                self.record(c.point, row);
            }
            if Instant::now() >= deadline {
                break;
            }
        }
        self.finish_if_complete();
    }

    /// Start the next run; false when none is left.
    fn start_next(&mut self) -> bool {
        while self.next < self.points.len() {
            let i = self.next;
            self.next += 1;
            let made = match &self.points[i].params {
                Ok(p) => Simulation::new(p.clone()).map_err(|e| e.to_string()),
                Err(e) => Err(e.to_string()),
            };
            match made {
                Ok(sim) => {
                    let p = sim.params();
                    let total = (p.sim.duration_s / p.sim.dt_s).round() as u64;
                    self.current = Some(Current {
                        point: i,
                        sim,
                        total,
                    });
                    return true;
                }
                Err(e) => {
                    let why = format!("invalid parameters: {e}");
                    let row = SweepRow::failed(&self.points[i], &self.keys, why);
                    self.record(i, row);
                }
            }
        }
        false
    }

    /// Keep run `i`'s row; once every run of its polar row ended, the polar's rows follow.
    fn record(&mut self, i: usize, row: SweepRow) {
        self.runs[i] = Some(row);
        let g = self.spec.group_of(self.points[i].index);
        self.ended[g] += 1;
        if self.ended[g] == self.spec.placements() {
            let complete: Vec<SweepRow> = self
                .runs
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

    #[test]
    fn the_batch_is_the_clis_polar_and_a_page_row_equals_its_run() {
        let p = Params::default();
        let (spec, points) = polar_batch(&p, false).unwrap();
        assert_eq!(points.len(), 32);
        assert_eq!(spec.groups(), 32);
        let (_, best) = polar_batch(&p, true).unwrap();
        assert_eq!(best.len(), 416);
        // A short polar, stepped in slices, against `kiteloop polar`'s own run of a point.
        let mut job = PolarJob::new(&p, false).unwrap();
        // Shorter runs than the page's, for the test.
        for pt in &mut job.points {
            if let Ok(pp) = &mut pt.params {
                pp.sim.duration_s = 20.0;
                pp.sim.discard_s = 4.0;
            }
        }
        job.points.truncate(4);
        job.runs.truncate(4);
        while job.phase() == Phase::Running {
            job.advance(Instant::now() + std::time::Duration::from_millis(5));
        }
        assert_eq!(job.counts(), (4, 4));
        assert_eq!(job.rows().len(), 4);
        let want = run_point(&job.points[3], &job.keys);
        assert_eq!(job.runs[3].as_ref(), Some(&want));
        assert!(job.rows()[3].flew, "{:?}", job.rows()[3]);
        assert_eq!(job.rows()[3].forward_mean_n, Some(want.forward_mean_n));
        assert_eq!(job.progress(), 1.0);
    }

    #[test]
    fn another_angle_keeps_the_polar_and_another_ship_speed_does_not() {
        let p = Params::default();
        let job = PolarJob::new(&p, false).unwrap();
        let mut q = p.clone();
        q.wind.angle_deg = 60.0;
        q.path.direction = Direction::Up;
        assert!(job.fits(&q));
        q.ship.speed_m_s = 3.0;
        assert!(!job.fits(&q));
    }
}
