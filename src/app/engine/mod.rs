//! What flies the app's simulations: the live run's buffers ([`live`]), the batch jobs
//! ([`job`]) and, on the web, the Web Workers that step them ([`worker`], [`wire`]).

pub mod buffers;
pub mod heartbeat;
pub mod job;
pub mod live;
pub mod meter;
#[cfg(target_arch = "wasm32")]
pub mod visibility;
#[cfg(target_arch = "wasm32")]
pub mod wire;
#[cfg(target_arch = "wasm32")]
pub mod worker;
