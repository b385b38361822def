//! The Towing tab's lesson answer (step 7): the wind angles at which its polar pulls the
//! ship forward, its best row, and the live pull split along and across the course.

use crate::app::i18n::common::Common;
use crate::app::i18n::learn::L;
use crate::app::i18n::{kn, num};
use crate::app::tab::Facts;
use crate::sim::polar::{forward_angles, PolarRow};
use crate::sim::Direction;

/// "to port" or "to starboard" for a sideways pull `side_n` (positive to port).
fn side_word(side_n: f64) -> &'static str {
    if side_n >= 0.0 {
        L::ToPort.t()
    } else {
        L::ToStarboard.t()
    }
}

/// Step 7: the angles at which the polar pulls the ship forward, its best row, and the live
/// pull split along and across the course.
pub fn answer(polar: &[&PolarRow], progress: Option<f64>, f: &Facts) -> String {
    if let Some(p) = progress {
        return L::PolarRunning.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    if polar.is_empty() {
        return L::NoPolar.t().to_string();
    }
    let Some(tow) = f.main.and_then(|m| m.towing.as_ref()) else {
        return L::NotYet.t().to_string();
    };
    let range = |d: Direction| {
        let dir = Common::direction(d);
        let fwd = forward_angles(polar.iter().copied().filter(|r| r.direction == d));
        match (fwd.first(), fwd.last()) {
            (Some(lo), Some(hi)) => L::HelpsRange.fill(&[
                ("dir", &dir.t()),
                ("lo", &num(*lo, 0)),
                ("hi", &num(*hi, 0)),
            ]),
            _ => L::HelpsNever.fill(&[("dir", &dir.t())]),
        }
    };
    // The rows that flew, with their forward and sideways pull.
    let flown = || (polar.iter()).filter_map(|r| Some((r, r.forward_mean_n?, r.side_mean_n?)));
    let best = flown().max_by(|a, b| a.1.total_cmp(&b.1));
    let most_side = flown().max_by(|a, b| a.2.abs().total_cmp(&b.2.abs()));
    let (Some((best, best_fwd, _)), Some((most, most_fwd, most_side))) = (best, most_side) else {
        return L::NotYet.t().to_string();
    };
    let mut angles: Vec<f64> = polar.iter().map(|r| r.wind_angle_deg).collect();
    angles.dedup();
    let (first, last) = (angles[0], angles[angles.len() - 1]);
    let side = tow.side.mean_n;
    let heel = side * f.params.ship.attach_height_m;
    L::A7.fill(&[
        ("n", &angles.len()),
        ("first", &num(first, 0)),
        ("last", &num(last, 0)),
        ("down", &range(Direction::Down)),
        ("up", &range(Direction::Up)),
        ("best", &kn(best_fwd)),
        ("best_dir", &Common::direction(best.direction).t()),
        ("best_deg", &num(best.wind_angle_deg, 0)),
        ("most_side", &kn(most_side.abs())),
        ("most_side_dir", &side_word(most_side)),
        ("most_side_deg", &num(most.wind_angle_deg, 0)),
        ("most_side_fwd", &kn(most_fwd)),
        ("deg", &num(f.params.wind.angle_deg, 0)),
        ("fwd", &kn(tow.forward.mean_n)),
        ("side", &kn(side.abs())),
        ("side_dir", &side_word(side)),
        ("heel", &format!("{} kN·m", num(heel.abs() / 1e3, 2))),
    ])
}
