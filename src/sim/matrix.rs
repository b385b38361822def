//! The IMO force matrix (MEPC.1/Circ.815, 2013; MEPC.1/Circ.896, 2021): the kite's mean
//! forward pull F_ij in kN at the ship's reference speed V_ref, over true wind speed (rows)
//! and true wind angle off the bow (columns, **0° on the bow**; `wind.angle_deg` is measured
//! from astern, so δ = 180° − angle off the bow).
//!
//! Every cell is flown in each direction (and, with `best`, at each placement); the cell
//! keeps the run with the most forward pull among those that flew
//! ([`Standing::Flew`], [`MIN_PLACEMENT_LOOPS`] loops). A cell where none flew has no
//! number (`flew: false`), never a 0. Like a polar, [`MatrixSpec::points`] lists plain
//! parameter sets, so the page can fly them on its worker pool and the CLI with rayon; a
//! shard holds whole cells, and [`merge`] joins shards into the unsharded matrix.
//! With a wind probability matrix W_ij ([`wind`]), [`effective_power`] gives
//! f_eff·P_eff = (0.5144 V_ref[kn] / η_T) Σ F_ij W_ij − Σ P_ij W_ij, with P_ij = 0: a
//! passive kite draws no power from the ship in this model.

pub mod wind;

use crate::sim::keys::{self, Kind, ParamError};
use crate::sim::params::{Direction, Model, Params};
use crate::sim::sweep::{Axis, Shard, SweepPoint, SweepRow};
use crate::sim::sweep_row::{Standing, MIN_PLACEMENT_LOOPS};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
pub use wind::{effective_power, EffectivePower, WindMatrix};

/// The row key: the true wind speed at `wind.ref_height_m`.
pub const SPEED_KEY: &str = "wind.speed_ref_m_s";
/// The column's name in rows and files: the true wind angle off the bow, deg.
pub const ANGLE_OFF_BOW: &str = "angle_off_bow_deg";

fn bad(field: &str, value: impl ToString, message: String) -> ParamError {
    ParamError {
        key: field.into(),
        value: value.to_string(),
        message,
    }
}

/// What to fly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MatrixSpec {
    /// True wind speeds (rows), `wind.speed_ref_m_s` from `lo` to `hi` in `n` points.
    pub speeds: Axis,
    /// True wind angles off the bow (columns), deg, in [0, 180].
    pub angles: Axis,
    /// A placement key tried at each cell (None: the base placement).
    pub best: Option<Axis>,
    pub directions: Vec<Direction>,
    /// The ship's reference speed V_ref, m/s (every run's `ship.speed_m_s`).
    pub ship_speed_m_s: f64,
}

/// Parse `LO:HI:N` for `flag` into an axis named `key` (not checked).
fn axis(flag: &str, key: &str, text: &str) -> Result<Axis, ParamError> {
    let parts: Vec<&str> = text.split(':').collect();
    let num = |s: &str| s.trim().parse::<f64>().ok();
    match parts[..] {
        [lo, hi, n] => match (num(lo), num(hi), n.trim().parse::<usize>().ok()) {
            (Some(lo), Some(hi), Some(n)) => Ok(Axis {
                key: key.into(),
                lo,
                hi,
                n,
            }),
            _ => Err(bad(
                flag,
                text,
                "expected LO:HI:N (two numbers and a whole number)".into(),
            )),
        },
        _ => Err(bad(flag, text, "expected LO:HI:N".into())),
    }
}

impl MatrixSpec {
    /// Parse `--speeds LO:HI:N` (m/s).
    pub fn parse_speeds(text: &str) -> Result<Axis, ParamError> {
        axis("--speeds", SPEED_KEY, text)
    }
    /// Parse `--angles LO:HI:N` (deg off the bow).
    pub fn parse_angles(text: &str) -> Result<Axis, ParamError> {
        axis("--angles", ANGLE_OFF_BOW, text)
    }
    /// Parse `--best KEY=LO:HI:N` (a real-valued key, not the wind's speed or angle).
    pub fn parse_best(text: &str) -> Result<Axis, ParamError> {
        let (key, r) = text
            .split_once('=')
            .ok_or_else(|| bad("--best", text, "expected KEY=LO:HI:N".into()))?;
        axis("--best", key.trim(), r)
    }

    /// Check the axes' ranges, the placement key and the reference speed; every error
    /// names its flag, the value and what is allowed.
    pub fn check(&self) -> Result<(), ParamError> {
        let grid = |flag: &str, a: &Axis, lo: f64, hi: f64| {
            let ok = a.lo >= lo && a.hi <= hi && a.lo < a.hi && (2..=100).contains(&a.n);
            if ok {
                Ok(())
            } else {
                Err(bad(
                    flag,
                    format!("{}:{}:{}", a.lo, a.hi, a.n),
                    format!("allowed {lo} ≤ LO < HI ≤ {hi} and 2 ≤ N ≤ 100"),
                ))
            }
        };
        grid("--speeds", &self.speeds, 0.0, 40.0)?;
        grid("--angles", &self.angles, 0.0, 180.0)?;
        if let Some(b) = &self.best {
            let real = keys::spec(&b.key).is_some_and(|s| matches!(s.kind, Kind::Real { .. }));
            if !real || b.key == SPEED_KEY || b.key == "wind.angle_deg" {
                return Err(bad(
                    "--best",
                    &b.key,
                    "allowed a real-valued key other than the wind's speed and angle (e.g. path.offset_azimuth_deg)".into(),
                ));
            }
            b.check().map_err(|e| bad("--best", &b.key, e.0))?;
        }
        if self.directions.is_empty() {
            return Err(bad("--directions", "", "allowed down, up or both".into()));
        }
        if !(0.0..=20.0).contains(&self.ship_speed_m_s) {
            return Err(bad(
                "--ship-speed-kn",
                self.ship_speed_m_s / crate::sim::ship::KNOT_M_S,
                "allowed 0 to 38.9 kn (ship.speed_m_s ≤ 20 m/s)".into(),
            ));
        }
        Ok(())
    }

    /// Placements per cell.
    pub fn placements(&self) -> usize {
        self.best.as_ref().map_or(1, |b| b.n)
    }
    /// Cells: speeds × angles.
    pub fn cells(&self) -> usize {
        self.speeds.n * self.angles.n
    }
    /// Runs per cell.
    pub fn runs_per_cell(&self) -> usize {
        self.placements() * self.directions.len()
    }
    /// The cell a run belongs to.
    pub fn cell_of(&self, run: usize) -> usize {
        run / self.runs_per_cell()
    }
    /// The labels of a run's values: speed, angle off the bow, then the placement key.
    pub fn keys(&self) -> Vec<String> {
        [SPEED_KEY.to_string(), ANGLE_OFF_BOW.to_string()]
            .into_iter()
            .chain(self.best.as_ref().map(|b| b.key.clone()))
            .collect()
    }

    /// Every run of the cells `shard` holds (all): plain parameter sets on `base`.
    pub fn points(
        &self,
        base: &Params,
        shard: Option<Shard>,
    ) -> Result<Vec<SweepPoint>, ParamError> {
        self.check()?;
        let (speeds, angles) = (self.speeds.values(), self.angles.values());
        let places: Vec<Option<f64>> = match &self.best {
            Some(b) => b.values().into_iter().map(Some).collect(),
            None => vec![None],
        };
        let mut out = Vec::new();
        for cell in (0..self.cells()).filter(|c| shard.is_none_or(|s| s.holds(*c))) {
            let (w, a) = (speeds[cell / angles.len()], angles[cell % angles.len()]);
            for (k, place) in places.iter().enumerate() {
                for (d, &direction) in self.directions.iter().enumerate() {
                    let mut p = base.clone();
                    p.model = Model::Seed;
                    p.path.direction = direction;
                    p.wind.speed_ref_m_s = w;
                    p.wind.angle_deg = 180.0 - a;
                    p.ship.speed_m_s = self.ship_speed_m_s;
                    let mut values = vec![w, a];
                    let set = match (place, &self.best) {
                        (Some(x), Some(b)) => {
                            values.push(*x);
                            keys::set(&mut p, &b.key, serde_json::Value::from(*x))
                                .map_err(|e| e.to_string())
                        }
                        _ => Ok(()),
                    };
                    let params = set
                        .and_then(|()| keys::validate(&p).map_err(|e| e.to_string()))
                        .map(|()| p);
                    out.push(SweepPoint {
                        index: (cell * self.placements() + k) * self.directions.len() + d,
                        values,
                        direction,
                        model: base.model,
                        params,
                    });
                }
            }
        }
        Ok(out)
    }
}

/// One cell of the matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MatrixCell {
    /// Cell index: speed row × angles + angle column.
    pub index: usize,
    pub wind_speed_m_s: f64,
    pub angle_off_bow_deg: f64,
    /// A run of the cell flew.
    pub flew: bool,
    /// How the chosen run ended.
    pub status: Standing,
    /// Mean forward pull F_ij, kN (None: no flight).
    pub force_kn: Option<f64>,
    /// The chosen run's direction and placement (None without `best`).
    pub direction: Direction,
    pub placement: Option<f64>,
    /// The chosen run's index.
    pub run: usize,
}

/// The cells of `runs` (any subset of whole cells, in any order), in cell order.
pub fn cells(spec: &MatrixSpec, runs: &[SweepRow]) -> Vec<MatrixCell> {
    let mut groups: BTreeMap<usize, Vec<&SweepRow>> = BTreeMap::new();
    for r in runs {
        groups.entry(spec.cell_of(r.index)).or_default().push(r);
    }
    let flew = |r: &SweepRow| r.standing(MIN_PLACEMENT_LOOPS) == Standing::Flew;
    groups
        .into_iter()
        .map(|(c, mut rs)| {
            rs.sort_by_key(|r| r.index);
            let best = rs
                .iter()
                .filter(|r| flew(r))
                .fold(None::<&SweepRow>, |b, r| match b {
                    Some(b) if r.forward_mean_n <= b.forward_mean_n => Some(b),
                    _ => Some(r),
                });
            let chosen = best.unwrap_or_else(|| {
                rs.iter()
                    .fold(rs[0], |b, r| if r.loops > b.loops { r } else { b })
            });
            let status = chosen.standing(MIN_PLACEMENT_LOOPS);
            MatrixCell {
                index: c,
                wind_speed_m_s: chosen.values[SPEED_KEY],
                angle_off_bow_deg: chosen.values[ANGLE_OFF_BOW],
                flew: best.is_some(),
                status,
                force_kn: best.map(|r| r.forward_mean_n / 1e3),
                direction: spec.directions[chosen.index % spec.directions.len()],
                placement: spec.best.as_ref().map(|b| chosen.values[&b.key]),
                run: chosen.index,
            }
        })
        .collect()
}

/// A matrix as `kiteloop matrix --format json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MatrixReport {
    pub spec: MatrixSpec,
    /// The shard these cells are, if not the whole matrix.
    pub shard: Option<Shard>,
    /// Parameters that differ from the defaults (dotted keys), besides the varied ones.
    pub changed: BTreeMap<String, String>,
    pub cells: Vec<MatrixCell>,
    /// f_eff·P_eff and the fuel saved, with a wind matrix.
    pub effective: Option<EffectivePower>,
    /// Every run flown (both directions, every placement).
    pub runs: Vec<SweepRow>,
}

impl MatrixReport {
    /// The report of `runs` (every run of the cells flown, in any order) of `spec` on
    /// `base`, as `kiteloop matrix` writes it: `changed` lists the base's keys that differ
    /// from the defaults, besides the ones each run sets itself.
    pub fn of_runs(
        spec: MatrixSpec,
        base: &Params,
        shard: Option<Shard>,
        mut runs: Vec<SweepRow>,
    ) -> Self {
        runs.sort_by_key(|r| r.index);
        let varied = [
            SPEED_KEY,
            "wind.angle_deg",
            "ship.speed_m_s",
            "path.direction",
        ];
        let changed = keys::non_default(base)
            .into_iter()
            .filter(|(k, _)| !varied.contains(k) && spec.best.as_ref().is_none_or(|b| b.key != *k))
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        Self {
            cells: cells(&spec, &runs),
            changed,
            spec,
            shard,
            effective: None,
            runs,
        }
    }

    /// The JSON `kiteloop matrix --format json` prints (its last line ended).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a report serialises") + "\n"
    }
}

/// The run length of a matrix's cells when none is asked for: the sweeps' quick run at the
/// reference speed ([`crate::sim::sweep::quick_run`]) in the kite's own time, times the
/// similarity law's λ = √(A / 5 m²) (a kite λ times larger loops λ times slower,
/// [`crate::sim::ship::similarity`]), so every preset averages the same loops. (duration,
/// discard), s.
pub fn quick_run(p: &Params, ship_speed_m_s: f64) -> (f64, f64) {
    let mut q = p.clone();
    q.ship.speed_m_s = ship_speed_m_s;
    let (d, k) = crate::sim::sweep::quick_run(&q);
    let lambda = crate::sim::ship::similarity::factor_of_area(p.kite.area_m2);
    (d * lambda, k * lambda)
}

/// Join shards of one matrix (same spec and base) into the unsharded report (without
/// `effective`, which needs every cell: compute it after the merge).
pub fn merge(parts: &[MatrixReport]) -> Result<MatrixReport, ParamError> {
    let first = parts
        .first()
        .ok_or_else(|| bad("--merge", "", "allowed one or more shard files".into()))?;
    let mut runs: BTreeMap<usize, SweepRow> = BTreeMap::new();
    for p in parts {
        if p.spec != first.spec || p.changed != first.changed {
            return Err(bad(
                "--merge",
                format!("{:?}", p.shard),
                "a shard of another matrix (its spec or base parameters differ); allowed shards of one matrix".into(),
            ));
        }
        for r in &p.runs {
            runs.insert(r.index, r.clone());
        }
    }
    let runs: Vec<SweepRow> = runs.into_values().collect();
    let want = first.spec.cells() * first.spec.runs_per_cell();
    if runs.len() != want {
        return Err(bad(
            "--merge",
            runs.len(),
            format!("runs in the shards; the matrix has {want}: a shard is missing"),
        ));
    }
    Ok(MatrixReport {
        spec: first.spec.clone(),
        shard: None,
        changed: first.changed.clone(),
        cells: cells(&first.spec, &runs),
        effective: None,
        runs,
    })
}

/// The matrix in IMO's layout as CSV: a header `wind_speed_m_s,<angle off the bow>…`, one
/// row per wind speed, cells in kN; a cell that did not fly is `no-flight`, never 0.
pub fn force_csv(spec: &MatrixSpec, cells: &[MatrixCell]) -> String {
    let angles = spec.angles.values();
    let by: BTreeMap<usize, &MatrixCell> = cells.iter().map(|c| (c.index, c)).collect();
    let mut s = std::iter::once("wind_speed_m_s".to_string())
        .chain(angles.iter().map(|a| a.to_string()))
        .collect::<Vec<_>>()
        .join(",")
        + "\n";
    for (i, w) in spec.speeds.values().iter().enumerate() {
        s += &w.to_string();
        for j in 0..angles.len() {
            s += ",";
            s += &match by.get(&(i * angles.len() + j)) {
                Some(c) => c.force_kn.map_or("no-flight".into(), |f| f.to_string()),
                None => String::new(),
            };
        }
        s += "\n";
    }
    s
}
