//! The Reproduce tab's core-written texts in the page's language: the paper's findings
//! (`reference/table4.json`), each finding's evidence (written by `sim::study::assemble`
//! from the runs' numbers), the reproduced / not reproduced marks and the case names.
//!
//! English is the core's text unchanged. French is built from the same numbers: each
//! evidence sentence is matched against its English template (the core's `format!` with
//! named slots), the numbers it carries are taken out as written and put into the French
//! template with a decimal comma. A sentence that does not match (the core's wording
//! changed) stays English rather than being guessed; the tests run `assemble` itself.

use super::{fill, lang, Lang};
use crate::sim::study::Finding;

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
        F2 => "amplitude: down-loop > up-loop, centred and off-centre",
            "amplitude : boucles descendantes > boucles montantes, pour la figure centrée comme décentrée";
        F3 => "centred gives about 10% (down) and 11% (up) more mean traction than off-centre",
            "la figure centrée donne environ 10 % (descendantes) et 11 % (montantes) de traction moyenne de plus que la figure décentrée";
        F4 => "maxima on the straight segments (40-60% and 90-10% of the period), minima in the turns",
            "maxima sur les lignes droites (40–60 % et 90–10 % de la période), minima dans les virages";
        F5 => "centred down-loop shows a local maximum at mid-turn (25% of the period)",
            "la figure centrée en boucles descendantes montre un maximum local à mi-virage (25 % de la période)";
        F6 => "off-centre: traction higher on the centre-to-edge leg than on the edge-to-centre leg",
            "figure décentrée : traction plus forte sur la branche qui va du centre vers le bord que sur celle qui revient du bord vers le centre";

        E1 => "centred: down {cd} kN vs up {cu} kN (up-loop loss {lc} %, paper −2.11 %); off-centre: down {od} vs up {ou} kN (loss {lo} %, paper −2.80 %)",
            "figure centrée : descendantes {cd} kN contre montantes {cu} kN (perte des montantes {lc} %, article −2,11 %) ; figure décentrée : descendantes {od} contre montantes {ou} kN (perte {lo} %, article −2,80 %)";
        E2 => "centred: down {cd} kN ({cdp} %) vs up {cu} kN ({cup} %); off-centre: down {od} kN ({odp} %) vs up {ou} kN ({oup} %)",
            "centrée : descendantes {cd} kN ({cdp} %) contre montantes {cu} kN ({cup} %) ; figure décentrée : descendantes {od} kN ({odp} %) contre montantes {ou} kN ({oup} %)";
        E3 => "centred over off-centre: down {gd} % (paper +10.07 %), up {gu} % (paper +10.85 %); reproduced if each is within 3 points",
            "gain de la figure centrée sur la décentrée : descendantes {gd} % (article +10,07 %), montantes {gu} % (article +10,85 %) ; reproduit si chacun est à 3 points près";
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

/// The findings in the order of `table4.json`, each with its evidence template.
const FINDINGS: [(St, St); 6] = [
    (St::F1, St::E1),
    (St::F2, St::E2),
    (St::F3, St::E3),
    (St::F4, St::E4),
    (St::F5, St::E5),
    (St::F6, St::E6),
];

/// The finding's statement in the current language.
pub fn finding_text(f: &Finding) -> String {
    finding_text_in(lang(), f)
}

/// The finding's statement in `lang` (English, or a finding this module does not know:
/// the core's text).
pub fn finding_text_in(lang: Lang, f: &Finding) -> String {
    FINDINGS
        .iter()
        .find(|(s, _)| s.text_in(Lang::En) == f.finding)
        .map_or_else(|| f.finding.clone(), |(s, _)| s.text_in(lang).to_string())
}

/// The finding's evidence in the current language.
pub fn evidence_text(f: &Finding) -> String {
    evidence_text_in(lang(), f)
}

/// The finding's evidence in `lang`: English unchanged; French from the same numbers, or
/// the English evidence when its finding or its wording is not the one this module knows.
pub fn evidence_text_in(lang: Lang, f: &Finding) -> String {
    if lang == Lang::En {
        return f.evidence.clone();
    }
    FINDINGS
        .iter()
        .find(|(s, _)| s.text_in(Lang::En) == f.finding)
        .and_then(|(_, e)| translate(*e, &f.evidence, lang))
        .unwrap_or_else(|| f.evidence.clone())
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

/// A piece of a template: literal text or a `{slot}`.
enum Piece<'a> {
    Text(&'a str),
    Slot(&'a str),
}

fn pieces(template: &str) -> Vec<Piece<'_>> {
    let mut out = Vec::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        let Some(close) = rest[open..].find('}').map(|c| open + c) else {
            break;
        };
        if open > 0 {
            out.push(Piece::Text(&rest[..open]));
        }
        out.push(Piece::Slot(&rest[open + 1..close]));
        rest = &rest[close + 1..];
    }
    if !rest.is_empty() {
        out.push(Piece::Text(rest));
    }
    out
}

/// The values of `template`'s slots in `text`, or None if `text` is not an instance of it.
/// Each slot takes the shortest text up to the next literal (none of the slots' values
/// contains its template's next literal).
fn capture<'a>(template: &'a str, text: &'a str) -> Option<Vec<(&'a str, &'a str)>> {
    let ps = pieces(template);
    let mut rest = text;
    let mut out = Vec::new();
    for (i, p) in ps.iter().enumerate() {
        match *p {
            Piece::Text(t) => rest = rest.strip_prefix(t)?,
            Piece::Slot(name) => {
                let end = match ps.get(i + 1) {
                    Some(Piece::Text(next)) => rest.find(next)?,
                    Some(Piece::Slot(_)) => return None,
                    None => rest.len(),
                };
                if end == 0 {
                    return None;
                }
                out.push((name, &rest[..end]));
                rest = &rest[end..];
            }
        }
    }
    rest.is_empty().then_some(out)
}

/// A number as the core wrote it, with the language's decimal separator (None if not a
/// number).
fn number(lang: Lang, text: &str) -> Option<String> {
    text.parse::<f64>().ok()?;
    Some(match lang {
        Lang::En => text.to_string(),
        Lang::Fr => text.replace('.', ","),
    })
}

/// `text`, an instance of `template`'s English, in `lang`.
fn translate(template: St, text: &str, lang: Lang) -> Option<String> {
    let values = capture(template.text_in(Lang::En), text)?;
    let mut out: Vec<(&str, String)> = Vec::new();
    for (name, value) in values {
        let v = if name.starts_with("peak") {
            peak(value, lang)?
        } else {
            number(lang, value)?
        };
        out.push((name, v));
    }
    let args: Vec<(&str, &dyn std::fmt::Display)> = out
        .iter()
        .map(|(n, v)| (*n, v as &dyn std::fmt::Display))
        .collect();
    Some(fill(template.text_in(lang), &args))
}

/// One direction's mid-turn peak ("no mid-turn peak" or "peak at 25.5 %, 12 N prominent").
fn peak(text: &str, lang: Lang) -> Option<String> {
    if text == St::NoPeak.text_in(Lang::En) {
        Some(St::NoPeak.text_in(lang).to_string())
    } else {
        translate(St::Peak, text, lang)
    }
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
        let ours: Vec<&str> = FINDINGS.iter().map(|(f, _)| f.text_in(Lang::En)).collect();
        assert_eq!(ours, texts);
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
            assert_eq!(finding_text_in(Lang::En, f), f.finding);
            assert_eq!(evidence_text_in(Lang::En, f), f.evidence);
        }
    }

    #[test]
    fn french_findings_and_evidence_from_the_core_s_numbers() {
        let mut peaks = (0, 0);
        for bumps in [(400.0, 0.0), (0.0, 400.0)] {
            let r = study(bumps);
            for f in &r.findings {
                let (fr, ev) = (finding_text_in(Lang::Fr, f), evidence_text_in(Lang::Fr, f));
                assert_ne!(fr, f.finding);
                assert_ne!(ev, f.evidence, "no French for «{}»", f.evidence);
                assert_eq!(
                    super::super::params::check::numbers(&ev),
                    numbers_fr(&f.evidence),
                    "\n{}\n{ev}",
                    f.evidence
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
    fn a_finding_the_module_does_not_know_stays_english() {
        let f = Finding {
            finding: "a new finding".into(),
            reproduced: true,
            evidence: "centred: 1.0 kN".into(),
        };
        assert_eq!(finding_text_in(Lang::Fr, &f), f.finding);
        assert_eq!(evidence_text_in(Lang::Fr, &f), f.evidence);
        // A known finding whose evidence changed its wording.
        let f = Finding {
            finding: St::F6.text_in(Lang::En).into(),
            reproduced: true,
            evidence: "outbound vs inbound: 1.0 vs 2.0 kN".into(),
        };
        assert_eq!(evidence_text_in(Lang::Fr, &f), f.evidence);
    }

    #[test]
    fn templates_round_trip() {
        let e = "peak at 25.5 %, 120 N prominent";
        assert_eq!(
            capture(St::Peak.text_in(Lang::En), e).unwrap(),
            vec![("phase", "25.5"), ("height", "120")]
        );
        assert_eq!(
            peak(e, Lang::Fr).unwrap(),
            "pic à 25,5 %, 120 N au-dessus des creux"
        );
        assert!(capture(St::Peak.text_in(Lang::En), "peak at 25.5 %").is_none());
        assert!(translate(St::Peak, "peak at many %, 120 N prominent", Lang::Fr).is_none());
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
