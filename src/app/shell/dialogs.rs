//! The shell's dialogs: import/export, the list of keyboard shortcuts, and a screenshot on
//! its way to a file.

use super::import_export::ImportExport;
use crate::app::action::{Action, File};
use crate::app::formats::export;
use crate::app::i18n::files::Files;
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

impl Dialogs {
    /// Ask egui for a screenshot of the next frame; [`Self::take_screenshot`] saves it.
    pub fn request_screenshot(&mut self, ctx: &egui::Context) {
        let slot = self.screenshot.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |img| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(img);
            }
            repaint.request_repaint();
        });
        self.screenshot_pending = true;
    }

    /// The requested screenshot once egui has taken it: the PNG to save, or why it could
    /// not be encoded.
    pub fn take_screenshot(&mut self) -> Option<Action> {
        if !self.screenshot_pending {
            return None;
        }
        let img = self.screenshot.lock().ok().and_then(|mut s| s.take())?;
        self.screenshot_pending = false;
        Some(match export::screenshot_png(&img) {
            Ok(png) => Action::Save(File::new("kiteloop-view.png", "image/png", png)),
            Err(why) => Action::Flash(Files::PngFailed.fill(&[("why", &why)])),
        })
    }
}
