//! Whole runs in the real wind (src/sim/turbulence.rs): the steady wind unchanged at
//! intensity 0, seeded turbulence deterministic to the bit, the operating gust, and the keys'
//! errors. Runs natively and compiled to wasm32 under Node.js, like tests/core.rs.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod fixtures;
mod pinned;

use fixtures::params;

use kiteloop::sim::keys::{self, set_text, validate};
use kiteloop::sim::turbulence::{WindNow, GUST_DURATION_S};
use kiteloop::sim::{Params, Simulation};

/// The traction of every step of the first `seconds`, as bits.
fn trace(p: Params, seconds: f64) -> Vec<u64> {
    let mut sim = Simulation::new(p).expect("valid");
    let mut out = Vec::new();
    sim.run_for(seconds, |o| out.push(o.traction_n.to_bits()))
        .expect("no crash");
    out
}

#[test]
fn intensity_zero_is_the_steady_wind_whatever_the_seed() {
    let steady = trace(Params::default(), 20.0);
    let seeded = trace(
        params(&[("wind.seed", "12345"), ("wind.turbulence_intensity", "0")]),
        20.0,
    );
    assert_eq!(steady, seeded);
    // A gust speed without a gust time is no gust.
    assert_eq!(steady, trace(params(&[("wind.gust_speed_m_s", "9")]), 20.0));
    let sim = Simulation::new(Params::default()).unwrap();
    assert_eq!(sim.wind_now(), WindNow::STEADY);
}

#[test]
fn a_seed_flies_the_same_bits_and_another_seed_another_run() {
    let p = |seed: &str| params(&[("wind.turbulence_intensity", "0.1"), ("wind.seed", seed)]);
    let a = trace(p("7"), 20.0);
    assert_eq!(a, trace(p("7"), 20.0));
    let b = trace(p("8"), 20.0);
    assert_ne!(a, b);
    assert_ne!(a, trace(Params::default(), 20.0));
}

/// The wind the kite meets is the turbulent one: its speed at the kite varies about the
/// profile's with about I of it.
#[test]
fn the_kite_meets_the_gusts() {
    let p = params(&[("wind.turbulence_intensity", "0.15"), ("wind.seed", "3")]);
    let mut sim = Simulation::new(p).unwrap();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for _ in 0..200 {
        sim.run_for(0.5, |_| {}).unwrap();
        let w = sim.wind_at_kite_m_s();
        lo = lo.min(w);
        hi = hi.max(w);
    }
    // Heights 20–50 m (w ≈ 6–7.4 m/s) alone span about 1.4 m/s; the gusts add I·w ≈ 1 m/s.
    assert!(hi - lo > 2.0, "{lo}–{hi} m/s");
}

/// Each step's output carries the true wind at the kite as of its start: the profile's speed
/// at the kite's height in the steady wind, the gusty one in a real wind.
#[test]
fn the_step_output_gives_the_wind_at_the_kite() {
    for intensity in ["0", "0.15"] {
        let p = params(&[("wind.turbulence_intensity", intensity), ("wind.seed", "3")]);
        let mut sim = Simulation::new(p).unwrap();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for _ in 0..2000 {
            let before = sim.wind_at_kite_m_s();
            let o = *sim.step().unwrap();
            assert_eq!(
                o.wind_at_kite_m_s.to_bits(),
                before.to_bits(),
                "at {} s",
                o.time_s
            );
            lo = lo.min(o.wind_at_kite_m_s);
            hi = hi.max(o.wind_at_kite_m_s);
        }
        assert!(lo > 4.0 && hi < 12.0, "{lo}–{hi} m/s at I = {intensity}");
    }
}

/// A turbulent run's fingerprint, pinned like the steady one (tests/core.rs): the centred
/// down-loop of Table 4 at intensity 0.1, seed 1, 1000 s. The same bits on wasm32.
#[test]
fn turbulent_run_fingerprint_is_pinned() {
    let p = params(&[("wind.turbulence_intensity", "0.1"), ("wind.seed", "1")]);
    pinned::assert_pinned(p, PINNED_TURBULENT_MEAN_BITS, PINNED_TURBULENT_CURVE_HASH);
}
/// `f64::to_bits` of the turbulent centred down-loop's mean traction (≈ 1739.9 N; the steady one is ≈ 1711.0 N).
const PINNED_TURBULENT_MEAN_BITS: u64 = 0x409b_2fb8_1dae_19f4;
/// FNV-1a of its 100-bin phase curve.
const PINNED_TURBULENT_CURVE_HASH: u64 = 0x9263_b2d1_0b16_b335;

/// The operating gust pulls the line harder for a few seconds and leaves the run as it was
/// before it started.
#[test]
fn the_operating_gust_jerks_the_line() {
    let t0 = 20.0;
    let gusty = params(&[("wind.gust_time_s", "20"), ("wind.gust_speed_m_s", "5")]);
    let a = trace(Params::default(), 40.0);
    let b = trace(gusty, 40.0);
    let i0 = (t0 / 1e-3) as usize;
    assert_eq!(a[..i0], b[..i0], "nothing changes before t0");
    let window = i0..i0 + (GUST_DURATION_S / 1e-3) as usize;
    let peak = |x: &[u64]| {
        x[window.clone()]
            .iter()
            .map(|&v| f64::from_bits(v))
            .fold(0.0, f64::max)
    };
    let (steady, gust) = (peak(&a), peak(&b));
    assert!(gust > 1.3 * steady, "{gust} vs {steady} N");
}

#[test]
fn bad_real_wind_is_named_with_its_range() {
    let mut p = Params::default();
    for bad in ["-0.01", "0.31", "1"] {
        let e = set_text(&mut p, "wind.turbulence_intensity", bad)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("wind.turbulence_intensity") && e.contains(bad) && e.contains("[0, 0.3]"),
            "{e}"
        );
    }
    for bad in ["1.5", "-3", "seven", "4294967296"] {
        let e = set_text(&mut p, "wind.seed", bad).unwrap_err().to_string();
        assert!(
            e.contains("wind.seed") && e.contains(bad) && e.contains("[0, 4294967295]"),
            "{e}"
        );
    }
    let e = keys::params_from_json_str(r#"{"wind": {"seed": 2.5}}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("wind.seed") && e.contains("2.5"), "{e}");
    let e = set_text(&mut p, "wind.gust_time_s", "-5")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("wind.gust_time_s") && e.contains("[-1, 1000000]"),
        "{e}"
    );
    assert_eq!(p, Params::default(), "nothing applied");
    // A gust after the run's end.
    set_text(&mut p, "wind.gust_time_s", "1500").unwrap();
    let e = validate(&p).unwrap_err();
    assert_eq!(e.0.len(), 1, "{e}");
    assert_eq!(e.0[0].key, "wind.gust_time_s");
    let e = e.to_string();
    assert!(e.contains("1500") && e.contains("[0, 1000)"), "{e}");
    set_text(&mut p, "sim.duration_s", "2000").unwrap();
    validate(&p).unwrap();
    assert!(Simulation::new(p).is_ok());
}

/// In a real wind the summary's standard error is the batch-means one (loops that meet the
/// same slow gust are not independent); in the steady wind it stays the per-loop one.
#[test]
fn the_standard_error_under_gusts_is_by_batch_means() {
    let short = [("sim.duration_s", "300"), ("sim.discard_s", "20")];
    let mut steady = Simulation::new(params(&short)).unwrap();
    let s = steady.run_to_end(|_| {}, |_| {}).stats.unwrap();
    let naive = s.loop_mean_sd_n / (s.cycles as f64).sqrt();
    assert_eq!(s.standard_error_n, naive);
    let mut kv = short.to_vec();
    kv.extend([("wind.turbulence_intensity", "0.1"), ("wind.seed", "2")]);
    let mut sim = Simulation::new(params(&kv)).unwrap();
    let s = sim.run_to_end(|_| {}, |_| {}).stats.unwrap();
    let batch = sim.averager().batch_standard_error_n();
    let (batches, len) = sim.averager().batch_means().batches();
    assert!(batches >= 8 && len >= 2, "{batches} batches of {len} loops");
    assert_eq!(s.standard_error_n, batch);
    assert!(batch > 0.0 && batch.is_finite());
}

/// "Gust now": a gust fired in a live run at its time now flies, from then on, exactly as a
/// run whose `wind.gust_time_s` was that time from the start; every run of the live run
/// (Compare's two directions) gets it at once, and a run with no gust speed fires none.
#[test]
fn a_gust_fired_now_flies_as_the_gust_of_its_time_from_the_start() {
    use kiteloop::sim::live::LiveCore;
    let gusty = params(&[("wind.turbulence_intensity", "0.05"), ("wind.seed", "2")]);
    let mut up = gusty.clone();
    up.path.direction = kiteloop::sim::Direction::Up;
    let mut live = LiveCore::new(&[gusty.clone(), up]).unwrap();
    live.advance(12_345, || false);
    let t0 = live.fire_gust().expect("a gust");
    assert_eq!(t0, live.sim().time());
    assert_eq!(live.run(1).gust_time_s(), Some(t0), "both directions");
    let mut fired = Vec::new();
    let mut sim = live.run(0).clone();
    sim.run_for(20.0, |o| fired.push(o.traction_n.to_bits()))
        .unwrap();
    let mut from_start = kiteloop::sim::live::live_params(&gusty);
    from_start.wind.gust_time_s = t0;
    let mut whole = Simulation::new(from_start).unwrap();
    let mut all = Vec::new();
    whole
        .run_for(t0 + 20.0, |o| all.push(o.traction_n.to_bits()))
        .unwrap();
    assert_eq!(fired[..], all[all.len() - fired.len()..], "the same bits");
    let mut calm = LiveCore::new(&[params(&[("wind.gust_speed_m_s", "0")])]).unwrap();
    calm.advance(100, || false);
    assert_eq!(calm.fire_gust(), None);
    assert_eq!(calm.sim().gust_time_s(), None);
}
