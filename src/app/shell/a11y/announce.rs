//! The announcement queue of the page's one polite live region. A screen reader speaks
//! every change of a live region, so the region changes at most once every
//! [`MIN_GAP_S`] seconds: events that come in between wait, merged, and the next
//! announcement replaces the last one with all of them in one text. A newer event of a
//! kind replaces a waiting one of the same kind (pause then play says only "Playing."), and
//! a restart drops what the old run had to say. A restart also waits until none has come for
//! [`SETTLE_S`]: a slider held down with an arrow key restarts the run at every step, and
//! the region then says one short sentence once the slider is still.

/// Least time between two announcements, s.
pub const MIN_GAP_S: f64 = 2.0;
/// Most events one announcement carries (the newest win).
pub const MAX_MERGED: usize = 3;
/// A restart is said once no other has come for this long, s.
pub const SETTLE_S: f64 = 1.0;

/// What an announcement is about: one waiting event per kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Playing or paused.
    Time,
    /// The run started again (and why).
    Restart,
    /// The first loop was averaged.
    FirstLoop,
    /// The run crashed (and why).
    Crash,
    /// A tab's background job (the paper's study, a sweep, a polar) finished.
    JobDone,
    /// Another tab shows.
    Tab,
    /// A lesson step opened.
    Lesson,
    /// The lesson's answer was shown.
    Answer,
    /// The status bar's message (link copied, a value not applied, a file saved).
    Message,
    /// The showing tab decided its question (Compare: which direction pulls more).
    Verdict,
}

/// The queue: events waiting, when the region last changed, and what it says.
#[derive(Debug, Default)]
pub struct Announcer {
    pending: Vec<(Kind, String)>,
    last_at: Option<f64>,
    /// When the last restart came, s.
    restart_at: Option<f64>,
    current: String,
}

impl Announcer {
    /// Queue an event's text (in the page's language) of kind `kind`, at time `now_s`.
    pub fn push(&mut self, kind: Kind, text: String, now_s: f64) {
        self.pending.retain(|(k, _)| *k != kind);
        if kind == Kind::Restart {
            self.restart_at = Some(now_s);
            // The old run's loop and crash are history once it flies again.
            self.pending
                .retain(|(k, _)| !matches!(k, Kind::FirstLoop | Kind::Crash | Kind::Time));
        }
        self.pending.push((kind, text));
        if self.pending.len() > MAX_MERGED {
            self.pending.remove(0);
        }
    }

    /// The region's new text at time `now_s` (seconds on any steady clock), if it is due:
    /// events wait and at least [`MIN_GAP_S`] passed since the last change.
    pub fn poll(&mut self, now_s: f64) -> Option<&str> {
        if self.pending.is_empty() {
            return None;
        }
        if self.last_at.is_some_and(|t| now_s - t < MIN_GAP_S) {
            return None;
        }
        let restart_waits = self.pending.iter().any(|(k, _)| *k == Kind::Restart);
        if restart_waits && self.restart_at.is_some_and(|t| now_s - t < SETTLE_S) {
            return None;
        }
        let text: Vec<String> = self.pending.drain(..).map(|(_, t)| t).collect();
        self.current = text.join(" ");
        self.last_at = Some(now_s);
        Some(&self.current)
    }

    /// What the region says now (empty before the first announcement).
    pub fn current(&self) -> &str {
        &self.current
    }

    /// True while events wait for their turn.
    pub fn waiting(&self) -> bool {
        !self.pending.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_event_is_said_at_once_and_the_next_waits_two_seconds() {
        let mut a = Announcer::default();
        a.push(Kind::Time, "Paused.".into(), 0.0);
        assert_eq!(a.poll(10.0), Some("Paused."));
        a.push(Kind::Lesson, "Step 2.".into(), 0.0);
        assert_eq!(a.poll(10.5), None);
        assert_eq!(a.poll(11.99), None);
        assert!(a.waiting());
        assert_eq!(a.poll(12.0), Some("Step 2."));
        assert_eq!(a.current(), "Step 2.");
        assert_eq!(a.poll(20.0), None, "nothing new: the region keeps its text");
        assert_eq!(a.current(), "Step 2.");
    }

    #[test]
    fn events_that_wait_are_merged_into_one_text_in_their_order() {
        let mut a = Announcer::default();
        a.push(Kind::Tab, "Compare shown.".into(), 0.0);
        assert!(a.poll(0.0).is_some());
        a.push(Kind::Lesson, "Step 5.".into(), 0.0);
        a.push(Kind::FirstLoop, "First loop.".into(), 0.0);
        assert_eq!(a.poll(2.5), Some("Step 5. First loop."));
    }

    #[test]
    fn a_newer_event_of_a_kind_replaces_the_waiting_one() {
        let mut a = Announcer::default();
        a.push(Kind::Tab, "x".into(), 0.0);
        a.poll(0.0);
        a.push(Kind::Time, "Paused.".into(), 0.0);
        a.push(Kind::Time, "Playing.".into(), 0.0);
        a.push(Kind::Time, "Paused.".into(), 0.0);
        assert_eq!(a.poll(2.0), Some("Paused."));
    }

    #[test]
    fn a_restart_drops_the_old_runs_news() {
        let mut a = Announcer::default();
        a.push(Kind::Tab, "x".into(), 0.0);
        a.poll(0.0);
        a.push(Kind::FirstLoop, "First loop.".into(), 0.0);
        a.push(Kind::Crash, "Crashed.".into(), 0.0);
        a.push(Kind::Lesson, "Step 3.".into(), 0.0);
        a.push(Kind::Restart, "Restarted (width).".into(), 0.0);
        assert_eq!(a.poll(3.0), Some("Step 3. Restarted (width)."));
    }

    /// A slider held down restarts the run every 0.2 s for 3 s: one sentence, 1 s after the
    /// last restart, with the last reason.
    #[test]
    fn restarts_in_a_row_are_said_once_when_they_stop() {
        let mut a = Announcer::default();
        let mut said = Vec::new();
        for i in 0..15 {
            let t = f64::from(i) * 0.2;
            a.push(Kind::Restart, format!("Restarted: size {i}."), t);
            if let Some(s) = a.poll(t) {
                said.push((t, s.to_string()));
            }
        }
        for i in 0..20 {
            let t = 2.8 + f64::from(i) * 0.1;
            if let Some(s) = a.poll(t) {
                said.push((t, s.to_string()));
            }
        }
        assert_eq!(said.len(), 1, "{said:?}");
        assert!(said[0].0 > 3.79 && said[0].0 < 3.91, "{said:?}");
        assert_eq!(said[0].1, "Restarted: size 14.");
    }

    #[test]
    fn at_most_three_events_are_merged_the_newest_win() {
        let mut a = Announcer::default();
        for (k, t) in [
            (Kind::Tab, "1"),
            (Kind::Lesson, "2"),
            (Kind::JobDone, "3"),
            (Kind::Time, "4"),
        ] {
            a.push(k, t.into(), 0.0);
        }
        assert_eq!(a.poll(0.0), Some("2 3 4"));
    }

    /// A burst of events every 0.1 s for 20 s changes the region at most once per 2 s.
    #[test]
    fn a_storm_of_events_changes_the_region_at_most_once_per_two_seconds() {
        let mut a = Announcer::default();
        let mut changes = Vec::new();
        for i in 0..200 {
            let t = f64::from(i) * 0.1;
            let kind = [Kind::Time, Kind::Lesson, Kind::Tab][i as usize % 3];
            a.push(kind, format!("event {i}"), t);
            if a.poll(t).is_some() {
                changes.push(t);
            }
        }
        assert!(changes.len() <= 11, "{changes:?}");
        for w in changes.windows(2) {
            assert!(w[1] - w[0] >= MIN_GAP_S - 1e-9, "{changes:?}");
        }
    }
}
