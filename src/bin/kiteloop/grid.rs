//! What `kiteloop sweep` and `kiteloop polar` share: both fly a grid of points (a sweep's
//! keys, a polar's wind angles and placements) in each direction and model on one base, in
//! parallel, optionally one shard of it. The flags for the base, the directions and models,
//! the output, the threads and the shard, their checks, and the parallel run are here once.

use crate::args::with_progress;
use kiteloop::sim::keys;
use kiteloop::sim::sweep::{self, parse_directions, parse_models, Shard, SweepPoint, SweepRow};
use kiteloop::sim::{Direction, Model, Params};
use std::collections::BTreeMap;

/// How `sweep` and `polar` print their rows.
#[derive(Clone, Copy, clap::ValueEnum, PartialEq)]
pub enum TableFormat {
    Text,
    Json,
    Csv,
}

/// The flags of a grid of runs besides what it varies.
#[derive(clap::Args)]
pub struct GridArgs {
    /// Directions flown at each point.
    #[arg(long, value_name = "LIST", default_value = "down,up")]
    pub directions: String,
    /// Models flown at each point.
    #[arg(long, value_name = "LIST", default_value = "seed")]
    pub models: String,
    #[command(flatten)]
    pub params: crate::args::ParamArgs,
    /// Output format of the rows on stdout.
    #[arg(long, value_enum, default_value = "text")]
    pub format: TableFormat,
    /// Threads (default: every core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run only shard I of N of the rows (rows I−1, I−1+N, …; a polar keeps all placements
    /// of a row together), for job-array runners.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
}

/// The checked flags: directions, models, base parameters, shard and threads.
pub struct Grid {
    pub directions: Vec<Direction>,
    pub models: Vec<Model>,
    pub base: Params,
    pub shard: Option<Shard>,
    pub threads: usize,
}

impl GridArgs {
    /// Parse and check the flags of a `command` ("sweep", "polar"); `varied` names why a
    /// `--set` of a key the command varies itself is refused (None: the key may be set).
    /// Every error names its flag.
    pub fn parse(
        &self,
        command: &str,
        varied: impl Fn(&str) -> Option<String>,
    ) -> Result<Grid, String> {
        let e = |x: sweep::SweepError| x.to_string();
        let directions = parse_directions(&self.directions).map_err(e)?;
        let models = parse_models(&self.models).map_err(e)?;
        for kv in &self.params.set {
            let k = kv.split_once('=').map_or(kv.as_str(), |(k, _)| k).trim();
            if let Some(why) = varied(k) {
                return Err(format!("--set {k}: {why}"));
            }
            if k == "path.direction" || k == "model" {
                return Err(format!(
                    "--set {k}: a {command} flies --directions and --models itself"
                ));
            }
        }
        let base = self.params.params()?;
        let shard = self
            .shard
            .as_deref()
            .map(Shard::parse)
            .transpose()
            .map_err(e)?;
        let threads = match self.threads {
            None => std::thread::available_parallelism().map_or(1, |n| n.get()),
            Some(n) if (1..=1024).contains(&n) => n,
            Some(n) => return Err(format!("--threads {n}: allowed 1 to 1024")),
        };
        Ok(Grid {
            directions,
            models,
            base,
            shard,
            threads,
        })
    }
}

impl Grid {
    /// Fly `points` on the threads, with a progress line on stderr; each row as `kiteloop
    /// run` reports its point.
    pub fn run(&self, command: &str, points: &[SweepPoint], keys: &[String]) -> Vec<SweepRow> {
        let label = format!(
            "{command} ({} runs, {} threads)",
            points.len(),
            self.threads
        );
        with_progress(&label, |f| {
            sweep::run_parallel(points, keys, self.threads, |done, total| {
                f(done as f64 / total.max(1) as f64)
            })
        })
    }

    /// The base's parameters that differ from the defaults, besides the varied `keys`.
    pub fn changed(&self, keys: &[String]) -> BTreeMap<String, String> {
        keys::non_default(&self.base)
            .into_iter()
            .filter(|(k, _)| !keys.iter().any(|x| x == k))
            .map(|(k, v)| (k.to_string(), v))
            .collect()
    }
}
