//! `kiteloop polar`: the pull at the ship at every true wind angle, both directions, in
//! parallel, as text, JSON or CSV, with an optional SVG polar diagram; `--best` tries each
//! placement of the figure at every angle and keeps the one that pulls the ship forward most.

use crate::args::invalid;
use crate::grid::{Grid, GridArgs, TableFormat};
use kiteloop::sim::numbers::fixed;
use kiteloop::sim::polar::{self, forward_angles, PolarReport, PolarRow, PolarSpec, ANGLE_KEY};
use kiteloop::sim::sweep;
use kiteloop::sim::sweep_row::{Standing, MIN_PLACEMENT_LOOPS};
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
    #[command(flatten)]
    pub grid: GridArgs,
    /// Draw the polar diagram as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// Parse and check everything; the error names the argument.
fn spec_of(a: &PolarArgs) -> Result<(PolarSpec, Grid), String> {
    let e = |x: sweep::SweepError| x.to_string();
    let angles = PolarSpec::parse_angles(&a.wind_angles).map_err(e)?;
    let best = a
        .best
        .as_deref()
        .map(PolarSpec::parse_best)
        .transpose()
        .map_err(e)?;
    let varies = |k: &str| {
        if k == ANGLE_KEY {
            Some("the polar varies it (--wind-angles)".to_string())
        } else {
            (best.as_ref().is_some_and(|b| b.key == k)).then(|| "--best varies this key".into())
        }
    };
    let grid = a.grid.parse("polar", varies)?;
    let spec = PolarSpec {
        angles,
        best,
        directions: grid.directions.clone(),
        models: grid.models.clone(),
    };
    spec.check().map_err(e)?;
    Ok((spec, grid))
}

pub fn polar(a: PolarArgs) -> ExitCode {
    let (spec, grid) = match spec_of(&a) {
        Ok(x) => x,
        Err(e) => return invalid(e),
    };
    let points = match spec.points(&grid.base, grid.shard) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let keys = spec.sweep().keys();
    let runs = grid.run("polar", &points, &keys);
    let rows = polar::polar_rows(&spec, &runs);
    let common = polar::common_placements(&spec, &runs);
    let report = PolarReport {
        spec,
        shard: grid.shard,
        changed: grid.changed(&keys),
        rows,
        common,
        runs,
    };
    if let Some(file) = &a.plot {
        if let Err(e) = crate::polar_plot::polar_svg(file, &report) {
            eprintln!("kiteloop: writing --plot {}: {e}", file.display());
            return ExitCode::from(1);
        }
    }
    match a.grid.format {
        TableFormat::Json => println!("{}", serde_json::to_string_pretty(&report).expect("json")),
        TableFormat::Csv => print!("{}", polar::rows_csv(&report.rows)),
        TableFormat::Text => print!("{}", to_text(&report)),
    }
    ExitCode::SUCCESS
}

fn kn(x: Option<f64>) -> String {
    x.map_or("—".into(), |v| fixed(v / 1e3, 3))
}

/// The rows as an aligned table, then per direction and model the angles with forward pull.
fn to_text(r: &PolarReport) -> String {
    let best = r.spec.best.as_ref();
    let mut t = format!(
        "{:>8} {:<5} {:<13} {:>10} {:>10} {:>10} {:>10} {:>9} {:>6} {:>8}  status\n",
        "δ deg",
        "dir",
        "model",
        best.map_or("placement", |b| b.key.as_str()),
        "fwd kN",
        "side kN",
        "tension kN",
        "DEL kN",
        "loops",
        "track m"
    );
    for row in &r.rows {
        let why = r.runs.iter().find(|x| x.index == row.run);
        let status = match (row.status, row.failed_runs) {
            (Standing::Crashed, _) => format!(
                "no flight: {}",
                why.and_then(|x| x.crash_reason.as_deref())
                    .unwrap_or("crashed")
            ),
            (Standing::NoLoop, _) => "no flight: no loop averaged after the discarded start".into(),
            (Standing::FewLoops, _) => {
                format!("no flight: fewer than {MIN_PLACEMENT_LOOPS} loops averaged (make the run longer)")
            }
            (Standing::Mistracked, _) => format!(
                "no flight: the kite flew off the figure (tracking RMS above {} m)",
                why.map_or("?".into(), |x| fixed(x.tracking_limit_m, 1))
            ),
            (Standing::Flew, 0) => "ok".into(),
            (Standing::Flew, n) => {
                format!("ok ({n} of {} placements did not fly)", row.placements)
            }
        };
        t += &format!(
            "{:>8} {:<5} {:<13} {:>10} {:>10} {:>10} {:>10} {:>9} {:>6} {:>8}  {status}\n",
            row.wind_angle_deg,
            row.direction.as_str(),
            row.model.as_str(),
            row.placement.map_or("base".into(), |x| x.to_string()),
            kn(row.forward_mean_n),
            kn(row.side_mean_n),
            kn(row.mean_traction_n),
            kn(row.del_n),
            row.loops,
            row.tracking_rms_m.map_or("—".into(), |x| fixed(x, 2)),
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
    t + &common_text(r)
}

/// Down − up at each angle at a common placement (both directions flown at the same one).
fn common_text(r: &PolarReport) -> String {
    if r.common.is_empty() {
        return String::new();
    }
    let mut t = format!(
        "\ndown against up at a common placement:\n{:>8} {:<13} {:>10} {:>10} {:>10} {:>11}\n",
        "δ deg", "model", "placement", "down kN", "up kN", "down−up kN"
    );
    for c in &r.common {
        t += &format!(
            "{:>8} {:<13} {:>10} {:>10} {:>10} {:>11}\n",
            c.wind_angle_deg,
            c.model.as_str(),
            match (c.flew, c.placement) {
                (false, _) => "none".into(),
                (true, p) => p.map_or("base".into(), |x| x.to_string()),
            },
            kn(c.down_forward_mean_n),
            kn(c.up_forward_mean_n),
            c.down_minus_up_n()
                .map_or("—".into(), |x| format!("{:+.3}", x / 1e3)),
        );
    }
    t
}
