//! `kiteloop`: the headless command-line tool on the simulation core.
//!
//! Exit status: 0 success, 2 invalid input, 3 the kite crashed (JSON still printed).

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod plot;
#[cfg(not(target_arch = "wasm32"))]
mod polar;
#[cfg(not(target_arch = "wasm32"))]
mod polar_plot;
#[cfg(not(target_arch = "wasm32"))]
mod studies;
#[cfg(not(target_arch = "wasm32"))]
mod sweep;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
