//! The page's visibility over its life (`document.hidden`, followed through
//! `visibilitychange`): a hidden page's timers are throttled by the browser, so the live
//! worker's heartbeat gives no verdict while it is hidden, and the status counts the time
//! spent hidden (`hidden_s`).

use std::cell::RefCell;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Milliseconds since the page loaded.
fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// The page's visibility over its life.
#[derive(Default)]
struct Visibility {
    /// Listening to `visibilitychange`.
    watching: bool,
    /// Hidden since this instant, ms (None: showing).
    hidden_since: Option<f64>,
    /// Time spent hidden before `hidden_since`, ms.
    hidden_total_ms: f64,
}

thread_local! {
    static VISIBILITY: RefCell<Visibility> = RefCell::new(Visibility::default());
}

/// True while the page is hidden (`document.hidden`: a background tab, a minimised window).
pub fn page_hidden() -> bool {
    watch_visibility();
    VISIBILITY.with(|v| v.borrow().hidden_since.is_some())
}

/// Seconds the page spent hidden since it loaded (counted from the first call: the status
/// asks at the first frame).
pub fn hidden_s() -> f64 {
    watch_visibility();
    let now = now_ms();
    VISIBILITY.with(|v| {
        let v = v.borrow();
        (v.hidden_total_ms + v.hidden_since.map_or(0.0, |t| now - t)) / 1e3
    })
}

fn document_hidden() -> bool {
    web_sys::window()
        .and_then(|w| w.document())
        .is_some_and(|d| d.hidden())
}

/// Follow `visibilitychange` (once).
fn watch_visibility() {
    if VISIBILITY.with(|v| std::mem::replace(&mut v.borrow_mut().watching, true)) {
        return;
    }
    let changed = || {
        let (hidden, now) = (document_hidden(), now_ms());
        VISIBILITY.with(|v| {
            let mut v = v.borrow_mut();
            match (hidden, v.hidden_since) {
                (true, None) => v.hidden_since = Some(now),
                (false, Some(t)) => {
                    v.hidden_total_ms += now - t;
                    v.hidden_since = None;
                }
                _ => {}
            }
        });
    };
    changed();
    let Some(doc) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let on_change = Closure::<dyn FnMut()>::new(changed);
    let _ = doc
        .add_event_listener_with_callback("visibilitychange", on_change.as_ref().unchecked_ref());
    on_change.forget();
}
