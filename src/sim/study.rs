//! The paper's study (Table 4): centred and off-centre figures, down- and up-loops, each with
//! the seed model and the Houska–Diehl baseline; comparison with the published numbers and a
//! check of each of the paper's findings.

use super::findings::{self, DownUp};
pub use super::findings::{Evidence, Finding, PaperFinding};
use super::keys::ParamErrors;
use super::params::{Direction, Model, Params, PAPER_OFF_CENTRE_DEG};
use super::report::{phase_csv, RunReport};
use super::simulation::Simulation;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::Mutex;

pub use super::table4::{published, PublishedRow, TABLE4_JSON};

/// One simulated case.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CaseResult {
    /// `centred` or `off-centre`.
    pub case: String,
    #[serde(flatten)]
    pub run: RunReport,
}

/// Published vs simulated for one Table 4 row (seed model).
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub case: String,
    pub direction: String,
    pub published: PublishedRow,
    pub mean_dev_pct: f64,
    pub max_dev_pct: f64,
    pub min_dev_pct: f64,
    pub amplitude_dev_pct: f64,
}

/// The whole study.
#[derive(Clone, Debug, Serialize)]
pub struct StudyResult {
    pub cases: Vec<CaseResult>,
    pub comparison: Vec<Comparison>,
    pub findings: Vec<Finding>,
}

/// The paper's two figure positions, in the study's order: (case name, off-centre?).
pub const FIGURE_POSITIONS: [(&str, bool); 2] = [("centred", false), ("off-centre", true)];
/// The loop directions, in the study's order.
pub const DIRECTIONS: [Direction; 2] = [Direction::Down, Direction::Up];
/// The models, in the study's order (the paper's seed model first).
pub const MODELS: [Model; 2] = [Model::Seed, Model::HouskaDiehl];
/// Top of the page's fixed traction colour scale, N: the largest phase-averaged traction of
/// the eight paper cases at the defaults (3155 N, off-centre down-loops, Houska–Diehl, in a
/// 1000 s run), rounded up to 0.1 kN, so every run is coloured on the same scale and the
/// paper's cases fill it. `tests/study.rs` fails if the cases and this constant part.
pub const PAPER_MAX_TRACTION_N: f64 = 3200.0;
/// The fidelity target: a simulated mean traction within this of the published one, %.
pub const WITHIN_PCT: f64 = 3.0;

/// One of the paper's cases: `base` with this figure position (centred, or off-centre by
/// [`PAPER_OFF_CENTRE_DEG`] in azimuth), loop direction and model.
pub fn paper_case(base: &Params, off_centre: bool, direction: Direction, model: Model) -> Params {
    let mut p = base.clone();
    p.model = model;
    p.path.direction = direction;
    p.path.offset_azimuth_deg = if off_centre {
        PAPER_OFF_CENTRE_DEG
    } else {
        0.0
    };
    p
}

/// The eight runs: (case name, parameters), in the order centred/off-centre × down/up ×
/// seed/houska-diehl. `base` supplies every other parameter.
pub fn paper_cases(base: &Params) -> Vec<(String, Params)> {
    let mut v = Vec::new();
    for (name, off) in FIGURE_POSITIONS {
        for dir in DIRECTIONS {
            for model in MODELS {
                v.push((name.to_string(), paper_case(base, off, dir, model)));
            }
        }
    }
    v
}

/// Seconds of each study run's end kept as its flown path (the page draws them).
pub const FLOWN_PATH_KEEP_S: f64 = 14.0;
/// Spacing of the flown path's positions, s.
pub const FLOWN_PATH_EVERY_S: f64 = 0.05;

/// The exact bits of a run's result, to check that two builds (native, wasm32 in Node or in
/// the page) computed the same run: the mean traction's f64 bits and an FNV-1a hash of the
/// phase curve. Serialised as 16-digit hex strings, since JSON numbers lose u64 precision in
/// JavaScript.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Fingerprint {
    /// `mean_n.to_bits()` of the run's statistics (0 when no loop completed).
    #[serde(serialize_with = "hex")]
    pub mean_bits: u64,
    /// 64-bit FNV-1a over the little-endian bytes of each phase bin's `f64::to_bits`.
    #[serde(serialize_with = "hex")]
    pub curve_hash: u64,
}

fn hex<S: serde::Serializer>(x: &u64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&format!("{x:016x}"))
}

/// The [`Fingerprint`] of a run.
pub fn fingerprint(s: &super::simulation::RunSummary) -> Fingerprint {
    fingerprint_of(s.stats.as_ref().map(|st| st.mean_n), &s.curve)
}

/// The [`Fingerprint`] of a run's mean (None: no loop completed) and phase curve, e.g. from
/// its [`RunReport`] (which carries both exactly).
pub fn fingerprint_of(mean_n: Option<f64>, curve: &[f64]) -> Fingerprint {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for x in curve {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    Fingerprint {
        mean_bits: mean_n.map_or(0, f64::to_bits),
        curve_hash: h,
    }
}

/// Run the eight cases on `threads` threads (1 runs them in this thread), reporting overall
/// progress in [0, 1].
pub fn run_paper(
    base: &Params,
    threads: usize,
    progress: impl Fn(f64) + Sync,
) -> Result<StudyResult, ParamErrors> {
    let cases = paper_cases(base);
    let params: Vec<Params> = cases.iter().map(|(_, p)| p.clone()).collect();
    let reports = run_many(&params, threads, progress)?;
    let cases = cases
        .into_iter()
        .zip(reports)
        .map(|((case, _), run)| CaseResult { case, run })
        .collect();
    Ok(assemble(cases))
}

/// Run independent simulations to their end on `threads` threads (1: in this thread),
/// reporting overall progress in [0, 1]. Reports come back in input order.
pub fn run_many(
    params: &[Params],
    threads: usize,
    progress: impl Fn(f64) + Sync,
) -> Result<Vec<RunReport>, ParamErrors> {
    let sims: Vec<Simulation> = params
        .iter()
        .map(|p| Simulation::new(p.clone()))
        .collect::<Result<_, _>>()?;
    let n = sims.len();
    let done: Vec<AtomicU64> = (0..n).map(|_| AtomicU64::new(0)).collect();
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<Simulation>>> =
        sims.into_iter().map(|s| Mutex::new(Some(s))).collect();
    let results: Vec<Mutex<Option<RunReport>>> = (0..n).map(|_| Mutex::new(None)).collect();
    let work = || loop {
        let i = next.fetch_add(1, Ordering::SeqCst);
        if i >= n {
            break;
        }
        let mut sim = slots[i]
            .lock()
            .expect("slot")
            .take()
            .expect("each run once");
        let summary = sim.run_to_end(
            |_| {},
            |f| {
                done[i].store((f * 1e6) as u64, Ordering::Relaxed);
                let total: u64 = done.iter().map(|d| d.load(Ordering::Relaxed)).sum();
                progress(total as f64 / (n as f64 * 1e6));
            },
        );
        *results[i].lock().expect("result") = Some(RunReport::new(sim.params(), &summary, 0.0));
    };
    if threads <= 1 {
        work();
    } else {
        std::thread::scope(|s| {
            for _ in 0..threads.min(n) {
                s.spawn(work);
            }
        });
    }
    Ok(results
        .into_iter()
        .map(|r| r.into_inner().expect("result").expect("every run finished"))
        .collect())
}

/// Readings of the paper's ambiguous points compared in docs/MODEL.md: (key, value, what it
/// means). The first row is the reading kiteloop uses.
pub const READINGS: &[(&str, &str, &str)] = &[
    ("", "", "kiteloop's reading (as printed, see docs/MODEL.md)"),
    (
        "kite.coefficient_scale",
        "dimensionless",
        "eq. 5 with s = sqrt(A_b)/|w_a|",
    ),
    (
        "kite.yaw_frame",
        "inertial",
        "yaw rate of eqs. 5, 9–11 taken inertially (dψ/dt = ω + cosΘ dΦ/dt)",
    ),
    ("controller.error_unit", "deg", "PID input ξ in degrees"),
    (
        "cable.radial_drag",
        "false",
        "line drag without its radial part (ACADO)",
    ),
    (
        "sim.dt_s",
        "0.0005",
        "half the time step (convergence check)",
    ),
];

/// Mean traction of the four seed-model cases under one reading.
#[derive(Clone, Debug, Serialize)]
pub struct ReadingRow {
    pub key: String,
    pub value: String,
    pub meaning: String,
    /// Means in N: centred down, centred up, off-centre down, off-centre up.
    pub means_n: [f64; 4],
    /// Deviation of each mean from the first row's, %.
    pub change_pct: [f64; 4],
    /// Deviation of each mean from the paper's Table 4, %.
    pub vs_paper_pct: [f64; 4],
    /// Which of the paper's six findings this reading reproduces.
    pub findings: Vec<bool>,
    pub crashed: bool,
}

/// Run the four seed-model cases under each of [`READINGS`].
pub fn run_readings(
    base: &Params,
    threads: usize,
    progress: impl Fn(f64) + Sync,
) -> Result<Vec<ReadingRow>, ParamErrors> {
    let mut params = Vec::new();
    let mut names = Vec::new();
    for (key, value, _) in READINGS {
        let mut b = base.clone();
        if !key.is_empty() {
            super::keys::set_text(&mut b, key, value)?;
        }
        for (name, p) in paper_cases(&b)
            .into_iter()
            .filter(|(_, p)| p.model == Model::Seed)
        {
            params.push(p);
            names.push(name);
        }
    }
    let reports = run_many(&params, threads, progress)?;
    let published: Vec<f64> = published().iter().map(|r| r.mean_kn * 1e3).collect();
    let mut rows: Vec<ReadingRow> = Vec::new();
    for (i, (key, value, meaning)) in READINGS.iter().enumerate() {
        let r = &reports[4 * i..4 * i + 4];
        let means = [0, 1, 2, 3].map(|k| r[k].mean_traction_n);
        let cases = (0..4)
            .map(|k| CaseResult {
                case: names[4 * i + k].clone(),
                run: r[k].clone(),
            })
            .collect();
        let findings = assemble(cases)
            .findings
            .iter()
            .map(|f| f.reproduced)
            .collect();
        let first = rows.first().map_or(means, |f| f.means_n);
        rows.push(ReadingRow {
            key: key.to_string(),
            value: value.to_string(),
            meaning: meaning.to_string(),
            means_n: means,
            change_pct: [0, 1, 2, 3].map(|k| pct(means[k], first[k])),
            vs_paper_pct: [0, 1, 2, 3].map(|k| pct(means[k], published[k])),
            findings,
            crashed: r.iter().any(|x| x.crashed.is_some()),
        });
    }
    Ok(rows)
}

/// The readings table as Markdown.
pub fn readings_markdown(rows: &[ReadingRow]) -> String {
    let mut t = String::from(
        "| reading | centred down | centred up | off-centre down | off-centre up | findings reproduced (1–6) |\n|---|---|---|---|---|---|\n",
    );
    let p = published();
    t += &format!(
        "| paper (Table 4) | {:.3} kN | {:.3} kN | {:.3} kN | {:.3} kN | |\n",
        p[0].mean_kn, p[1].mean_kn, p[2].mean_kn, p[3].mean_kn
    );
    for r in rows {
        let name = if r.key.is_empty() {
            r.meaning.clone()
        } else {
            format!("`{}={}`: {}", r.key, r.value, r.meaning)
        }
        .replace('|', "\\|");
        t += &format!("| {name}{} |", if r.crashed { " (CRASHED)" } else { "" });
        for k in 0..4 {
            t += &format!(
                " {:.3} kN ({:+.2} %; paper {:+.1} %) |",
                r.means_n[k] / 1e3,
                r.change_pct[k],
                r.vs_paper_pct[k]
            );
        }
        let f: Vec<String> = r
            .findings
            .iter()
            .enumerate()
            .filter(|(_, &ok)| ok)
            .map(|(i, _)| (i + 1).to_string())
            .collect();
        t += &format!(" {} of 6: {} |\n", f.len(), f.join(", "));
    }
    t
}

fn pct(sim: f64, reference: f64) -> f64 {
    (sim - reference) / reference * 100.0
}

fn find<'a>(cases: &'a [CaseResult], case: &str, dir: &str, model: &str) -> Option<&'a RunReport> {
    cases
        .iter()
        .find(|c| c.case == case && c.run.direction == dir && c.run.model == model)
        .map(|c| &c.run)
}

/// Compare with Table 4 and check each finding (on the seed model).
pub fn assemble(cases: Vec<CaseResult>) -> StudyResult {
    let published = published();
    let get = |c: &str, d: &str| find(&cases, c, d, "seed");
    let comparison = published
        .iter()
        .filter_map(|row| {
            let r = get(&row.case, &row.direction)?;
            Some(Comparison {
                case: row.case.clone(),
                direction: row.direction.clone(),
                published: row.clone(),
                mean_dev_pct: pct(r.mean_traction_n, row.mean_kn * 1e3),
                max_dev_pct: pct(r.max_traction_n, row.max_kn * 1e3),
                min_dev_pct: pct(r.min_traction_n, row.min_kn * 1e3),
                amplitude_dev_pct: pct(r.amplitude_n, row.amplitude_kn * 1e3),
            })
        })
        .collect();
    let findings = match (
        get("centred", "down"),
        get("centred", "up"),
        get("off-centre", "down"),
        get("off-centre", "up"),
    ) {
        (Some(cd), Some(cu), Some(od), Some(ou)) => {
            findings::check(DownUp { down: cd, up: cu }, DownUp { down: od, up: ou })
        }
        _ => Vec::new(),
    };
    StudyResult {
        cases,
        comparison,
        findings,
    }
}

impl StudyResult {
    /// The simulated run of a case, if present.
    pub fn run(&self, case: &str, direction: &str, model: &str) -> Option<&RunReport> {
        find(&self.cases, case, direction, model)
    }

    /// The phase-averaged curves of a case, (seed, Houska–Diehl); empty where a run is missing.
    pub fn curves(&self, case: &str, direction: &str) -> (&[f64], &[f64]) {
        let curve = |model| {
            self.run(case, direction, model)
                .map_or(&[][..], |x| &x.phase_curve_n[..])
        };
        (curve("seed"), curve("houska-diehl"))
    }

    /// Table 4 beside the simulation, the derived gains, and the findings, as text.
    pub fn to_text(&self) -> String {
        let mut t = String::from("Table 4 (phase-averaged cable traction), paper vs kiteloop seed model; deviation in %\n");
        t += &format!(
            "{:<22} {:>22} {:>22} {:>22} {:>22} {:>16} {:>10} {:>8}\n",
            "case",
            "mean kN",
            "max kN",
            "min kN",
            "amplitude kN",
            "amplitude %",
            "H-D mean",
            "DEL kN"
        );
        for c in &self.comparison {
            let Some(r) = self.run(&c.case, &c.direction, "seed") else {
                continue;
            };
            let hd = self.run(&c.case, &c.direction, "houska-diehl");
            let p = &c.published;
            let cell = |pub_: f64, sim: f64, dev: f64| format!("{pub_:.3} {sim:.3} ({dev:+.1})");
            t += &format!(
                "{:<22} {:>22} {:>22} {:>22} {:>22} {:>16} {:>10} {:>8.3}\n",
                format!("{} {}-loop", c.case, c.direction),
                cell(p.mean_kn, r.mean_traction_n / 1e3, c.mean_dev_pct),
                cell(p.max_kn, r.max_traction_n / 1e3, c.max_dev_pct),
                cell(p.min_kn, r.min_traction_n / 1e3, c.min_dev_pct),
                cell(p.amplitude_kn, r.amplitude_n / 1e3, c.amplitude_dev_pct),
                format!("{:.1} {:.1}", p.amplitude_pct, r.amplitude_pct),
                hd.map_or("-".into(), |h| format!("{:.3}", h.mean_traction_n / 1e3)),
                r.del_n / 1e3,
            );
            if let Some(cr) = &r.crashed {
                t += &format!("  CRASHED: {cr}\n");
            }
        }
        let within = self
            .comparison
            .iter()
            .filter(|c| c.mean_dev_pct.abs() <= WITHIN_PCT)
            .count();
        t += &format!(
            "\nFidelity target (mean within {WITHIN_PCT} %): {within} of {} rows met.\n",
            self.comparison.len()
        );
        t += "\nFindings of the paper:\n";
        for f in &self.findings {
            t += &format!(
                "  [{}] {}\n        {}\n",
                if f.reproduced {
                    "reproduced"
                } else {
                    "NOT reproduced"
                },
                f.finding().english(),
                f.evidence.english()
            );
        }
        t
    }
}

/// Write the phase-averaged curves: one CSV per case with seed and Houska–Diehl columns.
pub fn write_curves(r: &StudyResult, dir: &std::path::Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    for case in ["centred", "off-centre"] {
        for dir_ in ["down", "up"] {
            let (s, h) = r.curves(case, dir_);
            let csv = phase_csv(&[("seed_n", s), ("houska_diehl_n", h)]);
            std::fs::write(dir.join(format!("{case}-{dir_}.csv")), csv)?;
        }
    }
    Ok(())
}
