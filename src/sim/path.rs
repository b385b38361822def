//! Lemniscate target path (paper eq. 15).

use super::params::{Direction, PathParams};
use super::physics::kite_position;
use glam::DVec3;
use std::f64::consts::PI;

/// Height normalisation of eq. 15 (≈ 1/√8), as printed in the paper.
pub const HEIGHT_NORM: f64 = 0.3534;

/// Angles (Θ_i, Φ_i) in rad of target point `i` of `nb` (eq. 15):
/// Φ_i = Φ_off + (R1/2) cos t / (1 + sin² t), Θ_i = Θ_c + (R2/2) sin t cos t / (0.3534 (1 + sin² t)),
/// t = 2π i / NB. The paper prints Θ_i without Θ_c and Φ_i without the offset; both are
/// needed to place the figure (see docs/MODEL.md).
pub fn target_angles(p: &PathParams, i: usize, nb: usize) -> (f64, f64) {
    let t = 2.0 * PI * i as f64 / nb as f64;
    // fastmath, not std: the same bits natively and on wasm32 (docs/MODEL.md, Determinism).
    let (s, c) = super::fastmath::sin_cos(t);
    let den = 1.0 + s * s;
    let phi = p.offset_azimuth_deg.to_radians() + 0.5 * p.width_deg.to_radians() * c / den;
    let theta = p.centre_colatitude_deg.to_radians()
        + 0.5 * p.height_deg.to_radians() * s * c / (HEIGHT_NORM * den);
    (theta, phi)
}

/// The target points and the derived phase origin.
#[derive(Clone, Debug)]
pub struct TargetPath {
    /// Cartesian target points P_i on the flight sphere, m.
    pub points: Vec<DVec3>,
    /// Colatitude and azimuth of each point, rad.
    pub angles: Vec<(f64, f64)>,
    /// +1 (down-loop) or −1 (up-loop).
    pub step: i64,
    /// Index of phase 0: the centre crossing where the kite heads towards the offset side
    /// (towards +Φ for a centred figure). A period starts when the path point nearest the
    /// kite passes it.
    pub phase_origin: usize,
    /// Centroid of the points, m: with [`Self::radius`] a sphere holding every point.
    pub centre: DVec3,
    /// Largest distance of a point from [`Self::centre`], m.
    pub radius: f64,
}

impl TargetPath {
    /// Build the NB target points for line length `r` and attachment height `h_a`.
    pub fn new(p: &PathParams, r: f64, h_a: f64) -> Self {
        let nb = p.points as usize;
        let angles: Vec<(f64, f64)> = (0..nb).map(|i| target_angles(p, i, nb)).collect();
        let points: Vec<DVec3> = angles
            .iter()
            .map(|&(t, ph)| kite_position(r, h_a, t, ph))
            .collect();
        let step = p.direction.index_step();
        // Centre crossings are at t = π/2 (heading −Φ when i increases) and t = 3π/2
        // (heading +Φ when i increases). Pick the one heading towards the offset side.
        let towards_plus = p.offset_azimuth_deg >= 0.0;
        let at_3q = (p.direction == Direction::Down) == towards_plus;
        let phase_origin = if at_3q { (3 * nb) / 4 } else { nb / 4 } % nb.max(1);
        let centre = points.iter().copied().sum::<DVec3>() / nb.max(1) as f64;
        let radius = points
            .iter()
            .map(|q| q.distance(centre))
            .fold(0.0, f64::max);
        Self {
            points,
            angles,
            step,
            phase_origin,
            centre,
            radius,
        }
    }

    /// True when point `i` lies in one of the figure's two turns: within 45° of the lobe
    /// ends t = 0 and t = π of eq. 15 (|cos t| > 1/√2), so the straights are the quarter
    /// of the parameter either side of each centre crossing. Seen from the phase origin
    /// (a crossing), a turn starts ⅛ of the path on and ends ⅜ on, then again at ⅝ and ⅞
    /// (what [`super::loop_clock`] times).
    pub fn is_turn(&self, i: usize) -> bool {
        let t = 2.0 * PI * i as f64 / self.len().max(1) as f64;
        t.cos().abs() > std::f64::consts::FRAC_1_SQRT_2
    }

    /// Number of points NB.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when the path has no point (never for a validated `Params`).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The index after `i` in the flight direction. The controller asks it once or twice per
    /// step (eq. 14's validation): the wrap by a comparison, not by `rem_euclid`, whose
    /// 64-bit integer division cost more than the rest of the step's index work.
    #[inline]
    pub fn next(&self, i: usize) -> usize {
        let (j, n) = (i as i64 + self.step, self.len() as i64);
        if (0..n).contains(&j) {
            j as usize
        } else {
            j.rem_euclid(n) as usize
        }
    }

    /// Index `k` points behind `i` (against the flight direction).
    #[inline]
    pub fn behind(&self, i: usize, k: usize) -> usize {
        (i as i64 - self.step * k as i64).rem_euclid(self.len() as i64) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn lemniscate_extent_matches_r1_r2() {
        let p = PathParams::default();
        let path = TargetPath::new(&p, 100.0, 1.0);
        let (mut tmin, mut tmax, mut pmin, mut pmax) = (9.0f64, -9.0f64, 9.0f64, -9.0f64);
        for &(t, ph) in &path.angles {
            tmin = tmin.min(t);
            tmax = tmax.max(t);
            pmin = pmin.min(ph);
            pmax = pmax.max(ph);
        }
        // Full width R1 = 40°, height ≈ R2 = 15° (0.3534 ≈ 1/√8 normalises it).
        assert!(((pmax - pmin).to_degrees() - 40.0).abs() < 1e-9);
        let h = (tmax - tmin).to_degrees();
        assert!((h - 15.0 * 0.353_553 / 0.3534).abs() < 0.01, "{h}");
        assert!((0.5 * (tmax + tmin)).to_degrees() - 70.0 < 1e-9);
    }

    #[test]
    fn turns_are_the_lobe_ends_and_start_an_eighth_past_the_origin() {
        let p = PathParams::default();
        let path = TargetPath::new(&p, 200.0, 0.0);
        let nb = path.len();
        assert!(path.is_turn(0) && path.is_turn(nb / 2), "the lobe ends");
        assert!(
            !path.is_turn(nb / 4) && !path.is_turn(3 * nb / 4),
            "the crossings"
        );
        let turns = (0..nb).filter(|&i| path.is_turn(i)).count();
        assert!(
            (turns as f64 / nb as f64 - 0.5).abs() < 0.01,
            "{turns} of {nb}"
        );
        // From the origin, in flight order: ⅛ of the path straight, then a turn.
        let at = |k: usize| {
            let i = path.phase_origin as i64 + path.step * (k * nb / 8) as i64;
            i.rem_euclid(nb as i64) as usize
        };
        assert!(!path.is_turn(at(0)), "the origin is a crossing");
        assert!(
            path.is_turn(at(2)) && path.is_turn(at(6)),
            "a quarter on: lobe ends"
        );
        assert!(!path.is_turn(at(4)), "half way is the other crossing");
    }

    #[test]
    fn down_loop_climbs_at_phase_origin() {
        let p = PathParams::default();
        let path = TargetPath::new(&p, 100.0, 1.0);
        let i = path.phase_origin;
        let (t0, p0) = path.angles[i];
        let (t1, p1) = path.angles[path.next(i)];
        assert!(
            t1 < t0,
            "down-loop: colatitude decreases (climbs) at the centre crossing"
        );
        assert!(p1 > p0, "heads towards +Φ");
        assert!((p0).abs() < 1e-9 && (t0 - 70f64.to_radians()).abs() < 1e-9);
        let up = TargetPath::new(
            &PathParams {
                direction: Direction::Up,
                ..p
            },
            100.0,
            1.0,
        );
        let i = up.phase_origin;
        let (t0, p0) = up.angles[i];
        let (t1, p1) = up.angles[up.next(i)];
        assert!(
            t1 > t0 && p1 > p0,
            "up-loop descends at the centre crossing, towards +Φ"
        );
    }
}
