//! Property tests (proptest) of the core's invariants over random inputs.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec3;
use kiteloop::sim::keys::{self, specs, Kind};
use kiteloop::sim::physics::{aero_force, local_triad, transverse_axis, wrap_angle};
use kiteloop::sim::Params;
use proptest::prelude::*;

proptest! {
    #[test]
    fn wrap_angle_lands_in_range_and_keeps_the_angle(a in -100.0f64..100.0) {
        let w = wrap_angle(a);
        prop_assert!(w > -std::f64::consts::PI - 1e-12 && w <= std::f64::consts::PI + 1e-12);
        prop_assert!((w.sin() - a.sin()).abs() < 1e-9 && (w.cos() - a.cos()).abs() < 1e-9);
    }

    #[test]
    fn transverse_axis_is_a_unit_vector_perpendicular_to_the_apparent_wind(
        wr in 0.0f64..15.0, wp in -40.0f64..40.0, wt in -40.0f64..40.0, roll in -0.5f64..0.5,
    ) {
        prop_assume!(wp.hypot(wt) > 1.0 && wr.abs() * roll.tan().abs() < 0.9 * wp.hypot(wt));
        let wa = DVec3::new(wr, wp, wt);
        let et = transverse_axis(wa, roll.sin_cos());
        prop_assert!((et.length() - 1.0).abs() < 1e-9);
        prop_assert!(et.dot(wa).abs() < 1e-9 * wa.length());
        // Lift is perpendicular to the apparent wind and has magnitude ½ρA C_L |w_a|².
        let (lift, _) = aero_force(1.0, wa, wa.length(), et, 1.0, 0.0);
        prop_assert!(lift.dot(wa).abs() < 1e-6 * wa.length_squared());
        prop_assert!((lift.length() - wa.length_squared()).abs() < 1e-9 * wa.length_squared());
    }

    #[test]
    fn triad_is_orthonormal_everywhere(t in 0.01f64..3.13, p in -3.2f64..3.2) {
        let [er, ep, et] = local_triad(t, p);
        prop_assert!((er.cross(ep) - et).length() < 1e-12);
        prop_assert!(er.dot(ep).abs() < 1e-12 && (et.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn every_real_key_accepts_its_range_and_rejects_outside(i in 0usize..64, f in 0.0f64..1.0) {
        let reals: Vec<_> = specs().iter().filter(|s| matches!(s.kind, Kind::Real { .. })).collect();
        let s = reals[i % reals.len()];
        let Kind::Real { lo, hi, .. } = s.kind else { unreachable!() };
        let inside = lo + (hi - lo) * (0.001 + 0.998 * f);
        let mut p = Params::default();
        prop_assert!(keys::set_text(&mut p, s.key, &inside.to_string()).is_ok(), "{} = {inside}", s.key);
        let back: f64 = keys::get_text(&p, s.key).unwrap().parse().unwrap();
        prop_assert_eq!(back, inside);
        let outside = hi + 1.0 + f * hi.abs();
        let mut q = Params::default();
        let e = keys::set_text(&mut q, s.key, &outside.to_string()).unwrap_err();
        prop_assert!(e.to_string().contains(s.key));
        prop_assert_eq!(q, Params::default());
    }
}
