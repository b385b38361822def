//! Who steers the kite: the paper's PID autopilot (§II-3, eqs. 12–14), or a student's hand.
//!
//! In the paper's model the kite is steered through its roll: the controller's output is the
//! roll *rate* φ̇_b, saturated at ±`controller.roll_rate_limit_rad_s` (eq. 13), and the roll
//! angle φ_b is integrated with the state (eq. 1's seventh row, `dynamics.rs`). A hand on the
//! steering takes the controller's place at the same point: the input u ∈ [−1, 1] (a held
//! arrow key is ±1) sets φ̇_b = −u · limit, so the roll-rate limit is the hand's full
//! deflection, exactly as it is the autopilot's saturation. Setting the roll angle instead
//! would let a key press jump the roll and bypass the limit (docs/MODEL.md, "Flying by
//! hand").

use serde::{Deserialize, Serialize};

/// Who steers the main run: the stepping API takes it in place of the controller's command.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Steering {
    /// The PID tracker of eqs. 12–14 flies the figure-eight (the paper's runs).
    #[default]
    Autopilot,
    /// The student steers: `input` in [−1, 1], +1 turning right (clockwise as seen from the
    /// ship, looking downwind at the kite), −1 left, 0 holding the roll where it is. With
    /// `steps`, the input is a press: it lasts that many more steps, then returns to 0 (the
    /// text layer's buttons, [`Steering::press`]).
    Manual {
        input: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        steps: Option<u64>,
    },
}

/// How long one press of a steering button steers, s of simulated time: at the paper's
/// 0.4 rad/s it rolls the kite by 0.1 rad, whatever the speed the run plays at.
pub const PRESS_S: f64 = 0.25;

impl Steering {
    /// A hand on the steering with `input` clamped to [−1, 1] (NaN is no input).
    pub fn manual(input: f64) -> Self {
        let input = if input.is_nan() {
            0.0
        } else {
            input.clamp(-1.0, 1.0)
        };
        Steering::Manual { input, steps: None }
    }

    /// One press of a steering button: `input` (clamped as [`Steering::manual`]) for
    /// [`PRESS_S`] at steps of `dt_s`, then no input.
    pub fn press(input: f64, dt_s: f64) -> Self {
        match Self::manual(input) {
            Steering::Manual { input, .. } => Steering::Manual {
                input,
                steps: Some((PRESS_S / dt_s).round().max(1.0) as u64),
            },
            s => s,
        }
    }

    /// The input now (0 under the autopilot).
    pub fn input(self) -> f64 {
        match self {
            Steering::Autopilot => 0.0,
            Steering::Manual { input, .. } => input,
        }
    }

    /// One step was flown: a press counts down, and ends with no input.
    #[inline]
    pub fn tick(&mut self) {
        if let Steering::Manual { steps: Some(n), .. } = self {
            *n = n.saturating_sub(1);
            if *n == 0 {
                *self = Steering::manual(0.0);
            }
        }
    }

    /// Steered by hand (whatever the input now).
    pub fn is_manual(self) -> bool {
        matches!(self, Steering::Manual { .. })
    }

    /// Its name in the status and the link: `autopilot` or `manual`.
    pub fn key(self) -> &'static str {
        match self {
            Steering::Autopilot => "autopilot",
            Steering::Manual { .. } => "manual",
        }
    }

    /// The roll rate φ̇_b flown this step, rad/s: the controller's `pid` (already saturated,
    /// eq. 13) under the autopilot — the same number, so autopilot runs are unchanged to
    /// the bit — or the hand's u · σ · `limit`. σ = −1 is the controller's sign
    /// ([`SIGMA`]): a positive roll turns the kite towards −Φ, which is a turn to the right
    /// for the kite flying up the window as seen from the ship, and the same sense of
    /// rotation (clockwise) wherever it flies.
    #[inline]
    pub fn roll_rate(self, pid: f64, limit: f64) -> f64 {
        match self {
            Steering::Autopilot => pid,
            Steering::Manual { input, .. } => input * limit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::physics::{local_triad, wrap_angle};
    use crate::sim::{Params, Simulation};
    use std::f64::consts::TAU;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Flight direction γ = atan2(v·e_Φ, v·e_Θ) (eq. 12's), from up towards port: the
    /// screen's left as seen from the ship.
    fn gamma(s: &Simulation) -> f64 {
        let o = s.output();
        let [_, ep, et] = local_triad(o.theta_rad, o.phi_rad);
        o.velocity.dot(ep).atan2(o.velocity.dot(et))
    }

    /// Fly `script` (input, seconds), each input held in turn, from the paper's start, until
    /// `t_end` or a crash; returns the time flown, s, and the net turns of the flight
    /// direction, clockwise (as seen from the ship) positive.
    fn fly(script: &[(f64, f64)], t_end: f64) -> (f64, f64) {
        let mut s = Simulation::new(Params::default()).unwrap();
        let (mut g0, mut net) = (gamma(&s), 0.0);
        'script: for &(u, d) in script {
            s.set_steering(Steering::manual(u));
            for _ in 0..(d / s.params().sim.dt_s).round() as u64 {
                if s.step().is_err() || s.time() >= t_end {
                    break 'script;
                }
                let g = gamma(&s);
                net -= wrap_angle(g - g0);
                g0 = g;
            }
        }
        (s.time(), net / TAU)
    }

    #[test]
    fn the_hand_sets_the_roll_rate_within_the_limit() {
        assert_eq!(Steering::Autopilot.roll_rate(-0.3, 0.4), -0.3);
        assert_eq!(Steering::manual(1.0).roll_rate(-0.3, 0.4), 0.4);
        assert_eq!(Steering::manual(-0.5).roll_rate(0.1, 0.4), -0.2);
        assert_eq!(Steering::manual(7.0), Steering::manual(1.0));
        assert_eq!(Steering::manual(f64::NAN), Steering::manual(0.0));
        assert_eq!(
            (Steering::Autopilot.key(), Steering::manual(0.0).key()),
            ("autopilot", "manual")
        );
    }

    #[test]
    fn a_press_steers_for_a_quarter_second_of_simulated_time() {
        let mut s = Simulation::new(Params::default()).unwrap();
        s.set_steering(Steering::press(-1.0, 0.001));
        s.run_for(1.0, |_| {}).unwrap();
        assert_eq!(s.steering(), Steering::manual(0.0));
        assert!((s.state()[6] + 0.1).abs() < 1e-12, "{}", s.state()[6]);
    }

    #[test]
    fn one_second_of_right_from_the_paper_s_start_is_pinned() {
        // The arrow held for 1 s rolls the kite at the limit, 0.4 rad/s: φ_b = 0.4 rad, and
        // the kite has turned clockwise (towards −Φ, eq. 4's roll construction).
        let mut s = Simulation::new(Params::default()).unwrap();
        s.set_steering(Steering::manual(1.0));
        s.run_for(1.0, |_| {}).unwrap();
        let o = *s.output();
        assert!((s.state()[6] - 0.4).abs() < 1e-12, "{}", s.state()[6]);
        assert_eq!(o.roll_rate_rad_s, 0.4);
        let got = [
            o.theta_rad.to_degrees(),
            o.phi_rad.to_degrees(),
            o.traction_n,
        ];
        let want = [62.150327676521016, -2.5493411090745632, 383.8043132607419];
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-9 * w.abs().max(1.0), "{got:?}");
        }
    }

    #[test]
    fn no_input_holds_the_roll_as_the_controller_switched_off_does() {
        // From the start (φ_b = 0) a hand that does nothing is the paper's open loop, to the
        // bit: the roll stays 0 and the kite flies where lift and gravity take it.
        let mut hand = Simulation::new(Params::default()).unwrap();
        hand.set_steering(Steering::manual(0.0));
        let mut off = Params::default();
        off.controller.enabled = false;
        let mut off = Simulation::new(off).unwrap();
        let (a, b) = (hand.run_for(10.0, |_| {}), off.run_for(10.0, |_| {}));
        assert_eq!(a.map_err(|c| c.time_s), b.map_err(|c| c.time_s));
        assert_eq!(hand.state(), off.state());
        assert_eq!(hand.output().roll_rad, 0.0);
    }

    #[test]
    fn each_arrow_turns_its_way_and_a_scripted_hand_flies_loops() {
        // Held for a second, the right arrow turns the kite clockwise, the left one
        // anticlockwise, by about half a turn.
        let (_, right) = fly(&[(1.0, 1.0)], 10.0);
        let (_, left) = fly(&[(-1.0, 1.0)], 10.0);
        assert!(right > 0.35 && left < -0.35, "{right} {left}");
        // A hand's rhythm: right 0.4 s, then right 1 s, let go 1.5 s, left 2 s, let go 1.5 s,
        // right 1 s, over and over. The roll swings between about +0.56 and −0.24 rad and the
        // kite flies clockwise loops for a minute without crashing.
        let beat = [(1.0, 1.0), (0.0, 1.5), (-1.0, 2.0), (0.0, 1.5), (1.0, 1.0)];
        let mut script = vec![(1.0, 0.4)];
        (0..12).for_each(|_| script.extend_from_slice(&beat));
        let (t, loops) = fly(&script, 60.0);
        assert!(t >= 60.0, "crashed at {t} s");
        assert!(loops > 5.0, "{loops} loops");
    }

    #[test]
    fn the_autopilot_takes_the_kite_back_from_the_hand() {
        let mut s = Simulation::new(Params::default()).unwrap();
        s.run_for(30.0, |_| {}).unwrap();
        // A nudge right and back (the roll returns to where the autopilot left it), then the
        // hand lets go for a second: the kite has left the figure.
        s.set_steering(Steering::manual(1.0));
        s.run_for(0.25, |_| {}).unwrap();
        s.set_steering(Steering::manual(-1.0));
        s.run_for(0.25, |_| {}).unwrap();
        s.set_steering(Steering::manual(0.0));
        s.run_for(1.0, |_| {}).unwrap();
        assert!(s.output().tracking_error_m > 10.0, "off the figure");
        s.set_steering(Steering::Autopilot);
        assert_eq!(s.steering(), Steering::Autopilot);
        // The PID flies it again, within its limit, for the 25 s looked at (a kite left far
        // off the figure may still be lost later: the paper's gains are tuned for the figure,
        // not for a recovery).
        let lim = s.params().controller.roll_rate_limit_rad_s;
        s.run_for(25.0, |o| assert!(o.roll_rate_rad_s.abs() <= lim))
            .unwrap();
        assert!(s.output().tracking_error_m < 25.0);
    }
}
