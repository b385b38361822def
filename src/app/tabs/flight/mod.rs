//! The Flight tab: the flight sphere with its overlays (view buttons, restart notice, crash
//! banner), the live plots and the phase-averaged summary, and the controls panel — laid
//! out for a phone (controls in a window, the view above the plots), a tablet (controls |
//! view above plots) or a desktop (controls | view | plots).

mod hand;

pub use hand::Hand;
pub use lesson::HAND;

pub mod lesson;

use crate::app::control::Control;
use crate::app::engine::live::LiveRun;
use crate::app::formats::permalink::to_permalink;
use crate::app::i18n::controls::Ctl;
use crate::app::i18n::flight::Fl;
use crate::app::i18n::{kn, num};
use crate::app::tab::Reply;
use crate::app::tab::{Action, Shared, Tab, TabInfo, WIDE_WIDTH};
use crate::app::widgets::controls::ControlsPanel;
use crate::app::widgets::marks;
use crate::app::widgets::panels::{controls_side, panel_frames, warnings_banner};
use crate::app::widgets::plots::SecondPlot;
use crate::app::widgets::sphere::{self, Camera, FlightScene, SphereGeometry};
use crate::app::widgets::spot::{outline, Facts, Spot};
use crate::app::widgets::summary::{plots_and_summary, PlotChoices};
use crate::app::widgets::theme;
use crate::sim::Params;
use egui::{RichText, Ui};
use serde::Serialize;
use serde_json::Value;

/// The tab's key: its name in the link (`view=`), the status and its [`Action::Press`]es.
pub const KEY: &str = "flight";

/// The Flight tab's own state: the camera, what the sphere shows, the second plot and the
/// controls panel.
pub struct FlightView {
    pub camera: Camera,
    /// Cached sphere geometry, rebuilt when the cable length or attachment height change.
    geom: SphereGeometry,
    pub show_forces: bool,
    pub show_trail: bool,
    /// The plots column's second plot, zoom and simple theory.
    pub plots: PlotChoices,
    /// Points of the simple theory's line the traction plot drew last frame (the status's).
    theory_points: usize,
    controls: ControlsPanel,
    /// "Fly it yourself": the student's hand on the steering.
    pub hand: Hand,
    /// The autopilot's mean the hand lesson sets the class's against.
    hand_reference: Option<lesson::Reference>,
}

impl FlightView {
    pub fn new(params: &Params) -> Self {
        Self {
            camera: Camera::default(),
            geom: SphereGeometry::new(params.cable.length_m, params.ship.attach_height_m),
            show_forces: false,
            show_trail: true,
            plots: PlotChoices::default(),
            theory_points: 0,
            controls: ControlsPanel::default(),
            hand: Hand::default(),
            hand_reference: None,
        }
    }

    /// The runs the Flight tab flies: `p` and, in lockstep, the baseline with the other
    /// model.
    pub fn runs(&self, p: &Params) -> Vec<Params> {
        let mut b = p.clone();
        b.model = crate::sim::live::other_model(p.model);
        vec![p.clone(), b]
    }

    /// Camera, overlays and second plot back to their defaults (Reset All).
    pub fn reset(&mut self) {
        self.camera = Camera::default();
        self.show_forces = false;
        self.show_trail = true;
        self.plots = PlotChoices::default();
        self.hand = Hand::default();
    }

    /// The controls panel, with this view's options in its "View" section.
    fn controls(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        // The force arrows' switch sits on the view itself (its top right corner).
        let trail = &mut self.show_trail;
        self.controls.ui(ui, shared, actions, |ui| {
            ui.checkbox(trail, Fl::TrailOption.t());
            ui.label(RichText::new(Fl::CameraHelp.t()).small());
        });
    }

    /// The flight view on top (`share` of the height) and the plots scrolling below it.
    fn view_above_plots(
        &mut self,
        ui: &mut Ui,
        shared: &Shared,
        actions: &mut Vec<Action>,
        share: f32,
    ) {
        warnings_banner(ui, shared, actions);
        let h = (ui.available_height() * share).clamp(220.0, 560.0);
        let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), h));
        // Draw the view in a child so its overlay buttons do not move the cursor; then
        // reserve its rectangle and put the plots below.
        let mut child = ui.new_child(egui::UiBuilder::new().max_rect(rect));
        self.flight(&mut child, rect, shared, actions);
        ui.advance_cursor_after_rect(rect);
        egui::ScrollArea::vertical()
            .id_salt("plots_scroll")
            .show(ui, |ui| self.plots_column(ui, shared));
    }

    /// The pull at the ship, then the live plots and the summary.
    fn plots_column(&mut self, ui: &mut Ui, shared: &Shared) {
        pull_readout(ui, shared.run);
        self.theory_points = plots_and_summary(ui, shared, &mut self.plots).theory_points;
    }

    /// The sphere and its overlays in `rect`.
    fn flight(
        &mut self,
        ui: &mut Ui,
        rect: egui::Rect,
        shared: &Shared,
        actions: &mut Vec<Action>,
    ) {
        let run = shared.run;
        let sim = run.sim();
        let (r, h) = (
            sim.params().cable.length_m,
            sim.params().ship.attach_height_m,
        );
        if self.geom.r != r || self.geom.h_a != h {
            self.geom = SphereGeometry::new(r, h);
        }
        let scene = FlightScene {
            params: sim.params(),
            path: sim.path(),
            out: run.output(),
            trail: &run.run(0).trail,
            show_forces: self.show_forces,
            show_trail: self.show_trail,
            anim_s: marks::chevron_clock(ui, shared),
            hand: self.hand.on,
        };
        let view = sphere::flight_view(ui, rect, &mut self.camera, &self.geom, &scene);
        self.hand.frame(ui, &view, rect, run, actions);
        outline(ui, rect, shared.highlight, Spot::Sphere);
        outline(ui, rect, shared.highlight, Spot::Part(KEY, HAND));
        if self.show_forces {
            outline(ui, rect, shared.highlight, Spot::Forces);
        }
        self.view_buttons(ui, rect, actions);
        let hint = self.hand.hint(run.output().roll_rad);
        if let (Some(msg), None) = (shared.notice.or(hint.as_deref()), run.crashed()) {
            notice(ui, rect, msg);
        }
        if let Some(c) = run.crashed() {
            let w = rect.width().min(420.0);
            let r = egui::Rect::from_center_size(rect.center(), egui::vec2(w, 120.0));
            ui.scope_builder(egui::UiBuilder::new().max_rect(r), |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_width(w - 20.0);
                    ui.label(
                        RichText::new(Fl::CrashedAt.fill(&[("t", &num(c.time_s, 1))]))
                            .strong()
                            .color(theme::ink(theme::CRASH)),
                    );
                    crate::app::widgets::crash_help::crash_box(ui, shared, actions);
                    ui.horizontal(|ui| {
                        let restart = ui.button(Fl::RestartRun.t());
                        if restart.on_hover_text(Fl::KeyR.t()).clicked() {
                            actions.push(Action::Restart);
                        }
                        if ui.button(Fl::ResetAll.t()).clicked() {
                            actions.push(Action::ResetAll);
                        }
                    });
                });
            });
        }
    }

    /// "Reset view", the forces checkbox and "Fly it yourself" in the view's top right
    /// corner.
    fn view_buttons(&mut self, ui: &mut Ui, rect: egui::Rect, actions: &mut Vec<Action>) {
        let pad = 8.0;
        let btn = egui::Rect::from_min_size(
            rect.right_top() + egui::vec2(-120.0 - pad, pad),
            egui::vec2(120.0, 22.0),
        );
        if ui
            .put(btn, egui::Button::new(Fl::ResetView.t()))
            .on_hover_text(Fl::ResetViewTip.t())
            .clicked()
        {
            self.camera = Camera::default();
        }
        let fbtn = btn.translate(egui::vec2(0.0, 26.0));
        ui.put(
            fbtn,
            egui::Checkbox::new(&mut self.show_forces, Fl::Forces.t()),
        )
        .on_hover_text(Fl::ForcesTip.t());
        // Wider than the two above, right-aligned: "Pilotez-le vous-même" fits on one line.
        let hbtn = egui::Rect::from_min_max(
            egui::pos2(fbtn.right() - 180.0, fbtn.bottom() + 4.0),
            egui::pos2(fbtn.right(), fbtn.bottom() + 26.0),
        );
        let right = egui::Layout::right_to_left(egui::Align::Min);
        ui.scope_builder(egui::UiBuilder::new().max_rect(hbtn).layout(right), |ui| {
            self.hand.switch(KEY).show(ui, actions)
        });
    }
}

/// The line's pull at the ship split along and across the course, now and phase-averaged
/// (T sinΘ cosΦ and T sinΘ sinΦ, [`crate::sim::towing`]): full downwind nearly all of the
/// traction pushes the ship forward, with the wind at an angle part of it pushes sideways.
fn pull_readout(ui: &mut Ui, run: &LiveRun) {
    let tow = run.run(0).avg.towing.as_ref();
    let mean = |f: Option<f64>| f.map_or(Fl::NoValue.t().to_string(), kn);
    // The latest that flew: after a crash the last sample before it, none at a failed start.
    let now = |f: fn(&crate::sim::StepOutput) -> f64| mean(run.flown().map(f));
    ui.horizontal_wrapped(|ui| {
        ui.strong(Fl::PullAtShip.t());
        let fwd = Fl::PullForward.fill(&[
            ("now", &now(|o| o.forward_n)),
            ("mean", &mean(tow.map(|t| t.forward.mean_n))),
        ]);
        ui.label(fwd).on_hover_text(Fl::PullForwardTip.t());
        let side = Fl::PullSide.fill(&[
            ("now", &now(|o| o.side_n)),
            ("mean", &mean(tow.map(|t| t.side.mean_n))),
        ]);
        ui.label(side).on_hover_text(Fl::PullSideTip.t());
    });
}

/// The Flight tab in the status: the pull at the ship, and the simple theory where the
/// traction plot shows it.
#[derive(Serialize)]
pub struct FlightStatus {
    /// The forward and sideways pull now, N.
    pub forward_now_n: f64,
    pub side_now_n: f64,
    /// Their phase averages (null before a loop).
    pub forward_mean_n: Option<f64>,
    pub side_mean_n: Option<f64>,
    /// The traction plot draws the quasi-steady crosswind law.
    pub theory_shown: bool,
    /// Points of its dashed line drawn in the last frame (0 when it is hidden).
    pub theory_points: usize,
    /// The law now and its phase average, N (null while it is hidden, the mean also before
    /// a loop).
    pub theory_now_n: Option<f64>,
    pub theory_mean_n: Option<f64>,
}

/// The restart notice near the bottom of the view, above the trail's key: the loop sketch
/// and the view's buttons are at the top, and the kite and its arrows fly in the middle.
fn notice(ui: &mut Ui, rect: egui::Rect, msg: &str) {
    let w = (rect.width() - 16.0).min(460.0);
    let painter = ui.painter_at(rect);
    let galley = painter.layout(
        msg.to_string(),
        egui::FontId::proportional(13.0),
        theme::NOTICE_TEXT,
        w - 16.0,
    );
    let h = galley.size().y + 8.0;
    // A low view (a phone) has no room above the trail's key: the notice covers the key for
    // its few seconds rather than the forces' key or the sphere.
    let lift = if rect.height() < 400.0 { 6.0 } else { 64.0 };
    let r = egui::Rect::from_min_size(
        rect.center_bottom() + egui::vec2(-w / 2.0, -lift - h),
        egui::vec2(w, h),
    );
    painter.rect_filled(r, 6.0, theme::NOTICE_PLATE);
    painter.galley(
        r.left_top() + egui::vec2(8.0, 4.0),
        galley,
        egui::Color32::WHITE,
    );
}

impl Tab for FlightView {
    fn info(&self) -> TabInfo {
        TabInfo {
            key: KEY,
            link_names: &[],
            label: Ctl::TabFlight.t(),
            short_label: Ctl::TabFlight.t(),
            tooltip: Ctl::TabFlightTip.t(),
            shortcut: (egui::Key::F, Ctl::ScFlight.t()),
            runs_jobs: false,
            chooses_direction: true,
        }
    }

    fn own_controls(&self, _shared: &Shared) -> Vec<Control> {
        let toggle = |id, label, help, on| Control::tab_toggle(KEY, id, label, help, on);
        let c = &self.plots;
        let second = [SecondPlot::Off, SecondPlot::ApparentWind, SecondPlot::Roll]
            .into_iter()
            .enumerate()
            .map(|(i, sp)| {
                let a = Action::Press {
                    tab: KEY,
                    id: "second",
                    arg: i.into(),
                };
                let id = format!("{KEY}-second-{i}");
                Control::toggle(
                    id,
                    sp.label().into(),
                    Fl::SecondPlot.t().into(),
                    c.second == sp,
                    a,
                )
            });
        let mut out = vec![
            toggle("zoom", Fl::Zoom.t(), Fl::ZoomTip.t(), c.zoom),
            toggle(
                "theory",
                Fl::TheoryToggle.t(),
                Fl::TheoryToggleTip.t(),
                c.theory,
            ),
        ];
        out.extend(second);
        out.extend([
            toggle(
                "forces",
                Fl::Forces.t(),
                Fl::ForcesTip.t(),
                self.show_forces,
            ),
            toggle("trail", Fl::TrailOption.t(), "", self.show_trail),
            self.hand.switch(KEY),
            Control::button(
                format!("{KEY}-reset-view"),
                Fl::ResetView.t().into(),
                Fl::ResetViewTip.t().into(),
                Action::press(KEY, "reset-view"),
            ),
        ]);
        out.extend(self.hand.buttons(KEY));
        out
    }

    fn on_action(&mut self, action: &Action, _params: &Params) -> Option<Reply> {
        let Action::Press { id, arg, .. } = action else {
            return None;
        };
        if self.hand.on_press(id, arg).is_some() {
            // The mode is in the link (`steering=manual`); a press is not.
            return Some(Reply {
                write_url: *id == "steer",
                ..Reply::default()
            });
        }
        match *id {
            "forces" => self.show_forces = arg.as_bool()?,
            "trail" => self.show_trail = arg.as_bool()?,
            "reset-view" => self.camera = Camera::default(),
            "zoom" => self.plots.zoom = arg.as_bool()?,
            "theory" => self.plots.theory = arg.as_bool()?,
            "second" => {
                let all = [SecondPlot::Off, SecondPlot::ApparentWind, SecondPlot::Roll];
                self.plots.second = *all.get(arg.as_u64()? as usize)?;
            }
            _ => return None,
        }
        Some(Reply::default())
    }

    /// The main run (not its baseline, which the Compare tab can log).
    fn logged_runs(&self) -> usize {
        1
    }

    fn live_runs(&self, params: &Params) -> Option<Vec<Params>> {
        Some(self.runs(params))
    }

    /// The first tab: a link without `view=` shows it.
    fn link(&self, params: &Params) -> String {
        let p = to_permalink(params);
        if !self.hand.on {
            return p;
        }
        let entry = format!("{}=manual", hand::LINK_KEY);
        if p.is_empty() {
            entry
        } else {
            format!("{p}&{entry}")
        }
    }

    fn take_link(&mut self, rest: &mut String) -> (Vec<String>, bool) {
        let (left, on, warning) = hand::split_link(rest);
        *rest = left;
        if let Some(on) = on {
            self.hand.on = on;
        }
        // The mode shows no tab of its own: the link's view stays the one shown.
        (warning.into_iter().collect(), false)
    }

    fn status(&self, run: Option<&LiveRun>) -> Option<Value> {
        let run = run?;
        let o = run.output();
        let tow = run.run(0).avg.towing.as_ref();
        let shown = self.plots.theory;
        let s = FlightStatus {
            forward_now_n: o.forward_n,
            side_now_n: o.side_n,
            forward_mean_n: tow.map(|t| t.forward.mean_n),
            side_mean_n: tow.map(|t| t.side.mean_n),
            theory_shown: shown,
            theory_points: self.theory_points,
            theory_now_n: shown.then_some(o.theory_n),
            theory_mean_n: tow.filter(|_| shown).map(|t| t.theory.mean_n),
        };
        serde_json::to_value(s).ok()
    }

    fn readouts(&self, run: Option<&LiveRun>) -> Vec<(&'static str, String, String)> {
        run.and_then(|r| self.hand.readout(r.output().roll_rad))
            .into_iter()
            .collect()
    }

    fn lesson_facts<'a>(&'a self, run: &'a LiveRun, facts: &mut Facts<'a>) {
        facts.baseline = (run.len() > 1).then(|| &run.run(1).avg);
    }

    fn lesson_setup(&mut self, spot: Spot, _shows: bool, params: &Params) {
        self.show_forces = spot == Spot::Forces;
        self.plots.theory = spot == Spot::TractionPlot;
        // Every other step flies with the autopilot, as the lessons start.
        self.hand.on = spot == Spot::Part(KEY, HAND);
        if self.hand.on {
            self.hand_reference = Some(lesson::Reference::of(params));
        }
    }

    fn answer(&self, part: &'static str, run: &LiveRun, _facts: &Facts) -> Option<String> {
        (part == HAND)
            .then(|| lesson::answer(run, self.hand.on, self.hand_reference.as_ref()))
            .flatten()
    }

    fn reset(&mut self) {
        FlightView::reset(self);
    }

    fn ui(&mut self, ui: &mut Ui, shared: &Shared, actions: &mut Vec<Action>) {
        let ctx = ui.ctx().clone();
        let width = ctx.content_rect().width();
        let (side, central) = panel_frames(ui);
        let mut open = self.controls.open;
        controls_side(ui, shared, &mut open, |ui| {
            self.controls(ui, shared, actions)
        });
        self.controls.open = open;
        if shared.narrow {
            // Phone: the view above the plots.
            egui::CentralPanel::default()
                .frame(central)
                .show(ui, |ui| self.view_above_plots(ui, shared, actions, 0.5));
            return;
        }
        // Three columns only where the view's column comes out wide enough for the sphere
        // (half again as wide as high): a column narrower than that leaves the sphere small
        // between empty bands, as on a projector with large text.
        let plots_w = (width * 0.3).clamp(400.0, 560.0);
        let left = ui.available_rect_before_wrap();
        let column = left.width() - plots_w;
        if width < WIDE_WIDTH || column < 0.7 * left.height() {
            // Tablet or projector: controls | view above plots.
            egui::CentralPanel::default()
                .frame(central)
                .show(ui, |ui| self.view_above_plots(ui, shared, actions, 0.55));
            return;
        }
        // Desktop: controls | view | plots.
        egui::Panel::right("plots_panel")
            .frame(side)
            .resizable(true)
            .default_size(plots_w)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("plots_scroll")
                    .show(ui, |ui| self.plots_column(ui, shared));
            });
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            warnings_banner(ui, shared, actions);
            let rect = ui.available_rect_before_wrap();
            self.flight(ui, rect, shared, actions);
        });
    }

    fn top_bar(&mut self, ui: &mut Ui, shared: &Shared, _actions: &mut Vec<Action>) {
        self.controls.toggle(ui, shared);
    }
}
