//! The class log, in both languages: "Add this run" (key A) waits for a whole loop and
//! records the loop averages, never an instant; the rows survive a reload and fly again
//! from their links; clearing asks first; the text layer lists the same buttons and reads
//! every row.

use crate::common::{paused, shown};
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use kiteloop::app::i18n::log::Lg;
use kiteloop::app::i18n::Lang;
use kiteloop::app::{i18n, Action, KiteApp, LogAction};

/// Simulated steps (1 ms) that fly the live run past its discarded start and some loops.
const LOOPS_IN: u64 = 45_000;

/// The app of `hash` in `lang` with an empty log (the thread's storage may hold an
/// earlier language's rows), paused.
fn fresh(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    let mut h = paused(hash);
    h.state_mut()
        .push_action(Action::Log(LogAction::Clear(true)));
    h.state_mut()
        .push_action(Action::Log(LogAction::Show(false)));
    h.state_mut().push_action(Action::SetLang(lang));
    h.run();
    i18n::set_lang(lang);
    h
}

fn flown(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    let mut h = fresh(hash, lang);
    h.run();
    h.state_mut().advance_live(LOOPS_IN);
    h.run();
    h
}

fn log_status(h: &Harness<'static, KiteApp>) -> serde_json::Value {
    h.state().status_json()["log"].clone()
}

#[test]
fn add_this_run_waits_for_a_loop_then_records_the_loop_averages() {
    for lang in Lang::ALL {
        let mut h = fresh("", lang);
        let add = h.get_by_label(Lg::Add.text_in(lang));
        assert!(
            add.accesskit_node().is_disabled(),
            "{lang:?}: no loop yet, nothing to record"
        );
        h.key_press(egui::Key::A);
        h.run();
        assert_eq!(log_status(&h)["rows"], 0, "{lang:?}: key A before a loop");

        h.state_mut().advance_live(LOOPS_IN);
        h.run();
        h.get_by_label(Lg::Add.text_in(lang)).click();
        h.run();
        let log = log_status(&h);
        assert_eq!(log["rows"], 1, "{lang:?}");
        let avg = h
            .state()
            .live()
            .run(0)
            .avg
            .stats
            .clone()
            .expect("loops averaged");
        let row = &log["last"];
        assert_eq!(row["loops"], avg.cycles as u64);
        assert_eq!(
            row["traction_mean_n"], avg.mean_n,
            "the phase average, not an instant"
        );
        assert_eq!(row["swing_n"], avg.amplitude_n);
        assert_eq!(row["del_n"], avg.del_n);
        assert_eq!(row["tab"], "flight");
        assert_eq!(row["link"], h.state().permalink());
        // The key does the same.
        h.key_press(egui::Key::A);
        h.run();
        assert_eq!(log_status(&h)["rows"], 2, "{lang:?}: key A");
    }
}

#[test]
fn the_log_survives_a_reload_and_a_row_flies_again_from_its_link() {
    let mut h = flown("#wind.speed_ref_m_s=9&path.direction=up", Lang::En);
    h.state_mut().push_action(Action::Log(LogAction::Add));
    h.run();
    assert_eq!(log_status(&h)["rows"], 1);
    drop(h);

    // A new page in the same browser (this thread's storage) opens with the row.
    let mut h = paused("");
    assert_eq!(log_status(&h)["rows"], 1, "the log was kept");
    assert_eq!(h.state().params().wind.speed_ref_m_s, 7.0);
    h.state_mut()
        .push_action(Action::Log(LogAction::Show(true)));
    h.run();
    assert_eq!(log_status(&h)["window"], "open");
    assert!(shown(&h, Lg::ColTraction.t()), "the table's heading");
    let link = log_status(&h)["last"]["link"].clone();
    assert_eq!(
        link, "path.direction=up&wind.speed_ref_m_s=9.0",
        "the row's link"
    );
    // Through the accessibility tree, as a screen reader presses it (the mouse's click is
    // the e2e test's, in Chromium).
    h.get_by_label("Fly 1").click_accesskit();
    h.run();
    assert_eq!(
        h.state().params().wind.speed_ref_m_s,
        9.0,
        "the row's settings"
    );
    assert_eq!(h.state().params().path.direction.as_str(), "up");
}

#[test]
fn compare_records_both_directions_and_clearing_asks_first() {
    for lang in Lang::ALL {
        let mut h = flown("#view=compare", lang);
        i18n::set_lang(lang);
        h.key_press(egui::Key::A);
        h.run();
        let log = log_status(&h);
        assert_eq!(log["rows"], 2, "{lang:?}: down- and up-loops");
        assert_eq!(log["last"]["direction"], "up");
        assert_eq!(log["last"]["tab"], "compare");
        let up = h.state().live().run(1).avg.stats.clone().unwrap();
        assert_eq!(log["last"]["traction_mean_n"], up.mean_n);

        h.get_by_label(&Lg::Log.fill(&[("n", &2)])).click();
        h.run();
        h.get_by_label(Lg::Clear.text_in(lang)).click();
        h.run();
        assert_eq!(log_status(&h)["window"], "asking");
        assert_eq!(log_status(&h)["rows"], 2, "{lang:?}: not cleared yet");
        h.get_by_label(Lg::Keep.text_in(lang)).click();
        h.run();
        assert_eq!(log_status(&h)["rows"], 2);
        h.get_by_label(Lg::Clear.text_in(lang)).click();
        h.run();
        h.get_by_label(&Lg::ClearSure.fill(&[("n", &2)])).click();
        h.run();
        assert_eq!(log_status(&h)["rows"], 0, "{lang:?}");
    }
}

#[test]
fn the_text_layer_reads_every_row_and_offers_the_same_buttons() {
    for lang in Lang::ALL {
        let mut h = flown("#view=towing", lang);
        h.state_mut().push_action(Action::Log(LogAction::Add));
        h.state_mut()
            .push_action(Action::Log(LogAction::Show(true)));
        h.run();
        i18n::set_lang(lang);
        let c = h.state().a11y_content();
        let readout = c
            .readouts
            .iter()
            .find(|r| r.id == "class-log")
            .expect("the log's readout");
        let tab = kiteloop::app::i18n::towing::Tw::Tab.text_in(lang);
        assert!(readout.value.contains(tab), "{lang:?}: {}", readout.value);
        assert!(!readout.value.contains("2 :") && !readout.value.contains("2:"));
        let ids: Vec<&str> = c
            .groups
            .iter()
            .flat_map(|g| g.controls.iter().map(|c| c.id.as_str()))
            .collect();
        for id in [
            "log-add",
            "log",
            "log-fly-1",
            "log-remove-1",
            "log-csv",
            "log-sheet",
        ] {
            assert!(ids.contains(&id), "{lang:?}: {id} in {ids:?}");
        }
    }
}

#[test]
fn a_row_is_compared_with_the_settings_now_on_the_compare_tab() {
    let mut h = flown("#wind.speed_ref_m_s=9", Lang::En);
    h.state_mut().push_action(Action::Log(LogAction::Add));
    h.state_mut().push_action(Action::Set(
        "wind.speed_ref_m_s",
        serde_json::Value::from(7.0),
    ));
    h.state_mut()
        .push_action(Action::Log(LogAction::Compare(0)));
    h.run();
    let app = h.state();
    assert_eq!(app.tab(), "compare");
    let c = &app.status_json()["compare"];
    assert_eq!(c["a"], "wind.speed_ref_m_s:9.0", "A: the row");
    assert_eq!(c["b"], "", "B: the settings now");
    let run = app.live();
    assert_eq!(run.sim_of(0).params().wind.speed_ref_m_s, 9.0);
    assert_eq!(run.sim_of(1).params().wind.speed_ref_m_s, 7.0);
}
