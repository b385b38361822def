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

/// A replaced simulation worker's run goes on from its checkpoint; the text layer says it
/// in the status bar's one short sentence, once.
#[test]
fn a_replaced_worker_is_said_once_in_one_short_sentence() {
    use kiteloop::app::engine::heartbeat::Replaced;
    use kiteloop::app::engine::live::WorkerLost;
    use kiteloop::app::i18n::files::Files;
    let mut h = paused("");
    let before = h.state().access().announcements;
    h.state_mut().worker_replaced(WorkerLost {
        why: Replaced::Stalled,
        resumed_from_s: 37.2,
    });
    h.run();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    h.run();
    assert_eq!(h.state().access().announcements, before + 1);
    let said = Files::WorkerStopped.fill(&[("t", &"37")]);
    assert_eq!(h.state().access().live_text(), said);
}

#[test]
fn the_compare_tab_reads_out_its_verdict_and_presses_its_tab() {
    let h = paused("#view=compare");
    assert!(pressed(&h, "tab-compare"));
    let c = h.state().access().content().unwrap();
    assert!(c.readouts.iter().any(|r| r.id == "verdict"));
}

/// The Towing tab's readouts reach the text layer from the rows its panel draws: the
/// forward and sideways pull, now and averaged.
#[test]
fn the_towing_tab_reads_out_its_pull() {
    let mut app = KiteApp::new_with_hash("#view=towing&wind.angle_deg=60");
    app.set_running(false);
    app.advance_live(20_000);
    let mut h = egui_kittest::Harness::builder()
        .with_size([1280.0, 720.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    h.run();
    let c = h.state().access().content().expect("the layer was built");
    let value = |id: &str| {
        c.readouts
            .iter()
            .find(|r| r.id == id)
            .unwrap_or_else(|| panic!("no readout {id}: {:?}", c.readouts))
            .line()
    };
    for id in [
        "forward-now",
        "forward-mean",
        "side-now",
        "side-mean",
        "heel",
    ] {
        let line = value(id);
        assert!(line.contains(':'), "{line}");
    }
    assert!(
        value("forward-now").starts_with("Forward pull now: "),
        "{}",
        value("forward-now")
    );
    assert!(
        value("forward-now").ends_with(" kN"),
        "{}",
        value("forward-now")
    );
}

/// A crash in the text layer says what the crash card says, the likely cause and what to
/// try, and offers the card's "Back to the last settings that flew".
#[test]
fn a_crash_reads_out_its_cause_and_offers_the_way_back() {
    use kiteloop::app::engine::live::Speed;
    use kiteloop::app::Action;
    let mut app = KiteApp::new_with_hash("#controller.enabled=false");
    app.push_action(Action::Speed(Speed::Max));
    let mut h = crate::common::harness(app);
    let mut frames = 0;
    while h.state().live().crashed().is_none() && frames < 400 {
        h.step();
        frames += 1;
    }
    h.run();
    let c = h.state().access().content().expect("the layer was built");
    let crash = c
        .readouts
        .iter()
        .find(|r| r.id == "crash")
        .expect("a crash readout");
    assert!(crash.value.contains("Likely cause"), "{}", crash.value);
    assert!(
        c.control("back-to-good").is_some(),
        "the way back is a control"
    );
}
