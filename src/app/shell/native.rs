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

/// Display preferences are not stored natively.
pub fn load_pref(_key: &str) -> Option<String> {
    None
}

/// Display preferences are not stored natively.
pub fn save_pref(_key: &str, _value: &str) {}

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
