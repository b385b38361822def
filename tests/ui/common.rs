//! Helpers the egui_kittest UI tests share: finding text on screen and checking that text
//! can be drawn with the fonts the app ships.
#![allow(dead_code)] // each test file uses some of them

use egui_kittest::kittest::{by, Queryable};
use egui_kittest::Harness;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::Lang;
use kiteloop::app::{i18n, KiteApp};

/// The app on a 1280×720 screen.
pub fn harness(app: KiteApp) -> Harness<'static, KiteApp> {
    Harness::builder()
        .with_size([1280.0, 720.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app)
}

/// The app of link `hash`, paused so that `harness.run()` settles (a running app repaints
/// continuously), on a 1280×720 screen.
pub fn paused(hash: &str) -> Harness<'static, KiteApp> {
    paused_at(hash, [1280.0, 720.0])
}

/// The app of link `hash`, paused (so that `run()` settles), on a screen of `size` points.
pub fn paused_at(hash: &str, size: [f32; 2]) -> Harness<'static, KiteApp> {
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    let mut h = Harness::builder()
        .with_size(size)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    h.run();
    h
}

/// Step `h` until the Towing tab's polar is no longer running (at most 4000 frames), and
/// say how it ended ("done", "cancelled"…).
pub fn polar_finished(h: &mut Harness<'static, KiteApp>) -> String {
    let state = |h: &Harness<'static, KiteApp>| {
        let s = h.state().status_json();
        s["towing"]["polar"]["state"].as_str().unwrap().to_string()
    };
    for _ in 0..4000 {
        h.step();
        if state(h) != "running" {
            break;
        }
    }
    state(h)
}

/// True when some text on screen contains `text` (labels included).
pub fn shown(h: &Harness<'static, KiteApp>, text: &str) -> bool {
    h.query_all(by().include_labels().label_contains(text))
        .next()
        .is_some()
}

/// True when some text on screen is exactly `text` (labels included).
pub fn shown_exactly(h: &Harness<'static, KiteApp>, text: &str) -> bool {
    h.query_all(by().include_labels().label(text))
        .next()
        .is_some()
}

/// The non-ASCII characters of `text` that egui's proportional font cannot draw.
pub fn missing_glyphs(text: &str) -> Vec<char> {
    missing_glyphs_in(text, &[egui::FontId::proportional(12.0)])
}

/// The non-ASCII characters of `text` that one of `fonts` cannot draw.
pub fn missing_glyphs_in(text: &str, fonts: &[egui::FontId]) -> Vec<char> {
    let ctx = egui::Context::default();
    let mut out = ctx.run_ui(Default::default(), |_| {});
    out.textures_delta.clear();
    let mut missing: Vec<char> = Vec::new();
    ctx.fonts_mut(|f| {
        for c in text.chars().filter(|c| !c.is_ascii()) {
            if fonts.iter().any(|font| !f.has_glyph(font, c)) && !missing.contains(&c) {
                missing.push(c);
            }
        }
    });
    missing
}

/// `hash` opened in French, paused, after a few frames.
pub fn french(hash: &str) -> Harness<'static, KiteApp> {
    french_after(hash, 0)
}

/// `hash` opened in French, paused, after a few frames, with `live` steps flown first.
pub fn french_after(hash: &str, live: u64) -> Harness<'static, KiteApp> {
    use kiteloop::app::{i18n::Lang, Action};
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    app.advance_live(live);
    app.push_action(Action::SetLang(Lang::Fr));
    let mut h = Harness::builder()
        .with_size([1280.0, 720.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    for _ in 0..3 {
        h.step();
    }
    h
}

/// Each message is shown in French and, where the two differ, not in English.
pub fn french_not_english(h: &Harness<'static, KiteApp>, texts: &[(String, String)]) {
    for (en, fr) in texts {
        assert!(shown_exactly(h, fr), "{fr:?} not shown");
        if en != fr {
            assert!(!shown_exactly(h, en), "English {en:?} still shown");
        }
    }
}

pub fn both(m: Fl) -> (String, String) {
    (m.text_in(Lang::En).into(), m.text_in(Lang::Fr).into())
}

/// The English and French of a message with `{s}` filled.
pub fn both_s(m: Fl, s: &str) -> (String, String) {
    let f = |l| i18n::fill(m.text_in(l), &[("s", &s)]);
    (f(Lang::En), f(Lang::Fr))
}

/// `hash` opened in `lang`, flown (playing) until its run crashes, two frames later: the
/// clock has stopped at the crash, as a class sees it.
pub fn crashed_in(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    crashed_at(hash, lang, [1280.0, 720.0])
}

/// [`crashed_in`] on a screen of `size` points.
pub fn crashed_at(hash: &str, lang: Lang, size: [f32; 2]) -> Harness<'static, KiteApp> {
    use kiteloop::app::Action;
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    app.push_action(Action::SetLang(lang));
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    h.step();
    h.state_mut().set_running(true);
    for _ in 0..200 {
        if h.state().live().crashed().is_some() {
            break;
        }
        h.state_mut().advance_live(1_000);
        h.step();
    }
    assert!(h.state().live().crashed().is_some(), "{hash}: no crash");
    h.step();
    h.step();
    assert!(!h.state().running(), "the clock stops at a crash");
    h
}

/// The last sample the run took before it crashed: outputs that flew.
pub fn last_flown(h: &Harness<'static, KiteApp>) -> kiteloop::sim::StepOutput {
    *h.state()
        .live()
        .run(0)
        .series
        .outputs
        .back()
        .expect("a sample")
}

/// Every text on screen (labels' and widgets' names and values).
pub fn texts(h: &Harness<'static, KiteApp>) -> Vec<String> {
    use egui_kittest::kittest::NodeT;
    h.query_all(by().include_labels())
        .flat_map(|n| {
            let a = n.accesskit_node();
            let (label, value) = (a.label(), a.value());
            let value = value.filter(|v| Some(v) != label.as_ref());
            [label, value]
        })
        .flatten()
        .collect()
}

/// The page at `hash`, paused, with the lesson's answer showing in `lang` (three frames
/// drawn).
pub fn answered(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    app.push_action(kiteloop::app::Action::SetLang(lang));
    app.push_action(kiteloop::app::Action::ShowAnswer(true));
    let mut h = Harness::builder()
        .with_size([1280.0, 720.0])
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    for _ in 0..3 {
        h.step();
    }
    h
}

/// The text layer's reading of `id` (a lesson's answer, a readout).
pub fn read(h: &Harness<'static, KiteApp>, id: &str) -> String {
    let c = h.state().a11y_content();
    let r = c.readouts.iter().find(|r| r.id == id);
    r.unwrap_or_else(|| panic!("no readout {id}")).value.clone()
}
