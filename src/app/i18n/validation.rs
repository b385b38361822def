//! Messages of the Reproduce tab's Validation section: the two checks, their verdicts and
//! numbers, and why a replayed flight stopped ([`crate::sim::winch::Stop`], worded here
//! from the core's facts in both languages, never from the CLI's English).

use super::{num_in, Lang};
use crate::sim::schedule::Stopped;
use crate::sim::winch::{Stop, MAX_LINE_M, MIN_LINE_M};

crate::catalogue! {
    /// Messages of the Validation section.
    pub enum Va {
        Title => "Validation: the physics, checked in this browser",
            "Validation\u{a0}: la physique, vérifiée dans ce navigateur";
        Intro => "What this checks: the simulation's physics against two outside references, here in your browser. First it replays the optimal orbit that Houska computed with his own code for a large power kite (500 m² and 850 kg, on a line of about 1.8 km that it reels out to make electricity: not the ship's kite). Then it flies the paper's centred down-loop and checks that it gives exactly the numbers of the reference build.",
            "Ce qui est vérifié\u{a0}: la physique de la simulation face à deux références extérieures, ici dans votre navigateur. D'abord elle rejoue l'orbite optimale que Houska a calculée avec son propre code pour un grand cerf-volant de puissance (500 m² et 850 kg, sur une ligne d'environ 1,8 km qu'il déroule pour produire de l'électricité\u{a0}: ce n'est pas le cerf-volant du navire). Puis elle vole la boucle descendante centrée de l'article et vérifie qu'elle donne exactement les nombres de la version de référence.";
        AllPassed => "Both checks passed: the replayed orbit stays within its tolerances of Houska's stored states, and the down-loop gives the reference build's numbers exactly. The details follow, for those who want them.",
            "Les deux vérifications sont réussies\u{a0}: l'orbite rejouée reste dans ses tolérances autour des états enregistrés par Houska, et la boucle descendante donne exactement les nombres de la version de référence. Les détails suivent, pour qui les veut.";
        SomeFailed => "A check failed: the details below say which one and by how much.",
            "Une vérification a échoué\u{a0}: les détails ci-dessous disent laquelle et de combien.";
        Run => "Run the checks", "Lancer les vérifications";
        RunAgain => "Run the checks again", "Relancer les vérifications";
        RunTip => "ACADO's orbit (1,800 RK4 steps, a few milliseconds) and the centred down-loop ({steps} steps, some seconds), in Web Workers beside the live flight when the browser has them",
            "L'orbite d'ACADO (1\u{a0}800 pas RK4, quelques millisecondes) et la boucle descendante centrée ({steps} pas, quelques secondes), dans des Web Workers à côté du vol en direct quand le navigateur en a";
        Fingerprinting => "Flying the centred down-loop: {done} of {n} steps",
            "Vol de la boucle descendante centrée\u{a0}: {done} pas sur {n}";
        Passed => "passed", "réussie";
        Failed => "failed", "échouée";
        /// A check's verdict line (in green or red): its name, passed or failed.
        Verdict => "{what}: {verdict}", "{what}\u{a0}: {verdict}";

        // The ACADO replay.
        AcadoName => "ACADO's power-kite orbit, replayed", "L'orbite du cerf-volant de puissance d'ACADO, rejouée";
        AcadoWhat => "Houska's own implementation of the model (the ACADO Toolkit's power-kite example) ships a converged periodic orbit: 19 stored states over 18 s of a 500 m² kite on about 1.8 km of line, reeled out and in. Flown here from its first state with its stored controls ({steps} RK4 steps of {dt} s, in {ms} ms), every stored state is compared with the simulated one.",
            "L'implémentation du modèle par Houska lui-même (l'exemple de cerf-volant de puissance de la boîte à outils ACADO) fournit une orbite périodique convergée\u{a0}: 19 états enregistrés sur 18 s d'un cerf-volant de 500 m² au bout d'environ 1,8 km de ligne, déroulée puis enroulée. Rejouée ici depuis son premier état avec ses commandes enregistrées ({steps} pas RK4 de {dt} s, en {ms} ms), chaque état enregistré est comparé à l'état simulé.";
        ColQuantity => "quantity", "grandeur";
        ColWorst => "worst |simulated − stored|", "pire |simulé − enregistré|";
        ColTolerance => "tolerance", "tolérance";
        NoTolerance => "—", "—";
        AtMost => "≤ {tol}", "≤ {tol}";
        Line => "line length r", "longueur de ligne r";
        Azimuth => "azimuth Φ", "azimut Φ";
        Colatitude => "colatitude Θ", "colatitude Θ";
        LineRate => "reeling speed dr/dt", "vitesse de déroulement dr/dt";
        AzimuthRate => "dΦ/dt", "dΦ/dt";
        ColatitudeRate => "dΘ/dt", "dΘ/dt";
        Roll => "roll Ψ", "roulis Ψ";
        Lift => "lift coefficient C_L", "coefficient de portance C_L";
        Power => "Mean power at the stored states {mw} MW (about 6.6 MW expected); peak line tension {kn} kN.",
            "Puissance moyenne aux états enregistrés {mw} MW (environ 6,6 MW attendus)\u{a0}; tension maximale de la ligne {kn} kN.";
        Hash => "Bits of the 19 simulated states: {hash}", "Bits des 19 états simulés\u{a0}: {hash}";
        OrbitTitle => "The replayed orbit (the kite seen from behind the winch, looking downwind); dots: the 19 stored states",
            "L'orbite rejouée (le cerf-volant vu de derrière le treuil, face au vent arrière)\u{a0}; points\u{a0}: les 19 états enregistrés";
        ReelOut => "reeling out (generating)", "déroulement (production)";
        ReelIn => "reeling in", "enroulement";
        StoredStates => "stored states", "états enregistrés";
        OrbitHelp => "the orbit replayed from ACADO's stored controls", "l'orbite rejouée depuis les commandes enregistrées d'ACADO";

        // Why a replayed flight stopped.
        Stopped => "The flight stopped at t = {t} s: {why}.", "Le vol s'est arrêté à t = {t} s\u{a0}: {why}.";
        StopLineLength => "the line length left {min} m to {max} m (r = {r} m)",
            "la longueur de ligne est sortie de l'intervalle de {min} m à {max} m (r = {r} m)";
        StopBelowHorizon => "the kite reached the winch's horizon (colatitude {deg}° ≥ 90°)",
            "le cerf-volant a atteint l'horizon du treuil (colatitude {deg}° ≥ 90°)";
        StopOverZenith => "the kite passed over the zenith (colatitude {deg}° ≤ 0°)",
            "le cerf-volant est passé par le zénith (colatitude {deg}° ≤ 0°)";
        StopNonFinite => "a state or the tension became infinite or undefined (numerical blow-up)",
            "un état ou la tension est devenu infini ou indéfini (divergence numérique)";

        // The fingerprint.
        FingerprintName => "The same bits as the reference build", "Les mêmes bits que la version de référence";
        FingerprintWhat => "The paper's centred down-loop (Table 4): {s} s of flight at {dt} ms, {steps} steps. Its mean traction and a hash of its loop curve, as exact bits, against the constants the native tests pin.",
            "La boucle descendante centrée de l'article (tableau 4)\u{a0}: {s} s de vol à {dt} ms, {steps} pas. Sa traction moyenne et une empreinte de sa courbe sur la boucle, en bits exacts, face aux constantes que fixent les tests natifs.";
        Computed => "computed here: mean {mean} N, bits {bits}, curve {curve}",
            "calculé ici\u{a0}: moyenne {mean} N, bits {bits}, courbe {curve}";
        Expected => "reference: bits {bits}, curve {curve}", "référence\u{a0}: bits {bits}, courbe {curve}";
        NoLoop => "no whole loop", "aucune boucle complète";
        Same => "This browser computes the same bits as the reference build.",
            "Ce navigateur calcule les mêmes bits que la version de référence.";
        Different => "This browser computes other bits than the reference build: its arithmetic differs somewhere.",
            "Ce navigateur calcule d'autres bits que la version de référence\u{a0}: son arithmétique diffère quelque part.";
        TookS => "Done in {s} s, of which {compute} s flying the run {place}.",
            "Terminé en {s} s, dont {compute} s de vol {place}.";
        OnWorkers => "in a Web Worker", "dans un Web Worker";
        OnPage => "on the page, between frames", "sur la page, entre les images";
        JobFailed => "The checks could not run: {why}", "Les vérifications n'ont pas pu tourner\u{a0}: {why}";

        // Bad links.
        BadLink => "permalink: validate = \"{value}\": write validate alone (or validate=1) to run the checks; not run",
            "lien\u{a0}: validate = «\u{a0}{value}\u{a0}»\u{a0}: écrivez validate seul (ou validate=1) pour lancer les vérifications\u{a0}; non lancées";
    }
}

#[cfg(test)]
mod typography {
    use super::{Lang, Va};

    #[test]
    fn french_typography() {
        for m in Va::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
        }
    }
}

/// Why the replay stopped, in the current language (one sentence).
pub fn stopped_text(s: &Stopped) -> String {
    stopped_text_in(super::lang(), s)
}

/// Why the replay stopped, in `lang`: from the core's [`Stop`], with its numbers.
pub fn stopped_text_in(lang: Lang, s: &Stopped) -> String {
    let fill = |m: Va, args: &[(&str, &dyn std::fmt::Display)]| -> String {
        super::fill(m.text_in(lang), args)
    };
    let why = match s.reason {
        Stop::LineLength { length_m } => fill(
            Va::StopLineLength,
            &[
                ("min", &num_in(lang, MIN_LINE_M, 0)),
                ("max", &num_in(lang, MAX_LINE_M, 0)),
                ("r", &num_in(lang, length_m, 3)),
            ],
        ),
        Stop::BelowHorizon { theta_rad } => fill(
            Va::StopBelowHorizon,
            &[("deg", &num_in(lang, theta_rad.to_degrees(), 1))],
        ),
        Stop::OverZenith { theta_rad } => fill(
            Va::StopOverZenith,
            &[("deg", &num_in(lang, theta_rad.to_degrees(), 1))],
        ),
        Stop::NonFinite => Va::StopNonFinite.text_in(lang).to_string(),
    };
    fill(
        Va::Stopped,
        &[("t", &num_in(lang, s.time_s, 3)), ("why", &why)],
    )
}

/// `x` in scientific notation with `digits` after the separator of `lang` ("1.06e-6",
/// "1,06e-6"): the deviations span twelve orders of magnitude.
pub fn sci_in(lang: Lang, x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$e}");
    match lang {
        Lang::En => s,
        Lang::Fr => s.replace('.', ","),
    }
}

/// [`sci_in`] in the current language.
pub fn sci(x: f64, digits: usize) -> String {
    sci_in(super::lang(), x, digits)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stop_is_worded_in_both_languages_with_its_numbers() {
        let stops = [
            (Stop::LineLength { length_m: 0.5 }, "0.500", "0,500"),
            (Stop::BelowHorizon { theta_rad: 1.6 }, "91.7", "91,7"),
            (Stop::OverZenith { theta_rad: -0.01 }, "-0.6", "-0,6"),
            (Stop::NonFinite, "", ""),
        ];
        let mut seen = Vec::new();
        for (reason, en_n, fr_n) in stops {
            let s = Stopped {
                time_s: 2.5,
                reason,
            };
            let (en, fr) = (stopped_text_in(Lang::En, &s), stopped_text_in(Lang::Fr, &s));
            assert!(
                en.starts_with("The flight stopped at t = 2.500 s: "),
                "{en}"
            );
            assert!(fr.starts_with("Le vol s'est arrêté à t = 2,500 s"), "{fr}");
            assert!(en.contains(en_n) && fr.contains(fr_n), "{en} / {fr}");
            assert_ne!(en, fr);
            assert!(!en.contains('{') && !fr.contains('{'), "{en} / {fr}");
            seen.push(en);
        }
        seen.dedup();
        assert_eq!(seen.len(), 4, "each stop has its own words");
    }

    #[test]
    fn scientific_numbers_follow_the_language() {
        assert_eq!(sci_in(Lang::En, 1.0644e-6, 2), "1.06e-6");
        assert_eq!(sci_in(Lang::Fr, 1.0644e-6, 2), "1,06e-6");
        assert_eq!(sci_in(Lang::En, 2.3e-12, 1), "2.3e-12");
    }
}
