//! The same benchmarks compiled to wasm32 and run under Node.js:
//! `CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner cargo bench --target wasm32-unknown-unknown --no-default-features --bench wasm`
#![cfg(target_arch = "wasm32")]

use kiteloop::sim::dynamics::{rk4_step, Consts};
use kiteloop::sim::{Params, Simulation};
use std::hint::black_box;
use wasm_bindgen_test::{wasm_bindgen_bench, Criterion};

#[wasm_bindgen_bench]
fn rk4(c: &mut Criterion) {
    let p = Params::default();
    let consts = Consts::new(&p);
    let s = [1.2, 0.1, 0.05, -0.2, 0.3, 0.5, 0.1];
    c.bench_function("wasm rk4_step", |b| {
        b.iter(|| {
            let mut x = s;
            black_box(rk4_step(&consts, black_box(&mut x), 0.1, 1e-3));
        })
    });
}

#[wasm_bindgen_bench]
fn paper_case(c: &mut Criterion) {
    let mut g = std::mem::take(c)
        .sample_size(10)
        .measurement_time(std::time::Duration::from_secs(15));
    g.bench_function("wasm paper_case centred_down_1000s_1e6_steps", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(Params::default()).expect("defaults valid");
            black_box(sim.run_to_end(|_| {}, |_| {}))
        })
    });
    // The same run in seeded turbulence (issue 29): the cost of the gusts per step.
    g.bench_function(
        "wasm paper_case centred_down_1000s_1e6_steps_turbulence_0.1",
        |b| {
            b.iter(|| {
                let mut p = Params::default();
                p.wind.turbulence_intensity = 0.1;
                p.wind.seed = 1;
                let mut sim = Simulation::new(p).expect("valid");
                black_box(sim.run_to_end(|_| {}, |_| {}))
            })
        },
    );
    *c = g;
}
