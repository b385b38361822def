//! Houska & Diehl's 3-DOF kite with a winch: the line length r is a state, driven by the
//! winch acceleration r̈₀, the roll Ψ and the lift coefficient C_L are states driven by
//! their rates, and the line's mass grows with r.
//!
//! This is the model of Houska & Diehl ("Optimal control for power generating kites", 2007),
//! as their own implementation writes it (ACADO Toolkit, `examples/ocp/powerkite.cpp`):
//! - line mass m_c = ρ_c (π d_c²/4) r; inertial mass m = m_k + m_c/3, gravitational mass
//!   m_g = m_k + m_c/2 (eq. 2 with m_cables = m_c), ṁ = ρ_c (π d_c²/4) ṙ / 3;
//! - apparent wind w_a = w_r − (ṙ, r sinΘ Φ̇, −r Θ̇) in the local triad (eq. 6 with the
//!   radial velocity);
//! - forces as in eqs. 2–4 ([`super::physics`]) with C_D = c_D0 + K C_L² and the line drag
//!   of eq. 3 over A_c = d_c r, its radial part dropped by default (as ACADO does);
//! - eq. 1 on a sphere whose radius moves, with the pseudo-forces of the moving origin:
//!   Φ̈ = F_Φ/(m r sinΘ) − 2 cotΘ Φ̇ Θ̇ − (2ṙ/r + ṁ/m) Φ̇,
//!   Θ̈ = −F_Θ/(m r) + sinΘ cosΘ Φ̇² − (2ṙ/r + ṁ/m) Θ̇,
//!   and the radial row solved for the tension,
//!   T = F_r + m (r Θ̇² + r sin²Θ Φ̇² − r̈₀) − ṁ ṙ; r̈ = r̈₀ (the winch sets r).
//!
//! At ṙ = r̈₀ = 0 these are eq. 1 at constant r (`dynamics.rs`); that path is kept separate
//! and unchanged, so every constant-length run keeps its bits. Power at the winch is
//! P = T ṙ (positive while reeling out under tension).
//!
//! State `[r, Φ, Θ, ṙ, Φ̇, Θ̇, Ψ, C_L, W]` with W = ∫ T ṙ dt the work done on the winch,
//! integrated with the rest so RK4 gives it to the same order.

use super::fastmath::sin_cos;
use super::physics::WindProfile;
use super::physics::{aero_force, gravity_local, line_drag, transverse_axis, true_wind_local};
use super::rk4;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// Number of integrated states.
pub const N_STATE: usize = 9;
/// `[r, Φ, Θ, ṙ, Φ̇, Θ̇, Ψ, C_L, W]` (m, rad, rad, m/s, rad/s, rad/s, rad, –, J).
pub type WinchState = [f64; N_STATE];

/// Index names into [`WinchState`].
pub mod ix {
    pub const R: usize = 0;
    pub const PHI: usize = 1;
    pub const THETA: usize = 2;
    pub const R_DOT: usize = 3;
    pub const PHI_DOT: usize = 4;
    pub const THETA_DOT: usize = 5;
    pub const ROLL: usize = 6;
    pub const CL: usize = 7;
    pub const WORK: usize = 8;
}

/// Shortest line the model accepts, m: below it 1/r in the pseudo-forces grows without bound.
pub const MIN_LINE_M: f64 = 1.0;
/// Longest line the model accepts, m (10 km: five times ACADO's orbit).
pub const MAX_LINE_M: f64 = 10_000.0;

/// The three inputs, piecewise constant over a schedule row.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Controls {
    /// Winch acceleration r̈₀, m/s².
    pub r_ddot0_m_s2: f64,
    /// Roll rate Ψ̇, rad/s.
    pub roll_rate_rad_s: f64,
    /// Rate of the lift coefficient Ċ_L, 1/s.
    pub cl_rate_per_s: f64,
}

/// Physical parameters of the model with a winch. The defaults are the values of ACADO's
/// `powerkite.cpp` (Houska 2009): a 500 m² kite of 850 kg on a 5.6 cm line. They are the
/// `winch.*` keys of [`super::keys`], which check their ranges.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WinchParams {
    /// Kite mass m_k, kg. Default 850.
    pub kite_mass_kg: f64,
    /// Kite area A (eq. 4), m². Default 500.
    pub area_m2: f64,
    /// Kite volume V for buoyancy (eq. 2), m³. Default 720.
    pub volume_m3: f64,
    /// Drag coefficient without lift c_D0 in C_D = c_D0 + K C_L², –. Default 0.04.
    pub cd0: f64,
    /// Induced-drag constant K in C_D = c_D0 + K C_L², –. Default 0.04.
    pub induced_drag_k: f64,
    /// Line material density ρ_c; line mass ρ_c (π d_c²/4) r, kg/m³. Default 1450.
    pub line_density_kg_m3: f64,
    /// Line diameter d_c (eq. 3 and the line mass), m. Default 0.05614.
    pub line_diameter_m: f64,
    /// Line drag coefficient c_c (eq. 3), –. Default 1.
    pub line_drag_coefficient: f64,
    /// Keep the radial part of the line drag (eq. 3 as printed); ACADO drops it. Default false.
    pub line_radial_drag: bool,
    /// Reference wind speed w_0 at h_0 (eq. 8), m/s. Default 10.
    pub wind_speed_ref_m_s: f64,
    /// Reference height h_0 (eq. 8), m. Default 100.
    pub wind_ref_height_m: f64,
    /// Roughness length h_r (eq. 8), m. Default 0.1.
    pub roughness_m: f64,
    /// Air density ρ, kg/m³. Default 1.23.
    pub air_density_kg_m3: f64,
    /// Gravitational acceleration g, m/s². Default 9.81.
    pub gravity_m_s2: f64,
    /// Height of the winch above the ground; h = h_A + r cosΘ, m. Default 0 (ACADO's h = r cosΘ).
    pub attach_height_m: f64,
}

impl Default for WinchParams {
    fn default() -> Self {
        Self {
            kite_mass_kg: 850.0,
            area_m2: 500.0,
            volume_m3: 720.0,
            cd0: 0.04,
            induced_drag_k: 0.04,
            line_density_kg_m3: 1450.0,
            line_diameter_m: 0.05614,
            line_drag_coefficient: 1.0,
            line_radial_drag: false,
            wind_speed_ref_m_s: 10.0,
            wind_ref_height_m: 100.0,
            roughness_m: 0.1,
            air_density_kg_m3: 1.23,
            gravity_m_s2: 9.81,
            attach_height_m: 0.0,
        }
    }
}

/// Constants derived once from [`WinchParams`].
#[derive(Clone, Debug)]
pub struct WinchConsts {
    /// Line mass per metre ρ_c π d_c²/4, kg/m.
    pub line_kg_per_m: f64,
    pub kite_mass: f64,
    pub volume: f64,
    pub rho: f64,
    pub g: f64,
    pub half_rho_area: f64,
    pub cd0: f64,
    pub induced_k: f64,
    /// c_c ρ d_c / 8: the line-drag constant of eq. 3 per metre of line.
    pub line_k_per_m: f64,
    pub radial_drag: bool,
    pub wind: WindProfile,
    pub h_a: f64,
}

impl WinchConsts {
    pub fn new(p: &WinchParams) -> Self {
        let rho = p.air_density_kg_m3;
        Self {
            line_kg_per_m: p.line_density_kg_m3
                * (PI * p.line_diameter_m * p.line_diameter_m / 4.0),
            kite_mass: p.kite_mass_kg,
            volume: p.volume_m3,
            rho,
            g: p.gravity_m_s2,
            half_rho_area: 0.5 * rho * p.area_m2,
            cd0: p.cd0,
            induced_k: p.induced_drag_k,
            line_k_per_m: p.line_drag_coefficient * rho * p.line_diameter_m / 8.0,
            radial_drag: p.line_radial_drag,
            wind: WindProfile::new(p.wind_speed_ref_m_s, p.wind_ref_height_m, p.roughness_m),
            h_a: p.attach_height_m,
        }
    }
    /// Inertial mass m = m_k + m_c/3 at line length `r`, kg.
    pub fn inertial_mass(&self, r: f64) -> f64 {
        self.kite_mass + self.line_kg_per_m * r / 3.0
    }
    /// Gravitational mass m_g = m_k + m_c/2 at line length `r`, kg.
    pub fn gravitational_mass(&self, r: f64) -> f64 {
        self.kite_mass + self.line_kg_per_m * r / 2.0
    }
}

/// One evaluation of the right-hand side (local triad vectors, N or m/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WinchEval {
    pub deriv: WinchState,
    /// Line tension T at the kite, N.
    pub tension_n: f64,
    /// Power at the winch P = T ṙ, W.
    pub power_w: f64,
    pub apparent_wind: DVec3,
    pub cd: f64,
    pub lift: DVec3,
    pub drag: DVec3,
    pub line_drag: DVec3,
    pub gravity: DVec3,
    /// Inertial mass m and its rate ṁ, kg and kg/s.
    pub mass_kg: f64,
    pub mass_rate_kg_s: f64,
}

/// The right-hand side at state `s` with inputs `u` (see the module's equations).
#[inline]
pub fn eval(c: &WinchConsts, s: &WinchState, u: &Controls) -> WinchEval {
    let (r, rd) = (s[ix::R], s[ix::R_DOT]);
    let (phd, thd) = (s[ix::PHI_DOT], s[ix::THETA_DOT]);
    let cl = s[ix::CL];
    let (st, ct) = sin_cos(s[ix::THETA]);
    let scp = sin_cos(s[ix::PHI]);
    let m = c.inertial_mass(r);
    let m_dot = c.line_kg_per_m / 3.0 * rd;
    let w = c.wind.speed(c.h_a + r * ct);
    // Eq. 7 with the wind along the x axis (δ = 0, no ship speed).
    let wr = true_wind_local(w, 0.0, 1.0, 0.0, (st, ct), scp);
    let wa = wr - DVec3::new(rd, r * st * phd, -r * thd);
    let nwa = wa.length();
    let cd = c.cd0 + c.induced_k * cl * cl;
    let et = transverse_axis(wa, sin_cos(s[ix::ROLL]));
    let (lift, drag) = aero_force(c.half_rho_area, wa, nwa, et, cl, cd);
    let fl = line_drag(c.line_k_per_m * r, wa, nwa, c.radial_drag);
    let fg = gravity_local(c.volume, c.rho, c.gravitational_mass(r), c.g, (st, ct));
    let f = lift + drag + fl + fg;
    // Pseudo-forces of the moving radius (Coriolis 2ṙ/r) and of the mass paid out (ṁ/m).
    let damp = 2.0 * rd / r + m_dot / m;
    let phdd = f.y / (m * r * st) - 2.0 * ct / st * phd * thd - damp * phd;
    let thdd = -f.z / (m * r) + st * ct * phd * phd - damp * thd;
    let tension = f.x + m * (r * (thd * thd + st * st * phd * phd) - u.r_ddot0_m_s2) - m_dot * rd;
    let power = tension * rd;
    WinchEval {
        deriv: [
            rd,
            phd,
            thd,
            u.r_ddot0_m_s2,
            phdd,
            thdd,
            u.roll_rate_rad_s,
            u.cl_rate_per_s,
            power,
        ],
        tension_n: tension,
        power_w: power,
        apparent_wind: wa,
        cd,
        lift,
        drag,
        line_drag: fl,
        gravity: fg,
        mass_kg: m,
        mass_rate_kg_s: m_dot,
    }
}

/// One classic RK4 step of length `dt` ([`super::rk4`]) with the inputs held. Returns the
/// evaluation at the step's start.
#[inline]
pub fn rk4_step(c: &WinchConsts, s: &mut WinchState, u: &Controls, dt: f64) -> WinchEval {
    let e1 = eval(c, s, u);
    rk4::step(s, dt, &e1.deriv, |_, x| eval(c, x, u).deriv);
    e1
}

/// Mechanical energy ½ m |v|² + (m_g − Vρ) g h, J, with v = (ṙ, r sinΘ Φ̇, −r Θ̇).
///
/// From the equations of motion, m a = F − T e_r − ṁ v, so
/// dE/dt = v·(F_aero + F_line) − T ṙ − ½ ṁ |v|² + ṁ_g g h (ṁ_g = 3ṁ/2): the winch takes
/// T ṙ, and paying out line (whose mass joins the kite's at rest) costs the last two terms.
pub fn mechanical_energy(c: &WinchConsts, s: &WinchState) -> f64 {
    let (r, th) = (s[ix::R], s[ix::THETA]);
    let st = th.sin();
    let v2 = s[ix::R_DOT].powi(2)
        + r * r * (s[ix::THETA_DOT].powi(2) + st * st * s[ix::PHI_DOT].powi(2));
    let h = c.h_a + r * th.cos();
    0.5 * c.inertial_mass(r) * v2 + (c.gravitational_mass(r) - c.volume * c.rho) * c.g * h
}

/// Why a flight with a winch stopped (the core's facts; the CLI and the page word them).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Stop {
    /// The line length left ([`MIN_LINE_M`], [`MAX_LINE_M`]).
    LineLength { length_m: f64 },
    /// The kite reached the winch's horizon (Θ ≥ 90°).
    BelowHorizon { theta_rad: f64 },
    /// The kite passed over the zenith (Θ ≤ 0).
    OverZenith { theta_rad: f64 },
    /// A state or the tension became non-finite (numerical blow-up).
    NonFinite,
}

/// The reason `s` (with the tension of its evaluation) cannot be flown on, if any.
pub fn check(s: &WinchState, tension_n: f64) -> Option<Stop> {
    if s.iter().any(|x| !x.is_finite()) || !tension_n.is_finite() {
        return Some(Stop::NonFinite);
    }
    let r = s[ix::R];
    if r <= MIN_LINE_M || r >= MAX_LINE_M {
        return Some(Stop::LineLength { length_m: r });
    }
    let th = s[ix::THETA];
    if th >= FRAC_PI_2 {
        return Some(Stop::BelowHorizon { theta_rad: th });
    }
    if th <= 0.0 {
        return Some(Stop::OverZenith { theta_rad: th });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn masses_follow_the_line_length() {
        let c = WinchConsts::new(&WinchParams::default());
        // ρ_c π d²/4 = 1450 · π · 0.05614² / 4 = 3.589 241 662 kg/m.
        assert!(
            (c.line_kg_per_m - 3.589_241_662).abs() < 1e-9,
            "{}",
            c.line_kg_per_m
        );
        assert!((c.inertial_mass(1000.0) - (850.0 + 3_589.241_662 / 3.0)).abs() < 1e-3);
        assert!((c.gravitational_mass(1000.0) - (850.0 + 3_589.241_662 / 2.0)).abs() < 1e-3);
    }

    #[test]
    fn stops_name_the_reason() {
        let mut s: WinchState = [100.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        assert_eq!(check(&s, 1.0), None);
        s[ix::R] = 0.5;
        assert_eq!(check(&s, 1.0), Some(Stop::LineLength { length_m: 0.5 }));
        s[ix::R] = 100.0;
        s[ix::THETA] = 1.6;
        assert_eq!(check(&s, 1.0), Some(Stop::BelowHorizon { theta_rad: 1.6 }));
        s[ix::THETA] = 1.0;
        assert_eq!(check(&s, f64::NAN), Some(Stop::NonFinite));
    }
}
