//! The Compare tab's lesson answer (step 5), worded from its live verdict.

use crate::app::i18n::learn::L;
use crate::app::i18n::{distinct_decimals, num};
use crate::sim::compare::Verdict;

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
