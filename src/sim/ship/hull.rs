//! The hull's calm-water resistance R(V): a quadratic law through one documented point
//! (the default) and Holtrop & Mennen's statistical method (1982) as the expert option.

pub use crate::sim::hull_form::HullForm;
use crate::sim::params::{ResistanceModel, ShipParams};
use serde::{Deserialize, Serialize};

/// Gravitational acceleration of the hull methods, m/s².
const G: f64 = 9.81;

/// The hull's calm-water resistance at speed `v` (m/s) under `ship.resistance`, N.
pub fn resistance_n(ship: &ShipParams, v: f64) -> f64 {
    match ship.resistance {
        ResistanceModel::Quadratic => {
            quadratic_resistance_n(ship.resistance_n, ship.resistance_speed_m_s, v)
        }
        ResistanceModel::HoltropMennen => holtrop_mennen(&ship.hull, v).total_n(),
    }
}

/// R = R₀ (V/V₀)²: a hull whose resistance coefficient does not change with speed
/// (friction dominates and the wave term is small, as for a merchant ship below its
/// design Froude number), calibrated at one point (R₀ at V₀), N.
pub fn quadratic_resistance_n(r0: f64, v0: f64, v: f64) -> f64 {
    let x = v / v0;
    r0 * x * x
}

/// The components of Holtrop–Mennen's total resistance, N.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HoltropMennen {
    /// Friction by ITTC-57, ½ρV²S C_F, before the form factor.
    pub friction_n: f64,
    /// Form factor of the bare hull 1 + k₁, –.
    pub form_factor: f64,
    /// Appendages, ½ρV² S_APP (1 + k₂) C_F.
    pub appendage_n: f64,
    /// Wave making and breaking.
    pub wave_n: f64,
    /// The bulb's pressure resistance near the surface.
    pub bulb_n: f64,
    /// The immersed transom's pressure resistance.
    pub transom_n: f64,
    /// The model–ship correlation allowance, ½ρV²S C_A.
    pub correlation_n: f64,
    /// Wetted area of the bare hull S, m².
    pub wetted_area_m2: f64,
}

impl HoltropMennen {
    /// R = R_F (1 + k₁) + R_APP + R_W + R_B + R_TR + R_A, N.
    pub fn total_n(&self) -> f64 {
        self.friction_n * self.form_factor
            + self.appendage_n
            + self.wave_n
            + self.bulb_n
            + self.transom_n
            + self.correlation_n
    }
}

/// Holtrop & Mennen, "An approximate power prediction method", International
/// Shipbuilding Progress 29 (1982), at speed `v` (m/s): the 1982 paper's regressions for
/// Froude numbers up to 0.4 (above it the wave term extrapolates). Equation numbers are the
/// paper's sections: wetted area, form factor (c₁₂, c₁₃), wave resistance (c₁…c₁₆, m₁, m₂,
/// λ), bulb (P_B, Fn_i), transom (Fn_T, c₆) and correlation (c₄, C_A).
pub fn holtrop_mennen(h: &HullForm, v: f64) -> HoltropMennen {
    let (l, b, t) = (h.length_m, h.beam_m, h.draught_m);
    let (cb, cm, cwp, lcb) = (
        h.block_coefficient,
        h.midship_coefficient,
        h.waterplane_coefficient,
        h.lcb_pct,
    );
    let (abt, hb, at) = (h.bulb_area_m2, h.bulb_centre_m, h.transom_area_m2);
    let rho = h.water_density_kg_m3;
    let vol = cb * l * b * t;
    let cp = cb / cm;
    let q = 0.5 * rho * v * v;
    let lr = l * (1.0 - cp + 0.06 * cp * lcb / (4.0 * cp - 1.0));
    let s = l
        * (2.0 * t + b)
        * cm.sqrt()
        * (0.453 + 0.4425 * cb - 0.2862 * cm - 0.003467 * b / t + 0.3696 * cwp)
        + 2.38 * abt / cb;
    let cf = ittc57(v * l / h.water_viscosity_m2_s);
    let form_factor = form_factor(h, lr, cp);
    let fn_ = v / (G * l).sqrt();
    let c3 = 0.56 * abt.powf(1.5) / (b * t * (0.31 * abt.sqrt() + t - hb));
    let c2 = (-1.89 * c3.sqrt()).exp();
    let c4 = (t / l).min(0.04);
    let ca = 0.006 * (l + 100.0).powf(-0.16) - 0.00205
        + 0.003 * (l / 7.5).sqrt() * cb.powi(4) * c2 * (0.04 - c4);
    HoltropMennen {
        friction_n: q * s * cf,
        form_factor,
        appendage_n: q * h.appendage_area_m2 * h.appendage_factor * cf,
        wave_n: wave_n(h, lr, cp, vol, c2, fn_),
        bulb_n: bulb_n(h, v),
        transom_n: if at > 0.0 {
            let fnt = v / (2.0 * G * at / (b + b * cwp)).sqrt();
            let c6 = if fnt < 5.0 {
                0.2 * (1.0 - 0.2 * fnt)
            } else {
                0.0
            };
            q * at * c6
        } else {
            0.0
        },
        correlation_n: q * s * ca,
        wetted_area_m2: s,
    }
}

/// ITTC-57 friction line C_F = 0.075 / (log₁₀ Re − 2)², –.
pub fn ittc57(re: f64) -> f64 {
    let x = re.log10() - 2.0;
    0.075 / (x * x)
}

/// 1 + k₁ = c₁₃ {0.93 + c₁₂ (B/L_R)^0.92497 (0.95 − C_P)^−0.521448 (1 − C_P + 0.0225
/// lcb)^0.6906}, with c₁₃ = 1 + 0.003 C_stern.
fn form_factor(h: &HullForm, lr: f64, cp: f64) -> f64 {
    let tl = h.draught_m / h.length_m;
    let c12 = if tl > 0.05 {
        tl.powf(0.2228446)
    } else if tl > 0.02 {
        48.20 * (tl - 0.02).powf(2.078) + 0.479948
    } else {
        0.479948
    };
    let c13 = 1.0 + 0.003 * h.stern_coefficient;
    c13 * (0.93
        + c12
            * (h.beam_m / lr).powf(0.92497)
            * (0.95 - cp).powf(-0.521448)
            * (1.0 - cp + 0.0225 * h.lcb_pct).powf(0.6906))
}

/// R_W = c₁ c₂ c₅ ∇ ρ g exp{m₁ Fn^d + m₂ cos(λ Fn⁻²)}, d = −0.9 (Fn ≤ 0.4).
fn wave_n(h: &HullForm, lr: f64, cp: f64, vol: f64, c2: f64, fn_: f64) -> f64 {
    if fn_ <= 0.0 {
        return 0.0;
    }
    let (l, b, t) = (h.length_m, h.beam_m, h.draught_m);
    let bl = b / l;
    let c7 = if bl < 0.11 {
        0.229577 * bl.powf(1.0 / 3.0)
    } else if bl < 0.25 {
        bl
    } else {
        0.5 - 0.0625 * l / b
    };
    let ie = 1.0
        + 89.0
            * (-(l / b).powf(0.80856)
                * (1.0 - h.waterplane_coefficient).powf(0.30484)
                * (1.0 - cp - 0.0225 * h.lcb_pct).powf(0.6367)
                * (lr / b).powf(0.34574)
                * (100.0 * vol / (l * l * l)).powf(0.16302))
            .exp();
    let c1 = 2_223_105.0 * c7.powf(3.78613) * (t / b).powf(1.07961) * (90.0 - ie).powf(-1.37565);
    let c5 = 1.0 - 0.8 * h.transom_area_m2 / (b * t * h.midship_coefficient);
    let lambda = if l / b < 12.0 {
        1.446 * cp - 0.03 * l / b
    } else {
        1.446 * cp - 0.36
    };
    let c16 = if cp < 0.8 {
        8.07981 * cp - 13.8673 * cp * cp + 6.984388 * cp * cp * cp
    } else {
        1.73014 - 0.7067 * cp
    };
    let m1 = 0.0140407 * l / t - 1.75254 * vol.cbrt() / l - 4.79323 * b / l - c16;
    let slender = l * l * l / vol;
    let c15 = if slender < 512.0 {
        -1.69385
    } else if slender > 1727.0 {
        0.0
    } else {
        -1.69385 + (l / vol.cbrt() - 8.0) / 2.36
    };
    let fn2 = fn_ * fn_;
    let m2 = c15 * cp * cp * (-0.1 / fn2).exp();
    let rho_g = h.water_density_kg_m3 * G;
    c1 * c2 * c5 * vol * rho_g * (m1 * fn_.powf(-0.9) + m2 * (lambda / fn2).cos()).exp()
}

/// R_B = 0.11 exp(−3 P_B⁻²) Fn_i³ A_BT^1.5 ρ g / (1 + Fn_i²).
fn bulb_n(h: &HullForm, v: f64) -> f64 {
    let (abt, hb, t) = (h.bulb_area_m2, h.bulb_centre_m, h.draught_m);
    if abt <= 0.0 {
        return 0.0;
    }
    let pb = 0.56 * abt.sqrt() / (t - 1.5 * hb);
    let fni = v / (G * (t - hb - 0.25 * abt.sqrt()) + 0.15 * v * v).sqrt();
    0.11 * (-3.0 / (pb * pb)).exp() * fni.powi(3) * abt.powf(1.5) * h.water_density_kg_m3 * G
        / (1.0 + fni * fni)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const KN: f64 = 1852.0 / 3600.0;

    #[test]
    fn the_quadratic_law_goes_through_its_point() {
        assert_eq!(quadratic_resistance_n(1e5, 5.0, 5.0), 1e5);
        assert_eq!(quadratic_resistance_n(1e5, 5.0, 10.0), 4e5);
    }

    #[test]
    fn ittc57_is_pinned() {
        // Re = 1e9: log10 − 2 = 7, 0.075 / 49.
        assert_eq!(ittc57(1e9), 0.075 / 49.0);
    }

    /// Holtrop & Mennen's own example (1982, §5) at 25 kn: S 7381 m², 1 + k₁ 1.156, and a
    /// total of 1793 kN. Our regressions give the same within 1 %; the value is pinned.
    #[test]
    fn holtrop_mennen_matches_its_papers_example() {
        let r = holtrop_mennen(&HullForm::default(), 25.0 * KN);
        assert!((r.wetted_area_m2 / 7381.45 - 1.0).abs() < 0.005, "{r:?}");
        assert!((r.form_factor - 1.156).abs() < 0.001, "{r:?}");
        let total = r.total_n();
        assert!((total / 1_793e3 - 1.0).abs() < 0.01, "{total} {r:?}");
        assert!(
            (total / PINNED_HM_TOTAL_N - 1.0).abs() < 1e-12,
            "{total} {r:?}"
        );
    }

    const PINNED_HM_TOTAL_N: f64 = 1_792_215.962_567_823;
}
