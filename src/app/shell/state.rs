//! What every tab shares and the shell keeps: the user's parameters, the warnings and
//! messages, the language, the theme and projector mode, and the settings that last flew.

use super::pipeline::Pipeline;
use super::platform;
use crate::app::engine::meter::Meter;
use crate::app::formats::classroom::Classroom;
use crate::app::i18n;
use crate::app::i18n::classroom::Cr;
use crate::app::i18n::controls::Ctl;
use crate::app::tab::{Shared, PROJECTOR_ZOOM, TEXT_SIZES};
use crate::app::widgets::crash_help::LastGood;
use crate::app::widgets::spot::Spot;
use crate::app::widgets::theme;
use crate::sim::challenge::Attempt;
use crate::sim::{keys, Params};
use std::time::Duration;
use web_time::Instant;

/// What the tabs share and the shell keeps (not egui's `Context`: the app's own state).
pub struct AppState {
    /// The user's parameters (what the permalink holds).
    pub params: Params,
    /// Warnings about the permalink or an import (each names the bad key).
    pub warnings: Vec<String>,
    /// The restart or crash notice shown over the view, until its instant.
    pub notice: Option<(String, Instant)>,
    /// Why the run last restarted, in a few words ("size of the figure changed"), for the
    /// live region's short sentence.
    pub restart_why: Option<String>,
    /// The status bar's short-lived message, until its instant.
    pub message: Option<(String, Instant)>,
    /// Dark theme (else light).
    pub dark: bool,
    /// The theme was chosen (by the link's `?theme=`, or remembered from the switch): else
    /// it follows the system's light or dark setting, dark where the system says nothing.
    theme_chosen: bool,
    /// Large-text projector mode.
    pub projector: bool,
    /// No projector-mode choice is remembered yet: the first frame turns it on for a screen
    /// of [`PROJECTOR_AUTO_WIDTH`] or more.
    projector_auto: bool,
    /// The (dark, projector) style last given to egui.
    applied_style: Option<(bool, bool)>,
    /// The page's language.
    pub lang: i18n::Lang,
    /// The last parameters that flew at least one loop without crashing.
    pub last_good: LastGood,
    /// Smallest text style as drawn, px (text style size × pixels per point).
    pub text_px_min: f32,
    /// The class log (kept by the browser).
    pub log: super::class_log::ClassLog,
    /// The teacher's settings of the link (tabs, sound, locks, group, challenge).
    pub class: Classroom,
    /// The class's attempt at the link's challenge, and whether its answer shows.
    pub challenge: Option<Attempt>,
    pub challenge_answer: bool,
    /// Embedded in another page (`?embed=1`): no language, theme or text-size switches
    /// (the address sets them: `?lang=`, `?theme=`) and no update prompt.
    pub embed: bool,
}

impl AppState {
    /// The context of a new app: these parameters and warnings, the theme the link or the
    /// browser chose (else the system's, from the first frame), the link's teacher's settings.
    pub fn new(
        params: Params,
        mut warnings: Vec<String>,
        lang: i18n::Lang,
        class: Classroom,
    ) -> Self {
        let (log, unreadable) = super::class_log::ClassLog::load();
        warnings.extend(unreadable);
        let theme = platform::read_query("theme").or_else(|| platform::load_pref("theme"));
        Self {
            log,
            challenge: class.challenge.map(|c| Attempt::new(c, &params)),
            challenge_answer: false,
            class,
            params,
            warnings,
            notice: None,
            restart_why: None,
            message: None,
            dark: theme.as_deref() != Some("light"),
            theme_chosen: matches!(theme.as_deref(), Some("light" | "dark")),
            projector: platform::load_pref("projector").as_deref() == Some("on"),
            projector_auto: platform::load_pref("projector").is_none(),
            applied_style: None,
            lang,
            last_good: LastGood::default(),
            text_px_min: 0.0,
            embed: matches!(platform::read_query("embed").as_deref(), Some("1" | "true")),
        }
    }

    /// What every tab may read this frame.
    pub fn shared<'a>(
        &'a self,
        runs: &'a Pipeline,
        meter: &'a Meter,
        tab: &'static str,
        highlight: Option<Spot>,
        narrow: bool,
    ) -> Shared<'a> {
        Shared {
            params: &self.params,
            run: runs.live(),
            running: runs.running,
            speed: runs.speed,
            dark: self.dark,
            projector: self.projector,
            narrow,
            tab,
            warnings: &self.warnings,
            notice: self.notice.as_ref().map(|(m, _)| m.as_str()),
            message: self.message.as_ref().map(|(m, _)| m.as_str()),
            meter,
            highlight,
            lang: self.lang,
            last_good: self.last_good.best(&self.params),
            stopped_by: runs.stopped_by.as_ref(),
            log: &self.log.rows,
            log_window: self.log.window,
            class: &self.class,
            challenge: self.challenge.as_ref().map(|a| (a, self.challenge_answer)),
        }
    }

    /// Show the page in `lang` from now on, and remember it.
    pub fn set_lang(&mut self, lang: i18n::Lang) {
        self.lang = lang;
        i18n::set_lang(lang);
        platform::set_document_lang(lang.code());
        platform::save_pref("lang", lang.code());
    }

    /// The dark (true) or light theme from now on, remembered.
    pub fn set_dark(&mut self, dark: bool) {
        self.dark = dark;
        self.theme_chosen = true;
        platform::save_pref("theme", if dark { "dark" } else { "light" });
    }

    /// Large-text projector mode on or off from now on, remembered.
    pub fn set_projector(&mut self, on: bool) {
        self.projector = on;
        platform::save_pref("projector", if on { "on" } else { "off" });
    }

    /// A link's teacher's settings from now on (`params`: the start its challenge flies).
    pub fn set_class(&mut self, class: Classroom, params: &Params) {
        self.challenge = class.challenge.map(|c| Attempt::new(c, params));
        self.challenge_answer = false;
        self.class = class;
    }

    /// `p` as the user's change may make it: the settings the teacher's link locks keep
    /// their values (said in the status bar) when `user` changed them, not a link.
    pub fn guard(&mut self, p: Params, user: bool) -> Params {
        if !user {
            return p;
        }
        let (p, kept) = self.class.keep_locked(&self.params, p);
        if let Some(first) = kept.first() {
            let name = i18n::params::param_name(first);
            self.flash(match kept.len() {
                1 => Cr::Locked.fill(&[("name", &name)]),
                n => Cr::LockedMany.fill(&[("name", &name), ("n", &(n - 1))]),
            });
        }
        p
    }

    /// Show `msg` in the status bar for a few seconds.
    pub fn flash(&mut self, msg: String) {
        self.message = Some((msg, Instant::now() + Duration::from_secs(6)));
    }

    /// Show `msg` over the view for `secs`.
    pub fn notify(&mut self, msg: String, secs: u64) {
        self.notice = Some((msg, Instant::now() + Duration::from_secs(secs)));
    }

    /// Forget the notice and the message once their time is up.
    pub fn expire(&mut self, now: Instant) {
        if self.notice.as_ref().is_some_and(|(_, until)| now >= *until) {
            self.notice = None;
        }
        if self
            .message
            .as_ref()
            .is_some_and(|(_, until)| now >= *until)
        {
            self.message = None;
        }
    }

    /// Give egui the theme, projector zoom and text sizes when they changed, and note the
    /// smallest text as drawn.
    pub fn apply_style(&mut self, ctx: &egui::Context) {
        if !self.theme_chosen {
            if let Some(system) = ctx.system_theme() {
                self.dark = system == egui::Theme::Dark;
            }
        }
        theme::set_dark(self.dark);
        let width = ctx.content_rect().width();
        if self.projector_auto && width > 0.0 {
            // The default 12-point text is too small from the back of a room: a screen this
            // wide is a projector or a large monitor, where the large text still leaves the
            // desktop layout (1920 px at ×1.5 is 1280 points).
            self.projector_auto = false;
            if !self.projector && width >= PROJECTOR_AUTO_WIDTH {
                self.projector = true;
                self.flash(crate::app::i18n::controls::Ctl::LargeTextAuto.t().into());
            }
        }
        if self.applied_style != Some((self.dark, self.projector)) {
            ctx.set_theme(if self.dark {
                egui::Theme::Dark
            } else {
                egui::Theme::Light
            });
            ctx.all_styles_mut(|s| theme::focus_visuals(&mut s.visuals));
            ctx.set_zoom_factor(if self.projector { PROJECTOR_ZOOM } else { 1.0 });
            ctx.all_styles_mut(|style| {
                for (ts, size) in TEXT_SIZES.iter().cloned() {
                    if let Some(f) = style.text_styles.get_mut(&ts) {
                        f.size = size;
                    }
                }
            });
            self.applied_style = Some((self.dark, self.projector));
        }
        self.text_px_min = ctx
            .global_style()
            .text_styles
            .values()
            .map(|f| f.size)
            .fold(f32::MAX, f32::min)
            * ctx.pixels_per_point();
    }
}

/// The language to start in: `?lang=` in the address, else the one this browser chose
/// last, else the browser's own language, else English.
pub fn initial_lang() -> i18n::Lang {
    platform::read_query("lang")
        .or_else(|| platform::load_pref("lang"))
        .or_else(platform::browser_language)
        .and_then(|c| i18n::Lang::from_code(&c))
        .unwrap_or_default()
}

/// A screen at least this wide (CSS pixels) starts in large-text mode unless the user chose.
pub const PROJECTOR_AUTO_WIDTH: f32 = 1600.0;

/// `p` with `changes` set, validated together, or the first error (naming the key).
pub(crate) fn with_changes(
    p: &Params,
    changes: &[(&'static str, serde_json::Value)],
) -> Result<Params, String> {
    let mut p = p.clone();
    for (key, v) in changes {
        keys::set(&mut p, key, v.clone()).map_err(|e| e.to_string())?;
    }
    keys::validate(&p).map_err(|e| e.to_string())?;
    Ok(p)
}

/// Why setting `changes` restarts the run: the first changed parameter's plain name.
pub(crate) fn why_set(changes: &[(&'static str, serde_json::Value)]) -> String {
    let name = changes
        .first()
        .map_or("", |(k, _)| i18n::params::param_name(k));
    Ctl::KeyChanged.fill(&[("key", &name)])
}

/// Why a change of parameters from `old` to `new` restarts the run, in plain words: the
/// plain name of the first parameter that differs (and how many more), never a dotted key.
pub(crate) fn what_changed(old: &Params, new: &Params) -> String {
    let changed: Vec<&str> = keys::specs()
        .iter()
        .map(|s| s.key)
        .filter(|k| keys::get(old, k) != keys::get(new, k))
        .collect();
    let Some(first) = changed.first() else {
        return Ctl::WhyRestart.t().into();
    };
    let name = i18n::params::param_name(first);
    if changed.len() == 1 {
        Ctl::KeyChanged.fill(&[("key", &name)])
    } else {
        Ctl::KeysChanged.fill(&[("key", &name), ("n", &(changed.len() - 1))])
    }
}
