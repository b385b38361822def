//! The core's facts (the crash reasons, the study's findings with their evidence, the
//! down/up verdict) as the CLI prints them, pinned word for word: the verdict of each of
//! its branches, the six findings with both wordings of the mid-turn peak, the study's text,
//! `kiteloop compare`'s text (flown, with and without a crash) and the crash reasons of real
//! runs. The texts are the ones the core wrote when its facts were sentences.

mod fixtures;

use kiteloop::sim::compare::{verdict, CompareReport, Verdict};
use kiteloop::sim::report::RunReport;
use kiteloop::sim::study::{assemble, run_many, Evidence, StudyResult};
use kiteloop::sim::{compare, Crash, CrashReason, Params, PhaseStats, Simulation};

const VERDICTS: [&str; 10] = [
    "Not a single loop averaged in both directions yet: keep flying.",
    "Not a single loop averaged in both directions yet: keep flying.",
    "After 1 down-loops and 3 up-loops: too few loops to judge (two in each direction are needed); down-loops 1.700 kN, up-loops 1.702 kN.",
    "After 1 loop each: too few loops to judge (two in each direction are needed); down-loops 1.700 kN, up-loops 1.702 kN.",
    "After 10 loops each: down-loops and up-loops cannot be told apart yet (1.700 vs 1.702 kN, a difference of -0.12 % ± 0.25 %, within twice its uncertainty); their traction swings by 80 % vs 90 % of the mean.",
    "After 42 loops each: down-loops pull 0.293 % ± 0.029 % more than up-loops (1.711 vs 1.706 kN); their traction swings by 85 % vs 105 % of the mean.",
    "After 20 loops each: down-loops pull 0.2931 % ± 0.0083 % more than up-loops (1.711 vs 1.706 kN); its lines see an 8.0 % higher fatigue load (damage-equivalent load 0.540 vs 0.500 kN); their traction swings by 80 % vs 80 % of the mean.",
    "After 10 down-loops and 11 up-loops: up-loops pull 1.0000 % ± 0.0083 % more than down-loops (1.717 vs 1.700 kN); its lines see a 16.7 % lower fatigue load (damage-equivalent load 0.500 vs 0.600 kN); their traction swings by 80 % vs 90 % of the mean.",
    "After 2 loops each: up-loops pull 1.000000 % ± 0.000000 % more than down-loops (1.717 vs 1.700 kN); its lines see a 25.0 % higher fatigue load (damage-equivalent load 0.500 vs 0.400 kN); their traction swings by 80 % vs 90 % of the mean.",
    "After 2 loops each: up-loops pull 1.0000 % ± 0.0083 % more than down-loops (1.717 vs 1.700 kN); its lines see a 44.4 % lower fatigue load (damage-equivalent load 1.000 vs 1.800 kN); their traction swings by 80 % vs 90 % of the mean.",
];

const FINDINGS: [&str; 6] = [
    "mean traction: down-loop > up-loop, centred and off-centre",
    "swing: down-loop > up-loop, centred and off-centre",
    "centred gives about 10% (down) and 11% (up) more mean traction than off-centre",
    "maxima on the straight segments (40-60% and 90-10% of the period), minima in the turns",
    "centred down-loop shows a local maximum at mid-turn (25% of the period)",
    "off-centre: traction higher on the centre-to-edge leg than on the edge-to-centre leg",
];

const EVIDENCE_PEAK_DOWN: [&str; 6] = [
    "centred: down 1.869 kN vs up 1.809 kN (up-loop loss -3.22 %, paper −2.11 %); off-centre: down 1.679 vs up 1.632 kN (loss -2.80 %, paper −2.80 %)",
    "centred: down 0.998 kN (53.4 %) vs up 0.679 kN (37.5 %); off-centre: down 1.198 kN (71.3 %) vs up 1.118 kN (68.5 %)",
    "centred over off-centre: down +11.33 % (paper +10.07 %), up +10.85 % (paper +10.85 %); reproduced if each is within 3 points",
    "centred down: max at 99.5 %, min at 74.5 % (straight-segment mean 2.227 kN vs turns 1.631 kN); centred up: max at 99.5 %, min at 24.5 %",
    "centred down: peak at 25.5 %, 270 N prominent; centred up: no mid-turn peak (criterion: a local maximum in 15–35 % rising ≥ 0.5 % of the mean above the turn's lows on both sides, present for down and absent for up)",
    "centre-to-edge leg (90–10 %) vs edge-to-centre leg (45–65 %): down 2.133 vs 2.047 kN, up 2.056 vs 1.975 kN",
];

const EVIDENCE_PEAK_UP: [&str; 6] = [
    "centred: down 1.848 kN vs up 1.830 kN (up-loop loss -0.96 %, paper −2.11 %); off-centre: down 1.679 vs up 1.632 kN (loss -2.80 %, paper −2.80 %)",
    "centred: down 0.998 kN (54.0 %) vs up 0.679 kN (37.1 %); off-centre: down 1.198 kN (71.3 %) vs up 1.118 kN (68.5 %)",
    "centred over off-centre: down +10.07 % (paper +10.07 %), up +12.15 % (paper +10.85 %); reproduced if each is within 3 points",
    "centred down: max at 99.5 %, min at 24.5 % (straight-segment mean 2.227 kN vs turns 1.596 kN); centred up: max at 99.5 %, min at 74.5 %",
    "centred down: no mid-turn peak; centred up: peak at 25.5 %, 298 N prominent (criterion: a local maximum in 15–35 % rising ≥ 0.5 % of the mean above the turn's lows on both sides, present for down and absent for up)",
    "centre-to-edge leg (90–10 %) vs edge-to-centre leg (45–65 %): down 2.133 vs 2.047 kN, up 2.056 vs 1.975 kN",
];

const STUDY_TEXT: [&str; 2] = [
    "Table 4 (phase-averaged cable traction), paper vs kiteloop seed model; deviation in %\ncase                                  mean kN                 max kN                 min kN           amplitude kN      amplitude %   H-D mean   DEL kN\ncentred down-loop          1.848 1.869 (+1.2)     2.465 2.347 (-4.8)     1.424 1.349 (-5.3)     1.041 0.998 (-4.1)        56.3 53.4          -    0.500\ncentred up-loop            1.809 1.809 (-0.0)     2.232 2.148 (-3.7)     1.545 1.470 (-4.9)     0.687 0.679 (-1.2)        38.0 37.5          -    0.500\noff-centre down-loop       1.679 1.679 (+0.0)     2.280 2.278 (-0.1)     1.036 1.080 (+4.3)     1.244 1.198 (-3.7)        74.1 71.3          -    0.500\noff-centre up-loop         1.632 1.632 (-0.0)     2.185 2.191 (+0.3)     1.055 1.073 (+1.7)     1.130 1.118 (-1.1)        69.2 68.5          -    0.500\n\nFidelity target (mean within 3 %): 4 of 4 rows met.\n\nFindings of the paper:\n  [reproduced] mean traction: down-loop > up-loop, centred and off-centre\n        centred: down 1.869 kN vs up 1.809 kN (up-loop loss -3.22 %, paper −2.11 %); off-centre: down 1.679 vs up 1.632 kN (loss -2.80 %, paper −2.80 %)\n  [reproduced] swing: down-loop > up-loop, centred and off-centre\n        centred: down 0.998 kN (53.4 %) vs up 0.679 kN (37.5 %); off-centre: down 1.198 kN (71.3 %) vs up 1.118 kN (68.5 %)\n  [reproduced] centred gives about 10% (down) and 11% (up) more mean traction than off-centre\n        centred over off-centre: down +11.33 % (paper +10.07 %), up +10.85 % (paper +10.85 %); reproduced if each is within 3 points\n  [reproduced] maxima on the straight segments (40-60% and 90-10% of the period), minima in the turns\n        centred down: max at 99.5 %, min at 74.5 % (straight-segment mean 2.227 kN vs turns 1.631 kN); centred up: max at 99.5 %, min at 24.5 %\n  [reproduced] centred down-loop shows a local maximum at mid-turn (25% of the period)\n        centred down: peak at 25.5 %, 270 N prominent; centred up: no mid-turn peak (criterion: a local maximum in 15–35 % rising ≥ 0.5 % of the mean above the turn's lows on both sides, present for down and absent for up)\n  [reproduced] off-centre: traction higher on the centre-to-edge leg than on the edge-to-centre leg\n        centre-to-edge leg (90–10 %) vs edge-to-centre leg (45–65 %): down 2.133 vs 2.047 kN, up 2.056 vs 1.975 kN\n",
    "Table 4 (phase-averaged cable traction), paper vs kiteloop seed model; deviation in %\ncase                                  mean kN                 max kN                 min kN           amplitude kN      amplitude %   H-D mean   DEL kN\ncentred down-loop          1.848 1.848 (-0.0)     2.465 2.347 (-4.8)     1.424 1.349 (-5.3)     1.041 0.998 (-4.1)        56.3 54.0          -    0.500\ncentred up-loop            1.809 1.830 (+1.2)     2.232 2.148 (-3.7)     1.545 1.470 (-4.9)     0.687 0.679 (-1.2)        38.0 37.1          -    0.500\noff-centre down-loop       1.679 1.679 (+0.0)     2.280 2.278 (-0.1)     1.036 1.080 (+4.3)     1.244 1.198 (-3.7)        74.1 71.3          -    0.500\noff-centre up-loop         1.632 1.632 (-0.0)     2.185 2.191 (+0.3)     1.055 1.073 (+1.7)     1.130 1.118 (-1.1)        69.2 68.5          -    0.500\n\nFidelity target (mean within 3 %): 4 of 4 rows met.\n\nFindings of the paper:\n  [reproduced] mean traction: down-loop > up-loop, centred and off-centre\n        centred: down 1.848 kN vs up 1.830 kN (up-loop loss -0.96 %, paper −2.11 %); off-centre: down 1.679 vs up 1.632 kN (loss -2.80 %, paper −2.80 %)\n  [reproduced] swing: down-loop > up-loop, centred and off-centre\n        centred: down 0.998 kN (54.0 %) vs up 0.679 kN (37.1 %); off-centre: down 1.198 kN (71.3 %) vs up 1.118 kN (68.5 %)\n  [reproduced] centred gives about 10% (down) and 11% (up) more mean traction than off-centre\n        centred over off-centre: down +10.07 % (paper +10.07 %), up +12.15 % (paper +10.85 %); reproduced if each is within 3 points\n  [reproduced] maxima on the straight segments (40-60% and 90-10% of the period), minima in the turns\n        centred down: max at 99.5 %, min at 24.5 % (straight-segment mean 2.227 kN vs turns 1.596 kN); centred up: max at 99.5 %, min at 74.5 %\n  [NOT reproduced] centred down-loop shows a local maximum at mid-turn (25% of the period)\n        centred down: no mid-turn peak; centred up: peak at 25.5 %, 298 N prominent (criterion: a local maximum in 15–35 % rising ≥ 0.5 % of the mean above the turn's lows on both sides, present for down and absent for up)\n  [reproduced] off-centre: traction higher on the centre-to-edge leg than on the edge-to-centre leg\n        centre-to-edge leg (90–10 %) vs edge-to-centre leg (45–65 %): down 2.133 vs 2.047 kN, up 2.056 vs 1.975 kN\n",
];

const COMPARE_TEXT: [&str; 2] = [
    "                         down-loops     up-loops\nmean traction, kN             1.711        1.706\nmax traction, kN              2.664        2.943\nmin traction, kN              1.199        1.147\namplitude, %                   85.6        105.2\nperiod, s                      6.92         7.03\nDEL, kN                       1.076        1.309\nloops                             8            8\nmean forward, kN              1.570        1.567\nmean sideways, kN            -0.001       -0.001\nheeling moment, kN·m         -0.001       -0.001\nAfter 8 loops each: down-loops pull 0.2687 % ± 0.0015 % more than up-loops (1.711 vs 1.706 kN); its lines see a 17.8 % lower fatigue load (damage-equivalent load 1.076 vs 1.309 kN); their traction swings by 86 % vs 105 % of the mean.\n",
    "                         down-loops     up-loops\nmean traction, kN             0.000        1.642\nmax traction, kN              0.000        2.997\nmin traction, kN              0.000        0.268\namplitude, %                    0.0        166.2\nperiod, s                      0.00        17.81\nDEL, kN                       0.000        1.591\nloops                             0            2\nmean forward, kN              0.000        1.349\nmean sideways, kN             0.000        0.000\nheeling moment, kN·m          0.000        0.000\nthe down-loop run crashed at 18.1 s: the kite left the upper hemisphere (colatitude 90.0° ≥ 90°)\nNot a single loop averaged in both directions yet: keep flying.\n",
];

const PENDULUM_CRASHES: [&str; 2] = [
    "kite crashed at t = 5.375 s: the kite left the upper hemisphere (colatitude 90.0° ≥ 90°)",
    "kite crashed at t = 5.370 s: the kite hit the water (height -0.10 m)",
];

const START_CRASH: &str =
    "kite crashed at t = 0.000 s: at the start: the traction became non-finite";

fn stats(mean: f64, se: f64, amp: f64, cycles: usize, del: f64) -> PhaseStats {
    PhaseStats {
        mean_n: mean,
        max_n: mean,
        min_n: mean,
        amplitude_n: 0.0,
        amplitude_pct: amp,
        period_s: 10.0,
        cycles,
        loop_mean_sd_n: se * (cycles as f64).sqrt(),
        standard_error_n: se,
        del_n: del,
        rainflow_cycles: 0.0,
    }
}

/// A verdict of each branch: no loops in one direction (either), too few loops (unequal
/// and equal counts), undecided, down pulls more (without and with fatigue loads), up pulls
/// more (unequal counts; six decimals; a lower fatigue load).
fn verdicts() -> Vec<Verdict> {
    vec![
        verdict(None, Some(&stats(1702.0, 0.0, 90.0, 3, 0.0))),
        verdict(Some(&stats(1702.0, 0.0, 90.0, 3, 0.0)), None),
        verdict(
            Some(&stats(1700.0, 0.0, 80.0, 1, 0.0)),
            Some(&stats(1702.0, 0.0, 90.0, 3, 0.0)),
        ),
        verdict(
            Some(&stats(1700.0, 0.0, 80.0, 1, 0.0)),
            Some(&stats(1702.0, 0.0, 90.0, 1, 0.0)),
        ),
        verdict(
            Some(&stats(1700.0, 3.0, 80.0, 10, 0.0)),
            Some(&stats(1702.0, 3.0, 90.0, 10, 0.0)),
        ),
        verdict(
            Some(&stats(1711.0, 0.3, 85.2, 42, 0.0)),
            Some(&stats(1706.0, 0.4, 104.9, 42, 0.0)),
        ),
        verdict(
            Some(&stats(1711.0, 0.1, 80.0, 20, 540.0)),
            Some(&stats(1706.0, 0.1, 80.0, 20, 500.0)),
        ),
        verdict(
            Some(&stats(1700.0, 0.1, 80.0, 10, 600.0)),
            Some(&stats(1717.0, 0.1, 90.0, 11, 500.0)),
        ),
        verdict(
            Some(&stats(1700.0, 1e-6, 80.0, 2, 400.0)),
            Some(&stats(1717.0, 1e-6, 90.0, 2, 500.0)),
        ),
        verdict(
            Some(&stats(1700.0, 0.1, 80.0, 2, 1800.0)),
            Some(&stats(1717.0, 0.1, 90.0, 2, 1000.0)),
        ),
    ]
}

/// A phase curve of 100 bins: highest on the straights (0 %, 50 %), lowest in the turns,
/// with an optional bump at mid-turn (25 %).
fn curve(mean: f64, swing: f64, bump: f64) -> Vec<f64> {
    (0..100)
        .map(|i| {
            let x = i as f64 + 0.5;
            mean + swing * (4.0 * std::f64::consts::PI * x / 100.0).cos()
                + bump * (-((x - 25.0) / 3.0).powi(2)).exp()
        })
        .collect()
}

fn run(direction: &str, c: Vec<f64>) -> RunReport {
    let n = c.len() as f64;
    let mean = c.iter().sum::<f64>() / n;
    let max = c.iter().cloned().fold(f64::MIN, f64::max);
    let min = c.iter().cloned().fold(f64::MAX, f64::min);
    RunReport {
        model: "seed".into(),
        direction: direction.into(),
        mean_traction_n: mean,
        max_traction_n: max,
        min_traction_n: min,
        amplitude_n: max - min,
        amplitude_pct: (max - min) / mean * 100.0,
        period_s: 10.0,
        cycles: 40,
        standard_error_n: 0.5,
        del_n: 500.0,
        rainflow_cycles: 80.0,
        crashed: None,
        tracking_rms_m: None,
        phase_curve_n: c,
        phase_spread_n: Vec::new(),
        steps: 0,
        sim_time_s: 0.0,
        wall_time_s: 0.0,
        changed: Default::default(),
        towing: Default::default(),
    }
}

/// A study assembled by the core from made-up runs (`bumps`: the centred down- and
/// up-loops' mid-turn bumps, N).
fn study(bumps: (f64, f64)) -> StudyResult {
    let case = |case: &str, dir: &str, c| kiteloop::sim::study::CaseResult {
        case: case.into(),
        run: run(dir, c),
    };
    assemble(vec![
        case("centred", "down", curve(1848.0, 500.0, bumps.0)),
        case("centred", "up", curve(1809.0, 340.0, bumps.1)),
        case("off-centre", "down", curve(1679.0, 600.0, 0.0)),
        case("off-centre", "up", curve(1632.0, 560.0, 0.0)),
    ])
}

/// An 80 s run, 20 s discarded, with `sets` set.
fn short(sets: &[(&str, &str)]) -> Params {
    fixtures::short("80", "20", sets)
}

fn compare_text(sets: &[(&str, &str)]) -> String {
    let runs = compare::directions(&short(sets));
    let [d, u]: [RunReport; 2] = run_many(&runs, 1, |_| {}).unwrap().try_into().unwrap();
    CompareReport::new(d, u).to_text()
}

/// Two pendulums (no aerodynamics): one leaves the upper hemisphere, one (attached at the
/// water line) hits the water.
fn crashes() -> Vec<kiteloop::sim::Crash> {
    ["1", "0"]
        .map(|attach| {
            let mut sim = Simulation::new(short(&[
                ("sim.aerodynamics", "false"),
                ("sim.dt_s", "0.005"),
                ("ship.attach_height_m", attach),
            ]))
            .unwrap();
            sim.run_for(60.0, |_| {}).unwrap_err()
        })
        .to_vec()
}

/// The verdict's English.
fn verdict_en(v: &Verdict) -> String {
    v.english()
}

/// A finding's statement and evidence in English.
fn finding_en(f: &kiteloop::sim::study::Finding) -> (String, String) {
    (f.finding().english().to_string(), f.evidence.english())
}

#[test]
fn the_verdict_of_every_branch_keeps_its_english() {
    let got: Vec<String> = verdicts().iter().map(verdict_en).collect();
    assert_eq!(got, VERDICTS);
}

#[test]
fn the_findings_and_their_evidence_keep_their_english() {
    for (bumps, evidence, text) in [
        ((400.0, 0.0), EVIDENCE_PEAK_DOWN, STUDY_TEXT[0]),
        ((0.0, 400.0), EVIDENCE_PEAK_UP, STUDY_TEXT[1]),
    ] {
        let s = study(bumps);
        let (f, e): (Vec<String>, Vec<String>) = s.findings.iter().map(finding_en).unzip();
        assert_eq!(f, FINDINGS);
        assert_eq!(e, evidence);
        assert_eq!(s.to_text(), text);
    }
}

#[test]
fn kiteloop_compare_keeps_its_text() {
    assert_eq!(compare_text(&[]), COMPARE_TEXT[0]);
    // A figure too wide to follow: the down-loops crash, no verdict yet.
    assert_eq!(compare_text(&[("path.width_deg", "110")]), COMPARE_TEXT[1]);
    // The CLI prints the same.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_kiteloop"))
        .args([
            "compare",
            "--set",
            "sim.duration_s=80",
            "--set",
            "sim.discard_s=20",
        ])
        .output()
        .expect("the CLI runs");
    assert_eq!(String::from_utf8_lossy(&out.stdout), COMPARE_TEXT[0]);
}

#[test]
fn real_crashes_keep_their_english() {
    let got: Vec<String> = crashes().iter().map(|c| c.to_string()).collect();
    assert_eq!(got, PENDULUM_CRASHES);
    // A line of (almost) no length: the traction is not finite from the start.
    let sim = Simulation::new(short(&[("cable.length_m", "1e-300")])).unwrap();
    let c = sim.crashed().expect("an unusable start");
    assert_eq!(c.to_string(), START_CRASH);
}

#[test]
fn every_crash_reason_keeps_its_english() {
    // The reasons no real run above reaches, as the core wrote them, and the numbers'
    // decimals (a height of −4 mm rounds to a zero, written without a sign).
    let cases = [
        (
            CrashReason::NonFiniteState,
            "the state became non-finite (numerical blow-up)",
        ),
        (
            CrashReason::HitWater { height_m: -0.004 },
            "the kite hit the water (height 0.00 m)",
        ),
        (
            CrashReason::LeftHemisphere {
                colatitude_deg: 90.04,
            },
            "the kite left the upper hemisphere (colatitude 90.0° ≥ 90°)",
        ),
        (
            CrashReason::OverZenith,
            "the kite passed over the zenith (colatitude ≤ 0°)",
        ),
        (
            CrashReason::NonFiniteTraction,
            "the traction became non-finite",
        ),
    ];
    for (reason, english) in cases {
        assert_eq!(reason.english(), english);
        let at_start = Crash {
            time_s: 0.0,
            at_start: true,
            reason,
        };
        assert_eq!(
            at_start.reason_english(),
            format!("at the start: {english}")
        );
    }
}

#[test]
fn a_crash_is_data_in_its_json_with_its_english_beside() {
    for c in crashes() {
        let v = serde_json::to_value(&c).unwrap();
        assert_eq!(v["reason"], c.reason_english().as_str());
        assert_eq!(v["at_start"], false);
        let kind = v["kind"].as_str().unwrap();
        assert!(["left_hemisphere", "hit_water"].contains(&kind), "{v}");
        let back: Crash = serde_json::from_value(v).unwrap();
        assert_eq!(back, c);
    }
}

#[test]
fn findings_and_the_verdict_are_data_in_their_json_with_their_english_beside() {
    let s = study((400.0, 0.0));
    let v = serde_json::to_value(&s).unwrap();
    let f = v["findings"].as_array().unwrap();
    assert_eq!(f.len(), 6);
    for (j, (f, e)) in f.iter().zip(FINDINGS.iter().zip(EVIDENCE_PEAK_DOWN)) {
        assert_eq!(
            (j["finding"].as_str(), j["evidence"].as_str()),
            (Some(*f), Some(e))
        );
        assert_eq!(j["reproduced"], true);
    }
    assert_eq!(f[0]["numbers"]["finding"], "down_pulls_more");
    let Evidence::MidTurnPeak { centred } = &s.findings[4].evidence else {
        panic!("the fifth finding is the mid-turn peak");
    };
    let peak = centred.down.expect("the down-loops' bump");
    assert_eq!(
        f[4]["numbers"]["centred"]["down"]["phase_pct"],
        peak.phase_pct
    );
    assert!(f[4]["numbers"]["centred"]["up"].is_null());
    let runs = compare::directions(&short(&[]));
    let [d, u]: [RunReport; 2] = run_many(&runs, 1, |_| {}).unwrap().try_into().unwrap();
    let r = CompareReport::new(d, u);
    let j = serde_json::to_value(&r).unwrap();
    assert_eq!(j["verdict"], r.judged().english().as_str());
    assert_eq!(j["outcome"]["kind"], "pulls");
    assert_eq!(j["outcome"]["winner"], "down");
}
