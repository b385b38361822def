//! How a [`Wire`] message travels through `postMessage`: a JS object `{h, d}` with the JSON
//! header as a string and the numbers as a `Float64Array` whose buffer is transferred, not
//! copied. The page ([`crate::app::engine::worker`]) and the worker binary both use these two functions,
//! so the shape is defined once.

use crate::sim::protocol::Wire;
use wasm_bindgen::{JsCast, JsValue};

/// Post `w` to `port` (a `Worker` or the worker's global scope).
pub fn post(w: &Wire, post: impl FnOnce(&JsValue, &JsValue) -> Result<(), JsValue>) {
    let msg = js_sys::Object::new();
    let _ = js_sys::Reflect::set(&msg, &"h".into(), &JsValue::from_str(&w.header));
    let transfer = js_sys::Array::new();
    if !w.data.is_empty() {
        let arr = js_sys::Float64Array::from(&w.data[..]);
        let _ = js_sys::Reflect::set(&msg, &"d".into(), &arr);
        transfer.push(&arr.buffer());
    }
    let _ = post(&msg, &transfer);
}

/// Read a message posted by [`post`] (None if it has no string header).
pub fn read(v: &JsValue) -> Option<Wire> {
    let header = js_sys::Reflect::get(v, &"h".into()).ok()?.as_string()?;
    let data = js_sys::Reflect::get(v, &"d".into())
        .ok()
        .and_then(|d| d.dyn_into::<js_sys::Float64Array>().ok())
        .map(|a| a.to_vec())
        .unwrap_or_default();
    Some(Wire { header, data })
}
