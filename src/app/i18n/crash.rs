//! The crash explanation in the page's language: what happened (with the time), the likely
//! cause ([`CrashCause`], read off the figure's size by [`crate::sim::crash_cause`]) and
//! what to change, plus what the kite did ([`CrashReason`], the check of the core that
//! stopped the run, with its number). The cause is a likely one (the thresholds explain a
//! crash, they never change a run), so the heading states only the fact and the cause
//! sentence starts "Likely cause". The reason's English is the CLI's word for word
//! ([`Crash::reason_english`]; the tests compare them).

use super::{lang, num_in, Lang};
use crate::sim::{Crash, CrashCause, CrashReason};

crate::catalogue! {
    /// Messages of the crash explanation.
    pub enum Cr {
        What => "The kite crashed at {t} s", "Le cerf-volant s'est écrasé à {t} s";
        WhatStart => "The run stopped at the start (t = {t} s)", "Le vol s'est arrêté dès le départ (t = {t} s)";
        WhyTooLittleWind => "Likely cause: too little wind. Below about {min} m/s the kite cannot fly fast enough across the wind to stay in the air; the autopilot is not to blame.",
            "Cause probable\u{a0}: pas assez de vent. En dessous d'environ {min}\u{a0}m/s le cerf-volant ne peut pas traverser le vent assez vite pour rester en l'air\u{a0}; le pilote automatique n'y est pour rien.";
        TryTooLittleWind => "Try a stronger wind: {min} m/s or more.",
            "Essayez un vent plus fort\u{a0}: {min}\u{a0}m/s ou plus.";
        WhyTooLittleApparentWind => "Likely cause: too little apparent wind. The ship runs with the wind at {ship} m/s, so at the figure's height the kite meets only {apparent} m/s of the {true} m/s that blows there. Below about {least} m/s the kite cannot fly fast enough across the wind to stay in the air; the autopilot is not to blame.",
            "Cause probable\u{a0}: pas assez de vent apparent. Le navire avance dans le sens du vent à {ship}\u{a0}m/s\u{a0}: à la hauteur de la figure, le cerf-volant ne reçoit que {apparent}\u{a0}m/s des {true}\u{a0}m/s qui y soufflent. En dessous d'environ {least}\u{a0}m/s il ne peut pas traverser le vent assez vite pour rester en l'air\u{a0}; le pilote automatique n'y est pour rien.";
        TryTooLittleApparentWind => "Try a slower ship, a stronger wind, or a wind from further ahead (a larger wind angle), so that the apparent wind reaches {least} m/s or more.",
            "Essayez un navire plus lent, un vent plus fort, ou un vent venant davantage de l'avant (un angle de vent plus grand), pour que le vent apparent atteigne {least}\u{a0}m/s ou plus.";
        CauseTooLittleWind => "likely cause: too little wind", "cause probable\u{a0}: pas assez de vent";
        CauseTooLittleApparentWind => "likely cause: too little apparent wind, {apparent} m/s over a ship running with the wind",
            "cause probable\u{a0}: pas assez de vent apparent, {apparent}\u{a0}m/s sur un navire qui avance dans le sens du vent";
        CauseSpunTooFast => "likely cause: the kite spun so fast that its drag turned negative",
            "cause probable\u{a0}: le cerf-volant a tourné si vite que sa traînée est devenue négative";
        CauseTooLow => "likely cause: the figure is too low", "cause probable\u{a0}: la figure est trop basse";
        CauseTooLarge => "likely cause: the figure is too large", "cause probable\u{a0}: la figure est trop grande";
        CauseTooTight => "likely cause: the figure is too tight", "cause probable\u{a0}: la figure est trop serrée";
        CauseOther => "likely cause: the autopilot lost the figure", "cause probable\u{a0}: le pilote automatique a perdu la figure";
        CauseStart => "the run could not start", "le vol n'a pas pu partir";
        Jumped => "the integration blew up: the colatitude jumped past 180° in one step (to {theta}° once wrapped to 0°–180°)",
            "le calcul a divergé\u{a0}: la colatitude a dépassé 180° en un seul pas (soit {theta}° une fois ramenée entre 0° et 180°)";
        WhyTooLow => "Likely cause: the figure is too low for this autopilot and wind. Its lowest point is so close to the horizon that a small miss takes the kite into the water.",
            "Cause probable\u{a0}: la figure est trop basse pour ce pilote automatique et ce vent. Son point le plus bas est si près de l'horizon que le moindre écart envoie le cerf-volant dans l'eau.";
        WhyTooLarge => "Likely cause: the figure is too large for this autopilot and wind. Its ends reach the edge of the wind window, where the kite runs out of wind and cannot be steered back.",
            "Cause probable\u{a0}: la figure est trop grande pour ce pilote automatique et ce vent. Ses extrémités atteignent le bord de la fenêtre de vent, où le cerf-volant manque de vent et ne peut plus être ramené.";
        WhyTooTight => "Likely cause: the figure is too tight for this autopilot and wind. Its turns are sharper than the autopilot can steer, so the kite overshot a turn and fell.",
            "Cause probable\u{a0}: la figure est trop serrée pour ce pilote automatique et ce vent. Ses virages sont plus brusques que ce que le pilote automatique sait diriger\u{a0}; le cerf-volant a manqué un virage et il est tombé.";
        WhyOther => "Likely cause: the autopilot lost the figure. The steering settings or the wind may not suit this figure.",
            "Cause probable\u{a0}: le pilote automatique a perdu la figure. Ses réglages ou le vent ne conviennent sans doute pas à cette figure.";
        WhyStart => "The kite could not fly from its starting point with these parameters.",
            "Le cerf-volant ne pouvait pas voler depuis son point de départ avec ces paramètres.";
        TryTooLow => "Try raising the figure above the horizon.",
            "Essayez de monter la figure plus haut au-dessus de l'horizon.";
        TryTooLarge => "Try a smaller figure, or move it towards downwind.",
            "Essayez une figure plus petite, ou rapprochez-la du plein vent arrière.";
        TryTooTight => "Try a wider or taller figure.",
            "Essayez une figure plus large ou plus haute.";
        TryOther => "Go back to the last settings that flew, or to the paper's.",
            "Revenez aux derniers réglages qui ont volé, ou à ceux de l'article.";
        TryStart => "Undo the last change, or press Reset All to go back to the paper's parameters.",
            "Annulez la dernière modification, ou appuyez sur Tout réinitialiser pour revenir aux paramètres de l'article.";
        Line => "kite crashed at t = {t} s: {reason}", "cerf-volant écrasé à t = {t} s : {reason}";
        AtStart => "at the start: {reason}", "au départ\u{a0}: {reason}";
        NonFiniteState => "the state became non-finite (numerical blow-up)",
            "l'état du calcul n'est plus un nombre fini (divergence numérique)";
        HitWater => "the kite hit the water (height {h} m)",
            "le cerf-volant a touché l'eau (hauteur {h}\u{a0}m)";
        LeftHemisphere => "the kite left the upper hemisphere (colatitude {theta}° ≥ 90°)",
            "le cerf-volant est sorti de l'hémisphère supérieur (colatitude {theta}° ≥ 90°)";
        OverZenith => "the kite passed over the zenith (colatitude ≤ 0°)",
            "le cerf-volant est passé par-dessus le zénith (colatitude ≤ 0°)";
        NonFiniteTraction => "the traction became non-finite", "la traction n'est plus un nombre fini";
        CoefficientsOutOfRange => "aerodynamic coefficients out of range (C_D ≤ 0): eq. 5's yaw-rate term left its range (yaw rate {rate} rad/s in an apparent wind of {wind} m/s)",
            "coefficients aérodynamiques hors domaine (C_D ≤ 0)\u{a0}: le terme de vitesse de lacet de l'éq. 5 est sorti de son domaine (vitesse de lacet {rate}\u{a0}rad/s dans un vent apparent de {wind}\u{a0}m/s)";
        WhySpunTooFast => "Likely cause: the autopilot lost the figure and the kite spun so fast that the paper's lift and drag formulas (eq. 5) gave negative drag, which no real kite has. The model is no longer valid there, so the run stops.",
            "Cause probable\u{a0}: le pilote automatique a perdu la figure et le cerf-volant a tourné si vite sur lui-même que les formules de portance et de traînée de l'article (éq. 5) ont donné une traînée négative, ce qu'aucun vrai cerf-volant n'a. Le modèle n'est plus valable là, le vol s'arrête donc.";
        WhyHandLow => "Likely cause: you were steering, and the kite flew down out of the wind window to the horizon, where it meets too little wind to stay up. The autopilot was off.",
            "Cause probable\u{a0}: vous pilotiez, et le cerf-volant est sorti de la fenêtre de vent par le bas, jusqu'à l'horizon, où il n'a plus assez de vent pour tenir en l'air. Le pilote automatique était coupé.";
        WhyHandTop => "Likely cause: you were steering, and the kite flew out of the wind window over its top (the zenith). The autopilot was off.",
            "Cause probable\u{a0}: vous pilotiez, et le cerf-volant est sorti de la fenêtre de vent par le haut (le zénith). Le pilote automatique était coupé.";
        WhyHandSpin => "Likely cause: you were steering, and the kite turned so hard for so long that it spun: the paper's drag formula (eq. 5) turned negative, so the run stops. The autopilot was off.",
            "Cause probable\u{a0}: vous pilotiez, et le cerf-volant a tourné si fort et si longtemps qu'il s'est mis à tournoyer\u{a0}: la formule de traînée de l'article (éq. 5) est devenue négative, le vol s'arrête donc. Le pilote automatique était coupé.";
        TryHand => "Steer back sooner: a short press turns the kite, a long one loops it, and it keeps turning until you steer the other way. Or switch \"Fly it yourself\" off and let the autopilot fly.",
            "Redressez plus tôt\u{a0}: un appui bref fait tourner le cerf-volant, un appui long lui fait faire une boucle, et il continue de tourner tant que vous ne braquez pas dans l'autre sens. Ou désactivez «\u{a0}Pilotez-le vous-même\u{a0}» et laissez voler le pilote automatique.";
        CauseFlownByHand => "likely cause: steered by hand out of the wind window",
            "cause probable\u{a0}: piloté à la main hors de la fenêtre de vent";
        TrySpunTooFast => "Go back to the last settings that flew, or place the figure closer to the apparent wind (a smaller offset).",
            "Revenez aux derniers réglages qui ont volé, ou placez la figure plus près du vent apparent (un décalage plus petit).";
    }
}

#[cfg(test)]
mod typography {
    use super::{Cr, Lang};

    #[test]
    fn french_typography() {
        for m in Cr::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
        }
    }
}

/// A crash explained in one language.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CrashText {
    /// What happened, with the time ("The kite crashed at 12.3 s").
    pub what: String,
    /// The likely cause, one sentence.
    pub why: String,
    /// What to change, one sentence.
    pub try_this: String,
    /// What the kite did, in this language ([`reason_text`]).
    pub reason: String,
}

/// The explanation of `crash` (whose likely cause is `cause`) in the current language.
pub fn crash_explanation(cause: CrashCause, crash: &Crash) -> CrashText {
    crash_explanation_in(lang(), cause, crash)
}

/// The explanation of `crash` in `lang`. A crash at t = 0 (the start itself was unusable,
/// which `crash_cause` calls [`CrashCause::Other`]) gets its own heading, cause and advice.
pub fn crash_explanation_in(lang: Lang, cause: CrashCause, crash: &Crash) -> CrashText {
    let start = crash.at_start && cause == CrashCause::Other;
    let t = num_in(lang, crash.time_s, 1);
    let what = if start { Cr::WhatStart } else { Cr::What };
    let min_wind = num_in(lang, crate::sim::crash::LOW_WIND_M_S, 0);
    let (mut apparent, mut true_wind, mut ship, mut least): (String, String, String, String) =
        Default::default();
    let (why, try_this) = match cause {
        _ if start => (Cr::WhyStart, Cr::TryStart),
        CrashCause::TooLittleWind => (Cr::WhyTooLittleWind, Cr::TryTooLittleWind),
        CrashCause::TooLittleApparentWind {
            apparent_m_s,
            true_m_s,
            ship_m_s,
            least_m_s,
        } => {
            apparent = num_in(lang, apparent_m_s, 1);
            true_wind = num_in(lang, true_m_s, 1);
            ship = num_in(lang, ship_m_s, 1);
            least = num_in(lang, least_m_s, 1);
            (Cr::WhyTooLittleApparentWind, Cr::TryTooLittleApparentWind)
        }
        CrashCause::TooLow => (Cr::WhyTooLow, Cr::TryTooLow),
        CrashCause::TooLarge => (Cr::WhyTooLarge, Cr::TryTooLarge),
        CrashCause::TooTight => (Cr::WhyTooTight, Cr::TryTooTight),
        CrashCause::SpunTooFast => (Cr::WhySpunTooFast, Cr::TrySpunTooFast),
        CrashCause::FlownByHand => match crash.reason {
            CrashReason::OverZenith => (Cr::WhyHandTop, Cr::TryHand),
            CrashReason::CoefficientsOutOfRange { .. } => (Cr::WhyHandSpin, Cr::TryHand),
            _ => (Cr::WhyHandLow, Cr::TryHand),
        },
        CrashCause::Other => (Cr::WhyOther, Cr::TryOther),
    };
    let words: [(&str, &dyn std::fmt::Display); 5] = [
        ("min", &min_wind),
        ("apparent", &apparent),
        ("true", &true_wind),
        ("ship", &ship),
        ("least", &least),
    ];
    CrashText {
        what: super::fill(what.text_in(lang), &[("t", &t)]),
        why: super::fill(why.text_in(lang), &words),
        try_this: super::fill(try_this.text_in(lang), &words),
        reason: reason_text_in(lang, crash),
    }
}

/// The likely cause of `crash` in a few words of the current language, for a sentence
/// that names it beside other things (the status sentence of a run paused by it).
pub fn cause_words(cause: CrashCause, crash: &Crash) -> String {
    cause_words_in(lang(), cause, crash)
}

/// [`cause_words`] in `lang`.
pub fn cause_words_in(lang: Lang, cause: CrashCause, crash: &Crash) -> String {
    let m = match cause {
        _ if crash.at_start && cause == CrashCause::Other => Cr::CauseStart,
        CrashCause::TooLittleWind => Cr::CauseTooLittleWind,
        CrashCause::TooLittleApparentWind { apparent_m_s, .. } => {
            return super::fill(
                Cr::CauseTooLittleApparentWind.text_in(lang),
                &[("apparent", &num_in(lang, apparent_m_s, 1))],
            )
        }
        CrashCause::SpunTooFast => Cr::CauseSpunTooFast,
        CrashCause::TooLow => Cr::CauseTooLow,
        CrashCause::TooLarge => Cr::CauseTooLarge,
        CrashCause::TooTight => Cr::CauseTooTight,
        CrashCause::FlownByHand => Cr::CauseFlownByHand,
        CrashCause::Other => Cr::CauseOther,
    };
    m.text_in(lang).to_string()
}

/// `crash` as one line in the current language (in English the core's `Display`, as the
/// study table and the CLI print it).
pub fn crash_line(crash: &Crash) -> String {
    crash_line_in(lang(), crash)
}

/// `crash` as one line in `lang`.
pub fn crash_line_in(lang: Lang, crash: &Crash) -> String {
    super::fill(
        Cr::Line.text_in(lang),
        &[
            ("t", &num_in(lang, crash.time_s, 3)),
            ("reason", &reason_text_in(lang, crash)),
        ],
    )
}

/// What the kite did in `crash`, in the current language.
pub fn reason_text(crash: &Crash) -> String {
    reason_text_in(lang(), crash)
}

/// What the kite did in `crash`, in `lang`, with the core's number in the decimals the
/// CLI writes (and "at the start: " for a start that could not fly).
pub fn reason_text_in(lang: Lang, crash: &Crash) -> String {
    let what = match crash.reason {
        CrashReason::NonFiniteState => Cr::NonFiniteState.text_in(lang).to_string(),
        CrashReason::HitWater { height_m } => super::fill(
            Cr::HitWater.text_in(lang),
            &[("h", &num_in(lang, height_m, 2))],
        ),
        CrashReason::LeftHemisphere { colatitude_deg } if colatitude_deg > 180.0 => super::fill(
            Cr::Jumped.text_in(lang),
            &[(
                "theta",
                &num_in(
                    lang,
                    crate::sim::crash::wrapped_colatitude_deg(colatitude_deg),
                    1,
                ),
            )],
        ),
        CrashReason::LeftHemisphere { colatitude_deg } => super::fill(
            Cr::LeftHemisphere.text_in(lang),
            &[("theta", &num_in(lang, colatitude_deg, 1))],
        ),
        CrashReason::OverZenith => Cr::OverZenith.text_in(lang).to_string(),
        CrashReason::NonFiniteTraction => Cr::NonFiniteTraction.text_in(lang).to_string(),
        CrashReason::CoefficientsOutOfRange {
            yaw_rate_rad_s,
            apparent_wind_m_s,
            ..
        } => super::fill(
            Cr::CoefficientsOutOfRange.text_in(lang),
            &[
                ("rate", &num_in(lang, yaw_rate_rad_s.abs(), 1)),
                ("wind", &num_in(lang, apparent_wind_m_s, 1)),
            ],
        ),
    };
    if crash.at_start {
        super::fill(Cr::AtStart.text_in(lang), &[("reason", &what)])
    } else {
        what
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{Params, Simulation};

    const CAUSES: [CrashCause; 7] = [
        CrashCause::TooLittleWind,
        CrashCause::TooLittleApparentWind {
            apparent_m_s: 1.94,
            true_m_s: 6.94,
            ship_m_s: 5.0,
            least_m_s: 2.97,
        },
        CrashCause::TooLow,
        CrashCause::TooLarge,
        CrashCause::TooTight,
        CrashCause::SpunTooFast,
        CrashCause::Other,
    ];

    fn crash(t: f64, reason: CrashReason) -> Crash {
        Crash {
            time_s: t,
            at_start: t == 0.0,
            reason,
        }
    }

    #[test]
    fn every_cause_has_its_own_cause_and_advice_in_both_languages() {
        let c = crash(12.345, CrashReason::NonFiniteTraction);
        for l in Lang::ALL {
            let texts: Vec<CrashText> = CAUSES
                .iter()
                .map(|&k| crash_explanation_in(l, k, &c))
                .collect();
            for (i, a) in texts.iter().enumerate() {
                for b in &texts[i + 1..] {
                    assert_ne!(a.why, b.why);
                    assert_ne!(a.try_this, b.try_this);
                }
            }
            let want = if l == Lang::En { "12.3 s" } else { "12,3 s" };
            assert!(texts.iter().all(|t| t.what.contains(want)), "{texts:?}");
        }
        let fr = crash_explanation_in(Lang::Fr, CrashCause::TooTight, &c);
        assert_eq!(fr.what, "Le cerf-volant s'est écrasé à 12,3 s");
        assert!(fr.why.contains("trop serrée"));
        assert!(fr.try_this.starts_with("Essayez une figure plus large"));
        assert_eq!(fr.reason, "la traction n'est plus un nombre fini");
        let en = crash_explanation_in(Lang::En, CrashCause::TooLow, &c);
        assert_eq!(en.what, "The kite crashed at 12.3 s");
        assert!(en.why.contains("so close to the horizon"));
        assert_eq!(en.reason, c.reason_english());
    }

    #[test]
    fn a_wind_too_weak_is_named_as_the_cause_with_a_wrapped_angle() {
        let mut p = Params::default();
        p.wind.speed_ref_m_s = 2.0;
        let mut sim = Simulation::new(p.clone()).unwrap();
        let c = sim
            .run_for(20.0, |_| {})
            .expect_err("2 m/s is too little wind");
        assert_eq!(crate::sim::crash_cause(&p, &c), CrashCause::TooLittleWind);
        for l in Lang::ALL {
            let t = crash_explanation_in(l, CrashCause::TooLittleWind, &c);
            assert!(t.why.contains('3'), "{t:?}");
            for n in t
                .reason
                .split(|ch: char| !ch.is_ascii_digit())
                .filter(|s| !s.is_empty())
            {
                assert!(
                    n.parse::<u32>().unwrap() <= 180,
                    "an angle past 180°: {}",
                    t.reason
                );
            }
        }
        let en = crash_explanation_in(Lang::En, CrashCause::TooLittleWind, &c);
        assert!(
            en.why.starts_with("Likely cause: too little wind"),
            "{}",
            en.why
        );
        assert_eq!(en.reason, c.reason_english());
    }

    #[test]
    fn a_crash_at_the_start_is_explained_as_such() {
        let c = crash(0.0, CrashReason::NonFiniteState);
        let fr = crash_explanation_in(Lang::Fr, CrashCause::Other, &c);
        assert_eq!(fr.what, "Le vol s'est arrêté dès le départ (t = 0,0 s)");
        assert_eq!(fr.why, Cr::WhyStart.text_in(Lang::Fr));
        assert_eq!(
            fr.reason,
            "au départ\u{a0}: l'état du calcul n'est plus un nombre fini (divergence numérique)"
        );
        let en = crash_explanation_in(Lang::En, CrashCause::Other, &c);
        assert_eq!(en.try_this, Cr::TryStart.text_in(Lang::En));
        // The same cause later in the flight is the controller losing the figure.
        let later = crash(3.0, CrashReason::OverZenith);
        let later = crash_explanation_in(Lang::En, CrashCause::Other, &later);
        assert_eq!(later.why, Cr::WhyOther.text_in(Lang::En));
    }

    /// Every reason of the core: the French as the page wrote it when it read the core's
    /// English back, and English word for word the CLI's.
    #[test]
    fn every_reason_in_both_languages() {
        let cases = [
            (
                CrashReason::NonFiniteState,
                "l'état du calcul n'est plus un nombre fini (divergence numérique)",
            ),
            (
                CrashReason::HitWater { height_m: -0.004 },
                "le cerf-volant a touché l'eau (hauteur 0,00\u{a0}m)",
            ),
            (
                CrashReason::HitWater { height_m: -1.25 },
                "le cerf-volant a touché l'eau (hauteur -1,25\u{a0}m)",
            ),
            (
                CrashReason::LeftHemisphere {
                    colatitude_deg: 90.04,
                },
                "le cerf-volant est sorti de l'hémisphère supérieur (colatitude 90,0° ≥ 90°)",
            ),
            (
                CrashReason::OverZenith,
                "le cerf-volant est passé par-dessus le zénith (colatitude ≤ 0°)",
            ),
            (
                CrashReason::NonFiniteTraction,
                "la traction n'est plus un nombre fini",
            ),
            (
                CrashReason::CoefficientsOutOfRange {
                    cl: -0.001,
                    cd: -0.0012,
                    yaw_rate_rad_s: -3.12,
                    apparent_wind_m_s: 21.06,
                },
                "coefficients aérodynamiques hors domaine (C_D ≤ 0)\u{a0}: le terme de vitesse de lacet de l'éq. 5 est sorti de son domaine (vitesse de lacet 3,1\u{a0}rad/s dans un vent apparent de 21,1\u{a0}m/s)",
            ),
        ];
        for (reason, fr) in cases {
            for (t, start) in [(4.5, ""), (0.0, "au départ\u{a0}: ")] {
                let c = crash(t, reason);
                assert_eq!(reason_text_in(Lang::Fr, &c), format!("{start}{fr}"));
                assert_eq!(reason_text_in(Lang::En, &c), c.reason_english());
                assert_eq!(crash_line_in(Lang::En, &c), c.to_string());
            }
            let faults = super::super::params::french_typography_faults(fr);
            assert!(faults.is_empty(), "{faults:?}");
        }
    }

    #[test]
    fn the_one_line_form_follows_the_core_s_display() {
        let c = crash(12.3456, CrashReason::NonFiniteTraction);
        assert_eq!(crash_line_in(Lang::En, &c), c.to_string());
        assert_eq!(
            crash_line_in(Lang::Fr, &c),
            "cerf-volant écrasé à t = 12,346 s\u{a0}: la traction n'est plus un nombre fini"
        );
    }

    /// Real crashes: without aerodynamics the kite falls like a pendulum and leaves the
    /// upper hemisphere (or hits the water with the attachment at sea level).
    #[test]
    fn real_crashes_of_the_core_in_french() {
        let want = [
            "cerf-volant écrasé à t = 5,375 s\u{a0}: le cerf-volant est sorti de l'hémisphère supérieur (colatitude 90,0° ≥ 90°)",
            "cerf-volant écrasé à t = 5,370 s\u{a0}: le cerf-volant a touché l'eau (hauteur -0,10\u{a0}m)",
        ];
        for (attach_m, want) in [(1.0, want[0]), (0.0, want[1])] {
            let mut p = Params::default();
            p.sim.duration_s = 80.0;
            p.sim.discard_s = 20.0;
            p.sim.aerodynamics = false;
            p.sim.dt_s = 0.005;
            p.ship.attach_height_m = attach_m;
            let mut sim = Simulation::new(p).unwrap();
            let c = sim.run_for(60.0, |_| {}).expect_err("the pendulum falls");
            assert_eq!(crash_line_in(Lang::Fr, &c), want);
        }
    }
}
