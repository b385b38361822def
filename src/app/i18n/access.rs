//! Messages of the page's parallel text layer for screen readers and keyboards: the
//! summary, the readouts' names, the controls' names and help, and the announcements.

crate::catalogue! {
    /// Messages of the screen-reader layer.
    pub enum Ax {
        Skip => "Skip to the controls", "Aller aux réglages";
        PageTitle => "kiteloop — traction kite figure-eight simulator", "kiteloop — simulateur de cerf-volant de traction en huit";
        CanvasLabel => "Drawing of the kite on its flight sphere and the traction plots; the text after it describes them and its controls change the flight",
            "Dessin du cerf-volant sur sa sphère de vol et des courbes de traction\u{a0}; le texte qui suit les décrit et ses réglages changent le vol";
        AgentLabel => "kiteloop drawing: keyboard shortcuts (Space plays or pauses, question mark lists them all); press Tab to reach the controls",
            "Dessin de kiteloop\u{a0}: raccourcis clavier (Espace lance ou met en pause, point d'interrogation les liste tous)\u{a0}; Tab mène aux réglages";
        SummaryHeading => "kiteloop: what the simulation shows", "kiteloop\u{a0}: ce que montre la simulation";
        What => "A traction kite tows a ship, flying figure-eights as down-loops or up-loops; the app measures the pull on its line and compares the two ways of flying.",
            "Un cerf-volant de traction tire un navire en volant des huit en boucles descendantes ou montantes\u{a0}; l'application mesure la traction de sa ligne et compare les deux façons de voler.";
        Showing => "Showing: {tab}.", "Affiché\u{a0}: {tab}.";
        Hint => "The readouts below give the numbers on demand; the controls after them change the flight. Keys on the drawing: Space plays or pauses, question mark lists every shortcut.",
            "Les valeurs ci-dessous donnent les chiffres à la demande\u{a0}; les réglages qui suivent changent le vol. Touches sur le dessin\u{a0}: Espace lance ou met en pause, le point d'interrogation liste tous les raccourcis.";
        ReadoutsHeading => "Readouts", "Valeurs";
        ReadoutLine => "{label}: {value}", "{label}\u{a0}: {value}";
        Direction => "Direction", "Sens";
        Model => "Model", "Modèle";
        SimTime => "Simulated time", "Temps simulé";
        Seconds => "{t} s", "{t} s";
        TractionNow => "Traction now", "Traction actuelle";
        Wind => "Wind", "Vent";
        WindAtKite => "True wind at the kite now", "Vent réel au cerf-volant en ce moment";
        MetresPerSecond => "{v} m/s", "{v} m/s";
        MeanTraction => "Mean traction over the loops", "Traction moyenne sur les boucles";
        MeanOver => "{mean} over {n} loops", "{mean} sur {n} boucles";
        NotYet => "not yet: averaging starts after {t} s of flight", "pas encore\u{a0}: la moyenne commence après {t} s de vol";
        Swing => "Swing of the traction", "Variation de la traction";
        SwingValue => "{pct} % of the mean", "{pct} % de la moyenne";
        Del => "Line fatigue load (DEL)", "Charge de fatigue de la ligne (DEL)";
        NoValue => "not yet", "pas encore";
        NotFlown => "none (the run never flew)", "aucune (le vol n'a jamais décollé)";
        Verdict => "Verdict", "Verdict";
        Crash => "Crash", "Écrasement";
        Warnings => "Link warnings", "Avertissements du lien";
        Lesson => "Lesson", "Leçon";
        LessonStep => "Step {n} of {m}: {title}", "Étape {n} sur {m}\u{a0}: {title}";
        LessonText => "Lesson text", "Texte de la leçon";
        Question => "Question", "Question";
        Answer => "Answer", "Réponse";
        ControlsHeading => "Controls", "Réglages";
        Time => "Time", "Temps";
        PlayHelp => "Pause or play the flight (key Space)", "Mettre en pause ou reprendre le vol (touche Espace)";
        StepHelp => "While paused: fly 0.1 s more", "En pause\u{a0}: voler 0,1 s de plus";
        RestartHelp => "Fly the run again from the start (key R)", "Relancer le vol depuis le début (touche R)";
        RunGroup => "Step, restart and speed", "Avancer, relancer et vitesse";
        SpeedButton => "Speed {s}", "Vitesse {s}";
        DirectionGroup => "Loop direction", "Sens des boucles";
        ModelGroup => "Kite model", "Modèle de cerf-volant";
        CasesGroup => "The paper's four flights", "Les quatre vols de l'article";
        TabsGroup => "Tabs", "Onglets";
        SlidersGroup => "Main settings", "Réglages principaux";
        Shown => "Shown: {value}", "Affiché\u{a0}: {value}";
        MoreGroup => "Study, link and lessons", "Étude, lien et leçons";
        LearnHelp => "Open or close the guided lessons (key L)", "Ouvrir ou fermer les leçons guidées (touche L)";
        Sound => "Sound", "Son";
        SoundHelp => "Hear the traction: the pitch follows the line's force (one octave per kN), a tick marks each new loop (key S)",
            "Entendre la traction\u{a0}: la hauteur du son suit la force de la ligne (une octave par kN), un clic marque chaque nouvelle boucle (touche S)";
        SoundOn => "Sound on: the pitch follows the traction, a tick marks each loop.", "Son activé\u{a0}: la hauteur suit la traction, un clic marque chaque boucle.";
        SoundOff => "Sound off.", "Son coupé.";
        // Announcements (the one polite live region).
        SayPlaying => "Playing.", "Lecture.";
        SayPaused => "Paused at {t} s.", "En pause à {t} s.";
        SayFirstLoop => "First loop averaged: mean traction {mean}.", "Première boucle moyennée\u{a0}: traction moyenne {mean}.";
        SayJobDone => "{what}: finished.", "{what}\u{a0}: terminé.";
        SayTab => "{tab} shown.", "{tab} affiché.";
        SayLesson => "Lesson step {n} of {m}: {title}.", "Leçon, étape {n} sur {m}\u{a0}: {title}.";
        SayCrashed => "Crashed at {t} s: {reason}.", "Écrasé à {t} s\u{a0}: {reason}.";
        SayRestarted => "Restarted: {why}.", "Relancé\u{a0}: {why}.";
        SayRestart => "Restarted.", "Relancé.";
        SayAnswer => "Answer: {answer}", "Réponse\u{a0}: {answer}";
    }
}

#[cfg(test)]
mod tests {
    use super::Ax;
    use crate::app::i18n::Lang;

    #[test]
    fn french_typography() {
        for m in Ax::ALL {
            let faults = crate::app::i18n::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
            assert!(!m.text_in(Lang::En).contains('\u{a0}'), "{m:?}");
        }
    }
}
