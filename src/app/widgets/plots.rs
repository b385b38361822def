//! Plots (egui_plot): the rolling traction window with its running mean, an optional second
//! signal, and phase-averaged traction curves over the period.

use crate::app::engine::live::{Series, WINDOW_S};
use crate::app::i18n::flight::Fl;
use crate::app::i18n::numbers::tick;
use crate::app::i18n::{kn, num};
use crate::app::widgets::theme::{self, RUNNING_MEAN, SECOND_SIGNAL, THEORY, WIND_ARROW};
use crate::sim::numbers::{nice_step, Round};
use egui::{Color32, Ui};
use egui_plot::{Line, LineStyle, Plot, PlotPoint, PlotPoints};

/// Points drawn per pixel of plot width at most: a denser line looks the same and costs
/// triangles (software WebGL rasterises every one).
const POINTS_PER_PX: f32 = 0.7;

/// At most about `max` points of `pts` for drawing: each run of k consecutive points is
/// replaced by its minimum and maximum (in time order), so peaks and troughs survive. Takes
/// any in-order iterator, so the views can thin a shared ring buffer without mutating it.
pub fn thin<'a, I>(pts: I, max: usize) -> Vec<PlotPoint>
where
    I: IntoIterator<Item = &'a PlotPoint>,
    I::IntoIter: ExactSizeIterator,
{
    let pts = pts.into_iter();
    let len = pts.len();
    let max = max.max(4);
    if len <= max {
        return pts.copied().collect();
    }
    let k = (2 * len).div_ceil(max);
    let mut out = Vec::with_capacity(2 * len / k + 2);
    // The current chunk's first point, lowest and highest (index in the chunk, point).
    let mut chunk: Option<((usize, PlotPoint), (usize, PlotPoint))> = None;
    let flush = |out: &mut Vec<PlotPoint>, c: ((usize, PlotPoint), (usize, PlotPoint))| {
        let (lo, hi) = c;
        let (a, b) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
        out.push(a.1);
        if b.0 != a.0 {
            out.push(b.1);
        }
    };
    for (n, p) in pts.enumerate() {
        let i = n % k;
        match &mut chunk {
            Some((lo, hi)) if i > 0 => {
                if p.y < lo.1.y {
                    *lo = (i, *p);
                }
                if p.y > hi.1.y {
                    *hi = (i, *p);
                }
            }
            _ => {
                if let Some(c) = chunk.take() {
                    flush(&mut out, c);
                }
                chunk = Some(((0, *p), (0, *p)));
            }
        }
    }
    if let Some(c) = chunk {
        flush(&mut out, c);
    }
    out
}

/// The most points worth drawing across `ui`'s available width.
fn max_points(ui: &Ui) -> usize {
    (ui.available_width() * POINTS_PER_PX) as usize
}

/// The optional second live plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SecondPlot {
    Off,
    ApparentWind,
    Roll,
}

impl SecondPlot {
    /// Its name on the choice, in the current language.
    pub fn label(self) -> &'static str {
        match self {
            SecondPlot::Off => Fl::SecondNone.t(),
            SecondPlot::ApparentWind => Fl::SecondWind.t(),
            SecondPlot::Roll => Fl::SecondRoll.t(),
        }
    }
}

/// A live plot; `value` writes a hovered point's value (plot units) with its unit.
fn live_plot<'a>(
    id: &'a str,
    height: f32,
    y_label: &'a str,
    now: f64,
    value: impl Fn(f64) -> String + 'a,
) -> Plot<'a> {
    let lo = now - WINDOW_S;
    let hover = move |p: &egui_plot::HoverPosition| match p {
        egui_plot::HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } => Some(Fl::LiveHover.fill(&[
            ("name", plot_name),
            ("t", &num(position.x, 1)),
            ("value", &value(position.y)),
        ])),
        egui_plot::HoverPosition::Elsewhere { .. } => None,
    };
    Plot::new(id)
        .height(height)
        .x_axis_label(Fl::Time.t())
        .y_axis_label(y_label)
        .x_axis_formatter(tick)
        .label_formatter(hover)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .y_grid_spacer(y_spacer())
        .y_axis_formatter(y_tick)
        .default_x_bounds(lo.max(0.0), lo.max(0.0) + WINDOW_S)
        .y_axis_min_width(36.0)
        // Only the labelled grid levels: the faint sub-grids cost more than they tell.
        .grid_spacing(egui::Rangef::new(24.0, 96.0))
}

/// Y grid with about four labelled lines in view (1-2-5 steps), whatever the range: the
/// default powers-of-ten grid labels a single line for a 1.2–2.7 kN traction.
fn y_spacer() -> impl Fn(egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    egui_plot::uniform_grid_spacer(|input| {
        let span = (input.bounds.1 - input.bounds.0).abs().max(1e-9);
        let large = nice_step(span / 4.0, Round::Up);
        [large / 5.0, large, 2.0 * large]
    })
}

/// A y tick label with just enough decimals for its grid step (exact for 1-2-5 steps), with
/// the language's decimal separator.
pub fn y_tick(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let d = (-mark.step_size.log10()).ceil().clamp(0.0, 6.0) as usize;
    num(mark.value, d)
}

/// A colour key above a plot (instead of a legend that would hide the data).
pub fn key(ui: &mut Ui, items: &[(&str, Color32)]) {
    ui.horizontal_wrapped(|ui| {
        for (name, col) in items {
            ui.label(egui::RichText::new(*name).color(*col).small().strong());
        }
    });
}

/// The y range of a traction axis, kN: from 0 to a little above the largest value (whole
/// half kN, at least 1 kN; 3 kN before there is data), so a ±4 % wiggle looks like one —
/// or None with `zoom`, to fit the axis to the data.
pub fn traction_axis(zoom: bool, values_kn: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    if zoom {
        return None;
    }
    let hi = values_kn
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(f64::NAN, f64::max);
    let top = if hi.is_nan() {
        3.0
    } else {
        ((hi * 1.05) / 0.5).ceil().max(2.0) * 0.5
    };
    Some((0.0, top))
}

/// The "zoom" toggle of a traction axis: off (the default), the axis starts at 0.
pub fn zoom_toggle(ui: &mut Ui, zoom: &mut bool) {
    ui.checkbox(zoom, egui::RichText::new(Fl::Zoom.t()).small())
        .on_hover_text(Fl::ZoomTip.t());
}

/// Rolling window of the traction (kN, in `colour`) and its running mean since the run's
/// start, with `theory` the quasi-steady crosswind law at the same instants (dashed, in
/// [`THEORY`]); the axis from 0 unless `zoom`. Returns the points of the law's line drawn
/// (0 without `theory`), which the status reports.
pub fn traction_plot(
    ui: &mut Ui,
    series: &Series,
    colour: Color32,
    now: f64,
    height: f32,
    zoom: bool,
    theory: bool,
) -> usize {
    let lo = (now - WINDOW_S).max(0.0);
    let n = max_points(ui);
    let traction = thin(series.traction_kn.iter(), n);
    // The running mean is smooth: a few dozen points draw it.
    let mean = thin(series.mean_kn.iter(), 60);
    let law: Vec<PlotPoint> = if theory {
        let all: Vec<PlotPoint> = (series.outputs.iter())
            .map(|o| PlotPoint::new(o.time_s, o.theory_n / 1e3))
            .collect();
        thin(all.iter(), n)
    } else {
        Vec::new()
    };
    let mut keys = vec![
        (Fl::Traction.t(), colour),
        (Fl::RunningMeanKey.t(), theme::ink(RUNNING_MEAN)),
    ];
    if theory {
        keys.push((Fl::TheoryKey.t(), theme::ink(THEORY)));
    }
    key(ui, &keys);
    let axis = traction_axis(zoom, traction.iter().chain(&law).map(|p| p.y));
    let value = |y: f64| kn(y * 1e3);
    live_plot("traction_plot", height, Fl::TractionAxis.t(), now, value).show(ui, |pu| {
        pu.set_plot_bounds_x(lo..=lo + WINDOW_S);
        match axis {
            Some((y0, y1)) => {
                pu.set_plot_bounds_y(y0..=y1);
                pu.set_auto_bounds([false, false]);
            }
            None => pu.set_auto_bounds([false, true]),
        }
        pu.line(
            Line::new(Fl::Traction.t(), PlotPoints::Borrowed(&traction))
                .color(colour)
                .width(1.5),
        );
        pu.line(
            Line::new(Fl::RunningMean.t(), PlotPoints::Borrowed(&mean))
                .color(theme::ink(RUNNING_MEAN))
                .style(LineStyle::dashed_loose())
                .width(1.5),
        );
        if theory {
            pu.line(
                Line::new(Fl::TheoryName.t(), PlotPoints::Borrowed(&law))
                    .color(THEORY)
                    .style(LineStyle::dashed_dense())
                    .width(1.5),
            );
        }
    });
    law.len()
}

/// The second live signal: the wind (the true wind at the kite, which the gusts move, and
/// the apparent wind the kite flies in, with their key) or the roll angle.
pub fn second_plot(ui: &mut Ui, which: SecondPlot, series: &Series, now: f64, height: f32) {
    let lo = (now - WINDOW_S).max(0.0);
    let n = max_points(ui);
    let (id, label, unit, lines) = match which {
        SecondPlot::Off => return,
        SecondPlot::ApparentWind => {
            let lines = vec![
                (
                    Fl::WindAtKiteName.t(),
                    theme::ink(WIND_ARROW),
                    thin(series.wind_at_kite.iter(), n),
                ),
                (
                    Fl::ApparentWindName.t(),
                    theme::ink(SECOND_SIGNAL),
                    thin(series.apparent_wind.iter(), n),
                ),
            ];
            let keys: Vec<_> = lines.iter().map(|(name, c, _)| (*name, *c)).collect();
            key(ui, &keys);
            ("wind_plot", Fl::WindAxis.t(), "m/s", lines)
        }
        SecondPlot::Roll => (
            "roll_plot",
            Fl::RollAxis.t(),
            "deg",
            vec![(
                Fl::RollName.t(),
                theme::ink(SECOND_SIGNAL),
                thin(series.roll_deg.iter(), n),
            )],
        ),
    };
    let value = move |y: f64| format!("{} {unit}", num(y, 1));
    live_plot(id, height, label, now, value).show(ui, |pu| {
        pu.set_plot_bounds_x(lo..=lo + WINDOW_S);
        pu.set_auto_bounds([false, true]);
        for (name, colour, data) in &lines {
            pu.line(
                Line::new(*name, PlotPoints::Borrowed(data))
                    .color(*colour)
                    .width(1.5),
            );
        }
    });
}

/// Points of a phase-averaged curve (N) as (phase %, kN) at the bin centres.
pub fn phase_points(curve: &[f64]) -> Vec<[f64; 2]> {
    let n = curve.len().max(1) as f64;
    curve
        .iter()
        .enumerate()
        .map(|(i, v)| [(i as f64 + 0.5) * 100.0 / n, v / 1e3])
        .collect()
}

/// One phase-averaged curve of a phase plot: its name and colour, the curve (N per bin)
/// and the per-bin spread of the loops about it (N; empty: no band).
pub struct PhaseCurve<'a> {
    pub name: &'a str,
    pub colour: Color32,
    pub curve: &'a [f64],
    pub spread: &'a [f64],
}

/// The ±1σ band of a curve as one convex quad per pair of neighbouring bins (egui fills
/// only convex polygons), in plot units (phase %, kN).
pub fn band_quads(curve: &[f64], spread: &[f64]) -> Vec<[[f64; 2]; 4]> {
    if spread.len() != curve.len() {
        return Vec::new();
    }
    let pts = phase_points(curve);
    (1..pts.len())
        .map(|i| {
            let (a, b) = (pts[i - 1], pts[i]);
            let (sa, sb) = (spread[i - 1] / 1e3, spread[i] / 1e3);
            [
                [a[0], a[1] - sa],
                [b[0], b[1] - sb],
                [b[0], b[1] + sb],
                [a[0], a[1] + sa],
            ]
        })
        .collect()
}

/// What a phase plot marks besides its curves.
#[derive(Clone, Debug, Default)]
pub struct PhaseOpts {
    /// Fit the traction axis to the curves (else it starts at 0).
    pub zoom: bool,
    /// Per curve, the phase of its run's kite now (fraction of the loop): "you are here".
    pub here: Vec<Option<f64>>,
    /// The turns as phase fractions (start, end), shaded; a turn may wrap past 1.
    pub turns: Vec<(f64, f64)>,
    /// The "you are here" marker's colour (the kite's ring on the sphere).
    pub here_colour: Color32,
    /// The y axis's title when the curves are not the traction (None: "traction (kN)").
    pub y_label: Option<&'static str>,
}

/// The x range(s) in % of a phase span (start, end) in fractions, split where it wraps.
pub fn span_ranges(start: f64, end: f64) -> Vec<(f64, f64)> {
    let (a, b) = (start.rem_euclid(1.0) * 100.0, end.rem_euclid(1.0) * 100.0);
    if a <= b {
        vec![(a, b)]
    } else {
        vec![(a, 100.0), (0.0, b)]
    }
}

/// The phase axis: a labelled line every 25 % (0, 25, 50, 75, 100 %), a faint one every 5 %.
fn phase_spacer(_input: egui_plot::GridInput) -> Vec<egui_plot::GridMark> {
    (0..=20)
        .map(|k| egui_plot::GridMark {
            value: 5.0 * k as f64,
            step_size: if k % 5 == 0 { 25.0 } else { 5.0 },
        })
        .collect()
}

fn phase_tick(mark: egui_plot::GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    if mark.step_size >= 25.0 {
        Fl::Percent.fill(&[("v", &num(mark.value, 0))])
    } else {
        String::new()
    }
}

/// The hover text at phase `x` (%): each curve's value there, in kN (three decimals: the
/// down/up difference is a few newtons).
pub fn phase_hover(x: f64, curves: &[PhaseCurve]) -> String {
    let mut s = Fl::OfTheLoop.fill(&[("v", &num(x.clamp(0.0, 100.0), 0))]);
    for c in curves.iter().filter(|c| !c.curve.is_empty()) {
        let n = c.curve.len();
        let i = ((x / 100.0 * n as f64).floor().max(0.0) as usize).min(n - 1);
        let value = format!("{} kN", num(c.curve[i] / 1e3, 3));
        s.push('\n');
        s.push_str(&Fl::ForceValue.fill(&[("name", &c.name), ("value", &value)]));
    }
    s
}

/// Phase-averaged traction curves over the period, each with its ±1σ band across loops;
/// the axis from 0.
pub fn phase_plot(ui: &mut Ui, id: &str, height: f32, curves: &[PhaseCurve]) {
    phase_plot_with(ui, id, height, curves, &PhaseOpts::default());
}

/// [`phase_plot`] with the turns shaded, "you are here" markers and the axis as `opts` say.
pub fn phase_plot_with(
    ui: &mut Ui,
    id: &str,
    height: f32,
    curves: &[PhaseCurve],
    opts: &PhaseOpts,
) {
    let names: Vec<(&str, Color32)> = curves.iter().map(|c| (c.name, c.colour)).collect();
    key(ui, &names);
    let axis = traction_axis(
        opts.zoom,
        curves
            .iter()
            .flat_map(|c| {
                c.curve
                    .iter()
                    .zip(c.spread.iter().chain(std::iter::repeat(&0.0)))
            })
            .map(|(v, s)| (v + s) / 1e3),
    );
    let hover = |p: &egui_plot::HoverPosition| {
        let x = match p {
            egui_plot::HoverPosition::NearDataPoint { position, .. } => position.x,
            egui_plot::HoverPosition::Elsewhere { position } => position.x,
        };
        Some(phase_hover(x, curves))
    };
    Plot::new(id)
        .height(height)
        .x_axis_label(Fl::PhaseAxis.t())
        .y_axis_label(opts.y_label.unwrap_or(Fl::TractionAxis.t()))
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .x_grid_spacer(phase_spacer)
        .x_axis_formatter(phase_tick)
        .y_grid_spacer(y_spacer())
        .y_axis_formatter(y_tick)
        .y_axis_min_width(36.0)
        .label_formatter(hover)
        .grid_spacing(egui::Rangef::new(24.0, 96.0))
        .show(ui, |pu| {
            pu.set_plot_bounds_x(0.0..=100.0);
            match axis {
                Some((y0, y1)) => {
                    pu.set_plot_bounds_y(y0..=y1);
                    pu.set_auto_bounds([false, false]);
                }
                None => pu.set_auto_bounds([false, true]),
            }
            phase_items(pu, curves, opts);
        });
}

/// The items of a phase plot: turn spans, bands, curves and "you are here" markers.
fn phase_items(pu: &mut egui_plot::PlotUi, curves: &[PhaseCurve], opts: &PhaseOpts) {
    let shade = opts.here_colour.gamma_multiply(0.08);
    for &(a, b) in &opts.turns {
        for (x0, x1) in span_ranges(a, b) {
            pu.span(egui_plot::Span::new(Fl::Turn.t(), x0..=x1).fill(shade));
        }
    }
    for c in curves {
        let fill = c.colour.gamma_multiply(0.18);
        for q in band_quads(c.curve, c.spread) {
            pu.polygon(
                egui_plot::Polygon::new("", PlotPoints::from(q.to_vec()))
                    .fill_color(fill)
                    .stroke(egui::Stroke::NONE)
                    .allow_hover(false),
            );
        }
    }
    for c in curves {
        if !c.curve.is_empty() {
            pu.line(
                Line::new(c.name, phase_points(c.curve))
                    .color(c.colour)
                    .width(1.8),
            );
        }
    }
    for (c, here) in curves.iter().zip(&opts.here) {
        let Some(f) = here.filter(|f| f.is_finite()) else {
            continue;
        };
        let x = f.clamp(0.0, 1.0) * 100.0;
        pu.vline(
            egui_plot::VLine::new("", x)
                .color(theme::dimmed(opts.here_colour, 0.7))
                .width(1.2)
                .allow_hover(false),
        );
        if !c.curve.is_empty() {
            let n = c.curve.len();
            let i = ((f * n as f64) as usize).min(n - 1);
            let y = c.curve[i] / 1e3;
            for (r, col) in [(6.0, opts.here_colour), (4.0, c.colour)] {
                pu.points(
                    egui_plot::Points::new("", vec![[x, y]])
                        .radius(r)
                        .color(col)
                        .filled(true)
                        .allow_hover(false),
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn band_quads_span_plus_minus_one_sigma() {
        let q = super::band_quads(&[1000.0, 2000.0, 3000.0], &[100.0, 0.0, 200.0]);
        assert_eq!(q.len(), 2);
        assert_eq!(q[0][0][1], 0.9);
        assert_eq!(q[0][3][1], 1.1);
        assert_eq!(q[1][2][1], 3.2);
        assert!(super::band_quads(&[1.0, 2.0], &[]).is_empty());
    }

    #[test]
    fn thinning_keeps_extremes_and_bounds_the_count() {
        use egui_plot::PlotPoint;
        let pts: Vec<PlotPoint> = (0..600)
            .map(|i| PlotPoint::new(i as f64 * 0.05, (i as f64 * 0.1).sin()))
            .collect();
        let t = super::thin(&pts, 200);
        assert!(t.len() <= 200 && t.len() >= 150, "{}", t.len());
        let max = |v: &[PlotPoint]| v.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        let min = |v: &[PlotPoint]| v.iter().map(|p| p.y).fold(f64::MAX, f64::min);
        assert_eq!(max(&t), max(&pts));
        assert_eq!(min(&t), min(&pts));
        assert!(t.windows(2).all(|w| w[0].x < w[1].x), "time order kept");
        assert_eq!(super::thin(&pts[..10], 200).len(), 10);
    }

    #[test]
    fn traction_axes_start_at_zero_unless_zoomed() {
        use super::traction_axis;
        let (lo, hi) = traction_axis(false, [1.62, 1.70, 1.75]).unwrap();
        assert_eq!(lo, 0.0);
        assert!((1.75..=2.5).contains(&hi), "{hi}");
        assert_eq!(traction_axis(false, []), Some((0.0, 3.0)));
        assert_eq!(traction_axis(false, [f64::NAN, 0.2]), Some((0.0, 1.0)));
        assert_eq!(
            traction_axis(true, [1.62, 1.75]),
            None,
            "zoom fits the data"
        );
    }

    #[test]
    fn wrapping_turns_split_in_two_spans() {
        assert_eq!(super::span_ranges(0.2, 0.3), vec![(20.0, 30.0)]);
        let w = super::span_ranges(0.9, 0.1);
        assert_eq!(w.len(), 2);
        assert!((w[0].0 - 90.0).abs() < 1e-9 && w[0].1 == 100.0 && w[1].0 == 0.0);
        assert!((w[1].1 - 10.0).abs() < 1e-9);
    }

    #[test]
    fn phase_hover_gives_every_curve_in_kn() {
        let c = [
            super::PhaseCurve {
                name: "seed",
                colour: egui::Color32::RED,
                curve: &[1000.0, 2000.0],
                spread: &[],
            },
            super::PhaseCurve {
                name: "HD",
                colour: egui::Color32::BLUE,
                curve: &[],
                spread: &[],
            },
        ];
        assert_eq!(
            super::phase_hover(75.0, &c),
            "75 % of the loop\nseed: 2.000 kN"
        );
        assert_eq!(
            super::phase_hover(120.0, &c),
            "100 % of the loop\nseed: 2.000 kN"
        );
    }

    #[test]
    fn phase_points_at_bin_centres() {
        let p = super::phase_points(&[1000.0, 2000.0]);
        assert_eq!(p, vec![[25.0, 1.0], [75.0, 2.0]]);
    }
}
