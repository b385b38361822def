//! The Explore tab's form: the keys a sweep varies (the common ones by their plain names,
//! every other real key under "Advanced"), their ranges, the directions and models, the run
//! length, and the two presets.

use super::ExploreView;
use crate::app::i18n::explore::Ex;
use crate::app::i18n::numbers::{field_text, parse_field};
use crate::app::i18n::params::param_name;
use crate::app::i18n::{common::Common, num};
use crate::app::tab::{Action, Shared};
use crate::app::widgets::controls::tooltip;
use crate::app::widgets::theme;
use crate::sim::keys::{self, Kind};
use crate::sim::sweep::{self, Axis, SweepSpec, QUICK_DISCARD_S, QUICK_DURATION_S};
use crate::sim::{Direction, Model, Params};
use egui::{RichText, Ui};

/// The keys offered first: (key, default range lo, hi, points). Their names are the
/// sliders' ([`param_name`]): one name per parameter in each language.
pub const COMMON_KEYS: [(&str, f64, f64, usize); 9] = [
    ("path.width_deg", 20.0, 60.0, 9),
    ("path.height_deg", 5.0, 25.0, 5),
    ("path.centre_colatitude_deg", 50.0, 75.0, 6),
    ("path.offset_azimuth_deg", 0.0, 30.0, 7),
    ("controller.kp", 1.0, 5.0, 5),
    ("controller.kd", 0.5, 1.7, 4),
    ("controller.tr_s", 0.2, 1.0, 5),
    ("wind.speed_ref_m_s", 5.0, 12.0, 8),
    ("wind.turbulence_intensity", 0.0, 0.2, 5),
];

/// The presets: name, what it does, and its axes (`KEY:LO:HI:N`); both directions, seed.
pub const PRESETS: [(Ex, Ex, [&str; 2]); 2] = [
    (
        Ex::PresetSize,
        Ex::PresetSizeTip,
        ["path.width_deg:20:60:9", "path.height_deg:5:25:5"],
    ),
    (
        Ex::PresetGains,
        Ex::PresetGainsTip,
        ["controller.kp:1:5:5", "controller.kd:0.5:1.7:4"],
    ),
];

/// A key's plain name in the page's language, the sliders' own ("figure width (side to
/// side)"; the dotted key itself for a key without words).
pub fn plain_name(key: &str) -> &str {
    param_name(key)
}

/// A number field in the page's language (a decimal comma in French, typed or shown).
fn field(x: &mut f64) -> egui::DragValue<'_> {
    egui::DragValue::new(x)
        .custom_formatter(field_text)
        .custom_parser(parse_field)
}

/// A key's plain name with its unit, for axis labels: "figure width (deg)".
pub fn axis_label(key: &str) -> String {
    match keys::spec(key).map_or("", |s| s.unit) {
        "" => plain_name(key).to_string(),
        u => format!("{} ({})", plain_name(key), crate::app::i18n::unit_name(u)),
    }
}

/// The default range of a key: the listed one, else its default value ±50 % within range.
pub(super) fn default_axis(key: &str) -> Axis {
    if let Some(c) = COMMON_KEYS.iter().find(|c| c.0 == key) {
        return Axis {
            key: key.into(),
            lo: c.1,
            hi: c.2,
            n: c.3,
        };
    }
    let d = keys::get(&Params::default(), key)
        .and_then(|v| v.as_f64())
        .unwrap_or(1.0);
    let (a, b) = (0.5 * d, 1.5 * d);
    let (mut lo, mut hi) = if d == 0.0 {
        (0.0, 1.0)
    } else {
        (a.min(b), a.max(b))
    };
    if let Some(Kind::Real { lo: a, hi: b, .. }) = keys::spec(key).map(|s| s.kind) {
        (lo, hi) = (lo.clamp(a, b), hi.clamp(a, b));
    }
    Axis {
        key: key.into(),
        lo,
        hi,
        n: 5,
    }
}

/// The sweep as edited in the form.
#[derive(Clone, Debug, PartialEq)]
pub struct Form {
    pub axes: [Axis; 2],
    /// Vary the second key too (a grid).
    pub two: bool,
    /// Down, up.
    pub directions: [bool; 2],
    /// Seed, Houska–Diehl.
    pub models: [bool; 2],
    pub duration_s: f64,
    pub discard_s: f64,
    /// Gust patterns to fly each point in (1: the base's own `wind.seed`; see `seeds`).
    pub seeds: u32,
}

impl Form {
    /// The form for `params`: the run length from them if the link set it, else the quick one
    /// (longer on a moving ship: [`sweep::quick_run`]).
    pub fn new(params: &Params) -> Self {
        let (duration_s, discard_s) = sweep::quick_run(params);
        let mut f = Self {
            axes: [
                default_axis("path.width_deg"),
                default_axis("path.height_deg"),
            ],
            two: false,
            directions: [true, true],
            models: [true, false],
            duration_s,
            discard_s,
            seeds: 1,
        };
        f.durations_from(params);
        f
    }

    /// While the form holds one of the two quick runs, the one that fits `p` (the ship may
    /// have started or stopped since): a run length someone typed stays as typed.
    pub fn follow_quick_run(&mut self, p: &Params) {
        let now = (self.duration_s, self.discard_s);
        let ship = (sweep::SLOW_LOOPS_DURATION_S, sweep::SLOW_LOOPS_DISCARD_S);
        if now == (QUICK_DURATION_S, QUICK_DISCARD_S) || now == ship {
            (self.duration_s, self.discard_s) = sweep::quick_run(p);
        }
    }

    pub fn durations_from(&mut self, p: &Params) {
        let d = Params::default().sim;
        if p.sim.duration_s != d.duration_s || p.sim.discard_s != d.discard_s {
            (self.duration_s, self.discard_s) = (p.sim.duration_s, p.sim.discard_s);
        }
    }

    /// Fill the form from a spec (a link, a preset).
    pub fn load(&mut self, spec: &SweepSpec) {
        self.two = spec.axes.len() > 1;
        for (slot, a) in self.axes.iter_mut().zip(&spec.axes) {
            *slot = a.clone();
        }
        self.directions = [Direction::Down, Direction::Up].map(|d| spec.directions.contains(&d));
        self.models = [Model::Seed, Model::HouskaDiehl].map(|m| spec.models.contains(&m));
    }

    /// The spec the form describes (check it with [`SweepSpec::check`]).
    pub fn spec(&self) -> SweepSpec {
        SweepSpec {
            axes: self.axes[..if self.two { 2 } else { 1 }].to_vec(),
            directions: [Direction::Down, Direction::Up]
                .into_iter()
                .zip(self.directions)
                .filter(|x| x.1)
                .map(|x| x.0)
                .collect(),
            models: [Model::Seed, Model::HouskaDiehl]
                .into_iter()
                .zip(self.models)
                .filter(|x| x.1)
                .map(|x| x.0)
                .collect(),
        }
    }

    /// `params` with the form's run length; the error names the key, value and range.
    pub fn base(&self, params: &Params) -> Result<Params, String> {
        let mut p = params.clone();
        keys::set(&mut p, "sim.duration_s", self.duration_s.into()).map_err(|e| e.to_string())?;
        keys::set(&mut p, "sim.discard_s", self.discard_s.into()).map_err(|e| e.to_string())?;
        keys::validate(&p).map_err(|e| e.to_string())?;
        Ok(p)
    }

    /// Why the form cannot run, if it cannot.
    pub fn problem(&self, params: &Params) -> Option<String> {
        // The core's messages name the CLI's flags (`--vary KEY: …`); here they are fields.
        let spec = self.spec().check().err().map(|e| e.0.replace("--", ""));
        let problem = spec.or_else(|| self.base(params).err())?;
        Some(Ex::CannotRun.fill(&[("error", &problem)]))
    }
}

/// One key's choice (the common keys, then every other real key under "Advanced"), range
/// and points.
fn axis_editor(ui: &mut Ui, id: &str, axis: &mut Axis) {
    let before = axis.key.clone();
    egui::ComboBox::from_id_salt(id)
        .selected_text(plain_name(&axis.key))
        .width(220.0)
        .show_ui(ui, |ui| {
            for (k, ..) in COMMON_KEYS {
                ui.selectable_value(&mut axis.key, k.to_string(), axis_label(k));
            }
            ui.separator();
            ui.label(RichText::new(Ex::Advanced.t()).strong());
            for s in keys::specs()
                .iter()
                .filter(|s| matches!(s.kind, Kind::Real { .. }))
                .filter(|s| !s.key.starts_with(keys::WINCH_PREFIX))
            {
                // The run length is the form's own.
                let own = s.key == "sim.duration_s" || s.key == "sim.discard_s";
                if COMMON_KEYS.iter().all(|c| c.0 != s.key) && !own {
                    ui.selectable_value(&mut axis.key, s.key.to_string(), s.key)
                        .on_hover_text(tooltip(s));
                }
            }
        })
        .response
        .on_hover_text(Ex::KeyTip.t());
    if axis.key != before {
        *axis = default_axis(&axis.key);
    }
    let unit = axis.unit();
    let speed = ((axis.hi - axis.lo).abs() / 100.0).max(1e-3);
    ui.horizontal(|ui| {
        ui.label(Ex::From.t());
        ui.add(
            field(&mut axis.lo)
                .speed(speed)
                .suffix(crate::app::i18n::unit_suffix(unit)),
        )
        .on_hover_text(Ex::FromTip.t());
        ui.label(Ex::To.t());
        ui.add(
            field(&mut axis.hi)
                .speed(speed)
                .suffix(crate::app::i18n::unit_suffix(unit)),
        )
        .on_hover_text(Ex::ToTip.t());
    });
    ui.horizontal(|ui| {
        ui.label(Ex::Points.t());
        ui.add(
            egui::DragValue::new(&mut axis.n)
                .range(sweep::MIN_AXIS_POINTS..=sweep::MAX_AXIS_POINTS),
        )
        .on_hover_text(Ex::PointsTip.fill(&[
            ("min", &sweep::MIN_AXIS_POINTS),
            ("max", &sweep::MAX_AXIS_POINTS),
        ]));
    });
}

impl ExploreView {
    /// The form: presets, keys, directions, models, run length, Run/Cancel.
    pub(super) fn form_ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        ui.heading(Ex::Sweep.t());
        ui.horizontal_wrapped(|ui| {
            ui.label(Ex::Presets.t());
            for (i, (name, tip, _)) in PRESETS.iter().enumerate() {
                if ui.button(name.t()).on_hover_text(tip.t()).clicked() {
                    actions.push(Action::Press {
                        tab: super::KEY,
                        id: "preset",
                        arg: i.into(),
                    });
                }
            }
        });
        ui.separator();
        let f = &mut self.form;
        f.follow_quick_run(shared.params);
        ui.strong(Ex::FirstKey.t());
        axis_editor(ui, "explore_key_1", &mut f.axes[0]);
        ui.checkbox(&mut f.two, Ex::SecondKey.t())
            .on_hover_text(Ex::SecondKeyTip.t());
        if f.two {
            axis_editor(ui, "explore_key_2", &mut f.axes[1]);
        }
        ui.separator();
        choices_ui(ui, f);
        run_length_ui(ui, f);
        let problem = f.problem(shared.params);
        seeds_ui(ui, f);
        let rows = f.spec().rows() * f.seeds.max(1) as usize;
        ui.label(Ex::RunsOf.fill(&[("rows", &rows), ("s", &num(f.duration_s, 0))]));
        if let Some(p) = &problem {
            ui.colored_label(theme::ink(theme::BAD), p);
        }
        ui.horizontal(|ui| {
            let running = self.is_running();
            if ui
                .add_enabled(
                    problem.is_none() && !running,
                    egui::Button::new(Ex::Run.t()),
                )
                .on_hover_text(Ex::RunTip.t())
                .on_disabled_hover_text(Ex::RunDisabledTip.t())
                .clicked()
            {
                actions.push(Action::press(super::KEY, "run"));
            }
            if ui
                .add_enabled(running, egui::Button::new(Ex::Cancel.t()))
                .on_hover_text(Ex::CancelTip.t())
                .clicked()
            {
                actions.push(Action::press(super::KEY, "cancel"));
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(theme::ink(theme::BAD), e);
        }
    }
}

/// The directions and models to fly.
fn choices_ui(ui: &mut Ui, f: &mut Form) {
    ui.horizontal_wrapped(|ui| {
        ui.label(Ex::Directions.t());
        ui.checkbox(&mut f.directions[0], Common::DirDown.t())
            .on_hover_text(Ex::DownTip.t());
        ui.checkbox(&mut f.directions[1], Common::DirUp.t())
            .on_hover_text(Ex::UpTip.t());
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(Ex::Models.t());
        ui.checkbox(&mut f.models[0], Common::model(Model::Seed).t())
            .on_hover_text(Ex::SeedTip.t());
        ui.checkbox(&mut f.models[1], Common::model(Model::HouskaDiehl).t())
            .on_hover_text(Ex::HdTip.t());
    });
}

/// How many gust patterns (seeds) to fly each point in.
fn seeds_ui(ui: &mut Ui, f: &mut Form) {
    use super::seeds::MAX_FORM_SEEDS;
    ui.horizontal(|ui| {
        let name = ui.label(Ex::GustPatterns.t());
        ui.add(egui::DragValue::new(&mut f.seeds).range(1..=MAX_FORM_SEEDS))
            .labelled_by(name.id)
            .on_hover_text(Ex::GustPatternsTip.fill(&[("max", &MAX_FORM_SEEDS)]));
    });
}

/// Each run's length and its discarded start.
fn run_length_ui(ui: &mut Ui, f: &mut Form) {
    ui.horizontal(|ui| {
        ui.label(Ex::EachRun.t());
        ui.add(field(&mut f.duration_s).range(1.0..=1e6).suffix(" s"))
            .on_hover_text(tooltip(keys::spec("sim.duration_s").expect("key")));
        ui.label(Ex::Discarding.t());
        ui.add(field(&mut f.discard_s).range(0.0..=1e6).suffix(" s"))
            .on_hover_text(tooltip(keys::spec("sim.discard_s").expect("key")));
    });
}
