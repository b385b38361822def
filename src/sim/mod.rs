//! The simulation core: the paper's 3-DOF point-mass kite on the flight sphere, the
//! Houska–Diehl baseline, the PID figure-eight controller and phase averaging, and what is
//! built on them (comparisons, fatigue, sweeps, polars, the ship, the real wind).
//! No UI types: glam and serde for the state and its files, libm and rand_pcg for the
//! turbulence's portable maths and seeded phases, strsim for naming the key a mistyped one
//! meant, and rayon (natively) for sweeps.

pub mod batch;
pub mod challenge;
pub mod checkpoint;
pub mod compare;
pub mod controller;
pub mod crash;
pub mod dynamics;
pub mod fastmath;
pub mod fatigue;
pub mod findings;
pub mod hull_form;
pub mod keys;
pub mod live;
pub mod loop_clock;
pub mod matrix;
pub mod numbers;
pub mod output;
pub mod palette;
pub mod params;
pub mod path;
pub mod phase;
pub mod physics;
pub mod polar;
pub mod protocol;
pub mod quasi_steady;
pub mod report;
pub mod rk4;
pub mod schedule;
pub mod ship;
pub mod simulation;
pub mod steering;
pub mod studies;
pub mod study;
pub mod sweep;
pub mod sweep_axis;
pub mod sweep_row;
pub mod sweep_seeds;
pub mod table4;
pub mod towing;
pub mod turbulence;
pub mod validation;
pub mod winch;

pub use crash::{crash_cause, crash_cause_steered, Crash, CrashCause, CrashReason};
pub use keys::{ParamError, ParamErrors};
pub use loop_clock::{PhaseSpan, Turns};
pub use output::{Forces, StepOutput};
pub use params::{Direction, Model, Params};
pub use phase::PhaseStats;
pub use simulation::{RunSummary, Simulation};
pub use steering::Steering;
