//! `kiteloop matrix`: the IMO force matrix (wind speed × angle off the bow, kN at the ship's
//! reference speed), each cell flown in both directions, optionally one shard, and the
//! merge of shards; with `--wind-matrix`, f_eff·P_eff and the fuel saved per year.

use crate::args::{invalid, with_progress};
use crate::grid::TableFormat;
use kiteloop::sim::matrix::{self, effective_power, MatrixReport, MatrixSpec, WindMatrix};
use kiteloop::sim::ship::KNOT_M_S;
use kiteloop::sim::sweep::{self, parse_directions, Shard};
use std::path::PathBuf;
use std::process::ExitCode;

/// `kiteloop matrix`'s arguments.
#[derive(clap::Args)]
pub struct MatrixArgs {
    /// True wind speeds (rows), LO:HI:N in m/s at wind.ref_height_m.
    #[arg(long, value_name = "LO:HI:N", default_value = "4:16:7")]
    pub speeds: String,
    /// True wind angles off the bow (columns), LO:HI:N in degrees, 0 on the bow.
    #[arg(long, value_name = "LO:HI:N", default_value = "0:180:13")]
    pub angles: String,
    /// Try N placements of a real-valued key in each cell, KEY=LO:HI:N; keep the best.
    #[arg(long, value_name = "KEY=LO:HI:N", allow_hyphen_values = true)]
    pub best: Option<String>,
    /// The ship's reference speed V_ref, kn (default: the preset's ship.speed_m_s).
    #[arg(long = "ship-speed-kn", value_name = "KN")]
    pub ship_speed_kn: Option<f64>,
    /// A wind probability matrix (CSV, docs/MODEL.md): prints f_eff·P_eff and fuel per year.
    #[arg(long = "wind-matrix", value_name = "W.csv")]
    pub wind_matrix: Option<PathBuf>,
    /// Hours at sea per year for the fuel saved per year.
    #[arg(long = "hours-per-year", value_name = "H", default_value_t = 8760.0)]
    pub hours_per_year: f64,
    /// Directions flown in each cell.
    #[arg(long, value_name = "LIST", default_value = "down,up")]
    pub directions: String,
    #[command(flatten)]
    pub params: crate::args::ParamArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: TableFormat,
    /// Threads (default: every core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run only shard I of N of the cells (cells I−1, I−1+N, …; all runs of a cell together).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Merge shard files (JSON of `--format json --shard`) instead of flying.
    #[arg(long, value_name = "FILE.json", num_args = 1..)]
    pub merge: Vec<PathBuf>,
}

fn e(x: impl std::fmt::Display) -> String {
    x.to_string()
}

fn spec_of(a: &MatrixArgs, base: &kiteloop::sim::Params) -> Result<MatrixSpec, String> {
    let spec = MatrixSpec {
        speeds: MatrixSpec::parse_speeds(&a.speeds).map_err(e)?,
        angles: MatrixSpec::parse_angles(&a.angles).map_err(e)?,
        best: a
            .best
            .as_deref()
            .map(MatrixSpec::parse_best)
            .transpose()
            .map_err(e)?,
        directions: parse_directions(&a.directions).map_err(e)?,
        ship_speed_m_s: a
            .ship_speed_kn
            .map_or(base.ship.speed_m_s, |k| k * KNOT_M_S),
    };
    spec.check().map_err(e)?;
    Ok(spec)
}

fn wind_of(a: &MatrixArgs, spec: &MatrixSpec) -> Result<Option<WindMatrix>, String> {
    let Some(f) = &a.wind_matrix else {
        return Ok(None);
    };
    let text =
        std::fs::read_to_string(f).map_err(|x| format!("--wind-matrix {}: {x}", f.display()))?;
    let w =
        WindMatrix::parse_csv(&text).map_err(|x| format!("--wind-matrix {}: {x}", f.display()))?;
    w.check_grid(spec)
        .map_err(|x| format!("--wind-matrix {}: {x}", f.display()))?;
    Ok(Some(w))
}

pub fn matrix(a: MatrixArgs) -> ExitCode {
    let base = match a.params.params() {
        Ok(p) => p,
        Err(x) => return invalid(x),
    };
    let mut report = if a.merge.is_empty() {
        match fly(&a, &base) {
            Ok(r) => r,
            Err(x) => return invalid(x),
        }
    } else {
        match merged(&a.merge) {
            Ok(r) => r,
            Err(x) => return invalid(x),
        }
    };
    match wind_of(&a, &report.spec) {
        Ok(Some(w)) if report.shard.is_none() => {
            report.effective = Some(effective_power(
                &report.cells,
                &w,
                &base.ship,
                report.spec.ship_speed_m_s,
                a.hours_per_year,
            ))
        }
        Ok(Some(_)) => return invalid("--wind-matrix: needs every cell; merge the shards first"),
        Ok(None) => {}
        Err(x) => return invalid(x),
    }
    match a.format {
        TableFormat::Json => print!("{}", report.to_json()),
        TableFormat::Csv => print!("{}", matrix::force_csv(&report.spec, &report.cells)),
        TableFormat::Text => print!("{}", to_text(&report)),
    }
    ExitCode::SUCCESS
}

fn fly(a: &MatrixArgs, base: &kiteloop::sim::Params) -> Result<MatrixReport, String> {
    let spec = spec_of(a, base)?;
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
    let points = spec.points(base, shard).map_err(e)?;
    let keys = spec.keys();
    let label = format!("matrix ({} runs, {threads} threads)", points.len());
    let runs = with_progress(&label, |f| {
        sweep::run_parallel(
            &points,
            &keys,
            threads,
            |d, t| f(d as f64 / t.max(1) as f64),
        )
    });
    Ok(MatrixReport::of_runs(spec, base, shard, runs))
}

fn merged(files: &[PathBuf]) -> Result<MatrixReport, String> {
    let parts = files
        .iter()
        .map(|f| {
            let text =
                std::fs::read_to_string(f).map_err(|x| format!("--merge {}: {x}", f.display()))?;
            serde_json::from_str::<MatrixReport>(&text)
                .map_err(|x| format!("--merge {}: not a matrix report: {x}", f.display()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    matrix::merge(&parts).map_err(e)
}

fn to_text(r: &MatrixReport) -> String {
    let mut t = format!(
        "force matrix F_ij, kN, at V_ref = {:.2} kn (rows: true wind speed m/s; columns: angle off the bow, deg; — no flight)\n",
        r.spec.ship_speed_m_s / KNOT_M_S
    );
    for line in matrix::force_csv(&r.spec, &r.cells).lines() {
        let cells: Vec<String> = line
            .split(',')
            .map(|c| match c.parse::<f64>() {
                Ok(x) if !line.starts_with("wind") => format!("{x:>7.1}"),
                _ if c == "no-flight" => format!("{:>7}", "—"),
                _ => format!("{:>7}", if c == "wind_speed_m_s" { "w\\θ" } else { c }),
            })
            .collect();
        t += &cells.join(" ");
        t += "\n";
    }
    let unflown = r.cells.iter().filter(|c| !c.flew).count();
    t += &format!(
        "{} cells, {unflown} without flight; {} runs\n",
        r.cells.len(),
        r.runs.len()
    );
    if let Some(x) = &r.effective {
        t += &format!(
            "over the wind matrix: Σ F·W = {:.2} kN; f_eff·P_eff = {:.1} kW (P_ij = 0: a passive kite); fuel saved {:.1} t per {} h at sea; no flight in {:.1} % of the wind\n",
            x.mean_force_kn, x.feff_peff_kw, x.fuel_saved_t_per_year, x.hours_per_year, 100.0 * x.unflown_probability
        );
    }
    t
}
