//! When the page takes its live worker for dead: the decision of [`super::worker`], kept
//! free of the browser so that it is tested natively on made-up timelines.
//!
//! The rule: a worker is replaced only when it has **stopped advancing** (no reply that
//! stepped further, or that had nothing to step, for longer than [`Heartbeat::deadline_ms`])
//! or has **crashed** (an `error` event, which the caller acts on at once). One late answer
//! never replaces it, because:
//! - the deadline adapts to the round trips observed: never under [`FLOOR_MS`], and
//!   [`RTT_FACTOR`] times the slowest of the recent round trips (a worker that always answers
//!   in 1.5 s gets 6 s);
//! - while the page is hidden the browser throttles its timers (and the worker's), so no
//!   worker is declared dead then, and the stall's clock starts again when the page shows;
//! - a frame gap far longer than usual (the machine slept, the tab was frozen) also starts
//!   the clock again: the worker was stopped with the page, not on its own.

use std::collections::VecDeque;

/// The shortest deadline, ms: a busy 2-core laptop answers a request within this.
pub const FLOOR_MS: f64 = 2000.0;
/// The deadline is this many times the slowest recent round trip.
pub const RTT_FACTOR: f64 = 4.0;
/// Round trips remembered (about half a second of frames on a fast page, a minute on a
/// slow one).
const RTT_KEPT: usize = 32;
/// A gap between two checks longer than this, and than [`GAP_FACTOR`] usual gaps, is a
/// sleep or a frozen page, ms.
const GAP_FLOOR_MS: f64 = 1500.0;
const GAP_FACTOR: f64 = 8.0;
/// Weight of the newest gap in the usual gap's moving average.
const GAP_WEIGHT: f64 = 0.1;

/// The live worker's heartbeat: the round trips it observed and when the stall clock may
/// start (see the module doc).
#[derive(Clone, Debug, Default)]
pub struct Heartbeat {
    /// Recent round trips, ms, newest last.
    rtts: VecDeque<f64>,
    /// The previous check, ms (None before the first).
    last_check_ms: Option<f64>,
    /// Moving average of the gaps between checks, ms (None before the second check).
    usual_gap_ms: Option<f64>,
    /// The stall clock runs from no earlier than this, ms: the page showed again or woke.
    clock_from_ms: f64,
    /// The page was hidden at the previous check.
    was_hidden: bool,
    /// The shortest deadline, ms, if not [`FLOOR_MS`].
    floor_ms: Option<f64>,
}

impl Heartbeat {
    /// A heartbeat whose deadline is never under `floor_ms` (a pool worker's: losing one
    /// costs its items a second run, not a lesson's averages, but a false alarm costs a
    /// worker).
    pub fn with_floor(floor_ms: f64) -> Self {
        Self {
            floor_ms: Some(floor_ms),
            ..Self::default()
        }
    }

    /// A request sent at `sent_ms` was answered at `answered_ms`. A round trip that spans a
    /// hidden page or a sleep measures the browser's throttling, not the worker, and is not
    /// kept.
    pub fn observe(&mut self, sent_ms: f64, answered_ms: f64) {
        let rtt_ms = answered_ms - sent_ms;
        if rtt_ms.is_finite() && rtt_ms >= 0.0 && sent_ms >= self.clock_from_ms {
            if self.rtts.len() == RTT_KEPT {
                self.rtts.pop_front();
            }
            self.rtts.push_back(rtt_ms);
        }
    }

    /// How long the worker may go without advancing, ms.
    pub fn deadline_ms(&self) -> f64 {
        let slowest = self.rtts.iter().copied().fold(0.0, f64::max);
        self.floor_ms.unwrap_or(FLOOR_MS).max(RTT_FACTOR * slowest)
    }

    /// Why the worker is to be replaced at `now_ms`, if it is: at once if it raised an
    /// `error` event (`errored`), else if it [`Self::stalled`].
    pub fn verdict(
        &mut self,
        now_ms: f64,
        last_progress_ms: f64,
        hidden: bool,
        errored: bool,
    ) -> Option<Replaced> {
        let stalled = self.stalled(now_ms, last_progress_ms, hidden);
        if errored {
            Some(Replaced::Crashed)
        } else {
            stalled.then_some(Replaced::Stalled)
        }
    }

    /// Whether the worker, which last advanced at `last_progress_ms`, is to be taken for
    /// dead at `now_ms`, the page being `hidden` or not. Called at every check (each frame),
    /// since it also watches the gaps between checks.
    pub fn stalled(&mut self, now_ms: f64, last_progress_ms: f64, hidden: bool) -> bool {
        let woke = self.note_gap(now_ms);
        if hidden || self.was_hidden || woke {
            // Hidden, just shown, or just woken: the stall's clock starts again now.
            self.clock_from_ms = now_ms;
        }
        self.was_hidden = hidden;
        if hidden {
            return false;
        }
        now_ms - last_progress_ms.max(self.clock_from_ms) > self.deadline_ms()
    }

    /// Note a check at `now_ms`; true if the gap since the previous one was far longer than
    /// usual (the usual gap does not learn from such a gap).
    fn note_gap(&mut self, now_ms: f64) -> bool {
        let Some(last) = self.last_check_ms.replace(now_ms) else {
            return false;
        };
        let gap = (now_ms - last).max(0.0);
        let limit = GAP_FLOOR_MS.max(GAP_FACTOR * self.usual_gap_ms.unwrap_or(0.0));
        if gap > limit {
            return true;
        }
        self.usual_gap_ms = Some(match self.usual_gap_ms {
            Some(u) => u + GAP_WEIGHT * (gap - u),
            None => gap,
        });
        false
    }
}

/// Why the live worker was replaced, as the status says it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Replaced {
    /// It stopped advancing for longer than its deadline.
    Stalled,
    /// It raised an `error` event.
    Crashed,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A made-up page: frames every `frame_ms`, a worker answering each request after `rtt`
    /// (None: it stopped answering), the page hidden when `hidden(t)`. Returns the time the
    /// worker was taken for dead, if it was within `until_ms`.
    fn timeline(
        frame_ms: f64,
        until_ms: f64,
        rtt: impl Fn(f64) -> Option<f64>,
        hidden: impl Fn(f64) -> bool,
    ) -> Option<f64> {
        let mut hb = Heartbeat::default();
        let (mut sent, mut last_progress) = (0.0, 0.0);
        let mut t = 0.0;
        while t <= until_ms {
            if let Some(r) = rtt(sent) {
                if t >= sent + r {
                    hb.observe(sent, t);
                    last_progress = t;
                    sent = t;
                }
            }
            if hb.stalled(t, last_progress, hidden(t)) {
                return Some(t);
            }
            t += frame_ms;
        }
        None
    }

    #[test]
    fn a_slow_but_advancing_worker_is_never_replaced() {
        // Every answer comes 1.5 s late: more than the old 400 ms heartbeat, every time.
        let dead = timeline(16.0, 600_000.0, |_| Some(1500.0), |_| false);
        assert_eq!(dead, None);
    }

    #[test]
    fn one_late_answer_among_quick_ones_is_not_a_stall() {
        let rtt = |t: f64| {
            Some(if (10_000.0..10_100.0).contains(&t) {
                1900.0
            } else {
                20.0
            })
        };
        assert_eq!(timeline(16.0, 60_000.0, rtt, |_| false), None);
    }

    #[test]
    fn a_worker_that_stops_answering_is_replaced_after_the_adapted_deadline() {
        // Quick answers, then none from t = 5 s: taken for dead after the floor.
        let rtt = |t: f64| (t < 5000.0).then_some(30.0);
        let dead = timeline(16.0, 60_000.0, rtt, |_| false).expect("replaced");
        assert!(
            dead > 5000.0 + FLOOR_MS && dead < 5000.0 + FLOOR_MS + 100.0,
            "{dead}"
        );
        // Answers that took 1 s: the deadline grows to 4 s.
        let rtt = |t: f64| (t < 5000.0).then_some(1000.0);
        let dead = timeline(16.0, 60_000.0, rtt, |_| false).expect("replaced");
        assert!(dead > 9000.0 && dead < 9200.0, "{dead}");
    }

    #[test]
    fn a_page_hidden_for_a_minute_then_shown_keeps_its_worker() {
        // No answers while hidden (the browser throttled everything); the answer comes 1.5 s
        // after the page shows.
        let hidden = |t: f64| (10_000.0..70_000.0).contains(&t);
        let rtt = |t: f64| {
            Some(if (9_000.0..70_000.0).contains(&t) {
                71_500.0 - t
            } else {
                20.0
            })
        };
        assert_eq!(timeline(16.0, 120_000.0, rtt, hidden), None);
        // Shown again and still silent: the clock started when it showed.
        let rtt = |t: f64| (t < 9_000.0).then_some(20.0);
        let dead = timeline(16.0, 120_000.0, rtt, hidden).expect("replaced");
        assert!(
            dead > 70_000.0 + FLOOR_MS && dead < 70_000.0 + FLOOR_MS + 100.0,
            "{dead}"
        );
    }

    #[test]
    fn a_machine_waking_from_sleep_restarts_the_clock() {
        let mut hb = Heartbeat::default();
        for k in 0..100 {
            assert!(!hb.stalled(k as f64 * 16.0, k as f64 * 16.0, false));
        }
        // The lid closed at 1.6 s and opened at 1 h: no frame, no answer in between.
        let wake = 3_600_000.0;
        let mut t = wake;
        while !hb.stalled(t, 1600.0, false) {
            t += 16.0;
        }
        // Still silent a deadline after waking: now it is dead.
        assert!(t > wake + FLOOR_MS && t < wake + FLOOR_MS + 50.0, "{t}");
    }

    #[test]
    fn an_error_event_replaces_the_worker_at_once() {
        let mut hb = Heartbeat::default();
        assert_eq!(hb.verdict(0.0, 0.0, false, false), None);
        assert_eq!(hb.verdict(16.0, 10.0, false, true), Some(Replaced::Crashed));
        // Even hidden, even just after it advanced.
        assert_eq!(hb.verdict(32.0, 32.0, true, true), Some(Replaced::Crashed));
        assert_eq!(hb.verdict(48.0, 32.0, true, false), None);
    }

    #[test]
    fn the_deadline_forgets_old_round_trips() {
        let mut hb = Heartbeat::default();
        hb.observe(0.0, 3000.0);
        assert_eq!(hb.deadline_ms(), 12_000.0);
        for _ in 0..RTT_KEPT {
            hb.observe(0.0, 10.0);
        }
        assert_eq!(hb.deadline_ms(), FLOOR_MS);
        hb.observe(0.0, f64::NAN);
        assert_eq!(hb.deadline_ms(), FLOOR_MS);
        // A round trip across a hidden page is not the worker's.
        hb.stalled(5000.0, 5000.0, true);
        hb.observe(4000.0, 65_000.0);
        assert_eq!(hb.deadline_ms(), FLOOR_MS);
    }
}
