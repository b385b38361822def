//! Line fatigue: streaming rainflow counting of the cable traction (ASTM E1049-85 §5.4.4)
//! and the damage-equivalent load (DEL) of the counted cycles.
//!
//! The counter keeps only the residue stack of unmatched reversals (a few dozen values for
//! a stationary signal), never the history, so memory stays flat over any duration. Its
//! cycles are those of the Python `rainflow` package 3.2.0, the reference implementation on
//! PyPI, including its reversal rules (plateaus collapse, the first and last samples count
//! as reversals) and the residue counted as half cycles; `tests/rainflow_peer.rs` checks
//! that cycle for cycle.

use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Equivalent-cycle rate of the DEL, Hz: N_eq = 1 Hz × the counted duration, the "1 Hz
/// equivalent load" of wind-turbine load analysis. Any fixed rate would do for comparing
/// runs of the same duration (the DEL scales as N_eq^(−1/m)); 1 Hz makes DELs of runs of
/// different durations comparable and is close to the kite's loop rate (0.1–0.2 Hz) times
/// the handful of load cycles a loop holds.
pub const DEL_REFERENCE_HZ: f64 = 1.0;

/// What the DEL is, for a tooltip or a legend.
pub const DEL_TIP: &str = "Damage-equivalent load: the steady swing (N, once a second) that would tire the lines as much as all the rainflow-counted swings of the traction after the discarded start. Exponent m = fatigue.wohler_exponent (default 4, steel wire rope); see docs/MODEL.md, \"Line fatigue\".";

/// One counted cycle, as the Python `rainflow.extract_cycles` yields it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cycle {
    /// Range |x₁ − x₂|, in the signal's unit (N).
    pub range: f64,
    /// Mean ½(x₁ + x₂).
    pub mean: f64,
    /// 1 for a full cycle, 0.5 for a half cycle.
    pub count: f64,
    /// Sample index of the cycle's first reversal.
    pub start: u64,
    /// Sample index of its second reversal.
    pub end: u64,
}

/// The fatigue figures of a counted signal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Fatigue {
    /// Damage-equivalent load (Σ nᵢ Sᵢᵐ / N_eq)^(1/m), N; 0 before a cycle is counted.
    pub del_n: f64,
    /// Cycles counted, full cycles as 1 and half cycles (the residue) as ½.
    pub cycles: f64,
    /// Duration the samples cover, s (N_eq = [`DEL_REFERENCE_HZ`] × this).
    pub counted_s: f64,
}

/// Streaming rainflow counter with a running damage sum Σ nᵢ Sᵢᵐ.
#[derive(Clone, Debug)]
pub struct Rainflow {
    exponent: f64,
    /// Samples pushed.
    n: u64,
    /// The last sample that differed from its predecessor (Python's `x`).
    x: f64,
    /// The step into `x` (Python's `d_last`).
    d_last: f64,
    /// The latest sample (the final reversal when the signal ends now).
    last: f64,
    /// Reversals not yet closed into a cycle, oldest first: (index, value). At most 17 in
    /// a 1000 s run of the paper (up-loops); the capacity of 64 is not outgrown.
    points: VecDeque<(u64, f64)>,
    /// Σ nᵢ Sᵢᵐ and Σ nᵢ of the cycles closed so far (residue not included).
    damage: f64,
    counted: f64,
    /// Room for [`Rainflow::snapshot`]'s copy of the residue (no allocation once grown).
    scratch: VecDeque<(u64, f64)>,
}

// The exponent comes from the parameters; `scratch` is only room to work in.
crate::sim::checkpoint::saved!(Rainflow {
    n,
    x,
    d_last,
    last,
    points,
    damage,
    counted
});
crate::sim::checkpoint::saved!(Fatigue {
    del_n,
    cycles,
    counted_s
});

impl Rainflow {
    /// A counter for Wöhler exponent `m` (`fatigue.wohler_exponent`).
    pub fn new(exponent: f64) -> Self {
        Self {
            exponent,
            n: 0,
            x: 0.0,
            d_last: 0.0,
            last: 0.0,
            points: VecDeque::with_capacity(64),
            damage: 0.0,
            counted: 0.0,
            scratch: VecDeque::with_capacity(64),
        }
    }

    /// Forget every sample (the counting restarts with the next one).
    pub fn reset(&mut self) {
        *self = Self {
            points: std::mem::take(&mut self.points),
            scratch: std::mem::take(&mut self.scratch),
            ..Self::new(self.exponent)
        };
        self.points.clear();
    }

    /// Samples pushed since the start (or the last reset).
    pub fn samples(&self) -> u64 {
        self.n
    }

    /// Add the next sample.
    #[inline]
    pub fn push(&mut self, v: f64) {
        self.push_with(v, &mut |_| {});
    }

    /// Add the next sample, handing each cycle it closes to `sink`.
    #[inline]
    pub fn push_with(&mut self, v: f64, sink: &mut impl FnMut(Cycle)) {
        match self.n {
            0 => self.x = v,
            1 => {
                self.d_last = v - self.x;
                let first = (0, self.x);
                self.x = v;
                self.reversal(first, sink);
            }
            _ if v != self.x => {
                let d_next = v - self.x;
                if self.d_last * d_next < 0.0 {
                    self.reversal((self.n - 1, self.x), sink);
                }
                self.x = v;
                self.d_last = d_next;
            }
            _ => {}
        }
        self.last = v;
        self.n += 1;
    }

    /// A new reversal: close every cycle it completes (ASTM E1049-85 §5.4.4).
    fn reversal(&mut self, p: (u64, f64), sink: &mut impl FnMut(Cycle)) {
        let m = self.exponent;
        let (damage, counted) = (&mut self.damage, &mut self.counted);
        close_cycles(&mut self.points, p, &mut |c| {
            *damage += c.count * libm::pow(c.range, m);
            *counted += c.count;
            sink(c);
        });
    }

    /// The cycles and DEL if the signal ended now (the last sample as the final reversal,
    /// the residue as half cycles), over `counted_s` seconds; the counter goes on unchanged.
    pub fn fatigue(&self, counted_s: f64) -> Fatigue {
        self.finish_with(counted_s, &mut |_| {})
    }

    /// [`Rainflow::fatigue`] without allocating: the residue is copied into a buffer the
    /// counter keeps (the simulation takes one at every loop boundary).
    pub fn snapshot(&mut self, counted_s: f64) -> Fatigue {
        let mut points = std::mem::take(&mut self.scratch);
        points.clear();
        points.extend(self.points.iter().copied());
        let f = self.finish_in(&mut points, counted_s, &mut |_| {});
        self.scratch = points;
        f
    }

    /// [`Rainflow::fatigue`], handing every cycle still to come to `sink`.
    pub fn finish_with(&self, counted_s: f64, sink: &mut impl FnMut(Cycle)) -> Fatigue {
        let mut points = self.points.clone();
        self.finish_in(&mut points, counted_s, sink)
    }

    /// Finish on `points`, a copy of the residue.
    fn finish_in(
        &self,
        points: &mut VecDeque<(u64, f64)>,
        counted_s: f64,
        sink: &mut impl FnMut(Cycle),
    ) -> Fatigue {
        let (mut damage, mut counted) = (self.damage, self.counted);
        let m = self.exponent;
        let mut add = |c: Cycle| {
            damage += c.count * libm::pow(c.range, m);
            counted += c.count;
            sink(c);
        };
        // Python's `reversals` yields the last sample only after a third one.
        if self.n >= 3 {
            close_cycles(points, (self.n - 1, self.last), &mut add);
        }
        while points.len() > 1 {
            add(cycle(points[0], points[1], 0.5));
            points.pop_front();
        }
        Fatigue {
            del_n: del(damage, counted_s, m),
            cycles: counted,
            counted_s,
        }
    }
}

/// DEL = (Σ nᵢ Sᵢᵐ / N_eq)^(1/m) with N_eq = [`DEL_REFERENCE_HZ`] · `counted_s`; 0 when
/// nothing was counted. The powers here and in the damage sums are the `libm` crate's, not
/// `f64::powf` (glibc natively, `libm` on wasm32): the same bits on both platforms by
/// construction. With `powf` they agreed by luck, until issue 31's stage sines moved the
/// traction's last bits and the pinned DEL came out 1 ulp apart.
pub fn del(damage: f64, counted_s: f64, exponent: f64) -> f64 {
    let n_eq = DEL_REFERENCE_HZ * counted_s;
    if damage > 0.0 && n_eq > 0.0 {
        libm::pow(damage / n_eq, 1.0 / exponent)
    } else {
        0.0
    }
}

fn cycle(a: (u64, f64), b: (u64, f64), count: f64) -> Cycle {
    Cycle {
        range: (a.1 - b.1).abs(),
        mean: 0.5 * (a.1 + b.1),
        count,
        start: a.0,
        end: b.0,
    }
}

/// Append reversal `p` to the residue `points` and count the cycles it closes: with X the
/// latest range and Y the one before, a Y no larger than X is a full cycle (its two points
/// leave the stack), or a half cycle when it holds the starting point.
fn close_cycles(points: &mut VecDeque<(u64, f64)>, p: (u64, f64), sink: &mut impl FnMut(Cycle)) {
    points.push_back(p);
    while points.len() >= 3 {
        let k = points.len();
        let (x1, x2, x3) = (points[k - 3].1, points[k - 2].1, points[k - 1].1);
        if (x3 - x2).abs() < (x2 - x1).abs() {
            break;
        }
        if k == 3 {
            sink(cycle(points[0], points[1], 0.5));
            points.pop_front();
        } else {
            sink(cycle(points[k - 3], points[k - 2], 1.0));
            let last = points.pop_back().expect("k ≥ 3");
            points.pop_back();
            points.pop_back();
            points.push_back(last);
        }
    }
}

/// Every cycle of a whole series, in the order `rainflow.extract_cycles` yields them.
pub fn cycles_of(series: &[f64]) -> Vec<Cycle> {
    let mut rf = Rainflow::new(1.0);
    let mut out = Vec::new();
    for &v in series {
        rf.push_with(v, &mut |c| out.push(c));
    }
    rf.finish_with(0.0, &mut |c| out.push(c));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// (range, count) pairs of `cycles_of`, merged by range and sorted, as
    /// `rainflow.count_cycles` returns them.
    fn counts(series: &[f64]) -> Vec<(f64, f64)> {
        let mut m: Vec<(f64, f64)> = Vec::new();
        for c in cycles_of(series) {
            match m.iter_mut().find(|(r, _)| *r == c.range) {
                Some(e) => e.1 += c.count,
                None => m.push((c.range, c.count)),
            }
        }
        m.sort_by(|a, b| a.0.total_cmp(&b.0));
        m
    }

    #[test]
    fn astm_e1049_textbook_sequence() {
        // ASTM E1049-85 Fig. 6: −2, 1, −3, 5, −1, 3, −4, 4, −2 gives, by §5.4.4, half
        // cycles of ranges 3, 4, 6, 8, 9 (one each, 8 twice) and one full cycle of range 4.
        let s = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        assert_eq!(
            counts(&s),
            vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
        );
    }

    #[test]
    fn a_longer_series() {
        // Counted by the Python rainflow package 3.2.0: `count_cycles` and the first cycle
        // of `extract_cycles`.
        let s = [
            -2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -3.0, 1.0, -2.0, 3.0, 6.0,
        ];
        assert_eq!(
            counts(&s),
            vec![
                (3.0, 1.5),
                (4.0, 1.5),
                (7.0, 1.0),
                (8.0, 0.5),
                (9.0, 0.5),
                (10.0, 0.5)
            ]
        );
        let c = cycles_of(&s);
        assert_eq!(
            c[0],
            Cycle {
                range: 3.0,
                mean: -0.5,
                count: 0.5,
                start: 0,
                end: 1
            }
        );
    }

    #[test]
    fn plateaus_and_monotone_stretches_are_not_reversals() {
        let plain = [0.0, 2.0, -1.0, 3.0, 1.0];
        let padded = [0.0, 1.0, 2.0, 2.0, 2.0, 0.5, -1.0, -1.0, 3.0, 1.0];
        let r = |s: &[f64]| {
            cycles_of(s)
                .iter()
                .map(|c| (c.range, c.count))
                .collect::<Vec<_>>()
        };
        assert_eq!(r(&plain), r(&padded));
    }

    #[test]
    fn short_series() {
        assert!(cycles_of(&[]).is_empty());
        assert!(cycles_of(&[1.0]).is_empty());
        // As in the Python package: two samples give one reversal and no cycle.
        assert!(cycles_of(&[1.0, 2.0]).is_empty());
        assert_eq!(counts(&[1.0, 2.0, 0.0]), vec![(1.0, 0.5), (2.0, 0.5)]);
    }

    #[test]
    fn pinned_del_of_a_sine() {
        // 1000 + 100 sin(πt) N, 40 s sampled at 1 ms (0 to 40 000): 20 periods of range
        // 200 N, with half cycles of 100 N at both ends. Equal successive ranges close at
        // once, so the package and this counter give 20.5 cycles, most of them halves, and
        // DEL (m = 4, 40 equivalent cycles) = 167.25191018759315 N (rainflow 3.2.0 agrees).
        let mut rf = Rainflow::new(4.0);
        for k in 0..=40_000 {
            let t = k as f64 * 1e-3;
            rf.push(1000.0 + 100.0 * (std::f64::consts::PI * t).sin());
        }
        let f = rf.fatigue(40.0);
        assert_eq!(f.cycles, 20.5);
        assert!(
            (f.del_n - 167.251_910_187_593_15).abs() < 1e-9,
            "{}",
            f.del_n
        );
        // The counter is unchanged by asking, either way.
        assert_eq!(rf.fatigue(40.0), f);
        assert_eq!(rf.snapshot(40.0), f);
        assert_eq!(rf.fatigue(40.0), f);
    }

    #[test]
    fn del_formula() {
        assert_eq!(del(0.0, 10.0, 4.0), 0.0);
        assert_eq!(del(16.0, 0.0, 4.0), 0.0);
        // One cycle of range 2 over 1 s at m = 4: (16 / 1)^(1/4) = 2.
        assert_eq!(del(16.0, 1.0, 4.0), 2.0);
        // m = 1: the mean range per equivalent cycle.
        assert_eq!(del(30.0, 10.0, 1.0), 3.0);
    }

    #[test]
    fn reset_forgets_and_keeps_the_exponent() {
        let mut rf = Rainflow::new(3.0);
        for v in [0.0, 5.0, -5.0, 5.0] {
            rf.push(v);
        }
        rf.reset();
        assert_eq!(rf.samples(), 0);
        assert_eq!(
            rf.fatigue(1.0),
            Fatigue {
                del_n: 0.0,
                cycles: 0.0,
                counted_s: 1.0
            }
        );
        for v in [0.0, 2.0, 0.0] {
            rf.push(v);
        }
        // Two half cycles of range 2: (2 · 0.5 · 2³ / 1)^(1/3) = 2.
        assert!((rf.fatigue(1.0).del_n - 2.0).abs() < 1e-12);
    }
}
