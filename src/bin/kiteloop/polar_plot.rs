//! The force polar as sailors read it (plotters, SVG): the true wind angle off the bow
//! around the circle (0° at the top, dead downwind at the bottom; wind from starboard on the
//! right), the mean forward pull outward, down-loops and up-loops as two curves. plotters
//! has no polar coordinates, so the rings, spokes and their labels are drawn here.

use kiteloop::sim::palette;
use kiteloop::sim::polar::{PolarReport, PolarRow, Rings};
use kiteloop::sim::{Direction, Model};
use plotters::prelude::*;
use std::path::Path;

type Res = Result<(), Box<dyn std::error::Error>>;

/// The angle off the bow, deg, of kiteloop's δ (0 = wind from astern): 180° − δ, signed
/// so that a wind from starboard (δ > 0, blowing to port) plots on the right.
fn off_bow_deg(delta: f64) -> f64 {
    if delta >= 0.0 {
        180.0 - delta
    } else {
        -180.0 - delta
    }
}

/// Draw the polar of `r` into `file`.
pub fn polar_svg(file: &Path, r: &PolarReport) -> Res {
    let rings = Rings::of(
        r.rows
            .iter()
            .filter_map(|x| x.forward_mean_n)
            .map(|f| f / 1e3),
    );
    let (step, f0) = (rings.step, rings.f0);
    // The outer ring at radius 1: a pull plots at its share of it.
    let rmax = 1.0;
    let radius = |f_kn: f64| rings.share(f_kn);
    let at = |delta: f64, rad: f64| {
        let a = off_bow_deg(delta).to_radians();
        (rad * a.sin(), rad * a.cos())
    };
    let root = SVGBackend::new(file, (860, 930)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(70);
    top.draw(&Text::new(
        "Mean forward pull on the ship against the true wind angle off the bow",
        (20, 12),
        ("sans-serif", 20).into_font(),
    ))?;
    top.draw(&Text::new(
        format!(
            "(off the bow = 180° − wind.angle_deg; rings every {} kN, the bold one 0 kN, the centre {} kN; × no flight; dashed: houska-diehl)",
            step,
            (f0 * 1e3).round() / 1e3
        ),
        (20, 42),
        ("sans-serif", 13).into_font(),
    ))?;
    let m = rmax * 1.18;
    let mut chart = ChartBuilder::on(&body)
        .margin(10)
        .build_cartesian_2d(-m..m, -m..m)?;
    let grey = RGBColor(190, 190, 190);
    // Rings, each labelled with its force.
    for f in rings.forces() {
        let ring: Vec<(f64, f64)> = (0..=180)
            .map(|k| at(-180.0 + 2.0 * k as f64, radius(f)))
            .collect();
        let style = if rings.is_zero(f) {
            BLACK.stroke_width(2)
        } else {
            grey.stroke_width(1)
        };
        chart.draw_series(std::iter::once(PathElement::new(ring, style)))?;
        let (x, y) = at(135.0, radius(f));
        chart.draw_series(std::iter::once(Text::new(
            format!("{} kN", (f * 1e3).round() / 1e3),
            (x, y),
            ("sans-serif", 13).into_font(),
        )))?;
    }
    // Spokes every 30° off the bow, labelled outside the outer ring.
    for k in 0..12 {
        let off = -180.0 + 30.0 * k as f64;
        let a = off.to_radians();
        let tip = (rmax * a.sin(), rmax * a.cos());
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), tip],
            grey.stroke_width(1),
        )))?;
        let l = rmax * 1.08;
        chart.draw_series(std::iter::once(Text::new(
            format!("{}°", off.abs()),
            (l * a.sin() - rmax * 0.03, l * a.cos() + rmax * 0.02),
            ("sans-serif", 14).into_font(),
        )))?;
    }
    // The ship, bow up.
    let s = rmax * 0.06;
    chart.draw_series(std::iter::once(Polygon::new(
        vec![(0.0, 1.5 * s), (0.5 * s, -s), (-0.5 * s, -s)],
        RGBColor(120, 120, 120).filled(),
    )))?;
    let one_direction = r.spec.directions.len() == 1;
    for &model in &r.spec.models {
        for &d in &r.spec.directions {
            let rows: Vec<&PolarRow> = r
                .rows
                .iter()
                .filter(|x| x.direction == d && x.model == model)
                .collect();
            let c = palette_colour(d, model, one_direction);
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter_map(|x| Some(at(x.wind_angle_deg, radius(x.forward_mean_n? / 1e3))))
                .collect();
            let name = format!("{}-loops, {}", d.as_str(), model.as_str());
            let style = c.stroke_width(2);
            let legend =
                move |(x, y): (i32, i32)| PathElement::new(vec![(x, y), (x + 20, y)], style);
            if model == Model::HouskaDiehl {
                chart
                    .draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))?
                    .label(name)
                    .legend(legend);
            } else {
                chart
                    .draw_series(LineSeries::new(pts.clone(), style))?
                    .label(name)
                    .legend(legend);
            }
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
            chart.draw_series(
                rows.iter()
                    .filter(|x| !x.flew)
                    .map(|x| Cross::new(at(x.wind_angle_deg, rmax), 6, c.stroke_width(2))),
            )?;
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}

fn palette_colour(d: Direction, m: Model, one_direction: bool) -> RGBColor {
    let c = if one_direction {
        if m == Model::Seed {
            palette::MODEL_SEED
        } else {
            palette::MODEL_HD
        }
    } else if d == Direction::Down {
        palette::DIRECTION_DOWN
    } else {
        palette::DIRECTION_UP
    };
    RGBColor(c[0], c[1], c[2])
}
