//! The pull at the ship (frame, mirror symmetry, the placement's reference) and the
//! quasi-steady crosswind law's limit, on short runs of the simulation core.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use kiteloop::sim::keys::set_text;
use kiteloop::sim::report::RunReport;
use kiteloop::sim::{Params, Simulation};

fn params(kv: &[(&str, &str)]) -> Params {
    let mut p = Params::default();
    for (k, v) in [("sim.duration_s", "60"), ("sim.discard_s", "20")]
        .iter()
        .chain(kv)
    {
        set_text(&mut p, k, v).unwrap_or_else(|e| panic!("{e}"));
    }
    p
}

fn report(p: Params) -> RunReport {
    let mut sim = Simulation::new(p.clone()).expect("valid");
    let s = sim.run_to_end(|_| {}, |_| {});
    assert!(s.crashed.is_none(), "{:?}", s.crashed);
    RunReport::new(&p, &s, 0.0)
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

/// With gravity (and with it buoyancy) off and the smallest masses at which RK4 at the
/// paper's 1 ms stays stable (kite 0.01 kg, lines 0 kg; 0.005 kg diverges), the dynamic
/// model meets the zero-mass law: the mean traction within 2 % of the law's.
#[test]
fn the_quasi_steady_law_holds_in_the_zero_mass_limit() {
    for dir in ["down", "up"] {
        let r = report(params(&[
            ("path.direction", dir),
            ("sim.gravity_m_s2", "0"),
            ("kite.mass_kg", "0.01"),
            ("cable.mass_kg", "0"),
        ]));
        let ratio = r.mean_traction_n / r.towing.theory_mean_n;
        assert!((ratio - 1.0).abs() < 0.02, "{dir}: sim/law = {ratio}");
        assert_eq!(ratio, r.towing.traction_over_theory);
    }
    // With the paper's masses and gravity the law is a different number.
    let r = report(params(&[]));
    assert!(r.towing.theory_mean_n > 1000.0);
    assert_ne!(r.towing.traction_over_theory, 1.0);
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
