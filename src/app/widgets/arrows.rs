//! The force arrows on the kite. Each force has, besides its colour, a line style and a name
//! written at its tip: a red-green colour-blind student (one boy in twelve) sees the lift,
//! the two drags and the tether pull in nearly the same olive, so the colour alone cannot
//! say which arrow is the traction.

use crate::app::i18n::flight::Fl;
use crate::app::widgets::theme::Palette;
use egui::{vec2, FontId, Painter, Pos2, Rect, Shape, Stroke, Vec2};

/// The force arrows' legend names, in [`crate::sim::Forces::to_array`]'s order and then the
/// apparent wind; their colours are the palette's `forces`.
pub const FORCE_NAMES: [Fl; 6] = [
    Fl::ForceLift,
    Fl::ForceKiteDrag,
    Fl::ForceLineDrag,
    Fl::ForceGravity,
    Fl::ForceTether,
    Fl::ForceWind,
];

/// How an arrow's shaft is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dash {
    Solid,
    /// Long dashes.
    Dashed,
    /// Short dashes, close together.
    Dotted,
}

/// The line style and width of each arrow, in [`FORCE_NAMES`]'s order: the tether pull (the
/// traction the lessons ask about) solid and thickest, the two drags dashed and dotted.
pub const FORCE_STYLE: [(Dash, f32); 6] = [
    (Dash::Solid, 2.5),
    (Dash::Dashed, 2.5),
    (Dash::Dotted, 2.5),
    (Dash::Solid, 2.0),
    (Dash::Solid, 3.5),
    (Dash::Dashed, 1.8),
];

/// A shaft from `a` to `b` in `dash`.
pub fn shaft(painter: &Painter, a: Pos2, b: Pos2, stroke: Stroke, dash: Dash) {
    let (on, off) = match dash {
        Dash::Solid => {
            painter.line_segment([a, b], stroke);
            return;
        }
        Dash::Dashed => (7.0, 4.0),
        Dash::Dotted => (2.5, 3.0),
    };
    painter.extend(Shape::dashed_line(&[a, b], stroke, on, off));
}

/// An arrow from `from` along `v` in `dash`, its head solid.
pub fn arrow(painter: &Painter, from: Pos2, v: Vec2, stroke: Stroke, dash: Dash) {
    let tip = from + v;
    shaft(painter, from, tip, stroke, dash);
    let len = v.length();
    if len < 1e-3 {
        return;
    }
    let d = v / len;
    let head = (len * 0.25).min(10.0);
    let rot = |a: f32| {
        let (s, c) = a.sin_cos();
        vec2(c * d.x - s * d.y, s * d.x + c * d.y)
    };
    painter.line_segment([tip, tip - rot(0.45) * head], stroke);
    painter.line_segment([tip, tip - rot(-0.45) * head], stroke);
}

/// The arrows from the kite at `kite` (screen vectors, in [`FORCE_NAMES`]'s order; shorter
/// than a point are left out), each with its name beside its tip on a plate. A name that
/// would cover one already written is left out: the legend still has it.
/// Returns the box of the arrows and their names.
pub fn force_arrows(painter: &Painter, kite: Pos2, arrows: &[Vec2; 6], pal: &Palette) -> Rect {
    let font = FontId::proportional(11.0);
    let mut taken: Vec<Rect> = vec![Rect::from_center_size(kite, vec2(24.0, 24.0))];
    for (i, v) in arrows.iter().enumerate() {
        let (dash, width) = FORCE_STYLE[i];
        if v.length() > 1.0 {
            arrow(painter, kite, *v, Stroke::new(width, pal.forces[i]), dash);
            taken[0] = taken[0].union(Rect::from_two_pos(kite, kite + *v).expand(6.0));
        }
    }
    let mut all = taken[0];
    for (i, v) in arrows.iter().enumerate() {
        if v.length() < 14.0 {
            continue;
        }
        let d = *v / v.length();
        let galley = painter.layout_no_wrap(FORCE_NAMES[i].t().into(), font.clone(), pal.forces[i]);
        let size = galley.size() + vec2(6.0, 2.0);
        // Beyond the tip, on the side the arrow points to.
        let centre = kite + *v + d * (6.0 + 0.5 * (size.x * d.x.abs() + size.y * d.y.abs()));
        let r = Rect::from_center_size(centre, size);
        if taken.iter().any(|t| t.intersects(r)) || !painter.clip_rect().contains_rect(r) {
            continue;
        }
        taken.push(r);
        all = all.union(r);
        painter.rect_filled(r, 3.0, pal.plate);
        painter.galley(r.min + vec2(3.0, 1.0), galley, pal.forces[i]);
    }
    all
}

/// The legend's sample of force `i`: a short arrow in its colour and style.
pub fn sample(painter: &Painter, at: Pos2, i: usize, pal: &Palette) {
    let (dash, width) = FORCE_STYLE[i];
    arrow(
        painter,
        at,
        vec2(20.0, 0.0),
        Stroke::new(width.min(3.0), pal.forces[i]),
        dash,
    );
}
