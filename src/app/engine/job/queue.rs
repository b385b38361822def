//! One job's items on the worker pool and what came back of them, kept free of the browser
//! so that the scheduling is tested natively (`pool.rs` holds the workers).
//!
//! **A lost worker loses no item.** A pool worker that crashed (an `error` event) or
//! stalled (silent past its deadline, the rule of `engine/heartbeat.rs`) is terminated; the
//! items it held, the one it was running and those queued behind it, go back to the front
//! of their job's queue in the order it held them, and run again on another worker. A
//! batch item is a pure function of its parameters (its run is deterministic), so the job's
//! rows are the same as if no worker had been lost; a late reply of the lost worker is never
//! taken (its slot's birth count changed). Only an item that was running when [`MAX_TRIES`]
//! workers were lost fails, with the reason: a run that takes down every worker it is given
//! must not take down the pool (the items queued behind it never ran, and are not blamed).

use super::Outcome;
use crate::sim::protocol::BatchItem;
use std::collections::VecDeque;
use web_time::Instant;

/// Work each worker holds queued, s (see `pool.rs`'s doc).
const QUEUED_WORK_S: f64 = 0.25;
/// Items a worker holds at most (the rest stay in the pool's queue for whichever worker is
/// free: long items still balance across workers).
const MAX_IN_FLIGHT: usize = 16;
/// Workers an item may be lost with before it fails.
pub const MAX_TRIES: u8 = 3;

/// One job's items and what came back of them.
pub(super) struct Queue {
    pub id: u64,
    pub items: VecDeque<BatchItem>,
    /// Progress of the items in a worker, by index (0 before a worker reports).
    pub fractions: Vec<f64>,
    pub arrived: Vec<(usize, Outcome)>,
    /// Mean wall time of the finished items so far, s (None before the first).
    pub mean_item_s: Option<f64>,
    pub finished: usize,
    /// Outcomes in all (results and failures).
    pub outcomes: usize,
    /// When the first outcome and the last arrived: the job's clock reads these, not the
    /// frame that collects them (a frame may come up to a quarter second later).
    pub first_at: Option<Instant>,
    pub done_at: Option<Instant>,
    /// Per item, the workers lost while it ran.
    lost_with: Vec<u8>,
}

impl Queue {
    pub fn new(id: u64, items: VecDeque<BatchItem>) -> Self {
        Self {
            id,
            fractions: vec![0.0; items.len()],
            lost_with: vec![0; items.len()],
            items,
            arrived: Vec::new(),
            mean_item_s: None,
            finished: 0,
            outcomes: 0,
            first_at: None,
            done_at: None,
        }
    }

    /// Take an outcome; true when it is the job's last (the page then draws at once).
    pub fn arrive(&mut self, index: usize, o: Outcome) -> bool {
        let now = Instant::now();
        self.first_at.get_or_insert(now);
        self.arrived.push((index, o));
        self.outcomes += 1;
        let last = self.outcomes == self.fractions.len();
        if last {
            self.done_at = Some(now);
        }
        last
    }

    /// Items a worker should hold: two until an item's time is known, then enough for
    /// [`QUEUED_WORK_S`] of work (one long study run: two; a sweep's 20 ms runs: 13).
    pub fn in_flight(&self) -> usize {
        self.mean_item_s.map_or(2, |t| {
            ((QUEUED_WORK_S / t.max(1e-3)).ceil() as usize).clamp(2, MAX_IN_FLIGHT)
        })
    }

    /// A worker was lost (`why`) holding `held`, this job's items in the order it held them
    /// (the running one first, if `running`): each goes back to the front of the queue, in
    /// that order, to run again on another worker, or, the running one, fails with `why` if
    /// it was running when [`MAX_TRIES`] workers were lost (see the module doc). True if
    /// that was the job's last outcome.
    pub fn lost(&mut self, held: Vec<BatchItem>, running: bool, why: &str) -> bool {
        let mut last = false;
        for (k, item) in held.into_iter().enumerate().rev() {
            let i = item.index;
            let Some(n) = self.lost_with.get_mut(i) else {
                continue;
            };
            if k == 0 && running {
                *n = n.saturating_add(1);
            }
            if *n >= MAX_TRIES {
                last |= self.arrive(i, Err(why.to_string()));
            } else {
                self.fractions[i] = 0.0;
                self.items.push_front(item);
            }
        }
        last
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::batch::run_batch_item;
    use crate::sim::protocol::BatchResult;
    use crate::sim::Params;

    /// A sweep's items: short runs of different widths.
    fn items(n: usize) -> VecDeque<BatchItem> {
        (0..n)
            .map(|index| {
                let mut p = Params::default();
                p.sim.duration_s = 12.0;
                p.sim.discard_s = 4.0;
                p.path.width_deg = 30.0 + 3.0 * index as f64;
                BatchItem {
                    job: 1,
                    index,
                    ..BatchItem::fly(p, None)
                }
            })
            .collect()
    }

    /// A result as the job's rows see it (the wall time is the worker's own clock).
    fn row(mut r: BatchResult) -> String {
        r.report.wall_time_s = 0.0;
        serde_json::to_string(&r.report).unwrap()
    }

    /// The pool's scheduling, with workers that run their oldest held item at each turn:
    /// `dies(worker, turn)` takes a worker down (it is replaced by a fresh one, as
    /// `pool.rs` does). Returns the outcomes by index, and each index's count of arrivals.
    fn run_pool(
        n: usize,
        workers: usize,
        mut dies: impl FnMut(usize, usize, &BatchItem) -> bool,
    ) -> (Vec<Option<Outcome>>, Vec<usize>) {
        let mut q = Queue::new(1, items(n));
        q.mean_item_s = Some(0.1); // three held at a time
        let mut holds: Vec<VecDeque<BatchItem>> = vec![VecDeque::new(); workers];
        let mut out: Vec<Option<Outcome>> = vec![None; n];
        let mut arrivals = vec![0; n];
        for turn in 0..10 * n {
            for (w, h) in holds.iter_mut().enumerate() {
                while h.len() < q.in_flight() {
                    let Some(it) = q.items.pop_front() else { break };
                    h.push_back(it);
                }
                let Some(running) = h.front() else { continue };
                if dies(w, turn, running) {
                    let lost: Vec<BatchItem> = h.drain(..).collect();
                    q.lost(lost, true, "a batch worker failed: boom");
                    continue;
                }
                let it = h.pop_front().unwrap();
                q.arrive(
                    it.index,
                    run_batch_item(&it, |_| {}).map_err(|e| e.to_string()),
                );
            }
            for (i, o) in q.arrived.drain(..) {
                arrivals[i] += 1;
                out[i] = Some(o);
            }
            if q.outcomes == n {
                break;
            }
        }
        (out, arrivals)
    }

    #[test]
    fn a_lost_workers_items_run_again_elsewhere_and_the_rows_are_unchanged() {
        let (whole, once) = run_pool(9, 2, |_, _, _| false);
        // Worker 1 dies at its second turn holding three items, and again later.
        let (lost, arrivals) = run_pool(9, 2, |w, turn, _| w == 1 && (turn == 1 || turn == 3));
        assert_eq!(once, vec![1; 9]);
        assert_eq!(arrivals, vec![1; 9], "every item once, none twice");
        for (a, b) in whole.into_iter().zip(lost) {
            let (a, b) = (a.unwrap().unwrap(), b.unwrap().unwrap());
            assert_eq!(row(a), row(b));
        }
    }

    #[test]
    fn an_item_that_takes_down_every_worker_fails_and_the_others_finish() {
        let (out, arrivals) = run_pool(6, 2, |_, _, it| it.index == 4);
        assert_eq!(arrivals, vec![1; 6]);
        for (i, o) in out.iter().enumerate() {
            let o = o.as_ref().unwrap();
            if i == 4 {
                assert_eq!(o.as_ref().unwrap_err(), "a batch worker failed: boom");
            } else {
                assert!(o.is_ok(), "item {i}: {o:?}");
            }
        }
    }
}
