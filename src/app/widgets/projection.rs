//! The flight sphere's projection: the orbit camera, world (m) to screen (points), and the
//! wire frame of the quarter sphere for one line length.

use crate::sim::physics::kite_position;
use egui::{pos2, vec2, Pos2, Rect};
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
    /// height `h_a`: the whole window (horizon, zenith, the ship and the ground around it,
    /// where the wind arrow and its label lie) fits the rect at zoom 1, centred, whatever the
    /// rect's shape and the camera's angle, with room for the labels at the edges.
    pub fn new(cam: &Camera, rect: Rect, r: f64, h_a: f64) -> Self {
        let r = r.max(1e-6);
        let unit = Self::looking_at(
            &Camera { zoom: 1.0, ..*cam },
            Rect::from_center_size(Pos2::ZERO, rect.size()),
            DVec3::new(0.0, 0.0, h_a),
            1.0,
        );
        let (mut lo, mut hi) = (vec2(f32::MAX, f32::MAX), vec2(f32::MIN, f32::MIN));
        for p in Self::must_show(r, h_a) {
            let q = unit.project(p).to_vec2();
            lo = lo.min(q);
            hi = hi.max(q);
        }
        let margin = vec2(28.0, 22.0);
        let room = (rect.size() - 2.0 * margin).max(vec2(40.0, 40.0));
        let span = (hi - lo).max(vec2(1e-6, 1e-6));
        let fit = f64::from((room.x / span.x).min(room.y / span.y));
        // The box's centre, from screen back to world (right and up at 1 point per metre).
        let c = (lo + hi) / 2.0;
        let target =
            DVec3::new(0.0, 0.0, h_a) + unit.right * f64::from(c.x) - unit.up * f64::from(c.y);
        Self::looking_at(cam, rect, target, fit)
    }

    /// What the default framing keeps in sight: the horizon, the zenith, the ship and a
    /// ring on the ground around it (the wind arrow, whatever the wind's direction).
    fn must_show(r: f64, h_a: f64) -> impl Iterator<Item = DVec3> {
        let horizon = (0..=12).map(move |j| {
            kite_position(
                r,
                h_a,
                std::f64::consts::FRAC_PI_2,
                (-90.0 + 15.0 * f64::from(j)).to_radians(),
            )
        });
        let ground = (0..12).map(move |j| {
            let a = f64::from(j) / 12.0 * std::f64::consts::TAU;
            DVec3::new(a.cos(), a.sin(), 0.0) * (0.4 * r)
        });
        horizon
            .chain(ground)
            .chain([DVec3::new(0.0, 0.0, h_a + r), DVec3::ZERO])
    }

    /// A projector for `rect` centred on `centre` (m), a span of `span_m` across the rect's
    /// smaller side at zoom 1: for a figure small beside its sphere (ACADO's orbit spans a
    /// tenth of its 1.8 km line).
    pub fn centred(cam: &Camera, rect: Rect, centre: DVec3, span_m: f64) -> Self {
        let fit = rect.width().min(rect.height()) as f64 / span_m.max(1e-6);
        Self::looking_at(cam, rect, centre, fit)
    }

    fn looking_at(cam: &Camera, rect: Rect, target: DVec3, fit: f64) -> Self {
        let (sy, cy) = (cam.yaw_deg as f64).to_radians().sin_cos();
        let (sp, cp) = (cam.pitch_deg as f64).to_radians().sin_cos();
        let fwd = DVec3::new(cp * cy, cp * sy, -sp);
        let right = fwd.cross(DVec3::Z).normalize_or(DVec3::NEG_Y);
        let up = right.cross(fwd);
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
    pub(crate) meridians: Vec<(f64, Vec<DVec3>)>,
    /// Parallels Θ = 15°…75° every 15°, Φ from −90° to 90°.
    pub(crate) parallels: Vec<(f64, Vec<DVec3>)>,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_framing_keeps_ship_horizon_and_zenith_inside_any_rect() {
        for size in [
            vec2(390.0, 300.0),
            vec2(800.0, 317.0),
            vec2(500.0, 900.0),
            vec2(1200.0, 700.0),
        ] {
            let rect = Rect::from_min_size(pos2(30.0, 50.0), size);
            for yaw in [-28.0, 0.0, 60.0, 150.0] {
                let cam = Camera {
                    yaw_deg: yaw,
                    ..Camera::default()
                };
                let pr = Projector::new(&cam, rect, 300.0, 20.0);
                let inside = rect.shrink(10.0);
                for p in Projector::must_show(300.0, 20.0) {
                    let q = pr.project(p);
                    assert!(inside.contains(q), "{size:?} yaw {yaw}: {p} at {q:?}");
                }
                // And it is not lost in the middle: the sphere spans most of one side.
                let xs: Vec<f32> = Projector::must_show(300.0, 20.0)
                    .map(|p| pr.project(p).x)
                    .collect();
                let ys: Vec<f32> = Projector::must_show(300.0, 20.0)
                    .map(|p| pr.project(p).y)
                    .collect();
                let w = xs.iter().cloned().fold(f32::MIN, f32::max)
                    - xs.iter().cloned().fold(f32::MAX, f32::min);
                let h = ys.iter().cloned().fold(f32::MIN, f32::max)
                    - ys.iter().cloned().fold(f32::MAX, f32::min);
                assert!(
                    w > 0.8 * (size.x - 56.0) || h > 0.8 * (size.y - 44.0),
                    "{size:?} yaw {yaw}: {w}×{h}"
                );
            }
        }
    }

    #[test]
    fn a_centred_projector_puts_its_centre_mid_rect_and_fits_its_span() {
        let rect = Rect::from_min_size(pos2(10.0, 20.0), egui::vec2(400.0, 300.0));
        let cam = Camera {
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            zoom: 1.0,
        };
        let c = DVec3::new(1700.0, 0.0, 600.0);
        let pr = Projector::centred(&cam, rect, c, 200.0);
        let mid = pr.project(c);
        assert!((mid - rect.center()).length() < 1e-3, "{mid:?}");
        // Looking downwind (+x), +y is on the left: 100 m of the 200 m span is half the height.
        let left = pr.project(c + DVec3::new(0.0, 100.0, 0.0));
        assert!(
            (left.x - (rect.center().x - 150.0)).abs() < 1e-3,
            "{left:?}"
        );
        let up = pr.project(c + DVec3::new(0.0, 0.0, 100.0));
        assert!((up.y - rect.top()).abs() < 1e-3, "{up:?}");
    }
}
