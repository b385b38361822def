//! The page at every screen size: the phone's controls inside the screen and above the
//! status line, its speeds in a menu, the question of a lesson in sight on a phone, the
//! shortcuts list on a phone, large text on a projector, a lesson's part scrolled into
//! sight, a shown answer from its heading.

use egui_kittest::kittest::{by, Queryable};
use egui_kittest::Harness;
use kiteloop::app::engine::live::Speed;
use kiteloop::app::KiteApp;
use kiteloop::sim::Direction;

fn at(hash: &str, size: [f32; 2]) -> Harness<'static, KiteApp> {
    crate::common::paused_at(hash, size)
}

/// The rect of the first widget or label whose text starts with `text`.
fn rect_of(h: &Harness<'static, KiteApp>, text: &str) -> egui::Rect {
    h.query_all(by().include_labels().label_contains(text))
        .next()
        .unwrap_or_else(|| panic!("{text:?} not on screen"))
        .rect()
}

/// On a phone the Controls window's buttons and sliders lie inside the 390-point width,
/// and the window ends above the status line.
#[test]
fn phone_controls_fit_the_width_and_leave_the_status_line_visible() {
    let mut h = at("", [390.0, 844.0]);
    h.get_by_label("Controls").click();
    h.run();
    for text in [
        "Down-loops",
        "Up-loops",
        "The paper's model (with yaw penalty)",
        "Houska–Diehl (without)",
        "size of the figure",
    ] {
        let r = rect_of(&h, text);
        assert!(r.left() >= 0.0 && r.right() <= 390.0, "{text} at {r:?}");
    }
    let status = rect_of(&h, "Paused at t =");
    let window = h
        .ctx
        .memory(|m| m.area_rect(egui::Id::unique("controls_window")))
        .expect("the Controls window");
    assert!(
        window.left() >= 0.0 && window.right() <= 390.0,
        "{window:?}"
    );
    assert!(
        window.bottom() <= status.top(),
        "{window:?} over the status {status:?}"
    );
    assert!(status.bottom() <= 844.0, "{status:?}");
}

/// Lesson 3 on a phone: the question is on screen above the status line.
#[test]
fn a_lessons_question_stays_above_the_status_line_on_a_phone() {
    let h = at("#lesson=3", [390.0, 844.0]);
    let q = rect_of(&h, "Which arrow is the traction");
    let status = rect_of(&h, "Paused at t =");
    assert!(
        q.bottom() <= status.top(),
        "question {q:?}, status {status:?}"
    );
}

#[test]
fn narrow_layout_has_a_controls_toggle() {
    let mut h = crate::common::paused_at("", [390.0, 844.0]);
    assert!(
        h.query_by_label("Up-loops").is_none(),
        "controls hidden on a phone"
    );
    h.get_by_label("Controls").click();
    h.run();
    h.get_by_label("Up-loops").click();
    h.run();
    assert_eq!(h.state().params().path.direction, Direction::Up);
}

/// Projector mode draws the smallest text at least 18 px on a 1920×1080 screen, where it is
/// on from the start (a screen 1600 px wide or more, which the status bar says); "Large
/// text" turns it off. On a
/// 1280×720 screen it starts off.
#[test]
fn projector_mode_makes_the_smallest_text_18_px() {
    let text_px = |size: [f32; 2], click: bool| {
        let mut app = KiteApp::default();
        app.set_running(false);
        let mut h = Harness::builder()
            .with_size(size)
            .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
        h.run();
        if click {
            h.get_by_label("Large text").click();
            h.run();
        }
        let s = h.state().status_json();
        let note = h
            .query_by_label_contains("Large text is on for this wide screen")
            .is_some();
        (
            s["text_px_min"].as_f64().unwrap(),
            s["projector"].as_bool().unwrap(),
            note,
        )
    };
    let (big, on, note) = text_px([1920.0, 1080.0], false);
    assert!(
        on && big >= 18.0,
        "1920×1080 at the start: {big} px, projector {on}"
    );
    assert!(
        note,
        "the status bar says why the text is large, and how to undo it"
    );
    let (normal, on, _) = text_px([1920.0, 1080.0], true);
    assert!(
        !on && (12.0..big).contains(&normal),
        "after the click: {normal} px, {on}"
    );
    let (small, on, note) = text_px([1280.0, 720.0], false);
    assert!(
        !on && (12.0..18.0).contains(&small) && !note,
        "1280×720: {small} px, {on}, note {note}"
    );
}

/// On a phone the shortcuts list fits the screen's width.
#[test]
fn the_shortcuts_list_fits_a_phone() {
    let mut h = crate::common::paused_at("", [390.0, 844.0]);
    h.key_press(egui::Key::Questionmark);
    h.run();
    for s in kiteloop::app::shell::shortcuts::SHORTCUTS {
        let r = h.get_by_label(s.what).rect();
        assert!(r.left() >= 0.0 && r.right() <= 390.0, "{} at {r:?}", s.what);
    }
}

/// On a phone the speeds are one menu and Reset All sits in "More", so that the time controls
/// keep to one line of the top bar (seven buttons took a line of their own, French's "Tout
/// réinitialiser" another); choosing from the menu sets the speed.
#[test]
fn on_a_phone_the_speeds_are_a_menu_beside_the_other_time_controls() {
    let mut h = crate::common::paused_at("", [390.0, 844.0]);
    assert!(h.query_by_label("×10").is_none(), "no row of speed buttons");
    let step = h.get_by_label("Step").rect();
    let restart = h.get_by_label("Restart run").rect();
    assert!(
        restart.top() < step.bottom(),
        "Restart on the Step line: {step:?} {restart:?}"
    );
    assert!(h.query_by_label("Reset All").is_none());
    h.get_by_label("More").click();
    h.run();
    assert!(h.query_by_label("Reset All").is_some(), "in the More menu");
    h.key_press(egui::Key::Escape);
    h.run();
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "speed")
        .click();
    h.run();
    h.get_by_label("×10").click();
    h.run();
    assert_eq!(h.state().speed(), Speed::X10);
}

/// Embedded in a course page's 360×480 frame (`?embed=1`), Compare's verdict and both runs'
/// loops are in sight without scrolling: the bars take one line each there.
#[test]
fn an_embedded_compare_shows_its_verdict_in_a_360_by_480_frame() {
    let mut app = KiteApp::new_with_hash("#view=compare&sim.discard_s=10");
    app.set_embed(true);
    app.set_running(false);
    app.advance_live(45_000);
    let mut h = Harness::builder()
        .with_size([360.0, 480.0])
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    h.run();
    let run = h.state().live();
    let (d, u) = (run.run(0).avg.stats.clone(), run.run(1).avg.stats.clone());
    let verdict = kiteloop::sim::compare::verdict(d.as_ref(), u.as_ref()).english();
    let r = rect_of(&h, &verdict);
    assert!(
        r.top() >= 0.0 && r.bottom() <= 480.0,
        "the verdict at {r:?}, outside the 360×480 frame"
    );
    let play = rect_of(&h, "Play");
    let more = rect_of(&h, "More");
    assert!(
        (play.top() - more.top()).abs() < 1.0 && play.bottom() < 40.0,
        "the top bar is one row: Play at {play:?}, More at {more:?}"
    );
}

/// `app`, paused, on a screen of `size` points after `frames` frames (a lesson's outline
/// pulses and its jobs run, so the page never settles for `run()`).
fn stepped(mut app: KiteApp, size: [f32; 2], frames: usize) -> Harness<'static, KiteApp> {
    app.set_running(false);
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    for _ in 0..frames {
        h.step();
    }
    h
}

/// A lesson about a plot or a panel scrolls it into sight, on a phone (where the Learn
/// panel takes the lower half) and on a laptop (where the ship panel lies below the view
/// from above): its title lies between the top bar and the Learn panel.
#[test]
fn a_lesson_scrolls_its_part_into_sight() {
    use kiteloop::app::i18n::flight::Fl;
    use kiteloop::app::i18n::learn::L;
    use kiteloop::app::i18n::ship::Sh;
    use kiteloop::app::i18n::towing::Tw;
    for (lesson, title) in [
        (4, Fl::PhaseTitle.t()),
        (7, Tw::PolarTitle.t()),
        (10, Sh::Title.t()),
        (11, Tw::PolarTitle.t()),
        (13, Tw::PolarTitle.t()),
    ] {
        for size in [[390.0, 844.0], [1280.0, 720.0]] {
            let app = KiteApp::new_with_hash(&format!("#lesson={lesson}"));
            let h = stepped(app, size, 4);
            let part = rect_of(&h, title);
            let step = L::StepOf.fill(&[
                ("n", &lesson),
                ("m", &kiteloop::app::shell::learn::STEP_COUNT),
            ]);
            let panel = rect_of(&h, &step);
            assert!(
                part.top() >= 0.0 && part.bottom() <= panel.top(),
                "lesson {lesson} at {size:?}: {title:?} at {part:?}, the Learn panel at {panel:?}"
            );
        }
    }
}

/// A shown answer scrolls to its heading, at 1280×720 and on a phone: the heading is in
/// sight below the question, and the explanation above it is either wholly in sight or
/// wholly scrolled away, never cut in half.
#[test]
fn a_shown_answer_starts_at_its_heading_and_cuts_no_line_in_half() {
    use kiteloop::app::i18n::learn::L;
    use kiteloop::app::Action;
    for (lesson, body, question) in [(3, L::B3, L::Q3), (4, L::B4, L::Q4), (10, L::B10, L::Q10)] {
        for size in [[390.0, 844.0], [1280.0, 720.0]] {
            let mut app = KiteApp::new_with_hash(&format!("#lesson={lesson}"));
            app.advance_live(if lesson == 10 { 120_000 } else { 60_000 });
            app.push_action(Action::ShowAnswer(true));
            let h = stepped(app, size, 6);
            let at = format!("lesson {lesson} at {size:?}");
            let q = rect_of(&h, &question.t()[..40]);
            let heading = h
                .query_all(by().include_labels().label(L::Answer.t()))
                .next()
                .unwrap_or_else(|| panic!("{at}: no answer heading"))
                .rect();
            let status = rect_of(&h, "Paused at t =");
            assert!(
                heading.top() >= q.bottom() - 1.0 && heading.bottom() <= status.top(),
                "{at}: the heading at {heading:?}, the question ends at {}, the status at {}",
                q.bottom(),
                status.top()
            );
            // The scrolled text starts one item spacing (a few points) below the question.
            let b = rect_of(&h, &body.t()[..40]);
            assert!(
                b.top() >= q.bottom() - 1.0 || b.bottom() <= q.bottom() + 6.0,
                "{at}: the explanation at {b:?} is cut by the question's edge at {}",
                q.bottom()
            );
        }
    }
}

/// The shortcuts list on a screen 720 points high scrolls, and says so under its rows (the
/// scroll bar always shown): the rows end below the window's bottom; on a screen high enough
/// for all of them there is no such line. The Towing tab's left and right keys are listed.
#[test]
fn the_shortcuts_list_says_when_more_rows_are_below() {
    use kiteloop::app::i18n::controls::Ctl;
    use kiteloop::app::shell::shortcuts::more_below;
    for (size, more) in [
        ([1280.0, 720.0], true),
        ([390.0, 844.0], true),
        ([1280.0, 1600.0], false),
    ] {
        let mut h = crate::common::paused_at("", size);
        h.key_press(egui::Key::Questionmark);
        // The window grows to its rows over a few frames.
        h.run_steps(30);
        assert_eq!(more_below(&h.ctx), more, "{size:?}");
        assert_eq!(
            crate::common::shown(&h, Ctl::ScrollMore.t()),
            more,
            "{size:?}"
        );
        let closes: Vec<egui::Rect> = h.query_all_by_label("Close").map(|n| n.rect()).collect();
        assert!(!closes.is_empty(), "{size:?}: no Close button");
        for close in closes {
            assert!(close.bottom() <= size[1], "{size:?}: Close at {close:?}");
        }
        assert!(h
            .query_by_label("turn the wind 5° on Towing (click its view first)")
            .is_some());
    }
}

/// The README's embed example (`?embed=1`, Compare, in a frame of `EMBED_EXAMPLE` points):
/// the sphere is at least 300 points across each way, and the verdict and the whole phase
/// plot are in sight without scrolling.
#[test]
fn the_readme_s_embed_example_size_shows_a_large_sphere_and_the_whole_plot() {
    use kiteloop::app::tabs::compare::CompareView;
    let readme = include_str!("../../README.md");
    let size = readme_embed_size(readme);
    let mut app = KiteApp::new_with_hash("#view=compare&sim.discard_s=10");
    app.set_embed(true);
    app.set_running(false);
    app.advance_live(45_000);
    // The example's `lang=fr`: the longer words.
    app.push_action(kiteloop::app::Action::SetLang(
        kiteloop::app::i18n::Lang::Fr,
    ));
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(1)
        .build_ui_state(|ui, app: &mut KiteApp| app.show(ui), app);
    for _ in 0..4 {
        h.step();
    }
    let drawn = h.state().tab_of::<CompareView>().drawn;
    let sphere = drawn.sphere.expect("the sphere drawn");
    assert!(
        sphere.width().min(sphere.height()) >= 300.0,
        "{size:?}: the sphere's view {sphere:?}"
    );
    let (plot, view) = (drawn.plot.unwrap(), drawn.view.unwrap());
    assert!(
        view.contains_rect(plot.shrink(0.5)),
        "{size:?}: the plot {plot:?} in {view:?}"
    );
    kiteloop::app::i18n::set_lang(kiteloop::app::i18n::Lang::En);
}

/// The width and height of the README's `<iframe … ?embed=1…>` example.
fn readme_embed_size(readme: &str) -> [f32; 2] {
    let at = readme.find("?embed=1&").expect("the embed example");
    let rest = &readme[at..];
    let attr = |name: &str| -> f32 {
        let k = rest.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
        let end = rest[k..].find('"').unwrap();
        rest[k..k + end].parse().unwrap()
    };
    [attr("width"), attr("height")]
}
