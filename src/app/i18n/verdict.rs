//! The Compare tab's down/up verdict in the page's language. English is the core's own
//! sentence ([`crate::sim::compare::verdict`], the CLI's text) unchanged; French is worded
//! from the same [`Verdict`]'s numbers, branch for branch, with the same decimals.

use super::{lang, num_in, Lang};
use crate::sim::compare::{decimals_for, Side, Verdict};

/// `v`'s verdict in the current language.
pub fn verdict_text(v: &Verdict) -> String {
    verdict_text_in(lang(), v)
}

/// `v`'s verdict in `lang` (English: `v.verdict` itself).
pub fn verdict_text_in(lang: Lang, v: &Verdict) -> String {
    match lang {
        Lang::En => v.verdict.clone(),
        Lang::Fr => french(v),
    }
}

/// "1 boucle", "3 boucles", with the adjective agreeing ("1 boucle descendante").
fn loops(n: usize, adjective: &str) -> String {
    let s = if n == 1 { "" } else { "s" };
    if adjective.is_empty() {
        format!("{n} boucle{s}")
    } else {
        format!("{n} boucle{s} {adjective}{s}")
    }
}

fn french(v: &Verdict) -> String {
    let fr = |x: f64, k: usize| num_in(Lang::Fr, x, k);
    let kn = |n: f64| fr(n / 1e3, 3);
    let (d, u) = (&v.down, &v.up);
    // The core's first branch: one run has no statistics yet (its side is all zeros).
    if *d == Side::default() || *u == Side::default() {
        return "Pas encore une seule boucle moyennée dans les deux sens\u{a0}: continuez à voler."
            .into();
    }
    let (md, mu) = (d.mean_traction_n, u.mean_traction_n);
    let after = if d.cycles == u.cycles {
        format!("Après {} dans chaque sens", loops(v.loops, ""))
    } else {
        format!(
            "Après {} et {}",
            loops(d.cycles, "descendante"),
            loops(u.cycles, "montante")
        )
    };
    let swing = format!(
        "la traction varie de {}\u{a0}% de la moyenne pour les boucles descendantes, contre {}\u{a0}% pour les montantes",
        fr(d.amplitude_pct, 0),
        fr(u.amplitude_pct, 0)
    );
    match v.standard_error_pct {
        None => format!(
            "{after}\u{a0}: trop peu de boucles pour juger (il en faut deux dans chaque sens)\u{a0}; boucles descendantes {}\u{a0}kN, boucles montantes {}\u{a0}kN.",
            kn(md),
            kn(mu)
        ),
        Some(se) if !v.distinguishable => {
            let k = decimals_for(se);
            format!(
                "{after}\u{a0}: impossible pour l'instant de départager les boucles descendantes et les montantes ({} contre {}\u{a0}kN, un écart de {}\u{a0}% ± {}\u{a0}%, dans la limite de deux fois son incertitude)\u{a0}; {swing}.",
                kn(md),
                kn(mu),
                fr(v.difference_pct, k),
                fr(se, k)
            )
        }
        Some(se) => {
            let k = decimals_for(se);
            let diff = v.difference_pct;
            let (win, lose, pct, mw, ml, del_w, del_l) = if diff > 0.0 {
                ("descendantes", "montantes", diff, md, mu, d.del_n, u.del_n)
            } else {
                let pct = (mu / md - 1.0) * 100.0;
                ("montantes", "descendantes", pct, mu, md, u.del_n, d.del_n)
            };
            let se_w = se * pct.abs() / diff.abs();
            let fatigue = if del_w > 0.0 && del_l > 0.0 {
                let p = (del_w / del_l - 1.0) * 100.0;
                format!(
                    "\u{a0}; leurs lignes subissent une charge de fatigue plus {} de {}\u{a0}% (charge équivalente d'endommagement {} contre {}\u{a0}kN)",
                    if p >= 0.0 { "forte" } else { "faible" },
                    fr(p.abs(), 1),
                    fr(del_w / 1e3, 3),
                    fr(del_l / 1e3, 3)
                )
            } else {
                String::new()
            };
            format!(
                "{after}\u{a0}: les boucles {win} tirent {}\u{a0}% ± {}\u{a0}% de plus que les boucles {lose} ({} contre {}\u{a0}kN){fatigue}\u{a0}; {swing}.",
                fr(pct, k),
                fr(se_w, k),
                kn(mw),
                kn(ml)
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::params::check::numbers;
    use super::*;
    use crate::sim::compare::verdict;
    use crate::sim::PhaseStats;

    fn stats(mean: f64, se: f64, amp: f64, cycles: usize, del: f64) -> PhaseStats {
        PhaseStats {
            mean_n: mean,
            max_n: mean,
            min_n: mean,
            amplitude_n: 0.0,
            amplitude_pct: amp,
            period_s: 10.0,
            cycles,
            loop_mean_sd_n: se * (cycles as f64).sqrt(),
            standard_error_n: se,
            del_n: del,
            rainflow_cycles: 0.0,
        }
    }

    /// The verdicts of every branch of `compare::verdict`.
    fn cases() -> Vec<Verdict> {
        vec![
            // Not a single loop in one direction.
            verdict(None, Some(&stats(1702.0, 0.0, 90.0, 3, 0.0))),
            verdict(Some(&stats(1702.0, 0.0, 90.0, 3, 0.0)), None),
            // Too few loops (one run has a single loop), unequal counts.
            verdict(
                Some(&stats(1700.0, 0.0, 80.0, 1, 0.0)),
                Some(&stats(1702.0, 0.0, 90.0, 3, 0.0)),
            ),
            // Too few loops, one each.
            verdict(
                Some(&stats(1700.0, 0.0, 80.0, 1, 0.0)),
                Some(&stats(1702.0, 0.0, 90.0, 1, 0.0)),
            ),
            // Undecided, with a negative difference.
            verdict(
                Some(&stats(1700.0, 3.0, 80.0, 10, 0.0)),
                Some(&stats(1702.0, 3.0, 90.0, 10, 0.0)),
            ),
            // Down pulls more, no fatigue load.
            verdict(
                Some(&stats(1711.0, 0.3, 85.2, 42, 0.0)),
                Some(&stats(1706.0, 0.4, 104.9, 42, 0.0)),
            ),
            // Down pulls more and tires the lines more.
            verdict(
                Some(&stats(1711.0, 0.1, 80.0, 20, 540.0)),
                Some(&stats(1706.0, 0.1, 80.0, 20, 500.0)),
            ),
            // Up pulls more, unequal loop counts, lower fatigue load.
            verdict(
                Some(&stats(1700.0, 0.1, 80.0, 10, 600.0)),
                Some(&stats(1717.0, 0.1, 90.0, 11, 500.0)),
            ),
            // Up pulls more with a tiny standard error (six decimals) and higher fatigue.
            verdict(
                Some(&stats(1700.0, 1e-6, 80.0, 2, 400.0)),
                Some(&stats(1717.0, 1e-6, 90.0, 2, 500.0)),
            ),
        ]
    }

    #[test]
    fn english_is_the_core_s_sentence() {
        for v in cases() {
            assert_eq!(verdict_text_in(Lang::En, &v), v.verdict);
        }
        super::super::set_lang(Lang::En);
        let v = &cases()[5];
        assert_eq!(verdict_text(v), v.verdict);
        assert_eq!(
            verdict_text(v),
            "After 42 loops each: down-loops pull 0.293 % ± 0.029 % more than up-loops (1.711 vs 1.706 kN); their traction swings by 85 % vs 105 % of the mean."
        );
    }

    #[test]
    fn french_carries_the_same_numbers_with_commas_and_no_english() {
        for v in cases() {
            let fr = verdict_text_in(Lang::Fr, &v);
            let want: Vec<String> = numbers(&v.verdict)
                .into_iter()
                .map(|n| n.replace('.', ","))
                .collect();
            assert_eq!(numbers(&fr), want, "\n{}\n{fr}", v.verdict);
            for word in [
                "loop",
                "pull",
                "after",
                "vs",
                "mean ",
                "swing",
                "fatigue load",
                " more",
            ] {
                assert!(!fr.to_lowercase().contains(word), "{word:?} in «{fr}»");
            }
            assert!(
                fr.matches('.').count() == 1 && fr.ends_with('.'),
                "one sentence, decimal commas: {fr}"
            );
            let faults = super::super::params::french_typography_faults(&fr);
            assert!(faults.is_empty(), "{faults:?}");
        }
    }

    #[test]
    fn french_names_the_same_winner() {
        let texts: Vec<String> = cases()
            .iter()
            .map(|v| verdict_text_in(Lang::Fr, v))
            .collect();
        assert!(texts[0].starts_with("Pas encore une seule boucle"));
        assert!(
            texts[2]
                .starts_with("Après 1 boucle descendante et 3 boucles montantes\u{a0}: trop peu"),
            "{}",
            texts[2]
        );
        assert!(
            texts[3].starts_with("Après 1 boucle dans chaque sens\u{a0}:"),
            "{}",
            texts[3]
        );
        assert!(texts[4].contains("impossible pour l'instant de départager"));
        assert!(texts[4].contains("-0,12\u{a0}%"), "{}", texts[4]);
        assert_eq!(
            texts[5],
            "Après 42 boucles dans chaque sens\u{a0}: les boucles descendantes tirent 0,293\u{a0}% ± 0,029\u{a0}% de plus que les boucles montantes (1,711 contre 1,706\u{a0}kN)\u{a0}; la traction varie de 85\u{a0}% de la moyenne pour les boucles descendantes, contre 105\u{a0}% pour les montantes."
        );
        assert!(
            texts[6].contains("leurs lignes subissent une charge de fatigue plus forte de 8,0\u{a0}% (charge équivalente d'endommagement 0,540 contre 0,500\u{a0}kN)"),
            "{}",
            texts[6]
        );
        assert!(texts[7].starts_with("Après 10 boucles descendantes et 11 boucles montantes\u{a0}: les boucles montantes tirent 1,00"), "{}", texts[7]);
        assert!(
            texts[7].contains("plus faible de 16,7\u{a0}%"),
            "{}",
            texts[7]
        );
        assert!(
            texts[8].contains("plus forte de 25,0\u{a0}%"),
            "{}",
            texts[8]
        );
    }
}
