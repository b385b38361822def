//! The wind probability matrix W_ij and IMO's effective power.
//!
//! The CSV (docs/MODEL.md, "Wind matrix file"): lines starting with `#` are comments; the
//! first other line is `wind_speed_m_s,<angle off the bow, deg>,…`; then one line per wind
//! speed (m/s at `wind.ref_height_m`), `<speed>,<probability>,…`. The probabilities are
//! ≥ 0 and sum to 1 (within 1e-6); the speeds and angles must be the force matrix's.

use super::{bad, MatrixCell, MatrixSpec};
use crate::sim::keys::ParamError;
use crate::sim::params::ShipParams;
use serde::{Deserialize, Serialize};

/// How far the cells' sum may be from 1.
pub const SUM_TOLERANCE: f64 = 1e-6;

/// A wind probability matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindMatrix {
    /// Row wind speeds, m/s.
    pub speeds: Vec<f64>,
    /// Column angles off the bow, deg.
    pub angles: Vec<f64>,
    /// W_ij, row-major (speed i, angle j).
    pub p: Vec<f64>,
}

impl WindMatrix {
    /// Parse the CSV; every error names the line and cell (`wind matrix line L`), the
    /// value and what is allowed.
    pub fn parse_csv(text: &str) -> Result<Self, ParamError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hl, header) = lines.next().ok_or_else(|| {
            bad(
                "wind matrix",
                "",
                "empty file; allowed a header line and rows".into(),
            )
        })?;
        let field = |l: usize| format!("wind matrix line {l}");
        let num = |l: usize, s: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(&field(l), s, "not a number".into()))
        };
        let mut head = header.split(',');
        if head.next().map(str::trim) != Some("wind_speed_m_s") {
            return Err(bad(
                &field(hl),
                header,
                "the header starts with wind_speed_m_s".into(),
            ));
        }
        let angles = head.map(|a| num(hl, a)).collect::<Result<Vec<_>, _>>()?;
        let (mut speeds, mut p) = (Vec::new(), Vec::new());
        for (l, line) in lines {
            let xs = line
                .split(',')
                .map(|x| num(l, x))
                .collect::<Result<Vec<_>, _>>()?;
            if xs.len() != angles.len() + 1 {
                return Err(bad(
                    &field(l),
                    xs.len(),
                    format!(
                        "fields; allowed {} (a speed and one probability per angle)",
                        angles.len() + 1
                    ),
                ));
            }
            if let Some(x) = xs[1..].iter().find(|x| **x < 0.0) {
                return Err(bad(
                    &field(l),
                    x,
                    "a negative probability; allowed [0, 1]".into(),
                ));
            }
            speeds.push(xs[0]);
            p.extend_from_slice(&xs[1..]);
        }
        let sum: f64 = p.iter().sum();
        if (sum - 1.0).abs() > SUM_TOLERANCE {
            return Err(bad(
                "wind matrix sum",
                sum,
                format!("the cells must sum to 1; allowed 1 ± {SUM_TOLERANCE}"),
            ));
        }
        Ok(Self { speeds, angles, p })
    }

    /// Check the grid against the force matrix's.
    pub fn check_grid(&self, spec: &MatrixSpec) -> Result<(), ParamError> {
        let same = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
        };
        let list = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(" ");
        let (s, a) = (spec.speeds.values(), spec.angles.values());
        if !same(&self.speeds, &s) {
            return Err(bad(
                "wind matrix speeds",
                list(&self.speeds),
                format!("must be the force matrix's; allowed {}", list(&s)),
            ));
        }
        if !same(&self.angles, &a) {
            return Err(bad(
                "wind matrix angles",
                list(&self.angles),
                format!("must be the force matrix's; allowed {}", list(&a)),
            ));
        }
        Ok(())
    }
}

/// IMO's effective power of the kite over a wind matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EffectivePower {
    /// Σ F_ij W_ij, kN. A cell that did not fly, or whose pull is not forward, counts 0:
    /// the kite stays parked there.
    pub mean_force_kn: f64,
    /// The probability of the cells that count 0 (no flight, or no forward pull), –.
    pub unflown_probability: f64,
    /// f_eff·P_eff = (0.5144 V_ref[kn] / η_T) Σ F_ij W_ij − Σ P_ij W_ij, kW (P_ij = 0).
    pub feff_peff_kw: f64,
    /// Fuel saved per year at sea, t: f_eff·P_eff × SFOC × `hours_per_year`.
    pub fuel_saved_t_per_year: f64,
    /// Hours at sea per year assumed, h.
    pub hours_per_year: f64,
}

/// f_eff·P_eff of `cells` over `wind` on `ship` (η_T, SFOC) at `v_ref_m_s`.
pub fn effective_power(
    cells: &[MatrixCell],
    wind: &WindMatrix,
    ship: &ShipParams,
    v_ref_m_s: f64,
    hours_per_year: f64,
) -> EffectivePower {
    let (mut f, mut unflown) = (0.0, 0.0);
    for c in cells {
        let w = wind.p[c.index];
        match c.force_kn {
            Some(x) if x > 0.0 => f += x * w,
            _ => unflown += w,
        }
    }
    let v_kn = v_ref_m_s / crate::sim::ship::KNOT_M_S;
    let kw = 0.5144 * v_kn / ship.transmission_efficiency * f;
    EffectivePower {
        mean_force_kn: f,
        unflown_probability: unflown,
        feff_peff_kw: kw,
        fuel_saved_t_per_year: kw * ship.sfoc_g_per_kwh * hours_per_year / 1e6,
        hours_per_year,
    }
}

/// The illustrative wind matrix file (`wind/illustrative-weibull.csv`).
pub const ILLUSTRATIVE_CSV: &str = include_str!("../../../wind/illustrative-weibull.csv");
