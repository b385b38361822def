//! A batch stepped on the page's own thread, one item after another, until a deadline: how a
//! [`super::Job`] runs natively, in tests, with `?worker=0`, and when no worker is left. Each
//! item is the same run as [`run_batch_item`]'s (the worker's), cut into slices, so a result
//! does not depend on where it was computed.

use super::Outcome;
use crate::sim::batch::{run_batch_item, PathSampler};
use crate::sim::protocol::{BatchItem, BatchResult, Task};
use crate::sim::report::RunReport;
use crate::sim::Simulation;
use std::collections::VecDeque;
use web_time::Instant;

/// Steps between deadline checks (about 0.5 ms of stepping).
const STEP_CHUNK: u64 = 500;

/// The item being stepped.
struct Current {
    index: usize,
    job: u64,
    sim: Simulation,
    total: u64,
    path: PathSampler,
    started: Instant,
}

impl Current {
    fn new(item: BatchItem) -> Result<Self, String> {
        let sim = Simulation::new(item.params).map_err(|e| e.to_string())?;
        let p = sim.params();
        let total = (p.sim.duration_s / p.sim.dt_s).round() as u64;
        let path = PathSampler::new(item.path, p.sim.duration_s);
        Ok(Self {
            index: item.index,
            job: item.job,
            sim,
            total,
            path,
            started: Instant::now(),
        })
    }

    /// Step at most [`STEP_CHUNK`] steps; true when the run has ended (its time is up or it
    /// crashed), as [`Simulation::run_to_end`] ends it.
    fn step_chunk(&mut self) -> bool {
        for _ in 0..STEP_CHUNK {
            if self.sim.steps() >= self.total {
                return true;
            }
            match self.sim.step() {
                Ok(o) => self.path.observe(o.time_s, o.position),
                Err(_) => return true,
            }
        }
        self.sim.steps() >= self.total
    }

    fn result(self) -> BatchResult {
        let summary = self.sim.summary();
        let wall = self.started.elapsed().as_secs_f64();
        BatchResult {
            job: self.job,
            index: self.index,
            report: RunReport::new(self.sim.params(), &summary, wall),
            path: self.path.into_path(),
            replay: None,
        }
    }

    fn fraction(&self) -> f64 {
        self.sim.steps() as f64 / self.total.max(1) as f64
    }
}

/// Items waiting and the one being stepped.
pub(super) struct PageRunner {
    queue: VecDeque<BatchItem>,
    current: Option<Current>,
}

impl PageRunner {
    pub(super) fn new(items: impl IntoIterator<Item = BatchItem>) -> Self {
        Self {
            queue: items.into_iter().collect(),
            current: None,
        }
    }

    /// Step until `deadline` (at least one chunk); `done` gets each finished item's index
    /// and outcome.
    pub(super) fn advance(&mut self, deadline: Instant, mut done: impl FnMut(usize, Outcome)) {
        loop {
            if self.current.is_none() {
                let Some(item) = self.queue.pop_front() else {
                    return;
                };
                let index = item.index;
                if item.task != Task::Fly {
                    // A check that is not a run of parameters: one call (the replay is a
                    // few milliseconds).
                    let t0 = Instant::now();
                    let r = run_batch_item(&item, |_| {}).map_err(|e| e.to_string());
                    done(
                        index,
                        r.map(|mut r| {
                            r.report.wall_time_s = t0.elapsed().as_secs_f64();
                            r
                        }),
                    );
                    continue;
                }
                match Current::new(item) {
                    Ok(c) => self.current = Some(c),
                    Err(why) => {
                        done(index, Err(why));
                        continue;
                    }
                }
            }
            let c = self.current.as_mut().expect("an item in progress");
            if c.step_chunk() {
                let c = self.current.take().expect("an item in progress");
                done(c.index, Ok(c.result()));
            }
            if Instant::now() >= deadline {
                return;
            }
        }
    }

    /// The item in progress and its fraction done.
    pub(super) fn current(&self) -> Option<(usize, f64)> {
        self.current.as_ref().map(|c| (c.index, c.fraction()))
    }
}
