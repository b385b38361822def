//! The words of the kite, its line, the figure, the autopilot and the run (see the parent
//! module for what each column is and the rules its French follows).

/// One key's texts: English (name, idea) and French (name, idea, technical line).
pub(super) struct Entry {
    pub(super) key: &'static str,
    pub(super) en: [&'static str; 2],
    pub(super) fr: [&'static str; 3],
}

/// One key's entry (every table of this directory writes its rows with it).
pub(super) const fn e(key: &'static str, en: [&'static str; 2], fr: [&'static str; 3]) -> Entry {
    Entry { key, en, fr }
}

/// Every key's words, in the order of `specs()`.
pub(super) const ENTRIES: &[Entry] = &[
    e(
        "model",
        [
            "kite model",
            "Which description of the kite's lift and drag to use: the paper's, where turning costs lift, or the simpler Houska–Diehl one, where it does not.",
        ],
        [
            "modèle du cerf-volant",
            "Quelle description de la portance et de la traînée du cerf-volant utiliser : celle de l'article, où tourner coûte de la portance, ou celle, plus simple, de Houska–Diehl, où tourner ne coûte rien.",
            "modèle aérodynamique : les coefficients de l'article, qui dépendent de la vitesse de lacet (éq. 5), ou les constantes de Houska–Diehl",
        ],
    ),
    e(
        "path.direction",
        [
            "loop direction",
            "Whether the kite flies down through the middle of the figure-eight and up at its sides (down-loops), or the other way round (up-loops).",
        ],
        [
            "sens des boucles",
            "Le cerf-volant traverse le milieu du huit en descendant et remonte sur les côtés (boucles descendantes), ou fait l'inverse (boucles montantes).",
            "huit parcouru en boucles descendantes ou en boucles montantes (§III)",
        ],
    ),
    e(
        "path.offset_azimuth_deg",
        [
            "position left or right of downwind",
            "How far the centre of the figure is moved to one side of straight downwind; a positive value moves it to the ship's left (port).",
        ],
        [
            "position à gauche ou à droite du vent arrière",
            "De combien le centre de la figure est déplacé sur le côté par rapport au plein vent arrière ; une valeur positive le déplace vers la gauche du navire (bâbord).",
            "azimut Φ du centre de la figure, positif vers bâbord (cas décentré : 20)",
        ],
    ),
    e(
        "path.offset_reference",
        [
            "side position measured from",
            "What the figure's side position is measured from: the wind as the ship feels it (the figure turns with the wind), or the ship's course.",
        ],
        [
            "position latérale mesurée depuis",
            "Ce à partir de quoi la position latérale de la figure est mesurée\u{a0}: le vent tel que le navire le ressent (la figure tourne avec le vent), ou la route du navire.",
            "ce dont path.offset_azimuth_deg est mesuré\u{a0}: l'azimut sous le vent apparent au navire, à la hauteur du centre de la figure (éq. 7), ou la route",
        ],
    ),
    e(
        "path.centre_colatitude_deg",
        [
            "height of the figure above the horizon",
            "How high in the sky the centre of the figure sits, as an angle seen from the ship.",
        ],
        [
            "hauteur de la figure au-dessus de l'horizon",
            "La hauteur du centre de la figure dans le ciel, mesurée comme un angle vu depuis le navire.",
            "colatitude Θ_c du centre de la figure (tableau 2)",
        ],
    ),
    e(
        "path.width_deg",
        [
            "figure width (side to side)",
            "How wide the figure-eight is from one side to the other, as an angle seen from the ship.",
        ],
        [
            "largeur de la figure (d'un bord à l'autre)",
            "La largeur du huit d'un bord à l'autre, mesurée comme un angle vu depuis le navire.",
            "largeur totale en azimut R1 de la lemniscate (éq. 15, tableau 2)",
        ],
    ),
    e(
        "path.height_deg",
        [
            "figure height (top to bottom)",
            "How tall the figure-eight is from its lowest to its highest point, as an angle seen from the ship.",
        ],
        [
            "hauteur de la figure (de haut en bas)",
            "L'écart entre le point le plus bas et le point le plus haut du huit, mesuré comme un angle vu depuis le navire.",
            "hauteur totale en colatitude R2 de la lemniscate (éq. 15, tableau 2)",
        ],
    ),
    e(
        "path.points",
        [
            "number of target points",
            "How many points the figure is drawn with; the controller aims at them one after the other.",
        ],
        [
            "nombre de points cibles",
            "Le nombre de points qui dessinent la figure ; le pilote automatique les vise l'un après l'autre.",
            "nombre de points cibles NB (éq. 15, tableau 2)",
        ],
    ),
    e(
        "kite.mass_kg",
        [
            "mass of the kite",
            "How heavy the kite is; its weight pulls it down.",
        ],
        [
            "masse du cerf-volant",
            "La masse du cerf-volant ; son poids le tire vers le bas.",
            "masse du cerf-volant (tableau 1)",
        ],
    ),
    e(
        "kite.yaw_inertia_kg_m2",
        [
            "resistance to turning (yaw inertia)",
            "How hard it is to set the kite turning towards a new heading, or to stop it turning.",
        ],
        [
            "résistance à la rotation (inertie de lacet)",
            "À quel point il est difficile de faire tourner le cerf-volant vers un nouveau cap, ou de l'arrêter de tourner.",
            "inertie de lacet I_zz (éq. 9)",
        ],
    ),
    e(
        "kite.area_m2",
        [
            "kite area",
            "The size of the kite's wing; a bigger wing catches more wind.",
        ],
        [
            "surface du cerf-volant",
            "La taille de l'aile du cerf-volant ; une aile plus grande prend plus de vent.",
            "surface du cerf-volant A_b (éq. 4, 5, 10)",
        ],
    ),
    e(
        "kite.span_m",
        [
            "wingspan",
            "The width of the kite from one wingtip to the other.",
        ],
        [
            "envergure",
            "La largeur du cerf-volant d'un bout de l'aile à l'autre.",
            "envergure du cerf-volant b (éq. 10)",
        ],
    ),
    e(
        "kite.volume_m3",
        [
            "kite volume (for buoyancy)",
            "The volume of air the kite takes up; the air pushes it up a little, as water holds up a boat.",
        ],
        [
            "volume du cerf-volant (poussée d'Archimède)",
            "Le volume d'air qu'occupe le cerf-volant ; l'air le pousse un peu vers le haut, comme l'eau porte un bateau.",
            "volume du cerf-volant V pour la poussée d'Archimède (éq. 2)",
        ],
    ),
    e(
        "kite.cl0",
        [
            "lift coefficient",
            "How much lift the wing makes for a given wind, when the kite is not turning.",
        ],
        [
            "coefficient de portance",
            "La portance que produit l'aile pour un vent donné, quand le cerf-volant ne tourne pas.",
            "coefficient de portance C_L0 sans rotation (éq. 5)",
        ],
    ),
    e(
        "kite.gla0_rad",
        [
            "glide angle",
            "How much drag the wing makes compared with its lift, when the kite is not turning: the smaller the angle, the more efficient the kite.",
        ],
        [
            "angle de plané",
            "La traînée de l'aile comparée à sa portance, quand le cerf-volant ne tourne pas : plus l'angle est petit, plus le cerf-volant est efficace.",
            "angle de plané GLA_0 sans rotation (éq. 5) ; à partir de 0,01 rad (finesse de 100, au-delà de tout cerf-volant ; la vitesse de départ w/tan GLA_0 croît sans limite quand GLA_0 tend vers 0)",
        ],
    ),
    e(
        "kite.k_gla_s",
        [
            "extra drag when turning",
            "How much the glide angle, and so the drag, grows when the kite turns quickly.",
        ],
        [
            "traînée supplémentaire en virage",
            "De combien l'angle de plané, et donc la traînée, augmente quand le cerf-volant tourne vite.",
            "croissance de l'angle de plané avec la vitesse de lacet k_GLA (éq. 5)",
        ],
    ),
    e(
        "kite.k_l_s_per_rad",
        [
            "change of lift when turning",
            "How much the lift changes when the kite turns quickly; in the paper it drops.",
        ],
        [
            "variation de portance en virage",
            "De combien la portance change quand le cerf-volant tourne vite ; dans l'article, elle diminue.",
            "variation de la portance avec la vitesse de lacet k_l (éq. 5)",
        ],
    ),
    e(
        "kite.c_beta",
        [
            "weathervane effect",
            "How strongly the kite turns to face the wind it feels, like a weathervane.",
        ],
        [
            "effet girouette",
            "La force avec laquelle le cerf-volant se tourne face au vent qu'il ressent, comme une girouette.",
            "pente du moment de lacet c_β (éq. 11)",
        ],
    ),
    e(
        "kite.c_beta_dot",
        [
            "damping of the kite's turning",
            "How quickly the kite's swinging from side to side dies out, like a brake on its turning.",
        ],
        [
            "amortissement du lacet",
            "La rapidité avec laquelle s'éteignent les oscillations du cerf-volant d'un côté à l'autre, comme un frein sur sa rotation.",
            "coefficient d'amortissement de la vitesse de lacet (éq. 11)",
        ],
    ),
    e(
        "kite.coefficient_scale",
        [
            "reading of equation 5",
            "Two ways to read an unclear formula of the paper on how turning changes lift and drag; the first follows the paper as printed.",
        ],
        [
            "lecture de l'équation 5",
            "Deux façons de lire une formule peu claire de l'article sur la manière dont tourner change la portance et la traînée ; la première suit l'article tel qu'il est imprimé.",
            "lecture de s dans l'éq. 5 : sqrt(A_b/|w_a|) tel qu'imprimé, ou sqrt(A_b)/|w_a|",
        ],
    ),
    e(
        "kite.yaw_frame",
        [
            "how the turning speed is measured",
            "Whether the kite's turning speed is measured against the directions of the sphere where the kite is (as printed in the paper) or against fixed directions.",
        ],
        [
            "mesure de la vitesse de rotation",
            "La vitesse de rotation du cerf-volant est mesurée par rapport aux directions de la sphère là où se trouve le cerf-volant (comme dans l'article) ou par rapport à des directions fixes.",
            "vitesse de lacet des éq. 5, 9–11 mesurée par rapport au trièdre local (tel qu'imprimé) ou dans un repère inertiel",
        ],
    ),
    e(
        "cable.length_m",
        [
            "line length",
            "How long the line between the ship and the kite is; the kite flies on a sphere of that radius.",
        ],
        [
            "longueur de la ligne",
            "La longueur de la ligne entre le navire et le cerf-volant ; le cerf-volant vole sur une sphère de ce rayon.",
            "longueur de ligne r, le rayon de la sphère de vol (tableau 1)",
        ],
    ),
    e(
        "cable.mass_kg",
        [
            "mass of the lines",
            "How heavy the lines are; part of their weight hangs on the kite.",
        ],
        [
            "masse des lignes",
            "La masse des lignes ; une partie de leur poids pèse sur le cerf-volant.",
            "masse des lignes (tableau 1)",
        ],
    ),
    e(
        "cable.drag_coefficient",
        [
            "line drag coefficient",
            "How strongly the air rushing past the line holds it back, for a line of a given size.",
        ],
        [
            "coefficient de traînée de la ligne",
            "La résistance que l'air oppose à la ligne qui le traverse, pour une ligne d'une taille donnée.",
            "coefficient de traînée de la ligne C_Dc (éq. 3)",
        ],
    ),
    e(
        "cable.diameter_m",
        [
            "line thickness",
            "How thick the line is; a thicker line catches more air and is held back more.",
        ],
        [
            "diamètre de la ligne",
            "L'épaisseur de la ligne ; une ligne plus épaisse prend plus d'air et freine davantage.",
            "diamètre de la ligne d_c, A_c = d_c·r (éq. 3)",
        ],
    ),
    e(
        "cable.radial_drag",
        [
            "line drag along the line",
            "Whether to keep the part of the air's drag on the line that pulls along the line itself, as the paper's equation is printed.",
        ],
        [
            "traînée de la ligne dans son axe",
            "Garder ou non la part de la traînée de l'air sur la ligne qui tire dans l'axe même de la ligne, comme dans l'équation imprimée de l'article.",
            "conserver la composante radiale de la traînée de la ligne (éq. 3 telle qu'imprimée)",
        ],
    ),
    e(
        "controller.kp",
        [
            "steering strength",
            "How strongly the controller steers back towards the target, in proportion to how far off the kite is heading.",
        ],
        [
            "force de la correction de cap",
            "La force avec laquelle le pilote automatique corrige la trajectoire, proportionnellement à l'écart entre la direction du cerf-volant et celle de la cible.",
            "gain proportionnel K_p (éq. 13, tableau 2)",
        ],
    ),
    e(
        "controller.ki",
        [
            "correction of lasting errors",
            "How strongly the controller corrects an error in heading that lasts, by adding it up over time.",
        ],
        [
            "correction des écarts persistants",
            "La force avec laquelle le pilote automatique corrige un écart de direction qui dure, en le cumulant au fil du temps.",
            "gain intégral K_i (éq. 13, tableau 2)",
        ],
    ),
    e(
        "controller.kd",
        [
            "steering damping",
            "How strongly the controller reacts to how fast the error in heading changes, so as not to overshoot.",
        ],
        [
            "amortissement de la direction",
            "La force avec laquelle le pilote automatique réagit à la vitesse à laquelle l'écart de direction change, pour ne pas dépasser la cible.",
            "gain dérivé K_d (éq. 13, tableau 2)",
        ],
    ),
    e(
        "controller.tr_s",
        [
            "look-ahead time",
            "How close the kite must come to its target point before the controller aims at the next one: the distance the kite flies in this time.",
        ],
        [
            "temps d'anticipation",
            "La distance à laquelle le cerf-volant doit approcher son point cible pour que le pilote automatique vise le suivant : celle qu'il parcourt pendant ce temps.",
            "temps de validation TR, R_v = |v_k|·TR (éq. 14, tableau 2)",
        ],
    ),
    e(
        "controller.roll_rate_limit_rad_s",
        [
            "fastest steering",
            "The fastest the controller may tilt the kite to steer it, as a pilot can only pull on the lines so fast.",
        ],
        [
            "braquage le plus rapide",
            "La vitesse la plus grande à laquelle le pilote automatique peut incliner le cerf-volant pour le diriger, comme un pilote ne peut tirer sur les lignes qu'à une certaine vitesse.",
            "limite de la vitesse de roulis (tableau 2)",
        ],
    ),
    e(
        "controller.enabled",
        [
            "controller on",
            "Whether the controller steers the kite along the figure; switched off, the kite is held level and flies on its own.",
        ],
        [
            "pilote automatique en marche",
            "Le pilote automatique dirige-t-il le cerf-volant le long de la figure ? Arrêté, le cerf-volant reste sans inclinaison et vole seul.",
            "suivi en boucle fermée activé, ou roulis maintenu à zéro",
        ],
    ),
    e(
        "controller.error_unit",
        [
            "unit of the steering error",
            "Whether the controller measures its error in heading in radians or in degrees; the paper does not say, and the choice changes how hard it steers.",
        ],
        [
            "unité de l'écart de direction",
            "Le pilote automatique mesure son écart de direction en radians ou en degrés ; l'article ne le précise pas, et ce choix change la force de ses corrections.",
            "unité de l'écart de direction ξ fourni au PID (éq. 13 ; non précisée dans l'article)",
        ],
    ),
    e(
        "sim.dt_s",
        [
            "time step",
            "How much simulated time passes between two calculations; smaller is more accurate but slower.",
        ],
        [
            "pas de temps",
            "Le temps simulé qui s'écoule entre deux calculs ; plus il est petit, plus le calcul est précis, mais lent.",
            "pas de temps de RK4 (tableau 3, 1 ms) ; de 10 µs à 10 ms : en dessous, l'erreur d'arrondi dépasse l'erreur de troncature et les calculs demandent des millions de pas par minute simulée ; au-dessus, RK4 ne résout plus le mode de lacet",
        ],
    ),
    e(
        "sim.duration_s",
        [
            "length of a run",
            "How many seconds of flight a complete run simulates.",
        ],
        [
            "durée d'un vol",
            "Le nombre de secondes de vol que simule un calcul complet.",
            "temps simulé d'un calcul en lot (tableau 3)",
        ],
    ),
    e(
        "sim.discard_s",
        [
            "settling time left out",
            "The first seconds of flight, while the kite settles into its figure, which the averages leave out.",
        ],
        [
            "temps de mise en route ignoré",
            "Les premières secondes de vol, pendant lesquelles le cerf-volant s'installe sur sa figure, qui ne comptent pas dans les moyennes.",
            "temps initial exclu des moyennes de phase (tableau 3)",
        ],
    ),
    e(
        "sim.phase_bins",
        [
            "number of slices per loop",
            "Into how many equal slices each loop is cut, to average the traction at each point of the loop.",
        ],
        [
            "nombre de tranches par boucle",
            "Le nombre de tranches égales en lesquelles chaque boucle est découpée, pour moyenner la traction en chaque point de la boucle.",
            "nombre d'intervalles de phase",
        ],
    ),
    e(
        "sim.gravity_m_s2",
        [
            "gravity",
            "How strongly the Earth pulls everything down.",
        ],
        [
            "pesanteur",
            "La force avec laquelle la Terre attire tout vers le bas.",
            "accélération de la pesanteur g (tableau 1)",
        ],
    ),
    e(
        "sim.aerodynamics",
        [
            "forces of the air on the kite",
            "Whether the air pushes on the kite; switched off, the kite just swings on its line like a pendulum.",
        ],
        [
            "forces de l'air sur le cerf-volant",
            "L'air agit-il sur le cerf-volant ? Sans lui, le cerf-volant se balance simplement au bout de sa ligne, comme un pendule.",
            "force aérodynamique sur le cerf-volant activée (désactivée : pendule sphérique)",
        ],
    ),
    e(
        "sim.line_drag",
        [
            "air drag on the line",
            "Whether the air also holds back the line itself.",
        ],
        [
            "traînée de l'air sur la ligne",
            "L'air freine-t-il aussi la ligne elle-même ?",
            "traînée de la ligne (éq. 3) activée",
        ],
    ),
    e(
        "fatigue.wohler_exponent",
        [
            "weight of big swings in line fatigue",
            "How much more a large swing of the pull wears out the lines than a small one, in the fatigue load.",
        ],
        [
            "poids des grandes variations dans la fatigue des lignes",
            "À quel point une grande variation de la traction use davantage les lignes qu'une petite, dans la charge de fatigue.",
            "exposant de Wöhler m de la courbe S–N des lignes dans la charge équivalente d'endommagement (4 par défaut : câble d'acier selon DNV-OS-E301 ; les lignes en fibres ont un m plus grand)",
        ],
    ),
];
