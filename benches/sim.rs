//! Benchmarks: one RK4 step, one full `Simulation::step` (controller + outputs + averaging),
//! and the paper case (1000 s at dt = 1 ms = 1e6 steps), in the steady wind and at
//! turbulence intensity 0.1. Run with `cargo bench --bench sim`.

use criterion::{criterion_group, criterion_main, Criterion};
use kiteloop::sim::dynamics::{rk4_step, Consts};
use kiteloop::sim::{Params, Simulation};
use std::hint::black_box;
use std::time::Duration;

fn rk4(c: &mut Criterion) {
    let p = Params::default();
    let consts = Consts::new(&p);
    let mut s = [1.2, 0.1, 0.05, -0.2, 0.3, 0.5, 0.1];
    c.bench_function("rk4_step", |b| {
        b.iter(|| {
            let mut x = s;
            black_box(rk4_step(&consts, black_box(&mut x), 0.1, 1e-3));
            s[6] = x[6] * 0.0 + 0.1;
        })
    });
}

fn sim_step(c: &mut Criterion) {
    let mut sim = Simulation::new(Params::default()).expect("defaults valid");
    sim.run_for(50.0, |_| {}).expect("flies");
    c.bench_function("simulation_step", |b| {
        b.iter(|| {
            black_box(sim.step().is_ok());
        })
    });
}

/// The paper case at turbulence intensity 0.1, seed 1 (it flies the whole 1000 s).
fn turbulent_paper_case() -> Params {
    let mut p = Params::default();
    p.wind.turbulence_intensity = 0.1;
    p.wind.seed = 1;
    p
}

fn paper_case(c: &mut Criterion) {
    let mut g = c.benchmark_group("paper_case");
    g.sample_size(10).measurement_time(Duration::from_secs(15));
    g.bench_function("centred_down_1000s_1e6_steps", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(Params::default()).expect("defaults valid");
            black_box(sim.run_to_end(|_| {}, |_| {}))
        })
    });
    // The same run in seeded turbulence (issue 29): the cost of the gusts per step.
    g.bench_function("centred_down_1000s_1e6_steps_turbulence_0.1", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(turbulent_paper_case()).expect("valid");
            black_box(sim.run_to_end(|_| {}, |_| {}))
        })
    });
    g.finish();
}

/// The figure-size grid (9 × 5 points × 2 directions at the quick run, as `kiteloop study
/// figure-size` flies it) on one and on two threads: the issue asks ≥ 1.8× from the second.
fn sweep_threads(c: &mut Criterion) {
    use kiteloop::sim::studies::figure_size_spec;
    use kiteloop::sim::sweep::{run_parallel, QUICK_DISCARD_S, QUICK_DURATION_S};
    let mut base = Params::default();
    base.sim.duration_s = QUICK_DURATION_S;
    base.sim.discard_s = QUICK_DISCARD_S;
    let spec = figure_size_spec();
    let points = spec.points(&base).expect("valid grid");
    let keys = spec.keys();
    let mut g = c.benchmark_group("figure_size_grid");
    g.sample_size(10).measurement_time(Duration::from_secs(12));
    for threads in [1, 2] {
        g.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| black_box(run_parallel(&points, &keys, threads, |_, _| {})))
        });
    }
    g.finish();
}

criterion_group!(benches, rk4, sim_step, paper_case, sweep_threads);
criterion_main!(benches);
