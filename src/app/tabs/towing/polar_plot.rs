//! The polar as sailors read it, as `kiteloop polar --plot` draws it: around, where the wind
//! comes from seen from the ship (from behind at the bottom, from starboard on the right);
//! outward, the mean forward pull, with labelled rings in kN. Down-loops and up-loops are
//! two curves; an angle at which nothing flew is a cross on the outer ring, never a point
//! at 0. The polar is mirror-symmetric (tests/towing.rs), so one half shows all of it. A
//! click on a point, or its button in the table below, flies that angle and direction.

use crate::app::i18n::common::Common;
use crate::app::i18n::towing::Tw;
use crate::app::i18n::{kn, num};
use crate::app::tab::Action;
use crate::app::widgets::marks::{Hit, Marks};
use crate::app::widgets::theme::{self, Palette};
use crate::sim::polar::{PolarRow, Rings};
use crate::sim::{Direction, Params};
use egui::{pos2, vec2, Align2, FontId, Pos2, Rect, Sense, Shape, Stroke, Ui};
use serde_json::Value;

/// Pointer distance within which a click picks a point, points.
const PICK_REACH: f32 = 12.0;

/// The actions that fly a polar row live: its angle and direction, and its placement if it
/// has one.
pub fn fly(row: &PolarRow, best_key: Option<&'static str>) -> Action {
    let mut set: Vec<(&'static str, Value)> = vec![
        ("wind.angle_deg", Value::from(row.wind_angle_deg)),
        ("path.direction", Value::from(row.direction.as_str())),
    ];
    if let (Some(k), Some(x)) = (best_key, row.placement) {
        set.push((k, Value::from(x)));
    }
    let why = Tw::WhyFly.fill(&[
        ("deg", &num(row.wind_angle_deg, 0)),
        ("dir", &Common::direction(row.direction)),
    ]);
    Action::SetMany(set, why)
}

/// A row's hover text.
fn point_text(r: &PolarRow) -> String {
    let dir = Common::direction(r.direction);
    let deg = num(r.wind_angle_deg, 0);
    if !r.flew {
        return Tw::NoFlightTip.fill(&[("deg", &deg), ("dir", &dir)]);
    }
    let place = r.placement.map_or(String::new(), |x| {
        Tw::Placement.fill(&[("off", &num(x, 0))])
    });
    let o = |x: Option<f64>| x.map_or("–".to_string(), kn);
    Tw::Point.fill(&[
        ("deg", &deg),
        ("dir", &dir),
        ("fwd", &o(r.forward_mean_n)),
        ("side", &o(r.side_mean_n)),
        ("t", &o(r.mean_traction_n)),
        ("place", &place),
    ])
}

/// Room left of the half disc (the ring labels), right of it and above and below it, points.
const LEFT: f32 = 62.0;
const RIGHT: f32 = 56.0;
const V_MARGIN: f32 = 30.0;

/// The half disc's radius in `rect`.
fn radius_in(rect: Rect) -> f32 {
    (rect.height() / 2.0 - V_MARGIN)
        .min(rect.width() - LEFT - RIGHT)
        .max(40.0)
}

/// The height at which a polar `w` wide is as large as its width allows.
pub fn height_for_width(w: f32) -> f32 {
    2.0 * ((w - LEFT - RIGHT).max(40.0) + V_MARGIN)
}

/// Draw the polar of `rows` into `rect`, with the angle flying now marked; a click on a
/// point queues its flight.
pub fn polar_plot(
    ui: &mut Ui,
    rect: Rect,
    rows: &[PolarRow],
    p: &Params,
    best_key: Option<&'static str>,
    actions: &mut Vec<Action>,
) {
    let resp = ui.allocate_rect(rect, Sense::click());
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, Tw::PolarName.t()));
    let pal = Palette::of(ui);
    let painter = ui.painter_at(rect);
    let font = FontId::proportional(11.0);
    let rings = Rings::of(
        rows.iter()
            .filter_map(|r| r.forward_mean_n)
            .map(|f| f / 1e3),
    );
    let radius = radius_in(rect);
    let c = pos2(rect.left() + LEFT, rect.center().y);
    // δ (0: wind from behind, at the bottom) to a screen point: from starboard on the right.
    let at = |delta: f64, share: f64| {
        let a = delta.abs().to_radians() as f32;
        c + vec2(a.sin(), a.cos()) * radius * share as f32
    };
    // Rings, each labelled with its force at the top of the spine.
    for f in rings.forces() {
        let share = rings.share(f);
        let pts: Vec<Pos2> = (0..=60).map(|k| at(3.0 * k as f64, share)).collect();
        let stroke = if rings.is_zero(f) {
            Stroke::new(2.0, pal.text)
        } else {
            Stroke::new(0.8, pal.grid_strong)
        };
        painter.add(Shape::line(pts, stroke));
        painter.text(
            at(180.0, share) + vec2(-4.0, 0.0),
            Align2::RIGHT_CENTER,
            format!("{} kN", num(f, decimals(rings.step))),
            font.clone(),
            pal.text,
        );
    }
    // Spokes every 30°, labelled with the wind angle beyond the outer ring (not where the
    // angle flying now is labelled); 0° and 180° beside the spine's ring labels.
    let now = p.wind.angle_deg;
    for k in 0..=6 {
        let d = 30.0 * k as f64;
        painter.line_segment([c, at(d, 1.0)], Stroke::new(0.6, pal.grid));
        if (d - now.abs()).abs() < 12.0 {
            continue;
        }
        let u = (at(d, 1.0) - c).normalized();
        let (q, align) = if k == 0 || k == 6 {
            (at(d, 1.0) + u * 10.0 + vec2(6.0, 0.0), Align2::LEFT_CENTER)
        } else {
            (at(d, 1.0) + u * 14.0, Align2::CENTER_CENTER)
        };
        painter.text(q, align, format!("{}°", num(d, 0)), font.clone(), pal.text);
    }
    // The ship at the centre, bow up.
    let s = 7.0;
    painter.add(Shape::convex_polygon(
        vec![
            c + vec2(0.0, -2.0 * s),
            c + vec2(0.7 * s, s),
            c + vec2(-0.7 * s, s),
        ],
        egui::Color32::from_gray(140),
        Stroke::NONE,
    ));
    // The angle flying now.
    painter.extend(Shape::dashed_line(
        &[c, at(now, 1.04)],
        Stroke::new(1.5, pal.here),
        5.0,
        4.0,
    ));
    let u = (at(now, 1.0) - c).normalized();
    painter.text(
        at(now, 1.0) + u * 18.0,
        Align2::CENTER_CENTER,
        Tw::Now.fill(&[("deg", &num(now, 0))]),
        font.clone(),
        pal.here,
    );
    // The curves, their points and the crosses of no flight.
    let mut marks = Marks::default();
    let mut picks: Vec<(Pos2, &PolarRow)> = Vec::new();
    for d in [Direction::Down, Direction::Up] {
        let colour = theme::direction_colour(d);
        // Down-loops under, thicker; up-loops over them, thinner with hollow points, so two
        // curves that nearly coincide both stay visible.
        let width = if d == Direction::Down { 4.0 } else { 1.5 };
        let mine: Vec<&PolarRow> = rows.iter().filter(|r| r.direction == d).collect();
        let mut run: Vec<Pos2> = Vec::new();
        for r in &mine {
            match r.forward_mean_n {
                Some(fw) => {
                    let q = at(r.wind_angle_deg, rings.share(fw / 1e3));
                    run.push(q);
                    picks.push((q, r));
                    marks.add(0, Hit::Point(q, 4.0), point_text(r));
                }
                None => {
                    if run.len() > 1 {
                        painter.add(Shape::line(
                            std::mem::take(&mut run),
                            Stroke::new(2.0, colour),
                        ));
                    }
                    run.clear();
                    let q = at(r.wind_angle_deg, 1.0);
                    let e = 5.0;
                    let st = Stroke::new(2.0, colour);
                    painter.line_segment([q + vec2(-e, -e), q + vec2(e, e)], st);
                    painter.line_segment([q + vec2(-e, e), q + vec2(e, -e)], st);
                    marks.add(0, Hit::Point(q, e), point_text(r));
                }
            }
        }
        if run.len() > 1 {
            painter.add(Shape::line(run, Stroke::new(width, colour)));
        }
        for (q, r) in &picks {
            if r.direction == d && d == Direction::Down {
                painter.circle_filled(*q, 4.5, colour);
            } else if r.direction == d {
                painter.circle_stroke(*q, 3.5, Stroke::new(1.5, colour));
            }
        }
    }
    // The key, top left.
    let mut y = rect.top() + 4.0;
    for (name, colour) in [
        (Common::DirDown.t(), theme::ink(theme::DIRECTION_DOWN)),
        (Common::DirUp.t(), theme::ink(theme::DIRECTION_UP)),
        (Tw::Legend.t(), pal.text),
    ] {
        painter.text(
            pos2(rect.right() - 4.0, y),
            Align2::RIGHT_TOP,
            name,
            FontId::proportional(12.0),
            colour,
        );
        y += 15.0;
    }
    if resp.clicked() {
        let hit = resp.interact_pointer_pos().and_then(|q| {
            picks
                .iter()
                .map(|(x, r)| (x.distance(q), *r))
                .filter(|(d, _)| *d <= PICK_REACH)
                .min_by(|a, b| a.0.total_cmp(&b.0))
        });
        if let Some((_, r)) = hit {
            actions.push(fly(r, best_key));
        }
    }
    marks.explain(&resp);
}

/// Decimals for ring labels of this step.
fn decimals(step: f64) -> usize {
    (-step.log10()).ceil().clamp(0.0, 3.0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_labels_have_the_decimals_of_their_step() {
        assert_eq!(decimals(0.5), 1);
        assert_eq!(decimals(0.2), 1);
        assert_eq!(decimals(1.0), 0);
    }
}
