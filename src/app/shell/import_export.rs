//! Files in and out: the copy-link, export and import buttons, and the import dialog (paste
//! or choose a JSON config, check it, apply it).

use crate::app::engine::live::WINDOW_S;
use crate::app::formats::export::{self, MAX_IMPORT_BYTES};
use crate::app::i18n::{files::Files, num};
use crate::app::widgets::theme;
use crate::app::{platform, Action, ExportKind, Shared};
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
            .button(Files::CopyLink.t())
            .on_hover_text(Files::CopyLinkTip.t())
            .clicked()
        {
            actions.push(Action::CopyLink);
        }
        ui.menu_button(Files::Export.t(), |ui| {
            for (k, label) in [
                (ExportKind::ConfigJson, Files::ExportConfig.t().to_string()),
                (
                    ExportKind::WindowCsv,
                    Files::ExportWindow.fill(&[("s", &num(WINDOW_S, 0))]),
                ),
                (ExportKind::PhaseCsv, Files::ExportPhase.t().into()),
                (ExportKind::Png, Files::ExportPng.t().into()),
            ] {
                if ui.button(label).clicked() {
                    actions.push(Action::Export(k));
                    ui.close();
                }
            }
        });
        if ui
            .button(Files::Import.t())
            .on_hover_text(Files::ImportTip.t())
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
        egui::Window::new(Files::ImportTitle.t())
            .open(&mut open)
            .default_width(480.0)
            .show(ctx, |ui| self.contents(ui, actions));
        self.open &= open;
    }

    fn contents(&mut self, ui: &mut Ui, actions: &mut Vec<Action>) {
        ui.label(Files::ImportHelp.t());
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
                .button(Files::ChooseFile.t())
                .on_hover_text(
                    Files::ChooseFileTip.fill(&[("mb", &num(MAX_IMPORT_BYTES as f64 / 1e6, 0))]),
                )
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
            ui.colored_label(theme::ink(theme::CRASH), e);
        }
        ui.horizontal(|ui| {
            if ui.button(Files::Apply.t()).clicked() {
                match export::import_config(&self.text) {
                    Ok(p) => {
                        self.open = false;
                        let why = Files::Imported.t().to_string();
                        actions.push(Action::Replace(Box::new(p), why));
                    }
                    Err(e) => self.errors = e,
                }
            }
            if ui.button(Files::Cancel.t()).clicked() {
                self.open = false;
            }
        });
    }
}
