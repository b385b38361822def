//! The page's side of the simulation workers (`src/bin/kiteloop-worker.rs`), speaking the
//! typed protocol of [`crate::sim::protocol`]:
//! - [`Remote`]: the live run, on one worker shared by successive live runs (each new run
//!   sends `Init` with a new generation, and deltas of older generations are dropped);
//! - [`BatchPool`]: a batch job (any list of runs) on a pool of workers, with progress and
//!   cancel (dropping the pool terminates its workers).
//!
//! If the live worker cannot start or fails, [`Remote::poll`] says so and the app steps the
//! run on the page. If it stops answering (it was terminated, or hangs), the page notices
//! within [`HEARTBEAT_MS`], starts a fresh worker and restarts the run.

use crate::app::engine::wire;
use crate::app::i18n::{files::Files, num};
use crate::sim::live::Delta;
use crate::sim::protocol::{BatchItem, BatchResult, Command, Reply};
use crate::sim::Params;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{ErrorEvent, MessageEvent, Worker};

/// The worker's loader (assets/worker-loader.js; it loads the `kiteloop-worker` files Trunk
/// writes next to index.html, which are not file-hashed).
const WORKER_URL: &str = "./assets/worker-loader.js";
/// A live worker that has not answered a request for this long is taken for dead, ms.
pub const HEARTBEAT_MS: f64 = 400.0;

/// Milliseconds since the page loaded.
fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// A query parameter of the page's address (`?workers=2` → `Some("2")`).
fn query(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    search
        .trim_start_matches('?')
        .split('&')
        .filter_map(|kv| kv.split_once('='))
        .find(|(k, _)| *k == name)
        .map(|(_, v)| v.to_string())
}

/// Workers for a batch of `jobs` runs: `?workers=N` if given, else one per core
/// (`navigator.hardwareConcurrency`): while a batch runs with its tab in front the live
/// flight waits (`run_loop.rs`), and drawing the batch's progress takes little of the
/// page's thread, so every core can step (BENCHMARKS.md: the study in 3.1 s on two workers
/// against 5.9 s on one); at least one, and no more than there are jobs.
pub fn pool_size(jobs: usize) -> usize {
    let cores = web_sys::window().map_or(2.0, |w| w.navigator().hardware_concurrency());
    let want = query("workers")
        .and_then(|v| v.parse::<usize>().ok())
        .unwrap_or(cores as usize);
    want.max(1).min(jobs.max(1))
}

/// True unless `?worker=0` asks the page to simulate itself (for comparisons), or a worker
/// failed to start.
pub fn workers_enabled() -> bool {
    !DISABLED.with(|d| *d.borrow()) && query("worker").as_deref() != Some("0")
}

fn send(worker: &Worker, c: &Command) {
    wire::post(&c.to_wire(), |m, t| worker.post_message_with_transfer(m, t));
}

/// Decode a message from a worker (None, with a console warning, if malformed).
fn reply_of(e: &MessageEvent) -> Option<Reply> {
    match wire::read(&e.data()).ok_or_else(|| "no header".to_string()) {
        Ok(w) => Reply::from_wire(&w)
            .map_err(|err| web_sys::console::warn_1(&format!("kiteloop: {err}").into()))
            .ok(),
        Err(err) => {
            web_sys::console::warn_1(&format!("kiteloop: worker message: {err}").into());
            None
        }
    }
}

/// Route a worker's uncaught errors to `report` (with the error's message), so that they do
/// not reach the console as errors: the caller falls back to stepping on the page.
fn on_worker_error(worker: &Worker, mut report: impl FnMut(String) + 'static) {
    let on_err = Closure::<dyn FnMut(ErrorEvent)>::new(move |e: ErrorEvent| {
        e.prevent_default();
        report(e.message());
    });
    worker.set_onerror(Some(on_err.as_ref().unchecked_ref()));
    on_err.forget();
}

/// Give `worker` a message handler.
fn on_reply(worker: &Worker, mut handle: impl FnMut(Reply) + 'static) {
    let on_msg = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
        if let Some(r) = reply_of(&e) {
            handle(r);
        }
    });
    worker.set_onmessage(Some(on_msg.as_ref().unchecked_ref()));
    on_msg.forget();
}

/// One delta as it arrived, with the worker's bookkeeping.
struct Incoming {
    gen: u64,
    pending: u64,
    paused: bool,
    memory_bytes: f64,
    delta: Delta,
}

/// Messages from the live worker, as they arrived.
#[derive(Default)]
struct Inbox {
    ready: bool,
    failed: Option<String>,
    deltas: VecDeque<Incoming>,
    /// Commands waiting for `Ready`.
    outbox: Vec<Command>,
    /// When the latest message arrived, ms.
    last_arrival_ms: f64,
}

struct Link {
    worker: Worker,
    inbox: Rc<RefCell<Inbox>>,
    next_gen: u64,
}

thread_local! {
    static LINK: RefCell<Option<Rc<RefCell<Link>>>> = const { RefCell::new(None) };
    static DISABLED: RefCell<bool> = const { RefCell::new(false) };
}

fn link() -> Option<Rc<RefCell<Link>>> {
    if !workers_enabled() {
        return None;
    }
    LINK.with(|l| {
        if l.borrow().is_none() {
            match Link::spawn() {
                Ok(k) => *l.borrow_mut() = Some(Rc::new(RefCell::new(k))),
                Err(e) => {
                    web_sys::console::warn_1(
                        &format!("kiteloop: no simulation worker ({e}); simulating on the page")
                            .into(),
                    );
                    DISABLED.with(|d| *d.borrow_mut() = true);
                }
            }
        }
        l.borrow().clone()
    })
}

impl Link {
    fn spawn() -> Result<Self, String> {
        let worker = Worker::new(WORKER_URL).map_err(|e| format!("{e:?}"))?;
        let inbox = Rc::new(RefCell::new(Inbox::default()));
        let (ib, w2) = (inbox.clone(), worker.clone());
        on_reply(&worker, move |r| {
            let mut ib = ib.borrow_mut();
            ib.last_arrival_ms = now_ms();
            match r {
                Reply::Ready => {
                    ib.ready = true;
                    for c in std::mem::take(&mut ib.outbox) {
                        send(&w2, &c);
                    }
                }
                Reply::Delta {
                    gen,
                    pending,
                    paused,
                    memory_bytes,
                    delta,
                } => ib.deltas.push_back(Incoming {
                    gen,
                    pending,
                    paused,
                    memory_bytes,
                    delta,
                }),
                Reply::Failed { message, .. } => {
                    web_sys::console::warn_1(&format!("kiteloop worker: {message}").into())
                }
                Reply::Progress { .. } | Reply::Finished(_) => {}
            }
        });
        let ib = inbox.clone();
        on_worker_error(&worker, move |m| {
            ib.borrow_mut().failed = Some(Files::WorkerFailed.fill(&[("error", &m)]));
        });
        Ok(Self {
            worker,
            inbox,
            next_gen: 1,
        })
    }

    fn send(&self, c: Command) {
        let mut ib = self.inbox.borrow_mut();
        if ib.ready {
            send(&self.worker, &c);
        } else {
            ib.outbox.push(c);
        }
    }
}

/// Why a live run lost its worker.
pub enum Lost {
    /// The worker failed: simulate on the page from now on.
    Failed(String),
    /// The worker stopped answering: it was replaced by a fresh one; restart the run.
    Unresponsive(String),
}

/// One live run's handle on the worker.
pub struct Remote {
    link: Rc<RefCell<Link>>,
    gen: u64,
    free: bool,
    /// When the outstanding `Want` was sent, ms (None: none outstanding).
    want_sent_ms: Option<f64>,
    backlog: u64,
    memory: f64,
    /// Paused and the worker confirmed it stopped (nothing sent since).
    settled: bool,
}

impl Remote {
    /// Hand a new live run of `runs` (the main run first; already
    /// [`crate::sim::live::live_params`]) to the worker.
    pub fn start(runs: &[Params]) -> Option<Self> {
        let link = link()?;
        let gen = {
            let mut l = link.borrow_mut();
            let gen = l.next_gen;
            l.next_gen += 1;
            l.send(Command::Init {
                gen,
                runs: runs.to_vec(),
            });
            l.send(Command::Want);
            gen
        };
        Some(Self {
            link,
            gen,
            free: false,
            want_sent_ms: Some(now_ms()),
            backlog: 0,
            memory: 0.0,
            settled: false,
        })
    }

    fn send(&self, c: Command) {
        self.link.borrow().send(c);
    }

    /// Queue `n` more steps.
    pub fn steps(&mut self, n: u64) {
        if n > 0 {
            self.settled = false;
            self.backlog += n;
            self.send(Command::Steps(n));
        }
    }

    /// Step freely (as fast as the worker can) or only the queued steps.
    pub fn set_free(&mut self, on: bool) {
        if self.free != on {
            self.free = on;
            self.settled &= !on;
            self.send(Command::Free(on));
        }
    }

    /// Stop and drop the queued steps.
    pub fn pause(&mut self) {
        self.free = false;
        self.backlog = 0;
        // The worker answers with the state it stopped at (it may be a frame or two ahead of
        // the view).
        self.send(Command::Pause);
        self.want_sent_ms.get_or_insert(now_ms());
    }

    /// Restart the averaging of every run.
    pub fn reset_averaging(&mut self) {
        self.send(Command::ResetAveraging);
    }

    /// True once the worker confirmed a pause and nothing was sent since.
    pub fn settled(&self) -> bool {
        self.settled
    }

    /// Steps queued and not yet taken, as of the latest delta.
    pub fn backlog(&self) -> u64 {
        self.backlog
    }

    /// Bytes of the worker's wasm memory, as of the latest delta.
    pub fn memory_bytes(&self) -> f64 {
        self.memory
    }

    /// Forget the current worker (terminating it) so that the next run gets a fresh one.
    fn drop_link(&self, disable: bool) {
        self.link.borrow().worker.terminate();
        LINK.with(|l| *l.borrow_mut() = None);
        if disable {
            DISABLED.with(|d| *d.borrow_mut() = true);
        }
    }

    /// The deltas of this run that arrived since the previous call (and ask for the next),
    /// or why the worker was lost.
    pub fn poll(&mut self) -> Result<Vec<Delta>, Lost> {
        let (failed, ready, last_arrival) = {
            let link = self.link.borrow();
            let ib = link.inbox.borrow();
            (ib.failed.clone(), ib.ready, ib.last_arrival_ms)
        };
        if let Some(why) = failed {
            self.drop_link(true);
            return Err(Lost::Failed(why));
        }
        let mut out = Vec::new();
        {
            let link = self.link.borrow();
            let mut ib = link.inbox.borrow_mut();
            while let Some(m) = ib.deltas.pop_front() {
                if m.gen != self.gen {
                    continue;
                }
                self.want_sent_ms = None;
                self.memory = m.memory_bytes;
                if !self.free {
                    self.backlog = m.pending;
                }
                self.settled |= m.paused;
                out.push(m.delta);
            }
        }
        let now = now_ms();
        match self.want_sent_ms {
            // Silent since well after the request: the worker is gone. (Before `Ready` the
            // worker is still loading; a failed load arrives as an error event instead.)
            Some(sent) if ready && now - sent.max(last_arrival) > HEARTBEAT_MS => {
                self.drop_link(false);
                let ms = num(now - sent.max(last_arrival), 0);
                return Err(Lost::Unresponsive(Files::WorkerSilent.fill(&[("ms", &ms)])));
            }
            Some(_) => {}
            None => {
                self.want_sent_ms = Some(now);
                self.send(Command::Want);
            }
        }
        Ok(out)
    }
}

/// What the batch workers sent, and the items still to hand out.
#[derive(Default)]
struct PoolInbox {
    queue: VecDeque<BatchItem>,
    /// Progress of each item in [0, 1].
    progress: Vec<f64>,
    results: Vec<BatchResult>,
    error: Option<String>,
    /// Items whose worker refused or lost them, with why (a sweep makes them failed rows).
    failed: Vec<(usize, String)>,
    /// Workers that failed (terminated; they take no more items).
    dead: usize,
    /// Mean wall time of the `finished` items so far, s (None before the first).
    mean_item_s: Option<f64>,
    finished: usize,
}

/// Work each worker holds queued, s: its next items wait in the worker's own queue, so it
/// never idles while the page's thread, busy drawing a frame (up to ~100 ms with a sweep's
/// plots), has yet to answer a `Finished` with a new item.
const QUEUED_WORK_S: f64 = 0.25;
/// Items a worker holds at most (the rest stay with the page, for whichever worker is free:
/// long items still balance across workers).
const MAX_IN_FLIGHT: usize = 16;

impl PoolInbox {
    /// Items a worker should hold: two until an item's time is known, then enough for
    /// [`QUEUED_WORK_S`] of work (one long study run: two; a sweep's 20 ms runs: 13).
    fn in_flight(&self) -> usize {
        self.mean_item_s.map_or(2, |t| {
            ((QUEUED_WORK_S / t.max(1e-3)).ceil() as usize).clamp(2, MAX_IN_FLIGHT)
        })
    }
}

/// A batch job on a pool of workers ([`pool_size`] of them): each worker holds up to
/// [`ITEMS_IN_FLIGHT`] items and takes the next when it has finished one. Dropping the pool
/// terminates the workers (Cancel).
pub struct BatchPool {
    workers: Vec<Worker>,
    inbox: Rc<RefCell<PoolInbox>>,
}

impl BatchPool {
    /// Start the job `items` (None if workers are unavailable: run it on the page).
    pub fn start(items: Vec<BatchItem>) -> Option<Self> {
        if !workers_enabled() || link().is_none() {
            return None;
        }
        let n = pool_size(items.len());
        let inbox = Rc::new(RefCell::new(PoolInbox {
            progress: vec![0.0; items.len()],
            queue: items.into(),
            ..Default::default()
        }));
        let mut workers = Vec::with_capacity(n);
        for _ in 0..n {
            let worker = Worker::new(WORKER_URL).ok()?;
            let (ib, w2) = (inbox.clone(), worker.clone());
            // The items this worker holds, oldest (the one running) first, so that a failure
            // can be pinned on them.
            let holds = Rc::new(RefCell::new(VecDeque::<BatchItem>::new()));
            let held = holds.clone();
            on_reply(&worker, move |r| {
                let mut ib = ib.borrow_mut();
                let next = match r {
                    Reply::Ready => true,
                    Reply::Progress {
                        index, fraction, ..
                    } => {
                        if let Some(slot) = ib.progress.get_mut(index) {
                            *slot = fraction;
                        }
                        false
                    }
                    Reply::Finished(res) => {
                        if let Some(slot) = ib.progress.get_mut(res.index) {
                            *slot = 1.0;
                        }
                        held.borrow_mut().retain(|i| i.index != res.index);
                        let (t, k) = (res.report.wall_time_s, ib.finished as f64);
                        ib.mean_item_s =
                            Some(ib.mean_item_s.map_or(t, |m| (m * k + t) / (k + 1.0)));
                        ib.finished += 1;
                        ib.results.push(res);
                        true
                    }
                    Reply::Failed { message, .. } => {
                        if let Some(i) = held.borrow_mut().pop_front() {
                            ib.failed.push((i.index, message.clone()));
                        }
                        ib.error = Some(message);
                        // The worker lives on: it may take the next item.
                        true
                    }
                    Reply::Delta { .. } => false,
                };
                while next && held.borrow().len() < ib.in_flight() {
                    let Some(item) = ib.queue.pop_front() else {
                        break;
                    };
                    held.borrow_mut().push_back(item.clone());
                    send(&w2, &Command::Batch(item));
                }
            });
            let (ib, w3) = (inbox.clone(), worker.clone());
            on_worker_error(&worker, move |m| {
                let why = format!("a batch worker failed: {m}");
                let mut ib = ib.borrow_mut();
                // Its items fail (rows that say why): handing the waiting one to another
                // worker could leave it queued with no worker left to ask for it.
                for i in holds.borrow_mut().drain(..) {
                    ib.failed.push((i.index, why.clone()));
                }
                ib.dead += 1;
                ib.error = Some(why);
                w3.terminate();
            });
            workers.push(worker);
        }
        Some(Self { workers, inbox })
    }

    /// Workers in the pool.
    pub fn size(&self) -> usize {
        self.workers.len()
    }

    /// Overall progress in [0, 1].
    pub fn progress(&self) -> f64 {
        let ib = self.inbox.borrow();
        ib.progress.iter().sum::<f64>() / ib.progress.len().max(1) as f64
    }

    /// Indices of the items in progress (started, not finished).
    pub fn in_progress(&self) -> Vec<usize> {
        let ib = self.inbox.borrow();
        (0..ib.progress.len())
            .filter(|&i| ib.progress[i] > 0.0 && ib.progress[i] < 1.0)
            .collect()
    }

    /// Each item's progress in [0, 1], by item index.
    pub fn fractions(&self) -> Vec<f64> {
        self.inbox.borrow().progress.clone()
    }

    /// Items whose worker refused or lost them since the previous call, with why.
    pub fn take_failed(&self) -> Vec<(usize, String)> {
        std::mem::take(&mut self.inbox.borrow_mut().failed)
    }

    /// Workers still able to take items.
    pub fn alive(&self) -> usize {
        self.workers.len().saturating_sub(self.inbox.borrow().dead)
    }

    /// Results that arrived since the previous call, and the error if one occurred.
    pub fn take(&self) -> (Vec<BatchResult>, Option<String>) {
        let mut ib = self.inbox.borrow_mut();
        (std::mem::take(&mut ib.results), ib.error.take())
    }
}

impl Drop for BatchPool {
    fn drop(&mut self) {
        for w in &self.workers {
            w.terminate();
        }
    }
}
