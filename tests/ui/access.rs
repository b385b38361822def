//! The page's text layer follows the egui widgets: a click on an egui button shows in the
//! layer's controls and readouts, and the layer's controls act like the widgets.

use crate::common::paused;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::common::Common;
use kiteloop::app::i18n::controls::capitalised;
use kiteloop::app::KiteApp;

fn pressed(h: &Harness<'static, KiteApp>, id: &str) -> bool {
    let c = h.state().access().content().expect("the layer was built");
    let control = c.control(id).unwrap_or_else(|| panic!("no control {id}"));
    matches!(
        control.kind,
        kiteloop::app::shell::a11y::content::Kind::Button {
            pressed: Some(true),
            ..
        }
    )
}

#[test]
fn an_egui_click_shows_in_the_text_layer() {
    let mut h = paused("");
    assert!(pressed(&h, "dir-down"));
    h.get_by_label(&capitalised(Common::DirUp.t())).click();
    h.run();
    assert!(pressed(&h, "dir-up"), "the layer follows the egui toggle");
    assert!(!pressed(&h, "dir-down"));
    let c = h.state().access().content().unwrap();
    let dir = c.readouts.iter().find(|r| r.id == "direction").unwrap();
    assert_eq!(dir.value, "Up-loops");
    // The egui click restarted the run, and the live region says so (once), when no other
    // restart has come for a second.
    assert_eq!(
        h.state().access().announcements,
        0,
        "a restart waits to settle"
    );
    std::thread::sleep(std::time::Duration::from_millis(1100));
    h.run();
    assert_eq!(h.state().access().announcements, 1);
    assert!(
        h.state().access().live_text().starts_with("Restarted"),
        "{}",
        h.state().access().live_text()
    );
}

#[test]
fn the_compare_tab_reads_out_its_verdict_and_presses_its_tab() {
    let h = paused("#view=compare");
    assert!(pressed(&h, "tab-compare"));
    let c = h.state().access().content().unwrap();
    assert!(c.readouts.iter().any(|r| r.id == "verdict"));
}
