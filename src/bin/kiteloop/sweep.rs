//! `kiteloop sweep`: one or two keys over a grid, in parallel, as text, JSON or CSV, with an
//! optional SVG plot; `--shard I/N` runs a deterministic part of the grid.

use crate::cli::{build_params, invalid, with_progress};
use crate::plot::{best_shown, Shown};
use kiteloop::sim::keys;
use kiteloop::sim::sweep::{
    self, best, parse_directions, parse_models, Axis, Metric, Shard, SweepReport, SweepRow,
    SweepSpec,
};
use kiteloop::sim::Params;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// How `sweep` prints its rows.
#[derive(Clone, Copy, clap::ValueEnum, PartialEq)]
pub enum TableFormat {
    Text,
    Json,
    Csv,
}

/// What the heat map of a two-key sweep colours.
#[derive(Clone, Copy, clap::ValueEnum, PartialEq)]
pub enum MetricArg {
    /// The mean traction.
    Mean,
    Amplitude,
    Del,
    /// The mean forward pull on the ship (T sinΘ cosΦ).
    Forward,
}

impl From<MetricArg> for Shown {
    fn from(m: MetricArg) -> Self {
        match m {
            MetricArg::Mean => Shown::Core(Metric::Mean),
            MetricArg::Amplitude => Shown::Core(Metric::Amplitude),
            MetricArg::Del => Shown::Core(Metric::Del),
            MetricArg::Forward => Shown::Forward,
        }
    }
}

/// `kiteloop sweep`'s arguments.
#[derive(clap::Args)]
pub struct SweepArgs {
    /// A key to vary, KEY=LO:HI:N (N evenly spaced values, LO and HI included); give it
    /// twice for a grid. Real-valued keys only (see `kiteloop params`).
    #[arg(long = "vary", value_name = "KEY=LO:HI:N", required = true)]
    pub vary: Vec<String>,
    /// Directions flown at each point.
    #[arg(long, value_name = "LIST", default_value = "down,up")]
    pub directions: String,
    /// Models flown at each point.
    #[arg(long, value_name = "LIST", default_value = "seed")]
    pub models: String,
    /// JSON config file for the base parameters.
    #[arg(long, value_name = "FILE.json")]
    pub config: Option<PathBuf>,
    /// Override a base parameter (repeatable); not a varied key, path.direction or model.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output format of the rows on stdout.
    #[arg(long, value_enum, default_value = "text")]
    pub format: TableFormat,
    /// Threads (default: every core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run only shard I of N (rows I−1, I−1+N, …), for job-array runners.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Also write the rows as sweep.csv and sweep.json (sweep-I-of-N.* for a shard) here.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Draw the result as SVG: lines against the key, or a heat map for two keys.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// The heat map's metric (two keys).
    #[arg(long, value_enum, default_value = "mean")]
    pub metric: MetricArg,
}

/// Parse and check everything; the error names the argument.
fn spec_of(a: &SweepArgs) -> Result<(SweepSpec, Params, Option<Shard>, usize), String> {
    let axes = a
        .vary
        .iter()
        .map(|v| Axis::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    let spec = SweepSpec {
        axes,
        directions: parse_directions(&a.directions).map_err(|e| e.to_string())?,
        models: parse_models(&a.models).map_err(|e| e.to_string())?,
    };
    spec.check().map_err(|e| e.to_string())?;
    for kv in &a.set {
        let k = kv.split_once('=').map_or(kv.as_str(), |(k, _)| k).trim();
        if spec.axes.iter().any(|x| x.key == k) {
            return Err(format!("--set {k}: the sweep varies this key (--vary)"));
        }
        if k == "path.direction" || k == "model" {
            return Err(format!(
                "--set {k}: a sweep flies --directions and --models itself"
            ));
        }
    }
    let base = build_params(a.config.as_ref(), &a.set)?;
    let shard = a
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(|e| e.to_string())?;
    let threads = match a.threads {
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        Some(n) if (1..=1024).contains(&n) => n,
        Some(n) => return Err(format!("--threads {n}: allowed 1 to 1024")),
    };
    Ok((spec, base, shard, threads))
}

pub fn sweep(a: SweepArgs) -> ExitCode {
    let (spec, base, shard, threads) = match spec_of(&a) {
        Ok(x) => x,
        Err(e) => return invalid(e),
    };
    let points = match spec.points(&base) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let points: Vec<_> = points
        .into_iter()
        .filter(|p| shard.is_none_or(|s| s.holds(p.index)))
        .collect();
    let keys = spec.keys();
    let label = format!("sweep ({} runs, {threads} threads)", points.len());
    let rows = with_progress(&label, |f| {
        sweep::run_parallel(&points, &keys, threads, |done, total| {
            f(done as f64 / total.max(1) as f64)
        })
    });
    let changed = keys::non_default(&base)
        .into_iter()
        .filter(|(k, _)| !keys.iter().any(|x| x == k))
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    let report = SweepReport {
        spec,
        shard,
        changed,
        rows,
    };
    if let Some(dir) = &a.out {
        if let Err(e) = write_out(dir, &report) {
            eprintln!("kiteloop: writing --out {}: {e}", dir.display());
            return ExitCode::from(1);
        }
    }
    if let Some(file) = &a.plot {
        if let Err(e) = crate::plot::sweep_svg(file, &report, a.metric.into()) {
            eprintln!("kiteloop: writing --plot {}: {e}", file.display());
            return ExitCode::from(1);
        }
    }
    match a.format {
        TableFormat::Json => println!("{}", serde_json::to_string_pretty(&report).expect("json")),
        TableFormat::Csv => print!("{}", sweep::rows_csv(&keys, &report.rows)),
        TableFormat::Text => {
            print!("{}", to_text(&report));
            if a.metric == MetricArg::Forward {
                print!("{}", forward_text(&report));
            }
        }
    }
    ExitCode::SUCCESS
}

fn write_out(dir: &Path, r: &SweepReport) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let stem = r.shard.map_or("sweep".to_string(), |s| {
        format!("sweep-{}-of-{}", s.index, s.count)
    });
    std::fs::write(
        dir.join(format!("{stem}.csv")),
        sweep::rows_csv(&r.spec.keys(), &r.rows),
    )?;
    std::fs::write(
        dir.join(format!("{stem}.json")),
        serde_json::to_string_pretty(r).expect("json"),
    )
}

/// The rows as an aligned table, then the best point per direction and model.
pub fn to_text(r: &SweepReport) -> String {
    let keys = r.spec.keys();
    let mut t = String::new();
    for k in &keys {
        t += &format!("{k:>28} ");
    }
    t += &format!(
        "{:<5} {:<13} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8} {:>6}  status\n",
        "dir", "model", "mean kN", "max kN", "min kN", "ampl %", "DEL kN", "period s", "loops"
    );
    for row in &r.rows {
        for k in &keys {
            t += &format!("{:>28} ", row.values[k]);
        }
        t += &format!(
            "{:<5} {:<13} {:>9.4} {:>9.4} {:>9.4} {:>8.2} {:>8.4} {:>8.3} {:>6}  {}\n",
            row.direction,
            row.model,
            row.mean_traction_n / 1e3,
            row.max_traction_n / 1e3,
            row.min_traction_n / 1e3,
            row.amplitude_pct,
            row.del_n / 1e3,
            row.period_s,
            row.loops,
            status(row)
        );
    }
    let crashed = r.rows.iter().filter(|x| x.crashed).count();
    let no_loop = r.rows.iter().filter(|x| !x.crashed && x.loops == 0).count();
    t += &format!(
        "{} rows: {crashed} crashed or invalid, {no_loop} without a loop\n",
        r.rows.len()
    );
    for model in &r.spec.models {
        for dir in &r.spec.directions {
            let of = r
                .rows
                .iter()
                .filter(|x| x.model == model.as_str() && x.direction == dir.as_str());
            if let Some(b) = best(of, Metric::Mean) {
                t += &format!(
                    "highest mean traction, {}-loops, {}: {:.4} kN at {}\n",
                    dir.as_str(),
                    model.as_str(),
                    b.mean_traction_n / 1e3,
                    values_text(b)
                );
                t += &edge_text(&r.spec.axes, b);
            }
        }
    }
    t
}

/// A line saying that the best point lies on the edge of the range swept, if it does.
fn edge_text(axes: &[Axis], best: &SweepRow) -> String {
    let edges = sweep::edges(axes, best);
    if edges.is_empty() {
        return String::new();
    }
    let at: Vec<String> = edges
        .iter()
        .map(|e| {
            let end = match e.end {
                sweep::End::Highest => "highest",
                sweep::End::Lowest => "lowest",
            };
            format!("the {end} {} tried ({})", e.key, e.value)
        })
        .collect();
    format!(
        "  on the edge of the range swept: {}; widen the range to see whether the mean traction keeps growing\n",
        at.join(" and ")
    )
}

/// Per direction and model, the point with the most forward pull on the ship.
fn forward_text(r: &SweepReport) -> String {
    let mut t = String::new();
    for model in &r.spec.models {
        for dir in &r.spec.directions {
            let of = r
                .rows
                .iter()
                .filter(|x| x.model == model.as_str() && x.direction == dir.as_str());
            if let Some(b) = best_shown(of, Shown::Forward) {
                t += &format!(
                    "most forward pull, {}-loops, {}: {:.4} kN (sideways {:.4} kN) at {}\n",
                    dir.as_str(),
                    model.as_str(),
                    b.forward_mean_n / 1e3,
                    b.side_mean_n / 1e3,
                    values_text(b)
                );
            }
        }
    }
    t
}

/// "ok", "no loop averaged" or why it crashed.
fn status(row: &SweepRow) -> &str {
    match (&row.crash_reason, row.loops) {
        (Some(r), _) => r,
        (None, 0) => {
            "no loop averaged (the kite never passed the figure's centre after the discarded start)"
        }
        (None, _) => "ok",
    }
}

/// `key = value, key = value` of a row.
pub fn values_text(row: &SweepRow) -> String {
    row.values
        .iter()
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}
