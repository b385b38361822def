//! The traction as sound, for a student who cannot see the plot: a tone whose pitch follows
//! the line's force (one octave per kN above 220 Hz, so down-loops' and up-loops' swings
//! sound different) and a tick each time the kite starts a new figure-eight. Key S toggles
//! it. The page plays it with the Web Audio API (`assets/page.js`); this is the part that
//! decides what to play, frame by frame.

/// The tone's pitch at zero traction, Hz.
pub const BASE_HZ: f64 = 220.0;
/// Traction that raises the pitch by one octave, N.
pub const OCTAVE_N: f64 = 1000.0;
/// Highest traction with a pitch of its own, N (above, the pitch stays).
pub const MAX_N: f64 = 4000.0;

/// The tone's pitch for a traction, Hz.
pub fn pitch_hz(traction_n: f64) -> f64 {
    let n = if traction_n.is_finite() {
        traction_n.clamp(0.0, MAX_N)
    } else {
        0.0
    };
    BASE_HZ * (n / OCTAVE_N).exp2()
}

/// What the page plays this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tone {
    /// The tone sounds (sound on and the flight playing).
    pub on: bool,
    pub freq_hz: f64,
    /// A new loop started: play a tick.
    pub tick: bool,
}

/// The sound's state: on or off, and the loop phase last seen.
#[derive(Debug, Default)]
pub struct Sonifier {
    pub on: bool,
    phase: Option<f64>,
    sounding: bool,
}

impl Sonifier {
    /// Turn the sound on or off; what to say about it.
    pub fn toggle(&mut self) -> &'static str {
        use crate::app::i18n::access::Ax;
        self.on = !self.on;
        if self.on { Ax::SoundOn } else { Ax::SoundOff }.t()
    }
}

impl Sonifier {
    /// This frame's tone for the live run's traction and loop phase (in [0, 1), wrapping at
    /// each new loop), or None when nothing is to be sent (off, and already silent).
    pub fn frame(&mut self, traction_n: f64, phase: f64, running: bool) -> Option<Tone> {
        if !self.on {
            self.phase = None;
            return std::mem::take(&mut self.sounding).then_some(Tone {
                on: false,
                freq_hz: BASE_HZ,
                tick: false,
            });
        }
        let tick = running && self.phase.is_some_and(|p| p - phase > 0.5);
        self.phase = Some(phase);
        self.sounding = true;
        Some(Tone {
            on: running,
            freq_hz: pitch_hz(traction_n),
            tick,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pitch_rises_an_octave_per_kilonewton_and_stays_in_range() {
        assert_eq!(pitch_hz(0.0), 220.0);
        assert!((pitch_hz(1000.0) - 440.0).abs() < 1e-9);
        assert!((pitch_hz(1700.0) / pitch_hz(1600.0) - 0.1f64.exp2()).abs() < 1e-12);
        assert_eq!(pitch_hz(-5.0), 220.0);
        assert_eq!(pitch_hz(1e9), pitch_hz(MAX_N));
        assert_eq!(pitch_hz(f64::NAN), 220.0);
    }

    #[test]
    fn a_tick_marks_each_new_loop_and_off_sends_one_silence() {
        let mut s = Sonifier::default();
        assert_eq!(s.frame(1500.0, 0.2, true), None, "off: nothing to send");
        s.on = true;
        let ticks: Vec<bool> = [0.8, 0.9, 0.02, 0.3, 0.97, 0.01]
            .into_iter()
            .map(|ph| s.frame(1500.0, ph, true).unwrap().tick)
            .collect();
        assert_eq!(ticks, [false, false, true, false, false, true]);
        let paused = s.frame(1500.0, 0.5, false).unwrap();
        assert!(!paused.on && !paused.tick, "paused: silent");
        s.on = false;
        assert_eq!(s.frame(1500.0, 0.6, true).map(|t| t.on), Some(false));
        assert_eq!(s.frame(1500.0, 0.7, true), None);
    }
}
