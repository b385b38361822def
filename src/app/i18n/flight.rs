//! Messages of the Flight and Compare tabs: the flight sphere's labels, marks and hover
//! texts, the down/up sketch, the keys over the sphere, the plots (titles, axes, hover
//! texts), the plots column's summary and Table 4, the view's overlays and the Compare
//! tab's texts (its verdict is [`super::verdict::verdict_text`]).

use super::num;

crate::catalogue! {
    /// Messages of the Flight and Compare tabs.
    pub enum Fl {
        // The sphere.
        Zenith => "zenith", "zénith";
        Ship => "ship", "navire";
        Wind => "wind {speed} m/s", "vent {speed} m/s";
        FlightSphere => "Flight sphere", "Sphère de vol";
        CompareSphere => "Compare sphere", "Sphère de comparaison";
        SphereHelp => "{what}: drag or arrow keys to orbit, scroll, pinch or +/- to zoom",
            "{what}\u{a0}: faites glisser ou utilisez les flèches pour tourner autour, la molette, le pincement ou +/- pour zoomer";
        Hint => "point at a mark to see what it is · drag or arrows: orbit · scroll, pinch or +/-: zoom",
            "pointez une marque pour savoir ce qu'elle est · glisser ou flèches\u{a0}: tourner · molette, pincement ou +/-\u{a0}: zoom";
        RunKite => "The {label} kite: its ring marks \"you are here\" on the phase plot too.",
            "Le cerf-volant «\u{a0}{label}\u{a0}»\u{a0}: son anneau marque aussi «\u{a0}vous êtes ici\u{a0}» sur le graphique de phase.";

        // The force arrows (in `Forces::to_array`'s order, then the apparent wind).
        ForceLift => "lift", "portance";
        ForceKiteDrag => "kite drag", "traînée du cerf-volant";
        ForceLineDrag => "line drag", "traînée de la ligne";
        ForceGravity => "gravity + buoyancy", "poids + poussée d'Archimède";
        ForceTether => "tether pull", "tension de la ligne";
        ForceWind => "apparent wind", "vent apparent";

        // The marks on the figure and their hover texts.
        PhaseZero => "phase 0", "phase 0";
        HoverPath => "Target figure-eight the controller follows (eq. 15). Solid: the straights through the centre crossing; dashed: the turns at the ends.",
            "Le huit que suit le pilote automatique (éq. 15). En trait plein\u{a0}: les lignes droites qui se croisent au centre\u{a0}; en tirets\u{a0}: les virages aux extrémités.";
        HoverTurn => "A turn at the end of the figure-eight (dashed): the phase plot shades these parts of the loop.",
            "Un virage au bout du huit (en tirets)\u{a0}: le graphique de phase grise ces parties de la boucle.";
        HoverValidation => "Validation radius (eq. 14, kite speed × TR): the controller aims at the next target point once the kite is inside this circle.",
            "Rayon de validation (éq. 14, vitesse du cerf-volant × TR)\u{a0}: le pilote automatique vise le point cible suivant dès que le cerf-volant est dans ce cercle.";
        HoverTargetPoint => "Target point: the point of the figure-eight the controller steers the kite towards now.",
            "Point cible\u{a0}: le point du huit vers lequel le pilote automatique dirige le cerf-volant en ce moment.";
        HoverPhaseOrigin => "Phase 0: each loop starts when the kite passes this centre crossing; the phase plot's 0 % and 100 % are here.",
            "Phase 0\u{a0}: chaque boucle commence quand le cerf-volant passe ce croisement central\u{a0}; le 0\u{a0}% et le 100\u{a0}% du graphique de phase sont ici.";
        HoverKite => "The kite, coloured by its traction (the trail's scale); its ring marks \"you are here\" on the phase plot too.",
            "Le cerf-volant, coloré selon sa traction (l'échelle de la trace)\u{a0}; son anneau marque aussi «\u{a0}vous êtes ici\u{a0}» sur le graphique de phase.";
        HoverShip => "The ship: the kite's line is fixed to it at the attachment height.",
            "Le navire\u{a0}: la ligne du cerf-volant y est fixée à la hauteur d'attache.";
        HoverWind => "The apparent wind the ship feels at the reference height: the true wind and the ship's own motion together (the true wind itself when the ship is at rest); in gusts its length and speed follow the gust the kite meets now.",
            "Le vent apparent que ressent le navire à la hauteur de référence\u{a0}: le vent réel et le mouvement du navire ensemble (le vent réel lui-même quand le navire est à l'arrêt)\u{a0}; par rafales, sa longueur et sa vitesse suivent la rafale que rencontre le cerf-volant.";
        HoverChevron => "Arrowheads: the way the kite flies round the figure-eight.",
            "Pointes de flèche\u{a0}: le sens dans lequel le cerf-volant parcourt le huit.";
        HoverTrail => "The kite's trail over the last seconds, coloured by traction.",
            "La trace du cerf-volant sur les dernières secondes, colorée selon la traction.";

        // The down/up sketch.
        SketchDown => "up the middle,\ndown at the ends", "monte au centre,\ndescend aux bouts";
        SketchUp => "down the middle,\nup at the ends", "descend au centre,\nmonte aux bouts";
        SketchName => "sketch: down-loops and up-loops", "croquis\u{a0}: boucles descendantes et montantes";
        SketchHover => "Down-loops or up-loops: the same figure-eight flown either way round. Down-loops climb through the centre crossing and turn downwards at each end; up-loops descend through the centre and turn upwards. The paper asks which pulls harder.",
            "Boucles descendantes ou boucles montantes\u{a0}: le même huit parcouru dans un sens ou dans l'autre. Les boucles descendantes montent en passant le croisement central et tournent vers le bas à chaque bout\u{a0}; les boucles montantes descendent au centre et tournent vers le haut. L'article se demande lesquelles tirent le plus fort.";

        // The keys over the sphere.
        TrailKey => "trail: traction (kN)", "trace\u{a0}: traction (kN)";
        ForcesKey => "forces on the kite (kN)", "forces sur le cerf-volant (kN)";
        ForceValue => "{name}: {value}", "{name}\u{a0}: {value}";
        ArrowScale => "arrow length proportional to force (tether = r/4); wind: 30 m/s = r/5",
            "longueur des flèches proportionnelle à la force (ligne = r/4)\u{a0}; vent\u{a0}: 30 m/s = r/5";

        // The plots.
        SecondNone => "none", "aucun";
        SecondWind => "wind speed", "vitesse du vent";
        SecondRoll => "roll angle", "angle de roulis";
        Time => "time (s)", "temps (s)";
        TractionAxis => "traction (kN)", "traction (kN)";
        WindAxis => "wind (m/s)", "vent (m/s)";
        WindAtKiteName => "true wind at the kite", "vent réel au cerf-volant";
        ApparentWindName => "apparent wind", "vent apparent";
        RollAxis => "roll (deg)", "roulis (deg)";
        RollName => "roll φ_b", "roulis φ_b";
        Traction => "traction", "traction";
        RunningMean => "running mean since start", "moyenne depuis le départ";
        RunningMeanKey => "- - running mean since start", "- - moyenne depuis le départ";
        TheoryName => "simple theory (crosswind law)", "théorie simple (loi du vol transversal)";
        TheoryKey => "- - simple theory (crosswind law)", "- - théorie simple (loi du vol transversal)";
        TheoryToggle => "simple theory", "théorie simple";
        TheoryToggleTip => "Draw, dashed, the tension Loyd's zero-mass crosswind law gives at each instant, F ≈ ½ ρ A C_R w_r² (1 + (C_L/C_D)²), from that instant's C_L, C_D and the wind's component along the line w_r: how far the full dynamics (weight, mass, turns) part from the textbook.",
            "Tracer en tirets la tension que donne à chaque instant la loi du vol transversal sans masse de Loyd, F ≈ ½ ρ A C_R w_r² (1 + (C_L/C_D)²), avec les C_L, C_D de l'instant et la composante du vent le long de la ligne w_r\u{a0}: l'écart entre la dynamique complète (poids, masse, virages) et le manuel.";
        Zoom => "zoom", "zoom";
        ZoomTip => "Fit the traction axis to the curves. Off: the axis starts at 0, so small wiggles look small.",
            "Ajuster l'axe de la traction aux courbes. Désactivé\u{a0}: l'axe part de 0, si bien que les petites variations restent petites.";
        LiveHover => "{name}\nt = {t} s\n{value}", "{name}\nt = {t} s\n{value}";
        PhaseAxis => "phase of the loop (% of one figure-eight)", "phase de la boucle (% d'un huit)";
        Percent => "{v} %", "{v}\u{a0}%";
        OfTheLoop => "{v} % of the loop", "{v}\u{a0}% de la boucle";
        Turn => "turn", "virage";

        // The plots column.
        PullAtShip => "Pull at the ship", "Traction sur le navire";
        PullForward => "forward {now} (mean {mean})", "vers l'avant {now} (moyenne {mean})";
        PullForwardTip => "The line's pull along the ship's course, T sinΘ cosΦ: now, and averaged over whole loops as the traction is.",
            "La traction de la ligne le long de la route du navire, T sinΘ cosΦ\u{a0}: maintenant, et moyennée sur des boucles entières comme la traction.";
        PullSide => "sideways {now} (mean {mean}, +: to port)", "sur le côté {now} (moyenne {mean}, +\u{a0}: à bâbord)";
        PullSideTip => "The line's pull across the course, T sinΘ sinΦ (to port positive): it pushes the ship sideways and heels it.",
            "La traction de la ligne en travers de la route, T sinΘ sinΦ (positive vers bâbord)\u{a0}: elle pousse le navire sur le côté et le fait gîter.";
        CableTraction => "Cable traction, last {s} s", "Traction du câble, {s} dernières secondes";
        SecondPlot => "second plot:", "second graphique\u{a0}:";
        WindTitle => "Wind speed at the kite, last {s} s", "Vitesse du vent au cerf-volant, {s} dernières secondes";
        RollTitle => "Roll angle, last {s} s", "Angle de roulis, {s} dernières secondes";
        PhaseTitle => "Phase-averaged traction over the period", "Traction moyenne selon la phase de la boucle";
        Averaging => "Averaging starts after {s} s of flight and is updated after every completed loop; the {base} baseline flies alongside with identical settings.",
            "La moyenne commence après {s} s de vol et se met à jour après chaque boucle complète\u{a0}; la référence «\u{a0}{base}\u{a0}» vole en parallèle avec les mêmes réglages.";
        NoLoopBeforeCrash => "No loop was completed before the crash.", "Aucune boucle n'a été terminée avant l'écrasement.";
        WaitingFirst => "Waiting for the first loop: averaging starts in {left} s (t = {t} s).",
            "En attente de la première boucle\u{a0}: la moyenne commence dans {left} s (t = {t} s).";
        FirstOnItsWay => "Averaging: the first complete loop is on its way (t = {t} s).",
            "Moyenne\u{a0}: la première boucle complète est en cours (t = {t} s).";
        BaselineCrashed => "The {base} baseline crashed at {t} s: {reason}",
            "La référence «\u{a0}{base}\u{a0}» s'est écrasée à {t} s\u{a0}: {reason}";
        Table4 => "Table 4", "Tableau 4";
        RowMean => "mean (kN)", "moyenne (kN)";
        RowMax => "max (kN)", "max (kN)";
        RowMin => "min (kN)", "min (kN)";
        RowAmplitude => "swing, max − min (kN)", "variation, max − min (kN)";
        RowAmplitudePct => "swing (%)", "variation (%)";
        RowAmplitudeOfMean => "swing (% of mean)", "variation (% de la moyenne)";
        RowPeriod => "period (s)", "période (s)";
        RowLoops => "loops averaged", "boucles moyennées";
        RowDel => "line fatigue, DEL (kN)", "fatigue de la ligne, CED (kN)";
        DelTip => "Damage-equivalent load: the steady swing (N, once a second) that would tire the lines as much as all the rainflow-counted swings of the traction after the discarded start. Exponent m = fatigue.wohler_exponent (default 4, steel wire rope); see docs/MODEL.md, \"Line fatigue\".",
            "Charge équivalente de dommage (CED)\u{a0}: la variation régulière (N, une fois par seconde) qui fatiguerait les lignes autant que toutes les variations de la traction comptées par la méthode rainflow après le début non compté. Exposant m = fatigue.wohler_exponent (4 par défaut, câble d'acier)\u{a0}; voir docs/MODEL.md, «\u{a0}Line fatigue\u{a0}».";
        Relative => "Mean traction of {main}: {d} % relative to {base}.",
            "Moyenne de «\u{a0}{main}\u{a0}»\u{a0}: {d}\u{a0}% par rapport à «\u{a0}{base}\u{a0}».";

        // The Flight tab's view and controls.
        TrailOption => "trail coloured by traction", "trace colorée selon la traction";
        CameraHelp => "The camera: drag the view or use the arrow keys; \"Reset view\" is on the view.",
            "La caméra\u{a0}: faites glisser la vue ou utilisez les flèches\u{a0}; «\u{a0}Vue initiale\u{a0}» est sur la vue.";
        CrashedAt => "Crashed at {t} s", "Écrasé à {t} s";
        RestartRun => "Restart run", "Relancer";
        KeyR => "Key R", "Touche R";
        ResetAll => "Reset All", "Tout réinitialiser";
        ResetView => "Reset view", "Vue initiale";
        ResetViewTip => "Back to the default camera", "Revenir à la caméra par défaut";
        Forces => "force arrows", "flèches";
        ForcesTip => "Show the force arrows on the kite", "Afficher les flèches des forces sur le cerf-volant";

        // The Compare tab.
        RunWithModel => "{dir}, {model}", "{dir}, {model}";
        Baselines => "each direction's Houska–Diehl baseline too", "aussi la référence Houska–Diehl de chaque sens";
        BaselinesTip => "Four runs instead of two: restarts the comparison",
            "Quatre vols au lieu de deux\u{a0}: relance la comparaison";
        SameGusts => "Both directions fly the same gusts (gustiness {i}, gust pattern number {seed}), so the difference is the direction's, not the wind's; its ± allows for slow gusts (batch means).",
            "Les deux sens volent dans les mêmes rafales (rafales {i}, motif de rafales n°\u{a0}{seed}), si bien que l'écart vient du sens, pas du vent\u{a0}; son ± tient compte des rafales lentes (moyennes par lots).";
        BothDirections => "Both directions fly every setting here; changing one restarts both.",
            "Les deux sens volent avec tous les réglages d'ici\u{a0}; en changer un relance les deux.";
        ComparedForward => "Compared: the forward pull on the ship, T sinΘ cosΦ (the wind is {deg}° off the stern).",
            "Comparée\u{a0}: la traction vers l'avant sur le navire, T sinΘ cosΦ (le vent est à {deg}° de l'arrière).";
        ComparedTip => "Full downwind the verdict compares the line's traction, as the paper does; with the wind at an angle to the course only the part of the pull along the course moves the ship, so the verdict compares that (as kiteloop compare does).",
            "Au plein vent arrière, le verdict compare la traction de la ligne, comme l'article\u{a0}; quand le vent fait un angle avec la route, seule la part de la traction le long de la route fait avancer le navire, et le verdict compare donc celle-ci (comme kiteloop compare).";
        VerdictTip => "The uncertainty is the standard error of the difference of the two means, from the spread of the per-loop means (docs/MODEL.md, \"Comparing two runs\"). A winner is named only once the difference exceeds twice it.",
            "L'incertitude est l'erreur type de la différence des deux moyennes, tirée de la dispersion des moyennes par boucle (docs/MODEL.md, «\u{a0}Comparing two runs\u{a0}»). Un gagnant n'est désigné qu'une fois que l'écart dépasse le double de l'incertitude.";
        ToGo => "Averaging starts after {s} s of flight: {left} s to go.",
            "La moyenne commence après {s} s de vol\u{a0}: encore {left} s.";
        RunCrashed => "The {run} run crashed at {t} s: {reason}",
            "Le vol «\u{a0}{run}\u{a0}» s'est écrasé à {t} s\u{a0}: {reason}";
        RestartBoth => "Restart both", "Relancer les deux";
        CompareTitle => "Phase-averaged traction over the period (band: ±1σ of the loops)",
            "Traction moyenne selon la phase de la boucle (bande\u{a0}: ±1σ des boucles)";
        CompareTitleFwd => "Phase-averaged forward pull on the ship over the period (what the verdict compares)",
            "Traction vers l'avant sur le navire, moyenne selon la phase de la boucle (ce que compare le verdict)";
        ForwardAxis => "forward pull (kN)", "traction vers l'avant (kN)";
        NoValue => "–", "–";

        // Flying by hand (`tabs/flight/hand.rs`).
        FlyYourself => "Fly it yourself", "Pilotez-le vous-même";
        FlyYourselfTip => "Switch the autopilot off and steer the kite yourself: the left and right arrow keys (or a finger held on the left or right half of the view) roll it at up to the paper's 0.4 rad/s, as the autopilot does. Let go and the kite keeps its roll, so it keeps turning: steer the other way to straighten out. Off: the autopilot flies the figure-eight again.",
            "Coupez le pilote automatique et dirigez vous-même le cerf-volant\u{a0}: les flèches gauche et droite (ou un doigt posé sur la moitié gauche ou droite de la vue) le font rouler jusqu'à 0,4\u{a0}rad/s, la limite de l'article, comme le pilote automatique. Relâchez et le cerf-volant garde son roulis, donc continue de tourner\u{a0}: braquez dans l'autre sens pour le redresser. Désactivé\u{a0}: le pilote automatique reprend le huit.";
        SteerLeft => "Steer left", "Braquer à gauche";
        SteerRight => "Steer right", "Braquer à droite";
        SteerTip => "Each press steers for 0.25 s of flight time (0.1 rad of roll); press again to steer more. The kite keeps turning until you steer the other way.",
            "Chaque appui braque pendant 0,25\u{a0}s de vol (0,1\u{a0}rad de roulis)\u{a0}; appuyez encore pour braquer davantage. Le cerf-volant continue de tourner jusqu'à ce que vous braquiez dans l'autre sens.";
        HandReadout => "Your steering", "Votre pilotage";
        HandRollRight => "roll {roll}° to the right: the kite turns right", "roulis de {roll}° à droite\u{a0}: le cerf-volant tourne à droite";
        HandRollLeft => "roll {roll}° to the left: the kite turns left", "roulis de {roll}° à gauche\u{a0}: le cerf-volant tourne à gauche";
        HandRollLevel => "no roll: the kite turns only as gravity takes it", "pas de roulis\u{a0}: le cerf-volant ne tourne que sous l'effet de son poids";
        HandHint => "You steer: left and right arrow keys, or hold the left or right half of the view · roll {roll}°",
            "Vous pilotez\u{a0}: flèches gauche et droite, ou appui sur la moitié gauche ou droite de la vue · roulis {roll}°";
    }
}

/// `x` with `decimals` digits and its sign always written (`+0.30`, `-1,25`), in the
/// current language.
pub fn signed(x: f64, decimals: usize) -> String {
    let s = num(x, decimals);
    if s.starts_with('-') {
        s
    } else {
        format!("+{s}")
    }
}

/// The French texts' typography, for the tests.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn french_double_punctuation_has_no_break_spaces() {
        for m in Fl::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
        }
    }

    #[test]
    fn signed_numbers() {
        super::super::set_lang(Lang::Fr);
        assert_eq!(signed(0.304, 2), "+0,30");
        assert_eq!(signed(-1.26, 1), "-1,3");
        super::super::set_lang(Lang::En);
        assert_eq!(signed(0.304, 2), "+0.30");
    }
}
