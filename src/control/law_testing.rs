//! The checks every seed-001 tracking law passes (tests only): hover, closed-loop convergence
//! on a rigid body, the estimator's compensation, and the exactness of dual numbers.
//!
//! The plant is the rigid body alone ([`crate::physics::rigid_body`]): the law's wrench is
//! applied directly (no rotors, no drag, no limits), integrated by RK4 at 1 ms, so what is
//! tested is the law, not the allocation.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::Vector3;
use num_dual::Dual64;

use super::airframe_model::AirframeModel;
use super::tracking::{ExternalWrench, Reference, TrackingLaw, VehicleState, no_law_states};
use super::wrench_estimator::{EstimatorStates, EulerState, ORDER, WrenchEstimator};
use crate::math::attitude::{euler_zyx, quaternion_derivative, quaternion_from_euler, rotation_matrix};
use crate::model::{Real, Variable};
use crate::physics::rigid_body::{angular_acceleration, linear_acceleration};

/// A parameter set's start values as `T` (dual numbers included).
pub fn defaults_as<T: Real, S, const N: usize>(rows: [Variable; N], read: fn(&[T], usize) -> S) -> S {
    let starts: Vec<T> = rows.iter().map(|row| T::from(row.real_start().unwrap())).collect();
    read(&starts, 0)
}

/// The constant wrench of the estimator and compensation checks: 2 N lateral (world x),
/// 0.1 N.m about body z.
pub fn test_wrench() -> ExternalWrench<f64> {
    ExternalWrench {
        force: Vector3::new(2.0, 0.0, 0.0),
        torque: Vector3::new(0.0, 0.0, 0.1),
    }
}

/// Hold (0, 0, 1.5) m, heading 0.7 rad, at rest.
pub fn hover_reference() -> Reference<f64> {
    Reference {
        position: Vector3::new(0.0, 0.0, 1.5),
        velocity: Vector3::zeros(),
        acceleration: Vector3::zeros(),
        jerk: Vector3::zeros(),
        shift: [0.0; 2],
        yaw: 0.7,
        yaw_rate: 0.0,
        yaw_acceleration: 0.0,
        compensation: None,
    }
}

pub fn at_rest(position: Vector3<f64>, yaw: f64) -> VehicleState<f64> {
    VehicleState {
        position,
        velocity: Vector3::zeros(),
        attitude: quaternion_from_euler(0.0, 0.0, yaw),
        rates: Vector3::zeros(),
    }
}

/// Plant and estimator state, integrated together.
#[derive(Clone, Copy)]
struct Closed {
    x: VehicleState<f64>,
    estimator: EstimatorStates<f64>,
}

impl Closed {
    fn axpy(&self, h: f64, d: &Closed) -> Closed {
        let mut stages = self.estimator.stages;
        for (s, ds) in stages.iter_mut().zip(d.estimator.stages.iter()) {
            *s += ds * h;
        }
        Closed {
            x: VehicleState {
                position: self.x.position + d.x.position * h,
                velocity: self.x.velocity + d.x.velocity * h,
                attitude: self.x.attitude + d.x.attitude * h,
                rates: self.x.rates + d.x.rates * h,
            },
            estimator: EstimatorStates { stages },
        }
    }
}

/// The (unused) estimator states of a run without an estimator.
fn no_estimator() -> EstimatorStates<f64> {
    EstimatorStates {
        stages: [nalgebra::Vector6::zeros(); ORDER],
    }
}

/// What a run ends with.
pub struct Run {
    pub last: VehicleState<f64>,
    pub max_tilt: f64,
    pub estimate: ExternalWrench<f64>,
}

/// The closed loop's right-hand side.
fn rhs<L: TrackingLaw<f64>>(
    law: &L,
    estimator: Option<&WrenchEstimator<f64>>,
    compensate: bool,
    external: &ExternalWrench<f64>,
    reference: &Reference<f64>,
    c: &Closed,
) -> Closed {
    let airframe = AirframeModel::defaults();
    let mut r = *reference;
    r.compensation = compensate.then(|| WrenchEstimator::estimate(&c.estimator, &EulerState::of(&c.x)));
    let acceleration = law.acceleration(&c.x, &r, &no_law_states());
    let wrench = law.wrench(&c.x, &r, acceleration, &no_law_states()).wrench;
    let rotation = rotation_matrix(&c.x.attitude);
    let estimator = estimator.map_or_else(no_estimator, |e| {
        e.derivatives(&c.estimator, &c.x, &EulerState::of(&c.x), &wrench)
    });
    Closed {
        x: VehicleState {
            position: c.x.velocity,
            velocity: linear_acceleration(airframe.mass, airframe.g, &rotation, wrench.thrust, &external.force),
            attitude: quaternion_derivative(&c.x.attitude, &c.x.rates, 1.0),
            rates: angular_acceleration(&airframe.inertia(), &c.x.rates, &(wrench.torque + external.torque)),
        },
        estimator,
    }
}

/// A closed-loop run: the estimator (if any), whether the law cancels its estimate, the
/// external wrench on the body, how long, and what to track.
pub struct Scenario<'a> {
    pub estimator: Option<&'a WrenchEstimator<f64>>,
    pub compensate: bool,
    pub external: ExternalWrench<f64>,
    pub duration: f64,
    pub reference: Reference<f64>,
}

/// RK4 at 1 ms over the scenario from `initial` (estimator started at its initial states).
pub fn simulate_from<L: TrackingLaw<f64>>(law: &L, scenario: &Scenario, initial: VehicleState<f64>) -> Run {
    let h = 1e-3;
    let Scenario {
        estimator,
        compensate,
        ref external,
        duration,
        ref reference,
    } = *scenario;
    let start = estimator.map_or_else(no_estimator, |e| e.initial_states(&initial));
    let mut c = Closed {
        x: initial,
        estimator: start,
    };
    let mut max_tilt: f64 = 0.0;
    let f = |c: &Closed| rhs(law, estimator, compensate, external, reference, c);
    for _ in 0..(duration / h).round() as usize {
        let k1 = f(&c);
        let k2 = f(&c.axpy(h / 2.0, &k1));
        let k3 = f(&c.axpy(h / 2.0, &k2));
        let k4 = f(&c.axpy(h, &k3));
        c = c
            .axpy(h / 6.0, &k1)
            .axpy(h / 3.0, &k2)
            .axpy(h / 3.0, &k3)
            .axpy(h / 6.0, &k4);
        let euler = euler_zyx(&c.x.attitude);
        max_tilt = max_tilt.max(euler.x.abs()).max(euler.y.abs());
        assert!(c.x.position.iter().all(|v| v.is_finite()), "diverged");
    }
    Run {
        last: c.x,
        max_tilt,
        estimate: WrenchEstimator::estimate(&c.estimator, &EulerState::of(&c.x)),
    }
}

/// [`simulate_from`] starting on the reference at rest.
pub fn simulate<L: TrackingLaw<f64>>(law: &L, scenario: &Scenario) -> Run {
    let initial = at_rest(scenario.reference.position, scenario.reference.yaw);
    simulate_from(law, scenario, initial)
}

/// On the reference at hover: thrust m g to 1e-12 relative and zero torque (every term is an
/// O(1) product of exact zeros and rounded sines of the heading, so errors are ~1e-16; 1e-12
/// leaves room and still catches any missing term). A zero estimate equals no compensation.
pub fn check_hover<L: TrackingLaw<f64>>(law: &L) {
    let airframe = AirframeModel::defaults();
    let r = hover_reference();
    let x = at_rest(r.position, r.yaw);
    let tracked = law.wrench(&x, &r, law.acceleration(&x, &r, &no_law_states()), &no_law_states());
    let weight = airframe.mass * airframe.g;
    assert!((tracked.wrench.thrust - weight).abs() <= 1e-12 * weight, "{tracked:?}");
    assert!(tracked.wrench.torque.norm() < 1e-12, "{tracked:?}");
    assert_eq!(tracked.state_rates, no_law_states::<f64>());
    let (x, r) = point(0.0);
    let without = Reference {
        compensation: None,
        ..r
    };
    let with_zero = Reference {
        compensation: Some(ExternalWrench::zero()),
        ..r
    };
    assert_eq!(outputs(law, &x, &without), outputs(law, &x, &with_zero));
}

/// From a 1 m lateral and 0.5 m vertical offset with a 20 deg heading error: within 1 cm after
/// 10 s, roll and pitch never beyond 35 deg.
pub fn check_convergence<L: TrackingLaw<f64>>(law: &L) {
    let r = hover_reference();
    let initial = at_rest(r.position + Vector3::new(1.0, 0.0, -0.5), r.yaw + 20f64.to_radians());
    let scenario = Scenario {
        estimator: None,
        compensate: false,
        external: ExternalWrench::zero(),
        duration: 10.0,
        reference: r,
    };
    let run = simulate_from(law, &scenario, initial);
    let error = (run.last.position - r.position).norm();
    assert!(error < 0.01, "position error {error} m after 10 s");
    assert!(
        run.max_tilt <= 35f64.to_radians(),
        "tilt {} deg",
        run.max_tilt.to_degrees()
    );
    let yaw_error = (euler_zyx(&run.last.attitude).z - r.yaw).abs();
    assert!(yaw_error < 0.01, "heading error {yaw_error} rad after 10 s");
}

/// Under the constant test wrench, the steady-state position error (after 20 s, when every
/// loop has settled to below 1e-4 of its start) with the estimator's compensation is at most
/// 10 % of the error without.
pub fn check_compensation<L: TrackingLaw<f64>>(law: &L) {
    let estimator = WrenchEstimator {
        gains: super::wrench_estimator::EstimatorGains::defaults(),
        airframe: AirframeModel::defaults(),
    };
    let r = hover_reference();
    let plain = Scenario {
        estimator: None,
        compensate: false,
        external: test_wrench(),
        duration: 20.0,
        reference: r,
    };
    let compensated = Scenario {
        estimator: Some(&estimator),
        compensate: true,
        ..plain
    };
    let (plain, compensated) = (simulate(law, &plain), simulate(law, &compensated));
    let e_plain = (plain.last.position - r.position).norm();
    let e_comp = (compensated.last.position - r.position).norm();
    assert!(
        e_plain > 0.05,
        "the wrench should displace the uncompensated law: {e_plain}"
    );
    assert!(e_comp <= 0.1 * e_plain, "compensated {e_comp} m vs {e_plain} m");
}

/// A state and reference off every equilibrium, moving along one direction with `s`.
fn point<T: Real>(s: T) -> (VehicleState<T>, Reference<T>) {
    let c = |v: f64, d: f64| T::from(v) + s * T::from(d);
    let v3 = |a: [f64; 3], d: [f64; 3]| Vector3::new(c(a[0], d[0]), c(a[1], d[1]), c(a[2], d[2]));
    let x = VehicleState {
        position: v3([0.3, -0.2, 1.2], [1.0, 0.5, -0.7]),
        velocity: v3([0.4, 0.1, -0.2], [-0.3, 0.8, 0.2]),
        attitude: quaternion_from_euler(c(0.1, 0.3), c(-0.15, 0.2), c(0.4, -0.5)),
        rates: v3([0.2, -0.3, 0.1], [0.5, 0.4, -0.6]),
    };
    let r = Reference {
        position: v3([0.0, 0.0, 1.5], [0.2, 0.0, 0.1]),
        velocity: v3([0.2, -0.1, 0.05], [0.0, 0.3, 0.0]),
        acceleration: v3([0.3, 0.1, -0.2], [0.1, 0.0, 0.2]),
        jerk: v3([0.1, 0.2, -0.1], [0.0, -0.2, 0.1]),
        shift: [c(0.05, 0.1), c(-0.02, 0.0)],
        yaw: c(0.3, 0.4),
        yaw_rate: c(0.1, -0.2),
        yaw_acceleration: c(0.05, 0.1),
        compensation: Some(ExternalWrench {
            force: v3([0.5, -0.3, 0.2], [0.2, 0.1, 0.0]),
            torque: v3([0.01, -0.02, 0.03], [0.0, 0.01, 0.0]),
        }),
    };
    (x, r)
}

/// The law's outputs: commanded horizontal acceleration, thrust, torque.
fn outputs<T: Real, L: TrackingLaw<T>>(law: &L, x: &VehicleState<T>, r: &Reference<T>) -> [T; 6] {
    let a = law.acceleration(x, r, &no_law_states());
    let w = law.wrench(x, r, a, &no_law_states()).wrench;
    [a[0], a[1], w.thrust, w.torque.x, w.torque.y, w.torque.z]
}

/// The dual-number evaluation's real part equals the f64 evaluation bit for bit, and its
/// derivative part matches a central difference. h = 1e-5: the truncation error h^2 |f'''|
/// is ~1e-10 and the rounding error 1e-16 |f| / h ~ 1e-10 for |f| ~ 15 N, both far below
/// 1e-6 of a derivative of order 1.
pub fn check_dual_exactness<L: TrackingLaw<f64>, D: TrackingLaw<Dual64>>(law: &L, dual_law: &D) {
    let (x, r) = point(0.0);
    let plain = outputs(law, &x, &r);
    let (xd, rd) = point(Dual64::new(0.0, 1.0));
    let dual = outputs(dual_law, &xd, &rd);
    assert_eq!(plain, dual.map(|d| d.re));
    let h = 1e-5;
    let (xp, rp) = point(h);
    let (xm, rm) = point(-h);
    let (plus, minus) = (outputs(law, &xp, &rp), outputs(law, &xm, &rm));
    let exact = dual.map(|d| d.eps);
    let scale = exact.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(scale > 1e-3, "the direction moves the outputs: {exact:?}");
    for i in 0..6 {
        let numeric = (plus[i] - minus[i]) / (2.0 * h);
        assert!(
            (numeric - exact[i]).abs() <= 1e-6 * scale,
            "output {i}: {numeric} vs {}",
            exact[i]
        );
    }
}

/// The four checks as tests of the law built by `$law::<T>()` (a generic fn in the test module).
macro_rules! law_checks {
    ($law:ident) => {
        #[test]
        fn hovers_on_the_reference() {
            $crate::control::law_testing::check_hover(&$law::<f64>());
        }

        #[test]
        fn converges_from_an_offset() {
            $crate::control::law_testing::check_convergence(&$law::<f64>());
        }

        #[test]
        fn compensation_removes_the_offset_of_a_constant_wrench() {
            $crate::control::law_testing::check_compensation(&$law::<f64>());
        }

        #[test]
        fn dual_numbers_are_exact() {
            $crate::control::law_testing::check_dual_exactness(&$law::<f64>(), &$law());
        }
    };
}
pub(crate) use law_checks;
