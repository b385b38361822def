//! The stepping API: [`Simulation::step`] and [`Simulation::run_for`], with no UI attached.

use super::controller::ControllerState;
use super::crash::{Crash, CrashReason};
use super::dynamics::{
    angles_of, eval_in, ix, mechanical_energy, rk4_step_in, rk4_step_with, Consts, Eval, State,
};
use super::fastmath;
use super::fatigue::{Fatigue, Rainflow};
use super::keys::{validate, ParamErrors};
use super::loop_clock::{LoopClock, Turns};
use super::output::{Forces, StepOutput};
use super::params::Params;
use super::path::TargetPath;
use super::phase::{PhaseAverager, PhaseStats};
use super::physics::{apparent_wind_heading, to_cartesian, triad_from};
use super::quasi_steady::QuasiSteady;
use super::steering::Steering;
use super::towing::{reference_azimuth_deg, ship_force, TowingAverager, TowingStats};
use super::turbulence::{Gusts, WindNow};
use glam::DVec3;
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// Summary of a run: the phase-averaged statistics and how it ended.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    pub stats: Option<PhaseStats>,
    pub curve: Vec<f64>,
    /// Per phase bin, the standard deviation over the loops averaged, N.
    pub spread: Vec<f64>,
    pub crashed: Option<Crash>,
    pub steps: u64,
    pub sim_time_s: f64,
    /// Where the turns lie on the phase axis, averaged over the loops recorded.
    pub turns: Option<Turns>,
    /// RMS distance of the kite from the target path after the discarded start, m (None
    /// before).
    pub tracking_rms_m: Option<f64>,
    /// The pull at the ship and the quasi-steady law, phase-averaged over the same loops
    /// (None before the first).
    pub towing: Option<TowingStats>,
}

/// A kite simulation: parameters, state, controller and phase averager.
#[derive(Clone, Debug)]
pub struct Simulation {
    params: Params,
    consts: Consts,
    /// The real wind (turbulence, gust); `None`: the steady wind of eq. 8.
    gusts: Option<Gusts>,
    path: TargetPath,
    state: State,
    ctrl: ControllerState,
    time: f64,
    steps: u64,
    crashed: Option<Crash>,
    averager: PhaseAverager,
    /// The pull at the ship and the quasi-steady law, averaged at the same boundaries.
    towing: TowingAverager,
    law: QuasiSteady,
    /// Rainflow counter of the traction over the loops the averager records: from the first
    /// recorded boundary (`fatigue_from`, s) on; `fatigue` is its figure at the last boundary
    /// that added a loop, so the DEL covers the same whole loops as Table 4's numbers.
    rainflow: Rainflow,
    fatigue_from: Option<f64>,
    fatigue: Fatigue,
    discard_until: f64,
    /// Index of the target point nearest the kite, followed along the path.
    nearest: usize,
    nearest_distance: f64,
    /// Points the nearest index has moved in the flight direction since the start.
    progress: i64,
    /// Progress at which the next period starts (multiples of NB: the phase origin).
    next_boundary: i64,
    /// Phase, turns and tracking error (see [`super::loop_clock`]).
    clock: LoopClock,
    last: StepOutput,
    /// Who steers: the controller's command or a hand's ([`Steering`]); an input, not
    /// memory, so the checkpoint's header carries it ([`super::live::Checkpoint`]).
    steering: Steering,
}

impl Simulation {
    /// Validate `params` and set up the initial state: the kite at the phase-origin target
    /// point (the figure's centre crossing), flying along the path at Loyd's crosswind speed,
    /// heading into its apparent wind, no roll, no yaw rate.
    pub fn new(params: Params) -> Result<Self, ParamErrors> {
        validate(&params)?;
        let consts = Consts::new(&params);
        let mut gusts = Gusts::new(&params);
        let wind0 = gusts.as_mut().map(|g| g.at(0.0));
        // The start sees the wind of t = 0 (the steady one without turbulence or gust).
        let eval0 = |c: &Consts, s: &State| match wind0 {
            None => super::dynamics::eval(c, s, 0.0),
            Some(w) => eval_in(c, s, 0.0, w),
        };
        // The figure's offset is measured from the course or from the apparent wind
        // (`path.offset_reference`); the reference is exactly 0 at the paper's downwind.
        let reference = reference_azimuth_deg(&params);
        let path = if reference == 0.0 {
            TargetPath::new(&params.path, consts.r, consts.h_a)
        } else {
            let mut placed = params.path.clone();
            placed.offset_azimuth_deg += reference;
            TargetPath::new(&placed, consts.r, consts.h_a)
        };
        let (theta, phi) = path.angles[path.phase_origin];
        let mut state: State = [theta, phi, 0.0, 0.0, 0.0, 0.0, 0.0];
        // Initial velocity: along the target path, at Loyd's crosswind speed
        // v = w_r,radial / tan(GLA_0) for the true wind's radial component at the start.
        let wr = eval0(&consts, &state).apparent_wind;
        let v0 = wr.x.max(0.0) / fastmath::tan(params.kite.gla0_rad);
        let next = path.angles[path.next(path.phase_origin)];
        let sin_theta = fastmath::sin_cos(theta).0;
        let (dth, dph) = (next.0 - theta, (next.1 - phi) * sin_theta);
        let norm = (dth * dth + dph * dph).sqrt().max(1e-12);
        state[ix::THETA_DOT] = v0 * dth / norm / consts.r;
        state[ix::PHI_DOT] = v0 * dph / norm / (consts.r * sin_theta);
        let wa = eval0(&consts, &state).apparent_wind;
        state[ix::YAW] = apparent_wind_heading(wa);
        let ctrl = ControllerState {
            target: path.phase_origin,
            ..Default::default()
        };
        let nearest = path.phase_origin;
        let mut sim = Self {
            averager: PhaseAverager::new(params.sim.phase_bins as usize),
            towing: TowingAverager::new(
                params.sim.phase_bins as usize,
                QuasiSteady::new(&params).line_cd,
            ),
            law: QuasiSteady::new(&params),
            rainflow: Rainflow::new(params.fatigue.wohler_exponent),
            fatigue_from: None,
            fatigue: Fatigue::default(),
            discard_until: params.sim.discard_s,
            params,
            consts,
            gusts,
            path,
            state,
            ctrl,
            time: 0.0,
            steps: 0,
            crashed: None,
            nearest,
            nearest_distance: 0.0,
            progress: 0,
            next_boundary: 0,
            clock: LoopClock::new(),
            last: StepOutput::default(),
            steering: Steering::Autopilot,
        };
        let (th, ph) = (sim.state[ix::THETA], sim.state[ix::PHI]);
        let triad = triad_from(fastmath::sin_cos(th), fastmath::sin_cos(ph));
        let p = triad[0] * sim.consts.r + DVec3::new(0.0, 0.0, sim.consts.h_a);
        let e = eval0(&sim.consts, &sim.state);
        let v = sim.velocity(&triad);
        sim.write_output(&e, &triad, p, v);
        // Parameters each in range can still give an unusable start (e.g. a start speed
        // w/tan GLA_0 that overflows): the run is then crashed from t = 0, with the reason.
        if let Some(reason) = sim.check() {
            sim.crashed = Some(Crash {
                time_s: 0.0,
                at_start: true,
                reason,
            });
        }
        Ok(sim)
    }

    /// Advance one fixed RK4 step of `sim.dt_s`. Returns the outputs of the state at the
    /// step's start, or the crash that stopped the run (then the state no longer changes).
    #[inline]
    pub fn step(&mut self) -> Result<&StepOutput, Crash> {
        if let Some(c) = &self.crashed {
            return Err(c.clone());
        }
        let dt = self.params.sim.dt_s;
        let angles = angles_of(&self.state);
        let triad = triad_from(angles.0, angles.1);
        let p = triad[0] * self.consts.r + DVec3::new(0.0, 0.0, self.consts.h_a);
        let v = self.velocity(&triad);
        let out = self.ctrl.update(
            &self.params.controller,
            &self.path,
            p,
            v,
            triad[1],
            triad[2],
            dt,
        );
        // A hand takes the controller's place (the controller still validates its targets, so
        // that the autopilot takes over aiming at the path ahead).
        let roll_rate = self
            .steering
            .roll_rate(out.roll_rate, self.params.controller.roll_rate_limit_rad_s);
        self.ctrl.roll_rate = roll_rate;
        self.steering.tick();
        self.follow_nearest(p);
        if self.progress >= self.next_boundary {
            // The kite passed the phase origin (its nearest path point did): a new period.
            self.next_boundary += self.path.len() as i64;
            let record = self.time >= self.discard_until;
            let added = self.averager.boundary(self.time, record);
            self.towing.boundary(self.time, record);
            self.clock.boundary(self.time, added);
            if record {
                match self.fatigue_from {
                    None => self.fatigue_from = Some(self.time),
                    Some(t0) if added => self.fatigue = self.rainflow.snapshot(self.time - t0),
                    Some(_) => {}
                }
            }
        }
        let record = self.time >= self.discard_until;
        let (in_loop, nb) = (self.in_loop(), self.path.len() as i64);
        self.clock
            .step(self.time, in_loop, nb, self.nearest_distance, record);
        let e = match &mut self.gusts {
            None => rk4_step_with(&self.consts, &mut self.state, roll_rate, dt, angles),
            Some(g) => {
                let wind = g.stages(self.time, dt);
                rk4_step_in(&self.consts, &mut self.state, roll_rate, dt, angles, wind)
            }
        };
        self.write_output(&e, &triad, p, v);
        self.averager.push(e.tension);
        self.towing.push(&self.last);
        if self.fatigue_from.is_some() {
            self.rainflow.push(e.tension);
        }
        self.time = (self.steps + 1) as f64 * dt;
        self.steps += 1;
        if let Some(reason) = self.check() {
            let c = Crash {
                time_s: self.time,
                at_start: false,
                reason,
            };
            self.crashed = Some(c.clone());
            return Err(c);
        }
        Ok(&self.last)
    }

    /// Step until `seconds` more of simulated time have passed (or the kite crashes), calling
    /// `on_step` with each step's outputs.
    pub fn run_for(
        &mut self,
        seconds: f64,
        mut on_step: impl FnMut(&StepOutput),
    ) -> Result<(), Crash> {
        let n = (seconds / self.params.sim.dt_s).round() as u64;
        for _ in 0..n {
            on_step(self.step()?);
        }
        Ok(())
    }

    /// Run to `sim.duration_s`, calling `progress(fraction)` about 100 times.
    pub fn run_to_end(
        &mut self,
        mut on_step: impl FnMut(&StepOutput),
        mut progress: impl FnMut(f64),
    ) -> RunSummary {
        let total = (self.params.sim.duration_s / self.params.sim.dt_s).round() as u64;
        let chunk = (total / 100).max(1);
        while self.steps < total {
            let n = chunk.min(total - self.steps);
            let mut failed = false;
            for _ in 0..n {
                match self.step() {
                    Ok(o) => on_step(o),
                    Err(_) => {
                        failed = true;
                        break;
                    }
                }
            }
            progress(self.steps as f64 / total as f64);
            if failed {
                break;
            }
        }
        self.summary()
    }

    fn check(&self) -> Option<CrashReason> {
        let s = &self.state;
        if s.iter().any(|x| !x.is_finite()) {
            return Some(CrashReason::NonFiniteState);
        }
        // Eq. 5 out of range first: the geometry checks below would name its consequence.
        if self.consts.aerodynamics && self.last.cd <= 0.0 {
            return Some(CrashReason::CoefficientsOutOfRange {
                cl: self.last.cl,
                cd: self.last.cd,
                yaw_rate_rad_s: self.last.yaw_rate_rad_s,
                apparent_wind_m_s: self.last.apparent_wind_m_s,
            });
        }
        let th = s[ix::THETA];
        if th >= FRAC_PI_2 {
            // Below the horizon of A; the height (h_A ≥ 0) can only be ≤ 0 here.
            let h = self.consts.h_a + self.consts.r * th.cos();
            if h <= 0.0 {
                return Some(CrashReason::HitWater { height_m: h });
            }
            return Some(CrashReason::LeftHemisphere {
                colatitude_deg: th.to_degrees(),
            });
        }
        if th <= 0.0 {
            return Some(CrashReason::OverZenith);
        }
        if !self.last.traction_n.is_finite() {
            return Some(CrashReason::NonFiniteTraction);
        }
        None
    }

    /// Move `nearest` along the path (either way) while a neighbour is closer to `p`:
    /// the tracking error is the distance to the nearest target point, O(1) per step, and
    /// `progress` counts the moves in the flight direction (periods start at each NB).
    #[inline]
    fn follow_nearest(&mut self, p: DVec3) {
        let pts = &self.path.points;
        let n = pts.len();
        let mut d = pts[self.nearest].distance_squared(p);
        for _ in 0..n {
            // The neighbours without `%` (an integer division per step).
            let i = self.nearest;
            let (a, b) = (
                if i + 1 == n { 0 } else { i + 1 },
                if i == 0 { n - 1 } else { i - 1 },
            );
            let (da, db) = (pts[a].distance_squared(p), pts[b].distance_squared(p));
            if da < d && da <= db {
                (self.nearest, d) = (a, da);
                self.progress += self.path.step;
            } else if db < d {
                (self.nearest, d) = (b, db);
                self.progress -= self.path.step;
            } else {
                break;
            }
        }
        self.nearest_distance = d.sqrt();
    }

    /// Path points the nearest point has moved in the flight direction since the kite last
    /// passed the phase origin, in [0, NB).
    #[inline]
    fn in_loop(&self) -> i64 {
        let nb = self.path.len() as i64;
        let k = self.progress - self.next_boundary + nb;
        // In flight k is already in [0, NB): no integer division (twice per step) then.
        if (0..nb).contains(&k) {
            return k;
        }
        k.rem_euclid(nb.max(1))
    }

    /// Kite velocity (Cartesian) from the state and the triad at its position.
    #[inline]
    fn velocity(&self, t: &[DVec3; 3]) -> DVec3 {
        let s = &self.state;
        // sin Θ is the vertical component of e_Θ.
        t[1] * (self.consts.r * t[2].z * s[ix::PHI_DOT]) - t[2] * (self.consts.r * s[ix::THETA_DOT])
    }

    /// Store the outputs of evaluation `e` (of the step's start state) at position `p`,
    /// velocity `v`, with the local `triad` there, into `self.last` (in place: no copy of
    /// the struct).
    #[inline]
    fn write_output(&mut self, e: &Eval, triad: &[DVec3; 3], p: DVec3, v: DVec3) {
        let s = &e.state;
        let (th, ph) = (s[ix::THETA], s[ix::PHI]);
        let to_c = |x: DVec3| to_cartesian(x, triad);
        let [forward_n, side_n, up_n] = ship_force(e.tension, triad[0]);
        // The kite has no radial velocity: the apparent wind's radial part is the wind's.
        let theory_n = self.law.tension(e.cl, e.cd, e.apparent_wind.x);
        self.last = StepOutput {
            time_s: self.time,
            theta_rad: th,
            phi_rad: ph,
            height_m: p.z,
            traction_n: e.tension,
            apparent_wind_m_s: e.apparent_wind.length(),
            wind_at_kite_m_s: e.wind_m_s,
            kite_speed_m_s: v.length(),
            cl: e.cl,
            cd: e.cd,
            roll_rad: s[ix::ROLL],
            yaw_rate_rad_s: s[ix::YAW_RATE],
            drift_angle_rad: e.drift,
            target_index: self.ctrl.target,
            tracking_error_m: self.nearest_distance,
            heading_error_rad: self.ctrl.error,
            roll_rate_rad_s: self.ctrl.roll_rate,
            phase: self
                .clock
                .phase(self.time, self.in_loop(), self.path.len() as i64),
            tracking_rms_m: self.clock.tracking_rms_m().unwrap_or(0.0),
            forward_n,
            side_n,
            up_n,
            theory_n,
            position: p,
            velocity: v,
            forces: Forces {
                lift: to_c(e.lift),
                drag: to_c(e.drag),
                line_drag: to_c(e.line_drag),
                gravity: to_c(e.gravity),
                tether: to_c(DVec3::new(-e.tension, 0.0, 0.0)),
            },
            apparent_wind: to_c(e.apparent_wind),
        };
    }

    /// Restart the phase averaging: periods count again from the next boundary.
    pub fn reset_averaging(&mut self) {
        self.averager.reset();
        self.towing.reset();
        self.rainflow.reset();
        self.fatigue_from = None;
        self.fatigue = Fatigue::default();
        self.clock.reset_averages();
        self.discard_until = self.time;
    }

    /// Rainflow cycles and DEL of the traction over the loops averaged so far (from the
    /// first recorded period boundary to the last one that completed a loop).
    pub fn fatigue(&self) -> Fatigue {
        self.fatigue
    }

    /// Summary so far.
    pub fn summary(&self) -> RunSummary {
        let fatigue = self.fatigue();
        RunSummary {
            stats: self.averager.stats().map(|s| PhaseStats {
                del_n: fatigue.del_n,
                rainflow_cycles: fatigue.cycles,
                // In a real wind consecutive loops meet the same slow gusts: the standard
                // error by batch means allows for that (docs/MODEL.md).
                standard_error_n: if self.gusts.is_some() {
                    self.averager.batch_standard_error_n()
                } else {
                    s.standard_error_n
                },
                ..s
            }),
            curve: self.averager.curve(),
            spread: self.averager.spread(),
            crashed: self.crashed.clone(),
            steps: self.steps,
            sim_time_s: self.time,
            turns: self.clock.turns(),
            tracking_rms_m: self.clock.tracking_rms_m(),
            towing: self.towing.stats(),
        }
    }

    /// The parameters of this run.
    /// The wind's time-dependent part now ([`WindNow::STEADY`] in the steady wind): the true
    /// wind speed at height h is `wind_now().apply(w(h))`.
    pub fn wind_now(&self) -> WindNow {
        match &self.gusts {
            None => WindNow::STEADY,
            Some(g) => g.peek(self.time),
        }
    }

    /// Fire the IEC extreme operating gust now, as if `wind.gust_time_s` had been the time
    /// now from the start: the run goes on exactly as a run of [`Self::params`] (whose
    /// `wind.gust_time_s` it sets) flies, since the gust changes nothing before it starts.
    /// Returns its start time, s, or None when there is no gust to fire (V_gust = 0, or the
    /// run has crashed).
    pub fn fire_gust(&mut self) -> Option<f64> {
        let v = self.params.wind.gust_speed_m_s;
        if v == 0.0 || self.crashed.is_some() {
            return None;
        }
        let t0 = self.time;
        self.params.wind.gust_time_s = t0;
        match &mut self.gusts {
            Some(g) => g.set_gust(t0, v),
            None => self.gusts = Gusts::new(&self.params),
        }
        Some(t0)
    }

    /// When the operating gust starts (or started), s, if the run has one.
    pub fn gust_time_s(&self) -> Option<f64> {
        let w = &self.params.wind;
        (w.gust_time_s >= 0.0 && w.gust_speed_m_s != 0.0).then_some(w.gust_time_s)
    }

    /// The true wind speed at the kite's height now (eq. 8 with the real wind), m/s.
    pub fn wind_at_kite_m_s(&self) -> f64 {
        let h = self.consts.h_a + self.consts.r * fastmath::sin_cos(self.state[ix::THETA]).1;
        self.wind_now().apply(self.consts.wind.speed(h))
    }

    pub fn params(&self) -> &Params {
        &self.params
    }
    /// The target path.
    pub fn path(&self) -> &TargetPath {
        &self.path
    }
    /// Index of the target point nearest the kite (followed along the path).
    pub fn nearest_index(&self) -> usize {
        self.nearest
    }
    /// The latest outputs.
    pub fn output(&self) -> &StepOutput {
        &self.last
    }
    /// The integrated state `[Θ, Φ, Θ̇, Φ̇, ψ, ψ̇, φ]`.
    pub fn state(&self) -> &State {
        &self.state
    }
    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The crash that stopped the run, if any.
    pub fn crashed(&self) -> Option<&Crash> {
        self.crashed.as_ref()
    }
    /// The phase averager.
    pub fn averager(&self) -> &PhaseAverager {
        &self.averager
    }
    /// The phase averagers of the pull at the ship and of the quasi-steady law.
    pub fn towing(&self) -> &TowingAverager {
        &self.towing
    }
    /// Mechanical energy ½ m_i |v|² + (m_g − Vρ) g h, J.
    pub fn energy(&self) -> f64 {
        mechanical_energy(&self.consts, &self.state)
    }
    /// Who steers now.
    pub fn steering(&self) -> Steering {
        self.steering
    }

    /// Hand the steering to `s` from the next step on (the run goes on: no restart). Giving
    /// it back to the autopilot starts its PID afresh, as at t = 0 (∫ξ = 0, no previous ξ
    /// for the derivative of eq. 13), aiming at the path point ahead of the one nearest the
    /// kite: the integral wound up while the hand steered, and the old target may lie far
    /// behind. Under the autopilot throughout, nothing changes (the pinned runs).
    pub fn set_steering(&mut self, s: Steering) {
        if self.steering.is_manual() && !s.is_manual() {
            self.ctrl.integral = 0.0;
            self.ctrl.prev_error = None;
            self.ctrl.target = self.path.next(self.nearest);
        }
        self.steering = s;
    }

    /// Override the state (tests and initial conditions), keeping all else.
    pub fn set_state(&mut self, s: State) {
        self.state = s;
    }
}

// What stepping changes; the rest is rebuilt from the parameters by `Simulation::new`, and
// the crash travels in the checkpoint's header ([`super::live::Checkpoint`]).
super::checkpoint::saved!(Simulation {
    state, ctrl, time, steps, averager, towing, rainflow, fatigue_from, fatigue, discard_until,
    nearest, nearest_distance, progress, next_boundary, clock, last,
} check |s| s.ctrl.target < s.path.len() && s.nearest < s.path.len(), "target path index");

impl Simulation {
    /// Set the crash that stopped this run (a resumed run's, which its checkpoint keeps in
    /// its header).
    pub(crate) fn set_crashed(&mut self, c: Option<Crash>) {
        self.crashed = c;
    }
}
