//! The app's tests without a browser: egui_kittest UI tests of every view (English and
//! French) and the permalink/import inputs. One test binary on purpose: each integration-test
//! file links the whole gui crate, and seven links cost CI about a minute.
//!
//! Where a test goes:
//! - a tab's own behaviour: the file named after the tab (`flight.rs`, `compare.rs`, `explore.rs`,
//!   `towing.rs`, `validation.rs` for Reproduce's checks), its French in `<tab>_fr.rs` or
//!   `views_fr.rs`;
//! - what holds for every tab: iterate the registry (`KiteApp::tab_keys`), as `tabs.rs` and
//!   `twins.rs` (every control egui draws has its text-layer twin) do, so a new tab is
//!   tested for free (`dummy_tab.rs` shows it);
//! - the shell: the bar, keys and basics in `basics.rs`, the lessons in `learn.rs`, the text
//!   layer in `access.rs`, screen sizes in `screens.rs`, pixels in `visual.rs`;
//! - what a link or an imported file may hold: `app_inputs.rs`.
#![cfg(all(feature = "gui", not(target_arch = "wasm32")))]

mod common;

mod access;
mod app_inputs;
mod basics;
mod compare;
mod controls_fr;
mod dummy_tab;
mod explore;
mod explore_fr;
mod flight;
mod learn;
mod screens;
mod tabs;
mod towing;
mod twins;
mod validation;
mod views_fr;
mod visual;
mod wind;
