//! The words of the ship's hull and engine keys (`ship.resistance*`, the engine, the fuel
//! and the Holtrop–Mennen hull form), apart from the kite's: the ship's designer reads them,
//! a class rarely does. Same columns and rules as `entries.rs`.

use super::entries::{e, Entry};

/// The hull's and engine's words, in the order of `specs()`.
pub(super) const SHIP_ENTRIES: &[Entry] = &[
    e(
        "ship.resistance",
        ["hull resistance model", "How the water's drag on the hull grows with speed: a simple square law through one measured point, or the Holtrop–Mennen method from the hull's shape."],
        ["modèle de résistance de la carène", "Comment la traînée de l'eau sur la coque croît avec la vitesse\u{a0}: une loi au carré passant par un point mesuré, ou la méthode de Holtrop–Mennen à partir de la forme de la coque.", "résistance R(V)\u{a0}: quadratique R₀(V/V₀)² par le point de résistance, ou Holtrop–Mennen (1982) à partir de ship.hull.*"],
    ),
    e(
        "ship.resistance_n",
        ["hull drag at the reference speed", "How hard the water holds the hull back at the reference speed."],
        ["traînée de la coque à la vitesse de référence", "La force avec laquelle l'eau retient la coque à la vitesse de référence.", "point de résistance R₀\u{a0}: résistance de la carène en eau calme à ship.resistance_speed_m_s"],
    ),
    e(
        "ship.resistance_speed_m_s",
        ["reference speed of the hull drag", "The speed at which the hull's drag was measured or computed."],
        ["vitesse de référence de la traînée", "La vitesse à laquelle la traînée de la coque a été mesurée ou calculée.", "point de résistance V₀\u{a0}: vitesse à laquelle la résistance de la carène vaut R₀"],
    ),
    e(
        "ship.transmission_efficiency",
        ["propulsion efficiency", "The share of the engine's power that ends up pushing the ship; the rest is lost in the shaft and the propeller."],
        ["rendement propulsif", "La part de la puissance du moteur qui pousse réellement le navire\u{a0}; le reste se perd dans l'arbre et l'hélice.", "rendement propulsif total η_T\u{a0}: puissance de remorquage sur puissance moteur (0,7 par défaut selon l'OMI)"],
    ),
    e(
        "ship.engine_power_w",
        ["engine power", "How much power the engine gives when the ship sails for speed with the kite helping."],
        ["puissance du moteur", "La puissance que donne le moteur quand le navire cherche la vitesse avec l'aide du cerf-volant.", "puissance moteur (au frein) P_B tenue fixe en mode vitesse"],
    ),
    e(
        "ship.sfoc_g_per_kwh",
        ["fuel used per unit of work", "How many grams of fuel the engine burns for each kilowatt-hour it delivers."],
        ["consommation spécifique de carburant", "Combien de grammes de carburant le moteur brûle pour chaque kilowattheure fourni.", "consommation spécifique de fioul du moteur principal"],
    ),
    e(
        "ship.hull.length_m",
        ["hull length at the waterline", "How long the hull is where it meets the water."],
        ["longueur de la coque à la flottaison", "La longueur de la coque au niveau de l'eau.", "Holtrop–Mennen\u{a0}: longueur à la flottaison L"],
    ),
    e(
        "ship.hull.beam_m",
        ["hull width", "How wide the hull is."],
        ["largeur de la coque", "La largeur de la coque.", "Holtrop–Mennen\u{a0}: largeur B"],
    ),
    e(
        "ship.hull.draught_m",
        ["draught", "How deep the hull sits in the water."],
        ["tirant d'eau", "La profondeur à laquelle la coque s'enfonce dans l'eau.", "Holtrop–Mennen\u{a0}: tirant d'eau moyen T"],
    ),
    e(
        "ship.hull.block_coefficient",
        ["fullness of the hull", "How much of the box around the hull's underwater part the hull fills: near 1 for a box-like barge, about 0.6 for a fast ship."],
        ["plénitude de la coque", "La part de la boîte autour de la carène que la coque remplit\u{a0}: près de 1 pour une barge, environ 0,6 pour un navire rapide.", "Holtrop–Mennen\u{a0}: coefficient de bloc C_B"],
    ),
    e(
        "ship.hull.midship_coefficient",
        ["fullness of the midship section", "How much of the rectangle around the hull's middle cross-section the hull fills."],
        ["plénitude du maître-couple", "La part du rectangle autour de la section du milieu de la coque que la coque remplit.", "Holtrop–Mennen\u{a0}: coefficient du maître-couple C_M"],
    ),
    e(
        "ship.hull.waterplane_coefficient",
        ["fullness of the waterline", "How much of the rectangle around the hull's outline at the waterline the hull fills."],
        ["plénitude de la flottaison", "La part du rectangle autour du contour de la coque à la flottaison que la coque remplit.", "Holtrop–Mennen\u{a0}: coefficient de flottaison C_WP"],
    ),
    e(
        "ship.hull.lcb_pct",
        ["where the hull's volume is centred", "How far forward of the middle the centre of the hull's underwater volume lies, in per cent of its length."],
        ["centre du volume de la carène", "De combien le centre du volume immergé se trouve en avant du milieu, en pour cent de la longueur.", "Holtrop–Mennen\u{a0}: centre de carène longitudinal en avant de 0,5 L, en % de L"],
    ),
    e(
        "ship.hull.bulb_area_m2",
        ["bulbous bow's cross-section", "How large the bulb under the bow is, seen from ahead."],
        ["section du bulbe d'étrave", "La taille du bulbe sous l'étrave, vu de face.", "Holtrop–Mennen\u{a0}: aire transversale du bulbe A_BT à la perpendiculaire avant"],
    ),
    e(
        "ship.hull.bulb_centre_m",
        ["height of the bulb's centre", "How high above the keel the middle of the bulb lies."],
        ["hauteur du centre du bulbe", "La hauteur du milieu du bulbe au-dessus de la quille.", "Holtrop–Mennen\u{a0}: hauteur h_B du centre de l'aire du bulbe au-dessus de la quille"],
    ),
    e(
        "ship.hull.transom_area_m2",
        ["immersed stern area", "How much of a flat stern sits under water."],
        ["aire immergée du tableau arrière", "La part d'un arrière plat qui se trouve sous l'eau.", "Holtrop–Mennen\u{a0}: aire immergée du tableau A_T"],
    ),
    e(
        "ship.hull.appendage_area_m2",
        ["wetted area of rudder and fins", "The surface of the rudder, keels and other parts that stick out of the hull under water."],
        ["surface mouillée des appendices", "La surface du safran, des quilles et des autres parties qui dépassent de la coque sous l'eau.", "Holtrop–Mennen\u{a0}: surface mouillée des appendices S_APP"],
    ),
    e(
        "ship.hull.appendage_factor",
        ["drag factor of the appendages", "How much more the rudder and fins drag than flat plates of the same area."],
        ["facteur de traînée des appendices", "De combien le safran et les ailerons traînent plus que des plaques planes de même surface.", "Holtrop–Mennen\u{a0}: facteur de forme des appendices 1 + k₂"],
    ),
    e(
        "ship.hull.stern_coefficient",
        ["shape of the stern", "The stern's shape as Holtrop and Mennen number it: from −25 (a pram stern) to 10 (a U-shaped stern)."],
        ["forme de l'arrière", "La forme de l'arrière selon la numérotation de Holtrop et Mennen\u{a0}: de −25 (arrière en ponton) à 10 (arrière en U).", "Holtrop–Mennen\u{a0}: forme de l'arrière C_stern (−25 ponton avec gondole, −10 en V, 0 normal, 10 en U avec arrière Hogner)"],
    ),
    e(
        "ship.hull.water_density_kg_m3",
        ["density of the sea water", "How heavy a cubic metre of the water is."],
        ["masse volumique de l'eau", "La masse d'un mètre cube d'eau.", "masse volumique de l'eau"],
    ),
    e(
        "ship.hull.water_viscosity_m2_s",
        ["viscosity of the sea water", "How thick the water is, which sets the friction along the hull."],
        ["viscosité de l'eau", "L'épaisseur de l'eau, qui fixe le frottement le long de la coque.", "viscosité cinématique de l'eau (frottement ITTC-57)"],
    ),
];
