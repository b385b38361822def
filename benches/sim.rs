//! Benchmarks: one RK4 step, one full `Simulation::step` (controller + outputs + averaging),
//! and the paper case (1000 s at dt = 1 ms = 1e6 steps). Run with `cargo bench --bench sim`.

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

fn paper_case(c: &mut Criterion) {
    let mut g = c.benchmark_group("paper_case");
    g.sample_size(10).measurement_time(Duration::from_secs(15));
    g.bench_function("centred_down_1000s_1e6_steps", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(Params::default()).expect("defaults valid");
            black_box(sim.run_to_end(|_| {}, |_| {}))
        })
    });
    g.finish();
}

criterion_group!(benches, rk4, sim_step, paper_case);
criterion_main!(benches);
