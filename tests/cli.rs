//! The `kiteloop` command-line contract: JSON fields, exit codes, error messages.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::kiteloop;

const SHORT: [&str; 4] = ["--set", "sim.duration_s=80", "--set", "sim.discard_s=20"];

#[test]
fn run_json_has_the_contract_fields() {
    let mut args = vec!["run", "--format", "json", "--set", "path.direction=up"];
    args.extend(SHORT);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    for k in [
        "model",
        "direction",
        "mean_traction_n",
        "max_traction_n",
        "min_traction_n",
        "amplitude_n",
        "amplitude_pct",
        "period_s",
        "cycles",
        "crashed",
        "phase_curve_n",
        "steps",
        "wall_time_s",
        "peak_rss_bytes",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["direction"], "up");
    assert_eq!(v["model"], "seed");
    assert_eq!(v["steps"], 80_000);
    assert!(v["crashed"].is_null());
    // VmHWM on Linux (null elsewhere): a few MB.
    if cfg!(target_os = "linux") {
        let rss = v["peak_rss_bytes"].as_u64().expect("peak RSS on Linux");
        assert!((1 << 20..1 << 30).contains(&rss), "{rss}");
    }
    assert_eq!(v["phase_curve_n"].as_array().unwrap().len(), 100);
    let mean = v["mean_traction_n"].as_f64().unwrap();
    assert!((1000.0..3000.0).contains(&mean), "{mean}");
    assert!(v["max_traction_n"].as_f64().unwrap() > mean);
}

#[test]
fn invalid_input_exits_2_naming_key_value_and_range() {
    let (code, out, err) = kiteloop(&["run", "--set", "kite.mass_kg=-1"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("kite.mass_kg") && err.contains("-1") && err.contains("allowed"),
        "{err}"
    );
    let (code, _, err) = kiteloop(&["run", "--set", "path.widht_deg=30"]);
    assert_eq!(code, 2);
    assert!(err.contains("did you mean `path.width_deg`"), "{err}");
    let (code, _, err) = kiteloop(&["run", "--config", "/nonexistent/kite.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/kite.json"), "{err}");
}

#[test]
fn config_file_and_csv_outputs() {
    let dir = std::env::temp_dir().join(format!("kiteloop-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("c.json");
    std::fs::write(
        &cfg,
        r#"{"model": "houska-diehl", "sim": {"duration_s": 40, "discard_s": 10}}"#,
    )
    .unwrap();
    let csv = dir.join("steps.csv");
    let phase = dir.join("phase.csv");
    let (code, out, err) = kiteloop(&[
        "run",
        "--config",
        cfg.to_str().unwrap(),
        "--format",
        "json",
        "--csv",
        csv.to_str().unwrap(),
        "--phase-csv",
        phase.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["model"], "houska-diehl");
    let steps = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(steps.lines().count(), 40_001, "header + one row per step");
    assert!(steps.starts_with("time_s,theta_deg"));
    let ph = std::fs::read_to_string(&phase).unwrap();
    assert_eq!(ph.lines().count(), 101);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn crash_exits_3_and_still_prints_json() {
    let (code, out, _) = kiteloop(&["run", "--format", "json", "--set", "wind.speed_ref_m_s=0"]);
    assert_eq!(code, 3);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["crashed"]["time_s"].as_f64().unwrap() > 0.0);
    assert!(v["crashed"]["reason"].as_str().unwrap().len() > 10);
}

#[test]
fn params_lists_every_key_with_default_unit_and_range() {
    let (code, out, _) = kiteloop(&["params"]);
    assert_eq!(code, 0);
    for k in kiteloop::sim::keys::specs() {
        assert!(out.contains(k.key), "{}", k.key);
    }
    assert!(out.contains("wind.speed_ref_m_s") && out.contains("m/s"));
}

#[test]
fn study_json_has_cases_and_findings() {
    let mut args = vec!["study", "paper", "--format", "json"];
    args.extend(SHORT);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 8);
    for c in cases {
        assert!(["centred", "off-centre"].contains(&c["case"].as_str().unwrap()));
        assert!(["down", "up"].contains(&c["direction"].as_str().unwrap()));
        assert!(["seed", "houska-diehl"].contains(&c["model"].as_str().unwrap()));
        assert!(c["mean_traction_n"].as_f64().unwrap() > 500.0);
    }
    let f = v["findings"].as_array().unwrap();
    assert_eq!(f.len(), 6);
    assert!(f
        .iter()
        .all(|x| x["reproduced"].is_boolean() && x["evidence"].is_string()));
}

/// The run JSON without what the machine measured (wall time, peak memory), which differs
/// between any two runs.
fn without_wall_time(mut v: serde_json::Value) -> serde_json::Value {
    let o = v.as_object_mut().expect("object");
    o.remove("wall_time_s");
    o.remove("peak_rss_bytes");
    v
}

#[test]
fn compare_halves_equal_run_and_the_verdict_follows_the_numbers() {
    let mut args = vec![
        "compare",
        "--format",
        "json",
        "--set",
        "wind.speed_ref_m_s=9",
    ];
    args.extend(SHORT);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    for k in [
        "down",
        "up",
        "difference_pct",
        "standard_error_pct",
        "loops",
        "verdict",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    for dir in ["down", "up"] {
        let mut run = vec!["run", "--format", "json", "--set", "wind.speed_ref_m_s=9"];
        run.extend(SHORT);
        let set = format!("path.direction={dir}");
        run.extend(["--set", set.as_str()]);
        let (code, out, err) = kiteloop(&run);
        assert_eq!(code, 0, "{err}");
        let alone: serde_json::Value = serde_json::from_str(&out).unwrap();
        // serde_json keeps every f64 bit (float_roundtrip): equal JSON is equal bits.
        assert_eq!(
            without_wall_time(v[dir].clone()),
            without_wall_time(alone),
            "{dir}"
        );
    }
    let (md, mu) = (
        v["down"]["mean_traction_n"].as_f64().unwrap(),
        v["up"]["mean_traction_n"].as_f64().unwrap(),
    );
    let d = v["difference_pct"].as_f64().unwrap();
    assert!((d - (md / mu - 1.0) * 100.0).abs() < 1e-12);
    let loops = v["loops"].as_u64().unwrap();
    let cycles = |k: &str| v[k]["cycles"].as_u64().unwrap();
    assert_eq!(loops, cycles("down").min(cycles("up")));
    let verdict = v["verdict"].as_str().unwrap();
    assert!(verdict.starts_with("After "), "{verdict}");
    let se = v["standard_error_pct"].as_f64().unwrap();
    if d.abs() > 2.0 * se {
        let winner = if d > 0.0 {
            "down-loops pull"
        } else {
            "up-loops pull"
        };
        assert!(verdict.contains(winner), "{verdict}");
    } else {
        assert!(verdict.contains("cannot be told apart yet"), "{verdict}");
    }
}

#[test]
fn compare_refuses_a_direction_and_prints_a_table_as_text() {
    let (code, out, err) = kiteloop(&["compare", "--set", "path.direction=up"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("path.direction") && err.contains("both directions"),
        "{err}"
    );
    let dir = std::env::temp_dir().join(format!("kiteloop-cmp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("c.json");
    std::fs::write(&cfg, r#"{"path": {"direction": "down"}}"#).unwrap();
    let (code, _, err) = kiteloop(&["compare", "--config", cfg.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("path.direction"), "{err}");
    let mut args = vec!["compare"];
    args.extend(SHORT);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("down-loops") && out.contains("mean traction, kN"),
        "{out}"
    );
    assert!(
        out.trim_end().ends_with('.'),
        "ends with the verdict: {out}"
    );
}

#[test]
fn a_time_step_or_run_length_beyond_the_step_budget_exits_2() {
    // A subnormal dt would take ~10^323 steps: rejected by the key's range.
    let (code, out, err) = kiteloop(&["run", "--set", "sim.dt_s=1e-320"]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(
        err.contains("sim.dt_s")
            && err.contains("1e-320")
            && err.contains("allowed [0.00001, 0.01]"),
        "{err}"
    );
    // Each in range, together over the 10^8-step budget: the cross-field rule.
    let (code, _, err) = kiteloop(&[
        "run",
        "--set",
        "sim.dt_s=0.00001",
        "--set",
        "sim.duration_s=86400",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("sim.duration_s")
            && err.contains("86400")
            && err.contains("sim.dt_s")
            && err.contains("at most 1e8 steps"),
        "{err}"
    );
}

/// `compare --seeds A:B` leaves a pair with a crash out of the mean over the seeds and names
/// it (seed 17 crashes at 233 s at intensity 0.2), and says how many seeds of this length
/// the mean needs to exceed twice its standard error.
#[test]
fn compare_over_seeds_leaves_crashed_seeds_out() {
    let args = [
        "compare",
        "--set",
        "wind.turbulence_intensity=0.2",
        "--set",
        "sim.duration_s=300",
        "--seeds",
        "15:17",
    ];
    let mut json = args.to_vec();
    json.extend(["--format", "json"]);
    let (code, out, err) = kiteloop(&json);
    assert_eq!(code, 3, "a crash exits 3: {err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["seeds_crashed"], serde_json::json!([17]));
    assert_eq!(v["seeds_judged"], 2);
    let diffs: Vec<f64> = v["seeds"].as_array().unwrap()[..2]
        .iter()
        .map(|s| s["compare"]["difference_pct"].as_f64().unwrap())
        .collect();
    let mean = (diffs[0] + diffs[1]) / 2.0;
    assert!((v["difference_pct"]["mean"].as_f64().unwrap() - mean).abs() < 1e-12);
    let k = v["seeds_for_two_se"].as_u64().unwrap();
    let (sd, m) = (
        v["difference_pct"]["sd"].as_f64().unwrap(),
        v["difference_pct"]["mean"].as_f64().unwrap(),
    );
    let ratio = (2.0 * sd / m).powi(2);
    assert!((v["two_se_ratio"].as_f64().unwrap() - ratio).abs() < 1e-9 * ratio);
    assert!(
        k >= 1 && (k as f64) > ratio && ((k - 1) as f64) <= ratio,
        "{k}"
    );
    let (_, out, _) = kiteloop(&args);
    assert!(
        out.contains("over 2 seeds: down-loops pull ")
            && out.contains("left out: 1 of 3 seeds crashed (17)")
            && out.contains("loops per direction on average): "),
        "{out}"
    );
}

/// `compare --seeds A:B`: one verdict per seed (both directions in the same gusts, each pair
/// equal to `compare --set wind.seed=N`), then the difference's mean over the seeds with
/// its standard error; a seed set twice or a bad range exits 2.
#[test]
fn compare_over_seeds_gives_each_verdict_and_their_mean() {
    let mut args = vec![
        "compare",
        "--set",
        "wind.turbulence_intensity=0.1",
        "--seeds",
        "4:6",
        "--format",
        "json",
    ];
    args.extend(SHORT);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let per_seed = v["seeds"].as_array().unwrap();
    assert_eq!(per_seed.len(), 3);
    let diffs: Vec<f64> = per_seed
        .iter()
        .map(|s| s["compare"]["difference_pct"].as_f64().unwrap())
        .collect();
    let mean = diffs.iter().sum::<f64>() / 3.0;
    assert!((v["difference_pct"]["mean"].as_f64().unwrap() - mean).abs() < 1e-12);
    assert!(v["difference_pct"]["se"].as_f64().unwrap() > 0.0);
    let mut one = vec![
        "compare",
        "--set",
        "wind.turbulence_intensity=0.1",
        "--set",
        "wind.seed=5",
        "--format",
        "json",
    ];
    one.extend(SHORT);
    let (code, out, err) = kiteloop(&one);
    assert_eq!(code, 0, "{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(per_seed[1]["seed"], 5);
    assert_eq!(
        per_seed[1]["compare"]["difference_pct"],
        r["difference_pct"]
    );
    let mut text = args[..5].to_vec();
    text.extend(SHORT);
    let (code, out, _) = kiteloop(&text);
    assert_eq!(code, 0);
    assert!(
        out.contains("seed 4: ") && out.contains("over 3 seeds: down-loops pull "),
        "{out}"
    );
    for bad in [
        vec!["compare", "--seeds", "1:3", "--set", "wind.seed=2"],
        vec!["compare", "--seeds", "3:1"],
        vec!["compare", "--seeds", "x"],
    ] {
        let (code, _, err) = kiteloop(&bad);
        assert_eq!(code, 2, "{bad:?}");
        assert!(
            err.contains("--seeds") || err.contains("wind.seed"),
            "{err}"
        );
    }
}

/// Bad real wind on the command line: a negative or too large gustiness, a seed that is not
/// an unsigned integer and a gust after the run's end exit 2 with the key, the value and the
/// allowed range named.
#[test]
fn bad_real_wind_exits_2_naming_key_value_and_range() {
    for (set, says) in [
        ("wind.turbulence_intensity=-0.1", "[0, 0.3]"),
        ("wind.turbulence_intensity=0.5", "[0, 0.3]"),
        ("wind.seed=2.5", "[0, 4294967295]"),
        ("wind.seed=-1", "[0, 4294967295]"),
        ("wind.gust_time_s=5000", "[0, 1000)"),
    ] {
        let (code, out, err) = kiteloop(&["run", "--set", set]);
        assert_eq!(code, 2, "{set}: {out}");
        let (key, value) = set.split_once('=').unwrap();
        assert!(
            err.contains(key) && err.contains(value) && err.contains(says),
            "{set}: {err}"
        );
    }
}
