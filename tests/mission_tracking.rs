//! Seed 003's co-planar missions flown through the FMI 3 C functions in-process:
//! MissionTrajectory's reference into a tracking-family member, its rotor commands into the
//! Quadrotor (motor lag, 2 ms exchange), the plant's state back (Co-Simulation), nominal, under
//! seed 003's d(t) = sin(0.2 t) N on each force component (held over each step) and under a
//! constant wrench.
//! Every member is stable on both missions; the errors are printed for docs/mission-bench.md.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{Disturbance, Fmu3, REFERENCE, VEHICLE_STATE, Value};
use quadfmu::fmi::types::Status;

const H: f64 = 0.002;

/// The tracking family's members.
const MEMBERS: [&str; 6] = [
    "HierarchicalTracker",
    "BacksteppingTracker",
    "AsmcTracker",
    "GeometricTracker",
    "PassivityTracker",
    "CascadeTracker",
];

/// What a mission flight saw.
#[derive(Debug)]
struct Flight {
    /// RMS and largest position error over the whole mission [m].
    rms: f64,
    max: f64,
    /// Largest tilt of the body from level [deg].
    max_tilt_deg: f64,
    /// Position error at the end of the dead time [m].
    final_error: f64,
    /// Total variation of the roll and pitch torque commands per second of flight [N m/s]:
    /// the chattering measure.
    torque_variation: f64,
    /// AsmcTracker: its largest and smallest bound estimate at the end (0 for other laws).
    bounds: (f64, f64),
    /// RMS of the attitude error (roll, pitch and yaw against the law's desired ZYX angles)
    /// over the whole mission [deg].
    attitude_rms_deg: f64,
    /// RMS of the extended state observer's estimate error |D_hat - D| [rad/s^2] (0 without a
    /// lumped disturbance).
    eso_error_rms: f64,
}

/// Which estimator the law runs.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Estimator {
    None,
    /// Seed 001's wrench estimator.
    Wrench,
    /// Seed 002's extended state observer.
    Eso,
}

/// A disturbance on the plant, set before each step from the time and the law's commands.
trait Disturb: Copy {
    /// Sets the plant's force_ext/torque_ext for time `t`; returns the lumped angular
    /// acceleration disturbance D it makes [rad/s^2] (none: None).
    fn apply(self, plant: &Fmu3, tracker: &Fmu3, t: f64) -> Option<[f64; 3]>;
}

impl Disturb for Disturbance {
    fn apply(self, plant: &Fmu3, _tracker: &Fmu3, t: f64) -> Option<[f64; 3]> {
        Disturbance::apply(self, plant, t);
        None
    }
}

/// Seed 002's lumped attitude disturbance (section 4.3: "constant biases, sinusoidal terms, and
/// time-varying components related to the control input"), as an angular acceleration
/// D = b + a sin(w t) + c J^-1 tau_cmd about the body axes, applied as the body torque J D
/// (torque_ext): b = (2, -2, 0.5) rad/s^2, a = (3, 3, 1) rad/s^2 at w = 1 rad/s, and c = -0.2
/// (a fifth of the commanded torque lost: the input-dependent term), all our choices (the seed
/// gives no numbers). The commanded torque is the law's output held from the last step.
#[derive(Clone, Copy, Debug)]
struct Lumped;

impl Lumped {
    const BIAS: [f64; 3] = [2.0, -2.0, 0.5];
    const AMPLITUDE: [f64; 3] = [3.0, 3.0, 1.0];
    const FREQUENCY: f64 = 1.0;
    const INPUT_GAIN: f64 = -0.2;
}

impl Disturb for Lumped {
    fn apply(self, plant: &Fmu3, tracker: &Fmu3, t: f64) -> Option<[f64; 3]> {
        let mut d = [0.0; 3];
        for (k, axis) in ["x", "y", "z"].into_iter().enumerate() {
            let inertia = plant.get(["Ixx", "Iyy", "Izz"][k]);
            let commanded = tracker.get(&format!("torque_{axis}"));
            d[k] = Self::BIAS[k]
                + Self::AMPLITUDE[k] * (Self::FREQUENCY * t).sin()
                + Self::INPUT_GAIN * commanded / inertia;
            assert_eq!(plant.set(&format!("torque_ext_{axis}"), inertia * d[k]), Status::OK);
        }
        Some(d)
    }
}

/// Roll, pitch and yaw (ZYX) of the plant's attitude [rad].
fn euler_angles(plant: &Fmu3) -> [f64; 3] {
    let [w, x, y, z] = ["qw", "qx", "qy", "qz"].map(|n| plant.get(n));
    [
        (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y)),
        (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin(),
        (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z)),
    ]
}

/// The angle `a` wrapped to (-pi, pi].
fn wrapped(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

/// Flies `mission` with tracking law `law` and its `gains` under `disturbance`, the wrench
/// estimator on when `estimator`.
fn fly(
    mission: &'static str,
    law: &'static str,
    disturbance: impl Disturb,
    estimator: Estimator,
    gains: &[(&str, f64)],
) -> Flight {
    let (plant, tracker, source) = (
        Fmu3::of("Quadrotor", true),
        Fmu3::of(law, true),
        Fmu3::of("MissionTrajectory", true),
    );
    assert_eq!(source.set_value("mission", &Value::Text(mission)), Status::OK);
    // the mission starts at rest 1 m up at the origin, heading east
    for fmu in [&plant, &tracker] {
        assert_eq!(fmu.set("z", 1.0), Status::OK);
    }
    assert_eq!(
        tracker.set_flag("wrench_estimator", estimator == Estimator::Wrench),
        Status::OK
    );
    assert_eq!(tracker.set_flag("eso", estimator == Estimator::Eso), Status::OK);
    for (name, value) in gains {
        assert_eq!(tracker.set(name, *value), Status::OK, "{name}");
    }
    for fmu in [&plant, &tracker, &source] {
        fmu.initialize();
    }
    let end = source.get("mission_end");
    let steps = (end / H).round() as usize;
    let (mut sum, mut max, mut max_tilt) = (0.0, 0.0_f64, 0.0_f64);
    let mut error = 0.0;
    let (mut variation, mut last) = (0.0, None::<[f64; 2]>);
    let (mut attitude_sum, mut eso_sum) = (0.0, 0.0);
    for k in 0..steps {
        let t = k as f64 * H;
        for name in VEHICLE_STATE {
            assert_eq!(tracker.set(name, plant.get(name)), Status::OK);
        }
        for name in REFERENCE {
            assert_eq!(tracker.set(name, source.get(name)), Status::OK);
        }
        for i in 1..=4 {
            let name = format!("rotor_speed_cmd_{i}");
            assert_eq!(plant.set(&name, tracker.get(&name)), Status::OK);
        }
        if let Some(d) = disturbance.apply(&plant, &tracker, t) {
            let estimate = ["x", "y", "z"].map(|a| tracker.get(&format!("eso_disturbance_{a}")));
            eso_sum += (0..3).map(|k| (estimate[k] - d[k]).powi(2)).sum::<f64>();
        }
        let eta = euler_angles(&plant);
        let desired = ["roll_des", "pitch_des", "yaw_des"].map(|n| tracker.get(n));
        attitude_sum += (0..3).map(|k| wrapped(eta[k] - desired[k]).powi(2)).sum::<f64>();
        let e = [
            source.get("ref_x") - plant.get("x"),
            source.get("ref_y") - plant.get("y"),
            source.get("ref_z") - plant.get("z"),
        ];
        error = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        sum += error * error;
        max = max.max(error);
        // the body z axis's vertical component is 1 - 2 (qx^2 + qy^2)
        let (qx, qy) = (plant.get("qx"), plant.get("qy"));
        max_tilt = max_tilt.max((1.0 - 2.0 * (qx * qx + qy * qy)).clamp(-1.0, 1.0).acos().to_degrees());
        let torque = [tracker.get("torque_x"), tracker.get("torque_y")];
        if let Some([x, y]) = last {
            variation += (torque[0] - x).abs() + (torque[1] - y).abs();
        }
        last = Some(torque);
        for fmu in [&source, &tracker, &plant] {
            assert_eq!(fmu.step(t, H), Status::OK, "{} at {t}: {:?}", fmu.model, fmu.errors());
        }
    }
    Flight {
        rms: (sum / steps as f64).sqrt(),
        max,
        max_tilt_deg: max_tilt,
        final_error: error,
        torque_variation: variation / end,
        bounds: if law == "AsmcTracker" {
            let b = ["x", "y", "z", "roll", "pitch", "yaw"].map(|a| tracker.get(&format!("asmc_theta_{a}")));
            (
                b.iter().copied().fold(f64::MIN, f64::max),
                b.iter().copied().fold(f64::MAX, f64::min),
            )
        } else {
            (0.0, 0.0)
        },
        attitude_rms_deg: (attitude_sum / steps as f64).sqrt().to_degrees(),
        eso_error_rms: (eso_sum / steps as f64).sqrt(),
    }
}

/// Every member flies both co-planar missions, nominal, disturbed, and disturbed with the
/// wrench estimator on. Stable: the tilt stays below the 35 deg bar and the error bounded, below
/// 1 m: sin(0.2 t) N on each axis is up to sqrt(3) N = 1.15 m/s^2 on the 1.5 kg vehicle, a
/// steady 0.51 m against the 2.25 1/s^2 position gain of most members (0.77 m against the
/// passivity law's 1.5). Nominal, 10 s of dead time bring the vehicle to within 1 mm of the end
/// point (double poles at 1.5 rad/s decay by e^-15 in 10 s); the estimator (10 rad/s poles
/// against a 0.2 rad/s disturbance) removes at least 3/4 of the RMS error the disturbance adds.
#[test]
fn every_member_flies_the_coplanar_missions_nominal_and_disturbed() {
    for mission in ["coplanar-square", "coplanar-circle"] {
        for law in MEMBERS {
            let nominal = fly(mission, law, Disturbance::None, Estimator::None, &[]);
            let disturbed = fly(mission, law, Disturbance::Sine, Estimator::None, &[]);
            let estimated = fly(mission, law, Disturbance::Sine, Estimator::Wrench, &[]);
            println!(
                "{mission} {law}:\n  nominal   {nominal:?}\n  disturbed {disturbed:?}\n  disturbed, estimator {estimated:?}"
            );
            for f in [&nominal, &disturbed, &estimated] {
                assert!(f.max < 1.0 && f.max_tilt_deg < 35.0, "{mission} {law}: {f:?}");
            }
            assert!(nominal.final_error < 1e-3, "{mission} {law}: {nominal:?}");
            // the estimator removes at least 3/4 of the error the disturbance adds
            let bar = nominal.rms + 0.25 * (disturbed.rms - nominal.rms);
            assert!(estimated.rms < bar, "{mission} {law}: {estimated:?} vs {disturbed:?}");
        }
    }
}

/// The constant-wrench case (1 N on each force axis, 0.02 N m about each body axis): every
/// member is stable (the same bars as under d(t); a constant wrench of that size is the peak
/// of d(t)), and with the wrench estimator the error at the end of the dead time is below
/// 1 cm: the estimator converges on a constant wrench (10 rad/s poles, 10 s of dead time), so
/// what is left is the members' nominal error, below 1 mm (the test above).
#[test]
fn every_member_flies_the_coplanar_missions_under_a_constant_wrench() {
    for mission in ["coplanar-square", "coplanar-circle"] {
        for law in MEMBERS {
            let plain = fly(mission, law, Disturbance::Constant, Estimator::None, &[]);
            let estimated = fly(mission, law, Disturbance::Constant, Estimator::Wrench, &[]);
            println!("{mission} {law}, constant wrench:\n  {plain:?}\n  estimator {estimated:?}");
            for f in [&plain, &estimated] {
                assert!(f.max < 1.0 && f.max_tilt_deg < 35.0, "{mission} {law}: {f:?}");
            }
            assert!(estimated.final_error < 0.01, "{mission} {law}: {estimated:?}");
        }
    }
}

/// The seed's own ASMC gains (lambda_L = k_L = diag(20, 20, 50)) with the defaults' attitude
/// loop, on the plant with motor lag and the 2 ms hold: a 20 rad/s position loop over a
/// 12 rad/s attitude loop cannot hold (measured: the tilt runs into the laws' 45 deg guard and
/// the vehicle leaves the square by metres), which is why the defaults are retuned.
#[test]
fn the_seeds_asmc_gains_on_this_plant() {
    let seed = [
        ("asmc_lambda_xy", 20.0),
        ("asmc_k_xy", 20.0),
        ("asmc_lambda_z", 50.0),
        ("asmc_k_z", 50.0),
    ];
    for disturbed in [false, true] {
        let disturbance = if disturbed {
            Disturbance::Sine
        } else {
            Disturbance::None
        };
        let f = fly("coplanar-square", "AsmcTracker", disturbance, Estimator::None, &seed);
        println!("coplanar-square AsmcTracker, the seed's gains, disturbed {disturbed}: {f:?}");
        assert!(f.max > 1.0 && f.max_tilt_deg > 35.0, "{f:?}");
    }
}

/// Chattering: with the seed's Gamma = 0.001 the bounds stay ~1e-4 and the switching term is
/// invisible; raised to Gamma = 1 (bounds of ~0.1-1 m/s^2 within the mission under d(t)), the
/// seed's pure sign (phi = 0) switches the commanded tilt at the 2 ms sample rate, and the
/// boundary layer phi = 0.05 removes most of it. Measured as the total variation of the roll and
/// pitch torque commands per second, printed for docs/tracking-family.md; the layer must at
/// least halve it. With Gamma = 1 the bounds grow (above 0.01, within the caps 1 m/s^2 and
/// 5 rad/s^2, never below 0) and at least halve the disturbed error.
#[test]
fn the_boundary_layer_removes_the_chattering_of_the_sign() {
    let fast = [
        ("asmc_gamma_x", 1.0),
        ("asmc_gamma_y", 1.0),
        ("asmc_gamma_z", 1.0),
        ("asmc_gamma_roll", 1.0),
        ("asmc_gamma_pitch", 1.0),
        ("asmc_gamma_yaw", 1.0),
    ];
    let mut runs = Vec::new();
    for (gamma, label) in [(&fast[..0], "Gamma 0.001"), (&fast[..], "Gamma 1")] {
        for phi in [0.0, 0.05] {
            let mut gains = gamma.to_vec();
            gains.extend([("asmc_phi_L", phi), ("asmc_phi_A", phi)]);
            let f = fly(
                "coplanar-square",
                "AsmcTracker",
                Disturbance::Sine,
                Estimator::None,
                &gains,
            );
            println!("coplanar-square AsmcTracker disturbed, {label}, phi {phi}: {f:?}");
            assert!(f.max < 1.0 && f.max_tilt_deg < 35.0, "{label} {phi}: {f:?}");
            runs.push(f);
        }
    }
    assert!(runs[3].torque_variation < 0.5 * runs[2].torque_variation, "{runs:?}");
    for f in &runs[2..] {
        // a state passes its cap by at most one forward-Euler step, Gamma |S| T < 0.01 (the
        // law reads it as the cap)
        assert!(f.bounds.0 > 0.01 && f.bounds.0 <= 5.01 && f.bounds.1 >= 0.0, "{f:?}");
        assert!(f.rms < 0.5 * runs[1].rms, "{f:?} vs {:?}", runs[1]);
    }
}

/// Seed 002's comparison (section 4.4): backstepping without the observer shows "noticeably
/// larger attitude tracking oscillations in the presence of disturbances". Under the lumped
/// disturbance ([`Lumped`]) on the co-planar square, the observer must cut the RMS attitude
/// error at least five times (the bar), estimate D to 0.5 rad/s^2 RMS (|D| is ~4.2
/// rad/s^2 RMS; the observer's 10 rad/s poles leave |1 - beta_2 / (beta_2 - 1 + i beta_1)| =
/// 0.10 of the 1 rad/s sinusoid, 0.31 rad/s^2 RMS, and the input term moves with the commands:
/// measured 0.39), and every flight stays within the family's bars.
#[test]
fn the_extended_state_observer_rejects_the_lumped_attitude_disturbance() {
    let plain = fly("coplanar-square", "BacksteppingTracker", Lumped, Estimator::None, &[]);
    let observed = fly("coplanar-square", "BacksteppingTracker", Lumped, Estimator::Eso, &[]);
    let nominal = fly(
        "coplanar-square",
        "BacksteppingTracker",
        Disturbance::None,
        Estimator::Eso,
        &[],
    );
    println!(
        "coplanar-square BacksteppingTracker, lumped disturbance:\n  without the ESO {plain:?}\n  with the ESO    {observed:?}\n  nominal, ESO on {nominal:?}"
    );
    for f in [&plain, &observed, &nominal] {
        assert!(f.max < 1.0 && f.max_tilt_deg < 35.0, "{f:?}");
    }
    let ratio = plain.attitude_rms_deg / observed.attitude_rms_deg;
    println!("attitude RMS ratio without / with the ESO: {ratio:.2}");
    assert!(ratio >= 5.0, "{ratio}");
    assert!(observed.eso_error_rms < 0.5, "{observed:?}");
}
