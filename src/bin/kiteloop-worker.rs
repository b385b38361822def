//! `kiteloop-worker`: the simulation in a Web Worker, so the page's main thread only draws.
//!
//! Built by Trunk as a worker (`data-type="worker"`, index.html) and started by the app
//! (`src/app/engine/worker.rs`), whose first message hands assets/worker-loader.js the wasm
//! module the page compiled once for all its workers. It speaks the typed protocol of
//! [`kiteloop::sim::protocol`]: a live run ([`Command::Init`] and the stepping commands),
//! stepped in slices of a few milliseconds with a yield between slices so commands are never
//! kept waiting, or batch runs ([`Command::Batch`], each run synchronously, in the order
//! sent). A batch worker lives on from one job to the next (`src/app/engine/job/`): the
//! page drops the replies of a cancelled job, and terminates a worker only when what it
//! still holds of that job would keep it busy too long.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!(
        "kiteloop-worker runs in a browser Web Worker (Trunk builds it); use `kiteloop` natively."
    );
    std::process::exit(2);
}

#[cfg(target_arch = "wasm32")]
fn main() {
    worker::start();
}

#[cfg(target_arch = "wasm32")]
mod worker {
    use kiteloop::app::engine::wire;
    use kiteloop::sim::batch::run_batch_item;
    use kiteloop::sim::live::LiveCore;
    use kiteloop::sim::protocol::{BatchItem, Command, Reply};
    use std::cell::RefCell;
    use std::rc::Rc;
    use wasm_bindgen::prelude::*;
    use wasm_bindgen::JsCast;
    use web_sys::{DedicatedWorkerGlobalScope, MessageChannel, MessageEvent};

    /// Wall time of one slice of steps, ms.
    const SLICE_MS: f64 = 4.0;
    /// A batch run reports its progress about every this fraction of the run, and at most
    /// once per [`PROGRESS_MIN_MS`] (a sweep's 30 s runs take ~20 ms: no report at all, so
    /// the page's thread is not flooded with them).
    const PROGRESS_EVERY: f64 = 0.02;
    const PROGRESS_MIN_MS: f64 = 100.0;
    /// A live run sends the page a checkpoint with its first delta after this long, ms (the
    /// page resumes a lost worker's run from the latest: `src/sim/live/resume.rs`).
    const CHECKPOINT_MS: f64 = 1000.0;

    #[derive(Default)]
    struct State {
        core: Option<LiveCore>,
        /// The next delta answers a pause (the page then knows the run has stopped).
        paused_ack: bool,
        gen: u64,
        free: bool,
        pending: u64,
        want: bool,
        scheduled: bool,
        /// Steps taken since the worker started, every live run together (never reset:
        /// each delta carries it as the worker's progress).
        stepped: u64,
        /// When the live run's latest checkpoint was sent, ms (None: not yet).
        checkpoint_ms: Option<f64>,
    }

    struct Worker {
        scope: DedicatedWorkerGlobalScope,
        tick: web_sys::MessagePort,
        state: RefCell<State>,
    }

    pub fn start() {
        let scope: DedicatedWorkerGlobalScope = js_sys::global().unchecked_into();
        let channel = MessageChannel::new().expect("MessageChannel");
        let w = Rc::new(Worker {
            scope: scope.clone(),
            tick: channel.port2(),
            state: RefCell::new(State::default()),
        });
        // The slice loop re-posts to itself through a MessageChannel: unlike setTimeout(0)
        // it is not clamped to 4 ms after a few nested calls.
        let w1 = w.clone();
        let on_tick = Closure::<dyn FnMut(MessageEvent)>::new(move |_| w1.slice());
        channel
            .port1()
            .set_onmessage(Some(on_tick.as_ref().unchecked_ref()));
        on_tick.forget();
        let w2 = w.clone();
        let on_msg = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
            w2.command(e.data());
        });
        scope.set_onmessage(Some(on_msg.as_ref().unchecked_ref()));
        on_msg.forget();
        w.reply(&Reply::Ready);
    }

    impl Worker {
        fn reply(&self, r: &Reply) {
            wire::post(&r.to_wire(), |m, t| {
                self.scope.post_message_with_transfer(m, t)
            });
        }

        fn failed(&self, job: Option<u64>, message: String) {
            self.reply(&Reply::Failed { job, message });
        }

        fn now(&self) -> f64 {
            self.scope.performance().map_or(0.0, |p| p.now())
        }

        fn command(&self, data: JsValue) {
            let cmd = match wire::read(&data)
                .ok_or_else(|| "a command without its header".to_string())
                .and_then(|w| Command::from_wire(&w))
            {
                Ok(c) => c,
                Err(e) => return self.failed(None, e),
            };
            {
                let mut s = self.state.borrow_mut();
                // A live run starts from t = 0 or from a checkpoint.
                let start = match &cmd {
                    Command::Init { gen, runs } => {
                        Some((*gen, LiveCore::new(runs).map_err(|e| e.to_string())))
                    }
                    Command::Resume { gen, checkpoint } => {
                        Some((*gen, LiveCore::resume(checkpoint)))
                    }
                    _ => None,
                };
                match cmd {
                    Command::Init { .. } | Command::Resume { .. } => match start {
                        Some((gen, Ok(core))) => {
                            *s = State {
                                core: Some(core),
                                gen,
                                want: s.want,
                                scheduled: s.scheduled,
                                stepped: s.stepped,
                                checkpoint_ms: Some(self.now()),
                                ..State::default()
                            };
                        }
                        Some((_, Err(e))) => {
                            drop(s);
                            return self.failed(None, e);
                        }
                        None => {}
                    },
                    Command::Steps(n) => {
                        s.pending = s.pending.saturating_add(n);
                        s.paused_ack = false;
                    }
                    Command::Free(on) => {
                        s.free = on;
                        s.paused_ack &= !on;
                    }
                    Command::Pause => {
                        // Stop now and send the state stopped at (flagged `paused`).
                        s.free = false;
                        s.pending = 0;
                        s.want = true;
                        s.paused_ack = true;
                    }
                    Command::ResetAveraging => {
                        if let Some(c) = s.core.as_mut() {
                            c.reset_averaging();
                        }
                    }
                    Command::GustNow => {
                        if let Some(c) = s.core.as_mut() {
                            c.fire_gust();
                        }
                    }
                    Command::Steer(steering) => {
                        if let Some(c) = s.core.as_mut() {
                            c.set_steering(steering);
                        }
                    }
                    Command::Want => s.want = true,
                    Command::Batch(item) => {
                        drop(s);
                        return self.batch(&item);
                    }
                }
            }
            self.schedule();
        }

        /// Post one tick to ourselves if there is work and none is queued.
        fn schedule(&self) {
            let mut s = self.state.borrow_mut();
            let busy = s.core.as_ref().is_some_and(|c| c.sim().crashed().is_none())
                && (s.free || s.pending > 0);
            if !s.scheduled && (busy || (s.want && s.core.is_some())) {
                s.scheduled = true;
                let _ = self.tick.post_message(&JsValue::NULL);
            }
        }

        fn slice(&self) {
            let (reply, checkpoint) = {
                let mut guard = self.state.borrow_mut();
                let s = &mut *guard;
                s.scheduled = false;
                let (free, pending) = (s.free, s.pending);
                if let Some(core) = s.core.as_mut() {
                    let deadline = self.now() + SLICE_MS;
                    let max = if free { u64::MAX } else { pending };
                    let done = core.advance(max, || self.now() >= deadline);
                    s.stepped += done;
                    if !free {
                        s.pending -= done.min(s.pending);
                    }
                    if core.sim().crashed().is_some() {
                        s.free = false;
                        s.pending = 0;
                    }
                }
                match s.core.as_mut() {
                    Some(core) if s.want => {
                        s.want = false;
                        let now = self.now();
                        // Taken with the delta, so that the page's buffers as of this delta
                        // and the checkpoint are of the same moment.
                        let due = s.checkpoint_ms.is_none_or(|t| now - t >= CHECKPOINT_MS);
                        let checkpoint = due.then(|| {
                            s.checkpoint_ms = Some(now);
                            Reply::Checkpoint {
                                gen: s.gen,
                                checkpoint: core.checkpoint(),
                            }
                        });
                        let delta = Reply::Delta {
                            gen: s.gen,
                            pending: s.pending,
                            paused: std::mem::take(&mut s.paused_ack),
                            memory_bytes: memory_bytes(),
                            stepped: s.stepped,
                            delta: core.drain(),
                        };
                        (Some(delta), checkpoint)
                    }
                    _ => (None, None),
                }
            };
            for r in reply.iter().chain(&checkpoint) {
                self.reply(r);
            }
            self.schedule();
        }

        /// One batch run to its end, with progress about every [`PROGRESS_EVERY`].
        fn batch(&self, item: &BatchItem) {
            let t0 = self.now();
            let (mut last, mut last_ms) = (-1.0, t0);
            let r = run_batch_item(item, |fraction| {
                if fraction - last >= PROGRESS_EVERY && self.now() - last_ms >= PROGRESS_MIN_MS {
                    last = fraction;
                    last_ms = self.now();
                    self.reply(&Reply::Progress {
                        job: item.job,
                        index: item.index,
                        fraction,
                    });
                }
            });
            match r {
                Ok(mut res) => {
                    res.report.wall_time_s = (self.now() - t0) / 1e3;
                    self.reply(&Reply::Finished(res));
                }
                Err(e) => self.failed(Some(item.job), e.to_string()),
            }
        }
    }

    /// Bytes of this worker's wasm memory.
    fn memory_bytes() -> f64 {
        wasm_bindgen::memory()
            .dyn_into::<js_sys::WebAssembly::Memory>()
            .ok()
            .and_then(|m| m.buffer().dyn_into::<js_sys::ArrayBuffer>().ok())
            .map_or(0.0, |b| b.byte_length() as f64)
    }
}
