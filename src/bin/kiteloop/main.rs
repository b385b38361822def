//! `kiteloop`: the headless command-line tool on the simulation core.
//!
//! Exit status: 0 success, 1 a validation missed its tolerance (`validate`) or writing failed,
//! 2 invalid input, 3 the kite crashed or a flight stopped early (JSON still printed).

#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod grid;
#[cfg(not(target_arch = "wasm32"))]
mod matrix;
#[cfg(not(target_arch = "wasm32"))]
mod plot;
#[cfg(not(target_arch = "wasm32"))]
mod polar;
#[cfg(not(target_arch = "wasm32"))]
mod polar_plot;
#[cfg(not(target_arch = "wasm32"))]
mod ship;
#[cfg(not(target_arch = "wasm32"))]
mod studies;
#[cfg(not(target_arch = "wasm32"))]
mod sweep;
#[cfg(not(target_arch = "wasm32"))]
mod validate;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
