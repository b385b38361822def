//! The page at every screen size: the phone's controls inside the screen and above the
//! status line, the question of a lesson in sight on a phone, and the Compare tab's own
//! heading and status.

use crate::common::shown;
use egui_kittest::kittest::{by, Queryable};
use egui_kittest::Harness;
use kiteloop::app::KiteApp;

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
        "the paper's model (with yaw penalty)",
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

/// The Compare tab's controls have their own heading and no direction toggle; its status
/// sentence names both runs.
#[test]
fn compare_has_its_own_heading_no_direction_toggle_and_a_status_naming_both_runs() {
    let h = at("#view=compare", [1280.0, 720.0]);
    assert!(h.query_by_label("Up-loops").is_none());
    assert!(shown(&h, "Compare down/up"));
    let text = h.state().status_text();
    assert!(
        text.starts_with("Paused at t =") && text.contains("down-loops and up-loops"),
        "{text}"
    );
    let flight = at("", [1280.0, 720.0]);
    assert!(flight.query_by_label("Up-loops").is_some());
}
