//! The platform the shell runs on, under one name: the browser (`web.rs`) in the page,
//! stand-ins (`native.rs`) in native builds and tests.

#[cfg(not(target_arch = "wasm32"))]
pub(crate) use super::native::*;
#[cfg(target_arch = "wasm32")]
pub(crate) use super::web::*;
