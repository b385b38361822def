//! Down-loops against up-loops: the paper's question as one verdict with its uncertainty.
//!
//! Both directions fly with otherwise identical parameters; the verdict compares their
//! phase-averaged mean traction (Table 4's "mean") and says whether the difference is larger
//! than twice its standard error. The standard error comes from the per-loop means of each
//! run ([`PhaseStats::standard_error_n`]); docs/MODEL.md, "Comparing two runs", gives the
//! formula and its caveat (consecutive loops are treated as independent).
//!
//! The verdict is data ([`Verdict`] with its [`Outcome`]); [`Verdict::english`] words it
//! for the CLI, and the page words the same numbers in its own language.

use super::numbers::fixed;
use super::params::{Direction, Params};
use super::phase::PhaseStats;
use super::report::RunReport;
use serde::{Deserialize, Serialize};

/// The difference must exceed this many standard errors before the verdict names a winner.
pub const SIGNIFICANCE_SE: f64 = 2.0;

/// One direction's numbers as the verdict and the page's status quote them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Side {
    /// Mean of the phase-averaged traction, N.
    pub mean_traction_n: f64,
    /// (max − min)/mean of the phase-averaged curve, %.
    pub amplitude_pct: f64,
    /// Loops averaged.
    pub cycles: usize,
    /// Damage-equivalent load of the lines, N (0 if not counted).
    #[serde(default)]
    pub del_n: f64,
}

impl Side {
    fn of(s: &PhaseStats) -> Self {
        Self {
            mean_traction_n: s.mean_n,
            amplitude_pct: s.amplitude_pct,
            cycles: s.cycles,
            del_n: s.del_n,
        }
    }
}

/// "a" or "an" before a number written with a decimal point, as read aloud ("an 8 %",
/// "an 11 %", "a 12 %").
pub fn article(number: &str) -> &'static str {
    let int = number.split('.').next().unwrap_or("");
    if int.starts_with('8') || int == "11" || int == "18" {
        "an"
    } else {
        "a"
    }
}

/// What the comparison concludes. The numbers it quotes beyond the two sides' are here;
/// the rest are the [`Verdict`]'s.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Outcome {
    /// A direction has not averaged a single loop yet.
    #[default]
    NoLoops,
    /// A direction has averaged fewer than two loops: no standard error yet.
    TooFewLoops,
    /// The difference is within [`SIGNIFICANCE_SE`] standard errors.
    Undecided,
    /// One direction pulls more, by more than [`SIGNIFICANCE_SE`] standard errors.
    Pulls {
        winner: Direction,
        /// The winner's mean over the loser's, minus 1, % (the stronger direction's margin
        /// over the weaker one's mean).
        margin_pct: f64,
        /// Standard error of `margin_pct`, %.
        margin_se_pct: f64,
        /// The winner's DEL over the loser's, minus 1, % (None while either is missing).
        fatigue_pct: Option<f64>,
    },
}

/// What a verdict compares.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// The line tension (Table 4's traction): the paper's question, full downwind.
    #[default]
    Traction,
    /// The line's forward pull on the ship, T sinΘ cosΦ ([`super::towing`]): what a ship
    /// gains when the wind is not from straight astern.
    Forward,
}

impl Quantity {
    /// The quantity a comparison at true wind angle `wind_angle_deg` is about: the traction
    /// full downwind (δ = 0, where it is the paper's question), else the forward pull.
    pub fn for_wind_angle(wind_angle_deg: f64) -> Self {
        if wind_angle_deg == 0.0 {
            Quantity::Traction
        } else {
            Quantity::Forward
        }
    }
}

/// The comparison of a down-loop run with an up-loop run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    /// What the means compared are of (the `Side` means then hold that quantity).
    #[serde(default)]
    pub quantity: Quantity,
    pub down: Side,
    pub up: Side,
    /// (mean_down − mean_up) / mean_up · 100, %: positive when down-loops pull more.
    pub difference_pct: f64,
    /// Standard error of `difference_pct`, % (None before both runs averaged two loops).
    pub standard_error_pct: Option<f64>,
    /// Loops averaged by the run with fewer.
    pub loops: usize,
    /// True when |difference| > [`SIGNIFICANCE_SE`] standard errors.
    pub distinguishable: bool,
    /// (DEL_down − DEL_up) / DEL_up · 100, %: positive when the down-loops tire the lines
    /// more (None until both runs counted cycles).
    #[serde(default)]
    pub del_difference_pct: Option<f64>,
    /// What the numbers say.
    #[serde(default)]
    pub outcome: Outcome,
}

impl Verdict {
    /// Decimals of the verdict's percentages ([`decimals_for`] its standard error).
    pub fn decimals(&self) -> usize {
        decimals_for(self.standard_error_pct.unwrap_or(0.0))
    }

    /// The verdict in one or two sentences a student can read aloud, in English (the CLI's).
    pub fn english(&self) -> String {
        let (d, u) = (&self.down, &self.up);
        let after = if d.cycles == u.cycles {
            let s = if self.loops == 1 { "" } else { "s" };
            format!("After {} loop{s} each", self.loops)
        } else {
            format!("After {} down-loops and {} up-loops", d.cycles, u.cycles)
        };
        let kn = |n: f64| fixed(n / 1e3, 3);
        let (noun, verb, unit) = match self.quantity {
            Quantity::Traction => ("traction", "pull", ""),
            Quantity::Forward => ("forward pull", "push the ship forward", " forward"),
        };
        let swing = format!(
            "their {noun} swings by {:.0} % vs {:.0} % of the mean",
            d.amplitude_pct, u.amplitude_pct
        );
        let k = self.decimals();
        match self.outcome {
            Outcome::NoLoops => {
                "Not a single loop averaged in both directions yet: keep flying.".into()
            }
            Outcome::TooFewLoops => format!(
                "{after}: too few loops to judge (two in each direction are needed); down-loops {} kN{unit}, up-loops {} kN{unit}.",
                kn(d.mean_traction_n),
                kn(u.mean_traction_n)
            ),
            Outcome::Undecided => format!(
                "{after}: down-loops and up-loops cannot be told apart yet ({} vs {} kN{unit}, a difference of {} % ± {:.k$} %, within twice its uncertainty); {swing}.",
                kn(d.mean_traction_n),
                kn(u.mean_traction_n),
                fixed(self.difference_pct, k),
                self.standard_error_pct.unwrap_or(0.0)
            ),
            Outcome::Pulls {
                winner,
                margin_pct,
                margin_se_pct,
                fatigue_pct,
            } => {
                let (win, lose, w, l) = match winner {
                    Direction::Down => ("down", "up", d, u),
                    Direction::Up => ("up", "down", u, d),
                };
                let fatigue = fatigue_pct.map_or(String::new(), |p| {
                    let x = format!("{:.1}", p.abs());
                    format!(
                        "; its lines see {} {x} % {} fatigue load (damage-equivalent load {:.3} vs {:.3} kN)",
                        article(&x),
                        if p >= 0.0 { "higher" } else { "lower" },
                        w.del_n / 1e3,
                        l.del_n / 1e3
                    )
                });
                format!(
                    "{after}: {win}-loops {verb} {margin_pct:.k$} % ± {margin_se_pct:.k$} % more than {lose}-loops ({} vs {} kN{unit}){fatigue}; {swing}.",
                    kn(w.mean_traction_n),
                    kn(l.mean_traction_n)
                )
            }
        }
    }
}

/// Decimals that show `se` with two significant digits (at least 2, at most 6): the
/// verdict's numbers use them (and the page's translations of it).
pub fn decimals_for(se: f64) -> usize {
    if !(se > 0.0 && se.is_finite()) {
        return 2;
    }
    (1.0 - se.log10().floor()).clamp(2.0, 6.0) as usize
}

/// Compare the down-loop run's statistics with the up-loop run's (None: before either
/// has averaged a loop).
///
/// With r = m_d/m_u − 1 (the difference as a fraction of the up-loops' mean) and the two
/// runs independent, the delta method gives
/// SE(r)² = SE_d²/m_u² + m_d²·SE_u²/m_u⁴.
pub fn verdict(down: Option<&PhaseStats>, up: Option<&PhaseStats>) -> Verdict {
    verdict_of(down, up, Quantity::Traction)
}

/// [`verdict`] of the statistics of `quantity`. For the forward pull, which may be
/// negative, the difference is taken over |mean_up| (so it is positive when the
/// down-loops push the ship forward more), with the same standard error.
pub fn verdict_of(
    down: Option<&PhaseStats>,
    up: Option<&PhaseStats>,
    quantity: Quantity,
) -> Verdict {
    let forward = quantity == Quantity::Forward;
    let (Some(d), Some(u)) = (down, up) else {
        return Verdict {
            down: down.map(Side::of).unwrap_or_default(),
            up: up.map(Side::of).unwrap_or_default(),
            quantity,
            outcome: Outcome::NoLoops,
            ..Default::default()
        };
    };
    let (md, mu) = (d.mean_n, u.mean_n);
    let difference_pct = if forward {
        (md / mu - 1.0) * 100.0 * mu.signum()
    } else {
        (md / mu - 1.0) * 100.0
    };
    let both_two = d.cycles >= 2 && u.cycles >= 2;
    let se_pct = both_two.then(|| {
        100.0
            * (d.standard_error_n.powi(2) / (mu * mu)
                + md * md * u.standard_error_n.powi(2) / mu.powi(4))
            .sqrt()
    });
    let loops = d.cycles.min(u.cycles);
    let distinguishable =
        se_pct.is_some_and(|se| difference_pct.abs() > SIGNIFICANCE_SE * se && se.is_finite());
    let outcome = match se_pct {
        None => Outcome::TooFewLoops,
        Some(_) if !distinguishable => Outcome::Undecided,
        Some(se) => {
            let (winner, margin_pct, w, l) = if difference_pct > 0.0 {
                (Direction::Down, difference_pct, d, u)
            } else {
                let pct = if forward {
                    (mu / md - 1.0) * 100.0 * md.signum()
                } else {
                    (mu / md - 1.0) * 100.0
                };
                (Direction::Up, pct, u, d)
            };
            Outcome::Pulls {
                winner,
                margin_pct,
                margin_se_pct: se * margin_pct.abs() / difference_pct.abs(),
                fatigue_pct: (w.del_n > 0.0 && l.del_n > 0.0)
                    .then(|| (w.del_n / l.del_n - 1.0) * 100.0),
            }
        }
    };
    Verdict {
        quantity,
        down: Side::of(d),
        up: Side::of(u),
        difference_pct,
        standard_error_pct: se_pct,
        loops,
        distinguishable,
        del_difference_pct: (d.del_n > 0.0 && u.del_n > 0.0)
            .then(|| (d.del_n / u.del_n - 1.0) * 100.0),
        outcome,
    }
}

/// The two runs' parameters: `base` flown as down-loops and as up-loops.
pub fn directions(base: &Params) -> [Params; 2] {
    [Direction::Down, Direction::Up].map(|d| {
        let mut p = base.clone();
        p.path.direction = d;
        p
    })
}

/// What `kiteloop compare --format json` prints.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CompareReport {
    /// What the verdict compares: the traction full downwind, else the forward pull.
    #[serde(default)]
    pub quantity: Quantity,
    pub down: RunReport,
    pub up: RunReport,
    pub difference_pct: f64,
    pub standard_error_pct: Option<f64>,
    pub loops: usize,
    /// (DEL_down − DEL_up) / DEL_up · 100, % (None without counted cycles).
    #[serde(default)]
    pub del_difference_pct: Option<f64>,
    /// What the numbers say ([`Verdict::outcome`]).
    #[serde(default)]
    pub outcome: Outcome,
    /// [`Verdict::english`], for readers of the JSON.
    pub verdict: String,
}

impl CompareReport {
    /// The comparison of two finished runs.
    pub fn new(down: RunReport, up: RunReport) -> Self {
        let v = Self::judge(&down, &up);
        Self {
            quantity: v.quantity,
            down,
            up,
            difference_pct: v.difference_pct,
            standard_error_pct: v.standard_error_pct,
            loops: v.loops,
            del_difference_pct: v.del_difference_pct,
            outcome: v.outcome,
            verdict: v.english(),
        }
    }

    /// The verdict of the two runs, as data.
    pub fn judged(&self) -> Verdict {
        Self::judge(&self.down, &self.up)
    }

    /// The verdict of two runs: on the traction full downwind, else on the forward pull.
    fn judge(down: &RunReport, up: &RunReport) -> Verdict {
        let quantity = Quantity::for_wind_angle(down.towing.wind_angle_deg);
        let stats = |r: &RunReport| {
            r.stats().map(|s| match quantity {
                Quantity::Traction => s,
                Quantity::Forward => r.towing.forward_stats(&s),
            })
        };
        verdict_of(stats(down).as_ref(), stats(up).as_ref(), quantity)
    }
}

impl CompareReport {
    /// Plain text: each run's numbers side by side, then the verdict.
    pub fn to_text(&self) -> String {
        let (d, u) = (&self.down, &self.up);
        let mut t = format!("{:<22} {:>12} {:>12}\n", "", "down-loops", "up-loops");
        let rows: [(&str, f64, f64, usize); 10] = [
            (
                "mean traction, kN",
                d.mean_traction_n / 1e3,
                u.mean_traction_n / 1e3,
                3,
            ),
            (
                "max traction, kN",
                d.max_traction_n / 1e3,
                u.max_traction_n / 1e3,
                3,
            ),
            (
                "min traction, kN",
                d.min_traction_n / 1e3,
                u.min_traction_n / 1e3,
                3,
            ),
            ("amplitude, %", d.amplitude_pct, u.amplitude_pct, 1),
            ("period, s", d.period_s, u.period_s, 2),
            ("DEL, kN", d.del_n / 1e3, u.del_n / 1e3, 3),
            ("loops", d.cycles as f64, u.cycles as f64, 0),
            (
                "mean forward, kN",
                d.towing.forward_mean_n / 1e3,
                u.towing.forward_mean_n / 1e3,
                3,
            ),
            (
                "mean sideways, kN",
                d.towing.side_mean_n / 1e3,
                u.towing.side_mean_n / 1e3,
                3,
            ),
            (
                "heeling moment, kN·m",
                d.towing.heel_moment_mean_nm / 1e3,
                u.towing.heel_moment_mean_nm / 1e3,
                3,
            ),
        ];
        for (name, a, b, k) in rows {
            t += &format!("{name:<22} {:>12} {:>12}\n", fixed(a, k), fixed(b, k));
        }
        for (dir, r) in [("down", d), ("up", u)] {
            if let Some(c) = &r.crashed {
                t += &format!(
                    "the {dir}-loop run crashed at {:.1} s: {}\n",
                    c.time_s,
                    c.reason_english()
                );
            }
        }
        t + &self.judged().english() + "\n"
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn stats(mean: f64, se: f64, amp: f64, cycles: usize) -> PhaseStats {
        PhaseStats {
            mean_n: mean,
            max_n: mean,
            min_n: mean,
            amplitude_n: 0.0,
            amplitude_pct: amp,
            period_s: 10.0,
            cycles,
            loop_mean_sd_n: se * (cycles as f64).sqrt(),
            standard_error_n: se,
            del_n: 0.0,
            rainflow_cycles: 0.0,
        }
    }

    #[test]
    fn the_winners_fatigue_load_is_quoted_with_its_article() {
        let with_del = |mean, del| PhaseStats {
            del_n: del,
            ..stats(mean, 0.1, 80.0, 20)
        };
        let v = verdict(
            Some(&with_del(1711.0, 540.0)),
            Some(&with_del(1706.0, 500.0)),
        );
        assert!(
            v.english().contains("more than up-loops (1.711 vs 1.706 kN); its lines see an 8.0 % higher fatigue load (damage-equivalent load 0.540 vs 0.500 kN); their"),
            "{}",
            v.english()
        );
        assert!((v.del_difference_pct.unwrap() - 8.0).abs() < 1e-12);
        let v = verdict(
            Some(&with_del(1700.0, 600.0)),
            Some(&with_del(1717.0, 500.0)),
        );
        assert!(
            v.english()
                .contains("its lines see a 16.7 % lower fatigue load"),
            "{}",
            v.english()
        );
        assert_eq!(article("11.0"), "an");
        assert_eq!(article("110.0"), "a");
    }

    #[test]
    fn names_the_stronger_direction_with_its_uncertainty() {
        let v = verdict(
            Some(&stats(1711.0, 0.3, 85.2, 42)),
            Some(&stats(1706.0, 0.4, 104.9, 42)),
        );
        assert!(v.distinguishable);
        assert!((v.difference_pct - (1711.0 / 1706.0 - 1.0) * 100.0).abs() < 1e-12);
        let se = v.standard_error_pct.unwrap();
        let want = 100.0
            * ((0.3f64 / 1706.0).powi(2) + (1711.0f64 * 0.4 / 1706.0f64.powi(2)).powi(2)).sqrt();
        assert!((se - want).abs() < 1e-12);
        assert_eq!(
            v.english(),
            "After 42 loops each: down-loops pull 0.293 % ± 0.029 % more than up-loops (1.711 vs 1.706 kN); their traction swings by 85 % vs 105 % of the mean."
        );
    }

    #[test]
    fn undecided_within_two_standard_errors_and_up_wins_when_larger() {
        let v = verdict(
            Some(&stats(1700.0, 3.0, 80.0, 10)),
            Some(&stats(1702.0, 3.0, 90.0, 10)),
        );
        assert!(!v.distinguishable);
        assert!(
            v.english().contains("cannot be told apart yet"),
            "{}",
            v.english()
        );
        let v = verdict(
            Some(&stats(1700.0, 0.1, 80.0, 10)),
            Some(&stats(1717.0, 0.1, 90.0, 11)),
        );
        assert!(v.distinguishable && v.difference_pct < 0.0);
        assert!(
            v.english()
                .starts_with("After 10 down-loops and 11 up-loops: up-loops pull 1.00"),
            "{}",
            v.english()
        );
        assert_eq!(v.loops, 10);
    }

    #[test]
    fn the_forward_verdict_says_forward_and_keeps_its_sign_for_a_backward_pull() {
        assert_eq!(Quantity::for_wind_angle(0.0), Quantity::Traction);
        assert_eq!(Quantity::for_wind_angle(-30.0), Quantity::Forward);
        let v = verdict_of(
            Some(&stats(1100.0, 0.3, 85.2, 42)),
            Some(&stats(1000.0, 0.4, 104.9, 42)),
            Quantity::Forward,
        );
        assert_eq!(v.quantity, Quantity::Forward);
        assert!(
            v.english()
                .starts_with("After 42 loops each: down-loops push the ship forward 10.0"),
            "{}",
            v.english()
        );
        assert!(v.english().contains("kN forward)") && v.english().contains("forward pull swings"));
        // Both backward: −100 N beats −200 N, by 50 % of the larger backward pull.
        let v = verdict_of(
            Some(&stats(-200.0, 0.3, 85.2, 42)),
            Some(&stats(-100.0, 0.4, 104.9, 42)),
            Quantity::Forward,
        );
        assert!(v.difference_pct < 0.0, "{}", v.difference_pct);
        assert!((v.difference_pct + 100.0).abs() < 1e-9);
        assert!(
            v.english().contains("up-loops push the ship forward 50.0"),
            "{}",
            v.english()
        );
    }

    #[test]
    fn too_few_loops() {
        let v = verdict(
            Some(&stats(1700.0, 0.0, 80.0, 1)),
            Some(&stats(1702.0, 0.0, 90.0, 3)),
        );
        assert_eq!(v.standard_error_pct, None);
        assert!(!v.distinguishable);
        assert!(v.english().contains("too few loops"), "{}", v.english());
        let v = verdict(None, Some(&stats(1702.0, 0.0, 90.0, 3)));
        assert_eq!(v.up.cycles, 3);
        assert!(v.english().starts_with("Not a single loop"));
    }
}
