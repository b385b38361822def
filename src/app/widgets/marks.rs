//! The marks on the flight sphere that explain the figure: the target figure-eight drawn
//! with its straights solid and its turns dashed, moving chevrons that show which way round
//! it is flown (the paper's whole question: down-loops or up-loops), the "phase 0" tick where
//! each loop starts, and the hover explanations of every mark.
//!
//! Geometry is the core's ([`TargetPath`], eq. 15); this module only chooses and paints.

use crate::app::i18n::flight::Fl;
use crate::app::tab::Shared;
use crate::app::widgets::projection::Projector;
use crate::sim::path::TargetPath;
use crate::sim::Direction;
use egui::{Align2, Color32, FontId, Painter, Pos2, Response, Shape, Stroke, Ui};
use glam::DVec3;

/// Chevrons shown along the figure at once.
pub const CHEVRONS: usize = 8;
/// Wall seconds for a chevron to move on to the next one's place (the whole figure in
/// `CHEVRONS` times this): slow enough to read on a projector, fast enough to see moving.
pub const CHEVRON_STEP_S: f64 = 1.0;

/// Positions (m) and unit headings of the direction chevrons at wall time `time_s`: evenly
/// spaced along the target points from the phase origin, each heading the way the kite
/// flies them (index order × [`TargetPath::step`]: +1 down-loops, −1 up-loops), and all
/// moving that way as time goes on.
pub fn chevrons(path: &TargetPath, time_s: f64) -> Vec<(DVec3, DVec3)> {
    let nb = path.len();
    if nb < 2 {
        return Vec::new();
    }
    let spacing = nb as f64 / CHEVRONS as f64;
    let shift = (time_s / CHEVRON_STEP_S).rem_euclid(1.0) * spacing;
    let step = path.step as f64;
    (0..CHEVRONS)
        .map(|k| {
            // A fractional index along the flight direction, then the segment it lies on.
            let u = (path.phase_origin as f64 + step * (k as f64 * spacing + shift))
                .rem_euclid(nb as f64);
            let i0 = (u.floor() as usize).min(nb - 1);
            let i1 = (i0 + 1) % nb;
            let f = u - i0 as f64;
            let (a, b) = (path.points[i0], path.points[i1]);
            let heading = ((b - a) * step).normalize_or_zero();
            (a.lerp(b, f), heading)
        })
        .collect()
}

/// The loop direction a path is flown in (its index step: +1 down-loops, −1 up-loops).
pub fn direction_of(path: &TargetPath) -> Direction {
    if path.step > 0 {
        Direction::Down
    } else {
        Direction::Up
    }
}

/// The target figure-eight: straights solid, turns dashed (so the phase plot's shaded turns
/// can be found on the figure), about 200 points of the NB.
pub fn paint_target_path(
    painter: &Painter,
    pr: &Projector,
    path: &TargetPath,
    colour: Color32,
    width: f32,
) {
    let nb = path.len();
    if nb < 2 {
        return;
    }
    let every = (nb / 200).max(1);
    let mut run: Vec<Pos2> = Vec::new();
    let mut turn = path.is_turn(0);
    let flush = |run: &mut Vec<Pos2>, turn: bool| {
        if run.len() > 1 {
            let stroke = Stroke::new(width, colour);
            if turn {
                painter.extend(Shape::dashed_line(run, stroke, 5.0, 4.0));
            } else {
                painter.add(Shape::line(std::mem::take(run), stroke));
            }
        }
        run.clear();
    };
    for i in (0..nb).step_by(every).chain(std::iter::once(0)) {
        let q = pr.project(path.points[i]);
        let t = path.is_turn(i);
        if t != turn {
            // The boundary point belongs to both runs, so they join up.
            run.push(q);
            flush(&mut run, turn);
            turn = t;
        }
        run.push(q);
    }
    flush(&mut run, turn);
}

/// Chevrons (small arrowheads) along the figure in `colour`, pointing the way it is flown.
pub fn paint_chevrons(
    painter: &Painter,
    pr: &Projector,
    path: &TargetPath,
    time_s: f64,
    colour: Color32,
) {
    for (p, h) in chevrons(path, time_s) {
        let tip = pr.project(p);
        let d = pr.project_vec(h);
        if d.length() < 1e-6 {
            continue;
        }
        let d = d.normalized();
        let n = egui::vec2(-d.y, d.x);
        let back = tip - d * 7.0;
        painter.add(Shape::line(
            vec![back + n * 5.0, tip, back - n * 5.0],
            Stroke::new(2.5, colour),
        ));
    }
}

/// The "phase 0" tick across the figure at the phase origin, where each loop (and the
/// phase plot's 0 %) starts, and its label when `label` (runs drawn together share one).
pub fn paint_phase_origin(
    painter: &Painter,
    pr: &Projector,
    path: &TargetPath,
    colour: Color32,
    label: bool,
) {
    let Some(&p0) = path.points.get(path.phase_origin) else {
        return;
    };
    let q = pr.project(p0);
    let along = pr.project_vec(path.points[path.next(path.phase_origin)] - p0);
    let n = if along.length() > 1e-6 {
        let d = along.normalized();
        egui::vec2(-d.y, d.x)
    } else {
        egui::vec2(0.0, 1.0)
    };
    painter.line_segment([q - n * 8.0, q + n * 8.0], Stroke::new(2.5, colour));
    if !label {
        return;
    }
    painter.text(
        q + n * 10.0,
        Align2::CENTER_CENTER,
        Fl::PhaseZero.t(),
        FontId::proportional(11.0),
        colour,
    );
}

/// Where a mark is on the screen, for the hover test.
#[derive(Clone, Debug)]
pub enum Hit {
    /// A dot or a small symbol: its centre and radius, points.
    Point(Pos2, f32),
    /// A line through these screen points.
    Line(Vec<Pos2>),
    /// A key or sketch drawn over the view.
    Area(egui::Rect),
}

impl Hit {
    /// Distance from `p` to the mark's edge, points (0 inside a dot).
    pub fn distance(&self, p: Pos2) -> f32 {
        match self {
            Hit::Point(c, r) => (c.distance(p) - r).max(0.0),
            Hit::Area(r) => r.distance_to_pos(p),
            Hit::Line(pts) => pts
                .windows(2)
                .map(|w| segment_distance(p, w[0], w[1]))
                .fold(f32::INFINITY, f32::min),
        }
    }
}

fn segment_distance(p: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let len2 = ab.length_sq();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + ab * t)
}

/// Pointer distance within which a mark is explained, points.
pub const HOVER_REACH: f32 = 8.0;

/// The marks drawn this frame and what each means, for the hover explanations. Each mark
/// has a tier: among the marks within reach of the pointer the lowest tier wins (the kite
/// over the path it flies along, a turn over the path it is part of), then the nearest.
#[derive(Default)]
pub struct Marks {
    items: Vec<(u8, Hit, String)>,
}

impl Marks {
    /// Add a mark of tier `tier` (0 first).
    pub fn add(&mut self, tier: u8, hit: Hit, text: impl Into<String>) {
        self.items.push((tier, hit, text.into()));
    }

    /// The explanation of the mark under `p` (within [`HOVER_REACH`]).
    pub fn at(&self, p: Pos2) -> Option<&str> {
        self.items
            .iter()
            .map(|(tier, h, t)| (*tier, h.distance(p), t))
            .filter(|(_, d, _)| *d <= HOVER_REACH)
            .min_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)))
            .map(|(_, _, t)| t.as_str())
    }

    /// Show the explanation of the mark under the pointer as a tooltip of `resp`.
    pub fn explain(&self, resp: &Response) {
        if resp.dragged() {
            return;
        }
        if let Some(text) = resp.hover_pos().and_then(|p| self.at(p)) {
            resp.clone().on_hover_text_at_pointer(text);
        }
    }
}

// What the marks mean (their hover texts) is in the catalogue: `i18n::flight::Fl::Hover*`.

/// The screen polyline of the target path (about 100 points), for the hover test.
pub fn path_hit(pr: &Projector, path: &TargetPath) -> Hit {
    let every = (path.len() / 100).max(1);
    Hit::Line(
        (0..path.len())
            .step_by(every)
            .chain(std::iter::once(0))
            .filter_map(|i| path.points.get(i).map(|&p| pr.project(p)))
            .collect(),
    )
}

/// The screen polylines of the two turns (a quarter of the points each, centred on the
/// lobe ends t = 0 and π), so a pointer on a dashed part is told it is a turn.
pub fn turn_hits(pr: &Projector, path: &TargetPath) -> Vec<Hit> {
    let nb = path.len();
    let every = (nb / 100).max(1);
    [0, nb / 2]
        .into_iter()
        .filter(|&i| i < nb)
        .map(|i| {
            let pts: Vec<Pos2> = (0..=nb / 4)
                .step_by(every)
                .map(|k| pr.project(path.points[(i + nb - nb / 8 + k) % nb]))
                .collect();
            Hit::Line(pts)
        })
        .collect()
}

/// A point mark at the screen position of `p`.
pub fn point(pr: &Projector, p: DVec3, r: f32) -> Hit {
    Hit::Point(pr.project(p), r)
}

/// The wall clock that moves the direction chevrons, s: it runs while the simulation plays
/// (and asks for frames while it does not, a few a second, so the chevrons still show the
/// way round on a paused page).
pub fn chevron_clock(ui: &Ui, shared: &Shared) -> f64 {
    if !shared.running {
        ui.ctx()
            .request_repaint_after(std::time::Duration::from_millis(100));
    }
    ui.input(|i| i.time)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::params::PathParams;
    use egui::pos2;

    fn path(direction: Direction) -> TargetPath {
        TargetPath::new(
            &PathParams {
                direction,
                ..PathParams::default()
            },
            100.0,
            1.0,
        )
    }

    #[test]
    fn chevrons_head_the_way_the_kite_flies_and_flip_for_up_loops() {
        for (dir, sign) in [(Direction::Down, 1.0), (Direction::Up, -1.0)] {
            let p = path(dir);
            let cs = chevrons(&p, 0.37);
            assert_eq!(cs.len(), CHEVRONS);
            for (pos, h) in cs {
                // The nearest target point, and the way the index increases there.
                let i = (0..p.len())
                    .min_by(|&a, &b| {
                        p.points[a]
                            .distance(pos)
                            .total_cmp(&p.points[b].distance(pos))
                    })
                    .unwrap();
                let inc = p.points[(i + 1) % p.len()] - p.points[i];
                assert!(sign * h.dot(inc) > 0.0, "{dir:?} at {i}");
                assert!((h.length() - 1.0).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn down_loop_chevrons_climb_through_the_centre_and_up_loop_ones_descend() {
        // At t = 0 the first chevron sits on the phase origin (a centre crossing).
        let (pd, hd) = chevrons(&path(Direction::Down), 0.0)[0];
        let (pu, hu) = chevrons(&path(Direction::Up), 0.0)[0];
        assert!(hd.z > 0.0, "down-loops climb through the centre");
        assert!(hu.z < 0.0, "up-loops descend through the centre");
        assert!(
            pd.distance(path(Direction::Down).points[path(Direction::Down).phase_origin]) < 1e-9
        );
        assert!(pu.distance(path(Direction::Up).points[path(Direction::Up).phase_origin]) < 1e-9);
    }

    #[test]
    fn chevrons_move_along_the_flight_direction() {
        for dir in [Direction::Down, Direction::Up] {
            let p = path(dir);
            let (a, h) = chevrons(&p, 0.0)[0];
            let (b, _) = chevrons(&p, 0.05)[0];
            assert!((b - a).dot(h) > 0.0, "{dir:?}");
        }
    }

    #[test]
    fn hover_explains_the_mark_of_the_lowest_tier_in_reach() {
        let mut m = Marks::default();
        m.add(4, Hit::Line(vec![pos2(0.0, 0.0), pos2(100.0, 0.0)]), "line");
        m.add(0, Hit::Point(pos2(50.0, 6.0), 3.0), "dot");
        m.add(2, Hit::Line(vec![pos2(0.0, 1.0), pos2(20.0, 1.0)]), "turn");
        // The dot wins though the line is nearer; the turn wins over the path under it.
        assert_eq!(m.at(pos2(50.0, 1.0)), Some("dot"));
        assert_eq!(m.at(pos2(10.0, 0.0)), Some("turn"));
        assert_eq!(m.at(pos2(70.0, 2.0)), Some("line"));
        assert_eq!(m.at(pos2(10.0, 30.0)), None);
    }
}
