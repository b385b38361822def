//! What every subcommand shares: the parameters from `--config` and `--set` (one namespace of
//! dotted keys, `kiteloop params` lists them), the exit code of a refused input, and the
//! progress bar of a long run.

use kiteloop::sim::keys;
use kiteloop::sim::ship::Preset;
use kiteloop::sim::Params;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Refuse an input: its message on stderr, exit status 2.
pub(crate) fn invalid(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("kiteloop: invalid input: {msg}");
    ExitCode::from(2)
}

/// The parameters a subcommand flies from: `--preset`, `--config` on top, `--set` on top.
#[derive(clap::Args, Debug, Clone, Default)]
pub(crate) struct ParamArgs {
    /// Start from a preset: paper (the defaults), dadd, beluga, michael-a, skysails-320
    /// (docs/MODEL.md, "Presets"); --config and --set apply on top.
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// JSON config file (nested groups or dotted keys; see `kiteloop params`), on top of
    /// the preset.
    #[arg(long, value_name = "FILE.json")]
    pub config: Option<PathBuf>,
    /// Override one parameter (repeatable); a key the command itself varies or chooses is
    /// refused.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

impl ParamArgs {
    /// The parameters these arguments give ([`build_params`]).
    pub(crate) fn params(&self) -> Result<Params, String> {
        build_params(self.preset.as_deref(), self.config.as_ref(), &self.set)
    }
}

/// The parameters of `--preset`, then `--config` on top, then every `--set` on top.
pub(crate) fn build_params(
    preset: Option<&str>,
    config: Option<&PathBuf>,
    set: &[String],
) -> Result<Params, String> {
    let mut p = match preset {
        Some(name) => Preset::parse(name).map_err(|e| e.to_string())?.params(),
        None => Params::default(),
    };
    if let Some(f) = config {
        let text =
            std::fs::read_to_string(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        let file = |e: String| format!("{}: {e}", f.display());
        if preset.is_none() {
            p = keys::params_from_json_str(&text).map_err(|e| file(e.to_string()))?;
        } else {
            let v: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| file(format!("invalid JSON: {e}")))?;
            keys::apply_json(&mut p, &v).map_err(|e| file(e.to_string()))?;
        }
    }
    apply_sets(&mut p, set)?;
    keys::validate(&p).map_err(|e| e.to_string())?;
    Ok(p)
}

pub(crate) fn apply_sets(p: &mut Params, set: &[String]) -> Result<(), String> {
    let mut errs = Vec::new();
    for kv in set {
        match kv.split_once('=') {
            Some((k, v)) => {
                if let Err(e) = keys::set_text(p, k.trim(), v) {
                    errs.push(e.to_string());
                }
            }
            None => errs.push(format!("--set {kv}: expected KEY=VALUE")),
        }
    }
    if errs.is_empty() {
        Ok(())
    } else {
        Err(errs.join("\n"))
    }
}

/// A progress bar on stderr, shown only on a terminal and only after one second.
pub(crate) struct Progress {
    start: Instant,
    bar: Option<indicatif::ProgressBar>,
    tty: bool,
    label: String,
}

impl Progress {
    pub(crate) fn new(label: &str) -> Self {
        Self {
            start: Instant::now(),
            bar: None,
            tty: std::io::stderr().is_terminal(),
            label: label.into(),
        }
    }
    pub(crate) fn set(&mut self, fraction: f64) {
        if !self.tty || self.start.elapsed() < Duration::from_secs(1) {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let b = indicatif::ProgressBar::new(1000);
            b.set_style(
                indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent:>3}% eta {eta}")
                    .expect("template")
                    .progress_chars("=> "),
            );
            b.set_message(self.label.clone());
            b
        });
        bar.set_position((fraction * 1000.0) as u64);
    }
    pub(crate) fn finish(self) {
        if let Some(b) = self.bar {
            b.finish_and_clear();
        }
    }
}

/// Run `work` with a progress callback usable from several threads.
pub(crate) fn with_progress<T>(label: &str, work: impl FnOnce(&(dyn Fn(f64) + Sync)) -> T) -> T {
    let progress = std::sync::Mutex::new(Progress::new(label));
    let out = work(&|f| {
        if let Ok(mut p) = progress.lock() {
            p.set(f)
        }
    });
    if let Ok(p) = progress.into_inner() {
        p.finish();
    }
    out
}
