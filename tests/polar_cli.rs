//! `kiteloop polar` and the towing numbers of `kiteloop run`: polar rows equal `kiteloop
//! run` bit for bit, shards add up to the whole, bad input exits 2 naming the flag, no
//! flight is marked (never a 0), and the forward mean is the phase average of T sinΘ cosΦ
//! recomputed from the step CSV.

use serde_json::Value;

mod common;
use common::{json, kiteloop};

const SHORT: [&str; 6] = [
    "--set",
    "sim.duration_s=40",
    "--set",
    "sim.discard_s=10",
    "--set",
    "ship.speed_m_s=2",
];

fn polar(extra: &[&str]) -> Value {
    let mut a = vec!["polar", "--format", "json"];
    a.extend_from_slice(&SHORT);
    a.extend_from_slice(extra);
    json(&a)
}

fn run(sets: &[String]) -> Value {
    let mut a: Vec<&str> = vec!["run", "--format", "json"];
    a.extend_from_slice(&SHORT);
    for s in sets {
        a.extend_from_slice(&["--set", s]);
    }
    let (code, out, err) = kiteloop(&a);
    assert!(code == 0 || code == 3, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn rows_equal_kiteloop_run_bit_for_bit_and_the_best_placement_is_the_best() {
    let v = polar(&[
        "--wind-angles",
        "0:90:2",
        "--best",
        "path.offset_azimuth_deg=-20:20:3",
    ]);
    let rows = v["rows"].as_array().unwrap();
    let runs = v["runs"].as_array().unwrap();
    assert_eq!((rows.len(), runs.len()), (4, 12));
    for row in rows {
        assert_eq!(row["flew"], true, "{row}");
        let (angle, dir) = (row["wind_angle_deg"].as_f64().unwrap(), &row["direction"]);
        let place = row["placement"].as_f64().unwrap();
        let r = run(&[
            format!("wind.angle_deg={angle}"),
            format!("path.direction={}", dir.as_str().unwrap()),
            format!("path.offset_azimuth_deg={place}"),
        ]);
        for k in [
            "forward_mean_n",
            "side_mean_n",
            "up_mean_n",
            "mean_traction_n",
            "heel_moment_mean_nm",
            "del_n",
            "theory_mean_n",
        ] {
            // serde_json round-trips f64 exactly: equal text is equal bits.
            assert_eq!(row[k], r[k], "δ {angle} {dir} at {place}: {k}");
        }
        assert_eq!(row["loops"], r["cycles"]);
        // No other placement of the group pushes the ship forward more.
        let group = runs.iter().filter(|x| {
            x["values"]["wind.angle_deg"] == row["wind_angle_deg"] && &x["direction"] == dir
        });
        for x in group {
            assert!(x["forward_mean_n"].as_f64() <= row["forward_mean_n"].as_f64());
        }
    }
    // Beam wind pulls sideways, full downwind forward.
    assert!(rows[0]["forward_mean_n"].as_f64().unwrap() > 500.0);
    assert!(rows[2]["side_mean_n"].as_f64().unwrap() > 500.0);
}

#[test]
fn shards_add_up_to_the_whole_polar() {
    let extra = [
        "--wind-angles",
        "0:120:3",
        "--best",
        "path.offset_azimuth_deg=-10:10:2",
    ];
    let whole = polar(&extra);
    let mut union: Vec<Value> = (1..=4)
        .flat_map(|i| {
            let s = format!("{i}/4");
            let mut e = extra.to_vec();
            e.extend_from_slice(&["--shard", &s]);
            polar(&e)["rows"].as_array().unwrap().clone()
        })
        .collect();
    union.sort_by_key(|r| r["index"].as_u64().unwrap());
    assert_eq!(Value::Array(union), whole["rows"]);
}

#[test]
fn no_flight_is_marked_never_a_zero_and_the_plot_is_drawn() {
    // Under the course reference the figure stays astern: with the wind from ahead it
    // cannot fly.
    let svg = std::env::temp_dir().join(format!("kiteloop-polar-{}.svg", std::process::id()));
    let mut a = vec![
        "polar",
        "--wind-angles",
        "0:180:2",
        "--set",
        "path.offset_reference=course",
        "--format",
        "csv",
        "--plot",
        svg.to_str().unwrap(),
    ];
    a.extend_from_slice(&SHORT);
    let (code, csv, err) = kiteloop(&a);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 5, "{csv}");
    assert!(lines[0].starts_with("index,wind_angle_deg,direction,model,placement,flew"));
    for l in &lines[3..] {
        assert!(l.contains(",false,,,,,,,,"), "{l}");
    }
    assert!(lines[1].contains(",true,"));
    let plot = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "kN",
        "down-loops, seed",
        "up-loops, seed",
        "off the bow",
        "90°",
    ] {
        assert!(plot.contains(label), "the plot lacks {label:?}");
    }
    std::fs::remove_file(&svg).ok();
}

#[test]
fn bad_input_exits_2_naming_the_flag_and_the_range() {
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--wind-angles", "0:200:3"],
            &["--wind-angles", "[-180, 180]"],
        ),
        (
            &["--wind-angles", "-190:0:3"],
            &["--wind-angles", "[-180, 180]"],
        ),
        (
            &["--wind-angles", "0:90:1"],
            &["--wind-angles", "allowed 2 to 200"],
        ),
        (&["--wind-angles", "0:90"], &["--wind-angles", "LO:HI:N"]),
        (
            &["--wind-angles", "0:90:2", "--best", "path.direction=0:1:2"],
            &["--best", "not a real-valued key"],
        ),
        (
            &["--wind-angles", "0:90:2", "--best", "path.points=3:9:2"],
            &["--best", "not a real-valued key"],
        ),
        (
            &[
                "--wind-angles",
                "0:90:2",
                "--best",
                "path.offset_azimuth_deg=-90:0:3",
            ],
            &["--best", "out of range"],
        ),
        (
            &["--wind-angles", "0:90:2", "--set", "wind.angle_deg=10"],
            &["--set wind.angle_deg"],
        ),
        (&["--wind-angles", "0:90:2", "--shard", "3/2"], &["--shard"]),
    ];
    for (args, want) in cases {
        let mut a = vec!["polar"];
        a.extend_from_slice(args);
        let (code, out, err) = kiteloop(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        for w in *want {
            assert!(err.contains(w), "{args:?}: {err}");
        }
        assert!(out.is_empty());
    }
}

/// At δ = 0 and v_s = 0 the reported forward mean is the phase average of T sinΘ cosΦ
/// recomputed from the step CSV's traction and angles: periods start at the rows whose
/// phase is 0 (the kite at the phase origin), those after the discarded start count, each
/// period's samples are split evenly into the bins, and the bins are averaged.
#[test]
fn the_forward_mean_is_the_phase_average_of_the_step_csv() {
    let dir = std::env::temp_dir().join(format!("kiteloop-towing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("steps.csv");
    let (code, out, err) = kiteloop(&[
        "run",
        "--format",
        "json",
        "--set",
        "sim.duration_s=40",
        "--set",
        "sim.discard_s=10",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let r: Value = serde_json::from_str(&out).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (ct, cth, cph, ctr, cphase, cfw) = (
        col("time_s"),
        col("theta_deg"),
        col("phi_deg"),
        col("traction_n"),
        col("phase"),
        col("forward_n"),
    );
    let bins = 100;
    let (mut sums, mut loops) = (vec![0.0; bins], 0);
    let mut current: Option<Vec<f64>> = None;
    for l in lines {
        let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        let (st, cp) = (f[cth].to_radians().sin(), f[cph].to_radians().cos());
        let fw = f[ctr] * st * cp;
        assert!((fw - f[cfw]).abs() < 2e-3, "{fw} vs {}", f[cfw]);
        if f[cphase] == 0.0 {
            let record = f[ct] >= 10.0;
            if let (Some(c), true) = (current.take(), record) {
                let n = c.len();
                for (b, s) in sums.iter_mut().enumerate() {
                    let (lo, hi) = (b * n / bins, (b + 1) * n / bins);
                    *s += c[lo..hi].iter().sum::<f64>() / (hi - lo) as f64;
                }
                loops += 1;
            }
            current = record.then(Vec::new);
        }
        if let Some(c) = current.as_mut() {
            c.push(fw);
        }
    }
    assert_eq!(loops, r["cycles"].as_u64().unwrap() as usize);
    let mean = sums.iter().sum::<f64>() / (bins * loops) as f64;
    let want = r["forward_mean_n"].as_f64().unwrap();
    assert!(
        (mean - want).abs() < 1e-5 * want,
        "from the CSV {mean} vs reported {want}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Off downwind the verdict judges the forward pull; full downwind it is about the traction
/// as before. `sweep --metric forward` ranks by the forward pull.
#[test]
fn compare_judges_the_forward_pull_off_downwind_and_sweep_ranks_by_it() {
    let short = ["--set", "sim.duration_s=40", "--set", "sim.discard_s=10"];
    let mut a = vec!["compare", "--format", "json", "--set", "wind.angle_deg=60"];
    a.extend_from_slice(&short);
    let v = json(&a);
    assert_eq!(v["quantity"], "forward");
    let text = v["verdict"].as_str().unwrap();
    assert!(text.contains("kN forward"), "{text}");
    let (d, u) = (&v["down"]["forward_mean_n"], &v["up"]["forward_mean_n"]);
    let want = (d.as_f64().unwrap() / u.as_f64().unwrap() - 1.0) * 100.0;
    assert_eq!(v["difference_pct"].as_f64().unwrap(), want);
    let mut a = vec!["compare", "--format", "json"];
    a.extend_from_slice(&short);
    let v = json(&a);
    assert_eq!(v["quantity"], "traction");
    assert!(!v["verdict"].as_str().unwrap().contains("forward"));

    let mut a = vec![
        "sweep",
        "--vary",
        "path.offset_azimuth_deg=-30:0:2",
        "--set",
        "wind.angle_deg=90",
        "--metric",
        "forward",
    ];
    a.extend_from_slice(&short);
    let (code, out, err) = kiteloop(&a);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("most forward pull, down-loops, seed")
            && out.contains("path.offset_azimuth_deg = -30"),
        "{out}"
    );
}
