//! The flight-sphere view: an orbiting orthographic projection of the wind window drawn with
//! egui's painter — grid, wind arrow, target lemniscate, validation circle, kite, trail,
//! tether, force arrows and legends.
//!
//! Geometry comes from the core ([`crate::sim::physics::kite_position`],
//! [`crate::sim::physics::local_triad`], the target path and step outputs); this module only
//! projects and paints it.

use super::state::{Ring, TrailPoint};
use super::theme;
use crate::sim::physics::{kite_position, local_triad, true_wind_local};
use crate::sim::{Params, StepOutput};
use egui::{
    pos2, vec2, Align2, Color32, FontId, Painter, Pos2, Rect, Response, Sense, Shape, Stroke, Ui,
};
use glam::DVec3;

/// Orbit camera: yaw about the vertical, pitch above the horizon, zoom factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub yaw_deg: f32,
    pub pitch_deg: f32,
    pub zoom: f32,
}

impl Default for Camera {
    /// From behind the ship, a little to starboard and above: the figure-eight is seen
    /// nearly face-on, the sphere's curvature still visible.
    fn default() -> Self {
        Self {
            yaw_deg: -28.0,
            pitch_deg: 16.0,
            zoom: 1.0,
        }
    }
}

impl Camera {
    /// Orbit by a drag of `delta` points and zoom by `factor`.
    pub fn orbit(&mut self, delta: egui::Vec2, factor: f32) {
        self.yaw_deg = (self.yaw_deg - delta.x * 0.35 + 540.0).rem_euclid(360.0) - 180.0;
        self.pitch_deg = (self.pitch_deg + delta.y * 0.35).clamp(-15.0, 89.0);
        self.zoom = (self.zoom * factor).clamp(0.3, 8.0);
    }
}

/// World (m) to screen (points) for one frame.
#[derive(Clone, Copy, Debug)]
pub struct Projector {
    origin: Pos2,
    scale: f64,
    right: DVec3,
    up: DVec3,
    fwd: DVec3,
    target: DVec3,
}

impl Projector {
    /// A projector for `rect` showing the wind window of a sphere of radius `r` centred at
    /// height `h_a`.
    pub fn new(cam: &Camera, rect: Rect, r: f64, h_a: f64) -> Self {
        let (sy, cy) = (cam.yaw_deg as f64).to_radians().sin_cos();
        let (sp, cp) = (cam.pitch_deg as f64).to_radians().sin_cos();
        let fwd = DVec3::new(cp * cy, cp * sy, -sp);
        let right = fwd.cross(DVec3::Z).normalize_or(DVec3::NEG_Y);
        let up = right.cross(fwd);
        let target = DVec3::new(0.45 * r, 0.0, h_a + 0.42 * r);
        let r = r.max(1e-6);
        let fit = (rect.width() as f64 / (1.8 * r)).min(rect.height() as f64 / (1.2 * r));
        Self {
            origin: rect.center(),
            scale: cam.zoom as f64 * fit,
            right,
            up,
            fwd,
            target,
        }
    }
    /// Screen position of a world point.
    #[inline]
    pub fn project(&self, p: DVec3) -> Pos2 {
        let d = p - self.target;
        pos2(
            self.origin.x + (self.scale * d.dot(self.right)) as f32,
            self.origin.y - (self.scale * d.dot(self.up)) as f32,
        )
    }
    /// Screen vector of a world displacement.
    #[inline]
    pub fn project_vec(&self, v: DVec3) -> egui::Vec2 {
        vec2(
            (self.scale * v.dot(self.right)) as f32,
            -(self.scale * v.dot(self.up)) as f32,
        )
    }
    /// Distance along the view direction (larger is farther), m.
    #[inline]
    pub fn depth(&self, p: DVec3) -> f64 {
        (p - self.target).dot(self.fwd)
    }
    /// Points per metre.
    pub fn scale(&self) -> f64 {
        self.scale
    }
}

/// The static wire frame of the quarter sphere for one line length, in world coordinates.
#[derive(Clone, Debug)]
pub struct SphereGeometry {
    pub r: f64,
    pub h_a: f64,
    /// Meridians Φ = −90°…90° every 15°, from the zenith to the horizon.
    meridians: Vec<(f64, Vec<DVec3>)>,
    /// Parallels Θ = 15°…75° every 15°, Φ from −90° to 90°.
    parallels: Vec<(f64, Vec<DVec3>)>,
}

impl SphereGeometry {
    pub fn new(r: f64, h_a: f64) -> Self {
        let deg = f64::to_radians;
        let meridians = (-6..=6)
            .map(|k| {
                let ph = deg(15.0 * k as f64);
                let pts = (0..=18)
                    .map(|j| kite_position(r, h_a, deg(5.0 * j as f64), ph))
                    .collect();
                (15.0 * k as f64, pts)
            })
            .collect();
        let parallels = (1..=5)
            .map(|k| {
                let th = deg(15.0 * k as f64);
                let pts = (0..=36)
                    .map(|j| kite_position(r, h_a, th, deg(-90.0 + 5.0 * j as f64)))
                    .collect();
                (15.0 * k as f64, pts)
            })
            .collect();
        Self {
            r,
            h_a,
            meridians,
            parallels,
        }
    }
}

/// Map a traction to a colour (a viridis-like ramp), `t` in [0, 1].
pub fn ramp(t: f32) -> Color32 {
    const STOPS: [[u8; 3]; 6] = theme::TRAIL_RAMP;
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f32;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let l = |k: usize| (a[k] as f32 + (b[k] as f32 - a[k] as f32) * f).round() as u8;
    Color32::from_rgb(l(0), l(1), l(2))
}

/// The traction range of the colour legend: the trail's range, widened to whole 250 N.
pub fn legend_range(trail: &Ring<TrailPoint>, current: f64) -> (f32, f32) {
    let mut lo = current as f32;
    let mut hi = current as f32;
    for p in trail.iter() {
        lo = lo.min(p.traction_n);
        hi = hi.max(p.traction_n);
    }
    let lo = (lo / 250.0).floor() * 250.0;
    let mut hi = (hi / 250.0).ceil() * 250.0;
    if hi - lo < 250.0 {
        hi = lo + 250.0;
    }
    (lo.max(0.0), hi)
}

/// Colours of the force arrows and their legend names.
pub const FORCE_LEGEND: [(&str, Color32); 6] = [
    ("lift", theme::FORCE_LIFT),
    ("kite drag", theme::FORCE_KITE_DRAG),
    ("line drag", theme::FORCE_LINE_DRAG),
    ("gravity + buoyancy", theme::FORCE_WEIGHT),
    ("tether pull", theme::FORCE_TETHER),
    ("apparent wind", theme::FORCE_APPARENT_WIND),
];

pub use super::theme::Palette;

/// Paint the quarter sphere: ground half-disc, grid, angle labels, ship and wind arrow.
pub fn paint_frame(
    painter: &Painter,
    pr: &Projector,
    g: &SphereGeometry,
    pal: &Palette,
    params: Option<&Params>,
) {
    // Ground: the half disc under the wind window (convex, so one polygon).
    let horizon: Vec<DVec3> = (0..=36)
        .map(|j| {
            kite_position(
                g.r,
                g.h_a,
                std::f64::consts::FRAC_PI_2,
                (-90.0 + 5.0 * j as f64).to_radians(),
            )
        })
        .collect();
    let mut ground: Vec<Pos2> = horizon.iter().map(|&p| pr.project(p)).collect();
    ground.push(pr.project(DVec3::new(0.0, 0.0, g.h_a)));
    painter.add(Shape::convex_polygon(ground, pal.ground, Stroke::NONE));

    let thin = Stroke::new(1.0, pal.grid);
    for (ph, pts) in &g.meridians {
        let s = if *ph == 0.0 {
            Stroke::new(1.2, pal.grid_strong)
        } else {
            thin
        };
        painter.add(Shape::line(pts.iter().map(|&p| pr.project(p)).collect(), s));
    }
    for (_, pts) in &g.parallels {
        painter.add(Shape::line(
            pts.iter().map(|&p| pr.project(p)).collect(),
            thin,
        ));
    }
    painter.add(Shape::line(
        horizon.iter().map(|&p| pr.project(p)).collect(),
        Stroke::new(1.5, pal.grid_strong),
    ));

    let font = FontId::proportional(11.0);
    // Zoomed in, a label's anchor can be outside the view or the label cut off at its edge:
    // `fits(q, left, right)` says whether a label spanning [q.x − left, q.x + right] is inside.
    let inside = painter.clip_rect().shrink(2.0);
    let fits = |q: Pos2, left: f32, right: f32| {
        inside.contains(q) && q.x - left >= inside.left() && q.x + right <= inside.right()
    };
    for (th, pts) in &g.parallels {
        // Label each parallel near the starboard edge, at its first point where it fits.
        let spot = pts
            .iter()
            .skip(3)
            .map(|&p| pr.project(p))
            .find(|&q| fits(q, 44.0, 0.0));
        if let Some(q) = spot {
            painter.text(
                q,
                Align2::RIGHT_BOTTOM,
                format!("Θ {th:.0}°"),
                font.clone(),
                pal.text,
            );
        }
    }
    for (ph, pts) in &g.meridians {
        if (ph.abs() as i64) % 45 == 0 {
            // At the horizon; left out where it would be cut off.
            let spot = pts
                .last()
                .map(|&p| pr.project(p))
                .filter(|&q| fits(q, 22.0, 22.0));
            if let Some(q) = spot {
                painter.text(
                    q,
                    Align2::CENTER_TOP,
                    format!("Φ {ph:+.0}°"),
                    font.clone(),
                    pal.text,
                );
            }
        }
    }
    if let Some((_, pts)) = g.meridians.get(6) {
        if let Some(&z) = pts.first() {
            painter.text(
                pr.project(z),
                Align2::CENTER_BOTTOM,
                "zenith",
                font.clone(),
                pal.text,
            );
        }
    }

    // Ship at the origin.
    let ship = pr.project(DVec3::ZERO);
    painter.circle_filled(ship, 4.0, pal.grid_strong);
    painter.text(
        ship + vec2(-6.0, 4.0),
        Align2::RIGHT_TOP,
        "ship",
        font.clone(),
        pal.text,
    );

    // Wind as seen from the ship at the reference height (eq. 7 via the core's function).
    if let Some(p) = params {
        let w = true_wind_local(
            p.wind.speed_ref_m_s,
            p.wind.angle_deg.to_radians().sin(),
            p.wind.angle_deg.to_radians().cos(),
            p.ship.speed_m_s,
            (1.0, 0.0),
            (0.0, 1.0),
        );
        // At Θ = 90°, Φ = 0 the local (r, Φ) axes are the Cartesian x, y.
        let dir = DVec3::new(w.x, w.y, 0.0);
        if dir.length() > 1e-9 {
            let n = dir.normalize();
            let start = n * (-0.35 * g.r);
            let v = pr.project_vec(n * 0.3 * g.r);
            let o = pr.project(start);
            let col = theme::WIND_ARROW;
            painter.arrow(o, v, Stroke::new(3.0, col));
            painter.text(
                o + v * 0.5 + vec2(0.0, 6.0),
                Align2::CENTER_TOP,
                format!("wind {:.1} m/s", dir.length()),
                font,
                col,
            );
        }
    }
}

/// Paint a 3D polyline.
pub fn paint_polyline(
    painter: &Painter,
    pr: &Projector,
    pts: impl Iterator<Item = DVec3>,
    closed: bool,
    stroke: Stroke,
) {
    let mut v: Vec<Pos2> = pts.map(|p| pr.project(p)).collect();
    if closed {
        if let Some(&f) = v.first() {
            v.push(f);
        }
    }
    painter.add(Shape::line(v, stroke));
}

/// What the flight view draws.
pub struct FlightScene<'a> {
    pub params: &'a Params,
    pub path_points: &'a [DVec3],
    pub path_angles: &'a [(f64, f64)],
    pub phase_origin: usize,
    pub out: &'a StepOutput,
    pub trail: &'a Ring<TrailPoint>,
    pub show_forces: bool,
    pub show_trail: bool,
}

/// Draw the flight sphere into `rect`, handling orbit (drag) and zoom (wheel, pinch).
/// Returns the response of the view area.
/// The sphere's input: drag or arrow keys orbit, scroll, pinch or +/− zoom (arrows and
/// +/− once the view has the keyboard focus: Tab or a click). `what` names the view for
/// screen readers.
pub fn interact(ui: &mut Ui, rect: Rect, cam: &mut Camera, what: &str) -> Response {
    let resp = ui.allocate_rect(rect, Sense::click_and_drag());
    let label = format!("{what}: drag or arrow keys to orbit, scroll, pinch or +/- to zoom");
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, &label));
    let mut factor = 1.0;
    if resp.hovered() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        factor = (scroll * 0.0015).exp() * zoom;
    }
    let mut drag = if resp.dragged() {
        resp.drag_delta()
    } else {
        egui::Vec2::ZERO
    };
    // Keyboard: focus the view (Tab or click), then arrows orbit and +/- zoom.
    if resp.clicked() {
        resp.request_focus();
    }
    if resp.has_focus() {
        ui.memory_mut(|m| {
            m.set_focus_lock_filter(
                resp.id,
                egui::EventFilter {
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    ..Default::default()
                },
            )
        });
        use egui::Key;
        ui.input(|i| {
            let step = 12.0;
            if i.key_pressed(Key::ArrowLeft) {
                drag.x += step;
            }
            if i.key_pressed(Key::ArrowRight) {
                drag.x -= step;
            }
            if i.key_pressed(Key::ArrowUp) {
                drag.y += step;
            }
            if i.key_pressed(Key::ArrowDown) {
                drag.y -= step;
            }
            if i.key_pressed(Key::Plus) || i.key_pressed(Key::Equals) {
                factor *= 1.15;
            }
            if i.key_pressed(Key::Minus) {
                factor /= 1.15;
            }
        });
        ui.painter().rect_stroke(
            rect.shrink(1.0),
            2.0,
            ui.visuals().selection.stroke,
            egui::StrokeKind::Inside,
        );
    }
    if drag != egui::Vec2::ZERO || factor != 1.0 {
        cam.orbit(drag, factor);
    }
    resp
}

pub fn flight_view(
    ui: &mut Ui,
    rect: Rect,
    cam: &mut Camera,
    geom: &SphereGeometry,
    s: &FlightScene<'_>,
) -> Response {
    let resp = interact(ui, rect, cam, "Flight sphere");
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    let pr = Projector::new(cam, rect, geom.r, geom.h_a);
    paint_frame(&painter, &pr, geom, &pal, Some(s.params));

    // Target lemniscate and its phase origin.
    // A couple of hundred of the NB target points are enough for the drawing.
    let every = (s.path_points.len() / 200).max(1);
    paint_polyline(
        &painter,
        &pr,
        s.path_points.iter().step_by(every).copied(),
        true,
        Stroke::new(1.5, pal.path.gamma_multiply(0.7)),
    );
    if let Some(&p0) = s.path_points.get(s.phase_origin) {
        painter.circle_stroke(pr.project(p0), 4.0, Stroke::new(1.5, pal.path));
    }

    // Trail coloured by traction.
    let (lo, hi) = legend_range(s.trail, s.out.traction_n);
    let norm = |f: f32| (f - lo) / (hi - lo);
    if s.show_trail && s.trail.len() > 1 {
        // Runs of TRAIL_RUN segments share one polyline (colour and width of the run's
        // middle): a tenth of the shapes of one segment each, which software WebGL notices.
        const TRAIL_RUN: usize = 6;
        let n = s.trail.len();
        let pts: Vec<(Pos2, f32)> = s
            .trail
            .iter()
            .map(|tp| {
                let q = pr.project(DVec3::new(
                    tp.pos[0] as f64,
                    tp.pos[1] as f64,
                    tp.pos[2] as f64,
                ));
                (q, tp.traction_n)
            })
            .collect();
        let mut i = 0;
        while i + 1 < n {
            let j = (i + TRAIL_RUN).min(n - 1);
            let mid = (i + j) / 2;
            let age = mid as f32 / n as f32;
            let stroke = Stroke::new(
                1.0 + 2.0 * age,
                ramp(norm(pts[mid].1)).gamma_multiply(0.35 + 0.65 * age),
            );
            painter.add(Shape::line(
                pts[i..=j].iter().map(|p| p.0).collect(),
                stroke,
            ));
            i = j;
        }
    }

    // Target point and validation circle R_v = |v_k| TR (eq. 14) in the tangent plane.
    let o = s.out;
    if let (Some(&pt), Some(&(th, ph))) = (
        s.path_points.get(o.target_index),
        s.path_angles.get(o.target_index),
    ) {
        let [_, e_phi, e_theta] = local_triad(th, ph);
        let rv = o.kite_speed_m_s * s.params.controller.tr_s;
        let circle: Vec<DVec3> = (0..=40)
            .map(|k| {
                let a = k as f64 / 40.0 * std::f64::consts::TAU;
                pt + (e_phi * a.cos() + e_theta * a.sin()) * rv
            })
            .collect();
        let col = theme::VALIDATION_CIRCLE;
        paint_polyline(
            &painter,
            &pr,
            circle.into_iter(),
            false,
            Stroke::new(1.2, col),
        );
        painter.circle_filled(pr.project(pt), 3.5, col);
    }

    // Tether from the ship through the attachment point to the kite.
    let kite = pr.project(o.position);
    let attach = pr.project(DVec3::new(0.0, 0.0, geom.h_a));
    painter.line_segment(
        [pr.project(DVec3::ZERO), attach],
        Stroke::new(2.0, pal.tether),
    );
    painter.line_segment([attach, kite], Stroke::new(1.2, pal.tether));

    // Force arrows: one scale for all forces (tether pull = a quarter of the line length).
    if s.show_forces {
        let fmax = o.forces.tether.length().max(1.0);
        let k = 0.25 * geom.r / fmax;
        for (f, (_, col)) in o.forces.to_array().iter().zip(FORCE_LEGEND.iter()) {
            let v = pr.project_vec(*f * k);
            if v.length() > 1.0 {
                painter.arrow(kite, v, Stroke::new(2.5, *col));
            }
        }
        let v = pr.project_vec(o.apparent_wind * (0.2 * geom.r / 30.0));
        painter.arrow(kite, v, Stroke::new(2.0, FORCE_LEGEND[5].1));
    }

    // The kite.
    painter.circle(
        kite,
        7.0,
        ramp(norm(o.traction_n as f32)),
        Stroke::new(2.0, pal.path),
    );

    // Legends.
    traction_legend(&painter, rect, lo, hi, &pal);
    if s.show_forces {
        force_legend(&painter, rect, &pal, o);
    }
    // The hint, where there is room beside the colour legend.
    if rect.width() >= 520.0 {
        painter.text(
            rect.right_bottom() + vec2(-8.0, -6.0),
            Align2::RIGHT_BOTTOM,
            "drag or arrows: orbit · scroll, pinch or +/-: zoom",
            FontId::proportional(11.0),
            pal.text,
        );
    }
    resp
}

/// One run on the Compare tab's sphere: its target figure, trail and kite in one colour.
pub struct RunScene<'a> {
    pub path_points: &'a [DVec3],
    pub phase_origin: usize,
    pub out: &'a StepOutput,
    pub trail: &'a Ring<TrailPoint>,
    pub colour: Color32,
}

/// Several runs on one sphere (the Compare tab): each run's target figure (thin), its
/// phase origin (a ring), its trail (older parts fainter), tether and kite, all in the
/// run's colour so the runs can be told apart at a glance.
pub fn compare_view(
    ui: &mut Ui,
    rect: Rect,
    cam: &mut Camera,
    geom: &SphereGeometry,
    params: &Params,
    runs: &[RunScene<'_>],
) -> Response {
    let resp = interact(ui, rect, cam, "Compare sphere");
    let painter = ui.painter_at(rect);
    let pal = Palette::of(ui);
    let pr = Projector::new(cam, rect, geom.r, geom.h_a);
    paint_frame(&painter, &pr, geom, &pal, Some(params));
    let attach = pr.project(DVec3::new(0.0, 0.0, geom.h_a));
    painter.line_segment(
        [pr.project(DVec3::ZERO), attach],
        Stroke::new(2.0, pal.tether),
    );
    for r in runs {
        let every = (r.path_points.len() / 200).max(1);
        paint_polyline(
            &painter,
            &pr,
            r.path_points.iter().step_by(every).copied(),
            true,
            Stroke::new(1.0, r.colour.gamma_multiply(0.45)),
        );
        if let Some(&p0) = r.path_points.get(r.phase_origin) {
            painter.circle_stroke(pr.project(p0), 4.0, Stroke::new(1.5, r.colour));
        }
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
                    Stroke::new(1.0 + 1.5 * age, r.colour.gamma_multiply(0.3 + 0.7 * age)),
                ));
            }
        }
        let kite = pr.project(r.out.position);
        painter.line_segment([attach, kite], Stroke::new(1.0, pal.tether));
        painter.circle(kite, 7.0, r.colour, Stroke::new(2.0, pal.path));
    }
    resp
}

fn traction_legend(painter: &Painter, rect: Rect, lo: f32, hi: f32, pal: &Palette) {
    let w = 150.0_f32.min(rect.width() * 0.4);
    let h = 10.0;
    let x0 = rect.left() + 12.0;
    let y0 = rect.bottom() - 34.0;
    // A backing plate, so grid labels behind the key (small screens) do not collide with it.
    painter.rect_filled(
        Rect::from_min_max(pos2(x0 - 6.0, y0 - 18.0), pos2(x0 + w + 8.0, y0 + h + 17.0)),
        4.0,
        pal.plate,
    );
    let n = 24;
    for i in 0..n {
        let a = i as f32 / n as f32;
        let r = Rect::from_min_max(
            pos2(x0 + a * w, y0),
            pos2(x0 + (a + 1.0 / n as f32) * w + 0.5, y0 + h),
        );
        painter.rect_filled(r, 0.0, ramp(a + 0.5 / n as f32));
    }
    let font = FontId::proportional(11.0);
    painter.text(
        pos2(x0, y0 - 2.0),
        Align2::LEFT_BOTTOM,
        "trail: traction (N)",
        font.clone(),
        pal.text,
    );
    painter.text(
        pos2(x0, y0 + h + 2.0),
        Align2::LEFT_TOP,
        format!("{lo:.0}"),
        font.clone(),
        pal.text,
    );
    painter.text(
        pos2(x0 + w, y0 + h + 2.0),
        Align2::RIGHT_TOP,
        format!("{hi:.0}"),
        font,
        pal.text,
    );
}

fn force_legend(painter: &Painter, rect: Rect, pal: &Palette, o: &StepOutput) {
    let font = FontId::proportional(11.0);
    let x0 = rect.left() + 12.0;
    let mut y = rect.top() + 10.0;
    painter.text(
        pos2(x0, y),
        Align2::LEFT_TOP,
        "forces on the kite (N)",
        font.clone(),
        pal.text,
    );
    y += 15.0;
    let forces = o.forces.to_array();
    for (i, (name, col)) in FORCE_LEGEND.iter().enumerate() {
        painter.line_segment(
            [pos2(x0, y + 6.0), pos2(x0 + 18.0, y + 6.0)],
            Stroke::new(3.0, *col),
        );
        let value = if i < 5 {
            format!("{name}: {:.0} N", forces[i].length())
        } else {
            format!("{name}: {:.1} m/s", o.apparent_wind.length())
        };
        painter.text(
            pos2(x0 + 24.0, y),
            Align2::LEFT_TOP,
            value,
            font.clone(),
            pal.text,
        );
        y += 14.0;
    }
    painter.text(
        pos2(x0, y + 2.0),
        Align2::LEFT_TOP,
        "arrow length proportional to force (tether = r/4); wind: 30 m/s = r/5",
        font,
        pal.text,
    );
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
