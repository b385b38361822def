//! The catalogue of the dotted keys: every key with its unit, what values it accepts and
//! what it means (the words of the CLI's `kiteloop params` and of the tooltips' technical
//! lines), and the limits the checks share. Reading, writing and validating values by key
//! is the parent module's.

/// What values a key accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A finite real in the range; `lo_open`/`hi_open` exclude the bound.
    Real {
        lo: f64,
        hi: f64,
        lo_open: bool,
        hi_open: bool,
    },
    /// An integer in [lo, hi].
    Int { lo: u32, hi: u32 },
    /// `true` or `false`.
    Bool,
    /// One of the listed words.
    Choice(&'static [&'static str]),
}

/// One parameter's key, unit, accepted values and description.
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec {
    pub key: &'static str,
    pub unit: &'static str,
    pub kind: Kind,
    pub doc: &'static str,
}

const fn real(lo: f64, hi: f64, lo_open: bool, hi_open: bool) -> Kind {
    Kind::Real {
        lo,
        hi,
        lo_open,
        hi_open,
    }
}
const POS: fn(f64) -> Kind = |hi| real(0.0, hi, true, false);

macro_rules! spec {
    ($key:literal, $unit:literal, $kind:expr, $doc:literal) => {
        ParamSpec {
            key: $key,
            unit: $unit,
            kind: $kind,
            doc: $doc,
        }
    };
}

/// Smallest accepted `sim.dt_s`, s. RK4's error at the paper's 1 ms is already far below
/// the phase averages' spread (halving dt moves the Table 4 means by ≤ 0.10 %,
/// docs/MODEL.md); at 10 µs the truncation error (∝ dt⁴) is 10⁻⁸ of that at 1 ms and the
/// rounding error of summing 10⁸ steps per 1000 s run starts to dominate. Anything smaller
/// buys no accuracy, only steps (a subnormal dt such as 1e-320 would never finish).
pub const MIN_DT_S: f64 = 1e-5;
/// Largest accepted `sim.dt_s`, s. The fastest mode of eqs. 1 and 9–11 is the yaw
/// oscillation of eqs. 9–11, ω = |w_a| sqrt(½ρA_b b c_β / I_zz) ≈ 1.06 s⁻¹ · |w_a|, i.e.
/// 20–35 rad/s in flight at Table 1's values. RK4 is stable for |λ dt| ≲ 2.8 and still
/// fourth-order accurate at ω dt ≈ 0.2 (`tests/core.rs`, `rk4_is_fourth_order`); 10 ms
/// gives ω dt ≈ 0.2–0.35.
pub const MAX_DT_S: f64 = 0.01;
/// Most RK4 steps one run may take (`sim.duration_s / sim.dt_s`): 24 simulated hours at the
/// paper's 1 ms are 8.64·10⁷ steps; 10⁸ allows that and the default 1000 s at the smallest
/// dt, and bounds a batch run to minutes of wall time (a step costs well under a µs).
pub const MAX_RUN_STEPS: f64 = 1e8;

/// Largest accepted `wind.turbulence_intensity`, –: 0.3, above IEC 61400-1's class A
/// reference (0.16) at low wind and the 0.14 AtmosphericModels.jl takes; at 0.3 the wind
/// already stops for moments near the sea. The page's slider goes to
/// [`SLIDER_TURBULENCE_INTENSITY`].
pub const MAX_TURBULENCE_INTENSITY: f64 = 0.3;
/// Top of the page's turbulence slider, –.
pub const SLIDER_TURBULENCE_INTENSITY: f64 = 0.2;

/// The prefix of the keys of the model with a winch (`kiteloop fly`), which the page's
/// flights do not read, so its forms leave them out.
pub const WINCH_PREFIX: &str = "winch.";

/// Every key, in display order.
pub fn specs() -> &'static [ParamSpec] {
    use Kind::*;
    static SPECS: std::sync::OnceLock<Vec<ParamSpec>> = std::sync::OnceLock::new();
    SPECS.get_or_init(|| {
        vec![
            spec!("model", "", Choice(&["seed", "houska-diehl"]), "aerodynamic model: the paper's yaw-rate-dependent coefficients (eq. 5) or the Houska–Diehl constants"),
            spec!("path.direction", "", Choice(&["down", "up"]), "figure-eight flown as down-loops or up-loops (§III)"),
            spec!("path.offset_azimuth_deg", "deg", real(-60.0, 60.0, false, false), "azimuth Φ of the figure's centre, + to port (off-centre case: 20)"),
            spec!("path.offset_reference", "", Choice(&["wind", "course"]), "what path.offset_azimuth_deg is measured from: the apparent wind's downwind azimuth at the ship at the figure centre's height (eq. 7), or the course"),
            spec!("path.centre_colatitude_deg", "deg", real(0.0, 90.0, true, true), "colatitude Θ_c of the figure's centre (Table 2)"),
            spec!("path.width_deg", "deg", POS(120.0), "full azimuth width R1 of the lemniscate (eq. 15, Table 2)"),
            spec!("path.height_deg", "deg", POS(60.0), "full colatitude height R2 of the lemniscate (eq. 15, Table 2)"),
            spec!("path.points", "", Int { lo: 3, hi: 100_000 }, "number of target points NB (eq. 15, Table 2)"),
            spec!("wind.speed_ref_m_s", "m/s", real(0.0, 40.0, false, false), "reference wind speed w_0 at h_0 (eq. 8, Table 1)"),
            spec!("wind.ref_height_m", "m", POS(1000.0), "reference height h_0 (eq. 8)"),
            spec!("wind.roughness_m", "m", POS(10.0), "roughness length h_r (eq. 8)"),
            spec!("wind.angle_deg", "deg", real(-180.0, 180.0, false, false), "angle δ between true wind and ship course, 0 = full downwind (eq. 7)"),
            spec!("wind.air_density_kg_m3", "kg/m³", POS(2.0), "air density ρ (Table 1)"),
            spec!("wind.turbulence_intensity", "", real(0.0, MAX_TURBULENCE_INTENSITY, false, false), "turbulence intensity I = σ/V (IEC 61400-1 Kaimal spectrum); 0 = the steady wind"),
            spec!("wind.seed", "", Int { lo: 0, hi: u32::MAX }, "seed of the turbulence's random phases: one seed, one gusty wind"),
            spec!("wind.gust_time_s", "s", real(-1.0, 1e6, false, false), "start t_0 of the IEC extreme operating gust (10.5 s); negative = no gust; within the run"),
            spec!("wind.gust_speed_m_s", "m/s", real(0.0, 20.0, false, false), "gust speed V_gust of the extreme operating gust (IEC 61400-1 eq. 17)"),
            spec!("ship.speed_m_s", "m/s", real(-20.0, 20.0, false, false), "ship speed v_s (eq. 7)"),
            spec!("ship.attach_height_m", "m", real(0.0, 100.0, false, false), "height of the attachment point A above the sea; the lever arm of the heeling moment"),
            spec!("ship.resistance", "", Choice(&["quadratic", "holtrop-mennen"]), "hull resistance R(V): quadratic R₀(V/V₀)² through the resistance point, or Holtrop–Mennen (1982) from ship.hull.*"),
            spec!("ship.resistance_n", "N", POS(1e8), "resistance point R₀: the hull's calm-water resistance at ship.resistance_speed_m_s"),
            spec!("ship.resistance_speed_m_s", "m/s", POS(30.0), "resistance point V₀: the speed at which the hull's resistance is R₀"),
            spec!("ship.transmission_efficiency", "", real(0.0, 1.0, true, false), "total propulsive efficiency η_T: towing power over engine power (IMO default 0.7)"),
            spec!("ship.engine_power_w", "W", POS(1e9), "engine (brake) power P_B held fixed in speed mode"),
            spec!("ship.sfoc_g_per_kwh", "g/kWh", POS(1000.0), "specific fuel oil consumption of the main engine"),
            spec!("ship.hull.length_m", "m", POS(500.0), "Holtrop–Mennen: waterline length L"),
            spec!("ship.hull.beam_m", "m", POS(100.0), "Holtrop–Mennen: beam B"),
            spec!("ship.hull.draught_m", "m", POS(30.0), "Holtrop–Mennen: mean draught T"),
            spec!("ship.hull.block_coefficient", "", real(0.3, 0.95, false, false), "Holtrop–Mennen: block coefficient C_B"),
            spec!("ship.hull.midship_coefficient", "", real(0.5, 1.0, false, false), "Holtrop–Mennen: midship section coefficient C_M"),
            spec!("ship.hull.waterplane_coefficient", "", real(0.5, 1.0, false, false), "Holtrop–Mennen: waterplane area coefficient C_WP"),
            spec!("ship.hull.lcb_pct", "%", real(-10.0, 10.0, false, false), "Holtrop–Mennen: longitudinal centre of buoyancy forward of 0.5 L, % of L"),
            spec!("ship.hull.bulb_area_m2", "m²", real(0.0, 500.0, false, false), "Holtrop–Mennen: transverse bulb area A_BT at the forward perpendicular"),
            spec!("ship.hull.bulb_centre_m", "m", real(0.0, 30.0, false, false), "Holtrop–Mennen: height h_B of the bulb area's centre above the keel"),
            spec!("ship.hull.transom_area_m2", "m²", real(0.0, 500.0, false, false), "Holtrop–Mennen: immersed transom area A_T"),
            spec!("ship.hull.appendage_area_m2", "m²", real(0.0, 5000.0, false, false), "Holtrop–Mennen: wetted area of the appendages S_APP"),
            spec!("ship.hull.appendage_factor", "", real(1.0, 5.0, false, false), "Holtrop–Mennen: appendage form factor 1 + k₂"),
            spec!("ship.hull.stern_coefficient", "", real(-25.0, 10.0, false, false), "Holtrop–Mennen: stern shape C_stern (−25 pram with gondola, −10 V, 0 normal, 10 U with Hogner stern)"),
            spec!("ship.hull.water_density_kg_m3", "kg/m³", real(990.0, 1040.0, false, false), "density of the water"),
            spec!("ship.hull.water_viscosity_m2_s", "m²/s", real(5e-7, 2e-6, false, false), "kinematic viscosity of the water (ITTC-57 friction)"),
            spec!("kite.mass_kg", "kg", POS(1e5), "kite mass (Table 1)"),
            spec!("kite.yaw_inertia_kg_m2", "kg·m²", POS(1e8), "yaw inertia I_zz (eq. 9)"),
            spec!("kite.area_m2", "m²", POS(1000.0), "kite area A_b (eqs. 4, 5, 10)"),
            spec!("kite.span_m", "m", POS(100.0), "kite span b (eq. 10)"),
            spec!("kite.volume_m3", "m³", real(0.0, 100.0, false, false), "kite volume V for buoyancy (eq. 2)"),
            spec!("kite.cl0", "", real(0.0, 3.0, true, false), "lift coefficient C_L0 without rotation (eq. 5)"),
            spec!("kite.gla0_rad", "rad", real(0.01, 1.5, false, true), "glide angle GLA_0 without rotation (eq. 5); from 0.01 rad (lift-to-drag ratio 100, beyond any kite; the start speed w/tan GLA_0 grows without bound as GLA_0 tends to 0)"),
            spec!("kite.k_gla_s", "s", real(-1.0, 1.0, false, false), "glide-angle growth with yaw rate k_GLA (eq. 5)"),
            spec!("kite.k_l_s_per_rad", "s/rad", real(-5.0, 5.0, false, false), "lift change with yaw rate k_l (eq. 5)"),
            spec!("kite.c_beta", "1/rad", real(0.0, 10.0, false, false), "yaw moment slope c_β (eq. 11)"),
            spec!("kite.c_beta_dot", "", real(0.0, 10.0, false, false), "yaw-rate damping coefficient (eq. 11)"),
            spec!("kite.coefficient_scale", "", Choice(&["literal", "dimensionless"]), "reading of s in eq. 5: sqrt(A_b/|w_a|) as printed, or sqrt(A_b)/|w_a|"),
            spec!("kite.yaw_frame", "", Choice(&["local", "inertial"]), "yaw rate of eqs. 5, 9–11 measured against the local triad (as printed) or inertially"),
            spec!("cable.length_m", "m", POS(2000.0), "line length r, the flight-sphere radius (Table 1)"),
            spec!("cable.mass_kg", "kg", real(0.0, 1e5, false, false), "mass of the lines (Table 1)"),
            spec!("cable.drag_coefficient", "", real(0.0, 5.0, false, false), "cable drag coefficient C_Dc (eq. 3)"),
            spec!("cable.diameter_m", "m", real(0.0, 0.5, false, false), "cable diameter d_c, A_c = d_c·r (eq. 3)"),
            spec!("cable.radial_drag", "", Bool, "keep the radial part of the line drag (eq. 3 as printed)"),
            spec!("controller.kp", "1/s", real(0.0, 100.0, false, false), "proportional gain K_p (eq. 13, Table 2)"),
            spec!("controller.ki", "1/s²", real(0.0, 100.0, false, false), "integral gain K_i (eq. 13, Table 2)"),
            spec!("controller.kd", "", real(0.0, 100.0, false, false), "derivative gain K_d (eq. 13, Table 2)"),
            spec!("controller.tr_s", "s", real(0.0, 10.0, false, false), "validation time TR, R_v = |v_k|·TR (eq. 14, Table 2)"),
            spec!("controller.roll_rate_limit_rad_s", "rad/s", POS(10.0), "roll-rate limit (Table 2)"),
            spec!("controller.enabled", "", Bool, "closed-loop tracking on, or roll held at zero"),
            spec!("controller.error_unit", "", Choice(&["rad", "deg"]), "unit of the direction error ξ fed to the PID (eq. 13; not stated in the paper)"),
            spec!("sim.dt_s", "s", real(MIN_DT_S, MAX_DT_S, false, false), "RK4 time step (Table 3, 1 ms); 10 µs to 10 ms: below, rounding outgrows the truncation error and runs take millions of steps per simulated minute; above, RK4 no longer resolves the yaw mode"),
            spec!("sim.duration_s", "s", POS(1e6), "simulated time of a batch run (Table 3)"),
            spec!("sim.discard_s", "s", real(0.0, 1e6, false, false), "initial time excluded from the phase averages (Table 3)"),
            spec!("sim.phase_bins", "", Int { lo: 2, hi: 10_000 }, "number of phase bins"),
            spec!("sim.gravity_m_s2", "m/s²", real(0.0, 100.0, false, false), "gravitational acceleration g (Table 1)"),
            spec!("sim.aerodynamics", "", Bool, "aerodynamic force on the kite on (off: spherical pendulum)"),
            spec!("sim.line_drag", "", Bool, "line drag (eq. 3) on"),
            spec!("fatigue.wohler_exponent", "", real(1.0, 20.0, false, false), "Wöhler exponent m of the lines' S–N curve in the damage-equivalent load (default 4: DNV-OS-E301 steel wire rope; fibre lines have larger m)"),
            spec!("winch.kite_mass_kg", "kg", POS(1e5), "kite mass m_k of the model with a winch; m = m_k + m_c/3 (eq. 2)"),
            spec!("winch.area_m2", "m²", real(0.0, 1e4, false, false), "kite area A of the model with a winch (eq. 4)"),
            spec!("winch.volume_m3", "m³", real(0.0, 1e5, false, false), "kite volume V for the buoyancy of the model with a winch (eq. 2)"),
            spec!("winch.cd0", "", real(0.0, 5.0, false, false), "drag coefficient without lift c_D0 in C_D = c_D0 + K C_L²"),
            spec!("winch.induced_drag_k", "", real(0.0, 5.0, false, false), "induced-drag constant K in C_D = c_D0 + K C_L²"),
            spec!("winch.line_density_kg_m3", "kg/m³", real(0.0, 2e4, false, false), "line material density ρ_c; line mass m_c = ρ_c (π d_c²/4) r"),
            spec!("winch.line_diameter_m", "m", real(0.0, 1.0, false, false), "line diameter d_c of the model with a winch, in the line drag (eq. 3) and the line mass"),
            spec!("winch.line_drag_coefficient", "", real(0.0, 5.0, false, false), "line drag coefficient c_c of the model with a winch (eq. 3)"),
            spec!("winch.line_radial_drag", "", Bool, "keep the radial part of the line drag of the model with a winch (eq. 3 as printed); ACADO drops it"),
            spec!("winch.wind_speed_ref_m_s", "m/s", real(0.0, 100.0, false, false), "reference wind speed w_0 at h_0 of the model with a winch (eq. 8)"),
            spec!("winch.wind_ref_height_m", "m", POS(1e4), "reference height h_0 of the winch model's wind (eq. 8)"),
            spec!("winch.roughness_m", "m", POS(10.0), "roughness length h_r of the winch model's wind (eq. 8)"),
            spec!("winch.air_density_kg_m3", "kg/m³", POS(2.0), "air density ρ of the model with a winch"),
            spec!("winch.gravity_m_s2", "m/s²", real(0.0, 100.0, false, false), "gravitational acceleration g of the model with a winch"),
            spec!("winch.attach_height_m", "m", real(0.0, 1000.0, false, false), "height h_A of the winch above the ground; h = h_A + r cosΘ"),
        ]
    })
}

/// Look a key up.
pub fn spec(key: &str) -> Option<&'static ParamSpec> {
    specs().iter().find(|s| s.key == key)
}

impl Kind {
    /// Human-readable allowed range.
    pub fn describe(&self) -> String {
        match *self {
            Kind::Real {
                lo,
                hi,
                lo_open,
                hi_open,
            } => format!(
                "{}{}, {}{}",
                if lo_open { "(" } else { "[" },
                lo,
                hi,
                if hi_open { ")" } else { "]" }
            ),
            Kind::Int { lo, hi } => format!("integer in [{lo}, {hi}]"),
            Kind::Bool => "true or false".into(),
            Kind::Choice(c) => format!("one of {}", c.join(", ")),
        }
    }
}
