//! Messages of the class log: its buttons, its window's table, the printed sheet and what
//! the text layer reads of it.

crate::catalogue! {
    /// Messages of the class log.
    pub enum Lg {
        Add => "Add this run", "Ajouter ce vol";
        AddTip => "Record this run in the class log (key A): its settings as a link and its numbers averaged over the whole loops it has flown",
            "Noter ce vol dans le journal de la classe (touche A)\u{a0}: ses réglages sous forme de lien et ses chiffres moyennés sur les boucles complètes déjà volées";
        AddWait => "Wait for the first whole loop: the log records loop averages, never a value of one instant",
            "Attendez la première boucle complète\u{a0}: le journal note des moyennes sur les boucles, jamais la valeur d'un instant";
        Log => "Log ({n})", "Journal ({n})";
        LogTip => "Show or hide the class log: the runs recorded, kept by this browser",
            "Afficher ou cacher le journal de la classe\u{a0}: les vols notés, gardés par ce navigateur";
        Title => "Class log", "Journal de la classe";
        Empty => "No run recorded yet. Fly a run on Flight, Compare or Towing and press “Add this run” (key A) once it has flown a loop.",
            "Aucun vol noté pour l'instant. Faites voler un vol sur Vol, Comparer ou Remorquage et appuyez sur «\u{a0}Ajouter ce vol\u{a0}» (touche A) après une boucle.";
        Added => "Added to the class log: row {n} ({loops} loops averaged).", "Ajouté au journal de la classe\u{a0}: ligne {n} ({loops} boucles moyennées).";
        AddedTwo => "Added to the class log: rows {a} and {b} (down- and up-loops).", "Ajouté au journal de la classe\u{a0}: lignes {a} et {b} (boucles descendantes et montantes).";
        NotYet => "Not added: the run has not flown a whole loop yet.", "Non ajouté\u{a0}: le vol n'a pas encore fait de boucle complète.";
        NotHere => "This tab records no runs: add runs on Flight, Compare or Towing.", "Cet onglet ne note aucun vol\u{a0}: ajoutez des vols sur Vol, Comparer ou Remorquage.";
        Fly => "Fly {n}", "Voler {n}";
        FlyTip => "Fly row {n} again from its link", "Refaire voler la ligne {n} depuis son lien";
        Compare => "Compare {n}", "Comparer {n}";
        CompareTip => "Compare row {n} (A) with the settings now (B) on the Compare tab, in lockstep",
            "Comparer la ligne {n} (A) aux réglages actuels (B) dans l'onglet Comparer, en parallèle";
        SameAsNow => "Row {n} has the settings flying now: change something to compare.",
            "La ligne {n} a les réglages du vol actuel\u{a0}: changez quelque chose pour comparer.";
        Remove => "Remove {n}", "Retirer {n}";
        RemoveTip => "Remove row {n} from the log", "Retirer la ligne {n} du journal";
        Removed => "Row {n} removed from the class log.", "Ligne {n} retirée du journal de la classe.";
        Csv => "CSV", "CSV";
        CsvTip => "Save the log as a CSV table (one row per run, SI units)", "Enregistrer le journal en tableau CSV (une ligne par vol, unités SI)";
        Json => "JSON", "JSON";
        JsonTip => "Save the log as JSON (the same fields as the CSV)", "Enregistrer le journal en JSON (les mêmes champs que le CSV)";
        Sheet => "Sheet to print", "Feuille à imprimer";
        SheetTip => "Save the log as a one-page sheet to print, with the lesson's question on top: open the file and print it",
            "Enregistrer le journal en une feuille à imprimer, la question de la leçon en haut\u{a0}: ouvrez le fichier et imprimez-le";
        Clear => "Clear…", "Tout effacer…";
        ClearTip => "Remove every row (asks first)", "Retirer toutes les lignes (demande d'abord)";
        ClearSure => "Clear all {n} rows", "Effacer les {n} lignes";
        ClearSureTip => "Remove every row of the log now: this cannot be undone (save the CSV first)",
            "Retirer maintenant toutes les lignes du journal\u{a0}: impossible d'annuler (enregistrez d'abord le CSV)";
        Keep => "Keep them", "Les garder";
        KeepTip => "Keep the rows", "Garder les lignes";
        Cleared => "The class log is empty.", "Le journal de la classe est vide.";
        Close => "Close", "Fermer";
        CloseTip => "Close the class log (its rows stay)", "Fermer le journal de la classe (ses lignes restent)";
        Unreadable => "The class log this browser kept could not be read ({why}); it starts empty.",
            "Le journal de la classe gardé par ce navigateur est illisible ({why})\u{a0}; il repart vide.";
        ColRow => "Row", "Ligne";
        ColTab => "Tab", "Onglet";
        ColDirection => "Direction", "Sens";
        ColModel => "Model", "Modèle";
        ColWind => "Wind, m/s", "Vent, m/s";
        ColAngle => "Wind angle δ, °", "Angle du vent δ, °";
        ColShip => "Ship, m/s", "Navire, m/s";
        ColLoops => "Loops averaged", "Boucles moyennées";
        ColTraction => "Mean traction, kN", "Traction moyenne, kN";
        ColForward => "Forward pull, kN", "Traction vers l'avant, kN";
        ColSide => "Sideways pull, kN", "Traction latérale, kN";
        ColSwing => "Swing, kN", "Amplitude, kN";
        ColSwingPct => "Swing, %", "Amplitude, %";
        ColDel => "DEL, kN", "DEL, kN";
        SheetTitle => "kiteloop: class log", "kiteloop\u{a0}: journal de la classe";
        SheetQuestion => "Lesson {n}, {title}: {question}", "Leçon {n}, {title}\u{a0}: {question}";
        SheetFooter => "Each number is the mean over the whole loops named, phase-averaged (never one instant); ± is the standard error from the per-loop means. Each row's link flies it again at {site}.",
            "Chaque nombre est la moyenne sur les boucles complètes indiquées, moyennée en phase (jamais un instant)\u{a0}; ± est l'erreur type tirée des moyennes par boucle. Le lien de chaque ligne le refait voler sur {site}.";
        Readout => "Class log", "Journal de la classe";
        ReadoutNone => "no run recorded", "aucun vol noté";
        ReadoutRow => "row {n}: {tab}, {direction}, {model}, wind {wind} m/s at {angle}°, ship {ship} m/s: traction {traction} ± {se} kN, forward {forward} kN, sideways {side} kN, swing {swing} kN, DEL {del} kN, over {loops} loops",
            "ligne {n}\u{a0}: {tab}, {direction}, {model}, vent {wind} m/s à {angle}°, navire {ship} m/s\u{a0}: traction {traction} ± {se} kN, vers l'avant {forward} kN, latérale {side} kN, amplitude {swing} kN, DEL {del} kN, sur {loops} boucles";
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn french_typography() {
        for m in Lg::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
            assert!(!m.text_in(Lang::En).contains('\u{a0}'), "{m:?}");
        }
    }
}
