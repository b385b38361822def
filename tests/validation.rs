//! The model with a winch against outside evidence: ACADO's power-kite orbit (Houska's own
//! implementation of the model), an independent port of its right-hand side, RK4's order
//! and the energy balance with the winch. Runs natively and compiled to wasm32 under Node.js
//! (`wasm-bindgen-test-runner`), so the browser computes what is checked.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use kiteloop::sim::schedule::{fly, Schedule};
use kiteloop::sim::validation::{
    acado_node_state, acado_replay, acado_replay_with, acado_schedule, acado_states, ACADO_DT_S,
};
use kiteloop::sim::winch::{
    self, eval, ix, mechanical_energy, rk4_step, Controls, WinchConsts, WinchParams, WinchState,
};

/// The right-hand side of ACADO's `examples/ocp/powerkite.cpp` (and of `ffcn_model` in
/// `powerkite_c.cpp`), ported independently of `src/sim` from reading the C++: same
/// parameters, same order of operations, `std` math. Returns
/// (d/dt of [r, φ, θ, ṙ, φ̇, θ̇, Ψ, C_L], m·ddr·ṙ (ACADO's "power"), m·ddr (the tension)).
fn acado_rhs(x: &[f64; 8], u: &[f64; 3]) -> ([f64; 8], f64, f64) {
    let [r, phi, theta, dr, dphi, dtheta, psi, cl] = *x;
    let [ddr0, dpsi, dcl] = *u;
    let (mk, a, v, cd0, k) = (850.0, 500.0, 720.0, 0.04, 0.04);
    let (g, rho) = (9.81, 1.23);
    let (rhoc, cc, dc) = (1450.0, 1.0, 0.05614);
    let (w0, h0, hr) = (10.0, 100.0, 0.1);
    // ACADO's PI = 3.1415926535897932, which is f64's π.
    let pi = std::f64::consts::PI;
    let aq = pi * dc * dc / 4.0;
    let mc = rhoc * aq * r;
    let m = mk + mc / 3.0;
    let m_ = mk + mc / 2.0;
    let dm = (rhoc * aq / 3.0) * dr;
    let h = r * f64::cos(theta);
    let w = f64::ln(h / hr) / f64::ln(h0 / hr) * w0;
    let we = [
        w * theta.sin() * phi.cos() - dr,
        -w * phi.sin() - r * theta.sin() * dphi,
        -w * theta.cos() * phi.cos() + r * dtheta,
    ];
    let nwep = (we[1] * we[1] + we[2] * we[2]).powf(0.5);
    let nwe = (we[0] * we[0] + we[1] * we[1] + we[2] * we[2]).powf(0.5);
    let eta = (we[0] * psi.tan() / nwep).asin();
    let ewep = [0.0, we[1] / nwep, we[2] / nwep];
    let et = [
        psi.sin(),
        (-psi.cos() * eta.sin()) * ewep[1] - (psi.cos() * eta.cos()) * ewep[2],
        (-psi.cos() * eta.sin()) * ewep[2] + (psi.cos() * eta.cos()) * ewep[1],
    ];
    let cg = (v * rho - m_) * g;
    let caer = (rho * a / 2.0) * nwe;
    let cf = (rho * dc / 8.0) * r * nwe;
    let cd = cd0 + k * cl * cl;
    let fg = [cg * theta.cos(), 0.0, cg * theta.sin()];
    let faer = [
        caer * (cl * (we[1] * et[2] - we[2] * et[1]) + cd * we[0]),
        caer * (cl * (we[2] * et[0] - we[0] * et[2]) + cd * we[1]),
        caer * (cl * (we[0] * et[1] - we[1] * et[0]) + cd * we[2]),
    ];
    // ACADO drops the line drag's radial component.
    let ff = [0.0, cf * cc * we[1], cf * cc * we[2]];
    let f = [fg[0] + faer[0], faer[1] + ff[1], fg[2] + faer[2] + ff[2]];
    let st = theta.sin();
    let a_pseudo = [
        -ddr0 + r * (dtheta * dtheta + st * st * dphi * dphi) - dm / m * dr,
        -2.0 * theta.cos() / st * dphi * dtheta - 2.0 * dr / r * dphi - dm / m * dphi,
        theta.cos() * st * dphi * dphi - 2.0 * dr / r * dtheta - dm / m * dtheta,
    ];
    let ddr = f[0] / m + a_pseudo[0];
    let ddphi = f[1] / (m * r * st) + a_pseudo[1];
    let ddtheta = -f[2] / (m * r) + a_pseudo[2];
    let power = m * ddr * dr;
    (
        [dr, dphi, dtheta, ddr0, ddphi, ddtheta, dpsi, dcl],
        power,
        m * ddr,
    )
}

fn acado() -> WinchConsts {
    WinchConsts::new(&WinchParams::default())
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

/// kiteloop's right-hand side against the port at each of the 19 stored nodes with the
/// stored controls: every derivative, the tension and the power to 1e-9 relative.
#[test]
fn right_hand_side_matches_the_port_at_every_stored_node() {
    let c = acado();
    let states = acado_states();
    let sched = acado_schedule();
    assert_eq!((states.len(), sched.controls.len()), (19, 19));
    let mut worst: f64 = 0.0;
    for (row, u) in states.iter().zip(&sched.controls) {
        let s = acado_node_state(row);
        let e = eval(&c, &s, u);
        let x: [f64; 8] = s[..8].try_into().unwrap();
        let (d, power, tension) =
            acado_rhs(&x, &[u.r_ddot0_m_s2, u.roll_rate_rad_s, u.cl_rate_per_s]);
        for (i, (a, b)) in e.deriv.iter().zip(d).enumerate() {
            let r = rel(*a, b);
            assert!(
                r < 1e-9,
                "t = {}: d/dt of state {i}: {a} vs {b} ({r:e})",
                row[0]
            );
            worst = worst.max(r);
        }
        for (name, a, b) in [
            ("tension", e.tension_n, tension),
            ("power", e.power_w, power),
        ] {
            let r = rel(a, b);
            assert!(r < 1e-9, "t = {}: {name} {a} vs {b} ({r:e})", row[0]);
            worst = worst.max(r);
        }
        assert_eq!(e.deriv[ix::WORK], e.power_w);
    }
    println!("worst relative difference of the right-hand side: {worst:e}");
}

/// The orbit replayed open loop from node 0 passes every stored node within the tolerances.
#[test]
fn acado_orbit_is_replayed_within_tolerances() {
    let rep = acado_replay();
    assert!(rep.stopped.is_none(), "{:?}", rep.stopped);
    assert_eq!(rep.nodes.len(), 19);
    assert_eq!(rep.steps, (18.0 / ACADO_DT_S).round() as u64);
    let d = rep.max_abs_dev;
    println!("{d:?}");
    assert!(d.phi_rad <= 1e-5 && d.theta_rad <= 1e-5, "{d:?}");
    assert!(d.r_m <= 1e-3, "{d:?}");
    assert!(rep.passed);
    // Periodic orbit: the end is the start again (within the same deviations).
    let (first, last) = (rep.nodes[0].simulated, rep.nodes[18].simulated);
    assert!(
        (first.phi_rad - last.phi_rad).abs() < 2e-5,
        "{first:?} {last:?}"
    );
    // A power-generating cycle of a few MW (about 6.6 MW mean at the nodes).
    assert!(
        (5e6..8e6).contains(&rep.mean_power_nodes_w),
        "{}",
        rep.mean_power_nodes_w
    );
    assert!(rep.peak_tension_n > 1e5, "{}", rep.peak_tension_n);
}

/// The replay computes the same bits on every platform (natively and in wasm32 under Node:
/// this file runs in both). A change to the winch model's arithmetic changes the hash on
/// purpose: re-pin it from the failure message and say why in the commit.
#[test]
fn acado_replay_is_pinned_bit_for_bit() {
    let rep = acado_replay();
    assert_eq!(rep.state_hash, PINNED_REPLAY_HASH, "{:?}", rep.max_abs_dev);
    assert_eq!(rep.path.len(), 181);
    assert_eq!(rep.path[180].t, 18.0);
    assert!(rep
        .path
        .windows(2)
        .all(|w| (w[1].t - w[0].t - 0.1).abs() < 1e-9));
}

/// FNV-1a of the replay's simulated nodes (`AcadoReport::state_hash`) at dt = 0.01 s.
const PINNED_REPLAY_HASH: &str = "b344c47f5c961287";

/// The replay's deviations are converged in the step: RK4's own error is not what is seen.
#[test]
fn acado_replay_is_converged_in_the_step() {
    let a = acado_replay_with(ACADO_DT_S);
    let b = acado_replay_with(ACADO_DT_S / 2.0);
    for (x, y) in a.nodes.iter().zip(&b.nodes) {
        assert!((x.simulated.phi_rad - y.simulated.phi_rad).abs() < 1e-8);
        assert!((x.simulated.theta_rad - y.simulated.theta_rad).abs() < 1e-8);
        assert!((x.simulated.r_m - y.simulated.r_m).abs() < 1e-6);
    }
}

fn fly_to(c: &WinchConsts, dt: f64, t_end: f64) -> WinchState {
    let states = acado_states();
    let mut sched = acado_schedule();
    let n = sched.times_s.iter().position(|&t| t >= t_end).unwrap();
    sched.times_s.truncate(n + 1);
    sched.controls.truncate(n + 1);
    let f = fly(c, acado_node_state(&states[0]), &sched, dt, |_| {});
    assert!(f.stopped.is_none());
    f.rows.last().unwrap().state
}

/// RK4 with a moving line: halving the step divides the error by about 16 (ACADO's orbit,
/// first 4 s, reeling out with r̈₀ changing every second; steps 0.2, 0.1, 0.05 s against
/// 0.0125 s).
#[test]
fn rk4_is_fourth_order_with_a_moving_line() {
    let c = acado();
    let reference = fly_to(&c, 0.0125, 4.0);
    let err = |dt: f64| {
        let s = fly_to(&c, dt, 4.0);
        [ix::PHI, ix::THETA]
            .iter()
            .map(|&i| (s[i] - reference[i]).abs())
            .chain(std::iter::once((s[ix::R] - reference[ix::R]).abs() / 1e3))
            .fold(0.0, f64::max)
    };
    let (e1, e2, e3) = (err(0.2), err(0.1), err(0.05));
    let (r1, r2) = (e1 / e2, e2 / e3);
    println!("errors {e1:e} {e2:e} {e3:e}, ratios {r1} {r2}");
    assert!((12.0..20.0).contains(&r1), "ratio {r1} ({e1:e} {e2:e})");
    assert!((12.0..20.0).contains(&r2), "ratio {r2} ({e2:e} {e3:e})");
}

/// Energy with the winch, aerodynamics off (no area, no line drag): the kite swings on a
/// line the winch reels in and out. With a massless line the winch's work W = ∫ T ṙ dt is
/// exactly the loss of mechanical energy; with line mass the mass paid out adds
/// ∫ (ṁ_g g h − ½ ṁ |v|²) dt (winch::mechanical_energy).
#[test]
fn the_winch_accounts_for_the_change_in_energy() {
    for line_density in [0.0, 1450.0] {
        let p = WinchParams {
            area_m2: 0.0,
            line_drag_coefficient: 0.0,
            line_density_kg_m3: line_density,
            // Buoyant (ρV = 9840 kg against m_g ≤ 1.6 t): the kite swings about the zenith.
            volume_m3: 8000.0,
            ..WinchParams::default()
        };
        let c = WinchConsts::new(&p);
        let mut s: WinchState = [300.0, 0.2, 0.9, 2.0, 0.2, -0.1, 0.0, 1.0, 0.0];
        let e0 = mechanical_energy(&c, &s);
        let dt = 1e-3;
        let mut flux = 0.0;
        let mut theta_range = (f64::INFINITY, f64::NEG_INFINITY);
        let flux_of = |s: &WinchState| {
            let e = eval(&c, s, &Controls::default());
            let (r, st) = (s[ix::R], s[ix::THETA].sin());
            let v2 = s[ix::R_DOT].powi(2)
                + r * r * (s[ix::THETA_DOT].powi(2) + st * st * s[ix::PHI_DOT].powi(2));
            let h = r * s[ix::THETA].cos();
            1.5 * e.mass_rate_kg_s * c.g * h - 0.5 * e.mass_rate_kg_s * v2
        };
        for i in 0..20_000 {
            // Reel out, then in: r̈₀ = ±0.5 m/s² for 10 s each.
            let u = Controls {
                r_ddot0_m_s2: if i < 10_000 { 0.5 } else { -0.5 },
                ..Controls::default()
            };
            let f0 = flux_of(&s);
            rk4_step(&c, &mut s, &u, dt);
            // The mass flux by the trapezoidal rule (it has no state of its own).
            flux += 0.5 * dt * (f0 + flux_of(&s));
            theta_range = (
                theta_range.0.min(s[ix::THETA]),
                theta_range.1.max(s[ix::THETA]),
            );
        }
        let de = mechanical_energy(&c, &s) - e0;
        let residual = de + s[ix::WORK] - flux;
        println!(
            "ρ_c {line_density}: ΔE {de:e} J, W {:e} J, mass flux {flux:e} J, residual {residual:e} J, Θ in {theta_range:?}",
            s[ix::WORK]
        );
        assert!(
            theta_range.0 > 0.1 && theta_range.1 < 1.5,
            "{theta_range:?}"
        );
        assert!(
            s[ix::WORK].abs() > 1e5,
            "the winch did work: {}",
            s[ix::WORK]
        );
        assert!(
            residual.abs() < 1e-9 * s[ix::WORK].abs(),
            "{residual:e} of {:e}",
            s[ix::WORK]
        );
        if line_density == 0.0 {
            assert_eq!(flux, 0.0);
        }
    }
}

/// At constant length (ṙ = r̈₀ = 0, C_L and roll held) the model with a winch is eq. 1 of
/// the constant-length model (`dynamics.rs`) with the same masses and forces, with and
/// without the line drag's radial part.
#[test]
fn at_constant_length_the_winch_model_is_eq_1() {
    use kiteloop::sim::dynamics::{self, ix as cix, Consts};
    use kiteloop::sim::keys::set_text;
    let mut worst: f64 = 0.0;
    for radial in [false, true] {
        let mut p = kiteloop::sim::Params::default();
        for (k, v) in [
            ("model", "houska-diehl"),
            ("cable.radial_drag", if radial { "true" } else { "false" }),
            ("ship.attach_height_m", "1"),
        ] {
            set_text(&mut p, k, v).unwrap();
        }
        let c0 = Consts::new(&p);
        let area = p.cable.diameter_m * p.cable.length_m;
        let wp = WinchParams {
            kite_mass_kg: p.kite.mass_kg,
            area_m2: p.kite.area_m2,
            volume_m3: p.kite.volume_m3,
            cd0: c0.cd0,
            induced_drag_k: 0.0,
            // ρ_c π d²/4 · r = m_cables.
            line_density_kg_m3: p.cable.mass_kg
                / (std::f64::consts::PI / 4.0 * p.cable.diameter_m * area),
            line_diameter_m: p.cable.diameter_m,
            line_drag_coefficient: p.cable.drag_coefficient,
            line_radial_drag: radial,
            wind_speed_ref_m_s: p.wind.speed_ref_m_s,
            wind_ref_height_m: p.wind.ref_height_m,
            roughness_m: p.wind.roughness_m,
            air_density_kg_m3: p.wind.air_density_kg_m3,
            gravity_m_s2: p.sim.gravity_m_s2,
            attach_height_m: p.ship.attach_height_m,
        };
        let c = WinchConsts::new(&wp);
        for (th, ph, thd, phd, roll) in [(1.2, 0.1, -0.2, 0.15, 0.1), (1.0, -0.3, 0.3, -0.1, -0.2)]
        {
            let s0 = [th, ph, thd, phd, 0.0, 0.0, roll];
            let e0 = dynamics::eval(&c0, &s0, 0.0);
            let s: WinchState = [
                p.cable.length_m,
                ph,
                th,
                0.0,
                phd,
                thd,
                roll,
                p.kite.cl0,
                0.0,
            ];
            let e = eval(&c, &s, &Controls::default());
            for (a, b) in [
                (e.deriv[ix::THETA_DOT], e0.deriv[cix::THETA_DOT]),
                (e.deriv[ix::PHI_DOT], e0.deriv[cix::PHI_DOT]),
                (e.tension_n, e0.tension),
            ] {
                assert!(rel(a, b) < 1e-12, "radial drag {radial}: {a} vs {b}");
                worst = worst.max(rel(a, b));
            }
            assert_eq!(e.deriv[ix::R_DOT], 0.0);
            assert_eq!(e.power_w, 0.0);
        }
    }
    println!("worst relative difference: {worst:e}");
}

/// Reeling the line in below 1 m stops the flight with that reason (ACADO's kite on 3 m of
/// line, reeled in at 20 m/s: r reaches 1 m after 0.1 s).
#[test]
fn a_line_reeled_in_too_far_stops_the_flight() {
    let c = acado();
    let start: WinchState = [3.0, 0.0, 1.2, -20.0, 0.0, 0.0, 0.0, 0.1, 0.0];
    let sched = Schedule::parse("0 0 0 0\n10 0 0 0\n").unwrap();
    let f = fly(&c, start, &sched, 0.01, |_| {});
    let st = f.stopped.expect("stops");
    assert!(
        matches!(st.reason, winch::Stop::LineLength { length_m } if length_m <= 1.0 + 1e-9),
        "{st:?}"
    );
    assert!((0.09..0.111).contains(&st.time_s), "{}", st.time_s);
    assert_eq!(f.rows.len(), 1, "only the start row was reached");
}

/// The page's fingerprint check on this build: Table 4's centred down-loop gives the bits the
/// native build pins (`tests/core.rs`), and the check says so.
#[test]
fn fingerprint_check_passes() {
    use kiteloop::sim::validation::{fingerprint_check, PINNED_CENTRED_DOWN};
    let mut calls = 0;
    let f = fingerprint_check(|_| calls += 1);
    assert_eq!(f.steps, 1_000_000);
    assert_eq!(f.expected, PINNED_CENTRED_DOWN);
    assert!(f.passed, "{f:?}");
    assert_eq!(
        f.mean_n.map(f64::to_bits),
        Some(PINNED_CENTRED_DOWN.mean_bits)
    );
    assert!(calls >= 100, "{calls} progress calls");
}

/// The page runs the fingerprint as a batch job's plain run of [`fingerprint_params`] and reads
/// the check off the run's report after it crossed the worker boundary: the same outcome as
/// [`fingerprint_check`], bit for bit.
#[test]
fn the_fingerprint_read_off_a_batch_report_equals_fingerprint_check() {
    use kiteloop::sim::batch::run_batch_item;
    use kiteloop::sim::protocol::{BatchItem, Reply};
    use kiteloop::sim::validation::{fingerprint_check, fingerprint_check_of, fingerprint_params};
    let whole = fingerprint_check(|_| {});
    let item = BatchItem::fly(fingerprint_params(), None);
    let res = run_batch_item(&item, |_| {}).expect("the paper's parameters are valid");
    let back = match Reply::from_wire(&Reply::Finished(res).to_wire()).expect("a reply") {
        Reply::Finished(r) => r,
        other => panic!("{other:?}"),
    };
    assert_eq!(fingerprint_check_of(&back.report), whole);
    assert!(whole.passed, "{whole:?}");
}

/// The ACADO replay as a batch item: the worker's result carries the replay's report, the
/// same as [`acado_replay`]'s, through the wire.
#[test]
fn the_replay_as_a_batch_item_equals_acado_replay() {
    use kiteloop::sim::batch::run_batch_item;
    use kiteloop::sim::protocol::{BatchItem, Reply, Task};
    use kiteloop::sim::validation::acado_replay;
    let item = BatchItem {
        task: Task::AcadoReplay,
        ..BatchItem::fly(kiteloop::sim::Params::default(), None)
    };
    let res = run_batch_item(&item, |_| {}).expect("valid parameters");
    assert_eq!(res.report.steps, 0, "the item's parameters fly no step");
    let back = match Reply::from_wire(&Reply::Finished(res).to_wire()).expect("a reply") {
        Reply::Finished(r) => r,
        other => panic!("{other:?}"),
    };
    assert_eq!(back.replay.as_deref(), Some(&acado_replay()));
}
