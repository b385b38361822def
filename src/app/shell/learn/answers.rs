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

/// Loops step 8 averages before it answers: its figures settle to the digits it prints
/// within the first few loops (tests/ui/learn.rs checks them against a 300 s run).
const CROSSWIND_LOOPS: usize = 3;

/// Step 8: the crosswind law's factor 1 + (C_L/C_D)² over whole loops (with the line's drag
/// folded into C_D, as [`crate::sim::quasi_steady::QuasiSteady`] does), as the law's mean over the mean pull of the
/// same kite hanging still, and the law's mean against the simulation's. Every number is a
/// phase average over the same loops, so every student reads the same ones; the factor is
/// the ratio of the two numbers as printed.
pub(super) fn answer_crosswind(f: &Facts) -> Option<String> {
    let main = f.main?;
    let (sim, tow) = (main.stats.as_ref()?, main.towing.as_ref()?);
    if sim.cycles < CROSSWIND_LOOPS {
        return None;
    }
    let (law, still) = (
        printed(tow.theory.mean_n / 1e3, 2),
        printed(tow.still.mean_n, 0),
    );
    let gap = 100.0 * (sim.mean_n / tow.theory.mean_n - 1.0);
    let template = if gap >= 0.0 { L::A8Above } else { L::A8Below };
    Some(template.fill(&[
        ("n", &sim.cycles),
        ("ld", &num(tow.glide.mean_n, 1)),
        ("ld_min", &num(tow.glide.min_n, 1)),
        ("ld_max", &num(tow.glide.max_n, 1)),
        ("still", &format!("{} N", num(still, 0))),
        ("factor", &num(1e3 * law / still.max(1e-9), 0)),
        ("law", &kn(tow.theory.mean_n)),
        ("sim", &kn(sim.mean_n)),
        ("gap", &num(gap.abs(), 1)),
    ]))
}

// --- The app's side: applying a step, gathering the facts, the keys. ---
