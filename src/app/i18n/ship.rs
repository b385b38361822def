//! Messages of the Towing tab's ship panel (what the kite saves a ship: fuel at a speed, or
//! speed at a power) and of its force matrix (IMO's F_ij over wind speed and angle off the
//! bow).

crate::catalogue! {
    /// Messages of the ship panel and the force matrix.
    pub enum Sh {
        // The ship panel.
        Title => "What the kite saves the ship", "Ce que le cerf-volant fait gagner au navire";
        ModeLabel => "The kite is used to:", "Le cerf-volant sert à\u{a0}:";
        ModeFuel => "save fuel", "économiser du carburant";
        ModeFuelTip => "The ship keeps its speed; the kite's pull lets the engine run lighter: engine power and fuel saved.",
            "Le navire garde sa vitesse\u{a0}; la traction du cerf-volant soulage le moteur\u{a0}: puissance et carburant économisés.";
        ModeSpeed => "go faster", "aller plus vite";
        ModeSpeedTip => "The engine keeps its power; the kite's pull adds to its thrust: the speed where the hull's resistance equals both (a search over runs).",
            "Le moteur garde sa puissance\u{a0}; la traction du cerf-volant s'ajoute à sa poussée\u{a0}: la vitesse où la résistance de la coque égale les deux (une recherche sur plusieurs vols).";
        ShipSpeed => "ship speed", "vitesse du navire";
        ShipSpeedTip => "How fast the ship sails, in knots (1 kn = 1852 m/h); key ship.speed_m_s in m/s. The hull's resistance grows with the square of it.",
            "La vitesse du navire, en nœuds (1 nd = 1852 m/h)\u{a0}; clé ship.speed_m_s en m/s. La résistance de la coque croît comme son carré.";
        EnginePower => "engine power", "puissance du moteur";
        EnginePowerTip => "The main engine's power P_B held fixed in this mode, in kW; key ship.engine_power_w in W. η_T of it drives the ship.",
            "La puissance P_B du moteur principal, tenue fixe dans ce mode, en kW\u{a0}; clé ship.engine_power_w en W. La part η_T fait avancer le navire.";
        Resistance => "hull resistance", "résistance de la coque";
        ResistanceTip => "R(V): the water's drag on the hull at this speed ({model}); the engine (and the kite) must pull this much.",
            "R(V)\u{a0}: la traînée de l'eau sur la coque à cette vitesse ({model})\u{a0}; le moteur (et le cerf-volant) doivent tirer autant.";
        Quadratic => "R₀ (V/V₀)² through the ship's resistance point", "R₀ (V/V₀)² par le point de résistance du navire";
        Holtrop => "Holtrop–Mennen 1982 from the hull's form", "Holtrop–Mennen 1982 d'après la forme de la coque";
        Pull => "kite's forward pull", "traction du cerf-volant vers l'avant";
        NowCol => "now", "maintenant";
        MeanCol => "over whole loops", "sur des boucles entières";
        PullMean => "kite's forward pull, mean", "traction du cerf-volant vers l'avant, moyenne";
        PullTip => "F: the line's pull along the course, averaged over whole loops (the readouts above give it too).",
            "F\u{a0}: la traction de la ligne le long de la route, moyennée sur des boucles entières (les lectures ci-dessus la donnent aussi).";
        PowerSaved => "engine power saved", "puissance du moteur économisée";
        PowerSavedTip => "F·V/η_T: the propulsive power the kite gives (F·V) divided by the transmission efficiency η_T = {eta}.",
            "F·V/η_T\u{a0}: la puissance propulsive donnée par le cerf-volant (F·V) divisée par le rendement de transmission η_T = {eta}.";
        FuelSaved => "fuel saved per day", "carburant économisé par jour";
        FuelSavedTip => "Engine power saved × the engine's specific fuel consumption ({sfoc} g/kWh) × 24 h.",
            "Puissance économisée × la consommation spécifique du moteur ({sfoc} g/kWh) × 24 h.";
        Share => "share of the engine", "part du moteur";
        ShareTip => "Engine power saved over the engine power the hull needs at this speed, R(V)·V/η_T = {need}.",
            "Puissance économisée sur la puissance que la coque demande à cette vitesse, R(V)·V/η_T = {need}.";
        AtRest => "The ship is at rest: it needs no engine and the kite saves nothing. Give it a speed.",
            "Le navire est à l'arrêt\u{a0}: il n'a pas besoin de moteur et le cerf-volant n'économise rien. Donnez-lui une vitesse.";
        SpeedAlone => "speed, engine alone", "vitesse, moteur seul";
        SpeedAloneTip => "The speed where the hull's resistance R(V) equals the engine's thrust η_T P_B / V.",
            "La vitesse où la résistance de la coque R(V) égale la poussée du moteur η_T P_B / V.";
        SpeedKite => "speed with the kite", "vitesse avec le cerf-volant";
        SpeedKiteTip => "The speed where R(V) = η_T P_B / V + F(V): the kite's pull F depends on the speed through the apparent wind, so each try is a whole run.",
            "La vitesse où R(V) = η_T P_B / V + F(V)\u{a0}: la traction F dépend de la vitesse par le vent apparent, donc chaque essai est un vol entier.";
        Gain => "speed gained", "vitesse gagnée";
        Find => "Find the speed", "Trouver la vitesse";
        FindTip => "Fly the kite at several ship speeds until thrust + kite = resistance, to 0.01 kn (a background job; each run as long as sim.duration_s).",
            "Faire voler le cerf-volant à plusieurs vitesses du navire jusqu'à poussée + cerf-volant = résistance, à 0,01 nd près (un calcul en arrière-plan\u{a0}; chaque vol dure sim.duration_s).";
        FindCancel => "Stop the search", "Arrêter la recherche";
        Searching => "run {n} at {v} kn…", "vol {n} à {v} nd…";
        Found => "found in {n} runs, {s} s", "trouvée en {n} vols, {s} s";
        NotFound => "No answer: {why}", "Pas de réponse\u{a0}: {why}";
        FlyFound => "Fly at this speed", "Voler à cette vitesse";
        FlyFoundTip => "Set the ship's speed to the speed found, so the live readouts fly it", "Régler la vitesse du navire sur la vitesse trouvée, pour que les lectures en direct la fassent voler";
        WhyFound => "the speed with the kite", "la vitesse avec le cerf-volant";
        StaleSearch => "Found for other settings: search again to follow them.", "Trouvée pour d'autres réglages\u{a0}: recherchez à nouveau pour les suivre.";
        Waiting => "–", "–";

        // The force matrix.
        MatrixTitle => "Force matrix (IMO)", "Matrice des forces (OMI)";
        MatrixIntro => "IMO's force matrix for wind-assisted ships (MEPC.1/Circ.815): the kite's mean forward pull in kN at every true wind speed and angle off the bow (0° = wind from ahead), at the ship's speed {v} kn; each cell flown down- and up-loops, the better kept.",
            "La matrice des forces de l'OMI pour les navires à propulsion vélique (MEPC.1/Circ.815)\u{a0}: la traction moyenne vers l'avant du cerf-volant en kN pour chaque vitesse du vent réel et angle depuis l'étrave (0° = vent de face), à la vitesse du navire {v} nd\u{a0}; chaque case volée en boucles descendantes et montantes, la meilleure retenue.";
        MatrixRun => "Compute the matrix", "Calculer la matrice";
        MatrixRunTip => "Fly {runs} runs of {s} s ({cells} cells × 2 directions) as a background job, as `kiteloop matrix` does",
            "Faire {runs} vols de {s} s ({cells} cases × 2 sens) en arrière-plan, comme `kiteloop matrix`";
        MatrixCancel => "Stop the matrix", "Arrêter la matrice";
        MatrixRunning => "{done} of {all} runs · {s} s", "{done} vols sur {all} · {s} s";
        MatrixDone => "{all} runs in {s} s", "{all} vols en {s} s";
        MatrixCancelled => "stopped after {done} of {all} runs", "arrêtée après {done} vols sur {all}";
        MatrixStale => "Computed for other settings than the ones flying now: compute it again to follow them.",
            "Calculée pour d'autres réglages que ceux qui volent maintenant\u{a0}: recalculez-la pour les suivre.";
        MatrixName => "Force matrix: wind speed {lo} to {hi} m/s upwards, angle off the bow 0° to 180° rightwards; a click on a cell flies that wind",
            "Matrice des forces\u{a0}: vitesse du vent de {lo} à {hi} m/s vers le haut, angle depuis l'étrave de 0° à 180° vers la droite\u{a0}; un clic sur une case fait voler ce vent";
        AxisSpeedUp => "rows: true wind speed (m/s), upwards", "lignes\u{a0}: vitesse du vent réel (m/s), vers le haut";
        AxisAngle => "wind angle off the bow (°)", "angle du vent depuis l'étrave (°)";
        Legend => "forward pull (kN)", "traction vers l'avant (kN)";
        NoFlightCell => "× no flight", "× pas de vol";
        CellText => "{w} m/s, {a}° off the bow: {f}", "{w} m/s, {a}° de l'étrave\u{a0}: {f}";
        CellNoFlight => "no flight", "pas de vol";
        CellTip => "Fly this wind live: {w} m/s from {a}° off the bow ({dir})", "Faire voler ce vent en direct\u{a0}: {w} m/s à {a}° de l'étrave ({dir})";
        WhyCell => "the matrix's cell {w} m/s, {a}° off the bow", "la case de la matrice {w} m/s, {a}° de l'étrave";
        Cells => "The matrix's cells", "Les cases de la matrice";
        ExportCsv => "Matrix CSV", "Matrice CSV";
        ExportCsvTip => "Save the force matrix in IMO's layout, as `kiteloop matrix --format csv` writes it",
            "Enregistrer la matrice des forces au format de l'OMI, comme l'écrit `kiteloop matrix --format csv`";
        ExportJson => "Matrix JSON", "Matrice JSON";
        ExportJsonTip => "Save the matrix with every run, as `kiteloop matrix --format json` writes it",
            "Enregistrer la matrice avec chaque vol, comme l'écrit `kiteloop matrix --format json`";
        Cli => "The same from the command line: {cmd}", "La même en ligne de commande\u{a0}: {cmd}";
        Effective => "Over the {name}: Σ F·W = {f} kN, f_eff·P_eff = {kw} kW (P_ij = 0: a passive kite draws no power), fuel saved {t} t per {h} h at sea; no forward pull in {none} % of the wind.",
            "Sur la {name}\u{a0}: Σ F·W = {f} kN, f_eff·P_eff = {kw} kW (P_ij = 0\u{a0}: un cerf-volant passif ne consomme rien), carburant économisé {t} t pour {h} h en mer\u{a0}; aucune traction vers l'avant dans {none} % du vent.";
        Illustrative => "illustrative wind matrix (Weibull k = 2, c = 8 m/s, directions uniform; not IMO's, not a route's)",
            "matrice de vent illustrative (Weibull k = 2, c = 8 m/s, directions uniformes\u{a0}; ni celle de l'OMI, ni celle d'une route)";
        Uploaded => "wind matrix {file}", "matrice de vent {file}";
        WindFile => "Wind matrix file…", "Fichier de matrice de vent…";
        WindFileTip => "Choose your route's wind probability matrix (CSV: wind_speed_m_s,<angles off the bow>… then one row per speed, summing to 1; docs/MODEL.md)",
            "Choisir la matrice de probabilité du vent de votre route (CSV\u{a0}: wind_speed_m_s,<angles depuis l'étrave>… puis une ligne par vitesse, de somme 1\u{a0}; docs/MODEL.md)";
        WindIllustrative => "Illustrative wind", "Vent illustratif";
        WindIllustrativeTip => "Go back to the illustrative wind matrix", "Revenir à la matrice de vent illustrative";
        WindBad => "The wind matrix was not used ({why}); the previous one is kept.", "La matrice de vent n'a pas été utilisée ({why})\u{a0}; la précédente est gardée.";
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn french_double_punctuation_has_no_break_spaces() {
        for m in Sh::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
        }
    }
}
