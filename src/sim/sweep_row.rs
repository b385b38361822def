//! The rows of a sweep ([`super::sweep`]): one run's statistics as data, their CSV, and
//! the metrics that rank them.

use super::crash::Crash;
use super::report::RunReport;
use super::sweep_axis::{Axis, SweepPoint};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One row of a sweep's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    pub index: usize,
    /// The varied keys' values.
    pub values: BTreeMap<String, f64>,
    pub direction: String,
    pub model: String,
    /// Mean of the phase-averaged traction, N (0 without a loop).
    pub mean_traction_n: f64,
    pub max_traction_n: f64,
    pub min_traction_n: f64,
    /// (max − min)/mean of the phase-averaged curve, %.
    pub amplitude_pct: f64,
    /// Damage-equivalent load, N.
    pub del_n: f64,
    /// Mean loop period, s.
    pub period_s: f64,
    /// Loops averaged.
    pub loops: usize,
    /// RMS distance from the target path after the discarded start, m (None when the run
    /// ended before it): how closely the averaged loops followed the figure.
    #[serde(default)]
    pub tracking_rms_m: Option<f64>,
    /// The largest `tracking_rms_m` at which the run still counts as flying its figure, m
    /// ([`MAX_TRACKING_RMS_PER_LINE_M`] × the line length).
    #[serde(default = "paper_tracking_limit_m")]
    pub tracking_limit_m: f64,
    /// The run crashed, or its parameters were invalid (then it did not run).
    pub crashed: bool,
    /// Why, if it crashed.
    pub crash_reason: Option<String>,
    /// The crash itself, for readers that word it in their own language (None when the
    /// point did not run).
    #[serde(default)]
    pub crash: Option<Crash>,
    /// Mean forward pull on the ship, N ([`super::towing`]; 0 without a loop).
    #[serde(default)]
    pub forward_mean_n: f64,
    /// Mean sideways pull to port, N.
    #[serde(default)]
    pub side_mean_n: f64,
    /// Mean upward pull, N.
    #[serde(default)]
    pub up_mean_n: f64,
    /// Mean heeling moment, N·m.
    #[serde(default)]
    pub heel_moment_mean_nm: f64,
    /// Mean of the quasi-steady crosswind law, N.
    #[serde(default)]
    pub theory_mean_n: f64,
}

impl SweepRow {
    /// The row of `point` from its run's report.
    pub fn of_report(point: &SweepPoint, keys: &[String], r: &RunReport) -> Self {
        Self {
            mean_traction_n: r.mean_traction_n,
            max_traction_n: r.max_traction_n,
            min_traction_n: r.min_traction_n,
            amplitude_pct: r.amplitude_pct,
            del_n: r.del_n,
            period_s: r.period_s,
            loops: r.cycles,
            tracking_rms_m: r.tracking_rms_m,
            tracking_limit_m: point
                .params
                .as_ref()
                .map_or(paper_tracking_limit_m(), tracking_limit_m),
            crashed: r.crashed.is_some(),
            crash_reason: r.crashed.as_ref().map(|c| c.to_string()),
            crash: r.crashed.clone(),
            forward_mean_n: r.towing.forward_mean_n,
            side_mean_n: r.towing.side_mean_n,
            up_mean_n: r.towing.up_mean_n,
            heel_moment_mean_nm: r.towing.heel_moment_mean_nm,
            theory_mean_n: r.towing.theory_mean_n,
            ..Self::failed(point, keys, String::new())
        }
    }

    /// The row of a point that did not run (`reason`: invalid parameters, a failed worker):
    /// its values, direction and model, no statistics.
    pub fn failed(point: &SweepPoint, keys: &[String], reason: String) -> Self {
        Self {
            index: point.index,
            values: keys
                .iter()
                .cloned()
                .zip(point.values.iter().copied())
                .collect(),
            direction: point.direction.as_str().into(),
            model: point.model.as_str().into(),
            mean_traction_n: 0.0,
            max_traction_n: 0.0,
            min_traction_n: 0.0,
            amplitude_pct: 0.0,
            del_n: 0.0,
            period_s: 0.0,
            loops: 0,
            tracking_rms_m: None,
            tracking_limit_m: point
                .params
                .as_ref()
                .map_or(paper_tracking_limit_m(), tracking_limit_m),
            crashed: true,
            crash_reason: Some(reason),
            crash: None,
            forward_mean_n: 0.0,
            side_mean_n: 0.0,
            up_mean_n: 0.0,
            heel_moment_mean_nm: 0.0,
            theory_mean_n: 0.0,
        }
    }

    /// Usable for a sweep's plots and best point: it flew its figure for at least one
    /// loop ([`Standing::Flew`] with `min_loops` 1).
    pub fn usable(&self) -> bool {
        self.standing(1) == Standing::Flew
    }

    /// Whether the run's numbers count when at least `min_loops` loops are asked for, and
    /// if not why (the first that applies, in the order of [`Standing`]).
    pub fn standing(&self, min_loops: usize) -> Standing {
        if self.crashed {
            Standing::Crashed
        } else if self.loops == 0 {
            Standing::NoLoop
        } else if self.loops < min_loops {
            Standing::FewLoops
        } else if self
            .tracking_rms_m
            // None with loops averaged: a row written before the tracking was kept.
            .is_some_and(|e| e.is_nan() || e > self.tracking_limit_m)
        {
            Standing::Mistracked
        } else {
            Standing::Flew
        }
    }

    /// A metric's value.
    pub fn metric(&self, m: Metric) -> f64 {
        match m {
            Metric::Mean => self.mean_traction_n,
            Metric::Amplitude => self.amplitude_pct,
            Metric::Del => self.del_n,
        }
    }
}

/// Fewest whole loops a polar's placement must average to be chosen as the best. A sweep's
/// row counts from one loop: at rest the kite settles onto its orbit within a loop or two
/// and a figure sweep at the quick 30 s run averages one or two (docs/STUDIES.md, "How
/// long must a run be?"). A placement is chosen against its neighbours, so one loop of an
/// orbit still drifting must not decide it: at 5 m/s ship speed loops take 5–17 s, and a
/// best placement decided by a single loop was an artefact of the run's length.
pub const MIN_PLACEMENT_LOOPS: usize = 2;

/// Largest tracking RMS for a run to count as flying its figure, per metre of line: 2 m on
/// the paper's 100 m line. The figure's angles are fixed, so its size in metres, and with
/// it what "close to the path" means, grows with the line. Runs that fly the figure stay
/// near 1 m on the paper's line (0.85–1.9 m over the polars of docs/STUDIES.md), while a
/// kite that has lost it and circles elsewhere reads 5–8 m.
pub const MAX_TRACKING_RMS_PER_LINE_M: f64 = 0.02;

/// [`MAX_TRACKING_RMS_PER_LINE_M`] for the line of `p`, m.
pub fn tracking_limit_m(p: &super::params::Params) -> f64 {
    MAX_TRACKING_RMS_PER_LINE_M * p.cable.length_m
}

/// The limit on the paper's 100 m line (2 m), for rows written before the limit was stored.
pub(super) fn paper_tracking_limit_m() -> f64 {
    tracking_limit_m(&super::params::Params::default())
}

/// Whether a run's numbers count: only a run that flew its figure for enough loops (one
/// for a sweep, [`MIN_PLACEMENT_LOOPS`] for a polar's placement), within the tracking
/// limit, is plotted, ranked or tabled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Standing {
    /// No crash, enough loops averaged, the tracking RMS within its limit.
    Flew,
    /// It crashed, or did not run (invalid parameters); the row says why.
    Crashed,
    /// No crash, but no loop averaged after the discarded start.
    NoLoop,
    /// Some loops averaged, but fewer than asked for.
    FewLoops,
    /// It averaged loops, but far from the figure (tracking RMS above its limit).
    Mistracked,
}

impl Standing {
    /// The word of the CSV files and the JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Standing::Flew => "flew",
            Standing::Crashed => "crashed",
            Standing::NoLoop => "no_loop",
            Standing::FewLoops => "few_loops",
            Standing::Mistracked => "mistracked",
        }
    }
}

/// What a sweep's plots and best point are about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Mean traction (higher is better).
    #[default]
    Mean,
    /// Amplitude % of the mean (lower is better).
    Amplitude,
    /// Damage-equivalent load (lower is better).
    Del,
}

impl Metric {
    pub const ALL: [Metric; 3] = [Metric::Mean, Metric::Amplitude, Metric::Del];
    /// Axis label with its unit.
    pub fn label(self) -> &'static str {
        match self {
            Metric::Mean => "mean traction (kN)",
            Metric::Amplitude => "traction swing, max − min (% of mean)",
            Metric::Del => "damage-equivalent load (kN)",
        }
    }
    /// The value as plotted (kN for forces).
    pub fn plotted(self, row: &SweepRow) -> f64 {
        match self {
            Metric::Amplitude => row.amplitude_pct,
            m => row.metric(m) / 1e3,
        }
    }
    /// Is a larger value better?
    pub fn higher_is_better(self) -> bool {
        self == Metric::Mean
    }
}

/// Which end of a swept range a value is: the smallest value tried or the largest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum End {
    Lowest,
    Highest,
}

/// A row lying on the edge of the swept range along one key.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Edge {
    pub key: String,
    pub end: End,
    pub value: f64,
}

/// The keys along which `row` lies at the first or last value tried (of at least three).
/// A best point there is only the best *tried*: the metric may keep improving past the
/// range, so whoever reads it is told to widen the range before calling it the optimum.
pub fn edges(axes: &[Axis], row: &SweepRow) -> Vec<Edge> {
    axes.iter()
        .filter(|a| a.n >= 3)
        .filter_map(|a| {
            let v = *row.values.get(&a.key)?;
            let end = if v == a.hi {
                End::Highest
            } else if v == a.lo {
                End::Lowest
            } else {
                return None;
            };
            Some(Edge {
                key: a.key.clone(),
                end,
                value: v,
            })
        })
        .collect()
}

/// The best usable row by `metric` (ties: the first).
pub fn best<'a>(
    rows: impl IntoIterator<Item = &'a SweepRow>,
    metric: Metric,
) -> Option<&'a SweepRow> {
    rows.into_iter()
        .filter(|r| r.usable())
        .fold(None, |b, r| match b {
            Some(b)
                if {
                    let (x, y) = (r.metric(metric), b.metric(metric));
                    if metric.higher_is_better() {
                        x <= y
                    } else {
                        x >= y
                    }
                } =>
            {
                Some(b)
            }
            _ => Some(r),
        })
}

/// The CSV header for rows with these keys.
pub fn csv_header(keys: &[String]) -> String {
    let mut h = String::from("index");
    for k in keys {
        h += ",";
        h += k;
    }
    h + ",direction,model,mean_traction_n,max_traction_n,min_traction_n,amplitude_pct,del_n,period_s,loops,crashed,crash_reason,forward_mean_n,side_mean_n"
}

/// Quote a CSV field if it needs it (RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl SweepRow {
    /// One CSV line (no newline); numbers in Rust's shortest round-trip form.
    pub fn to_csv(&self, keys: &[String]) -> String {
        let mut l = self.index.to_string();
        for k in keys {
            l += &format!(",{}", self.values.get(k).copied().unwrap_or(f64::NAN));
        }
        l += &format!(
            ",{},{},{},{},{},{},{},{},{},{},{},{},{}",
            self.direction,
            self.model,
            self.mean_traction_n,
            self.max_traction_n,
            self.min_traction_n,
            self.amplitude_pct,
            self.del_n,
            self.period_s,
            self.loops,
            self.crashed,
            csv_field(self.crash_reason.as_deref().unwrap_or("")),
            self.forward_mean_n,
            self.side_mean_n
        );
        l
    }
}

/// The rows as CSV, header first.
pub fn rows_csv(keys: &[String], rows: &[SweepRow]) -> String {
    let mut s = csv_header(keys) + "\n";
    for r in rows {
        s += &r.to_csv(keys);
        s += "\n";
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row_at(width: f64, height: f64) -> SweepRow {
        let mut values = BTreeMap::new();
        values.insert("path.width_deg".to_string(), width);
        values.insert("path.height_deg".to_string(), height);
        SweepRow {
            index: 0,
            values,
            direction: "down".into(),
            model: "seed".into(),
            mean_traction_n: 1.0,
            max_traction_n: 1.0,
            min_traction_n: 1.0,
            amplitude_pct: 0.0,
            del_n: 0.0,
            period_s: 1.0,
            loops: 2,
            tracking_rms_m: Some(0.5),
            tracking_limit_m: 2.0,
            crashed: false,
            crash_reason: None,
            crash: None,
            forward_mean_n: 0.0,
            side_mean_n: 0.0,
            up_mean_n: 0.0,
            heel_moment_mean_nm: 0.0,
            theory_mean_n: 0.0,
        }
    }

    #[test]
    fn a_row_at_the_last_or_first_value_tried_is_on_the_edge() {
        let axes = [
            Axis::parse("path.width_deg=20:60:9").unwrap(),
            Axis::parse("path.height_deg=5:25:5").unwrap(),
        ];
        let e = edges(&axes, &row_at(60.0, 15.0));
        assert_eq!(e.len(), 1);
        assert_eq!(
            (e[0].key.as_str(), e[0].end),
            ("path.width_deg", End::Highest)
        );
        let e = edges(&axes, &row_at(40.0, 5.0));
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].end, End::Lowest);
        assert!(edges(&axes, &row_at(40.0, 15.0)).is_empty());
        assert_eq!(edges(&axes, &row_at(20.0, 25.0)).len(), 2);
        let two = [Axis::parse("path.width_deg=20:60:2").unwrap()];
        assert!(
            edges(&two, &row_at(60.0, 15.0)).is_empty(),
            "two points: every point is an end"
        );
    }
}
