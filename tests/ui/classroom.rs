//! A teacher's link, in both languages: only the tabs it names, the sound kept off, locked
//! settings that keep their values, a group's own start, and challenges that tick on a run
//! whose loop averages meet the goal and not on one that does not; the answer hidden until
//! the class has tried. The link the app writes keeps every one of them.

use crate::common::paused;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use kiteloop::app::i18n::classroom::Cr;
use kiteloop::app::i18n::Lang;
use kiteloop::app::{i18n, Action, KiteApp};
use serde_json::Value;

fn opened(hash: &str, lang: Lang) -> Harness<'static, KiteApp> {
    let mut h = paused(hash);
    h.state_mut().push_action(Action::SetLang(lang));
    h.run();
    i18n::set_lang(lang);
    h
}

/// Fly `steps` more steps (1 ms), then let the frames track them.
fn fly(h: &mut Harness<'static, KiteApp>, steps: u64) {
    h.state_mut().advance_live(steps);
    h.run();
}

fn challenge(h: &Harness<'static, KiteApp>) -> Value {
    h.state().status_json()["challenge"].clone()
}

#[test]
fn tabs_shows_only_the_tabs_it_names_and_the_link_keeps_it() {
    for lang in Lang::ALL {
        let mut h = opened("#tabs=flight,towing&view=compare", lang);
        assert_eq!(
            h.state().tab(),
            "flight",
            "{lang:?}: compare is not among the tabs"
        );
        let ids: Vec<String> = h
            .state()
            .a11y_content()
            .groups
            .iter()
            .flat_map(|g| g.controls.iter().map(|c| c.id.clone()))
            .filter(|id| id.starts_with("tab-"))
            .collect();
        assert_eq!(ids, ["tab-flight", "tab-towing"], "{lang:?}");
        h.key_press(egui::Key::C);
        h.run();
        assert_eq!(
            h.state().tab(),
            "flight",
            "{lang:?}: key C shows no hidden tab"
        );
        h.key_press(egui::Key::T);
        h.run();
        assert_eq!(h.state().tab(), "towing", "{lang:?}");
        assert!(
            h.state().permalink().contains("tabs=flight,towing"),
            "{}",
            h.state().permalink()
        );
        assert_eq!(
            h.state().status_json()["class"]["tabs"],
            serde_json::json!(["flight", "towing"])
        );
    }
}

#[test]
fn audio_muted_keeps_the_sound_off() {
    for lang in Lang::ALL {
        let mut h = opened("#audio=muted", lang);
        h.key_press(egui::Key::S);
        h.run();
        assert!(!h.state().access().sound.on, "{lang:?}");
        assert_eq!(h.state().status_json()["class"]["muted"], true);
    }
}

#[test]
fn a_locked_setting_keeps_its_value_and_says_so_the_others_change() {
    for lang in Lang::ALL {
        let mut h = opened("#lock=wind&wind.speed_ref_m_s=8", lang);
        h.state_mut().push_action(Action::SetMany(
            vec![
                ("wind.speed_ref_m_s", Value::from(12.0)),
                ("path.width_deg", Value::from(50.0)),
            ],
            "test".into(),
        ));
        h.run();
        let p = h.state().params();
        assert_eq!(p.wind.speed_ref_m_s, 8.0, "{lang:?}: locked");
        assert_eq!(p.path.width_deg, 50.0, "{lang:?}: not locked");
        let name = kiteloop::app::i18n::params::param_name("wind.speed_ref_m_s");
        let said = Cr::Locked.fill(&[("name", &name)]);
        assert!(crate::common::shown(&h, &said), "{lang:?}: {said}");
        let link = h.state().permalink().to_string();
        assert!(
            link.contains("lock=wind") && link.contains("path.width_deg=50"),
            "{link}"
        );
        // Reset All keeps it too.
        h.state_mut().push_action(Action::ResetAll);
        h.run_steps(2);
        assert_eq!(h.state().params().wind.speed_ref_m_s, 8.0);
        assert_eq!(
            h.state().params().path.width_deg,
            40.0,
            "the rest back to defaults"
        );
    }
}

#[test]
fn a_group_starts_differently_and_a_bad_entry_is_named() {
    let h = opened("#group=2", Lang::En);
    let p = h.state().params();
    assert_eq!((p.wind.seed, p.wind.speed_ref_m_s), (2, 7.0));
    let h3 = opened("#group=3", Lang::En);
    assert_eq!(h3.state().params().wind.speed_ref_m_s, 7.5);
    let h = opened("#group=0&tabs=nowhere&challenge=fly", Lang::Fr);
    let w = h.state().warnings().join(" | ");
    for key in ["group", "tabs", "challenge"] {
        assert!(w.contains(&format!("{key} = ")), "{w}");
    }
    assert!(
        w.contains("lowest-wind") && w.contains("flight, compare"),
        "{w}"
    );
}

#[test]
fn three_loops_ticks_after_three_whole_loops_and_not_before() {
    for lang in Lang::ALL {
        // A challenge flown by hand starts with the hand on the kite…
        let h = opened("#challenge=three-loops", lang);
        assert_eq!(h.state().status_json()["steering"], "manual", "{lang:?}");
        drop(h);
        // …here the autopilot flies it, to check the tick on a run that meets the goal.
        let mut h = opened(
            "#challenge=three-loops&answer=hidden&steering=autopilot",
            lang,
        );
        let c = challenge(&h);
        assert_eq!(c["id"], "three-loops");
        assert_eq!(c["goal"]["kind"], "loops");
        assert_eq!(c["met"], false);
        let answer = h.get_by_label(Cr::ShowAnswer.text_in(lang));
        assert!(
            answer.accesskit_node().is_disabled(),
            "{lang:?}: hidden until the class tries"
        );
        // The discarded start and two loops: tried, not met.
        fly(&mut h, 34_000);
        let loops = h.state().live().run(0).avg.cycles();
        assert!((1..3).contains(&loops), "{loops}");
        let c = challenge(&h);
        assert_eq!(
            (c["met"].clone(), c["tried"].clone()),
            (false.into(), true.into()),
            "{lang:?}"
        );
        fly(&mut h, 30_000);
        assert!(h.state().live().run(0).avg.cycles() >= 3);
        assert_eq!(challenge(&h)["met"], true, "{lang:?}");
        assert!(crate::common::shown(&h, Cr::Met.text_in(lang)));
        h.get_by_label(Cr::ShowAnswer.text_in(lang)).click();
        h.run();
        assert_eq!(challenge(&h)["answer_shown"], true);
    }
}

#[test]
fn lowest_wind_finds_its_goal_and_a_run_above_it_does_not_meet_it() {
    let mut h = opened("#challenge=lowest-wind&wind.speed_ref_m_s=9", Lang::En);
    for _ in 0..30 {
        h.step();
    }
    let c = challenge(&h);
    assert_eq!(c["goal"]["kind"], "wind-below", "{c}");
    let lowest = c["goal"]["lowest_m_s"].as_f64().unwrap();
    assert!(lowest < 9.0 - 0.5, "{lowest}");
    fly(&mut h, 40_000);
    assert!(h.state().live().run(0).avg.cycles() >= 2);
    assert_eq!(
        challenge(&h)["met"],
        false,
        "9 m/s is well above {lowest} m/s"
    );
    // The same wind the goal names (plus its margin) flies and meets it.
    let at = lowest + 0.4;
    h.state_mut()
        .push_action(Action::Set("wind.speed_ref_m_s", Value::from(at)));
    h.run();
    fly(&mut h, 60_000);
    let run = h.state().live();
    assert!(
        run.crashed().is_none() && run.run(0).avg.cycles() >= 2,
        "{at} m/s flies"
    );
    assert_eq!(challenge(&h)["met"], true);
}

#[test]
fn forward_80_locks_the_wind_angle_and_reads_the_forward_pull() {
    for lang in Lang::ALL {
        let mut h = opened("#view=towing&challenge=forward-80", lang);
        assert_eq!(h.state().params().wind.angle_deg, 80.0);
        h.state_mut()
            .push_action(Action::Set("wind.angle_deg", Value::from(0.0)));
        h.run();
        assert_eq!(
            h.state().params().wind.angle_deg,
            80.0,
            "{lang:?}: the challenge's angle stays"
        );
        assert_eq!(challenge(&h)["goal"]["forward_n"], 1000.0);
        let c = h.state().a11y_content();
        let r = c
            .readouts
            .iter()
            .find(|r| r.id == "challenge")
            .expect("its readout");
        assert!(r.value.contains(Cr::Forward80.text_in(lang)), "{}", r.value);
    }
}
