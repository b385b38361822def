//! The messages between the page and its simulation workers, defined once for both sides.
//!
//! The page sends [`Command`]s and the workers answer with [`Reply`]s. Both are serde enums;
//! a message crosses the worker boundary as [`Wire`]: a JSON header (the enum without its
//! bulk numbers) plus one `f64` array (a live delta's samples, a batch run's flown path),
//! which the browser transfers without copying. Neither side builds or parses JSON by hand:
//! they call [`Command::to_wire`] / [`Command::from_wire`] and [`Reply::to_wire`] /
//! [`Reply::from_wire`].
//!
//! Two kinds of work use this:
//! - a **live run** ([`Command::Init`] and the stepping commands): a list of runs stepped
//!   in lockstep ([`super::live::LiveCore`]) that streams [`Reply::Delta`]s and, about once
//!   a second, a [`Reply::Checkpoint`] the page keeps, so that a fresh worker can take the
//!   run up where a lost one was ([`Command::Resume`]);
//! - a **batch job**: any list of [`Params`] run to their ends on the worker pool, one
//!   [`Command::Batch`] item at a time, each answered with [`Reply::Progress`] and then
//!   [`Reply::Finished`]. The paper's study is one such list. An item can also ask for one
//!   of the core's checks that is not a run of [`Params`] ([`Task::AcadoReplay`]).

use super::live::{Checkpoint, Delta};
use super::params::Params;
use super::report::RunReport;
use super::steering::Steering;
use super::validation::AcadoReport;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A message as it crosses the worker boundary: JSON header and bulk numbers.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Wire {
    pub header: String,
    pub data: Vec<f64>,
}

/// What a batch run keeps of its flown path: the last `keep_s` seconds, a position every
/// `every_s` (the study view draws them).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathKeep {
    pub keep_s: f64,
    pub every_s: f64,
}

/// One run of a batch job.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BatchItem {
    /// The job this run belongs to (replies of a cancelled job are dropped).
    pub job: u64,
    /// The run's place in its job's list.
    pub index: usize,
    pub params: Params,
    /// Keep the flown path, or not.
    pub path: Option<PathKeep>,
    /// What to do: fly `params` (every job's runs), or a check of the core's.
    #[serde(default)]
    pub task: Task,
}

impl BatchItem {
    /// A run of `params` keeping `path` (numbered by the job that runs it).
    pub fn fly(params: Params, path: Option<PathKeep>) -> Self {
        Self {
            job: 0,
            index: 0,
            params,
            path,
            task: Task::Fly,
        }
    }
}

/// What a batch item asks of its worker.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Fly the item's parameters to their end.
    #[default]
    Fly,
    /// Replay ACADO's power-kite orbit ([`acado_replay`]); the item's parameters fly no
    /// step (its report is of zero steps) and the result carries the replay's report.
    AcadoReplay,
}

/// A finished batch run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BatchResult {
    pub job: u64,
    pub index: usize,
    /// The run's report; its `wall_time_s` is the worker's.
    pub report: RunReport,
    /// The flown path's kept positions, m (carried as numbers).
    #[serde(skip)]
    pub path: Vec<DVec3>,
    /// A [`Task::AcadoReplay`]'s outcome.
    #[serde(default)]
    pub replay: Option<Box<AcadoReport>>,
}

/// From the page to a worker.
// A message is built once and serialised at once: the variants' sizes do not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Command {
    /// Start a live run of these runs in lockstep (the first is the main run); `gen` tags
    /// its deltas, so that those of an older run can be dropped.
    Init { gen: u64, runs: Vec<Params> },
    /// Take up the live run of a checkpoint (a lost worker's, kept by the page) as
    /// generation `gen`; its numbers travel beside the header.
    Resume { gen: u64, checkpoint: Checkpoint },
    /// Take this many more steps.
    Steps(u64),
    /// Step as fast as possible (true) or only the queued steps (false).
    Free(bool),
    /// Stop, drop the queued steps, and answer with a delta flagged `paused`.
    Pause,
    /// Restart the phase averaging of every run.
    ResetAveraging,
    /// Fire the IEC operating gust now in every run ([`super::live::LiveCore::fire_gust`]).
    GustNow,
    /// Who steers the main run from the next step on, live ([`super::live::LiveCore::set_steering`]):
    /// the autopilot, or the student's hand with its input now.
    Steer(Steering),
    /// Send a delta when the current slice of steps ends.
    Want,
    /// Run one batch item to its end.
    Batch(BatchItem),
}

/// From a worker to the page.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reply {
    /// The worker has started and takes commands.
    Ready,
    /// What the live run did since the previous delta.
    Delta {
        gen: u64,
        /// Steps still queued.
        pending: u64,
        /// This delta answers a pause: the worker has stopped.
        paused: bool,
        /// Bytes of the worker's wasm memory.
        memory_bytes: f64,
        /// Steps the worker has taken since it started, every live run of its life together:
        /// how far it has got, which only grows. The page tells a slow worker from a stopped
        /// one by it (`src/app/engine/heartbeat.rs`).
        #[serde(default)]
        stepped: u64,
        delta: Delta,
    },
    /// The live run of generation `gen` as of the delta just sent (its numbers travel
    /// beside the header).
    Checkpoint { gen: u64, checkpoint: Checkpoint },
    /// A batch run's progress in [0, 1].
    Progress {
        job: u64,
        index: usize,
        fraction: f64,
    },
    /// A batch run finished.
    Finished(BatchResult),
    /// A command was refused or a run could not start (the message says why).
    Failed { job: Option<u64>, message: String },
}

impl Command {
    /// The command as it crosses the boundary (only a checkpoint carries bulk numbers).
    pub fn to_wire(&self) -> Wire {
        Wire {
            header: serde_json::to_string(self).expect("commands serialise"),
            data: match self {
                Command::Resume { checkpoint, .. } => checkpoint.numbers.clone(),
                _ => Vec::new(),
            },
        }
    }
    /// Read a command; the error says what was wrong with it.
    pub fn from_wire(w: &Wire) -> Result<Self, String> {
        let mut c: Command =
            serde_json::from_str(&w.header).map_err(|e| format!("malformed command: {e}"))?;
        match &mut c {
            Command::Resume { checkpoint, .. } => checkpoint.numbers = w.data.clone(),
            _ if !w.data.is_empty() => {
                return Err(format!(
                    "unexpected {} numbers with a command",
                    w.data.len()
                ));
            }
            _ => {}
        }
        Ok(c)
    }
}

impl Reply {
    /// The reply as it crosses the boundary.
    pub fn to_wire(&self) -> Wire {
        let data = match self {
            Reply::Delta { delta, .. } => delta.encode_numbers(),
            Reply::Finished(r) => r.path.iter().flat_map(|p| p.to_array()).collect(),
            Reply::Checkpoint { checkpoint, .. } => checkpoint.numbers.clone(),
            _ => Vec::new(),
        };
        Wire {
            header: serde_json::to_string(self).expect("replies serialise"),
            data,
        }
    }
    /// Read a reply; the error says what was wrong with it.
    pub fn from_wire(w: &Wire) -> Result<Self, String> {
        let mut r: Reply =
            serde_json::from_str(&w.header).map_err(|e| format!("malformed reply: {e}"))?;
        match &mut r {
            Reply::Delta { delta, .. } => {
                let fits = delta.decode_numbers(&w.data);
                if !fits {
                    return Err(format!(
                        "a delta's {} numbers do not match its {} runs",
                        w.data.len(),
                        delta.runs.len()
                    ));
                }
            }
            Reply::Finished(res) => {
                if !w.data.len().is_multiple_of(3) {
                    return Err(format!("a path of {} numbers is not in 3-D", w.data.len()));
                }
                res.path = w
                    .data
                    .chunks_exact(3)
                    .map(|c| DVec3::new(c[0], c[1], c[2]))
                    .collect();
            }
            Reply::Checkpoint { checkpoint, .. } => checkpoint.numbers = w.data.clone(),
            _ if !w.data.is_empty() => {
                return Err(format!("unexpected {} numbers with a reply", w.data.len()));
            }
            _ => {}
        }
        Ok(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::live::LiveCore;
    use crate::sim::params::tests::short;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn every_command_round_trips() {
        let item = BatchItem {
            job: 3,
            index: 5,
            ..BatchItem::fly(
                short(),
                Some(PathKeep {
                    keep_s: 14.0,
                    every_s: 0.05,
                }),
            )
        };
        let all = [
            Command::Init {
                gen: 7,
                runs: vec![Params::default(), short()],
            },
            Command::Steps(1234),
            Command::Free(true),
            Command::Free(false),
            Command::Pause,
            Command::ResetAveraging,
            Command::GustNow,
            Command::Steer(Steering::Autopilot),
            Command::Steer(Steering::manual(-0.25)),
            Command::Steer(Steering::press(1.0, 0.001)),
            Command::Want,
            Command::Batch(item),
            Command::Resume {
                gen: 8,
                checkpoint: stepped_checkpoint(),
            },
        ];
        for c in all {
            let w = c.to_wire();
            assert_eq!(w.data.is_empty(), !matches!(c, Command::Resume { .. }));
            assert_eq!(Command::from_wire(&w).unwrap(), c, "{}", w.header);
        }
        let bad = Wire {
            header: "{\"steps\": -1}".into(),
            data: vec![],
        };
        assert!(Command::from_wire(&bad)
            .unwrap_err()
            .contains("malformed command"));
        let extra = Wire {
            data: vec![1.0],
            ..Command::Want.to_wire()
        };
        assert!(Command::from_wire(&extra)
            .unwrap_err()
            .contains("unexpected 1 numbers"));
    }

    /// The steering command's header is the one a reader of the page's messages sees.
    #[test]
    fn the_steering_command_reads_as_its_words() {
        let w = Command::Steer(Steering::manual(1.0)).to_wire();
        assert_eq!(w.header, r#"{"steer":{"manual":{"input":1.0}}}"#);
        assert_eq!(
            Command::Steer(Steering::Autopilot).to_wire().header,
            r#"{"steer":"autopilot"}"#
        );
        assert_eq!(
            Command::from_wire(&w).unwrap(),
            Command::Steer(Steering::manual(1.0))
        );
    }

    /// A live run 25 s in (past the discarded start, a loop in progress).
    fn stepped_checkpoint() -> crate::sim::live::Checkpoint {
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(25_000, || false);
        core.checkpoint()
    }

    #[test]
    fn a_checkpoint_reply_round_trips_with_its_numbers() {
        let r = Reply::Checkpoint {
            gen: 2,
            checkpoint: stepped_checkpoint(),
        };
        let w = r.to_wire();
        assert!(
            w.data.len() > 1000,
            "the loop in progress travels as numbers"
        );
        assert_eq!(Reply::from_wire(&w).unwrap(), r);
    }

    /// Every reply's round trip is in `batch.rs` (it needs a finished run); a page meeting a
    /// worker cached from before `stepped` still reads its deltas.
    #[test]
    fn a_delta_without_the_workers_progress_reads_as_zero_steps() {
        let w = Wire {
            header: r#"{"delta":{"gen":1,"pending":0,"paused":false,"memory_bytes":0.0,"delta":{"runs":[]}}}"#.into(),
            data: vec![],
        };
        assert!(matches!(
            Reply::from_wire(&w).unwrap(),
            Reply::Delta { stepped: 0, .. }
        ));
    }

    #[test]
    fn malformed_replies_are_refused_with_a_reason() {
        let w = Reply::Ready.to_wire();
        let extra = Wire {
            header: w.header.clone(),
            data: vec![1.0],
        };
        assert!(Reply::from_wire(&extra)
            .unwrap_err()
            .contains("unexpected 1 numbers"));
        let mut core = LiveCore::with_baseline(&Params::default()).unwrap();
        core.advance(100, || false);
        let d = Reply::Delta {
            gen: 1,
            pending: 0,
            paused: false,
            memory_bytes: 0.0,
            stepped: 100,
            delta: core.drain(),
        }
        .to_wire();
        let cut = Wire {
            header: d.header,
            data: d.data[..d.data.len() - 2].to_vec(),
        };
        assert!(Reply::from_wire(&cut).unwrap_err().contains("do not match"));
        let junk = Wire {
            header: "[1,2".into(),
            data: vec![],
        };
        assert!(Reply::from_wire(&junk)
            .unwrap_err()
            .contains("malformed reply"));
    }
}
