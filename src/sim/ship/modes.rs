//! The two operating modes (docs/MODEL.md, "The ship at sea"):
//!
//! - **fuel mode**, at the ship's speed V (`ship.speed_m_s`): the kite's mean forward pull
//!   F, the propulsive power it gives F·V, the engine power it saves F·V/η_T, the fuel that
//!   saves (SFOC) and its share of the engine power the hull needs, R(V)·V/η_T;
//! - **speed mode**, at the engine's power P_B (`ship.engine_power_w`): the speed where the
//!   hull's resistance equals the engine's thrust plus the kite's pull at that speed,
//!   R(V) = η_T P_B / V + F(V). F depends on V through the apparent wind (eq. 7), so every
//!   iterate of the root-find is a run: the Illinois variant of regula falsi (a secant
//!   step that keeps its bracket), to 0.01 kn.

use super::hull::resistance_n;
use super::KNOT_M_S;
use crate::sim::keys::{self, ParamError};
use crate::sim::params::{Params, ShipParams};
use crate::sim::report::RunReport;
use crate::sim::sweep_row::{Standing, MIN_PLACEMENT_LOOPS};
use crate::sim::Simulation;
use serde::{Deserialize, Serialize};

/// A refused ship computation: the field, its value, and what is allowed.
pub type ShipError = ParamError;

/// Speed mode's tolerance on V, m/s (0.01 kn).
pub const SPEED_TOLERANCE_M_S: f64 = 0.01 * KNOT_M_S;
/// Most runs speed mode makes after its bracket's two.
pub const MAX_SPEED_ITERATES: usize = 30;

/// How a run stands for the ship's numbers: it flew ([`Standing::Flew`], at least
/// [`MIN_PLACEMENT_LOOPS`] loops), or why its pull does not count.
pub fn standing_of(r: &RunReport) -> Standing {
    if r.crashed.is_some() {
        Standing::Crashed
    } else if r.cycles == 0 {
        Standing::NoLoop
    } else if r.cycles < MIN_PLACEMENT_LOOPS {
        Standing::FewLoops
    } else {
        Standing::Flew
    }
}

/// The kite's mean forward pull at `p`'s ship speed from one run, N, with its standing;
/// `Err` when the parameters do not validate.
pub fn forward_pull(p: &Params) -> Result<(f64, Standing, usize), ShipError> {
    let mut sim = Simulation::new(p.clone()).map_err(|e| e.0[0].clone())?;
    let s = sim.run_to_end(|_| {}, |_| {});
    let r = RunReport::new(p, &s, 0.0);
    Ok((r.towing.forward_mean_n, standing_of(&r), r.cycles))
}

/// What a forward pull F saves the ship at its speed V (fuel mode's arithmetic, for one
/// run's mean or the page's live pull alike).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Savings {
    /// Hull resistance R(V), N.
    pub resistance_n: f64,
    /// Engine power the hull needs without the kite, R(V)·V/η_T, W.
    pub engine_power_needed_w: f64,
    /// Propulsive power the kite gives, F·V, W.
    pub propulsive_power_saved_w: f64,
    /// Engine power saved, F·V/η_T, W.
    pub power_saved_w: f64,
    /// Fuel saved, power saved × SFOC, kg/h.
    pub fuel_saved_kg_per_h: f64,
    /// Power saved over power needed, – (0 for a ship at rest).
    pub engine_share: f64,
}

/// The savings of a forward pull `forward_n` on `s` at its speed `s.speed_m_s`.
pub fn savings(s: &ShipParams, forward_n: f64) -> Savings {
    let v = s.speed_m_s;
    let r = resistance_n(s, v);
    let needed = r * v / s.transmission_efficiency;
    let saved = forward_n * v / s.transmission_efficiency;
    Savings {
        resistance_n: r,
        engine_power_needed_w: needed,
        propulsive_power_saved_w: forward_n * v,
        power_saved_w: saved,
        fuel_saved_kg_per_h: saved / 1e3 * s.sfoc_g_per_kwh / 1e3,
        engine_share: if needed > 0.0 { saved / needed } else { 0.0 },
    }
}

/// Fuel mode's answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FuelReport {
    /// Ship speed V, m/s.
    pub ship_speed_m_s: f64,
    /// The run flew ([`Standing::Flew`], two loops or more); else the numbers are None.
    pub status: Standing,
    pub loops: usize,
    /// Mean forward pull F, N.
    pub forward_mean_n: Option<f64>,
    /// Hull resistance R(V), N.
    pub resistance_n: f64,
    /// Engine power the hull needs without the kite, R(V)·V/η_T, W.
    pub engine_power_needed_w: f64,
    /// Propulsive power the kite gives, F·V, W.
    pub propulsive_power_saved_w: Option<f64>,
    /// Engine power saved, F·V/η_T, W.
    pub power_saved_w: Option<f64>,
    /// Fuel saved, power saved × SFOC, kg/h.
    pub fuel_saved_kg_per_h: Option<f64>,
    /// The same per day, kg/day.
    pub fuel_saved_kg_per_day: Option<f64>,
    /// Power saved over the power needed, –.
    pub engine_share: Option<f64>,
}

/// Fuel mode at `p`'s ship speed (one run).
pub fn fuel_mode(p: &Params) -> Result<FuelReport, ShipError> {
    keys::validate(p).map_err(|e| e.0[0].clone())?;
    check_point(p)?;
    let (f, status, loops) = forward_pull(p)?;
    let flew = status == Standing::Flew;
    let x = savings(&p.ship, f);
    let n = |x: f64| flew.then_some(x);
    Ok(FuelReport {
        ship_speed_m_s: p.ship.speed_m_s,
        status,
        loops,
        forward_mean_n: n(f),
        resistance_n: x.resistance_n,
        engine_power_needed_w: x.engine_power_needed_w,
        propulsive_power_saved_w: n(x.propulsive_power_saved_w),
        power_saved_w: n(x.power_saved_w),
        fuel_saved_kg_per_h: n(x.fuel_saved_kg_per_h),
        fuel_saved_kg_per_day: n(x.fuel_saved_kg_per_h * 24.0),
        engine_share: n(x.engine_share),
    })
}

/// The resistance point must be positive (the keys' ranges say so too; this names it when
/// a caller built the parameters by hand).
fn check_point(p: &Params) -> Result<(), ShipError> {
    for (key, x) in [
        ("ship.resistance_n", p.ship.resistance_n),
        ("ship.resistance_speed_m_s", p.ship.resistance_speed_m_s),
    ] {
        if !(x > 0.0 && x.is_finite()) {
            return Err(ParamError {
                key: key.into(),
                value: x.to_string(),
                message: "the resistance point must be positive; allowed > 0".into(),
            });
        }
    }
    Ok(())
}

/// One run of speed mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedIterate {
    /// Ship speed V of the run, m/s.
    pub speed_m_s: f64,
    /// The kite's mean forward pull at V, N.
    pub forward_mean_n: f64,
    /// Hull resistance R(V), N.
    pub resistance_n: f64,
    /// Engine thrust η_T P_B / V, N.
    pub thrust_n: f64,
    /// The balance thrust + F − R, N (the root-find's function).
    pub balance_n: f64,
    pub loops: usize,
}

/// Speed mode's answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpeedReport {
    /// Engine power held fixed, W.
    pub engine_power_w: f64,
    /// Speed without the kite, R(V) V = η_T P_B, m/s.
    pub speed_without_kite_m_s: f64,
    /// Speed with the kite: the iterate whose balance is smallest, m/s.
    pub speed_with_kite_m_s: f64,
    /// The same two in knots.
    pub speed_without_kite_kn: f64,
    pub speed_with_kite_kn: f64,
    /// The answer's run (also the last of `iterates` that matters).
    pub answer: SpeedIterate,
    /// Every run in order: the bracket's two ends first.
    pub iterates: Vec<SpeedIterate>,
}

/// The speed at which the engine alone drives the hull, R(V)·V = η_T P_B, m/s (bisection
/// on the monotone R(V)·V to 1e-9 of V).
pub fn speed_without_kite(p: &Params) -> f64 {
    let s = &p.ship;
    let pe = s.transmission_efficiency * s.engine_power_w;
    let (mut lo, mut hi) = (0.0, s.resistance_speed_m_s.max(1.0));
    while resistance_n(s, hi) * hi < pe && hi < 1e3 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if resistance_n(s, mid) * mid < pe {
            lo = mid
        } else {
            hi = mid
        }
        if hi - lo < 1e-9 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// Speed mode's iterate at V from its run's pull `f` (standing `standing`, `loops` loops):
/// the balance thrust + F − R, or why the run gives no pull to balance.
fn iterate(
    ship: &ShipParams,
    v: f64,
    (f, standing, loops): (f64, Standing, usize),
) -> Result<SpeedIterate, ShipError> {
    if standing != Standing::Flew {
        return Err(ParamError {
            key: "ship.speed_m_s".into(),
            value: v.to_string(),
            message: format!(
                "speed mode: the kite did not fly at this ship speed ({}, {loops} loops); no pull to balance",
                standing.as_str()
            ),
        });
    }
    let r = resistance_n(ship, v);
    let thrust = ship.transmission_efficiency * ship.engine_power_w / v;
    Ok(SpeedIterate {
        speed_m_s: v,
        forward_mean_n: f,
        resistance_n: r,
        thrust_n: thrust,
        balance_n: thrust + f - r,
        loops,
    })
}

/// Speed mode's root-find one run at a time, so that each run can go where runs go (a
/// thread, a worker): [`SpeedSearch::next_speed`] names the ship speed to fly next,
/// [`SpeedSearch::feed`] takes that run's pull. The bracket's two ends come first, then
/// the Illinois steps: a secant step inside the bracket, halving the stale end's weight
/// when the same end survives twice, so the bracket shrinks from both sides.
#[derive(Clone, Debug)]
pub struct SpeedSearch {
    ship: ShipParams,
    v0: f64,
    bracket: (f64, f64),
    iterates: Vec<SpeedIterate>,
    /// The bracket's ends and their (weighted) balances.
    ends: Option<(SpeedIterate, f64, SpeedIterate, f64)>,
    side: i8,
    done: bool,
}

impl SpeedSearch {
    /// The search for `p` on [`lo`, `hi`] m/s (None: 0.8 and 1.5 times the speed without
    /// the kite).
    pub fn new(p: &Params, bracket: Option<(f64, f64)>) -> Result<Self, ShipError> {
        keys::validate(p).map_err(|e| e.0[0].clone())?;
        check_point(p)?;
        let v0 = speed_without_kite(p);
        Ok(Self {
            ship: p.ship.clone(),
            v0,
            bracket: bracket.unwrap_or((0.8 * v0, 1.5 * v0)),
            iterates: Vec::new(),
            ends: None,
            side: 0,
            done: false,
        })
    }

    /// The speed without the kite, m/s.
    pub fn speed_without_kite_m_s(&self) -> f64 {
        self.v0
    }

    /// The runs so far, in order.
    pub fn iterates(&self) -> &[SpeedIterate] {
        &self.iterates
    }

    /// The ship speed to fly next, m/s (None: the search has its answer).
    pub fn next_speed(&mut self) -> Option<f64> {
        if self.done {
            return None;
        }
        let Some((a, fa, b, fb)) = self.ends else {
            return Some(match self.iterates.len() {
                0 => self.bracket.0,
                _ => self.bracket.1,
            });
        };
        let secants = self.iterates.len() - 2;
        if secants >= MAX_SPEED_ITERATES || (b.speed_m_s - a.speed_m_s).abs() < SPEED_TOLERANCE_M_S
        {
            self.done = true;
            return None;
        }
        Some((a.speed_m_s * fb - b.speed_m_s * fa) / (fb - fa))
    }

    /// The run at `v` gave mean forward pull `f` N with this standing and loops; the error
    /// names the run that did not fly, or a bracket whose ends' balances share their sign.
    pub fn feed(&mut self, v: f64, run: (f64, Standing, usize)) -> Result<(), ShipError> {
        let c = iterate(&self.ship, v, run)?;
        self.iterates.push(c);
        let Some((a, fa, b, fb)) = self.ends.as_mut() else {
            if let [a, b] = self.iterates[..] {
                if a.balance_n.signum() == b.balance_n.signum() {
                    let (lo, hi) = self.bracket;
                    return Err(ParamError {
                        key: "speed bracket".into(),
                        value: format!("[{lo}, {hi}] m/s"),
                        message: format!(
                            "speed mode: thrust + kite − resistance is {:.1} N at {lo} m/s and {:.1} N at {hi} m/s, the same sign: no root in the bracket; allowed a bracket where it changes sign",
                            a.balance_n, b.balance_n
                        ),
                    });
                }
                self.ends = Some((a, a.balance_n, b, b.balance_n));
            }
            return Ok(());
        };
        let step = self.iterates[self.iterates.len() - 2].speed_m_s - v;
        if c.balance_n.signum() == fb.signum() {
            (*b, *fb) = (c, c.balance_n);
            if self.side == -1 {
                *fa *= 0.5;
            }
            self.side = -1;
        } else {
            (*a, *fa) = (c, c.balance_n);
            if self.side == 1 {
                *fb *= 0.5;
            }
            self.side = 1;
        }
        if step.abs() < SPEED_TOLERANCE_M_S {
            self.done = true;
        }
        Ok(())
    }

    /// The answer once the search is done: the iterate whose balance is smallest.
    pub fn report(&self) -> Option<SpeedReport> {
        if !self.done {
            return None;
        }
        let answer = *self
            .iterates
            .iter()
            .min_by(|x, y| x.balance_n.abs().total_cmp(&y.balance_n.abs()))?;
        Some(SpeedReport {
            engine_power_w: self.ship.engine_power_w,
            speed_without_kite_m_s: self.v0,
            speed_with_kite_m_s: answer.speed_m_s,
            speed_without_kite_kn: self.v0 / KNOT_M_S,
            speed_with_kite_kn: answer.speed_m_s / KNOT_M_S,
            answer,
            iterates: self.iterates.clone(),
        })
    }
}

/// Speed mode: R(V) = η_T P_B / V + F(V) on the bracket [`lo`, `hi`] m/s (None: 0.8 and 1.5
/// times the speed without the kite), each iterate a run on this thread. The error names
/// `ship.speed_m_s`'s bracket when the balance has the same sign at both ends.
pub fn speed_mode(p: &Params, bracket: Option<(f64, f64)>) -> Result<SpeedReport, ShipError> {
    let mut search = SpeedSearch::new(p, bracket)?;
    while let Some(v) = search.next_speed() {
        let mut q = p.clone();
        q.ship.speed_m_s = v;
        search.feed(v, forward_pull(&q)?)?;
    }
    Ok(search.report().expect("a finished search has its answer"))
}
