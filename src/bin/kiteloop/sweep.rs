//! `kiteloop sweep`: one or two keys over a grid, in parallel, as text, JSON or CSV, with an
//! optional SVG plot; `--shard I/N` runs a deterministic part of the grid.

use crate::args::invalid;
use crate::grid::{Grid, GridArgs, TableFormat};
use crate::plot::{best_shown, Shown};
use kiteloop::sim::numbers::fixed;
use kiteloop::sim::sweep::{self, best, Axis, Metric, SweepReport, SweepRow, SweepSpec};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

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
    #[command(flatten)]
    pub grid: GridArgs,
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
fn spec_of(a: &SweepArgs) -> Result<(SweepSpec, Grid), String> {
    let axes = a
        .vary
        .iter()
        .map(|v| Axis::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    let varies = |k: &str| {
        (axes.iter().any(|x| x.key == k)).then(|| "the sweep varies this key (--vary)".into())
    };
    let grid = a.grid.parse("sweep", varies)?;
    let spec = SweepSpec {
        axes,
        directions: grid.directions.clone(),
        models: grid.models.clone(),
    };
    spec.check().map_err(|e| e.to_string())?;
    Ok((spec, grid))
}

pub fn sweep(a: SweepArgs) -> ExitCode {
    let (spec, grid) = match spec_of(&a) {
        Ok(x) => x,
        Err(e) => return invalid(e),
    };
    let shard = grid.shard;
    let points = match spec.points(&grid.base) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let points: Vec<_> = points
        .into_iter()
        .filter(|p| shard.is_none_or(|s| s.holds(p.index)))
        .collect();
    let keys = spec.keys();
    let rows = grid.run("sweep", &points, &keys);
    let report = SweepReport {
        spec,
        shard,
        changed: grid.changed(&keys),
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
    match a.grid.format {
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
    t + &per_run_kind(r, |dir, model, of| {
        best(of, Metric::Mean).map(|b| {
            format!(
                "highest mean traction, {dir}-loops, {model}: {:.4} kN at {}\n{}",
                b.mean_traction_n / 1e3,
                values_text(b),
                edge_text(&r.spec.axes, b)
            )
        })
    })
}

/// `line` of the rows of each direction and model, in the spec's order, joined.
fn per_run_kind<'a>(
    r: &'a SweepReport,
    line: impl Fn(&str, &str, &mut dyn Iterator<Item = &'a SweepRow>) -> Option<String>,
) -> String {
    let mut t = String::new();
    for model in &r.spec.models {
        for dir in &r.spec.directions {
            let (d, m) = (dir.as_str(), model.as_str());
            let mut of = r.rows.iter().filter(|x| x.model == m && x.direction == d);
            t += &line(d, m, &mut of).unwrap_or_default();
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
    per_run_kind(r, |dir, model, of| {
        best_shown(of, Shown::Forward).map(|b| {
            format!(
                "most forward pull, {dir}-loops, {model}: {:.4} kN (sideways {:.4} kN) at {}\n",
                b.forward_mean_n / 1e3,
                b.side_mean_n / 1e3,
                values_text(b)
            )
        })
    })
}

/// "ok", or why the row's numbers do not count (its crash, too few loops, off the figure).
fn status(row: &SweepRow) -> String {
    use kiteloop::sim::sweep_row::Standing;
    match row.standing(1) {
        Standing::Crashed => row.crash_reason.clone().unwrap_or_else(|| "crashed".into()),
        Standing::NoLoop => {
            "no loop averaged (the kite never passed the figure's centre after the discarded start)"
                .into()
        }
        Standing::FewLoops => "too few loops averaged (make the run longer)".into(),
        Standing::Mistracked => format!(
            "off the figure (tracking RMS {} m, above {} m)",
            row.tracking_rms_m.map_or("?".into(), |x| fixed(x, 2)),
            fixed(row.tracking_limit_m, 1)
        ),
        Standing::Flew => "ok".into(),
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
