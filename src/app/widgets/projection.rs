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
