//! What flies the app's simulations: the live run's buffers ([`live`]) and, on the web, the
//! Web Workers that step it and the batch jobs ([`worker`], [`wire`]).

pub mod live;
pub mod meter;
#[cfg(target_arch = "wasm32")]
pub mod wire;
#[cfg(target_arch = "wasm32")]
pub mod worker;
