//! A background job: any batch of parameter sets (the core's [`BatchItem`]s) run to their
//! ends, with progress, each item's outcome as it arrives, cancel and the wall time. The
//! paper's study, the Explore tab's sweeps and any later batch (a polar of wind angles) are
//! jobs: a tab builds the items and reads the outcomes; how they run is decided here.
//!
//! On the web the items run on the warm pool of batch workers ([`pool`]); natively, in
//! tests, with `?worker=0`, or once no worker is left, they are stepped on the page's thread
//! within the time the caller gives each frame ([`page`]). The results are the same either
//! way: both run [`crate::sim::batch::run_batch_item`]'s run.
//!
//! This module is the only place of the app that chooses between the two (the live run's
//! worker is [`crate::app::engine::live`]'s).

mod on_thread;
mod points;
#[cfg(target_arch = "wasm32")]
mod pool;
#[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
mod queue;

use crate::sim::protocol::{BatchItem, BatchResult};
use on_thread::PageRunner;
pub use points::PointRuns;
use web_time::Instant;

/// What became of one item: its result, or why it has none (its parameters were refused,
/// or its worker failed).
pub type Outcome = Result<BatchResult, String>;

/// Where a job stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JobState {
    Running,
    /// Every item has its outcome.
    Done,
    Cancelled,
}

impl JobState {
    /// The status element's word.
    pub fn key(self) -> &'static str {
        match self {
            JobState::Running => "running",
            JobState::Done => "done",
            JobState::Cancelled => "cancelled",
        }
    }
}

/// A job's clock, taken apart (see [`Job::timing`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct JobTiming {
    /// Wall time from the start to the first outcome, s (None before it).
    pub first_result_s: Option<f64>,
    /// The finished items' own run times summed, s.
    pub compute_s: f64,
    /// The most workers it ran on at once (0: on the page).
    pub workers: usize,
    /// Wall time from the start until a worker was ready to take items, s (0 when one
    /// already was; None on the page).
    pub workers_ready_s: Option<f64>,
}

/// A batch of runs in progress. Items are numbered by their place in the list given to
/// [`Job::start`] (their `index` and `job` fields are set here).
pub struct Job {
    outcomes: Vec<Option<Outcome>>,
    /// Indices whose outcome arrived since [`Job::take_arrived`] was last called.
    arrived: Vec<usize>,
    started: Instant,
    wall_s: Option<f64>,
    /// Wall time from the start to the first outcome, s.
    first_s: Option<f64>,
    /// The items' own run times summed (as each run measured itself), s.
    compute_s: f64,
    /// The most workers it ran on at once.
    peak_workers: usize,
    /// From the start until a worker was ready, s.
    ready_s: Option<f64>,
    state: JobState,
    page: PageRunner,
    #[cfg(target_arch = "wasm32")]
    pool: Option<pool::PoolJob>,
}

impl Job {
    /// Start `items`: on the worker pool if there is one, else on the page (stepped by
    /// [`Job::advance`]).
    pub fn start(items: Vec<BatchItem>) -> Self {
        let items = number(items);
        #[cfg(target_arch = "wasm32")]
        if !items.is_empty() {
            if let Some(p) = pool::PoolJob::start(items.clone()) {
                let mut job = Self::new(Vec::new(), items.len());
                job.pool = Some(p);
                return job;
            }
        }
        let n = items.len();
        Self::new(items, n)
    }

    /// Start `items` on the page's thread, whatever the platform.
    pub fn on_page(items: Vec<BatchItem>) -> Self {
        let items = number(items);
        let n = items.len();
        Self::new(items, n)
    }

    fn new(page_items: Vec<BatchItem>, n: usize) -> Self {
        let mut job = Self {
            outcomes: (0..n).map(|_| None).collect(),
            arrived: Vec::new(),
            started: Instant::now(),
            wall_s: None,
            first_s: None,
            compute_s: 0.0,
            peak_workers: 0,
            ready_s: None,
            state: JobState::Running,
            page: PageRunner::new(page_items),
            #[cfg(target_arch = "wasm32")]
            pool: None,
        };
        job.finish_if_complete();
        job
    }

    /// Collect what the workers finished, or step on the page until `deadline`.
    pub fn advance(&mut self, deadline: Instant) {
        if self.state != JobState::Running {
            return;
        }
        #[cfg(target_arch = "wasm32")]
        if self.pool.is_some() && self.advance_in_pool() {
            return;
        }
        let mut page = std::mem::replace(&mut self.page, PageRunner::new(Vec::new()));
        page.advance(deadline, &mut |i, o| self.record(i, o));
        self.page = page;
        self.finish_if_complete();
    }

    /// Collect the pool's outcomes, with the times they arrived; false once no worker is
    /// left (the rest of the items then move to the page).
    #[cfg(target_arch = "wasm32")]
    fn advance_in_pool(&mut self) -> bool {
        let Some(p) = self.pool.take() else {
            return false;
        };
        p.poll(|i, o| self.record(i, o));
        self.peak_workers = self.peak_workers.max(p.alive());
        let (first, done) = p.arrival_times();
        let since = |t: Instant| t.duration_since(self.started).as_secs_f64();
        self.first_s = first.map(since).or(self.first_s);
        if self.ready_s.is_none() {
            self.ready_s = p.first_ready().map(|t| since(t.max(self.started)));
        }
        if p.alive() == 0 {
            web_sys::console::warn_1(
                &"kiteloop: no batch worker left; running the rest of the job on the page".into(),
            );
            self.page = PageRunner::new(p.take_queued());
            return false;
        }
        if self.outcomes.iter().all(Option::is_some) {
            self.wall_s = done.map(since);
        }
        self.pool = Some(p);
        self.finish_if_complete();
        true
    }

    /// Keep item `i`'s outcome (the first one that comes).
    fn record(&mut self, i: usize, o: Outcome) {
        let Some(slot) = self.outcomes.get_mut(i).filter(|s| s.is_none()) else {
            return;
        };
        if let Ok(r) = &o {
            self.compute_s += r.report.wall_time_s;
        }
        *slot = Some(o);
        self.arrived.push(i);
        let started = self.started;
        self.first_s
            .get_or_insert_with(|| started.elapsed().as_secs_f64());
    }

    fn finish_if_complete(&mut self) {
        if self.state == JobState::Running && self.outcomes.iter().all(Option::is_some) {
            self.state = JobState::Done;
            self.stop();
        }
    }

    fn stop(&mut self) {
        // The pool's job stamps its last outcome's arrival (see `advance`).
        self.wall_s = self
            .wall_s
            .or_else(|| Some(self.started.elapsed().as_secs_f64()));
        self.page = PageRunner::new(Vec::new());
        #[cfg(target_arch = "wasm32")]
        {
            // Leaves the pool (see `pool::PoolJob`'s drop).
            self.pool = None;
        }
    }

    /// Stop: the outcomes so far are kept, the rest never come.
    pub fn cancel(&mut self) {
        if self.state == JobState::Running {
            self.state = JobState::Cancelled;
            self.stop();
        }
    }

    pub fn state(&self) -> JobState {
        self.state
    }

    /// True while it runs.
    pub fn is_running(&self) -> bool {
        self.state == JobState::Running
    }

    /// Items in all.
    pub fn len(&self) -> usize {
        self.outcomes.len()
    }

    /// True for a job of no items (it is done at once).
    pub fn is_empty(&self) -> bool {
        self.outcomes.is_empty()
    }

    /// Items with their outcome.
    pub fn finished(&self) -> usize {
        self.outcomes.iter().flatten().count()
    }

    /// Each item's progress in [0, 1], by index.
    pub fn fractions(&self) -> Vec<f64> {
        let mut f: Vec<f64> = self
            .outcomes
            .iter()
            .map(|o| if o.is_some() { 1.0 } else { 0.0 })
            .collect();
        #[cfg(target_arch = "wasm32")]
        if let Some(p) = &self.pool {
            for (x, y) in f.iter_mut().zip(p.fractions()) {
                if *x < 1.0 {
                    // A finished item counts once its outcome is collected.
                    *x = y.min(0.999);
                }
            }
        }
        if let Some((i, y)) = self.page.current() {
            if let Some(x) = f.get_mut(i).filter(|x| **x < 1.0) {
                *x = y.min(0.999);
            }
        }
        f
    }

    /// Overall progress in [0, 1].
    pub fn progress(&self) -> f64 {
        if self.is_empty() {
            return 1.0;
        }
        self.fractions().iter().sum::<f64>() / self.len() as f64
    }

    /// Indices of the items started and not finished.
    pub fn in_progress(&self) -> Vec<usize> {
        (self.fractions().iter().enumerate())
            .filter(|(_, f)| **f > 0.0 && **f < 1.0)
            .map(|(i, _)| i)
            .collect()
    }

    /// The outcome of item `i`, once it arrived.
    pub fn outcome(&self, i: usize) -> Option<&Outcome> {
        self.outcomes.get(i)?.as_ref()
    }

    /// Every item's outcome so far, by index.
    pub fn outcomes(&self) -> &[Option<Outcome>] {
        &self.outcomes
    }

    /// Indices whose outcome arrived since the previous call, in arrival order.
    pub fn take_arrived(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.arrived)
    }

    /// Take every outcome out of the job (a finished job's results, moved to their owner).
    pub fn take_outcomes(&mut self) -> Vec<Option<Outcome>> {
        std::mem::take(&mut self.outcomes)
    }

    /// Seconds of wall time since the start (to the end once finished or cancelled).
    pub fn elapsed_s(&self) -> f64 {
        self.wall_s
            .unwrap_or_else(|| self.started.elapsed().as_secs_f64())
    }

    /// Where the wall time went: to the first outcome, and the items' own run times summed
    /// (over the workers: their sum divided by the workers is the time spent computing).
    pub fn timing(&self) -> JobTiming {
        JobTiming {
            first_result_s: self.first_s,
            compute_s: self.compute_s,
            workers: self.peak_workers,
            workers_ready_s: self.ready_s,
        }
    }

    /// Estimated wall time left, s (None before there is anything to go by).
    pub fn eta_s(&self) -> Option<f64> {
        let p = self.progress();
        (self.is_running() && p > 0.01).then(|| self.elapsed_s() * (1.0 - p) / p)
    }

    /// Workers the job runs on (0: on the page).
    pub fn workers(&self) -> usize {
        #[cfg(target_arch = "wasm32")]
        if let Some(p) = &self.pool {
            return p.alive();
        }
        0
    }
}

/// Workers a job of `items` items would get now (0 natively or with workers off).
pub fn workers_for(items: usize) -> usize {
    #[cfg(target_arch = "wasm32")]
    if crate::app::engine::worker::workers_enabled() {
        return crate::app::engine::worker::pool_size(items);
    }
    let _ = items;
    0
}

/// Start the pool's workers now, once per page, so that the first job finds them loaded
/// (no-op natively, with workers off, or once started).
pub fn warm_pool() {
    #[cfg(target_arch = "wasm32")]
    pool::warm();
}

/// Wake this context when a job's last outcome arrives from the workers (no-op natively).
pub fn set_waker(ctx: &egui::Context) {
    #[cfg(target_arch = "wasm32")]
    pool::set_waker(ctx);
    let _ = ctx;
}

/// Number the items 0.. in the order given.
fn number(mut items: Vec<BatchItem>) -> Vec<BatchItem> {
    for (i, it) in items.iter_mut().enumerate() {
        it.index = i;
    }
    items
}

#[cfg(test)]
mod tests;
