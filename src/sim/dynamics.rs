//! Right-hand side of the equations of motion (paper eq. 1 at constant r, with eqs. 2–11).
//!
//! The state is integrated in radians: Θ, Φ, Θ̇, Φ̇, ψ_b, ψ̇_b, φ_b. The roll rate φ̇_b is the
//! controller's output, held constant over a step.

use super::fastmath::{ln, sin_cos};
use super::params::{CoefficientScale, Model, Params, YawFrame};
use super::physics::{
    aero_force, apparent_wind_heading, coefficients, gravity_local, kite_velocity_local, line_drag,
    ln_near, reduced_yaw_rate, transverse_axis, true_wind_local, wrap_angle, yaw_acceleration,
    WindProfile,
};
use super::rk4::{self, Stage};
use super::turbulence::WindNow;
use glam::DVec3;

/// Number of integrated states.
pub const N_STATE: usize = 7;
/// Integrated state vector `[Θ, Φ, Θ̇, Φ̇, ψ_b, ψ̇_b, φ_b]`.
pub type State = [f64; N_STATE];

/// Index names into [`State`].
pub mod ix {
    pub const THETA: usize = 0;
    pub const PHI: usize = 1;
    pub const THETA_DOT: usize = 2;
    pub const PHI_DOT: usize = 3;
    pub const YAW: usize = 4;
    pub const YAW_RATE: usize = 5;
    pub const ROLL: usize = 6;
}

/// Constants derived once from [`Params`] so the per-step path repeats no work.
#[derive(Clone, Debug)]
pub struct Consts {
    pub r: f64,
    pub h_a: f64,
    pub m_i: f64,
    pub inv_mi_r: f64,
    pub volume: f64,
    pub rho: f64,
    pub m_g: f64,
    pub g: f64,
    pub half_rho_area: f64,
    pub cable_k: f64,
    pub radial_drag: bool,
    pub wind: WindProfile,
    pub sin_delta: f64,
    pub cos_delta: f64,
    pub v_s: f64,
    pub yaw_penalty: bool,
    /// s = sqrt(A)/|w_a| instead of the printed sqrt(A/|w_a|) (eq. 5).
    pub dimensionless_scale: bool,
    /// The yaw state is the body rate about e_r; heading kinematics ψ̇ = ω + Φ̇ cosΘ.
    pub inertial_yaw: bool,
    pub cl0: f64,
    /// C_L0 tan GLA_0 (the Houska–Diehl drag coefficient).
    pub cd0: f64,
    pub gla0: f64,
    pub k_l: f64,
    pub k_gla: f64,
    pub area: f64,
    pub yaw_k: f64,
    pub c_beta: f64,
    pub c_beta_dot: f64,
    pub span: f64,
    pub aerodynamics: bool,
    pub line_drag: bool,
}

impl Consts {
    pub fn new(p: &Params) -> Self {
        let rho = p.wind.air_density_kg_m3;
        let m_i = p.inertial_mass_kg();
        let r = p.cable.length_m;
        let (sd, cd) = sin_cos(p.wind.angle_deg.to_radians());
        Self {
            r,
            h_a: p.ship.attach_height_m,
            m_i,
            inv_mi_r: 1.0 / (m_i * r),
            volume: p.kite.volume_m3,
            rho,
            m_g: p.gravitational_mass_kg(),
            g: p.sim.gravity_m_s2,
            half_rho_area: 0.5 * rho * p.kite.area_m2,
            cable_k: p.cable.drag_coefficient * rho * (p.cable.diameter_m * r) / 8.0,
            radial_drag: p.cable.radial_drag,
            wind: WindProfile::new(
                p.wind.speed_ref_m_s,
                p.wind.ref_height_m,
                p.wind.roughness_m,
            ),
            sin_delta: sd,
            cos_delta: cd,
            v_s: p.ship.speed_m_s,
            yaw_penalty: p.model == Model::Seed,
            dimensionless_scale: p.kite.coefficient_scale == CoefficientScale::Dimensionless,
            inertial_yaw: p.kite.yaw_frame == YawFrame::Inertial,
            cl0: p.kite.cl0,
            cd0: p.kite.cl0 * super::fastmath::tan(p.kite.gla0_rad),
            gla0: p.kite.gla0_rad,
            k_l: p.kite.k_l_s_per_rad,
            k_gla: p.kite.k_gla_s,
            area: p.kite.area_m2,
            yaw_k: 0.5 * rho * p.kite.area_m2 * p.kite.span_m / p.kite.yaw_inertia_kg_m2,
            c_beta: p.kite.c_beta,
            c_beta_dot: p.kite.c_beta_dot,
            span: p.kite.span_m,
            aerodynamics: p.sim.aerodynamics,
            line_drag: p.sim.line_drag,
        }
    }
}

/// Everything one evaluation of the right-hand side yields (local triad vectors, N or m/s).
#[derive(Clone, Copy, Debug, Default)]
pub struct Eval {
    /// The state evaluated.
    pub state: State,
    pub deriv: State,
    pub tension: f64,
    pub apparent_wind: DVec3,
    /// The true wind speed at the kite's height, real wind included (eq. 8), m/s.
    pub wind_m_s: f64,
    pub cl: f64,
    pub cd: f64,
    pub drift: f64,
    pub lift: DVec3,
    pub drag: DVec3,
    pub line_drag: DVec3,
    pub gravity: DVec3,
}

/// Evaluate the equations of motion at state `s` with roll rate `roll_rate`:
/// Θ̈ = −F_Θ/(m_i r) + sinΘ cosΘ Φ̇², Φ̈ = F_Φ/(m_i r sinΘ) − 2 cotΘ Φ̇ Θ̇ (eq. 1, with the
/// second row read as r sinΘ Φ̈), tension |F_c| = F_r + m_i r (Θ̇² + sin²Θ Φ̇²).
#[inline]
pub fn eval(c: &Consts, s: &State, roll_rate: f64) -> Eval {
    eval_with::<false>(
        c,
        s,
        roll_rate,
        sin_cos(s[ix::ROLL]),
        angles_of(s),
        WindNow::STEADY,
        None,
    )
}

/// [`eval`] in the real wind `wind` of one instant (src/sim/turbulence.rs).
#[inline]
pub fn eval_in(c: &Consts, s: &State, roll_rate: f64, wind: WindNow) -> Eval {
    eval_with::<true>(
        c,
        s,
        roll_rate,
        sin_cos(s[ix::ROLL]),
        angles_of(s),
        wind,
        None,
    )
}

/// (sin Θ, cos Θ) and (sin Φ, cos Φ) of a state.
#[inline]
pub fn angles_of(s: &State) -> Angles {
    (sin_cos(s[ix::THETA]), sin_cos(s[ix::PHI]))
}

/// ((sin Θ, cos Θ), (sin Φ, cos Φ)).
pub type Angles = ((f64, f64), (f64, f64));

/// The step start's height h, ln h and 1/h, from which RK4's later stages take their ln h.
#[derive(Clone, Copy, Debug)]
struct Near {
    h: f64,
    ln_h: f64,
    inv_h: f64,
}

/// [`eval`] with the sines and cosines of roll, Θ and Φ supplied by the caller (RK4 derives
/// the roll's once per step; the step start's angles are shared with the controller).
/// `REAL` = false is the steady wind of eq. 8 (`wind` unused: the same arithmetic as before
/// the real wind existed); true applies `wind` to the profile.
///
/// Always inlined: RK4's stages 2–4 keep only the derivatives, and inlined the compiler drops
/// the rest of [`Eval`] (forces, coefficients, the copy of the state) from those three.
#[inline(always)]
fn eval_with<const REAL: bool>(
    c: &Consts,
    s: &State,
    roll_rate: f64,
    roll_sc: (f64, f64),
    a: Angles,
    wind: WindNow,
    near: Option<Near>,
) -> Eval {
    let (thd, phd) = (s[ix::THETA_DOT], s[ix::PHI_DOT]);
    let (psi, psid) = (s[ix::YAW], s[ix::YAW_RATE]);
    let ((st, ct), scp) = a;
    let h = c.h_a + c.r * ct;
    let ln_h = match near {
        None => ln(h),
        Some(n) => ln_near(h, n.h, n.ln_h, n.inv_h),
    };
    let w = if REAL {
        wind.apply(c.wind.speed_ln(h, ln_h))
    } else {
        c.wind.speed_ln(h, ln_h)
    };
    let wr = true_wind_local(w, c.sin_delta, c.cos_delta, c.v_s, (st, ct), scp);
    let wa = wr - kite_velocity_local(c.r, st, thd, phd);
    let nwa = wa.length();
    let (cl, cd) = if c.yaw_penalty {
        let x = reduced_yaw_rate(c.dimensionless_scale, c.area, nwa, psid);
        coefficients(c.cl0, c.gla0, c.k_l, c.k_gla, x)
    } else {
        (c.cl0, c.cd0)
    };
    let (lift, drag) = if c.aerodynamics {
        let et = transverse_axis(wa, roll_sc);
        aero_force(c.half_rho_area, wa, nwa, et, cl, cd)
    } else {
        (DVec3::ZERO, DVec3::ZERO)
    };
    let fl = if c.line_drag {
        line_drag(c.cable_k, wa, nwa, c.radial_drag)
    } else {
        DVec3::ZERO
    };
    let fg = gravity_local(c.volume, c.rho, c.m_g, c.g, (st, ct));
    let f = lift + drag + fl + fg;
    let thdd = -f.z * c.inv_mi_r + st * ct * phd * phd;
    let inv_st = 1.0 / st;
    let phdd = (f.y * c.inv_mi_r - 2.0 * ct * phd * thd) * inv_st;
    let tension = f.x + c.m_i * c.r * (thd * thd + st * st * phd * phd);
    let drift = wrap_angle(apparent_wind_heading(wa) - psi);
    let psidd = yaw_acceleration(c.yaw_k, nwa, c.c_beta, c.c_beta_dot, c.span, drift, psid);
    // Heading kinematics: relative to the local triad, which turns at Φ̇ cosΘ about e_r.
    let yaw_kin = if c.inertial_yaw {
        psid + phd * ct
    } else {
        psid
    };
    Eval {
        state: *s,
        deriv: [thd, phd, thdd, phdd, yaw_kin, psidd, roll_rate],
        tension,
        apparent_wind: wa,
        wind_m_s: w,
        cl,
        cd,
        drift,
        lift,
        drag,
        line_drag: fl,
        gravity: fg,
    }
}

/// Mechanical energy ½ m_i |v|² + (m_g − Vρ) g h, J (conserved with aerodynamics and line
/// drag off).
pub fn mechanical_energy(c: &Consts, s: &State) -> f64 {
    let st = s[ix::THETA].sin();
    let v2 = c.r * c.r * (s[ix::THETA_DOT].powi(2) + st * st * s[ix::PHI_DOT].powi(2));
    let h = c.h_a + c.r * s[ix::THETA].cos();
    0.5 * c.m_i * v2 + (c.m_g - c.volume * c.rho) * c.g * h
}

/// One classic RK4 step of length `dt` with the roll rate held (zero-order hold).
/// Returns the evaluation at the step's start (k1), used for outputs.
#[inline]
pub fn rk4_step(c: &Consts, s: &mut State, roll_rate: f64, dt: f64) -> Eval {
    let a = angles_of(s);
    rk4_step_with(c, s, roll_rate, dt, a)
}

/// [`rk4_step`] with the start state's [`Angles`] already computed.
#[inline]
pub fn rk4_step_with(c: &Consts, s: &mut State, roll_rate: f64, dt: f64, a: Angles) -> Eval {
    integrate::<false>(c, s, roll_rate, dt, a, [WindNow::STEADY; 3])
}

/// [`rk4_step_with`] in a real wind: `wind` at the stages' times t, t + dt/2 and t + dt
/// ([`super::turbulence::Gusts::stages`]).
#[inline]
pub fn rk4_step_in(
    c: &Consts,
    s: &mut State,
    roll_rate: f64,
    dt: f64,
    a: Angles,
    wind: [WindNow; 3],
) -> Eval {
    integrate::<true>(c, s, roll_rate, dt, a, wind)
}

#[inline]
fn integrate<const REAL: bool>(
    c: &Consts,
    s: &mut State,
    roll_rate: f64,
    dt: f64,
    a: Angles,
    wind: [WindNow; 3],
) -> Eval {
    // Roll has the constant derivative φ̇_b over the step, so the stages see φ0, φ0 + h
    // (twice) and φ0 + 2h with h = φ̇_b dt/2: their sines and cosines follow from two sin_cos
    // calls by the angle-addition formulas.
    let (s0, c0) = sin_cos(s[ix::ROLL]);
    let (sh, ch) = sin_cos(0.5 * dt * roll_rate);
    let (s1, c1) = (s0 * ch + c0 * sh, c0 * ch - s0 * sh);
    let (s2, c2) = (s1 * ch + c1 * sh, c1 * ch - s1 * sh);
    // Eq. 8's logarithm once per step: the stages' heights lie within centimetres of the
    // start's (ln_near; at u = 0 it returns ln h0 itself, so stage 1 is unchanged).
    let h0 = c.h_a + c.r * a.0 .1;
    let near = Some(Near {
        h: h0,
        ln_h: ln(h0),
        inv_h: 1.0 / h0,
    });
    let e1 = eval_with::<REAL>(c, s, roll_rate, (s0, c0), a, wind[0], near);
    let (th0, ph0) = (s[ix::THETA], s[ix::PHI]);
    rk4::step(s, dt, &e1.deriv, |stage, x| {
        let (sc, w) = match stage {
            Stage::Mid => ((s1, c1), wind[1]),
            Stage::End => ((s2, c2), wind[2]),
        };
        // Θ and Φ of a stage lie within dt·|rate| (< 10⁻³ rad) of the step start's: their
        // sines and cosines by angle addition from the start's, the increment's by a short
        // series (fastmath::sin_cos_small), one elementary function fewer on each stage's
        // critical path. The increment is exact for Θ (Sterbenz's lemma); for Φ crossing 0
        // it may round, by under 10⁻¹⁹ rad.
        let at = (
            add_angle(a.0, x[ix::THETA] - th0),
            add_angle(a.1, x[ix::PHI] - ph0),
        );
        eval_with::<REAL>(c, x, roll_rate, sc, at, w, near).deriv
    });
    e1
}

/// (sin, cos) of θ + d from (sin θ, cos θ) and a small d.
#[inline(always)]
fn add_angle((s, c): (f64, f64), d: f64) -> (f64, f64) {
    let (sd, cd) = super::fastmath::sin_cos_small(d);
    (s * cd + c * sd, c * cd - s * sd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::physics::wind_speed;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn kite_at_rest_feels_lift_and_tension() {
        let p = Params::default();
        let c = Consts::new(&p);
        let s: State = [70f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let e = eval(&c, &s, 0.0);
        // Lift pulls upwards (Θ̈ < 0); no sideways acceleration; tension ≈ radial force.
        assert!(e.deriv[ix::THETA_DOT] < 0.0);
        assert!(e.deriv[ix::PHI_DOT].abs() < 1e-12);
        let w = wind_speed(1.0 + 100.0 * s[0].cos(), 7.0, 40.0, 0.1);
        let q = 0.5 * 1.23 * 5.0 * w * w;
        let th = s[0];
        let expect = q * 0.9856 * th.cos()
            + q * 0.9856 * 0.2041f64.tan() * th.sin()
            + 0.4 * 1.23 * 0.4 / 8.0 * w * w * th.sin()
            + (0.097 * 1.23 - 2.7) * 9.81 * th.cos();
        assert!(
            (e.tension - expect).abs() < 1e-9,
            "{} vs {expect}",
            e.tension
        );
        assert!((e.tension - 68.739_975).abs() < 1e-5, "{}", e.tension);
    }
}
