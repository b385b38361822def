//! The frame-rate and simulation-rate meter the status bar and the status element show.

use web_time::Instant;

/// Frames per second and simulated seconds per wall second, over windows of about 1 s.
#[derive(Clone, Debug)]
pub struct Meter {
    start: Instant,
    frames: u32,
    sim_s: f64,
    work: [f64; 3],
    pub fps: f64,
    pub sim_rate_x: f64,
    /// Mean per frame over the last window, ms: simulating, building the UI (without
    /// simulating), and eframe's whole frame (logic + tessellation + paint; the previous frame).
    pub sim_ms: f64,
    pub ui_ms: f64,
    pub cpu_ms: f64,
}

impl Meter {
    pub fn new(now: Instant) -> Self {
        Self {
            start: now,
            frames: 0,
            sim_s: 0.0,
            work: [0.0; 3],
            fps: 0.0,
            sim_rate_x: 0.0,
            sim_ms: 0.0,
            ui_ms: 0.0,
            cpu_ms: 0.0,
        }
    }
    /// Add one frame's work: simulating, building the UI, and eframe's total (ms).
    pub fn work(&mut self, sim_ms: f64, ui_ms: f64, cpu_ms: f64) {
        self.work[0] += sim_ms;
        self.work[1] += ui_ms;
        self.work[2] += cpu_ms;
    }
    /// Count one frame that advanced the simulation by `sim_s` seconds.
    pub fn tick(&mut self, now: Instant, sim_s: f64) {
        self.frames += 1;
        self.sim_s += sim_s;
        let dt = now.duration_since(self.start).as_secs_f64();
        if dt >= 1.0 {
            self.fps = self.frames as f64 / dt;
            self.sim_rate_x = self.sim_s / dt;
            let n = self.frames.max(1) as f64;
            self.sim_ms = self.work[0] / n;
            self.ui_ms = self.work[1] / n;
            self.cpu_ms = self.work[2] / n;
            self.work = [0.0; 3];
            self.frames = 0;
            self.sim_s = 0.0;
            self.start = now;
        }
    }
}
