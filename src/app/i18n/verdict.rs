//! The Compare tab's down/up verdict in the page's language, worded from the core's typed
//! [`Verdict`] (its [`Outcome`] and the two sides' numbers) with the same decimals as the
//! CLI's English ([`Verdict::english`]). English and French are both catalogue templates;
//! the tests check that the English is the CLI's sentence, word for word.

use super::{fill, lang, num_in, Lang};
use crate::sim::compare::{article, Outcome, Quantity, Verdict};
use crate::sim::Direction;

crate::catalogue! {
    /// Messages of the down/up verdict.
    pub enum Vd {
        NoLoops => "Not a single loop averaged in both directions yet: keep flying.",
            "Pas encore une seule boucle moyennée dans les deux sens\u{a0}: continuez à voler.";
        AfterOneEach => "After {n} loop each", "Après {n} boucle dans chaque sens";
        AfterEach => "After {n} loops each", "Après {n} boucles dans chaque sens";
        AfterBoth => "After {down} and {up}", "Après {down} et {up}";
        // The English counts keep the plural after 1, as the CLI writes them.
        DownLoopsOne => "{n} down-loops", "{n} boucle descendante";
        DownLoops => "{n} down-loops", "{n} boucles descendantes";
        UpLoopsOne => "{n} up-loops", "{n} boucle montante";
        UpLoops => "{n} up-loops", "{n} boucles montantes";
        TooFew => "{after}: too few loops to judge (two in each direction are needed); down-loops {down} kN, up-loops {up} kN.",
            "{after}\u{a0}: trop peu de boucles pour juger (il en faut deux dans chaque sens)\u{a0}; boucles descendantes {down}\u{a0}kN, boucles montantes {up}\u{a0}kN.";
        Undecided => "{after}: down-loops and up-loops cannot be told apart yet ({down} vs {up} kN, a difference of {diff} % ± {se} %, within twice its uncertainty); {swing}.",
            "{after}\u{a0}: impossible pour l'instant de départager les boucles descendantes et les montantes ({down} contre {up}\u{a0}kN, un écart de {diff}\u{a0}% ± {se}\u{a0}%, dans la limite de deux fois son incertitude)\u{a0}; {swing}.";
        Pulls => "{after}: {win} pull {pct} % ± {se} % more than {lose} ({mw} vs {ml} kN){fatigue}; {swing}.",
            "{after}\u{a0}: les {win} tirent {pct}\u{a0}% ± {se}\u{a0}% de plus que les {lose} ({mw} contre {ml}\u{a0}kN){fatigue}\u{a0}; {swing}.";
        Down => "down-loops", "boucles descendantes";
        Up => "up-loops", "boucles montantes";
        // English says "a 12 %" but "an 8 %" ([`article`]); French has one form.
        FatigueA => "; its lines see a {pct} % {more} fatigue load (damage-equivalent load {w} vs {l} kN)",
            "\u{a0}; leurs lignes subissent une charge de fatigue plus {more} de {pct}\u{a0}% (charge équivalente d'endommagement {w} contre {l}\u{a0}kN)";
        FatigueAn => "; its lines see an {pct} % {more} fatigue load (damage-equivalent load {w} vs {l} kN)",
            "\u{a0}; leurs lignes subissent une charge de fatigue plus {more} de {pct}\u{a0}% (charge équivalente d'endommagement {w} contre {l}\u{a0}kN)";
        Higher => "higher", "forte";
        Lower => "lower", "faible";
        KeyPulls => "{win} pull {pct} % more than {lose}", "les {win} tirent {pct}\u{a0}% de plus que les {lose}";
        KeyPullsLittle => "{win} pull only {pct} % more than {lose}", "les {win} ne tirent que {pct}\u{a0}% de plus que les {lose}";
        KeyTireLess => "their lines tire {pct} % less", "leurs lignes se fatiguent {pct}\u{a0}% moins";
        KeyTireMore => "their lines tire {pct} % more", "leurs lignes se fatiguent {pct}\u{a0}% plus";
        KeySwingsLess => "their traction swings less ({w} % against {l} % of the mean)",
            "leur traction varie moins ({w}\u{a0}% contre {l}\u{a0}% de la moyenne)";
        KeySwingsMore => "their traction swings more ({w} % against {l} % of the mean)",
            "leur traction varie plus ({w}\u{a0}% contre {l}\u{a0}% de la moyenne)";
        KeyUndecided => "down-loops and up-loops cannot be told apart yet: keep flying",
            "impossible pour l'instant de départager les boucles descendantes et les montantes\u{a0}: continuez à voler";
        KeyJoin => "; ", "\u{a0}; ";
        Swing => "their traction swings by {down} % vs {up} % of the mean",
            "la traction varie de {down}\u{a0}% de la moyenne pour les boucles descendantes, contre {up}\u{a0}% pour les montantes";

        // The same verdicts on the forward pull at the ship (the wind not from astern).
        TooFewFwd => "{after}: too few loops to judge (two in each direction are needed); down-loops {down} kN forward, up-loops {up} kN forward.",
            "{after}\u{a0}: trop peu de boucles pour juger (il en faut deux dans chaque sens)\u{a0}; boucles descendantes {down}\u{a0}kN vers l'avant, boucles montantes {up}\u{a0}kN vers l'avant.";
        UndecidedFwd => "{after}: down-loops and up-loops cannot be told apart yet ({down} vs {up} kN forward, a difference of {diff} % ± {se} %, within twice its uncertainty); {swing}.",
            "{after}\u{a0}: impossible pour l'instant de départager les boucles descendantes et les montantes ({down} contre {up}\u{a0}kN vers l'avant, un écart de {diff}\u{a0}% ± {se}\u{a0}%, dans la limite de deux fois son incertitude)\u{a0}; {swing}.";
        PullsFwd => "{after}: {win} push the ship forward {pct} % ± {se} % more than {lose} ({mw} vs {ml} kN forward){fatigue}; {swing}.",
            "{after}\u{a0}: les {win} tirent le navire vers l'avant {pct}\u{a0}% ± {se}\u{a0}% de plus que les {lose} ({mw} contre {ml}\u{a0}kN vers l'avant){fatigue}\u{a0}; {swing}.";
        KeyPullsFwd => "{win} give {pct} % more forward pull than {lose}",
            "les {win} donnent {pct}\u{a0}% de traction vers l'avant de plus que les {lose}";
        KeyPullsLittleFwd => "{win} give only {pct} % more forward pull than {lose}",
            "les {win} ne donnent que {pct}\u{a0}% de traction vers l'avant de plus que les {lose}";
        KeySwingsLessFwd => "their forward pull swings less ({w} % against {l} % of the mean)",
            "leur traction vers l'avant varie moins ({w}\u{a0}% contre {l}\u{a0}% de la moyenne)";
        KeySwingsMoreFwd => "their forward pull swings more ({w} % against {l} % of the mean)",
            "leur traction vers l'avant varie plus ({w}\u{a0}% contre {l}\u{a0}% de la moyenne)";
        KeyUndecidedFwd => "the forward pull of down-loops and up-loops cannot be told apart yet: keep flying",
            "impossible pour l'instant de départager la traction vers l'avant des boucles descendantes et celle des montantes\u{a0}: continuez à voler";
        SwingFwd => "their forward pull swings by {down} % vs {up} % of the mean",
            "la traction vers l'avant varie de {down}\u{a0}% de la moyenne pour les boucles descendantes, contre {up}\u{a0}% pour les montantes";
    }
}

/// `v`'s verdict in the current language.
pub fn verdict_text(v: &Verdict) -> String {
    verdict_text_in(lang(), v)
}

/// `v`'s verdict in `lang`.
pub fn verdict_text_in(lang: Lang, v: &Verdict) -> String {
    let t = |m: Vd| m.text_in(lang);
    let n = |x: f64, k: usize| num_in(lang, x, k);
    let kn = |newtons: f64| n(newtons / 1e3, 3);
    let (d, u) = (&v.down, &v.up);
    let count =
        |k: usize, one: Vd, many: Vd| fill(t(if k == 1 { one } else { many }), &[("n", &k)]);
    let after = if d.cycles == u.cycles {
        count(v.loops, Vd::AfterOneEach, Vd::AfterEach)
    } else {
        fill(
            t(Vd::AfterBoth),
            &[
                ("down", &count(d.cycles, Vd::DownLoopsOne, Vd::DownLoops)),
                ("up", &count(u.cycles, Vd::UpLoopsOne, Vd::UpLoops)),
            ],
        )
    };
    let forward = v.quantity == Quantity::Forward;
    // The forward pull's templates, or the traction's (the paper's, full downwind).
    let pick = |traction: Vd, fwd: Vd| if forward { fwd } else { traction };
    let swing = fill(
        t(pick(Vd::Swing, Vd::SwingFwd)),
        &[
            ("down", &n(d.amplitude_pct, 0)),
            ("up", &n(u.amplitude_pct, 0)),
        ],
    );
    let k = v.decimals();
    match v.outcome {
        Outcome::NoLoops => t(Vd::NoLoops).into(),
        Outcome::TooFewLoops => fill(
            t(pick(Vd::TooFew, Vd::TooFewFwd)),
            &[
                ("after", &after),
                ("down", &kn(d.mean_traction_n)),
                ("up", &kn(u.mean_traction_n)),
            ],
        ),
        Outcome::Undecided => fill(
            t(pick(Vd::Undecided, Vd::UndecidedFwd)),
            &[
                ("after", &after),
                ("down", &kn(d.mean_traction_n)),
                ("up", &kn(u.mean_traction_n)),
                ("diff", &n(v.difference_pct, k)),
                ("se", &n(v.standard_error_pct.unwrap_or(0.0), k)),
                ("swing", &swing),
            ],
        ),
        Outcome::Pulls {
            winner,
            margin_pct,
            margin_se_pct,
            fatigue_pct,
        } => {
            let (win, lose, w, l) = match winner {
                Direction::Down => (Vd::Down, Vd::Up, d, u),
                Direction::Up => (Vd::Up, Vd::Down, u, d),
            };
            let fatigue = fatigue_pct.map_or(String::new(), |p| {
                let pct = n(p.abs(), 1);
                let form = if article(&num_in(Lang::En, p.abs(), 1)) == "an" {
                    Vd::FatigueAn
                } else {
                    Vd::FatigueA
                };
                fill(
                    t(form),
                    &[
                        ("pct", &pct),
                        ("more", &t(if p >= 0.0 { Vd::Higher } else { Vd::Lower })),
                        ("w", &kn(w.del_n)),
                        ("l", &kn(l.del_n)),
                    ],
                )
            });
            fill(
                t(pick(Vd::Pulls, Vd::PullsFwd)),
                &[
                    ("after", &after),
                    ("win", &t(win)),
                    ("lose", &t(lose)),
                    ("pct", &n(margin_pct, k)),
                    ("se", &n(margin_se_pct, k)),
                    ("mw", &kn(w.mean_traction_n)),
                    ("ml", &kn(l.mean_traction_n)),
                    ("fatigue", &fatigue),
                    ("swing", &swing),
                ],
            )
        }
    }
}

/// `x` with two significant digits (0.27, 1.0, 18), for the verdict's key message: a class
/// reads the size of an effect, the precise figure with its uncertainty follows.
fn two_digits(lang: Lang, x: f64) -> String {
    let decimals = if x.abs() > 0.0 && x.is_finite() {
        (1.0 - x.abs().log10().floor()).clamp(0.0, 6.0) as usize
    } else {
        0
    };
    num_in(lang, x, decimals)
}

/// The verdict's key message in the current language (None before there is one): which
/// direction pulls more and by how little or how much, then what it costs in line fatigue
/// and swing, with two significant digits.
pub fn key_message(v: &Verdict) -> Option<String> {
    key_message_in(lang(), v)
}

/// [`key_message`] in `lang`.
pub fn key_message_in(lang: Lang, v: &Verdict) -> Option<String> {
    let t = |m: Vd| m.text_in(lang);
    // Off downwind the sides hold the forward pull: the headline names it, as the verdict
    // below it and the plot's title do.
    let forward = v.quantity == Quantity::Forward;
    let pick = |traction: Vd, fwd: Vd| if forward { fwd } else { traction };
    let body = match v.outcome {
        Outcome::NoLoops | Outcome::TooFewLoops => return None,
        Outcome::Undecided => t(pick(Vd::KeyUndecided, Vd::KeyUndecidedFwd)).to_string(),
        Outcome::Pulls {
            winner,
            margin_pct,
            fatigue_pct,
            ..
        } => {
            let (win, lose, w, l) = match winner {
                Direction::Down => (Vd::Down, Vd::Up, &v.down, &v.up),
                Direction::Up => (Vd::Up, Vd::Down, &v.up, &v.down),
            };
            // Under 1 %: a gain a class should see as small beside the swing.
            let pulls = if margin_pct < 1.0 {
                pick(Vd::KeyPullsLittle, Vd::KeyPullsLittleFwd)
            } else {
                pick(Vd::KeyPulls, Vd::KeyPullsFwd)
            };
            let mut parts = vec![fill(
                t(pulls),
                &[
                    ("win", &t(win)),
                    ("lose", &t(lose)),
                    ("pct", &two_digits(lang, margin_pct)),
                ],
            )];
            if let Some(p) = fatigue_pct.filter(|p| p.abs() >= 0.05) {
                let m = if p < 0.0 {
                    Vd::KeyTireLess
                } else {
                    Vd::KeyTireMore
                };
                parts.push(fill(t(m), &[("pct", &two_digits(lang, p.abs()))]));
            }
            let (wa, la) = (w.amplitude_pct.round(), l.amplitude_pct.round());
            if wa != la {
                let m = if wa < la {
                    pick(Vd::KeySwingsLess, Vd::KeySwingsLessFwd)
                } else {
                    pick(Vd::KeySwingsMore, Vd::KeySwingsMoreFwd)
                };
                parts.push(fill(
                    t(m),
                    &[("w", &num_in(lang, wa, 0)), ("l", &num_in(lang, la, 0))],
                ));
            }
            parts.join(t(Vd::KeyJoin))
        }
    };
    let mut c = body.chars();
    let first = c.next().map(|f| f.to_uppercase().collect::<String>());
    Some(format!("{}{}.", first.unwrap_or_default(), c.as_str()))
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
            // Up pulls more with a much lower fatigue load.
            verdict(
                Some(&stats(1700.0, 0.1, 80.0, 2, 1800.0)),
                Some(&stats(1717.0, 0.1, 90.0, 2, 1000.0)),
            ),
        ]
    }

    /// The French of [`cases`] as the page wrote it before the verdict was data.
    const FRENCH: [&str; 10] = [
        "Pas encore une seule boucle moyennée dans les deux sens\u{a0}: continuez à voler.",
        "Pas encore une seule boucle moyennée dans les deux sens\u{a0}: continuez à voler.",
        "Après 1 boucle descendante et 3 boucles montantes\u{a0}: trop peu de boucles pour juger (il en faut deux dans chaque sens)\u{a0}; boucles descendantes 1,700\u{a0}kN, boucles montantes 1,702\u{a0}kN.",
        "Après 1 boucle dans chaque sens\u{a0}: trop peu de boucles pour juger (il en faut deux dans chaque sens)\u{a0}; boucles descendantes 1,700\u{a0}kN, boucles montantes 1,702\u{a0}kN.",
        "Après 10 boucles dans chaque sens\u{a0}: impossible pour l'instant de départager les boucles descendantes et les montantes (1,700 contre 1,702\u{a0}kN, un écart de -0,12\u{a0}% ± 0,25\u{a0}%, dans la limite de deux fois son incertitude)\u{a0}; la traction varie de 80\u{a0}% de la moyenne pour les boucles descendantes, contre 90\u{a0}% pour les montantes.",
        "Après 42 boucles dans chaque sens\u{a0}: les boucles descendantes tirent 0,293\u{a0}% ± 0,029\u{a0}% de plus que les boucles montantes (1,711 contre 1,706\u{a0}kN)\u{a0}; la traction varie de 85\u{a0}% de la moyenne pour les boucles descendantes, contre 105\u{a0}% pour les montantes.",
        "Après 20 boucles dans chaque sens\u{a0}: les boucles descendantes tirent 0,2931\u{a0}% ± 0,0083\u{a0}% de plus que les boucles montantes (1,711 contre 1,706\u{a0}kN)\u{a0}; leurs lignes subissent une charge de fatigue plus forte de 8,0\u{a0}% (charge équivalente d'endommagement 0,540 contre 0,500\u{a0}kN)\u{a0}; la traction varie de 80\u{a0}% de la moyenne pour les boucles descendantes, contre 80\u{a0}% pour les montantes.",
        "Après 10 boucles descendantes et 11 boucles montantes\u{a0}: les boucles montantes tirent 1,0000\u{a0}% ± 0,0083\u{a0}% de plus que les boucles descendantes (1,717 contre 1,700\u{a0}kN)\u{a0}; leurs lignes subissent une charge de fatigue plus faible de 16,7\u{a0}% (charge équivalente d'endommagement 0,500 contre 0,600\u{a0}kN)\u{a0}; la traction varie de 80\u{a0}% de la moyenne pour les boucles descendantes, contre 90\u{a0}% pour les montantes.",
        "Après 2 boucles dans chaque sens\u{a0}: les boucles montantes tirent 1,000000\u{a0}% ± 0,000000\u{a0}% de plus que les boucles descendantes (1,717 contre 1,700\u{a0}kN)\u{a0}; leurs lignes subissent une charge de fatigue plus forte de 25,0\u{a0}% (charge équivalente d'endommagement 0,500 contre 0,400\u{a0}kN)\u{a0}; la traction varie de 80\u{a0}% de la moyenne pour les boucles descendantes, contre 90\u{a0}% pour les montantes.",
        "Après 2 boucles dans chaque sens\u{a0}: les boucles montantes tirent 1,0000\u{a0}% ± 0,0083\u{a0}% de plus que les boucles descendantes (1,717 contre 1,700\u{a0}kN)\u{a0}; leurs lignes subissent une charge de fatigue plus faible de 44,4\u{a0}% (charge équivalente d'endommagement 1,000 contre 1,800\u{a0}kN)\u{a0}; la traction varie de 80\u{a0}% de la moyenne pour les boucles descendantes, contre 90\u{a0}% pour les montantes.",
    ];

    /// The English of [`cases`] as the CLI writes it (`tests/facts.rs` pins the same).
    const ENGLISH: [&str; 10] = [
        "Not a single loop averaged in both directions yet: keep flying.",
        "Not a single loop averaged in both directions yet: keep flying.",
        "After 1 down-loops and 3 up-loops: too few loops to judge (two in each direction are needed); down-loops 1.700 kN, up-loops 1.702 kN.",
        "After 1 loop each: too few loops to judge (two in each direction are needed); down-loops 1.700 kN, up-loops 1.702 kN.",
        "After 10 loops each: down-loops and up-loops cannot be told apart yet (1.700 vs 1.702 kN, a difference of -0.12 % ± 0.25 %, within twice its uncertainty); their traction swings by 80 % vs 90 % of the mean.",
        "After 42 loops each: down-loops pull 0.293 % ± 0.029 % more than up-loops (1.711 vs 1.706 kN); their traction swings by 85 % vs 105 % of the mean.",
        "After 20 loops each: down-loops pull 0.2931 % ± 0.0083 % more than up-loops (1.711 vs 1.706 kN); its lines see an 8.0 % higher fatigue load (damage-equivalent load 0.540 vs 0.500 kN); their traction swings by 80 % vs 80 % of the mean.",
        "After 10 down-loops and 11 up-loops: up-loops pull 1.0000 % ± 0.0083 % more than down-loops (1.717 vs 1.700 kN); its lines see a 16.7 % lower fatigue load (damage-equivalent load 0.500 vs 0.600 kN); their traction swings by 80 % vs 90 % of the mean.",
        "After 2 loops each: up-loops pull 1.000000 % ± 0.000000 % more than down-loops (1.717 vs 1.700 kN); its lines see a 25.0 % higher fatigue load (damage-equivalent load 0.500 vs 0.400 kN); their traction swings by 80 % vs 90 % of the mean.",
        "After 2 loops each: up-loops pull 1.0000 % ± 0.0083 % more than down-loops (1.717 vs 1.700 kN); its lines see a 44.4 % lower fatigue load (damage-equivalent load 1.000 vs 1.800 kN); their traction swings by 80 % vs 90 % of the mean.",
    ];

    /// [`cases`] as verdicts on the forward pull (the wind off the stern).
    fn forward_cases() -> Vec<Verdict> {
        cases()
            .into_iter()
            .map(|v| Verdict {
                quantity: Quantity::Forward,
                ..v
            })
            .collect()
    }

    #[test]
    fn the_forward_pull_is_worded_as_the_cli_words_it_in_both_languages() {
        for v in forward_cases() {
            assert_eq!(verdict_text_in(Lang::En, &v), v.english());
            let fr = verdict_text_in(Lang::Fr, &v);
            if v.outcome != Outcome::NoLoops {
                assert!(v.english().contains("forward"), "{}", v.english());
                assert!(fr.contains("vers l'avant"), "{fr}");
            }
            let want: Vec<String> = numbers(&v.english())
                .into_iter()
                .map(|n| n.replace('.', ","))
                .collect();
            assert_eq!(numbers(&fr), want, "\n{}\n{fr}", v.english());
            let faults = super::super::params::french_typography_faults(&fr);
            assert!(faults.is_empty(), "{faults:?}");
        }
        // Full downwind the words are the traction's, as before.
        let fwd = verdict_text_in(Lang::En, &forward_cases()[5]);
        assert_eq!(
            fwd,
            "After 42 loops each: down-loops push the ship forward 0.293 % ± 0.029 % more than up-loops (1.711 vs 1.706 kN forward); their forward pull swings by 85 % vs 105 % of the mean."
        );
        assert_ne!(fwd, verdict_text_in(Lang::En, &cases()[5]));
    }

    #[test]
    fn both_languages_keep_their_words() {
        for (v, (en, fr)) in cases().iter().zip(ENGLISH.iter().zip(FRENCH)) {
            assert_eq!(verdict_text_in(Lang::En, v), *en);
            assert_eq!(v.english(), *en);
            assert_eq!(verdict_text_in(Lang::Fr, v), fr);
        }
    }

    #[test]
    fn the_key_message_leads_with_two_digits() {
        // The CLI's 1000 s compare: 0.26918 % ± 0.00061 %, DEL 1.077 vs 1.309 kN.
        let v = verdict(
            Some(&stats(1710.8, 0.004, 85.2, 115, 1077.0)),
            Some(&stats(1706.2, 0.004, 104.9, 113, 1309.0)),
        );
        assert_eq!(
            key_message_in(Lang::En, &v).as_deref(),
            Some("Down-loops pull only 0.27 % more than up-loops; their lines tire 18 % less; their traction swings less (85 % against 105 % of the mean).")
        );
        let fr = key_message_in(Lang::Fr, &v).unwrap();
        assert!(
            fr.starts_with("Les boucles descendantes ne tirent que 0,27\u{a0}%"),
            "{fr}"
        );
        assert_eq!(key_message_in(Lang::En, &cases()[0]), None);
        assert_eq!(
            key_message_in(Lang::En, &cases()[7]).as_deref(),
            Some("Up-loops pull 1.0 % more than down-loops; their lines tire 17 % less; their traction swings more (90 % against 80 % of the mean).")
        );
        assert_eq!(two_digits(Lang::En, 0.0006123), "0.00061");
        assert_eq!(two_digits(Lang::En, 17.7), "18");
    }

    #[test]
    fn english_is_the_core_s_sentence() {
        for v in cases() {
            assert_eq!(verdict_text_in(Lang::En, &v), v.english());
        }
        super::super::set_lang(Lang::En);
        let v = &cases()[5];
        assert_eq!(verdict_text(v), v.english());
        assert_eq!(
            verdict_text(v),
            "After 42 loops each: down-loops pull 0.293 % ± 0.029 % more than up-loops (1.711 vs 1.706 kN); their traction swings by 85 % vs 105 % of the mean."
        );
    }

    #[test]
    fn french_carries_the_same_numbers_with_commas_and_no_english() {
        for v in cases() {
            let fr = verdict_text_in(Lang::Fr, &v);
            let want: Vec<String> = numbers(&v.english())
                .into_iter()
                .map(|n| n.replace('.', ","))
                .collect();
            assert_eq!(numbers(&fr), want, "\n{}\n{fr}", v.english());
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
