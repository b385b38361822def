//! The ship at sea: what the kite saves a real ship. The hull's resistance and the engine
//! ([`hull`]), the kite-and-ship presets derived from the paper's kite by one similarity law
//! ([`preset`], [`similarity`]), and the fuel and speed modes ([`modes`]). docs/MODEL.md,
//! "The ship at sea", gives every equation and every preset number's source.

pub mod hull;
pub mod modes;
pub mod preset;
pub mod similarity;

pub use hull::{holtrop_mennen, resistance_n, HoltropMennen, HullForm};
pub use modes::{
    fuel_mode, savings, speed_mode, standing_of, FuelReport, Savings, ShipError, SpeedIterate,
    SpeedReport, SpeedSearch,
};
pub use preset::{parse_link_preset, Preset};

/// One knot, m/s.
pub const KNOT_M_S: f64 = 1852.0 / 3600.0;
