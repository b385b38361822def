//! The warm pool of batch workers (web only): Web Workers of `kiteloop-worker` that stay
//! alive from one [`super::Job`] to the next, so that a job does not wait for workers to
//! start (they instantiate the worker's wasm module the page compiled once, see
//! [`crate::app::engine::worker::spawn`]).
//!
//! Each job's items wait in the pool's queue; a worker holds a few of them at a time in its
//! own message queue ([`in_flight`]), so it never idles while the page's thread, busy drawing
//! a frame, has yet to answer a finished item with a new one. Replies carry their job's
//! number: those of a cancelled job are dropped. A worker cannot be interrupted in a run, so
//! cancelling leaves a worker whose remaining held work is short to finish it (and stay
//! warm) and terminates the others, which the next job replaces.
//!
//! A worker that crashes (an `error` event) or stalls (no reply for longer than its
//! [`Heartbeat`] deadline while it holds items: at least [`STALL_FLOOR_MS`], and 4× the
//! slowest gap between its replies; or not ready [`START_DEADLINE_MS`] after it started)
//! is terminated and replaced; the items it held run
//! again on the pool, so the job's rows do not change ([`super::queue`]).

use super::queue::Queue;
use super::Outcome;
use crate::app::engine::heartbeat::{Heartbeat, Replaced};
use crate::app::engine::worker::{self, on_reply, on_worker_error, send};
use crate::sim::protocol::{BatchItem, Command, Reply};
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use web_sys::Worker;
use web_time::Instant;

/// On cancel, a worker whose held work of the cancelled job is estimated longer than this
/// is terminated rather than left to finish it, s.
const CANCEL_WAIT_S: f64 = 0.3;

/// One worker of the pool.
struct Slot {
    worker: Worker,
    /// It has loaded and takes items.
    ready: bool,
    /// When it said so.
    ready_at: Option<Instant>,
    /// The items it holds, oldest (the one running) first.
    holds: VecDeque<BatchItem>,
    /// When it last replied, or was given work while it held none, ms.
    heard_ms: f64,
    /// Whether it has stopped answering (its replies' gaps set the deadline).
    heartbeat: Heartbeat,
}

/// The shortest silence after which a pool worker holding items is taken for stalled, ms.
const STALL_FLOOR_MS: f64 = 5000.0;

/// The longest a new pool worker may take to say it is ready, ms (a 6× slower CPU loads one
/// in a few seconds): one that dies silently while loading raises no `error` event and holds
/// no item, so without this a job whose every worker died so would wait for ever.
const START_DEADLINE_MS: f64 = 30_000.0;

/// Ask for a frame: a job's last outcome arrived.
fn wake() {
    WAKER.with(|w| {
        if let Some(ctx) = w.borrow().as_ref() {
            ctx.request_repaint();
        }
    });
}

/// `o` arrived for item `index` of `q`; the page draws at once when it is a job's last.
fn arrive(q: &mut Queue, index: usize, o: Outcome) {
    if q.arrive(index, o) && q.id != WARM_UP {
        wake();
    }
}

#[derive(Default)]
struct State {
    /// The workers; None where one failed or was terminated (the next job replaces it).
    slots: Vec<Option<Slot>>,
    /// Bumped when a slot gets a new worker, so that a terminated worker's late messages
    /// are not taken for its successor's.
    births: Vec<u64>,
    /// The jobs with items, oldest first (it is served first).
    jobs: Vec<Queue>,
    next_id: u64,
    /// [`warm`] ran.
    warmed: bool,
}

thread_local! {
    static POOL: Rc<RefCell<State>> = Rc::new(RefCell::new(State::default()));
    /// Asked for a frame when a job's last outcome arrives.
    static WAKER: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
}

/// The context to wake when a job's last outcome arrives (the page draws a few frames a
/// second while workers compute, see the shell's run loop).
pub(crate) fn set_waker(ctx: &egui::Context) {
    WAKER.with(|w| *w.borrow_mut() = Some(ctx.clone()));
}

fn pool() -> Rc<RefCell<State>> {
    POOL.with(Rc::clone)
}

impl State {
    fn job(&mut self, id: u64) -> Option<&mut Queue> {
        self.jobs.iter_mut().find(|q| q.id == id)
    }

    /// Give worker `i` items until it holds enough.
    fn feed(&mut self, i: usize) {
        loop {
            let Some(slot) = self.slots[i].as_mut().filter(|s| s.ready) else {
                return;
            };
            let Some(q) = self.jobs.iter_mut().find(|q| !q.items.is_empty()) else {
                return;
            };
            if slot.holds.len() >= q.in_flight() {
                return;
            }
            let item = q.items.pop_front().expect("a queued item");
            if slot.holds.is_empty() {
                // Its silence counts from now: it was idle.
                slot.heard_ms = worker::now_ms();
            }
            send(&slot.worker, &Command::Batch(item.clone()));
            slot.holds.push_back(item);
        }
    }

    fn on_reply(&mut self, i: usize, r: Reply) {
        let Some(slot) = self.slots[i].as_mut() else {
            return;
        };
        let now = worker::now_ms();
        if !slot.holds.is_empty() {
            slot.heartbeat.observe(slot.heard_ms, now);
        }
        slot.heard_ms = now;
        match r {
            Reply::Ready => {
                slot.ready = true;
                slot.ready_at = Some(Instant::now());
            }
            Reply::Progress {
                job,
                index,
                fraction,
            } => {
                if let Some(f) = self.job(job).and_then(|q| q.fractions.get_mut(index)) {
                    *f = fraction;
                }
                return;
            }
            Reply::Finished(res) => {
                slot.holds
                    .retain(|h| (h.job, h.index) != (res.job, res.index));
                if let Some(q) = self.job(res.job) {
                    if let Some(f) = q.fractions.get_mut(res.index) {
                        *f = 1.0;
                    }
                    let (t, k) = (res.report.wall_time_s, q.finished as f64);
                    q.mean_item_s = Some(q.mean_item_s.map_or(t, |m| (m * k + t) / (k + 1.0)));
                    q.finished += 1;
                    arrive(q, res.index, Ok(res));
                }
            }
            Reply::Failed { message, .. } => {
                // The worker refused its oldest item (it runs them in order) and lives on.
                if let Some(h) = slot.holds.pop_front() {
                    if let Some(q) = self.job(h.job) {
                        arrive(q, h.index, Err(message));
                    }
                }
            }
            Reply::Delta { .. } | Reply::Checkpoint { .. } => return,
        }
        self.jobs
            .retain(|q| q.id != WARM_UP || q.outcomes < q.fractions.len());
        self.feed(i);
    }

    /// Worker `i` was lost (`why`): terminate it; the items it held go back to their jobs'
    /// queues (or fail, [`super::queue`]), and a fresh worker takes its place if there is
    /// work left.
    fn lose(&mut self, this: &Rc<RefCell<State>>, i: usize, why: &str) {
        let Some(slot) = self.slots[i].take() else {
            return;
        };
        slot.worker.terminate();
        web_sys::console::warn_1(&format!("kiteloop: {why}; its items run again").into());
        let mut holds: Vec<BatchItem> = slot.holds.into();
        // The oldest held item was running; the job it belongs to is the first.
        let mut running = true;
        while let Some(job) = holds.first().map(|h| h.job) {
            let (mine, rest) = holds.into_iter().partition(|h| h.job == job);
            holds = rest;
            let blame = std::mem::replace(&mut running, false);
            if let Some(q) = self.job(job) {
                if q.lost(mine, blame, why) && q.id != WARM_UP {
                    wake();
                }
            }
        }
        self.jobs
            .retain(|q| q.id != WARM_UP || q.outcomes < q.fractions.len());
        if self.jobs.iter().any(|q| !q.items.is_empty()) && self.spawn(this, i).is_ok() {
            self.feed(i);
        }
        for k in 0..self.slots.len() {
            self.feed(k);
        }
    }

    /// Replace the workers that hold items and have stopped answering (see the module doc).
    fn check_stalls(&mut self, this: &Rc<RefCell<State>>) {
        let now = worker::now_ms();
        let hidden = crate::app::engine::visibility::page_hidden();
        for i in 0..self.slots.len() {
            let stalled = self.slots[i].as_mut().is_some_and(|s| {
                if !s.ready {
                    return !hidden && now - s.heard_ms > START_DEADLINE_MS;
                }
                !s.holds.is_empty()
                    && s.heartbeat.verdict(now, s.heard_ms, hidden, false)
                        == Some(Replaced::Stalled)
            });
            if stalled {
                self.lose(this, i, "a batch worker stopped answering");
            }
        }
    }

    /// Start a worker in slot `i` (a new slot if `i` is past the end).
    fn spawn(&mut self, this: &Rc<RefCell<State>>, i: usize) -> Result<(), String> {
        let w = worker::spawn()?;
        if i >= self.slots.len() {
            self.slots.push(None);
            self.births.push(0);
        }
        self.births[i] += 1;
        let birth = self.births[i];
        let st = this.clone();
        on_reply(&w, move |r| {
            let mut s = st.borrow_mut();
            if s.births[i] == birth {
                s.on_reply(i, r);
            }
        });
        let (st, this2) = (this.clone(), this.clone());
        on_worker_error(&w, move |m| {
            let mut s = st.borrow_mut();
            if s.births[i] == birth {
                s.lose(&this2, i, &format!("a batch worker failed: {m}"));
            }
        });
        self.slots[i] = Some(Slot {
            worker: w,
            ready: false,
            ready_at: None,
            holds: VecDeque::new(),
            heard_ms: worker::now_ms(),
            heartbeat: Heartbeat::with_floor(STALL_FLOOR_MS),
        });
        Ok(())
    }

    fn alive(&self) -> usize {
        self.slots.iter().flatten().count()
    }
}

/// The warm-up's job number (jobs count up from 1).
const WARM_UP: u64 = u64::MAX;
/// Simulated time of a warm-up run, s: V8 first compiles every function with its baseline
/// compiler and optimises the hot ones once they have run a while; two such runs per worker
/// (about 15 ms each here) leave the stepping code optimised for the first job.
const WARM_UP_S: f64 = 10.0;

/// The warm-up: two short runs of the default parameters per worker.
fn warm_up(workers: usize) -> Queue {
    let mut params = crate::sim::Params::default();
    params.sim.duration_s = WARM_UP_S;
    params.sim.discard_s = WARM_UP_S / 2.0;
    let items: VecDeque<BatchItem> = (0..2 * workers)
        .map(|index| BatchItem {
            job: WARM_UP,
            index,
            ..BatchItem::fly(params.clone(), None)
        })
        .collect();
    Queue::new(WARM_UP, items)
}

/// Start the workers a job would get, once per page (a job replaces any that stopped
/// since), and warm them up.
pub(super) fn warm() {
    if !worker::workers_enabled() {
        return;
    }
    let this = pool();
    let mut s = this.borrow_mut();
    if std::mem::replace(&mut s.warmed, true) {
        return;
    }
    for i in 0..worker::pool_size(usize::MAX) {
        if s.slots.get(i).is_none_or(Option::is_none) && s.spawn(&this, i).is_err() {
            break;
        }
    }
    let n = s.alive();
    if n > 0 {
        // First in line: a job that comes meanwhile waits only for the runs held.
        s.jobs.insert(0, warm_up(n));
    }
}

/// A job's handle on the pool.
pub(super) struct PoolJob {
    id: u64,
    len: usize,
}

impl PoolJob {
    /// Queue `items` (numbered 0..len by their `index`) on the pool, starting workers up to
    /// [`worker::pool_size`]; None if workers are off or none could start.
    pub(super) fn start(mut items: Vec<BatchItem>) -> Option<Self> {
        if !worker::workers_enabled() {
            return None;
        }
        let this = pool();
        let mut s = this.borrow_mut();
        let want = worker::pool_size(items.len());
        for i in 0..want {
            if s.slots.get(i).is_none_or(Option::is_none) {
                if let Err(e) = s.spawn(&this, i) {
                    web_sys::console::warn_1(&format!("kiteloop: no batch worker ({e})").into());
                    break;
                }
            }
        }
        if s.alive() == 0 {
            return None;
        }
        s.next_id += 1;
        let id = s.next_id;
        let len = items.len();
        for it in &mut items {
            it.job = id;
        }
        s.jobs.push(Queue::new(id, items.into()));
        for i in 0..s.slots.len() {
            s.feed(i);
        }
        Some(Self { id, len })
    }

    /// Hand each outcome that arrived since the previous call to `done` (and replace the
    /// workers that stopped answering).
    pub(super) fn poll(&self, mut done: impl FnMut(usize, Outcome)) {
        let this = pool();
        this.borrow_mut().check_stalls(&this);
        let arrived = this
            .borrow_mut()
            .job(self.id)
            .map(|q| std::mem::take(&mut q.arrived))
            .unwrap_or_default();
        for (i, o) in arrived {
            done(i, o);
        }
    }

    /// When the first of the pool's workers was ready (None while none is).
    pub(super) fn first_ready(&self) -> Option<Instant> {
        let this = pool();
        let s = this.borrow();
        s.slots.iter().flatten().filter_map(|w| w.ready_at).min()
    }

    /// When its first outcome and its last arrived.
    pub(super) fn arrival_times(&self) -> (Option<Instant>, Option<Instant>) {
        pool()
            .borrow_mut()
            .job(self.id)
            .map_or((None, None), |q| (q.first_at, q.done_at))
    }

    /// Each item's progress in [0, 1], by index.
    pub(super) fn fractions(&self) -> Vec<f64> {
        pool()
            .borrow_mut()
            .job(self.id)
            .map_or_else(|| vec![0.0; self.len], |q| q.fractions.clone())
    }

    /// Workers still able to take items.
    pub(super) fn alive(&self) -> usize {
        pool().borrow().alive().min(self.len)
    }

    /// The items no worker has taken yet (they leave the pool: no worker is left to run
    /// them).
    pub(super) fn take_queued(&self) -> Vec<BatchItem> {
        pool()
            .borrow_mut()
            .job(self.id)
            .map(|q| q.items.drain(..).collect())
            .unwrap_or_default()
    }
}

impl Drop for PoolJob {
    /// The job leaves the pool; workers still busy with long runs of it are terminated.
    fn drop(&mut self) {
        let this = pool();
        let mut s = this.borrow_mut();
        let Some(at) = s.jobs.iter().position(|q| q.id == self.id) else {
            return;
        };
        let q = s.jobs.remove(at);
        for i in 0..s.slots.len() {
            let held = s.slots[i].as_ref().map_or(0, |slot| {
                slot.holds.iter().filter(|h| h.job == q.id).count()
            });
            // Unknown item times count as long (a study run: about a second).
            let wait = q.mean_item_s.map_or(f64::INFINITY, |t| t * held as f64);
            if held > 0 && wait > CANCEL_WAIT_S {
                if let Some(slot) = s.slots[i].take() {
                    slot.worker.terminate();
                    // Items of later jobs it held go back to their queues, for a fresh
                    // worker in its place (they had not started: it runs them in order).
                    for h in slot.holds.into_iter().rev().filter(|h| h.job != q.id) {
                        if let Some(other) = s.job(h.job) {
                            other.items.push_front(h);
                        }
                    }
                    if !s.jobs.is_empty() {
                        // If it cannot start, the slot stays empty; the next job retries.
                        let _ = s.spawn(&this, i);
                    }
                }
            } else {
                s.feed(i);
            }
        }
    }
}
