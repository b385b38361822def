//! The two lessons built on the teacher's kit, in both languages: flying by hand against
//! the autopilot (step 12, its answer the hand's loop average beside the autopilot's at the
//! same settings), and a polar point per group from the class log (step 13, each logged
//! Towing run beside the polar's row at its angle).

use crate::common::read;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::learn::L;
use kiteloop::app::i18n::{self, kn, Lang};
use kiteloop::app::{Action, KiteApp, LogAction};

/// The page at `hash` with the answer showing in `lang` and an empty class log (this
/// thread's storage may hold an earlier test's rows).
fn answered(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    let mut h = crate::common::answered(hash, lang);
    h.state_mut()
        .push_action(Action::Log(LogAction::Clear(true)));
    h.step();
    i18n::set_lang(lang);
    h
}

#[test]
fn the_hand_lesson_sets_the_class_s_loops_against_the_autopilot_s() {
    for lang in Lang::ALL {
        let mut h = answered("#lesson=12", lang);
        assert_eq!(h.state().tab(), "flight");
        assert_eq!(h.state().status_json()["steering"], "manual", "{lang:?}");
        assert_eq!(
            read(&h, "answer"),
            L::NotYet.text_in(lang),
            "no loop by hand yet"
        );
        // Switched back to the autopilot, the answer asks for the hand first.
        h.get_by_label(kiteloop::app::i18n::flight::Fl::FlyYourself.text_in(lang))
            .click_accesskit();
        h.step();
        h.step();
        assert_eq!(h.state().status_json()["steering"], "autopilot");
        assert_eq!(read(&h, "answer"), L::A12Off.text_in(lang), "{lang:?}");
    }
    i18n::set_lang(Lang::En);
}

#[test]
fn the_class_polar_lesson_sets_each_logged_run_beside_the_polar() {
    for lang in Lang::ALL {
        let mut h = answered("#lesson=13", lang);
        assert_eq!(h.state().tab(), "towing");
        assert_eq!(crate::common::polar_finished(&mut h), "done");
        h.step();
        assert_eq!(
            read(&h, "answer"),
            L::A13None.text_in(lang),
            "{lang:?}: no run logged yet"
        );
        // A group at 30°: its run flies two whole loops and goes into the log.
        h.state_mut()
            .push_action(Action::Set("wind.angle_deg", serde_json::Value::from(30.0)));
        h.step();
        h.state_mut().advance_live(40_000);
        h.step();
        h.state_mut().push_action(Action::Log(LogAction::Add));
        h.step();
        h.step();
        let row = h.state().status_json()["log"]["last"].clone();
        assert_eq!(row["wind_angle_deg"], 30.0);
        let s = h.state().status_json();
        let rows = s["towing"]["polar"]["rows"].as_array().unwrap().clone();
        let polar = rows
            .iter()
            .find(|r| r["wind_angle_deg"] == 30.0 && r["direction"] == "down")
            .and_then(|r| r["forward_mean_n"].as_f64())
            .expect("the polar's row at 30°");
        let answer = read(&h, "answer");
        let ours = row["forward_mean_n"].as_f64().unwrap();
        assert!(answer.contains(&kn(ours)), "{lang:?}: {answer}");
        assert!(
            answer.contains(&kn(polar)),
            "{lang:?}: {} in {answer}",
            kn(polar)
        );
    }
    i18n::set_lang(Lang::En);
}
