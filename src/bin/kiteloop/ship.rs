//! `kiteloop ship`: one wind and one ship, in fuel mode (the ship's speed held) or speed
//! mode (the engine's power held), as text or JSON.

use crate::args::invalid;
use kiteloop::sim::ship::{fuel_mode, speed_mode, KNOT_M_S};
use std::process::ExitCode;

/// Which mode.
#[derive(Clone, Copy, clap::ValueEnum, PartialEq)]
pub enum Mode {
    Fuel,
    Speed,
}

/// `kiteloop ship`'s arguments.
#[derive(clap::Args)]
pub struct ShipArgs {
    /// fuel: at ship.speed_m_s, what the kite saves; speed: at ship.engine_power_w, how fast.
    #[arg(long, value_enum, default_value = "fuel")]
    pub mode: Mode,
    /// Speed mode's bracket LO:HI in kn (default 0.8 and 1.5 times the speed without kite).
    #[arg(long, value_name = "LO:HI")]
    pub bracket: Option<String>,
    #[command(flatten)]
    pub params: crate::args::ParamArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: crate::grid::TableFormat,
}

fn bracket(text: &str) -> Result<(f64, f64), String> {
    let bad = || format!("--bracket {text}: expected LO:HI in kn with 0 < LO < HI");
    let (lo, hi) = text.split_once(':').ok_or_else(bad)?;
    let (lo, hi): (f64, f64) = (
        lo.trim().parse().map_err(|_| bad())?,
        hi.trim().parse().map_err(|_| bad())?,
    );
    if !(lo > 0.0 && hi > lo) {
        return Err(bad());
    }
    Ok((lo * KNOT_M_S, hi * KNOT_M_S))
}

pub fn ship(a: ShipArgs) -> ExitCode {
    let p = match a.params.params() {
        Ok(p) => p,
        Err(x) => return invalid(x),
    };
    let json = a.format == crate::grid::TableFormat::Json;
    let kw = |x: Option<f64>| x.map_or("—".into(), |v| format!("{:.1}", v / 1e3));
    match a.mode {
        Mode::Fuel => match fuel_mode(&p) {
            Err(x) => invalid(x),
            Ok(r) if json => print_json(&r),
            Ok(r) => {
                println!(
                    "fuel mode at {:.2} kn: kite forward pull {} kN ({}, {} loops); hull resistance {:.1} kN\n  engine power needed {:.1} kW; saved {} kW ({} %); fuel saved {} kg/h, {} kg/day",
                    r.ship_speed_m_s / KNOT_M_S,
                    kw(r.forward_mean_n),
                    r.status.as_str(),
                    r.loops,
                    r.resistance_n / 1e3,
                    r.engine_power_needed_w / 1e3,
                    kw(r.power_saved_w),
                    r.engine_share.map_or("—".into(), |s| format!("{:.1}", 100.0 * s)),
                    r.fuel_saved_kg_per_h.map_or("—".into(), |x| format!("{x:.1}")),
                    r.fuel_saved_kg_per_day.map_or("—".into(), |x| format!("{x:.0}")),
                );
                ExitCode::SUCCESS
            }
        },
        Mode::Speed => {
            let br = match a.bracket.as_deref().map(bracket).transpose() {
                Ok(b) => b,
                Err(x) => return invalid(x),
            };
            match speed_mode(&p, br) {
                Err(x) => invalid(x),
                Ok(r) if json => print_json(&r),
                Ok(r) => {
                    println!(
                        "speed mode at {:.1} kW: {:.2} kn without the kite, {:.2} kn with it",
                        r.engine_power_w / 1e3,
                        r.speed_without_kite_kn,
                        r.speed_with_kite_kn
                    );
                    for (i, it) in r.iterates.iter().enumerate() {
                        println!(
                            "  run {}: {:.3} kn  pull {:.1} kN  thrust {:.1} kN  resistance {:.1} kN  balance {:+.2} kN",
                            i + 1,
                            it.speed_m_s / KNOT_M_S,
                            it.forward_mean_n / 1e3,
                            it.thrust_n / 1e3,
                            it.resistance_n / 1e3,
                            it.balance_n / 1e3
                        );
                    }
                    ExitCode::SUCCESS
                }
            }
        }
    }
}

/// A report as the JSON the CLI prints.
fn print_json(r: &impl serde::Serialize) -> ExitCode {
    println!("{}", serde_json::to_string_pretty(r).expect("json"));
    ExitCode::SUCCESS
}
