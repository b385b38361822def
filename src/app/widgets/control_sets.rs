//! The controls of the panel and the bar as data ([`Control`]), one function per set: the
//! time controls, the speeds, the loop directions, the models, the paper's cases, the gusts'
//! pattern number and every other parameter. The egui panel (`controls.rs`) and the page's
//! text layer draw the same values, so the two offer the same controls by construction.

use crate::app::control::{Control, Does, Kind as ControlKind};
use crate::app::engine::live::Speed;
use crate::app::i18n::common::Common;
use crate::app::i18n::controls::{capitalised, Ctl};
use crate::app::i18n::num;
use crate::app::i18n::params::param_text;
use crate::app::tab::{Action, Shared, MAX_BUDGET_MS, STEP_S};
use crate::app::widgets::sliders::{main_keys, technical, Shown};
use crate::sim::keys::{self, Kind};
use crate::sim::study;
use crate::sim::{Direction, Model, Params};
use serde_json::Value;

/// A key the panel offers among its main controls (the "every parameter" list leaves it out).
pub(crate) fn is_main(key: &str) -> bool {
    key == "model" || key == "path.direction" || key == "wind.seed" || main_keys().any(|k| k == key)
}

/// A speed's factor as the page writes it ("0.25", "0,25" in French; "10").
fn factor_text(f: f64) -> String {
    let decimals = if f >= 1.0 {
        0
    } else if f >= 0.5 {
        1
    } else {
        2
    };
    num(f, decimals)
}

/// A speed's button label in the page's language: "×0.25" ("×0,25"), "×10", "max".
pub fn speed_label(sp: Speed) -> String {
    match sp.factor() {
        Some(f) => format!("×{}", factor_text(f)),
        None => sp.label().to_string(),
    }
}

/// The Step button's tooltip: how much simulated time one press advances, and in how many
/// integration steps of `dt_s`.
pub fn step_tip(dt_s: f64) -> String {
    Ctl::StepTip.fill(&[
        ("s", &num(STEP_S, 1)),
        ("n", &(STEP_S / dt_s).round()),
        ("dt", &{
            let ms = dt_s * 1e3;
            num(ms, if (ms - ms.round()).abs() < 1e-9 { 0 } else { 2 })
        }),
    ])
}

/// A speed's tooltip: its factor and its key.
fn speed_tip(sp: Speed) -> String {
    let key = sp.digit();
    match sp.factor() {
        Some(f) if f < 1.0 => Ctl::SlowTip.fill(&[("f", &factor_text(f)), ("n", &key)]),
        Some(f) => Ctl::SpeedTip.fill(&[("f", &factor_text(f)), ("n", &key)]),
        None => Ctl::SpeedMaxTip.fill(&[("ms", &num(MAX_BUDGET_MS, 0)), ("n", &key)]),
    }
}

/// Play or Pause (off after a crash, which Restart or "Back to the last settings that
/// flew" ends).
pub fn play_control(shared: &Shared) -> Control {
    let (label, tip) = if shared.running {
        (Ctl::Pause, Ctl::PauseTip)
    } else {
        (Ctl::Play, Ctl::PlayTip)
    };
    Control::button(
        "play",
        label.t().into(),
        tip.t().into(),
        Action::TogglePause,
    )
    .disabled_because(shared.run.crashed().is_some(), Ctl::CrashedFirst.t())
}

/// One step of [`STEP_S`] while paused.
pub fn step_control(shared: &Shared) -> Control {
    let off = shared.running || shared.run.crashed().is_some();
    let tip = step_tip(shared.run.params().sim.dt_s);
    Control::button("step", Ctl::Step.t().into(), tip, Action::Step).disabled_if(off)
}

/// Restart the flight from t = 0.
pub fn restart_control() -> Control {
    Control::button(
        "restart",
        Ctl::Restart.t().into(),
        Ctl::RestartTip.t().into(),
        Action::Restart,
    )
}

/// "Gust now": the IEC extreme operating gust fired in the live run at its time now (off
/// with no gust speed, or after a crash, its help then saying why).
pub fn gust_now_control(p: &Params, crashed: bool) -> Control {
    let v = crate::app::i18n::num(p.wind.gust_speed_m_s, 1);
    Control::button(
        "gust-now",
        Ctl::GustNow.t().into(),
        Ctl::GustNowTip.fill(&[("v", &v)]),
        Action::GustNow,
    )
    .disabled_because(crashed || p.wind.gust_speed_m_s == 0.0, Ctl::GustNowOff.t())
}

/// Reset All: every parameter, the speed and the tabs back to how the page opens.
pub fn reset_all_control() -> Control {
    Control::button(
        "reset-all",
        Ctl::ResetAll.t().into(),
        Ctl::ResetAllTip.t().into(),
        Action::ResetAll,
    )
}

/// The speeds, the current one pressed.
pub fn speed_controls(shared: &Shared) -> Vec<Control> {
    Speed::ALL
        .into_iter()
        .map(|sp| {
            Control::toggle(
                format!("speed-{}", sp.key()),
                speed_label(sp),
                speed_tip(sp),
                shared.speed == sp,
                Action::Speed(sp),
            )
        })
        .collect()
}

/// The loop directions, the current one pressed.
pub fn direction_controls(p: &Params) -> Vec<Control> {
    let idea = param_text("path.direction").map_or("", |w| w.idea);
    [
        (Direction::Down, Common::DirDown),
        (Direction::Up, Common::DirUp),
    ]
    .map(|(d, name)| {
        Control::toggle(
            format!("dir-{}", d.as_str()),
            capitalised(name.t()),
            idea.into(),
            p.path.direction == d,
            Action::Set("path.direction", Value::from(d.as_str())),
        )
    })
    .into()
}

/// The kite models, the current one pressed.
pub fn model_controls(p: &Params) -> Vec<Control> {
    let idea = param_text("model").map_or(String::new(), |w| {
        format!("{} {}", w.idea, Ctl::Alongside.t())
    });
    [
        (
            Model::Seed,
            Ctl::WithPenalty.fill(&[("model", &Common::ModelSeed)]),
        ),
        (
            Model::HouskaDiehl,
            Ctl::WithoutPenalty.fill(&[("model", &Common::ModelHd)]),
        ),
    ]
    .map(|(m, label)| {
        Control::toggle(
            format!("model-{}", m.as_str()),
            capitalised(&label),
            idea.clone(),
            p.model == m,
            Action::Set("model", Value::from(m.as_str())),
        )
    })
    .into()
}

/// The paper's four cases as presets (keeping the model), in the grid's order.
pub fn case_controls(p: &Params) -> Vec<Control> {
    preset_choices(p)
        .into_iter()
        .enumerate()
        .map(|(i, (name, a))| {
            Control::button(format!("case-{i}"), name, Ctl::PresetTip.t().into(), a)
        })
        .collect()
}

/// The presets' names and what each does, in the grid's order (two per row): the egui
/// grid and the page's HTML controls offer the same ones.
pub fn preset_choices(p: &Params) -> Vec<(String, Action)> {
    let mut out = Vec::new();
    for (_, off) in study::FIGURE_POSITIONS {
        for d in study::DIRECTIONS {
            let place = if off { Ctl::OffCentre } else { Ctl::Centred };
            let way = if d == Direction::Up {
                Ctl::Up
            } else {
                Ctl::Down
            };
            let name = format!("{place} · {way}");
            let q = study::paper_case(&Params::default(), off, d, p.model);
            let why = Ctl::PresetWhy.fill(&[("name", &name)]);
            out.push((name, Action::Replace(Box::new(q), why)));
        }
    }
    out
}

/// The gusts' pattern number (`wind.seed`) as a whole-number field, beside the gustiness
/// slider: one number a teacher's link gives a whole class for the same gusty wind.
pub fn seed_control(p: &Params) -> Control {
    let key = "wind.seed";
    let words = param_text(key).expect("a key with words");
    Control {
        id: format!("field-{key}"),
        label: capitalised(words.name),
        help: words.idea.into(),
        kind: ControlKind::Number {
            min: 0.0,
            max: f64::from(u32::MAX),
            value: f64::from(p.wind.seed),
        },
        does: Does::SetInt(key),
    }
}

/// Every parameter outside the main controls as a control of the page's text layer, from
/// the same [`keys::specs`] as the "every parameter" grid: a number field for a real or
/// whole number (its bounds the key's allowed range), a toggle for a switch, one per option
/// for a choice.
pub fn key_controls(p: &Params) -> Vec<Control> {
    let mut out = Vec::new();
    for spec in keys::specs().iter().filter(|s| !is_main(s.key)) {
        let Some(cur) = keys::get(p, spec.key) else {
            continue;
        };
        let label = if spec.unit.is_empty() {
            spec.key.to_string()
        } else {
            format!("{} ({})", spec.key, crate::app::i18n::unit_name(spec.unit))
        };
        let help = param_text(spec.key).map_or_else(|| technical(spec), |w| w.idea.to_string());
        let number = |min: f64, max: f64, does| Control {
            id: format!("key-{}", spec.key),
            label: label.clone(),
            help: help.clone(),
            kind: ControlKind::Number {
                min,
                max,
                value: cur.as_f64().unwrap_or(0.0),
            },
            does,
        };
        match spec.kind {
            Kind::Real { lo, hi, .. } => out.push(number(lo, hi, Does::Set(spec.key, Shown::Same))),
            Kind::Int { lo, hi } => {
                out.push(number(f64::from(lo), f64::from(hi), Does::SetInt(spec.key)))
            }
            Kind::Bool => {
                let on = cur.as_bool().unwrap_or(false);
                out.push(Control::toggle(
                    format!("key-{}", spec.key),
                    label,
                    help,
                    on,
                    Action::Set(spec.key, Value::from(!on)),
                ));
            }
            Kind::Choice(options) => out.extend(options.iter().map(|o| {
                Control::toggle(
                    format!("key-{}-{o}", spec.key),
                    format!("{label}: {o}"),
                    help.clone(),
                    cur.as_str() == Some(o),
                    Action::Set(spec.key, Value::from(*o)),
                )
            })),
        }
    }
    out
}
