//! The Explore tab's plots and table: for one key, mean traction, amplitude and DEL against
//! it (one line per direction and model); for two keys, a heat map of one metric for one
//! direction and model, with its colour scale; and the rows as a table.

use super::explore_view::axis_label;
use super::sphere::ramp;
use super::theme;
use crate::sim::sweep::{best, Metric, SweepRow, SweepSpec};
use crate::sim::{Direction, Model};
use egui::{Color32, RichText, Ui};
use egui_plot::{HoverPosition, Line, LineStyle, MarkerShape, Plot, PlotPoints, Points, Polygon};

/// Height of each plot, points.
const PLOT_H: f32 = 210.0;

/// One line of a plot: a direction flown with a model.
fn series_name(d: &str, m: &str, models: usize) -> String {
    let model = if m == "seed" {
        "seed"
    } else {
        "Houska–Diehl"
    };
    if models > 1 {
        format!("{d}-loops, {model}")
    } else {
        format!("{d}-loops")
    }
}

/// The direction's colour; the Houska–Diehl line dimmed and dashed when both models show.
fn series_style(d: Direction, m: Model) -> (Color32, LineStyle) {
    let c = theme::direction_colour(d);
    match m {
        Model::Seed => (c, LineStyle::Solid),
        Model::HouskaDiehl => (c.gamma_multiply(0.6), LineStyle::dashed_loose()),
    }
}

/// A metric's axis label, short enough for a plot's height (`Metric::label` is longer).
fn short_label(m: Metric) -> &'static str {
    match m {
        Metric::Mean => "mean traction (kN)",
        Metric::Amplitude => "swing (% of mean)",
        Metric::Del => "DEL (kN)",
    }
}

/// Mean traction, amplitude and DEL against the one key: side by side when there is room,
/// under one key of the lines (a legend inside each plot would hide points).
pub fn line_plots(ui: &mut Ui, spec: &SweepSpec, rows: &[&SweepRow], best_row: Option<&SweepRow>) {
    let mut names = Vec::new();
    for &model in &spec.models {
        for &d in &spec.directions {
            let name = series_name(d.as_str(), model.as_str(), spec.models.len());
            let dash = if model == Model::HouskaDiehl {
                " (dashed)"
            } else {
                ""
            };
            names.push((format!("— {name}{dash}"), series_style(d, model).0));
        }
    }
    names.push(("best point (yellow ring)".to_string(), theme::SWEEP_BEST));
    let items: Vec<(&str, Color32)> = names.iter().map(|(n, c)| (n.as_str(), *c)).collect();
    super::plots::key(ui, &items);
    let w = ui.available_width();
    let cols = if w > 900.0 { 3 } else { 1 };
    let pw = (w / cols as f32 - 10.0).max(200.0);
    ui.horizontal_wrapped(|ui| {
        for m in Metric::ALL {
            ui.vertical(|ui| {
                ui.set_width(pw);
                metric_plot(ui, spec, rows, m, best_row);
            });
        }
    });
}

fn metric_plot(
    ui: &mut Ui,
    spec: &SweepSpec,
    rows: &[&SweepRow],
    m: Metric,
    best_row: Option<&SweepRow>,
) {
    let key = &spec.axes[0].key;
    // A margin, so that the best point's ring at an end is not cut.
    let (lo, hi) = (spec.axes[0].lo, spec.axes[0].hi);
    let pad = 0.04 * (hi - lo);
    Plot::new(format!("explore_{m:?}"))
        .height(PLOT_H)
        .x_axis_label(axis_label(key))
        .y_axis_label(short_label(m))
        .include_x(lo - pad)
        .include_x(hi + pad)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .show(ui, |pu| {
            for &model in &spec.models {
                for &d in &spec.directions {
                    let pts: Vec<[f64; 2]> = rows
                        .iter()
                        .filter(|r| {
                            r.usable() && r.direction == d.as_str() && r.model == model.as_str()
                        })
                        .map(|r| [r.values[key], m.plotted(r)])
                        .collect();
                    let name = series_name(d.as_str(), model.as_str(), spec.models.len());
                    let (c, style) = series_style(d, model);
                    pu.line(
                        Line::new(name.clone(), PlotPoints::from(pts.clone()))
                            .color(c)
                            .style(style)
                            .width(1.8),
                    );
                    pu.points(
                        Points::new(name, PlotPoints::from(pts))
                            .color(c)
                            .radius(3.0),
                    );
                }
            }
            if let Some(b) = best_row {
                let at = [b.values[key], m.plotted(b)];
                pu.points(
                    Points::new("best point", PlotPoints::from(vec![at]))
                        .shape(MarkerShape::Circle)
                        .filled(false)
                        .radius(7.0)
                        .color(theme::SWEEP_BEST),
                );
            }
        });
}

/// What the heat map shows: one direction flown with one model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HeatChoice {
    pub direction: Direction,
    pub model: Model,
}

impl Default for HeatChoice {
    fn default() -> Self {
        Self {
            direction: Direction::Down,
            model: Model::Seed,
        }
    }
}

impl HeatChoice {
    /// The first direction and model of `spec`.
    pub fn for_spec(spec: &SweepSpec) -> Self {
        Self {
            direction: spec.directions.first().copied().unwrap_or(Direction::Down),
            model: spec.models.first().copied().unwrap_or(Model::Seed),
        }
    }
}

/// The two-key heat map of `metric` for the chosen direction and model, with its scale.
pub fn heat_map(
    ui: &mut Ui,
    spec: &SweepSpec,
    rows: &[&SweepRow],
    metric: Metric,
    choice: &mut HeatChoice,
) {
    ui.horizontal_wrapped(|ui| {
        ui.label("heat map of");
        for &d in &spec.directions {
            ui.selectable_value(&mut choice.direction, d, format!("{}-loops", d.as_str()))
                .on_hover_text("Show the runs flown in this direction");
        }
        if spec.models.len() > 1 {
            for &m in &spec.models {
                ui.selectable_value(&mut choice.model, m, theme::model_name(m))
                    .on_hover_text("Show the runs flown with this model");
            }
        }
    });
    let (kx, ky) = (&spec.axes[0].key, &spec.axes[1].key);
    let cells: Vec<&SweepRow> = rows
        .iter()
        .copied()
        .filter(|r| r.direction == choice.direction.as_str() && r.model == choice.model.as_str())
        .collect();
    let usable: Vec<f64> = cells
        .iter()
        .filter(|r| r.usable())
        .map(|r| metric.plotted(r))
        .collect();
    let (vmin, vmax) = usable
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let span = if vmax > vmin { vmax - vmin } else { 1.0 };
    let step = |a: &crate::sim::sweep::Axis| (a.hi - a.lo) / (a.n - 1) as f64;
    let (dx, dy) = (step(&spec.axes[0]), step(&spec.axes[1]));
    let best_here = best(cells.iter().copied(), metric).cloned();
    let unit = if metric == Metric::Amplitude {
        "%"
    } else {
        "kN"
    };
    let hover_cells = cells.clone();
    let (hx, hy) = (kx.clone(), ky.clone());
    let plot_w = (ui.available_width() - 110.0).max(180.0);
    ui.horizontal(|ui| {
        Plot::new("explore_heat")
            .width(plot_w)
            .height(PLOT_H * 1.4)
            .x_axis_label(axis_label(kx))
            .y_axis_label(axis_label(ky))
            .include_x(spec.axes[0].lo - dx / 2.0)
            .include_x(spec.axes[0].hi + dx / 2.0)
            .include_y(spec.axes[1].lo - dy / 2.0)
            .include_y(spec.axes[1].hi + dy / 2.0)
            .show_grid(false)
            .set_margin_fraction(egui::Vec2::ZERO)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .label_formatter(move |pos| {
                let (HoverPosition::NearDataPoint { position: p, .. }
                | HoverPosition::Elsewhere { position: p }) = *pos;
                let r = hover_cells.iter().find(|r| {
                    (r.values[&hx] - p.x).abs() <= dx / 2.0
                        && (r.values[&hy] - p.y).abs() <= dy / 2.0
                })?;
                Some(cell_text(r, &hx, &hy))
            })
            .show(ui, |pu| {
                for r in &cells {
                    let (x, y) = (r.values[kx], r.values[ky]);
                    let fill = if r.usable() {
                        ramp(((metric.plotted(r) - vmin) / span) as f32)
                    } else {
                        theme::SWEEP_NO_DATA
                    };
                    let q = vec![
                        [x - dx / 2.0, y - dy / 2.0],
                        [x + dx / 2.0, y - dy / 2.0],
                        [x + dx / 2.0, y + dy / 2.0],
                        [x - dx / 2.0, y + dy / 2.0],
                    ];
                    pu.polygon(
                        Polygon::new("", PlotPoints::from(q))
                            .fill_color(fill)
                            .stroke(egui::Stroke::NONE)
                            .allow_hover(false),
                    );
                }
                if let Some(b) = &best_here {
                    // A light ring in a dark one: visible on every colour of the scale.
                    let at = [b.values[kx], b.values[ky]];
                    let rings = [
                        (11.0, theme::SWEEP_BEST_HALO),
                        (10.0, theme::SWEEP_BEST_ON_MAP),
                        (9.0, theme::SWEEP_BEST_HALO),
                    ];
                    for (r, c) in rings {
                        pu.points(
                            Points::new("best point", PlotPoints::from(vec![at]))
                                .shape(MarkerShape::Circle)
                                .filled(false)
                                .radius(r)
                                .color(c),
                        );
                    }
                }
            });
        colour_scale(ui, vmin, vmax, unit);
    });
    ui.label(RichText::new(format!(
        "Colour: {}; grey cells crashed, did not run or flew no whole loop; the ring marks the best cell. Hover a cell for its numbers.",
        metric.label()
    )).small());
}

/// A cell's numbers, for the heat map's hover text.
fn cell_text(r: &SweepRow, kx: &str, ky: &str) -> String {
    let head = format!(
        "{} = {}\n{} = {}",
        axis_label(kx),
        r.values[kx],
        axis_label(ky),
        r.values[ky]
    );
    if r.usable() {
        format!(
            "{head}\nmean traction {:.3} kN\nswing {:.1} % of mean\nDEL {:.3} kN",
            r.mean_traction_n / 1e3,
            r.amplitude_pct,
            r.del_n / 1e3
        )
    } else {
        format!(
            "{head}\n{}",
            r.crash_reason.as_deref().unwrap_or("no loop flown")
        )
    }
}

/// The colour scale beside the heat map: low at the bottom, high at the top, with its unit.
fn colour_scale(ui: &mut Ui, lo: f64, hi: f64, unit: &str) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(100.0, PLOT_H * 1.4), egui::Sense::hover());
    let p = ui.painter_at(rect);
    let bar = egui::Rect::from_min_max(
        rect.left_top() + egui::vec2(4.0, 14.0),
        egui::pos2(rect.left() + 22.0, rect.bottom() - 14.0),
    );
    let n = 32;
    for i in 0..n {
        let t = i as f32 / (n - 1) as f32;
        let y0 = bar.bottom() - bar.height() * (i + 1) as f32 / n as f32;
        let r = egui::Rect::from_min_max(
            egui::pos2(bar.left(), y0),
            egui::pos2(bar.right(), y0 + bar.height() / n as f32 + 0.5),
        );
        p.rect_filled(r, 0.0, ramp(t));
    }
    let text = ui.visuals().text_color();
    let font = egui::FontId::proportional(12.0);
    if lo.is_finite() && hi.is_finite() {
        for (t, v) in [(0.0, lo), (0.5, 0.5 * (lo + hi)), (1.0, hi)] {
            let y = bar.bottom() - bar.height() * t;
            p.text(
                egui::pos2(bar.right() + 4.0, y),
                egui::Align2::LEFT_CENTER,
                format!("{v:.3}"),
                font.clone(),
                text,
            );
        }
    }
    p.text(
        egui::pos2(bar.left(), rect.top()),
        egui::Align2::LEFT_TOP,
        unit,
        font,
        text,
    );
}

/// The rows as a table (only the visible ones are laid out).
pub fn rows_table(ui: &mut Ui, keys: &[String], rows: &[&SweepRow]) {
    let row_h = ui.text_style_height(&egui::TextStyle::Body) + 4.0;
    egui::ScrollArea::both()
        .id_salt("explore_rows")
        .max_height(300.0)
        .show_rows(ui, row_h, rows.len(), |ui, range| {
            egui::Grid::new("explore_rows_grid")
                .striped(true)
                .spacing([14.0, 3.0])
                .show(ui, |ui| {
                    for k in keys {
                        ui.strong(axis_label(k));
                    }
                    for h in [
                        "direction",
                        "model",
                        "mean (kN)",
                        "swing (% of mean)",
                        "DEL (kN)",
                        "loops",
                        "crashed",
                    ] {
                        ui.strong(h);
                    }
                    ui.end_row();
                    for r in &rows[range] {
                        for k in keys {
                            ui.label(format!("{}", r.values[k]));
                        }
                        ui.label(&r.direction);
                        ui.label(&r.model);
                        if r.usable() {
                            ui.label(format!("{:.3}", r.mean_traction_n / 1e3));
                            ui.label(format!("{:.1}", r.amplitude_pct));
                            ui.label(format!("{:.3}", r.del_n / 1e3));
                        } else {
                            for _ in 0..3 {
                                ui.label("–");
                            }
                        }
                        ui.label(format!("{}", r.loops));
                        match &r.crash_reason {
                            Some(why) if r.crashed => {
                                let short: String = why.chars().take(40).collect();
                                let cut = if short.len() < why.len() { "…" } else { "" };
                                ui.colored_label(theme::BAD, format!("{short}{cut}"))
                                    .on_hover_text(why)
                            }
                            _ if r.loops == 0 => ui.label("no; no whole loop").on_hover_text(
                                "No loop was completed after the discarded start: fly longer",
                            ),
                            _ => ui.label("no"),
                        };
                        ui.end_row();
                    }
                });
        });
}
