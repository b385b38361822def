//! Writing the text layer into the page (`#a11y` in `index.html`) and taking its controls'
//! clicks and values back. The structure is built once; later writes change only the
//! texts, states and values that differ from the last content, so a focused control keeps
//! its focus and a screen reader's reading position stays where it was.

use super::content::{Content, Control, Kind, Readout};
use super::sound::Tone;
use std::cell::{Cell, RefCell};
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, HtmlElement, HtmlInputElement};

thread_local! {
    /// Controls used since the last frame: id (without its prefix) and a slider's value.
    static EVENTS: RefCell<Vec<(String, Option<f64>)>> = const { RefCell::new(Vec::new()) };
    static INSTALLED: Cell<bool> = const { Cell::new(false) };
}

/// The controls used since the last frame.
pub fn take_events() -> Vec<(String, Option<f64>)> {
    EVENTS.with(|e| std::mem::take(&mut *e.borrow_mut()))
}

fn document() -> Option<Document> {
    web_sys::window()?.document()
}

fn by_id(d: &Document, id: &str) -> Option<Element> {
    d.get_element_by_id(id)
}

/// Put `text` into the one polite live region (replacing what it said).
pub fn announce(text: &str) {
    if let Some(el) = document().and_then(|d| by_id(&d, "a11y-live")) {
        el.set_text_content(Some(text));
    }
}

fn set_text(el: &Element, text: &str) {
    if el.text_content().as_deref() != Some(text) {
        el.set_text_content(Some(text));
    }
}

fn set_attr(el: &Element, name: &str, value: &str) {
    if el.get_attribute(name).as_deref() != Some(value) {
        let _ = el.set_attribute(name, value);
    }
}

/// Write `now` into the page, where it differs from `before` (everything the first time).
pub fn render(ctx: &egui::Context, now: &Content, before: Option<&Content>) {
    let Some(d) = document() else { return };
    install(ctx, &d);
    let first = before.is_none();
    let lang_changed = before.is_none_or(|b| b.skip != now.skip);
    if lang_changed {
        if d.title() != now.title {
            d.set_title(&now.title);
        }
        if let Some(el) = by_id(&d, "a11y-skip") {
            set_text(&el, &now.skip);
        }
        for (id, text) in [
            ("a11y-summary-h", &now.summary_heading),
            ("a11y-readouts-h", &now.readouts_heading),
            ("a11y-controls-h", &now.controls_heading),
        ] {
            if let Some(el) = by_id(&d, id) {
                set_text(&el, text);
            }
        }
        if let Some(c) = by_id(&d, "kiteloop_canvas") {
            set_attr(&c, "role", "img");
            set_attr(&c, "aria-label", &now.canvas_label);
            // egui's hidden text box, right after the canvas (eframe's text agent).
            if let Some(agent) = c.next_element_sibling().filter(|e| e.tag_name() == "INPUT") {
                set_attr(&agent, "aria-label", &now.agent_label);
                // eframe focuses it itself; a Tab from the canvas goes to the skip link.
                set_attr(&agent, "tabindex", "-1");
            }
        }
    }
    if first || before.is_some_and(|b| b.summary != now.summary) {
        if let Some(el) = by_id(&d, "a11y-summary-p") {
            write_paragraphs(&d, &el, &now.summary);
        }
    }
    if let Some(list) = by_id(&d, "a11y-readout-list") {
        write_readouts(&d, &list, &now.readouts, before.map(|b| &b.readouts[..]));
    }
    if let Some(root) = by_id(&d, "a11y-control-list") {
        let same = before.is_some_and(|b| b.control_ids() == now.control_ids());
        if !same {
            let focused = focused_control(&d, &root);
            build_controls(&d, &root, now);
            if let Some((id, group)) = focused {
                refocus(&d, &root, &id, &group);
            }
        } else if let Some(b) = before {
            update_controls(&d, now, b);
        }
    }
}

fn write_paragraphs(d: &Document, el: &Element, paras: &[String]) {
    let kids = el.children();
    if kids.length() as usize != paras.len() {
        el.set_inner_html("");
        for _ in paras {
            if let Ok(p) = d.create_element("p") {
                let _ = el.append_child(&p);
            }
        }
    }
    let kids = el.children();
    for (i, text) in paras.iter().enumerate() {
        if let Some(p) = kids.item(i as u32) {
            set_text(&p, text);
        }
    }
}

fn write_readouts(d: &Document, list: &Element, now: &[Readout], before: Option<&[Readout]>) {
    let ids = |r: &[Readout]| r.iter().map(|r| r.id).collect::<Vec<_>>();
    if before.is_none_or(|b| ids(b) != ids(now)) {
        list.set_inner_html("");
        for r in now {
            if let Ok(li) = d.create_element("li") {
                li.set_id(&format!("a11y-r-{}", r.id));
                li.set_text_content(Some(&r.line()));
                let _ = list.append_child(&li);
            }
        }
        return;
    }
    let before = before.unwrap_or_default();
    for (r, b) in now.iter().zip(before) {
        if r != b {
            if let Some(li) = by_id(d, &format!("a11y-r-{}", r.id)) {
                set_text(&li, &r.line());
            }
        }
    }
}

/// The focused control of the list, if the focus is in it: (its element's id, its group's).
fn focused_control(d: &Document, root: &Element) -> Option<(String, String)> {
    let el = d
        .active_element()
        .filter(|e| root.contains(Some(e.as_ref())))?;
    let group = el.closest("fieldset").ok().flatten().map(|f| f.id())?;
    Some((el.id(), group))
}

/// Give the focus back after the list was rebuilt: to the same control if it is still
/// there, else to the first control of its group, else to the list's first control, so
/// that a keyboard user is never thrown back to the top of the page.
fn refocus(d: &Document, root: &Element, id: &str, group: &str) {
    let first_in = |e: &Element| e.query_selector("button, input").ok().flatten();
    let target = by_id(d, id)
        .or_else(|| by_id(d, group).and_then(|g| first_in(&g)))
        .or_else(|| first_in(root));
    if let Some(h) = target.and_then(|t| t.dyn_into::<HtmlElement>().ok()) {
        let _ = h.focus();
    }
}

fn build_controls(d: &Document, root: &Element, c: &Content) {
    root.set_inner_html("");
    for g in &c.groups {
        let Ok(fs) = d.create_element("fieldset") else {
            continue;
        };
        fs.set_id(&format!("a11y-g-{}", g.id));
        if let Ok(legend) = d.create_element("legend") {
            legend.set_text_content(Some(&g.label));
            let _ = fs.append_child(&legend);
        }
        for ctl in &g.controls {
            if let Some(el) = control_element(d, ctl) {
                let _ = fs.append_child(&el);
            }
        }
        let _ = root.append_child(&fs);
    }
}

/// A control's element: a `<button>`, or a `<label>` and an `<input type=range>` (or
/// `type=number`) in a `<div>`.
fn control_element(d: &Document, c: &Control) -> Option<Element> {
    let id = format!("a11y-c-{}", c.id);
    match &c.kind {
        Kind::Button { .. } => {
            let b = d.create_element("button").ok()?;
            b.set_id(&id);
            let _ = b.set_attribute("type", "button");
            write_control(&b, c);
            Some(b)
        }
        Kind::Range { .. } | Kind::Number { .. } => {
            let div = d.create_element("div").ok()?;
            let label = d.create_element("label").ok()?;
            label.set_id(&format!("{id}-label"));
            let _ = label.set_attribute("for", &id);
            label.set_text_content(Some(&c.label));
            let input = d.create_element("input").ok()?;
            input.set_id(&id);
            let kind = if matches!(c.kind, Kind::Number { .. }) {
                "number"
            } else {
                "range"
            };
            let _ = input.set_attribute("type", kind);
            let _ = div.append_child(&label);
            let _ = div.append_child(&input);
            write_control(&input, c);
            Some(div)
        }
    }
}

/// Write a control's name, help and state into its element.
fn write_control(el: &Element, c: &Control) {
    set_attr(el, "title", &c.help);
    match &c.kind {
        Kind::Button { pressed, disabled } => {
            set_text(el, &c.label);
            match pressed {
                Some(p) => set_attr(el, "aria-pressed", if *p { "true" } else { "false" }),
                None => {
                    let _ = el.remove_attribute("aria-pressed");
                }
            }
            // aria-disabled, not disabled: a disabled button drops the focus (to <body>),
            // and the control just used often disables itself (Play while a run restarts,
            // "Previous" at the first step). Its click does nothing (`Control::action`).
            if *disabled {
                set_attr(el, "aria-disabled", "true");
            } else {
                let _ = el.remove_attribute("aria-disabled");
            }
        }
        Kind::Number { min, max, value } => write_number(el, c, (*min, *max, *value)),
        Kind::Range {
            min,
            max,
            step,
            value,
            text,
        } => {
            if let Some(label) = document().and_then(|d| by_id(&d, &format!("{}-label", el.id()))) {
                set_text(&label, &c.label);
            }
            set_attr(el, "min", &min.to_string());
            set_attr(el, "max", &max.to_string());
            set_attr(el, "step", &step.to_string());
            set_attr(el, "aria-valuetext", text);
            if let Some(input) = el.dyn_ref::<HtmlInputElement>() {
                let v = value.to_string();
                if input.value() != v {
                    input.set_value(&v);
                }
            }
        }
    }
}

/// Write a number field's bounds and value (its step is any: a field takes what is typed).
fn write_number(el: &Element, c: &Control, (min, max, value): (f64, f64, f64)) {
    if let Some(label) = document().and_then(|d| by_id(&d, &format!("{}-label", el.id()))) {
        set_text(&label, &c.label);
    }
    set_attr(el, "min", &min.to_string());
    set_attr(el, "max", &max.to_string());
    set_attr(el, "step", "any");
    if let Some(input) = el.dyn_ref::<HtmlInputElement>() {
        let v = value.to_string();
        // Not while it is being typed in: the user's text stays until it is sent.
        let typing = document()
            .and_then(|d| d.active_element())
            .is_some_and(|a| a.id() == el.id());
        if input.value() != v && !typing {
            input.set_value(&v);
        }
    }
}

fn update_controls(d: &Document, now: &Content, before: &Content) {
    let old = before.groups.iter().flat_map(|g| &g.controls);
    for (c, b) in now.groups.iter().flat_map(|g| &g.controls).zip(old) {
        if !c.looks_like(b) {
            if let Some(el) = by_id(d, &format!("a11y-c-{}", c.id)) {
                write_control(&el, c);
            }
        }
    }
    for (g, b) in now.groups.iter().zip(&before.groups) {
        if g.label != b.label {
            let legend =
                by_id(d, &format!("a11y-g-{}", g.id)).and_then(|f| f.first_element_child());
            if let Some(l) = legend {
                set_text(&l, &g.label);
            }
        }
    }
}

/// The listeners, once: clicks and changes inside `#a11y` become events for the next frame
/// (which they ask for); the skip link moves the focus without touching the address's hash
/// (the app reads parameters from it); Tab on the drawing, while no egui widget has the
/// keyboard, leaves the canvas for the page's controls instead of egui's widgets.
fn install(ctx: &egui::Context, d: &Document) {
    if INSTALLED.with(|i| i.replace(true)) {
        return;
    }
    let Some(root) = by_id(d, "a11y") else { return };
    let on_click = click_listener(ctx.clone());
    let on_change = change_listener(ctx.clone());
    let _ = root.add_event_listener_with_callback("click", on_click.as_ref().unchecked_ref());
    let _ = root.add_event_listener_with_callback("change", on_change.as_ref().unchecked_ref());
    on_click.forget();
    on_change.forget();
    let on_key = tab_key_listener(ctx.clone());
    if let Some(w) = web_sys::window() {
        let _ = w.add_event_listener_with_callback_and_bool(
            "keydown",
            on_key.as_ref().unchecked_ref(),
            true,
        );
    }
    on_key.forget();
}

/// A click in the layer: the skip link moves the focus to the first control (without
/// touching the address's hash); a control's button becomes an event for the next frame.
fn click_listener(ctx: egui::Context) -> Closure<dyn FnMut(web_sys::Event)> {
    Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        let Some(t) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else {
            return;
        };
        if t.id() == "a11y-skip" {
            e.prevent_default();
            let first = document().and_then(|d| {
                d.query_selector(
                    "#a11y-control-list button:not([aria-disabled=true]), #a11y-control-list input",
                )
                .ok()
                .flatten()
            });
            if let Some(h) = first.and_then(|f| f.dyn_into::<HtmlElement>().ok()) {
                let _ = h.focus();
            }
            return;
        }
        let Ok(Some(b)) = t.closest("button") else {
            return;
        };
        if let Some(id) = b.id().strip_prefix("a11y-c-") {
            EVENTS.with(|q| q.borrow_mut().push((id.to_string(), None)));
            ctx.request_repaint();
        }
    })
}

/// A range or number field changed: its new value becomes an event for the next frame.
fn change_listener(ctx: egui::Context) -> Closure<dyn FnMut(web_sys::Event)> {
    Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
        let Some(input) = e
            .target()
            .and_then(|t| t.dyn_into::<HtmlInputElement>().ok())
        else {
            return;
        };
        if let Some(id) = input.id().strip_prefix("a11y-c-") {
            let v = input.value().parse::<f64>().ok();
            EVENTS.with(|q| q.borrow_mut().push((id.to_string(), v)));
            ctx.request_repaint();
        }
    })
}

/// Tab on the drawing, while no egui widget has the keyboard, leaves the canvas for the
/// page's controls (the skip link, then the list) instead of egui's widgets.
fn tab_key_listener(ctx: egui::Context) -> Closure<dyn FnMut(web_sys::KeyboardEvent)> {
    Closure::<dyn FnMut(web_sys::KeyboardEvent)>::new(move |e: web_sys::KeyboardEvent| {
        if e.key() != "Tab" || e.ctrl_key() || e.alt_key() || e.meta_key() {
            return;
        }
        let Some(active) = document().and_then(|d| d.active_element()) else {
            return;
        };
        let on_canvas = active.id() == "kiteloop_canvas"
            || (active.tag_name() == "INPUT"
                && active
                    .previous_element_sibling()
                    .is_some_and(|p| p.id() == "kiteloop_canvas"));
        if on_canvas && ctx.memory(|m| m.focused()).is_none() {
            // Not egui's: the browser moves the focus (to the skip link, then the controls).
            e.stop_propagation();
        }
    })
}

/// Hand this frame's tone to the page's player (`window.kiteloopSound` in `assets/page.js`,
/// Web Audio), if the page has one.
pub fn sound(t: &Tone) {
    let Some(w) = web_sys::window() else { return };
    let Ok(f) = js_sys::Reflect::get(&w, &"kiteloopSound".into()) else {
        return;
    };
    if let Some(f) = f.dyn_ref::<js_sys::Function>() {
        let _ = f.call3(&w, &t.on.into(), &t.freq_hz.into(), &t.tick.into());
    }
}
