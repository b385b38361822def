//! Why a figure crashed, in the terms a class can act on: the tracker of eqs. 12–14 cannot
//! follow every lemniscate (eq. 15). The figure-size study (docs/STUDIES.md) maps where it
//! fails at the paper's conditions: figures 10° high or flatter and 30° wide or narrower
//! (too tight to turn), figures 95° wide and more (the lobes reach the edge of the wind
//! window), and a figure whose lowest point nears the horizon has no room below it. The
//! thresholds below are read off that map; they explain a crash, they never change a run.

use super::params::Params;
use super::simulation::Crash;
use serde::Serialize;

/// Heights at or below this are "too tight" (deg): at the paper's conditions every
/// 10°-high figure fails for down-loops and most 5°-high ones for both directions.
pub const TIGHT_HEIGHT_DEG: f64 = 10.0;
/// Widths at or below this are "too tight" (deg): 20°–30°-wide figures fail at most heights.
pub const TIGHT_WIDTH_DEG: f64 = 30.0;
/// Lobes reaching this far from downwind are "too large" (deg of azimuth, |Φ_off| + R1/2):
/// down-loops crash from 95° wide, whose lobes reach 47.5°.
pub const LARGE_REACH_DEG: f64 = 45.0;
/// A lowest point this close to the horizon is "too low" (deg of colatitude, Θc + R2/2).
pub const LOW_COLATITUDE_DEG: f64 = 85.0;

/// The likely cause of a crash, for the explanation shown with it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CrashCause {
    /// The figure dips so low there is no room below it.
    TooLow,
    /// The lobes reach the edge of the wind window.
    TooLarge,
    /// The turns are too sharp for the controller to follow.
    TooTight,
    /// None of the above: the controller lost the figure for another reason (gains, wind).
    Other,
}

/// The likely cause of `crash` for a run of `p` (the first that applies, in the order of
/// [`CrashCause`]). A crash at the start is [`CrashCause::Other`]: the start itself was
/// unusable.
pub fn crash_cause(p: &Params, crash: &Crash) -> CrashCause {
    let f = &p.path;
    if crash.at_start {
        CrashCause::Other
    } else if f.centre_colatitude_deg + f.height_deg / 2.0 >= LOW_COLATITUDE_DEG {
        CrashCause::TooLow
    } else if f.offset_azimuth_deg.abs() + f.width_deg / 2.0 >= LARGE_REACH_DEG {
        CrashCause::TooLarge
    } else if f.height_deg <= TIGHT_HEIGHT_DEG || f.width_deg <= TIGHT_WIDTH_DEG {
        CrashCause::TooTight
    } else {
        CrashCause::Other
    }
}

#[cfg(test)]
mod tests {
    use super::super::simulation::CrashReason;
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn cause_of(width: f64, height: f64, colat: f64) -> CrashCause {
        let mut p = Params::default();
        p.path.width_deg = width;
        p.path.height_deg = height;
        p.path.centre_colatitude_deg = colat;
        let c = Crash {
            time_s: 10.0,
            at_start: false,
            reason: CrashReason::OverZenith,
        };
        crash_cause(&p, &c)
    }

    #[test]
    fn the_issue_s_crashes_get_their_causes() {
        assert_eq!(cause_of(30.0, 10.0, 70.0), CrashCause::TooTight);
        assert_eq!(cause_of(110.0, 15.0, 70.0), CrashCause::TooLarge);
        assert_eq!(cause_of(40.0, 15.0, 80.0), CrashCause::TooLow);
        assert_eq!(cause_of(40.0, 15.0, 70.0), CrashCause::Other);
    }

    #[test]
    fn a_crash_at_the_start_is_not_blamed_on_the_figure() {
        let c = Crash {
            time_s: 0.0,
            at_start: true,
            reason: CrashReason::NonFiniteState,
        };
        let mut p = Params::default();
        p.path.width_deg = 110.0;
        assert_eq!(crash_cause(&p, &c), CrashCause::Other);
    }
}
