//! The lessons' answers, worded from the numbers the showing tab gathers ([`Facts`]): every
//! student sees the same phase-averaged figures, and a number is quoted as it is printed.

use super::*;

pub(super) fn answer_sphere(f: &Facts) -> String {
    let p = &f.params.path;
    L::A1.fill(&[
        ("azimuth", &num(p.offset_azimuth_deg.abs(), 0)),
        ("elevation", &num(90.0 - p.centre_colatitude_deg, 0)),
        ("height", &num(f.out.height_m, 0)),
        ("length", &num(f.params.cable.length_m, 0)),
    ])
}

pub(super) fn answer_tracking(f: &Facts) -> Option<String> {
    if f.out.time_s < f.discard_s + 1.0 {
        return None;
    }
    let rms = f.out.tracking_rms_m;
    let width_m = f.params.path.width_deg.to_radians() * f.params.cable.length_m;
    Some(L::A2.fill(&[
        ("rms", &num(rms, 2)),
        ("width", &num(width_m, 0)),
        ("pct", &num(100.0 * rms / width_m, 1)),
    ]))
}

/// The phase-averaged traction (the same for every student, unlike the instant value that
/// changes around the loop) against the weight; the ratio is that of the two numbers as
/// printed, so that a student who divides them gets it.
pub(super) fn answer_forces(f: &Facts) -> Option<String> {
    let mean_n = f.main?.stats.as_ref()?.mean_n;
    let weight_n = f.out.forces.gravity.length();
    let (mean_kn, weight) = (printed(mean_n / 1e3, 2), printed(weight_n, 1));
    Some(L::A3.fill(&[
        ("traction", &format!("{} kN", num(mean_kn, 2))),
        ("ratio", &num(1e3 * mean_kn / weight.max(1e-9), 0)),
        ("weight", &format!("{} N", num(weight, 1))),
    ]))
}

/// `x` rounded to `decimals` digits, as [`num`] prints it.
pub(super) fn printed(x: f64, decimals: usize) -> f64 {
    let k = 10f64.powi(decimals as i32);
    (x * k).round() / k
}

/// The fewest decimals, from `min` up to 6, at which `a` and `b` print differently (two
/// means 0.3 % apart must not both read "1.71 kN").
pub(super) fn distinct_decimals(a: f64, b: f64, min: usize) -> usize {
    (min..=6).find(|&k| num(a, k) != num(b, k)).unwrap_or(6)
}

/// Where on the loop the phase bin `i` of `n` lies: on a straight or in a turn.
pub(super) fn where_in_loop(avg: &Averages, i: usize, n: usize) -> &'static str {
    let phase = (i as f64 + 0.5) / n as f64;
    match &avg.turns {
        Some(t) if t.contains(phase) => L::InTurn.t(),
        _ => L::OnStraight.t(),
    }
}

pub(super) fn answer_phase(f: &Facts) -> Option<String> {
    let (main, base) = (f.main?, f.baseline?);
    let (s, b) = (main.stats.as_ref()?, base.stats.as_ref()?);
    let n = main.curve.len();
    let arg = |better: fn(f64, f64) -> bool| {
        (0..n).fold(0, |k, i| {
            if better(main.curve[i], main.curve[k]) {
                i
            } else {
                k
            }
        })
    };
    let (imax, imin) = (arg(|a, b| a > b), arg(|a, b| a < b));
    Some(L::A4.fill(&[
        ("max", &kn(s.max_n)),
        ("max_where", &where_in_loop(main, imax, n)),
        ("min", &kn(s.min_n)),
        ("min_where", &where_in_loop(main, imin, n)),
        ("amp", &num(s.amplitude_pct, 0)),
        ("hd_amp", &num(b.amplitude_pct, 0)),
    ]))
}

pub(super) fn answer_compare(f: &Facts) -> Option<String> {
    let v = f.compare.as_ref()?;
    if v.loops == 0 {
        return None;
    }
    let msg = if v.difference_pct >= 0.0 {
        L::A5Down
    } else {
        L::A5Up
    };
    let diff = if v.difference_pct >= 0.0 {
        v.difference_pct
    } else {
        // The same difference measured against the down-loops.
        100.0 * (v.up.mean_traction_n / v.down.mean_traction_n - 1.0)
    };
    let (down, up) = (v.down.mean_traction_n / 1e3, v.up.mean_traction_n / 1e3);
    let k = distinct_decimals(down, up, 3);
    Some(msg.fill(&[
        ("diff", &num(diff, 2)),
        ("down", &format!("{} kN", num(down, k))),
        ("up", &format!("{} kN", num(up, k))),
        ("amp_down", &num(v.down.amplitude_pct, 0)),
        ("amp_up", &num(v.up.amplitude_pct, 0)),
    ]))
}

/// The best figure of one direction (of the map's model) and the paper's figure flown the
/// same way.
pub(super) struct BestFigure<'a> {
    best: &'a SweepRow,
    paper: &'a SweepRow,
}

impl<'a> BestFigure<'a> {
    fn of(f: &Facts<'a>, d: Direction, m: Model) -> Option<Self> {
        let flown = || {
            f.explore
                .iter()
                .copied()
                .filter(move |r| r.direction == d.as_str() && r.model == m.as_str())
        };
        let best = crate::sim::sweep::best(flown(), crate::sim::sweep::Metric::Mean)?;
        let p = Params::default().path;
        let paper = flown().find(|r| {
            value(r, "path.width_deg") == p.width_deg
                && value(r, "path.height_deg") == p.height_deg
                && r.usable()
        })?;
        Some(Self { best, paper })
    }

    fn gain_pct(&self) -> f64 {
        100.0 * (self.best.mean_traction_n / self.paper.mean_traction_n - 1.0)
    }
}

pub(super) fn value(r: &SweepRow, k: &str) -> f64 {
    r.values.get(k).copied().unwrap_or(f64::NAN)
}

pub(super) fn direction_words(d: Direction) -> &'static str {
    Common::direction(d).t()
}

/// Step 6 answers about the map on screen (the direction it shows), says so when its best
/// figure is the largest or smallest tried, and then names the other direction's best, which
/// the student sees by switching the map.
pub(super) fn answer_explore(f: &Facts) -> String {
    use crate::sim::sweep::{edges, End};
    if let Some(p) = f.explore_progress {
        return L::Running.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    let (shown, model) = f.explore_map.unwrap_or((Direction::Down, Model::Seed));
    let Some(here) = BestFigure::of(f, shown, model) else {
        return L::NotYet.t().to_string();
    };
    let mut text = L::A6.fill(&[
        ("dir", &direction_words(shown)),
        ("width", &num(value(here.best, "path.width_deg"), 0)),
        ("height", &num(value(here.best, "path.height_deg"), 0)),
        ("mean", &kn(here.best.mean_traction_n)),
        ("gain", &num(here.gain_pct(), 1)),
        ("paper", &kn(here.paper.mean_traction_n)),
    ]);
    let at: Vec<&str> = edges(&f.explore_axes, here.best)
        .iter()
        .filter_map(|e| match (e.key.as_str(), e.end) {
            ("path.width_deg", End::Highest) => Some(L::Widest.t()),
            ("path.width_deg", End::Lowest) => Some(L::Narrowest.t()),
            ("path.height_deg", End::Highest) => Some(L::Tallest.t()),
            ("path.height_deg", End::Lowest) => Some(L::Flattest.t()),
            _ => None,
        })
        .collect();
    if !at.is_empty() {
        text += " ";
        text += &L::A6Edge.fill(&[("what", &at.join(L::And.t()))]);
    }
    let other = match shown {
        Direction::Down => Direction::Up,
        Direction::Up => Direction::Down,
    };
    if let Some(there) = BestFigure::of(f, other, model) {
        text += " ";
        text += &L::A6Other.fill(&[
            ("dir", &direction_words(other)),
            ("width", &num(value(there.best, "path.width_deg"), 0)),
            ("height", &num(value(there.best, "path.height_deg"), 0)),
            ("mean", &kn(there.best.mean_traction_n)),
            ("gain", &num(there.gain_pct(), 1)),
        ]);
    }
    text
}

/// "to port" or "to starboard" for a sideways pull `side_n` (positive to port).
pub(super) fn side_word(side_n: f64) -> &'static str {
    if side_n >= 0.0 {
        L::ToPort.t()
    } else {
        L::ToStarboard.t()
    }
}

/// Step 7: the angles at which the polar pulls the ship forward, its best row, and the live
/// pull split along and across the course.
pub(super) fn answer_sailing(f: &Facts) -> String {
    if let Some(p) = f.polar_progress {
        return L::PolarRunning.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    if f.polar.is_empty() {
        return L::NoPolar.t().to_string();
    }
    let Some(tow) = f.main.and_then(|m| m.towing.as_ref()) else {
        return L::NotYet.t().to_string();
    };
    let range = |d: Direction| {
        let dir = crate::app::i18n::explore::direction_name(d.as_str());
        let fwd = forward_angles(f.polar.iter().copied().filter(|r| r.direction == d));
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
    let flown = || (f.polar.iter()).filter_map(|r| Some((r, r.forward_mean_n?, r.side_mean_n?)));
    let best = flown().max_by(|a, b| a.1.total_cmp(&b.1));
    let most_side = flown().max_by(|a, b| a.2.abs().total_cmp(&b.2.abs()));
    let (Some((best, best_fwd, _)), Some((most, most_fwd, most_side))) = (best, most_side) else {
        return L::NotYet.t().to_string();
    };
    let mut angles: Vec<f64> = f.polar.iter().map(|r| r.wind_angle_deg).collect();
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
        (
            "best_dir",
            &crate::app::i18n::explore::direction_name(best.direction.as_str()).t(),
        ),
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

/// Step 8: the crosswind law's factor 1 + (C_L/C_D)² at this instant (with the line's drag
/// folded into C_D, as [`QuasiSteady`] does), and the law's mean against the simulation's.
pub(super) fn answer_crosswind(f: &Facts) -> Option<String> {
    let main = f.main?;
    let (sim, tow) = (main.stats.as_ref()?, main.towing.as_ref()?);
    let law = QuasiSteady::new(f.params);
    let ld = f.out.cl / (f.out.cd + law.line_cd);
    let factor = 1.0 + ld * ld;
    let gap = 100.0 * (sim.mean_n / tow.theory.mean_n - 1.0);
    let template = if gap >= 0.0 { L::A8Above } else { L::A8Below };
    Some(template.fill(&[
        ("ld", &num(ld, 1)),
        ("still", &kn(f.out.theory_n / factor)),
        ("factor", &num(factor, 0)),
        ("law_now", &kn(f.out.theory_n)),
        ("n", &sim.cycles),
        ("law", &kn(tow.theory.mean_n)),
        ("sim", &kn(sim.mean_n)),
        ("gap", &num(gap.abs(), 1)),
    ]))
}

// --- The app's side: applying a step, gathering the facts, the keys. ---
