//! The rainflow counter against its reference implementation: the Python `rainflow` package
//! (PyPI, 3.2.0), installed with pip into the target directory. For a recorded traction
//! signal of the paper's kite, the cycle list (range, mean, count, start, end) must be the
//! package's exactly and the DEL must agree to rounding.

use kiteloop::sim::fatigue::{cycles_of, del, Cycle, Rainflow};
use kiteloop::sim::{Params, Simulation};
use std::path::{Path, PathBuf};
use std::process::Command;

const RAINFLOW: &str = "rainflow==3.2.0";

/// pip-install the package into the target directory once; returns its PYTHONPATH.
fn python_rainflow() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("py-rainflow-3.2.0");
    if !dir.join("rainflow.py").exists() {
        let out = Command::new("python3")
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
            ])
            .args(["--no-deps", "--target"])
            .arg(&dir)
            .arg(RAINFLOW)
            .output()
            .expect("python3 runs");
        assert!(
            out.status.success(),
            "pip install {RAINFLOW} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    dir
}

/// The traction after the discarded start.
fn recorded_traction(p: &Params) -> Vec<f64> {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let mut series = Vec::new();
    let discard = p.sim.discard_s;
    sim.run_for(p.sim.duration_s, |o| {
        if o.time_s >= discard {
            series.push(o.traction_n);
        }
    })
    .unwrap();
    series
}

#[derive(serde::Deserialize)]
struct PyResult {
    cycles: Vec<(f64, f64, f64, u64, u64)>,
    del_n: f64,
}

#[test]
fn cycles_and_del_equal_the_python_rainflow_package() {
    let mut p = Params::default();
    p.sim.discard_s = 20.0;
    p.sim.duration_s = 120.0;
    p.fatigue.wohler_exponent = 4.0;
    let series = recorded_traction(&p);
    assert_eq!(series.len(), 100_000);
    let mut rf = Rainflow::new(4.0);
    series.iter().for_each(|&v| rf.push(v));
    let counted_s = series.len() as f64 * p.sim.dt_s;
    let fatigue = rf.fatigue(counted_s);

    let ours = cycles_of(&series);
    assert!(ours.len() > 100, "{} cycles", ours.len());

    let dir = python_rainflow();
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let signal = tmp.join("rainflow-peer-signal.txt");
    // `{}` prints the shortest text that reads back as the same f64, as Python's repr does.
    let text: String = series.iter().map(|v| format!("{v}\n")).collect();
    std::fs::write(&signal, text).unwrap();
    let script = r#"
import json, sys, rainflow
xs = [float(l) for l in open(sys.argv[1])]
m, n_eq = float(sys.argv[2]), float(sys.argv[3])
cycles = list(rainflow.extract_cycles(xs))
damage = 0.0
for rng, mean, count, i, j in cycles:
    damage += count * rng ** m
print(json.dumps({"cycles": cycles, "del_n": (damage / n_eq) ** (1.0 / m)}))
"#;
    let out = Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(&signal)
        .arg("4")
        .arg(format!("{counted_s}"))
        .env("PYTHONPATH", &dir)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let py: PyResult = serde_json::from_slice(&out.stdout).expect("the script's JSON");
    let theirs: Vec<Cycle> = py
        .cycles
        .iter()
        .map(|&(range, mean, count, start, end)| Cycle {
            range,
            mean,
            count,
            start,
            end,
        })
        .collect();
    assert_eq!(ours.len(), theirs.len());
    for (k, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(a, b, "cycle {k}");
    }
    let rel = (fatigue.del_n / py.del_n - 1.0).abs();
    assert!(
        rel < 1e-12,
        "DEL {} vs the package's {} (relative {rel:e})",
        fatigue.del_n,
        py.del_n
    );
    // And the DEL formula on the package's cycles.
    let damage: f64 = theirs.iter().map(|c| c.count * c.range.powf(4.0)).sum();
    assert!((del(damage, counted_s, 4.0) / py.del_n - 1.0).abs() < 1e-12);
}
