//! `kiteloop study duration | figure-size`: the studies of docs/STUDIES.md.

use crate::args::{apply_sets, invalid, with_progress};
use kiteloop::sim::keys;
use kiteloop::sim::studies::{self, DurationStudy, FigureStudy};
use kiteloop::sim::sweep::{self, SweepReport, QUICK_DISCARD_S, QUICK_DURATION_S};
use kiteloop::sim::Params;
use rayon::prelude::*;
use std::path::Path;
use std::process::ExitCode;

/// Run study `name` with `--set`s on its base; print text or JSON.
pub fn study(
    name: &str,
    json: bool,
    set: &[String],
    out: Option<&Path>,
    plot: Option<&Path>,
) -> ExitCode {
    let mut base = Params::default();
    if name == "figure-size" {
        // The Explore tab's quick run (its length is what `study duration` measures).
        base.sim.duration_s = QUICK_DURATION_S;
        base.sim.discard_s = QUICK_DISCARD_S;
    }
    if let Err(e) = apply_sets(&mut base, set) {
        return invalid(e);
    }
    if let Err(e) = keys::validate(&base) {
        return invalid(e);
    }
    if name == "duration" {
        duration(&base, studies::duration_jobs(&base), "paper", json)
    } else if name == "duration-ship" {
        duration(&base, studies::ship_duration_jobs(&base), "ship", json)
    } else {
        figure_size(&base, json, out, plot)
    }
}

fn duration(base: &Params, jobs: Vec<(String, Params, f64)>, what: &str, json: bool) -> ExitCode {
    let n = jobs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let traces = with_progress(&format!("duration study ({n} runs)"), |f| {
        jobs.par_iter()
            .map(|(case, p, d)| {
                let t = studies::trace(case, p, *d);
                let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                f(k as f64 / n as f64);
                t
            })
            .collect::<Vec<_>>()
    });
    let s = studies::judge_durations(&traces, base);
    if json {
        println!("{}", serde_json::to_string_pretty(&s).expect("json"));
    } else {
        print!("{}", duration_text(&s, base, what));
    }
    ExitCode::SUCCESS
}

fn duration_text(s: &DurationStudy, base: &Params, what: &str) -> String {
    let mut t = format!(
        "Shortest run whose phase-averaged mean stays within {} % of the {} s run's (discard {} s) in all {} {what} cases:\n",
        s.tolerance_pct,
        base.sim.duration_s,
        base.sim.discard_s,
        s.reference_n.len()
    );
    t += &format!(
        "{:>10} {:>12} {:>18} {:>18}\n",
        "discard s", "duration s", "worst mean dev %", "worst DEL dev %"
    );
    for r in &s.rows {
        match (r.shortest_s, r.max_dev_pct) {
            (Some(d), Some(w)) => {
                let del = r.max_del_dev_pct.map_or("-".into(), |x| format!("{x:.1}"));
                t += &format!("{:>10} {d:>12} {w:>18.3} {del:>18}\n", r.discard_s)
            }
            _ => {
                t += &format!(
                    "{:>10} {:>12} {:>18} {:>18}\n",
                    r.discard_s, "never", "-", "-"
                )
            }
        }
    }
    if let Some(b) = &s.best {
        t += &format!(
            "shortest: sim.duration_s = {} with sim.discard_s = {}\n",
            b.shortest_s.unwrap_or(0.0),
            b.discard_s
        );
    }
    t
}

fn figure_size(base: &Params, json: bool, out: Option<&Path>, plot: Option<&Path>) -> ExitCode {
    let spec = studies::figure_size_spec();
    let points = match spec.points(base) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let keys = spec.keys();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let rows = with_progress(&format!("figure-size study ({} runs)", points.len()), |f| {
        sweep::run_parallel(&points, &keys, threads, |d, n| f(d as f64 / n as f64))
    });
    let verdict = studies::judge_figures(&rows, base);
    let report = SweepReport {
        spec,
        shard: None,
        changed: keys::non_default(base)
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect(),
        rows,
    };
    if let Some(dir) = out {
        let csv = sweep::rows_csv(&keys, &report.rows);
        if let Err(e) = std::fs::create_dir_all(dir)
            .and_then(|()| std::fs::write(dir.join("figure-size.csv"), csv))
        {
            eprintln!("kiteloop: writing --out {}: {e}", dir.display());
            return ExitCode::from(1);
        }
    }
    if let Some(file) = plot {
        if let Err(e) =
            crate::plot::sweep_svg(file, &report, crate::plot::Shown::Core(sweep::Metric::Mean))
        {
            eprintln!("kiteloop: writing --plot {}: {e}", file.display());
            return ExitCode::from(1);
        }
    }
    if json {
        let v = serde_json::json!({ "study": verdict, "sweep": report });
        println!("{}", serde_json::to_string_pretty(&v).expect("json"));
    } else {
        print!("{}", figure_text(&verdict, &report, base));
    }
    ExitCode::SUCCESS
}

fn figure_text(v: &FigureStudy, r: &SweepReport, base: &Params) -> String {
    let mut t = format!(
        "Figure size at the paper's conditions: width × height grid of {} points, {} s runs (discard {} s)\n",
        r.spec.grid_points(),
        base.sim.duration_s,
        base.sim.discard_s
    );
    let flew = r.rows.iter().filter(|x| x.usable()).count();
    t += &format!(
        "{flew} of {} runs flew at least one loop without crashing\n",
        r.rows.len()
    );
    for d in &v.per_direction {
        let paper = d.paper.as_ref().filter(|p| p.usable());
        match (&d.best, paper) {
            (Some(b), Some(p)) => {
                t += &format!(
                    "{}-loops: best {} → {:.4} kN (DEL {:.4} kN, swing {:.1} %); the paper's {}° × {}° gives {:.4} kN (DEL {:.4} kN): {:+.2} %\n",
                    d.direction,
                    crate::sweep::values_text(b),
                    b.mean_traction_n / 1e3,
                    b.del_n / 1e3,
                    b.amplitude_pct,
                    base.path.width_deg,
                    base.path.height_deg,
                    p.mean_traction_n / 1e3,
                    p.del_n / 1e3,
                    d.gain_pct.unwrap_or(0.0)
                )
            }
            _ => t += &format!("{}-loops: no usable best or paper figure\n", d.direction),
        }
    }
    t += &format!(
        "Of the {} figures both directions flew: down-loops pull more in {}; down-loops pull more and swing more (the paper's claim) in {}; the direction that pulls more has the lower DEL in {}.\n",
        v.both_flew, v.down_pulls_more, v.paper_claim_holds, v.stronger_tires_less
    );
    t
}
