//! The pinned-fingerprint check the core's tests share (natively and under wasm32, so it
//! lives apart from `tests/common`, which runs the CLI binary). A test file that uses it also
//! declares `mod fixtures`.

use kiteloop::sim::study::fingerprint;
use kiteloop::sim::Params;

/// Fly `p` for its 10⁶ steps without a crash and compare its fingerprint (the mean's bits,
/// the phase curve's hash) with the pinned pair; the failure message gives the new values
/// to re-pin from.
pub fn assert_pinned(p: Params, mean_bits: u64, curve_hash: u64) {
    let s = crate::fixtures::flown(p);
    assert_eq!(s.steps, 1_000_000);
    let f = fingerprint(&s);
    let mean = s.stats.as_ref().map_or(0.0, |st| st.mean_n);
    assert_eq!(
        (f.mean_bits, f.curve_hash),
        (mean_bits, curve_hash),
        "mean {mean} N = {:#018x}, curve hash {:#018x}",
        f.mean_bits,
        f.curve_hash
    );
}
