//! Files in and out: the copy-link, export and import buttons, and the import dialog (paste
//! or choose a JSON config, check it, apply it).

use super::export::{self, MAX_IMPORT_BYTES};
use super::state::WINDOW_S;
use super::{platform, theme, Action, ExportKind, Shared};
use egui::Ui;

/// The import dialog's state (the export buttons have none).
#[derive(Default)]
pub struct ImportExport {
    /// The dialog is shown.
    open: bool,
    /// The config being edited.
    text: String,
    /// Why the last "Apply" (or file) failed, one line per problem.
    errors: Vec<String>,
}

impl ImportExport {
    /// Copy link, the export menu and "Import...".
    pub fn buttons(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        if ui
            .button("Copy link")
            .on_hover_text(
                "Copy a link that reproduces this run (every non-default parameter is in the URL)",
            )
            .clicked()
        {
            actions.push(Action::CopyLink);
        }
        ui.menu_button("Export", |ui| {
            for (k, label) in [
                (
                    ExportKind::ConfigJson,
                    "Config (JSON, for kiteloop run --config)".to_string(),
                ),
                (
                    ExportKind::WindowCsv,
                    format!("Time series, last {WINDOW_S:.0} s (CSV)"),
                ),
                (ExportKind::PhaseCsv, "Phase-averaged curves (CSV)".into()),
                (ExportKind::Png, "View (PNG)".into()),
            ] {
                if ui.button(label).clicked() {
                    actions.push(Action::Export(k));
                    ui.close();
                }
            }
        });
        if ui
            .button("Import...")
            .on_hover_text("Paste a JSON config (the CLI's format)")
            .clicked()
        {
            self.text = export::config_json(shared.params);
            self.errors.clear();
            self.open = true;
        }
    }

    /// The import dialog, if open.
    pub fn window(&mut self, ctx: &egui::Context, _shared: &Shared, actions: &mut Vec<Action>) {
        if !self.open {
            return;
        }
        let mut open = true;
        egui::Window::new("Import a JSON config")
            .open(&mut open)
            .default_width(480.0)
            .show(ctx, |ui| self.contents(ui, actions));
        self.open &= open;
    }

    fn contents(&mut self, ui: &mut Ui, actions: &mut Vec<Action>) {
        ui.label("Paste a config in the CLI's format (nested groups or dotted keys), or choose a .json file; missing keys keep their defaults.");
        if let Some(picked) = platform::take_picked_file() {
            match picked {
                Ok(text) => {
                    self.text = text;
                    self.errors.clear();
                }
                Err(e) => self.errors = vec![e],
            }
        }
        if cfg!(target_arch = "wasm32")
            && ui
                .button("Choose file…")
                .on_hover_text(format!(
                    "Load a JSON config from this computer (at most {:.0} MB); check it here, then Apply",
                    MAX_IMPORT_BYTES as f64 / 1e6
                ))
                .clicked()
        {
            if let Err(e) = platform::pick_text_file(ui.ctx()) {
                self.errors = vec![e];
            }
        }
        egui::ScrollArea::vertical()
            .max_height(300.0)
            .show(ui, |ui| {
                ui.add(
                    egui::TextEdit::multiline(&mut self.text)
                        .code_editor()
                        .desired_rows(14)
                        .desired_width(f32::INFINITY),
                );
            });
        for e in &self.errors {
            ui.colored_label(theme::CRASH, e);
        }
        ui.horizontal(|ui| {
            if ui.button("Apply").clicked() {
                match export::import_config(&self.text) {
                    Ok(p) => {
                        self.open = false;
                        actions.push(Action::Replace(Box::new(p), "imported config".into()));
                    }
                    Err(e) => self.errors = e,
                }
            }
            if ui.button("Cancel").clicked() {
                self.open = false;
            }
        });
    }
}
