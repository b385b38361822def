//! Messages of the Learn panel: the lessons' titles, explanations, questions and the answer
//! templates (filled with the app's own numbers, never numbers written into the text).

crate::catalogue! {
    /// Messages of the Learn panel and its lessons.
    pub enum L {
        Panel => "Learn", "Apprendre";
        StepOf => "Step {n} of {m}", "Étape {n} sur {m}";
        Back => "‹ Previous step", "‹ Étape précédente";
        BackTip => "The previous step (Page Up)", "L'étape précédente (Page préc.)";
        Next => "Next step ›", "Étape suivante ›";
        NextTip => "The next step (Page Down)", "L'étape suivante (Page suiv.)";
        ShowAnswer => "Show the answer", "Voir la réponse";
        HideAnswer => "Hide the answer", "Cacher la réponse";
        Again => "Set up again", "Préparer à nouveau";
        AgainTip => "Put the app back as this step needs it (the parameters, the tab, the view)",
            "Remettre l'application comme cette étape le demande (paramètres, onglet, vue)";
        Close => "Close", "Fermer";
        CloseTip => "Close the lessons (key L opens them again at this step)",
            "Fermer les leçons (la touche L les rouvre à cette étape)";
        Question => "Question", "Question";
        Answer => "Answer", "Réponse";
        NotYet => "Not enough flight yet to answer with this run's numbers: let the kite fly a loop or two, then look again.",
            "Pas encore assez de vol pour répondre avec les chiffres de ce vol : laissez le cerf-volant faire une ou deux boucles, puis regardez à nouveau.";
        Running => "The sweep is still running ({pct} % done): the answer appears when it has finished.",
            "Le balayage est en cours ({pct} % fait) : la réponse apparaîtra à la fin.";
        BadLesson => "permalink: lesson = {value}: no such step; allowed: a whole number from 1 to {max}",
            "lien : lesson = {value} : cette étape n'existe pas ; permis : un nombre entier de 1 à {max}";
        OnStraight => "on a straight", "sur une ligne droite";
        InTurn => "in a turn", "dans un virage";

        T1 => "The flight sphere and the wind window", "La sphère de vol et la fenêtre de vent";
        B1 => "The kite is tied to the ship by a line of fixed length, so it can only fly on a sphere around the ship. The wind blows along the blue arrow, and the kite flies in the part of the sphere downwind of the ship: the wind window. Drag the sphere to turn it.",
            "Le cerf-volant est relié au navire par une ligne de longueur fixe : il ne peut voler que sur une sphère autour du navire. Le vent souffle dans le sens de la flèche bleue, et le cerf-volant vole dans la partie de la sphère sous le vent du navire : la fenêtre de vent. Faites glisser la sphère pour la tourner.";
        Q1 => "Where in the wind window does the kite fly its figure-eight, and how high above the horizon is the figure's centre?",
            "Où, dans la fenêtre de vent, le cerf-volant vole-t-il son huit, et à quelle hauteur au-dessus de l'horizon se trouve le centre de la figure ?";
        A1 => "The figure is centred {azimuth}° to the side of straight downwind and {elevation}° above the horizon. Right now the kite is {height} m above the sea, on a line {length} m long.",
            "La figure est centrée à {azimuth}° du plein vent arrière et à {elevation}° au-dessus de l'horizon. En ce moment le cerf-volant est à {height} m au-dessus de la mer, sur une ligne de {length} m.";

        T2 => "The target and how the controller follows it", "La cible et comment le pilote automatique la suit";
        B2 => "The figure-eight drawn on the sphere is the target. The controller steers the kite, rolling it like a pilot pulling on one line, towards a target point; once the kite is inside the pink circle (the validation radius), it aims at the next point. The arrows on the figure show which way it is flown.",
            "Le huit dessiné sur la sphère est la cible. Le pilote automatique dirige le cerf-volant, en l'inclinant comme un pilote qui tire sur une ligne, vers un point cible ; dès que le cerf-volant est dans le cercle rose (le rayon de validation), il vise le point suivant. Les flèches sur la figure montrent le sens de parcours.";
        Q2 => "How closely does the kite follow its target figure? Watch the tracking readout.",
            "Avec quelle précision le cerf-volant suit-il sa figure cible ? Regardez l'indicateur de suivi.";
        A2 => "On average the kite stays {rms} m from the target figure (root mean square), while the figure is {width} m wide: that is {pct} % of its width.",
            "En moyenne le cerf-volant reste à {rms} m de la figure cible (moyenne quadratique), alors que la figure mesure {width} m de large : soit {pct} % de sa largeur.";

        T3 => "The forces on the kite", "Les forces sur le cerf-volant";
        B3 => "The arrows on the kite are the forces: green lift (across the wind the kite feels), red drag of the kite and orange drag of the line (along that wind), purple weight, and yellow the tether: the pull the ship feels, its traction.",
            "Les flèches sur le cerf-volant sont les forces : en vert la portance (perpendiculaire au vent que ressent le cerf-volant), en rouge la traînée du cerf-volant et en orange celle de la ligne (dans le sens de ce vent), en violet le poids, et en jaune la ligne : la traction que ressent le navire.";
        Q3 => "Which arrow is the traction, and how many times the kite's weight is it on average over a loop?",
            "Quelle flèche est la traction, et combien de fois le poids du cerf-volant vaut-elle en moyenne sur une boucle ?";
        A3 => "The yellow tether is the traction. Averaged over the loops flown so far it pulls with {traction}, {ratio} times the kite's weight in the air ({weight}, the purple arrow: the kite and half its line, less the air it displaces).",
            "La ligne jaune est la traction. En moyenne sur les boucles volées jusqu'ici elle tire avec {traction}, soit {ratio} fois le poids du cerf-volant dans l'air ({weight}, la flèche violette : le cerf-volant et la moitié de sa ligne, moins l'air déplacé).";

        T4 => "Why the pull peaks on the straights and dips in the turns", "Pourquoi la traction culmine dans les lignes droites et faiblit dans les virages";
        B4 => "The traction grows with the square of the apparent wind: the wind the kite feels as it flies fast across the real wind. On the straights the kite is fastest; in the turns it slows, and in the paper's model turning itself costs lift (the yaw-rate penalty of eq. 5). The phase plot shows one loop averaged over many, with the Houska–Diehl model (no penalty) beside it; the shaded bands are the turns.",
            "La traction croît comme le carré du vent apparent : le vent que ressent le cerf-volant en traversant vite le vent réel. Dans les lignes droites le cerf-volant est le plus rapide ; dans les virages il ralentit, et dans le modèle de l'article tourner coûte de la portance (la pénalité de vitesse de lacet de l'éq. 5). Le graphique de phase montre une boucle moyennée sur beaucoup d'autres, avec le modèle de Houska–Diehl (sans pénalité) à côté ; les bandes grisées sont les virages.";
        Q4 => "Where in the loop is the traction highest and lowest, and how much more does the paper's model swing than Houska–Diehl?",
            "Où, dans la boucle, la traction est-elle la plus forte et la plus faible, et de combien le modèle de l'article varie-t-il plus que celui de Houska–Diehl ?";
        A4 => "The paper's model peaks at {max} {max_where} and dips to {min} {min_where}: it swings by {amp} % of its mean, Houska–Diehl by only {hd_amp} %.",
            "Le modèle de l'article culmine à {max} {max_where} et descend à {min} {min_where} : il varie de {amp} % de sa moyenne, celui de Houska–Diehl de seulement {hd_amp} %.";

        T5 => "Down-loops or up-loops?", "Boucles descendantes ou montantes ?";
        B5 => "Down-loops fly down through the middle of the figure and up at its sides; up-loops go the other way round (see the small sketch of both). The Compare tab flies both at once, with the same wind and the same controller: this is the paper's question.",
            "Les boucles descendantes traversent le milieu de la figure en descendant et remontent sur les côtés ; les boucles montantes font l'inverse (voir le petit croquis des deux). L'onglet Comparer vole les deux à la fois, avec le même vent et le même pilote automatique : c'est la question de l'article.";
        Q5 => "Which direction pulls more on average, by how much, and which one swings more?",
            "Quel sens tire le plus en moyenne, de combien, et lequel varie le plus ?";
        A5Down => "Down-loops pull {diff} % more than up-loops ({down} against {up}). Their traction swings by {amp_down} % of the mean, the up-loops' by {amp_up} %.",
            "Les boucles descendantes tirent {diff} % de plus que les montantes ({down} contre {up}). Leur traction varie de {amp_down} % de la moyenne, celle des montantes de {amp_up} %.";
        A5Up => "Up-loops pull {diff} % more than down-loops ({up} against {down}). Their traction swings by {amp_up} % of the mean, the down-loops' by {amp_down} %.",
            "Les boucles montantes tirent {diff} % de plus que les descendantes ({up} contre {down}). Leur traction varie de {amp_up} % de la moyenne, celle des descendantes de {amp_down} %.";

        T6 => "The best figure size", "La meilleure taille de figure";
        B6 => "The Explore tab flies a grid of figures, width by height, each for a short run and in both directions, and colours each by its mean traction.",
            "L'onglet Explorer vole une grille de figures, largeur par hauteur, chacune pendant un vol court et dans les deux sens, et colore chacune selon sa traction moyenne.";
        Q6 => "Which figure pulls the most, and how much more than the paper's {paper_w}° × {paper_h}° figure?",
            "Quelle figure tire le plus, et de combien de plus que la figure de l'article, {paper_w}° × {paper_h}° ?";
        A6 => "On the map shown ({dir}), the best is {width}° × {height}° with {mean}: {gain} % more than the paper's figure flown the same way ({paper}).",
            "Sur la carte affichée ({dir}), la meilleure est {width}° × {height}° avec {mean} : {gain} % de plus que la figure de l'article volée dans le même sens ({paper}).";
        A6Edge => "It is {what}: widen the range to see whether the pull keeps growing.",
            "C'est {what} : élargissez la plage pour voir si la traction continue de croître.";
        A6Other => "Switch the map to {dir}: there the best is {width}° × {height}° with {mean}, {gain} % more than the paper's figure flown that way.",
            "Passez la carte en {dir} : la meilleure y est {width}° × {height}° avec {mean}, {gain} % de plus que la figure de l'article volée dans ce sens.";
        Widest => "the widest figure tried", "la figure la plus large essayée";
        Narrowest => "the narrowest figure tried", "la figure la plus étroite essayée";
        Tallest => "the tallest figure tried", "la figure la plus haute essayée";
        Flattest => "the flattest figure tried", "la figure la plus basse essayée";
        And => " and ", " et ";

        T7 => "Sailing across the wind", "Naviguer vent de travers";
        B7 => "A ship rarely sails straight downwind. The view from above shows the ship, its course, the true wind and the kite's track; drag the wind arrow round the ship (or use the slider) to turn the wind. The line's pull at the ship splits into a forward arrow, along the course, and a sideways arrow. The polar flies every wind angle from straight astern to well ahead of the beam, in both directions.",
            "Un navire fait rarement route plein vent arrière. La vue de dessus montre le navire, sa route, le vent réel et la trace du cerf-volant\u{a0}; faites tourner la flèche du vent autour du navire (ou utilisez le curseur) pour changer le vent. La traction de la ligne sur le navire se partage en une flèche vers l'avant, le long de la route, et une flèche sur le côté. La polaire fait voler chaque angle du vent, du plein arrière jusqu'au-delà du travers, dans les deux sens.";
        Q7 => "At which wind angles does the kite help the ship forward, and why does it also pull the ship sideways?",
            "À quels angles du vent le cerf-volant aide-t-il le navire à avancer, et pourquoi le tire-t-il aussi sur le côté\u{a0}?";
        A7 => "Of the polar's {n} wind angles from {first}° to {last}°, the kite pushes the ship forward {down} and {up}. The most forward pull is {best} ({best_dir}, with the wind {best_deg}° off the stern); the most sideways pull is {most_side} {most_side_dir}, with the wind {most_side_deg}° off the stern, where the forward pull is only {most_side_fwd}. Now, with the wind {deg}° off the stern, the line pulls {fwd} forward and {side} {side_dir} (heeling moment {heel}). The kite flies downwind of the ship, so its line leans the way the wind blows, not along the course: only the part along the course, T sinΘ cosΦ, drives the ship; the part across it, T sinΘ sinΦ, pushes it sideways and heels it.",
            "Sur les {n} angles du vent de la polaire, de {first}° à {last}°, le cerf-volant pousse le navire vers l'avant {down} et {up}. La plus forte traction vers l'avant vaut {best} ({best_dir}, le vent à {best_deg}° de l'arrière)\u{a0}; la plus forte traction sur le côté vaut {most_side} {most_side_dir}, le vent à {most_side_deg}° de l'arrière, où la traction vers l'avant n'est que de {most_side_fwd}. En ce moment, le vent à {deg}° de l'arrière, la ligne tire de {fwd} vers l'avant et de {side} {side_dir} (moment de gîte {heel}). Le cerf-volant vole sous le vent du navire\u{a0}: sa ligne penche dans le sens où souffle le vent, pas le long de la route. Seule la part le long de la route, T sinΘ cosΦ, fait avancer le navire\u{a0}; la part en travers, T sinΘ sinΦ, le pousse sur le côté et le fait gîter.";
        HelpsRange => "with {dir} from {lo}° to {hi}°", "en {dir} de {lo}° à {hi}°";
        HelpsNever => "with {dir} at none of them", "en {dir} à aucun d'eux";
        ToPort => "to port", "vers bâbord";
        ToStarboard => "to starboard", "vers tribord";
        PolarRunning => "The polar is still running ({pct} % done): the answer appears when it has finished.",
            "La polaire est en cours ({pct}\u{a0}% fait)\u{a0}: la réponse apparaîtra à la fin.";
        NoPolar => "Compute the polar first (the button above the polar): the answer quotes it.",
            "Calculez d'abord la polaire (le bouton au-dessus de la polaire)\u{a0}: la réponse la cite.";

        T9 => "Gusts: does the answer change?", "Rafales : la réponse change-t-elle ?";
        B9 => "At sea the wind is never steady. Here both directions fly in a gusty wind, and they meet exactly the same gusts: the same gust pattern number gives every run, and every classroom, the same wind. Watch the wind arrow by the ship grow and shrink as the gusts pass; press \"Gust now\" (key G, under \"Wind and ship\" among the controls) to send the standard's extreme operating gust, which dips the wind, raises it for a few seconds and lets it fall back. A gust changes each loop's pull far more than the direction does, so one run must fly many loops before it can tell the directions apart.",
            "En mer le vent n'est jamais constant. Ici les deux sens volent dans un vent en rafales, et ils rencontrent exactement les mêmes rafales : le même numéro de motif de rafales donne à chaque vol, et à chaque classe, le même vent. Regardez la flèche du vent près du navire grandir et rapetisser au passage des rafales ; appuyez sur « Rafale maintenant » (touche G, sous « Vent et navire » parmi les réglages) pour envoyer la rafale extrême de la norme, qui fait baisser le vent, le fait monter quelques secondes puis retomber. Une rafale change la traction d'une boucle bien plus que le sens de vol, si bien qu'un vol doit compter beaucoup de boucles avant de pouvoir départager les deux sens.";
        Q9 => "In gusts, do down-loops still pull more than up-loops, and can this run already tell?",
            "Dans les rafales, les boucles descendantes tirent-elles toujours plus que les montantes, et ce vol peut-il déjà le dire ?";
        A9 => "In gusts of gustiness {i} (gust pattern number {seed}) the Compare tab says: {verdict} Its ± allows for slow gusts, which several loops in a row meet. To see whether the answer holds for other gusts, fly many gust patterns on the Explore tab (its \"gust patterns\" field) and look at the band's width.",
            "Dans des rafales de {i} (motif de rafales n° {seed}), l'onglet Comparer dit : {verdict} Son ± tient compte des rafales lentes, que plusieurs boucles de suite rencontrent. Pour voir si la réponse tient avec d'autres rafales, faites voler de nombreux motifs de rafales dans l'onglet Explorer (son champ « motifs de rafales ») et regardez la largeur de la bande.";
        T10 => "How much fuel does a kite save?", "Combien de carburant un cerf-volant fait-il économiser ?";
        B10 => "A ship's engine works against the water's resistance of its hull, which grows with the square of the ship's speed. A kite that pulls the ship forward with a force F at a speed V does F·V of that work: the engine can give that much less, divided by η_T, the share of its power that the shaft and the propeller turn into thrust (0.7 by IMO's rule). Less power burns less fuel, at the engine's consumption in grams per kWh. Here the 160 m² kite of the cargo ship Beluga SkySails (132 m long, 2008) flies on its ship at its service speed, in a Beaufort 5 wind from astern, ten times faster than real time: a kite this large loops slowly. The ship panel, outlined under \"Pull at the ship\", gives the savings now and averaged over whole loops.",
            "Le moteur d'un navire lutte contre la résistance de l'eau sur sa coque, qui croît comme le carré de sa vitesse. Un cerf-volant qui tire le navire vers l'avant avec une force F à une vitesse V fait F·V de ce travail\u{a0}: le moteur peut donner d'autant moins, divisé par η_T, la part de sa puissance que l'arbre et l'hélice transforment en poussée (0,7 selon la règle de l'OMI). Moins de puissance brûle moins de carburant, selon la consommation du moteur en grammes par kWh. Ici le cerf-volant de 160 m² du cargo Beluga SkySails (132 m de long, 2008) vole sur son navire à sa vitesse de service, dans un vent de force 5 venant de l'arrière, dix fois plus vite que le temps réel\u{a0}: un cerf-volant aussi grand boucle lentement. Le panneau du navire, encadré sous « Traction sur le navire », donne les économies en ce moment et en moyenne sur des boucles entières.";
        Q10 => "How much engine power and fuel a day does the kite save this ship, and what share of the engine's power is that?",
            "Combien de puissance du moteur et de carburant par jour le cerf-volant fait-il économiser à ce navire, et quelle part de la puissance du moteur cela représente-t-il\u{a0}?";
        A10 => "Over the {n} loops flown so far, the kite pulls the ship forward with {pull} on average. At {kn} kn ({v} m/s) that is F·V = {prop} of propulsion. The shaft and the propeller pass on η_T = {eta} of the engine's power, so the engine can give F·V/η_T = {saved} less: {share} of the {need} the hull needs at this speed. At {sfoc} g/kWh that is {fuel} of fuel a day.",
            "Sur les {n} boucles volées jusqu'ici, le cerf-volant tire le navire vers l'avant avec {pull} en moyenne. À {kn} nœuds ({v} m/s), cela fait F·V = {prop} de propulsion. L'arbre et l'hélice transmettent η_T = {eta} de la puissance du moteur\u{a0}: le moteur peut donc donner F·V/η_T = {saved} de moins, soit {share} des {need} dont la coque a besoin à cette vitesse. À {sfoc} g/kWh, cela fait {fuel} de carburant par jour.";
        A10Back => "Over the {n} loops flown so far, the kite holds the ship back with {pull} on average: in this wind it costs the engine {saved} more, and saves no fuel. Turn the wind further towards the stern.",
            "Sur les {n} boucles volées jusqu'ici, le cerf-volant retient le navire avec {pull} en moyenne\u{a0}: dans ce vent il coûte {saved} de plus au moteur, et n'économise aucun carburant. Tournez le vent davantage vers l'arrière.";

        T11 => "Why the kite helps less on a fast ship", "Pourquoi le cerf-volant aide moins un navire rapide";
        B11 => "A ship under way makes its own wind: moving at V through still air, it would feel a head wind of V. The kite feels the true wind and that head wind together: the apparent wind. From astern the two subtract; from the beam the apparent wind comes from further ahead than the true wind. The kite flies downwind of the wind it feels and pulls the ship towards itself, so as that wind turns towards the bow, less of the pull points forward. Here the paper's kite flies on a ship at 5 m/s with the wind on the beam, and the polar is computed at that speed.",
            "Un navire en route crée son propre vent\u{a0}: avançant à V dans de l'air immobile, il sentirait un vent de face de V. Le cerf-volant sent ensemble le vent réel et ce vent de face\u{a0}: le vent apparent. Venant de l'arrière, les deux se retranchent\u{a0}; venant du travers, le vent apparent vient de plus en avant que le vent réel. Le cerf-volant vole sous le vent qu'il sent et tire le navire vers lui\u{a0}: quand ce vent tourne vers l'avant, une part plus faible de la traction pousse vers l'avant. Ici le cerf-volant de l'article vole sur un navire à 5 m/s, le vent de travers, et la polaire est calculée à cette vitesse.";
        Q11 => "What wind does the kite feel on the moving ship, and at which wind angles does it still pull the ship forward?",
            "Quel vent le cerf-volant sent-il sur le navire en route, et à quels angles du vent tire-t-il encore le navire vers l'avant\u{a0}?";
        A11 => "At the figure's height ({h} m) the true wind blows at {w} m/s. The ship makes {v} m/s, so with that wind from straight astern only {astern} m/s would be left for the kite. With the wind at δ = {deg}° as now, coming from {true_bow}° off the bow, the kite feels {app} m/s coming from {app_bow}° off the bow: the apparent wind has turned {turn}° towards the bow.{now} The polar at this speed shows the cost: the kite pulls the ship forward {down} and {up}; its best is {best} ({best_dir}, δ = {best_deg}°), and {grounded} of its {rows} rows did not fly. Set the ship's speed to 0 and compute the polar again to compare.",
            "À la hauteur de la figure ({h} m), le vent réel souffle à {w} m/s. Le navire avance à {v} m/s\u{a0}: avec ce vent venant tout droit de l'arrière, il ne resterait que {astern} m/s au cerf-volant. Avec le vent à δ = {deg}° comme maintenant, venant de {true_bow}° de l'avant, le cerf-volant sent {app} m/s venant de {app_bow}° de l'avant\u{a0}: le vent apparent a tourné de {turn}° vers l'avant.{now} La polaire à cette vitesse en montre le prix\u{a0}: le cerf-volant tire le navire vers l'avant {down} et {up}\u{a0}; son meilleur est {best} ({best_dir}, δ = {best_deg}°), et {grounded} de ses {rows} lignes n'ont pas volé. Mettez la vitesse du navire à 0 et calculez à nouveau la polaire pour comparer.";
        A11Now => " Over the loops flown so far, the line {what} with {x}.",
            " Sur les boucles volées jusqu'ici, la ligne {what} avec {x}.";
        PullsForward => "pulls the ship forward", "tire le navire vers l'avant";
        HoldsBack => "holds the ship back", "retient le navire";
        A11None => "At {v} m/s none of the polar's {rows} rows flew: the ship leaves the kite too little wind at every angle.",
            "À {v} m/s aucune des {rows} lignes de la polaire n'a volé\u{a0}: le navire laisse trop peu de vent au cerf-volant à tous les angles.";
        T12 => "Fly it yourself: why does the autopilot pull more than you?", "Pilotez vous-même\u{a0}: pourquoi le pilote automatique tire-t-il plus que vous\u{a0}?";
        B12 => "The autopilot is off: you steer. Hold the right or left arrow key (or a finger on the right or left half of the view) to roll the kite; letting go keeps the roll, like a control bar held over, so the kite goes on turning. Fly figure-eights across the middle of the wind window, and keep the kite off the horizon. The kite pulls hardest when it crosses the middle of the window fast: the pull grows with the square of the wind it meets. In the paper's model every turn also costs pull, as the yaw rate lowers the lift and raises the drag (eq. 5).",
            "Le pilote automatique est coupé\u{a0}: c'est vous qui pilotez. Maintenez la flèche droite ou gauche (ou un doigt sur la moitié droite ou gauche de la vue) pour incliner le cerf-volant\u{a0}; en lâchant, il garde son inclinaison, comme une barre tenue braquée, et continue de tourner. Volez des huit au milieu de la fenêtre de vent, et gardez le cerf-volant loin de l'horizon. Le cerf-volant tire le plus fort quand il traverse vite le milieu de la fenêtre\u{a0}: la traction croît comme le carré du vent qu'il rencontre. Dans le modèle de l'article, chaque virage coûte aussi de la traction, car la vitesse de lacet diminue la portance et augmente la traînée (éq. 5).";
        Q12 => "Fly a few whole loops by hand. Does the autopilot pull more than you, and why?", "Faites quelques boucles complètes à la main. Le pilote automatique tire-t-il plus que vous, et pourquoi\u{a0}?";
        A12 => "By hand, over your {n} whole loops, the kite pulled {you} on average (its pull swung by {swing} % of that over a loop). The autopilot at the same settings pulls {auto} over whole loops: {pct} % {more}. The autopilot crosses the middle of the window on the same figure every loop and turns no more than the figure needs; a hand wanders towards the edges, where the kite meets less wind, and turns harder, which the yaw-rate penalty makes pay.",
            "À la main, sur vos {n} boucles complètes, le cerf-volant a tiré {you} en moyenne (sa traction a varié de {swing} % de cette valeur sur une boucle). Le pilote automatique, avec les mêmes réglages, tire {auto} sur des boucles complètes\u{a0}: {pct} % {more}. Le pilote automatique traverse le milieu de la fenêtre sur le même huit à chaque boucle et ne tourne pas plus que la figure ne l'exige\u{a0}; une main s'écarte vers les bords, où le cerf-volant rencontre moins de vent, et tourne plus sec, ce que la pénalité de lacet fait payer.";
        A12More => "more than you", "de plus que vous";
        A12Less => "less than you: you beat it", "de moins que vous\u{a0}: vous l'avez battu";
        A12Off => "Switch on “Fly it yourself” (or press “Set up again”) and fly a whole loop by hand first.", "Activez «\u{a0}Pilotez vous-même\u{a0}» (ou appuyez sur «\u{a0}Préparer à nouveau\u{a0}») et faites d'abord une boucle complète à la main.";
        T13 => "A polar point per group", "Un point de polaire par groupe";
        B13 => "Each group flies the kite on this tab with the wind at its own angle to the ship's course: group 1 at 0°, group 2 at 30°, group 3 at 60°, group 4 at 90°, group 5 at 120° (the slider “wind direction against the ship's course”). Let it fly two whole loops, then press “Add this run” (key A): the class log keeps each group's forward pull, averaged over its loops. The polar on this tab is the same measurement made by the model at every angle in one go.",
            "Chaque groupe fait voler le cerf-volant dans cet onglet avec le vent à son propre angle par rapport à la route du navire\u{a0}: groupe 1 à 0°, groupe 2 à 30°, groupe 3 à 60°, groupe 4 à 90°, groupe 5 à 120° (le curseur «\u{a0}direction du vent\u{a0}»). Laissez-le faire deux boucles complètes, puis appuyez sur «\u{a0}Ajouter ce vol\u{a0}» (touche A)\u{a0}: le journal de la classe garde la traction vers l'avant de chaque groupe, moyennée sur ses boucles. La polaire de cet onglet est la même mesure faite par le modèle à tous les angles d'un coup.";
        Q13 => "Do the class's points lie on the polar? Where does the kite stop pulling the ship forward?", "Les points de la classe tombent-ils sur la polaire\u{a0}? Où le cerf-volant cesse-t-il de tirer le navire vers l'avant\u{a0}?";
        A13 => "Runs of this tab in the class log: {n}. {rows} The log's runs average more loops than the polar's short runs, so a few newtons apart is the loops' spread, not a mistake; where the polar falls to zero and below, the class's points should too.",
            "Vols de cet onglet dans le journal de la classe\u{a0}: {n}. {rows} Les vols du journal moyennent plus de boucles que les vols courts de la polaire\u{a0}: quelques newtons d'écart viennent de la dispersion des boucles, pas d'une erreur\u{a0}; là où la polaire tombe à zéro et en dessous, les points de la classe le devraient aussi.";
        A13Row => "At δ = {deg}°: the class {ours} forward over {loops} loops, the polar {polar} (a difference of {diff}).",
            "À δ = {deg}°\u{a0}: la classe {ours} vers l'avant sur {loops} boucles, la polaire {polar} (un écart de {diff}).";
        A13NoRow => "At δ = {deg}°: the class {ours} forward over {loops} loops; the polar has no row at that angle (it flies every 10° from 0° to 150°).",
            "À δ = {deg}°\u{a0}: la classe {ours} vers l'avant sur {loops} boucles\u{a0}; la polaire n'a pas de ligne à cet angle (elle vole tous les 10° de 0° à 150°).";
        A13None => "No run of this tab in the class log yet: each group flies its angle and presses “Add this run” after two whole loops.",
            "Pas encore de vol de cet onglet dans le journal de la classe\u{a0}: chaque groupe fait voler son angle et appuie sur «\u{a0}Ajouter ce vol\u{a0}» après deux boucles complètes.";
        T8 => "Why crosswind flight pulls so hard", "Pourquoi le vol transversal tire si fort";
        B8 => "A kite flying across the wind meets a much stronger wind than the one that blows: its own speed adds to it. The textbook puts this in one line, the zero-mass crosswind law of Loyd: F ≈ ½ ρ A C_R w_r² (1 + (C_L/C_D)²), with w_r the wind's component along the line. The dashed line on the traction plot is that law, at every instant; the solid line is the full simulation, with the kite's weight, its mass and its turns.",
            "Un cerf-volant qui traverse le vent rencontre un vent bien plus fort que celui qui souffle\u{a0}: sa propre vitesse s'y ajoute. Le manuel le dit en une ligne, la loi du vol transversal sans masse de Loyd\u{a0}: F ≈ ½ ρ A C_R w_r² (1 + (C_L/C_D)²), où w_r est la composante du vent le long de la ligne. La ligne en tirets sur le graphique de la traction est cette loi, à chaque instant\u{a0}; la ligne pleine est la simulation complète, avec le poids du cerf-volant, sa masse et ses virages.";
        Q8 => "How many times harder does flying across the wind pull than hanging still, and how far does the simulation part from the simple theory?",
            "Combien de fois plus fort le vol transversal tire-t-il que le cerf-volant immobile, et de combien la simulation s'écarte-t-elle de la théorie simple\u{a0}?";
        A8Above => "Averaged over {n} loops, C_L/C_D is {ld} (from {ld_min} to {ld_max} round the loop). The same kite hanging still in the same wind would pull {still} on average; flying across the wind multiplies that by 1 + (C_L/C_D)², to the simple theory's mean of {law}: {factor} times as much. The simulation's mean is {sim}: it pulls {gap} % more than the law. The gap is what the law leaves out: the kite's weight and buoyancy, its mass carried round the turns, and the turns themselves, where the kite is not in steady crosswind flight.",
            "En moyenne sur {n} boucles, C_L/C_D vaut {ld} (de {ld_min} à {ld_max} au fil de la boucle). Le même cerf-volant immobile dans le même vent tirerait en moyenne {still}\u{a0}; le vol transversal multiplie cela par 1 + (C_L/C_D)², jusqu'à la moyenne de la théorie simple, {law}\u{a0}: {factor} fois plus. La moyenne de la simulation vaut {sim}\u{a0}: elle tire {gap}\u{a0}% de plus que la loi. L'écart est ce que la loi néglige\u{a0}: le poids du cerf-volant et la poussée d'Archimède, sa masse emportée dans les virages, et les virages eux-mêmes, où le cerf-volant n'est pas en vol transversal régulier.";
        A8Below => "Averaged over {n} loops, C_L/C_D is {ld} (from {ld_min} to {ld_max} round the loop). The same kite hanging still in the same wind would pull {still} on average; flying across the wind multiplies that by 1 + (C_L/C_D)², to the simple theory's mean of {law}: {factor} times as much. The simulation's mean is {sim}: it pulls {gap} % less than the law. The gap is what the law leaves out: the kite's weight and buoyancy, its mass carried round the turns, and the turns themselves, where the kite is not in steady crosswind flight.",
            "En moyenne sur {n} boucles, C_L/C_D vaut {ld} (de {ld_min} à {ld_max} au fil de la boucle). Le même cerf-volant immobile dans le même vent tirerait en moyenne {still}\u{a0}; le vol transversal multiplie cela par 1 + (C_L/C_D)², jusqu'à la moyenne de la théorie simple, {law}\u{a0}: {factor} fois plus. La moyenne de la simulation vaut {sim}\u{a0}: elle tire {gap}\u{a0}% de moins que la loi. L'écart est ce que la loi néglige\u{a0}: le poids du cerf-volant et la poussée d'Archimède, sa masse emportée dans les virages, et les virages eux-mêmes, où le cerf-volant n'est pas en vol transversal régulier.";
    }
}
