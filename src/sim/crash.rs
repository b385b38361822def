//! What a crash was ([`Crash`]: when, and what the kite did, as data), and why a figure
//! crashed, in the terms a class can act on: the tracker of eqs. 12–14 cannot
//! follow every lemniscate (eq. 15). The figure-size study (docs/STUDIES.md) maps where it
//! fails at the paper's conditions: figures 10° high or flatter and 30° wide or narrower
//! (too tight to turn), figures 95° wide and more (the lobes reach the edge of the wind
//! window), and a figure whose lowest point nears the horizon has no room below it. The
//! thresholds below are read off that map; they explain a crash, they never change a run.

use super::params::Params;
use super::steering::Steering;
use serde::{Deserialize, Serialize};

/// What the kite did that stopped the run: the check of [`Simulation`](super::Simulation)
/// that failed, with the number that crossed its limit. Data rather than a sentence, so
/// that each reader (the CLI in English, the page in its language) words it from the same
/// numbers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CrashReason {
    /// A state variable became NaN or infinite: the integration blew up.
    NonFiniteState,
    /// Below the horizon of A and at or below the water (h_A + r cos Θ ≤ 0).
    HitWater {
        /// The kite's height above the water, m (≤ 0).
        height_m: f64,
    },
    /// Below the horizon of A (Θ ≥ 90°) but above the water.
    LeftHemisphere {
        /// The kite's colatitude Θ, deg (≥ 90).
        colatitude_deg: f64,
    },
    /// Θ ≤ 0: over the zenith, where the spherical coordinates of eq. 1 are singular.
    OverZenith,
    /// The line's traction became NaN or infinite.
    NonFiniteTraction,
    /// Eq. 5 left the range where it describes a kite: C_L = C_L0 + k_l s|ψ̇_b| falls with
    /// the yaw-rate term (k_l < 0) and C_D = C_L tan GLA with it, so both turn negative once
    /// s|ψ̇_b| > C_L0/|k_l| (2.65 at the paper's values). A negative drag feeds energy into
    /// the kite, and whatever check failed next would name a consequence, not the cause.
    /// Checked on the coefficients of the step's start; the model is never clamped.
    CoefficientsOutOfRange {
        /// The lift coefficient C_L at that step.
        cl: f64,
        /// The drag coefficient C_D at that step (≤ 0).
        cd: f64,
        /// The kite's yaw rate ψ̇_b at that step, rad/s.
        yaw_rate_rad_s: f64,
        /// The apparent wind speed |w_a| at that step, m/s (s = sqrt(A/|w_a|) grows as it
        /// falls, so a kite in almost no wind gets there at any yaw rate).
        apparent_wind_m_s: f64,
    },
}

impl CrashReason {
    /// The reason in English, as the CLI prints it.
    pub fn english(&self) -> String {
        match *self {
            CrashReason::NonFiniteState => "the state became non-finite (numerical blow-up)".into(),
            CrashReason::HitWater { height_m } => {
                let h = super::numbers::fixed(height_m, 2);
                format!("the kite hit the water (height {h} m)")
            }
            CrashReason::LeftHemisphere { colatitude_deg } if colatitude_deg > 180.0 => format!(
                "the integration blew up: the colatitude jumped past 180° in one step (to {:.1}° once wrapped to 0°–180°)",
                wrapped_colatitude_deg(colatitude_deg)
            ),
            CrashReason::LeftHemisphere { colatitude_deg } => format!(
                "the kite left the upper hemisphere (colatitude {colatitude_deg:.1}° ≥ 90°)"
            ),
            CrashReason::OverZenith => "the kite passed over the zenith (colatitude ≤ 0°)".into(),
            CrashReason::NonFiniteTraction => "the traction became non-finite".into(),
            CrashReason::CoefficientsOutOfRange {
                yaw_rate_rad_s,
                apparent_wind_m_s,
                ..
            } => format!(
                "aerodynamic coefficients out of range (C_D ≤ 0): eq. 5's yaw-rate term left its range (yaw rate {} rad/s in an apparent wind of {} m/s)",
                super::numbers::fixed(yaw_rate_rad_s.abs(), 1),
                super::numbers::fixed(apparent_wind_m_s, 1)
            ),
        }
    }
}

/// A colatitude Θ (deg) as the point it names, in 0°–180°: the state's Θ is unbounded, and
/// a step that blew up can leave it at thousands of degrees.
pub fn wrapped_colatitude_deg(theta_deg: f64) -> f64 {
    theta_deg
        .to_radians()
        .cos()
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

/// Why a run stopped early. Serialised with its reason's fields (`kind` and its number)
/// and, for readers of the JSON, the reason in English (`reason`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(into = "CrashJson", from = "CrashJson")]
pub struct Crash {
    /// Simulated time of the crash, s.
    pub time_s: f64,
    /// The parameters gave an unusable start: the run never flew (then `time_s` is 0).
    pub at_start: bool,
    /// What the kite did.
    pub reason: CrashReason,
}

impl Crash {
    /// The reason in English, with "at the start: " before it for a start that could not
    /// fly.
    pub fn reason_english(&self) -> String {
        if self.at_start {
            format!("at the start: {}", self.reason.english())
        } else {
            self.reason.english()
        }
    }
}

impl std::fmt::Display for Crash {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "kite crashed at t = {:.3} s: {}",
            self.time_s,
            self.reason_english()
        )
    }
}

/// [`Crash`] as JSON: its fields, the reason's flattened, and the English reason (ignored
/// when read back).
#[derive(Serialize, Deserialize)]
struct CrashJson {
    time_s: f64,
    #[serde(default)]
    at_start: bool,
    #[serde(flatten)]
    what: CrashReason,
    #[serde(default, rename = "reason")]
    english: String,
}

impl From<Crash> for CrashJson {
    fn from(c: Crash) -> Self {
        Self {
            english: c.reason_english(),
            time_s: c.time_s,
            at_start: c.at_start,
            what: c.reason,
        }
    }
}

impl From<CrashJson> for Crash {
    fn from(c: CrashJson) -> Self {
        Self {
            time_s: c.time_s,
            at_start: c.at_start,
            reason: c.what,
        }
    }
}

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
/// A reference wind w_0 (eq. 8) below this is "too little wind", m/s: at the paper's figure
/// every run at 2.8 m/s or less crashes in one direction or both within seconds, and both
/// directions fly at 3.0 m/s (`kiteloop sweep --vary wind.speed_ref_m_s=2:4:11`, 120 s).
pub const LOW_WIND_M_S: f64 = 3.0;

/// The likely cause of a crash, for the explanation shown with it. In the status it is
/// its [`CrashCause::kind`] (`"too_little_apparent_wind"`); the numbers are for the words.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CrashCause {
    /// The wind is below what the kite needs to fly fast enough across it to stay up.
    TooLittleWind,
    /// The true wind is enough, but the ship runs with it: the air over the moving ship at
    /// the figure's centre (eq. 7's w_a at h_A + r cosΘ_c, [`super::towing::apparent_wind_at`])
    /// is below what the kite needs. At 5 m/s with a 7 m/s wind from astern it is 2 m/s.
    TooLittleApparentWind {
        /// |w_a| at the figure's centre, m/s.
        apparent_m_s: f64,
        /// The true wind there (eq. 8), m/s.
        true_m_s: f64,
        /// The ship's speed v_s, m/s.
        ship_m_s: f64,
        /// The least wind that flies there: [`LOW_WIND_M_S`] at the reference height, taken
        /// to the figure's height by eq. 8's profile, m/s.
        least_m_s: f64,
    },
    /// The kite spun so fast that eq. 5's lift and drag turned negative
    /// ([`CrashReason::CoefficientsOutOfRange`]): the run left the model's range, whatever
    /// the figure.
    SpunTooFast,
    /// The figure dips so low there is no room below it.
    TooLow,
    /// The lobes reach the edge of the wind window.
    TooLarge,
    /// The turns are too sharp for the controller to follow.
    TooTight,
    /// The student was steering (`Steering::Manual`, docs/MODEL.md "Flying by hand") and
    /// flew the kite out of the wind window: down to the horizon, over the top, or into a
    /// spin so fast that eq. 5 left its range. Not the figure's fault: the autopilot was off.
    FlownByHand,
    /// None of the above: the controller lost the figure for another reason (gains, wind).
    Other,
}

impl CrashCause {
    /// Its name in the status (`too_tight`, `too_little_apparent_wind`, …).
    pub fn kind(&self) -> &'static str {
        match self {
            CrashCause::TooLittleWind => "too_little_wind",
            CrashCause::TooLittleApparentWind { .. } => "too_little_apparent_wind",
            CrashCause::SpunTooFast => "spun_too_fast",
            CrashCause::TooLow => "too_low",
            CrashCause::TooLarge => "too_large",
            CrashCause::TooTight => "too_tight",
            CrashCause::FlownByHand => "flown_by_hand",
            CrashCause::Other => "other",
        }
    }
}

impl Serialize for CrashCause {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.kind())
    }
}

/// [`CrashCause::TooLittleApparentWind`] if the air over the ship at the figure's centre
/// is below the least wind that flies there (None at rest or with the wind ahead enough).
fn apparent_wind_cause(p: &Params) -> Option<CrashCause> {
    let h = super::towing::figure_centre_height_m(p);
    let true_m_s = super::towing::true_wind_m_s(p, h);
    let (along, across) = super::towing::apparent_wind_at(p, h);
    let apparent_m_s = along.hypot(across);
    // Eq. 8's profile is linear in w_0: the reference threshold scales to height h.
    let least_m_s = LOW_WIND_M_S * true_m_s / p.wind.speed_ref_m_s;
    (apparent_m_s < least_m_s).then_some(CrashCause::TooLittleApparentWind {
        apparent_m_s,
        true_m_s,
        ship_m_s: p.ship.speed_m_s,
        least_m_s,
    })
}

/// The likely cause of `crash` for a run of `p`: too little wind first, then too little
/// apparent wind over a ship running with it, then [`CrashCause::SpunTooFast`] when eq. 5
/// left its range (that is what the run did, not a guess from the figure), else the first
/// that applies in the order of [`CrashCause`]. A crash at the start is
/// [`CrashCause::Other`]: the start itself was unusable.
pub fn crash_cause(p: &Params, crash: &Crash) -> CrashCause {
    crash_cause_steered(p, crash, Steering::Autopilot)
}

/// [`crash_cause`] of a run steered by `steering` when it crashed: a kite the student was
/// flying is [`CrashCause::FlownByHand`] once the wind is enough (too little wind still
/// comes first: no hand flies a kite that cannot stay up), whatever the figure, which the
/// hand does not follow.
pub fn crash_cause_steered(p: &Params, crash: &Crash, steering: Steering) -> CrashCause {
    let f = &p.path;
    if crash.at_start {
        CrashCause::Other
    } else if p.wind.speed_ref_m_s < LOW_WIND_M_S {
        CrashCause::TooLittleWind
    } else if let Some(cause) = apparent_wind_cause(p) {
        cause
    } else if steering.is_manual() {
        CrashCause::FlownByHand
    } else if matches!(crash.reason, CrashReason::CoefficientsOutOfRange { .. }) {
        CrashCause::SpunTooFast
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
    fn a_kite_flown_by_hand_is_the_hand_s_crash_once_the_wind_is_enough() {
        let c = Crash {
            time_s: 6.3,
            at_start: false,
            reason: CrashReason::LeftHemisphere {
                colatitude_deg: 90.01,
            },
        };
        let hand = Steering::manual(0.0);
        let p = Params::default();
        assert_eq!(crash_cause_steered(&p, &c, hand), CrashCause::FlownByHand);
        assert_eq!(
            crash_cause_steered(&p, &c, Steering::Autopilot),
            crash_cause(&p, &c)
        );
        let mut calm = p.clone();
        calm.wind.speed_ref_m_s = 2.0;
        assert_eq!(
            crash_cause_steered(&calm, &c, hand),
            CrashCause::TooLittleWind
        );
    }

    #[test]
    fn the_issue_s_crashes_get_their_causes() {
        assert_eq!(cause_of(30.0, 10.0, 70.0), CrashCause::TooTight);
        assert_eq!(cause_of(110.0, 15.0, 70.0), CrashCause::TooLarge);
        assert_eq!(cause_of(40.0, 15.0, 80.0), CrashCause::TooLow);
        assert_eq!(cause_of(40.0, 15.0, 70.0), CrashCause::Other);
    }

    #[test]
    fn too_little_wind_comes_first_and_angles_are_wrapped() {
        let mut p = Params::default();
        p.wind.speed_ref_m_s = 2.0;
        p.path.width_deg = 110.0;
        let c = Crash {
            time_s: 2.4,
            at_start: false,
            reason: CrashReason::LeftHemisphere {
                colatitude_deg: 13406.9,
            },
        };
        assert_eq!(crash_cause(&p, &c), CrashCause::TooLittleWind);
        let text = c.reason.english();
        assert!(text.contains("86.9°") && !text.contains("13406"), "{text}");
        assert!((wrapped_colatitude_deg(-30.0) - 30.0).abs() < 1e-9);
        assert!((wrapped_colatitude_deg(95.0) - 95.0).abs() < 1e-9);
    }

    /// A ship at 5 m/s with the 7 m/s wind from astern leaves about 2 m/s over
    /// it at the figure's height; into the wind, or at rest, the same crash is not blamed on it.
    #[test]
    fn a_ship_running_with_the_wind_is_blamed_on_the_apparent_wind() {
        let c = Crash {
            time_s: 4.0,
            at_start: false,
            reason: CrashReason::OverZenith,
        };
        let mut p = Params::default();
        p.ship.speed_m_s = 5.0;
        let CrashCause::TooLittleApparentWind {
            apparent_m_s,
            true_m_s,
            ship_m_s,
            least_m_s,
        } = crash_cause(&p, &c)
        else {
            panic!("{:?}", crash_cause(&p, &c));
        };
        assert!((apparent_m_s - 2.0).abs() < 0.2, "{apparent_m_s}");
        assert!((apparent_m_s - (true_m_s - 5.0)).abs() < 1e-9);
        assert_eq!(ship_m_s, 5.0);
        assert!((least_m_s - 3.0).abs() < 0.1, "{least_m_s}");
        assert_eq!(crash_cause(&p, &c).kind(), "too_little_apparent_wind");
        p.wind.angle_deg = 180.0;
        assert_eq!(crash_cause(&p, &c), CrashCause::Other);
        p.wind.angle_deg = 0.0;
        p.ship.speed_m_s = 0.0;
        assert_eq!(crash_cause(&p, &c), CrashCause::Other);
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
