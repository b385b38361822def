//! The pull at the ship (frame, mirror symmetry, the placement's reference) and the
//! quasi-steady crosswind law's limit, on short runs of the simulation core.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod fixtures;

use kiteloop::sim::report::RunReport;
use kiteloop::sim::{Params, Simulation};

/// A 60 s run, 20 s discarded, with `kv` set.
fn params(kv: &[(&str, &str)]) -> Params {
    fixtures::short("60", "20", kv)
}

fn report(p: Params) -> RunReport {
    RunReport::new(&p, &fixtures::flown(p.clone()), 0.0)
}

/// Forward, sideways and upward pull recombine to the tension at every step, and each is
/// the tension along e_r.
#[test]
fn the_pull_at_the_ship_recombines_to_the_tension_every_step() {
    let p = params(&[("wind.angle_deg", "70"), ("ship.speed_m_s", "3")]);
    let mut sim = Simulation::new(p).unwrap();
    let mut n = 0;
    sim.run_for(20.0, |o| {
        let t = o.traction_n;
        let norm = (o.forward_n.powi(2) + o.side_n.powi(2) + o.up_n.powi(2)).sqrt();
        assert!((norm - t.abs()).abs() <= 1e-9 * t.abs(), "{norm} vs {t}");
        let (st, ct) = o.theta_rad.sin_cos();
        let (sp, cp) = o.phi_rad.sin_cos();
        for (got, want) in [
            (o.forward_n, t * st * cp),
            (o.side_n, t * st * sp),
            (o.up_n, t * ct),
        ] {
            assert!((got - want).abs() <= 1e-9 * t.abs(), "{got} vs {want}");
        }
        n += 1;
    })
    .unwrap();
    assert_eq!(n, 20_000);
}

/// Mirroring the wind (δ → −δ) mirrors the flight: the same forward pull, the opposite
/// sideways pull, within 0.5 % after the discarded start, in both directions.
#[test]
fn mirrored_wind_mirrors_the_pull() {
    for dir in ["down", "up"] {
        for delta in [30.0, 90.0, 135.0] {
            let run = |d: f64| {
                report(params(&[
                    ("path.direction", dir),
                    ("wind.angle_deg", &d.to_string()),
                    ("ship.speed_m_s", "2"),
                ]))
                .towing
            };
            let (a, b) = (run(delta), run(-delta));
            let close = |x: f64, y: f64| (x - y).abs() <= 0.005 * x.abs().max(y.abs());
            assert!(
                close(a.forward_mean_n, b.forward_mean_n),
                "{dir} δ = ±{delta}: forward {} vs {}",
                a.forward_mean_n,
                b.forward_mean_n
            );
            assert!(
                close(a.side_mean_n, -b.side_mean_n),
                "{dir} δ = ±{delta}: side {} vs {}",
                a.side_mean_n,
                b.side_mean_n
            );
            assert!(
                a.side_mean_n > 100.0,
                "{dir} δ = {delta}: {}",
                a.side_mean_n
            );
        }
    }
}

/// Under `path.offset_reference = wind` the figure turns with the wind: on a ship at rest
/// (v_s = 0, where the problem is symmetric under rotation about the vertical) the tension
/// does not depend on δ; under `course` the figure stays astern.
#[test]
fn the_figure_follows_the_wind() {
    let base = report(params(&[]));
    let turned = report(params(&[("wind.angle_deg", "90")]));
    let rel = (turned.mean_traction_n / base.mean_traction_n - 1.0).abs();
    assert!(
        rel < 1e-9,
        "{} vs {}",
        turned.mean_traction_n,
        base.mean_traction_n
    );
    // Beam wind: the pull is sideways.
    assert!(turned.towing.forward_mean_n.abs() < 0.01 * turned.towing.side_mean_n);
    let course = report(params(&[
        ("wind.angle_deg", "30"),
        ("path.offset_reference", "course"),
    ]));
    let wind = report(params(&[("wind.angle_deg", "30")]));
    assert!(course.towing.side_mean_n.abs() < wind.towing.side_mean_n.abs());
}

/// The massless limit: gravity (and with it buoyancy) off, no line mass, the kite at
/// 0.01 kg (the smallest at which RK4 at the paper's 1 ms stays stable; 0.005 kg diverges).
const MASSLESS: [(&str, &str); 3] = [
    ("sim.gravity_m_s2", "0"),
    ("kite.mass_kg", "0.01"),
    ("cable.mass_kg", "0"),
];

/// Simulated mean tension over the quasi-steady law's, in both directions, for `kv`.
fn law_ratios(kv: &[(&str, &str)]) -> [f64; 2] {
    ["down", "up"].map(|dir| {
        let mut all = vec![("path.direction", dir)];
        all.extend_from_slice(kv);
        let r = report(params(&all));
        let ratio = r.mean_traction_n / r.towing.theory_mean_n;
        assert_eq!(ratio, r.towing.traction_over_theory);
        ratio
    })
}

/// In the massless limit the dynamic model meets the zero-mass law within 1e-3 (observed
/// 1.00012 in both directions), while with the paper's masses and gravity it misses it by
/// more than 2e-3 (observed 1.0037 down, 1.0043 up): the tolerance tells the two apart.
#[test]
fn the_quasi_steady_law_holds_in_the_zero_mass_limit() {
    for (dir, ratio) in ["down", "up"].iter().zip(law_ratios(&MASSLESS)) {
        assert!(
            (ratio - 1.0).abs() < 1e-3,
            "{dir}, massless: sim/law = {ratio}"
        );
    }
    for (dir, ratio) in ["down", "up"].iter().zip(law_ratios(&[])) {
        assert!(
            (ratio - 1.0).abs() > 2e-3,
            "{dir}, paper's masses: sim/law = {ratio}"
        );
    }
}

/// At a high apparent wind (ship at 5 m/s, δ = 120°, |w_a| up to 35 m/s) the 0.01 kg kite's
/// relaxation is no longer resolved at 1 ms (sim/law 0.9953 down, and the up-loop crashes);
/// at 0.5 ms it is (1.00012 both ways; docs/MODEL.md, "The quasi-steady limit").
#[test]
fn the_zero_mass_limit_at_high_apparent_wind_needs_half_a_millisecond() {
    let mut kv = MASSLESS.to_vec();
    kv.extend([
        ("ship.speed_m_s", "5"),
        ("wind.angle_deg", "120"),
        ("sim.dt_s", "0.0005"),
    ]);
    for (dir, ratio) in ["down", "up"].iter().zip(law_ratios(&kv)) {
        assert!((ratio - 1.0).abs() < 1e-3, "{dir}: sim/law = {ratio}");
    }
}

/// Eq. 5's C_L and C_D fall with the yaw rate and turn negative past s|ψ̇_b| = 2.65: a run
/// that gets there stops with that reason, not with the geometry it reaches next (this one
/// read "left the upper hemisphere" or "hit the water" before the check).
#[test]
fn a_run_that_drives_the_drag_negative_stops_with_that_reason() {
    use kiteloop::sim::CrashReason;
    let p = params(&[
        ("ship.speed_m_s", "5"),
        ("wind.angle_deg", "120"),
        ("path.direction", "up"),
        ("path.offset_azimuth_deg", "50"),
        ("sim.duration_s", "30"),
        ("sim.discard_s", "10"),
    ]);
    let mut sim = Simulation::new(p).unwrap();
    let mut last = None;
    let c = sim
        .run_for(30.0, |o| last = Some((o.cl, o.cd)))
        .expect_err("crashes");
    let CrashReason::CoefficientsOutOfRange {
        cl,
        cd,
        yaw_rate_rad_s,
        ..
    } = c.reason
    else {
        panic!("{c}");
    };
    assert!(cd <= 0.0 && cl <= 0.0, "C_L {cl}, C_D {cd}");
    assert!(yaw_rate_rad_s.abs() > 1.0, "{yaw_rate_rad_s}");
    // Every step before it flew with positive drag.
    let (_, cd_before) = last.expect("steps before the crash");
    assert!(cd_before > 0.0);
    assert!(c.to_string().contains("C_D ≤ 0"), "{c}");
}

/// Thrust power is the forward pull times the ship's speed: 0 on the paper's ship at rest.
#[test]
fn thrust_power_and_heeling_moment() {
    let r = report(params(&[]));
    assert_eq!(r.towing.thrust_power_mean_w, 0.0);
    assert!(r.towing.forward_mean_n > 1000.0);
    let r = report(params(&[
        ("ship.speed_m_s", "4"),
        ("wind.angle_deg", "45"),
        ("ship.attach_height_m", "12"),
    ]));
    assert_eq!(r.towing.thrust_power_mean_w, r.towing.forward_mean_n * 4.0);
    assert_eq!(r.towing.heel_moment_mean_nm, r.towing.side_mean_n * 12.0);
}
