//! Every control egui draws has a twin in the page's text layer (which a screen reader and
//! a keyboard reach, since eframe gives egui's widgets no DOM on the web): the test walks
//! the registry of tabs, draws each, and finds every egui button, toggle, checkbox, slider,
//! number field and menu among the text layer's controls, by name or by help.

use egui_kittest::kittest::{by, NodeT, Queryable};
use egui_kittest::Harness;
use kiteloop::app::i18n::files::Files;
use kiteloop::app::i18n::towing::Tw;
use kiteloop::app::i18n::{self, Lang};
use kiteloop::app::KiteApp;
use kiteloop::sim::keys;

/// What egui names differently from its twin, each with the twin's place:
/// - "Export" opens a menu; its items are the layer's `export-*` buttons;
/// - the Towing tab's plan view is a slider you drag round the ship; its twin is the
///   wind-angle slider, which it moves.
fn drawn_apart(lang: Lang) -> [&'static str; 2] {
    let plan = Tw::PlanName.text_in(lang);
    [
        Files::Export.text_in(lang),
        &plan[..plan.find('{').unwrap_or(plan.len())],
    ]
}

/// The egui widgets a user operates on this screen: (role, name).
fn egui_controls(h: &Harness<'static, KiteApp>) -> Vec<(String, String)> {
    use egui::accesskit::Role;
    h.query_all(by())
        .filter_map(|n| {
            let node = n.accesskit_node();
            let role = node.role();
            let operable = matches!(
                role,
                Role::Button
                    | Role::CheckBox
                    | Role::Slider
                    | Role::ComboBox
                    | Role::SpinButton
                    | Role::RadioButton
                    | Role::Switch
            );
            let name = node.label()?;
            (operable && !name.is_empty()).then(|| (format!("{role:?}"), name))
        })
        .collect()
}

/// True when `name` is a unit (egui names a bare number field by its suffix; its twin in
/// the layer is named in words, with the unit).
fn is_unit(name: &str) -> bool {
    keys::specs()
        .iter()
        .any(|s| !s.unit.is_empty() && i18n::unit_name(s.unit) == name)
}

fn check_tab(key: &str, lang: Lang, lesson: Option<usize>) -> Vec<String> {
    check_tab_of(kiteloop::app::tabs::all, key, lang, lesson)
}

/// [`check_tab`] for an app with the tabs `tabs` gives.
pub fn check_tab_of(
    tabs: fn() -> Vec<Box<dyn kiteloop::app::Tab>>,
    key: &str,
    lang: Lang,
    lesson: Option<usize>,
) -> Vec<String> {
    let hash = match lesson {
        Some(n) => format!("view={key}&lesson={n}"),
        None => format!("view={key}"),
    };
    let mut app = KiteApp::with_tabs(tabs(), &hash);
    app.set_running(false);
    app.push_action(kiteloop::app::Action::SetLang(lang));
    // A lesson's outline pulses, so the frames are counted rather than run until still.
    let mut h = Harness::builder()
        .with_size([1280.0, 720.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    h.run_steps(4);
    let content = h.state().a11y_content();
    let layer: Vec<_> = content.groups.iter().flat_map(|g| &g.controls).collect();
    let mut missing = Vec::new();
    for (role, name) in egui_controls(&h) {
        // Case aside: the layer capitalises a slider's name, which egui writes in a sentence.
        let (lower, name_l) = (|s: &str| s.to_lowercase(), name.to_lowercase());
        let twin = layer.iter().any(|c| {
            let label = lower(&c.label);
            label == name_l
                || label.starts_with(&name_l)
                || label.ends_with(&name_l)
                || c.help == name
        });
        let apart = drawn_apart(lang).iter().any(|a| name.starts_with(a))
            || (role == "SpinButton" && is_unit(&name));
        if !twin && !apart {
            missing.push(format!("{hash} ({}): {role} {name:?}", lang.code()));
        }
    }
    i18n::set_lang(Lang::En);
    missing
}

#[test]
fn every_control_egui_draws_has_a_text_layer_twin_on_every_tab() {
    let keys: Vec<&str> = KiteApp::default().tab_keys();
    assert!(keys.len() >= 5, "{keys:?}");
    let mut missing = Vec::new();
    for key in &keys {
        for lang in Lang::ALL {
            missing.extend(check_tab(key, lang, None));
        }
    }
    // With the Learn panel open (its Previous, Next and answer buttons), at a few steps.
    for (key, step) in [("flight", 1), ("compare", 5), ("towing", 7)] {
        missing.extend(check_tab(key, Lang::En, Some(step)));
    }
    assert!(
        missing.is_empty(),
        "no text-layer twin:\n{}",
        missing.join("\n")
    );
}
