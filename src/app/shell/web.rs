//! Browser integration through web-sys: the status element, the URL hash, the clipboard,
//! downloads and the panic message.

use crate::app::i18n::{files::Files, num};
use wasm_bindgen::{JsCast, JsValue};

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

/// Write the status text and its `data-state` JSON into `#kite-status`.
pub fn publish_status(text: &str, json: &str) {
    if let Some(el) = document().and_then(|d| d.get_element_by_id("kite-status")) {
        if el.text_content().as_deref() != Some(text) {
            el.set_text_content(Some(text));
        }
        let _ = el.set_attribute("data-state", json);
    }
}

/// Set `<html lang>` so screen readers speak the page in its language.
pub fn set_document_lang(code: &str) {
    if let Some(el) = document().and_then(|d| d.document_element()) {
        let _ = el.set_attribute("lang", code);
    }
}

/// The current `location.hash` (with its `#`).
pub fn read_hash() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

/// Replace the URL's hash without adding a history entry (or drop it when empty).
pub fn write_hash(hash: &str) {
    let Some(w) = web_sys::window() else { return };
    let url = if hash.is_empty() {
        let l = w.location();
        format!(
            "{}{}",
            l.pathname().unwrap_or_default(),
            l.search().unwrap_or_default()
        )
    } else {
        format!("#{hash}")
    };
    if let Ok(h) = w.history() {
        let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&url));
    }
}

/// The page's address with `hash`.
pub fn link_for(hash: &str) -> String {
    let href = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    let base = href.split('#').next().unwrap_or_default();
    if hash.is_empty() {
        base.to_string()
    } else {
        format!("{base}#{hash}")
    }
}

/// Copy text with `navigator.clipboard.writeText`; a refusal (no permission, insecure
/// context) falls back to egui's clipboard and is logged as a warning, never an error.
pub fn copy_text(ctx: &egui::Context, text: &str) -> String {
    let Some(w) = web_sys::window() else {
        return Files::NoClipboard.t().into();
    };
    let clip = w.navigator().clipboard();
    let promise = clip.write_text(text);
    let ctx = ctx.clone();
    let text = text.to_string();
    wasm_bindgen_futures::spawn_local(async move {
        if wasm_bindgen_futures::JsFuture::from(promise).await.is_err() {
            web_sys::console::warn_1(
                &"kiteloop: clipboard write refused; using egui's clipboard".into(),
            );
            ctx.copy_text(text);
        }
    });
    Files::Copied.t().into()
}

/// Offer `bytes` as a download named `name`.
pub fn save_file(name: &str, mime: &str, bytes: &[u8]) -> Result<String, String> {
    let failed =
        |e: &dyn std::fmt::Display| Files::DownloadFailed.fill(&[("name", &name), ("error", e)]);
    let err = |e: JsValue| failed(&format!("{e:?}"));
    let doc = document().ok_or_else(|| failed(&Files::PageNotReady))?;
    let arr = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::new();
    parts.push(&arr.buffer());
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts).map_err(err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(err)?;
    let a: web_sys::HtmlAnchorElement = doc
        .create_element("a")
        .map_err(err)?
        .dyn_into()
        .map_err(|_| failed(&Files::NoDownloadLink))?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    // Free the blob once the download has started.
    let revoke = wasm_bindgen::closure::Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = web_sys::window() {
        let _ =
            w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(Files::Downloading.fill(&[("name", &name)]))
}

/// Show a panic in `#panic-message` (made visible) and then pass it on to the previous hook
/// (eframe's, which logs it with `console.error`).
pub fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        show_panic(&info.to_string());
        previous(info);
    }));
}

/// Put `message` into the page's panic box and make it visible.
pub fn show_panic(message: &str) {
    if let Some(el) = document().and_then(|d| d.get_element_by_id("panic-message")) {
        el.set_text_content(Some(&Files::Panic.fill(&[("message", &message)])));
        let _ = el.remove_attribute("hidden");
        let _ = el.set_attribute("style", "display: block");
    }
}

thread_local! {
    /// The text of the file chosen with [`pick_text_file`] (or why it could not be read).
    static PICKED: std::cell::RefCell<Option<Result<String, String>>> = const { std::cell::RefCell::new(None) };
    static PICKED_NAME: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

/// Largest config file accepted by the import, bytes.
const MAX_IMPORT_BYTES: f64 = crate::app::formats::export::MAX_IMPORT_BYTES as f64;

/// Open the browser's file chooser for a JSON config; the text arrives through
/// [`take_picked_file`] (a repaint is requested when it does).
pub fn pick_text_file(ctx: &egui::Context, accept: &str) -> Result<(), String> {
    let doc = document().ok_or_else(|| Files::PageNotReady.t().to_string())?;
    let input: web_sys::HtmlInputElement = doc
        .create_element("input")
        .map_err(|e| Files::NoChooserWhy.fill(&[("error", &format!("{e:?}"))]))?
        .dyn_into()
        .map_err(|_| Files::NoChooser.t().to_string())?;
    input.set_type("file");
    input.set_accept(accept);
    let ctx = ctx.clone();
    let inp = input.clone();
    let on_change = wasm_bindgen::closure::Closure::once_into_js(move || {
        let Some(file) = inp.files().and_then(|f| f.get(0)) else {
            return;
        };
        let name = file.name();
        PICKED_NAME.with(|p| *p.borrow_mut() = name.clone());
        if file.size() > MAX_IMPORT_BYTES {
            PICKED.with(|p| {
                *p.borrow_mut() = Some(Err(Files::FileTooBig.fill(&[
                    ("name", &name),
                    ("size", &num(file.size() / 1e6, 1)),
                    ("max", &num(MAX_IMPORT_BYTES / 1e6, 0)),
                ])))
            });
            ctx.request_repaint();
            return;
        }
        let promise = file.text();
        wasm_bindgen_futures::spawn_local(async move {
            let r = wasm_bindgen_futures::JsFuture::from(promise)
                .await
                .ok()
                .and_then(|v| v.as_string())
                .ok_or_else(|| Files::CouldNotRead.fill(&[("name", &name)]));
            PICKED.with(|p| *p.borrow_mut() = Some(r));
            ctx.request_repaint();
        });
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    input.click();
    Ok(())
}

/// The last chosen file's name.
pub fn picked_file_name() -> String {
    PICKED_NAME.with(|p| p.borrow().clone())
}

/// The chosen file's text, once.
pub fn take_picked_file() -> Option<Result<String, String>> {
    PICKED.with(|p| p.borrow_mut().take())
}

fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok()?
}

/// The value of `name` in the page address's query (`?lang=fr` → `fr`), if present.
pub fn read_query(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    search
        .trim_start_matches('?')
        .split('&')
        .filter_map(|pair| pair.split_once('='))
        .find(|(k, _)| *k == name)
        .map(|(_, v)| v.to_string())
}

/// The browser's preferred language tag (`navigator.language`, e.g. `fr-FR`).
pub fn browser_language() -> Option<String> {
    web_sys::window()?.navigator().language()
}

/// A saved display preference (`localStorage`), if any.
pub fn load_pref(key: &str) -> Option<String> {
    storage()?.get_item(&format!("kiteloop.{key}")).ok()?
}

/// Save a display preference (ignored where storage is unavailable, e.g. private mode).
pub fn save_pref(key: &str, value: &str) {
    if let Some(s) = storage() {
        let _ = s.set_item(&format!("kiteloop.{key}"), value);
    }
}
