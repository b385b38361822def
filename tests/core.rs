//! Whole-run properties of the simulation core. Runs natively (`cargo test`) and compiled to
//! wasm32 under Node.js (`wasm-bindgen-test-runner`), so the browser computes what is checked.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod fixtures;
mod pinned;

use fixtures::{flown, params};

use kiteloop::sim::dynamics::{ix, rk4_step, Consts, State};
use kiteloop::sim::keys::{self, set_text, validate};
use kiteloop::sim::{CrashReason, Direction, Model, Params, Simulation};

fn run_stats(p: Params) -> kiteloop::sim::PhaseStats {
    flown(p).stats.expect("loops completed")
}

#[test]
fn energy_is_conserved_without_aerodynamics() {
    // Spherical pendulum: aerodynamics, line drag and controller off, 100 s at dt = 1 ms.
    // A buoyant kite (ρV > m_g) hangs upwards, so the pendulum swings about the zenith.
    let p = params(&[
        ("sim.aerodynamics", "false"),
        ("sim.line_drag", "false"),
        ("controller.enabled", "false"),
        ("kite.volume_m3", "5"),
    ]);
    let mut sim = Simulation::new(p).expect("valid");
    sim.set_state([0.6, 0.3, 0.2, 0.5, 0.0, 0.0, 0.0]);
    let e0 = sim.energy();
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        sim.run_for(1.0, |_| {}).expect("pendulum does not crash");
        worst = worst.max(((sim.energy() - e0) / e0).abs());
    }
    println!("relative energy drift over 100 s: {worst:e}");
    assert!(worst < 1e-6, "relative energy drift {worst:e}");
}

fn integrate(dt: f64, t_end: f64) -> State {
    // Houska–Diehl coefficients: the seed model's |ψ̇_b| (eq. 5) has a kink at ψ̇_b = 0 that
    // spoils the asymptotic order whenever the yaw rate changes sign within the window.
    let p = params(&[("controller.enabled", "false"), ("model", "houska-diehl")]);
    let c = Consts::new(&p);
    // The simulation's consistent start (on the path, heading into the apparent wind).
    let mut s: State = *Simulation::new(p).expect("valid").state();
    let n = (t_end / dt).round() as usize;
    for _ in 0..n {
        rk4_step(&c, &mut s, 0.02, dt);
    }
    s
}

#[test]
fn rk4_is_fourth_order() {
    // Full aerodynamic model, fixed roll rate, 2 s: error against dt = 0.25 ms falls ≈16× per
    // halving of dt (8, 4, 2 ms; the yaw mode has ω·dt ≤ 0.17 there).
    let reference = integrate(0.00025, 2.0);
    let err = |dt: f64| {
        let s = integrate(dt, 2.0);
        (0..4)
            .map(|i| (s[i] - reference[i]).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2, e3) = (err(0.008), err(0.004), err(0.002));
    let (r1, r2) = (e1 / e2, e2 / e3);
    println!("errors {e1:e} {e2:e} {e3:e}, ratios {r1} {r2}");
    assert!(
        (12.0..20.0).contains(&r1),
        "ratio {r1} (errors {e1:e} {e2:e})"
    );
    assert!(
        (12.0..20.0).contains(&r2),
        "ratio {r2} (errors {e2:e} {e3:e})"
    );
}

#[test]
fn runs_are_bit_identical() {
    let p = params(&[("sim.duration_s", "30"), ("sim.discard_s", "5")]);
    let run = || {
        let mut sim = Simulation::new(p.clone()).expect("valid");
        let mut trace = Vec::new();
        sim.run_for(30.0, |o| trace.push(o.traction_n.to_bits()))
            .expect("flies");
        (trace, *sim.state())
    };
    let (a, sa) = run();
    let (b, sb) = run();
    assert_eq!(a.len(), 30_000);
    assert!(a == b, "traces differ");
    assert_eq!(sa.map(f64::to_bits), sb.map(f64::to_bits));
}

/// Mean colatitude rate when the kite is nearest the phase origin (the centre crossing).
fn crossing_theta_rate(dir: &str) -> (f64, usize) {
    let p = params(&[("path.direction", dir)]);
    let mut sim = Simulation::new(p).expect("valid");
    sim.run_for(60.0, |_| {}).expect("flies");
    let origin = sim.path().phase_origin;
    let (mut sum, mut n) = (0.0, 0);
    for _ in 0..60_000 {
        let out = *sim.step().expect("flies");
        if out.tracking_error_m < 5.0 && sim.nearest_index() == origin {
            sum += sim.state()[ix::THETA_DOT];
            n += 1;
        }
    }
    (sum / n.max(1) as f64, n)
}

#[test]
fn down_loop_climbs_and_up_loop_descends_through_the_centre() {
    let (down, n_down) = crossing_theta_rate("down");
    let (up, n_up) = crossing_theta_rate("up");
    assert!(n_down > 5 && n_up > 5, "{n_down} {n_up}");
    // Θ decreases (climb) by at least 0.05 rad/s ≈ 5 m/s vertical at r = 100 m.
    assert!(down < -0.05, "down-loop Θ̇ at the crossing = {down}");
    assert!(up > 0.05, "up-loop Θ̇ at the crossing = {up}");
}

#[test]
fn controller_tracks_the_figure() {
    for dir in ["down", "up"] {
        let mut sim = Simulation::new(params(&[("path.direction", dir)])).expect("valid");
        sim.run_for(50.0, |_| {}).expect("flies");
        let (mut sq, mut n, mut worst) = (0.0, 0, 0.0f64);
        sim.run_for(100.0, |o| {
            sq += o.tracking_error_m * o.tracking_error_m;
            n += 1;
            worst = worst.max(o.tracking_error_m);
        })
        .expect("flies");
        let rms = (sq / n as f64).sqrt();
        // The figure is 70 m wide and 26 m tall on the sphere.
        assert!(rms < 3.0, "{dir}: RMS tracking error {rms:.2} m");
        assert!(worst < 10.0, "{dir}: worst tracking error {worst:.2} m");
    }
}

/// The loop clock on a real run: the phase runs 0 → 1 once per loop, the turns sit around
/// the path's eighths (slower than the straights, so a little wider), and the tracker keeps
/// the kite within a metre of the figure at the paper's conditions.
#[test]
fn phase_turns_and_tracking_error_of_a_real_run() {
    let mut sim = Simulation::new(params(&[("sim.duration_s", "60"), ("sim.discard_s", "20")]))
        .expect("valid");
    let (mut wraps, mut last) = (0, 0.0);
    let s = sim.run_to_end(
        |o| {
            assert!((0.0..1.0).contains(&o.phase), "phase {}", o.phase);
            if o.phase + 0.5 < last {
                wraps += 1;
            }
            last = o.phase;
        },
        |_| {},
    );
    let cycles = s.stats.as_ref().expect("loops").cycles;
    assert!(
        wraps >= cycles && wraps <= cycles + 4,
        "{wraps} wraps, {cycles} loops"
    );
    let t = s.turns.expect("turns measured");
    let spans = [t.first, t.second];
    for (span, eighth) in spans.iter().zip([0.125, 0.625]) {
        assert!((span.start - eighth).abs() < 0.06, "{t:?}");
        let len = span.end - span.start;
        assert!(
            (0.2..0.35).contains(&len),
            "a turn takes a quarter or more: {t:?}"
        );
    }
    let rms = s.tracking_rms_m.expect("recorded steps");
    assert!(rms > 0.0 && rms < 1.0, "tracking RMS {rms} m");
}

#[test]
fn mean_traction_is_converged_in_dt() {
    // Shortened (300 s, 100 s discarded) for the test suite; the full case is in the bench
    // and `kiteloop study`.
    let base = [("sim.duration_s", "300"), ("sim.discard_s", "100")];
    let a = run_stats(params(&base));
    let b = run_stats(params(&[base[0], base[1], ("sim.dt_s", "0.0005")]));
    let rel = (a.mean_n - b.mean_n).abs() / a.mean_n;
    println!("dt 1 ms {} N, 0.5 ms {} N: {rel:e}", a.mean_n, b.mean_n);
    assert!(
        rel < 0.002,
        "dt 1 ms {} vs 0.5 ms {}: {rel:e}",
        a.mean_n,
        b.mean_n
    );
}

#[test]
fn centred_down_loop_gives_plausible_table4_numbers() {
    let s = run_stats(params(&[
        ("sim.duration_s", "300"),
        ("sim.discard_s", "100"),
    ]));
    assert!((1000.0..3000.0).contains(&s.mean_n), "{}", s.mean_n);
    assert!(s.max_n > s.mean_n && s.min_n < s.mean_n);
    assert!((4.0..12.0).contains(&s.period_s), "{}", s.period_s);
    assert!(s.cycles > 20);
}

#[test]
fn houska_diehl_pulls_harder_than_seed() {
    let base = [("sim.duration_s", "200"), ("sim.discard_s", "50")];
    let seed = run_stats(params(&base));
    let hd = run_stats(params(&[base[0], base[1], ("model", "houska-diehl")]));
    assert!(
        hd.mean_n > seed.mean_n * 1.2,
        "{} vs {}",
        hd.mean_n,
        seed.mean_n
    );
}

#[test]
fn a_kite_without_wind_crashes_with_a_reason() {
    let mut sim = Simulation::new(params(&[("wind.speed_ref_m_s", "0")])).expect("valid");
    let s = sim.run_to_end(
        |o| assert!(o.traction_n.is_finite() && o.height_m.is_finite()),
        |_| {},
    );
    let c = s.crashed.expect("falls");
    assert!(c.time_s > 0.0 && c.time_s < 60.0, "{}", c.time_s);
    // With almost no apparent wind eq. 5's s = sqrt(A/|w_a|) grows without bound, so the
    // coefficients leave their range before the kite reaches the water; the page still
    // blames the wind.
    assert!(
        matches!(
            c.reason,
            CrashReason::LeftHemisphere { .. }
                | CrashReason::HitWater { .. }
                | CrashReason::CoefficientsOutOfRange { .. }
        ),
        "{c}"
    );
    assert_eq!(
        kiteloop::sim::crash_cause(sim.params(), &c),
        kiteloop::sim::CrashCause::TooLittleWind
    );
    // The run stays stopped.
    assert!(sim.step().is_err());
    assert!(s.curve.iter().all(|v| v.is_finite()));
}

fn rejects(key: &str, value: &str) -> String {
    let mut p = Params::default();
    let err = match set_text(&mut p, key, value) {
        Err(e) => e.to_string(),
        Ok(()) => validate(&p)
            .expect_err(&format!("{key}={value} accepted"))
            .to_string(),
    };
    assert!(err.contains(key), "message names the key: {err}");
    assert!(err.contains(value.trim()), "message names the value: {err}");
    err
}

#[test]
fn validation_rejects_bad_values_with_key_value_and_range() {
    for (k, v) in [
        ("kite.mass_kg", "0"),
        ("kite.mass_kg", "-2"),
        ("kite.area_m2", "-5"),
        ("cable.length_m", "0"),
        ("kite.span_m", "NaN"),
        ("wind.speed_ref_m_s", "inf"),
        ("sim.dt_s", "0"),
        ("sim.dt_s", "-0.001"),
        ("sim.dt_s", "0.5"),
        ("path.centre_colatitude_deg", "0"),
        ("path.centre_colatitude_deg", "90"),
        ("path.points", "2"),
        ("path.direction", "sideways"),
        ("model", "magic"),
        ("controller.kp", "banana"),
        ("cable.radial_drag", "maybe"),
    ] {
        let e = rejects(k, v);
        assert!(
            e.contains("allowed") || e.contains("must"),
            "message gives the allowed range: {e}"
        );
    }
}

#[test]
fn cross_field_rules_are_checked() {
    let mut p = Params::default();
    set_text(&mut p, "sim.discard_s", "1000").unwrap();
    let e = validate(&p).unwrap_err().to_string();
    assert!(
        e.contains("sim.discard_s") && e.contains("sim.duration_s"),
        "{e}"
    );
    let mut p = Params::default();
    set_text(&mut p, "path.centre_colatitude_deg", "85").unwrap();
    let e = validate(&p).unwrap_err().to_string();
    assert!(e.contains("path.height_deg") && e.contains("90"), "{e}");
    assert!(Simulation::new(p).is_err());
}

#[test]
fn time_step_and_step_budget_are_bounded() {
    for v in ["1e-320", "9e-6", "0.011"] {
        let e = rejects("sim.dt_s", v);
        assert!(e.contains("allowed [0.00001, 0.01] s"), "{e}");
    }
    for v in ["0.00001", "0.01"] {
        let p = params(&[("sim.dt_s", v)]);
        validate(&p).unwrap();
    }
    // 24 simulated hours at the paper's 1 ms fit the budget; 10 µs for 86400 s does not.
    validate(&params(&[("sim.duration_s", "86400")])).unwrap();
    let p = params(&[("sim.dt_s", "0.00001"), ("sim.duration_s", "86400")]);
    let e = validate(&p).unwrap_err();
    assert_eq!(e.0.len(), 1, "{e}");
    assert_eq!(e.0[0].key, "sim.duration_s");
    let e = e.to_string();
    assert!(
        e.contains("86400") && e.contains("sim.dt_s = 0.00001") && e.contains("at most 1e8"),
        "{e}"
    );
    const { assert!(keys::MAX_RUN_STEPS >= 86.4e6) };
}

#[test]
fn unknown_keys_get_the_nearest_suggestion() {
    let mut p = Params::default();
    let e = set_text(&mut p, "path.widht_deg", "30")
        .unwrap_err()
        .to_string();
    assert!(e.contains("path.width_deg"), "{e}");
    let e = set_text(&mut p, "wind.speed", "8").unwrap_err().to_string();
    assert!(e.contains("wind.speed_ref_m_s"), "{e}");
    assert_eq!(p, Params::default(), "nothing applied");
}

#[test]
fn json_config_accepts_nested_and_dotted_keys() {
    let p = keys::params_from_json_str(
        r#"{"model": "houska-diehl", "path": {"direction": "up"}, "wind.speed_ref_m_s": 8.5}"#,
    )
    .unwrap();
    assert_eq!(p.model, Model::HouskaDiehl);
    assert_eq!(p.path.direction, Direction::Up);
    assert_eq!(p.wind.speed_ref_m_s, 8.5);
    let e = keys::params_from_json_str(r#"{"kite": {"mass_kg": -1, "colour": "red"}}"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("kite.mass_kg") && e.contains("kite.colour"),
        "{e}"
    );
    // Every default survives a round trip through JSON.
    let text = serde_json::to_string(&Params::default()).unwrap();
    assert_eq!(
        keys::params_from_json_str(&text).unwrap(),
        Params::default()
    );
}

/// The centred down-loop of Table 4 (seed model, 1000 s, 200 s discarded), bit for bit. The
/// same constants hold natively and compiled to wasm32 (this file also runs under Node):
/// docs/MODEL.md, "Determinism", says what that takes. A change to the physics, the
/// integrator, the controller or the averaging changes them on purpose: re-pin them from
/// the failure message, and say why in the commit.
#[test]
fn centred_down_loop_fingerprint_is_pinned() {
    use kiteloop::sim::study::paper_cases;
    let (case, p) = paper_cases(&Params::default()).swap_remove(0);
    assert_eq!(
        (case.as_str(), p.path.direction, p.model),
        ("centred", Direction::Down, Model::Seed)
    );
    pinned::assert_pinned(p, PINNED_MEAN_BITS, PINNED_CURVE_HASH);
}

/// `f64::to_bits` of the centred down-loop's mean traction (≈ 1711 N).
const PINNED_MEAN_BITS: u64 = 0x409a_bc1d_002d_99b4;
/// FNV-1a of its 100-bin phase curve.
const PINNED_CURVE_HASH: u64 = 0x82ca_aa2d_2f83_9afd;

/// The DEL covers the same whole loops as the phase average: its counted time is the sum of
/// the averaged periods, and steps into an unfinished loop leave it unchanged (so the page,
/// paused anywhere, quotes the DEL the command line gives for a run that long).
#[test]
fn fatigue_covers_the_averaged_loops() {
    let p = params(&[("sim.duration_s", "120"), ("sim.discard_s", "20")]);
    let mut sim = Simulation::new(p).unwrap();
    sim.run_for(100.0, |_| {}).unwrap();
    let stats = sim.summary().stats.unwrap();
    let f = sim.fatigue();
    let averaged = stats.period_s * stats.cycles as f64;
    assert!(
        (f.counted_s - averaged).abs() < 1e-6,
        "{} vs {averaged}",
        f.counted_s
    );
    assert!(f.del_n > 500.0 && f.cycles > 10.0, "{f:?}");
    assert_eq!((stats.del_n, stats.rainflow_cycles), (f.del_n, f.cycles));
    let loops = stats.cycles;
    while sim.summary().stats.unwrap().cycles == loops {
        assert_eq!(sim.fatigue(), f);
        sim.run_for(0.5, |_| {}).unwrap();
    }
    assert_ne!(sim.fatigue(), f);
}

/// The DEL is the same number natively and in wasm (its powers are the `libm` crate's on
/// both; with `f64::powf`, glibc's and libm's, they once came out 1 ulp apart): pinned for a
/// short run of a 30° figure, the e2e Explore test's first row.
#[test]
fn del_is_pinned_across_platforms() {
    let p = params(&[
        ("path.width_deg", "30"),
        ("sim.duration_s", "60"),
        ("sim.discard_s", "20"),
    ]);
    let mut sim = Simulation::new(p).unwrap();
    let s = sim.run_to_end(|_| {}, |_| {});
    let st = s.stats.unwrap();
    assert_eq!(st.rainflow_cycles, 84.5);
    assert_eq!(st.del_n, 1258.8320802632088, "{:e}", st.del_n);
}
