//! The flight-sphere view: an orbiting orthographic projection of the wind window drawn with
//! egui's painter — grid, wind arrow, target lemniscate, validation circle, kite, trail,
//! tether, force arrows and legends.
//!
//! Geometry comes from the core ([`crate::sim::physics::kite_position`],
//! [`crate::sim::physics::local_triad`], the target path and step outputs); this module only
//! projects and paints it.

use crate::app::engine::live::{Ring, TrailPoint};
use crate::app::i18n::fill;
use crate::app::i18n::flight::Fl;
use crate::app::widgets::marks::{self, Hit, Marks};
use crate::app::widgets::sphere_frame::frame_marks;
use crate::app::widgets::{arrows, legends, sketch, theme};
use crate::sim::path::TargetPath;
use crate::sim::physics::local_triad;
use crate::sim::{Params, StepOutput};
use egui::{vec2, Color32, FontId, Painter, Pos2, Rect, Response, Shape, Stroke, Ui};
use glam::DVec3;

pub use crate::app::widgets::arrows::FORCE_NAMES;
pub use crate::app::widgets::projection::{Camera, Projector, SphereGeometry};
pub use crate::app::widgets::theme::{ramp, trail_colour, TRAIL_SCALE_N};

pub use crate::app::widgets::marks::chevrons;
pub use crate::app::widgets::sphere_frame::{
    interact, interact_with, paint_frame, paint_polyline, wind_arrow,
};
pub use crate::app::widgets::theme::Palette;

/// What the flight view draws.
pub struct FlightScene<'a> {
    pub params: &'a Params,
    pub path: &'a TargetPath,
    pub out: &'a StepOutput,
    pub trail: &'a Ring<TrailPoint>,
    pub show_forces: bool,
    pub show_trail: bool,
    /// Wall time, s: moves the direction chevrons.
    pub anim_s: f64,
    /// The student steers: the pointer and ← / → are the hand's, not the camera's.
    pub hand: bool,
}

impl FlightScene<'_> {
    /// The trail's colour scale, N: fixed ([`TRAIL_SCALE_N`]) whatever this run's trail
    /// holds, so two runs' colours can be compared.
    pub fn trail_range(&self) -> (f32, f32) {
        TRAIL_SCALE_N
    }
}

/// A run's target figure (straights solid, turns dashed), its "phase 0" tick and its
/// direction chevrons, with their hover explanations.
fn paint_figure(
    painter: &Painter,
    pr: &Projector,
    path: &TargetPath,
    (line, ink): (Color32, Color32),
    anim_s: f64,
    m: &mut Marks,
    label_phase: bool,
) {
    marks::paint_target_path(painter, pr, path, line, 1.5);
    marks::paint_phase_origin(painter, pr, path, ink, label_phase);
    let chevron = theme::direction_colour(marks::direction_of(path));
    marks::paint_chevrons(painter, pr, path, anim_s, chevron);
    if let Some(&p0) = path.points.get(path.phase_origin) {
        m.add(0, marks::point(pr, p0, 8.0), Fl::HoverPhaseOrigin.t());
    }
    for (p, _) in marks::chevrons(path, anim_s) {
        m.add(1, marks::point(pr, p, 6.0), Fl::HoverChevron.t());
    }
    for t in marks::turn_hits(pr, path) {
        m.add(2, t, Fl::HoverTurn.t());
    }
    m.add(4, marks::path_hit(pr, path), Fl::HoverPath.t());
}

/// The kite: a dot (filled with `fill`) in a double "you are here" ring of `here`.
fn paint_kite(painter: &Painter, at: Pos2, fill: Color32, here: Color32) {
    painter.circle(at, 7.0, fill, Stroke::new(2.0, here));
    painter.circle_stroke(at, 11.0, Stroke::new(1.5, theme::dimmed(here, 0.8)));
}

/// Draw the flight sphere into `rect`, handling orbit (drag) and zoom (wheel, pinch).
/// Returns the response of the view area.
pub fn flight_view(
    ui: &mut Ui,
    rect: Rect,
    cam: &mut Camera,
    geom: &SphereGeometry,
    s: &FlightScene<'_>,
) -> Response {
    let resp = interact_with(ui, rect, cam, Fl::FlightSphere.t(), s.hand);
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    let pr = Projector::new(cam, rect, geom.r, geom.h_a);
    let mut m = Marks::default();
    let wind = (
        s.params,
        crate::sim::turbulence::gust_ratio(s.params, s.out),
    );
    paint_frame(&painter, &pr, geom, &pal, Some(wind));
    frame_marks(&mut m, &pr, geom, wind);
    paint_figure(
        &painter,
        &pr,
        s.path,
        (theme::dimmed(pal.path, 0.7), pal.path),
        s.anim_s,
        &mut m,
        true,
    );

    // Trail coloured by traction on the fixed scale.
    let (lo, hi) = s.trail_range();
    let colour = |f: f32| theme::trail_ramp((f - lo) / (hi - lo));
    if s.show_trail && s.trail.len() > 1 {
        paint_trail(&painter, &pr, s.trail, colour);
        let every = (s.trail.len() / 60).max(1);
        let pts = s.trail.iter().step_by(every).map(|t| pr.project(t.pos_m()));
        m.add(5, Hit::Line(pts.collect()), Fl::HoverTrail.t());
    }

    // Target point and validation circle R_v = |v_k| TR (eq. 14) in the tangent plane.
    let o = s.out;
    if let (Some(&pt), Some(&(th, ph))) = (
        s.path.points.get(o.target_index),
        s.path.angles.get(o.target_index),
    ) {
        let [_, e_phi, e_theta] = local_triad(th, ph);
        let rv = o.kite_speed_m_s * s.params.controller.tr_s;
        let circle: Vec<Pos2> = (0..=40)
            .map(|k| {
                let a = k as f64 / 40.0 * std::f64::consts::TAU;
                pr.project(pt + (e_phi * a.cos() + e_theta * a.sin()) * rv)
            })
            .collect();
        painter.add(Shape::line(
            circle.clone(),
            Stroke::new(1.2, pal.validation),
        ));
        painter.circle_filled(pr.project(pt), 3.5, pal.validation);
        m.add(0, marks::point(&pr, pt, 4.0), Fl::HoverTargetPoint.t());
        m.add(3, Hit::Line(circle), Fl::HoverValidation.t());
    }

    // Tether from the ship through the attachment point to the kite.
    let kite = pr.project(o.position);
    let attach = pr.project(DVec3::new(0.0, 0.0, geom.h_a));
    painter.line_segment(
        [pr.project(DVec3::ZERO), attach],
        Stroke::new(2.0, pal.tether),
    );
    painter.line_segment([attach, kite], Stroke::new(1.2, pal.tether));

    let mut arrows_box = None;
    // Force arrows: one scale for all forces (tether pull = a quarter of the line length),
    // each named at its tip.
    if s.show_forces {
        let fmax = o.forces.tether.length().max(1.0);
        let k = 0.25 * geom.r / fmax;
        let f = o.forces.to_array();
        let v = |i: usize| pr.project_vec(f[i] * k);
        let wind = pr.project_vec(o.apparent_wind * (0.2 * geom.r / 30.0));
        let at = [v(0), v(1), v(2), v(3), v(4), wind];
        arrows_box = Some(arrows::force_arrows(&painter, kite, &at, &pal));
    }

    paint_kite(&painter, kite, colour(o.traction_n as f32), pal.here);
    m.add(0, Hit::Point(kite, 9.0), Fl::HoverKite.t());

    // Keys: the trail scale, the forces, the loop-direction sketch, the hint.
    // The sketch gives way to the forces' key when the arrows are on: it and the arrows
    // must stay clear of each other, and the key says more while the forces are looked at.
    legends::traction_legend(&painter, rect, hi / 1e3, &pal);
    let flown = [s.params.path.direction];
    let sketch = (!s.show_forces).then_some((s.path, &flown[..]));
    // The hand's own hint replaces the orbit's (drag and ← / → steer then).
    sketch_and_hint(ui, (&painter, &pr), rect, sketch, &pal, &mut m, !s.hand);
    if let Some(b) = arrows_box {
        legends::force_legend(
            &painter,
            rect,
            &pal,
            o,
            &[b, Rect::from_center_size(kite, vec2(40.0, 40.0))],
        );
    }
    m.explain(&resp);
    resp
}

/// The trail, older parts thinner and fainter, each part in `colour` of its traction (N).
fn paint_trail(
    painter: &Painter,
    pr: &Projector,
    trail: &Ring<TrailPoint>,
    colour: impl Fn(f32) -> Color32,
) {
    // Runs of TRAIL_RUN segments share one polyline (colour and width of the run's
    // middle): a tenth of the shapes of one segment each, which software WebGL notices.
    const TRAIL_RUN: usize = 6;
    let n = trail.len();
    let pts: Vec<(Pos2, f32)> = trail
        .iter()
        .map(|tp| (pr.project(tp.pos_m()), tp.traction_n))
        .collect();
    let mut i = 0;
    while i + 1 < n {
        let j = (i + TRAIL_RUN).min(n - 1);
        let mid = (i + j) / 2;
        let age = mid as f32 / n as f32;
        let stroke = Stroke::new(
            1.0 + 2.0 * age,
            theme::faded(colour(pts[mid].1), 0.35 + 0.65 * age),
        );
        painter.add(Shape::line(
            pts[i..=j].iter().map(|p| p.0).collect(),
            stroke,
        ));
        i = j;
    }
}

/// True if a sphere drawn in `rect` has room for the down-/up-loop sketch in its corner
/// (a view that draws a shorter sphere shows [`sketch::row`] beside it instead): a view at
/// least 300 points high, or one so much wider than high (a laptop's Compare) that the
/// sphere, about 1.25 times as wide as the view is high, leaves the sketch its own room
/// at its left.
pub fn sketch_fits(rect: Rect) -> bool {
    let width = 2.0 * sketch::PANEL.x + sketch::GAP;
    let tall = rect.width() >= width + 146.0 && rect.height() >= 300.0;
    let beside = rect.height() >= sketch::PANEL.y + 60.0
        && rect.width() >= 1.25 * rect.height() + 2.0 * (width + 24.0);
    tall || beside
}

/// The down-/up-loop sketch (of `sketch`: a path and the directions flown) in the top-left
/// corner where it fits, and the hint in the bottom-right corner unless it would cover the
/// ship or its label (or `orbit_hint` is false: the hand steers with the pointer and arrows).
fn sketch_and_hint(
    ui: &Ui,
    (painter, pr): (&Painter, &Projector),
    rect: Rect,
    sketch: Option<(&TargetPath, &[crate::sim::Direction])>,
    pal: &Palette,
    m: &mut Marks,
    orbit_hint: bool,
) {
    // Top left, clear of the view's buttons on the right (about 130 points) and above the
    // figure, which sits near the middle: it shows on a desktop's narrow sphere column and
    // on a phone alike.
    let width = 2.0 * sketch::PANEL.x + sketch::GAP;
    if let Some((path, flown)) = sketch {
        if sketch_fits(rect) {
            let area = sketch::inset(
                painter,
                rect.left_top() + vec2(8.0 + width, 8.0),
                &path.angles,
                flown,
                pal,
            );
            m.add(0, Hit::Area(area), Fl::SketchHover.t());
            // Named for assistive technology, as the sketch is beside a shorter sphere.
            let named = ui.interact(
                area,
                ui.scope_id().with("sketch_inset"),
                egui::Sense::hover(),
            );
            named.widget_info(|| {
                egui::WidgetInfo::labeled(egui::Role::Image, true, Fl::SketchName.t())
            });
        }
    }
    // The hint, where there is room beside the colour legend (at most 170 points wide).
    let hint = painter.layout_no_wrap(Fl::Hint.t().into(), FontId::proportional(11.0), pal.text);
    let at = rect.right_bottom() + vec2(-8.0, -6.0) - hint.size();
    let ship = pr.project(DVec3::ZERO);
    let ship_label = Rect::from_min_max(ship + vec2(-60.0, -8.0), ship + vec2(8.0, 22.0));
    let fits = orbit_hint && rect.width() >= 520.0 && rect.width() >= hint.size().x + 190.0;
    if fits && !Rect::from_min_size(at, hint.size()).intersects(ship_label) {
        painter.galley(at, hint, pal.text);
    }
}

/// One run on the Compare tab's sphere: its target figure, trail and kite in one colour.
pub struct RunScene<'a> {
    pub path: &'a TargetPath,
    pub out: &'a StepOutput,
    pub trail: &'a Ring<TrailPoint>,
    pub colour: Color32,
    /// What the run is ("down-loops", "up-loops, Houska–Diehl"), for the kite's hover text.
    pub label: &'a str,
}

/// Several runs on one sphere (the Compare tab): each run's target figure (thin, turns
/// dashed), its "phase 0" tick and chevrons, its trail (older parts fainter), tether and
/// kite, all in the run's colour so the runs can be told apart at a glance.
pub fn compare_view(
    ui: &mut Ui,
    rect: Rect,
    cam: &mut Camera,
    geom: &SphereGeometry,
    params: &Params,
    runs: &[RunScene<'_>],
    anim_s: f64,
) -> Response {
    let resp = interact(ui, rect, cam, Fl::CompareSphere.t());
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    let pr = Projector::new(cam, rect, geom.r, geom.h_a);
    let mut m = Marks::default();
    // Both runs fly the same gusts (one seed): the first run's gust is the wind's.
    let gust = runs
        .first()
        .map_or(1.0, |r| crate::sim::turbulence::gust_ratio(params, r.out));
    paint_frame(&painter, &pr, geom, &pal, Some((params, gust)));
    frame_marks(&mut m, &pr, geom, (params, gust));
    let attach = pr.project(DVec3::new(0.0, 0.0, geom.h_a));
    painter.line_segment(
        [pr.project(DVec3::ZERO), attach],
        Stroke::new(2.0, pal.tether),
    );
    for (k, r) in runs.iter().enumerate() {
        // Every run starts its phase at the same point: one "phase 0" label, not one each.
        paint_figure(
            &painter,
            &pr,
            r.path,
            (theme::dimmed(r.colour, 0.45), r.colour),
            anim_s,
            &mut m,
            k == 0,
        );
        let n = r.trail.len();
        if n > 1 {
            // Four runs of a quarter of the trail each, fainter with age.
            let pts: Vec<Pos2> = r.trail.iter().map(|tp| pr.project(tp.pos_m())).collect();
            let q = n.div_ceil(4).max(2);
            for (k, chunk) in (0..n).step_by(q - 1).enumerate() {
                let end = (chunk + q).min(n);
                if end - chunk < 2 {
                    break;
                }
                let age = (k + 1) as f32 / 4.0;
                painter.add(Shape::line(
                    pts[chunk..end].to_vec(),
                    Stroke::new(1.0 + 1.5 * age, theme::dimmed(r.colour, 0.3 + 0.7 * age)),
                ));
            }
        }
        let kite = pr.project(r.out.position);
        painter.line_segment([attach, kite], Stroke::new(1.0, pal.tether));
        paint_kite(&painter, kite, r.colour, pal.here);
        m.add(
            0,
            Hit::Point(kite, 9.0),
            fill(Fl::RunKite.t(), &[("label", &r.label)]),
        );
    }
    let mut flown: Vec<crate::sim::Direction> =
        runs.iter().map(|r| marks::direction_of(r.path)).collect();
    flown.dedup();
    let sketch = runs.first().map(|r| (r.path, &flown[..]));
    sketch_and_hint(ui, (&painter, &pr), rect, sketch, &pal, &mut m, true);
    m.explain(&resp);
    resp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_view_puts_downwind_right_of_nothing_and_zenith_up() {
        let rect = Rect::from_min_size(Pos2::ZERO, vec2(800.0, 600.0));
        let pr = Projector::new(
            &Camera {
                yaw_deg: 0.0,
                pitch_deg: 0.0,
                zoom: 1.0,
            },
            rect,
            100.0,
            1.0,
        );
        // Looking downwind: +y (port) is on the left, up is up.
        let port = pr.project(DVec3::new(50.0, 50.0, 30.0));
        let stbd = pr.project(DVec3::new(50.0, -50.0, 30.0));
        assert!(port.x < stbd.x);
        assert!(
            pr.project(DVec3::new(50.0, 0.0, 90.0)).y < pr.project(DVec3::new(50.0, 0.0, 10.0)).y
        );
        assert!(pr.depth(DVec3::new(90.0, 0.0, 30.0)) > pr.depth(DVec3::new(10.0, 0.0, 30.0)));
    }

    #[test]
    fn ramp_ends() {
        assert_eq!(ramp(0.0), Color32::from_rgb(68, 1, 84));
        assert_eq!(ramp(1.0), Color32::from_rgb(253, 231, 37));
        assert_eq!(ramp(f32::NAN), ramp(0.0));
    }

    #[test]
    fn camera_limits() {
        let mut c = Camera::default();
        c.orbit(vec2(0.0, 10_000.0), 1e6);
        assert_eq!(c.pitch_deg, 89.0);
        assert_eq!(c.zoom, 8.0);
    }
}
