//! A parameter sweep in progress (the Explore tab): its runs handed to the worker pool as one
//! batch job, or — when workers are unavailable, natively and in tests — stepped on this
//! thread a few milliseconds per frame, as the paper's study is (`study_runner`). Rows are
//! kept by row index as they finish, so the view can show them while the rest still run.

use crate::sim::report::RunReport;
use crate::sim::sweep::{SweepError, SweepPoint, SweepReport, SweepRow, SweepSpec};
use crate::sim::{keys, Params, Simulation};
use std::collections::BTreeMap;
use web_time::Instant;

/// The batch job number of a sweep on its own pool (the study's is 1).
#[cfg(target_arch = "wasm32")]
const SWEEP_JOB: u64 = 2;

/// Steps between deadline checks when stepping on the page.
const STEP_CHUNK: u64 = 500;

/// What became of a sweep.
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

/// One run stepped on the page: the point it flies, its simulation and its step count.
struct PageRun {
    point: usize,
    sim: Simulation,
    total: u64,
}

/// A sweep: its spec and base, every point, the rows known so far and how the rest run.
pub struct SweepRun {
    pub spec: SweepSpec,
    /// The parameters every point starts from (the run duration included).
    pub base: Params,
    keys: Vec<String>,
    points: Vec<SweepPoint>,
    rows: Vec<Option<SweepRow>>,
    /// Point index of each pooled item (items are numbered 0.. among the valid points).
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
    item_point: Vec<usize>,
    started: Instant,
    wall_s: Option<f64>,
    phase: Phase,
    page: Option<PageRun>,
    /// The next point the page may start (points before it have a row or are pooled away).
    next_page: usize,
    #[cfg(target_arch = "wasm32")]
    pool: Option<crate::app::engine::worker::BatchPool>,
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
        let item_point: Vec<usize> = points
            .iter()
            .filter(|p| p.params.is_ok())
            .map(|p| p.index)
            .collect();
        #[cfg(target_arch = "wasm32")]
        let pool = {
            let items = item_point
                .iter()
                .enumerate()
                .map(|(i, &pt)| crate::sim::protocol::BatchItem {
                    job: SWEEP_JOB,
                    index: i,
                    params: points[pt].params.clone().expect("a valid point"),
                    path: None,
                })
                .collect::<Vec<_>>();
            if items.is_empty() {
                None
            } else {
                crate::app::engine::worker::BatchPool::start(items)
            }
        };
        let mut run = Self {
            spec,
            base,
            keys,
            points,
            rows,
            item_point,
            started: Instant::now(),
            wall_s: None,
            phase: Phase::Running,
            page: None,
            next_page: 0,
            #[cfg(target_arch = "wasm32")]
            pool,
        };
        run.finish_if_complete();
        Ok(run)
    }

    pub fn phase(&self) -> Phase {
        self.phase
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
        #[cfg(target_arch = "wasm32")]
        if let Some(p) = &self.pool {
            return p.alive();
        }
        0
    }

    /// Overall progress in [0, 1]: finished rows count whole, runs in progress by their share.
    pub fn progress(&self) -> f64 {
        let n = self.rows.len().max(1) as f64;
        let mut done = self.rows.iter().flatten().count() as f64;
        #[cfg(target_arch = "wasm32")]
        if let Some(pool) = &self.pool {
            for (i, f) in pool.fractions().into_iter().enumerate() {
                if self.rows[self.item_point[i]].is_none() {
                    done += f.min(0.999);
                }
            }
        }
        if let Some(r) = &self.page {
            done += r.sim.steps() as f64 / r.total.max(1) as f64;
        }
        (done / n).min(1.0)
    }

    /// Seconds of wall time since the start (to the end once finished).
    pub fn elapsed_s(&self) -> f64 {
        self.wall_s
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Estimated wall time left, s (None before there is anything to go by).
    pub fn eta_s(&self) -> Option<f64> {
        let p = self.progress();
        (self.phase == Phase::Running && p > 0.01).then(|| self.elapsed_s() * (1.0 - p) / p)
    }

    /// Stop: the workers are terminated, the rows so far are kept.
    pub fn cancel(&mut self) {
        if self.phase == Phase::Running {
            self.phase = Phase::Cancelled;
            self.stop();
        }
    }

    fn stop(&mut self) {
        self.wall_s = Some(self.started.elapsed().as_secs_f64());
        self.page = None;
        #[cfg(target_arch = "wasm32")]
        {
            self.pool = None;
        }
    }

    fn finish_if_complete(&mut self) {
        if self.phase == Phase::Running && self.rows.iter().all(Option::is_some) {
            self.phase = Phase::Done;
            self.stop();
        }
    }

    /// Collect what the workers finished, or step on the page until `deadline`.
    pub fn advance(&mut self, deadline: Instant) {
        if self.phase != Phase::Running {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        if self.pool.is_some() {
            self.poll_pool();
        } else {
            self.step_on_page(deadline);
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.step_on_page(deadline);
        self.finish_if_complete();
    }

    /// Take the pool's results and failures; a pool without live workers is dropped and
    /// the rest of the sweep runs on the page.
    #[cfg(target_arch = "wasm32")]
    fn poll_pool(&mut self) {
        let Some(pool) = &self.pool else { return };
        let (results, _) = pool.take();
        let failed = pool.take_failed();
        let alive = pool.alive();
        for r in results {
            if let Some(&pt) = self.item_point.get(r.index) {
                let row = SweepRow::of_report(&self.points[pt], &self.keys, &r.report);
                self.rows[pt] = Some(row);
            }
        }
        for (i, why) in failed {
            if let Some(&pt) = self.item_point.get(i) {
                let row = SweepRow::failed(&self.points[pt], &self.keys, why);
                self.rows[pt] = Some(row);
            }
        }
        if alive == 0 {
            web_sys::console::warn_1(
                &"kiteloop: no batch worker left; running the rest of the sweep on the page".into(),
            );
            self.pool = None;
        }
    }

    /// Step the runs without a row one after another, on this thread, until `deadline`.
    fn step_on_page(&mut self, deadline: Instant) {
        loop {
            if self.page.is_none() && !self.start_next_on_page() {
                return;
            }
            let r = self.page.as_mut().expect("a page run");
            let mut ended = false;
            for _ in 0..STEP_CHUNK {
                if r.sim.steps() >= r.total || r.sim.step().is_err() {
                    ended = true;
                    break;
                }
            }
            if ended {
                let r = self.page.take().expect("a page run");
                let p = r.sim.params().clone();
                let report = RunReport::new(&p, &r.sim.summary(), 0.0);
                let row = SweepRow::of_report(&self.points[r.point], &self.keys, &report);
                self.rows[r.point] = Some(row);
            }
            if Instant::now() >= deadline {
                return;
            }
        }
    }

    /// Start the next point without a row on the page; false when none is left.
    fn start_next_on_page(&mut self) -> bool {
        while self.next_page < self.points.len() {
            let i = self.next_page;
            self.next_page += 1;
            if self.rows[i].is_some() {
                continue;
            }
            let params = self.points[i]
                .params
                .clone()
                .expect("invalid points have rows");
            match Simulation::new(params) {
                Ok(sim) => {
                    let p = sim.params();
                    let total = (p.sim.duration_s / p.sim.dt_s).round() as u64;
                    self.page = Some(PageRun {
                        point: i,
                        sim,
                        total,
                    });
                    return true;
                }
                Err(e) => {
                    let why = format!("invalid parameters: {e}");
                    self.rows[i] = Some(SweepRow::failed(&self.points[i], &self.keys, why));
                }
            }
        }
        false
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
