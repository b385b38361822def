//! The subcommands and their shared plumbing (arguments, parameters, progress).

use clap::{Parser, Subcommand, ValueEnum};
use kiteloop::sim::keys::{self, specs};
use kiteloop::sim::report::{self, RunReport};
use kiteloop::sim::sweep_seeds::{Seeds, Spread};
use kiteloop::sim::{compare, study};
use kiteloop::sim::{Params, Simulation};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use crate::args::{apply_sets, build_params, invalid, with_progress, Progress};

#[derive(Parser)]
#[command(name = "kiteloop", version, about = "Traction-kite figure-eight simulator (headless)", long_about = None)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Clone, Copy, ValueEnum, PartialEq)]
enum Format {
    Text,
    Json,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run one simulation and print the phase-averaged traction statistics.
    Run {
        /// Start from a preset (paper, dadd, beluga, michael-a, skysails-320); --config and
        /// --set apply on top.
        #[arg(long, value_name = "NAME")]
        preset: Option<String>,
        /// JSON config file (nested groups or dotted keys; see `kiteloop params`).
        #[arg(long, value_name = "FILE.json")]
        config: Option<PathBuf>,
        /// Override one parameter, e.g. --set path.direction=up (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Output format.
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// Write every step's outputs to this CSV file.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Write the phase-averaged curve to this CSV file.
        #[arg(long = "phase-csv", value_name = "FILE")]
        phase_csv: Option<PathBuf>,
    },
    /// Fly the same parameters as down-loops and as up-loops and say which pulls more.
    Compare {
        /// Start from a preset (paper, dadd, beluga, michael-a, skysails-320); --config and
        /// --set apply on top.
        #[arg(long, value_name = "NAME")]
        preset: Option<String>,
        /// JSON config file (nested groups or dotted keys; see `kiteloop params`); it
        /// must not set path.direction.
        #[arg(long, value_name = "FILE.json")]
        config: Option<PathBuf>,
        /// Override one parameter (repeatable); not path.direction.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Output format.
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// Compare once per seed of the turbulence, A:B (both directions in the same seeded
        /// gusts), then the difference's mean over the seeds with its standard error (pairs
        /// with a crash left out, and named) and how many seeds of this run length the mean
        /// needs to exceed twice its standard error.
        #[arg(long, value_name = "A:B")]
        seeds: Option<String>,
    },
    /// Vary one or two keys over a grid and tabulate each point's traction and fatigue.
    Sweep(crate::sweep::SweepArgs),
    /// Check the model against outside evidence: `acado` replays ACADO's power-kite orbit.
    Validate(crate::validate::ValidateArgs),
    /// Fly a schedule of controls (r̈₀, Ψ̇, Ċ_L) open loop on the model with a winch.
    Fly(crate::validate::FlyArgs),
    /// The pull at the ship at every true wind angle (a force polar), both directions.
    Polar(crate::polar::PolarArgs),
    /// The IMO force matrix: the kite's forward pull over wind speed × angle off the bow.
    Matrix(crate::matrix::MatrixArgs),
    /// One wind and one ship: fuel saved at the ship's speed, or speed gained at its power.
    Ship(crate::ship::ShipArgs),
    /// List every parameter key with its default, unit and allowed range.
    Params {
        /// Output format.
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
    },
    /// Reproduce a study of the paper.
    Study {
        /// Which study: `paper` (Table 4: 4 cases × 2 models), `readings` (the four
        /// seed-model means under each alternative reading of the paper, docs/MODEL.md),
        /// `duration` (the shortest run whose mean is within 0.3 % of the 1000 s run's),
        /// `duration-ship` (the same on a ship at 5 m/s, δ = 30°, 60°, 90°) or
        /// `figure-size` (figure width × height at the paper's conditions, both
        /// directions; docs/STUDIES.md).
        #[arg(value_parser = ["paper", "readings", "duration", "duration-ship", "figure-size"])]
        name: String,
        /// Output format.
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// Write the phase-averaged curves as CSV into this directory.
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Override a parameter in every case (e.g. --set sim.duration_s=300).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// figure-size: draw the grid as SVG heat maps of the mean traction.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
    },
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.cmd {
        Cmd::Sweep(a) => crate::sweep::sweep(a),
        Cmd::Validate(a) => crate::validate::validate(a),
        Cmd::Fly(a) => crate::validate::fly_schedule(a),
        Cmd::Polar(a) => crate::polar::polar(a),
        Cmd::Matrix(a) => crate::matrix::matrix(a),
        Cmd::Ship(a) => crate::ship::ship(a),
        Cmd::Params { format } => {
            print_params(format);
            ExitCode::SUCCESS
        }
        Cmd::Run {
            preset,
            config,
            set,
            format,
            csv,
            phase_csv,
        } => {
            let p = match build_params(preset.as_deref(), config.as_ref(), &set) {
                Ok(p) => p,
                Err(e) => return invalid(e),
            };
            run(p, format, csv, phase_csv)
        }
        Cmd::Compare {
            preset,
            config,
            set,
            format,
            seeds,
        } => {
            if let Err(e) = refuse_direction(config.as_ref(), &set) {
                return invalid(e);
            }
            let seeds = match seeds.as_deref().map(Seeds::parse).transpose() {
                Ok(s) => s,
                Err(e) => return invalid(e),
            };
            if seeds.is_some()
                && set
                    .iter()
                    .any(|kv| kv.trim_start().starts_with("wind.seed="))
            {
                return invalid("--set wind.seed: the comparison varies this key (--seeds)");
            }
            match (
                build_params(preset.as_deref(), config.as_ref(), &set),
                seeds,
            ) {
                (Ok(p), None) => compare(&p, format),
                (Ok(p), Some(s)) => compare_seeds(&p, s, format),
                (Err(e), _) => invalid(e),
            }
        }
        Cmd::Study {
            name,
            format,
            out,
            set,
            plot,
        } => {
            if name.starts_with("duration") || name == "figure-size" {
                let json = format == Format::Json;
                return crate::studies::study(&name, json, &set, out.as_deref(), plot.as_deref());
            }
            let mut base = Params::default();
            if let Err(e) = apply_sets(&mut base, &set) {
                return invalid(e);
            }
            if let Err(e) = keys::validate(&base) {
                return invalid(e);
            }
            if name == "readings" {
                study_readings(&base, format)
            } else {
                study_paper(&base, format, out)
            }
        }
    }
}

fn print_params(format: Format) {
    let d = Params::default();
    if format == Format::Json {
        let rows: Vec<_> = specs()
            .iter()
            .map(|s| {
                serde_json::json!({
                    "key": s.key, "default": keys::get(&d, s.key), "unit": s.unit,
                    "allowed": s.kind.describe(), "doc": s.doc,
                })
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&rows).expect("json"));
        return;
    }
    println!(
        "{:<36} {:>10} {:<7} {:<28} description",
        "key", "default", "unit", "allowed"
    );
    for s in specs() {
        let v = keys::get_text(&d, s.key).unwrap_or_default();
        println!(
            "{:<36} {:>10} {:<7} {:<28} {}",
            s.key,
            v,
            s.unit,
            s.kind.describe(),
            s.doc
        );
    }
}

fn run(p: Params, format: Format, csv: Option<PathBuf>, phase_csv: Option<PathBuf>) -> ExitCode {
    let start = Instant::now();
    let mut sim = match Simulation::new(p.clone()) {
        Ok(s) => s,
        Err(e) => return invalid(e),
    };
    let mut writer = match csv.as_ref().map(std::fs::File::create).transpose() {
        Ok(w) => w.map(std::io::BufWriter::new),
        Err(e) => return invalid(format!("--csv: {e}")),
    };
    if let Some(w) = writer.as_mut() {
        let _ = writeln!(w, "{}", report::STEP_CSV_HEADER);
    }
    let mut progress = Progress::new("simulating");
    let mut io_err = None;
    let summary = sim.run_to_end(
        |o| {
            if let Some(w) = writer.as_mut() {
                if let Err(e) = report::write_step_csv(w, o) {
                    io_err.get_or_insert(e);
                }
            }
        },
        |f| progress.set(f),
    );
    progress.finish();
    if let Some(e) = io_err {
        eprintln!("kiteloop: writing --csv failed: {e}");
        return ExitCode::from(1);
    }
    if let Some(w) = writer.as_mut() {
        if let Err(e) = w.flush() {
            eprintln!("kiteloop: writing --csv failed: {e}");
            return ExitCode::from(1);
        }
    }
    let rep = RunReport::new(&p, &summary, start.elapsed().as_secs_f64());
    if let Some(f) = phase_csv {
        // The pull at the ship and the crosswind law over the same loops, beside the traction.
        let (forward, theory) = (sim.towing().forward_curve(), sim.towing().theory_curve());
        let columns = [
            ("traction_n", &summary.curve[..]),
            ("forward_n", &forward[..]),
            ("theory_n", &theory[..]),
        ];
        if let Err(e) = std::fs::write(&f, report::phase_csv(&columns)) {
            eprintln!("kiteloop: writing --phase-csv failed: {e}");
            return ExitCode::from(1);
        }
    }
    match format {
        Format::Json => {
            let mut v = serde_json::to_value(&rep).expect("json");
            v["peak_rss_bytes"] = serde_json::json!(peak_rss_bytes());
            println!("{}", serde_json::to_string_pretty(&v).expect("json"));
        }
        Format::Text => print!("{}", rep.to_text()),
    }
    if rep.crashed.is_some() {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    }
}

/// `compare` flies both directions itself: a direction in its input is a mistake.
fn refuse_direction(config: Option<&PathBuf>, set: &[String]) -> Result<(), String> {
    const KEY: &str = "path.direction";
    let why = "compare flies both directions itself; leave path.direction out (use `kiteloop run` for one direction)";
    if set
        .iter()
        .any(|kv| kv.split_once('=').map_or(kv.as_str(), |(k, _)| k).trim() == KEY)
    {
        return Err(format!("--set {KEY}: {why}"));
    }
    if let Some(f) = config {
        let text =
            std::fs::read_to_string(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        let v: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", f.display()))?;
        if v.get(KEY).is_some() || v.pointer("/path/direction").is_some() {
            return Err(format!("{}: {KEY}: {why}", f.display()));
        }
    }
    Ok(())
}

fn compare(base: &Params, format: Format) -> ExitCode {
    let start = Instant::now();
    let runs = compare::directions(base);
    let reports = with_progress("compare (2 runs)", |f| study::run_many(&runs, 2, f));
    let [down, up]: [RunReport; 2] = match reports {
        Ok(r) => r.try_into().expect("two runs"),
        Err(e) => return invalid(e),
    };
    let crashed = down.crashed.is_some() || up.crashed.is_some();
    let mut rep = compare::CompareReport::new(down, up);
    // Both ran in parallel: each gets the pair's wall time.
    let wall = start.elapsed().as_secs_f64();
    rep.down.wall_time_s = wall;
    rep.up.wall_time_s = wall;
    match format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&rep).expect("json")),
        Format::Text => print!("{}", rep.to_text()),
    }
    if crashed {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    }
}

/// `compare` once per seed: every pair flown in its own seeded gusts, each verdict, then
/// the difference's mean over the seeds with its standard error (the seeds are independent
/// realisations of the wind, so s.d./√n holds) and how often its sign is the mean's.
fn compare_seeds(base: &Params, seeds: Seeds, format: Format) -> ExitCode {
    let list: Vec<u32> = (seeds.lo..=seeds.hi).collect();
    let runs: Vec<Params> = list
        .iter()
        .flat_map(|&seed| {
            let mut p = base.clone();
            p.wind.seed = seed;
            compare::directions(&p)
        })
        .collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let label = format!("compare ({} runs)", runs.len());
    let reports = match with_progress(&label, |f| study::run_many(&runs, threads, f)) {
        Ok(r) => r,
        Err(e) => return invalid(e),
    };
    let crashed = reports.iter().any(|r| r.crashed.is_some());
    let mut it = reports.into_iter();
    let pairs: Vec<(u32, compare::CompareReport)> = list
        .iter()
        .map(|&seed| {
            let (down, up) = (it.next().expect("down"), it.next().expect("up"));
            (seed, compare::CompareReport::new(down, up))
        })
        .collect();
    // A crashed run's mean covers only its flight before the crash: its pair is left out of
    // the statistics over the seeds (and named), as is a pair without a loop.
    let crashed_seeds: Vec<u32> = pairs
        .iter()
        .filter(|(_, r)| r.down.crashed.is_some() || r.up.crashed.is_some())
        .map(|(seed, _)| *seed)
        .collect();
    let flown: Vec<&compare::CompareReport> = pairs
        .iter()
        .filter(|(seed, r)| r.loops > 0 && !crashed_seeds.contains(seed))
        .map(|(_, r)| r)
        .collect();
    let judged: Vec<f64> = flown.iter().map(|r| r.difference_pct).collect();
    let del: Vec<f64> = flown.iter().filter_map(|r| r.del_difference_pct).collect();
    let (d, f) = (Spread::of(&judged), Spread::of(&del));
    let same_sign = judged
        .iter()
        .filter(|x| x.signum() == d.mean.signum())
        .count();
    let loops_mean = flown.iter().map(|r| r.loops as f64).sum::<f64>() / flown.len() as f64;
    let needed = seeds_for_significance(&d);
    match format {
        Format::Json => {
            let v = serde_json::json!({
                "seeds": pairs.iter().map(|(seed, r)| serde_json::json!({"seed": seed, "compare": r})).collect::<Vec<_>>(),
                "difference_pct": d,
                "del_difference_pct": f,
                "seeds_judged": judged.len(),
                "seeds_crashed": crashed_seeds,
                "same_sign": same_sign,
                "loops_mean": if flown.is_empty() { None } else { Some(loops_mean) },
                "two_se_ratio": needed.map(|(r, _)| r),
                "seeds_for_two_se": needed.map(|(_, k)| k),
            });
            println!("{}", serde_json::to_string_pretty(&v).expect("json"));
        }
        Format::Text => {
            for (seed, r) in &pairs {
                let crash = if crashed_seeds.contains(seed) {
                    " (a run crashed: left out of the mean over the seeds)"
                } else {
                    ""
                };
                println!("seed {seed}: {}{crash}", r.verdict);
            }
            if judged.is_empty() {
                println!(
                    "over {} seeds: no seed flew a loop in both directions without crashing",
                    pairs.len()
                );
            } else {
                println!(
                    "over {} seeds: down-loops pull {:+.4} % ± {:.4} % (standard error over the seeds; s.d. {:.4} %) relative to up-loops, the same sign in {same_sign} of {}; fatigue load (DEL) {:+.2} % ± {:.2} %",
                    judged.len(),
                    d.mean,
                    d.se,
                    d.sd,
                    judged.len(),
                    f.mean,
                    f.se
                );
                if !crashed_seeds.is_empty() {
                    let list: Vec<String> = crashed_seeds.iter().map(u32::to_string).collect();
                    println!(
                        "  left out: {} of {} seeds crashed ({})",
                        crashed_seeds.len(),
                        pairs.len(),
                        list.join(", ")
                    );
                }
                if let Some((ratio, k)) = needed {
                    let line = if k == 1 {
                        format!("one pair already shows the difference beyond twice the spread over the seeds ((2 s.d. / |mean|)² = {ratio:.2} < 1)")
                    } else {
                        format!(
                            "the mean exceeds 2 standard errors from {k} seeds on (the fewest k > (2 s.d. / |mean|)² = {ratio:.2}), about {:.0} loops per direction in all",
                            k as f64 * loops_mean
                        )
                    };
                    println!("  runs of this length ({loops_mean:.0} loops per direction on average): {line}");
                }
            }
        }
    }
    if crashed {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    }
}

/// How many seeds k of this run length the mean difference needs to exceed
/// [`compare::SIGNIFICANCE_SE`] standard errors if the spread over the seeds stays `d.sd`:
/// with k seeds the standard error is s.d./√k, so k must exceed
/// r = (SIGNIFICANCE_SE · s.d. / |mean|)². Returns (r, the smallest whole k > r); k = 1
/// means a single pair of this length already shows the difference beyond twice the
/// seed-to-seed spread. `None` without a spread (the steady wind, one seed) or without a
/// difference.
fn seeds_for_significance(d: &Spread) -> Option<(f64, u64)> {
    if !(d.sd > 0.0 && d.mean != 0.0 && d.mean.is_finite()) {
        return None;
    }
    let ratio = (compare::SIGNIFICANCE_SE * d.sd / d.mean.abs()).powi(2);
    Some((ratio, ratio.floor() as u64 + 1))
}

/// This process's peak resident set size (VmHWM of /proc/self/status), bytes, on Linux;
/// `None` elsewhere. The long-run test compares it between run lengths: the core keeps no
/// per-step history (one period of samples in the phase averager), so it must not grow.
fn peak_rss_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn study_readings(base: &Params, format: Format) -> ExitCode {
    let rows = with_progress("readings (24 runs)", |f| study::run_readings(base, 2, f));
    match rows {
        Err(e) => invalid(e),
        Ok(rows) => {
            match format {
                Format::Json => {
                    println!("{}", serde_json::to_string_pretty(&rows).expect("json"))
                }
                Format::Text => print!("{}", study::readings_markdown(&rows)),
            }
            ExitCode::SUCCESS
        }
    }
}

fn study_paper(base: &Params, format: Format, out: Option<PathBuf>) -> ExitCode {
    let start = Instant::now();
    let result = with_progress("paper study (8 runs)", |f| study::run_paper(base, 2, f));
    let result = match result {
        Ok(r) => r,
        Err(e) => return invalid(e),
    };
    if let Some(dir) = out {
        if let Err(e) = study::write_curves(&result, &dir) {
            eprintln!("kiteloop: writing --out {}: {e}", dir.display());
            return ExitCode::from(1);
        }
    }
    match format {
        Format::Json => {
            let mut v = serde_json::to_value(&result).expect("json");
            v["wall_time_s"] = serde_json::json!(start.elapsed().as_secs_f64());
            println!("{}", serde_json::to_string_pretty(&v).expect("json"));
        }
        Format::Text => print!("{}", result.to_text()),
    }
    if result.cases.iter().any(|c| c.run.crashed.is_some()) {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    }
}
