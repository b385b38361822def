//! PID tracking controller on the flight-direction error (paper §II-3, eqs. 12–14).

use super::fastmath::atan2;
use super::params::{ControllerParams, ErrorUnit};
use super::path::TargetPath;
use super::physics::wrap_angle;
use glam::DVec3;

/// Sign σ between the PID output and the roll rate: with the lift construction of
/// [`super::physics::transverse_axis`], a positive roll turns the kite towards −Φ, so a
/// positive direction error ξ (target to the right of the flight direction) needs φ̇_b < 0.
pub const SIGMA: f64 = -1.0;

/// Controller memory between steps.
#[derive(Clone, Debug, Default)]
pub struct ControllerState {
    /// Current target index i.
    pub target: usize,
    /// ∫ξ dt, rad·s.
    pub integral: f64,
    /// ξ of the previous step, rad (None before the first step).
    pub prev_error: Option<f64>,
    /// Last direction error ξ, rad.
    pub error: f64,
    /// Last commanded roll rate φ̇_b, rad/s.
    pub roll_rate: f64,
}

crate::sim::checkpoint::saved!(ControllerState {
    target,
    integral,
    prev_error,
    error,
    roll_rate
});

/// What one controller update yields.
#[derive(Clone, Copy, Debug)]
pub struct ControlOutput {
    pub roll_rate: f64,
    /// Number of target points validated this step (each one passed in flight direction).
    pub advanced: usize,
}

impl ControllerState {
    /// One update at kite position `p` (Cartesian), velocity `v` (Cartesian), local axes
    /// `e_phi`, `e_theta`, time step `dt`:
    /// validate targets within R_v = |v|·TR (eq. 14), ξ = wrap(γ_ref − γ) (eq. 12),
    /// φ̇_b = sat(σ (K_p ξ + K_i ∫ξ + K_d ξ̇)) (eq. 13) with ξ̇ a backward difference.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn update(
        &mut self,
        cp: &ControllerParams,
        path: &TargetPath,
        p: DVec3,
        v: DVec3,
        e_phi: DVec3,
        e_theta: DVec3,
        dt: f64,
    ) -> ControlOutput {
        let rv = v.length() * cp.tr_s;
        let mut advanced = 0;
        // When the whole figure lies inside R_v (a long TR or a fast kite), the loop below
        // would validate every point and come back to the same target: O(NB) per step, 10⁵
        // times the usual cost with 100 000 points. Skip it (with a margin for rounding).
        let reach = rv - path.radius;
        if reach > 0.0 && p.distance_squared(path.centre) < reach * reach * (1.0 - 1e-9) {
            advanced = path.len();
        }
        while advanced < path.len() && path.points[self.target].distance_squared(p) < rv * rv {
            self.target = path.next(self.target);
            advanced += 1;
        }
        if !cp.enabled {
            self.roll_rate = 0.0;
            return ControlOutput {
                roll_rate: 0.0,
                advanced,
            };
        }
        let d = path.points[self.target] - p;
        // ξ = wrap(γ_ref − γ) with γ = atan2(v·e_Φ, v·e_Θ), γ_ref = atan2(d·e_Φ, d·e_Θ),
        // computed as the signed angle from v to d in the tangent plane (one atan2).
        let (vp, vt, dp, dtt) = (v.dot(e_phi), v.dot(e_theta), d.dot(e_phi), d.dot(e_theta));
        let xi = atan2(vt * dp - vp * dtt, vt * dtt + vp * dp);
        self.integral += xi * dt;
        let xi_dot = self.prev_error.map_or(0.0, |e| wrap_angle(xi - e) / dt);
        self.prev_error = Some(xi);
        self.error = xi;
        let lim = cp.roll_rate_limit_rad_s;
        let scale = match cp.error_unit {
            ErrorUnit::Rad => 1.0,
            ErrorUnit::Deg => 180.0 / std::f64::consts::PI,
        };
        let u = SIGMA * scale * (cp.kp * xi + cp.ki * self.integral + cp.kd * xi_dot);
        self.roll_rate = u.clamp(-lim, lim);
        ControlOutput {
            roll_rate: self.roll_rate,
            advanced,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::params::PathParams;
    use crate::sim::physics::{kite_position, local_triad};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn target_to_the_right_commands_negative_roll_rate() {
        let path = TargetPath::new(&PathParams::default(), 100.0, 1.0);
        let mut c = ControllerState {
            target: path.phase_origin,
            ..Default::default()
        };
        // Kite 5° below and left of the origin point, flying straight up.
        let (t, ph) = (75f64.to_radians(), -5f64.to_radians());
        let [_, ep, et] = local_triad(t, ph);
        let p = kite_position(100.0, 1.0, t, ph);
        let v = et * 20.0;
        let cp = ControllerParams::default();
        let out = c.update(&cp, &path, p, v, ep, et, 0.001);
        assert!(c.error > 0.0 && c.error < 1.0, "ξ = {}", c.error);
        assert_eq!(out.roll_rate, -0.4, "saturated at the 0.4 rad/s limit");
        assert_eq!(out.advanced, 0);
    }

    #[test]
    fn a_figure_wholly_inside_the_validation_radius_keeps_its_target() {
        // TR = 10 s at 25 m/s: R_v = 250 m covers the 70 m figure. The loop would go once
        // round and stop where it started; the shortcut gives the same in O(1).
        let path = TargetPath::new(&PathParams::default(), 100.0, 1.0);
        let start = path.phase_origin;
        let p = path.points[start];
        let [_, ep, et] = local_triad(path.angles[start].0, path.angles[start].1);
        let cp = ControllerParams {
            tr_s: 10.0,
            ..ControllerParams::default()
        };
        let mut c = ControllerState {
            target: start,
            ..Default::default()
        };
        let out = c.update(&cp, &path, p, et * 25.0, ep, et, 0.001);
        assert_eq!((out.advanced, c.target), (path.len(), start));
        assert!(path
            .points
            .iter()
            .all(|q| q.distance(path.centre) <= path.radius));
    }

    #[test]
    fn targets_within_validation_radius_are_passed() {
        let path = TargetPath::new(&PathParams::default(), 100.0, 1.0);
        let start = path.behind(path.phase_origin, 3);
        let mut c = ControllerState {
            target: start,
            ..Default::default()
        };
        let p = path.points[start];
        let [_, ep, et] = local_triad(path.angles[start].0, path.angles[start].1);
        // R_v = 25 m/s · 0.4 s = 10 m: several points (≈0.33 m apart) are validated.
        let out = c.update(
            &ControllerParams::default(),
            &path,
            p,
            et * 25.0,
            ep,
            et,
            0.001,
        );
        assert!(out.advanced > 20 && out.advanced < 40, "{}", out.advanced);
        assert!(path.points[c.target].distance(p) >= 10.0);
    }
}
