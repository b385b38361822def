//! The page's side of the simulation workers (`src/bin/kiteloop-worker.rs`), speaking the
//! typed protocol of [`crate::sim::protocol`]:
//! - [`spawn`]: a new worker, handed the worker's wasm module that the page compiled once
//!   (every worker instantiates the same compiled code instead of fetching and compiling
//!   it again);
//! - [`Remote`]: a live run, on a worker of its own while it lives (the tabs keep up to three
//!   live runs, each stepping while hidden); a dropped run hands its worker to the next live
//!   run, which sends `Init` with a new generation (deltas of older generations are dropped).
//!
//! Batch jobs run on the warm pool of [`crate::app::engine::job`].
//!
//! **When a live worker is replaced.** Only when it has stopped advancing or has crashed,
//! never because one answer came late:
//! - *crashed*: it raised an `error` event (it could not start, or panicked). The page
//!   takes it for lost at once and steps the run itself from then on;
//! - *stalled*: every delta it sends carries how far it has stepped (`stepped`, the worker's
//!   own count); a delta that stepped further, or that had nothing to step, is progress.
//!   The worker is stalled when no progress came for longer than a deadline that adapts to
//!   the round trips observed: at least 2 s, and 4× the slowest recent one (a worker that
//!   always answers in 1.5 s gets 6 s). While the page is hidden (the browser throttles
//!   its timers and its workers), just after it shows again, or after a frame gap far
//!   longer than usual (the machine slept), no worker is declared dead: the stall's clock
//!   starts again. A stalled worker is terminated and a fresh one takes the run up from the
//!   latest checkpoint (its worker sends one about once a second, `src/sim/live/resume.rs`):
//!   the run goes on from there with its averages, to the same bits.
//!
//! The decision is [`super::heartbeat::Heartbeat`]'s, tested natively on made-up
//! timelines; this module only feeds it the browser's clock, the page's visibility and the
//! worker's replies.

use crate::app::engine::heartbeat::{Heartbeat, Replaced};
use crate::app::engine::wire;
use crate::app::i18n::files::Files;
use crate::sim::live::{Checkpoint, Delta};
use crate::sim::protocol::{Command, Reply};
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
/// The worker's wasm, as the page fetches it to compile it once for every worker.
const WORKER_WASM_URL: &str = "./kiteloop-worker_bg.wasm";
/// Milliseconds since the page loaded.
pub(crate) fn now_ms() -> f64 {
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

/// The worker's wasm module, compiled once by the page for every worker it starts.
enum Compiled {
    /// Not asked for yet.
    No,
    /// Compiling; these workers wait for it.
    Pending(Vec<Worker>),
    Ready(JsValue),
    /// It could not be compiled here: each worker loads its own (and fails as before if it
    /// cannot).
    Failed,
}

thread_local! {
    static COMPILED: RefCell<Compiled> = const { RefCell::new(Compiled::No) };
}

/// Start a worker (assets/worker-loader.js) and hand it the compiled worker module, at once
/// or as soon as it is compiled: the loader waits for that first message, then instantiates
/// the module and the worker answers `Ready`.
pub(crate) fn spawn() -> Result<Worker, String> {
    let worker = Worker::new(WORKER_URL).map_err(|e| format!("{e:?}"))?;
    let start = COMPILED.with(|c| {
        let mut c = c.borrow_mut();
        match &mut *c {
            Compiled::No => {
                *c = Compiled::Pending(vec![worker.clone()]);
                true
            }
            Compiled::Pending(waiting) => {
                waiting.push(worker.clone());
                false
            }
            Compiled::Ready(m) => {
                give_module(&worker, Some(m));
                false
            }
            Compiled::Failed => {
                give_module(&worker, None);
                false
            }
        }
    });
    if start {
        compile_module();
    }
    Ok(worker)
}

/// Post the loader its first message: `{module}`, or `{}` to load the wasm itself.
fn give_module(worker: &Worker, module: Option<&JsValue>) {
    let msg = js_sys::Object::new();
    if let Some(m) = module {
        let _ = js_sys::Reflect::set(&msg, &"module".into(), m);
    }
    let _ = worker.post_message(&msg);
}

/// Fetch and compile the worker's wasm (streaming: it compiles while it downloads).
fn compile_module() {
    let Some(window) = web_sys::window() else {
        return compiled(None);
    };
    let module = js_sys::WebAssembly::compile_streaming(&window.fetch_with_str(WORKER_WASM_URL));
    let ok = Closure::<dyn FnMut(JsValue)>::new(|m: JsValue| compiled(Some(m)));
    let err = Closure::<dyn FnMut(JsValue)>::new(|e: JsValue| {
        web_sys::console::warn_1(
            &format!("kiteloop: the worker's wasm did not compile on the page ({e:?})").into(),
        );
        compiled(None)
    });
    let _ = module.then2(&ok, &err);
    ok.forget();
    err.forget();
}

fn compiled(module: Option<JsValue>) {
    let waiting = COMPILED.with(|c| {
        let next = module.clone().map_or(Compiled::Failed, Compiled::Ready);
        match std::mem::replace(&mut *c.borrow_mut(), next) {
            Compiled::Pending(w) => w,
            _ => Vec::new(),
        }
    });
    for w in waiting {
        give_module(&w, module.as_ref());
    }
}

pub(crate) fn send(worker: &Worker, c: &Command) {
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
pub(crate) fn on_worker_error(worker: &Worker, mut report: impl FnMut(String) + 'static) {
    let on_err = Closure::<dyn FnMut(ErrorEvent)>::new(move |e: ErrorEvent| {
        e.prevent_default();
        report(e.message());
    });
    worker.set_onerror(Some(on_err.as_ref().unchecked_ref()));
    on_err.forget();
}

/// Give `worker` a message handler.
pub(crate) fn on_reply(worker: &Worker, mut handle: impl FnMut(Reply) + 'static) {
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
    /// The worker's steps since it started.
    stepped: u64,
    /// When it arrived, ms.
    arrived_ms: f64,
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
    /// When `Ready` arrived, ms.
    ready_ms: f64,
    /// The latest checkpoint, with its generation.
    checkpoint: Option<(u64, Checkpoint)>,
}

struct Link {
    worker: Worker,
    inbox: Rc<RefCell<Inbox>>,
    next_gen: u64,
}

thread_local! {
    /// Live workers no run holds, for the next live run (no boot, no compile); at most
    /// [`MAX_IDLE`].
    static IDLE: RefCell<Vec<Rc<RefCell<Link>>>> = const { RefCell::new(Vec::new()) };
    static DISABLED: RefCell<bool> = const { RefCell::new(false) };
}

/// Idle live workers kept (a restart makes its new run before the old one ends, so one more
/// than that is enough to reuse a worker at every restart).
const MAX_IDLE: usize = 2;

/// A live worker for a new live run: an idle one, else a fresh one (None: workers are off or
/// cannot start, and the run steps on the page).
fn link() -> Option<Rc<RefCell<Link>>> {
    if !workers_enabled() {
        return None;
    }
    if let Some(l) = IDLE.with(|i| i.borrow_mut().pop()) {
        return Some(l);
    }
    match Link::spawn() {
        Ok(k) => Some(Rc::new(RefCell::new(k))),
        Err(e) => {
            web_sys::console::warn_1(
                &format!("kiteloop: no simulation worker ({e}); simulating on the page").into(),
            );
            DISABLED.with(|d| *d.borrow_mut() = true);
            None
        }
    }
}

impl Link {
    fn spawn() -> Result<Self, String> {
        let worker = spawn()?;
        let inbox = Rc::new(RefCell::new(Inbox::default()));
        let (ib, w2) = (inbox.clone(), worker.clone());
        on_reply(&worker, move |r| {
            let mut ib = ib.borrow_mut();
            match r {
                Reply::Ready => {
                    ib.ready = true;
                    ib.ready_ms = now_ms();
                    for c in std::mem::take(&mut ib.outbox) {
                        send(&w2, &c);
                    }
                }
                Reply::Delta {
                    gen,
                    pending,
                    paused,
                    memory_bytes,
                    stepped,
                    delta,
                } => ib.deltas.push_back(Incoming {
                    gen,
                    pending,
                    paused,
                    memory_bytes,
                    stepped,
                    arrived_ms: now_ms(),
                    delta,
                }),
                Reply::Checkpoint { gen, checkpoint } => ib.checkpoint = Some((gen, checkpoint)),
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
    /// The worker failed (an `error` event, with its message): simulate on the page from
    /// now on.
    Failed(String),
    /// The worker stopped advancing: it was replaced by a fresh one, which resumes the run.
    Stalled,
}

impl Lost {
    /// The reason, as the status says it.
    pub fn reason(&self) -> Replaced {
        match self {
            Lost::Failed(_) => Replaced::Crashed,
            Lost::Stalled => Replaced::Stalled,
        }
    }
}

/// One live run's handle on the worker.
pub struct Remote {
    link: Rc<RefCell<Link>>,
    gen: u64,
    free: bool,
    /// When the outstanding `Want` was sent, ms (None: none outstanding).
    want_sent_ms: Option<f64>,
    /// The worker's steps as of its latest delta, and when it last made progress, ms.
    stepped: u64,
    last_progress_ms: f64,
    heartbeat: Heartbeat,
    backlog: u64,
    memory: f64,
    /// Paused and the worker confirmed it stopped (nothing sent since).
    settled: bool,
    /// The worker was lost (terminated): it goes to no other run.
    lost: bool,
    /// The latest checkpoint of this run.
    checkpoint: Option<Checkpoint>,
}

impl Remote {
    /// Hand a new live run of `runs` (the main run first; already
    /// [`crate::sim::live::live_params`]) to the worker.
    pub fn start(runs: &[Params]) -> Option<Self> {
        Self::begin(|gen| Command::Init {
            gen,
            runs: runs.to_vec(),
        })
    }

    /// Hand the live run of `checkpoint` to a worker, to go on from there.
    pub fn resume(checkpoint: &Checkpoint) -> Option<Self> {
        Self::begin(|gen| Command::Resume {
            gen,
            checkpoint: checkpoint.clone(),
        })
    }

    /// A live run on a worker, started by `start(gen)`.
    fn begin(start: impl FnOnce(u64) -> Command) -> Option<Self> {
        let link = link()?;
        let gen = {
            let mut l = link.borrow_mut();
            let gen = l.next_gen;
            l.next_gen += 1;
            l.send(start(gen));
            l.send(Command::Want);
            gen
        };
        Some(Self {
            link,
            gen,
            free: false,
            want_sent_ms: Some(now_ms()),
            stepped: 0,
            last_progress_ms: now_ms(),
            heartbeat: Heartbeat::default(),
            backlog: 0,
            memory: 0.0,
            settled: false,
            lost: false,
            checkpoint: None,
        })
    }

    /// The latest checkpoint the worker sent of this run (None before its first).
    pub fn take_checkpoint(&mut self) -> Option<Checkpoint> {
        self.checkpoint.take()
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

    /// Who steers the main run from the worker's next step on.
    pub fn steer(&mut self, s: crate::sim::Steering) {
        self.send(Command::Steer(s));
    }

    /// Fire the operating gust now in every run.
    pub fn fire_gust(&mut self) {
        self.send(Command::GustNow);
    }

    /// True once the worker confirmed a pause and nothing was sent since.
    pub fn settled(&self) -> bool {
        self.settled
    }

    /// Steps queued and not yet taken, as of the latest delta.
    pub fn backlog(&self) -> u64 {
        self.backlog
    }

    /// How long it may go without advancing before it is taken for dead now, ms.
    pub fn deadline_ms(&self) -> f64 {
        self.heartbeat.deadline_ms()
    }

    /// Bytes of the worker's wasm memory, as of the latest delta.
    pub fn memory_bytes(&self) -> f64 {
        self.memory
    }

    /// Forget this run's worker (terminating it) so that the next run gets a fresh one.
    fn drop_link(&mut self, disable: bool) {
        self.link.borrow().worker.terminate();
        self.lost = true;
        if disable {
            DISABLED.with(|d| *d.borrow_mut() = true);
        }
    }

    /// The deltas of this run that arrived since the previous call (and ask for the next),
    /// or why the worker was lost (see the module doc for when).
    pub fn poll(&mut self) -> Result<Vec<Delta>, Lost> {
        let (failed, ready, ready_ms) = {
            let link = self.link.borrow();
            let ib = link.inbox.borrow();
            (ib.failed.clone(), ib.ready, ib.ready_ms)
        };
        let out = self.take_deltas(ready_ms);
        let now = now_ms();
        // Before `Ready` the worker is still loading; a failed load arrives as an error event.
        let since = self.last_progress_ms.max(ready_ms);
        let verdict = self.heartbeat.verdict(
            now,
            since,
            super::visibility::page_hidden(),
            failed.is_some(),
        );
        match verdict {
            Some(Replaced::Crashed) => {
                self.drop_link(true);
                return Err(Lost::Failed(failed.unwrap_or_default()));
            }
            Some(Replaced::Stalled) if ready => {
                self.drop_link(false);
                return Err(Lost::Stalled);
            }
            _ => {}
        }
        if self.want_sent_ms.is_none() {
            self.want_sent_ms = Some(now);
            self.send(Command::Want);
        }
        Ok(out)
    }

    /// This run's deltas from the inbox, noting the worker's progress and round trips (a
    /// request sent before `Ready`, at `ready_ms`, waited in the outbox while the worker
    /// loaded: its round trip starts at `Ready`).
    fn take_deltas(&mut self, ready_ms: f64) -> Vec<Delta> {
        let mut out = Vec::new();
        let link = self.link.borrow();
        let mut ib = link.inbox.borrow_mut();
        match ib.checkpoint.take() {
            Some((gen, c)) if gen == self.gen => self.checkpoint = Some(c),
            _ => {}
        }
        while let Some(m) = ib.deltas.pop_front() {
            // Any delta, of this generation or not, says how far the worker got.
            if m.stepped > self.stepped || m.pending == 0 {
                self.last_progress_ms = m.arrived_ms;
            }
            self.stepped = self.stepped.max(m.stepped);
            if m.gen != self.gen {
                continue;
            }
            if let Some(sent) = self.want_sent_ms.take() {
                self.heartbeat.observe(sent.max(ready_ms), m.arrived_ms);
            }
            self.memory = m.memory_bytes;
            if !self.free {
                self.backlog = m.pending;
            }
            self.settled |= m.paused;
            out.push(m.delta);
        }
        out
    }
}

impl Drop for Remote {
    /// A run that ends (its tab's parameters changed, or it was the oldest kept) stops its
    /// worker and hands it to the next live run.
    fn drop(&mut self) {
        if self.lost {
            return;
        }
        let kept = IDLE.with(|i| {
            let mut i = i.borrow_mut();
            (i.len() < MAX_IDLE)
                .then(|| i.push(self.link.clone()))
                .is_some()
        });
        if kept {
            self.send(Command::Pause);
        } else {
            self.link.borrow().worker.terminate();
        }
    }
}
