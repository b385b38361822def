//! Challenges a teacher sends in a link (`challenge=…`): each is a start (parameter changes,
//! a different but reproducible one per group) and a goal checked on the run's
//! phase-averaged values over whole loops, never on a value of one instant.
//!
//! Two goals need a reference the core computes from the same model before the class
//! flies: the autopilot's own mean pull at the same settings ([`autopilot_mean_n`]), and
//! the lowest wind at which the autopilot still flies the figure ([`lowest_flying_wind`]).
//! Both fly the live run's discarded start and then whole loops, so they compare like with
//! like with what the class's run reports.

use super::live::live_params;
use super::{Params, PhaseStats, Simulation};
use serde::Serialize;
use serde_json::Value;

/// A challenge of the link's `challenge=` key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ChallengeId {
    /// Keep the kite flying for three figure-eights.
    ThreeLoops,
    /// Beat the autopilot's mean pull (flying by hand).
    BeatAutopilot,
    /// More than 1.0 kN forward with the wind at 80° to the course.
    Forward80,
    /// Find the lowest wind that still flies.
    LowestWind,
}

impl ChallengeId {
    pub const ALL: [ChallengeId; 4] = [
        ChallengeId::ThreeLoops,
        ChallengeId::BeatAutopilot,
        ChallengeId::Forward80,
        ChallengeId::LowestWind,
    ];

    /// Its name in a link and in the status.
    pub fn key(self) -> &'static str {
        match self {
            ChallengeId::ThreeLoops => "three-loops",
            ChallengeId::BeatAutopilot => "beat-autopilot",
            ChallengeId::Forward80 => "forward-80",
            ChallengeId::LowestWind => "lowest-wind",
        }
    }

    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.key() == key)
    }

    /// The parameters it starts from, for group `group` (None: the class's one start): a
    /// group's start differs from another's but is the same every time it opens. The
    /// wind's angle of [`ChallengeId::Forward80`] is the challenge itself, so the app
    /// locks it.
    pub fn start(self, group: Option<u32>) -> Vec<(&'static str, Value)> {
        let mut out = match self {
            ChallengeId::Forward80 => vec![("wind.angle_deg", Value::from(80.0))],
            _ => Vec::new(),
        };
        out.extend(group_start(group));
        out
    }

    /// Flown by hand: the autopilot gives the kite to the class (the page's "Fly it
    /// yourself").
    pub fn by_hand(self) -> bool {
        matches!(self, ChallengeId::ThreeLoops | ChallengeId::BeatAutopilot)
    }

    /// The parameter keys the app locks while the challenge runs.
    pub fn locked(self) -> &'static [&'static str] {
        match self {
            ChallengeId::Forward80 => &["wind.angle_deg"],
            _ => &[],
        }
    }
}

/// A group's own start, with or without a challenge: its wind, 6.0 to 8.0 m/s in steps of
/// 0.5, and its own gust pattern (none without a group).
pub fn group_start(group: Option<u32>) -> Vec<(&'static str, Value)> {
    group.map_or_else(Vec::new, |g| {
        vec![
            ("wind.seed", Value::from(g)),
            (
                "wind.speed_ref_m_s",
                Value::from(6.0 + 0.5 * f64::from(g % 5)),
            ),
        ]
    })
}

/// What a goal asks of the run's loop averages.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Goal {
    /// At least `loops` whole loops without a crash.
    Loops { loops: usize },
    /// A mean traction above `mean_n` (N) over at least `loops` whole loops.
    MeanAbove { mean_n: f64, loops: usize },
    /// A mean forward pull above `forward_n` (N) over at least `loops` whole loops.
    ForwardAbove { forward_n: f64, loops: usize },
    /// `loops` whole loops flown in a wind of at most `wind_m_s` (m/s at the reference
    /// height): the lowest the autopilot flies, `lowest_m_s`, plus the margin.
    WindBelow {
        wind_m_s: f64,
        lowest_m_s: f64,
        loops: usize,
    },
}

/// What a goal reads of the run: its loop averages, its wind and whether it crashed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunFacts {
    /// Whole loops in the phase average.
    pub loops: usize,
    pub crashed: bool,
    /// Mean of the phase-averaged traction, N.
    pub mean_traction_n: f64,
    /// Mean of the phase-averaged forward pull, N.
    pub forward_mean_n: f64,
    /// `wind.speed_ref_m_s` of the run, m/s.
    pub wind_m_s: f64,
}

/// Loops a mean must average before a goal on it counts (one loop's mean is noisy).
pub const MEAN_LOOPS: usize = 2;
/// How far above the lowest flying wind a run may be and still meet [`ChallengeId::LowestWind`], m/s.
pub const WIND_MARGIN_M_S: f64 = 0.5;
/// The resolution of [`lowest_flying_wind`]'s bisection, m/s.
pub const WIND_RESOLUTION_M_S: f64 = 0.1;
/// Seconds the references fly after the discarded start: a few whole loops of the
/// paper's kite (about 7 s each), fewer at a low wind.
const REFERENCE_S: f64 = 30.0;

impl Goal {
    /// True when `f` meets the goal.
    pub fn met(&self, f: &RunFacts) -> bool {
        if f.crashed {
            return false;
        }
        match *self {
            Goal::Loops { loops } => f.loops >= loops,
            Goal::MeanAbove { mean_n, loops } => f.loops >= loops && f.mean_traction_n > mean_n,
            Goal::ForwardAbove { forward_n, loops } => {
                f.loops >= loops && f.forward_mean_n > forward_n
            }
            Goal::WindBelow {
                wind_m_s, loops, ..
            } => f.loops >= loops && f.wind_m_s <= wind_m_s,
        }
    }
}

/// The goal of `id` for a class flying `params` (the references computed from them).
pub fn goal(id: ChallengeId, params: &Params) -> Goal {
    match id {
        ChallengeId::ThreeLoops => Goal::Loops { loops: 3 },
        ChallengeId::BeatAutopilot => Goal::MeanAbove {
            mean_n: autopilot_mean_n(params).unwrap_or(0.0),
            loops: MEAN_LOOPS,
        },
        ChallengeId::Forward80 => Goal::ForwardAbove {
            forward_n: 1000.0,
            loops: MEAN_LOOPS,
        },
        ChallengeId::LowestWind => {
            let lowest = lowest_flying_wind(params);
            Goal::WindBelow {
                wind_m_s: lowest + WIND_MARGIN_M_S,
                lowest_m_s: lowest,
                loops: MEAN_LOOPS,
            }
        }
    }
}

/// The autopilot's run of `params` as the live run flies it (its discarded start), then
/// [`REFERENCE_S`] more: its loop averages, or None if it crashed or averaged too few loops.
pub fn autopilot_stats(params: &Params) -> Option<PhaseStats> {
    let mut p = live_params(params);
    p.controller.enabled = true;
    p.sim.duration_s = p.sim.discard_s + REFERENCE_S;
    let mut sim = Simulation::new(p).ok()?;
    let s = sim.run_to_end(|_| {}, |_| {});
    if s.crashed.is_some() {
        return None;
    }
    s.stats.filter(|s| s.cycles >= MEAN_LOOPS)
}

/// The autopilot's phase-averaged mean traction at `params`' settings, N (None if it
/// does not fly them).
pub fn autopilot_mean_n(params: &Params) -> Option<f64> {
    autopilot_stats(params).map(|s| s.mean_n)
}

/// The lowest wind at the reference height (m/s) at which the autopilot flies whole loops
/// without crashing at `params`' other settings ([`WindSearch`] to its end).
pub fn lowest_flying_wind(params: &Params) -> f64 {
    let mut search = WindSearch::new(params);
    loop {
        if let Some(v) = search.probe() {
            return v;
        }
    }
}

/// The bisection behind [`lowest_flying_wind`], one flight a [`WindSearch::probe`], so a
/// page can spread it over frames: between 0.5 m/s and 20 m/s (20 m/s if nothing lower
/// flies), to [`WIND_RESOLUTION_M_S`].
#[derive(Clone, Debug)]
pub struct WindSearch {
    params: Params,
    lo: f64,
    hi: f64,
    /// Whether the lowest end was tried yet.
    tried_lo: bool,
}

impl WindSearch {
    pub fn new(params: &Params) -> Self {
        Self {
            params: params.clone(),
            lo: 0.5,
            hi: 20.0,
            tried_lo: false,
        }
    }

    /// How far the search is, in [0, 1].
    pub fn progress(&self) -> f64 {
        let steps = ((20.0 - 0.5) / WIND_RESOLUTION_M_S).log2().ceil() + 1.0;
        let done = ((20.0 - 0.5) / (self.hi - self.lo)).log2() + f64::from(u8::from(self.tried_lo));
        (done / steps).clamp(0.0, 1.0)
    }

    /// Fly one probe: the lowest flying wind once the search has ended.
    pub fn probe(&mut self) -> Option<f64> {
        let flies = |v: f64| {
            let mut p = self.params.clone();
            p.wind.speed_ref_m_s = v;
            autopilot_stats(&p).is_some()
        };
        if !self.tried_lo {
            self.tried_lo = true;
            if flies(self.lo) {
                return Some(self.lo);
            }
        } else if self.hi - self.lo > WIND_RESOLUTION_M_S {
            let mid = 0.5 * (self.lo + self.hi);
            if flies(mid) {
                self.hi = mid;
            } else {
                self.lo = mid;
            }
        }
        (self.hi - self.lo <= WIND_RESOLUTION_M_S).then_some(self.hi)
    }
}

/// A class's attempt at a challenge: its goal (worked out from the start's settings, the
/// lowest wind over several [`Attempt::track`]s), whether the run has met it (it stays met)
/// and whether the class has tried (a whole loop or a crash: a hidden answer may then open).
#[derive(Clone, Debug)]
pub struct Attempt {
    pub id: ChallengeId,
    /// None while [`Attempt::search`] works it out.
    pub goal: Option<Goal>,
    search: Option<WindSearch>,
    /// The autopilot's loop averages at the start's settings (the answers quote them).
    pub autopilot: Option<PhaseStats>,
    pub met: bool,
    pub tried: bool,
    /// The run's facts last tracked.
    pub facts: RunFacts,
}

impl Attempt {
    /// The attempt at `id` from the start `params`: the goals that need no search are
    /// known at once (one reference flight).
    pub fn new(id: ChallengeId, params: &Params) -> Self {
        let autopilot = autopilot_stats(params);
        let (goal, search) = match id {
            ChallengeId::LowestWind => (None, Some(WindSearch::new(params))),
            ChallengeId::BeatAutopilot => (
                Some(Goal::MeanAbove {
                    mean_n: autopilot.as_ref().map_or(0.0, |s| s.mean_n),
                    loops: MEAN_LOOPS,
                }),
                None,
            ),
            other => (Some(goal(other, params)), None),
        };
        Self {
            id,
            goal,
            search,
            autopilot,
            met: false,
            tried: false,
            facts: RunFacts::default(),
        }
    }

    /// How far the goal's search is, in [0, 1] (1 once the goal is known).
    pub fn progress(&self) -> f64 {
        self.search.as_ref().map_or(1.0, WindSearch::progress)
    }

    /// One frame: one more probe of the goal's search if it runs, then the run's `facts`
    /// checked against the goal.
    pub fn track(&mut self, facts: RunFacts) {
        if let Some(search) = &mut self.search {
            if let Some(lowest) = search.probe() {
                self.goal = Some(Goal::WindBelow {
                    wind_m_s: lowest + WIND_MARGIN_M_S,
                    lowest_m_s: lowest,
                    loops: MEAN_LOOPS,
                });
                self.search = None;
            }
        }
        self.tried |= facts.loops >= 1 || facts.crashed;
        self.met |= self.goal.is_some_and(|g| g.met(&facts));
        self.facts = facts;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_challenge_has_a_key_that_names_it_back() {
        for c in ChallengeId::ALL {
            assert_eq!(ChallengeId::from_key(c.key()), Some(c));
        }
        assert_eq!(ChallengeId::from_key("fly"), None);
    }

    #[test]
    fn a_goal_is_met_only_by_whole_loops_without_a_crash() {
        let g = Goal::ForwardAbove {
            forward_n: 1000.0,
            loops: 2,
        };
        let mut f = RunFacts {
            loops: 2,
            forward_mean_n: 1200.0,
            ..RunFacts::default()
        };
        assert!(g.met(&f));
        f.loops = 1;
        assert!(!g.met(&f), "one loop is not enough");
        f.loops = 3;
        f.crashed = true;
        assert!(!g.met(&f), "a crash meets nothing");
        assert!(Goal::Loops { loops: 3 }.met(&RunFacts {
            loops: 3,
            ..RunFacts::default()
        }));
    }

    #[test]
    fn groups_start_differently_but_the_same_each_time() {
        let a = ChallengeId::LowestWind.start(Some(1));
        let b = ChallengeId::LowestWind.start(Some(2));
        assert_ne!(a, b);
        assert_eq!(a, ChallengeId::LowestWind.start(Some(1)));
        assert!(ChallengeId::LowestWind.start(None).is_empty());
        assert_eq!(
            ChallengeId::Forward80.start(None),
            vec![("wind.angle_deg", Value::from(80.0))]
        );
    }

    #[test]
    fn the_autopilot_reference_is_its_own_loop_mean_and_beating_it_needs_more() {
        let p = Params::default();
        let mean = autopilot_mean_n(&p).expect("the defaults fly");
        // The same run as the live app flies, read back: its summary's mean.
        let mut q = live_params(&p);
        q.sim.duration_s = q.sim.discard_s + REFERENCE_S;
        let s = Simulation::new(q).unwrap().run_to_end(|_| {}, |_| {});
        assert_eq!(mean, s.stats.unwrap().mean_n);
        let g = goal(ChallengeId::BeatAutopilot, &p);
        let f = |m: f64| RunFacts {
            loops: 3,
            mean_traction_n: m,
            ..RunFacts::default()
        };
        assert!(!g.met(&f(mean)), "equalling is not beating");
        assert!(g.met(&f(mean + 1.0)));
    }

    #[test]
    fn an_attempt_finds_its_goal_then_ticks_once_met_and_stays_met() {
        let mut a = Attempt::new(ChallengeId::LowestWind, &Params::default());
        assert!(a.goal.is_none() && a.progress() < 1.0);
        let mut frames = 0;
        while a.goal.is_none() {
            a.track(RunFacts::default());
            frames += 1;
            assert!(frames < 20, "the search ends");
        }
        assert!(!a.met && !a.tried);
        let Some(Goal::WindBelow {
            wind_m_s,
            lowest_m_s,
            ..
        }) = a.goal
        else {
            panic!("{:?}", a.goal)
        };
        assert_eq!(lowest_m_s, lowest_flying_wind(&Params::default()));
        let run = |wind, loops| RunFacts {
            loops,
            wind_m_s: wind,
            ..RunFacts::default()
        };
        a.track(run(wind_m_s + 0.1, 5));
        assert!(!a.met && a.tried, "too much wind");
        a.track(run(wind_m_s, 2));
        assert!(a.met);
        a.track(run(9.0, 0));
        assert!(a.met, "stays met after a restart");
    }

    #[test]
    fn the_lowest_flying_wind_flies_and_a_little_less_does_not() {
        let p = Params::default();
        let v = lowest_flying_wind(&p);
        assert!(v > 0.5 && v < p.wind.speed_ref_m_s, "{v}");
        let at = |w: f64| {
            let mut q = p.clone();
            q.wind.speed_ref_m_s = w;
            autopilot_stats(&q).is_some()
        };
        assert!(at(v), "{v} m/s flies");
        assert!(
            !at(v - WIND_RESOLUTION_M_S),
            "{} m/s does not",
            v - WIND_RESOLUTION_M_S
        );
    }
}
