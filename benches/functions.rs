//! The cost per call of each physics function of one RK4 step (issue 31, "where the time
//! goes"), on the state of the paper case 50 s into its flight: the wind profile (eq. 8), the
//! apparent wind (eqs. 6–7), the aerodynamic force (eqs. 4–5), the line drag (eq. 3), the yaw
//! equation (eqs. 9–11), one whole right-hand side, the controller (eqs. 12–14), the phase
//! averaging (per sample, and per loop boundary), and the run's report. A step evaluates the
//! right-hand side four times and each of the others once (the outputs once more).
//!
//! Run with `cargo bench --no-default-features --bench functions` (scripts/bench.sh does).

use criterion::{criterion_group, criterion_main, Criterion};
use kiteloop::sim::dynamics::{angles_of, eval, ix, Consts};
use kiteloop::sim::fastmath::sin_cos;
use kiteloop::sim::phase::PhaseAverager;
use kiteloop::sim::physics::{
    aero_force, apparent_wind_heading, coefficients, kite_velocity_local, line_drag,
    reduced_yaw_rate, transverse_axis, triad_from, true_wind_local, wrap_angle, yaw_acceleration,
};
use kiteloop::sim::report::RunReport;
use kiteloop::sim::{Params, Simulation};
use std::hint::black_box as bb;

/// The paper case's simulation 50 s into its flight, and its constants.
fn flying() -> (Simulation, Consts) {
    let p = Params::default();
    let mut sim = Simulation::new(p.clone()).expect("defaults valid");
    sim.run_for(50.0, |_| {}).expect("flies");
    (sim, Consts::new(&p))
}

fn physics(c: &mut Criterion) {
    let (sim, k) = flying();
    let s = *sim.state();
    let a = angles_of(&s);
    let ((st, ct), scp) = a;
    let h = k.h_a + k.r * ct;
    let w = k.wind.speed(h);
    let wa = true_wind_local(w, k.sin_delta, k.cos_delta, k.v_s, (st, ct), scp)
        - kite_velocity_local(k.r, st, s[ix::THETA_DOT], s[ix::PHI_DOT]);
    let nwa = wa.length();
    let roll = sin_cos(s[ix::ROLL]);
    let mut g = c.benchmark_group("per_call");
    g.bench_function("sin_cos_theta_and_phi", |b| b.iter(|| angles_of(bb(&s))));
    g.bench_function("wind_profile_eq8", |b| b.iter(|| k.wind.speed(bb(h))));
    g.bench_function("apparent_wind_eq6_7", |b| {
        b.iter(|| {
            let (a, s) = (bb(a), bb(&s));
            let wr = true_wind_local(bb(w), k.sin_delta, k.cos_delta, k.v_s, a.0, a.1);
            let wa = wr - kite_velocity_local(k.r, a.0 .0, s[ix::THETA_DOT], s[ix::PHI_DOT]);
            (wa, wa.length())
        })
    });
    g.bench_function("aerodynamic_force_eq4_5", |b| {
        b.iter(|| {
            let (wa, nwa) = (bb(wa), bb(nwa));
            let x = reduced_yaw_rate(false, k.area, nwa, bb(s[ix::YAW_RATE]));
            let (cl, cd) = coefficients(k.cl0, k.gla0, k.k_l, k.k_gla, x);
            let et = transverse_axis(wa, bb(roll));
            aero_force(k.half_rho_area, wa, nwa, et, cl, cd)
        })
    });
    g.bench_function("line_drag_eq3", |b| {
        b.iter(|| line_drag(k.cable_k, bb(wa), bb(nwa), k.radial_drag))
    });
    g.bench_function("yaw_equation_eq9_11", |b| {
        b.iter(|| {
            let (wa, nwa) = (bb(wa), bb(nwa));
            let drift = wrap_angle(apparent_wind_heading(wa) - bb(s[ix::YAW]));
            let psid = bb(s[ix::YAW_RATE]);
            yaw_acceleration(k.yaw_k, nwa, k.c_beta, k.c_beta_dot, k.span, drift, psid)
        })
    });
    g.bench_function("right_hand_side_eq1_11", |b| {
        b.iter(|| eval(&k, bb(&s), bb(0.1)).deriv)
    });
    g.finish();
}

fn per_step(c: &mut Criterion) {
    let (sim, k) = flying();
    let p = sim.params().clone();
    let s = *sim.state();
    let (a, path) = (angles_of(&s), sim.path());
    let t = triad_from(a.0, a.1);
    let pos = sim.output().position;
    let v = t[1] * (k.r * a.0 .0 * s[ix::PHI_DOT]) - t[2] * (k.r * s[ix::THETA_DOT]);
    let mut g = c.benchmark_group("per_call");
    g.bench_function("controller_eq12_14", |b| {
        let mut ctrl = kiteloop::sim::controller::ControllerState {
            target: sim.output().target_index,
            ..Default::default()
        };
        b.iter(|| {
            let target = ctrl.target;
            let out = ctrl.update(&p.controller, path, bb(pos), bb(v), t[1], t[2], 1e-3);
            ctrl.target = target; // the same search every call
            out
        })
    });
    // One loop's samples (6.92 s at 1 ms) then its boundary, as a run feeds each averager.
    const LOOP: usize = 6920;
    g.bench_function("phase_averager_push", |b| {
        let mut avg = PhaseAverager::new(100);
        avg.boundary(0.0, true);
        let mut n = 0;
        b.iter(|| {
            avg.push(bb(1711.0));
            n += 1;
            if n == LOOP {
                avg.boundary(6.92, true);
                n = 0;
            }
        })
    });
    g.bench_function("phase_averager_boundary_per_loop", |b| {
        let mut full = PhaseAverager::new(100);
        full.boundary(0.0, true);
        (0..LOOP).for_each(|i| full.push(1711.0 + (i as f64).sin()));
        b.iter_batched_ref(
            || full.clone(),
            |avg| avg.boundary(bb(6.92), true),
            criterion::BatchSize::SmallInput,
        )
    });
    g.finish();
}

fn report(c: &mut Criterion) {
    let mut p = Params::default();
    p.sim.duration_s = 60.0;
    p.sim.discard_s = 10.0;
    let mut sim = Simulation::new(p.clone()).expect("valid");
    let summary = sim.run_to_end(|_| {}, |_| {});
    let mut g = c.benchmark_group("per_run");
    g.bench_function("summary", |b| b.iter(|| bb(&sim).summary()));
    g.bench_function("report_text", |b| {
        b.iter(|| RunReport::new(&p, bb(&summary), 0.5).to_text())
    });
    g.finish();
}

criterion_group!(benches, physics, per_step, report);
criterion_main!(benches);
