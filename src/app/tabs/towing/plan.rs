//! The view from above: the ship bow up with its course, the true and the apparent wind as
//! arrows, the kite's track projected on the sea and the line's pull at the ship split into
//! a forward and a sideways arrow. The wind arrow turns about the ship when its handle is
//! dragged (or with the arrow keys once the view has the focus), so the wind angle is set
//! where it is seen; a drag applies once, on release, as the sliders do.
//!
//! The ship's frame (docs/MODEL.md, "Frames") maps to the screen with the bow up and port
//! on the left: a point (x forward, y to port) is drawn at (−y, −x) from the ship.

use crate::app::engine::live::{Ring, TrailPoint};
use crate::app::i18n::towing::Tw;
use crate::app::i18n::{kn, num};
use crate::app::tab::Action;
use crate::app::widgets::marks::{Hit, Marks};
use crate::app::widgets::theme::{self, Palette};
use crate::sim::{towing, Params, StepOutput};
use egui::{pos2, vec2, Align2, Color32, FontId, Key, Pos2, Rect, Sense, Shape, Stroke, Ui, Vec2};
use serde_json::Value;

/// The wind angle's step for one arrow key press, deg.
pub const KEY_STEP_DEG: f64 = 5.0;
/// The pull whose arrow is as long as the line's radius on screen, N.
const FORCE_FULL_N: f64 = 2500.0;
/// Pointer distance from the wind arrow within which a drag grabs it, points.
const GRAB_REACH: f32 = 28.0;

/// What the view keeps across frames: the wind angle while its arrow is dragged.
#[derive(Default)]
pub struct WindDrag {
    pub held_deg: Option<f64>,
}

/// What the view draws.
pub struct PlanScene<'a> {
    pub params: &'a Params,
    pub out: &'a StepOutput,
    pub trail: &'a Ring<TrailPoint>,
}

/// The view's geometry in `rect`: the ship's centre, the line's radius on screen (points)
/// and the wind arrow's length.
struct Geometry {
    c: Pos2,
    radius: f32,
}

impl Geometry {
    fn of(rect: Rect) -> Self {
        Self {
            c: rect.center(),
            radius: 0.36 * rect.width().min(rect.height()),
        }
    }
    /// The screen direction of ship-frame (x, y).
    fn dir(x: f64, y: f64) -> Vec2 {
        vec2(-y as f32, -x as f32)
    }
    /// The screen point of a ship-frame point in metres, `m_px` points per metre.
    fn at(&self, x: f64, y: f64, m_px: f32) -> Pos2 {
        self.c + Self::dir(x, y) * m_px
    }
    /// Where the true wind comes from, on screen: the arrow's tail and round handle.
    fn handle(&self, angle_deg: f64) -> Pos2 {
        let d = angle_deg.to_radians();
        self.c - Self::dir(d.cos(), d.sin()) * (self.radius * 1.1)
    }
}

/// The wind arrow's handle in a view drawn in `rect` at wind angle `angle_deg` (tests
/// drag it from here).
pub fn wind_handle(rect: Rect, angle_deg: f64) -> Pos2 {
    Geometry::of(rect).handle(angle_deg)
}

/// The wind angle, deg, whose arrow's tail is at `p`: the wind blows from `p` over the ship.
pub fn angle_at(rect: Rect, p: Pos2) -> f64 {
    let u = p - Geometry::of(rect).c;
    let deg = (u.x as f64).atan2(u.y as f64).to_degrees().round();
    if deg <= -180.0 {
        180.0
    } else {
        deg
    }
}

/// The angle `a` + `step`, wrapped into (−180°, 180°].
fn turned(a: f64, step: f64) -> f64 {
    let mut x = a + step;
    while x > 180.0 {
        x -= 360.0;
    }
    while x <= -180.0 {
        x += 360.0;
    }
    x
}

fn seg_distance(p: Pos2, a: Pos2, b: Pos2) -> f32 {
    Hit::Line(vec![a, b]).distance(p)
}

/// An arrow from `from` to `to` with a filled head.
fn arrow(painter: &egui::Painter, from: Pos2, to: Pos2, width: f32, colour: Color32) {
    let v = to - from;
    let len = v.length();
    if len < 1.0 {
        return;
    }
    let u = v / len;
    let head = (4.0 * width + 4.0).min(len * 0.6);
    let base = to - u * head;
    let n = vec2(-u.y, u.x) * head * 0.5;
    painter.line_segment([from, base], Stroke::new(width, colour));
    painter.add(Shape::convex_polygon(
        vec![to, base + n, base - n],
        colour,
        Stroke::NONE,
    ));
}

/// The view's labels, each on a backing plate, placed one after another so that none
/// covers another or is cut by the view's edge: a label that would overlap one placed before
/// it moves, a few points at a time, along its own direction away from what it names, else
/// across it, until it is clear. The last frame's are kept for the tests
/// ([`placed_labels`]).
struct Labels {
    placed: Vec<(String, Rect)>,
    /// What no label may cover either: the wind arrow's handle, the ship.
    keep_clear: Vec<Rect>,
    bounds: Rect,
    /// Where the view's labels are looked up by the tests.
    id: egui::Id,
}

/// The temporary memory the view's labels are kept in, for [`placed_labels`].
const LABELS_ID: &str = "towing_plan_labels";

/// The text and rect of each label the view from above drew in the last frame (tests: no
/// two overlap).
pub fn placed_labels(ctx: &egui::Context) -> Vec<(String, Rect)> {
    ctx.data(|d| d.get_temp(egui::Id::unique(LABELS_ID)))
        .unwrap_or_default()
}

impl Labels {
    fn new(painter: &egui::Painter) -> Self {
        Self {
            placed: Vec::new(),
            keep_clear: Vec::new(),
            bounds: painter.clip_rect().shrink(2.0),
            id: egui::Id::unique(LABELS_ID),
        }
    }

    /// `r` moved inside the view, where it would stick out.
    fn inside(&self, r: Rect) -> Rect {
        let b = self.bounds;
        r.translate(vec2(
            (b.left() - r.left()).max(0.0) + (b.right() - r.right()).min(0.0),
            (b.top() - r.top()).max(0.0) + (b.bottom() - r.bottom()).min(0.0),
        ))
    }

    fn clear(&self, r: Rect) -> bool {
        let placed = self.placed.iter().map(|(_, q)| q);
        placed.chain(&self.keep_clear).all(|q| !q.intersects(r))
    }

    /// A label anchored at `at`, moved along `away` (or across it) if it would cover one
    /// placed before.
    fn add(
        &mut self,
        painter: &egui::Painter,
        (at, align, away): (Pos2, Align2, Vec2),
        text: &str,
        size: f32,
        colour: Color32,
        pal: &Palette,
    ) {
        let galley = painter.layout_no_wrap(text.to_string(), FontId::proportional(size), colour);
        let first = self.inside(align.anchor_size(at, galley.size()).expand(2.0));
        let away = if away.length() > 0.0 {
            away.normalized()
        } else {
            vec2(0.0, 1.0)
        };
        let across = vec2(-away.y, away.x);
        let r = (0..60)
            .flat_map(|k| {
                let d = 3.0 * k as f32;
                [away * d, across * d, -across * d, -away * d]
            })
            .map(|v| self.inside(first.translate(v)))
            .find(|r| self.clear(*r))
            .unwrap_or(first);
        painter.rect_filled(r, 3.0, pal.plate);
        painter.galley(r.min + vec2(2.0, 2.0), galley, colour);
        self.placed.push((text.to_string(), r));
    }

    /// Keep this frame's labels for [`placed_labels`].
    fn keep(self, ctx: &egui::Context) {
        ctx.data_mut(|d| d.insert_temp(self.id, self.placed));
    }
}

/// Draw the view into `rect` and take its input; a new wind angle is queued as one
/// [`Action::Set`] of `wind.angle_deg`.
pub fn plan_view(
    ui: &mut Ui,
    rect: Rect,
    drag: &mut WindDrag,
    scene: &PlanScene,
    actions: &mut Vec<Action>,
) {
    let p = scene.params;
    let g = Geometry::of(rect);
    let resp = ui.allocate_rect(rect, Sense::click_and_drag());
    let shown = drag.held_deg.unwrap_or(p.wind.angle_deg);
    let name = Tw::PlanName.fill(&[("deg", &num(shown, 0))]);
    resp.widget_info(|| egui::WidgetInfo::slider(true, shown, &name));

    // Input: a drag that starts on the wind arrow turns it; the arrow keys turn it by 5°.
    let now = handle_input(ui, &resp, rect, &g, drag, p.wind.angle_deg);
    if let Some(a) = now {
        actions.push(Action::Set("wind.angle_deg", Value::from(a)));
    }
    let shown = drag.held_deg.unwrap_or(p.wind.angle_deg);

    let pal = Palette::of(ui);
    let painter = ui.painter_at(rect);
    let mut marks = Marks::default();
    painter.rect_filled(rect, 4.0, pal.ground);
    let m_px = g.radius / p.cable.length_m as f32;
    // Distance rings every quarter of the line, the outer one the line's length, labelled
    // across the wind: the wind arrows and their labels stand upwind of the ship, the kite's
    // track downwind, so a label there covers neither.
    let across = ring_label_direction(shown, scene.out.side_n);
    for k in 1..=4 {
        let rr = g.radius * k as f32 / 4.0;
        let stroke = Stroke::new(if k == 4 { 1.2 } else { 0.8 }, pal.grid_strong);
        painter.circle_stroke(g.c, rr, stroke);
    }
    // The course, dashed ahead of the bow.
    let top = pos2(g.c.x, rect.top() + 18.0);
    painter.extend(Shape::dashed_line(
        &[g.c - vec2(0.0, 22.0), top],
        Stroke::new(1.2, pal.text),
        6.0,
        4.0,
    ));
    // The kite's track on the sea and the line to the kite.
    let pts: Vec<Pos2> = scene
        .trail
        .iter()
        .map(|t| {
            let q = t.pos_m();
            g.at(q.x, q.y, m_px)
        })
        .collect();
    for (w, t) in pts.windows(2).zip(scene.trail.iter().skip(1)) {
        painter.line_segment(
            [w[0], w[1]],
            Stroke::new(2.0, theme::trail_colour(t.traction_n)),
        );
    }
    if pts.len() > 1 {
        marks.add(2, Hit::Line(pts.clone()), Tw::PlanKey.t());
    }
    let kite = g.at(scene.out.position.x, scene.out.position.y, m_px);
    painter.line_segment([g.c, kite], Stroke::new(1.0, pal.tether));
    painter.circle_filled(kite, 5.0, theme::trail_colour(scene.out.traction_n as f32));
    painter.circle_stroke(kite, 6.5, Stroke::new(1.5, pal.here));
    // The ship: a hull bow up (not to scale).
    let s = (g.radius * 0.09).clamp(8.0, 22.0);
    let hull = vec![
        g.c + vec2(0.0, -2.2 * s),
        g.c + vec2(0.7 * s, -0.8 * s),
        g.c + vec2(0.7 * s, 1.6 * s),
        g.c + vec2(-0.7 * s, 1.6 * s),
        g.c + vec2(-0.7 * s, -0.8 * s),
    ];
    painter.add(Shape::convex_polygon(
        hull,
        Color32::from_gray(140),
        Stroke::new(1.0, pal.text),
    ));
    marks.add(
        0,
        Hit::Point(g.c, s),
        crate::app::i18n::flight::Fl::HoverShip.t(),
    );

    // The labels, the most needed first: a later one gives way to an earlier one.
    let mut labels = Labels::new(&painter);
    let handle = g.handle(shown);
    labels.keep_clear = vec![
        Rect::from_center_size(handle, Vec2::splat(22.0)),
        Rect::from_center_size(g.c + vec2(0.0, -0.3 * s), vec2(1.4 * s, 3.8 * s)),
    ];
    if let Some(h) = drag.held_deg {
        let at = rect.center_bottom() - vec2(0.0, 8.0);
        let held = Tw::Held.fill(&[("deg", &num(h, 0))]);
        let place = (at, Align2::CENTER_BOTTOM, vec2(0.0, -1.0));
        labels.add(&painter, place, &held, 13.0, pal.wind, &pal);
    }
    let gust = crate::sim::turbulence::gust_ratio(p, scene.out);
    paint_winds(
        &painter,
        &g,
        (p, gust),
        shown,
        (&pal, &mut marks),
        &mut labels,
    );
    paint_pull(&painter, &g, scene.out, &pal, &mut labels);
    let course = (top + vec2(4.0, -2.0), Align2::LEFT_CENTER, vec2(1.0, 0.0));
    labels.add(&painter, course, Tw::Course.t(), 12.0, pal.text, &pal);
    // The distance rings, every half line's length, across the wind from the ship.
    for k in [2, 4] {
        let rr = g.radius * k as f32 / 4.0;
        let m = p.cable.length_m * k as f64 / 4.0;
        let at = (g.c + across * rr + vec2(3.0, 1.0), Align2::LEFT_TOP, across);
        let ring = Tw::Ring.fill(&[("m", &num(m, 0))]);
        labels.add(&painter, at, &ring, 11.0, pal.text, &pal);
    }
    labels.keep(ui.ctx());
    if resp.has_focus() {
        painter.rect_stroke(
            rect.shrink(1.0),
            2.0,
            Stroke::new(2.5, pal.focus),
            egui::StrokeKind::Inside,
        );
    }
    marks.explain(&resp);
}

/// The drag and key handling; returns the wind angle to apply now, if any.
fn handle_input(
    ui: &Ui,
    resp: &egui::Response,
    rect: Rect,
    g: &Geometry,
    drag: &mut WindDrag,
    angle: f64,
) -> Option<f64> {
    if resp.clicked() || resp.drag_started() {
        resp.request_focus();
    }
    if resp.drag_started() {
        let origin = ui.input(|i| i.pointer.press_origin());
        let grabbed = origin.or(resp.interact_pointer_pos()).is_some_and(|q| {
            let tail = g.handle(angle);
            let head = g.c + (tail - g.c) * 0.3;
            seg_distance(q, tail, head) <= GRAB_REACH
        });
        if grabbed {
            drag.held_deg = Some(angle);
        }
    }
    if drag.held_deg.is_some() {
        if let Some(q) = ui.ctx().pointer_latest_pos() {
            drag.held_deg = Some(angle_at(rect, q));
        }
        if resp.drag_stopped() || !resp.dragged() {
            let a = drag.held_deg.take().expect("held");
            return (a != angle).then_some(a);
        }
        return None;
    }
    if resp.has_focus() {
        ui.memory_mut(|m| {
            m.set_focus_lock_filter(
                resp.id,
                egui::EventFilter {
                    horizontal_arrows: true,
                    ..Default::default()
                },
            )
        });
        let (l, r) = ui.input(|i| {
            (
                i.key_pressed(Key::ArrowLeft),
                i.key_pressed(Key::ArrowRight),
            )
        });
        // Left turns the arrow anticlockwise on screen, as the pointer would.
        if l {
            return Some(turned(angle, -KEY_STEP_DEG));
        }
        if r {
            return Some(turned(angle, KEY_STEP_DEG));
        }
    }
    None
}

/// The true wind (with its handle) and the apparent wind at the ship, both blowing over it,
/// their speeds `gust` times the steady ones ([`crate::sim::turbulence::gust_ratio`]): the
/// true wind's arrow runs 0.7 of the way from its handle to the ship in the steady wind and
/// grows and shrinks with the gust.
fn paint_winds(
    painter: &egui::Painter,
    g: &Geometry,
    (p, gust): (&Params, f64),
    angle: f64,
    (pal, marks): (&Palette, &mut Marks),
    labels: &mut Labels,
) {
    let d = angle.to_radians();
    let w = p.wind.speed_ref_m_s * gust;
    let tail = g.handle(angle);
    let head = tail + (g.c - tail) * (0.7 * gust as f32).clamp(0.15, 0.95);
    arrow(painter, tail, head, 4.0, pal.wind);
    painter.circle_filled(tail, 9.0, pal.wind);
    painter.circle_stroke(tail, 9.0, Stroke::new(1.5, pal.text));
    let out = (tail - g.c).normalized();
    let text = Tw::TrueWind.fill(&[("speed", &num(w, 1))]);
    let place = (tail + out * 14.0, anchor_for(out), out);
    labels.add(painter, place, &text, 13.0, pal.wind, pal);
    marks.add(1, Hit::Line(vec![tail, head]), Tw::HoverTrueWind.t());
    // The apparent wind at the ship: the true wind less the ship's own motion (eq. 7), both
    // at the height of the figure's centre, where the placement's reference takes it (the
    // wind there is not w_0 at h_0, and the apparent wind's direction depends on it).
    let w_h = gust * towing::true_wind_m_s(p, towing::figure_centre_height_m(p));
    let (ax, ay) = (w_h * d.cos() - p.ship.speed_m_s, w_h * d.sin());
    let a = ax.hypot(ay);
    let colour = pal.forces[5];
    if p.ship.speed_m_s == 0.0 {
        let below = tail + out * 14.0 + vec2(0.0, 18.0);
        let place = (below, anchor_for(out), vec2(0.0, 1.0));
        labels.add(painter, place, Tw::ApparentSame.t(), 13.0, colour, pal);
        return;
    }
    if a < 1e-9 || w_h <= 0.0 {
        return;
    }
    let u = -Geometry::dir(ax / a, ay / a);
    let len = (tail - head).length() * (a / w_h) as f32;
    let a_head = g.c + u * (head - g.c).length();
    let a_tail = a_head + u * len;
    arrow(painter, a_tail, a_head, 3.0, colour);
    marks.add(1, Hit::Line(vec![a_tail, a_head]), Tw::HoverApparent.t());
    let text = Tw::ApparentWind.fill(&[("speed", &num(a, 1))]);
    // Beside the middle of its arrow, on the side away from the true wind's: inside the
    // line's ring, clear of the true wind's label beyond the handle and of the rings' labels.
    let mut side = vec2(-u.y, u.x);
    if side.dot(out) > 0.0 {
        side = -side;
    }
    let place = (
        a_head + u * (len / 2.0) + side * 10.0,
        anchor_for(side),
        side,
    );
    labels.add(painter, place, &text, 13.0, colour, pal);
}

/// The screen direction across the wind at wind angle `angle_deg` in which the distance
/// rings are labelled: of the two, the one away from the sideways pull's arrow and label
/// (`side_n` > 0 draws it to port, on the left), and rather down than up (the course and the
/// forward pull run up from the ship).
fn ring_label_direction(angle_deg: f64, side_n: f64) -> Vec2 {
    let d = angle_deg.to_radians();
    // The wind's screen direction is (sin δ, cos δ) from the ship to its handle.
    let a = vec2(d.cos() as f32, -(d.sin() as f32));
    let away = if side_n >= 0.0 { 1.0 } else { -1.0 };
    let score = |v: Vec2| v.x * away + 0.5 * v.y;
    if score(a) >= score(-a) {
        a
    } else {
        -a
    }
}

/// The label anchor that puts text beyond a point in direction `u`.
fn anchor_for(u: Vec2) -> Align2 {
    let h = if u.x > 0.35 {
        egui::Align::Min
    } else if u.x < -0.35 {
        egui::Align::Max
    } else {
        egui::Align::Center
    };
    let v = if u.y > 0.35 {
        egui::Align::Min
    } else if u.y < -0.35 {
        egui::Align::Max
    } else {
        egui::Align::Center
    };
    Align2([h, v])
}

/// The line's pull at the ship now: forward along the course and sideways, labelled in kN.
fn paint_pull(
    painter: &egui::Painter,
    g: &Geometry,
    o: &StepOutput,
    pal: &Palette,
    labels: &mut Labels,
) {
    let k = g.radius / FORCE_FULL_N as f32;
    let fwd = Geometry::dir(o.forward_n, 0.0) * k;
    let side = Geometry::dir(0.0, o.side_n) * k;
    let (cf, cs) = (theme::ink(theme::GOOD), theme::ink(theme::CAUTION));
    arrow(painter, g.c, g.c + fwd, 4.0, cf);
    arrow(painter, g.c, g.c + side, 4.0, cs);
    let f = Tw::Forward.fill(&[("kn", &kn(o.forward_n))]);
    let fa = if o.forward_n >= 0.0 {
        Align2::LEFT_BOTTOM
    } else {
        Align2::LEFT_TOP
    };
    let up = if o.forward_n >= 0.0 { -1.0 } else { 1.0 };
    let place = (g.c + fwd + vec2(6.0, 0.0), fa, vec2(0.0, up));
    labels.add(painter, place, &f, 13.0, cf, pal);
    let s = if o.side_n >= 0.0 {
        Tw::ToPort.fill(&[("kn", &kn(o.side_n))])
    } else {
        Tw::ToStarboard.fill(&[("kn", &kn(-o.side_n))])
    };
    let sa = if o.side_n >= 0.0 {
        Align2::RIGHT_TOP
    } else {
        Align2::LEFT_TOP
    };
    let out = if o.side_n >= 0.0 { -1.0 } else { 1.0 };
    let place = (g.c + side + vec2(0.0, 8.0), sa, vec2(out, 0.5));
    labels.add(painter, place, &s, 13.0, cs, pal);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rings_are_labelled_across_the_wind_away_from_the_sideways_pull() {
        for angle in [0.0, 30.0, 60.0, 90.0, 135.0, -60.0] {
            for side in [-500.0, 500.0] {
                let u = ring_label_direction(angle, side);
                let d = f64::to_radians(angle);
                let upwind = vec2(d.sin() as f32, d.cos() as f32);
                assert!(
                    u.dot(upwind).abs() < 1e-6,
                    "{angle}°: {u:?} not across the wind"
                );
                // Not on the side the sideways arrow points to (port: left), unless the
                // wind is abeam and both choices are vertical.
                let arrow_x = if side > 0.0 { -1.0 } else { 1.0 };
                assert!(u.x * arrow_x <= 1e-6, "{angle}°, side {side}: {u:?}");
            }
        }
        // Abeam, down rather than up the course.
        assert!(ring_label_direction(90.0, 1.0).y > 0.99);
    }

    #[test]
    fn the_handle_sits_upwind_and_the_angle_at_it_is_the_angle() {
        let rect = Rect::from_min_size(pos2(0.0, 0.0), vec2(400.0, 300.0));
        // Wind from behind: the handle below the ship; from starboard: on its right.
        let h0 = wind_handle(rect, 0.0);
        assert!(h0.y > rect.center().y && (h0.x - rect.center().x).abs() < 1e-3);
        let h90 = wind_handle(rect, 90.0);
        assert!(h90.x > rect.center().x);
        for a in [-170.0, -90.0, -30.0, 0.0, 45.0, 90.0, 135.0, 180.0] {
            assert_eq!(angle_at(rect, wind_handle(rect, a)), a, "{a}");
        }
        assert_eq!(turned(178.0, 5.0), -177.0);
        assert_eq!(turned(-178.0, -5.0), 177.0);
    }
}
