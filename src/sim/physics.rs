//! Pure physics functions of the 3-DOF kite on the flight sphere (paper §II-2, eqs. 2–11).
//!
//! Local vectors are `DVec3` with components in the order (r, Φ, Θ-up) of the triad
//! `e_r`, `e_Φ`, `e_Θ` (`e_Θ` points to decreasing colatitude, `e_r × e_Φ = e_Θ`).
//! Cartesian vectors use x along the ship's course, y to port, z up.

use super::fastmath;
use glam::DVec3;
use std::f64::consts::PI;

/// Wrap an angle into (−π, π].
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    // rem_euclid by 2π, with the one-period cases by a subtraction (exact there, as fmod
    // is: the same bits without the fmod call).
    const TAU: f64 = 2.0 * PI;
    let x = a + PI;
    let r = if (TAU..2.0 * TAU).contains(&x) {
        x - TAU
    } else if (-TAU..0.0).contains(&x) {
        x + TAU
    } else {
        x.rem_euclid(TAU)
    };
    let w = r - PI;
    if w <= -PI {
        w + TAU
    } else {
        w
    }
}

/// Logarithmic wind profile (eq. 8) with its constants folded once.
#[derive(Clone, Copy, Debug)]
pub struct WindProfile {
    w0_per_ln: f64,
    ln_hr: f64,
    hr: f64,
}

impl WindProfile {
    /// Profile through w0 at h0 with roughness length hr.
    pub fn new(w0: f64, h0: f64, hr: f64) -> Self {
        Self {
            w0_per_ln: w0 / fastmath::ln(h0 / hr),
            ln_hr: fastmath::ln(hr),
            hr,
        }
    }
    /// w(h) = w0 ln(h/h_r) / ln(h0/h_r), m/s; held at 0 below the roughness length, where
    /// the formula would turn negative.
    #[inline]
    pub fn speed(&self, h: f64) -> f64 {
        self.speed_ln(h, fastmath::ln(h))
    }
    /// [`Self::speed`] at height `h` whose logarithm `ln_h` the caller has (RK4's stages
    /// take it from the step start's: [`ln_near`]).
    #[inline]
    pub fn speed_ln(&self, h: f64, ln_h: f64) -> f64 {
        if h <= self.hr {
            0.0
        } else {
            self.w0_per_ln * (ln_h - self.ln_hr)
        }
    }
}

/// ln h from ln h0 and 1/h0 for h near h0: ln h0 + ln(1 + u), u = (h − h0)/h0, by the
/// series to u⁶ for |u| ≤ 2⁻⁹ (the first term left out, u⁷/7, is below 2·10⁻²⁰), by
/// [`fastmath::ln`] beyond. Eq. 8's logarithm once per step instead of once per RK4 stage.
#[inline(always)]
pub fn ln_near(h: f64, h0: f64, ln_h0: f64, inv_h0: f64) -> f64 {
    let u = (h - h0) * inv_h0;
    if u.abs() > 0.001953125 {
        return fastmath::ln(h);
    }
    let u2 = u * u;
    let series = (u - 0.5 * u2) + u * u2 * ((1.0 / 3.0 - 0.25 * u) + u2 * (0.2 - u * (1.0 / 6.0)));
    ln_h0 + series
}

/// Logarithmic wind profile w(h) = w0 ln(h/h_r) / ln(h0/h_r) (eq. 8), m/s.
pub fn wind_speed(h: f64, w0: f64, h0: f64, hr: f64) -> f64 {
    WindProfile::new(w0, h0, hr).speed(h)
}

/// The local triad at (Θ, Φ) as Cartesian unit vectors `[e_r, e_Φ, e_Θ]`.
pub fn local_triad(theta: f64, phi: f64) -> [DVec3; 3] {
    triad_from(fastmath::sin_cos(theta), fastmath::sin_cos(phi))
}

/// The local triad from (sin Θ, cos Θ) and (sin Φ, cos Φ).
#[inline]
pub fn triad_from((st, ct): (f64, f64), (sp, cp): (f64, f64)) -> [DVec3; 3] {
    [
        DVec3::new(st * cp, st * sp, ct),
        DVec3::new(-sp, cp, 0.0),
        DVec3::new(-ct * cp, -ct * sp, st),
    ]
}

/// Convert a local (r, Φ, Θ) vector to Cartesian with the triad `[e_r, e_Φ, e_Θ]`.
#[inline]
pub fn to_cartesian(v: DVec3, [er, ep, et]: &[DVec3; 3]) -> DVec3 {
    *er * v.x + *ep * v.y + *et * v.z
}

/// Kite position p = r e_r + h_A e_z (Cartesian, m).
pub fn kite_position(r: f64, h_a: f64, theta: f64, phi: f64) -> DVec3 {
    let (st, ct) = fastmath::sin_cos(theta);
    let (sp, cp) = fastmath::sin_cos(phi);
    DVec3::new(r * st * cp, r * st * sp, r * ct + h_a)
}

/// True wind seen from the ship, in the local triad (eq. 7): wind speed `w` at angle δ
/// (`sin_delta`, `cos_delta`) to the course, ship speed `v_s`.
#[inline]
pub fn true_wind_local(
    w: f64,
    sin_delta: f64,
    cos_delta: f64,
    v_s: f64,
    (st, ct): (f64, f64),
    (sp, cp): (f64, f64),
) -> DVec3 {
    let wx = w * cos_delta - v_s;
    let wy = w * sin_delta;
    let wc = wx * cp + wy * sp;
    DVec3::new(st * wc, -wx * sp + wy * cp, -ct * wc)
}

/// Kite velocity on the sphere in the local triad: (0, r sinΘ Φ̇, −r Θ̇).
#[inline]
pub fn kite_velocity_local(r: f64, sin_theta: f64, theta_dot: f64, phi_dot: f64) -> DVec3 {
    DVec3::new(0.0, r * sin_theta * phi_dot, -r * theta_dot)
}

/// Transverse (right-wing) axis e_t of the aerodynamic frame for roll φ_b (Houska & Diehl's
/// construction): `e_t ⟂ w_a`, `e_t · e_r = sin φ_b`. Takes `(sin φ_b, cos φ_b)`.
/// The argument of η's arcsine is clamped to [−1, 1] (the paper does not bound roll).
#[inline]
pub fn transverse_axis(wa: DVec3, (sr, cr): (f64, f64)) -> DVec3 {
    let inv_nt = 1.0 / fastmath::max((wa.y * wa.y + wa.z * wa.z).sqrt(), 1e-12);
    let (ex, ez) = (wa.y * inv_nt, wa.z * inv_nt);
    let sin_eta = (wa.x * sr * inv_nt / cr).clamp(-1.0, 1.0);
    let cos_eta = (1.0 - sin_eta * sin_eta).sqrt();
    DVec3::new(
        sr,
        -cr * (sin_eta * ex + cos_eta * ez),
        cr * (cos_eta * ex - sin_eta * ez),
    )
}

/// The yaw-rate term s·|ψ̇_b| of eq. 5. As printed, s = sqrt(A_b / |w_a|) (`dimensionless`
/// false); the dimensionally clean alternative is s = sqrt(A_b) / |w_a| (`dimensionless` true).
#[inline]
pub fn reduced_yaw_rate(dimensionless: bool, area: f64, wa_norm: f64, yaw_rate: f64) -> f64 {
    let w = fastmath::max(wa_norm, 1e-9);
    let s = if dimensionless {
        area.sqrt() / w
    } else {
        (area / w).sqrt()
    };
    s * yaw_rate.abs()
}

/// Lift and drag coefficients (eq. 5) for the yaw-rate term `x` = s·|ψ̇_b|:
/// C_L = C_L0 + k_l x, GLA = GLA_0 + k_GLA x, C_D = C_L tan(GLA). Returns (C_L, C_D).
/// With x = 0 these are the Houska–Diehl constants.
#[inline]
pub fn coefficients(cl0: f64, gla0: f64, k_l: f64, k_gla: f64, x: f64) -> (f64, f64) {
    let cl = cl0 + k_l * x;
    (cl, cl * fastmath::tan(gla0 + k_gla * x))
}

/// Aerodynamic force on the kite (eq. 4): ½ρA|w_a| [C_L (w_a × e_t) + C_D w_a], N, local.
/// `half_rho_area` = ½ρA_b, `wa_norm` = |w_a|. Returns (lift, drag).
#[inline]
pub fn aero_force(
    half_rho_area: f64,
    wa: DVec3,
    wa_norm: f64,
    et: DVec3,
    cl: f64,
    cd: f64,
) -> (DVec3, DVec3) {
    let q = half_rho_area * wa_norm;
    (wa.cross(et) * (q * cl), wa * (q * cd))
}

/// Line drag (eq. 3): (C_Dc ρ A_c / 8) |w_a| w_a, N, local. `k` = C_Dc ρ A_c / 8,
/// `wa_norm` = |w_a|.
/// With `radial = false` the radial component is dropped (ACADO's reading).
#[inline]
pub fn line_drag(k: f64, wa: DVec3, wa_norm: f64, radial: bool) -> DVec3 {
    let f = wa * (k * wa_norm);
    if radial {
        f
    } else {
        DVec3::new(0.0, f.y, f.z)
    }
}

/// Gravity with buoyancy (eq. 2): (Vρ − m_g) g e_z in the local triad,
/// e_z = (cosΘ, 0, sinΘ). N.
#[inline]
pub fn gravity_local(volume: f64, rho: f64, m_g: f64, g: f64, (st, ct): (f64, f64)) -> DVec3 {
    let f = (volume * rho - m_g) * g;
    DVec3::new(f * ct, 0.0, f * st)
}

/// Heading χ_a of the kite facing its apparent wind, measured from e_Θ towards e_Φ, rad.
#[inline]
pub fn apparent_wind_heading(wa: DVec3) -> f64 {
    fastmath::atan2(-wa.y, -wa.z)
}

/// Yaw acceleration ψ̈ (eqs. 9–11) = ½ρ|w_a|²A b [c_β β − c_β̇ ψ̇ b/(2|w_a|)] / I_zz, rad/s².
/// `k` = ½ρ A_b b / I_zz, `beta` the drift angle.
#[inline]
pub fn yaw_acceleration(
    k: f64,
    wa_norm: f64,
    c_beta: f64,
    c_beta_dot: f64,
    span: f64,
    beta: f64,
    yaw_rate: f64,
) -> f64 {
    k * wa_norm * (wa_norm * c_beta * beta - c_beta_dot * yaw_rate * span * 0.5)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;
    const EPS: f64 = 1e-12;

    #[test]
    fn wrap_angle_range() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < EPS);
        assert!((wrap_angle(-PI) - PI).abs() < EPS);
        assert!((wrap_angle(0.5) - 0.5).abs() < EPS);
        assert!((wrap_angle(-7.0) - (-7.0 + 2.0 * PI)).abs() < EPS);
    }

    #[test]
    fn wrap_angle_matches_rem_euclid_bit_for_bit() {
        let reference = |a: f64| {
            let w = (a + PI).rem_euclid(2.0 * PI) - PI;
            if w <= -PI {
                w + 2.0 * PI
            } else {
                w
            }
        };
        for i in 0..=200_000 {
            let a = -20.0 + 40.0 * i as f64 / 200_000.0;
            for a in [
                a,
                3.0 * PI,
                -PI,
                PI,
                -3.0 * PI,
                5.0 * PI,
                PI.next_up(),
                (-PI).next_down(),
            ] {
                let r = if a > -PI && a <= PI { a } else { reference(a) };
                assert_eq!(wrap_angle(a).to_bits(), r.to_bits(), "{a}");
            }
        }
    }

    #[test]
    fn wind_profile_pinned() {
        // At h0 the profile returns w0; at 35.2 m (Θ=70°, r=100, h_A=1): pinned value.
        assert!((wind_speed(40.0, 7.0, 40.0, 0.1) - 7.0).abs() < EPS);
        let w = wind_speed(35.202_014_332_566_87, 7.0, 40.0, 0.1);
        assert!((w - 6.850_715_459).abs() < 1e-8, "{w}");
        assert_eq!(wind_speed(0.05, 7.0, 40.0, 0.1), 0.0);
    }

    #[test]
    fn ln_near_within_two_ulp_of_ln() {
        // Heights of the paper's figure (20–60 m) and RK4-stage steps of up to ±2⁻⁹ of them,
        // then beyond the series' range (the fallback).
        for i in 0..=400 {
            let h0 = 20.0 + 0.1 * i as f64;
            let (l0, inv) = (fastmath::ln(h0), 1.0 / h0);
            for j in -500..=500 {
                let h = h0 * (1.0 + 0.0039 * j as f64 / 1000.0);
                let (a, b) = (ln_near(h, h0, l0, inv), h.ln());
                let ulps = (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs();
                assert!(ulps <= 2, "ln {h} from {h0}: {a} vs {b}");
            }
            assert_eq!(ln_near(h0, h0, l0, inv), l0);
        }
    }

    #[test]
    fn triad_is_orthonormal_and_right_handed() {
        for &(t, p) in &[(0.3, -1.0), (1.2, 0.4), (1.5, 2.0)] {
            let [er, ep, et] = local_triad(t, p);
            for v in [er, ep, et] {
                assert!((v.length() - 1.0).abs() < EPS);
            }
            assert!(er.dot(ep).abs() < EPS && er.dot(et).abs() < EPS && ep.dot(et).abs() < EPS);
            assert!((er.cross(ep) - et).length() < EPS);
        }
    }

    #[test]
    fn apparent_wind_pinned() {
        // Downwind kite at rest at Θ = 70°, Φ = 0: w_r = w (sinΘ, 0, −cosΘ).
        let t = 70f64.to_radians();
        let wr = true_wind_local(7.0, 0.0, 1.0, 0.0, t.sin_cos(), (0.0, 1.0));
        assert!((wr - DVec3::new(7.0 * t.sin(), 0.0, -7.0 * t.cos())).length() < EPS);
        // Ship at 2 m/s, kite moving: w_a = w_r − v_k.
        let wr = true_wind_local(7.0, 0.0, 1.0, 2.0, t.sin_cos(), (0.0, 1.0));
        let vk = kite_velocity_local(100.0, t.sin(), -0.1, 0.2);
        let wa = wr - vk;
        assert!((wa.x - 5.0 * t.sin()).abs() < EPS);
        assert!((wa.y + 100.0 * t.sin() * 0.2).abs() < EPS);
        assert!((wa.z - (-5.0 * t.cos() - 10.0)).abs() < EPS);
        // The true wind's norm equals |w cosδ − v_s, w sinδ| at any position.
        let wr = true_wind_local(7.0, 0.5f64.sin(), 0.5f64.cos(), 1.0, (0.9, 0.3), (0.2, 0.7));
        let expect = ((7.0 * 0.5f64.cos() - 1.0).powi(2) + (7.0 * 0.5f64.sin()).powi(2)).sqrt();
        let (st, ct) = (0.9f64, 0.3f64);
        let wc = (7.0 * 0.5f64.cos() - 1.0) * 0.7 + 7.0 * 0.5f64.sin() * 0.2;
        assert!((wr.x - st * wc).abs() < EPS && (wr.z + ct * wc).abs() < EPS);
        assert!(wr.length() <= expect + 1e-9);
    }

    #[test]
    fn transverse_axis_is_perpendicular_to_apparent_wind() {
        let wa = DVec3::new(6.0, -18.0, 4.0);
        for roll in [-0.3f64, 0.0, 0.2, 0.5] {
            let et = transverse_axis(wa, roll.sin_cos());
            assert!(et.dot(wa).abs() < 1e-10, "roll {roll}");
            assert!((et.length() - 1.0).abs() < 1e-12);
            assert!((et.x - roll.sin()).abs() < EPS);
        }
    }

    #[test]
    fn lift_direction_at_zero_roll() {
        // Kite at rest in a downwind: lift points outwards and upwards, (cosΘ, 0, sinΘ)·|w|².
        let t = 70f64.to_radians();
        let wa = DVec3::new(7.0 * t.sin(), 0.0, -7.0 * t.cos());
        let et = transverse_axis(wa, (0.0, 1.0));
        assert!((et - DVec3::Y).length() < EPS);
        let (lift, drag) = aero_force(0.5 * 1.23 * 5.0, wa, wa.length(), et, 1.0, 0.2);
        let q = 0.5 * 1.23 * 5.0 * 49.0;
        assert!((lift - DVec3::new(t.cos(), 0.0, t.sin()) * q).length() < 1e-9);
        assert!((drag - wa.normalize() * q * 0.2).length() < 1e-9);
        assert!(lift.dot(wa).abs() < 1e-9);
    }

    #[test]
    fn positive_roll_turns_lift_towards_negative_azimuth() {
        // Flying upwards (w_a along −e_Θ plus a radial wind): φ_b > 0 pushes towards −Φ,
        // which is why the controller's sign σ is −1.
        let wa = DVec3::new(6.0, 0.0, -20.0);
        let et = transverse_axis(wa, 0.2f64.sin_cos());
        let (lift, _) = aero_force(1.0, wa, wa.length(), et, 1.0, 0.0);
        let expect = -(0.2f64.sin()) * (400.0 + 36.0) / 20.0 * wa.length();
        assert!((lift.y - expect).abs() < 1e-9, "{} vs {expect}", lift.y);
    }

    #[test]
    fn gravity_buoyancy_pinned() {
        // (Vρ − m_g) g with m_g = 2.45 + 0.25 = 2.7 kg: −25.3164... N along e_z.
        let f = gravity_local(0.097, 1.23, 2.7, 9.81, (1.0, 0.0));
        assert!((f.z - (0.097 * 1.23 - 2.7) * 9.81).abs() < EPS);
        assert!((f.z + 25.316_568_9).abs() < 1e-6);
        assert_eq!(f.x, 0.0);
        let t = 70f64.to_radians();
        let f = gravity_local(0.097, 1.23, 2.7, 9.81, t.sin_cos());
        assert!((f.length() - 25.316_568_9).abs() < 1e-6);
        assert!(f.x < 0.0 && f.z < 0.0);
    }

    #[test]
    fn line_drag_pinned() {
        // k = 0.4 · 1.23 · 0.4 / 8 = 0.0246; |w_a| = 5 → |F| = 0.0246 · 25 = 0.615 N.
        let k = 0.4 * 1.23 * (0.004 * 100.0) / 8.0;
        let wa = DVec3::new(3.0, 0.0, 4.0);
        let f = line_drag(k, wa, 5.0, true);
        assert!((f.length() - 0.615).abs() < 1e-12);
        let f = line_drag(k, wa, 5.0, false);
        assert_eq!(f.x, 0.0);
        assert!((f.z - 0.0246 * 5.0 * 4.0).abs() < 1e-12);
    }

    #[test]
    fn coefficients_vs_yaw_rate() {
        let (cl, cd) = coefficients(0.9856, 0.2041, -0.3718, 0.0422, 0.0);
        assert!((cl - 0.9856).abs() < EPS && (cd - 0.9856 * 0.2041f64.tan()).abs() < EPS);
        // |ψ̇| = 1 rad/s at |w_a| = 20 m/s, A = 5 m²: s = sqrt(5/20) = 0.5 as printed.
        let x = reduced_yaw_rate(false, 5.0, 20.0, -1.0);
        assert!((x - 0.5).abs() < EPS);
        let (cl, cd) = coefficients(0.9856, 0.2041, -0.3718, 0.0422, x);
        assert!((cl - 0.7997).abs() < 1e-12);
        assert!((cd - 0.7997 * 0.2252f64.tan()).abs() < 1e-12);
        // The dimensionless reading: s = sqrt(5)/20 = 0.1118.
        let x = reduced_yaw_rate(true, 5.0, 20.0, 1.0);
        assert!((x - 5f64.sqrt() / 20.0).abs() < EPS);
    }

    #[test]
    fn yaw_moment_sign_and_value() {
        let k = 0.5 * 1.23 * 5.0 * 3.0 / 2.175;
        // Positive drift angle turns the heading towards the apparent wind (positive ψ̈).
        let a = yaw_acceleration(k, 20.0, 0.26, 0.014, 3.0, 0.1, 0.0);
        assert!((a - k * 400.0 * 0.026).abs() < 1e-12);
        assert!(a > 0.0);
        // Yaw rate is damped.
        let d = yaw_acceleration(k, 20.0, 0.26, 0.014, 3.0, 0.0, 1.0);
        assert!((d + k * 20.0 * 0.014 * 1.5).abs() < 1e-12);
        assert!(d < 0.0);
    }

    #[test]
    fn heading_of_upward_flight_is_zero() {
        // Flying up along e_Θ: apparent wind along −e_Θ → heading 0; flying to +Φ → +90°.
        assert!(apparent_wind_heading(DVec3::new(5.0, 0.0, -20.0)).abs() < EPS);
        let h = apparent_wind_heading(DVec3::new(5.0, -20.0, 0.0));
        assert!((h - PI / 2.0).abs() < EPS);
    }
}
