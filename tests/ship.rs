//! The ship at sea in the core: every preset flies, the paper preset is the defaults, and
//! every bad input names its field, value and range.

use kiteloop::sim::keys;
use kiteloop::sim::matrix::{MatrixSpec, WindMatrix};
use kiteloop::sim::ship::{similarity, speed_mode, Preset};
use kiteloop::sim::{Params, Simulation};

/// A preset's run shortened to 150 λ s (40 λ discarded): the same steps as a 150 s run of
/// the paper's kite.
fn short(preset: Preset) -> Params {
    let mut p = preset.params();
    let l = similarity::factor_of_area(p.kite.area_m2);
    p.sim.duration_s = 150.0 * l;
    p.sim.discard_s = 40.0 * l;
    p
}

#[test]
fn every_preset_flies_at_its_ship_speed() {
    for preset in Preset::ALL {
        let p = short(preset);
        let mut sim = Simulation::new(p.clone()).unwrap();
        let s = sim.run_to_end(|_| {}, |_| {});
        assert!(s.crashed.is_none(), "{preset:?}: {:?}", s.crashed);
        let loops = s.stats.as_ref().map_or(0, |st| st.cycles);
        assert!(loops >= 2, "{preset:?}: {loops} loops");
        let f = sim.towing().stats().unwrap().forward.mean_n;
        assert!(f > 0.0, "{preset:?} pulls the ship forward: {f}");
    }
}

#[test]
fn the_paper_preset_is_the_defaults_bit_for_bit() {
    assert_eq!(
        serde_json::to_string(&Preset::Paper.params()).unwrap(),
        serde_json::to_string(&Params::default()).unwrap()
    );
}

#[test]
fn bad_inputs_name_field_value_and_range() {
    let e = Preset::parse("titanic").unwrap_err();
    assert_eq!((e.key.as_str(), e.value.as_str()), ("preset", "titanic"));
    assert!(e.message.contains("allowed one of"), "{e}");

    let mut p = Params::default();
    for (key, v) in [
        ("ship.resistance_n", "0"),
        ("ship.resistance_speed_m_s", "-3"),
    ] {
        let e = keys::set_text(&mut p, key, v).unwrap_err();
        assert_eq!(e.key, key);
        assert!(e.message.contains("allowed (0,"), "{e}");
    }

    let header = "wind_speed_m_s,0,90\n";
    let e = WindMatrix::parse_csv(&format!("{header}6,0.3,0.3\n8,0.2,0.1\n")).unwrap_err();
    assert_eq!(e.key, "wind matrix sum");
    assert!(
        e.value.starts_with("0.9") && e.message.contains("allowed 1 ±"),
        "{e}"
    );
    let w = WindMatrix::parse_csv(&format!("{header}6,0.3,0.3\n8,0.2,0.2\n")).unwrap();
    let spec = MatrixSpec {
        speeds: MatrixSpec::parse_speeds("6:10:2").unwrap(),
        angles: MatrixSpec::parse_angles("0:90:2").unwrap(),
        best: None,
        directions: vec![kiteloop::sim::Direction::Down],
        ship_speed_m_s: 0.0,
    };
    let e = w.check_grid(&spec).unwrap_err();
    assert_eq!(
        (e.key.as_str(), e.value.as_str()),
        ("wind matrix speeds", "6 8")
    );
    assert!(e.message.contains("allowed 6 10"), "{e}");
}

#[test]
fn a_bracket_without_a_sign_change_is_refused() {
    // The 160 m² kite on Michael A at 1 and 2 m/s: the engine's thrust and the kite's pull
    // far exceed the hull's resistance at both ends.
    let mut p = short(Preset::MichaelA);
    p.sim.duration_s = 400.0;
    p.sim.discard_s = 150.0;
    let e = speed_mode(&p, Some((1.0, 2.0))).unwrap_err();
    assert_eq!(
        (e.key.as_str(), e.value.as_str()),
        ("speed bracket", "[1, 2] m/s")
    );
    assert!(
        e.message.contains("the same sign") && e.message.contains("allowed"),
        "{e}"
    );
}
