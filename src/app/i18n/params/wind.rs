//! The words of the wind's keys (its speed and profile, its angle to the course, its gusts)
//! and of the ship's course (its speed, where the line is tied): what the kite flies in, as
//! against the kite, its line and its autopilot in `entries.rs`. Same columns and rules.

use super::entries::{e, Entry};

/// The wind's and the ship's course's words, in the order of `specs()`.
pub(super) const WIND_ENTRIES: &[Entry] = &[
    e(
        "wind.speed_ref_m_s",
        [
            "wind speed",
            "How fast the wind blows at the reference height; it is slower near the sea and faster higher up.",
        ],
        [
            "vitesse du vent",
            "La vitesse du vent à la hauteur de référence ; il souffle moins vite près de la mer et plus vite en altitude.",
            "vitesse de référence du vent w_0 à la hauteur h_0 (éq. 8, tableau 1)",
        ],
    ),
    e(
        "wind.ref_height_m",
        [
            "height where the wind speed is given",
            "The height above the sea at which the wind blows at the chosen wind speed.",
        ],
        [
            "hauteur où la vitesse du vent est donnée",
            "La hauteur au-dessus de la mer à laquelle le vent souffle à la vitesse choisie.",
            "hauteur de référence h_0 (éq. 8)",
        ],
    ),
    e(
        "wind.roughness_m",
        [
            "roughness of the surface",
            "How rough the surface below the kite is (waves, obstacles): the rougher it is, the more the wind slows down near it.",
        ],
        [
            "rugosité de la surface",
            "À quel point la surface sous le cerf-volant est rugueuse (vagues, obstacles) : plus elle l'est, plus le vent ralentit près d'elle.",
            "longueur de rugosité h_r (éq. 8)",
        ],
    ),
    e(
        "wind.angle_deg",
        [
            "wind direction against the ship's course",
            "The angle between the wind and the ship's course; 0 means the wind blows from straight behind the ship.",
        ],
        [
            "direction du vent par rapport à la route du navire",
            "L'angle entre le vent et la route du navire ; 0 signifie que le vent vient exactement de l'arrière du navire.",
            "angle δ entre le vent réel et la route du navire, 0 = plein vent arrière (éq. 7)",
        ],
    ),
    e(
        "wind.air_density_kg_m3",
        [
            "air density",
            "How heavy a cubic metre of air is; denser air pushes harder on the kite.",
        ],
        [
            "masse volumique de l'air",
            "La masse d'un mètre cube d'air ; un air plus dense pousse plus fort sur le cerf-volant.",
            "masse volumique de l'air ρ (tableau 1)",
        ],
    ),
    e(
        "wind.turbulence_intensity",
        [
            "gustiness",
            "How strongly the wind gusts around its mean speed: at 0 it is perfectly steady, at 0.1 its gusts are typically a tenth of the wind speed.",
        ],
        [
            "rafales",
            "La force des rafales autour de la vitesse moyenne du vent : à 0 le vent est parfaitement constant, à 0,1 ses rafales font typiquement un dixième de sa vitesse.",
            "intensité de turbulence I = σ/V (spectre de Kaimal de l'IEC 61400-1) ; 0 = le vent constant",
        ],
    ),
    e(
        "wind.seed",
        [
            "gust pattern number",
            "Which pattern of gusts the wind follows: the same number gives everyone exactly the same gusts.",
        ],
        [
            "numéro du motif de rafales",
            "Quel motif de rafales le vent suit : le même numéro donne à tous exactement les mêmes rafales.",
            "graine des phases aléatoires de la turbulence : une graine, un même vent en rafales",
        ],
    ),
    e(
        "wind.gust_time_s",
        [
            "time of the strong gust",
            "When a single strong gust hits the kite, in seconds from the start; a negative time means no such gust.",
        ],
        [
            "instant de la forte rafale",
            "Quand une forte rafale isolée frappe le cerf-volant, en secondes depuis le départ ; un instant négatif veut dire pas de rafale.",
            "début t_0 de la rafale extrême de fonctionnement de l'IEC (10,5 s) ; négatif = pas de rafale ; dans la durée du calcul",
        ],
    ),
    e(
        "wind.gust_speed_m_s",
        [
            "strength of the strong gust",
            "How much the single strong gust adds to the wind: it first slackens a little, then blows about three quarters of this harder, then slackens again.",
        ],
        [
            "force de la forte rafale",
            "Ce que la forte rafale isolée ajoute au vent : il faiblit d'abord un peu, souffle ensuite environ trois quarts de cette valeur plus fort, puis faiblit de nouveau.",
            "vitesse de rafale V_gust de la rafale extrême de fonctionnement (IEC 61400-1, éq. 17)",
        ],
    ),
    e(
        "ship.speed_m_s",
        [
            "ship speed",
            "How fast the ship sails along its course; sailing with the wind, it takes away part of the wind the kite feels.",
        ],
        [
            "vitesse du navire",
            "La vitesse du navire sur sa route ; s'il avance dans le sens du vent, il retire une partie du vent que ressent le cerf-volant.",
            "vitesse du navire v_s (éq. 7)",
        ],
    ),
    e(
        "ship.attach_height_m",
        [
            "height where the line is tied to the ship",
            "How high above the sea the line is tied to the ship.",
        ],
        [
            "hauteur d'attache de la ligne",
            "La hauteur au-dessus de la mer à laquelle la ligne est attachée au navire.",
            "hauteur du point d'attache A",
        ],
    ),
];
