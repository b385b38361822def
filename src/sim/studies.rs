//! The studies that answer the paper's open questions (docs/STUDIES.md): how short a run can
//! be and still give the 1000 s mean, and which figure size pulls most (`kiteloop study
//! duration | figure-size`).

use super::params::{Direction, Params};
use super::study::paper_cases;
use super::sweep::{best, Axis, Metric, SweepRow, SweepSpec};
use super::Simulation;
use serde::{Deserialize, Serialize};

/// Discarded starts tried by the duration study, s.
pub const DISCARDS_S: [f64; 7] = [10.0, 20.0, 30.0, 40.0, 50.0, 100.0, 200.0];
/// Checkpoints of the duration study are this far apart, s.
pub const CHECKPOINT_S: f64 = 10.0;
/// The tolerance on the mean against the 1000 s run's, %.
pub const DURATION_TOLERANCE_PCT: f64 = 0.3;

/// The means of one paper case at every checkpoint of a 1000 s run with one discard.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CaseTrace {
    pub case: String,
    pub discard_s: f64,
    /// (duration s, mean traction N) at each checkpoint with at least one loop.
    pub means: Vec<(f64, f64)>,
    /// The DEL at the same checkpoints, N (it converges more slowly than the mean).
    #[serde(default)]
    pub dels: Vec<f64>,
}

/// Fly one case for `base.sim.duration_s` with `discard_s`, noting the phase-averaged mean
/// every [`CHECKPOINT_S`]: the mean at T is exactly what a run of duration T would report,
/// because the averages are streaming and a run's first T seconds do not depend on its
/// length.
pub fn trace(case: &str, p: &Params, discard_s: f64) -> CaseTrace {
    let mut q = p.clone();
    q.sim.discard_s = discard_s;
    let (mut means, mut dels) = (Vec::new(), Vec::new());
    if let Ok(mut sim) = Simulation::new(q.clone()) {
        let checkpoints = (q.sim.duration_s / CHECKPOINT_S).round() as usize;
        for k in 1..=checkpoints {
            if sim.run_for(CHECKPOINT_S, |_| {}).is_err() {
                break;
            }
            if let Some(s) = sim.averager().stats() {
                means.push((k as f64 * CHECKPOINT_S, s.mean_n));
                dels.push(sim.fatigue().del_n);
            }
        }
    }
    CaseTrace {
        case: case.into(),
        discard_s,
        means,
        dels,
    }
}

/// For one discard: the shortest duration from which every case stays within the tolerance.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DurationRow {
    pub discard_s: f64,
    /// None if some case never settles within the tolerance before the full run's end.
    pub shortest_s: Option<f64>,
    /// The largest deviation over the cases at that duration, %.
    pub max_dev_pct: Option<f64>,
    /// The largest deviation of the DEL from the reference run's at that duration, %.
    #[serde(default)]
    pub max_del_dev_pct: Option<f64>,
}

/// The duration study's answer.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DurationStudy {
    pub tolerance_pct: f64,
    /// The reference: each case's mean at the full duration with the default discard.
    pub reference_n: Vec<(String, f64)>,
    pub rows: Vec<DurationRow>,
    /// The row with the shortest duration.
    pub best: Option<DurationRow>,
}

/// The worst deviation (%) of the cases' means at duration `t` from `reference`, or None if
/// a case has no mean at `t`.
fn worst_at(traces: &[&CaseTrace], reference: &[(String, f64)], t: f64) -> Option<f64> {
    traces.iter().try_fold(0.0f64, |w, tr| {
        let m = tr.means.iter().find(|(x, _)| (*x - t).abs() < 1e-6)?.1;
        let r = reference.iter().find(|(c, _)| *c == tr.case)?.1;
        Some(w.max((m / r - 1.0).abs() * 100.0))
    })
}

/// The worst DEL deviation (%) at duration `t` from each case's reference DEL.
fn worst_del_at(of: &[&CaseTrace], all: &[CaseTrace], base: &Params, t: f64) -> Option<f64> {
    of.iter().try_fold(0.0f64, |w, tr| {
        let k = tr.means.iter().position(|(x, _)| (*x - t).abs() < 1e-6)?;
        let r = all
            .iter()
            .find(|x| x.case == tr.case && x.discard_s == base.sim.discard_s)?;
        let (del, reference) = (*tr.dels.get(k)?, *r.dels.last()?);
        Some(w.max((del / reference - 1.0).abs() * 100.0))
    })
}

/// Judge the traces of every case under every discard against the reference (the default
/// discard's full-length means).
pub fn judge_durations(traces: &[CaseTrace], base: &Params) -> DurationStudy {
    let full = base.sim.duration_s;
    let reference: Vec<(String, f64)> = traces
        .iter()
        .filter(|t| t.discard_s == base.sim.discard_s)
        .filter_map(|t| Some((t.case.clone(), t.means.last().filter(|m| m.0 == full)?.1)))
        .collect();
    let rows: Vec<DurationRow> = DISCARDS_S
        .iter()
        .map(|&d| {
            let of: Vec<&CaseTrace> = traces.iter().filter(|t| t.discard_s == d).collect();
            if of.is_empty() {
                return DurationRow {
                    discard_s: d,
                    shortest_s: None,
                    max_dev_pct: None,
                    max_del_dev_pct: None,
                };
            }
            let checkpoints: Vec<f64> = (1..=(full / CHECKPOINT_S).round() as usize)
                .map(|k| k as f64 * CHECKPOINT_S)
                .collect();
            // The first checkpoint from which every later one is within the tolerance.
            let ok: Vec<bool> = checkpoints
                .iter()
                .map(|&t| worst_at(&of, &reference, t).is_some_and(|w| w <= DURATION_TOLERANCE_PCT))
                .collect();
            let first = (0..checkpoints.len()).find(|&i| ok[i..].iter().all(|&x| x));
            let shortest_s = first.map(|i| checkpoints[i]);
            DurationRow {
                discard_s: d,
                shortest_s,
                max_dev_pct: first.and_then(|i| worst_at(&of, &reference, checkpoints[i])),
                max_del_dev_pct: shortest_s.and_then(|t| worst_del_at(&of, traces, base, t)),
            }
        })
        .collect();
    let best = rows
        .iter()
        .filter(|r| r.shortest_s.is_some())
        .min_by(|a, b| a.shortest_s.partial_cmp(&b.shortest_s).expect("finite"))
        .cloned();
    DurationStudy {
        tolerance_pct: DURATION_TOLERANCE_PCT,
        reference_n: reference,
        rows,
        best,
    }
}

/// The eight paper cases (both models) under every discard of [`DISCARDS_S`].
pub fn duration_jobs(base: &Params) -> Vec<(String, Params, f64)> {
    jobs_of(paper_cases(base))
}

/// Ship speed of the duration study's ship cases, m/s: the 5 m/s polar's (docs/STUDIES.md).
pub const SHIP_CASE_SPEED_M_S: f64 = 5.0;
/// True wind angles of the ship cases, deg: where the kite helps a ship at 5 m/s.
pub const SHIP_CASE_ANGLES_DEG: [f64; 3] = [30.0, 60.0, 90.0];
/// The ship cases' placement from the apparent wind, deg: one that flies at every angle of
/// [`SHIP_CASE_ANGLES_DEG`] in both directions (towards the bow, as the polar's best).
pub const SHIP_CASE_OFFSET_DEG: f64 = -20.0;

/// The duration study's cases on a moving ship: `base` at [`SHIP_CASE_SPEED_M_S`], each
/// angle of [`SHIP_CASE_ANGLES_DEG`] with the figure at [`SHIP_CASE_OFFSET_DEG`], both
/// directions, the seed model. The loops there take up to about three times as long as at
/// rest, which is what the ship's quick run ([`super::sweep::SLOW_LOOPS_DURATION_S`]) is
/// measured against.
pub fn ship_cases(base: &Params) -> Vec<(String, Params)> {
    let mut v = Vec::new();
    for delta in SHIP_CASE_ANGLES_DEG {
        for dir in [Direction::Down, Direction::Up] {
            let mut p = base.clone();
            p.ship.speed_m_s = SHIP_CASE_SPEED_M_S;
            p.wind.angle_deg = delta;
            p.path.offset_azimuth_deg = SHIP_CASE_OFFSET_DEG;
            p.path.direction = dir;
            v.push((format!("ship {SHIP_CASE_SPEED_M_S} m/s, δ = {delta}°"), p));
        }
    }
    v
}

/// The ship cases under every discard of [`DISCARDS_S`].
pub fn ship_duration_jobs(base: &Params) -> Vec<(String, Params, f64)> {
    jobs_of(ship_cases(base))
}

/// Each case under every discard of [`DISCARDS_S`], named with its direction and model.
fn jobs_of(cases: Vec<(String, Params)>) -> Vec<(String, Params, f64)> {
    cases
        .into_iter()
        .flat_map(|(case, p)| {
            let name = format!(
                "{case} {}-loops {}",
                p.path.direction.as_str(),
                p.model.as_str()
            );
            DISCARDS_S.map(|d| (name.clone(), p.clone(), d))
        })
        .collect()
}

/// The figure-size grid at the paper's conditions: width 20–60° × height 5–25° in steps of
/// 5°, both directions, the seed model (the paper's figure, 40° × 15°, is on the grid).
pub fn figure_size_spec() -> SweepSpec {
    SweepSpec {
        axes: vec![
            Axis {
                key: "path.width_deg".into(),
                lo: 20.0,
                hi: 60.0,
                n: 9,
            },
            Axis {
                key: "path.height_deg".into(),
                lo: 5.0,
                hi: 25.0,
                n: 5,
            },
        ],
        ..SweepSpec::default()
    }
}

/// One direction's answer of the figure-size study.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FigureBest {
    pub direction: String,
    pub best: Option<SweepRow>,
    /// The paper's own figure's row.
    pub paper: Option<SweepRow>,
    /// (best mean / paper mean − 1) · 100, %.
    pub gain_pct: Option<f64>,
}

/// What the figure-size grid shows.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FigureStudy {
    pub per_direction: Vec<FigureBest>,
    /// Grid points where both directions flew (no crash, at least one loop).
    pub both_flew: usize,
    /// Of those: down-loops pull more.
    pub down_pulls_more: usize,
    /// Of those: down-loops pull more and swing more (the paper's claim).
    pub paper_claim_holds: usize,
    /// Of those: the direction with the higher mean has the lower DEL.
    pub stronger_tires_less: usize,
}

/// Judge the rows of [`figure_size_spec`] (`paper`: the paper's parameters, for its figure).
pub fn judge_figures(rows: &[SweepRow], paper: &Params) -> FigureStudy {
    let is_paper = |r: &SweepRow| {
        r.values.get("path.width_deg") == Some(&paper.path.width_deg)
            && r.values.get("path.height_deg") == Some(&paper.path.height_deg)
    };
    let per_direction = [Direction::Down, Direction::Up]
        .iter()
        .map(|d| {
            let of = || rows.iter().filter(|r| r.direction == d.as_str());
            let best = best(of(), Metric::Mean).cloned();
            let paper = of().find(|r| is_paper(r)).cloned();
            let gain_pct = match (&best, &paper) {
                (Some(b), Some(p)) if p.usable() => {
                    Some((b.mean_traction_n / p.mean_traction_n - 1.0) * 100.0)
                }
                _ => None,
            };
            FigureBest {
                direction: d.as_str().into(),
                best,
                paper,
                gain_pct,
            }
        })
        .collect();
    let pairs: Vec<(&SweepRow, &SweepRow)> = rows
        .iter()
        .filter(|r| r.direction == "down" && r.usable())
        .filter_map(|d| {
            let u = rows
                .iter()
                .find(|u| u.direction == "up" && u.values == d.values && u.model == d.model)?;
            u.usable().then_some((d, u))
        })
        .collect();
    let count =
        |f: &dyn Fn(&SweepRow, &SweepRow) -> bool| pairs.iter().filter(|(d, u)| f(d, u)).count();
    FigureStudy {
        per_direction,
        both_flew: pairs.len(),
        down_pulls_more: count(&|d, u| d.mean_traction_n > u.mean_traction_n),
        paper_claim_holds: count(&|d, u| {
            d.mean_traction_n > u.mean_traction_n && d.amplitude_pct > u.amplitude_pct
        }),
        stronger_tires_less: count(&|d, u| {
            (d.mean_traction_n > u.mean_traction_n) == (d.del_n < u.del_n)
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn trace_of(case: &str, d: f64, means: &[(f64, f64)]) -> CaseTrace {
        CaseTrace {
            case: case.into(),
            discard_s: d,
            means: means.to_vec(),
            dels: vec![],
        }
    }

    #[test]
    fn the_shortest_duration_is_the_first_that_stays_within_tolerance() {
        let mut base = Params::default();
        base.sim.duration_s = 40.0;
        base.sim.discard_s = 200.0;
        // Reference 1000 N at 40 s (discard 200). With discard 50: 10 s is 0.2 % off, 20 s
        // 0.5 % off (so 10 s does not count), from 30 s within.
        let traces = vec![
            trace_of("a", 200.0, &[(40.0, 1000.0)]),
            trace_of(
                "a",
                50.0,
                &[
                    (10.0, 1002.0),
                    (20.0, 1005.0),
                    (30.0, 999.0),
                    (40.0, 1000.5),
                ],
            ),
        ];
        let s = judge_durations(&traces, &base);
        let row = s.rows.iter().find(|r| r.discard_s == 50.0).unwrap();
        assert_eq!(row.shortest_s, Some(30.0));
        assert!((row.max_dev_pct.unwrap() - 0.1).abs() < 1e-9);
        assert_eq!(s.best.unwrap().discard_s, 50.0);
        // No trace at all for discard 100: never settles.
        assert_eq!(
            s.rows
                .iter()
                .find(|r| r.discard_s == 100.0)
                .unwrap()
                .shortest_s,
            None
        );
    }

    #[test]
    fn the_figure_grid_holds_the_papers_figure() {
        let spec = figure_size_spec();
        spec.check().unwrap();
        let p = Params::default();
        assert!(spec.axes[0].values().contains(&p.path.width_deg));
        assert!(spec.axes[1].values().contains(&p.path.height_deg));
        assert_eq!(spec.rows(), 9 * 5 * 2);
    }
}
