//! Messages of the Explore tab (the sweep form, its progress, best point, plots and rows).

use crate::sim::sweep::Metric;
use crate::sim::{Direction, Model};

crate::catalogue! {
    /// Messages of the Explore tab.
    pub enum Ex {
        Heading => "Explore: parameter sweeps", "Explorer : balayages de paramètres";
        Sweep => "Sweep", "Balayage";


        PresetSize => "Figure size", "Taille de la figure";
        PresetSizeTip => "Figure width 20 to 60 deg (9 points) by height 5 to 25 deg (5 points), both directions: fills the form and runs it",
            "Largeur de la figure de 20 à 60 deg (9 points) par hauteur de 5 à 25 deg (5 points), dans les deux sens : remplit le formulaire et le lance";
        PresetGains => "Controller gains", "Gains du pilote automatique";
        PresetGainsTip => "K_p 1 to 5 (5 points) by K_d 0.5 to 1.7 (4 points), both directions: fills the form and runs it",
            "K_p de 1 à 5 (5 points) par K_d de 0,5 à 1,7 (4 points), dans les deux sens : remplit le formulaire et le lance";
        Presets => "presets:", "préréglages :";

        Advanced => "Advanced: any real parameter", "Avancé : tout paramètre réel";
        KeyTip => "Which parameter to vary (Advanced lists every real-valued one)",
            "Le paramètre à faire varier (« Avancé » liste tous ceux à valeur réelle)";
        From => "from", "de";
        FromTip => "The first value of the key", "La première valeur du paramètre";
        To => "to", "à";
        ToTip => "The last value of the key", "La dernière valeur du paramètre";
        Points => "points", "points";
        PointsTip => "How many evenly spaced values from the first to the last ({min} to {max})",
            "Combien de valeurs régulièrement espacées de la première à la dernière (de {min} à {max})";

        FirstKey => "First key", "Premier paramètre";
        SecondKey => "Vary a second key (a grid)", "Faire varier un second paramètre (une grille)";
        SecondKeyTip => "Sweep every combination of two keys; the result is a heat map",
            "Balayer toutes les combinaisons de deux paramètres ; le résultat est une carte de chaleur";
        Directions => "directions:", "sens :";
        DownTip => "Fly every point as down-loops", "Voler chaque point en boucles descendantes";
        UpTip => "Fly every point as up-loops", "Voler chaque point en boucles montantes";
        Models => "models:", "modèles :";
        SeedTip => "The paper's model: lift, drag and yaw depend on the yaw rate (eq. 5)",
            "Le modèle de l'article\u{a0}: portance, traînée et lacet dépendent de la vitesse de lacet (éq. 5)";
        HdTip => "The Houska–Diehl baseline model", "Le modèle de référence de Houska–Diehl";
        EachRun => "each run", "chaque vol";
        Discarding => "discarding the first", "sans compter les premières";
        GustPatterns => "gust patterns", "motifs de rafales";
        GustPatternsTip => "Fly every point once per gust pattern (wind.seed 1 to N, at most {max}; kiteloop sweep --seeds 1:N): the plots draw the mean over the patterns with a band of ±1 standard deviation, how much one run depends on the gusts it met. 1: the Flight tab's own pattern only. Needs gusts: a gustiness above 0, or gustiness as the swept key.",
            "Faire voler chaque point une fois par motif de rafales (wind.seed de 1 à N, au plus {max}\u{a0}; kiteloop sweep --seeds 1:N)\u{a0}: les graphiques tracent la moyenne sur les motifs avec une bande de ±1 écart type, ce qu'un vol doit aux rafales qu'il a rencontrées. 1\u{a0}: le seul motif de l'onglet Vol. Il faut des rafales\u{a0}: des rafales au-dessus de 0, ou les rafales comme paramètre balayé.";
        BandKey => "band: ±1 s.d. over {n} gust patterns", "bande\u{a0}: ±1 écart type sur {n} motifs de rafales";
        RunsOf => "{rows} runs of {s} s of flight each (the other parameters as set on the Flight tab)",
            "{rows} vols de {s} s chacun (les autres paramètres comme réglés dans l'onglet Vol)";
        /// A problem the core names (its text stays English), as the form shows it.
        CannotRun => "{error}", "Impossible de lancer le balayage : {error}";
        Run => "Run sweep", "Lancer le balayage";
        RunTip => "Fly every point of the sweep on the worker threads; rows appear as they finish",
            "Voler chaque point du balayage sur les fils de calcul ; les résultats apparaissent au fur et à mesure";
        RunDisabledTip => "Fix the problem named above (or wait for the running sweep)",
            "Corrigez le problème indiqué ci-dessus (ou attendez la fin du balayage en cours)";
        Cancel => "Cancel", "Annuler";
        CancelTip => "Stop the sweep; the rows so far stay", "Arrêter le balayage ; les résultats déjà obtenus restent";

        Intro => "Choose one or two keys on the left (on a phone: Controls) and press Run sweep, or pick a preset.",
            "Choisissez un ou deux paramètres à gauche (sur un téléphone : Réglages) et appuyez sur Lancer le balayage, ou choisissez un préréglage.";
        ProgressTip => "Share of the sweep's runs done", "Part des vols du balayage terminés";
        Eta => ", about {s} s left", ", encore environ {s} s";
        OnPage => "on the page", "sur la page";
        Running => "{known} of {all} runs done {where}{eta}", "{known} vols sur {all} terminés {where}{eta}";
        Done => "{all} runs done in {s} s", "{all} vols terminés en {s} s";
        Cancelled => "cancelled after {known} of {all} runs", "annulé après {known} vols sur {all}";
        LiveWaits => "The live flight waits while the sweep runs on this tab.",
            "Le vol en direct attend pendant que le balayage tourne dans cet onglet.";
        BestBy => "best by", "meilleur selon";
        Higher => "higher is better", "le plus élevé est le meilleur";
        Lower => "lower is better", "le plus bas est le meilleur";
        Best => "Best: {best}", "Meilleur : {best}";
        BestAt => "{at}, {dir}, {model}: {value} {unit}", "{at}, {dir}, {model} : {value} {unit}";
        ReadoutSweep => "Sweep", "Balayage";
        ReadoutBest => "Best point", "Meilleur point";
        ReadoutRows => "Every point", "Tous les points";
        NoBestYet => "none yet (no run has flown a loop without crashing)", "aucun pour l'instant (aucun vol n'a fait une boucle sans s'écraser)";
        OnEdge => "On the edge of the range swept ({at}): widen the range to see whether it keeps {trend}.",
            "Au bord de la plage balayée ({at}) : élargissez la plage pour voir si la valeur continue de {trend}.";
        EdgeHighest => "{key}: the highest value tried", "{key} : la plus grande valeur essayée";
        EdgeLowest => "{key}: the lowest value tried", "{key} : la plus petite valeur essayée";
        Growing => "growing", "croître";
        Falling => "falling", "baisser";
        FlyThis => "Fly this", "Faire voler ce point";
        FlyThisTip => "Load the best point's parameters into the Flight and Compare tabs and fly it",
            "Charger les paramètres du meilleur point dans les onglets Vol et Comparer et le faire voler";
        Rows => "Rows ({known} of {all})", "Résultats ({known} sur {all})";
        ExportCsv => "Export rows (CSV)", "Exporter les résultats (CSV)";
        ExportCsvTip => "Save the rows as CSV, as kiteloop sweep --format csv writes them",
            "Enregistrer les résultats en CSV, comme les écrit kiteloop sweep --format csv";
        ExportJson => "Export sweep (JSON)", "Exporter le balayage (JSON)";
        ExportJsonTip => "Save the sweep (spec, changed parameters, rows) as kiteloop sweep --format json writes it",
            "Enregistrer le balayage (sa définition, les paramètres modifiés, les résultats) comme l'écrit kiteloop sweep --format json";
        CopyLinkTip => "Copy a link that opens this tab and runs this sweep",
            "Copier un lien qui ouvre cet onglet et relance ce balayage";

        MetricMean => "mean traction (kN)", "traction moyenne (kN)";
        MetricAmplitude => "traction swing, max − min (% of mean)", "variation de traction, max − min (% de la moyenne)";
        MetricDel => "damage-equivalent load (kN)", "charge équivalente de dommage (kN)";
        ShortAmplitude => "swing (% of mean)", "variation (% de la moyenne)";
        ShortDel => "DEL (kN)", "CED (kN)";

        Series => "{dir}, {model}", "{dir}, {model}";
        Dashed => "{name} (dashed)", "{name} (en tirets)";
        BestRing => "best point (yellow ring)", "meilleur point (anneau jaune)";
        BestPoint => "best point", "meilleur point";
        HeatOf => "heat map of", "carte de chaleur de";
        HeatDirTip => "Show the runs flown in this direction", "Montrer les vols dans ce sens";
        HeatModelTip => "Show the runs flown with this model", "Montrer les vols avec ce modèle";
        HeatCaption => "Colour: {metric}; grey cells crashed, did not run or flew no whole loop; the ring marks the best cell. Hover a cell for its numbers.",
            "Couleur : {metric} ; les cases grises se sont écrasées, n'ont pas volé ou n'ont fait aucune boucle complète ; l'anneau marque la meilleure case. Survolez une case pour voir ses valeurs.";
        CellNumbers => "mean traction {mean} kN\nswing {swing} % of mean\nDEL {del} kN",
            "traction moyenne {mean} kN\nvariation {swing} % de la moyenne\nCED {del} kN";
        NoLoopFlown => "no loop flown", "aucune boucle volée";

        ColDirection => "direction", "sens";
        ColModel => "model", "modèle";
        ColMean => "mean (kN)", "moyenne (kN)";
        ColLoops => "loops", "boucles";
        ColCrashed => "crashed", "écrasé";
        CellDown => "down", "descendant";
        CellUp => "up", "montant";
        CellSeed => "the paper's", "de l'article";
        CellHd => "Houska–Diehl", "Houska–Diehl";
        No => "no", "non";
        NoWholeLoop => "no; no whole loop", "non ; aucune boucle complète";
        NoWholeLoopTip => "No loop was completed after the discarded start: fly longer",
            "Aucune boucle n'a été terminée après le début non compté : volez plus longtemps";
    }
}

impl Ex {
    /// A metric's name (the core's `Metric::label`, which the CLI prints, in English).
    pub fn metric(m: Metric) -> Ex {
        match m {
            Metric::Mean => Ex::MetricMean,
            Metric::Amplitude => Ex::MetricAmplitude,
            Metric::Del => Ex::MetricDel,
        }
    }

    /// A metric's axis title, short enough for a plot's height.
    pub fn metric_short(m: Metric) -> Ex {
        match m {
            Metric::Mean => Ex::MetricMean,
            Metric::Amplitude => Ex::ShortAmplitude,
            Metric::Del => Ex::ShortDel,
        }
    }

    /// A row's direction (`"down"`, `"up"`) in the table's cell.
    pub fn cell_direction(d: &str) -> Ex {
        if d == Direction::Up.as_str() {
            Ex::CellUp
        } else {
            Ex::CellDown
        }
    }

    /// A row's model (`"seed"`, `"houska-diehl"`) in the table's cell.
    pub fn cell_model(m: &str) -> Ex {
        if m == Model::HouskaDiehl.as_str() {
            Ex::CellHd
        } else {
            Ex::CellSeed
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn the_metric_names_match_the_core_s_in_english() {
        for m in Metric::ALL {
            assert_eq!(Ex::metric(m).text_in(Lang::En), m.label());
        }
    }
}
