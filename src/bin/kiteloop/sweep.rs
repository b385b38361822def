//! `kiteloop sweep`: one or two keys over a grid, in parallel, as text, JSON or CSV, with an
//! optional SVG plot; `--shard I/N` runs a deterministic part of the grid.

use crate::args::invalid;
use crate::grid::{Grid, GridArgs, TableFormat};
use crate::plot::{best_shown, Shown};
use kiteloop::sim::numbers::fixed;
use kiteloop::sim::sweep::{self, best, Axis, Metric, SweepReport, SweepRow, SweepSpec};
use kiteloop::sim::sweep_seeds::{self, Seeds, SEED_KEY};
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
    /// Fly every point once per seed of the turbulence, A:B (both included) or one seed:
    /// the seed is a varied column (`wind.seed`) of the rows, and the text output adds each
    /// point's mean over the seeds with its spread. Meaningful with a turbulence intensity
    /// above 0 (`--set wind.turbulence_intensity=0.1` or `--vary` it).
    #[arg(long, value_name = "A:B")]
    pub seeds: Option<String>,
}

/// Parse and check everything; the error names the argument.
fn spec_of(a: &SweepArgs) -> Result<(SweepSpec, Grid, Option<Seeds>), String> {
    let axes = a
        .vary
        .iter()
        .map(|v| Axis::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    let seeds = a
        .seeds
        .as_deref()
        .map(Seeds::parse)
        .transpose()
        .map_err(|e| e.to_string())?;
    let varies = |k: &str| {
        if axes.iter().any(|x| x.key == k) {
            Some("the sweep varies this key (--vary)".into())
        } else {
            (seeds.is_some() && k == SEED_KEY).then(|| "the sweep varies this key (--seeds)".into())
        }
    };
    let grid = a.grid.parse("sweep", varies)?;
    let spec = SweepSpec {
        axes,
        directions: grid.directions.clone(),
        models: grid.models.clone(),
    };
    spec.check().map_err(|e| e.to_string())?;
    Ok((spec, grid, seeds))
}

pub fn sweep(a: SweepArgs) -> ExitCode {
    let (spec, grid, seeds) = match spec_of(&a) {
        Ok(x) => x,
        Err(e) => return invalid(e),
    };
    let shard = grid.shard;
    let points = match spec.points(&grid.base) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let points = match seeds {
        Some(s) => s.expand(points),
        None => points,
    };
    let points: Vec<_> = points
        .into_iter()
        .filter(|p| shard.is_none_or(|s| s.holds(p.index)))
        .collect();
    let mut keys = spec.keys();
    if seeds.is_some() {
        keys.push(SEED_KEY.into());
    }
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
            if seeds.is_some() {
                print!("{}", seeds_text(&report));
            }
            if a.metric == MetricArg::Forward {
                print!("{}", forward_text(&report));
            }
        }
    }
    ExitCode::SUCCESS
}

/// The varied keys of a report's rows: the spec's, then the seed if the rows carry it.
fn row_keys(r: &SweepReport) -> Vec<String> {
    let mut keys = r.spec.keys();
    if r.rows
        .first()
        .is_some_and(|x| x.values.contains_key(SEED_KEY))
    {
        keys.push(SEED_KEY.into());
    }
    keys
}

/// Per grid point, direction and model: the mean over the seeds with its spread.
pub fn seeds_text(r: &SweepReport) -> String {
    let mut t =
        String::from("over the seeds (mean ± s.d.; standard error of the mean = s.d./√n):\n");
    for s in sweep_seeds::summarise(&r.rows, &r.spec.keys()) {
        let at = s
            .values
            .iter()
            .map(|(k, v)| format!("{k} = {}", shown(*v)))
            .collect::<Vec<_>>()
            .join(", ");
        let (m, a, d) = (s.mean_traction_n, s.amplitude_pct, s.del_n);
        let flew = s.seeds - s.failed;
        if flew == 0 {
            t += &format!(
                "  {at}, {}-loops, {}: no seed flew a loop ({} crashed or without a loop)\n",
                s.direction, s.model, s.failed
            );
            continue;
        }
        t += &format!(
            "  {at}, {}-loops, {}: mean {:.4} ± {:.4} kN (s.e. {:.4}), swing {:.2} ± {:.2} %, DEL {:.4} ± {:.4} kN over {flew} seeds; {} of {} crashed or without a loop\n",
            s.direction,
            s.model,
            m.mean / 1e3,
            m.sd / 1e3,
            m.se / 1e3,
            a.mean,
            a.sd,
            d.mean / 1e3,
            d.sd / 1e3,
            s.failed,
            s.seeds
        );
    }
    t
}

fn write_out(dir: &Path, r: &SweepReport) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let stem = r.shard.map_or("sweep".to_string(), |s| {
        format!("sweep-{}-of-{}", s.index, s.count)
    });
    std::fs::write(
        dir.join(format!("{stem}.csv")),
        sweep::rows_csv(&row_keys(r), &r.rows),
    )?;
    std::fs::write(
        dir.join(format!("{stem}.json")),
        serde_json::to_string_pretty(r).expect("json"),
    )
}

/// The rows as an aligned table, then the best point per direction and model.
pub fn to_text(r: &SweepReport) -> String {
    let keys = row_keys(r);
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
            t += &format!("{:>28} ", shown(row.values[k]));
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
            format!("the {end} {} tried ({})", e.key, shown(e.value))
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
        .map(|(k, v)| format!("{k} = {}", shown(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A grid value as the text output shows it: rounded to 12 significant digits, so that the
/// evenly spaced `0.15000000000000002` of `--vary KEY=0:0.3:7` reads `0.15`. Display only:
/// the runs, the JSON and the CSV keep the exact value. Whole numbers (a seed) show whole.
pub fn shown(v: f64) -> String {
    if !v.is_finite() || v.fract() == 0.0 {
        return v.to_string();
    }
    format!("{v:.11e}")
        .parse::<f64>()
        .map_or_else(|_| v.to_string(), |r| r.to_string())
}

#[cfg(test)]
mod shown_tests {
    use super::shown;

    #[test]
    fn grid_values_read_as_typed() {
        assert_eq!(shown(0.15000000000000002), "0.15");
        assert_eq!(shown(0.049999999999999996), "0.05");
        assert_eq!(shown(0.24999999999999997), "0.25");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(40.0), "40");
        assert_eq!(shown(-1.5), "-1.5");
        assert_eq!(shown(1e-9), "0.000000001");
        assert_eq!(shown(1.0 / 3.0), "0.333333333333");
        assert_eq!(shown(123_456_789_012_345.0), "123456789012345");
    }
}
