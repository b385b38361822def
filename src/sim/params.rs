//! Simulation parameters as documented data (paper Tables 1–3).
//!
//! Every field carries its unit and default in its doc comment. The same values are reachable
//! under one namespace of dotted keys (`kite.mass_kg`, `path.direction`, …) shared by JSON
//! files, the CLI's `--set` and the app's permalink; see [`crate::sim::keys`].

use super::winch::WinchParams;
use serde::{Deserialize, Serialize};

/// Which aerodynamic model the kite uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Model {
    /// The paper's model: yaw-rate-dependent C_L and glide angle (eq. 5) and the yaw equation.
    #[default]
    #[serde(rename = "seed")]
    Seed,
    /// Houska & Diehl baseline: constant C_L = C_L0 and GLA = GLA_0 (no yaw-rate penalty).
    #[serde(rename = "houska-diehl")]
    HouskaDiehl,
}

impl Model {
    /// The key value used in JSON, CLI and permalink.
    pub fn as_str(self) -> &'static str {
        match self {
            Model::Seed => "seed",
            Model::HouskaDiehl => "houska-diehl",
        }
    }
}

/// Direction in which the figure-eight is flown (paper §III-1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Direction {
    /// Increasing target index: the kite climbs through the centre crossing and flies
    /// downwards in the turns.
    #[default]
    #[serde(rename = "down")]
    Down,
    /// Decreasing target index: the kite descends through the centre crossing and flies
    /// upwards in the turns.
    #[serde(rename = "up")]
    Up,
}

impl Direction {
    /// The key value used in JSON, CLI and permalink.
    pub fn as_str(self) -> &'static str {
        match self {
            Direction::Down => "down",
            Direction::Up => "up",
        }
    }
    /// +1 for down-loops (index increases), −1 for up-loops.
    pub fn index_step(self) -> i64 {
        match self {
            Direction::Down => 1,
            Direction::Up => -1,
        }
    }
}

/// Reading of the yaw-rate scale s in eq. 5 (see docs/MODEL.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum CoefficientScale {
    /// s = sqrt(A_b / |w_a|), as printed.
    #[default]
    #[serde(rename = "literal")]
    Literal,
    /// s = sqrt(A_b) / |w_a|, dimensionless.
    #[serde(rename = "dimensionless")]
    Dimensionless,
}

/// Reading of the yaw angle and rate of eqs. 9–11 (see docs/MODEL.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum YawFrame {
    /// ψ_b is measured from e_Θ and ψ̈_b = M/I_zz in that frame, as printed.
    #[default]
    #[serde(rename = "local")]
    Local,
    /// The yaw rate is the body's rate about e_r (governed by eq. 9, used in eq. 5); the
    /// heading from e_Θ then changes at ψ̇ = ω + Φ̇ cosΘ as the local triad turns.
    #[serde(rename = "inertial")]
    Inertial,
}

/// Kite properties (paper Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KiteParams {
    /// Kite mass m_kite, kg. Default 2.45.
    pub mass_kg: f64,
    /// Yaw moment of inertia I_zz (eq. 9), kg·m². Default 2.175.
    pub yaw_inertia_kg_m2: f64,
    /// Projected kite area A_b (eqs. 4, 5, 10), m². Default 5.
    pub area_m2: f64,
    /// Span b (eq. 10), m. Default 3.
    pub span_m: f64,
    /// Kite volume V for buoyancy (eq. 2), m³. Default 0.097.
    pub volume_m3: f64,
    /// Lift coefficient without rotation C_L0 (eq. 5), –. Default 0.9856.
    pub cl0: f64,
    /// Glide angle without rotation GLA_0 (eq. 5), rad. Default 0.2041.
    pub gla0_rad: f64,
    /// Glide-angle growth with yaw rate k_GLA (eq. 5), s. Default 0.0422.
    pub k_gla_s: f64,
    /// Lift-coefficient change with yaw rate k_l (eq. 5), s/rad. Default −0.3718.
    pub k_l_s_per_rad: f64,
    /// Yaw moment slope with drift angle c_β (eq. 11), 1/rad. Default 0.26.
    pub c_beta: f64,
    /// Yaw damping coefficient c_β̇ (eq. 11), –. Default 0.014.
    pub c_beta_dot: f64,
    /// Reading of s in eq. 5: `literal` sqrt(A_b/|w_a|) or `dimensionless` sqrt(A_b)/|w_a|.
    /// Default `literal`.
    pub coefficient_scale: CoefficientScale,
    /// Frame of the yaw rate: `local` (as printed) or `inertial`. Default `local`.
    pub yaw_frame: YawFrame,
}

impl Default for KiteParams {
    fn default() -> Self {
        Self {
            mass_kg: 2.45,
            yaw_inertia_kg_m2: 2.175,
            area_m2: 5.0,
            span_m: 3.0,
            volume_m3: 0.097,
            cl0: 0.9856,
            gla0_rad: 0.2041,
            k_gla_s: 0.0422,
            k_l_s_per_rad: -0.3718,
            c_beta: 0.26,
            c_beta_dot: 0.014,
            coefficient_scale: CoefficientScale::Literal,
            yaw_frame: YawFrame::Local,
        }
    }
}

/// Tether properties (paper Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CableParams {
    /// Line length r, the flight-sphere radius, m. Default 100.
    pub length_m: f64,
    /// Mass of the lines m_cables (inertial and gravitational masses, eqs. 1–2), kg. Default 0.5.
    pub mass_kg: f64,
    /// Cable drag coefficient C_Dc (eq. 3), –. Default 0.4.
    pub drag_coefficient: f64,
    /// Cable diameter d_c; projected area A_c = d_c · r (eq. 3), m. Default 0.004.
    pub diameter_m: f64,
    /// Keep the radial component of the line drag (eq. 3 as printed). `false` drops it as in
    /// the ACADO reference code. Default true.
    pub radial_drag: bool,
}

impl Default for CableParams {
    fn default() -> Self {
        Self {
            length_m: 100.0,
            mass_kg: 0.5,
            drag_coefficient: 0.4,
            diameter_m: 0.004,
            radial_drag: true,
        }
    }
}

/// Wind and air (paper Table 1, eqs. 7–8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WindParams {
    /// Reference wind speed w_0 at height h_0 (eq. 8), m/s. Default 7.
    pub speed_ref_m_s: f64,
    /// Reference height h_0 (eq. 8), m. Default 40.
    pub ref_height_m: f64,
    /// Roughness length h_r (eq. 8), m. Default 0.1.
    pub roughness_m: f64,
    /// Angle δ between true wind and ship course (eq. 7); 0 is full downwind, deg. Default 0.
    pub angle_deg: f64,
    /// Air density ρ, kg/m³. Default 1.23.
    pub air_density_kg_m3: f64,
    /// Turbulence intensity I = σ/V of the wind along its mean direction (IEC 61400-1,
    /// Kaimal spectrum; src/sim/turbulence.rs), –. 0 is the steady wind of eq. 8 bit for
    /// bit; allowed 0–0.3 (the page's slider 0–0.2). Default 0.
    pub turbulence_intensity: f64,
    /// Seed of the turbulence's random phases, an unsigned integer: one seed, one gusty wind,
    /// the same on every machine. Default 0.
    pub seed: u32,
    /// Time t₀ at which the IEC extreme operating gust starts, s; negative: no gust. It lasts
    /// 10.5 s and must start within the run (before `sim.duration_s`). Default −1 (none).
    pub gust_time_s: f64,
    /// Gust speed V_gust of the extreme operating gust, m/s: the wind drops by 0.24 V_gust,
    /// rises to 0.74 V_gust above its mean 5.25 s after t₀, and drops again (IEC 61400-1
    /// eq. 17, the standard's sign). Default 5.
    pub gust_speed_m_s: f64,
}

impl Default for WindParams {
    fn default() -> Self {
        Self {
            speed_ref_m_s: 7.0,
            ref_height_m: 40.0,
            roughness_m: 0.1,
            angle_deg: 0.0,
            air_density_kg_m3: 1.23,
            turbulence_intensity: 0.0,
            seed: 0,
            gust_time_s: -1.0,
            gust_speed_m_s: 5.0,
        }
    }
}

/// Ship (paper Table 1, eq. 7), its hull's resistance and its engine (src/sim/ship/,
/// docs/MODEL.md, "The ship at sea"). Only `speed_m_s` and `attach_height_m` enter a run;
/// the rest is read by the fuel and speed modes and the force matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ShipParams {
    /// Ship speed v_s along its course (eq. 7), m/s. Default 0.
    pub speed_m_s: f64,
    /// Height of the attachment point A above the sea (and the lever arm of the heeling
    /// moment of the line's sideways pull), m. Default 1.
    pub attach_height_m: f64,
    /// How the hull's resistance R(V) is computed: `quadratic` R = R₀ (V/V₀)² through the
    /// resistance point, or `holtrop-mennen` (1982) from `ship.hull.*`. Default `quadratic`.
    pub resistance: ResistanceModel,
    /// The resistance point's resistance R₀ (calm-water total resistance at V₀), N.
    /// Default 2000 (an illustrative small boat for the paper's 5 m² kite, not from the
    /// paper).
    pub resistance_n: f64,
    /// The resistance point's speed V₀, m/s. Default 5 (the towing studies' ship speed).
    pub resistance_speed_m_s: f64,
    /// Total propulsive efficiency η_T from engine power to towing power, P_E = η_T P_B, –.
    /// Default 0.7 (IMO MEPC.1/Circ.815's default for f_eff·P_eff).
    pub transmission_efficiency: f64,
    /// The engine (brake) power P_B that speed mode holds fixed, W. Default 14 285.714…
    /// = R₀ V₀ / η_T, the power that drives the default hull at V₀.
    pub engine_power_w: f64,
    /// Specific fuel oil consumption of the main engine, g/kWh. Default 190 (the value
    /// IMO's EEDI calculation guidelines take for a main engine without test-bed data).
    pub sfoc_g_per_kwh: f64,
    /// The hull's form for `holtrop-mennen`.
    pub hull: super::hull_form::HullForm,
}

/// The hull resistance model of [`ShipParams::resistance`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum ResistanceModel {
    /// R = R₀ (V/V₀)², calibrated at one documented point.
    #[default]
    #[serde(rename = "quadratic")]
    Quadratic,
    /// Holtrop & Mennen (1982) from the hull's main dimensions and form coefficients.
    #[serde(rename = "holtrop-mennen")]
    HoltropMennen,
}

impl ResistanceModel {
    /// The key value used in JSON, CLI and permalink.
    pub fn as_str(self) -> &'static str {
        match self {
            ResistanceModel::Quadratic => "quadratic",
            ResistanceModel::HoltropMennen => "holtrop-mennen",
        }
    }
}

/// The default engine power: R₀ V₀ / η_T of the default hull, W.
pub const DEFAULT_ENGINE_POWER_W: f64 = 2000.0 * 5.0 / 0.7;

impl Default for ShipParams {
    fn default() -> Self {
        Self {
            speed_m_s: 0.0,
            attach_height_m: 1.0,
            resistance: ResistanceModel::Quadratic,
            resistance_n: 2000.0,
            resistance_speed_m_s: 5.0,
            transmission_efficiency: 0.7,
            engine_power_w: DEFAULT_ENGINE_POWER_W,
            sfoc_g_per_kwh: 190.0,
            hull: super::hull_form::HullForm::default(),
        }
    }
}

/// What `path.offset_azimuth_deg` is measured from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum OffsetReference {
    /// The apparent wind's downwind azimuth at the ship, at the height of the figure's
    /// centre (eq. 7): turning the wind turns the figure with it.
    #[default]
    #[serde(rename = "wind")]
    Wind,
    /// The ship's course.
    #[serde(rename = "course")]
    Course,
}

/// Target figure-eight (paper eq. 15, Table 2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PathParams {
    /// Flight direction: `down` (down-loops) or `up` (up-loops). Default `down`.
    pub direction: Direction,
    /// Azimuth Φ of the figure's centre; 0 is straight downwind, positive to port, deg.
    /// Default 0 (centred). The paper's off-centre case is not stated; we use 20 (= R1/2).
    pub offset_azimuth_deg: f64,
    /// Colatitude Θ_c of the figure's centre (from the vertical), deg. Default 70.
    pub centre_colatitude_deg: f64,
    /// Full azimuth width R1 of the figure (eq. 15), deg. Default 40.
    pub width_deg: f64,
    /// Full colatitude height R2 of the figure (eq. 15), deg. Default 15.
    pub height_deg: f64,
    /// Number of target points NB (eq. 15), –. Default 500.
    pub points: u32,
    /// What `offset_azimuth_deg` is measured from: `wind` (the apparent wind's downwind
    /// azimuth at the ship at the figure centre's height, eq. 7) or `course`. The two agree
    /// at the paper's full downwind on a ship at rest. Default `wind`.
    pub offset_reference: OffsetReference,
}

impl Default for PathParams {
    fn default() -> Self {
        Self {
            direction: Direction::Down,
            offset_azimuth_deg: 0.0,
            centre_colatitude_deg: 70.0,
            width_deg: 40.0,
            height_deg: 15.0,
            points: 500,
            offset_reference: OffsetReference::Wind,
        }
    }
}

/// PID tracking controller (paper §II-3, eqs. 12–14, Table 2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerParams {
    /// Proportional gain K_p on the flight-direction error ξ in rad (eq. 13), 1/s. Default 3.
    pub kp: f64,
    /// Integral gain K_i (eq. 13), 1/s². Default 0.1.
    pub ki: f64,
    /// Derivative gain K_d (eq. 13), –. Default 1.1.
    pub kd: f64,
    /// Validation time TR; the target is validated within R_v = |v_k|·TR (eq. 14), s. Default 0.4.
    pub tr_s: f64,
    /// Roll-rate saturation |φ̇_b| ≤ limit, rad/s. Default 0.4.
    pub roll_rate_limit_rad_s: f64,
    /// Closed loop on (`true`) or roll held at zero (`false`). Default true.
    pub enabled: bool,
    /// Unit of ξ fed to the PID (eq. 13): `rad` or `deg` (the paper does not say). Default `rad`.
    pub error_unit: ErrorUnit,
}

/// Unit of the PID input ξ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum ErrorUnit {
    /// Radians.
    #[default]
    #[serde(rename = "rad")]
    Rad,
    /// Degrees (gains then act 57.3× harder).
    #[serde(rename = "deg")]
    Deg,
}

impl Default for ControllerParams {
    fn default() -> Self {
        Self {
            kp: 3.0,
            ki: 0.1,
            kd: 1.1,
            tr_s: 0.4,
            roll_rate_limit_rad_s: 0.4,
            enabled: true,
            error_unit: ErrorUnit::Rad,
        }
    }
}

/// Numerics, statistics and physics switches (paper Table 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimParams {
    /// Fixed RK4 time step, s. Default 0.001.
    pub dt_s: f64,
    /// Total simulated time of a batch run, s. Default 1000.
    pub duration_s: f64,
    /// Initial part excluded from the phase averages, s. Default 200.
    pub discard_s: f64,
    /// Number of phase bins of the phase-averaged curve, –. Default 100.
    pub phase_bins: u32,
    /// Gravitational acceleration g, m/s². Default 9.81.
    pub gravity_m_s2: f64,
    /// Aerodynamic force on the kite (eq. 4) on or off (off: spherical pendulum). Default true.
    pub aerodynamics: bool,
    /// Line drag (eq. 3) on or off. Default true.
    pub line_drag: bool,
}

impl Default for SimParams {
    fn default() -> Self {
        Self {
            dt_s: 0.001,
            duration_s: 1000.0,
            discard_s: 200.0,
            phase_bins: 100,
            gravity_m_s2: 9.81,
            aerodynamics: true,
            line_drag: true,
        }
    }
}

/// Line fatigue (src/sim/fatigue.rs): rainflow counting of the traction after
/// `sim.discard_s` and its damage-equivalent load.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FatigueParams {
    /// Wöhler (S–N) exponent m of the lines in DEL = (Σ nᵢ Sᵢᵐ / N_eq)^(1/m), –. Default 4:
    /// the slope of the DNV-OS-E301 (Ch. 2 Sec. 2) design tension–cycles curve of stranded
    /// steel wire rope. Synthetic fibre lines (HMPE, polyester) have flatter curves, i.e.
    /// larger m (about 5 to 9 in the fibre-rope literature), which weight the largest swings
    /// even more; a larger m widens the DEL gap between runs whose swings differ.
    pub wohler_exponent: f64,
}

impl Default for FatigueParams {
    fn default() -> Self {
        Self {
            wohler_exponent: 4.0,
        }
    }
}

/// All parameters of one run. Defaults are the paper's Tables 1–3.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Aerodynamic model: `seed` (the paper's) or `houska-diehl` (baseline). Default `seed`.
    pub model: Model,
    /// Kite (Table 1).
    pub kite: KiteParams,
    /// Tether (Table 1).
    pub cable: CableParams,
    /// Wind and air (Table 1).
    pub wind: WindParams,
    /// Ship (Table 1).
    pub ship: ShipParams,
    /// Target path (Table 2, eq. 15).
    pub path: PathParams,
    /// Controller (Table 2).
    pub controller: ControllerParams,
    /// Numerics (Table 3).
    pub sim: SimParams,
    /// Line fatigue (not in the paper).
    pub fatigue: FatigueParams,
    /// The model with a winch (Houska & Diehl, `kiteloop fly`): its own kite, line and wind,
    /// which the main model does not read.
    pub winch: WinchParams,
}

/// Off-centre azimuth offset used for the paper's off-centre cases, deg (R1/2; the paper
/// does not state its value, see docs/MODEL.md).
pub const PAPER_OFF_CENTRE_DEG: f64 = 20.0;

impl Params {
    /// Inertial mass m_i = m_kite + m_cables/3 (Houska & Diehl), kg.
    pub fn inertial_mass_kg(&self) -> f64 {
        self.kite.mass_kg + self.cable.mass_kg / 3.0
    }
    /// Gravitational mass m_g = m_kite + m_cables/2 (Houska & Diehl), kg.
    pub fn gravitational_mass_kg(&self) -> f64 {
        self.kite.mass_kg + self.cable.mass_kg / 2.0
    }
    /// One of the paper's four Table 4 cases.
    pub fn paper_case(off_centre: bool, direction: Direction, model: Model) -> Self {
        let mut p = Params {
            model,
            ..Params::default()
        };
        p.path.direction = direction;
        if off_centre {
            p.path.offset_azimuth_deg = PAPER_OFF_CENTRE_DEG;
        }
        p
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::Params;

    /// A 30 s run with its first 10 s discarded (the sweeps' quick run): a few loops, quick
    /// to fly in a test.
    pub(crate) fn short() -> Params {
        let mut p = Params::default();
        p.sim.duration_s = 30.0;
        p.sim.discard_s = 10.0;
        p
    }
}
