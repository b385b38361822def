//! `kiteloop validate acado` and `kiteloop fly`: JSON contract, exit codes, bad schedules.
#![cfg(not(target_arch = "wasm32"))]

use std::path::PathBuf;

mod common;
use common::kiteloop;

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kiteloop-validate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join(name);
    std::fs::write(&f, text).unwrap();
    f
}

#[test]
fn validate_acado_json_has_nodes_and_worst_deviations() {
    let (code, out, err) = kiteloop(&["validate", "acado", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    let nodes = v["nodes"].as_array().expect("nodes");
    assert_eq!(nodes.len(), 19);
    let keys = [
        "r_m",
        "phi_rad",
        "theta_rad",
        "r_dot_m_s",
        "phi_dot_rad_s",
        "theta_dot_rad_s",
        "psi_rad",
        "cl",
    ];
    for n in nodes {
        assert!(n["t"].is_number());
        for k in keys {
            assert!(
                n["simulated"][k].is_number() && n["stored"][k].is_number(),
                "{k}"
            );
        }
    }
    for k in keys {
        assert!(v["max_abs_dev"][k].as_f64().is_some(), "{k}");
    }
    assert!(v["max_abs_dev"]["phi_rad"].as_f64().unwrap() <= 1e-5);
    assert!(v["max_abs_dev"]["theta_rad"].as_f64().unwrap() <= 1e-5);
    assert!(v["max_abs_dev"]["r_m"].as_f64().unwrap() <= 1e-3);
    assert_eq!(v["passed"], true);
    for k in [
        "mean_power_nodes_w",
        "mean_power_w",
        "peak_tension_n",
        "wall_time_s",
    ] {
        assert!(v[k].as_f64().is_some(), "{k}");
    }
    let (code, out, _) = kiteloop(&["validate", "acado"]);
    assert_eq!(code, 0);
    assert!(out.contains("worst |Δ|") && out.contains("PASSED"), "{out}");
}

#[test]
fn bad_schedules_exit_2_naming_line_and_column() {
    for (name, text, want) in [
        (
            "word.txt",
            "0 0 0 0\n1 0 abc 0\n2 0 0 0\n",
            "line 2, column 3",
        ),
        (
            "nan.txt",
            "# t a b c\n0 0 0 0\n1 0 0 NaN\n",
            "line 3, column 4",
        ),
        ("inf.txt", "0 0 0 0\n1 inf 0 0\n", "line 2, column 2"),
        ("short.txt", "0 0 0 0\n1 0 0\n", "line 2, column 4"),
        ("long.txt", "0 0 0 0 0\n", "line 1, column 5"),
        (
            "order.txt",
            "0 0 0 0\n2 0 0 0\n\n1 0 0 0\n",
            "line 4, column 1",
        ),
    ] {
        let f = temp_file(name, text);
        let (code, out, err) = kiteloop(&["fly", "--schedule", f.to_str().unwrap()]);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(out.is_empty(), "{name}: {out}");
        assert!(err.contains(want) && err.contains(name), "{name}: {err}");
    }
    let (code, _, err) = kiteloop(&["fly", "--schedule", "/nonexistent/s.txt"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/s.txt"), "{err}");
    let f = temp_file("ok.txt", "0 0 0 0\n1 0 0 0\n");
    let (code, _, err) = kiteloop(&["fly", "--schedule", f.to_str().unwrap(), "--dt", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--dt") && err.contains("allowed"), "{err}");
    let bad = temp_file("kite.json", r#"{"kite_mass_kg": -1}"#);
    let (code, _, err) = kiteloop(&[
        "fly",
        "--schedule",
        f.to_str().unwrap(),
        "--params",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("winch.kite_mass_kg = -1: out of range; allowed (0, 100000] kg"),
        "{err}"
    );
    let set = |kv: &str| kiteloop(&["fly", "--schedule", f.to_str().unwrap(), "--set", kv]);
    let (code, _, err) = set("winch.area_m2=-5");
    assert_eq!(code, 2);
    assert!(
        err.contains("winch.area_m2 = -5.0: out of range; allowed [0, 10000] m²"),
        "{err}"
    );
    let (code, _, err) = set("kite.mass_kg=3");
    assert_eq!(code, 2);
    assert!(err.contains("reads only the winch.* keys"), "{err}");
    let typo = temp_file("typo.json", r#"{"kite_mas_kg": 500}"#);
    let (code, _, err) = kiteloop(&[
        "fly",
        "--schedule",
        f.to_str().unwrap(),
        "--params",
        typo.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("kite_mas_kg"), "{err}");
    let (code, _, err) = kiteloop(&["fly", "--schedule", f.to_str().unwrap(), "--start", "1,2"]);
    assert_eq!(code, 2);
    assert!(err.contains("--start"), "{err}");
}

#[test]
fn fly_reports_power_and_stops_when_the_line_is_too_short() {
    // ACADO's first two control rows from node 0: a second of reeling out.
    let f = temp_file(
        "two.txt",
        "0 1.5862461986409171e+00 1.4902492591136915e-02 0\n1 0 0 0\n",
    );
    let (code, out, err) =
        kiteloop(&["fly", "--schedule", f.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rows"].as_array().unwrap().len(), 2);
    assert!(v["mean_power_w"].as_f64().unwrap() > 1e6);
    assert!(v["stopped"].is_null());
    // Reeling in at 20 m/s from 3 m: the line reaches 1 m after 0.1 s.
    let (code, out, _) = kiteloop(&[
        "fly",
        "--schedule",
        temp_file("in.txt", "0 0 0 0\n10 0 0 0\n").to_str().unwrap(),
        "--start",
        "3,0,1.2,-20,0,0,0,0.1",
        "--format",
        "json",
    ]);
    assert_eq!(code, 3, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["stopped"]["reason"]["kind"], "line_length", "{out}");
    let (code, out, _) = kiteloop(&[
        "fly",
        "--schedule",
        temp_file("in2.txt", "0 0 0 0\n10 0 0 0\n")
            .to_str()
            .unwrap(),
        "--start",
        "3,0,1.2,-20,0,0,0,0.1",
    ]);
    assert_eq!(code, 3);
    assert!(out.contains("the line length left"), "{out}");
}
