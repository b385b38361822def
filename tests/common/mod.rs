//! What the CLI tests share: run the `kiteloop` binary of this build.
#![cfg(not(target_arch = "wasm32"))]
#![allow(dead_code)] // each test binary uses its own part

use std::process::Command;

/// Run `kiteloop args…`: (exit code, stdout, stderr).
pub fn kiteloop(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_kiteloop"))
        .args(args)
        .output()
        .expect("the kiteloop binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Run `kiteloop args…`, which must succeed, and read its stdout as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = kiteloop(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("the output is JSON")
}
