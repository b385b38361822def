//! A new tab costs its own code and one registration: a tab written here, added to the
//! registry in one line, opens from its link, has its button and shortcut, is walked by the
//! registry-driven checks (every control drawn has a text-layer twin) and offers its own
//! control in the text layer, answered through [`Action::Press`].

use kiteloop::app::control::Control;
use kiteloop::app::i18n::Lang;
use kiteloop::app::{Action, KiteApp, Reply, Shared, Tab, TabInfo};
use kiteloop::sim::Params;

const KEY: &str = "dummy";

/// A tab with one button that counts its presses.
#[derive(Default)]
struct DummyView {
    presses: u32,
}

fn press_control() -> Control {
    Control::button(
        "dummy-press",
        "Press the dummy".into(),
        "Counts a press".into(),
        Action::press(KEY, "press"),
    )
}

impl Tab for DummyView {
    fn info(&self) -> TabInfo {
        TabInfo {
            key: KEY,
            link_names: &[],
            label: "Dummy",
            short_label: "Dummy",
            tooltip: "A tab of the tests",
            shortcut: (egui::Key::Y, "show the dummy tab"),
            runs_jobs: false,
            chooses_direction: true,
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared, actions: &mut Vec<Action>) {
        egui::CentralPanel::default().show(ui, |ui| {
            press_control().show(ui, actions);
        });
    }

    fn own_controls(&self, _shared: &Shared) -> Vec<Control> {
        vec![press_control()]
    }

    fn on_action(&mut self, action: &Action, _params: &Params) -> Option<Reply> {
        matches!(action, Action::Press { id: "press", .. }).then(|| {
            self.presses += 1;
            Reply::default()
        })
    }
}

/// Every tab and the dummy: its one registration.
fn with_dummy() -> Vec<Box<dyn Tab>> {
    let mut tabs = kiteloop::app::tabs::all();
    tabs.push(Box::new(DummyView::default()));
    tabs
}

#[test]
fn a_dummy_tab_registered_in_one_line_gets_its_link_layer_and_checks_for_free() {
    let mut app = KiteApp::with_tabs(with_dummy(), "view=dummy");
    assert_eq!(app.tab(), KEY, "its link opens it");
    assert!(app.tab_keys().contains(&KEY));
    let c = app.a11y_content();
    let ids = c.control_ids();
    assert!(ids.contains(&"tab-dummy"), "its top-bar button: {ids:?}");
    let press = c
        .control("dummy-press")
        .expect("its own control in the text layer");
    let action = press.action(None, app.params()).expect("a press");
    app.push_action(action);
    app.apply_actions(&egui::Context::default());
    assert_eq!(app.tab_of::<DummyView>().presses, 1, "answered by the tab");
    assert!(app.status_json()["tab"] == KEY);
    for lang in Lang::ALL {
        let missing = crate::twins::check_tab_of(with_dummy, KEY, lang, None);
        assert!(missing.is_empty(), "{missing:?}");
    }
}
