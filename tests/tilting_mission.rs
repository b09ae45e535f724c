//! Seed 003's tilting missions flown by HolocopterController and NmpcController, nominal and
//! under seed 003's d(t) (the flight: `common/tilting.rs`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::Disturbance;
use common::tilting::{H, fly};

/// Issue 19's bars, for either law: the reference's 15 deg of roll and pitch are held while
/// the position error RMS stays <= 5 cm nominal; the allocation clamps at most 1 % of the steps;
/// the NMPC falls back at most at 1 % of its solves.
/// - Nominal and under d(t): the attitude error stays below 0.5 deg (a law that ignored the roll
///   and pitch reference would be 15 deg off).
/// - d(t): sin(0.2 t) N on each axis is up to sqrt(3) N, a steady 0.13 m against the holocopter
///   law's 9 1/s^2 position gain on 1.5 kg: the error stays below 0.2 m.
/// - The constant wrench, 1 N per axis and 0.02 N m per axis, has no estimate to cancel it: the
///   holocopter law's steady offsets are sqrt(3) N / (1.5 kg 9 1/s^2) = 0.13 m and, in yaw,
///   0.02 N m / (0.055 kg m^2 36 1/s^2) = 0.58 deg; the bars are 0.2 m and 1 deg.
fn check(controller: &'static str) {
    for mission in ["tilting-square", "tilting-circle"] {
        for disturbance in Disturbance::ALL {
            let f = fly(controller, mission, disturbance, &mut |law, t| law.step(t, H));
            println!("{controller} {mission} {disturbance:?}: {f:?}");
            assert!(f.reference_tilt_deg > 14.9, "{mission}: {f:?}");
            assert!(
                f.saturated <= 0.01 && f.fallback_share <= 0.01,
                "{mission} {disturbance:?}: {f:?}"
            );
            let (position, attitude) = match disturbance {
                Disturbance::None => (f.rms <= 0.05, f.attitude_max_deg < 0.5),
                Disturbance::Sine => (f.max < 0.2, f.attitude_max_deg < 0.5),
                Disturbance::Constant => (f.max < 0.2, f.attitude_max_deg < 1.0),
            };
            assert!(position && attitude, "{controller} {mission} {disturbance:?}: {f:?}");
            if controller == "NmpcController" {
                // once when initialization ends, then every 10 ms sample of the 60 s from 0
                assert_eq!(f.solves, 6001, "{f:?}");
            }
        }
    }
}

#[test]
fn the_holocopter_law_holds_the_tilted_attitude_while_it_tracks_the_missions() {
    check("HolocopterController");
}

/// The NMPC against the holocopter law, the seed's comparison: under either disturbance the
/// NMPC re-plans from the disturbed state at every sample and its RMS error is at most half the
/// holocopter law's (seed 003: "the NMPC demonstrates greater robustness to the same
/// disturbance"); nominally it stays within 2 mm RMS, the seed's NMPC order (1e-3 m).
#[test]
fn the_nmpc_holds_the_tilted_attitude_while_it_tracks_the_missions() {
    check("NmpcController");
    for mission in ["tilting-square", "tilting-circle"] {
        let nominal = fly("NmpcController", mission, Disturbance::None, &mut |law, t| {
            law.step(t, H)
        });
        assert!(nominal.rms <= 0.002, "{mission}: {nominal:?}");
        for disturbance in [Disturbance::Sine, Disturbance::Constant] {
            let [nmpc, holocopter] = ["NmpcController", "HolocopterController"]
                .map(|law| fly(law, mission, disturbance, &mut |law, t| law.step(t, H)));
            assert!(
                nmpc.rms <= 0.5 * holocopter.rms,
                "{mission} {disturbance:?}: NMPC {nmpc:?} holocopter {holocopter:?}"
            );
        }
    }
}
