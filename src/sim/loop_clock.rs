//! Where the kite is in its loop and how closely it follows the figure: the phase of the
//! current loop (the "you are here" of the phase plot), the phases of the two turns averaged
//! over loops (to shade the phase axis), and the RMS tracking error (how well the PID
//! tracker of eqs. 12–14 follows the lemniscate of eq. 15).
//!
//! The phase axis of the phase average ([`super::phase::PhaseAverager`]) is time: each loop's
//! samples are split evenly into bins, so phase 0.5 is half a loop's *duration* after the
//! phase origin, not half its length. The kite flies the straights faster than the turns, so
//! where the turns lie on that axis is measured, not read off the path: [`LoopClock`] notes
//! when the path point nearest the kite enters and leaves each turn (see
//! [`super::path::TargetPath::is_turn`]: from the origin, at ⅛, ⅜, ⅝ and ⅞ of the path) and
//! averages those times as fractions of each loop it records.
//!
//! Per step the cost is a comparison and two multiply-adds: no allocation.

use serde::{Deserialize, Serialize};

/// Marks per loop: the entry into and exit from each of the two turns, in eighths of the
/// path from the phase origin (see [`super::path::TargetPath::is_turn`]).
const MARK_EIGHTHS: [i64; 4] = [1, 3, 5, 7];

/// A part of the loop on the phase axis, as fractions of one loop in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PhaseSpan {
    pub start: f64,
    pub end: f64,
}

/// Where the two turns lie on the phase axis, averaged over the loops recorded; the rest
/// of the loop is the straights (the crossing of the figure is at phase 0 and between the
/// turns).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Turns {
    /// The turn flown first after the phase origin.
    pub first: PhaseSpan,
    /// The other lobe's turn.
    pub second: PhaseSpan,
}

impl Turns {
    /// True when `phase` (in [0, 1)) lies in one of the turns.
    pub fn contains(&self, phase: f64) -> bool {
        [self.first, self.second]
            .iter()
            .any(|s| (s.start..s.end).contains(&phase))
    }
}

/// The loop's clock: see the module doc.
#[derive(Clone, Debug, Default)]
pub struct LoopClock {
    /// Time the kite last passed the phase origin, s (None before the first pass).
    loop_start_s: Option<f64>,
    /// Duration of the last complete loop, s (0 before one completed).
    period_s: f64,
    /// Times of this loop's marks, s (NaN where not reached yet).
    marks_s: [f64; 4],
    /// The next mark to reach, 0..=4.
    next_mark: usize,
    /// Sums over the recorded loops of each mark as a fraction of its loop.
    mark_sums: [f64; 4],
    loops: usize,
    /// Σ e² and count of the tracking errors e recorded (after the discarded start), m².
    err_sq_sum: f64,
    err_n: u64,
}

crate::sim::checkpoint::saved!(LoopClock {
    loop_start_s, period_s, marks_s, next_mark, mark_sums, loops, err_sq_sum, err_n,
} check |c| c.next_mark <= MARK_EIGHTHS.len(), "loop marks");

impl LoopClock {
    /// A clock that has seen nothing.
    pub fn new() -> Self {
        Self {
            marks_s: [f64::NAN; 4],
            ..Self::default()
        }
    }

    /// The kite passed the phase origin at `t`. `record` says whether the loop that ends here
    /// counts in the averages (the same loops as the phase average).
    pub fn boundary(&mut self, t: f64, record: bool) {
        if let (Some(t0), true) = (self.loop_start_s, record) {
            let d = t - t0;
            if d > 0.0 && self.next_mark == MARK_EIGHTHS.len() {
                for (sum, m) in self.mark_sums.iter_mut().zip(self.marks_s) {
                    *sum += (m - t0) / d;
                }
                self.loops += 1;
            }
        }
        if let Some(t0) = self.loop_start_s {
            self.period_s = t - t0;
        }
        self.loop_start_s = Some(t);
        self.marks_s = [f64::NAN; 4];
        self.next_mark = 0;
    }

    /// One step at time `t`: `in_loop` is how many path points the nearest point has moved
    /// in the flight direction since the phase origin, of `nb`; `error_m` the tracking error,
    /// counted when `record`.
    #[inline]
    pub fn step(&mut self, t: f64, in_loop: i64, nb: i64, error_m: f64, record: bool) {
        if let Some(&k) = MARK_EIGHTHS.get(self.next_mark) {
            if self.loop_start_s.is_some() && 8 * in_loop >= k * nb {
                self.marks_s[self.next_mark] = t;
                self.next_mark += 1;
            }
        }
        if record {
            self.err_sq_sum += error_m * error_m;
            self.err_n += 1;
        }
    }

    /// Phase of the current loop at `t` in [0, 1): the time since the kite passed the phase
    /// origin over the last loop's duration (the phase plot's axis). Before a loop completed,
    /// the path fraction `in_loop / nb` stands in.
    #[inline]
    pub fn phase(&self, t: f64, in_loop: i64, nb: i64) -> f64 {
        let p = match self.loop_start_s {
            Some(t0) if self.period_s > 0.0 => (t - t0) / self.period_s,
            _ => in_loop as f64 / nb.max(1) as f64,
        };
        p.clamp(0.0, 1.0 - f64::EPSILON)
    }

    /// Root-mean-square tracking error over the recorded steps, m (None before any).
    #[inline]
    pub fn tracking_rms_m(&self) -> Option<f64> {
        (self.err_n > 0).then(|| (self.err_sq_sum / self.err_n as f64).sqrt())
    }

    /// The turns on the phase axis, averaged over the recorded loops (None before one).
    pub fn turns(&self) -> Option<Turns> {
        (self.loops > 0).then(|| {
            let f = |i: usize| self.mark_sums[i] / self.loops as f64;
            Turns {
                first: PhaseSpan {
                    start: f(0),
                    end: f(1),
                },
                second: PhaseSpan {
                    start: f(2),
                    end: f(3),
                },
            }
        })
    }

    /// Forget the averages (turns and tracking error); the phase keeps running.
    pub fn reset_averages(&mut self) {
        self.mark_sums = [0.0; 4];
        self.loops = 0;
        self.err_sq_sum = 0.0;
        self.err_n = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// A loop of 8 s over a path of 80 points flown at 10 points/s, errors all 2 m.
    fn uniform_loop(c: &mut LoopClock, t0: f64, record: bool) {
        for k in 0..80 {
            c.step(t0 + k as f64 * 0.1, k, 80, 2.0, record);
        }
    }

    #[test]
    fn uniform_speed_puts_the_turns_at_the_path_eighths() {
        let mut c = LoopClock::new();
        c.boundary(0.0, false);
        uniform_loop(&mut c, 0.0, false);
        c.boundary(8.0, false);
        assert!(c.turns().is_none(), "the discarded loop is not averaged");
        uniform_loop(&mut c, 8.0, true);
        c.boundary(16.0, true);
        let t = c.turns().unwrap();
        assert!((t.first.start - 0.125).abs() < 1e-12, "{t:?}");
        assert!((t.first.end - 0.375).abs() < 1e-12);
        assert!((t.second.start - 0.625).abs() < 1e-12);
        assert!((t.second.end - 0.875).abs() < 1e-12);
        assert!(t.contains(0.2) && !t.contains(0.5) && !t.contains(0.95));
        assert_eq!(c.tracking_rms_m(), Some(2.0));
    }

    #[test]
    fn phase_is_time_over_the_last_period() {
        let mut c = LoopClock::new();
        assert_eq!(c.phase(1.0, 20, 80), 0.25, "path fraction before a loop");
        c.boundary(0.0, true);
        c.boundary(8.0, true);
        assert_eq!(c.phase(10.0, 0, 80), 0.25);
        assert!(c.phase(30.0, 0, 80) < 1.0, "clamped below one");
        assert_eq!(c.tracking_rms_m(), None, "no recorded step yet");
    }

    #[test]
    fn slow_turns_widen_on_the_time_axis() {
        // Straights at 20 points/s, turns at 10 points/s: the turns take more of the loop.
        let mut c = LoopClock::new();
        c.boundary(0.0, true);
        let (mut t, mut k) = (0.0, 0i64);
        while k < 80 {
            let turn = (10..30).contains(&k) || (50..70).contains(&k);
            c.step(t, k, 80, 1.0, true);
            t += if turn { 0.1 } else { 0.05 };
            k += 1;
        }
        c.boundary(t, true);
        let s = c.turns().unwrap().first;
        assert!(s.end - s.start > 0.25, "{s:?}");
    }
}
