//! The Compare tab's lesson answers (step 5, and the gusts step), worded from its live
//! verdict, and the gusts step's wind.

use crate::app::i18n::learn::L;
use crate::app::i18n::verdict::verdict_text;
use crate::app::i18n::{distinct_decimals, num};
use crate::sim::compare::Verdict;
use crate::sim::Params;

/// The gusts step's wind: the paper's case in turbulence of intensity 0.1 (gusts of about a
/// tenth of the wind speed, the middle of the 6–14 % the sources quote), gust
/// pattern 1, so every classroom flies the same gusts.
pub fn gusty_params() -> Params {
    let mut p = Params::default();
    p.wind.turbulence_intensity = 0.1;
    p.wind.seed = 1;
    p
}

/// The gusts step: the verdict as the tab words it, after how many loops, in which wind.
pub fn gust_answer(v: &Verdict, p: &Params) -> Option<String> {
    if v.loops == 0 {
        return None;
    }
    Some(L::A9.fill(&[
        ("i", &num(p.wind.turbulence_intensity, 2)),
        ("seed", &p.wind.seed),
        ("verdict", &verdict_text(v)),
    ]))
}

/// Step 5: which direction pulls more, by how much, and how much each swings.
pub fn answer(v: &Verdict) -> Option<String> {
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
