//! `kiteloop sweep`: rows equal `kiteloop run`, shards add up to the whole sweep, threads do
//! not change a number, every bad input exits 2 naming its problem, and the outputs (CSV,
//! JSON, --out, --plot) are there.

mod common;
use common::kiteloop;

/// Short runs keep the test quick; the sweep and `run` get the same settings.
const SHORT: [&str; 4] = ["--set", "sim.duration_s=60", "--set", "sim.discard_s=20"];

fn sweep_json(extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "sweep",
        "--vary",
        "path.width_deg=30:50:3",
        "--format",
        "json",
    ];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(extra);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).expect("json")
}

#[test]
fn every_row_is_bit_identical_to_kiteloop_run() {
    let v = sweep_json(&["--models", "seed,houska-diehl"]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3 * 2 * 2);
    for row in rows {
        let width = row["values"]["path.width_deg"].as_f64().unwrap();
        let (dir, model) = (
            row["direction"].as_str().unwrap(),
            row["model"].as_str().unwrap(),
        );
        let w = format!("path.width_deg={width}");
        let d = format!("path.direction={dir}");
        let m = format!("model={model}");
        let mut args = vec![
            "run", "--format", "json", "--set", &w, "--set", &d, "--set", &m,
        ];
        args.extend_from_slice(&SHORT);
        let (code, out, err) = kiteloop(&args);
        assert_eq!(code, 0, "{err}");
        let run: serde_json::Value = serde_json::from_str(&out).unwrap();
        for (row_key, run_key) in [
            ("mean_traction_n", "mean_traction_n"),
            ("max_traction_n", "max_traction_n"),
            ("min_traction_n", "min_traction_n"),
            ("amplitude_pct", "amplitude_pct"),
            ("del_n", "del_n"),
            ("period_s", "period_s"),
            ("loops", "cycles"),
        ] {
            // JSON numbers round-trip f64 exactly (serde_json float_roundtrip): equal text
            // is equal bits.
            assert_eq!(row[row_key], run[run_key], "{w} {d} {m}: {row_key}");
        }
        assert!(run["mean_traction_n"].as_f64().unwrap() > 1000.0);
    }
}

#[test]
fn shards_add_up_to_the_whole_sweep_and_threads_change_nothing() {
    let whole = sweep_json(&["--threads", "2"]);
    let single = sweep_json(&["--threads", "1"]);
    assert_eq!(whole["rows"], single["rows"]);
    let mut union: Vec<serde_json::Value> = (1..=4)
        .flat_map(|i| {
            let s = format!("{i}/4");
            let part = sweep_json(&["--shard", &s]);
            assert_eq!(part["shard"]["index"], i);
            part["rows"].as_array().unwrap().clone()
        })
        .collect();
    union.sort_by_key(|r| r["index"].as_u64().unwrap());
    assert_eq!(serde_json::Value::Array(union), whole["rows"]);
}

#[test]
fn every_bad_input_exits_2_and_names_the_problem() {
    let cases: &[(&[&str], &str)] = &[
        (&["--vary", "path.points=3:9:3"], "not a real-valued key"),
        (&["--vary", "model=0:1:2"], "not a real-valued key"),
        (
            &["--vary", "path.width_deg=60:20:3"],
            "LO 60 must be less than HI 20",
        ),
        (&["--vary", "path.width_deg=20:60:1"], "allowed 2 to 200"),
        (&["--vary", "path.width_deg=20:60:201"], "allowed 2 to 200"),
        (
            &[
                "--vary",
                "path.width_deg=20:60:101",
                "--vary",
                "path.height_deg=5:25:100",
            ],
            "allowed at most 10000",
        ),
        (
            &["--vary", "path.width_deg=20:60:3", "--shard", "5/4"],
            "out of range",
        ),
        (
            &["--vary", "path.width_deg=20:60:3", "--shard", "0/4"],
            "out of range",
        ),
        (
            &["--vary", "path.width_deg=20:60:3", "--shard", "two"],
            "expected I/N",
        ),
        (
            &["--vary", "path.widht_deg=20:60:3"],
            "did you mean path.width_deg",
        ),
        (&["--vary", "path.width_deg=20:600:3"], "out of range"),
        (
            &[
                "--vary",
                "path.width_deg=20:60:3",
                "--directions",
                "sideways",
            ],
            "--directions",
        ),
        (
            &["--vary", "path.width_deg=20:60:3", "--models", "hd"],
            "--models",
        ),
        (
            &["--vary", "path.width_deg=20:60:3", "--threads", "0"],
            "--threads 0",
        ),
        (
            &[
                "--vary",
                "path.width_deg=20:60:3",
                "--set",
                "path.width_deg=30",
            ],
            "the sweep varies this key",
        ),
        (
            &[
                "--vary",
                "path.width_deg=20:60:3",
                "--set",
                "path.direction=up",
            ],
            "--directions",
        ),
        (
            &[
                "--vary",
                "path.width_deg=20:60:3",
                "--set",
                "wind.speed_ref_m_s=-1",
            ],
            "wind.speed_ref_m_s",
        ),
    ];
    for (args, want) in cases {
        let mut a = vec!["sweep"];
        a.extend_from_slice(args);
        let (code, out, err) = kiteloop(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
    }
}

#[test]
fn csv_text_out_dir_and_svg_plots() {
    let dir = std::env::temp_dir().join(format!("kiteloop-sweep-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let svg = dir.join("w.svg");
    let mut args = vec![
        "sweep",
        "--vary",
        "path.width_deg=30:50:3",
        "--format",
        "csv",
    ];
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(&["--out", out, "--plot", svg.to_str().unwrap()]);
    let (code, csv, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 7);
    assert!(lines[0].starts_with("index,path.width_deg,direction,model,mean_traction_n"));
    assert_eq!(std::fs::read_to_string(dir.join("sweep.csv")).unwrap(), csv);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(json["rows"].as_array().unwrap().len(), 6);
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg"), "{}", &plot[..80]);
    for label in [
        "path.width_deg (deg)",
        "mean traction (kN)",
        "damage-equivalent load (kN)",
        "down-loops, seed",
    ] {
        assert!(plot.contains(label), "the plot lacks {label:?}");
    }

    // Two keys: a heat map with both axes and the colour bar's unit.
    let heat = dir.join("h.svg");
    let mut args = vec![
        "sweep",
        "--vary",
        "path.width_deg=30:50:2",
        "--vary",
        "path.height_deg=10:15:2",
        "--directions",
        "down",
        "--metric",
        "del",
        "--plot",
        heat.to_str().unwrap(),
    ];
    args.extend_from_slice(&SHORT);
    let (code, text, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    assert!(
        text.contains("highest mean traction, down-loops, seed"),
        "{text}"
    );
    let plot = std::fs::read_to_string(&heat).unwrap();
    for label in [
        "path.width_deg (deg)",
        "path.height_deg (deg)",
        "damage-equivalent load (kN)",
    ] {
        assert!(plot.contains(label), "the heat map lacks {label:?}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_best_point_on_the_edge_of_the_range_says_so() {
    let mut args = vec![
        "sweep",
        "--vary",
        "path.width_deg=20:60:3",
        "--directions",
        "down",
    ];
    args.extend_from_slice(&SHORT);
    let (code, text, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let best = text
        .lines()
        .find(|l| l.starts_with("highest mean traction, down-loops, seed"))
        .unwrap_or_else(|| panic!("no best line: {text}"));
    let on_edge = best.ends_with("path.width_deg = 60") || best.ends_with("path.width_deg = 20");
    let said = text.contains("on the edge of the range swept: the ");
    assert_eq!(on_edge, said, "{text}");
    if best.ends_with("path.width_deg = 60") {
        assert!(
            text.contains("the highest path.width_deg tried (60); widen the range"),
            "{text}"
        );
    }
}

/// `--seeds A:B` flies every point once per seed, the seed a column of the rows (a seeded
/// row equals `kiteloop run` with that seed), and the text adds the mean over the seeds.
#[test]
fn seeds_are_a_column_and_the_text_gives_their_spread() {
    let base = [
        "sweep",
        "--vary",
        "wind.turbulence_intensity=0:0.1:2",
        "--seeds",
        "2:4",
        "--directions",
        "down",
    ];
    let mut args = base.to_vec();
    args.extend_from_slice(&SHORT);
    args.extend_from_slice(&["--format", "json"]);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2 * 3);
    let seeds: Vec<f64> = rows
        .iter()
        .map(|r| r["values"]["wind.seed"].as_f64().unwrap())
        .collect();
    assert_eq!(seeds, [2.0, 3.0, 4.0, 2.0, 3.0, 4.0]);
    assert_ne!(rows[3]["mean_traction_n"], rows[4]["mean_traction_n"]);
    let mut run = vec![
        "run",
        "--format",
        "json",
        "--set",
        "wind.turbulence_intensity=0.1",
        "--set",
        "wind.seed=3",
    ];
    run.extend_from_slice(&SHORT);
    let (code, out, err) = kiteloop(&run);
    assert_eq!(code, 0, "{err}");
    let r: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(rows[4]["mean_traction_n"], r["mean_traction_n"]);
    let mut args = base.to_vec();
    args.extend_from_slice(&SHORT);
    let (code, out, err) = kiteloop(&args);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("over the seeds"), "{out}");
    assert!(
        out.contains("wind.turbulence_intensity = 0.1, down-loops, seed: mean ")
            && out.contains("over 3 seeds"),
        "{out}"
    );
    let (code, out, err) = kiteloop(
        &args[..3]
            .iter()
            .chain(&["--seeds", "9:1"])
            .copied()
            .collect::<Vec<_>>(),
    );
    assert_eq!(code, 2, "{out}");
    assert!(err.contains("--seeds 9:1"), "{err}");
    let mut clash = base.to_vec();
    clash.extend_from_slice(&["--set", "wind.seed=3"]);
    let (code, _, err) = kiteloop(&clash);
    assert_eq!(code, 2);
    assert!(
        err.contains("--set wind.seed") && err.contains("--seeds"),
        "{err}"
    );
}
