//! The grid a sweep runs over: a varied key with its range and points ([`Axis`]), one run of
//! the grid ([`SweepPoint`]), and the error that names a bad argument ([`SweepError`]).
//! [`super::sweep`] builds the grid; [`super::sweep_row`] reads its points back into rows.

use super::keys::{self, Kind};
use super::params::{Direction, Model, Params};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Fewest points along one key.
pub const MIN_AXIS_POINTS: usize = 2;
/// Most points along one key.
pub const MAX_AXIS_POINTS: usize = 200;

/// Why a sweep cannot run: names the argument and what is allowed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SweepError(pub String);

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for SweepError {}

pub(super) fn err<T>(msg: impl Into<String>) -> Result<T, SweepError> {
    Err(SweepError(msg.into()))
}

/// One varied key: `n` evenly spaced values from `lo` to `hi`, both included.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    pub key: String,
    pub lo: f64,
    pub hi: f64,
    pub n: usize,
}

impl Axis {
    /// Parse `KEY=LO:HI:N` (the CLI's `--vary`) or `KEY:LO:HI:N` (the permalink's `vary`),
    /// checking everything [`Axis::check`] does.
    pub fn parse(text: &str) -> Result<Self, SweepError> {
        let (key, range) = match text.split_once('=') {
            Some((k, r)) => (k, r.to_string()),
            None => match text.split_once(':') {
                Some((k, r)) => (k, r.to_string()),
                None => return err(format!("--vary {text}: expected KEY=LO:HI:N")),
            },
        };
        let parts: Vec<&str> = range.split(':').collect();
        let [lo, hi, n] = parts[..] else {
            return err(format!(
                "--vary {text}: expected KEY=LO:HI:N (three numbers after the key)"
            ));
        };
        let num = |what: &str, s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| SweepError(format!("--vary {text}: {what} {s:?} is not a number")))
        };
        let (lo, hi) = (num("LO", lo)?, num("HI", hi)?);
        let n = n.trim().parse::<usize>().map_err(|_| {
            SweepError(format!(
                "--vary {text}: N {n:?} is not a whole number; allowed {MIN_AXIS_POINTS} to {MAX_AXIS_POINTS}"
            ))
        })?;
        let axis = Axis {
            key: key.trim().to_string(),
            lo,
            hi,
            n,
        };
        axis.check()?;
        Ok(axis)
    }

    /// The key must be real-valued, LO < HI, both in the key's range, N in
    /// [`MIN_AXIS_POINTS`]..=[`MAX_AXIS_POINTS`].
    pub fn check(&self) -> Result<(), SweepError> {
        let key = &self.key;
        let Some(spec) = keys::spec(key) else {
            return err(format!(
                "--vary {key}: unknown key{}",
                match keys::suggest(key) {
                    "" => String::new(),
                    s => format!(" (did you mean {s}?)"),
                }
            ));
        };
        if !matches!(spec.kind, Kind::Real { .. }) {
            return err(format!(
                "--vary {key}: not a real-valued key (it takes {}); only real keys can be swept",
                spec.kind.describe()
            ));
        }
        if self.lo.partial_cmp(&self.hi) != Some(std::cmp::Ordering::Less) {
            return err(format!(
                "--vary {key}: LO {} must be less than HI {}",
                self.lo, self.hi
            ));
        }
        if !(MIN_AXIS_POINTS..=MAX_AXIS_POINTS).contains(&self.n) {
            return err(format!(
                "--vary {key}: N = {} points; allowed {MIN_AXIS_POINTS} to {MAX_AXIS_POINTS}",
                self.n
            ));
        }
        for (what, v) in [("LO", self.lo), ("HI", self.hi)] {
            keys::check_value(key, &serde_json::Value::from(v))
                .map_err(|e| SweepError(format!("--vary {key}: {what} {v}: {}", e.message)))?;
        }
        Ok(())
    }

    /// The values, `lo` first and exactly `hi` last.
    pub fn values(&self) -> Vec<f64> {
        let step = (self.hi - self.lo) / (self.n - 1) as f64;
        (0..self.n)
            .map(|i| {
                if i + 1 == self.n {
                    self.hi
                } else {
                    self.lo + step * i as f64
                }
            })
            .collect()
    }

    /// `KEY:LO:HI:N`, the permalink form ([`Axis::parse`] reads it back).
    pub fn to_link(&self) -> String {
        format!("{}:{}:{}:{}", self.key, self.lo, self.hi, self.n)
    }

    /// The key's unit ("" for none).
    pub fn unit(&self) -> &'static str {
        keys::spec(&self.key).map_or("", |s| s.unit)
    }
}

/// One run of a sweep: its row index, grid values and parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// Row index: (grid point · models + model) · directions + direction.
    pub index: usize,
    /// The varied keys' values, in the spec's key order.
    pub values: Vec<f64>,
    pub direction: Direction,
    pub model: Model,
    /// The base parameters with the values set; `Err` when they do not validate (the row
    /// then says why instead of running).
    pub params: Result<Params, String>,
}
