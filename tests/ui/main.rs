//! The app's tests without a browser: egui_kittest UI tests of every view (English and
//! French) and the permalink/import inputs. One test binary on purpose: each integration-test
//! file links the whole gui crate, and seven links cost CI about a minute.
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
mod learn;
mod screens;
mod tabs;
mod towing;
mod twins;
mod validation;
mod views_fr;
mod visual;
