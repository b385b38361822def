//! Parameter sweeps: one or two real-valued keys over a grid, each point flown in the chosen
//! directions and models, one row of statistics per run.
//!
//! The same spec drives `kiteloop sweep` (natively, in parallel with rayon, optionally one
//! shard of the grid) and the page's Explore tab (on the worker pool); a row is built from
//! the run's [`RunReport`], so it equals `kiteloop run` with the same settings bit for bit.

use super::keys;
use super::params::{Direction, Model, Params};
use super::report::RunReport;
use super::sweep_axis::err;
pub use super::sweep_axis::{Axis, SweepError, SweepPoint, MAX_AXIS_POINTS, MIN_AXIS_POINTS};
pub use super::sweep_row::{best, csv_header, edges, rows_csv, Edge, End, Metric, SweepRow};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Most grid points of a sweep (the product of its keys' point counts).
pub const MAX_GRID_POINTS: usize = 10_000;
/// Most keys varied at once.
pub const MAX_AXES: usize = 2;

/// The Explore tab's default run length, s: the shortest `sim.duration_s` (with
/// [`QUICK_DISCARD_S`]) whose mean traction is within 0.3 % of the 1000 s run's in every
/// paper case (`kiteloop study duration` measures it; docs/STUDIES.md).
pub const QUICK_DURATION_S: f64 = 30.0;
/// The discarded start of that run, s.
pub const QUICK_DISCARD_S: f64 = 10.0;
/// The run for slow loops and for loops that must be counted whole, s: every run on a
/// moving ship (its loops take up to about 17 s at 5 m/s, so the 30 s run averages one or
/// none) and every run of a polar (a placement needs
/// [`super::sweep_row::MIN_PLACEMENT_LOOPS`] whole loops, and a placement far from the
/// wind loops slowly even on a ship at rest). 80 s averaged hold two loops of the slowest
/// case and one spare; on a ship at 5 m/s the mean is within 0.3 % of the 1000 s run's from
/// 70 s on with 40 s discarded (`kiteloop study duration-ship`, docs/STUDIES.md).
pub const SLOW_LOOPS_DURATION_S: f64 = 120.0;
/// The discarded start of that run, s.
pub const SLOW_LOOPS_DISCARD_S: f64 = 40.0;

/// The quick run (duration, discard) of a sweep of runs like `p`, s: [`QUICK_DURATION_S`] on
/// a ship at rest, [`SLOW_LOOPS_DURATION_S`] on a moving one.
pub fn quick_run(p: &Params) -> (f64, f64) {
    // Any ship speed: the apparent wind weakens and the loops slow from the first m/s.
    if p.ship.speed_m_s != 0.0 {
        (SLOW_LOOPS_DURATION_S, SLOW_LOOPS_DISCARD_S)
    } else {
        (QUICK_DURATION_S, QUICK_DISCARD_S)
    }
}

/// One shard of a sweep, `I/N`: the rows whose index is I − 1 modulo N.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// 1-based.
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Parse `I/N` with 1 ≤ I ≤ N.
    pub fn parse(text: &str) -> Result<Self, SweepError> {
        let bad = || {
            SweepError(format!(
                "--shard {text}: expected I/N with whole numbers 1 ≤ I ≤ N (e.g. 2/4)"
            ))
        };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if count == 0 || index == 0 || index > count {
            return err(format!(
                "--shard {text}: shard {index} of {count} is out of range; allowed 1 ≤ I ≤ N"
            ));
        }
        Ok(Self { index, count })
    }

    /// Does row `i` belong to this shard? Rows are dealt out in turn, so every shard gets
    /// neighbouring points of similar cost.
    pub fn holds(&self, row: usize) -> bool {
        row % self.count == self.index - 1
    }
}

/// What to sweep: the keys, and the directions and models flown at each grid point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    pub axes: Vec<Axis>,
    pub directions: Vec<Direction>,
    pub models: Vec<Model>,
}

impl Default for SweepSpec {
    fn default() -> Self {
        Self {
            axes: Vec::new(),
            directions: vec![Direction::Down, Direction::Up],
            models: vec![Model::Seed],
        }
    }
}

impl SweepSpec {
    /// Check the keys (one or two, distinct, each per [`Axis::check`]), the grid size and
    /// that at least one direction and model is chosen.
    pub fn check(&self) -> Result<(), SweepError> {
        if self.axes.is_empty() || self.axes.len() > MAX_AXES {
            return err(format!(
                "--vary: {} keys given; a sweep varies one or two",
                self.axes.len()
            ));
        }
        for a in &self.axes {
            a.check()?;
        }
        if self.axes.len() == 2 && self.axes[0].key == self.axes[1].key {
            return err(format!("--vary {}: the same key twice", self.axes[0].key));
        }
        let grid = self.grid_points();
        if grid > MAX_GRID_POINTS {
            return err(format!(
                "--vary: a grid of {} points; allowed at most {MAX_GRID_POINTS}",
                self.axes
                    .iter()
                    .map(|a| a.n.to_string())
                    .collect::<Vec<_>>()
                    .join(" × ")
                    + &format!(" = {grid}")
            ));
        }
        if self.directions.is_empty() {
            return err("--directions: choose at least one of down, up");
        }
        if self.models.is_empty() {
            return err("--models: choose at least one of seed, houska-diehl");
        }
        Ok(())
    }

    /// Points of the key grid.
    pub fn grid_points(&self) -> usize {
        self.axes.iter().map(|a| a.n).product()
    }

    /// Rows of the whole sweep (grid points × models × directions).
    pub fn rows(&self) -> usize {
        self.grid_points() * self.models.len() * self.directions.len()
    }

    /// The varied keys, in order.
    pub fn keys(&self) -> Vec<String> {
        self.axes.iter().map(|a| a.key.clone()).collect()
    }

    /// Every run of the sweep on `base`, in row order (the first key varies slowest).
    /// `base` must not be changed by the keys the sweep sets for direction and model.
    pub fn points(&self, base: &Params) -> Result<Vec<SweepPoint>, SweepError> {
        self.check()?;
        let values: Vec<Vec<f64>> = self.axes.iter().map(Axis::values).collect();
        let mut out = Vec::with_capacity(self.rows());
        for g in 0..self.grid_points() {
            // Row-major: the last key varies fastest.
            let mut rest = g;
            let mut at = vec![0.0; self.axes.len()];
            for (k, v) in values.iter().enumerate().rev() {
                at[k] = v[rest % v.len()];
                rest /= v.len();
            }
            for &model in &self.models {
                for &direction in &self.directions {
                    let mut p = base.clone();
                    p.model = model;
                    p.path.direction = direction;
                    let set = self.axes.iter().zip(&at).try_for_each(|(a, &x)| {
                        keys::set(&mut p, &a.key, serde_json::Value::from(x))
                            .map_err(|e| e.to_string())
                    });
                    let params = set
                        .and_then(|()| keys::validate(&p).map_err(|e| e.to_string()))
                        .map(|()| p);
                    out.push(SweepPoint {
                        index: out.len(),
                        values: at.clone(),
                        direction,
                        model,
                        params,
                    });
                }
            }
        }
        Ok(out)
    }

    /// The spec as permalink pairs: one `vary=KEY:LO:HI:N` per key, then `directions` and
    /// `models` when not the default.
    pub fn to_link_pairs(&self) -> Vec<(String, String)> {
        let mut v: Vec<(String, String)> = self
            .axes
            .iter()
            .map(|a| ("vary".to_string(), a.to_link()))
            .collect();
        let d = Self::default();
        if self.directions != d.directions {
            v.push(("directions".into(), join(&self.directions, |x| x.as_str())));
        }
        if self.models != d.models {
            v.push(("models".into(), join(&self.models, |x| x.as_str())));
        }
        v
    }
}

fn join<T>(xs: &[T], f: impl Fn(&T) -> &'static str) -> String {
    xs.iter().map(f).collect::<Vec<_>>().join(",")
}

/// Parse a comma-separated list of directions (`down,up`).
pub fn parse_directions(text: &str) -> Result<Vec<Direction>, SweepError> {
    list(
        text,
        "--directions",
        |w| match w {
            "down" => Some(Direction::Down),
            "up" => Some(Direction::Up),
            _ => None,
        },
        "down, up",
    )
}

/// Parse a comma-separated list of models (`seed,houska-diehl`).
pub fn parse_models(text: &str) -> Result<Vec<Model>, SweepError> {
    list(
        text,
        "--models",
        |w| match w {
            "seed" => Some(Model::Seed),
            "houska-diehl" => Some(Model::HouskaDiehl),
            _ => None,
        },
        "seed, houska-diehl",
    )
}

fn list<T: PartialEq>(
    text: &str,
    flag: &str,
    word: impl Fn(&str) -> Option<T>,
    allowed: &str,
) -> Result<Vec<T>, SweepError> {
    let mut out = Vec::new();
    for w in text.split(',').map(str::trim).filter(|w| !w.is_empty()) {
        let x = word(w)
            .ok_or_else(|| SweepError(format!("{flag} {text}: {w:?} is not one of {allowed}")))?;
        if !out.contains(&x) {
            out.push(x);
        }
    }
    if out.is_empty() {
        return err(format!("{flag}: choose at least one of {allowed}"));
    }
    Ok(out)
}

/// A finished sweep as `kiteloop sweep --format json` prints it (and the page exports).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepReport {
    pub spec: SweepSpec,
    /// The shard these rows are, if not the whole sweep.
    pub shard: Option<Shard>,
    /// Parameters that differ from the defaults besides the varied keys (dotted keys).
    pub changed: BTreeMap<String, String>,
    pub rows: Vec<SweepRow>,
}

/// Run one point to its end, as `kiteloop run` does (the report's wall time is 0).
pub fn run_point(point: &SweepPoint, keys: &[String]) -> SweepRow {
    match &point.params {
        Err(e) => SweepRow::failed(point, keys, format!("invalid parameters: {e}")),
        Ok(p) => match super::Simulation::new(p.clone()) {
            Err(e) => SweepRow::failed(point, keys, format!("invalid parameters: {e}")),
            Ok(mut sim) => {
                let s = sim.run_to_end(|_| {}, |_| {});
                SweepRow::of_report(point, keys, &RunReport::new(p, &s, 0.0))
            }
        },
    }
}

/// Run `points` on `threads` threads with rayon (1: in order, in this thread), calling
/// `progress(done, total)` as each finishes. Rows come back in the points' order and are
/// the same whatever the thread count: each run is independent and deterministic.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_parallel(
    points: &[SweepPoint],
    keys: &[String],
    threads: usize,
    progress: impl Fn(usize, usize) + Sync,
) -> Vec<SweepRow> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let done = AtomicUsize::new(0);
    let one = |p: &SweepPoint| {
        let row = run_point(p, keys);
        progress(done.fetch_add(1, Ordering::Relaxed) + 1, points.len());
        row
    };
    if threads <= 1 {
        return points.iter().map(one).collect();
    }
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.install(|| points.par_iter().map(one).collect()),
        // No threads to be had: the same rows, one after the other.
        Err(_) => points.iter().map(one).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn spec(axes: &[&str]) -> SweepSpec {
        SweepSpec {
            axes: axes.iter().map(|a| Axis::parse(a).unwrap()).collect(),
            ..SweepSpec::default()
        }
    }

    #[test]
    fn a_moving_ship_gets_the_longer_quick_run() {
        let mut p = Params::default();
        assert_eq!(quick_run(&p), (QUICK_DURATION_S, QUICK_DISCARD_S));
        p.ship.speed_m_s = 5.0;
        assert_eq!(quick_run(&p), (SLOW_LOOPS_DURATION_S, SLOW_LOOPS_DISCARD_S));
    }

    #[test]
    fn axis_values_and_both_forms() {
        let a = Axis::parse("path.width_deg=20:60:9").unwrap();
        assert_eq!(a, Axis::parse("path.width_deg:20:60:9").unwrap());
        assert_eq!(
            a.values(),
            vec![20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0]
        );
        assert_eq!(Axis::parse(&a.to_link()).unwrap(), a);
        let b = Axis::parse("controller.kd=0.1:0.7:3").unwrap();
        assert_eq!(*b.values().last().unwrap(), 0.7);
        assert_eq!(a.unit(), "deg");
    }

    #[test]
    fn every_bad_axis_names_its_problem() {
        let cases = [
            ("path.points=3:10:4", "not a real-valued key"),
            ("path.direction=0:1:2", "not a real-valued key"),
            (
                "path.widht_deg=20:60:9",
                "unknown key (did you mean path.width_deg?)",
            ),
            ("path.width_deg=60:20:9", "LO 60 must be less than HI 20"),
            ("path.width_deg=20:20:9", "must be less than"),
            ("path.width_deg=20:60:1", "N = 1 points; allowed 2 to 200"),
            ("path.width_deg=20:60:201", "N = 201 points"),
            ("path.width_deg=20:60:x", "is not a whole number"),
            ("path.width_deg=a:60:9", "LO \"a\" is not a number"),
            ("path.width_deg=20:60", "three numbers"),
            ("path.width_deg=20:500:9", "HI 500: out of range"),
            ("path.width_deg", "expected KEY=LO:HI:N"),
        ];
        for (text, want) in cases {
            let e = Axis::parse(text).unwrap_err().0;
            assert!(e.contains(want), "{text}: {e}");
            assert!(e.contains("--vary"), "{text}: {e}");
        }
    }

    #[test]
    fn grid_expansion_row_order_and_limits() {
        let s = spec(&["path.width_deg=20:40:3", "path.height_deg=10:20:2"]);
        let pts = s.points(&Params::default()).unwrap();
        assert_eq!(s.rows(), 12);
        assert_eq!(pts.len(), 12);
        // The first key slowest, then model, then direction fastest.
        assert_eq!(pts[0].values, vec![20.0, 10.0]);
        assert_eq!(pts[1].values, vec![20.0, 10.0]);
        assert_eq!(
            (pts[0].direction, pts[1].direction),
            (Direction::Down, Direction::Up)
        );
        assert_eq!(pts[2].values, vec![20.0, 20.0]);
        assert_eq!(pts[11].values, vec![40.0, 20.0]);
        assert!(pts.iter().enumerate().all(|(i, p)| p.index == i));
        let p = pts[3].params.as_ref().unwrap();
        assert_eq!((p.path.width_deg, p.path.height_deg), (20.0, 20.0));
        assert_eq!(p.path.direction, Direction::Up);

        let big = spec(&["path.width_deg=20:60:101", "path.height_deg=5:25:100"]);
        let e = big.check().unwrap_err().0;
        assert!(
            e.contains("101 × 100 = 10100") && e.contains("at most 10000"),
            "{e}"
        );
        let same = spec(&["path.width_deg=20:60:3", "path.width_deg=20:60:3"]);
        assert!(same.check().unwrap_err().0.contains("the same key twice"));
        assert!(SweepSpec::default().check().is_err());
        let mut none = spec(&["path.width_deg=20:60:3"]);
        none.directions.clear();
        assert!(none.check().unwrap_err().0.contains("--directions"));
    }

    #[test]
    fn a_point_that_does_not_validate_is_a_row_with_its_reason() {
        // Height 60° around colatitude 70° leaves (0°, 90°): invalid at that point only.
        let s = spec(&["path.height_deg=10:59:2"]);
        let pts = s.points(&Params::default()).unwrap();
        assert!(pts[0].params.is_ok());
        let e = pts[3].params.as_ref().unwrap_err();
        assert!(e.contains("path.height_deg"), "{e}");
        let row = run_point(&pts[3], &s.keys());
        assert!(row.crashed && row.crash_reason.unwrap().contains("invalid parameters"));
    }

    #[test]
    fn shards_partition_the_rows() {
        assert_eq!(Shard::parse("2/4").unwrap(), Shard { index: 2, count: 4 });
        for bad in ["0/4", "5/4", "1/0", "x/2", "3", "-1/2"] {
            let e = Shard::parse(bad).unwrap_err().0;
            assert!(e.starts_with("--shard"), "{bad}: {e}");
        }
        let shards: Vec<Shard> = (1..=3).map(|i| Shard { index: i, count: 3 }).collect();
        for row in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.holds(row)).count(), 1);
        }
    }

    #[test]
    fn lists_links_csv_and_best() {
        assert_eq!(
            parse_directions("up, down,up").unwrap(),
            vec![Direction::Up, Direction::Down]
        );
        assert!(parse_models("seed,hd")
            .unwrap_err()
            .0
            .contains("\"hd\" is not one of"));
        let mut s = spec(&["path.width_deg=30:50:3"]);
        s.models = vec![Model::Seed, Model::HouskaDiehl];
        assert_eq!(
            s.to_link_pairs(),
            vec![
                ("vary".to_string(), "path.width_deg:30:50:3".to_string()),
                ("models".to_string(), "seed,houska-diehl".to_string())
            ]
        );
        let keys = s.keys();
        let pts = s.points(&Params::default()).unwrap();
        let mut rows: Vec<SweepRow> = pts
            .iter()
            .map(|p| SweepRow::failed(p, &keys, "a \"quoted\", reason".into()))
            .collect();
        assert_eq!(
            rows[0].to_csv(&keys),
            "0,30,down,seed,0,0,0,0,0,0,0,true,\"a \"\"quoted\"\", reason\",0,0"
        );
        assert_eq!(best(&rows, Metric::Mean), None);
        for (i, r) in rows.iter_mut().enumerate() {
            r.crashed = false;
            r.loops = 3;
            r.tracking_rms_m = Some(0.5);
            r.mean_traction_n = [1.0, 3.0, 2.0, 3.0][i % 4];
            r.del_n = [5.0, 4.0, 6.0, 4.0][i % 4];
        }
        assert_eq!(best(&rows, Metric::Mean).unwrap().index, 1);
        assert_eq!(best(&rows, Metric::Del).unwrap().index, 1);
        let csv = rows_csv(&keys, &rows);
        assert_eq!(csv.lines().count(), rows.len() + 1);
        assert!(csv.starts_with("index,path.width_deg,direction,model,mean_traction_n"));
    }
}
