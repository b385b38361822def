//! The C reference (`benches/c/kite.c`, the straightforward program of issue 31's speed
//! comparison) against the Rust core on the paper's four cases (Table 4: centred and
//! off-centre by 20°, down- and up-loops, the seed model): the mean traction must agree
//! within 0.5 %.
//!
//! Both integrate the same model (docs/MODEL.md) by RK4 at 1 ms; the C program calls libm
//! afresh at every stage where the core shares and inlines its trigonometry
//! (`src/sim/fastmath.rs`), so they differ in the last bits of each step, and the limit cycle
//! makes that a difference in the fifth significant digit at most. The test compiles the C
//! program with the system's `cc` (`scripts/install-tools.sh` installs gcc): a machine
//! without a C compiler fails here, it does not skip.
//!
//! Every `cargo test` runs 100 s per case (70 s after the discard, about ten whole loops:
//! the phase average takes only whole loops); CI's study stage runs the full 1000 s of
//! Table 3 (`--ignored`).
#![cfg(not(target_arch = "wasm32"))]

mod fixtures;

use kiteloop::sim::study::paper_case;
use kiteloop::sim::{Direction, Model};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Agreement asked of the two means, %.
const TOLERANCE_PCT: f64 = 0.5;

/// Compile `benches/c/kite.c` with `cc -O2 … -lm` into a fresh temporary directory, named
/// by `tag` (the tests run in parallel, each with its own).
fn compile(tag: &str) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/c/kite.c");
    let dir =
        std::env::temp_dir().join(format!("kiteloop-c-reference-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let exe = dir.join("kite");
    let out = Command::new("cc")
        .args(["-O2", "-o"])
        .arg(&exe)
        .arg(&src)
        .arg("-lm")
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "no C compiler: `cc` failed to start ({e}). Install gcc \
                 (scripts/install-tools.sh does: apt-get install gcc)"
            )
        });
    assert!(
        out.status.success(),
        "cc -O2 {} -lm failed:\n{}",
        src.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    exe
}

/// The C program's `key value` line for `key`.
fn value(stdout: &str, key: &str) -> f64 {
    stdout
        .lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(' '))
        .unwrap_or_else(|| panic!("no `{key}` in the C program's output:\n{stdout}"))
        .trim()
        .parse()
        .expect("a number")
}

fn cross_check(duration_s: &str, discard_s: &str) {
    let exe = compile(duration_s);
    let base = fixtures::short(duration_s, discard_s, &[]);
    let mut report = String::new();
    let mut worst: f64 = 0.0;
    for off_centre in [false, true] {
        for dir in [Direction::Down, Direction::Up] {
            let p = paper_case(&base, off_centre, dir, Model::Seed);
            let rust = fixtures::flown(p.clone());
            let stats = rust.stats.expect("whole loops averaged");
            let out = Command::new(&exe)
                .arg(dir.as_str())
                .arg(p.path.offset_azimuth_deg.to_string())
                .args([duration_s, discard_s])
                .output()
                .expect("the compiled C program runs");
            let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
            assert!(
                out.status.success() && !stdout.contains("CRASHED"),
                "{stdout}"
            );
            let c = value(&stdout, "mean_traction_n");
            let dev = (c / stats.mean_n - 1.0) * 100.0;
            worst = worst.max(dev.abs());
            report += &format!(
                "{} {}: Rust {:.3} N over {} loops, C {c:.3} N over {} loops ({dev:+.1e} %)\n",
                if off_centre { "off-centre" } else { "centred" },
                dir.as_str(),
                stats.mean_n,
                stats.cycles,
                value(&stdout, "cycles"),
            );
        }
    }
    let _ = std::fs::remove_dir_all(exe.parent().expect("in its directory"));
    eprint!("{report}");
    assert!(worst < TOLERANCE_PCT, "worst {worst:.4} %:\n{report}");
}

#[test]
fn c_reference_agrees_on_the_papers_four_cases() {
    cross_check("100", "30");
}

#[test]
#[ignore = "4 × 1000 s in Rust and in C: CI's study stage runs it"]
fn c_reference_agrees_on_the_papers_four_cases_full_length() {
    cross_check("1000", "200");
}
