//! Messages of the Towing tab: the view from above, its readouts of the pull at the ship and
//! the polar of the forward pull against the wind angle.

crate::catalogue! {
    /// Messages of the Towing tab.
    pub enum Tw {
        // The tab.
        Tab => "Towing", "Remorquage";
        TabTip => "The kite towing the ship, seen from above: its forward and sideways pull at every wind angle (key T)",
            "Le cerf-volant qui tire le navire, vu de dessus\u{a0}: sa traction vers l'avant et sur le côté à chaque angle du vent (touche T)";
        Shortcut => "show the Towing tab: the pull at the ship at every wind angle",
            "afficher l'onglet Remorquage\u{a0}: la traction sur le navire à chaque angle du vent";

        // The controls.
        WindShip => "Wind and ship", "Vent et navire";
        Presets => "Kite and ship:", "Cerf-volant et navire\u{a0}:";
        PresetTip => "Fly this kite and ship as published (docs/MODEL.md gives every number's source); the sliders then start from it",
            "Faire voler ce cerf-volant et ce navire tels que publiés (docs/MODEL.md donne la source de chaque nombre)\u{a0}; les curseurs partent alors de lui";
        PresetPaper => "the paper's kite (5 m²)", "le cerf-volant de l'article (5 m²)";
        PresetDadd => "Dadd's kite (300 m²)", "le cerf-volant de Dadd (300 m²)";
        PresetBeluga => "Beluga SkySails (160 m²)", "Beluga SkySails (160 m²)";
        PresetMichaelA => "Michael A (160 m²)", "Michael A (160 m²)";
        PresetSkySails320 => "SkySails 320 m²", "SkySails 320 m²";
        PresetWhy => "preset {name}", "préréglage {name}";
        Angle => "wind angle to the course", "angle du vent à la route";
        AngleIdea => "Where the wind blows from, against the ship's course: 0° is from straight behind, 90° from the right-hand side (starboard), 180° from straight ahead. You can also drag the wind arrow in the view from above.",
            "D'où vient le vent par rapport à la route du navire\u{a0}: 0° droit derrière, 90° par le côté droit (tribord), 180° droit devant. Vous pouvez aussi faire glisser la flèche du vent dans la vue de dessus.";
        AngleTech => "δ, the true wind's angle to the course (eq. 7); key wind.angle_deg, −180° to 180°, default 0°",
            "δ, l'angle du vent réel à la route (éq. 7)\u{a0}; clé wind.angle_deg, de −180° à 180°, 0° par défaut";
        Speed => "ship speed", "vitesse du navire";
        SpeedIdea => "How fast the ship sails along its course. The kite feels the wind the ship's own motion leaves: sailing away from the wind takes some of it away.",
            "La vitesse du navire sur sa route. Le cerf-volant ressent le vent que laisse le mouvement du navire\u{a0}: fuir le vent lui en retire une partie.";
        SpeedTech => "v_s (eq. 7); key ship.speed_m_s, −20 to 20 m/s, default 0 (the paper's ship does not move)",
            "v_s (éq. 7)\u{a0}; clé ship.speed_m_s, de −20 à 20 m/s, 0 par défaut (le navire de l'article ne bouge pas)";
        DirectionLabel => "loops", "boucles";

        // The view from above.
        PlanName => "View from above: the ship, the wind and the kite's track on the sea. Drag the wind arrow around the ship, or use the left and right arrow keys, to turn the wind; wind angle {deg}°",
            "Vue de dessus\u{a0}: le navire, le vent et la trace du cerf-volant sur la mer. Faites glisser la flèche du vent autour du navire, ou utilisez les flèches gauche et droite, pour tourner le vent\u{a0}; angle du vent {deg}°";
        PlanTitle => "Seen from above", "Vu de dessus";
        PlanHint => "drag the wind arrow's round handle to turn the wind · left and right arrow keys: 5° (after a click on the view)",
            "faites glisser la poignée ronde de la flèche du vent pour tourner le vent · flèches gauche et droite\u{a0}: 5° (après un clic sur la vue)";
        Course => "course", "route";
        HoverTrueWind => "The true wind: the wind over the sea at the reference height, from where its round handle is; drag the handle to turn it.",
            "Le vent réel\u{a0}: le vent sur la mer à la hauteur de référence, venant de sa poignée ronde\u{a0}; faites glisser la poignée pour le tourner.";
        HoverApparent => "The apparent wind: the wind the moving ship feels, the true wind and the ship's own head wind together, at the height of the figure's centre.",
            "Le vent apparent\u{a0}: le vent que ressent le navire en marche, le vent réel et le vent de face dû à sa vitesse ensemble, à la hauteur du centre de la figure.";
        TrueWind => "true wind {speed} m/s", "vent réel {speed} m/s";
        ApparentWind => "apparent wind {speed} m/s", "vent apparent {speed} m/s";
        ApparentSame => "apparent = true wind (the ship is at rest)", "vent apparent = vent réel (le navire est à l'arrêt)";
        Forward => "forward {kn}", "vers l'avant {kn}";
        ToPort => "sideways {kn} to port", "sur le côté {kn} à bâbord";
        ToStarboard => "sideways {kn} to starboard", "sur le côté {kn} à tribord";
        Ring => "{m} m", "{m} m";
        Held => "wind angle {deg}°: let go to fly it", "angle du vent {deg}°\u{a0}: relâchez pour le faire voler";
        PlanKey => "line on the sea: the kite's track (coloured by traction), the line from the ship; arrows at the ship: the line's pull, live",
            "trait sur la mer\u{a0}: la trace du cerf-volant (colorée selon la traction), la ligne depuis le navire\u{a0}; flèches au navire\u{a0}: la traction de la ligne, en direct";

        // The readouts.
        Pull => "Pull at the ship", "Traction sur le navire";
        ForwardNow => "forward pull now", "traction vers l'avant maintenant";
        ForwardNowTip => "How hard the line pulls the ship along its course at this instant: T sinΘ cosΦ (line tension T, the kite's colatitude Θ and azimuth Φ from the ship).",
            "La force avec laquelle la ligne tire le navire le long de sa route à cet instant\u{a0}: T sinΘ cosΦ (tension de la ligne T, colatitude Θ et azimut Φ du cerf-volant vus du navire).";
        ForwardMean => "forward pull, mean", "traction vers l'avant, moyenne";
        ForwardMeanTip => "The forward pull T sinΘ cosΦ averaged over whole loops, like the traction's mean (phase average over {n} loops after the first {s} s).",
            "La traction vers l'avant T sinΘ cosΦ moyennée sur des boucles entières, comme la moyenne de la traction (moyenne de phase sur {n} boucles après les {s} premières secondes).";
        SideNow => "sideways pull now (+: to port)", "traction sur le côté maintenant (+\u{a0}: à bâbord)";
        SideNowTip => "How hard the line pushes the ship sideways at this instant: T sinΘ sinΦ.",
            "La force avec laquelle la ligne pousse le navire sur le côté à cet instant\u{a0}: T sinΘ sinΦ.";
        SideMean => "sideways pull, mean (+: to port)", "traction sur le côté, moyenne (+\u{a0}: à bâbord)";
        SideMeanTip => "T sinΘ sinΦ, averaged over whole loops: it pushes the ship sideways, and its keel and rudder must hold against it.",
            "T sinΘ sinΦ, moyennée sur des boucles entières\u{a0}: elle pousse le navire sur le côté, et sa quille et son safran doivent y résister.";
        Heel => "heeling moment, mean", "moment de gîte, moyenne";
        HeelTip => "The sideways pull times the height of the line's attachment above the waterline (h_A = {h} m): how hard the kite tilts the ship (+: to port). The water pushes back on the hull below the waterline, so the real heeling couple is larger: this is its lower bound.",
            "La traction sur le côté multipliée par la hauteur d'attache de la ligne au-dessus de la flottaison (h_A = {h} m)\u{a0}: la force avec laquelle le cerf-volant fait gîter le navire (+\u{a0}: vers bâbord). L'eau retient la coque sous la flottaison, le vrai couple de gîte est donc plus grand\u{a0}: ceci en est la borne inférieure.";
        Thrust => "thrust power, mean", "puissance propulsive, moyenne";
        ThrustTip => "Forward pull × ship speed v_s: the work the kite does on the moving ship each second.",
            "Traction vers l'avant × vitesse du navire v_s\u{a0}: le travail que le cerf-volant fournit chaque seconde au navire en marche.";
        ThrustZero => "The thrust power is zero at the paper's ship speed 0: a ship that does not move gains no work.",
            "La puissance propulsive est nulle à la vitesse 0 du navire de l'article\u{a0}: un navire immobile ne reçoit aucun travail.";
        Tension => "line tension, mean", "tension de la ligne, moyenne";
        Theory => "simple theory (crosswind law), mean", "théorie simple (loi du vol transversal), moyenne";
        TheoryNow => "simple theory now", "théorie simple maintenant";
        TheoryTip => "Loyd's zero-mass crosswind law, F ≈ ½ ρ A C_R w_r² (1 + (C_L/C_D)²), with this instant's C_L and C_D and the wind's component along the line w_r. It leaves out the kite's weight, its mass and the turns; compare it with the line tension's mean.",
            "La loi du vol transversal sans masse de Loyd, F ≈ ½ ρ A C_R w_r² (1 + (C_L/C_D)²), avec les C_L et C_D de l'instant et la composante du vent le long de la ligne w_r. Elle néglige le poids du cerf-volant, sa masse et les virages\u{a0}; comparez-la à la moyenne de la tension de la ligne.";
        Waiting => "The means wait for a whole loop after the first {s} s of flight (now t = {t} s).",
            "Les moyennes attendent une boucle entière après les {s} premières secondes de vol (maintenant t = {t} s).";
        Loops => "over {n} loops", "sur {n} boucles";

        // The polar.
        PolarTitle => "Polar: mean forward pull at every wind angle", "Polaire\u{a0}: traction moyenne vers l'avant à chaque angle du vent";
        Compute => "Compute the polar", "Calculer la polaire";
        ComputeTip => "Fly 16 wind angles from 0° to 150°, down-loops and up-loops, each for 120 s (the first 40 s not averaged, so that every placement is judged on whole loops), in the background on the worker threads, as kiteloop polar flies them.",
            "Faire voler 16 angles du vent de 0° à 150°, en boucles descendantes et montantes, chacun pendant 120 s (les 40 premières secondes non moyennées, pour juger chaque placement sur des boucles entières), en arrière-plan sur les fils de calcul, comme kiteloop polar les fait voler.";
        Cancel => "Cancel", "Annuler";
        Best => "best placement", "meilleur placement";
        BestTip => "At every angle, try 13 placements of the figure from 60° towards the bow to 60° towards the stern of the apparent wind (path.offset_azimuth_deg from −60° to 60°) and keep the one that pulls the ship forward most: 416 runs instead of 32.",
            "À chaque angle, essayer 13 placements du huit, de 60° vers l'avant à 60° vers l'arrière du vent apparent (path.offset_azimuth_deg de −60° à 60°), et garder celui qui tire le plus le navire vers l'avant\u{a0}: 416 vols au lieu de 32.";
        Running => "{done} of {all} runs flown ({s} s)", "{done} vols sur {all} ({s} s)";
        Done => "{all} runs flown in {s} s", "{all} vols en {s} s";
        Cancelled => "cancelled after {done} of {all} runs", "annulé après {done} vols sur {all}";
        Stale => "Computed for other settings than the ones flying now: compute it again to follow them.",
            "Calculée pour d'autres réglages que ceux qui volent maintenant\u{a0}: recalculez-la pour les suivre.";
        Intro => "The polar shows, for every wind angle, how hard the kite pulls the ship forward on average. Compute it to see where the kite helps the ship.",
            "La polaire montre, pour chaque angle du vent, la force moyenne avec laquelle le cerf-volant tire le navire vers l'avant. Calculez-la pour voir où le cerf-volant aide le navire.";
        NoFlight => "no flight", "pas de vol";
        NoFlightTip => "Wind angle {deg}°, {dir}: every run crashed or flew no whole loop, so there is no pull to show (it is not a zero).",
            "Angle du vent {deg}°, {dir}\u{a0}: chaque vol s'est écrasé ou n'a bouclé aucun tour entier, il n'y a donc aucune traction à montrer (ce n'est pas un zéro).";
        Point => "wind angle {deg}°, {dir}: forward {fwd}, sideways {side}, tension {t}{place}. Click to fly it.",
            "angle du vent {deg}°, {dir}\u{a0}: vers l'avant {fwd}, sur le côté {side}, tension {t}{place}. Cliquez pour le faire voler.";
        Placement => "; figure {off}° from the apparent wind", "\u{a0}; huit à {off}° du vent apparent";
        Now => "now {deg}°", "maintenant {deg}°";
        Axes => "around: the wind angle δ, where the wind comes from as seen from the ship (0° from behind at the bottom, 90° from starboard on the right, 180° from ahead at the top; with the wind from port, the port half on the left, its angles negative, as the view from above draws it); outward: the mean forward pull, rings in kN, the bold ring 0 kN",
            "autour\u{a0}: l'angle du vent δ, d'où vient le vent vu du navire (0° de l'arrière en bas, 90° de tribord à droite, 180° de l'avant en haut\u{a0}; avec le vent de bâbord, la moitié bâbord à gauche, ses angles négatifs, comme la vue de dessus le dessine)\u{a0}; vers l'extérieur\u{a0}: la traction moyenne vers l'avant, cercles en kN, le cercle épais à 0 kN";
        ClassLegend => "squares: the class log", "carrés\u{a0}: le journal de la classe";
        ClassPoint => "The class log: δ = {deg}°, {f} forward", "Le journal de la classe\u{a0}: δ = {deg}°, {f} vers l'avant";
        Legend => "× no flight", "× pas de vol";
        PolarName => "Polar diagram of the mean forward pull against the wind angle; the table below lists its points",
            "Diagramme polaire de la traction moyenne vers l'avant selon l'angle du vent\u{a0}; le tableau ci-dessous en donne les points";
        Rows => "The polar's points", "Les points de la polaire";
        RowText => "{deg}°, {dir}: {pull}", "{deg}°, {dir}\u{a0}: {pull}";
        RowForward => "{kn} forward", "{kn} vers l'avant";
        ColAngle => "wind angle δ", "angle du vent δ";
        ColForward => "{dir}: forward (kN)", "{dir}\u{a0}: vers l'avant (kN)";
        ColPlace => "figure offset (°)", "décalage du huit (°)";
        ColLoops => "loops averaged", "boucles moyennées";
        ColTracking => "distance from the figure, RMS (m)", "écart au huit, moyenne quadratique (m)";
        ColTrackingTip => "How far the kite flew from its figure over the loops averaged. A placement counts only with at least 2 whole loops and at most {limit} m: beyond that the kite has lost its figure.",
            "La distance entre le cerf-volant et son huit sur les boucles moyennées. Un placement ne compte qu'avec au moins 2 boucles entières et au plus {limit}\u{a0}m\u{a0}: au-delà, le cerf-volant a perdu son huit.";
        FlyTip => "Fly this wind angle and direction (and its best placement) live", "Faire voler cet angle et ce sens (et son meilleur placement) en direct";
        WhyFly => "the polar's point at {deg}°, {dir}", "le point de la polaire à {deg}°, {dir}";
        Helps => "Forward pull with {dir} from {lo}° to {hi}°.", "Traction vers l'avant en {dir} de {lo}° à {hi}°.";
        NeverHelps => "No forward pull with {dir} at these angles.", "Aucune traction vers l'avant en {dir} à ces angles.";
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::i18n::Lang;

    #[test]
    fn french_double_punctuation_has_no_break_spaces() {
        for m in Tw::ALL {
            let faults = super::super::params::french_typography_faults(m.text_in(Lang::Fr));
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
        }
    }
}
