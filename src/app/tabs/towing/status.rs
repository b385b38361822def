//! The Towing tab's part of the status (`towing`): the live pull at the ship, the polar,
//! the ship panel and the force matrix, as the e2e tests and the CLI comparisons read them.

use super::{ship, TowingView};
use crate::app::engine::live::LiveRun;
use crate::sim::polar::PolarRow;
use serde::Serialize;
use serde_json::Value;

/// The polar in the status.
#[derive(Serialize)]
pub struct PolarStatus<'a> {
    /// "idle", "running", "done" or "cancelled".
    pub state: &'static str,
    /// Share of its steps taken, in [0, 1].
    pub progress: f64,
    /// It tries every placement at each angle.
    pub best: bool,
    /// Runs ended and runs in all.
    pub runs_done: usize,
    pub runs: usize,
    /// Wall time since it started (to its end), s.
    pub elapsed_s: f64,
    /// Batch workers it runs on (0: stepped on the page).
    pub workers: usize,
    /// The rows of the angles whose runs all ended, as `kiteloop polar --format json`'s.
    pub rows: &'a [PolarRow],
}

/// The Towing tab's part of the status (`towing`): the live pull at the ship and the polar.
#[derive(Serialize)]
pub struct TowingStatus<'a> {
    pub wind_angle_deg: f64,
    pub ship_speed_m_s: f64,
    /// The forward and sideways pull now, N.
    pub forward_now_n: f64,
    pub side_now_n: f64,
    /// Their phase averages, as `kiteloop run` reports them (null before a loop).
    pub forward_mean_n: Option<f64>,
    pub side_mean_n: Option<f64>,
    /// The mean heeling moment, N·m.
    pub heel_moment_nm: Option<f64>,
    /// The mean thrust power, W (0 at ship speed 0).
    pub thrust_power_w: Option<f64>,
    /// The quasi-steady crosswind law now and its phase average, N.
    pub theory_now_n: f64,
    pub theory_mean_n: Option<f64>,
    /// The line tension's phase average, N.
    pub mean_traction_n: Option<f64>,
    pub cycles: usize,
    pub sim_time_s: f64,
    pub steps: u64,
    pub discard_s: f64,
    pub polar: PolarStatus<'a>,
    pub ship: ship::ShipStatus,
    pub matrix: MatrixStatus,
}

/// The force matrix in the status (`towing.matrix`).
#[derive(Serialize)]
pub struct MatrixStatus {
    /// "idle", "running", "done" or "cancelled".
    pub state: &'static str,
    pub progress: f64,
    /// Cells whose runs all ended, cells in all, and of those that ended, the ones that flew.
    pub cells: usize,
    pub cells_all: usize,
    pub flown: usize,
    pub runs_done: usize,
    pub runs: usize,
    /// Wall time since it started (to its end), s.
    pub elapsed_s: f64,
    /// Batch workers it runs on (0: on the page).
    pub workers: usize,
    /// Each run's length, s, and the ship's reference speed, kn.
    pub duration_s: f64,
    pub v_ref_kn: f64,
    /// f_eff·P_eff over the wind matrix, kW (null until every cell is in).
    pub feff_peff_kw: Option<f64>,
    /// The wind matrix's file (null: the illustrative one) and why the last one offered
    /// was refused.
    pub wind_file: Option<String>,
    pub wind_refused: Option<String>,
}

impl Default for MatrixStatus {
    fn default() -> Self {
        Self {
            state: "idle",
            progress: 0.0,
            cells: 0,
            cells_all: 0,
            flown: 0,
            runs_done: 0,
            runs: 0,
            elapsed_s: 0.0,
            workers: 0,
            duration_s: 0.0,
            v_ref_kn: 0.0,
            feff_peff_kw: None,
            wind_file: None,
            wind_refused: None,
        }
    }
}

impl TowingView {
    /// The status of the tab flying `run`.
    pub(super) fn status_of(&self, run: &LiveRun) -> Option<Value> {
        let p = run.params();
        let o = run.output();
        let avg = &run.run(0).avg;
        let tow = avg.towing.as_ref();
        let polar = match &self.polar {
            None => PolarStatus {
                state: "idle",
                progress: 0.0,
                best: self.best,
                runs_done: 0,
                runs: 0,
                elapsed_s: 0.0,
                workers: 0,
                rows: &[],
            },
            Some(j) => PolarStatus {
                state: j.phase().key(),
                progress: j.progress(),
                best: j.spec.best.is_some(),
                runs_done: j.counts().0,
                runs: j.counts().1,
                elapsed_s: j.elapsed_s(),
                workers: j.workers(),
                rows: j.rows(),
            },
        };
        let s = TowingStatus {
            wind_angle_deg: p.wind.angle_deg,
            ship_speed_m_s: p.ship.speed_m_s,
            forward_now_n: o.forward_n,
            side_now_n: o.side_n,
            forward_mean_n: tow.map(|t| t.forward.mean_n),
            side_mean_n: tow.map(|t| t.side.mean_n),
            heel_moment_nm: tow.map(|t| t.side.mean_n * p.ship.attach_height_m),
            thrust_power_w: tow.map(|t| t.forward.mean_n * p.ship.speed_m_s),
            theory_now_n: o.theory_n,
            theory_mean_n: tow.map(|t| t.theory.mean_n),
            mean_traction_n: avg.stats.as_ref().map(|s| s.mean_n),
            cycles: avg.cycles(),
            sim_time_s: o.time_s,
            steps: run.run(0).steps(),
            discard_s: run.discard_s(),
            polar,
            ship: self.ship_status(run),
            matrix: match &self.matrix {
                None => MatrixStatus::default(),
                Some(j) => MatrixStatus {
                    state: j.phase().key(),
                    progress: j.progress(),
                    cells: j.cells().len(),
                    cells_all: j.spec.cells(),
                    flown: j.cells().iter().filter(|c| c.flew).count(),
                    runs_done: j.counts().0,
                    runs: j.counts().1,
                    elapsed_s: j.elapsed_s(),
                    workers: j.workers(),
                    duration_s: j.base.sim.duration_s,
                    v_ref_kn: j.v_ref_kn(),
                    feff_peff_kw: j.effective(&self.wind.matrix).map(|x| x.feff_peff_kw),
                    wind_file: self.wind.file.clone(),
                    wind_refused: self.wind.refused.clone(),
                },
            },
        };
        serde_json::to_value(s).ok()
    }
}
