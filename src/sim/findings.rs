//! The paper's six findings (`reference/table4.json`) checked on the seed model's four
//! cases. Each check keeps the numbers it was judged on ([`Evidence`]) instead of a
//! sentence: the CLI's English ([`Evidence::english`]) and the page's English and French
//! are each written from the same numbers, so no reader has to parse a sentence back.
//!
//! The phase windows are the ones the findings name: the straight segments are 40–60 % and
//! 90–10 % of the period, the turns 10–40 % and 60–90 %.

use super::report::RunReport;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};
use std::sync::OnceLock;

/// The paper's figures the findings compare with, all read from Table 4
/// (`reference/table4.json`), the one place that holds the paper's numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperFigures {
    /// The up-loops' loss of mean traction against the down-loops, % (the table's
    /// `loss_pct`), centred and off-centre.
    pub up_loss_pct: [f64; 2],
    /// The centred figure's gain of mean traction over the off-centre one, % (from the
    /// table's means).
    pub centred_gain_pct: DownUp<f64>,
}

/// [`PaperFigures`] from Table 4.
pub fn paper_figures() -> PaperFigures {
    static FIGURES: OnceLock<PaperFigures> = OnceLock::new();
    *FIGURES.get_or_init(|| {
        let rows = super::table4::published();
        let mean = |case: &str, dir: &str| {
            let r = rows.iter().find(|r| r.case == case && r.direction == dir);
            r.expect("Table 4 has every case and direction").mean_kn
        };
        let loss = |case: &str| {
            let r = rows.iter().find(|r| r.case == case && r.direction == "up");
            r.and_then(|r| r.loss_pct)
                .expect("Table 4 gives the up-loops' loss")
        };
        let gain = |dir: &str| (mean("centred", dir) / mean("off-centre", dir) - 1.0) * 100.0;
        PaperFigures {
            up_loss_pct: [loss("centred"), loss("off-centre")],
            centred_gain_pct: DownUp {
                down: gain("down"),
                up: gain("up"),
            },
        }
    })
}

/// A percentage with its sign, as the CLI's English writes the paper's ("−2.11", "+10.07").
fn paper_pct(x: f64) -> String {
    format!("{x:+.2}").replace('-', "−")
}
/// A simulated gain reproduces the paper's when within this many percentage points of it.
pub const GAIN_TOLERANCE_PCT: f64 = 3.0;

/// The six findings, in the order of `table4.json`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PaperFinding {
    /// Mean traction: down-loops above up-loops, centred and off-centre.
    DownPullsMore,
    /// Amplitude: down-loops above up-loops, centred and off-centre.
    DownSwingsMore,
    /// The centred figure pulls about 10 % (down) and 11 % (up) more than the off-centre.
    CentredPullsMore,
    /// Maxima on the straight segments, minima in the turns.
    PeaksOnStraights,
    /// The centred down-loop has a local maximum at mid-turn (25 % of the period).
    MidTurnPeak,
    /// Off-centre: the centre-to-edge leg pulls more than the edge-to-centre leg.
    OutwardLegPullsMore,
}

impl PaperFinding {
    /// Every finding, in the paper's order.
    pub const ALL: [PaperFinding; 6] = [
        PaperFinding::DownPullsMore,
        PaperFinding::DownSwingsMore,
        PaperFinding::CentredPullsMore,
        PaperFinding::PeaksOnStraights,
        PaperFinding::MidTurnPeak,
        PaperFinding::OutwardLegPullsMore,
    ];

    /// The finding as `table4.json` states it (the paper's reference data, in English).
    pub fn english(self) -> &'static str {
        static TEXTS: OnceLock<Vec<String>> = OnceLock::new();
        let texts = TEXTS.get_or_init(super::table4::reference_findings);
        &texts[self as usize]
    }
}

/// A quantity for the down-loops and the up-loops.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct DownUp<T> {
    pub down: T,
    pub up: T,
}

impl DownUp<f64> {
    /// (up − down) / down · 100, %: what the up-loops lose against the down-loops (Table
    /// 4's "loss").
    pub fn up_loss_pct(&self) -> f64 {
        pct(self.up, self.down)
    }
}

/// How much the phase-averaged traction varies: max − min.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Swing {
    /// max − min, N.
    pub amplitude_n: f64,
    /// (max − min) / mean · 100, %.
    pub amplitude_pct: f64,
}

/// Where the phase-averaged curve peaks and dips, % of the period.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Extremes {
    pub max_phase_pct: f64,
    pub min_phase_pct: f64,
}

/// A local maximum of the curve in mid-turn.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Peak {
    /// Its phase, % of the period.
    pub phase_pct: f64,
    /// How far it rises above the lower of the turn's lows on its two sides, N.
    pub prominence_n: f64,
}

/// The mean traction on the two legs of an off-centre figure, N.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Legs {
    /// The centre-to-edge leg (90–10 % of the period).
    pub outward_n: f64,
    /// The edge-to-centre leg (45–65 %).
    pub inward_n: f64,
}

/// The numbers each finding is judged on (seed model; N unless stated).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "finding", rename_all = "snake_case")]
pub enum Evidence {
    /// [`PaperFinding::DownPullsMore`]: the mean traction of each case.
    DownPullsMore {
        centred: DownUp<f64>,
        off_centre: DownUp<f64>,
    },
    /// [`PaperFinding::DownSwingsMore`]: the swing of each case.
    DownSwingsMore {
        centred: DownUp<Swing>,
        off_centre: DownUp<Swing>,
    },
    /// [`PaperFinding::CentredPullsMore`]: (centred / off-centre − 1) · 100 of the mean
    /// traction, %, for each direction.
    CentredPullsMore { gain_pct: DownUp<f64> },
    /// [`PaperFinding::PeaksOnStraights`]: the centred figure's extremes, and the centred
    /// down-loop's mean over the straight segments and over the turns.
    PeaksOnStraights {
        centred: DownUp<Extremes>,
        down_straights_n: f64,
        down_turns_n: f64,
    },
    /// [`PaperFinding::MidTurnPeak`]: the centred figure's mid-turn peak, if any
    /// ([`mid_turn_peak`]).
    MidTurnPeak { centred: DownUp<Option<Peak>> },
    /// [`PaperFinding::OutwardLegPullsMore`]: the off-centre figure's two legs.
    OutwardLegPullsMore { off_centre: DownUp<Legs> },
}

/// A phase is on a straight segment (40–60 % or 90–10 % of the period).
fn on_straight(phase_pct: f64) -> bool {
    (40.0..60.0).contains(&phase_pct) || !(10.0..90.0).contains(&phase_pct)
}

/// A phase is in a turn (10–40 % or 60–90 % of the period).
fn in_turn(phase_pct: f64) -> bool {
    (10.0..40.0).contains(&phase_pct) || (60.0..90.0).contains(&phase_pct)
}

fn pct(sim: f64, reference: f64) -> f64 {
    (sim - reference) / reference * 100.0
}

impl Evidence {
    /// The finding these numbers are evidence for.
    pub fn finding(&self) -> PaperFinding {
        match self {
            Evidence::DownPullsMore { .. } => PaperFinding::DownPullsMore,
            Evidence::DownSwingsMore { .. } => PaperFinding::DownSwingsMore,
            Evidence::CentredPullsMore { .. } => PaperFinding::CentredPullsMore,
            Evidence::PeaksOnStraights { .. } => PaperFinding::PeaksOnStraights,
            Evidence::MidTurnPeak { .. } => PaperFinding::MidTurnPeak,
            Evidence::OutwardLegPullsMore { .. } => PaperFinding::OutwardLegPullsMore,
        }
    }

    /// Whether the numbers reproduce the finding.
    pub fn reproduced(&self) -> bool {
        match self {
            Evidence::DownPullsMore {
                centred: c,
                off_centre: o,
            } => c.down > c.up && o.down > o.up,
            Evidence::DownSwingsMore {
                centred: c,
                off_centre: o,
            } => c.down.amplitude_n > c.up.amplitude_n && o.down.amplitude_n > o.up.amplitude_n,
            Evidence::CentredPullsMore { gain_pct: g } => {
                let p = paper_figures().centred_gain_pct;
                (g.down - p.down).abs() <= GAIN_TOLERANCE_PCT
                    && (g.up - p.up).abs() <= GAIN_TOLERANCE_PCT
            }
            Evidence::PeaksOnStraights { centred: c, .. } => {
                on_straight(c.down.max_phase_pct)
                    && on_straight(c.up.max_phase_pct)
                    && in_turn(c.down.min_phase_pct)
                    && in_turn(c.up.min_phase_pct)
            }
            Evidence::MidTurnPeak { centred: c } => c.down.is_some() && c.up.is_none(),
            Evidence::OutwardLegPullsMore { off_centre: o } => {
                o.down.outward_n > o.down.inward_n && o.up.outward_n > o.up.inward_n
            }
        }
    }

    /// The evidence in English, as the CLI prints it.
    pub fn english(&self) -> String {
        let kn = |x: f64| x / 1e3;
        match self {
            Evidence::DownPullsMore {
                centred: c,
                off_centre: o,
            } => format!(
                "centred: down {:.3} kN vs up {:.3} kN (up-loop loss {:+.2} %, paper {} %); off-centre: down {:.3} vs up {:.3} kN (loss {:+.2} %, paper {} %)",
                kn(c.down), kn(c.up), c.up_loss_pct(), paper_pct(paper_figures().up_loss_pct[0]),
                kn(o.down), kn(o.up), o.up_loss_pct(), paper_pct(paper_figures().up_loss_pct[1])
            ),
            Evidence::DownSwingsMore {
                centred: c,
                off_centre: o,
            } => format!(
                "centred: down {:.3} kN ({:.1} %) vs up {:.3} kN ({:.1} %); off-centre: down {:.3} kN ({:.1} %) vs up {:.3} kN ({:.1} %)",
                kn(c.down.amplitude_n), c.down.amplitude_pct, kn(c.up.amplitude_n), c.up.amplitude_pct,
                kn(o.down.amplitude_n), o.down.amplitude_pct, kn(o.up.amplitude_n), o.up.amplitude_pct
            ),
            Evidence::CentredPullsMore { gain_pct: g } => format!(
                "centred over off-centre: down {:+.2} % (paper {} %), up {:+.2} % (paper {} %); reproduced if each is within {} points",
                g.down, paper_pct(paper_figures().centred_gain_pct.down),
                g.up, paper_pct(paper_figures().centred_gain_pct.up),
                GAIN_TOLERANCE_PCT
            ),
            Evidence::PeaksOnStraights {
                centred: c,
                down_straights_n,
                down_turns_n,
            } => format!(
                "centred down: max at {:.1} %, min at {:.1} % (straight-segment mean {:.3} kN vs turns {:.3} kN); centred up: max at {:.1} %, min at {:.1} %",
                c.down.max_phase_pct, c.down.min_phase_pct, kn(*down_straights_n), kn(*down_turns_n),
                c.up.max_phase_pct, c.up.min_phase_pct
            ),
            Evidence::MidTurnPeak { centred: c } => {
                let peak = |p: &Option<Peak>| {
                    p.map_or("no mid-turn peak".into(), |p| {
                        format!("peak at {:.1} %, {:.0} N prominent", p.phase_pct, p.prominence_n)
                    })
                };
                format!(
                    "centred down: {}; centred up: {} (criterion: a local maximum in 15–35 % rising ≥ 0.5 % of the mean above the turn's lows on both sides, present for down and absent for up)",
                    peak(&c.down),
                    peak(&c.up)
                )
            }
            Evidence::OutwardLegPullsMore { off_centre: o } => format!(
                "centre-to-edge leg (90–10 %) vs edge-to-centre leg (45–65 %): down {:.3} vs {:.3} kN, up {:.3} vs {:.3} kN",
                kn(o.down.outward_n), kn(o.down.inward_n), kn(o.up.outward_n), kn(o.up.inward_n)
            ),
        }
    }
}

/// A finding of the paper and whether the simulation reproduces it. Serialised with the
/// statement and the evidence in English (`finding`, `evidence`, for readers of the CLI's
/// JSON) beside the numbers themselves (`numbers`).
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// [`Evidence::reproduced`] of `evidence`.
    pub reproduced: bool,
    pub evidence: Evidence,
}

impl Finding {
    /// The finding `evidence` judges.
    pub fn new(evidence: Evidence) -> Self {
        Self {
            reproduced: evidence.reproduced(),
            evidence,
        }
    }

    /// Which of the paper's findings this is.
    pub fn finding(&self) -> PaperFinding {
        self.evidence.finding()
    }
}

impl Serialize for Finding {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Finding", 4)?;
        st.serialize_field("finding", self.finding().english())?;
        st.serialize_field("reproduced", &self.reproduced)?;
        st.serialize_field("evidence", &self.evidence.english())?;
        st.serialize_field("numbers", &self.evidence)?;
        st.end()
    }
}

/// Mean of the curve over the phase window [a, b) in % (wrapping through 100 → 0).
pub(crate) fn window_mean(curve: &[f64], a: f64, b: f64) -> f64 {
    let n = curve.len();
    let vals: Vec<f64> = (0..n)
        .filter(|&i| {
            let ph = (i as f64 + 0.5) * 100.0 / n as f64;
            if a <= b {
                ph >= a && ph < b
            } else {
                ph >= a || ph < b
            }
        })
        .map(|i| curve[i])
        .collect();
    vals.iter().sum::<f64>() / vals.len().max(1) as f64
}

fn phase_of(curve: &[f64], i: usize) -> f64 {
    (i as f64 + 0.5) * 100.0 / curve.len() as f64
}

fn argmax(curve: &[f64]) -> usize {
    (0..curve.len())
        .max_by(|&a, &b| curve[a].total_cmp(&curve[b]))
        .unwrap_or(0)
}
fn argmin(curve: &[f64]) -> usize {
    (0..curve.len())
        .min_by(|&a, &b| curve[a].total_cmp(&curve[b]))
        .unwrap_or(0)
}

/// A local maximum between 15 % and 35 % of the period that stands above the lowest values on
/// both sides within the turn (10–40 %) by at least 0.5 % of the mean.
pub fn mid_turn_peak(curve: &[f64]) -> Option<Peak> {
    let n = curve.len();
    let mean = curve.iter().sum::<f64>() / n as f64;
    let idx = |ph: f64| ((ph / 100.0 * n as f64) as usize).min(n - 1);
    let (lo, hi) = (idx(10.0), idx(40.0));
    (idx(15.0)..=idx(35.0))
        .filter(|&i| i > lo && i < hi && curve[i] >= curve[i - 1] && curve[i] >= curve[i + 1])
        .map(|i| {
            let left = curve[lo..i].iter().cloned().fold(f64::MAX, f64::min);
            let right = curve[i + 1..=hi].iter().cloned().fold(f64::MAX, f64::min);
            (i, curve[i] - left.max(right))
        })
        .filter(|&(_, prom)| prom > 0.005 * mean)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, prom)| Peak {
            phase_pct: phase_of(curve, i),
            prominence_n: prom,
        })
}

/// The six findings checked on the seed model's runs: `centred` and `off_centre`, each
/// down- and up-loops.
pub fn check(centred: DownUp<&RunReport>, off_centre: DownUp<&RunReport>) -> Vec<Finding> {
    let (cd, cu, od, ou) = (centred.down, centred.up, off_centre.down, off_centre.up);
    let each = |f: &dyn Fn(&RunReport) -> f64| {
        (
            DownUp {
                down: f(cd),
                up: f(cu),
            },
            DownUp {
                down: f(od),
                up: f(ou),
            },
        )
    };
    let (mc, mo) = each(&|r| r.mean_traction_n);
    let swing = |r: &RunReport| Swing {
        amplitude_n: r.amplitude_n,
        amplitude_pct: r.amplitude_pct,
    };
    let extremes = |r: &RunReport| Extremes {
        max_phase_pct: phase_of(&r.phase_curve_n, argmax(&r.phase_curve_n)),
        min_phase_pct: phase_of(&r.phase_curve_n, argmin(&r.phase_curve_n)),
    };
    let c = &cd.phase_curve_n;
    let down_straights_n = (window_mean(c, 90.0, 10.0) + window_mean(c, 40.0, 60.0)) / 2.0;
    let down_turns_n = (window_mean(c, 10.0, 40.0) + window_mean(c, 60.0, 90.0)) / 2.0;
    let legs = |r: &RunReport| Legs {
        outward_n: window_mean(&r.phase_curve_n, 90.0, 10.0),
        inward_n: window_mean(&r.phase_curve_n, 45.0, 65.0),
    };
    [
        Evidence::DownPullsMore {
            centred: mc,
            off_centre: mo,
        },
        Evidence::DownSwingsMore {
            centred: DownUp {
                down: swing(cd),
                up: swing(cu),
            },
            off_centre: DownUp {
                down: swing(od),
                up: swing(ou),
            },
        },
        Evidence::CentredPullsMore {
            gain_pct: DownUp {
                down: pct(mc.down, mo.down),
                up: pct(mc.up, mo.up),
            },
        },
        Evidence::PeaksOnStraights {
            centred: DownUp {
                down: extremes(cd),
                up: extremes(cu),
            },
            down_straights_n,
            down_turns_n,
        },
        Evidence::MidTurnPeak {
            centred: DownUp {
                down: mid_turn_peak(&cd.phase_curve_n),
                up: mid_turn_peak(&cu.phase_curve_n),
            },
        },
        Evidence::OutwardLegPullsMore {
            off_centre: DownUp {
                down: legs(od),
                up: legs(ou),
            },
        },
    ]
    .into_iter()
    .map(Finding::new)
    .collect()
}
