//! The Explore tab's lesson answer (step 6): the best figure on the map shown, whether it
//! lies on the edge of what was tried, and the other direction's best.

use crate::app::i18n::common::Common;
use crate::app::i18n::learn::L;
use crate::app::i18n::{kn, num};
use crate::sim::sweep::{Axis, SweepRow};
use crate::sim::{Direction, Model, Params};

/// What the answer reads of the tab: its rows, its progress while it runs, the keys it
/// swept and the map shown (direction and model) when it draws one.
pub struct Sweep<'a> {
    pub rows: Vec<&'a SweepRow>,
    pub progress: Option<f64>,
    pub axes: Vec<Axis>,
    pub map: Option<(Direction, Model)>,
}

/// The best figure of one direction (of the map's model) and the paper's figure flown the
/// same way.
struct BestFigure<'a> {
    best: &'a SweepRow,
    paper: &'a SweepRow,
}

impl<'a> BestFigure<'a> {
    fn of(rows: &[&'a SweepRow], d: Direction, m: Model) -> Option<Self> {
        let flown = || {
            rows.iter()
                .copied()
                .filter(move |r| r.direction == d.as_str() && r.model == m.as_str())
        };
        let best = crate::sim::sweep::best(flown(), crate::sim::sweep::Metric::Mean)?;
        let p = Params::default().path;
        let paper = flown().find(|r| {
            value(r, "path.width_deg") == p.width_deg
                && value(r, "path.height_deg") == p.height_deg
                && r.usable()
        })?;
        Some(Self { best, paper })
    }

    fn gain_pct(&self) -> f64 {
        100.0 * (self.best.mean_traction_n / self.paper.mean_traction_n - 1.0)
    }
}

fn value(r: &SweepRow, k: &str) -> f64 {
    r.values.get(k).copied().unwrap_or(f64::NAN)
}

fn direction_words(d: Direction) -> &'static str {
    Common::direction(d).t()
}

/// Step 6 answers about the map on screen (the direction it shows), says so when its best
/// figure is the largest or smallest tried, and then names the other direction's best, which
/// the student sees by switching the map.
pub fn answer(sweep: &Sweep) -> String {
    use crate::sim::sweep::{edges, End};
    if let Some(p) = sweep.progress {
        return L::Running.fill(&[("pct", &num(100.0 * p, 0))]);
    }
    let (shown, model) = sweep.map.unwrap_or((Direction::Down, Model::Seed));
    let Some(here) = BestFigure::of(&sweep.rows, shown, model) else {
        return L::NotYet.t().to_string();
    };
    let mut text = L::A6.fill(&[
        ("dir", &direction_words(shown)),
        ("width", &num(value(here.best, "path.width_deg"), 0)),
        ("height", &num(value(here.best, "path.height_deg"), 0)),
        ("mean", &kn(here.best.mean_traction_n)),
        ("gain", &num(here.gain_pct(), 1)),
        ("paper", &kn(here.paper.mean_traction_n)),
    ]);
    let at: Vec<&str> = edges(&sweep.axes, here.best)
        .iter()
        .filter_map(|e| match (e.key.as_str(), e.end) {
            ("path.width_deg", End::Highest) => Some(L::Widest.t()),
            ("path.width_deg", End::Lowest) => Some(L::Narrowest.t()),
            ("path.height_deg", End::Highest) => Some(L::Tallest.t()),
            ("path.height_deg", End::Lowest) => Some(L::Flattest.t()),
            _ => None,
        })
        .collect();
    if !at.is_empty() {
        text += " ";
        text += &L::A6Edge.fill(&[("what", &at.join(L::And.t()))]);
    }
    let other = match shown {
        Direction::Down => Direction::Up,
        Direction::Up => Direction::Down,
    };
    if let Some(there) = BestFigure::of(&sweep.rows, other, model) {
        text += " ";
        text += &L::A6Other.fill(&[
            ("dir", &direction_words(other)),
            ("width", &num(value(there.best, "path.width_deg"), 0)),
            ("height", &num(value(there.best, "path.height_deg"), 0)),
            ("mean", &kn(there.best.mean_traction_n)),
            ("gain", &num(there.gain_pct(), 1)),
        ]);
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A made-up figure-size sweep: (width, height, direction, mean N).
    fn rows(cells: &[(f64, f64, &str, f64)]) -> Vec<SweepRow> {
        cells
            .iter()
            .enumerate()
            .map(|(i, &(w, h, d, mean))| {
                let mut r: SweepRow = serde_json::from_value(serde_json::json!({
                    "index": i, "values": {"path.width_deg": w, "path.height_deg": h},
                    "direction": d, "model": "seed", "mean_traction_n": mean,
                    "max_traction_n": mean, "min_traction_n": mean, "amplitude_pct": 50.0,
                    "del_n": 1.0, "period_s": 8.0, "loops": 3, "tracking_rms_m": 0.5,
                    "crashed": false, "crash_reason": null
                }))
                .expect("a row");
                r.index = i;
                r
            })
            .collect()
    }

    #[test]
    fn step_6_answers_about_the_map_shown_and_says_when_the_best_is_on_the_edge() {
        crate::app::i18n::set_lang(crate::app::i18n::Lang::En);
        let made = rows(&[
            (40.0, 15.0, "down", 1700.0),
            (60.0, 15.0, "down", 1886.0),
            (60.0, 10.0, "down", 0.0),
            (40.0, 15.0, "up", 1710.0),
            (60.0, 15.0, "up", 1800.0),
            (60.0, 10.0, "up", 1940.0),
        ]);
        let mut f = Sweep {
            rows: made.iter().collect(),
            progress: None,
            axes: vec![
                crate::sim::sweep::Axis::parse("path.width_deg=20:60:9").unwrap(),
                crate::sim::sweep::Axis::parse("path.height_deg=5:25:5").unwrap(),
            ],
            map: Some((Direction::Down, Model::Seed)),
        };
        let a = answer(&f);
        assert!(
            a.starts_with(
                "On the map shown (down-loops), the best is 60° × 15° with 1.89 kN: 10.9 % more"
            ),
            "{a}"
        );
        assert!(
            a.contains("It is the widest figure tried: widen the range"),
            "{a}"
        );
        assert!(
            a.contains(
                "Switch the map to up-loops: there the best is 60° × 10° with 1.94 kN, 13.5 % more"
            ),
            "{a}"
        );
        f.map = Some((Direction::Up, Model::Seed));
        let a = answer(&f);
        assert!(
            a.starts_with("On the map shown (up-loops), the best is 60° × 10°"),
            "{a}"
        );
        assert!(a.contains("the widest figure tried"), "{a}");
    }
}
