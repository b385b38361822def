//! The ship panel: what the kite saves the ship it tows, in the two ways its crew can use it
//! (docs/MODEL.md, "The ship at sea"). Saving fuel, the ship holds its speed V and the live
//! run's pull F gives the core's [`savings`]: R(V), F·V/η_T, the fuel and the engine's
//! share, now and over whole loops. Going faster, the engine holds its power and the
//! core's root-find runs as a background job ([`SpeedJob`]). Its controls are one table
//! ([`ship_controls`]) that egui draws and the text layer lists; its readouts are one table
//! ([`ship_rows`]) read by both.

use super::readouts::Readout;
use super::speed_job::SpeedJob;
use super::{TowingView, KEY};
use crate::app::control::{nice_step, Control, Does, Kind, Shown};
use crate::app::engine::job::JobState;
use crate::app::engine::live::LiveRun;
use crate::app::i18n::controls::capitalised;
use crate::app::i18n::ship::Sh;
use crate::app::i18n::{kn, num};
use crate::app::tab::Action;
use crate::app::widgets::sliders::{Held, Look};
use crate::app::widgets::theme;
use crate::sim::params::ResistanceModel;
use crate::sim::ship::{resistance_n, savings, Preset, KNOT_M_S};
use crate::sim::Params;
use egui::{RichText, Ui};
use serde::Serialize;
use serde_json::Value;

/// How the crew uses the kite.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShipMode {
    /// The ship holds its speed; the kite saves engine power and fuel.
    #[default]
    Fuel,
    /// The engine holds its power; the kite adds speed.
    Speed,
}

impl ShipMode {
    /// Its word in the status and the controls' ids.
    pub fn key(self) -> &'static str {
        match self {
            ShipMode::Fuel => "fuel",
            ShipMode::Speed => "speed",
        }
    }
}

/// The fuel mode's ship speed range, kn.
const SPEED_KN: (f64, f64) = (0.0, 25.0);

/// The engine power slider's range, kW: a fifth to twice the nearest preset's engine.
fn power_range_kw(p: &Params) -> (f64, f64) {
    let base = Preset::nearest(p).params().ship.engine_power_w / 1e3;
    let step = nice_step(0.2 * base, 2.0 * base);
    let r = |x: f64| (x / step).round() * step;
    (r(0.2 * base), r(2.0 * base))
}

/// A range input of a key shown in another unit (`shown`), labelled with that unit.
fn key_range(
    id: &str,
    (label, unit): (&str, &str),
    help: &str,
    (min, max): (f64, f64),
    value: f64,
    does: (&'static str, Shown),
) -> Control {
    Control {
        id: id.into(),
        label: format!("{} ({unit})", capitalised(label)),
        help: help.into(),
        kind: Kind::Range {
            min,
            max,
            step: nice_step(min, max),
            value,
            text: format!("{} {unit}", num(value, 1)),
        },
        does: Does::Set(does.0, does.1),
    }
}

/// The panel's controls: the mode, the speed or the power, and speed mode's search.
pub fn ship_controls(view: &TowingView, p: &Params) -> Vec<Control> {
    let mode = |m: ShipMode, name: Sh, tip: Sh| {
        let a = Action::Press {
            tab: KEY,
            id: "ship-mode",
            arg: Value::from(m.key()),
        };
        Control::toggle(
            format!("{KEY}-ship-{}", m.key()),
            name.t().into(),
            tip.t().into(),
            view.ship_mode == m,
            a,
        )
    };
    let mut out = vec![
        mode(ShipMode::Fuel, Sh::ModeFuel, Sh::ModeFuelTip),
        mode(ShipMode::Speed, Sh::ModeSpeed, Sh::ModeSpeedTip),
    ];
    match view.ship_mode {
        ShipMode::Fuel => out.push(key_range(
            "towing-ship-speed-kn",
            (Sh::ShipSpeed.t(), "kn"),
            Sh::ShipSpeedTip.t(),
            SPEED_KN,
            p.ship.speed_m_s / KNOT_M_S,
            ("ship.speed_m_s", Shown::Knots),
        )),
        ShipMode::Speed => {
            let running = view
                .speed
                .as_ref()
                .is_some_and(|j| j.phase() == JobState::Running);
            let found = found(view, p).map(|x| x.1);
            out.extend([
                key_range(
                    "towing-ship-power-kw",
                    (Sh::EnginePower.t(), "kW"),
                    Sh::EnginePowerTip.t(),
                    power_range_kw(p),
                    p.ship.engine_power_w / 1e3,
                    ("ship.engine_power_w", Shown::Kilo),
                ),
                Control::button(
                    format!("{KEY}-ship-find"),
                    Sh::Find.t().into(),
                    Sh::FindTip.t().into(),
                    Action::press(KEY, "ship-find"),
                )
                .disabled_if(running),
                Control::button(
                    format!("{KEY}-ship-find-cancel"),
                    Sh::FindCancel.t().into(),
                    String::new(),
                    Action::press(KEY, "ship-find-cancel"),
                )
                .disabled_if(!running),
                Control::button(
                    format!("{KEY}-ship-fly-found"),
                    Sh::FlyFound.t().into(),
                    Sh::FlyFoundTip.t().into(),
                    Action::SetMany(
                        vec![("ship.speed_m_s", Value::from(found.unwrap_or(0.0)))],
                        Sh::WhyFound.t().into(),
                    ),
                )
                .disabled_if(found.is_none()),
            ]);
        }
    }
    out
}

/// Speed mode's answer for `p` as it flies now: (speed without, speed with the kite, m/s;
/// the answer's pull and resistance, N).
fn found(view: &TowingView, p: &Params) -> Option<(f64, f64, f64, f64)> {
    let job = view.speed.as_ref().filter(|j| j.fits(p))?;
    let r = job.report()?;
    Some((
        r.speed_without_kite_m_s,
        r.speed_with_kite_m_s,
        r.answer.forward_mean_n,
        r.answer.resistance_n,
    ))
}

/// The resistance model's words.
fn model_words(p: &Params) -> &'static str {
    match p.ship.resistance {
        ResistanceModel::Quadratic => Sh::Quadratic.t(),
        ResistanceModel::HoltropMennen => Sh::Holtrop.t(),
    }
}

fn kw(w: f64) -> String {
    format!("{} kW", num(w / 1e3, 1))
}

/// The panel's readouts: (row, now, mean). Saving fuel: the pull and what it saves, now
/// and over whole loops; going faster: the two speeds and the answer's run.
pub(super) fn ship_rows(view: &TowingView, run: &LiveRun) -> Vec<(Readout, String)> {
    let p = run.params();
    let s = &p.ship;
    let dash = || Sh::Waiting.t().to_string();
    let row = |id, name: Sh, tip: String, now: String, mean: String| {
        let r = Readout {
            id,
            name: capitalised(name.t()),
            tip,
            value: now,
        };
        (r, mean)
    };
    if view.ship_mode == ShipMode::Speed {
        let v0 = crate::sim::ship::modes::speed_without_kite(p);
        let f = found(view, p);
        let kts = |v: f64| format!("{} kn", num(v / KNOT_M_S, 2));
        let gain = f.map_or_else(dash, |(a, b, _, _)| {
            format!(
                "+{} kn ({} %)",
                num((b - a) / KNOT_M_S, 2),
                num(100.0 * (b / a - 1.0), 1)
            )
        });
        return vec![
            row(
                "ship-speed-alone",
                Sh::SpeedAlone,
                Sh::SpeedAloneTip.t().into(),
                kts(v0),
                String::new(),
            ),
            row(
                "ship-speed-kite",
                Sh::SpeedKite,
                Sh::SpeedKiteTip.t().into(),
                f.map_or_else(dash, |x| kts(x.1)),
                String::new(),
            ),
            row(
                "ship-gain",
                Sh::Gain,
                Sh::SpeedKiteTip.t().into(),
                gain,
                String::new(),
            ),
            row(
                "ship-pull",
                Sh::PullMean,
                Sh::PullTip.t().into(),
                f.map_or_else(dash, |x| kn(x.2)),
                String::new(),
            ),
            row(
                "ship-resistance",
                Sh::Resistance,
                Sh::ResistanceTip.fill(&[("model", &model_words(p))]),
                f.map_or_else(dash, |x| kn(x.3)),
                String::new(),
            ),
        ];
    }
    // Nothing "now" for a run that could not start; after a crash the last that flew.
    let now_f = run.flown().map(|o| o.forward_n);
    let now = now_f.map(|f| savings(s, f));
    let n = |g: &dyn Fn(&crate::sim::ship::Savings) -> String| now.as_ref().map_or_else(dash, g);
    let mean_f = run.run(0).avg.towing.as_ref().map(|t| t.forward.mean_n);
    let mean = mean_f.map(|f| savings(s, f));
    let m = |g: &dyn Fn(&crate::sim::ship::Savings) -> String| mean.as_ref().map_or_else(dash, g);
    let eta = num(s.transmission_efficiency, 2);
    let fuel =
        |x: &crate::sim::ship::Savings| format!("{} kg", num(x.fuel_saved_kg_per_h * 24.0, 0));
    let share = |x: &crate::sim::ship::Savings| format!("{} %", num(100.0 * x.engine_share, 1));
    vec![
        row(
            "ship-pull",
            Sh::Pull,
            Sh::PullTip.t().into(),
            now_f.map_or_else(dash, kn),
            mean_f.map_or_else(dash, kn),
        ),
        row(
            "ship-resistance",
            Sh::Resistance,
            Sh::ResistanceTip.fill(&[("model", &model_words(p))]),
            n(&|x| kn(x.resistance_n)),
            n(&|x| kn(x.resistance_n)),
        ),
        row(
            "ship-power-saved",
            Sh::PowerSaved,
            Sh::PowerSavedTip.fill(&[("eta", &eta)]),
            n(&|x| kw(x.power_saved_w)),
            m(&|x| kw(x.power_saved_w)),
        ),
        row(
            "ship-fuel-saved",
            Sh::FuelSaved,
            Sh::FuelSavedTip.fill(&[("sfoc", &num(s.sfoc_g_per_kwh, 0))]),
            n(&fuel),
            m(&fuel),
        ),
        row(
            "ship-share",
            Sh::Share,
            Sh::ShareTip.fill(&[("need", &n(&|x| kw(x.engine_power_needed_w)))]),
            n(&share),
            m(&share),
        ),
    ]
}

/// The panel's readouts for the text layer: each row's name with "now · mean".
pub(super) fn ship_readouts(
    view: &TowingView,
    run: &LiveRun,
) -> Vec<(&'static str, String, String)> {
    ship_rows(view, run)
        .into_iter()
        .map(|(r, mean)| {
            let v = if mean.is_empty() {
                r.value
            } else {
                format!("{} · {}", r.value, mean)
            };
            (r.id, r.name, v)
        })
        .collect()
}

/// A range control drawn as egui's slider (its drag held until let go, as the panel's
/// sliders are), queuing the control's own action.
fn range_ui(
    ui: &mut Ui,
    held: &mut Held,
    id: &'static str,
    c: &Control,
    p: &Params,
    actions: &mut Vec<Action>,
) {
    let Kind::Range {
        min, max, value, ..
    } = c.kind
    else {
        return;
    };
    let look = Look {
        id,
        label: &c.label,
        range: (min, max),
        unit: "",
        idea: &c.help,
        tech: "",
    };
    if let Some(v) = held.slider(ui, &look, value) {
        let v = (v * 10.0).round() / 10.0;
        actions.extend(c.action(Some(v), p));
    }
}

impl TowingView {
    /// The ship panel: the mode, the speed or power, the search and the readouts.
    pub(super) fn ship_ui(
        &mut self,
        ui: &mut Ui,
        run: &LiveRun,
        p: &Params,
        actions: &mut Vec<Action>,
    ) {
        ui.strong(Sh::Title.t());
        let controls = ship_controls(self, p);
        ui.horizontal_wrapped(|ui| {
            ui.label(Sh::ModeLabel.t());
            for c in controls.iter().take(2) {
                c.show(ui, actions);
            }
        });
        for c in controls[2..]
            .iter()
            .filter(|c| matches!(c.kind, Kind::Range { .. }))
        {
            let id = if c.id.ends_with("kn") {
                "ship speed kn"
            } else {
                "ship power kw"
            };
            range_ui(ui, &mut self.held, id, c, p, actions);
        }
        if self.ship_mode == ShipMode::Speed {
            ui.horizontal_wrapped(|ui| {
                for c in controls
                    .iter()
                    .filter(|c| matches!(c.kind, Kind::Button { .. }))
                    .skip(2)
                {
                    if !(c.id.ends_with("cancel") && c.disabled()) {
                        c.show(ui, actions);
                    }
                }
            });
            self.search_line(ui, p);
        }
        egui::Grid::new("towing_ship")
            .num_columns(3)
            .spacing([12.0, 3.0])
            .show(ui, |ui| {
                if self.ship_mode == ShipMode::Fuel {
                    ui.label("");
                    ui.label(RichText::new(Sh::NowCol.t()).small().weak());
                    ui.label(RichText::new(Sh::MeanCol.t()).small().weak());
                    ui.end_row();
                }
                for (r, mean) in ship_rows(self, run) {
                    ui.label(&r.name).on_hover_text(&r.tip);
                    ui.label(RichText::new(&r.value).strong())
                        .on_hover_text(&r.tip);
                    ui.label(RichText::new(&mean).strong())
                        .on_hover_text(&r.tip);
                    ui.end_row();
                }
            });
        if self.ship_mode == ShipMode::Fuel && p.ship.speed_m_s == 0.0 {
            ui.label(RichText::new(Sh::AtRest.t()).small());
        }
    }

    /// Speed mode's search: its progress, its answer or why it has none.
    fn search_line(&self, ui: &mut Ui, p: &Params) {
        let Some(job) = &self.speed else {
            return;
        };
        let s = num(job.elapsed_s(), 1);
        match (job.phase(), &job.error) {
            (JobState::Running, _) => {
                let v = job
                    .current_speed()
                    .map_or(String::new(), |v| num(v / KNOT_M_S, 2));
                ui.add(egui::ProgressBar::new(job.progress() as f32).desired_width(200.0));
                ui.label(Sh::Searching.fill(&[("n", &(job.runs() + 1)), ("v", &v)]));
            }
            (_, Some(why)) => {
                ui.colored_label(
                    theme::ink(theme::CAUTION),
                    Sh::NotFound.fill(&[("why", why)]),
                );
            }
            (JobState::Done, None) => {
                ui.label(RichText::new(Sh::Found.fill(&[("n", &job.runs()), ("s", &s)])).small());
            }
            (JobState::Cancelled, None) => {}
        }
        if !job.fits(p) {
            ui.colored_label(theme::ink(theme::CAUTION), Sh::StaleSearch.t());
        }
    }

    /// Answer the panel's presses (None: not the panel's).
    pub(super) fn ship_press(&mut self, id: &str, arg: &Value, p: &Params) -> Option<()> {
        match id {
            "ship-mode" => {
                self.ship_mode = match arg.as_str()? {
                    "speed" => ShipMode::Speed,
                    _ => ShipMode::Fuel,
                };
            }
            "ship-find" => self.speed = Some(SpeedJob::new(p)),
            "ship-find-cancel" => {
                if let Some(j) = &mut self.speed {
                    j.cancel();
                }
            }
            _ => return None,
        }
        Some(())
    }
}

/// The ship panel in the status (`towing.ship`).
#[derive(Serialize)]
pub struct ShipStatus {
    /// The preset the parameters are nearest to.
    pub preset: &'static str,
    /// "fuel" or "speed".
    pub mode: &'static str,
    /// Fuel mode: the live mean forward pull; speed mode: the answer's, N.
    pub forward_mean_n: Option<f64>,
    /// Hull resistance at the ship's speed (speed mode: at the answer), N.
    pub resistance_n: Option<f64>,
    /// Engine power and fuel saved over whole loops (fuel mode), W and kg/day.
    pub power_saved_w: Option<f64>,
    pub fuel_saved_kg_per_day: Option<f64>,
    pub engine_share: Option<f64>,
    /// The ship's speed (speed mode: without the kite), kn.
    pub speed_kn: f64,
    /// Speed mode's answer, kn (null before it, and in fuel mode).
    pub speed_with_kite_kn: Option<f64>,
    /// Speed mode's search: "idle", "running", "done" or "cancelled", its runs, its time
    /// and why it has no answer.
    pub search: &'static str,
    pub search_runs: usize,
    pub search_elapsed_s: f64,
    pub search_error: Option<String>,
}

impl TowingView {
    pub(super) fn ship_status(&self, run: &LiveRun) -> ShipStatus {
        let p = run.params();
        let job = self.speed.as_ref();
        let (search, search_runs, search_elapsed_s) = job.map_or(("idle", 0, 0.0), |j| {
            (j.phase().key(), j.runs(), j.elapsed_s())
        });
        let mut st = ShipStatus {
            preset: Preset::nearest(p).as_str(),
            mode: self.ship_mode.key(),
            forward_mean_n: None,
            resistance_n: None,
            power_saved_w: None,
            fuel_saved_kg_per_day: None,
            engine_share: None,
            speed_kn: p.ship.speed_m_s / KNOT_M_S,
            speed_with_kite_kn: None,
            search,
            search_runs,
            search_elapsed_s,
            search_error: job.and_then(|j| j.error.clone()),
        };
        match self.ship_mode {
            ShipMode::Fuel => {
                let f = run.run(0).avg.towing.as_ref().map(|t| t.forward.mean_n);
                let x = f.map(|f| savings(&p.ship, f));
                st.forward_mean_n = f;
                st.resistance_n = Some(resistance_n(&p.ship, p.ship.speed_m_s));
                st.power_saved_w = x.map(|x| x.power_saved_w);
                st.fuel_saved_kg_per_day = x.map(|x| x.fuel_saved_kg_per_h * 24.0);
                st.engine_share = x.map(|x| x.engine_share);
            }
            ShipMode::Speed => {
                st.speed_kn = crate::sim::ship::modes::speed_without_kite(p) / KNOT_M_S;
                if let Some((_, v, f, r)) = found(self, p) {
                    st.speed_with_kite_kn = Some(v / KNOT_M_S);
                    st.forward_mean_n = Some(f);
                    st.resistance_n = Some(r);
                }
            }
        }
        st
    }
}
