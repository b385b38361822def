//! The browser app (egui/eframe) on [`crate::sim`] only — no physics here. The folders show
//! the house, and imports point one way, down this list:
//!
//! - `shell/`: [`KiteApp`], the frame, the top and status bars, the Learn panel, the dialogs,
//!   the status element, the permalink and the platform (`web`/`native`);
//! - `tabs/`: one folder per tab (Flight, Compare, Explore, Towing, Reproduce), each owning
//!   its view, its state and its lesson words; tabs never import each other;
//! - `widgets/`: what two tabs share (the sphere, plots, sliders, legends, the controls panel);
//!   widgets never import tabs;
//! - `tab`: the vocabulary ([`Shared`], the tab trait), on `control` (a control as data,
//!   drawn by both layers) and `action` ([`Action`]);
//! - `engine/`: the live run and the Web Workers it and the batch jobs fly on;
//! - `i18n/`: every word, in English and French.

pub mod action;
pub mod control;
pub mod engine;
pub mod formats;
pub mod i18n;
pub mod shell;
pub mod tab;
pub mod tabs;
pub mod widgets;

pub use formats::permalink::{parse_permalink, to_permalink};
#[cfg(target_arch = "wasm32")]
pub use shell::show_fatal;
pub use shell::{install_panic_hook, KiteApp};
pub use tab::*;
