//! A sweep over seeds of the turbulence (`kiteloop sweep --seeds 1:20`): every grid point is
//! flown once per seed of `wind.seed`, the seed a varied column of its rows, and the rows of
//! one grid point, direction and model are summarised over the seeds by their mean and
//! spread ([`SeedSummary`]).
//!
//! Each seed is one realisation of the same turbulent wind (src/sim/turbulence.rs): the
//! spread over seeds is how much a run of this length depends on the particular gusts it
//! met, and the standard error of the mean over seeds (s.d. / √n, the seeds being
//! independent) says how well the seeds pin the expected value down.

use super::params::Params;
use super::sweep_axis::{err, SweepError, SweepPoint};
use super::sweep_row::SweepRow;
use serde::{Deserialize, Serialize};

/// The key a seed sweep varies.
pub const SEED_KEY: &str = "wind.seed";
/// Most seeds of one sweep.
pub const MAX_SEEDS: u32 = 1000;

/// The seeds `lo..=hi`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Seeds {
    pub lo: u32,
    pub hi: u32,
}

impl Seeds {
    /// Parse `A:B` (A ≤ B, both included) or a single seed `A`.
    pub fn parse(text: &str) -> Result<Self, SweepError> {
        let bad = || {
            SweepError(format!(
                "--seeds {text}: expected A:B with whole numbers 0 ≤ A ≤ B ≤ {} (e.g. 1:20), or one seed",
                u32::MAX
            ))
        };
        let num = |s: &str| s.trim().parse::<u32>().map_err(|_| bad());
        let (lo, hi) = match text.split_once(':') {
            Some((a, b)) => (num(a)?, num(b)?),
            None => {
                let a = num(text)?;
                (a, a)
            }
        };
        if lo > hi {
            return err(format!("--seeds {text}: A = {lo} must not exceed B = {hi}"));
        }
        let s = Self { lo, hi };
        if s.count() > MAX_SEEDS as usize {
            return err(format!(
                "--seeds {text}: {} seeds; allowed at most {MAX_SEEDS}",
                s.count()
            ));
        }
        Ok(s)
    }

    /// How many seeds.
    pub fn count(&self) -> usize {
        (self.hi - self.lo) as usize + 1
    }

    /// Every point once per seed (the seed varying fastest), with the seed as the last value
    /// (the column [`SEED_KEY`] after the spec's keys) and the rows renumbered.
    pub fn expand(&self, points: Vec<SweepPoint>) -> Vec<SweepPoint> {
        let mut out = Vec::with_capacity(points.len() * self.count());
        for p in points {
            for seed in self.lo..=self.hi {
                let mut q = p.clone();
                q.index = out.len();
                q.values.push(f64::from(seed));
                q.params = q.params.map(|mut params: Params| {
                    params.wind.seed = seed;
                    params
                });
                out.push(q);
            }
        }
        out
    }
}

/// Mean and spread of one quantity over seeds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub mean: f64,
    /// Sample standard deviation over the seeds (0 for one seed).
    pub sd: f64,
    /// Standard error of the mean, sd/√n.
    pub se: f64,
}

impl Spread {
    /// Of the values `x` (none: NaN).
    pub fn of(x: &[f64]) -> Self {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let sd = if x.len() > 1 {
            (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        Self {
            mean,
            sd,
            se: sd / n.sqrt(),
        }
    }
}

/// The rows of one grid point, direction and model over the seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeedSummary {
    /// The grid point's values (without the seed), in the spec's key order.
    pub values: Vec<(String, f64)>,
    pub direction: String,
    pub model: String,
    /// Seeds flown, and how many of them crashed or gave no loop.
    pub seeds: usize,
    pub failed: usize,
    /// Over the seeds that flew a loop: mean traction, N; amplitude, %; DEL, N.
    pub mean_traction_n: Spread,
    pub amplitude_pct: Spread,
    pub del_n: Spread,
}

/// Summaries of `rows` (of a seed sweep over `keys`, the spec's keys without the seed) per
/// grid point, direction and model, in row order.
pub fn summarise(rows: &[SweepRow], keys: &[String]) -> Vec<SeedSummary> {
    let mut out: Vec<(Vec<u64>, SeedSummary, Vec<&SweepRow>)> = Vec::new();
    for row in rows {
        let values: Vec<(String, f64)> = keys
            .iter()
            .map(|k| (k.clone(), row.values.get(k).copied().unwrap_or(f64::NAN)))
            .collect();
        let id: Vec<u64> = values.iter().map(|(_, v)| v.to_bits()).collect();
        let at = out
            .iter()
            .position(|(i, s, _)| *i == id && s.direction == row.direction && s.model == row.model);
        let at = at.unwrap_or_else(|| {
            out.push((
                id,
                SeedSummary {
                    values,
                    direction: row.direction.clone(),
                    model: row.model.clone(),
                    seeds: 0,
                    failed: 0,
                    mean_traction_n: Spread::of(&[]),
                    amplitude_pct: Spread::of(&[]),
                    del_n: Spread::of(&[]),
                },
                Vec::new(),
            ));
            out.len() - 1
        });
        out[at].2.push(row);
    }
    out.into_iter()
        .map(|(_, mut s, rows)| {
            let ok: Vec<&SweepRow> = rows
                .iter()
                .copied()
                .filter(|r| !r.crashed && r.loops > 0)
                .collect();
            s.seeds = rows.len();
            s.failed = rows.len() - ok.len();
            let of =
                |f: fn(&SweepRow) -> f64| Spread::of(&ok.iter().map(|r| f(r)).collect::<Vec<_>>());
            s.mean_traction_n = of(|r| r.mean_traction_n);
            s.amplitude_pct = of(|r| r.amplitude_pct);
            s.del_n = of(|r| r.del_n);
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::sweep::{Axis, SweepSpec};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn seeds_parse_and_name_their_problem() {
        assert_eq!(Seeds::parse("1:20").unwrap(), Seeds { lo: 1, hi: 20 });
        assert_eq!(Seeds::parse("1:20").unwrap().count(), 20);
        assert_eq!(Seeds::parse(" 7 ").unwrap(), Seeds { lo: 7, hi: 7 });
        for (bad, says) in [
            ("5:2", "must not exceed"),
            ("1.5:3", "whole numbers"),
            ("-1:3", "whole numbers"),
            ("a", "whole numbers"),
            ("0:5000", "at most 1000"),
        ] {
            let e = Seeds::parse(bad).unwrap_err().to_string();
            assert!(e.contains(bad) && e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn every_point_is_flown_per_seed_and_summarised() {
        let spec = SweepSpec {
            axes: vec![Axis::parse("wind.turbulence_intensity=0:0.1:2").unwrap()],
            directions: vec![crate::sim::Direction::Down],
            ..SweepSpec::default()
        };
        let base = crate::sim::params::tests::short();
        let points = Seeds { lo: 3, hi: 5 }.expand(spec.points(&base).unwrap());
        assert_eq!(points.len(), 6);
        let seeds: Vec<u32> = points
            .iter()
            .map(|p| p.params.as_ref().unwrap().wind.seed)
            .collect();
        assert_eq!(seeds, [3, 4, 5, 3, 4, 5]);
        assert!(points.iter().enumerate().all(|(i, p)| p.index == i));
        assert_eq!(points[4].values, [0.1, 4.0]);
        let mut keys = spec.keys();
        keys.push(SEED_KEY.into());
        let rows: Vec<SweepRow> = points
            .iter()
            .map(|p| crate::sim::sweep::run_point(p, &keys))
            .collect();
        assert_eq!(rows[1].values[SEED_KEY], 4.0);
        let s = summarise(&rows, &spec.keys());
        assert_eq!(s.len(), 2);
        assert_eq!((s[0].seeds, s[0].failed), (3, 0));
        // At intensity 0 the seed changes nothing; at 0.1 it does.
        assert_eq!(s[0].mean_traction_n.sd, 0.0);
        assert_eq!(s[0].mean_traction_n.mean, rows[0].mean_traction_n);
        assert!(s[1].mean_traction_n.sd > 0.0, "{:?}", s[1]);
        assert_eq!(
            s[1].values,
            [("wind.turbulence_intensity".to_string(), 0.1)]
        );
    }
}
