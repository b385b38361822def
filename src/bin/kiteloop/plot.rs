//! SVG figures of sweeps (plotters): for one key, mean traction, swing and DEL against it,
//! one line per direction and model; for two keys, a heat map of one metric per direction
//! and model. Axes carry the key and its unit; the best point is ringed.

use kiteloop::sim::palette;
use kiteloop::sim::sweep::{best, Metric, SweepReport, SweepRow};
use kiteloop::sim::{Direction, Model};
use plotters::prelude::*;
use std::path::Path;

type Res = Result<(), Box<dyn std::error::Error>>;

/// What a panel or heat map shows: one of the core's metrics or the mean forward pull on
/// the ship (`--metric forward`; higher is better).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shown {
    Core(Metric),
    Forward,
}

impl Shown {
    /// Every panel of a one-key plot.
    const ALL: [Shown; 4] = [
        Shown::Core(Metric::Mean),
        Shown::Core(Metric::Amplitude),
        Shown::Core(Metric::Del),
        Shown::Forward,
    ];
    fn label(self) -> &'static str {
        match self {
            Shown::Core(m) => m.label(),
            Shown::Forward => "mean forward pull on the ship (kN)",
        }
    }
    fn plotted(self, row: &SweepRow) -> f64 {
        match self {
            Shown::Core(m) => m.plotted(row),
            Shown::Forward => row.forward_mean_n / 1e3,
        }
    }
}

/// The best usable row of `rows` by `shown` (ties: the first).
pub fn best_shown<'a>(
    rows: impl IntoIterator<Item = &'a SweepRow>,
    shown: Shown,
) -> Option<&'a SweepRow> {
    match shown {
        Shown::Core(m) => best(rows, m),
        Shown::Forward => {
            rows.into_iter()
                .filter(|r| r.usable())
                .fold(None, |b: Option<&SweepRow>, r| match b {
                    Some(b) if r.forward_mean_n <= b.forward_mean_n => Some(b),
                    _ => Some(r),
                })
        }
    }
}

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// A direction's colour; with two models the Houska–Diehl line is drawn dashed instead.
fn colour(direction: &str, model: &str, one_direction: bool) -> RGBColor {
    if one_direction {
        return rgb(if model == Model::Seed.as_str() {
            palette::MODEL_SEED
        } else {
            palette::MODEL_HD
        });
    }
    rgb(if direction == Direction::Down.as_str() {
        palette::DIRECTION_DOWN
    } else {
        palette::DIRECTION_UP
    })
}

/// "path.width_deg (deg)".
fn axis_label(key: &str, unit: &str) -> String {
    if unit.is_empty() {
        key.to_string()
    } else {
        format!("{key} ({unit})")
    }
}

/// The rows of one direction and model, in row order.
fn group(r: &SweepReport, d: Direction, m: Model) -> Vec<&SweepRow> {
    r.rows
        .iter()
        .filter(|x| x.direction == d.as_str() && x.model == m.as_str())
        .collect()
}

/// Draw `r` into `file`: lines for one key, a heat map of `metric` for two.
pub fn sweep_svg(file: &Path, r: &SweepReport, metric: Shown) -> Res {
    if r.spec.axes.len() == 1 {
        lines(file, r)
    } else {
        heat_maps(file, r, metric)
    }
}

fn lines(file: &Path, r: &SweepReport) -> Res {
    let axis = &r.spec.axes[0];
    let root = SVGBackend::new(file, (900, 1300)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((Shown::ALL.len(), 1));
    let one_direction = r.spec.directions.len() == 1;
    for (panel, metric) in panels.iter().zip(Shown::ALL) {
        let ys: Vec<f64> = r
            .rows
            .iter()
            .filter(|x| x.usable())
            .map(|x| metric.plotted(x))
            .collect();
        let (lo, hi) = ys
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &y| (a.min(y), b.max(y)));
        let (lo, hi) = if ys.is_empty() { (0.0, 1.0) } else { (lo, hi) };
        let pad = ((hi - lo) * 0.08).max(hi.abs() * 1e-3).max(1e-9);
        // Headroom above the data for the legend.
        let top = hi + pad + (hi - lo) * 0.35;
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .caption(metric.label(), ("sans-serif", 20))
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(axis.lo..axis.hi, (lo - pad)..top)?;
        chart
            .configure_mesh()
            .x_desc(axis_label(&axis.key, axis.unit()))
            .y_desc(metric.label())
            .axis_desc_style(("sans-serif", 15))
            .label_style(("sans-serif", 13))
            .draw()?;
        for &m in &r.spec.models {
            for &d in &r.spec.directions {
                let rows = group(r, d, m);
                let c = colour(d.as_str(), m.as_str(), one_direction);
                let pts: Vec<(f64, f64)> = rows
                    .iter()
                    .filter(|x| x.usable())
                    .map(|x| (x.values[&axis.key], metric.plotted(x)))
                    .collect();
                let name = format!("{}-loops, {}", d.as_str(), m.as_str());
                let style = c.stroke_width(2);
                if m == Model::HouskaDiehl && !one_direction {
                    chart
                        .draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))?
                        .label(name)
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
                } else {
                    chart
                        .draw_series(LineSeries::new(pts.clone(), style))?
                        .label(name)
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
                }
                chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
                // Crashed points: a cross on the axis floor.
                chart.draw_series(rows.iter().filter(|x| !x.usable()).map(|x| {
                    Cross::new(
                        (x.values[&axis.key], lo - pad * 0.5),
                        5,
                        BLACK.stroke_width(2),
                    )
                }))?;
                if let Some(b) = best_shown(rows.iter().copied(), metric) {
                    let p = (b.values[&axis.key], metric.plotted(b));
                    chart.draw_series(std::iter::once(Circle::new(p, 8, c.stroke_width(2))))?;
                }
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
    }
    root.present()?;
    Ok(())
}

/// A blue → yellow scale (viridis-like) for t in [0, 1].
fn scale(t: f64) -> RGBColor {
    let stops = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = t.clamp(0.0, 1.0) * (stops.len() - 1) as f64;
    let i = (t.floor() as usize).min(stops.len() - 2);
    let f = t - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn heat_maps(file: &Path, r: &SweepReport, metric: Shown) -> Res {
    let (ax, ay) = (&r.spec.axes[0], &r.spec.axes[1]);
    let groups: Vec<(Direction, Model)> = r
        .spec
        .models
        .iter()
        .flat_map(|&m| r.spec.directions.iter().map(move |&d| (d, m)))
        .collect();
    let w = 520 * groups.len() as u32;
    let root = SVGBackend::new(file, (w + 110, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (maps, bar) = root.split_horizontally(w);
    let usable: Vec<f64> = r
        .rows
        .iter()
        .filter(|x| x.usable())
        .map(|x| metric.plotted(x))
        .collect();
    let lo = usable.iter().cloned().fold(f64::MAX, f64::min);
    let hi = usable.iter().cloned().fold(f64::MIN, f64::max);
    let (lo, hi) = if usable.is_empty() {
        (0.0, 1.0)
    } else if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, hi + 0.5)
    };
    let (xs, ys) = (ax.values(), ay.values());
    let half = |v: &[f64], i: usize| {
        let step = if v.len() > 1 { v[1] - v[0] } else { 1.0 };
        (v[i] - step / 2.0, v[i] + step / 2.0)
    };
    let (x0, x1) = (half(&xs, 0).0, half(&xs, xs.len() - 1).1);
    let (y0, y1) = (half(&ys, 0).0, half(&ys, ys.len() - 1).1);
    for (area, &(d, m)) in maps.split_evenly((1, groups.len())).iter().zip(&groups) {
        let mut chart = ChartBuilder::on(area)
            .margin(14)
            .caption(
                format!(
                    "{}-loops, {} (× crashed or no loop; ○ best)",
                    d.as_str(),
                    m.as_str()
                ),
                ("sans-serif", 16),
            )
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(axis_label(&ax.key, ax.unit()))
            .y_desc(axis_label(&ay.key, ay.unit()))
            .axis_desc_style(("sans-serif", 15))
            .label_style(("sans-serif", 13))
            .draw()?;
        let rows = group(r, d, m);
        for row in &rows {
            let (vx, vy) = (row.values[&ax.key], row.values[&ay.key]);
            let i = xs.iter().position(|&x| x == vx).unwrap_or(0);
            let j = ys.iter().position(|&y| y == vy).unwrap_or(0);
            let ((a, b), (c, e)) = (half(&xs, i), half(&ys, j));
            let fill = if row.usable() {
                scale((metric.plotted(row) - lo) / (hi - lo)).filled()
            } else {
                RGBColor(200, 200, 200).filled()
            };
            chart.draw_series(std::iter::once(Rectangle::new([(a, c), (b, e)], fill)))?;
            if !row.usable() {
                chart.draw_series(std::iter::once(Cross::new(
                    (vx, vy),
                    6,
                    BLACK.stroke_width(2),
                )))?;
            }
        }
        if let Some(b) = best_shown(rows.iter().copied(), metric) {
            let p = (b.values[&ax.key], b.values[&ay.key]);
            chart.draw_series(std::iter::once(Circle::new(p, 10, WHITE.stroke_width(3))))?;
            chart.draw_series(std::iter::once(Circle::new(p, 10, BLACK.stroke_width(1))))?;
        }
    }
    // The colour bar, with the metric's unit.
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(40)
        .margin_bottom(50)
        .margin_right(10)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(metric.label())
        .axis_desc_style(("sans-serif", 15))
        .label_style(("sans-serif", 13))
        .draw()?;
    let n = 100;
    cb.draw_series((0..n).map(|k| {
        let (a, b) = (
            lo + (hi - lo) * k as f64 / n as f64,
            lo + (hi - lo) * (k + 1) as f64 / n as f64,
        );
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            scale(k as f64 / (n - 1) as f64).filled(),
        )
    }))?;
    root.present()?;
    Ok(())
}
