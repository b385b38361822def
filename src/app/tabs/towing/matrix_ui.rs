//! The force matrix's panel: its buttons (compute, stop, the two files, the wind matrix),
//! progress, the heat map (wind speed upwards, angle off the bow rightwards, a legend in
//! kN, a cell without flight crossed and grey, never a colour of 0) and f_eff·P_eff over
//! the wind matrix chosen. A click on a cell flies that wind live.

use super::matrix_job::{cli_command, MatrixJob, Phase};
use super::{TowingView, KEY};
use crate::app::action::File;
use crate::app::control::Control;
use crate::app::i18n::common::Common;
use crate::app::i18n::num;
use crate::app::i18n::ship::Sh;
use crate::app::tab::{Action, Reply};
use crate::app::widgets::theme;
use crate::sim::matrix::wind::ILLUSTRATIVE_CSV;
use crate::sim::matrix::{MatrixCell, WindMatrix};
use crate::sim::numbers::{nice_step, Round};
use crate::sim::Params;
use egui::{Align2, Color32, FontId, Pos2, Rect, RichText, Sense, Stroke, Ui};
use serde_json::Value;

/// The wind probability matrix of f_eff·P_eff: the illustrative one or a file's.
pub struct WindChoice {
    /// The file's name (None: the illustrative matrix).
    pub file: Option<String>,
    pub matrix: WindMatrix,
    /// Why the last file offered was refused (the matrix above is kept).
    pub refused: Option<String>,
}

impl Default for WindChoice {
    fn default() -> Self {
        Self {
            file: None,
            matrix: WindMatrix::parse_csv(ILLUSTRATIVE_CSV)
                .expect("the shipped file parses (tested)"),
            refused: None,
        }
    }
}

impl WindChoice {
    /// Take a file's text: kept if it parses and fits the page's grid, else refused with
    /// the problem named and the previous matrix kept.
    pub fn offer(&mut self, name: &str, text: &str) {
        let spec = super::matrix_job::matrix_spec(&Params::default());
        match WindMatrix::parse_csv(text).and_then(|w| w.check_grid(&spec).map(|()| w)) {
            Ok(w) => {
                *self = Self {
                    file: Some(name.to_string()),
                    matrix: w,
                    refused: None,
                }
            }
            Err(e) => self.refused = Some(e.to_string()),
        }
    }

    fn name(&self) -> String {
        match &self.file {
            None => Sh::Illustrative.t().to_string(),
            Some(f) => Sh::Uploaded.fill(&[("file", f)]),
        }
    }
}

/// The cell's wind as the live run's parameters: its speed, its angle from astern
/// (`wind.angle_deg` = 180° − the angle off the bow) and the direction that pulled most.
fn fly_cell(c: &MatrixCell) -> Action {
    let w = num(c.wind_speed_m_s, 0);
    let a = num(c.angle_off_bow_deg, 0);
    Action::SetMany(
        vec![
            ("wind.speed_ref_m_s", Value::from(c.wind_speed_m_s)),
            ("wind.angle_deg", Value::from(180.0 - c.angle_off_bow_deg)),
            ("path.direction", Value::from(c.direction.as_str())),
        ],
        Sh::WhyCell.fill(&[("w", &w), ("a", &a)]),
    )
}

/// A cell's value in words.
fn cell_value(c: &MatrixCell) -> String {
    c.force_kn.map_or(Sh::CellNoFlight.t().to_string(), |f| {
        format!("{} kN", num(f, 1))
    })
}

/// The panel's controls: compute, stop, the files, the wind matrix, and one button per
/// cell that flew (the text layer's way to fly a cell).
pub fn matrix_controls(view: &TowingView, p: &Params) -> Vec<Control> {
    let job = view.matrix.as_ref();
    let running = job.is_some_and(|j| j.phase() == Phase::Running);
    let done = job.is_some_and(|j| j.phase() == Phase::Done);
    let spec = super::matrix_job::matrix_spec(p);
    let base = super::matrix_job::matrix_base(p);
    let runs = spec.cells() * spec.runs_per_cell();
    let tip = Sh::MatrixRunTip.fill(&[
        ("runs", &runs),
        ("s", &num(base.sim.duration_s, 0)),
        ("cells", &spec.cells()),
    ]);
    let button = |id: &str, name: Sh, tip: String, press: &'static str| {
        Control::button(
            format!("{KEY}-{id}"),
            name.t().into(),
            tip,
            Action::press(KEY, press),
        )
    };
    let mut out = vec![
        button("matrix", Sh::MatrixRun, tip, "matrix").disabled_if(running),
        button(
            "matrix-cancel",
            Sh::MatrixCancel,
            String::new(),
            "matrix-cancel",
        )
        .disabled_if(!running),
        button(
            "matrix-csv",
            Sh::ExportCsv,
            Sh::ExportCsvTip.t().into(),
            "matrix-csv",
        )
        .disabled_if(!done),
        button(
            "matrix-json",
            Sh::ExportJson,
            Sh::ExportJsonTip.t().into(),
            "matrix-json",
        )
        .disabled_if(!done),
        button(
            "wind-file",
            Sh::WindFile,
            Sh::WindFileTip.t().into(),
            "wind-file",
        ),
        button(
            "wind-illustrative",
            Sh::WindIllustrative,
            Sh::WindIllustrativeTip.t().into(),
            "wind-illustrative",
        )
        .disabled_if(view.wind.file.is_none()),
    ];
    for c in job.map_or(&[][..], |j| j.cells()).iter().filter(|c| c.flew) {
        let (w, a) = (num(c.wind_speed_m_s, 0), num(c.angle_off_bow_deg, 0));
        out.push(Control::button(
            format!("{KEY}-cell-{}", c.index),
            Sh::CellText.fill(&[("w", &w), ("a", &a), ("f", &cell_value(c))]),
            Sh::CellTip.fill(&[
                ("w", &w),
                ("a", &a),
                ("dir", &Common::direction(c.direction).t()),
            ]),
            fly_cell(c),
        ));
    }
    out
}

/// The cells in words for the text layer (None before any).
pub fn matrix_readout(job: &MatrixJob) -> Option<String> {
    let cells = job.cells();
    if cells.is_empty() {
        return None;
    }
    let parts: Vec<String> = cells
        .iter()
        .map(|c| {
            let (w, a) = (num(c.wind_speed_m_s, 0), num(c.angle_off_bow_deg, 0));
            Sh::CellText.fill(&[("w", &w), ("a", &a), ("f", &cell_value(c))])
        })
        .collect();
    Some(parts.join("; "))
}

impl TowingView {
    /// Answer the matrix's presses (None: not the matrix's).
    pub(super) fn matrix_press(&mut self, id: &str, arg: &Value, p: &Params) -> Option<Reply> {
        let save = |name: &'static str, mime: &'static str, text: String| Reply {
            save: Some(File::new(name, mime, text)),
            ..Reply::default()
        };
        match id {
            "matrix" => self.start_matrix(p),
            "matrix-cancel" => {
                if let Some(j) = &mut self.matrix {
                    j.cancel();
                }
            }
            "matrix-csv" => {
                return Some(save(
                    "kiteloop-matrix.csv",
                    "text/csv",
                    self.matrix.as_ref()?.csv(),
                ))
            }
            "matrix-json" => {
                let r = self.matrix.as_ref()?.report(Some(&self.wind.matrix))?;
                return Some(save(
                    "kiteloop-matrix.json",
                    "application/json",
                    r.to_json(),
                ));
            }
            "wind-file" => {
                // The file's text comes back as this press with {name, text}.
                if let (Some(name), Some(text)) = (arg["name"].as_str(), arg["text"].as_str()) {
                    self.wind.offer(name, text);
                    return Some(Reply {
                        flash: self
                            .wind
                            .refused
                            .as_ref()
                            .map(|w| Sh::WindBad.fill(&[("why", w)])),
                        ..Reply::default()
                    });
                }
                return Some(Reply {
                    pick_file: Some(("wind-file", ".csv,text/csv,text/plain")),
                    ..Reply::default()
                });
            }
            "wind-illustrative" => self.wind = Default::default(),
            _ => return None,
        }
        Some(Reply::default())
    }

    /// Start the matrix of `p` (replacing one in progress); a refused one is said.
    pub fn start_matrix(&mut self, p: &Params) {
        match MatrixJob::new(p) {
            Ok(j) => {
                self.matrix = Some(j);
                self.matrix_refused = None;
            }
            Err(e) => self.matrix_refused = Some(e),
        }
    }

    /// The matrix panel.
    pub(super) fn matrix_ui(&mut self, ui: &mut Ui, p: &Params, actions: &mut Vec<Action>, h: f32) {
        ui.strong(Sh::MatrixTitle.t());
        let v = num(p.ship.speed_m_s / crate::sim::ship::KNOT_M_S, 1);
        ui.label(RichText::new(Sh::MatrixIntro.fill(&[("v", &v)])).small());
        let controls = matrix_controls(self, p);
        ui.horizontal_wrapped(|ui| {
            for c in controls.iter().take(6) {
                if !(c.id.ends_with("cancel") && c.disabled()) {
                    c.show(ui, actions);
                }
            }
        });
        if let Some(why) = &self.matrix_refused {
            ui.colored_label(theme::ink(theme::CAUTION), why);
        }
        if let Some(why) = &self.wind.refused {
            ui.colored_label(
                theme::ink(theme::CAUTION),
                Sh::WindBad.fill(&[("why", why)]),
            );
        }
        let Some(job) = &self.matrix else {
            return;
        };
        let (done, all) = job.counts();
        let s = num(job.elapsed_s(), 1);
        ui.horizontal_wrapped(|ui| {
            ui.add(
                egui::ProgressBar::new(job.progress() as f32)
                    .show_percentage()
                    .desired_width(200.0),
            );
            ui.label(match job.phase() {
                Phase::Running => {
                    Sh::MatrixRunning.fill(&[("done", &done), ("all", &all), ("s", &s)])
                }
                Phase::Done => Sh::MatrixDone.fill(&[("all", &all), ("s", &s)]),
                Phase::Cancelled => Sh::MatrixCancelled.fill(&[("done", &done), ("all", &all)]),
            });
        });
        if !job.fits(p) {
            ui.colored_label(theme::ink(theme::CAUTION), Sh::MatrixStale.t());
        }
        ui.label(
            RichText::new(format!(
                "{} · {} · {}",
                Sh::AxisSpeedUp.t(),
                Sh::Legend.t(),
                Sh::NoFlightCell.t()
            ))
            .small(),
        );
        let rect = Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), h));
        heat_map(ui, rect, job, actions);
        if let Some(x) = job.effective(&self.wind.matrix) {
            ui.label(Sh::Effective.fill(&[
                ("name", &self.wind.name()),
                ("f", &num(x.mean_force_kn, 2)),
                ("kw", &num(x.feff_peff_kw, 1)),
                ("t", &num(x.fuel_saved_t_per_year, 1)),
                ("h", &num(x.hours_per_year, 0)),
                ("none", &num(100.0 * x.unflown_probability, 1)),
            ]));
        }
        ui.label(
            RichText::new(Sh::Cli.fill(&[("cmd", &cli_command(&job.params))]))
                .small()
                .weak(),
        );
    }
}

/// The range of the legend, kN: the flown cells' least and most, widened to round ticks.
fn legend_range(cells: &[MatrixCell]) -> (f64, f64, f64) {
    let fs: Vec<f64> = cells.iter().filter_map(|c| c.force_kn).collect();
    let lo = fs.iter().copied().fold(f64::INFINITY, f64::min).min(0.0);
    let hi = fs
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max)
        .max(lo + 1e-3);
    let step = nice_step((hi - lo) / 4.0, Round::Up);
    ((lo / step).floor() * step, (hi / step).ceil() * step, step)
}

/// The heat map in `rect`: rows of wind speed (lowest at the bottom), columns of angle off
/// the bow, ticks on both axes, a legend in kN; a click on a flown cell flies it.
fn heat_map(ui: &mut Ui, rect: Rect, job: &MatrixJob, actions: &mut Vec<Action>) {
    let resp = ui.allocate_rect(rect, Sense::click());
    let painter = ui.painter_at(rect);
    let ink = ui.visuals().text_color();
    let font = FontId::proportional(11.0);
    let (speeds, angles) = (job.spec.speeds.values(), job.spec.angles.values());
    let plot = Rect::from_min_max(
        rect.min + egui::vec2(34.0, 6.0),
        rect.max - egui::vec2(64.0, 34.0),
    );
    let (nx, ny) = (angles.len() as f32, speeds.len() as f32);
    let (cw, ch) = (plot.width() / nx, plot.height() / ny);
    let cell_rect = |i: usize, j: usize| {
        let x = plot.left() + j as f32 * cw;
        let y = plot.bottom() - (i + 1) as f32 * ch;
        Rect::from_min_size(Pos2::new(x, y), egui::vec2(cw, ch)).shrink(0.5)
    };
    let (lo, hi, step) = legend_range(job.cells());
    let t = |f: f64| ((f - lo) / (hi - lo)) as f32;
    for c in job.cells() {
        let (i, j) = (c.index / angles.len(), c.index % angles.len());
        let r = cell_rect(i, j);
        match c.force_kn {
            Some(f) => {
                painter.rect_filled(r, 0.0, theme::ramp(t(f)));
            }
            None => {
                painter.rect_filled(r, 0.0, theme::SWEEP_NO_DATA);
                painter.line_segment(
                    [r.left_top(), r.right_bottom()],
                    Stroke::new(1.0, Color32::BLACK),
                );
                painter.line_segment(
                    [r.right_top(), r.left_bottom()],
                    Stroke::new(1.0, Color32::BLACK),
                );
            }
        }
    }
    painter.rect_stroke(plot, 0.0, Stroke::new(1.0, ink), egui::StrokeKind::Outside);
    for (j, a) in angles.iter().enumerate().filter(|(j, _)| j % 2 == 0) {
        let x = plot.left() + (j as f32 + 0.5) * cw;
        painter.text(
            Pos2::new(x, plot.bottom() + 3.0),
            Align2::CENTER_TOP,
            num(*a, 0),
            font.clone(),
            ink,
        );
    }
    for (i, w) in speeds.iter().enumerate() {
        let y = plot.bottom() - (i as f32 + 0.5) * ch;
        painter.text(
            Pos2::new(plot.left() - 4.0, y),
            Align2::RIGHT_CENTER,
            num(*w, 0),
            font.clone(),
            ink,
        );
    }
    painter.text(
        Pos2::new(plot.center().x, rect.bottom() - 2.0),
        Align2::CENTER_BOTTOM,
        Sh::AxisAngle.t(),
        font.clone(),
        ink,
    );
    // The legend: a bar from `lo` to `hi` kN with its ticks.
    let bar = Rect::from_min_max(
        Pos2::new(plot.right() + 8.0, plot.top()),
        Pos2::new(plot.right() + 20.0, plot.bottom()),
    );
    let n = 32;
    for k in 0..n {
        let y0 = bar.bottom() - bar.height() * k as f32 / n as f32;
        let y1 = bar.bottom() - bar.height() * (k + 1) as f32 / n as f32;
        let r = Rect::from_x_y_ranges(bar.x_range(), y1..=y0);
        painter.rect_filled(r, 0.0, theme::ramp((k as f32 + 0.5) / n as f32));
    }
    let mut v = lo;
    while v <= hi + 1e-9 {
        let y = bar.bottom() - bar.height() * t(v);
        painter.text(
            Pos2::new(bar.right() + 3.0, y),
            Align2::LEFT_CENTER,
            num(v, if step < 1.0 { 1 } else { 0 }),
            font.clone(),
            ink,
        );
        v += step;
    }
    painter.text(
        Pos2::new(bar.left(), plot.bottom() + 3.0),
        Align2::LEFT_TOP,
        "kN",
        font,
        ink,
    );
    let Some(pos) = resp.interact_pointer_pos().filter(|_| resp.clicked()) else {
        if let Some(h) = resp.hover_pos().and_then(|p| cell_at(job, plot, p)) {
            resp.on_hover_text(cell_value(h));
        }
        return;
    };
    if let Some(c) = cell_at(job, plot, pos).filter(|c| c.flew) {
        actions.push(fly_cell(c));
    }
}

/// The cell under `pos`, if it has arrived.
fn cell_at(job: &MatrixJob, plot: Rect, pos: Pos2) -> Option<&MatrixCell> {
    if !plot.contains(pos) {
        return None;
    }
    let (na, ns) = (job.spec.angles.n, job.spec.speeds.n);
    let j = (((pos.x - plot.left()) / plot.width()) * na as f32) as usize;
    let i = (((plot.bottom() - pos.y) / plot.height()) * ns as f32) as usize;
    let index = i.min(ns - 1) * na + j.min(na - 1);
    job.cells().iter().find(|c| c.index == index)
}
