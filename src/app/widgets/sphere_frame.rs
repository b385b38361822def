//! The flight sphere's frame, which every sphere view shares: the ground, grid and angle
//! labels, the ship and the true-wind arrow, and the view's input (orbit, zoom, focus).

use crate::app::i18n::flight::Fl;
use crate::app::i18n::num;
use crate::app::widgets::marks::{self, Hit, Marks};
use crate::app::widgets::projection::{Camera, Projector, SphereGeometry};
use crate::app::widgets::theme::Palette;
use crate::sim::physics::{kite_position, true_wind_local};
use crate::sim::Params;
use egui::{vec2, Align2, FontId, Painter, Pos2, Rect, Response, Sense, Shape, Stroke, Ui};
use glam::DVec3;

/// Paint the quarter sphere: ground half-disc, grid, angle labels, ship and wind arrow;
/// `wind` gives the run's parameters and the gust now as a ratio to the steady wind
/// ([`crate::sim::turbulence::gust_ratio`]), which the arrow's length and number follow.
pub fn paint_frame(
    painter: &Painter,
    pr: &Projector,
    g: &SphereGeometry,
    pal: &Palette,
    wind: Option<(&Params, f64)>,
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
                Fl::Zenith.t(),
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
        Fl::Ship.t(),
        font.clone(),
        pal.text,
    );

    if let Some((o, v, speed)) = wind.and_then(|(p, gust)| wind_arrow(pr, g, p, gust)) {
        let col = pal.wind;
        painter.arrow(o, v, Stroke::new(3.0, col));
        painter.text(
            o + v * 0.5 + vec2(0.0, 6.0),
            Align2::CENTER_TOP,
            Fl::Wind.fill(&[("speed", &num(speed, 1))]),
            font,
            col,
        );
    }
}

/// The true-wind arrow on the ground (start, screen vector) and the wind speed, m/s: the
/// wind as seen from the ship at the reference height (eq. 7 via the core's function), its
/// speed `gust` times the steady one (1: steady). The arrow's length is 0.3 r at the
/// steady speed and grows and shrinks with the gust, so a gust is seen as well as read.
pub fn wind_arrow(
    pr: &Projector,
    g: &SphereGeometry,
    p: &Params,
    gust: f64,
) -> Option<(Pos2, egui::Vec2, f64)> {
    let steady = true_wind_local(
        p.wind.speed_ref_m_s,
        p.wind.angle_deg.to_radians().sin(),
        p.wind.angle_deg.to_radians().cos(),
        p.ship.speed_m_s,
        (1.0, 0.0),
        (0.0, 1.0),
    )
    .length();
    let w = true_wind_local(
        p.wind.speed_ref_m_s * gust,
        p.wind.angle_deg.to_radians().sin(),
        p.wind.angle_deg.to_radians().cos(),
        p.ship.speed_m_s,
        (1.0, 0.0),
        (0.0, 1.0),
    );
    // At Θ = 90°, Φ = 0 the local (r, Φ) axes are the Cartesian x, y.
    let dir = DVec3::new(w.x, w.y, 0.0);
    (dir.length() > 1e-9).then(|| {
        let n = dir.normalize();
        (
            pr.project(n * (-0.35 * g.r)),
            pr.project_vec(n * (0.3 * g.r * (dir.length() / steady.max(1e-9)).clamp(0.2, 2.0))),
            dir.length(),
        )
    })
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

/// The sphere's input: drag or arrow keys orbit, scroll, pinch or +/− zoom (arrows and
/// +/− once the view has the keyboard focus: Tab or a click). `what` names the view for
/// screen readers.
pub fn interact(ui: &mut Ui, rect: Rect, cam: &mut Camera, what: &str) -> Response {
    interact_with(ui, rect, cam, what, false)
}

/// [`interact`], with the student's hand on the steering (`hand`): the pointer held on the
/// view and ← / → steer the kite then (the Flight tab reads them), so they do not orbit;
/// ↑ / ↓ and the zoom still move the camera.
pub fn interact_with(
    ui: &mut Ui,
    rect: Rect,
    cam: &mut Camera,
    what: &str,
    hand: bool,
) -> Response {
    let resp = ui.allocate_rect(rect, Sense::click_and_drag());
    let label = Fl::SphereHelp.fill(&[("what", &what)]);
    resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, &label));
    let mut factor = 1.0;
    if resp.hovered() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        factor = (scroll * 0.0015).exp() * zoom;
    }
    let mut drag = if resp.dragged() && !hand {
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
            if i.key_pressed(Key::ArrowLeft) && !hand {
                drag.x += step;
            }
            if i.key_pressed(Key::ArrowRight) && !hand {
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

/// The marks every sphere shares, for the hover explanations: ship and wind arrow.
pub(crate) fn frame_marks(
    m: &mut Marks,
    pr: &Projector,
    g: &SphereGeometry,
    (params, gust): (&Params, f64),
) {
    m.add(0, marks::point(pr, DVec3::ZERO, 6.0), Fl::HoverShip.t());
    if let Some((o, v, _)) = wind_arrow(pr, g, params, gust) {
        m.add(3, Hit::Line(vec![o, o + v]), Fl::HoverWind.t());
    }
}
