//! The Reproduce tab's opening, for a student: the paper's question (do down-loops or
//! up-loops pull harder?) answered in a few sentences generated from the study's numbers —
//! whether the simulation agrees on which pulls more, how big the difference is next to the
//! paper's, whether the force varies more in the same loops, and what the kite model without
//! the yaw penalty (Houska–Diehl) says, which shows where the difference comes from. No claim
//! is written in advance: every sentence follows from the numbers it quotes.

use crate::app::i18n::common::Common;
use crate::app::i18n::num;
use crate::app::i18n::reproduce::Rp;
use crate::app::i18n::study::case_name;
use crate::sim::study::{self, StudyResult};

/// The summary: the one verdict (shown in colour) and the sentences after it.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Whether the simulation and the paper agree on which loops pull more, in every case.
    pub agrees: bool,
    /// Whether they also agree on the size of that difference and on which loops' pull
    /// varies more (the verdict is shown as good news only then).
    pub all_agree: bool,
    pub verdict: String,
    pub sentences: Vec<String>,
}

/// One figure position's numbers: (down − up)/up of the mean pull and of its variation
/// (the amplitude, max − min), %, in the paper and in the simulation, and the simulation's
/// mean-pull difference without the yaw penalty.
#[derive(Clone, Copy, Debug)]
struct CaseNumbers {
    paper_mean: f64,
    sim_mean: f64,
    paper_amp: f64,
    sim_amp: f64,
    hd_mean: Option<f64>,
}

fn pct(down: f64, up: f64) -> f64 {
    (down / up - 1.0) * 100.0
}

fn numbers(r: &StudyResult, case: &str) -> Option<CaseNumbers> {
    let row = |d: &str| {
        r.comparison
            .iter()
            .find(|c| c.case == case && c.direction == d)
    };
    let (pd, pu) = (row("down")?.published.clone(), row("up")?.published.clone());
    let (sd, su) = (r.run(case, "down", "seed")?, r.run(case, "up", "seed")?);
    let hd = r
        .run(case, "down", "houska-diehl")
        .zip(r.run(case, "up", "houska-diehl"))
        .filter(|(d, u)| d.cycles > 0 && u.cycles > 0)
        .map(|(d, u)| pct(d.mean_traction_n, u.mean_traction_n));
    if sd.cycles == 0 || su.cycles == 0 {
        return None;
    }
    Some(CaseNumbers {
        paper_mean: pct(pd.mean_kn, pu.mean_kn),
        sim_mean: pct(sd.mean_traction_n, su.mean_traction_n),
        paper_amp: pct(pd.amplitude_kn, pu.amplitude_kn),
        sim_amp: pct(sd.amplitude_n, su.amplitude_n),
        hd_mean: hd,
    })
}

/// Which loops a difference (down − up, %) favours, in the current language.
fn more(d: f64) -> &'static str {
    if d > 0.0 {
        Common::DirDown.t()
    } else {
        Common::DirUp.t()
    }
}

/// How a simulated difference compares in size with the paper's, in the current language.
fn size_word(sim: f64, paper: f64) -> &'static str {
    let (s, p) = (sim.abs(), paper.abs());
    if s < p / 3.0 {
        Rp::FarSmaller.t()
    } else if s < p * 0.8 {
        Rp::Smaller.t()
    } else if s <= p * 1.25 {
        Rp::AboutSame.t()
    } else {
        Rp::Larger.t()
    }
}

/// A percentage's size with one decimal, in the current language.
fn pct1(x: f64) -> String {
    num(x.abs(), 1)
}

/// The absolute values of `v` as a range with one decimal ("0.3–0.8", or "2.2" when both
/// ends print the same).
fn range1(v: impl Iterator<Item = f64>) -> String {
    let (lo, hi) = v
        .map(f64::abs)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    let (a, b) = (pct1(lo), pct1(hi));
    if a == b {
        a
    } else {
        format!("{a}–{b}")
    }
}

/// What the headline adds after what agrees: the size of the mean difference when it is
/// not about the paper's, and the swing when it varies more in other loops than the paper
/// says; and whether there was nothing to add.
fn but_clause(cases: &[(&str, CaseNumbers)]) -> (String, bool) {
    let same = |a: f64, b: f64| (a > 0.0) == (b > 0.0);
    let mut parts = Vec::new();
    let mean = |f: fn(&CaseNumbers) -> f64| {
        cases.iter().map(|(_, n)| f(n).abs()).sum::<f64>() / cases.len().max(1) as f64
    };
    let size = size_word(mean(|n| n.sim_mean), mean(|n| n.paper_mean));
    if size != Rp::AboutSame.t() {
        parts.push(Rp::ButSize.fill(&[
            ("size", &size),
            ("sim", &range1(cases.iter().map(|(_, n)| n.sim_mean))),
            ("paper", &range1(cases.iter().map(|(_, n)| n.paper_mean))),
        ]));
    }
    let amp: Vec<bool> = cases
        .iter()
        .map(|(_, n)| same(n.sim_amp, n.paper_amp))
        .collect();
    if amp.iter().all(|a| !*a) {
        parts.push(Rp::ButSwing.fill(&[
            ("sim", &more(cases[0].1.sim_amp)),
            ("paper", &more(cases[0].1.paper_amp)),
        ]));
    } else if !amp.iter().all(|a| *a) {
        parts.push(Rp::ButSwingMixed.t().to_string());
    }
    if parts.is_empty() {
        return (String::new(), true);
    }
    (Rp::But.fill(&[("parts", &parts.join(Rp::And.t()))]), false)
}

/// The plain-language summary of a finished study (None if a run flew no loop to compare).
pub fn summary(r: &StudyResult) -> Option<Summary> {
    let cases: Vec<(&str, CaseNumbers)> = study::FIGURE_POSITIONS
        .iter()
        .map(|(c, _)| numbers(r, c).map(|n| (*c, n)))
        .collect::<Option<_>>()?;
    let same = |a: f64, b: f64| (a > 0.0) == (b > 0.0);
    let agrees = cases.iter().all(|(_, n)| same(n.sim_mean, n.paper_mean));
    let (but, all_agree) = but_clause(&cases);
    let paper_says = more(cases[0].1.paper_mean);
    let paper_consistent = cases
        .iter()
        .all(|(_, n)| same(n.paper_mean, cases[0].1.paper_mean));
    let verdict = if agrees && paper_consistent {
        Rp::AgreesBoth.fill(&[("more", &paper_says), ("but", &but)])
    } else if agrees {
        Rp::AgreesEach.fill(&[("but", &but)])
    } else {
        let which: Vec<String> = cases
            .iter()
            .filter(|(_, n)| !same(n.sim_mean, n.paper_mean))
            .map(|(c, n)| {
                Rp::DisagreeCase.fill(&[
                    ("case", &case_name(c)),
                    ("paper", &more(n.paper_mean)),
                    ("sim", &more(n.sim_mean)),
                ])
            })
            .collect();
        Rp::Disagrees.fill(&[("which", &which.join("; ")), ("but", &but)])
    };
    let mut sentences = Vec::new();
    for (c, n) in &cases {
        sentences.push(Rp::Size.fill(&[
            ("case", &case_name(c)),
            ("size", &size_word(n.sim_mean, n.paper_mean)),
            ("more", &more(n.sim_mean)),
            ("sim", &pct1(n.sim_mean)),
            ("paper", &pct1(n.paper_mean)),
        ]));
    }
    let amp_agree: Vec<bool> = cases
        .iter()
        .map(|(_, n)| same(n.sim_amp, n.paper_amp))
        .collect();
    let amp_sentence = if amp_agree.iter().all(|a| *a) {
        Rp::AmpAgree.fill(&[("more", &more(cases[0].1.sim_amp))])
    } else if amp_agree.iter().all(|a| !*a) {
        Rp::AmpOpposite.fill(&[
            ("paper", &more(cases[0].1.paper_amp)),
            ("sim", &more(cases[0].1.sim_amp)),
        ])
    } else {
        Rp::AmpMixed.t().to_string()
    };
    sentences.push(amp_sentence);
    if let Some((c, n)) = cases.iter().find(|(_, n)| n.hd_mean.is_some()) {
        let hd = n.hd_mean.unwrap_or_default();
        sentences.push(Rp::Why.fill(&[
            ("case", &case_name(c)),
            ("hd_more", &more(hd)),
            ("hd", &pct1(hd)),
            ("more", &more(n.sim_mean)),
            ("sim", &pct1(n.sim_mean)),
        ]));
    }
    Some(Summary {
        agrees,
        all_agree: agrees && all_agree,
        verdict,
        sentences,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::sim::report::RunReport;
    use crate::sim::study::CaseResult;

    /// A study of eight made-up runs: (case, direction, model, mean N, amplitude N).
    fn made_up(runs: &[(&str, &str, &str, f64, f64)]) -> StudyResult {
        let cases = runs
            .iter()
            .map(|&(case, direction, model, mean, amp)| {
                let run: RunReport = serde_json::from_value(serde_json::json!({
                    "model": model, "direction": direction, "mean_traction_n": mean,
                    "max_traction_n": mean + amp / 2.0, "min_traction_n": mean - amp / 2.0,
                    "amplitude_n": amp, "amplitude_pct": amp / mean * 100.0, "period_s": 7.0,
                    "cycles": 100, "crashed": null, "phase_curve_n": [mean],
                    "steps": 1, "sim_time_s": 1000.0, "wall_time_s": 1.0, "changed": {}
                }))
                .expect("a run report");
                CaseResult {
                    case: case.into(),
                    run,
                }
            })
            .collect();
        study::assemble(cases)
    }

    #[test]
    fn the_summary_follows_the_numbers() {
        // As this simulation finds at the paper's parameters: down-loops pull a little more
        // (0.3 % against the paper's 2.2 %), the pull varies more in up-loops.
        let r = made_up(&[
            ("centred", "down", "seed", 1805.0, 800.0),
            ("centred", "up", "seed", 1800.0, 900.0),
            ("centred", "down", "houska-diehl", 2900.0, 700.0),
            ("centred", "up", "houska-diehl", 2950.0, 700.0),
            ("off-centre", "down", "seed", 1650.0, 1000.0),
            ("off-centre", "up", "seed", 1645.0, 1100.0),
            ("off-centre", "down", "houska-diehl", 2700.0, 900.0),
            ("off-centre", "up", "houska-diehl", 2720.0, 900.0),
        ]);
        let s = summary(&r).expect("every run flew loops");
        assert!(s.agrees);
        assert!(!s.all_agree, "the size and the swing differ");
        assert!(
            s.verdict.ends_with(", but finds a far smaller difference (0.3 % against 2.2–2.9 %) and the pull varying more in up-loops, not in down-loops."),
            "{}",
            s.verdict
        );
        assert!(
            s.verdict.contains("agrees") && s.verdict.contains("down-loops pull harder"),
            "{}",
            s.verdict
        );
        let all = s.sentences.join(" ");
        assert!(
            all.contains(
                "a far smaller difference: down-loops pull 0.3 % more, against 2.2 % in the paper"
            ),
            "{all}"
        );
        assert!(all.contains("find the opposite: the paper says it varies more in down-loops, the simulation in up-loops"), "{all}");
        assert!(
            all.contains("the figure centred gives up-loops 1.7 % more pull"),
            "{all}"
        );
        // Up-loops pulling more in the simulation is a disagreement, named per case.
        let r = made_up(&[
            ("centred", "down", "seed", 1800.0, 800.0),
            ("centred", "up", "seed", 1805.0, 700.0),
            ("off-centre", "down", "seed", 1650.0, 1000.0),
            ("off-centre", "up", "seed", 1645.0, 900.0),
        ]);
        let s = summary(&r).unwrap();
        assert!(!s.agrees);
        assert!(
            s.verdict.contains(
                "centred: the paper finds down-loops pull harder, the simulation up-loops"
            ),
            "{}",
            s.verdict
        );
        assert!(!s.verdict.contains("off-centre:"), "{}", s.verdict);
    }

    #[test]
    fn size_words_follow_the_ratio() {
        assert_eq!(size_word(0.3, 2.2), "a far smaller");
        assert_eq!(size_word(1.5, 2.2), "a smaller");
        assert_eq!(size_word(2.0, 2.2), "about the same");
        assert_eq!(size_word(-4.0, 2.2), "a larger");
        assert_eq!(more(0.1), "down-loops");
        assert_eq!(more(-0.1), "up-loops");
    }
}
