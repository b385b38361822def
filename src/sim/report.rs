//! Run reports (the CLI's JSON contract) and CSV writers.

use super::crash::Crash;
use super::output::StepOutput;
use super::params::Params;
use super::simulation::RunSummary;
use serde::{Deserialize, Serialize};
use std::io::Write;

/// The result of one run, as printed by `kiteloop run --format json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunReport {
    pub model: String,
    pub direction: String,
    /// Mean of the phase-averaged traction curve, N.
    pub mean_traction_n: f64,
    /// Maximum of the phase-averaged curve, N.
    pub max_traction_n: f64,
    /// Minimum of the phase-averaged curve, N.
    pub min_traction_n: f64,
    /// max − min, N.
    pub amplitude_n: f64,
    /// (max − min)/mean · 100, %.
    pub amplitude_pct: f64,
    /// Mean loop period, s.
    pub period_s: f64,
    /// Complete loops averaged.
    pub cycles: usize,
    /// Standard error of the mean from the per-loop means, N (docs/MODEL.md).
    #[serde(default)]
    pub standard_error_n: f64,
    /// Damage-equivalent load of the traction after `sim.discard_s`, N (1 Hz equivalent
    /// cycles, exponent `fatigue.wohler_exponent`; docs/MODEL.md, "Line fatigue").
    #[serde(default)]
    pub del_n: f64,
    /// Rainflow cycles counted for the DEL (half cycles as ½).
    #[serde(default)]
    pub rainflow_cycles: f64,
    pub crashed: Option<Crash>,
    /// RMS distance of the kite from the target path after `sim.discard_s`, m (null when
    /// the run ended before): how closely the controller follows the figure.
    #[serde(default)]
    pub tracking_rms_m: Option<f64>,
    /// Phase-averaged traction, one value per bin from phase 0 (centre crossing), N.
    pub phase_curve_n: Vec<f64>,
    /// Per bin, the standard deviation of the loops about that curve, N (the ±1σ band).
    #[serde(default)]
    pub phase_spread_n: Vec<f64>,
    pub steps: u64,
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    /// Parameters that differ from the paper's defaults (dotted keys).
    pub changed: std::collections::BTreeMap<String, String>,
    /// The pull at the ship and the quasi-steady law (`forward_mean_n`, `side_mean_n`, …
    /// at the top level of the JSON, beside `mean_traction_n`).
    #[serde(flatten)]
    pub towing: super::towing::TowingReport,
}

impl RunReport {
    /// Build the report of a finished run. Statistics are 0 when no loop completed.
    pub fn new(p: &Params, s: &RunSummary, wall_time_s: f64) -> Self {
        let st = s.stats.clone();
        let g = |f: fn(&super::phase::PhaseStats) -> f64| st.as_ref().map_or(0.0, f);
        let towing = super::towing::TowingReport::new(p, s.towing.as_ref(), g(|s| s.mean_n));
        Self {
            model: p.model.as_str().into(),
            direction: p.path.direction.as_str().into(),
            mean_traction_n: g(|s| s.mean_n),
            max_traction_n: g(|s| s.max_n),
            min_traction_n: g(|s| s.min_n),
            amplitude_n: g(|s| s.amplitude_n),
            amplitude_pct: g(|s| s.amplitude_pct),
            period_s: g(|s| s.period_s),
            cycles: st.as_ref().map_or(0, |s| s.cycles),
            standard_error_n: g(|s| s.standard_error_n),
            del_n: g(|s| s.del_n),
            rainflow_cycles: g(|s| s.rainflow_cycles),
            crashed: s.crashed.clone(),
            tracking_rms_m: s.tracking_rms_m,
            phase_curve_n: s.curve.clone(),
            phase_spread_n: s.spread.clone(),
            steps: s.steps,
            sim_time_s: s.sim_time_s,
            wall_time_s,
            changed: super::keys::non_default(p)
                .into_iter()
                .map(|(k, v)| (k.to_string(), v))
                .collect(),
            towing,
        }
    }

    /// The phase-averaged statistics the report carries (None when no loop completed).
    pub fn stats(&self) -> Option<super::phase::PhaseStats> {
        (self.cycles > 0).then(|| super::phase::PhaseStats {
            mean_n: self.mean_traction_n,
            max_n: self.max_traction_n,
            min_n: self.min_traction_n,
            amplitude_n: self.amplitude_n,
            amplitude_pct: self.amplitude_pct,
            period_s: self.period_s,
            cycles: self.cycles,
            loop_mean_sd_n: self.standard_error_n * (self.cycles as f64).sqrt(),
            standard_error_n: self.standard_error_n,
            del_n: self.del_n,
            rainflow_cycles: self.rainflow_cycles,
        })
    }

    /// Plain-text summary.
    pub fn to_text(&self) -> String {
        let mut t = format!(
            "model {}, {}-loops, {:.0} s simulated in {} steps ({:.2} s wall)\n",
            self.model, self.direction, self.sim_time_s, self.steps, self.wall_time_s
        );
        for (k, v) in &self.changed {
            t += &format!("  {k} = {v}\n");
        }
        if self.cycles == 0 {
            t += "no complete loop after the discarded start: no phase average\n";
        } else {
            t += &format!(
                "phase-averaged traction over {} loops (period {:.2} s):\n  mean {:.1} N  max {:.1} N  min {:.1} N  amplitude {:.1} N ({:.2} %)\n  line fatigue: damage-equivalent load {:.1} N over {:.1} rainflow cycles\n",
                self.cycles, self.period_s, self.mean_traction_n, self.max_traction_n,
                self.min_traction_n, self.amplitude_n, self.amplitude_pct, self.del_n,
                self.rainflow_cycles
            );
        }
        if self.cycles > 0 {
            t += &self.towing.to_text();
        }
        if let Some(rms) = self.tracking_rms_m {
            t += &format!("  tracking: {rms:.2} m RMS from the target figure\n");
        }
        if let Some(c) = &self.crashed {
            t += &format!("CRASHED: {c}\n");
        }
        t
    }
}

/// Header of the per-step CSV.
pub const STEP_CSV_HEADER: &str = "time_s,theta_deg,phi_deg,height_m,traction_n,apparent_wind_m_s,cl,cd,roll_deg,yaw_rate_rad_s,drift_angle_deg,target_index,tracking_error_m,phase,forward_n,side_n,up_n,theory_n,wind_at_kite_m_s";

/// Write one step as a CSV row.
pub fn write_step_csv(w: &mut impl Write, o: &StepOutput) -> std::io::Result<()> {
    writeln!(
        w,
        "{:.4},{:.5},{:.5},{:.4},{:.3},{:.4},{:.5},{:.5},{:.4},{:.5},{:.4},{},{:.4},{},{},{},{},{},{:.4}",
        o.time_s,
        o.theta_rad.to_degrees(),
        o.phi_rad.to_degrees(),
        o.height_m,
        o.traction_n,
        o.apparent_wind_m_s,
        o.cl,
        o.cd,
        o.roll_rad.to_degrees(),
        o.yaw_rate_rad_s,
        o.drift_angle_rad.to_degrees(),
        o.target_index,
        o.tracking_error_m,
        o.phase,
        o.forward_n,
        o.side_n,
        o.up_n,
        o.theory_n,
        o.wind_at_kite_m_s
    )
}

/// CSV of phase-averaged curves: a `phase_pct` column (bin centres) and one column per curve.
pub fn phase_csv(columns: &[(&str, &[f64])]) -> String {
    let n = columns.iter().map(|c| c.1.len()).max().unwrap_or(0);
    let mut s = String::from("phase_pct");
    for (name, _) in columns {
        s += ",";
        s += name;
    }
    s += "\n";
    for i in 0..n {
        s += &format!("{:.2}", (i as f64 + 0.5) * 100.0 / n as f64);
        for (_, c) in columns {
            s += &c.get(i).map_or(",".to_string(), |v| format!(",{v:.3}"));
        }
        s += "\n";
    }
    s
}
