//! The similarity law that derives every preset's kite from the paper's (docs/MODEL.md,
//! "Presets"): geometric similarity with one length factor λ = √(A/A₀) at the preset's own
//! wind. Velocities keep their scale (the wind's), so times scale with lengths, t ∝ r/w ∝ λ:
//!
//! - lengths × λ: span, line length and diameter, attachment height;
//! - areas × λ², volumes and masses × λ³ (kite and lines), yaw inertia × λ⁵;
//! - times × λ: the controller's validation time TR, the step, the run and its discard;
//! - rates ÷ λ: K_p (1/s) and the roll-rate limit; K_i (1/s²) ÷ λ²; K_d (–) unchanged;
//! - angles and dimensionless coefficients unchanged: the figure (its size in degrees), the
//!   lift and glide coefficients, c_β, c_β̇ and, under the literal reading of eq. 5, k_l and
//!   k_GLA (the yaw-rate term x = ψ̇ √(A/|w_a|) is invariant: ψ̇ ÷ λ, √A × λ).
//!
//! With these the equations of motion (eqs. 1–11) and the controller (eqs. 12–14) are the
//! paper's in units of λ, except gravity: its ratio to the aerodynamic force, m g / (½ρAw²),
//! grows with λ (m ∝ λ³, A ∝ λ²). Exact similarity would need Froude scaling of the wind
//! (w ∝ √λ); the presets fly their published winds instead, so that one group is the
//! price. λ = 1 multiplies and divides by 1.0 only: the paper's parameters, bit for bit.

use crate::sim::params::Params;

/// The paper's kite area A₀, m² (Table 1), the law's fixed point.
pub const PAPER_AREA_M2: f64 = 5.0;

/// The law's factor for a kite of `area_m2`: λ = √(A/A₀).
pub fn factor_of_area(area_m2: f64) -> f64 {
    (area_m2 / PAPER_AREA_M2).sqrt()
}

/// `base` with its kite, lines, controller, step and run scaled by λ (see the module).
pub fn scaled(base: &Params, lambda: f64) -> Params {
    let l = lambda;
    let l2 = l * l;
    let l3 = l2 * l;
    let l5 = l3 * l2;
    let mut p = base.clone();
    p.kite.area_m2 *= l2;
    p.kite.span_m *= l;
    p.kite.volume_m3 *= l3;
    p.kite.mass_kg *= l3;
    p.kite.yaw_inertia_kg_m2 *= l5;
    p.cable.length_m *= l;
    p.cable.diameter_m *= l;
    p.cable.mass_kg *= l3;
    p.controller.kp /= l;
    p.controller.ki /= l2;
    p.controller.tr_s *= l;
    p.controller.roll_rate_limit_rad_s /= l;
    p.sim.dt_s *= l;
    p.sim.duration_s *= l;
    p.sim.discard_s *= l;
    p.ship.attach_height_m *= l;
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn factor_one_changes_no_bit() {
        let p = Params::default();
        assert_eq!(factor_of_area(p.kite.area_m2), 1.0);
        let s = scaled(&p, 1.0);
        assert_eq!(
            serde_json::to_string(&s).unwrap(),
            serde_json::to_string(&p).unwrap()
        );
        assert_eq!(s, p);
    }

    #[test]
    fn the_yaw_mode_and_the_step_keep_their_ratio() {
        // ω ∝ √(A b / I) falls as 1/λ, and dt grows as λ: ω dt is the paper's.
        let p = Params::default();
        let s = scaled(&p, 4.0);
        let omega = |q: &Params| (q.kite.area_m2 * q.kite.span_m / q.kite.yaw_inertia_kg_m2).sqrt();
        let ratio = omega(&s) * s.sim.dt_s / (omega(&p) * p.sim.dt_s);
        assert!((ratio - 1.0).abs() < 1e-12, "{ratio}");
    }
}
