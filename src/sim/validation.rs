//! Checks against outside evidence, as pure functions returning numbers (no prose): the CLI
//! (`kiteloop validate acado`), the tests and the page's worker call the same code.
//!
//! - [`acado_replay`]: ACADO's converged power-kite orbit (Houska's own implementation of
//!   the model, `examples/ocp/powerkite.cpp`) flown open loop from its first node with its
//!   stored controls on [`super::winch`], compared node by node with the stored states.
//! - [`fingerprint_check`]: the centred down-loop of Table 4, bit for bit against the
//!   constants the native build pins (docs/MODEL.md, "Determinism").

use super::report::RunReport;
use super::schedule::{fly, parse_table, Schedule, Stopped};
use super::simulation::Simulation;
use super::study::{fingerprint, fingerprint_of, paper_cases, Fingerprint};
use super::winch::{self, WinchConsts, WinchParams, WinchState};
use super::Params;
use serde::{Deserialize, Serialize};

/// ACADO's stored orbit, `powerkite_states.txt` (LGPL-3.0-or-later, see
/// `reference/acado/README.md`): t, r, φ, θ, ṙ, φ̇, θ̇, n, Ψ, C_L, W per node.
pub const ACADO_STATES: &str = include_str!("reference/acado/powerkite_states.txt");
/// ACADO's stored controls, `powerkite_controls.txt`: t, r̈₀, Ψ̇, Ċ_L.
pub const ACADO_CONTROLS: &str = include_str!("reference/acado/powerkite_controls.txt");
/// Columns of the states table.
pub const ACADO_STATE_COLUMNS: usize = 11;

/// Largest RK4 step of the replay, s (each 1 s control interval in equal steps). RK4's own
/// error at this step is far below the deviations measured (docs/VALIDATION.md): halving it
/// moves the worst |Δφ|, |Δθ| by less than 1e-8 rad.
pub const ACADO_DT_S: f64 = 0.01;

/// The replay's tolerances at every node: |Δφ|, |Δθ| ≤ 1e-5 rad, |Δr| ≤ 1e-3 m.
pub const TOL_ANGLE_RAD: f64 = 1e-5;
/// See [`TOL_ANGLE_RAD`].
pub const TOL_R_M: f64 = 1e-3;

/// The quantities compared at a node (units in the names).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OrbitState {
    pub r_m: f64,
    pub phi_rad: f64,
    pub theta_rad: f64,
    pub r_dot_m_s: f64,
    pub phi_dot_rad_s: f64,
    pub theta_dot_rad_s: f64,
    pub psi_rad: f64,
    pub cl: f64,
}

impl OrbitState {
    /// The compared quantities of a winch model state.
    pub fn of(s: &WinchState) -> Self {
        use winch::ix;
        Self {
            r_m: s[ix::R],
            phi_rad: s[ix::PHI],
            theta_rad: s[ix::THETA],
            r_dot_m_s: s[ix::R_DOT],
            phi_dot_rad_s: s[ix::PHI_DOT],
            theta_dot_rad_s: s[ix::THETA_DOT],
            psi_rad: s[ix::ROLL],
            cl: s[ix::CL],
        }
    }
    fn to_array(self) -> [f64; 8] {
        [
            self.r_m,
            self.phi_rad,
            self.theta_rad,
            self.r_dot_m_s,
            self.phi_dot_rad_s,
            self.theta_dot_rad_s,
            self.psi_rad,
            self.cl,
        ]
    }
    fn from_array(a: [f64; 8]) -> Self {
        let [r_m, phi_rad, theta_rad, r_dot_m_s, phi_dot_rad_s, theta_dot_rad_s, psi_rad, cl] = a;
        Self {
            r_m,
            phi_rad,
            theta_rad,
            r_dot_m_s,
            phi_dot_rad_s,
            theta_dot_rad_s,
            psi_rad,
            cl,
        }
    }
}

/// One stored node and the replay's state there.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AcadoNode {
    /// Node time, s.
    pub t: f64,
    pub simulated: OrbitState,
    pub stored: OrbitState,
    /// P = T ṙ of the simulated state (with the node's controls), W.
    pub power_w: f64,
    /// Line tension of the simulated state, N.
    pub tension_n: f64,
}

/// A point of the replayed orbit, for drawing it on the sphere.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathPoint {
    pub t: f64,
    pub r_m: f64,
    pub phi_rad: f64,
    pub theta_rad: f64,
}

/// Spacing of [`AcadoReport::path`], s.
pub const PATH_EVERY_S: f64 = 0.1;

/// The outcome of [`acado_replay`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AcadoReport {
    pub nodes: Vec<AcadoNode>,
    /// Worst |simulated − stored| of each quantity over the nodes.
    pub max_abs_dev: OrbitState,
    /// Tolerances: |Δφ|, |Δθ| ≤ `angle_tol_rad`, |Δr| ≤ `r_tol_m` at every node.
    pub angle_tol_rad: f64,
    pub r_tol_m: f64,
    /// All nodes reached and within the tolerances.
    pub passed: bool,
    /// Largest RK4 step, s, and steps taken.
    pub dt_s: f64,
    pub steps: u64,
    /// Mean of P = T ṙ over the distinct nodes t = 0…17 s (node 18 repeats node 0), W.
    pub mean_power_nodes_w: f64,
    /// Mean power over the flight, ∫ T ṙ dt / 18 s, W.
    pub mean_power_w: f64,
    /// Largest tension over the steps, N.
    pub peak_tension_n: f64,
    /// Set if the replay stopped before t = 18 s.
    pub stopped: Option<Stopped>,
    /// The flown orbit every [`PATH_EVERY_S`] (each 1 s interval evenly), t = 0…18 s.
    pub path: Vec<PathPoint>,
    /// FNV-1a of the bits of every simulated node's eight numbers, as 16 hex digits: the
    /// same on every platform (the replay's arithmetic is IEEE and `fastmath` only,
    /// docs/MODEL.md "Determinism"), so a build can check it computed the reference bits.
    pub state_hash: String,
}

/// ACADO's stored orbit as rows of [`ACADO_STATE_COLUMNS`] numbers.
pub fn acado_states() -> Vec<Vec<f64>> {
    parse_table(ACADO_STATES, ACADO_STATE_COLUMNS).expect("embedded states table parses")
}

/// ACADO's stored controls as a schedule.
pub fn acado_schedule() -> Schedule {
    Schedule::parse(ACADO_CONTROLS).expect("embedded controls table parses")
}

/// A stored node (a row of [`acado_states`]) as a [`WinchState`], with W = 0.
pub fn acado_node_state(row: &[f64]) -> WinchState {
    // Stored columns: t, r, φ, θ, ṙ, φ̇, θ̇, n, Ψ, C_L, W.
    [
        row[1], row[2], row[3], row[4], row[5], row[6], row[8], row[9], 0.0,
    ]
}

/// [`acado_replay_with`] at [`ACADO_DT_S`].
pub fn acado_replay() -> AcadoReport {
    acado_replay_with(ACADO_DT_S)
}

/// Fly ACADO's orbit from node 0 with the stored controls and ACADO's parameters
/// ([`WinchParams::default`]), RK4 steps of at most `max_dt_s`, and compare every node.
pub fn acado_replay_with(max_dt_s: f64) -> AcadoReport {
    let c = WinchConsts::new(&WinchParams::default());
    let stored = acado_states();
    let schedule = acado_schedule();
    let every = (PATH_EVERY_S / max_dt_s).round().max(1.0) as u64;
    let mut path = Vec::with_capacity((18.0 / max_dt_s) as usize / every as usize + 2);
    let mut i = 0u64;
    let point = |t: f64, s: &WinchState| PathPoint {
        t,
        r_m: s[winch::ix::R],
        phi_rad: s[winch::ix::PHI],
        theta_rad: s[winch::ix::THETA],
    };
    let flight = fly(&c, acado_node_state(&stored[0]), &schedule, max_dt_s, |o| {
        if i.is_multiple_of(every) {
            path.push(point(o.time_s, &o.state));
        }
        i += 1;
    });
    if let Some(last) = flight.rows.last().filter(|_| flight.stopped.is_none()) {
        path.push(point(last.time_s, &last.state));
    }
    let mut worst = [0.0f64; 8];
    let mut nodes = Vec::with_capacity(stored.len());
    for (row, sim) in stored.iter().zip(&flight.rows) {
        let (a, b) = (
            OrbitState::of(&sim.state),
            OrbitState::of(&acado_node_state(row)),
        );
        for (w, (x, y)) in worst.iter_mut().zip(a.to_array().iter().zip(b.to_array())) {
            *w = w.max((x - y).abs());
        }
        nodes.push(AcadoNode {
            t: row[0],
            simulated: a,
            stored: b,
            power_w: sim.power_w,
            tension_n: sim.tension_n,
        });
    }
    let max_abs_dev = OrbitState::from_array(worst);
    let values: Vec<f64> = nodes.iter().flat_map(|n| n.simulated.to_array()).collect();
    let state_hash = format!("{:016x}", fingerprint_of(None, &values).curve_hash);
    let distinct = nodes.len().saturating_sub(1).max(1);
    let passed = flight.stopped.is_none()
        && nodes.len() == stored.len()
        && max_abs_dev.phi_rad <= TOL_ANGLE_RAD
        && max_abs_dev.theta_rad <= TOL_ANGLE_RAD
        && max_abs_dev.r_m <= TOL_R_M;
    AcadoReport {
        mean_power_nodes_w: nodes.iter().take(distinct).map(|n| n.power_w).sum::<f64>()
            / distinct as f64,
        nodes,
        max_abs_dev,
        angle_tol_rad: TOL_ANGLE_RAD,
        r_tol_m: TOL_R_M,
        passed,
        dt_s: max_dt_s,
        steps: flight.steps,
        mean_power_w: flight.mean_power_w,
        peak_tension_n: flight.peak_tension_n,
        stopped: flight.stopped,
        path,
        state_hash,
    }
}

/// The centred down-loop's fingerprint the native build pins (`tests/core.rs`): mean
/// 1711.028320991999 N.
pub const PINNED_CENTRED_DOWN: Fingerprint = Fingerprint {
    mean_bits: 0x409a_bc1d_002d_99b4,
    curve_hash: 0x82ca_aa2d_2f83_9afd,
};

/// The outcome of [`fingerprint_check`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FingerprintCheck {
    /// `computed == expected`.
    pub passed: bool,
    pub expected: Fingerprint,
    pub computed: Fingerprint,
    /// The computed mean traction, N (None: no loop completed).
    pub mean_n: Option<f64>,
    /// Steps run (1 000 000 for the full 1000 s).
    pub steps: u64,
}

/// Run Table 4's centred down-loop (seed model, 1000 s at 1 ms, 200 s discarded) and compare
/// its [`Fingerprint`] with [`PINNED_CENTRED_DOWN`]. `progress` gets fractions in [0, 1].
pub fn fingerprint_check(progress: impl FnMut(f64)) -> FingerprintCheck {
    let mut sim = centred_down();
    let s = sim.run_to_end(|_| {}, progress);
    check_of(&s)
}

/// Table 4's first case: the centred down-loop with the seed model.
fn centred_down() -> Simulation {
    Simulation::new(fingerprint_params()).expect("the paper's parameters are valid")
}

/// The parameters the fingerprint flies: Table 4's centred down-loop, the seed model, the
/// paper's 1000 s at 1 ms. A batch job flies them like any run; [`fingerprint_check_of`]
/// then reads the check off its report.
pub fn fingerprint_params() -> Params {
    paper_cases(&Params::default()).swap_remove(0).1
}

fn check_of(s: &super::simulation::RunSummary) -> FingerprintCheck {
    let mean_n = s.stats.as_ref().map(|st| st.mean_n);
    check_from(fingerprint(s), mean_n, s.steps)
}

/// The check of a finished run of [`fingerprint_params`] from its report, which carries the
/// mean and the phase curve bit for bit (also across the worker boundary: JSON numbers are
/// written to round-trip).
pub fn fingerprint_check_of(report: &RunReport) -> FingerprintCheck {
    let mean_n = (report.cycles > 0).then_some(report.mean_traction_n);
    let computed = fingerprint_of(mean_n, &report.phase_curve_n);
    check_from(computed, mean_n, report.steps)
}

fn check_from(computed: Fingerprint, mean_n: Option<f64>, steps: u64) -> FingerprintCheck {
    FingerprintCheck {
        passed: computed == PINNED_CENTRED_DOWN,
        expected: PINNED_CENTRED_DOWN,
        computed,
        mean_n,
        steps,
    }
}
