//! The kite seen from the ship: the line's pull at the attachment point A split along the
//! ship's axes, its phase averages, and where the figure is placed relative to the wind.
//!
//! The line runs straight from A to the kite along e_r = (sinΘ cosΦ, sinΘ sinΦ, cosΘ) in the
//! ship's frame (x along the course, y to port, z up; docs/MODEL.md, "Frames"), and pulls
//! the ship towards the kite with the tension T, so the force on the ship is T e_r:
//! forward T sinΘ cosΦ, sideways (to port) T sinΘ sinΦ, upward T cosΘ. The sideways pull
//! acting at A, a height h_A above the waterline, heels the ship by T sinΘ sinΦ · h_A about
//! the waterline: a lower bound on the heeling couple, whose other force, the water's
//! lateral resistance, acts below the waterline at a depth the model does not know.
//!
//! The same phase averaging as the traction's (Behrel et al. 2018) applies to each: the
//! record is cut at the same period boundaries, so every mean covers the same loops as
//! Table 4's numbers.

use super::fastmath;
use super::output::StepOutput;
use super::params::{OffsetReference, Params};
use super::phase::{PhaseAverager, PhaseStats};
use super::physics::WindProfile;
use serde::{Deserialize, Serialize};

/// Downwind azimuth of the apparent wind at the ship at height `h`, rad, measured from the
/// course, positive to port: the air moves at (w(h) cosδ − v_s, w(h) sinδ, 0) in the ship's
/// frame (eq. 7), so its azimuth is atan2(w(h) sinδ, w(h) cosδ − v_s). It depends on the
/// height whenever v_s sinδ ≠ 0, because w grows with height (eq. 8) and v_s does not.
pub fn apparent_downwind_azimuth(p: &Params, h: f64) -> f64 {
    let (ax, ay) = apparent_wind_at(p, h);
    fastmath::atan2(ay, ax)
}

/// The apparent wind at the ship at height `h` in the ship's frame, (along the course, to
/// port), m/s: the air moves at (w(h) cosδ − v_s, w(h) sinδ) (eq. 7 with eq. 8's w).
pub fn apparent_wind_at(p: &Params, h: f64) -> (f64, f64) {
    let w = true_wind_m_s(p, h);
    let (sd, cd) = fastmath::sin_cos(p.wind.angle_deg.to_radians());
    (w * cd - p.ship.speed_m_s, w * sd)
}

/// The true wind's speed at height `h` (eq. 8), m/s.
pub fn true_wind_m_s(p: &Params, h: f64) -> f64 {
    WindProfile::new(
        p.wind.speed_ref_m_s,
        p.wind.ref_height_m,
        p.wind.roughness_m,
    )
    .speed(h)
}

/// Height of the figure's centre above the sea, h_A + r cosΘ_c, m: where the placement's
/// reference (and the plan view's apparent wind) takes the wind.
pub fn figure_centre_height_m(p: &Params) -> f64 {
    // fastmath, not std: the same bits natively and on wasm32 (docs/MODEL.md).
    let (_, ct) = fastmath::sin_cos(p.path.centre_colatitude_deg.to_radians());
    p.ship.attach_height_m + p.cable.length_m * ct
}

/// The azimuth from which `path.offset_azimuth_deg` is measured, deg: 0 (the course) under
/// `course`; under `wind`, the apparent wind's downwind azimuth at the ship taken at the
/// height of the figure's centre, h_A + r cosΘ_c. At δ = 0 with v_s below the wind speed it
/// is exactly 0, so both references fly the same run bit for bit there.
pub fn reference_azimuth_deg(p: &Params) -> f64 {
    match p.path.offset_reference {
        OffsetReference::Course => 0.0,
        OffsetReference::Wind => {
            apparent_downwind_azimuth(p, figure_centre_height_m(p)).to_degrees()
        }
    }
}

/// Phase averagers of the forward, sideways and upward pull at the ship, of the
/// quasi-steady law's tension and of the law's two parts (the glide ratio and the pull of
/// a kite hanging still), fed at the traction's period boundaries.
#[derive(Clone, Debug)]
pub struct TowingAverager {
    forward: PhaseAverager,
    side: PhaseAverager,
    up: PhaseAverager,
    theory: PhaseAverager,
    glide: PhaseAverager,
    still: PhaseAverager,
    /// The line's drag as a kite drag coefficient ([`super::quasi_steady::QuasiSteady::line_cd`]), –.
    line_cd: f64,
}

crate::sim::checkpoint::saved!(TowingAverager {
    forward,
    side,
    up,
    theory,
    glide,
    still
});

impl TowingAverager {
    /// Averagers with `bins` phase bins each, for a run whose line adds `line_cd` to the
    /// kite's drag coefficient in the law ([`super::quasi_steady::QuasiSteady::line_cd`]).
    pub fn new(bins: usize, line_cd: f64) -> Self {
        // Each its own `new`, not clones of one: a clone's sample buffer has no spare
        // capacity, so the six would each grow (reallocate) through the first loop's steps.
        let a = || PhaseAverager::new(bins);
        Self {
            forward: a(),
            side: a(),
            up: a(),
            theory: a(),
            glide: a(),
            still: a(),
            line_cd,
        }
    }
    /// A period boundary at `t` (see [`PhaseAverager::boundary`]).
    #[inline]
    pub fn boundary(&mut self, t: f64, record: bool) {
        for a in self.all() {
            a.boundary(t, record);
        }
    }
    /// One step's sample.
    #[inline]
    pub fn push(&mut self, o: &StepOutput) {
        self.forward.push(o.forward_n);
        self.side.push(o.side_n);
        self.up.push(o.up_n);
        self.theory.push(o.theory_n);
        // The law's factor 1 + (C_L/C_D)², the line's drag folded into C_D as the law does:
        // the law's tension over it is the pull of the same kite hanging still.
        let g = o.cl / (o.cd + self.line_cd);
        self.glide.push(g);
        self.still.push(o.theory_n / (1.0 + g * g));
    }
    /// Forget all periods.
    pub fn reset(&mut self) {
        for a in self.all() {
            a.reset();
        }
    }
    fn all(&mut self) -> [&mut PhaseAverager; 6] {
        [
            &mut self.forward,
            &mut self.side,
            &mut self.up,
            &mut self.theory,
            &mut self.glide,
            &mut self.still,
        ]
    }
    /// The statistics so far (None before the first complete period).
    pub fn stats(&self) -> Option<TowingStats> {
        Some(TowingStats {
            forward: self.forward.stats()?,
            side: self.side.stats()?,
            up: self.up.stats()?,
            theory: self.theory.stats()?,
            glide: self.glide.stats()?,
            still: self.still.stats()?,
        })
    }
    /// The phase-averaged forward pull, N per bin (empty before a period).
    pub fn forward_curve(&self) -> Vec<f64> {
        self.forward.curve()
    }
    /// The phase-averaged quasi-steady tension, N per bin (empty before a period).
    pub fn theory_curve(&self) -> Vec<f64> {
        self.theory.curve()
    }
}

/// Phase-averaged statistics of the pull at the ship and of the quasi-steady law.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TowingStats {
    /// Forward pull T sinΘ cosΦ, N.
    pub forward: PhaseStats,
    /// Sideways pull to port T sinΘ sinΦ, N.
    pub side: PhaseStats,
    /// Upward pull T cosΘ, N.
    pub up: PhaseStats,
    /// Tension of the quasi-steady crosswind law ([`super::quasi_steady`]), N.
    pub theory: PhaseStats,
    /// The law's glide ratio C_L/(C_D + ΔC_D), – (its fields ending in `_n` hold the
    /// ratio): lesson 8 quotes it over whole loops, not at an instant.
    pub glide: PhaseStats,
    /// The law's tension of the same kite hanging still in the same wind, T / (1 + G²), N.
    pub still: PhaseStats,
}

/// The towing numbers of a run as `kiteloop run --format json` prints them (flattened into
/// [`super::report::RunReport`], beside `mean_traction_n`). All 0 when no loop completed.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TowingReport {
    /// The true wind's angle δ to the course, `wind.angle_deg`, deg.
    pub wind_angle_deg: f64,
    /// The ship's speed v_s, `ship.speed_m_s`, m/s.
    pub ship_speed_m_s: f64,
    /// Mean of the phase-averaged forward pull T sinΘ cosΦ (along the course), N.
    pub forward_mean_n: f64,
    /// Maximum of the phase-averaged forward pull, N.
    pub forward_max_n: f64,
    /// Minimum of the phase-averaged forward pull, N.
    pub forward_min_n: f64,
    /// Standard error of `forward_mean_n` from the per-loop means, N.
    pub forward_standard_error_n: f64,
    /// Mean of the phase-averaged sideways pull T sinΘ sinΦ (to port), N.
    pub side_mean_n: f64,
    pub side_max_n: f64,
    pub side_min_n: f64,
    /// Standard error of `side_mean_n` from the per-loop means, N.
    pub side_standard_error_n: f64,
    /// Mean of the phase-averaged upward pull T cosΘ, N.
    pub up_mean_n: f64,
    pub up_max_n: f64,
    pub up_min_n: f64,
    /// Mean heeling moment about the waterline, side × `ship.attach_height_m`, N·m
    /// (positive heels the ship to port): a lower bound on the heeling couple (the hull's
    /// lateral resistance acts below the waterline).
    pub heel_moment_mean_nm: f64,
    pub heel_moment_max_nm: f64,
    pub heel_moment_min_nm: f64,
    /// Mean thrust power forward × `ship.speed_m_s`, W: 0 at the paper's ship speed 0.
    pub thrust_power_mean_w: f64,
    /// Mean of the phase-averaged quasi-steady crosswind law (docs/MODEL.md), N.
    pub theory_mean_n: f64,
    /// The simulated mean traction over the law's mean, – (0 without a loop).
    pub traction_over_theory: f64,
    /// The law's glide ratio C_L/(C_D + ΔC_D) over the same loops: the mean, and the least
    /// and greatest of its phase average round the loop, –.
    pub glide_ratio_mean: f64,
    pub glide_ratio_min: f64,
    pub glide_ratio_max: f64,
    /// The law's pull of the same kite hanging still in the same wind, T_law / (1 + G²),
    /// mean, N: the law's mean over it is what crosswind flight multiplies.
    pub still_mean_n: f64,
}

impl TowingReport {
    /// The report of `stats` (None: no loop) for a run with parameters `p` and the
    /// simulated mean traction `mean_traction_n`.
    pub fn new(p: &Params, stats: Option<&TowingStats>, mean_traction_n: f64) -> Self {
        let facts = Self {
            wind_angle_deg: p.wind.angle_deg,
            ship_speed_m_s: p.ship.speed_m_s,
            ..Self::default()
        };
        let Some(s) = stats else {
            return facts;
        };
        let h = p.ship.attach_height_m;
        Self {
            forward_mean_n: s.forward.mean_n,
            forward_max_n: s.forward.max_n,
            forward_min_n: s.forward.min_n,
            forward_standard_error_n: s.forward.standard_error_n,
            side_mean_n: s.side.mean_n,
            side_max_n: s.side.max_n,
            side_min_n: s.side.min_n,
            side_standard_error_n: s.side.standard_error_n,
            up_mean_n: s.up.mean_n,
            up_max_n: s.up.max_n,
            up_min_n: s.up.min_n,
            heel_moment_mean_nm: s.side.mean_n * h,
            heel_moment_max_nm: s.side.max_n * h,
            heel_moment_min_nm: s.side.min_n * h,
            thrust_power_mean_w: s.forward.mean_n * p.ship.speed_m_s,
            theory_mean_n: s.theory.mean_n,
            traction_over_theory: mean_traction_n / s.theory.mean_n,
            glide_ratio_mean: s.glide.mean_n,
            glide_ratio_min: s.glide.min_n,
            glide_ratio_max: s.glide.max_n,
            still_mean_n: s.still.mean_n,
            ..facts
        }
    }

    /// The forward pull as [`PhaseStats`] (for the compare verdict), with the loop count and
    /// period of the traction's `traction`.
    pub fn forward_stats(&self, traction: &PhaseStats) -> PhaseStats {
        PhaseStats {
            mean_n: self.forward_mean_n,
            max_n: self.forward_max_n,
            min_n: self.forward_min_n,
            amplitude_n: self.forward_max_n - self.forward_min_n,
            amplitude_pct: (self.forward_max_n - self.forward_min_n) / self.forward_mean_n.abs()
                * 100.0,
            loop_mean_sd_n: self.forward_standard_error_n * (traction.cycles as f64).sqrt(),
            standard_error_n: self.forward_standard_error_n,
            ..traction.clone()
        }
    }

    /// Plain-text lines for `kiteloop run` (after the traction's).
    pub fn to_text(&self) -> String {
        let ship_speed_m_s = self.ship_speed_m_s;
        let kn = |x: f64| super::numbers::fixed(x / 1e3, 3);
        let mut t = format!(
            "  pull at the ship: forward {} kN (min {}, max {})  sideways to port {} kN  upward {} kN\n  heeling moment {} kN·m\n",
            kn(self.forward_mean_n),
            kn(self.forward_min_n),
            kn(self.forward_max_n),
            kn(self.side_mean_n),
            kn(self.up_mean_n),
            kn(self.heel_moment_mean_nm),
        );
        if ship_speed_m_s == 0.0 {
            t += "  thrust power 0 W (the ship does not move: ship.speed_m_s = 0)\n";
        } else {
            t += &format!(
                "  thrust power {:.3} kW at {ship_speed_m_s} m/s\n",
                self.thrust_power_mean_w / 1e3
            );
        }
        t += &format!(
            "  quasi-steady crosswind law: mean {} kN; simulated / law = {:.4}\n",
            kn(self.theory_mean_n),
            self.traction_over_theory
        );
        t += &format!(
            "  its glide ratio C_L/C_D {:.2} ({:.2} to {:.2} round the loop); a kite hanging still {:.1} N, {:.1} times less\n",
            self.glide_ratio_mean,
            self.glide_ratio_min,
            self.glide_ratio_max,
            self.still_mean_n,
            self.theory_mean_n / self.still_mean_n
        );
        t
    }
}

/// Per-step towing outputs from the tension, the unit vector e_r (Cartesian) and the
/// law's tension: `[forward, side, up]` = T e_r, N.
#[inline]
pub fn ship_force(tension: f64, e_r: glam::DVec3) -> [f64; 3] {
    (e_r * tension).to_array()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_reference_azimuth_is_the_apparent_wind_at_the_figure_centre() {
        let mut p = Params::default();
        // Full downwind on a ship slower than the wind: exactly 0 (bit-identical runs).
        assert_eq!(reference_azimuth_deg(&p).to_bits(), 0f64.to_bits());
        p.ship.speed_m_s = 3.0;
        assert_eq!(reference_azimuth_deg(&p).to_bits(), 0f64.to_bits());
        // Faster than the wind at the centre (6.85 m/s at 35.2 m): the air comes from ahead.
        p.ship.speed_m_s = 8.0;
        assert!((reference_azimuth_deg(&p) - 180.0).abs() < 1e-12);
        // A beam wind on a moving ship: atan2(w, −v_s), and higher up (more wind) it turns
        // less far forward.
        p.wind.angle_deg = 90.0;
        p.ship.speed_m_s = 3.0;
        let w = WindProfile::new(7.0, 40.0, 0.1).speed(1.0 + 100.0 * 70f64.to_radians().cos());
        let want = w.atan2(-3.0).to_degrees();
        assert!((reference_azimuth_deg(&p) - want).abs() < 1e-9, "{want}");
        let low = apparent_downwind_azimuth(&p, 10.0);
        let high = apparent_downwind_azimuth(&p, 80.0);
        assert!(low > high && high > std::f64::consts::FRAC_PI_2);
        p.path.offset_reference = OffsetReference::Course;
        assert_eq!(reference_azimuth_deg(&p), 0.0);
    }

    #[test]
    fn the_law_splits_into_the_glide_factor_and_the_pull_of_a_kite_hanging_still() {
        // C_L/(C_D + ΔC_D) = 0.8 / (0.19 + 0.01) = 4, so 1 + G² = 17: a law's 1700 N is
        // 100 N hanging still.
        let mut a = TowingAverager::new(4, 0.01);
        let o = StepOutput {
            cl: 0.8,
            cd: 0.19,
            theory_n: 1700.0,
            ..StepOutput::default()
        };
        for t in 0..3 {
            a.boundary(t as f64, true);
            for _ in 0..8 {
                a.push(&o);
            }
        }
        let s = a.stats().expect("two loops");
        assert_eq!(s.glide.cycles, 2);
        assert!((s.glide.mean_n - 4.0).abs() < 1e-12, "{:?}", s.glide);
        assert!((s.still.mean_n - 100.0).abs() < 1e-9, "{:?}", s.still);
    }

    #[test]
    fn the_pull_is_the_tension_along_the_line() {
        let e_r = glam::DVec3::new(0.3, -0.4, (1.0f64 - 0.25).sqrt());
        let [f, s, u] = ship_force(1000.0, e_r);
        assert_eq!((f, s), (300.0, -400.0));
        assert!(((f * f + s * s + u * u).sqrt() - 1000.0).abs() < 1e-9);
    }
}
