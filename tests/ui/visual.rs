//! UI tests of what the page shows a class (egui_kittest, headless): the chevrons on the
//! sphere point the way the kite flies, the trail's colour scale and the runs' colours stay
//! put across runs and model switches, the traction axes start at 0 with a zoom toggle, and
//! every character the catalogues and the marks draw has a glyph in the fonts the app ships.

use crate::common;
use crate::common::paused;
use egui_kittest::kittest::{NodeT, Queryable};
use kiteloop::app::i18n::controls::Ctl;
use kiteloop::app::i18n::flight::Fl;
use kiteloop::app::i18n::reproduce::Rp;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::compare::CompareView;
use kiteloop::app::widgets::sphere;
use kiteloop::app::widgets::sphere::FlightScene;
use kiteloop::app::{Action, KiteApp};
use kiteloop::sim::{study, Direction, Model};

/// +1 if the chevrons head along increasing target index, −1 if against it, for the path
/// the app flies; panics if they disagree among themselves.
fn chevron_sense(app: &KiteApp) -> i64 {
    let path = app.live().sim().path();
    let senses: Vec<i64> = sphere::chevrons(path, 1.3)
        .iter()
        .map(|(pos, h)| {
            let i = (0..path.len())
                .min_by(|&a, &b| {
                    let d = |k: usize| path.points[k].distance(*pos);
                    d(a).total_cmp(&d(b))
                })
                .unwrap();
            let inc = path.points[(i + 1) % path.len()] - path.points[i];
            if h.dot(inc) > 0.0 {
                1
            } else {
                -1
            }
        })
        .collect();
    assert!(senses.windows(2).all(|w| w[0] == w[1]), "{senses:?}");
    senses[0]
}

#[test]
fn chevrons_follow_the_flown_direction() {
    let mut h = paused("");
    assert_eq!(h.state().params().path.direction, Direction::Down);
    assert_eq!(
        chevron_sense(h.state()),
        1,
        "down-loops fly the index order"
    );
    h.get_by_label("Up-loops").click();
    h.run();
    assert_eq!(h.state().live().params().path.direction, Direction::Up);
    assert_eq!(chevron_sense(h.state()), -1, "up-loops fly against it");
}

/// The Flight sphere's scene for an app's live run.
fn scene_range(app: &KiteApp) -> (f32, f32) {
    let run = app.live();
    FlightScene {
        params: run.params(),
        path: run.sim().path(),
        out: run.output(),
        trail: &run.run(0).trail,
        show_forces: false,
        show_trail: true,
        anim_s: 0.0,
        hand: false,
    }
    .trail_range()
}

#[test]
fn the_trail_scale_is_the_same_in_runs_of_different_tractions() {
    let mut weak = KiteApp::new_with_hash("wind.speed_ref_m_s=5");
    let mut strong = KiteApp::new_with_hash("");
    for app in [&mut weak, &mut strong] {
        app.set_running(false);
        app.advance_live(20_000);
    }
    let top = |a: &KiteApp| {
        a.live()
            .run(0)
            .trail
            .iter()
            .map(|p| p.traction_n)
            .fold(0.0_f32, f32::max)
    };
    // The runs' trails really differ, so a scale fitted to the trail would differ too.
    assert!(
        top(&strong) > 1.3 * top(&weak),
        "{} {}",
        top(&strong),
        top(&weak)
    );
    assert_eq!(scene_range(&weak), scene_range(&strong));
    let (lo, hi) = scene_range(&weak);
    assert_eq!(lo, 0.0);
    assert_eq!(hi as f64, study::PAPER_MAX_TRACTION_N);
}

#[test]
fn switching_the_model_does_not_swap_the_runs_colours() {
    let mut h = paused("view=compare");
    h.state_mut().push_action(Action::Press {
        tab: kiteloop::app::tabs::compare::KEY,
        id: "baselines",
        arg: true.into(),
    });
    h.run();
    assert_eq!(h.state().tab(), "compare");
    let before = CompareView::run_colours(h.state().live());
    assert_eq!(before.len(), 4);
    h.state_mut()
        .push_action(Action::Set("model", serde_json::json!("houska-diehl")));
    h.run();
    assert_eq!(h.state().live().params().model, Model::HouskaDiehl);
    let after = CompareView::run_colours(h.state().live());
    for (role, colour) in &before {
        let again = after.iter().find(|(r, _)| r == role).expect("same runs");
        assert_eq!(again.1, *colour, "{role:?}");
    }
    // And the four runs can be told apart.
    for (i, a) in before.iter().enumerate() {
        for b in &before[i + 1..] {
            assert_ne!(a.1, b.1);
        }
    }
}

#[test]
fn traction_axes_offer_a_zoom_toggle_that_is_off() {
    let h = paused("");
    let zoom = h.get_by_label("zoom");
    assert_eq!(
        zoom.accesskit_node().toggled(),
        Some(egui::accesskit::Toggled::False)
    );
    let mut h = paused("view=compare");
    h.run();
    assert_eq!(
        h.get_by_label("zoom").accesskit_node().toggled(),
        Some(egui::accesskit::Toggled::False)
    );
}

#[test]
fn every_character_the_marks_draw_has_a_glyph() {
    let sources = [
        include_str!("../../src/app/widgets/marks.rs"),
        include_str!("../../src/app/widgets/sketch.rs"),
        include_str!("../../src/app/widgets/legends.rs"),
        include_str!("../../src/app/tabs/compare/mod.rs"),
    ];
    let text: String = sources
        .iter()
        .flat_map(|s| s.lines())
        .map(str::trim_start)
        .filter(|l| !l.starts_with("//"))
        .collect();
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}

/// Every character of the two catalogues, in both languages, exists in egui's fonts.
#[test]
fn every_character_of_the_catalogues_has_a_glyph() {
    let mut text = String::new();
    for l in Lang::ALL {
        for m in Fl::ALL {
            text.push_str(m.text_in(l));
        }
        for m in Rp::ALL {
            text.push_str(m.text_in(l));
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}

#[test]
fn every_controls_character_has_a_glyph() {
    let mut text = String::new();
    for lang in Lang::ALL {
        for m in Ctl::ALL {
            text += m.text_in(lang);
        }
    }
    let missing = common::missing_glyphs(&text);
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}
