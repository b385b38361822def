//! Scheduled controls: a table of piecewise-constant inputs (r̈₀, Ψ̇, Ċ_L) flown open loop on
//! the model with a winch ([`super::winch`]) instead of the PID of eqs. 12–14. This is how
//! ACADO's optimal orbit is flown, and how a prepared manoeuvre can be.
//!
//! A schedule is plain text: one row per line, `t r̈₀ Ψ̇ Ċ_L` (s, m/s², rad/s, 1/s), fields
//! separated by blanks or commas; `#` starts a comment; blank lines are skipped. Row k's
//! controls hold on [t_k, t_{k+1}); the last row's time ends the flight (its controls are not
//! flown, as in ACADO's `powerkite_controls.txt`, whose row at t = 18 s closes the horizon).

use super::winch::{check, ix, rk4_step, Controls, Stop, WinchConsts, WinchState};
use serde::{Deserialize, Serialize};

/// Columns of a schedule: t, r̈₀, Ψ̇, Ċ_L.
pub const SCHEDULE_COLUMNS: usize = 4;

/// What is wrong with a table, with the 1-based line (of the text) and column (field).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TableError {
    /// The field is not a number.
    NotANumber {
        line: usize,
        column: usize,
        text: String,
    },
    /// The field is a number but not finite (inf, NaN).
    NotFinite {
        line: usize,
        column: usize,
        text: String,
    },
    /// The row has `found` fields instead of `expected`; `column` is the first missing or
    /// extra one.
    ColumnCount {
        line: usize,
        column: usize,
        found: usize,
        expected: usize,
    },
    /// The time (column 1) does not increase past the previous row's.
    NotIncreasing {
        line: usize,
        column: usize,
        t: f64,
        previous: f64,
    },
    /// Fewer rows than the table needs.
    TooFewRows { found: usize, needed: usize },
}

/// Parse a table of finite numbers with `columns` fields per row and strictly increasing
/// first column. Returns the rows.
pub fn parse_table(text: &str, columns: usize) -> Result<Vec<Vec<f64>>, TableError> {
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let body = raw.split('#').next().unwrap_or("");
        let fields: Vec<&str> = body
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|f| !f.is_empty())
            .collect();
        if fields.is_empty() {
            continue;
        }
        if fields.len() != columns {
            return Err(TableError::ColumnCount {
                line,
                column: fields.len().min(columns) + 1,
                found: fields.len(),
                expected: columns,
            });
        }
        let mut row = Vec::with_capacity(columns);
        for (j, f) in fields.iter().enumerate() {
            let column = j + 1;
            let v: f64 = f.parse().map_err(|_| TableError::NotANumber {
                line,
                column,
                text: (*f).to_string(),
            })?;
            if !v.is_finite() {
                return Err(TableError::NotFinite {
                    line,
                    column,
                    text: (*f).to_string(),
                });
            }
            row.push(v);
        }
        if let Some(prev) = rows.last() {
            if row[0] <= prev[0] {
                return Err(TableError::NotIncreasing {
                    line,
                    column: 1,
                    t: row[0],
                    previous: prev[0],
                });
            }
        }
        rows.push(row);
    }
    Ok(rows)
}

/// A parsed schedule: row times and the controls that hold from each.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// Row times t_k, s (strictly increasing; the last ends the flight).
    pub times_s: Vec<f64>,
    /// Controls of each row (the last row's are not flown).
    pub controls: Vec<Controls>,
}

impl Schedule {
    /// Parse a schedule's text (see the module's format); at least two rows.
    pub fn parse(text: &str) -> Result<Self, TableError> {
        let rows = parse_table(text, SCHEDULE_COLUMNS)?;
        if rows.len() < 2 {
            return Err(TableError::TooFewRows {
                found: rows.len(),
                needed: 2,
            });
        }
        Ok(Self {
            times_s: rows.iter().map(|r| r[0]).collect(),
            controls: rows
                .iter()
                .map(|r| Controls {
                    r_ddot0_m_s2: r[1],
                    roll_rate_rad_s: r[2],
                    cl_rate_per_s: r[3],
                })
                .collect(),
        })
    }
    /// Start time of the flight, s.
    pub fn start_s(&self) -> f64 {
        self.times_s[0]
    }
    /// End time of the flight, s.
    pub fn end_s(&self) -> f64 {
        self.times_s[self.times_s.len() - 1]
    }
}

/// One RK4 step's outputs: the state at `time_s` (before the step) and its forces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WinchStep {
    pub time_s: f64,
    pub state: WinchState,
    pub tension_n: f64,
    /// P = T ṙ, W.
    pub power_w: f64,
    pub controls: Controls,
}

/// The state when the flight passed a schedule row's time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RowSample {
    pub time_s: f64,
    pub state: WinchState,
    /// Tension there (with the row's controls; the last row's too), N.
    pub tension_n: f64,
    /// P = T ṙ there, W.
    pub power_w: f64,
}

/// Where and why a flight stopped early.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stopped {
    pub time_s: f64,
    pub reason: Stop,
}

/// The outcome of flying a schedule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Flight {
    /// The state at each row time reached (the first is the start).
    pub rows: Vec<RowSample>,
    /// RK4 steps taken.
    pub steps: u64,
    /// Largest step, s (each row interval is cut into equal steps no longer than this).
    pub max_dt_s: f64,
    /// Mean power over the flight, ∫ T ṙ dt / duration (from the integrated work W), W.
    pub mean_power_w: f64,
    /// Work done on the winch ∫ T ṙ dt, J.
    pub work_j: f64,
    /// Largest tension over the step starts and the final state, N.
    pub peak_tension_n: f64,
    /// Set when the flight stopped before the schedule's end.
    pub stopped: Option<Stopped>,
}

/// Fly `schedule` from `start` (its W entry is the initial work, usually 0) with steps of at
/// most `max_dt_s`, calling `on_step` after each step with the outputs of the step's start.
/// Each row interval is cut into equal steps so that every row time is hit exactly; the
/// stepping allocates nothing (the row samples are reserved up front).
pub fn fly(
    c: &WinchConsts,
    start: WinchState,
    schedule: &Schedule,
    max_dt_s: f64,
    mut on_step: impl FnMut(&WinchStep),
) -> Flight {
    let n_rows = schedule.times_s.len();
    let mut rows = Vec::with_capacity(n_rows);
    let mut s = start;
    let mut steps = 0u64;
    let mut peak = f64::NEG_INFINITY;
    let mut stopped = None;
    let sample = |t: f64, s: &WinchState, u: &Controls| {
        let e = super::winch::eval(c, s, u);
        RowSample {
            time_s: t,
            state: *s,
            tension_n: e.tension_n,
            power_w: e.power_w,
        }
    };
    'rows: for k in 0..n_rows - 1 {
        let (t0, t1) = (schedule.times_s[k], schedule.times_s[k + 1]);
        let u = schedule.controls[k];
        let row = sample(t0, &s, &u);
        if let Some(reason) = check(&s, row.tension_n) {
            stopped = Some(Stopped { time_s: t0, reason });
            break;
        }
        rows.push(row);
        let n = ((t1 - t0) / max_dt_s).ceil().max(1.0) as u64;
        let dt = (t1 - t0) / n as f64;
        for i in 0..n {
            let t = t0 + i as f64 * dt;
            let before = s;
            let e = rk4_step(c, &mut s, &u, dt);
            steps += 1;
            peak = peak.max(e.tension_n);
            on_step(&WinchStep {
                time_s: t,
                state: before,
                tension_n: e.tension_n,
                power_w: e.power_w,
                controls: u,
            });
            if let Some(reason) = check(&s, 0.0) {
                stopped = Some(Stopped {
                    time_s: t + dt,
                    reason,
                });
                break 'rows;
            }
        }
    }
    if stopped.is_none() {
        let last = sample(schedule.end_s(), &s, &schedule.controls[n_rows - 1]);
        match check(&s, last.tension_n) {
            Some(reason) => {
                stopped = Some(Stopped {
                    time_s: last.time_s,
                    reason,
                })
            }
            None => {
                peak = peak.max(last.tension_n);
                rows.push(last);
            }
        }
    }
    let end = stopped.map_or(schedule.end_s(), |st| st.time_s);
    let work = s[ix::WORK] - start[ix::WORK];
    let duration = end - schedule.start_s();
    Flight {
        rows,
        steps,
        max_dt_s,
        mean_power_w: if duration > 0.0 { work / duration } else { 0.0 },
        work_j: work,
        peak_tension_n: if peak.is_finite() { peak } else { 0.0 },
        stopped,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn tables_name_line_and_column() {
        let ok = "# t a b c\n0 1 2 3\n\n1, 2, 3, 4  # comment\n";
        let rows = parse_table(ok, 4).unwrap();
        assert_eq!(
            rows,
            vec![vec![0.0, 1.0, 2.0, 3.0], vec![1.0, 2.0, 3.0, 4.0]]
        );
        let e = parse_table("0 1 2 3\n1 2 x 4\n", 4).unwrap_err();
        assert_eq!(
            e,
            TableError::NotANumber {
                line: 2,
                column: 3,
                text: "x".into()
            }
        );
        let e = parse_table("0 1 2 3\n1 2 inf 4\n", 4).unwrap_err();
        assert!(
            matches!(
                e,
                TableError::NotFinite {
                    line: 2,
                    column: 3,
                    ..
                }
            ),
            "{e:?}"
        );
        let e = parse_table("0 1 2 3\n1 2 3\n", 4).unwrap_err();
        assert!(
            matches!(
                e,
                TableError::ColumnCount {
                    line: 2,
                    column: 4,
                    found: 3,
                    ..
                }
            ),
            "{e:?}"
        );
        let e = parse_table("0 1 2 3\n1 2 3 4 5\n", 4).unwrap_err();
        assert!(
            matches!(
                e,
                TableError::ColumnCount {
                    line: 2,
                    column: 5,
                    found: 5,
                    ..
                }
            ),
            "{e:?}"
        );
        let e = parse_table("0 1 2 3\n\n0 2 3 4\n", 4).unwrap_err();
        assert!(
            matches!(
                e,
                TableError::NotIncreasing {
                    line: 3,
                    column: 1,
                    ..
                }
            ),
            "{e:?}"
        );
        let e = Schedule::parse("0 1 2 3\n").unwrap_err();
        assert_eq!(
            e,
            TableError::TooFewRows {
                found: 1,
                needed: 2
            }
        );
    }
}
