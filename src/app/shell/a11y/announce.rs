//! The announcement queue of the page's one polite live region. A screen reader speaks
//! every change of a live region, so the region changes at most once every
//! [`MIN_GAP_S`] seconds: events that come in between wait, merged, and the next
//! announcement replaces the last one with all of them in one text. A newer event of a
//! kind replaces a waiting one of the same kind (pause then play says only "Playing."), and
//! a restart drops what the old run had to say.

/// Least time between two announcements, s.
pub const MIN_GAP_S: f64 = 2.0;
/// Most events one announcement carries (the newest win).
pub const MAX_MERGED: usize = 3;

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
    /// The status bar's message (link copied, a value not applied, a file saved).
    Message,
}

/// The queue: events waiting, when the region last changed, and what it says.
#[derive(Debug, Default)]
pub struct Announcer {
    pending: Vec<(Kind, String)>,
    last_at: Option<f64>,
    current: String,
}

impl Announcer {
    /// Queue an event's text (in the page's language) of kind `kind`.
    pub fn push(&mut self, kind: Kind, text: String) {
        self.pending.retain(|(k, _)| *k != kind);
        if kind == Kind::Restart {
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
        a.push(Kind::Time, "Paused.".into());
        assert_eq!(a.poll(10.0), Some("Paused."));
        a.push(Kind::Lesson, "Step 2.".into());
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
        a.push(Kind::Tab, "Compare shown.".into());
        assert!(a.poll(0.0).is_some());
        a.push(Kind::Lesson, "Step 5.".into());
        a.push(Kind::FirstLoop, "First loop.".into());
        assert_eq!(a.poll(2.5), Some("Step 5. First loop."));
    }

    #[test]
    fn a_newer_event_of_a_kind_replaces_the_waiting_one() {
        let mut a = Announcer::default();
        a.push(Kind::Tab, "x".into());
        a.poll(0.0);
        a.push(Kind::Time, "Paused.".into());
        a.push(Kind::Time, "Playing.".into());
        a.push(Kind::Time, "Paused.".into());
        assert_eq!(a.poll(2.0), Some("Paused."));
    }

    #[test]
    fn a_restart_drops_the_old_runs_news() {
        let mut a = Announcer::default();
        a.push(Kind::Tab, "x".into());
        a.poll(0.0);
        a.push(Kind::FirstLoop, "First loop.".into());
        a.push(Kind::Crash, "Crashed.".into());
        a.push(Kind::Lesson, "Step 3.".into());
        a.push(Kind::Restart, "Restarted (width).".into());
        assert_eq!(a.poll(3.0), Some("Step 3. Restarted (width)."));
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
            a.push(k, t.into());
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
            a.push(kind, format!("event {i}"));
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
