//! The Explore tab's plots and table: for one key, mean traction, amplitude and DEL against
//! it (one line per direction and model); for two keys, a heat map of one metric for one
//! direction and model, with its colour scale; and the rows as a table.

use crate::app::i18n::common::Common;
use crate::app::i18n::explore::Ex;
use crate::app::i18n::num;
use crate::app::i18n::numbers::value;
use crate::app::tabs::explore::axis_label;
use crate::app::tabs::explore::seeds::{band_quads, over_seeds};
use crate::app::widgets::plots::{traction_axis, y_tick, zoom_toggle};
use crate::app::widgets::sphere::ramp;
use crate::app::widgets::theme;
use crate::sim::numbers::{nice_step, Round};
use crate::sim::sweep::{best, Metric, SweepRow, SweepSpec};
use crate::sim::{Direction, Model};
use egui::{Color32, RichText, Ui};
use egui_plot::{HoverPosition, Line, LineStyle, MarkerShape, Plot, PlotPoints, Points, Polygon};

/// Height of each plot, points.
const PLOT_H: f32 = 210.0;
/// Least spacing of labelled x ticks, points (egui_plot hides x labels under 60).
const X_LABEL_PX: f64 = 72.0;
/// Least spacing of labelled y ticks, points (egui_plot hides y labels under 20).
const Y_LABEL_PX: f64 = 36.0;

/// One line of a plot: a direction flown with a model.
fn series_name(d: Direction, m: Model, models: usize) -> String {
    let dir = direction(d).t();
    if models > 1 {
        Ex::Series.fill(&[("dir", &dir), ("model", &Common::model(m))])
    } else {
        dir.to_string()
    }
}

/// A direction's name ("down-loops").
fn direction(d: Direction) -> Common {
    Common::direction(d)
}

/// The direction's colour; the Houska–Diehl line dimmed and dashed when both models show.
fn series_style(d: Direction, m: Model) -> (Color32, LineStyle) {
    let c = theme::direction_colour(d);
    match m {
        Model::Seed => (c, LineStyle::Solid),
        Model::HouskaDiehl => (theme::dimmed(c, 0.6), LineStyle::dashed_loose()),
    }
}

/// A grid spacer whose labelled lines (1-2-5 steps) lie at least `label_px` apart on an
/// axis `length_px` long: egui_plot hides tick labels closer than 60 points on x, so the
/// default powers of ten left a phone-width plot without any.
fn spacer(
    length_px: f32,
    label_px: f64,
) -> impl Fn(egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    egui_plot::uniform_grid_spacer(move |input| {
        let span = (input.bounds.1 - input.bounds.0).abs().max(1e-9);
        let large = nice_step(
            (span * label_px / f64::from(length_px.max(1.0))).max(span / 6.0),
            Round::Up,
        );
        [large / 5.0, large, 2.0 * large]
    })
}

/// The y range of a metric's plot: from 0 (so that a 2 % difference looks like one) to a
/// little above the largest value, or None with `zoom` (fit to the data), as the Flight tab's
/// traction plots do.
fn y_range(zoom: bool, m: Metric, values: &[f64]) -> Option<(f64, f64)> {
    if m != Metric::Amplitude {
        return traction_axis(zoom, values.iter().copied());
    }
    if zoom {
        return None;
    }
    let hi = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let step = nice_step((hi / 4.0).max(1.0), Round::Up);
    Some((0.0, ((hi * 1.05) / step).ceil().max(1.0) * step))
}

/// Mean traction, swing and DEL against the one key: side by side when there is room,
/// under one key of the lines (a legend inside each plot would hide points); the y axes
/// from 0 unless `zoom`.
pub fn line_plots(
    ui: &mut Ui,
    spec: &SweepSpec,
    rows: &[&SweepRow],
    best_row: Option<&SweepRow>,
    zoom: &mut bool,
) {
    let mut names = Vec::new();
    for &model in &spec.models {
        for &d in &spec.directions {
            let mut name = series_name(d, model, spec.models.len());
            if model == Model::HouskaDiehl {
                name = Ex::Dashed.fill(&[("name", &name)]);
            }
            names.push((format!("— {name}"), series_style(d, model).0));
        }
    }
    names.push((Ex::BestRing.t().to_string(), theme::mark(theme::SWEEP_BEST)));
    let patterns = seed_count(rows);
    if patterns > 1 {
        let band = Ex::BandKey.fill(&[("n", &patterns)]);
        names.push((band, ui.visuals().text_color()));
    }
    let items: Vec<(&str, Color32)> = names.iter().map(|(n, c)| (n.as_str(), *c)).collect();
    ui.horizontal_wrapped(|ui| {
        crate::app::widgets::plots::key(ui, &items);
        zoom_toggle(ui, zoom);
    });
    let w = ui.available_width();
    let cols = if w > 900.0 { 3 } else { 1 };
    let pw = (w / cols as f32 - 10.0).max(200.0);
    let zoom = *zoom;
    let one = |ui: &mut Ui, m: Metric| {
        ui.vertical(|ui| {
            ui.set_width(pw);
            metric_plot(ui, spec, rows, m, best_row, (pw, zoom));
        });
    };
    // One above the other on a narrow screen (a wrapped row cannot know a plot's width
    // before drawing it, and put all three side by side, two off the screen).
    if cols == 1 {
        for m in Metric::ALL {
            one(ui, m);
        }
    } else {
        ui.horizontal(|ui| {
            for m in Metric::ALL {
                one(ui, m);
            }
        });
    }
}

/// How many gust patterns (`wind.seed` values) the rows fly (0 without a seed sweep).
fn seed_count(rows: &[&SweepRow]) -> usize {
    let mut seen: Vec<u64> = rows
        .iter()
        .filter_map(|r| r.values.get(crate::sim::sweep_seeds::SEED_KEY))
        .map(|s| s.to_bits())
        .collect();
    seen.sort_unstable();
    seen.dedup();
    seen.len()
}

fn metric_plot(
    ui: &mut Ui,
    spec: &SweepSpec,
    rows: &[&SweepRow],
    m: Metric,
    best_row: Option<&SweepRow>,
    (width_px, zoom): (f32, bool),
) {
    let key = &spec.axes[0].key;
    // A margin, so that the best point's ring at an end is not cut.
    let (lo, hi) = (spec.axes[0].lo, spec.axes[0].hi);
    let pad = 0.04 * (hi - lo);
    let values: Vec<f64> = rows
        .iter()
        .filter(|r| r.usable())
        .map(|r| m.plotted(r))
        .collect();
    let y = y_range(zoom, m, &values);
    Plot::new(format!("explore_{m:?}"))
        .height(PLOT_H)
        .x_axis_label(axis_label(key))
        .y_axis_label(Ex::metric_short(m).t())
        .x_axis_formatter(y_tick)
        .y_axis_formatter(y_tick)
        .x_grid_spacer(spacer(width_px - 50.0, X_LABEL_PX))
        .y_grid_spacer(spacer(PLOT_H - 40.0, Y_LABEL_PX))
        .grid_spacing(egui::Rangef::new(24.0, 96.0))
        .y_axis_min_width(36.0)
        .include_x(lo - pad)
        .include_x(hi + pad)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .show(ui, |pu| {
            pu.set_plot_bounds_x(lo - pad..=hi + pad);
            match y {
                Some((y0, y1)) => {
                    pu.set_plot_bounds_y(y0..=y1);
                    pu.set_auto_bounds([false, false]);
                }
                None => pu.set_auto_bounds([false, true]),
            }
            for &model in &spec.models {
                for &d in &spec.directions {
                    // Over gust patterns: the mean per value and its ±1 s.d. band.
                    let line = over_seeds(rows, key, (d, model), m);
                    let pts: Vec<[f64; 2]> = line.iter().map(|p| [p.x, p.spread.mean]).collect();
                    let name = series_name(d, model, spec.models.len());
                    let (c, style) = series_style(d, model);
                    if line.iter().any(|p| p.seeds > 1) {
                        for q in band_quads(&line) {
                            pu.polygon(
                                Polygon::new("", PlotPoints::from(q))
                                    .fill_color(c.gamma_multiply(0.22))
                                    .stroke(egui::Stroke::NONE)
                                    .allow_hover(false),
                            );
                        }
                    }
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
                    Points::new(Ex::BestPoint.t(), PlotPoints::from(vec![at]))
                        .shape(MarkerShape::Circle)
                        .filled(false)
                        .radius(7.0)
                        .color(theme::mark(theme::SWEEP_BEST)),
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
        ui.label(Ex::HeatOf.t());
        for &d in &spec.directions {
            ui.selectable_value(&mut choice.direction, d, direction(d).t())
                .on_hover_text(Ex::HeatDirTip.t());
        }
        if spec.models.len() > 1 {
            for &m in &spec.models {
                ui.selectable_value(&mut choice.model, m, Common::model(m).t())
                    .on_hover_text(Ex::HeatModelTip.t());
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
            .x_axis_formatter(y_tick)
            .y_axis_formatter(y_tick)
            // Labelled ticks far enough apart to show on a phone, and a y axis wide enough
            // that its title stays clear of the tick numbers.
            .x_grid_spacer(spacer(plot_w - 60.0, X_LABEL_PX))
            .y_grid_spacer(spacer(PLOT_H * 1.4 - 40.0, Y_LABEL_PX))
            .y_axis_min_width(44.0)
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
                            Points::new(Ex::BestPoint.t(), PlotPoints::from(vec![at]))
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
    let caption = Ex::HeatCaption.fill(&[("metric", &Ex::metric(metric))]);
    ui.label(RichText::new(caption).small());
}

/// A cell's numbers, for the heat map's hover text.
fn cell_text(r: &SweepRow, kx: &str, ky: &str) -> String {
    let head = format!(
        "{} = {}\n{} = {}",
        axis_label(kx),
        value(r.values[kx]),
        axis_label(ky),
        value(r.values[ky])
    );
    let body = if r.usable() {
        Ex::CellNumbers.fill(&[
            ("mean", &num(r.mean_traction_n / 1e3, 3)),
            ("swing", &num(r.amplitude_pct, 1)),
            ("del", &num(r.del_n / 1e3, 3)),
        ])
    } else {
        crash_why(r).unwrap_or_else(|| Ex::NoLoopFlown.t().to_string())
    };
    format!("{head}\n{body}")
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
                num(v, 3),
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
                    table_header(ui, keys);
                    for r in &rows[range] {
                        table_row(ui, keys, r);
                    }
                });
        });
}

/// The table's column titles.
fn table_header(ui: &mut Ui, keys: &[String]) {
    for k in keys {
        ui.strong(axis_label(k));
    }
    for h in [
        Ex::ColDirection,
        Ex::ColModel,
        Ex::ColMean,
        Ex::ShortAmplitude,
        Ex::ShortDel,
        Ex::ColLoops,
        Ex::ColCrashed,
    ] {
        ui.strong(h.t());
    }
    ui.end_row();
}

/// One row of the table (the core's crash reason as it wrote it).
fn table_row(ui: &mut Ui, keys: &[String], r: &SweepRow) {
    for k in keys {
        ui.label(value(r.values[k]));
    }
    ui.label(Ex::cell_direction(&r.direction).t());
    ui.label(Ex::cell_model(&r.model).t());
    if r.usable() {
        ui.label(num(r.mean_traction_n / 1e3, 3));
        ui.label(num(r.amplitude_pct, 1));
        ui.label(num(r.del_n / 1e3, 3));
    } else {
        for _ in 0..3 {
            ui.label("–");
        }
    }
    ui.label(format!("{}", r.loops));
    match &crash_why(r) {
        Some(why) if r.crashed => {
            let short: String = why.chars().take(40).collect();
            let cut = if short.len() < why.len() { "…" } else { "" };
            ui.colored_label(theme::ink(theme::BAD), format!("{short}{cut}"))
                .on_hover_text(why)
        }
        _ if r.loops == 0 => ui
            .label(Ex::NoWholeLoop.t())
            .on_hover_text(Ex::NoWholeLoopTip.t()),
        _ => ui.label(Ex::No.t()),
    };
    ui.end_row();
}

/// Why a row crashed, in the current language (a point that did not run keeps the core's
/// message).
fn crash_why(r: &SweepRow) -> Option<String> {
    r.crash
        .as_ref()
        .map(crate::app::i18n::crash::crash_line)
        .or_else(|| r.crash_reason.clone())
}
