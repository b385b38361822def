//! The shell's dialogs: import/export, the list of keyboard shortcuts, and a screenshot on
//! its way to a file.

use super::import_export::ImportExport;
use std::sync::{Arc, Mutex};

/// Where egui leaves a requested screenshot.
pub type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// The dialogs and their state.
#[derive(Default)]
pub struct Dialogs {
    pub import_export: ImportExport,
    /// The list of keyboard shortcuts is open.
    pub shortcuts_open: bool,
    pub screenshot: ScreenshotSlot,
    /// A screenshot was asked for and has not been saved yet.
    pub screenshot_pending: bool,
}
