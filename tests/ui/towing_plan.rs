//! The Towing tab's view from above and what it shares with the polar: its labels never
//! cover one another, the true wind's hover text names it, the readouts' footnote is in
//! sight below the view, and the polar draws a wind from port on the port side as the view
//! does.

use crate::common::shown;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use kiteloop::app::i18n::Lang;
use kiteloop::app::tabs::towing::plan;
use kiteloop::app::{Action, KiteApp};

fn frames(h: &mut Harness<'static, KiteApp>, n: usize) {
    for _ in 0..n {
        h.step();
    }
}

/// The Towing tab of `hash`, flown 40 s, in `lang` on a screen of `size`.
fn flown_at(hash: &str, lang: Lang, size: [f32; 2]) -> Harness<'static, KiteApp> {
    let mut app = KiteApp::new_with_hash(hash);
    app.set_running(false);
    app.advance_live(40_000);
    app.push_action(Action::SetLang(lang));
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    frames(&mut h, 3);
    h
}

/// The view from above's labels never cover one another, nor stick out of it: at beam winds
/// from either side, with the ship at rest and under way, on a laptop and a phone, in both
/// languages.
#[test]
fn the_plan_view_s_labels_do_not_pile_up_at_beam_winds() {
    for lang in Lang::ALL {
        for angle in [90.0, -90.0, 75.0, 120.0] {
            for speed in [0.0, 5.0] {
                for size in [[1280.0, 720.0], [390.0, 844.0]] {
                    let hash =
                        format!("#view=towing&wind.angle_deg={angle}&ship.speed_m_s={speed}");
                    let h = flown_at(&hash, lang, size);
                    let at = format!("{lang:?} {hash} at {size:?}");
                    let view = h.get_by_label_contains(&plan_name(lang)).rect();
                    let labels = plan::placed_labels(&h.ctx);
                    assert!(labels.len() >= 6, "{at}: {labels:?}");
                    for (i, (a, ra)) in labels.iter().enumerate() {
                        assert!(
                            view.contains_rect(*ra),
                            "{at}: {a:?} at {ra:?} out of {view:?}"
                        );
                        for (b, rb) in &labels[i + 1..] {
                            assert!(
                                !ra.intersects(*rb),
                                "{at}: {a:?} at {ra:?} covers {b:?} at {rb:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    kiteloop::app::i18n::set_lang(Lang::En);
}

/// The plan view's accessible name's start, in `lang`.
fn plan_name(lang: Lang) -> String {
    use kiteloop::app::i18n::towing::Tw;
    let name = Tw::PlanName.text_in(lang);
    name[..name.find(':').unwrap()].to_string()
}

/// The polar draws a wind from port on its port side, where the view from above draws it:
/// the angle flying now and its spoke lie on the same side of the ship in both.
#[test]
fn the_polar_draws_the_wind_on_the_side_the_plan_view_does() {
    use egui::{pos2, vec2, Rect};
    use kiteloop::app::tabs::towing::polar_plot;
    let rect = Rect::from_min_size(pos2(0.0, 0.0), vec2(500.0, 400.0));
    for now in [-150.0, -90.0, -30.0, 30.0, 90.0, 150.0] {
        let plan_side = (plan::wind_handle(rect, now).x - rect.center().x).signum();
        let centre = polar_plot::point_at(rect, now, 0.0, 0.0);
        let spoke = polar_plot::point_at(rect, now, now, 1.0);
        assert_eq!((spoke.x - centre.x).signum(), plan_side, "{now}°");
        assert!(
            rect.contains(spoke) && rect.contains(centre),
            "{now}°: {spoke:?}"
        );
    }
}

/// Hovering the view from above's true-wind arrow says it is the true wind, and names no
/// ship speed in it (the apparent wind's arrow has its own text).
#[test]
fn the_plan_view_s_true_wind_hover_says_true_wind() {
    use kiteloop::app::i18n::flight::Fl;
    use kiteloop::app::i18n::towing::Tw;
    let mut h = flown_at("#view=towing&ship.speed_m_s=3", Lang::En, [1280.0, 720.0]);
    let rect = h.get_by_label_contains("View from above").rect();
    let tail = plan::wind_handle(rect, 0.0);
    let on = tail + (rect.center() - tail) * 0.15;
    h.hover_at(on);
    frames(&mut h, 40);
    assert!(
        shown(&h, Tw::HoverTrueWind.t()),
        "the true wind's hover text"
    );
    for lang in Lang::ALL {
        assert!(!Fl::HoverWind.text_in(lang).starts_with("The true wind"));
    }
    assert!(Fl::HoverWind.t().starts_with("The apparent wind"));
}

/// The readouts' footnote (a ship at rest gains no work) is in sight whole below them, above
/// the status line, where the view from above and the readouts share a column (a laptop, a
/// large screen: the view leaves them room), and inside the width on a phone, in both
/// languages.
#[test]
fn the_towing_footnote_is_not_cut() {
    use kiteloop::app::i18n::towing::Tw;
    for lang in Lang::ALL {
        for size in [[1280.0, 720.0], [390.0, 844.0], [1920.0, 1080.0]] {
            let h = flown_at("#view=towing&wind.angle_deg=90", lang, size);
            let note = Tw::ThrustZero.text_in(lang);
            let r = h
                .query_all(egui_kittest::kittest::by().include_labels().label(note))
                .next()
                .unwrap_or_else(|| panic!("{lang:?} {size:?}: no footnote"))
                .rect();
            let screen = h.ctx.content_rect();
            assert!(
                r.left() >= screen.left() && r.right() <= screen.right() - 4.0,
                "{lang:?} {size:?}: {r:?} in {screen:?}"
            );
            if size[0] > 390.0 {
                let paused = if lang == Lang::En {
                    "Paused at t ="
                } else {
                    "En pause à t ="
                };
                let status = h
                    .query_all(
                        egui_kittest::kittest::by()
                            .include_labels()
                            .label_contains(paused),
                    )
                    .next()
                    .expect("the status line")
                    .rect();
                assert!(
                    r.bottom() <= status.top() - 4.0,
                    "{lang:?} {size:?}: the footnote {r:?}, the status at {status:?}"
                );
            }
        }
    }
    kiteloop::app::i18n::set_lang(Lang::En);
}
