//! The page's side of the app: the address bar's hash as written and read, the status
//! element's schedule, the frame meter and the text layer for screen readers.

use crate::app::engine::meter::Meter;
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
}
