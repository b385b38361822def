//! The Towing tab's force matrix as a background [`PointRuns`] job: the runs are the core's
//! [`MatrixSpec::points`] (the ones `kiteloop matrix` flies), on the warm pool of batch
//! workers or stepped on the page, and the cells are the core's [`cells`] of the runs of
//! every cell whose runs all ended, so a cell never shows half its directions. The exports
//! are the core's writers ([`MatrixReport::to_json`], [`force_csv`]): natively byte for byte
//! what the CLI prints for the same parameters (tested below); in the browser the same file
//! with numbers equal to 1e-9, the last bits of its libm's sin and exp aside (e2e/ship.mjs).

use crate::app::engine::job::PointRuns;
use crate::sim::matrix::{
    self, cells, effective_power, force_csv, EffectivePower, MatrixCell, MatrixReport, MatrixSpec,
    WindMatrix,
};
use crate::sim::ship::KNOT_M_S;
use crate::sim::sweep::{Axis, SweepRow};
use crate::sim::{Direction, Params};
use web_time::Instant;

pub use crate::app::engine::job::JobState as Phase;

/// The page's grid: `kiteloop matrix`'s default, wind speeds 4 to 16 m/s in 7 rows and
/// angles off the bow 0° to 180° in 13 columns (the illustrative wind matrix's grid).
pub const SPEEDS: (f64, f64, usize) = (4.0, 16.0, 7);
pub const ANGLES: (f64, f64, usize) = (0.0, 180.0, 13);

/// Hours at sea per year of the fuel saved per year (the CLI's default).
pub const HOURS_PER_YEAR: f64 = 8760.0;

/// The page's matrix for `p`: its grid, both directions, at the ship's speed.
pub fn matrix_spec(p: &Params) -> MatrixSpec {
    let axis = |key: &str, (lo, hi, n): (f64, f64, usize)| Axis {
        key: key.into(),
        lo,
        hi,
        n,
    };
    MatrixSpec {
        speeds: axis(matrix::SPEED_KEY, SPEEDS),
        angles: axis(matrix::ANGLE_OFF_BOW, ANGLES),
        best: None,
        directions: vec![Direction::Down, Direction::Up],
        ship_speed_m_s: p.ship.speed_m_s,
    }
}

/// The runs' base: `p` with the matrix's run length ([`matrix::quick_run`]).
pub fn matrix_base(p: &Params) -> Params {
    let mut b = p.clone();
    (b.sim.duration_s, b.sim.discard_s) = matrix::quick_run(p, p.ship.speed_m_s);
    b
}

/// The command that prints the same matrix.
pub fn cli_command(p: &Params) -> String {
    let b = matrix_base(p);
    let pre = crate::sim::ship::Preset::nearest(p);
    let mut cmd = format!("kiteloop matrix --preset {}", pre.as_str());
    for (k, v) in crate::sim::keys::differing(&b, &pre.params()) {
        cmd += &format!(" --set {k}={v}");
    }
    cmd + " --format json"
}

/// The matrix in progress.
pub struct MatrixJob {
    pub spec: MatrixSpec,
    /// The parameters it was started for (the user's).
    pub params: Params,
    /// The runs' base (the user's with the matrix's run length).
    pub base: Params,
    runs: PointRuns,
    got: Vec<Option<SweepRow>>,
    /// Runs ended per cell.
    ended: Vec<usize>,
    cells: Vec<MatrixCell>,
}

impl MatrixJob {
    /// Start the page's matrix of `p`; the error names what the matrix refuses (a ship
    /// going astern, a speed beyond 20 m/s).
    pub fn new(p: &Params) -> Result<Self, String> {
        Self::of_spec(matrix_spec(p), p, matrix_base(p))
    }

    fn of_spec(spec: MatrixSpec, p: &Params, base: Params) -> Result<Self, String> {
        let points = spec.points(&base, None).map_err(|e| e.to_string())?;
        let mut job = Self {
            got: vec![None; points.len()],
            ended: vec![0; spec.cells()],
            runs: PointRuns::start(points, spec.keys()),
            cells: Vec::new(),
            spec,
            params: p.clone(),
            base,
        };
        job.collect();
        Ok(job)
    }

    pub fn phase(&self) -> Phase {
        self.runs.state()
    }

    /// The cells whose runs all ended, in cell order.
    pub fn cells(&self) -> &[MatrixCell] {
        &self.cells
    }

    /// Runs ended / runs in all.
    pub fn counts(&self) -> (usize, usize) {
        (self.got.iter().flatten().count(), self.got.len())
    }

    pub fn progress(&self) -> f64 {
        self.runs.progress()
    }

    pub fn elapsed_s(&self) -> f64 {
        self.runs.elapsed_s()
    }

    pub fn workers(&self) -> usize {
        self.runs.workers()
    }

    pub fn cancel(&mut self) {
        self.runs.cancel();
    }

    /// Collect what the job finished, stepping it until `deadline` on the page.
    pub fn advance(&mut self, deadline: Instant) {
        self.runs.advance(deadline);
        self.collect();
    }

    fn collect(&mut self) {
        let mut grew = false;
        for (i, row) in self.runs.take_rows() {
            if self.got[i].is_none() {
                self.ended[self.spec.cell_of(row.index)] += 1;
                self.got[i] = Some(row);
                grew = true;
            }
        }
        if grew {
            let whole = self.spec.runs_per_cell();
            let done: Vec<SweepRow> = (self.got.iter().flatten())
                .filter(|r| self.ended[self.spec.cell_of(r.index)] == whole)
                .cloned()
                .collect();
            self.cells = cells(&self.spec, &done);
        }
    }

    /// The whole report, once every run ended (with the effective power over `wind`).
    pub fn report(&self, wind: Option<&WindMatrix>) -> Option<MatrixReport> {
        if self.phase() != Phase::Done {
            return None;
        }
        let runs: Vec<SweepRow> = self.got.iter().flatten().cloned().collect();
        let mut r = MatrixReport::of_runs(self.spec.clone(), &self.base, None, runs);
        r.effective = wind.and_then(|w| self.effective(w));
        Some(r)
    }

    /// f_eff·P_eff over `wind`, once every cell is in and the grids match.
    pub fn effective(&self, wind: &WindMatrix) -> Option<EffectivePower> {
        if self.cells.len() < self.spec.cells() || wind.check_grid(&self.spec).is_err() {
            return None;
        }
        let v = self.spec.ship_speed_m_s;
        Some(effective_power(
            &self.cells,
            wind,
            &self.base.ship,
            v,
            HOURS_PER_YEAR,
        ))
    }

    /// The force matrix in IMO's layout (CSV), as `kiteloop matrix --format csv` prints it.
    pub fn csv(&self) -> String {
        force_csv(&self.spec, &self.cells)
    }

    /// The reference speed, kn.
    pub fn v_ref_kn(&self) -> f64 {
        self.spec.ship_speed_m_s / KNOT_M_S
    }

    /// True when it was computed for `p` as it flies now (another wind speed, angle or
    /// direction does not count: the matrix varies them itself).
    pub fn fits(&self, p: &Params) -> bool {
        let norm = |q: &Params| {
            let mut q = matrix_base(q);
            q.wind.angle_deg = 0.0;
            q.wind.speed_ref_m_s = 0.0;
            q.path.direction = Direction::Down;
            q
        };
        norm(p) == norm(&self.params)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::sweep::run_parallel;

    #[test]
    fn the_page_matrix_is_the_clis_byte_for_byte() {
        let p = Params::default();
        let mut spec = matrix_spec(&p);
        (spec.speeds.lo, spec.speeds.hi, spec.speeds.n) = (8.0, 12.0, 2);
        spec.angles = Axis {
            key: matrix::ANGLE_OFF_BOW.into(),
            lo: 150.0,
            hi: 180.0,
            n: 2,
        };
        let base = matrix_base(&p);
        let mut job = MatrixJob::of_spec(spec.clone(), &p, base.clone()).unwrap();
        assert_eq!(job.counts(), (0, 8));
        for _ in 0..1_000_000 {
            if job.phase() != Phase::Running {
                break;
            }
            job.advance(Instant::now() + std::time::Duration::from_millis(5));
        }
        let page = job.report(None).expect("done");
        let points = spec.points(&base, None).unwrap();
        let rows = run_parallel(&points, &spec.keys(), 2, |_, _| {});
        let cli = MatrixReport::of_runs(spec.clone(), &base, None, rows);
        assert_eq!(page.to_json(), cli.to_json());
        assert_eq!(job.csv(), force_csv(&spec, &cli.cells));
        assert_eq!(job.cells().len(), 4);
        // The wind from astern (180° off the bow) flies: a number, never a zero.
        assert!(
            job.cells()[1].force_kn.is_some_and(|f| f > 0.0),
            "{:?}",
            job.cells()
        );
    }

    #[test]
    fn the_page_grid_is_the_illustrative_wind_matrix_grid() {
        let w = WindMatrix::parse_csv(matrix::wind::ILLUSTRATIVE_CSV).unwrap();
        assert!(w.check_grid(&matrix_spec(&Params::default())).is_ok());
        assert_eq!(matrix_base(&Params::default()).sim.duration_s, 30.0);
    }
}
