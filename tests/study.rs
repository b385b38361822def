//! The paper's study (Table 4) as a regression test. The shortened study (300 s, 100 s
//! discarded) runs in every `cargo test`; the full one (1000 s, Table 3) is `#[ignore]`d and
//! run in CI with `--include-ignored` in release mode. Assertions encode the fidelity targets
//! that kiteloop meets today (docs/MODEL.md lists the ones it does not).

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use kiteloop::sim::keys::set_text;
use kiteloop::sim::study::{run_paper, StudyResult};
use kiteloop::sim::Params;

fn study(duration: &str, discard: &str) -> StudyResult {
    let mut base = Params::default();
    set_text(&mut base, "sim.duration_s", duration).unwrap();
    set_text(&mut base, "sim.discard_s", discard).unwrap();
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
            f.finding, f.evidence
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
    check(&study("1000", "200"));
}
