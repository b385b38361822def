//! A seeded fuzzer of whole configurations. Each draws values for keys of the key table
//! (`src/sim/keys.rs`) — inside and outside their ranges, at open bounds, garbage text, NaN
//! and infinities, wrong JSON types, unknown keys, cross-field conflicts — and sends them
//! through the CLI's two ways in (`--set KEY=VALUE` text and a JSON config file, possibly
//! mangled), then, if accepted, flies a short run on a step budget. What must hold:
//!
//! - nothing panics, nothing hangs (every run is at most [`STEP_BUDGET`] steps);
//! - a value inside its key's range is accepted, one outside is rejected naming the key, and
//!   a rejected `--set` leaves the parameters unchanged;
//! - every validation error names one of the keys the configuration changed;
//! - every accepted run gives finite outputs at every step, or stops with a crash that has a
//!   reason.
//!
//! `cargo test --test fuzz` runs 5 000 configurations; `cargo test --release --test fuzz --
//! --ignored` runs 100 000. Configuration `i` depends only on `i`: a failure prints its index
//! and its whole input, and `FUZZ_ONLY=i` replays it alone.
#![cfg(not(target_arch = "wasm32"))]

mod draw;

use draw::{describe, draw, Input};
use kiteloop::sim::keys::{self, specs};
use kiteloop::sim::{Params, Simulation, StepOutput};

use std::panic::{catch_unwind, AssertUnwindSafe};

/// Most steps one accepted configuration is flown.
const STEP_BUDGET: u64 = 2000;

/// What one configuration did.
#[derive(Default)]
struct Tally {
    rejected: usize,
    flown: usize,
    crashed: usize,
    steps: u64,
}

/// Check configuration `input` (see the module doc); returns whether it was accepted,
/// flown and crashed.
fn check(input: &Input, tally: &mut Tally) {
    let changed: Vec<String> = match input {
        Input::Sets(es) | Input::Json(es, _) => es.iter().map(|e| e.key.clone()).collect(),
        Input::Mangled(_) => Vec::new(),
    };
    let result: Result<Params, keys::ParamErrors> = match input {
        Input::Sets(es) => {
            let mut p = Params::default();
            for e in es {
                let before = p.clone();
                match keys::set_text(&mut p, &e.key, &e.text) {
                    Ok(()) => assert!(e.valid, "accepted {}={:?}", e.key, e.text),
                    Err(err) => {
                        assert!(!e.valid, "rejected {}={:?}: {err}", e.key, e.text);
                        assert!(err.to_string().contains(&e.key), "{err}");
                        assert_eq!(p, before, "a rejected --set changed the parameters");
                    }
                }
            }
            if es.iter().any(|e| !e.valid) {
                return tally.rejected += 1;
            }
            keys::validate(&p).map(|()| p)
        }
        Input::Json(es, text) => {
            let r = keys::params_from_json_str(text);
            let bad: Vec<&str> = es
                .iter()
                .filter(|e| !e.valid)
                .map(|e| e.key.as_str())
                .collect();
            if !bad.is_empty() {
                let errs = r.expect_err("a config with bad entries is rejected");
                let mut named: Vec<&str> = errs.0.iter().map(|e| e.key.as_str()).collect();
                named.sort();
                let mut want = bad.clone();
                want.sort();
                assert_eq!(named, want, "each bad entry named once: {errs}");
                return tally.rejected += 1;
            }
            r
        }
        Input::Mangled(text) => {
            let r = keys::params_from_json_str(text);
            if let Err(errs) = &r {
                assert!(!errs.0.is_empty());
                for e in &errs.0 {
                    // The key's last part, as the file spells it (escaped).
                    let last = e.key.rsplit('.').next().unwrap_or(&e.key);
                    let spelled = serde_json::to_string(last).expect("a string serialises");
                    let named = e.key == "(file)"
                        || keys::spec(&e.key).is_some()
                        || text.contains(spelled.trim_matches('"'));
                    assert!(named, "error names no key of the file: {e}");
                    assert!(e.to_string().contains(&e.key), "{e}");
                }
            }
            r
        }
    };
    let p = match result {
        Ok(p) => p,
        Err(errs) => {
            assert!(!errs.0.is_empty());
            for e in &errs.0 {
                let text = e.to_string();
                assert!(
                    text.contains(&e.key) && keys::spec(&e.key).is_some()
                        || e.key == "(file)"
                        || matches!(input, Input::Mangled(_)),
                    "{text}"
                );
                if !changed.is_empty() {
                    assert!(
                        changed.iter().any(|k| text.contains(k.as_str())),
                        "a cross-field error names none of the changed keys {changed:?}: {text}"
                    );
                }
            }
            return tally.rejected += 1;
        }
    };
    fly(p, tally);
}

fn finite_output(o: &StepOutput) -> bool {
    let scalars = [
        o.time_s,
        o.theta_rad,
        o.phi_rad,
        o.height_m,
        o.traction_n,
        o.apparent_wind_m_s,
        o.wind_at_kite_m_s,
        o.kite_speed_m_s,
        o.cl,
        o.cd,
        o.roll_rad,
        o.yaw_rate_rad_s,
        o.drift_angle_rad,
        o.tracking_error_m,
        o.heading_error_rad,
        o.roll_rate_rad_s,
    ];
    let vectors = [o.position, o.velocity, o.apparent_wind];
    scalars.iter().all(|x| x.is_finite())
        && vectors
            .iter()
            .chain(&o.forces.to_array())
            .all(|v| v.is_finite())
}

/// Fly accepted parameters for at most [`STEP_BUDGET`] steps.
fn fly(p: Params, tally: &mut Tally) {
    let mut sim = Simulation::new(p.clone()).expect("validated parameters build a simulation");
    tally.flown += 1;
    if let Some(c) = sim.crashed() {
        // An unusable start is reported as a crash at t = 0.
        assert!(c.time_s == 0.0 && c.at_start, "{c:?}");
        tally.crashed += 1;
        return;
    }
    assert!(
        finite_output(sim.output()),
        "initial output {:?}",
        sim.output()
    );
    for _ in 0..STEP_BUDGET {
        match sim.step() {
            Ok(o) => assert!(finite_output(o), "{o:?}"),
            Err(c) => {
                assert!(c.time_s.is_finite() && c.time_s > 0.0, "{c:?}");
                assert!(!c.at_start, "{c:?}");
                tally.crashed += 1;
                break;
            }
        }
    }
    tally.steps += sim.steps();
    let s = sim.summary();
    assert!(s.curve.iter().all(|x| x.is_finite()), "{:?}", s.curve);
    if let Some(st) = s.stats {
        let xs = [st.mean_n, st.max_n, st.min_n, st.amplitude_n, st.period_s];
        assert!(xs.iter().all(|x| x.is_finite()), "{st:?}");
    }
}

fn fuzz(range: std::ops::Range<u64>) {
    let only: Option<u64> = std::env::var("FUZZ_ONLY").ok().and_then(|s| s.parse().ok());
    let start = std::time::Instant::now();
    let mut tally = Tally::default();
    let mut touched = vec![false; specs().len()];
    for i in range.clone() {
        if only.is_some_and(|o| o != i) {
            continue;
        }
        let input = draw(i);
        if let Input::Sets(es) | Input::Json(es, _) = &input {
            for e in es {
                if let Some(j) = specs().iter().position(|s| s.key == e.key) {
                    touched[j] = true;
                }
            }
        }
        let outcome = catch_unwind(AssertUnwindSafe(|| check(&input, &mut tally)));
        if let Err(panic) = outcome {
            let msg = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            panic!(
                "configuration {i} (replay: FUZZ_ONLY={i}) failed: {msg}\ninput: {}",
                describe(&input)
            );
        }
    }
    eprintln!(
        "fuzz {range:?}: {} rejected, {} flown ({} crashed), {} steps, {:.1} s",
        tally.rejected,
        tally.flown,
        tally.crashed,
        tally.steps,
        start.elapsed().as_secs_f64()
    );
    if only.is_none() {
        let missed: Vec<_> = specs()
            .iter()
            .zip(&touched)
            .filter(|(_, t)| !**t)
            .map(|(s, _)| s.key)
            .collect();
        assert!(missed.is_empty(), "keys never drawn: {missed:?}");
        assert!(
            tally.flown * 5 > range.count(),
            "too few configurations flown"
        );
    }
}

#[test]
fn fuzz_5000_configurations() {
    fuzz(0..5000);
}

#[test]
#[ignore = "100 000 configurations: run in release (cargo test --release --test fuzz -- --ignored)"]
fn fuzz_100000_configurations() {
    fuzz(0..100_000);
}
