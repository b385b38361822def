//! Native stand-ins for the browser integration (`web.rs`): no status element or URL; the
//! hash can be passed as the first command-line argument; exports are written to the
//! current directory.

use crate::app::i18n::{controls::Ctl, files::Files};

/// Nothing to publish natively (the app keeps its latest status for tests).
pub fn publish_status(_text: &str, _json: &str) {}

/// The permalink hash: the first command-line argument, e.g.
/// `kiteloop-web '#path.direction=up'`.
pub fn read_hash() -> String {
    std::env::args().nth(1).unwrap_or_default()
}

/// No URL to update natively.
pub fn write_hash(_hash: &str) {}

/// The shareable link for a hash.
pub fn link_for(hash: &str) -> String {
    format!("#{hash}")
}

/// Copy text to the clipboard (through egui). Returns a message for the user.
pub fn copy_text(ctx: &egui::Context, text: &str) -> String {
    ctx.copy_text(text.to_string());
    Files::Copied.t().into()
}

/// Write a file into the current directory.
pub fn save_file(name: &str, _mime: &str, bytes: &[u8]) -> Result<String, String> {
    std::fs::write(name, bytes)
        .map(|_| Ctl::Saved.fill(&[("name", &name)]))
        .map_err(|e| Ctl::CouldNotSave.fill(&[("name", &name), ("error", &e)]))
}

/// Native panics print to stderr as usual.
pub fn install_panic_hook() {}

/// No file chooser natively: paste the config instead.
pub fn pick_text_file(_ctx: &egui::Context, _accept: &str) -> Result<(), String> {
    Err(Ctl::NoChooserNative.t().into())
}

/// Never a file natively.
pub fn take_picked_file() -> Option<Result<String, String>> {
    None
}

/// The last chosen file's name (none natively).
pub fn picked_file_name() -> String {
    String::new()
}

thread_local! {
    /// What the browser's local storage keeps, natively: per thread (a UI test is one
    /// thread, so a second app of the same test sees what the first kept, as a reloaded
    /// page does, and other tests never do), and gone when the thread ends.
    static STORE: std::cell::RefCell<std::collections::HashMap<String, String>> =
        Default::default();
}

/// A kept preference or the class log (see [`STORE`]).
pub fn load_pref(key: &str) -> Option<String> {
    STORE.with(|s| s.borrow().get(key).cloned())
}

/// Keep a preference or the class log for this thread's later apps (see [`STORE`]).
pub fn save_pref(key: &str, value: &str) {
    STORE.with(|s| s.borrow_mut().insert(key.to_string(), value.to_string()));
}

/// No page address natively: no query.
pub fn read_query(_name: &str) -> Option<String> {
    None
}

/// No browser natively: the app starts in English.
pub fn browser_language() -> Option<String> {
    None
}

/// No document natively.
pub fn set_document_lang(_code: &str) {}
