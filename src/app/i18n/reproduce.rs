//! Messages of the Reproduce tab: its intro, progress, buttons, the plain-language summary
//! (`study_summary`, worded from the study's numbers), Table 4 and the section titles. The
//! findings, their evidence, the marks and case names are the core's, put into words by
//! [`super::study`].

crate::catalogue! {
    /// Messages of the Reproduce tab.
    pub enum Rp {
        Heading => "Do down-loops or up-loops pull harder? Reproducing the paper",
            "Les boucles descendantes ou les montantes, lesquelles tirent le plus fort\u{a0}? Reproduire l'article";
        Intro => "The paper flew its kite in four ways — the figure centred or moved to one side, as down-loops or up-loops — and measured how hard the kite pulls. This tab flies the same {n} flights of {s} s each, with the paper's kite model and again without its yaw penalty, and tells you whether the simulation agrees with the paper, and by how much. It takes about a minute; the rest of the app stays usable.",
            "L'article a fait voler son cerf-volant de quatre façons — la figure centrée ou décalée sur un côté, en boucles descendantes ou montantes — et a mesuré la force avec laquelle le cerf-volant tire. Cet onglet refait les mêmes {n} vols de {s} s chacun, avec le modèle de cerf-volant de l'article puis sans sa pénalité de lacet, et vous dit si la simulation est d'accord avec l'article, et à quel point. Cela prend environ une minute\u{a0}; le reste de l'application reste utilisable.";
        RunCases => "Run the {n} cases", "Lancer les {n} cas";
        RunCasesTip => "{n} flights of {s} s of simulated time each (dt = {dt} ms, the first {discard} s left out of the averages), with the paper's parameters (Tables 1–3)",
            "{n} vols de {s} s de temps simulé chacun (dt = {dt} ms, les {discard} premières secondes hors des moyennes), avec les paramètres de l'article (tableaux 1 à 3)";
        FlightsWhat => "{n} flights: {what}", "{n} vols\u{a0}: {what}";
        FlightOf => "Flight {i} of {n}: {what}", "Vol {i} sur {n}\u{a0}: {what}";
        LiveWaits => "The live flight waits while the study runs on this tab.",
            "Le vol en direct attend pendant que l'étude tourne dans cet onglet.";
        Cancel => "Cancel", "Annuler";
        DoneIn => "Done in {s} s.", "Terminé en {s} s.";
        RunAgain => "Run again", "Relancer";
        ExportCurves => "Export curves (CSV)", "Exporter les courbes (CSV)";
        ExportResults => "Export results (JSON)", "Exporter les résultats (JSON)";
        NoSummary => "A flight crashed or flew no whole loop, so the loops cannot be compared; the table below says which.",
            "Un vol s'est écrasé ou n'a fait aucune boucle complète, les boucles ne peuvent donc pas être comparées\u{a0}; le tableau ci-dessous dit lequel.";
        NumbersSection => "The numbers: Table 4, paper against simulation", "Les chiffres\u{a0}: tableau 4, l'article face à la simulation";
        FindingsSection => "The paper's findings, one by one", "Les constats de l'article, un par un";
        CurvesTitle => "The pull over one loop (Figs. 3–4): the paper's model and Houska–Diehl",
            "La traction sur une boucle (fig. 3–4)\u{a0}: le modèle de l'article et Houska–Diehl";
        PathsTitle => "The flown paths (last {s} s of each flight with the paper's model)",
            "Les trajectoires volées (les {s} dernières secondes de chaque vol avec le modèle de l'article)";
        /// A run in progress: its case row and model.
        RunName => "{row}, {model}", "{row}, {model}";
        And => " and ", " et ";
        WorkersRunning => "{done} done; running {names} on {n} worker threads",
            "{done} terminés\u{a0}; en cours\u{a0}: {names} sur {n} fils de calcul";

        // Table 4.
        TableIntro => "Phase-averaged cable traction, paper vs simulation (the paper's model).",
            "Traction du câble moyennée sur la boucle, article contre simulation (le modèle de l'article).";
        TableCells => "Each cell: published / simulated (deviation); the paper's fidelity target is within {pct} %.",
            "Chaque case\u{a0}: publié / simulé (écart)\u{a0}; l'objectif de fidélité de l'article est de {pct}\u{a0}% au plus.";
        ColCase => "case", "cas";
        ColHdMean => "H–D mean (kN)", "moyenne H–D (kN)";
        ColLoops => "loops", "boucles";
        ColDel => "DEL (kN)", "CED (kN)";
        Cell => "{published} / {sim} ({dev} %)", "{published} / {sim} ({dev}\u{a0}%)";
        Crashed => "crashed: {what}", "écrasé\u{a0}: {what}";
        Within => "Mean traction within {pct} % of the paper: {within} of {n} rows.",
            "Traction moyenne à {pct}\u{a0}% près de l'article\u{a0}: {within} lignes sur {n}.";
        Mark => "{mark}:", "{mark}\u{a0}:";

        // The plain-language summary.
        FarSmaller => "a far smaller", "un écart bien plus petit";
        Smaller => "a smaller", "un écart plus petit";
        AboutSame => "about the same", "à peu près le même écart";
        Larger => "a larger", "un écart plus grand";
        AgreesBoth => "The simulation agrees with the paper that {more} pull harder, with the figure centred and off-centre{but}.",
            "La simulation est d'accord avec l'article\u{a0}: les {more} tirent plus fort, avec la figure centrée comme décentrée{but}.";
        AgreesEach => "The simulation agrees with the paper on which loops pull harder in each position of the figure{but}.",
            "La simulation est d'accord avec l'article sur les boucles qui tirent le plus fort, pour chaque position de la figure{but}.";
        But => ", but finds {parts}", ", mais elle trouve {parts}";
        ButSize => "{size} difference ({sim} % against {paper} %)", "{size} ({sim}\u{a0}% contre {paper}\u{a0}%)";
        ButSwing => "the pull varying more in {sim}, not in {paper}", "une traction qui varie davantage en {sim}, et non en {paper}";
        ButSwingMixed => "the pull's variation agreeing for one position of the figure only",
            "une variation de la traction en accord pour une seule position de la figure";
        DisagreeCase => "{case}: the paper finds {paper} pull harder, the simulation {sim}",
            "figure {case}\u{a0}: selon l'article, les {paper} tirent plus fort, selon la simulation, les {sim}";
        Disagrees => "The simulation disagrees with the paper on which loops pull harder ({which}){but}.",
            "La simulation n'est pas d'accord avec l'article sur les boucles qui tirent le plus fort ({which}){but}.";
        Size => "With the figure {case}, the simulation finds {size} difference: {more} pull {sim} % more, against {paper} % in the paper.",
            "Avec la figure {case}, la simulation trouve {size}\u{a0}: les {more} tirent {sim}\u{a0}% de plus, contre {paper}\u{a0}% dans l'article.";
        AmpAgree => "On how much the pull goes up and down during a loop, they agree: it varies more in {more}.",
            "Sur la variation de la traction au cours d'une boucle, l'article et la simulation sont d'accord\u{a0}: elle varie davantage en {more}.";
        AmpOpposite => "On how much the pull goes up and down during a loop they find the opposite: the paper says it varies more in {paper}, the simulation in {sim}.",
            "Sur la variation de la traction au cours d'une boucle, l'article et la simulation disent l'inverse\u{a0}: selon l'article, elle varie davantage en {paper}, selon la simulation en {sim}.";
        AmpMixed => "On how much the pull goes up and down during a loop they agree for one position of the figure and not for the other.",
            "Sur la variation de la traction au cours d'une boucle, l'article et la simulation sont d'accord pour une position de la figure et pas pour l'autre.";
        Why => "Why? The difference comes from how the kite is modelled. Without the yaw penalty (the Houska–Diehl model: a turning kite keeps its lift), the figure {case} gives {hd_more} {hd} % more pull; with it, {more} {sim} % more. The tables below compare every number.",
            "Pourquoi\u{a0}? L'écart vient de la façon dont le cerf-volant est modélisé. Sans la pénalité de lacet (le modèle de Houska–Diehl\u{a0}: un cerf-volant qui vire garde sa portance), la figure {case} donne {hd}\u{a0}% de traction en plus aux {hd_more}\u{a0}; avec elle, {sim}\u{a0}% de plus aux {more}. Les tableaux ci-dessous comparent tous les chiffres.";
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn french_double_punctuation_has_no_break_spaces() {
        for m in Rp::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
        }
    }
}
