//! The paper's study (Table 4) as a regression test. The shortened study (300 s, 100 s
//! discarded) runs in every `cargo test`; the full one (1000 s, Table 3) is `#[ignore]`d and
//! run in CI with `--include-ignored` in release mode. Assertions encode the fidelity targets
//! that kiteloop meets today (docs/MODEL.md lists the ones it does not).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod fixtures;

use kiteloop::sim::study::{run_paper, StudyResult};
#[cfg(not(target_arch = "wasm32"))]
use kiteloop::sim::Params;

fn study(duration: &str, discard: &str) -> StudyResult {
    let base = fixtures::short(duration, discard, &[]);
    let threads = if cfg!(target_arch = "wasm32") { 1 } else { 2 };
    run_paper(&base, threads, |_| {}).expect("valid")
}

fn check(r: &StudyResult) {
    assert_eq!(r.cases.len(), 8);
    for c in &r.cases {
        assert!(
            c.run.crashed.is_none(),
            "{} {} {}: {:?}",
            c.case,
            c.run.direction,
            c.run.model,
            c.run.crashed
        );
        assert!(c.run.cycles >= 20, "{} cycles", c.run.cycles);
    }
    // Met: every mean within 10 % of Table 4 (the 3 % target is not met: −6 % to −9 %).
    for c in &r.comparison {
        assert!(
            c.mean_dev_pct.abs() < 10.0,
            "{} {}: mean {:+.2} %",
            c.case,
            c.direction,
            c.mean_dev_pct
        );
        assert!(
            c.mean_dev_pct < 0.0,
            "kiteloop's means sit below the paper's"
        );
    }
    // Met: the down-loop maxima within 10 %.
    for c in r.comparison.iter().filter(|c| c.direction == "down") {
        assert!(
            c.max_dev_pct.abs() < 10.0,
            "{} down: max {:+.2} %",
            c.case,
            c.max_dev_pct
        );
    }
    // The Houska–Diehl baseline pulls harder than the seed model in every case (paper §III-2).
    for case in ["centred", "off-centre"] {
        for dir in ["down", "up"] {
            let s = r.run(case, dir, "seed").unwrap().mean_traction_n;
            let h = r.run(case, dir, "houska-diehl").unwrap().mean_traction_n;
            assert!(h > 1.3 * s, "{case} {dir}: H-D {h} vs seed {s}");
        }
    }
    // Findings reproduced (indices into table4.json's `findings`): 0 mean down > up,
    // 2 centred ≈ 10–11 % above off-centre, 3 maxima on straights / minima in turns,
    // 5 off-centre centre-to-edge leg stronger. Not reproduced: 1 (amplitude order), 4 (mid-turn peak).
    for i in [0, 2, 3, 5] {
        let f = &r.findings[i];
        assert!(
            f.reproduced,
            "finding {i} regressed: {} — {}",
            f.finding().english(),
            f.evidence.english()
        );
    }
}

#[test]
fn shortened_paper_study_meets_its_targets() {
    check(&study("300", "100"));
}

#[test]
#[ignore = "full 8 × 1000 s study: run in release (CI does, with --include-ignored)"]
fn full_paper_study_meets_its_targets() {
    let r = study("1000", "200");
    check(&r);
    // The page's fixed colour scale tops out at the largest traction of these cases.
    let top = r
        .cases
        .iter()
        .map(|c| c.run.max_traction_n)
        .fold(0.0, f64::max);
    let scale = kiteloop::sim::study::PAPER_MAX_TRACTION_N;
    assert!(
        top <= scale && top > scale - 100.0,
        "largest paper-case traction {top} N vs the scale's top {scale} N"
    );
}

/// `kiteloop run --format json` with `--set` pairs, natively: (report, wall time in s).
#[cfg(not(target_arch = "wasm32"))]
fn cli_run(sets: &[&str]) -> (serde_json::Value, f64) {
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_kiteloop"));
    cmd.args(["run", "--format", "json"]);
    for s in sets {
        cmd.args(["--set", s]);
    }
    let start = std::time::Instant::now();
    let out = cmd.output().expect("the CLI runs");
    let wall = start.elapsed().as_secs_f64();
    assert!(
        out.status.success(),
        "{sets:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (serde_json::from_slice(&out.stdout).expect("JSON"), wall)
}

/// 24 simulated hours (8.64·10⁷ steps, the most [`kiteloop::sim::keys::MAX_RUN_STEPS`]
/// allows at 1 ms is 10⁸) fly without NaN, count their loops, and use the same peak memory
/// as a 1000 s run (within 5 %): nothing grows with the run's length.
#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore = "24 simulated hours (about a minute in release): CI's study stage runs it"]
fn a_day_long_run_keeps_its_memory_and_stays_finite() {
    // The reference: the largest peak of three 1000 s runs. A process's peak RSS varies by
    // a few 100 kB from run to run (3.89 to 4.11 MB seen), which alone once exceeded 5 %.
    let (short, short_wall) = (0..3)
        .map(|_| cli_run(&[]))
        .max_by_key(|(r, _)| r["peak_rss_bytes"].as_u64())
        .expect("three runs");
    let (day, day_wall) = cli_run(&["sim.duration_s=86400"]);
    eprintln!(
        "1000 s: {short_wall:.1} s wall, peak RSS {}; 86400 s: {day_wall:.1} s wall, peak RSS {}, {} loops",
        short["peak_rss_bytes"], day["peak_rss_bytes"], day["cycles"]
    );
    assert!(day["crashed"].is_null(), "{}", day["crashed"]);
    assert_eq!(day["steps"], 86_400_000);
    for k in [
        "mean_traction_n",
        "max_traction_n",
        "min_traction_n",
        "period_s",
    ] {
        let x = day[k].as_f64().unwrap_or(f64::NAN);
        assert!(x.is_finite() && x > 0.0, "{k} = {}", day[k]);
    }
    let curve = day["phase_curve_n"].as_array().expect("curve");
    assert!(curve.iter().all(|x| x.as_f64().is_some_and(f64::is_finite)));
    // About 7 s per loop, 200 s discarded: (86400 − 200) / 7 ≈ 12 000 loops.
    let loops = day["cycles"].as_u64().unwrap();
    assert!((10_000..14_000).contains(&loops), "{loops} loops");
    let (a, b) = (&short["peak_rss_bytes"], &day["peak_rss_bytes"]);
    if let (Some(a), Some(b)) = (a.as_u64(), b.as_u64()) {
        let growth = b as f64 / a as f64 - 1.0;
        // One-sided: growth is what must not happen (a few 100 kB of page-fault noise on a
        // ~3.5 MB process go either way).
        assert!(
            growth < 0.05,
            "peak RSS {a} → {b} bytes ({:+.1} %)",
            growth * 100.0
        );
    }
}

/// The Explore tab's quick run is what `kiteloop study duration` measures, not a guess: the
/// shortest (duration, discard) whose mean stays within 0.3 % of the 1000 s run's in all
/// eight paper cases. Release mode (CI's study stage): 48 runs of 1000 s.
#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore]
fn the_quick_run_is_the_shortest_within_tolerance() {
    use kiteloop::sim::studies::{duration_jobs, judge_durations, trace, DURATION_TOLERANCE_PCT};
    use kiteloop::sim::sweep::{QUICK_DISCARD_S, QUICK_DURATION_S};
    let base = Params::default();
    let jobs = duration_jobs(&base);
    use rayon::prelude::*;
    let traces: Vec<_> = jobs.par_iter().map(|(c, p, d)| trace(c, p, *d)).collect();
    let s = judge_durations(&traces, &base);
    assert_eq!(s.reference_n.len(), 8);
    let best = s.best.clone().expect("some discard settles");
    assert_eq!(
        (best.shortest_s, best.discard_s),
        (Some(QUICK_DURATION_S), QUICK_DISCARD_S),
        "update sim::sweep::QUICK_* to the measurement: {s:?}"
    );
    assert!(best.max_dev_pct.unwrap() <= DURATION_TOLERANCE_PCT);
}

/// The ship's quick run is long enough by the same measure: on a ship at 5 m/s
/// (`kiteloop study duration-ship`) every case's mean at 120 s with 40 s discarded and
/// later stays within 0.3 % of the 1000 s run's, and the run averages at least two loops
/// and a spare of the slowest case, so that a polar's placement is decided by whole
/// loops. Release mode (CI's study stage): 42 runs of 1000 s.
#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore]
fn the_ship_s_quick_run_is_within_tolerance_and_holds_whole_loops() {
    use kiteloop::sim::studies::{
        judge_durations, ship_cases, ship_duration_jobs, trace, DURATION_TOLERANCE_PCT,
    };
    use kiteloop::sim::sweep::{SLOW_LOOPS_DISCARD_S, SLOW_LOOPS_DURATION_S};
    use kiteloop::sim::sweep_row::MIN_PLACEMENT_LOOPS;
    use kiteloop::sim::Simulation;
    use rayon::prelude::*;
    let base = Params::default();
    let jobs = ship_duration_jobs(&base);
    let traces: Vec<_> = jobs.par_iter().map(|(c, p, d)| trace(c, p, *d)).collect();
    let s = judge_durations(&traces, &base);
    assert_eq!(
        s.reference_n.len(),
        6,
        "every ship case flies 1000 s: {s:?}"
    );
    let row = s
        .rows
        .iter()
        .find(|r| r.discard_s == SLOW_LOOPS_DISCARD_S)
        .expect("the ship's discard is one the study tries");
    let shortest = row.shortest_s.expect("settles");
    assert!(shortest <= SLOW_LOOPS_DURATION_S, "{row:?}");
    assert!(row.max_dev_pct.unwrap() <= DURATION_TOLERANCE_PCT);
    let slowest = ship_cases(&base)
        .iter()
        .map(|(_, p)| {
            let mut sim = Simulation::new(p.clone()).unwrap();
            sim.run_to_end(|_| {}, |_| {})
                .stats
                .expect("loops")
                .period_s
        })
        .fold(0.0, f64::max);
    let window = SLOW_LOOPS_DURATION_S - SLOW_LOOPS_DISCARD_S;
    assert!(
        window >= (MIN_PLACEMENT_LOOPS + 1) as f64 * slowest,
        "{window} s against loops of {slowest} s"
    );
}

/// The figure-size grid at the quick run: the paper's own figure is a usable row equal to a
/// plain run, the best figure beats it, and the paper's claim ("down-loops pull more but
/// swing more") is counted, not assumed.
#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore]
fn figure_size_study_finds_a_figure_that_beats_the_papers() {
    use kiteloop::sim::studies::{figure_size_spec, judge_figures};
    use kiteloop::sim::sweep::{run_parallel, QUICK_DISCARD_S, QUICK_DURATION_S};
    let mut base = Params::default();
    base.sim.duration_s = QUICK_DURATION_S;
    base.sim.discard_s = QUICK_DISCARD_S;
    let spec = figure_size_spec();
    let points = spec.points(&base).unwrap();
    let rows = run_parallel(&points, &spec.keys(), 2, |_, _| {});
    let v = judge_figures(&rows, &base);
    for d in &v.per_direction {
        let paper = d.paper.as_ref().expect("the paper's figure is on the grid");
        assert!(paper.usable(), "{paper:?}");
        let mut p = base.clone();
        p.path.direction = if d.direction == "down" {
            kiteloop::sim::Direction::Down
        } else {
            kiteloop::sim::Direction::Up
        };
        let mut sim = kiteloop::sim::Simulation::new(p).unwrap();
        let s = sim.run_to_end(|_| {}, |_| {});
        assert_eq!(paper.mean_traction_n, s.stats.unwrap().mean_n);
        assert!(d.gain_pct.unwrap() > 0.0, "{d:?}");
    }
    assert!(v.both_flew >= 10, "{v:?}");
    assert!(v.paper_claim_holds <= v.down_pulls_more);
}
