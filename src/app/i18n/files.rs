//! Messages of files in and out (copy link, export, import, downloads, the clipboard) and of
//! the frame's loop (the crash notice, why a run restarted, a lost simulation worker, an
//! internal error). File names and file contents are data and stay as they are.

crate::catalogue! {
    /// Messages of files in and out and of the frame's loop.
    pub enum Files {
        CopyLink => "Copy link", "Copier le lien";
        CopyLinkTip => "Copy a link that reproduces this run (every non-default parameter is in the URL)",
            "Copier un lien qui reproduit ce vol (chaque paramètre modifié figure dans l'adresse)";
        Export => "Export", "Exporter";
        ExportConfig => "Config (JSON, for kiteloop run --config)", "Configuration (JSON, pour kiteloop run --config)";
        ExportWindow => "Time series, last {s} s (CSV)", "Séries temporelles, dernières {s} s (CSV)";
        ExportPhase => "Phase-averaged curves (CSV)", "Courbes moyennées sur la phase (CSV)";
        ExportPng => "View (PNG)", "Vue (PNG)";
        PngFailed => "The view could not be written as PNG: {why}", "La vue n'a pas pu être écrite en PNG\u{a0}: {why}";
        Import => "Import...", "Importer...";
        ImportTip => "Paste a JSON config (the CLI's format)",
            "Coller une configuration JSON (le format de la ligne de commande)";
        ImportTitle => "Import a JSON config", "Importer une configuration JSON";
        ImportHelp => "Paste a config in the CLI's format (nested groups or dotted keys), or choose a .json file; missing keys keep their defaults.",
            "Collez une configuration au format de la ligne de commande (groupes imbriqués ou clés à points), ou choisissez un fichier .json ; les clés absentes gardent leur valeur par défaut.";
        ChooseFile => "Choose file…", "Choisir un fichier…";
        ChooseFileTip => "Load a JSON config from this computer (at most {mb} MB); check it here, then Apply",
            "Charger une configuration JSON depuis cet ordinateur ({mb} Mo au plus) ; vérifiez-la ici, puis Appliquer";
        Apply => "Apply", "Appliquer";
        Cancel => "Cancel", "Annuler";
        Imported => "imported config", "configuration importée";
        TooBig => "the config is {size} MB; a config is at most {max} MB",
            "la configuration fait {size} Mo ; une configuration fait au plus {max} Mo";
        FileTooBig => "{name} is {size} MB; a config is at most {max} MB",
            "{name} fait {size} Mo ; une configuration fait au plus {max} Mo";
        CouldNotRead => "could not read {name}", "impossible de lire {name}";
        NoChooser => "could not open the file chooser", "impossible d'ouvrir le sélecteur de fichiers";
        NoChooserWhy => "could not open the file chooser: {error}", "impossible d'ouvrir le sélecteur de fichiers : {error}";
        PageNotReady => "the page is not ready", "la page n'est pas prête";

        NoClipboard => "Could not copy: the page is not ready.", "Copie impossible : la page n'est pas prête.";
        Copied => "Link copied to the clipboard.", "Lien copié dans le presse-papiers.";
        DownloadFailed => "Could not download {name}: {error}", "Impossible de télécharger {name} : {error}";
        NoDownloadLink => "the browser did not create the download link", "le navigateur n'a pas créé le lien de téléchargement";
        Downloading => "Downloading {name}.", "Téléchargement de {name}.";
        Panic => "kiteloop stopped because of an internal error (a bug):\n\n{message}\n\nReload the page to start again; the browser console has the details.",
            "kiteloop s'est arrêté à cause d'une erreur interne (un bogue) :\n\n{message}\n\nRechargez la page pour recommencer ; la console du navigateur donne les détails.";

        Crashed => "The kite crashed at {t} s: {reason}", "Le cerf-volant s'est écrasé à {t} s : {reason}";
        WorkerStopped => "The simulation worker stopped; the run went on from {t} s on a new one.",
            "Le calcul en arrière-plan s'est arrêté ; le vol reprend à {t} s sur un nouveau.";
        WorkerCrashed => "The simulation worker failed; the run went on from {t} s on the page.",
            "Le calcul en arrière-plan a échoué ; le vol reprend à {t} s sur la page.";
        WorkerFailed => "the simulation worker failed: {error}", "le calcul en arrière-plan a échoué : {error}";
        LinkChanged => "the link in the address bar changed", "le lien dans la barre d'adresse a changé";
    }
}
