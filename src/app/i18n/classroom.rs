//! Messages of a teacher's link and of the challenges: the link's warnings, what a locked
//! setting or the kept-off sound says, and each challenge's goal, progress and answer.

crate::catalogue! {
    /// Messages of a teacher's link and of the challenges.
    pub enum Cr {
        BadEntry => "link: {key} = {value} is not understood; allowed: {allowed}. That setting stays off.",
            "lien\u{a0}: {key} = {value} n'est pas compris\u{a0}; permis\u{a0}: {allowed}. Ce réglage reste désactivé.";
        Locked => "{name} is set by the teacher's link and stays as it is.",
            "{name} est fixé par le lien de l'enseignant et reste tel quel.";
        LockedMany => "{name} and {n} more are set by the teacher's link and stay as they are.",
            "{name} et {n} autre(s) sont fixés par le lien de l'enseignant et restent tels quels.";
        Muted => "The sound is off in this link (audio=muted).", "Le son est coupé dans ce lien (audio=muted).";
        TabHidden => "This link shows only: {tabs}.", "Ce lien n'affiche que\u{a0}: {tabs}.";
        LocksLine => "Set by the teacher: {names}", "Fixé par l'enseignant\u{a0}: {names}";
        Heading => "Challenge", "Défi";
        Group => "group {n}", "groupe {n}";
        ThreeLoops => "Keep the kite flying for three figure-eights.", "Faites voler le cerf-volant pendant trois huit.";
        BeatAutopilot => "Fly by hand and beat the autopilot's mean pull.", "Pilotez à la main et battez la traction moyenne du pilote automatique.";
        Forward80 => "Get more than 1.0 kN forward with the wind at 80° to the course.", "Obtenez plus de 1,0 kN vers l'avant avec le vent à 80° de la route.";
        LowestWind => "Find the lowest wind that still flies the figure-eight.", "Trouvez le vent le plus faible où le huit vole encore.";
        GoalLoops => "Goal: {loops} whole loops without a crash (now {now}).", "But\u{a0}: {loops} boucles complètes sans s'écraser (pour l'instant {now}).";
        GoalMean => "Goal: a mean traction above {mean} over {loops} whole loops (now {now} over {n}).",
            "But\u{a0}: une traction moyenne au-dessus de {mean} sur {loops} boucles complètes (pour l'instant {now} sur {n}).";
        GoalForward => "Goal: a mean forward pull above {forward} over {loops} whole loops (now {now} over {n}).",
            "But\u{a0}: une traction moyenne vers l'avant au-dessus de {forward} sur {loops} boucles complètes (pour l'instant {now} sur {n}).";
        GoalWind => "Goal: {loops} whole loops in a wind of at most {wind} m/s (now {now} m/s, {n} loops).",
            "But\u{a0}: {loops} boucles complètes dans un vent d'au plus {wind} m/s (pour l'instant {now} m/s, {n} boucles).";
        GoalHidden => "Goal: {loops} whole loops in a wind as low as the kite still flies (now {now} m/s, {n} loops).",
            "But\u{a0}: {loops} boucles complètes dans un vent aussi faible que possible (pour l'instant {now} m/s, {n} boucles).";
        Working => "Working out the goal from the model… {pct} %", "Calcul du but à partir du modèle… {pct} %";
        Met => "Done: the run's loop averages meet the goal.", "Réussi\u{a0}: les moyennes des boucles de ce vol atteignent le but.";
        NotMet => "Not yet.", "Pas encore.";
        ShowAnswer => "Show the answer", "Voir la réponse";
        ShowAnswerTip => "What the model says the goal's number is", "Ce que le modèle donne pour le chiffre du but";
        AnswerWait => "The answer opens once the class has tried: after a whole loop or a crash.",
            "La réponse s'ouvre quand la classe a essayé\u{a0}: après une boucle complète ou un écrasement.";
        AnswerMean => "The autopilot's mean traction at these settings is {mean} over whole loops.",
            "La traction moyenne du pilote automatique avec ces réglages est de {mean} sur des boucles complètes.";
        AnswerWind => "The autopilot still flies whole loops at {wind} m/s, and crashes below.",
            "Le pilote automatique vole encore des boucles complètes à {wind} m/s, et s'écrase en dessous.";
        AnswerLoops => "Three loops of the figure take about {s} s at these settings.", "Trois boucles du huit prennent environ {s} s avec ces réglages.";
        AnswerForward => "More wind gives more pull: the forward pull grows about as the wind's square, until the kite's line or the figure's placement limits it.",
            "Plus de vent donne plus de traction\u{a0}: la traction vers l'avant croît à peu près comme le carré du vent, jusqu'à ce que la ligne ou la position de la figure la limitent.";
        Readout => "Challenge", "Défi";
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn french_typography() {
        for m in Cr::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
            assert!(!m.text_in(Lang::En).contains('\u{a0}'), "{m:?}");
        }
    }
}
