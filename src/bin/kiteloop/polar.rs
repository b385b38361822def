//! `kiteloop polar`: the pull at the ship at every true wind angle, both directions, in
//! parallel, as text, JSON or CSV, with an optional SVG polar diagram; `--best` tries each
//! placement of the figure at every angle and keeps the one that pulls the ship forward most.

use crate::cli::{build_params, invalid, with_progress};
use crate::sweep::TableFormat;
use kiteloop::sim::keys;
use kiteloop::sim::polar::{
    self, forward_angles, PolarReport, PolarRow, PolarSpec, PolarStatus, ANGLE_KEY,
};
use kiteloop::sim::sweep::{self, parse_directions, parse_models, Shard};
use kiteloop::sim::Params;
use std::path::PathBuf;
use std::process::ExitCode;

/// `kiteloop polar`'s arguments.
#[derive(clap::Args)]
pub struct PolarArgs {
    /// True wind angles δ to the course, LO:HI:N in degrees (N evenly spaced values, both
    /// ends included; 0 is full downwind, allowed −180 to 180).
    #[arg(
        long = "wind-angles",
        value_name = "LO:HI:N",
        required = true,
        allow_hyphen_values = true
    )]
    pub wind_angles: String,
    /// Try N placements of a real-valued key at each angle, KEY=LO:HI:N, and keep the one
    /// with the most forward pull (e.g. path.offset_azimuth_deg=-60:60:13).
    #[arg(long, value_name = "KEY=LO:HI:N", allow_hyphen_values = true)]
    pub best: Option<String>,
    /// Directions flown at each angle.
    #[arg(long, value_name = "LIST", default_value = "down,up")]
    pub directions: String,
    /// Models flown at each angle.
    #[arg(long, value_name = "LIST", default_value = "seed")]
    pub models: String,
    /// JSON config file for the base parameters.
    #[arg(long, value_name = "FILE.json")]
    pub config: Option<PathBuf>,
    /// Override a base parameter (repeatable); not wind.angle_deg, the --best key,
    /// path.direction or model.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output format of the rows on stdout.
    #[arg(long, value_enum, default_value = "text")]
    pub format: TableFormat,
    /// Threads (default: every core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run only shard I of N of the polar's rows (all placements of a row together).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Draw the polar diagram as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

type Parsed = (PolarSpec, Params, Option<Shard>, usize);

/// Parse and check everything; the error names the argument.
fn spec_of(a: &PolarArgs) -> Result<Parsed, String> {
    let e = |x: sweep::SweepError| x.to_string();
    let spec = PolarSpec {
        angles: PolarSpec::parse_angles(&a.wind_angles).map_err(e)?,
        best: a
            .best
            .as_deref()
            .map(PolarSpec::parse_best)
            .transpose()
            .map_err(e)?,
        directions: parse_directions(&a.directions).map_err(e)?,
        models: parse_models(&a.models).map_err(e)?,
    };
    spec.check().map_err(e)?;
    for kv in &a.set {
        let k = kv.split_once('=').map_or(kv.as_str(), |(k, _)| k).trim();
        if k == ANGLE_KEY {
            return Err(format!("--set {k}: the polar varies it (--wind-angles)"));
        }
        if spec.best.as_ref().is_some_and(|b| b.key == k) {
            return Err(format!("--set {k}: --best varies this key"));
        }
        if k == "path.direction" || k == "model" {
            return Err(format!(
                "--set {k}: a polar flies --directions and --models itself"
            ));
        }
    }
    let base = build_params(a.config.as_ref(), &a.set)?;
    let shard = a
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(e)?;
    let threads = match a.threads {
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        Some(n) if (1..=1024).contains(&n) => n,
        Some(n) => return Err(format!("--threads {n}: allowed 1 to 1024")),
    };
    Ok((spec, base, shard, threads))
}

pub fn polar(a: PolarArgs) -> ExitCode {
    let (spec, base, shard, threads) = match spec_of(&a) {
        Ok(x) => x,
        Err(e) => return invalid(e),
    };
    let points = match spec.points(&base, shard) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let keys = spec.sweep().keys();
    let label = format!("polar ({} runs, {threads} threads)", points.len());
    let runs = with_progress(&label, |f| {
        sweep::run_parallel(&points, &keys, threads, |done, total| {
            f(done as f64 / total.max(1) as f64)
        })
    });
    let rows = polar::polar_rows(&spec, &runs);
    let changed = keys::non_default(&base)
        .into_iter()
        .filter(|(k, _)| !keys.iter().any(|x| x == k))
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    let report = PolarReport {
        spec,
        shard,
        changed,
        rows,
        runs,
    };
    if let Some(file) = &a.plot {
        if let Err(e) = crate::polar_plot::polar_svg(file, &report) {
            eprintln!("kiteloop: writing --plot {}: {e}", file.display());
            return ExitCode::from(1);
        }
    }
    match a.format {
        TableFormat::Json => println!("{}", serde_json::to_string_pretty(&report).expect("json")),
        TableFormat::Csv => print!("{}", polar::rows_csv(&report.rows)),
        TableFormat::Text => print!("{}", to_text(&report)),
    }
    ExitCode::SUCCESS
}

fn kn(x: Option<f64>) -> String {
    x.map_or("—".into(), |v| format!("{:.3}", v / 1e3))
}

/// The rows as an aligned table, then per direction and model the angles with forward pull.
fn to_text(r: &PolarReport) -> String {
    let best = r.spec.best.as_ref();
    let mut t = format!(
        "{:>8} {:<5} {:<13} {:>10} {:>10} {:>10} {:>10} {:>9} {:>6}  status\n",
        "δ deg",
        "dir",
        "model",
        best.map_or("placement", |b| b.key.as_str()),
        "fwd kN",
        "side kN",
        "tension kN",
        "DEL kN",
        "loops"
    );
    for row in &r.rows {
        let why = r.runs.iter().find(|x| x.index == row.run);
        let status = match (row.status, row.failed_runs) {
            (PolarStatus::Crashed, _) => format!(
                "no flight: {}",
                why.and_then(|x| x.crash_reason.as_deref())
                    .unwrap_or("crashed")
            ),
            (PolarStatus::NoLoop, _) => {
                "no flight: no loop averaged after the discarded start".into()
            }
            (PolarStatus::Flew, 0) => "ok".into(),
            (PolarStatus::Flew, n) => {
                format!("ok ({n} of {} placements did not fly)", row.placements)
            }
        };
        t += &format!(
            "{:>8} {:<5} {:<13} {:>10} {:>10} {:>10} {:>10} {:>9} {:>6}  {status}\n",
            row.wind_angle_deg,
            row.direction.as_str(),
            row.model.as_str(),
            row.placement.map_or("base".into(), |x| x.to_string()),
            kn(row.forward_mean_n),
            kn(row.side_mean_n),
            kn(row.mean_traction_n),
            kn(row.del_n),
            row.loops,
        );
    }
    for m in &r.spec.models {
        for d in &r.spec.directions {
            let of: Vec<&PolarRow> = r
                .rows
                .iter()
                .filter(|x| x.model == *m && x.direction == *d)
                .collect();
            let fwd = forward_angles(of.iter().copied());
            let no = of.iter().filter(|x| !x.flew).count();
            t += &format!(
                "{}-loops, {}: forward pull at {} of {} angles{}; no flight at {no}\n",
                d.as_str(),
                m.as_str(),
                fwd.len(),
                of.len(),
                match (fwd.first(), fwd.last()) {
                    (Some(a), Some(b)) => format!(" (δ from {a}° to {b}°)"),
                    _ => String::new(),
                }
            );
        }
    }
    t
}
