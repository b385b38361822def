//! The polar as sailors read it, as `kiteloop polar --plot` draws it: around, where the wind
//! comes from seen from the ship (from behind at the bottom, from starboard on the right);
//! outward, the mean forward pull, with labelled rings in kN. Down-loops and up-loops are
//! two curves; an angle at which nothing flew is a cross on the outer ring, never a point
//! at 0. The polar is mirror-symmetric (tests/towing.rs), so one half shows all of it: the
//! starboard half, or, while the wind blows from port (δ < 0), the port half on the left,
//! as the view from above draws that wind, its angles negative. A click on a point, or its
//! button in the table below, flies that angle and direction.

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

/// A row's hover text, its angle on the side of the wind now (`side` −1: from port).
fn point_text(r: &PolarRow, side: f64) -> String {
    let dir = Common::direction(r.direction);
    let deg = num(side * r.wind_angle_deg, 0);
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

/// Which half of the polar the wind angle `now_deg` is drawn in: 1 the starboard half (on
/// the right), −1 the port half (on the left, while the wind blows from port).
pub fn side_of(now_deg: f64) -> f64 {
    if now_deg < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// The polar's centre (the ship) in `rect` while the wind angle is `now_deg`: the spine at
/// the left for the starboard half, at the right for the port half.
fn centre_in(rect: Rect, now_deg: f64) -> Pos2 {
    if side_of(now_deg) > 0.0 {
        pos2(rect.left() + LEFT, rect.center().y)
    } else {
        pos2(rect.right() - LEFT, rect.center().y)
    }
}

/// The screen point of wind angle `delta_deg` at `share` of the outer ring's radius, in a
/// polar drawn in `rect` while the wind angle is `now_deg`: from behind at the bottom, from
/// the side the wind now blows from (starboard on the right, port on the left), as the view
/// from above draws it.
pub fn point_at(rect: Rect, now_deg: f64, delta_deg: f64, share: f64) -> Pos2 {
    let a = delta_deg.abs().to_radians() as f32;
    let side = side_of(now_deg) as f32;
    centre_in(rect, now_deg) + vec2(side * a.sin(), a.cos()) * radius_in(rect) * share as f32
}

/// The class log's runs recorded on tab `tab` (the Towing tab's key) as polar points: each
/// its wind angle, deg, and mean forward pull, N.
pub fn class_points(log: &[crate::app::formats::class_log::LogRow], tab: &str) -> Vec<(f64, f64)> {
    (log.iter())
        .filter(|r| r.tab == tab)
        .map(|r| (r.wind_angle_deg, r.forward_mean_n))
        .collect()
}

/// Draw the polar of `rows` into `rect`, with the angle flying now marked and the class's
/// own runs (`class`: each a wind angle, deg, and a mean forward pull, N, from the class
/// log) as squares beside the model's points; a click on a point queues its flight (on the
/// side the wind blows from now).
pub fn polar_plot(
    ui: &mut Ui,
    rect: Rect,
    rows: &[PolarRow],
    p: &Params,
    (best_key, class): (Option<&'static str>, &[(f64, f64)]),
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
            .chain(class.iter().map(|c| c.1))
            .map(|f| f / 1e3),
    );
    let now = p.wind.angle_deg;
    let side = side_of(now);
    let c = centre_in(rect, now);
    // δ (0: wind from behind, at the bottom) to a screen point, on the wind's side.
    let at = |delta: f64, share: f64| point_at(rect, now, delta, share);
    // The spine's labels beyond it, away from the half disc.
    let (spine_dx, spine_align) = if side > 0.0 {
        (-4.0, Align2::RIGHT_CENTER)
    } else {
        (4.0, Align2::LEFT_CENTER)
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
            at(180.0, share) + vec2(spine_dx, 0.0),
            spine_align,
            format!("{} kN", num(f, decimals(rings.step))),
            font.clone(),
            pal.text,
        );
    }
    // Spokes every 30°, labelled with the wind angle beyond the outer ring (not where the
    // angle flying now is labelled); 0° and 180° beside the spine's ring labels.
    for k in 0..=6 {
        let d = 30.0 * k as f64;
        painter.line_segment([c, at(d, 1.0)], Stroke::new(0.6, pal.grid));
        if (d - now.abs()).abs() < 12.0 {
            continue;
        }
        let u = (at(d, 1.0) - c).normalized();
        let (q, align) = if k == 0 || k == 6 {
            (
                at(d, 1.0) + u * 10.0 - vec2(spine_dx * 1.5, 0.0),
                spine_align.flipped_x(),
            )
        } else {
            (at(d, 1.0) + u * 14.0, Align2::CENTER_CENTER)
        };
        let deg = format!("{}°", num(side * d, 0));
        painter.text(q, align, deg, font.clone(), pal.text);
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
                    marks.add(0, Hit::Point(q, 4.0), point_text(r, side));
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
                    marks.add(0, Hit::Point(q, e), point_text(r, side));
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
    // The class's runs: hollow squares in the text's colour, over the model's curves.
    for &(delta, forward) in class {
        let q = at(delta.abs(), rings.share(forward / 1e3));
        let sq = Rect::from_center_size(q, vec2(9.0, 9.0));
        painter.rect_stroke(
            sq,
            0.0,
            Stroke::new(2.0, pal.text),
            egui::StrokeKind::Middle,
        );
        let text = Tw::ClassPoint.fill(&[("deg", &num(delta, 0)), ("f", &kn(forward))]);
        marks.add(0, Hit::Point(q, 5.0), text);
    }
    // The key, in the top corner the half disc leaves free.
    let (key_x, key_align) = if side > 0.0 {
        (rect.right() - 4.0, Align2::RIGHT_TOP)
    } else {
        (rect.left() + 4.0, Align2::LEFT_TOP)
    };
    let mut y = rect.top() + 4.0;
    for (name, colour) in [
        (Common::DirDown.t(), theme::ink(theme::DIRECTION_DOWN)),
        (Common::DirUp.t(), theme::ink(theme::DIRECTION_UP)),
        (Tw::Legend.t(), pal.text),
        (
            if class.is_empty() {
                ""
            } else {
                Tw::ClassLegend.t()
            },
            pal.text,
        ),
    ] {
        painter.text(
            pos2(key_x, y),
            key_align,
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
            let mirrored = PolarRow {
                wind_angle_deg: side * r.wind_angle_deg,
                ..(*r).clone()
            };
            actions.push(fly(&mirrored, best_key));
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
