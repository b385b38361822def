//! The page's side of the app: the address bar's hash as written and read, the status
//! element's schedule, the frame meter and the text layer for screen readers.

use crate::app::engine::meter::Meter;
use std::time::Duration;
use web_time::Instant;

/// What changes the status at once when it changes (else it is written four times a second):
/// playing, crashed, direction, warnings, restarts, tab.
pub type StatusKey = (bool, bool, crate::sim::Direction, usize, u64, &'static str);

/// The page's state.
pub struct Page {
    /// The permalink of the current parameters (without `#`).
    pub hash: String,
    /// The raw `location.hash` last read or written.
    pub url_hash: String,
    pub last_status: Option<(Instant, StatusKey)>,
    pub last_hash_poll: Instant,
    /// Frames drawn.
    pub frames: u64,
    pub meter: Meter,
    /// eframe's CPU time of the previous frame, ms.
    pub eframe_cpu_ms: f64,
    /// The parallel text layer for screen readers and keyboards.
    pub access: super::a11y::Layer,
}

impl Page {
    /// The page as it opened with this hash.
    pub fn new(url_hash: &str, now: Instant) -> Self {
        Self {
            hash: String::new(),
            url_hash: url_hash.to_string(),
            last_status: None,
            last_hash_poll: now,
            frames: 0,
            meter: Meter::new(now),
            eframe_cpu_ms: 0.0,
            access: super::a11y::Layer::new(now),
        }
    }

    /// The address bar's hash when the user edited it since it was last read or written
    /// (checked twice a second; only the web page has an address bar).
    pub fn poll_url(&mut self, now: Instant) -> Option<String> {
        if now.duration_since(self.last_hash_poll) < Duration::from_millis(500) {
            return None;
        }
        self.last_hash_poll = now;
        let h = super::platform::read_hash();
        if !cfg!(target_arch = "wasm32") || h == self.url_hash {
            return None;
        }
        self.url_hash = h.clone();
        Some(h)
    }

    /// True when the status element is due: a quarter of a second after it was last
    /// written, or at once when `key` changed.
    pub fn status_due(&mut self, now: Instant, key: StatusKey) -> bool {
        let due = match &self.last_status {
            None => true,
            Some((t, k)) => now.duration_since(*t) >= Duration::from_millis(250) || *k != key,
        };
        if due {
            self.last_status = Some((now, key));
        }
        due
    }

    /// Note `hash` as the page's permalink and write it into the address bar.
    pub fn write_url(&mut self, hash: String) {
        super::platform::write_hash(&hash);
        self.url_hash = if hash.is_empty() {
            String::new()
        } else {
            format!("#{hash}")
        };
        self.hash = hash;
    }
}
