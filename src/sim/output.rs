//! What one step gives out ([`StepOutput`]): the state at the step's start, the forces on
//! the kite and what follows from them (traction, apparent wind, the pull at the ship, the
//! crosswind law's tension). [`super::simulation::Simulation::step`] writes it; the
//! averagers ([`super::phase`], [`super::towing`]), the reports and the worker's numbers
//! read it.

use glam::DVec3;
use serde::Serialize;

/// The forces on the kite at one instant (Cartesian frame), N.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forces {
    /// Aerodynamic lift of the kite (eq. 3).
    pub lift: DVec3,
    /// Aerodynamic drag of the kite (eq. 3).
    pub drag: DVec3,
    /// The line's share of the drag (eq. 4).
    pub line_drag: DVec3,
    /// Gravity plus buoyancy.
    pub gravity: DVec3,
    /// Tether pull on the kite, −|F_c| e_r (eq. 7).
    pub tether: DVec3,
}

impl Forces {
    /// The forces in a fixed order: lift, drag, line drag, gravity, tether (the order the
    /// sphere's legend lists them and the worker's numbers carry them).
    pub fn to_array(&self) -> [DVec3; 5] {
        [
            self.lift,
            self.drag,
            self.line_drag,
            self.gravity,
            self.tether,
        ]
    }
    /// The inverse of [`Forces::to_array`].
    pub fn from_array(a: [DVec3; 5]) -> Self {
        let [lift, drag, line_drag, gravity, tether] = a;
        Self {
            lift,
            drag,
            line_drag,
            gravity,
            tether,
        }
    }
}

/// One step's outputs (the state at `time_s`, before the step is taken).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct StepOutput {
    /// Simulated time, s.
    pub time_s: f64,
    /// Colatitude Θ, rad.
    pub theta_rad: f64,
    /// Azimuth Φ, rad.
    pub phi_rad: f64,
    /// Height above the sea, m.
    pub height_m: f64,
    /// Cable tension |F_c| ("traction"), N.
    pub traction_n: f64,
    /// Apparent wind speed |w_a|, m/s.
    pub apparent_wind_m_s: f64,
    /// True wind speed at the kite's height, gusts included (eq. 8 times the real wind's
    /// factor now, [`super::turbulence`]), m/s: what the gusts do, before the kite's own
    /// motion makes it the apparent wind.
    pub wind_at_kite_m_s: f64,
    /// Kite speed |v_k|, m/s.
    pub kite_speed_m_s: f64,
    /// Lift coefficient C_L.
    pub cl: f64,
    /// Drag coefficient C_D.
    pub cd: f64,
    /// Roll φ_b, rad.
    pub roll_rad: f64,
    /// Yaw rate ψ̇_b, rad/s.
    pub yaw_rate_rad_s: f64,
    /// Drift angle β, rad.
    pub drift_angle_rad: f64,
    /// Current target index i.
    pub target_index: usize,
    /// Distance from the kite to the nearest target point behind the current target, m.
    pub tracking_error_m: f64,
    /// Flight-direction error ξ, rad.
    pub heading_error_rad: f64,
    /// Commanded roll rate φ̇_b, rad/s.
    pub roll_rate_rad_s: f64,
    /// Phase of the current loop in [0, 1): time since the kite passed the phase origin over
    /// the last loop's duration (the phase plot's axis; see [`super::loop_clock`]).
    pub phase: f64,
    /// RMS of `tracking_error_m` since the discarded start, m (0 until then: a steady
    /// number for plots and the worker's numeric encoding;
    /// [`super::simulation::RunSummary`] says None).
    pub tracking_rms_m: f64,
    /// The line's pull on the ship along the course, T sinΘ cosΦ, N ([`super::towing`]).
    pub forward_n: f64,
    /// The line's pull on the ship to port, T sinΘ sinΦ, N.
    pub side_n: f64,
    /// The line's upward pull on the ship, T cosΘ, N.
    pub up_n: f64,
    /// Tension of the quasi-steady crosswind law at this instant's C_L, C_D and radial
    /// wind, N ([`super::quasi_steady`]).
    pub theory_n: f64,
    /// Kite position (Cartesian), m.
    #[serde(skip)]
    pub position: DVec3,
    /// Kite velocity (Cartesian), m/s.
    #[serde(skip)]
    pub velocity: DVec3,
    /// Forces on the kite (Cartesian), N.
    #[serde(skip)]
    pub forces: Forces,
    /// Apparent wind (Cartesian), m/s.
    #[serde(skip)]
    pub apparent_wind: DVec3,
}
