//! Messages shared by the whole page: the language switch, the Learn button and the status
//! sentence read by screen readers.

crate::catalogue! {
    /// Messages shared by the whole page.
    pub enum Common {
        Language => "Language", "Langue";
        LanguageTip => "Show the page in another language (remembered by this browser)",
            "Afficher la page dans une autre langue (mémorisé par ce navigateur)";
        Learn => "Learn", "Apprendre";
        LearnTip => "Guided lessons: each step sets the app up and asks one question (key L)",
            "Leçons guidées : chaque étape prépare l'application et pose une question (touche L)";
        DirDown => "down-loops", "boucles descendantes";
        /// Where a batch job runs (its progress line).
        OnWorker => "on {n} worker thread", "sur {n} fil de calcul";
        OnWorkers => "on {n} worker threads", "sur {n} fils de calcul";
        DirUp => "up-loops", "boucles montantes";
        ModelSeed => "the paper's model", "le modèle de l'article";
        ModelHd => "Houska–Diehl", "Houska–Diehl";
        StatusCrashed => "Crashed at {t} s: {reason}. Press Restart run or Reset All.",
            "Écrasé à {t} s : {reason}. Appuyez sur Relancer ou Tout réinitialiser.";
        StatusAveraged => "mean {mean} over {n} loops", "moyenne {mean} sur {n} boucles";
        StatusNotYet => "no loop averaged yet (averaging starts after {t} s of flight)",
            "aucune boucle moyennée pour l'instant (la moyenne commence après {t} s de vol)";
        StatusFlying => "Flying {dir} ({model}) at t = {t} s; traction {traction}; {avg}",
            "En vol : {dir} ({model}) à t = {t} s ; traction {traction} ; {avg}";
        StatusBoth => "Flying down-loops and up-loops side by side ({model}) at t = {t} s; {avg}",
            "En vol : boucles descendantes et montantes côte à côte ({model}) à t = {t} s ; {avg}";
        StatusBothPaused => "Paused at t = {t} s; down-loops and up-loops side by side ({model}); {avg}",
            "En pause à t = {t} s ; boucles descendantes et montantes côte à côte ({model}) ; {avg}";
        StatusBothAveraged => "mean {down} (down-loops) and {up} (up-loops) over {n} loops each",
            "moyenne {down} (descendantes) et {up} (montantes) sur {n} boucles chacune";
        StatusBothStopped => "Paused at t = {t} s: a run crashed at {tc} s ({cause}), so the clock stopped; press Play to fly down-loops and up-loops side by side ({model})",
            "En pause à t = {t} s\u{a0}: un vol s'est écrasé à {tc} s ({cause}), l'horloge s'est donc arrêtée\u{a0}; appuyez sur Lecture pour faire voler côte à côte boucles descendantes et montantes ({model})";
        StatusStopped => "Paused at t = {t} s: a run crashed at {tc} s ({cause}), so the clock stopped; press Play to fly {dir} ({model})",
            "En pause à t = {t} s\u{a0}: un vol s'est écrasé à {tc} s ({cause}), l'horloge s'est donc arrêtée\u{a0}; appuyez sur Lecture pour faire voler les {dir} ({model})";
        StatusBothForward => "mean forward pull {down} (down-loops) and {up} (up-loops) over {n} loops each",
            "traction vers l'avant moyenne {down} (descendantes) et {up} (montantes) sur {n} boucles chacune";
        StatusPaused => "Paused at t = {t} s; {dir} ({model}); traction {traction}; {avg}",
            "En pause à t = {t} s ; {dir} ({model}) ; traction {traction} ; {avg}";
    }
}

impl Common {
    /// The words of a loop direction ("down-loops", "boucles descendantes").
    pub fn direction(d: crate::sim::Direction) -> Common {
        match d {
            crate::sim::Direction::Down => Common::DirDown,
            crate::sim::Direction::Up => Common::DirUp,
        }
    }

    /// The words of a loop direction given by its key (`"down"`, `"up"`: a sweep's or a
    /// polar's row).
    pub fn direction_key(d: &str) -> Common {
        let up = d == crate::sim::Direction::Up.as_str();
        Common::direction(if up {
            crate::sim::Direction::Up
        } else {
            crate::sim::Direction::Down
        })
    }

    /// The words of a kite model ("the paper's model", "Houska–Diehl").
    pub fn model(m: crate::sim::Model) -> Common {
        match m {
            crate::sim::Model::Seed => Common::ModelSeed,
            crate::sim::Model::HouskaDiehl => Common::ModelHd,
        }
    }

    /// The words of a kite model given by its key (`"seed"`, `"houska-diehl"`: a row's).
    pub fn model_key(m: &str) -> Common {
        let hd = m == crate::sim::Model::HouskaDiehl.as_str();
        Common::model(if hd {
            crate::sim::Model::HouskaDiehl
        } else {
            crate::sim::Model::Seed
        })
    }
}
