//! Force polars: the pull a kite gives the ship at each true wind angle δ, as ship-kite
//! studies present it (mean propulsive force against wind angle), per direction and model,
//! optionally with the placement of the figure that gives the most forward pull.
//!
//! A polar is a sweep ([`super::sweep`]) of `wind.angle_deg`, and with `best` of one more
//! real-valued key (the placement, e.g. `path.offset_azimuth_deg`): [`PolarSpec::points`]
//! lists its runs as plain parameter sets, so the page can run them on its worker pool as
//! a batch job exactly as the Explore tab runs a sweep, and `kiteloop polar` runs them with
//! rayon. Each run's [`SweepRow`] is built from its [`super::report::RunReport`], so it
//! equals `kiteloop run` bit for bit; [`polar_rows`] then keeps, per angle, model and
//! direction, that row (or with `best` the placement with the largest mean forward pull).
//! A group in which no run flew is a row marked `flew: false` with no numbers: never a 0.

mod rings;
pub use rings::Rings;

use super::keys::{self, Kind};
use super::params::{Direction, Model, Params};
use super::sweep::{Axis, Shard, SweepError, SweepPoint, SweepRow, SweepSpec};
use super::sweep_row::{Standing, MIN_PLACEMENT_LOOPS};

/// A run counts as a placement that flew.
fn placed(r: &SweepRow) -> bool {
    r.standing(MIN_PLACEMENT_LOOPS) == Standing::Flew
}
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The key a polar varies around the ship.
pub const ANGLE_KEY: &str = "wind.angle_deg";

fn err<T>(msg: String) -> Result<T, SweepError> {
    Err(SweepError(msg))
}

/// What to fly: the wind angles, the placements tried at each (if any), and the
/// directions and models.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolarSpec {
    /// `wind.angle_deg` from `lo` to `hi` in `n` points.
    pub angles: Axis,
    /// The placement key and its values tried at each angle; None: the base placement.
    pub best: Option<Axis>,
    pub directions: Vec<Direction>,
    pub models: Vec<Model>,
}

/// Parse the numbers of `LO:HI:N` for `flag` (naming it in every error).
fn range(flag: &str, text: &str) -> Result<(f64, f64, usize), SweepError> {
    let parts: Vec<&str> = text.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return err(format!("{flag} {text}: expected LO:HI:N (three numbers)"));
    };
    let num = |what: &str, s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| SweepError(format!("{flag} {text}: {what} {s:?} is not a number")))
    };
    let n = n.trim().parse::<usize>().map_err(|_| {
        SweepError(format!(
            "{flag} {text}: N {n:?} is not a whole number; allowed {} to {}",
            super::sweep::MIN_AXIS_POINTS,
            super::sweep::MAX_AXIS_POINTS
        ))
    })?;
    Ok((num("LO", lo)?, num("HI", hi)?, n))
}

/// An [`Axis::check`] error reworded for `flag`.
fn checked(axis: Axis, flag: &str) -> Result<Axis, SweepError> {
    axis.check()
        .map(|()| axis.clone())
        .map_err(|e| SweepError(e.0.replacen("--vary", flag, 1)))
}

impl PolarSpec {
    /// Parse `--wind-angles LO:HI:N`: degrees in [−180, 180], LO < HI, N ≥ 2.
    pub fn parse_angles(text: &str) -> Result<Axis, SweepError> {
        let (lo, hi, n) = range("--wind-angles", text)?;
        checked(
            Axis {
                key: ANGLE_KEY.into(),
                lo,
                hi,
                n,
            },
            "--wind-angles",
        )
    }

    /// Parse `--best KEY=LO:HI:N`: a real-valued key other than the wind angle.
    pub fn parse_best(text: &str) -> Result<Axis, SweepError> {
        let Some((key, r)) = text.split_once('=') else {
            return err(format!("--best {text}: expected KEY=LO:HI:N"));
        };
        let key = key.trim();
        if key == ANGLE_KEY {
            return err(format!(
                "--best {key}: the polar varies the wind angle itself (--wind-angles)"
            ));
        }
        if let Some(s) = keys::spec(key) {
            if !matches!(s.kind, Kind::Real { .. }) {
                return err(format!(
                    "--best {key}: not a real-valued key (it takes {}); a placement must be a real-valued key such as path.offset_azimuth_deg",
                    s.kind.describe()
                ));
            }
        }
        let (lo, hi, n) = range("--best", r)?;
        checked(
            Axis {
                key: key.into(),
                lo,
                hi,
                n,
            },
            "--best",
        )
    }

    /// The sweep the polar is: the wind angle, then the placement key.
    pub fn sweep(&self) -> SweepSpec {
        SweepSpec {
            axes: std::iter::once(self.angles.clone())
                .chain(self.best.clone())
                .collect(),
            directions: self.directions.clone(),
            models: self.models.clone(),
        }
    }

    /// Check everything [`SweepSpec::check`] does, and that the angle axis is the wind's.
    pub fn check(&self) -> Result<(), SweepError> {
        if self.angles.key != ANGLE_KEY {
            return err(format!("--wind-angles: the axis must be {ANGLE_KEY}"));
        }
        checked(self.angles.clone(), "--wind-angles")?;
        if let Some(b) = &self.best {
            checked(b.clone(), "--best")?;
        }
        self.sweep().check()
    }

    /// Placements tried per angle (1 without `best`).
    pub fn placements(&self) -> usize {
        self.best.as_ref().map_or(1, |b| b.n)
    }

    /// Rows of the polar: angles × models × directions.
    pub fn groups(&self) -> usize {
        self.angles.n * self.models.len() * self.directions.len()
    }

    /// The polar row (group) a run of the sweep belongs to.
    pub fn group_of(&self, point_index: usize) -> usize {
        let per = self.models.len() * self.directions.len();
        let grid = point_index / per;
        (grid / self.placements()) * per + point_index % per
    }

    /// Every run of the polar on `base` (as [`SweepSpec::points`]: plain parameter sets),
    /// keeping those of the groups `shard` holds (all placements of a group stay together,
    /// so each shard picks its groups' best placements itself).
    pub fn points(
        &self,
        base: &Params,
        shard: Option<Shard>,
    ) -> Result<Vec<SweepPoint>, SweepError> {
        self.check()?;
        let pts = self.sweep().points(base)?;
        Ok(pts
            .into_iter()
            .filter(|p| shard.is_none_or(|s| s.holds(self.group_of(p.index))))
            .collect())
    }
}

/// One row of a polar: an angle, a direction and a model, with the chosen run's numbers.
/// `None` numbers mean no flight (every run of the group crashed or averaged no loop).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolarRow {
    /// Group index: (angle · models + model) · directions + direction.
    pub index: usize,
    /// True wind angle δ to the course, deg (0: full downwind).
    pub wind_angle_deg: f64,
    pub direction: Direction,
    pub model: Model,
    /// The placement key's value of the chosen run (None without `best`).
    pub placement: Option<f64>,
    /// The chosen run's index in the sweep's rows.
    pub run: usize,
    /// A run of the group flew its figure ([`Standing::Flew`]: no crash, at least
    /// [`MIN_PLACEMENT_LOOPS`] loops, tracking within its limit).
    pub flew: bool,
    /// How the chosen run ended (when none flew, the first run's standing).
    pub status: Standing,
    /// Mean forward pull on the ship T sinΘ cosΦ, N.
    pub forward_mean_n: Option<f64>,
    /// Mean sideways pull to port T sinΘ sinΦ, N.
    pub side_mean_n: Option<f64>,
    /// Mean upward pull T cosΘ, N.
    pub up_mean_n: Option<f64>,
    /// Mean line tension, N.
    pub mean_traction_n: Option<f64>,
    /// Mean heeling moment, N·m.
    pub heel_moment_mean_nm: Option<f64>,
    /// Damage-equivalent load of the line, N.
    pub del_n: Option<f64>,
    /// Mean of the quasi-steady crosswind law, N.
    pub theory_mean_n: Option<f64>,
    /// Loops averaged by the chosen run.
    pub loops: usize,
    /// The chosen run's tracking RMS after the discarded start, m: how closely the
    /// averaged loops followed the figure.
    #[serde(default)]
    pub tracking_rms_m: Option<f64>,
    /// The tracking RMS above which a run does not count, m (2 % of the line's length).
    #[serde(default = "super::sweep_row::paper_tracking_limit_m")]
    pub tracking_limit_m: f64,
    /// Runs of the group that did not fly, of `placements` tried.
    pub failed_runs: usize,
    pub placements: usize,
}

impl PolarRow {
    fn of(index: usize, row: &SweepRow, spec: &PolarSpec, failed: usize) -> Self {
        let status = row.standing(MIN_PLACEMENT_LOOPS);
        let flew = status == Standing::Flew;
        let n = |x: f64| flew.then_some(x);
        Self {
            index,
            wind_angle_deg: row.values[ANGLE_KEY],
            direction: spec.directions[index % spec.directions.len()],
            model: spec.models[(index / spec.directions.len()) % spec.models.len()],
            placement: spec.best.as_ref().map(|b| row.values[&b.key]),
            run: row.index,
            flew,
            status,
            forward_mean_n: n(row.forward_mean_n),
            side_mean_n: n(row.side_mean_n),
            up_mean_n: n(row.up_mean_n),
            mean_traction_n: n(row.mean_traction_n),
            heel_moment_mean_nm: n(row.heel_moment_mean_nm),
            del_n: n(row.del_n),
            theory_mean_n: n(row.theory_mean_n),
            loops: row.loops,
            tracking_rms_m: row.tracking_rms_m,
            tracking_limit_m: row.tracking_limit_m,
            failed_runs: failed,
            placements: spec.placements(),
        }
    }
}

/// The polar's rows from its runs' rows (any subset, e.g. one shard's, in any order): per
/// group, the run with the largest mean forward pull among those that flew (ties: the
/// first), or, when none flew, the run that averaged the most loops (ties: the first), so
/// that the row says how close it came (too few loops, off its figure, or a crash). Rows in
/// group order.
pub fn polar_rows(spec: &PolarSpec, runs: &[SweepRow]) -> Vec<PolarRow> {
    let mut groups: BTreeMap<usize, Vec<&SweepRow>> = BTreeMap::new();
    for r in runs {
        groups.entry(spec.group_of(r.index)).or_default().push(r);
    }
    groups
        .into_iter()
        .map(|(g, mut rs)| {
            rs.sort_by_key(|r| r.index);
            let failed = rs.iter().filter(|r| !placed(r)).count();
            let best = rs
                .iter()
                .filter(|r| placed(r))
                .fold(None::<&SweepRow>, |b, r| match b {
                    Some(b) if r.forward_mean_n <= b.forward_mean_n => Some(b),
                    _ => Some(r),
                })
                .unwrap_or_else(|| {
                    rs.iter()
                        .fold(rs[0], |b, r| if r.loops > b.loops { r } else { b })
                });
            PolarRow::of(g, best, spec, failed)
        })
        .collect()
}

/// Down-loops against up-loops at one angle and model, both flown at the same placement:
/// the placement's effect taken out of the comparison. Each direction's best placement
/// (the polar's rows) can differ, and where they do, "down − up" of the rows mixes the
/// direction with the placement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CommonPlacement {
    pub wind_angle_deg: f64,
    pub model: Model,
    /// The placement where both directions flew with the largest mean of their forward
    /// pulls (None without `best`: the base placement); no value when at no placement did
    /// both fly.
    pub placement: Option<f64>,
    /// Both directions flew at a common placement.
    pub flew: bool,
    /// Mean forward pull there, down-loops and up-loops, N.
    pub down_forward_mean_n: Option<f64>,
    pub up_forward_mean_n: Option<f64>,
    /// Loops averaged there, down and up.
    pub down_loops: usize,
    pub up_loops: usize,
}

impl CommonPlacement {
    /// Down − up forward pull at the common placement, N.
    pub fn down_minus_up_n(&self) -> Option<f64> {
        Some(self.down_forward_mean_n? - self.up_forward_mean_n?)
    }
}

/// For every angle and model of a polar flown in both directions, the two directions at
/// their best common placement ([`CommonPlacement`]); empty unless the spec has both.
pub fn common_placements(spec: &PolarSpec, runs: &[SweepRow]) -> Vec<CommonPlacement> {
    let (Some(di), Some(ui)) = (
        spec.directions.iter().position(|d| *d == Direction::Down),
        spec.directions.iter().position(|d| *d == Direction::Up),
    ) else {
        return Vec::new();
    };
    let nd = spec.directions.len();
    let per_grid = spec.models.len() * nd;
    let by_index: BTreeMap<usize, &SweepRow> = runs.iter().map(|r| (r.index, r)).collect();
    let mut out = Vec::new();
    for (a, &angle) in spec.angles.values().iter().enumerate() {
        for (m, &model) in spec.models.iter().enumerate() {
            let pairs = (0..spec.placements()).filter_map(|k| {
                let base = (a * spec.placements() + k) * per_grid + m * nd;
                let (d, u) = (by_index.get(&(base + di))?, by_index.get(&(base + ui))?);
                (placed(d) && placed(u)).then_some((*d, *u))
            });
            let best = pairs.fold(None::<(&SweepRow, &SweepRow)>, |b, (d, u)| match b {
                Some((bd, bu))
                    if d.forward_mean_n + u.forward_mean_n
                        <= bd.forward_mean_n + bu.forward_mean_n =>
                {
                    Some((bd, bu))
                }
                _ => Some((d, u)),
            });
            out.push(CommonPlacement {
                wind_angle_deg: angle,
                model,
                placement: best.and_then(|(d, _)| spec.best.as_ref().map(|b| d.values[&b.key])),
                flew: best.is_some(),
                down_forward_mean_n: best.map(|(d, _)| d.forward_mean_n),
                up_forward_mean_n: best.map(|(_, u)| u.forward_mean_n),
                down_loops: best.map_or(0, |(d, _)| d.loops),
                up_loops: best.map_or(0, |(_, u)| u.loops),
            });
        }
    }
    out
}

/// A finished polar as `kiteloop polar --format json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolarReport {
    pub spec: PolarSpec,
    /// The shard these rows are, if not the whole polar.
    pub shard: Option<Shard>,
    /// Parameters that differ from the defaults (dotted keys), besides the varied ones.
    pub changed: BTreeMap<String, String>,
    pub rows: Vec<PolarRow>,
    /// Down against up at a common placement, per angle and model.
    #[serde(default)]
    pub common: Vec<CommonPlacement>,
    /// Every run flown, as sweep rows (with `best`: every placement).
    pub runs: Vec<SweepRow>,
}

/// The CSV header of polar rows.
pub const CSV_HEADER: &str = "index,wind_angle_deg,direction,model,placement,flew,forward_mean_n,side_mean_n,up_mean_n,mean_traction_n,heel_moment_mean_nm,del_n,theory_mean_n,loops,failed_runs,placements,status,run,tracking_rms_m";

/// The rows as CSV, header first; numbers in Rust's shortest round-trip form, an empty
/// field where there is none (no flight, no placement).
pub fn rows_csv(rows: &[PolarRow]) -> String {
    let o = |x: Option<f64>| x.map_or(String::new(), |v| v.to_string());
    let mut s = String::from(CSV_HEADER) + "\n";
    for r in rows {
        s += &format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            r.index,
            r.wind_angle_deg,
            r.direction.as_str(),
            r.model.as_str(),
            o(r.placement),
            r.flew,
            o(r.forward_mean_n),
            o(r.side_mean_n),
            o(r.up_mean_n),
            o(r.mean_traction_n),
            o(r.heel_moment_mean_nm),
            o(r.del_n),
            o(r.theory_mean_n),
            r.loops,
            r.failed_runs,
            r.placements,
            r.status.as_str(),
            r.run,
            o(r.tracking_rms_m)
        );
    }
    s
}

/// The wind angles of `rows` (one direction and model) at which the kite flew and pulled
/// the ship forward (mean forward pull > 0), deg, in row order.
pub fn forward_angles<'a>(rows: impl IntoIterator<Item = &'a PolarRow>) -> Vec<f64> {
    rows.into_iter()
        .filter(|r| r.forward_mean_n.is_some_and(|f| f > 0.0))
        .map(|r| r.wind_angle_deg)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn spec(best: Option<&str>) -> PolarSpec {
        PolarSpec {
            angles: PolarSpec::parse_angles("0:150:4").unwrap(),
            best: best.map(|b| PolarSpec::parse_best(b).unwrap()),
            directions: vec![Direction::Down, Direction::Up],
            models: vec![Model::Seed],
        }
    }

    #[test]
    fn bad_axes_name_the_flag_and_the_range() {
        for (text, want) in [
            ("0:200:4", "--wind-angles"),
            ("0:200:4", "[-180, 180]"),
            ("0:150:1", "allowed 2 to 200"),
            ("0:150", "expected LO:HI:N"),
        ] {
            let e = PolarSpec::parse_angles(text).unwrap_err().0;
            assert!(e.contains(want), "{text}: {e}");
        }
        for (text, want) in [
            ("path.direction=0:1:2", "not a real-valued key"),
            ("path.points=3:9:3", "not a real-valued key"),
            ("wind.angle_deg=0:9:3", "varies the wind angle"),
            ("path.offset_azimuth_deg=-60:60:1", "allowed 2 to 200"),
        ] {
            let e = PolarSpec::parse_best(text).unwrap_err().0;
            assert!(e.contains("--best") && e.contains(want), "{text}: {e}");
        }
    }

    #[test]
    fn groups_hold_every_placement_and_shards_partition_them() {
        let s = spec(Some("path.offset_azimuth_deg=-30:30:3"));
        let all = s.points(&Params::default(), None).unwrap();
        assert_eq!(all.len(), 4 * 3 * 2);
        assert_eq!(s.groups(), 8);
        for p in &all {
            let g = s.group_of(p.index);
            let angle = p.values[0];
            assert_eq!(angle, s.angles.values()[g / 2]);
            assert_eq!(p.direction, [Direction::Down, Direction::Up][g % 2]);
        }
        let mut union: Vec<usize> = (1..=3)
            .flat_map(|i| {
                s.points(&Params::default(), Some(Shard { index: i, count: 3 }))
                    .unwrap()
                    .into_iter()
                    .map(|p| p.index)
            })
            .collect();
        union.sort();
        assert_eq!(union, (0..all.len()).collect::<Vec<_>>());
    }

    #[test]
    fn best_keeps_the_most_forward_run_and_no_flight_is_no_number() {
        let s = spec(Some("path.offset_azimuth_deg=-30:30:3"));
        // Group 0 (angle 0, down): runs 0, 2, 4; the middle one pulls most.
        let rows = flown(
            &s,
            &[(0, 100.0, 3, 1.0), (2, 300.0, 3, 1.0), (4, 200.0, 3, 1.0)],
        );
        let polar = polar_rows(&s, &rows);
        assert_eq!(polar.len(), 8);
        assert_eq!(polar[0].placement, Some(0.0));
        assert_eq!(polar[0].forward_mean_n, Some(300.0));
        assert_eq!(polar[0].failed_runs, 0);
        assert!(!polar[1].flew && polar[1].forward_mean_n.is_none());
        assert_eq!(polar[1].status, Standing::Crashed);
        assert_eq!(polar[1].direction, Direction::Up);
        let csv = rows_csv(&polar);
        assert!(csv.lines().nth(2).unwrap().contains(",false,,,,,,,,"));
        assert_eq!(forward_angles(&polar), vec![0.0]);
    }

    /// Rows of `s` where (run index, forward pull, loops, tracking RMS) flew; the rest
    /// crashed.
    fn flown(s: &PolarSpec, flew: &[(usize, f64, usize, f64)]) -> Vec<SweepRow> {
        let keys = s.sweep().keys();
        let pts = s.points(&Params::default(), None).unwrap();
        let mut rows: Vec<SweepRow> = pts
            .iter()
            .map(|p| SweepRow::failed(p, &keys, "crashed".into()))
            .collect();
        for &(i, f, loops, rms) in flew {
            rows[i].crashed = false;
            rows[i].crash_reason = None;
            rows[i].loops = loops;
            rows[i].tracking_rms_m = Some(rms);
            rows[i].forward_mean_n = f;
        }
        rows
    }

    #[test]
    fn a_placement_counts_only_with_two_loops_on_its_figure() {
        let s = spec(Some("path.offset_azimuth_deg=-30:30:3"));
        // Group 0 (angle 0, down): runs 0, 2, 4. Run 2 pulls most but averaged one loop,
        // run 4 more than run 0 but off its figure (8 m from the path on the 100 m line).
        let rows = flown(
            &s,
            &[(0, 100.0, 3, 1.0), (2, 300.0, 1, 1.0), (4, 200.0, 3, 8.0)],
        );
        let polar = polar_rows(&s, &rows);
        assert_eq!(polar[0].placement, Some(-30.0));
        assert_eq!(polar[0].forward_mean_n, Some(100.0));
        assert_eq!(polar[0].failed_runs, 2);
        assert_eq!(polar[0].tracking_rms_m, Some(1.0));
        assert_eq!(rows[2].standing(MIN_PLACEMENT_LOOPS), Standing::FewLoops);
        assert_eq!(rows[4].standing(1), Standing::Mistracked);
        // A sweep's row counts from one loop; the mistracked one never.
        assert!(rows[2].usable() && !rows[4].usable());
        let only = flown(&s, &[(2, 300.0, 1, 1.0)]);
        assert_eq!(polar_rows(&s, &only)[0].status, Standing::FewLoops);
    }

    #[test]
    fn down_and_up_are_also_compared_at_a_common_placement() {
        let s = spec(Some("path.offset_azimuth_deg=-30:30:3"));
        // Angle 0: down (runs 0, 2, 4) is best at +30, up (1, 3, 5) at −30 (its +30 never
        // flew); both flew at −30 and 0, where 0 has the larger sum.
        let rows = flown(
            &s,
            &[
                (0, 100.0, 3, 1.0),
                (2, 250.0, 3, 1.0),
                (4, 400.0, 3, 1.0),
                (1, 240.0, 3, 1.0),
                (3, 230.0, 3, 1.0),
            ],
        );
        let polar = polar_rows(&s, &rows);
        assert_eq!(
            (polar[0].placement, polar[1].placement),
            (Some(30.0), Some(-30.0))
        );
        let c = common_placements(&s, &rows);
        assert_eq!(c.len(), 4);
        assert_eq!(c[0].placement, Some(0.0));
        assert_eq!(c[0].down_minus_up_n(), Some(20.0));
        assert_eq!((c[0].down_loops, c[0].up_loops), (3, 3));
        assert!(!c[1].flew && c[1].placement.is_none() && c[1].down_minus_up_n().is_none());
        let one_way = PolarSpec {
            directions: vec![Direction::Down],
            ..s.clone()
        };
        assert!(common_placements(&one_way, &[]).is_empty());
    }
}
