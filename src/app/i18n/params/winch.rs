//! The words of the winch model's keys (`winch.*`: Houska's power kite on a line paid out
//! and reeled in, the Validation section's model), apart from the towing kite's: the page's
//! flights never read them. Same columns and rules as `entries.rs`.

use super::entries::{e, Entry};

/// The winch model's words, in the order of `specs()`.
pub(super) const WINCH_ENTRIES: &[Entry] = &[
    e(
        "winch.kite_mass_kg",
        [
            "kite mass (winch model)",
            "How heavy the kite of the model with a winch is; the line paid out adds a third of its own mass.",
        ],
        [
            "masse du cerf-volant (modèle avec treuil)",
            "Le poids du cerf-volant du modèle avec treuil ; la ligne déroulée y ajoute un tiers de sa propre masse.",
            "masse du cerf-volant m_k du modèle avec treuil ; m = m_k + m_c/3 (éq. 2)",
        ],
    ),
    e(
        "winch.area_m2",
        [
            "kite area (winch model)",
            "How large the wing of the model with a winch is: the larger, the more the wind pulls.",
        ],
        [
            "surface du cerf-volant (modèle avec treuil)",
            "La taille de l'aile du modèle avec treuil : plus elle est grande, plus le vent tire.",
            "surface A du cerf-volant du modèle avec treuil (éq. 4)",
        ],
    ),
    e(
        "winch.volume_m3",
        [
            "kite volume (winch model)",
            "How much air the kite of the model with a winch pushes aside, which lifts it a little.",
        ],
        [
            "volume du cerf-volant (modèle avec treuil)",
            "Le volume d'air que déplace le cerf-volant du modèle avec treuil, ce qui le soulève un peu.",
            "volume V du cerf-volant pour la poussée d'Archimède du modèle avec treuil (éq. 2)",
        ],
    ),
    e(
        "winch.cd0",
        [
            "drag without lift (winch model)",
            "How much the kite of the model with a winch is held back even when it makes no lift.",
        ],
        [
            "traînée sans portance (modèle avec treuil)",
            "De combien le cerf-volant du modèle avec treuil est freiné même quand il ne porte pas.",
            "coefficient de traînée sans portance c_D0 dans C_D = c_D0 + K C_L²",
        ],
    ),
    e(
        "winch.induced_drag_k",
        [
            "drag that comes with lift (winch model)",
            "How much more the kite of the model with a winch is held back the more lift it makes.",
        ],
        [
            "traînée due à la portance (modèle avec treuil)",
            "De combien le cerf-volant du modèle avec treuil est davantage freiné quand il porte plus.",
            "constante de traînée induite K dans C_D = c_D0 + K C_L²",
        ],
    ),
    e(
        "winch.line_density_kg_m3",
        [
            "density of the line's material",
            "How heavy the line's material is for its size: with the line's thickness and length, it gives the line's mass.",
        ],
        [
            "masse volumique du matériau de la ligne",
            "La lourdeur du matériau de la ligne pour sa taille : avec l'épaisseur et la longueur de la ligne, elle donne sa masse.",
            "masse volumique ρ_c du matériau de la ligne ; masse de la ligne m_c = ρ_c (π d_c²/4) r",
        ],
    ),
    e(
        "winch.line_diameter_m",
        [
            "line thickness (winch model)",
            "How thick the line of the model with a winch is: a thicker line is heavier and the air holds it back more.",
        ],
        [
            "épaisseur de la ligne (modèle avec treuil)",
            "L'épaisseur de la ligne du modèle avec treuil : une ligne plus épaisse est plus lourde et l'air la freine davantage.",
            "diamètre d_c de la ligne du modèle avec treuil, dans la traînée de la ligne (éq. 3) et sa masse",
        ],
    ),
    e(
        "winch.line_drag_coefficient",
        [
            "line drag factor (winch model)",
            "How strongly the air holds back each metre of the line of the model with a winch.",
        ],
        [
            "coefficient de traînée de la ligne (modèle avec treuil)",
            "La force avec laquelle l'air freine chaque mètre de la ligne du modèle avec treuil.",
            "coefficient de traînée c_c de la ligne du modèle avec treuil (éq. 3)",
        ],
    ),
    e(
        "winch.line_radial_drag",
        [
            "drag along the line (winch model)",
            "Whether the air also pushes on the line of the model with a winch along its own length.",
        ],
        [
            "traînée le long de la ligne (modèle avec treuil)",
            "L'air pousse-t-il aussi la ligne du modèle avec treuil dans le sens de sa longueur ?",
            "garder la composante radiale de la traînée de la ligne du modèle avec treuil (éq. 3 telle qu'imprimée) ; ACADO l'omet",
        ],
    ),
    e(
        "winch.wind_speed_ref_m_s",
        [
            "wind speed (winch model)",
            "How fast the wind of the model with a winch blows at the reference height.",
        ],
        [
            "vitesse du vent (modèle avec treuil)",
            "La vitesse du vent du modèle avec treuil à la hauteur de référence.",
            "vitesse de référence du vent w_0 à h_0 du modèle avec treuil (éq. 8)",
        ],
    ),
    e(
        "winch.wind_ref_height_m",
        [
            "height where the wind speed is given (winch model)",
            "The height at which the wind of the model with a winch blows at the given speed.",
        ],
        [
            "hauteur où la vitesse du vent est donnée (modèle avec treuil)",
            "La hauteur à laquelle le vent du modèle avec treuil souffle à la vitesse donnée.",
            "hauteur de référence h_0 du vent du modèle avec treuil (éq. 8)",
        ],
    ),
    e(
        "winch.roughness_m",
        [
            "roughness of the ground (winch model)",
            "How rough the ground under the model with a winch is: the rougher, the more the wind slows near it.",
        ],
        [
            "rugosité du sol (modèle avec treuil)",
            "La rugosité du sol sous le modèle avec treuil : plus il est rugueux, plus le vent ralentit près de lui.",
            "longueur de rugosité h_r du vent du modèle avec treuil (éq. 8)",
        ],
    ),
    e(
        "winch.air_density_kg_m3",
        [
            "air density (winch model)",
            "How heavy the air of the model with a winch is: denser air pulls harder.",
        ],
        [
            "masse volumique de l'air (modèle avec treuil)",
            "La lourdeur de l'air du modèle avec treuil : un air plus dense tire plus fort.",
            "masse volumique de l'air ρ du modèle avec treuil",
        ],
    ),
    e(
        "winch.gravity_m_s2",
        [
            "gravity (winch model)",
            "How strongly the ground pulls everything of the model with a winch down.",
        ],
        [
            "pesanteur (modèle avec treuil)",
            "La force avec laquelle le sol attire tout le modèle avec treuil vers le bas.",
            "accélération de la pesanteur g du modèle avec treuil",
        ],
    ),
    e(
        "winch.attach_height_m",
        [
            "height of the winch",
            "How high above the ground the winch stands.",
        ],
        [
            "hauteur du treuil",
            "La hauteur du treuil au-dessus du sol.",
            "hauteur h_A du treuil au-dessus du sol ; h = h_A + r cosΘ",
        ],
    ),
];
