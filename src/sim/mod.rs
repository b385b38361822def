//! The simulation core: the paper's 3-DOF point-mass kite on the flight sphere, the
//! Houska–Diehl baseline, the PID figure-eight controller and phase averaging.
//! Depends on glam and serde only; no UI types.

pub mod compare;
pub mod controller;
pub mod crash;
pub mod dynamics;
pub mod fastmath;
pub mod fatigue;
pub mod keys;
pub mod live;
pub mod loop_clock;
pub mod palette;
pub mod params;
pub mod path;
pub mod phase;
pub mod physics;
pub mod polar;
pub mod protocol;
pub mod quasi_steady;
pub mod report;
pub mod schedule;
pub mod simulation;
pub mod studies;
pub mod study;
pub mod sweep;
pub mod validation;
pub mod winch;
pub mod sweep_row;
pub mod towing;

pub use crash::{crash_cause, CrashCause};
pub use keys::{ParamError, ParamErrors};
pub use loop_clock::{PhaseSpan, Turns};
pub use params::{Direction, Model, Params};
pub use phase::PhaseStats;
pub use simulation::{Crash, Forces, RunSummary, Simulation, StepOutput};
