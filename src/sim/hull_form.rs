//! A hull's form as documented data: the inputs of Holtrop & Mennen's resistance method
//! (1982), the `ship.hull.*` keys. Apart from `ship/hull.rs`, which computes with them, so
//! that the parameters (`params.rs`) hold a hull without importing the ship's models.

use serde::{Deserialize, Serialize};

/// A hull's form for Holtrop–Mennen (1982). Defaults: the paper's own example ship
/// (Holtrop & Mennen 1982, §5: L 205 m, B 32 m, T 10 m, ∇ 37 500 m³), whose published
/// total resistance at 25 kn is 1793 kN (`tests` pin our value against it: 1792.2 kN).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HullForm {
    /// Waterline length L, m. Default 205.
    pub length_m: f64,
    /// Beam B, m. Default 32.
    pub beam_m: f64,
    /// Mean draught T (forward and aft alike), m. Default 10.
    pub draught_m: f64,
    /// Block coefficient C_B = ∇/(L B T), –. Default 0.5716 (∇ = 37 500 m³).
    pub block_coefficient: f64,
    /// Midship section coefficient C_M, –. Default 0.98.
    pub midship_coefficient: f64,
    /// Waterplane area coefficient C_WP, –. Default 0.75.
    pub waterplane_coefficient: f64,
    /// Longitudinal centre of buoyancy forward of 0.5 L, % of L. Default −0.75.
    pub lcb_pct: f64,
    /// Transverse area of the bulb at the forward perpendicular A_BT, m². Default 20.
    pub bulb_area_m2: f64,
    /// Height of that area's centre above the keel h_B, m. Default 4.
    pub bulb_centre_m: f64,
    /// Immersed transom area A_T, m². Default 16.
    pub transom_area_m2: f64,
    /// Wetted area of the appendages S_APP, m². Default 50.
    pub appendage_area_m2: f64,
    /// Appendage form factor 1 + k₂, –. Default 1.5.
    pub appendage_factor: f64,
    /// Stern shape coefficient C_stern, –: −25 pram with gondola, −10 V-shaped, 0 normal,
    /// 10 U-shaped with Hogner stern. Default 10.
    pub stern_coefficient: f64,
    /// Water density ρ, kg/m³. Default 1025 (sea water).
    pub water_density_kg_m3: f64,
    /// Kinematic viscosity ν, m²/s. Default 1.1906e-6 (sea water at 15 °C, ITTC).
    pub water_viscosity_m2_s: f64,
}

impl Default for HullForm {
    fn default() -> Self {
        Self {
            length_m: 205.0,
            beam_m: 32.0,
            draught_m: 10.0,
            block_coefficient: 37_500.0 / (205.0 * 32.0 * 10.0),
            midship_coefficient: 0.98,
            waterplane_coefficient: 0.75,
            lcb_pct: -0.75,
            bulb_area_m2: 20.0,
            bulb_centre_m: 4.0,
            transom_area_m2: 16.0,
            appendage_area_m2: 50.0,
            appendage_factor: 1.5,
            stern_coefficient: 10.0,
            water_density_kg_m3: 1025.0,
            water_viscosity_m2_s: 1.1906e-6,
        }
    }
}
