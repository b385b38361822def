//! The Towing tab's lessons: the wind angles at which its polar pulls the ship forward
//! (step 7), what the kite saves a real ship in fuel (step 10) and why it helps less on a
//! fast ship (step 11), each answered from the tab's own numbers.

use crate::app::engine::live::Speed;
use crate::app::formats::class_log::LogRow;
use crate::app::i18n::common::Common;
use crate::app::i18n::learn::L;
use crate::app::i18n::{kn, num};
use crate::app::tab::Facts;
use crate::sim::polar::{forward_angles, PolarRow};
use crate::sim::ship::{savings, Preset, KNOT_M_S};
use crate::sim::towing::{apparent_wind_at, figure_centre_height_m, true_wind_m_s};
use crate::sim::{Direction, Params};

/// Loops a fuel answer averages before it is given: one loop's mean still moves with the
/// loop the run started in.
const FUEL_LOOPS: usize = 2;

/// The fuel step: the 160 m² kite on *Beluga SkySails* at its service speed, in its preset's
/// Beaufort 5 wind from astern (docs/STUDIES.md quotes the same run), averaging after the
/// matrix's quick discard (40 λ s, [`crate::sim::matrix::quick_run`]) rather than the
/// preset's full 200 λ s, so that a class sees its first mean within half a minute at ×10.
pub fn fuel_params() -> Params {
    let mut p = Preset::Beluga.params();
    p.sim.discard_s = crate::sim::matrix::quick_run(&p, p.ship.speed_m_s).1;
    p
}

/// The fuel step flies at ×10: a kite √32 times the paper's loops √32 times slower.
pub const FUEL_SPEED: Speed = Speed::X10;

/// The fast-ship step: the paper's kite on a ship at 5 m/s (the speed of docs/STUDIES.md's
/// moving polar), the live run with the wind on the beam, where it flies (from astern the
/// ship would leave it about 2 m/s).
pub fn fast_params() -> Params {
    let mut p = Params::default();
    p.ship.speed_m_s = 5.0;
    p.wind.angle_deg = 90.0;
    p
}

/// "to port" or "to starboard" for a sideways pull `side_n` (positive to port).
fn side_word(side_n: f64) -> &'static str {
    if side_n >= 0.0 {
        L::ToPort.t()
    } else {
        L::ToStarboard.t()
    }
}

/// The wind angles from which direction `d`'s rows of `polar` pull the ship forward.
fn helps(polar: &[&PolarRow], d: Direction) -> String {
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
        ("down", &helps(polar, Direction::Down)),
        ("up", &helps(polar, Direction::Up)),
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

/// Step 10: the live run's forward pull over whole loops and what it saves the ship.
pub fn answer_fuel(f: &Facts) -> Option<String> {
    let main = f.main?;
    let fwd = main.towing.as_ref()?.forward.mean_n;
    if main.cycles() < FUEL_LOOPS {
        return None;
    }
    let s = &f.params.ship;
    let x = savings(s, fwd);
    let kw = |w: f64| format!("{} kW", num(w / 1e3, 0));
    let template = if fwd > 0.0 { L::A10 } else { L::A10Back };
    Some(template.fill(&[
        ("n", &main.cycles()),
        ("pull", &kn(fwd.abs())),
        ("kn", &num(s.speed_m_s / KNOT_M_S, 1)),
        ("v", &num(s.speed_m_s, 2)),
        ("prop", &kw(x.propulsive_power_saved_w)),
        ("eta", &num(s.transmission_efficiency, 2)),
        ("saved", &kw(x.power_saved_w.abs())),
        // Worded as the ship panel words it, so the two read alike.
        ("share", &format!("{} %", num(100.0 * x.engine_share, 1))),
        ("need", &kw(x.engine_power_needed_w)),
        ("sfoc", &num(s.sfoc_g_per_kwh, 0)),
        (
            "fuel",
            &format!("{} kg", num(x.fuel_saved_kg_per_h * 24.0, 0)),
        ),
    ]))
}

/// The direction the apparent wind at height `h` comes from, deg off the bow (0: head on,
/// 180: from astern), and its speed, m/s.
fn apparent_from_bow(p: &Params, h: f64) -> (f64, f64) {
    let (ax, ay) = apparent_wind_at(p, h);
    (ay.abs().atan2(-ax).to_degrees(), ax.hypot(ay))
}

/// Step 11: the apparent wind the ship's speed leaves the kite, and the polar at that speed.
pub fn answer_fast(polar: &[&PolarRow], progress: Option<f64>, f: &Facts) -> String {
    if let Some(p) = progress {
        return L::PolarRunning.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    if polar.is_empty() {
        return L::NoPolar.t().to_string();
    }
    let p = f.params;
    let h = figure_centre_height_m(p);
    let w = true_wind_m_s(p, h);
    let (app_bow, app) = apparent_from_bow(p, h);
    let true_bow = 180.0 - p.wind.angle_deg.abs();
    let flown = || (polar.iter()).filter_map(|r| Some((r, r.forward_mean_n?)));
    let Some((best, best_fwd)) = flown().max_by(|a, b| a.1.total_cmp(&b.1)) else {
        return L::A11None.fill(&[("v", &num(p.ship.speed_m_s, 1)), ("rows", &polar.len())]);
    };
    let grounded = polar.iter().filter(|r| !r.flew).count();
    let now = match f
        .main
        .and_then(|m| m.towing.as_ref().filter(|_| m.cycles() > 0))
    {
        Some(t) => L::A11Now.fill(&[
            (
                "what",
                &if t.forward.mean_n >= 0.0 {
                    L::PullsForward.t()
                } else {
                    L::HoldsBack.t()
                },
            ),
            ("x", &kn(t.forward.mean_n.abs())),
        ]),
        None => String::new(),
    };
    L::A11.fill(&[
        ("v", &num(p.ship.speed_m_s, 1)),
        ("h", &num(h, 0)),
        ("w", &num(w, 1)),
        ("astern", &num((w - p.ship.speed_m_s).max(0.0), 1)),
        ("deg", &num(p.wind.angle_deg, 0)),
        ("true_bow", &num(true_bow, 0)),
        ("app", &num(app, 1)),
        ("app_bow", &num(app_bow, 0)),
        ("turn", &num((true_bow - app_bow).abs(), 0)),
        ("now", &now),
        ("down", &helps(polar, Direction::Down)),
        ("up", &helps(polar, Direction::Up)),
        ("best", &kn(best_fwd)),
        ("best_dir", &Common::direction(best.direction).t()),
        ("best_deg", &num(best.wind_angle_deg, 0)),
        ("grounded", &grounded),
        ("rows", &polar.len()),
    ])
}

/// The class-polar lesson's answer: each row of the class log recorded on tab `tab` (the
/// Towing tab's key) beside the polar's row at its wind angle and loop direction (the
/// model's number from its own short runs), and how far apart they are.
pub fn answer_class(
    polar: &[&PolarRow],
    progress: Option<f64>,
    log: &[LogRow],
    tab: &str,
) -> String {
    if let Some(p) = progress {
        return L::PolarRunning.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    let ours: Vec<&LogRow> = log.iter().filter(|r| r.tab == tab).collect();
    if ours.is_empty() {
        return L::A13None.t().to_string();
    }
    let lines: Vec<String> = ours
        .iter()
        .map(|r| {
            let model = polar.iter().find(|p| {
                (p.wind_angle_deg - r.wind_angle_deg).abs() < 1e-9
                    && p.direction.as_str() == r.direction
            });
            let ours = kn(r.forward_mean_n);
            let deg = num(r.wind_angle_deg, 0);
            match model.and_then(|p| p.forward_mean_n) {
                Some(m) => L::A13Row.fill(&[
                    ("deg", &deg),
                    ("ours", &ours),
                    ("loops", &r.loops),
                    ("polar", &kn(m)),
                    ("diff", &kn(r.forward_mean_n - m)),
                ]),
                None => L::A13NoRow.fill(&[("deg", &deg), ("ours", &ours), ("loops", &r.loops)]),
            }
        })
        .collect();
    L::A13.fill(&[("n", &ours.len()), ("rows", &lines.join(" "))])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_apparent_wind_comes_from_ahead_of_the_true_wind_on_a_moving_ship() {
        let p = fast_params();
        let h = figure_centre_height_m(&p);
        let (bow, speed) = apparent_from_bow(&p, h);
        let w = true_wind_m_s(&p, h);
        // The wind on the beam (90° off the bow) and the ship's head wind of 5 m/s: the
        // apparent wind comes from atan(w / 5) off the bow, at √(w² + 25) m/s.
        assert!((bow - (w / 5.0).atan().to_degrees()).abs() < 1e-9, "{bow}");
        assert!((speed - w.hypot(5.0)).abs() < 1e-9, "{speed}");
        let mut rest = p.clone();
        rest.ship.speed_m_s = 0.0;
        assert!((apparent_from_bow(&rest, h).0 - 90.0).abs() < 1e-9);
    }

    #[test]
    fn the_fuel_step_flies_the_beluga_preset_with_a_shorter_discard() {
        let p = fuel_params();
        assert_eq!(Preset::nearest(&p), Preset::Beluga);
        assert!(p.sim.discard_s < Preset::Beluga.params().sim.discard_s);
        assert!(p.ship.speed_m_s > 0.0);
    }
}
