//! The app's tests without a browser: egui_kittest UI tests of every view (English and
//! French) and the permalink/import inputs. One test binary on purpose: each integration-test
//! file links the whole gui crate, and seven links cost CI about a minute.
//!
//! Where a test goes:
//! - a tab's own behaviour, in both languages: the file named after the tab (`flight.rs`,
//!   `compare.rs`, `explore.rs`, `towing.rs` with its view from above in `towing_plan.rs`,
//!   `reproduce.rs`; the Flight tab's "Fly it yourself" in `hand.rs`);
//! - what holds for every tab: iterate the registry (`KiteApp::tab_keys`), as `tabs.rs` and
//!   `twins.rs` (every control egui draws has its text-layer twin) do, so a new tab is
//!   tested for free (`dummy_tab.rs` shows it);
//! - the shell, in both languages: the bar, the keys, the time controls and the shortcuts
//!   list in `shell.rs`, the lessons in `learn.rs`, the text layer in `access.rs`, screen
//!   sizes in `screens.rs`, pixels and glyphs in `visual.rs`;
//! - what a link or an imported file may hold: `app_inputs.rs`.
#![cfg(all(feature = "gui", not(target_arch = "wasm32")))]

mod common;

mod access;
mod app_inputs;
mod classroom;
mod compare;
mod dummy_tab;
mod explore;
mod flight;
mod hand;
mod learn;
mod learn_class;
mod log;
mod reproduce;
mod screens;
mod shell;
mod tabs;
mod towing;
mod towing_plan;
mod twins;
mod visual;
mod wind;
