//! `kiteloop validate acado` (ACADO's power-kite orbit replayed on the model with a winch)
//! and `kiteloop fly` (a schedule of controls flown open loop). The core returns numbers and
//! enums (`sim::validation`, `sim::schedule`); the words are here.

use crate::args::{apply_sets, invalid};
use kiteloop::sim::schedule::{fly, Schedule, Stopped, TableError, WinchStep};
use kiteloop::sim::validation::{
    acado_node_state, acado_replay_with, acado_states, AcadoReport, OrbitState, ACADO_DT_S,
};
use kiteloop::sim::winch::{Stop, WinchConsts, WinchParams, WinchState, MAX_LINE_M, MIN_LINE_M};
use kiteloop::sim::{keys, Params};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Output format of `validate` and `fly`.
#[derive(Clone, Copy, clap::ValueEnum, PartialEq)]
pub enum OutFormat {
    Text,
    Json,
}

/// Smallest and largest accepted `--dt`, s.
const DT_RANGE: (f64, f64) = (1e-5, 1.0);

/// `kiteloop validate`'s arguments.
#[derive(clap::Args)]
pub struct ValidateArgs {
    /// Which check: `acado` (ACADO's power-kite orbit, docs/VALIDATION.md).
    #[arg(value_parser = ["acado"])]
    pub name: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: OutFormat,
    /// Largest RK4 step, s (each 1 s control interval is cut into equal steps).
    #[arg(long, value_name = "S", default_value_t = ACADO_DT_S)]
    pub dt: f64,
}

/// `kiteloop fly`'s arguments.
#[derive(clap::Args)]
pub struct FlyArgs {
    /// Schedule file: rows `t r̈₀ Ψ̇ Ċ_L` (s, m/s², rad/s, 1/s), blanks or commas between
    /// fields, `#` comments; each row's controls hold until the next row's t, the last row's
    /// t ends the flight.
    #[arg(long, value_name = "FILE")]
    pub schedule: PathBuf,
    /// Start state r,φ,θ,ṙ,φ̇,θ̇,Ψ,C_L (m, rad, rad, m/s, rad/s, rad/s, rad, –); default
    /// ACADO's node 0.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub start: Option<String>,
    /// Largest RK4 step, s.
    #[arg(long, value_name = "S", default_value_t = ACADO_DT_S)]
    pub dt: f64,
    /// JSON file of the model's parameters, the `winch.*` keys without their prefix (e.g.
    /// {"kite_mass_kg": 500}); those left out keep ACADO's values.
    #[arg(long, value_name = "FILE.json")]
    pub params: Option<PathBuf>,
    /// Set one of the model's parameters after `--params`, a `winch.*` key of `kiteloop
    /// params` (e.g. winch.kite_mass_kg=500); repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: OutFormat,
    /// Write every step (t, state, tension, power P = T ṙ) to this CSV file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

fn check_dt(dt: f64) -> Result<(), String> {
    if dt.is_finite() && (DT_RANGE.0..=DT_RANGE.1).contains(&dt) {
        Ok(())
    } else {
        Err(format!(
            "--dt = {dt}: allowed [{}, {}] s",
            DT_RANGE.0, DT_RANGE.1
        ))
    }
}

/// A table error in words, naming the file, line and column.
pub fn describe_table_error(file: &str, e: &TableError) -> String {
    match e {
        TableError::NotANumber { line, column, text } => {
            format!("{file}: line {line}, column {column}: `{text}` is not a number")
        }
        TableError::NotFinite { line, column, text } => {
            format!("{file}: line {line}, column {column}: `{text}` is not a finite number")
        }
        TableError::ColumnCount {
            line,
            column,
            found,
            expected,
        } => format!(
            "{file}: line {line}, column {column}: {found} columns, expected {expected} (t, r̈₀, Ψ̇, Ċ_L)"
        ),
        TableError::NotIncreasing {
            line,
            column,
            t,
            previous,
        } => format!(
            "{file}: line {line}, column {column}: t = {t} does not increase past the previous row's {previous}"
        ),
        TableError::TooFewRows { found, needed } => {
            format!("{file}: {found} rows, at least {needed} needed (the last row's t ends the flight)")
        }
    }
}

/// Why a flight stopped, in words.
pub fn describe_stop(s: &Stopped) -> String {
    let why = match s.reason {
        Stop::LineLength { length_m } => {
            format!("the line length left ({MIN_LINE_M} m, {MAX_LINE_M} m): r = {length_m:.3} m")
        }
        Stop::BelowHorizon { theta_rad } => format!(
            "the kite reached the horizon (colatitude {:.1}° ≥ 90°)",
            theta_rad.to_degrees()
        ),
        Stop::OverZenith { theta_rad } => format!(
            "the kite passed over the zenith (colatitude {:.1}° ≤ 0°)",
            theta_rad.to_degrees()
        ),
        Stop::NonFinite => "the state became non-finite (numerical blow-up)".into(),
    };
    format!("flight stopped at t = {:.3} s: {why}", s.time_s)
}

pub fn validate(a: ValidateArgs) -> ExitCode {
    if let Err(e) = check_dt(a.dt) {
        return invalid(e);
    }
    let start = Instant::now();
    let rep = acado_replay_with(a.dt);
    let wall = start.elapsed().as_secs_f64();
    match a.format {
        OutFormat::Json => {
            let mut v = serde_json::to_value(&rep).expect("json");
            v["wall_time_s"] = serde_json::json!(wall);
            println!("{}", serde_json::to_string_pretty(&v).expect("json"));
        }
        OutFormat::Text => print!("{}", acado_text(&rep, wall)),
    }
    if rep.passed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

const HEADER: &str = "      r [m]      φ [rad]      θ [rad]    ṙ [m/s]    φ̇ [rad/s]    θ̇ [rad/s]      Ψ [rad]        C_L";

/// Each column's width and, in [`row`], its decimals (the deviations are in [`dev_row`]).
const COLUMNS: [(usize, usize); 8] = [
    (11, 4),
    (12, 8),
    (12, 8),
    (10, 5),
    (12, 8),
    (12, 8),
    (12, 8),
    (10, 7),
];

fn cells(o: &OrbitState) -> [f64; 8] {
    [
        o.r_m,
        o.phi_rad,
        o.theta_rad,
        o.r_dot_m_s,
        o.phi_dot_rad_s,
        o.theta_dot_rad_s,
        o.psi_rad,
        o.cl,
    ]
}

fn row(o: &OrbitState) -> String {
    let col = cells(o).into_iter().zip(COLUMNS);
    col.map(|(x, (w, d))| format!("{x:>w$.d$}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn dev_row(o: &OrbitState) -> String {
    let col = cells(o).into_iter().zip(COLUMNS);
    col.map(|(x, (w, _))| format!("{x:>w$.2e}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn acado_text(rep: &AcadoReport, wall: f64) -> String {
    let mut s = String::new();
    s += "ACADO's power-kite orbit (acado/acado, examples/ocp/powerkite_*.txt) replayed from node 0\n";
    s += &format!(
        "with its stored controls: RK4, dt = {} s, {} steps, ACADO's parameters\n\n",
        rep.dt_s, rep.steps
    );
    s += &format!("  t [s]         {HEADER}\n");
    for n in &rep.nodes {
        s += &format!("{:>7.1} kiteloop {}\n", n.t, row(&n.simulated));
        s += &format!("        ACADO    {}\n", row(&n.stored));
    }
    s += &format!("\nworst |Δ|       {}\n", dev_row(&rep.max_abs_dev));
    s += &format!(
        "\nmean power P = T ṙ: {:.3} MW at the nodes t = 0…17 s, {:.3} MW over the flight\n",
        rep.mean_power_nodes_w / 1e6,
        rep.mean_power_w / 1e6
    );
    s += &format!("peak tension: {:.1} kN\n", rep.peak_tension_n / 1e3);
    if let Some(st) = &rep.stopped {
        s += &format!("{}\n", describe_stop(st));
    }
    s += &format!(
        "{}: |Δφ|, |Δθ| ≤ {:e} rad and |Δr| ≤ {:e} m at every node\n",
        if rep.passed { "PASSED" } else { "FAILED" },
        rep.angle_tol_rad,
        rep.r_tol_m
    );
    s += &format!("wall time: {:.4} s\n", wall);
    s
}

fn parse_start(text: &str) -> Result<WinchState, String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|f| f.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("--start {text}: expected 8 numbers r,φ,θ,ṙ,φ̇,θ̇,Ψ,C_L"))?;
    if v.len() != 8 || v.iter().any(|x| !x.is_finite()) {
        return Err(format!(
            "--start {text}: expected 8 finite numbers r,φ,θ,ṙ,φ̇,θ̇,Ψ,C_L"
        ));
    }
    Ok([v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], 0.0])
}

/// The model's parameters: ACADO's, then the file's (the `winch` section of the keys), then
/// `--set`; the keys check every value and name the key, the value and the range.
fn winch_params(file: Option<&PathBuf>, set: &[String]) -> Result<WinchParams, String> {
    let mut p = Params::default();
    if let Some(f) = file {
        let at = |e: &dyn std::fmt::Display| format!("{}: {e}", f.display());
        let text =
            std::fs::read_to_string(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| at(&e))?;
        keys::apply_json(&mut p, &serde_json::json!({ "winch": v })).map_err(|e| at(&e))?;
    }
    if let Some(kv) = set
        .iter()
        .find(|kv| !kv.trim().starts_with(keys::WINCH_PREFIX))
    {
        return Err(format!(
            "--set {kv}: `kiteloop fly` reads only the winch.* keys"
        ));
    }
    apply_sets(&mut p, set)?;
    keys::validate(&p).map_err(|e| e.to_string())?;
    Ok(p.winch)
}

pub fn fly_schedule(a: FlyArgs) -> ExitCode {
    if let Err(e) = check_dt(a.dt) {
        return invalid(e);
    }
    let file = a.schedule.display().to_string();
    let text = match std::fs::read_to_string(&a.schedule) {
        Ok(t) => t,
        Err(e) => return invalid(format!("cannot read {file}: {e}")),
    };
    let sched = match Schedule::parse(&text) {
        Ok(s) => s,
        Err(e) => return invalid(describe_table_error(&file, &e)),
    };
    let start = match &a.start {
        Some(t) => match parse_start(t) {
            Ok(s) => s,
            Err(e) => return invalid(e),
        },
        None => acado_node_state(&acado_states()[0]),
    };
    let params = match winch_params(a.params.as_ref(), &a.set) {
        Ok(p) => p,
        Err(e) => return invalid(e),
    };
    let mut writer = match a.csv.as_ref().map(std::fs::File::create).transpose() {
        Ok(w) => w.map(std::io::BufWriter::new),
        Err(e) => return invalid(format!("--csv: {e}")),
    };
    if let Some(w) = writer.as_mut() {
        let _ = writeln!(w, "time_s,r_m,phi_rad,theta_rad,r_dot_m_s,phi_dot_rad_s,theta_dot_rad_s,psi_rad,cl,tension_n,power_w");
    }
    let mut io_err = None;
    let c = WinchConsts::new(&params);
    let t0 = Instant::now();
    let flight = fly(&c, start, &sched, a.dt, |o: &WinchStep| {
        if let Some(w) = writer.as_mut() {
            let s = &o.state;
            if let Err(e) = writeln!(
                w,
                "{},{},{},{},{},{},{},{},{},{},{}",
                o.time_s, s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], o.tension_n, o.power_w
            ) {
                io_err.get_or_insert(e);
            }
        }
    });
    let wall = t0.elapsed().as_secs_f64();
    if let Some(e) = io_err.or_else(|| writer.as_mut().and_then(|w| w.flush().err())) {
        eprintln!("kiteloop: writing --csv failed: {e}");
        return ExitCode::from(1);
    }
    match a.format {
        OutFormat::Json => {
            let mut v = serde_json::to_value(&flight).expect("json");
            v["wall_time_s"] = serde_json::json!(wall);
            println!("{}", serde_json::to_string_pretty(&v).expect("json"));
        }
        OutFormat::Text => {
            println!(
                "{file}: {} rows flown open loop, RK4 dt ≤ {} s, {} steps\n",
                flight.rows.len(),
                a.dt,
                flight.steps
            );
            println!("  t [s]  {HEADER}    T [kN]    P [MW]");
            for r in &flight.rows {
                let o = OrbitState::of(&r.state);
                println!(
                    "{:>7.2}  {} {:>9.2} {:>9.4}",
                    r.time_s,
                    row(&o),
                    r.tension_n / 1e3,
                    r.power_w / 1e6
                );
            }
            println!(
                "\nmean power P = T ṙ: {:.4} MW; work {:.3} MJ; peak tension {:.1} kN",
                flight.mean_power_w / 1e6,
                flight.work_j / 1e6,
                flight.peak_tension_n / 1e3
            );
            if let Some(st) = &flight.stopped {
                println!("{}", describe_stop(st));
            }
        }
    }
    if flight.stopped.is_some() {
        ExitCode::from(3)
    } else {
        ExitCode::SUCCESS
    }
}
