//! The Reproduce tab's texts about the paper's findings in the page's language: each
//! finding's statement (`reference/table4.json`), its evidence (the numbers of the core's
//! [`Evidence`], checked by `sim::findings::check`), the reproduced / not reproduced marks
//! and the case names.
//!
//! English and French are both catalogue templates filled with the same numbers, in the
//! decimals of the CLI's English ([`Evidence::english`]); the tests check that the English
//! is the CLI's, word for word.

use super::{fill, lang, num_in, Lang};
use crate::sim::findings::{paper_figures, Peak, GAIN_TOLERANCE_PCT};
use crate::sim::study::{Evidence, Finding, PaperFinding};

crate::catalogue! {
    /// Messages of the Reproduce tab that come from the core.
    pub enum St {
        Reproduced => "reproduced", "reproduit";
        NotReproduced => "NOT reproduced", "NON reproduit";
        Centred => "centred", "centrée";
        OffCentre => "off-centre", "décentrée";
        CaseRow => "{case} {direction}-loops", "figure {case}, boucles {direction}s";
        Down => "down", "descendante";
        Up => "up", "montante";

        F1 => "mean traction: down-loop > up-loop, centred and off-centre",
            "traction moyenne : boucles descendantes > boucles montantes, pour la figure centrée comme décentrée";
        F2 => "swing: down-loop > up-loop, centred and off-centre",
            "variation : boucles descendantes > boucles montantes, pour la figure centrée comme décentrée";
        F3 => "centred gives about 10% (down) and 11% (up) more mean traction than off-centre",
            "la figure centrée donne environ 10 % (descendantes) et 11 % (montantes) de traction moyenne de plus que la figure décentrée";
        F4 => "maxima on the straight segments (40-60% and 90-10% of the period), minima in the turns",
            "maxima sur les lignes droites (40–60 % et 90–10 % de la période), minima dans les virages";
        F5 => "centred down-loop shows a local maximum at mid-turn (25% of the period)",
            "la figure centrée en boucles descendantes montre un maximum local à mi-virage (25 % de la période)";
        F6 => "off-centre: traction higher on the centre-to-edge leg than on the edge-to-centre leg",
            "figure décentrée : traction plus forte sur la branche qui va du centre vers le bord que sur celle qui revient du bord vers le centre";

        E1 => "centred: down {cd} kN vs up {cu} kN (up-loop loss {lc} %, paper {plc} %); off-centre: down {od} vs up {ou} kN (loss {lo} %, paper {plo} %)",
            "figure centrée : descendantes {cd} kN contre montantes {cu} kN (perte des montantes {lc} %, article {plc} %) ; figure décentrée : descendantes {od} contre montantes {ou} kN (perte {lo} %, article {plo} %)";
        E2 => "centred: down {cd} kN ({cdp} %) vs up {cu} kN ({cup} %); off-centre: down {od} kN ({odp} %) vs up {ou} kN ({oup} %)",
            "centrée : descendantes {cd} kN ({cdp} %) contre montantes {cu} kN ({cup} %) ; figure décentrée : descendantes {od} kN ({odp} %) contre montantes {ou} kN ({oup} %)";
        E3 => "centred over off-centre: down {gd} % (paper {pgd} %), up {gu} % (paper {pgu} %); reproduced if each is within {tol} points",
            "gain de la figure centrée sur la décentrée : descendantes {gd} % (article {pgd} %), montantes {gu} % (article {pgu} %) ; reproduit si chacun est à {tol} points près";
        E4 => "centred down: max at {xd} %, min at {nd} % (straight-segment mean {sd} kN vs turns {td} kN); centred up: max at {xu} %, min at {nu} %",
            "figure centrée, descendantes : maximum à {xd} %, minimum à {nd} % (moyenne des lignes droites {sd} kN contre virages {td} kN) ; figure centrée, montantes : maximum à {xu} %, minimum à {nu} %";
        E5 => "centred down: {peak_down}; centred up: {peak_up} (criterion: a local maximum in 15–35 % rising ≥ 0.5 % of the mean above the turn's lows on both sides, present for down and absent for up)",
            "figure centrée, descendantes : {peak_down} ; figure centrée, montantes : {peak_up} (critère : un maximum local entre 15 et 35 % qui dépasse d'au moins 0,5 % de la moyenne les creux du virage des deux côtés, présent en descendantes et absent en montantes)";
        E6 => "centre-to-edge leg (90–10 %) vs edge-to-centre leg (45–65 %): down {od_out} vs {od_in} kN, up {ou_out} vs {ou_in} kN",
            "branche du centre vers le bord (90–10 %) contre branche du bord vers le centre (45–65 %) : descendantes {od_out} contre {od_in} kN, montantes {ou_out} contre {ou_in} kN";
        NoPeak => "no mid-turn peak", "pas de pic à mi-virage";
        Peak => "peak at {phase} %, {height} N prominent", "pic à {phase} %, {height} N au-dessus des creux";
    }
}

/// The catalogue's statement of each of the paper's findings.
fn statement(f: PaperFinding) -> St {
    match f {
        PaperFinding::DownPullsMore => St::F1,
        PaperFinding::DownSwingsMore => St::F2,
        PaperFinding::CentredPullsMore => St::F3,
        PaperFinding::PeaksOnStraights => St::F4,
        PaperFinding::MidTurnPeak => St::F5,
        PaperFinding::OutwardLegPullsMore => St::F6,
    }
}

/// The finding's statement in the current language.
pub fn finding_text(f: &Finding) -> String {
    finding_text_in(lang(), f)
}

/// The finding's statement in `lang`.
pub fn finding_text_in(lang: Lang, f: &Finding) -> String {
    statement(f.finding()).text_in(lang).to_string()
}

/// The finding's evidence in the current language.
pub fn evidence_text(f: &Finding) -> String {
    evidence_text_in(lang(), f)
}

/// `x` with `k` decimals and its sign, in `lang` ("+10,07").
fn signed(lang: Lang, x: f64, k: usize) -> String {
    let s = format!("{x:+.k$}");
    match lang {
        Lang::En => s,
        Lang::Fr => s.replace('.', ","),
    }
}

/// A figure of the paper's Table 4 with its sign and two decimals, in `lang`, with the
/// typographic minus the CLI's English gives it ("−2,11").
fn paper_signed(lang: Lang, x: f64) -> String {
    signed(lang, x, 2).replace('-', "−")
}

/// The finding's evidence in `lang`, from the core's numbers ([`Evidence`]) with the
/// decimals of the CLI's English ([`Evidence::english`]).
pub fn evidence_text_in(lang: Lang, f: &Finding) -> String {
    let n = |x: f64, k: usize| num_in(lang, x, k);
    let kn = |newtons: f64| n(newtons / 1e3, 3);
    let paper = paper_figures();
    let put = |m: St, args: &[(&str, String)]| {
        let args: Vec<(&str, &dyn std::fmt::Display)> = args
            .iter()
            .map(|(k, v)| (*k, v as &dyn std::fmt::Display))
            .collect();
        fill(m.text_in(lang), &args)
    };
    match &f.evidence {
        Evidence::DownPullsMore {
            centred: c,
            off_centre: o,
        } => put(
            St::E1,
            &[
                ("cd", kn(c.down)),
                ("cu", kn(c.up)),
                ("lc", signed(lang, c.up_loss_pct(), 2)),
                ("plc", paper_signed(lang, paper.up_loss_pct[0])),
                ("plo", paper_signed(lang, paper.up_loss_pct[1])),
                ("od", kn(o.down)),
                ("ou", kn(o.up)),
                ("lo", signed(lang, o.up_loss_pct(), 2)),
            ],
        ),
        Evidence::DownSwingsMore {
            centred: c,
            off_centre: o,
        } => put(
            St::E2,
            &[
                ("cd", kn(c.down.amplitude_n)),
                ("cdp", n(c.down.amplitude_pct, 1)),
                ("cu", kn(c.up.amplitude_n)),
                ("cup", n(c.up.amplitude_pct, 1)),
                ("od", kn(o.down.amplitude_n)),
                ("odp", n(o.down.amplitude_pct, 1)),
                ("ou", kn(o.up.amplitude_n)),
                ("oup", n(o.up.amplitude_pct, 1)),
            ],
        ),
        Evidence::CentredPullsMore { gain_pct: g } => put(
            St::E3,
            &[
                ("gd", signed(lang, g.down, 2)),
                ("gu", signed(lang, g.up, 2)),
                ("pgd", paper_signed(lang, paper.centred_gain_pct.down)),
                ("pgu", paper_signed(lang, paper.centred_gain_pct.up)),
                ("tol", n(GAIN_TOLERANCE_PCT, 0)),
            ],
        ),
        Evidence::PeaksOnStraights {
            centred: c,
            down_straights_n,
            down_turns_n,
        } => put(
            St::E4,
            &[
                ("xd", n(c.down.max_phase_pct, 1)),
                ("nd", n(c.down.min_phase_pct, 1)),
                ("sd", kn(*down_straights_n)),
                ("td", kn(*down_turns_n)),
                ("xu", n(c.up.max_phase_pct, 1)),
                ("nu", n(c.up.min_phase_pct, 1)),
            ],
        ),
        Evidence::MidTurnPeak { centred: c } => {
            let peak = |p: &Option<Peak>| match p {
                None => St::NoPeak.text_in(lang).to_string(),
                Some(p) => put(
                    St::Peak,
                    &[
                        ("phase", n(p.phase_pct, 1)),
                        ("height", n(p.prominence_n, 0)),
                    ],
                ),
            };
            put(
                St::E5,
                &[("peak_down", peak(&c.down)), ("peak_up", peak(&c.up))],
            )
        }
        Evidence::OutwardLegPullsMore { off_centre: o } => put(
            St::E6,
            &[
                ("od_out", kn(o.down.outward_n)),
                ("od_in", kn(o.down.inward_n)),
                ("ou_out", kn(o.up.outward_n)),
                ("ou_in", kn(o.up.inward_n)),
            ],
        ),
    }
}

/// "reproduced" / "NOT reproduced" in the current language.
pub fn mark(reproduced: bool) -> &'static str {
    if reproduced {
        St::Reproduced.t()
    } else {
        St::NotReproduced.t()
    }
}

/// A case of the study (`centred`, `off-centre`) in the current language.
pub fn case_name(case: &str) -> &str {
    match case {
        "centred" => St::Centred.t(),
        "off-centre" => St::OffCentre.t(),
        other => other,
    }
}

/// A row of the study's table, e.g. "centred down-loops" / "figure centrée, boucles
/// descendantes", in the current language (`direction`: `down` or `up`).
pub fn case_row(case: &str, direction: &str) -> String {
    let dir = match direction {
        "down" => St::Down.t(),
        "up" => St::Up.t(),
        other => other,
    };
    St::CaseRow.fill(&[("case", &case_name(case)), ("direction", &dir)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::report::RunReport;
    use crate::sim::study::{assemble, CaseResult, StudyResult, TABLE4_JSON};

    #[test]
    fn the_english_findings_are_the_paper_s() {
        let v: serde_json::Value = serde_json::from_str(TABLE4_JSON).unwrap();
        let texts: Vec<&str> = v["findings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap())
            .collect();
        let ours: Vec<&str> = PaperFinding::ALL
            .iter()
            .map(|&f| statement(f).text_in(Lang::En))
            .collect();
        assert_eq!(ours, texts);
        let core: Vec<&str> = PaperFinding::ALL.iter().map(|f| f.english()).collect();
        assert_eq!(core, texts);
    }

    /// A phase curve of 100 bins: highest on the straights (0 %, 50 %), lowest in the turns,
    /// with an optional bump at mid-turn (25 %).
    fn curve(mean: f64, swing: f64, bump: f64) -> Vec<f64> {
        (0..100)
            .map(|i| {
                let x = i as f64 + 0.5;
                mean + swing * (4.0 * std::f64::consts::PI * x / 100.0).cos()
                    + bump * (-((x - 25.0) / 3.0).powi(2)).exp()
            })
            .collect()
    }

    fn run(direction: &str, c: Vec<f64>) -> RunReport {
        let n = c.len() as f64;
        let mean = c.iter().sum::<f64>() / n;
        let max = c.iter().cloned().fold(f64::MIN, f64::max);
        let min = c.iter().cloned().fold(f64::MAX, f64::min);
        RunReport {
            model: "seed".into(),
            direction: direction.into(),
            mean_traction_n: mean,
            max_traction_n: max,
            min_traction_n: min,
            amplitude_n: max - min,
            amplitude_pct: (max - min) / mean * 100.0,
            period_s: 10.0,
            cycles: 40,
            standard_error_n: 0.5,
            del_n: 500.0,
            rainflow_cycles: 80.0,
            crashed: None,
            tracking_rms_m: None,
            phase_curve_n: c,
            phase_spread_n: Vec::new(),
            steps: 0,
            sim_time_s: 0.0,
            wall_time_s: 0.0,
            changed: Default::default(),
            towing: Default::default(),
        }
    }

    /// A study assembled by the core from made-up runs (`bumps`: the centred down- and
    /// up-loops' mid-turn bumps, N).
    fn study(bumps: (f64, f64)) -> StudyResult {
        let case = |case: &str, dir: &str, c| CaseResult {
            case: case.into(),
            run: run(dir, c),
        };
        assemble(vec![
            case("centred", "down", curve(1848.0, 500.0, bumps.0)),
            case("centred", "up", curve(1809.0, 340.0, bumps.1)),
            case("off-centre", "down", curve(1679.0, 600.0, 0.0)),
            case("off-centre", "up", curve(1632.0, 560.0, 0.0)),
        ])
    }

    /// The numbers of `s` in order, as written, with a comma for the decimal point.
    fn numbers_fr(s: &str) -> Vec<String> {
        super::super::params::check::numbers(s)
            .into_iter()
            .map(|n| n.replace('.', ","))
            .collect()
    }

    #[test]
    fn english_is_the_core_s_text() {
        let r = study((400.0, 0.0));
        assert_eq!(r.findings.len(), 6);
        for f in &r.findings {
            assert_eq!(finding_text_in(Lang::En, f), f.finding().english());
            assert_eq!(evidence_text_in(Lang::En, f), f.evidence.english());
        }
    }

    /// The French of the made-up studies' findings as the page wrote them when it read the
    /// core's English back: (statements, evidence with the down-loops' bump, with the
    /// up-loops').
    const FRENCH: ([&str; 6], [&str; 6], [&str; 6]) = (
        [
            "traction moyenne\u{a0}: boucles descendantes > boucles montantes, pour la figure centrée comme décentrée",
            "variation\u{a0}: boucles descendantes > boucles montantes, pour la figure centrée comme décentrée",
            "la figure centrée donne environ 10 % (descendantes) et 11 % (montantes) de traction moyenne de plus que la figure décentrée",
            "maxima sur les lignes droites (40–60 % et 90–10 % de la période), minima dans les virages",
            "la figure centrée en boucles descendantes montre un maximum local à mi-virage (25 % de la période)",
            "figure décentrée\u{a0}: traction plus forte sur la branche qui va du centre vers le bord que sur celle qui revient du bord vers le centre",
        ],
        [
            "figure centrée\u{a0}: descendantes 1,869 kN contre montantes 1,809 kN (perte des montantes -3,22 %, article −2,11 %)\u{a0}; figure décentrée\u{a0}: descendantes 1,679 contre montantes 1,632 kN (perte -2,80 %, article −2,80 %)",
            "centrée\u{a0}: descendantes 0,998 kN (53,4 %) contre montantes 0,679 kN (37,5 %)\u{a0}; figure décentrée\u{a0}: descendantes 1,198 kN (71,3 %) contre montantes 1,118 kN (68,5 %)",
            "gain de la figure centrée sur la décentrée\u{a0}: descendantes +11,33 % (article +10,07 %), montantes +10,85 % (article +10,85 %)\u{a0}; reproduit si chacun est à 3 points près",
            "figure centrée, descendantes\u{a0}: maximum à 99,5 %, minimum à 74,5 % (moyenne des lignes droites 2,227 kN contre virages 1,631 kN)\u{a0}; figure centrée, montantes\u{a0}: maximum à 99,5 %, minimum à 24,5 %",
            "figure centrée, descendantes\u{a0}: pic à 25,5 %, 270 N au-dessus des creux\u{a0}; figure centrée, montantes\u{a0}: pas de pic à mi-virage (critère\u{a0}: un maximum local entre 15 et 35 % qui dépasse d'au moins 0,5 % de la moyenne les creux du virage des deux côtés, présent en descendantes et absent en montantes)",
            "branche du centre vers le bord (90–10 %) contre branche du bord vers le centre (45–65 %)\u{a0}: descendantes 2,133 contre 2,047 kN, montantes 2,056 contre 1,975 kN",
        ],
        [
            "figure centrée\u{a0}: descendantes 1,848 kN contre montantes 1,830 kN (perte des montantes -0,96 %, article −2,11 %)\u{a0}; figure décentrée\u{a0}: descendantes 1,679 contre montantes 1,632 kN (perte -2,80 %, article −2,80 %)",
            "centrée\u{a0}: descendantes 0,998 kN (54,0 %) contre montantes 0,679 kN (37,1 %)\u{a0}; figure décentrée\u{a0}: descendantes 1,198 kN (71,3 %) contre montantes 1,118 kN (68,5 %)",
            "gain de la figure centrée sur la décentrée\u{a0}: descendantes +10,07 % (article +10,07 %), montantes +12,15 % (article +10,85 %)\u{a0}; reproduit si chacun est à 3 points près",
            "figure centrée, descendantes\u{a0}: maximum à 99,5 %, minimum à 24,5 % (moyenne des lignes droites 2,227 kN contre virages 1,596 kN)\u{a0}; figure centrée, montantes\u{a0}: maximum à 99,5 %, minimum à 74,5 %",
            "figure centrée, descendantes\u{a0}: pas de pic à mi-virage\u{a0}; figure centrée, montantes\u{a0}: pic à 25,5 %, 298 N au-dessus des creux (critère\u{a0}: un maximum local entre 15 et 35 % qui dépasse d'au moins 0,5 % de la moyenne les creux du virage des deux côtés, présent en descendantes et absent en montantes)",
            "branche du centre vers le bord (90–10 %) contre branche du bord vers le centre (45–65 %)\u{a0}: descendantes 2,133 contre 2,047 kN, montantes 2,056 contre 1,975 kN",
        ],
    );

    #[test]
    fn french_keeps_its_words() {
        for (bumps, evidence) in [((400.0, 0.0), FRENCH.1), ((0.0, 400.0), FRENCH.2)] {
            let r = study(bumps);
            let f: Vec<String> = r
                .findings
                .iter()
                .map(|f| finding_text_in(Lang::Fr, f))
                .collect();
            let e: Vec<String> = r
                .findings
                .iter()
                .map(|f| evidence_text_in(Lang::Fr, f))
                .collect();
            assert_eq!(f, FRENCH.0);
            assert_eq!(e, evidence);
        }
    }

    #[test]
    fn french_findings_and_evidence_from_the_core_s_numbers() {
        let mut peaks = (0, 0);
        for bumps in [(400.0, 0.0), (0.0, 400.0)] {
            let r = study(bumps);
            for f in &r.findings {
                let (fr, ev) = (finding_text_in(Lang::Fr, f), evidence_text_in(Lang::Fr, f));
                let en = f.evidence.english();
                assert_ne!(fr, f.finding().english());
                assert_ne!(ev, en, "no French for «{en}»");
                assert_eq!(
                    super::super::params::check::numbers(&ev),
                    numbers_fr(&en),
                    "\n{en}\n{ev}"
                );
                for word in [" vs ", "down", " up", "paper", "peak", "loss", "leg"] {
                    assert!(!ev.contains(word), "{word:?} in «{ev}»");
                }
                for t in [&fr, &ev] {
                    let faults = super::super::params::french_typography_faults(t);
                    assert!(faults.is_empty(), "{faults:?}");
                }
                peaks.0 += ev.matches("au-dessus des creux").count();
                peaks.1 += ev.matches("pas de pic").count();
            }
        }
        assert_eq!(
            peaks,
            (2, 2),
            "both wordings of the mid-turn peak were tried"
        );
    }

    #[test]
    fn marks_and_case_names() {
        super::super::set_lang(Lang::Fr);
        assert_eq!(mark(true), "reproduit");
        assert_eq!(mark(false), "NON reproduit");
        assert_eq!(
            case_row("off-centre", "down"),
            "figure décentrée, boucles descendantes"
        );
        assert_eq!(
            case_row("centred", "up"),
            "figure centrée, boucles montantes"
        );
        super::super::set_lang(Lang::En);
        assert_eq!(case_row("off-centre", "down"), "off-centre down-loops");
        assert_eq!(case_name("centred"), "centred");
        assert_eq!(mark(false), "NOT reproduced");
    }
}
