//! `kiteloop matrix` and `kiteloop ship` through the binary: shards run by GNU parallel
//! merge into the unsharded matrix, speed mode satisfies its own equation, and bad input
//! exits 2 naming its field.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::{json, kiteloop};
use std::process::Command;

/// A tiny matrix of the paper's kite: 2 speeds × 3 angles × 2 directions, 45 s runs.
const TINY: [&str; 10] = [
    "matrix",
    "--speeds",
    "6:8:2",
    "--angles",
    "0:180:3",
    "--set",
    "sim.duration_s=45",
    "--set",
    "sim.discard_s=10",
    "--threads=1",
];

#[test]
fn shards_run_by_gnu_parallel_merge_into_the_whole_matrix() {
    let have = Command::new("parallel").arg("--version").output().is_ok();
    if !have {
        assert!(
            std::env::var_os("CI").is_none(),
            "GNU parallel is missing: scripts/install-tools.sh installs it"
        );
        eprintln!("SKIPPED: GNU parallel is not installed (scripts/install-tools.sh installs it)");
        return;
    }
    let dir = std::env::temp_dir().join(format!("kiteloop-matrix-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bin = env!("CARGO_BIN_EXE_kiteloop");
    let cmd = format!(
        "{bin} {} --shard {{}}/2 --format json > {}/shard{{}}.json",
        TINY.join(" "),
        dir.display()
    );
    let st = Command::new("parallel")
        .args(["--will-cite", "--halt", "now,fail=1", &cmd, ":::", "1", "2"])
        .status()
        .unwrap();
    assert!(st.success());
    let (a, b) = (dir.join("shard1.json"), dir.join("shard2.json"));
    let mut merge = TINY.to_vec();
    merge.extend([
        "--format",
        "json",
        "--merge",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
    ]);
    let merged = json(&merge);
    let mut whole = TINY.to_vec();
    whole.extend(["--format", "json"]);
    let whole = json(&whole);
    assert_eq!(merged, whole);
    let cells = whole["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 6);
    assert_eq!(whole["runs"].as_array().unwrap().len(), 12);
    // At rest the wind on the bow pulls the ship back, the wind from astern forward.
    for c in cells {
        assert_eq!(c["flew"], true, "{c}");
        let (f, a) = (
            c["force_kn"].as_f64().unwrap(),
            c["angle_off_bow_deg"].as_f64().unwrap(),
        );
        assert!(
            if a == 0.0 {
                f < 0.0
            } else {
                a < 90.0 || f > 0.0
            },
            "{c}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Speed mode's answer: R(V) = η_T P_B / V + F(V) within 0.5 %, recomputed from the JSON
/// and the preset's own file (quadratic hull).
#[test]
fn speed_mode_satisfies_its_own_equation() {
    let r = json(&[
        "ship",
        "--preset",
        "michael-a",
        "--mode",
        "speed",
        "--format",
        "json",
        "--set",
        "sim.duration_s=700",
        "--set",
        "sim.discard_s=200",
    ]);
    let preset: serde_json::Value =
        serde_json::from_str(include_str!("../presets/michael-a.json")).unwrap();
    let num = |k: &str| preset[k].as_f64().unwrap();
    let (r0, v0, p, eta) = (
        num("ship.resistance_n"),
        num("ship.resistance_speed_m_s"),
        num("ship.engine_power_w"),
        0.7,
    );
    let v = r["speed_with_kite_m_s"].as_f64().unwrap();
    let f = r["answer"]["forward_mean_n"].as_f64().unwrap();
    let resistance = r0 * (v / v0) * (v / v0);
    let thrust = eta * p / v;
    assert!(
        ((thrust + f) / resistance - 1.0).abs() < 0.005,
        "R {resistance} vs thrust {thrust} + kite {f}"
    );
    assert!(r["iterates"].as_array().unwrap().len() >= 3);
    assert!((r["speed_without_kite_kn"].as_f64().unwrap() - 10.0).abs() < 1e-6);
    assert!(v > v0);
}

#[test]
fn bad_input_exits_2_naming_the_field() {
    let dir = std::env::temp_dir().join(format!("kiteloop-wind-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let half = dir.join("half.csv");
    std::fs::write(
        &half,
        "wind_speed_m_s,0,90,180\n6,0.1,0.1,0.1\n8,0.1,0.1,0.1\n",
    )
    .unwrap();
    let half = half.to_str().unwrap().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["run", "--preset", "titanic"], "preset = titanic"),
        (
            vec!["ship", "--set", "ship.resistance_n=0"],
            "ship.resistance_n = 0",
        ),
        (
            vec!["ship", "--set", "ship.resistance_speed_m_s=-1"],
            "ship.resistance_speed_m_s = -1",
        ),
        (
            [&TINY[..], &["--wind-matrix", half.as_str()]].concat(),
            "wind matrix sum = 0.6",
        ),
        (
            [
                &TINY[..],
                &["--wind-matrix", "wind/illustrative-weibull.csv"],
            ]
            .concat(),
            "wind matrix speeds",
        ),
        (vec!["matrix", "--angles", "0:270:4"], "--angles = 0:270:4"),
    ];
    for (args, want) in cases {
        let (code, _, err) = kiteloop(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains(want) && err.contains("allowed"),
            "{args:?}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
