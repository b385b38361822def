//! A sweep over gust patterns: every point of the form's sweep flown once per seed of the
//! turbulence (`wind.seed` 1…N, as `kiteloop sweep --seeds 1:N` flies it), the rows of one
//! point, direction and model drawn as their mean over the seeds with a ±1 s.d. band — how
//! much a run of this length depends on the particular gusts it met. The link carries it as
//! `seeds=1:N`.

use crate::app::formats::permalink::percent_decode;
use crate::sim::sweep::{Metric, SweepRow};
use crate::sim::sweep_seeds::{Seeds, Spread};
use crate::sim::{Direction, Model};

/// The link's key of a seed sweep.
pub const LINK_KEY: &str = "seeds";
/// Most gust patterns the form offers (the CLI allows up to
/// [`crate::sim::sweep_seeds::MAX_SEEDS`]; a page sweep of 20 × 9 points × 2 directions of
/// 30 s runs is already a minute on two cores).
pub const MAX_FORM_SEEDS: u32 = 20;

/// The seeds of a form asking for `n` gust patterns: 1…n, or None for one (the base
/// parameters' own `wind.seed`, no seed column).
pub fn seeds_of(n: u32) -> Option<Seeds> {
    (n > 1).then_some(Seeds { lo: 1, hi: n })
}

/// Take `seeds=A:B` out of a hash: the rest, the seeds if given, and a warning (naming the
/// entry and what is allowed) if malformed or beyond the form's [`MAX_FORM_SEEDS`].
pub fn split_seeds(hash: &str) -> (String, Option<Seeds>, Option<String>) {
    let text = hash.trim();
    let text = text.strip_prefix('#').unwrap_or(text);
    let (mut seeds, mut warning) = (None, None);
    let rest: Vec<&str> = text
        .split('&')
        .filter(|pair| match pair.trim().split_once('=') {
            Some((k, v)) if k.trim() == LINK_KEY => {
                let v = percent_decode(v.trim());
                match Seeds::parse(&v) {
                    Ok(s) if s.lo != 1 => {
                        warning = Some(format!(
                            "seeds={v}: the page flies gust patterns 1 to N (seeds=1:N, N at most {MAX_FORM_SEEDS})"
                        ))
                    }
                    Ok(s) if s.count() <= MAX_FORM_SEEDS as usize => seeds = Some(s),
                    Ok(_) => {
                        warning = Some(format!(
                            "seeds={v}: allowed at most {MAX_FORM_SEEDS} gust patterns on the page (kiteloop sweep --seeds flies more)"
                        ))
                    }
                    Err(e) => warning = Some(e.0.trim_start_matches("--").to_string()),
                }
                false
            }
            _ => true,
        })
        .collect();
    (format!("#{}", rest.join("&")), seeds, warning)
}

/// One point of a line over seeds: the swept key's value, the metric's mean and spread over
/// the seeds that flew a loop there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedPoint {
    pub x: f64,
    pub spread: Spread,
    pub seeds: usize,
}

/// The line of direction `d` with `model` over the key `key`: per value of the key (in row
/// order), `m`'s mean and spread over its usable rows. Without a seed sweep each value has one
/// row (spread 0).
pub fn over_seeds(
    rows: &[&SweepRow],
    key: &str,
    (d, model): (Direction, Model),
    m: Metric,
) -> Vec<SeedPoint> {
    let mut groups: Vec<(f64, Vec<f64>)> = Vec::new();
    let mine = rows
        .iter()
        .filter(|r| r.usable() && r.direction == d.as_str() && r.model == model.as_str());
    for r in mine {
        let x = r.values[key];
        match groups.iter_mut().find(|g| g.0.to_bits() == x.to_bits()) {
            Some(g) => g.1.push(m.plotted(r)),
            None => groups.push((x, vec![m.plotted(r)])),
        }
    }
    groups
        .into_iter()
        .map(|(x, ys)| SeedPoint {
            x,
            spread: Spread::of(&ys),
            seeds: ys.len(),
        })
        .collect()
}

/// The ±1 s.d. band of a line over seeds as one convex quad per pair of neighbouring points
/// (egui fills only convex polygons), in plot units.
pub fn band_quads(line: &[SeedPoint]) -> Vec<Vec<[f64; 2]>> {
    line.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (ya, yb) = (a.spread.mean, b.spread.mean);
            let (sa, sb) = (a.spread.sd, b.spread.sd);
            vec![
                [a.x, ya - sa],
                [b.x, yb - sb],
                [b.x, yb + sb],
                [a.x, ya + sa],
            ]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_names_its_seeds_or_says_what_is_wrong() {
        let (rest, s, w) = split_seeds("#view=explore&seeds=1:5&vary=wind.seed:1:2:2");
        assert_eq!(s, Some(Seeds { lo: 1, hi: 5 }));
        assert_eq!(w, None);
        assert_eq!(rest, "#view=explore&vary=wind.seed:1:2:2");
        for bad in ["1:50", "x", "5:2", "3:7"] {
            let (_, s, w) = split_seeds(&format!("seeds={bad}"));
            let w = w.expect("a warning");
            assert!(s.is_none() && w.contains(bad), "{bad}: {w}");
        }
        assert_eq!(seeds_of(1), None);
        assert_eq!(seeds_of(4), Some(Seeds { lo: 1, hi: 4 }));
    }

    #[test]
    fn a_line_over_seeds_is_their_mean_and_its_band_their_spread() {
        let row = |x: f64, seed: f64, mean_n: f64| {
            let point = crate::sim::sweep::SweepPoint {
                index: 0,
                values: vec![x, seed],
                direction: Direction::Down,
                model: Model::Seed,
                params: Ok(crate::sim::Params::default()),
            };
            let keys = ["k".to_string(), "wind.seed".to_string()];
            let mut r = SweepRow::failed(&point, &keys, String::new());
            r.crash_reason = None;
            r.mean_traction_n = mean_n;
            r.loops = 10;
            r.crashed = false;
            r
        };
        let rows = [
            row(0.0, 1.0, 1000.0),
            row(0.0, 2.0, 1200.0),
            row(1.0, 1.0, 1500.0),
            row(1.0, 2.0, 1500.0),
        ];
        let refs: Vec<&SweepRow> = rows.iter().collect();
        let line = over_seeds(&refs, "k", (Direction::Down, Model::Seed), Metric::Mean);
        assert_eq!(line.len(), 2);
        assert_eq!((line[0].x, line[0].seeds), (0.0, 2));
        assert!((line[0].spread.mean - 1.1).abs() < 1e-12, "{:?}", line[0]);
        assert!((line[0].spread.sd - 0.1414213562).abs() < 1e-9);
        assert_eq!(line[1].spread.sd, 0.0);
        let q = band_quads(&line);
        assert_eq!(q.len(), 1);
        assert!((q[0][3][1] - (1.1 + 0.1414213562)).abs() < 1e-9);
    }
}
