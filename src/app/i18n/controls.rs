//! Messages of the control panel and the window around the views: the time controls, the
//! flight choices and presets, the sliders' technical lines, the tracking readout, the crash
//! box's button, the top and status bars, the warnings banner, the keyboard shortcuts, and
//! the notices of applied (or refused) changes. The parameters' own words are in
//! [`super::params`], the crash explanation in [`super::crash`].
//!
//! French punctuation carries a no-break space (U+00A0) before « : ; ? ! », as in the other
//! catalogues; the test below checks it.

use super::{lang, Lang};
use crate::sim::keys::Kind;

crate::catalogue! {
    /// Messages of the control panel, the bars around the views and the shortcuts.
    pub enum Ctl {
        // The time controls.
        Pause => "Pause", "Pause";
        PauseTip => "Pause the simulation (Space)", "Mettre la simulation en pause (Espace)";
        Play => "Play", "Lecture";
        PlayTip => "Run the simulation (Space)", "Lancer la simulation (Espace)";
        CrashedFirst => "The kite crashed: restart the run first",
            "Le cerf-volant s'est écrasé\u{a0}: relancez d'abord le vol";
        Step => "Step", "Avancer";
        StepTip => "One press advances {s} s of simulated time ({n} steps of {dt} ms) while paused",
            "Chaque appui avance de {s} s de temps simulé ({n} pas de calcul de {dt} ms) pendant la pause";
        SlowTip => "slow motion: {f}× real time (key {n})", "ralenti\u{a0}: {f}× le temps réel (touche {n})";
        Speed => "speed", "vitesse";
        SpeedTip => "{f}× real time (key {n})", "{f}× le temps réel (touche {n})";
        SpeedMaxTip => "as fast as possible: about {ms} ms of computing per frame (key {n})",
            "aussi vite que possible\u{a0}: environ {ms} ms de calcul par image (touche {n})";
        Restart => "Restart run", "Relancer";
        RestartTip => "Start the flight again with the same parameters",
            "Recommencer le vol avec les mêmes paramètres";
        GustNow => "Gust now", "Rafale maintenant";
        GustNowTip => "Fire the IEC 61400-1 extreme operating gust (EOG) now, in every run shown: over T = 10.5 s the wind first dips by 0.24 V_gust, then rises to 0.74 V_gust above its mean and falls back (V_gust = {v} m/s, wind.gust_speed_m_s). Watch the line's pull. Key G.",
            "Déclencher maintenant la rafale extrême de fonctionnement (EOG) de la norme CEI 61400-1, dans chaque vol affiché\u{a0}: pendant T = 10,5 s le vent baisse d'abord de 0,24 V_rafale, monte ensuite à 0,74 V_rafale au-dessus de sa moyenne puis retombe (V_rafale = {v} m/s, wind.gust_speed_m_s). Regardez la traction de la ligne. Touche G.";
        GustNowOff => "No gust to fire: the gust speed wind.gust_speed_m_s is 0, or the run has crashed.",
            "Aucune rafale à déclencher\u{a0}: la vitesse de rafale wind.gust_speed_m_s vaut 0, ou le vol s'est écrasé.";
        GustFired => "Gust fired at t = {t} s: for 10.5 s the wind dips, rises by {rise} m/s and falls back (IEC 61400-1 EOG).",
            "Rafale déclenchée à t = {t} s\u{a0}: pendant 10,5 s le vent baisse, monte de {rise} m/s puis retombe (EOG, CEI 61400-1).";
        GustFiredNow => "Gust fired: for 10.5 s the wind dips, rises by {rise} m/s and falls back (IEC 61400-1 EOG).",
            "Rafale déclenchée\u{a0}: pendant 10,5 s le vent baisse, monte de {rise} m/s puis retombe (EOG, CEI 61400-1).";
        ResetAll => "Reset All", "Tout réinitialiser";
        ResetAllTip => "Every parameter, the view and the speed back to their defaults",
            "Tous les paramètres, la vue et la vitesse reviennent à leurs valeurs par défaut";

        // The control panel.
        Controls => "Controls", "Réglages";
        ControlsTip => "Show or hide the parameter controls", "Afficher ou masquer les réglages des paramètres";
        FigureEight => "The figure-eight", "Le huit";
        Shape => "shape: width and height separately", "forme\u{a0}: largeur et hauteur séparément";
        Autopilot => "The autopilot (steering controller)", "Le pilote automatique (régulateur de direction)";
        WindShip => "Wind and ship", "Vent et navire";
        View => "View", "Affichage";
        Advanced => "Advanced: every parameter", "Avancé\u{a0}: tous les paramètres";
        Flight => "Flight", "Vol";
        CompareHeading => "Compare: down-loops and up-loops", "Comparer : boucles descendantes et montantes";
        ComparePairHeading => "Compare: A against B", "Comparer\u{a0}: A contre B";
        PairFly => "A and B fly side by side here: these settings, each with its own changes (the link's a= and b=).",
            "A et B volent côte à côte ici\u{a0}: ces réglages, chacun avec ses propres changements (a= et b= dans le lien).";
        BothFly => "Down-loops and up-loops fly side by side here, with the same settings.",
            "Ici les boucles descendantes et montantes volent côte à côte, avec les mêmes réglages.";
        WithPenalty => "{model} (with yaw penalty)", "{model} (avec pénalité de lacet)";
        WithoutPenalty => "{model} (without)", "{model} (sans)";
        Alongside => "The app flies the other one alongside, for comparison.",
            "L'application fait voler l'autre en parallèle, pour comparer.";
        Presets => "The paper's four flights", "Les quatre vols de l'article";
        Centred => "centred", "centrée";
        OffCentre => "off-centre", "décentrée";
        Down => "down", "descendantes";
        Up => "up", "montantes";
        PresetTip => "Fly one of the paper's four cases: every setting at the paper's value, with this position of the figure and loop direction (Table 4; keeps the kite model)",
            "Faire voler l'un des quatre cas de l'article\u{a0}: chaque réglage à la valeur de l'article, avec cette position de la figure et ce sens des boucles (tableau 4\u{a0}; garde le modèle du cerf-volant)";
        PresetWhy => "preset {name}", "préréglage {name}";
        AdvancedNote => "The core's dotted keys, as in the permalink, JSON configs and the CLI's --set.",
            "Les clés à points du modèle, comme dans le lien permanent, les configurations JSON et l'option --set de la ligne de commande.";
        Default => "default", "défaut";
        BackTo => "Back to {value}", "Revenir à {value}";

        // The sliders.
        Technical => "{doc}. Key {key}, allowed {range}{unit}, default {default}{unit}.",
            "{doc}. Clé {key}, valeurs permises {range}{unit}, par défaut {default}{unit}.";
        RangeInt => "integer in [{lo}, {hi}]", "entier de {lo} à {hi}";
        RangeBool => "true or false", "true ou false";
        RangeChoice => "one of {list}", "l'une des valeurs {list}";
        AboveHorizon => "Shown as 90° − the colatitude Θc. {tech}", "Affichée comme 90° − la colatitude Θc. {tech}";
        SizeLabel => "size of the figure", "taille de la figure";
        SizeIdea => "How big the figure-eight is, as the angle of its width seen from the ship; its height grows with it, so the shape stays. A bigger figure sweeps more sky, but the autopilot may not manage to follow it.",
            "La taille du huit, mesurée par l'angle de sa largeur vu depuis le navire\u{a0}; sa hauteur grandit avec elle, la forme reste donc la même. Une figure plus grande balaie plus de ciel, mais le pilote automatique risque de ne plus réussir à la suivre.";
        SizeTech => "Sets the width R1 to this angle and the height R2 to R1 × {ratio}, the current height-to-width ratio (eq. 15). Width and height separately: \"shape\" below.",
            "Règle la largeur R1 sur cet angle et la hauteur R2 sur R1 × {ratio}, le rapport hauteur/largeur actuel (éq. 15). Largeur et hauteur séparément\u{a0}: «\u{a0}forme\u{a0}» plus bas.";
        SizeWhy => "size of the figure changed", "taille de la figure modifiée";

        // The tracking readout and the crash box.
        Tracking => "tracking: {d} m RMS from the target", "suivi\u{a0}: écart efficace de {d} m à la cible";
        TrackingLater => "tracking: measured once the first {t} s have passed",
            "suivi\u{a0}: mesuré une fois les {t} premières secondes écoulées";
        TrackingIdea => "How closely the kite follows the figure: the typical distance between the kite and the point of the path it aims for. Smaller is better; a number that keeps growing warns of a crash.",
            "La précision avec laquelle le cerf-volant suit la figure\u{a0}: la distance typique entre le cerf-volant et le point du parcours qu'il vise. Plus c'est petit, mieux c'est\u{a0}; un nombre qui ne cesse de grandir annonce un écrasement.";
        TrackingTech => "Root mean square of the tracking error (distance to the nearest target point behind the current target, eqs. 12–14) since the discarded start.",
            "Moyenne quadratique de l'erreur de suivi (distance au point cible le plus proche derrière la cible actuelle, éq. 12–14) depuis la fin du début ignoré.";
        KiteDid => "What the kite did: {reason}.", "Ce qu'a fait le cerf-volant\u{a0}: {reason}.";
        BackToGood => "Back to the last settings that flew", "Revenir aux derniers réglages qui ont volé";
        BackToGoodTip => "Fly again the newest settings that completed a loop without crashing (the paper's settings if none did)",
            "Refaire voler les derniers réglages qui ont bouclé un tour sans s'écraser (ceux de l'article si aucun ne l'a fait)";

        // The tabs and the top bar.
        TabFlight => "Flight", "Vol";
        TabCompare => "Compare", "Comparer";
        TabCompareWide => "Compare down/up", "Comparer";
        TabExplore => "Explore", "Explorer";
        TabReproduce => "Paper study", "L'article";
        TabReproduceWide => "Reproduce the paper", "Reproduire l'article";
        TabFlightTip => "The live flight with its plots and controls (key F)",
            "Le vol en direct avec ses courbes et ses réglages (touche F)";
        TabCompareTip => "Down-loops and up-loops side by side (key C)",
            "Boucles descendantes et boucles montantes côte à côte (touche C)";
        TabExploreTip => "Try many settings at once: vary one or two of them (key E)",
            "Essayer de nombreux réglages d'un coup\u{a0}: en faire varier un ou deux (touche E)";
        TabReproduceTip => "What the paper found and what this simulation finds (key P)",
            "Ce que l'article a trouvé et ce que trouve cette simulation (touche P)";
        Progress => "{label} ({pct} %)", "{label} ({pct}\u{a0}%)";
        More => "More", "Plus";
        LightTheme => "Light theme", "Thème clair";
        DarkTheme => "Dark theme", "Thème sombre";
        ThemeTip => "Switch between the dark and light theme", "Passer du thème sombre au thème clair, et inversement";
        LargeText => "Large text", "Grand texte";
        LargeTextTip => "Projector mode: everything {zoom}x larger, for a class at the back of the room (remembered by this browser)",
            "Mode projecteur\u{a0}: tout est {zoom} fois plus grand, pour une classe au fond de la salle (mémorisé par ce navigateur)";
        LargeTextAuto => "Large text is on for this wide screen: the “Large text” button at the top turns it off",
            "Le grand texte est activé pour cet écran large\u{a0}: le bouton «\u{a0}Grand texte\u{a0}» en haut le désactive";
        KeysButton => "Keys ?", "Touches\u{a0}?";
        KeysTip => "The list of keyboard shortcuts (key ?)", "La liste des raccourcis clavier (touche\u{a0}?)";
        StatusSpeed => "speed {speed} · {rate}× real time · {fps} fps",
            "vitesse {speed} · {rate}× le temps réel · {fps} images/s";
        Warning => "Warning: some link parameters were not used (defaults kept):",
            "Attention\u{a0}: certains paramètres du lien n'ont pas été utilisés (valeurs par défaut conservées)\u{a0}:";
        Dismiss => "Dismiss", "Masquer";
        UsingDefaults => "{error}; using the defaults", "{error}\u{a0}; valeurs par défaut utilisées";

        // The keyboard shortcuts.
        Shortcuts => "Keyboard shortcuts", "Raccourcis clavier";
        ScrollMore => "More below: scroll the list", "La suite plus bas\u{a0}: faites défiler la liste";
        ClickFirst => "Click the picture of the kite first, so the page gets the keys.",
            "Cliquez d'abord sur l'image du cerf-volant, pour que la page reçoive les touches.";
        Close => "Close", "Fermer";
        KeySpace => "Space", "Espace";
        KeyPageDown => "Page Down", "Page suivante";
        KeyPageUp => "Page Up", "Page précédente";
        KeyEsc => "Esc", "Échap";
        KeyArrows => "arrow keys", "flèches";
        KeyLeftRight => "left, right", "gauche, droite";
        KeyHoldLeftRight => "hold left, right", "maintenir gauche, droite";
        ScPlayPause => "pause or play the flight (a focused button takes Space instead)",
            "mettre en pause ou relancer le vol (un bouton sélectionné prend alors Espace pour lui)";
        ScX1 => "speed ×1: real time", "vitesse ×1\u{a0}: le temps réel";
        ScX10 => "speed ×10: ten times real time", "vitesse ×10\u{a0}: dix fois le temps réel";
        ScX100 => "speed ×100: a hundred times real time", "vitesse ×100\u{a0}: cent fois le temps réel";
        ScMax => "speed max: as fast as this computer can", "vitesse max\u{a0}: aussi vite que cet ordinateur le peut";
        ScHalf => "slow motion ×0.5: half of real time", "ralenti ×0,5\u{a0}: la moitié du temps réel";
        ScQuarter => "slow motion ×0.25: a quarter of real time", "ralenti ×0,25\u{a0}: le quart du temps réel";
        ScRestart => "restart the flight (also after a crash)", "relancer le vol (aussi après un écrasement)";
        ScGust => "gust now: fire the IEC extreme operating gust (10.5 s)", "rafale maintenant\u{a0}: déclencher la rafale extrême de la CEI (10,5 s)";
        ScFlight => "show the Flight tab", "afficher l'onglet Vol";
        ScCompare => "show the Compare tab: down-loops and up-loops side by side",
            "afficher l'onglet Comparer\u{a0}: boucles descendantes et boucles montantes côte à côte";
        ScExplore => "show the Explore tab: try many settings at once",
            "afficher l'onglet Explorer\u{a0}: essayer de nombreux réglages d'un coup";
        ScReproduce => "show the Reproduce-the-paper tab (its button starts the runs)",
            "afficher l'onglet Reproduire l'article (son bouton lance les vols)";
        ScLearn => "open or close the guided lessons (Learn)", "ouvrir ou fermer les leçons guidées (Apprendre)";
        ScSound => "sound on or off: the pitch follows the traction, a tick per loop", "son activé ou coupé\u{a0}: la hauteur suit la traction, un clic par boucle";
        ScAddToLog => "add this run to the class log (Flight, Compare, Towing; after its first whole loop)", "ajouter ce vol au journal de la classe (Vol, Comparer, Remorquage\u{a0}; après sa première boucle complète)";
        ScNext => "the next lesson step (what a presenter's clicker sends)",
            "l'étape suivante de la leçon (ce qu'envoie une télécommande de présentation)";
        ScPrevious => "the previous lesson step", "l'étape précédente de la leçon";
        ScShow => "show this list of shortcuts", "afficher cette liste de raccourcis";
        ScClose => "close this list", "fermer cette liste";
        ScTurn => "turn the view around the kite (click the view first)",
            "faire tourner la vue autour du cerf-volant (cliquez d'abord sur la vue)";
        ScZoom => "zoom the view in or out (click the view first)",
            "agrandir ou réduire la vue (cliquez d'abord sur la vue)";
        ScWind => "turn the wind 5° on Towing (click its view first)",
            "tourner le vent de 5° dans Remorquage (cliquez d'abord sur sa vue)";
        ScSteer => "steer the kite on Flight while \"Fly it yourself\" is on (hold to keep rolling)",
            "diriger le cerf-volant dans Vol quand «\u{a0}Pilotez-le vous-même\u{a0}» est activé (maintenez pour continuer de rouler)";

        // Notices of changes, restarts and files.
        NotApplied => "Not applied: {error}", "Non appliqué\u{a0}: {error}";
        KeyChanged => "{key} changed", "{key} modifié";
        KeysChanged => "{key} and {n} more settings changed", "{key} et {n} autres réglages modifiés";
        WhyRestart => "restart", "relance";
        StudyCancelled => "Study cancelled.", "Étude annulée.";
        SweepStarted => "Sweep started.", "Balayage lancé.";
        SweepCancelled => "Sweep cancelled; its rows so far stay.", "Balayage annulé\u{a0}; les lignes déjà calculées restent.";
        WhyBaselines => "baselines toggled", "références affichées ou masquées";
        WhyBack => "back to the last settings that flew", "retour aux derniers réglages qui ont volé";
        LinkLong => "The link is {n} characters long; links over {max} characters are cut when opened.",
            "Le lien fait {n} caractères\u{a0}; les liens de plus de {max} caractères sont coupés à l'ouverture.";
        CouldNotRestart => "Could not restart: {error}", "Relance impossible\u{a0}: {error}";
        Restarted => "Restarted ({why}): simulation and averaging start again; averaging starts after {t} s of flight.",
            "Relancé ({why})\u{a0}: la simulation et la moyenne recommencent\u{a0}; la moyenne commence après {t} s de vol.";
        SweepFirst => "Run a sweep first.", "Lancez d'abord un balayage.";
        StudyFirst => "Run the study first.", "Lancez d'abord l'étude.";
        Saved => "Saved {name} in the current directory.", "{name} enregistré dans le dossier courant.";
        CouldNotSave => "Could not save {name}: {error}", "Impossible d'enregistrer {name}\u{a0}: {error}";
        NoChooserNative => "choosing a file works in the browser; paste the config here instead",
            "le choix d'un fichier fonctionne dans le navigateur\u{a0}; collez plutôt la configuration ici";
    }
}

/// A number as Rust writes it (`0.00001`, `15`), with the decimal comma in French.
fn plain_in(lang: Lang, x: f64) -> String {
    let s = x.to_string();
    match lang {
        Lang::En => s,
        Lang::Fr => s.replace('.', ","),
    }
}

/// What a key allows, in the current language (English: the core's own
/// [`Kind::describe`], as the CLI prints it).
pub fn allowed(kind: &Kind) -> String {
    allowed_in(lang(), kind)
}

/// [`allowed`] in `lang`. A French interval separates its ends with « ; » (the comma is the
/// decimal separator).
pub fn allowed_in(lang: Lang, kind: &Kind) -> String {
    if lang == Lang::En {
        return kind.describe();
    }
    match *kind {
        Kind::Real {
            lo,
            hi,
            lo_open,
            hi_open,
        } => format!(
            "{}{}\u{a0}; {}{}",
            if lo_open { "]" } else { "[" },
            plain_in(lang, lo),
            plain_in(lang, hi),
            if hi_open { "[" } else { "]" }
        ),
        Kind::Int { lo, hi } => {
            super::fill(Ctl::RangeInt.text_in(lang), &[("lo", &lo), ("hi", &hi)])
        }
        Kind::Bool => Ctl::RangeBool.text_in(lang).into(),
        Kind::Choice(c) => super::fill(Ctl::RangeChoice.text_in(lang), &[("list", &c.join(", "))]),
    }
}

/// A value as the core writes it (`keys::get_text`), with the decimal comma in French when it
/// is a number; words (`down`, `true`) stay as the keys spell them.
pub fn value_text(text: &str) -> String {
    match (lang(), text.parse::<f64>()) {
        (Lang::Fr, Ok(_)) => text.replace('.', ","),
        _ => text.to_string(),
    }
}

/// `s` with its first letter in capitals ("down-loops" → "Down-loops").
pub fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::keys;

    #[test]
    fn french_typography() {
        for m in Ctl::ALL {
            let fr = m.text_in(Lang::Fr);
            let faults = super::super::params::french_typography_faults(fr);
            assert!(faults.is_empty(), "{m:?}: {faults:?}");
            assert!(!m.text_in(Lang::En).contains('\u{a0}'), "{m:?}");
        }
    }

    #[test]
    fn allowed_values_in_both_languages() {
        let dt = keys::spec("sim.dt_s").unwrap();
        assert_eq!(allowed_in(Lang::En, &dt.kind), dt.kind.describe());
        assert_eq!(allowed_in(Lang::Fr, &dt.kind), "[0,00001\u{a0}; 0,01]");
        for s in keys::specs() {
            let fr = allowed_in(Lang::Fr, &s.kind);
            assert!(!fr.contains('.'), "{}: {fr}", s.key);
        }
        assert_eq!(capitalised("boucles montantes"), "Boucles montantes");
        assert_eq!(capitalised(""), "");
    }
}
