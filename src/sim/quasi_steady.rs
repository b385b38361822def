//! The quasi-steady (zero-mass) crosswind law of Loyd (1980), in the tether-frame form of
//! Schmehl, Noom & van der Vlugt (2013), evaluated at every step from the instantaneous
//! coefficients, as the textbook's answer to "why does crosswind flight pull so hard?".
//!
//! With no mass and no gravity and at constant line length, the resultant aerodynamic force
//! lies along the line, so the apparent wind meets the line at the angle whose tangent is
//! C_L/C_D, and its radial part is the wind's component along the line, w_r (the kite has no
//! radial velocity). Then |w_a| = w_r √(1 + (C_L/C_D)²) and
//!
//! T = ½ ρ A C_R w_r² (1 + (C_L/C_D,eff)²),  C_R = √(C_L² + C_D,eff²),
//!
//! where the line's drag (eq. 3), (C_Dc ρ d_c r / 8) |w_a| w_a, is the kite's drag term
//! ½ ρ A ΔC_D |w_a| w_a with ΔC_D = C_Dc d_c r / (4 A), folded into C_D,eff = C_D + ΔC_D.
//! docs/MODEL.md, "The quasi-steady crosswind law", derives it and lists what it leaves out.

use super::params::Params;

/// The law's constants for one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuasiSteady {
    /// ½ ρ A_b, kg/m.
    pub half_rho_area: f64,
    /// ΔC_D = C_Dc d_c r / (4 A_b), the line drag as a kite drag coefficient (0 with the
    /// line drag off), –.
    pub line_cd: f64,
}

impl QuasiSteady {
    /// The constants of `p`.
    pub fn new(p: &Params) -> Self {
        let line_cd = if p.sim.line_drag {
            p.cable.drag_coefficient * p.cable.diameter_m * p.cable.length_m
                / (4.0 * p.kite.area_m2)
        } else {
            0.0
        };
        Self {
            half_rho_area: 0.5 * p.wind.air_density_kg_m3 * p.kite.area_m2,
            line_cd,
        }
    }

    /// The law's tension, N, for the instantaneous lift and drag coefficients `cl`, `cd`
    /// (the kite's own) and the radial wind component `w_r` = (air velocity at the kite) ·
    /// e_r, m/s. A wind blowing towards the ship (w_r ≤ 0) cannot hold a kite: 0.
    #[inline]
    pub fn tension(&self, cl: f64, cd: f64, w_r: f64) -> f64 {
        if w_r <= 0.0 {
            return 0.0;
        }
        let cd = cd + self.line_cd;
        let g = cl / cd;
        self.half_rho_area * (cl * cl + cd * cd).sqrt() * w_r * w_r * (1.0 + g * g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn line_drag_coefficient_and_a_hand_value() {
        let q = QuasiSteady::new(&Params::default());
        // 0.4 · 0.004 · 100 / (4 · 5) = 0.008.
        assert!((q.line_cd - 0.008).abs() < 1e-15);
        // C_L = 1, C_D = 0.192 (+0.008 = 0.2): L/D = 5, C_R = √1.04; w_r = 4 m/s.
        let t = q.tension(1.0, 0.192, 4.0);
        let want = 0.5 * 1.23 * 5.0 * 1.04f64.sqrt() * 16.0 * 26.0;
        assert!((t - want).abs() < 1e-9 * want, "{t} vs {want}");
        assert_eq!(q.tension(1.0, 0.2, -1.0), 0.0);
        let mut p = Params::default();
        p.sim.line_drag = false;
        assert_eq!(QuasiSteady::new(&p).line_cd, 0.0);
    }
}
