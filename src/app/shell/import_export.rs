//! Files in and out: the copy-link, export and import buttons, and the import dialog (paste
//! or choose a JSON config, check it, apply it).

use super::platform;
use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::engine::live::WINDOW_S;
use crate::app::formats::export::{self, MAX_IMPORT_BYTES};
use crate::app::i18n::{files::Files, num};
use crate::app::tab::{Action, ExportKind, File, Import, Shared};
use crate::app::widgets::theme;
use crate::sim::Params;
use egui::Ui;

/// The shell's own file of this kind from the parameters and the live run; None for the
/// screenshot, which egui takes at the next frame (see `Dialogs::request_screenshot`).
pub fn export_file(kind: ExportKind, params: &Params, run: &LiveRun) -> Option<File> {
    Some(match kind {
        ExportKind::ConfigJson => File::new(
            "kiteloop-config.json",
            "application/json",
            export::config_json(params),
        ),
        ExportKind::WindowCsv => File::new(
            "kiteloop-window.csv",
            "text/csv",
            export::window_csv(&run.run(0).series),
        ),
        ExportKind::PhaseCsv => File::new(
            "kiteloop-phase.csv",
            "text/csv",
            export::live_phase_csv(
                (run.params().model.as_str(), &run.run(0).avg.curve),
                (
                    run.baseline().params().model.as_str(),
                    &run.run(1).avg.curve,
                ),
            ),
        ),
        ExportKind::Png => return None,
    })
}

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
    /// Copy link, the exports and "Import…" as controls (the top bar puts the exports in
    /// a menu).
    pub fn controls(&self) -> (Control, Vec<Control>, Control) {
        let copy = Control::button(
            "copy-link",
            Files::CopyLink.t().into(),
            Files::CopyLinkTip.t().into(),
            Action::CopyLink,
        );
        let exports = [
            (
                "export-config",
                ExportKind::ConfigJson,
                Files::ExportConfig.t().to_string(),
            ),
            (
                "export-window",
                ExportKind::WindowCsv,
                Files::ExportWindow.fill(&[("s", &num(WINDOW_S, 0))]),
            ),
            (
                "export-phase",
                ExportKind::PhaseCsv,
                Files::ExportPhase.t().into(),
            ),
            ("export-png", ExportKind::Png, Files::ExportPng.t().into()),
        ]
        .map(|(id, k, label)| Control::button(id, label, String::new(), Action::Export(k)))
        .into();
        let import = Control::toggle(
            "import",
            Files::Import.t().into(),
            Files::ImportTip.t().into(),
            self.open,
            Action::Import(Import::Open),
        );
        (copy, exports, import)
    }

    /// The import dialog's own buttons, while it is open: choose a file (in the page),
    /// apply, cancel.
    pub fn dialog_controls(&self) -> Vec<Control> {
        if !self.open {
            return Vec::new();
        }
        let mut out = Vec::new();
        if cfg!(target_arch = "wasm32") {
            out.push(Control::button(
                "import-choose",
                Files::ChooseFile.t().into(),
                Files::ChooseFileTip.fill(&[("mb", &num(MAX_IMPORT_BYTES as f64 / 1e6, 0))]),
                Action::Import(Import::Choose),
            ));
        }
        out.push(Control::button(
            "import-apply",
            Files::Apply.t().into(),
            self.errors.join(" "),
            Action::Import(Import::Apply),
        ));
        out.push(Control::button(
            "import-cancel",
            Files::Cancel.t().into(),
            String::new(),
            Action::Import(Import::Cancel),
        ));
        out
    }

    /// Copy link, the export menu and "Import…".
    pub fn buttons(&mut self, ui: &mut Ui, actions: &mut Vec<Action>) {
        let (copy, exports, import) = self.controls();
        copy.show(ui, actions);
        ui.menu_button(Files::Export.t(), |ui| {
            for c in &exports {
                if c.show(ui, actions).clicked() {
                    ui.close();
                }
            }
        });
        import.show(ui, actions);
    }

    /// Carry out a step of the import: open the dialog with the current parameters, choose
    /// a file, apply the text (the parameters it gives, if valid), or cancel.
    pub fn step(&mut self, ctx: &egui::Context, step: Import, params: &Params) -> Option<Params> {
        match step {
            Import::Open => {
                self.text = export::config_json(params);
                self.errors.clear();
                self.open = true;
            }
            Import::Choose => {
                if let Err(e) = platform::pick_text_file(ctx) {
                    self.errors = vec![e];
                }
            }
            Import::Apply => match export::import_config(&self.text) {
                Ok(p) => {
                    self.open = false;
                    return Some(p);
                }
                Err(e) => self.errors = e,
            },
            Import::Cancel => self.open = false,
        }
        None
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
            for c in self.dialog_controls() {
                c.show(ui, actions);
            }
        });
    }
}
