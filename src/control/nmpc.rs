//! Seed 003's "Non Linear Model Predictive Control" for the tilting airframe: at each sample,
//! the virtual wrench v = (f^b, tau^b) of each of [`STAGES`] stages of length h (the sample
//! period) minimizes
//!
//!   sum_{k=1..N} w_k [q_p |p_k - p_d|^2 + q_v |v_k - v_d|^2 + q_R |e_R|^2 + q_omega |e_omega|^2]
//!   + sum_{k=0..N-1} [r_f |f_k - f_d|^2 + r_tau |tau_k - tau_d|^2] + rho sum (bound excess)^2
//!
//! over the seed's model (translational in world, rotational in body, drag A_T and A_R, no
//! disturbance) by explicit Euler, x_0 the measured state. e_R = (R_d^T R - R^T R_d)^vee / 2 and
//! e_omega = omega - R^T R_d omega_d, "as defined in the tilting controller framework"; w_k = 1
//! and w_N = `nmpc_terminal` (the seed's Phi = 0 is w_N = 1). The actuator bounds enter through
//! the seed's allocation map u' = B^+ v ([`crate::physics::tilting::effectiveness_of`]): each
//! rotor's force at most k_f w_max^2, its upward part at least k_f w_min^2 and its tilt within
//! tilt_max, as a quadratic penalty (PANOC's set is the box on v below). The problem is solved
//! by PANOC (optimization_engine), warm-started from the previous plan shifted by one stage.
//!
//! Departures from the seed, each stated: the input cost is on v - v_d (v_d the wrench the
//! reference needs) and not on v, so the error has no steady-state offset; the reference over
//! the horizon is the Taylor expansion of the present one (the FMU sees only the present);
//! the attitude step is first order, R_{k+1} = R_k (I + h [omega_k]x); the weights are ours
//! (the seed's Q_p = 1e5 .. 1e6 on an ideal wrench-driven model would ask for wrench steps the
//! lagging rotors cannot give).

use nalgebra::{Matrix3, SMatrix, Vector3};
use optimization_engine::constraints::Rectangle;
use optimization_engine::panoc::{PANOCCache, PANOCOptimizer};
use optimization_engine::{Problem, SolverError};

use super::rpy_model::{q_dot, q_matrix};
use crate::math::attitude::{quaternion_from_euler, rotation_matrix};
use crate::model::Variable;

/// Stages of the horizon (the horizon is STAGES x the sample period).
pub const STAGES: usize = 20;
/// Decision variables per stage: the virtual wrench.
pub const INPUTS: usize = 6;
/// Decision variables of the horizon.
pub const DECISIONS: usize = STAGES * INPUTS;
/// L-BFGS memory of PANOC.
const LBFGS_MEMORY: usize = 10;

crate::parameter_set! {
    /// The NMPC's weights and solver budget.
    pub struct NmpcWeights {
        nmpc_q_p = Variable::parameter("nmpc_q_p", 400.0, "1/m2", "Stage weight q_p on the position error").min(0.0).max(1e8),
        nmpc_q_v = Variable::parameter("nmpc_q_v", 20.0, "s2/m2", "Stage weight q_v on the velocity error").min(0.0).max(1e8),
        nmpc_q_R = Variable::parameter("nmpc_q_R", 400.0, "1", "Stage weight q_R on |e_R|^2").min(0.0).max(1e8),
        nmpc_q_omega = Variable::parameter("nmpc_q_omega", 4.0, "s2", "Stage weight q_omega on |e_omega|^2").min(0.0).max(1e8),
        nmpc_r_f = Variable::parameter("nmpc_r_f", 0.05, "1/N2", "Input weight r_f on |f - f_d|^2").min(1e-9).max(1e8),
        nmpc_r_tau = Variable::parameter("nmpc_r_tau", 20.0, "1/(N.m)2", "Input weight r_tau on |tau - tau_d|^2").min(1e-9).max(1e8),
        nmpc_terminal = Variable::parameter("nmpc_terminal", 10.0, "1", "Terminal multiplier w_N of the last stage's state weights (1: the seed's Phi = 0)").min(1.0).max(1e6),
        nmpc_penalty = Variable::parameter("nmpc_penalty", 1e4, "1", "Penalty rho on the squared excess of the allocation bounds (rotor force over k_f w_max^2 as a fraction of it, and so on)").min(0.0).max(1e12),
        nmpc_tolerance = Variable::parameter("nmpc_tolerance", 1e-4, "1", "PANOC's tolerance on its fixed-point residual |u - T(u)| (u: the wrench over m g for the force, over J_max x 1 rad/s2 for the torque; T: its projected gradient step of length 0.95 / L, L its Lipschitz estimate of the gradient, which the penalty raises)").min(1e-12).max(1.0),
        nmpc_max_iterations = Variable::parameter("nmpc_max_iterations", 200.0, "1", "PANOC's iteration budget per solve: a solve that has not converged within it falls back to the holocopter law (Warning)").min(1.0).max(1000.0),
    }
}

/// The prediction model: the seed's rigid body with drag, and the allocation bounds.
#[derive(Clone, Copy, Debug)]
pub struct Prediction {
    pub mass: f64,
    pub gravity: f64,
    pub inertia: Vector3<f64>,
    /// A_T [N s/m] on the body-frame velocity, A_R [N m s].
    pub drag: Vector3<f64>,
    pub rotational_drag: Vector3<f64>,
    /// The stage length h [s].
    pub stage: f64,
    /// B^+ (8 x 6): u' from v.
    pub allocation: SMatrix<f64, 8, 6>,
    /// The largest rotor force k_f w_max^2, the smallest upward part k_f w_min^2 [N], tan(tilt_max).
    pub force_max: f64,
    pub force_min: f64,
    pub tan_tilt: f64,
}

impl Prediction {
    /// The decision's scales: the force over m g, the torque over J_max x 1 rad/s2.
    fn scales(&self) -> [f64; INPUTS] {
        let f = self.mass * self.gravity.max(1.0);
        let t = self.inertia.max();
        [f, f, f, t, t, t]
    }
}

/// One predicted state: position, velocity (world), attitude R (body to world), rates (body).
#[derive(Clone, Copy, Debug)]
pub struct State {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub rotation: Matrix3<f64>,
    pub rates: Vector3<f64>,
}

/// The reference at one stage boundary, and the wrench it needs over the stage that starts there.
#[derive(Clone, Copy, Debug)]
pub struct StageReference {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub rotation: Matrix3<f64>,
    /// R_d omega_d: the reference rate in the world frame.
    pub world_rates: Vector3<f64>,
    pub force: Vector3<f64>,
    pub torque: Vector3<f64>,
}

/// The present reference: position and its derivatives to the jerk (world ENU), the ZYX angles
/// with their rates and accelerations.
#[derive(Clone, Copy, Debug)]
pub struct PresentReference {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub jerk: Vector3<f64>,
    pub eta: Vector3<f64>,
    pub eta_dot: Vector3<f64>,
    pub eta_ddot: Vector3<f64>,
}

/// The horizon's reference, stage boundaries 0..=STAGES.
pub type Horizon = [StageReference; STAGES + 1];

/// The reference over the horizon: the Taylor expansion of the present one (position to the
/// jerk, the angles to their accelerations), with the wrench each stage needs in the prediction
/// model (f_d = R_d^T m (a_d + g e3) + A_T R_d^T v_d, tau_d = J omega_dot_d + omega_d x J omega_d
/// + A_R omega_d).
pub fn horizon(p: &Prediction, r: &PresentReference) -> Horizon {
    std::array::from_fn(|k| {
        let s = k as f64 * p.stage;
        let position = r.position + r.velocity * s + r.acceleration * (s * s / 2.0) + r.jerk * (s * s * s / 6.0);
        let velocity = r.velocity + r.acceleration * s + r.jerk * (s * s / 2.0);
        let acceleration = r.acceleration + r.jerk * s;
        let eta = r.eta + r.eta_dot * s + r.eta_ddot * (s * s / 2.0);
        let eta_dot = r.eta_dot + r.eta_ddot * s;
        let rotation: Matrix3<f64> = rotation_matrix(&quaternion_from_euler(eta.x, eta.y, eta.z));
        let omega = q_matrix(&eta) * eta_dot;
        let omega_dot = q_matrix(&eta) * r.eta_ddot + q_dot(&eta, &eta_dot) * eta_dot;
        let j_omega = p.inertia.component_mul(&omega);
        StageReference {
            position,
            velocity,
            rotation,
            world_rates: rotation * omega,
            force: rotation.transpose() * ((acceleration + Vector3::z() * p.gravity) * p.mass)
                + p.drag.component_mul(&(rotation.transpose() * velocity)),
            torque: p.inertia.component_mul(&omega_dot)
                + omega.cross(&j_omega)
                + p.rotational_drag.component_mul(&omega),
        }
    })
}

fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// (A_32 - A_23, A_13 - A_31, A_21 - A_12): the gradient of <A, [w]x> in w.
fn skew_gradient(a: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(a[(2, 1)] - a[(1, 2)], a[(0, 2)] - a[(2, 0)], a[(1, 0)] - a[(0, 1)])
}

/// The wrench of stage k from the decision vector.
fn wrench(p: &Prediction, z: &[f64], k: usize) -> (Vector3<f64>, Vector3<f64>) {
    let s = p.scales();
    let at = |i: usize| z[INPUTS * k + i] * s[i];
    (Vector3::new(at(0), at(1), at(2)), Vector3::new(at(3), at(4), at(5)))
}

/// One explicit Euler step of the seed's model.
pub fn step(p: &Prediction, x: &State, force: &Vector3<f64>, torque: &Vector3<f64>) -> State {
    let h = p.stage;
    let r = &x.rotation;
    let drag = r * p.drag.component_mul(&(r.transpose() * x.velocity));
    let acceleration = (r * force - drag) / p.mass - Vector3::z() * p.gravity;
    let j_omega = p.inertia.component_mul(&x.rates);
    let angular =
        (torque - x.rates.cross(&j_omega) - p.rotational_drag.component_mul(&x.rates)).component_div(&p.inertia);
    State {
        position: x.position + x.velocity * h,
        velocity: x.velocity + acceleration * h,
        rotation: r + r * skew(&x.rates) * h,
        rates: x.rates + angular * h,
    }
}

/// The state-cost weights of stage k (1..=STAGES).
fn stage_weight(w: &NmpcWeights<f64>, k: usize) -> f64 {
    if k == STAGES { w.nmpc_terminal } else { 1.0 }
}

/// The attitude errors of a state against its reference: e_R and e_omega.
fn errors(x: &State, r: &StageReference) -> (Vector3<f64>, Vector3<f64>) {
    let m = r.rotation.transpose() * x.rotation;
    let e_r = Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]) * 0.5;
    (e_r, x.rates - x.rotation.transpose() * r.world_rates)
}

/// The allocation bounds' residuals of one wrench: their squared excesses summed, and the
/// gradient of that sum in u'.
fn bound_excess(p: &Prediction, force: &Vector3<f64>, torque: &Vector3<f64>) -> (f64, SMatrix<f64, 8, 1>) {
    let v = SMatrix::<f64, 6, 1>::from_fn(|i, _| if i < 3 { force[i] } else { torque[i - 3] });
    let u = p.allocation * v;
    let scale = 1.0 / p.force_max;
    let mut sum = 0.0;
    let mut gradient = SMatrix::<f64, 8, 1>::zeros();
    for i in 0..4 {
        let (lat, vert) = (u[2 * i], u[2 * i + 1]);
        // the force magnitude, as a fraction of the largest
        let c = (lat * lat + vert * vert) * scale * scale - 1.0;
        if c > 0.0 {
            sum += c * c;
            gradient[2 * i] += 2.0 * c * 2.0 * lat * scale * scale;
            gradient[2 * i + 1] += 2.0 * c * 2.0 * vert * scale * scale;
        }
        // the tilt, either way, and the smallest upward part
        for (a, b, offset) in [
            (1.0, -p.tan_tilt, 0.0),
            (-1.0, -p.tan_tilt, 0.0),
            (0.0, -1.0, p.force_min),
        ] {
            let c = (a * lat + b * vert + offset) * scale;
            if c > 0.0 {
                sum += c * c;
                gradient[2 * i] += 2.0 * c * a * scale;
                gradient[2 * i + 1] += 2.0 * c * b * scale;
            }
        }
    }
    (sum, gradient)
}

/// The horizon problem: the start state, the reference, the model and the weights.
#[derive(Clone, Copy, Debug)]
pub struct HorizonProblem<'a> {
    pub model: &'a Prediction,
    pub weights: &'a NmpcWeights<f64>,
    pub start: &'a State,
    pub reference: &'a Horizon,
}

impl HorizonProblem<'_> {
    /// The predicted states x_0 .. x_N under the decision `z`.
    fn rollout(&self, z: &[f64]) -> [State; STAGES + 1] {
        let mut states = [*self.start; STAGES + 1];
        for k in 0..STAGES {
            let (f, t) = wrench(self.model, z, k);
            states[k + 1] = step(self.model, &states[k], &f, &t);
        }
        states
    }

    /// The cost of the decision `z` (the decision is the wrench scaled, see `Prediction::scales`).
    pub fn cost(&self, z: &[f64]) -> f64 {
        let (w, states) = (self.weights, self.rollout(z));
        let mut cost = 0.0;
        for k in 0..STAGES {
            let (f, t) = wrench(self.model, z, k);
            let r = &self.reference[k];
            cost += w.nmpc_r_f * (f - r.force).norm_squared() + w.nmpc_r_tau * (t - r.torque).norm_squared();
            cost += w.nmpc_penalty * bound_excess(self.model, &f, &t).0;
            let (x, r) = (&states[k + 1], &self.reference[k + 1]);
            let (e_r, e_omega) = errors(x, r);
            cost += stage_weight(w, k + 1)
                * (w.nmpc_q_p * (x.position - r.position).norm_squared()
                    + w.nmpc_q_v * (x.velocity - r.velocity).norm_squared()
                    + w.nmpc_q_R * e_r.norm_squared()
                    + w.nmpc_q_omega * e_omega.norm_squared());
        }
        cost
    }

    /// The gradient of [`HorizonProblem::cost`] in `z`, by the adjoint of the Euler steps.
    pub fn gradient(&self, z: &[f64], gradient: &mut [f64]) {
        let (p, w, states) = (self.model, self.weights, self.rollout(z));
        let (h, scales) = (p.stage, p.scales());
        // adjoints of x_{k+1}: position, velocity, rotation, rates
        let (mut lp, mut lv, mut lr, mut lw) = (Vector3::zeros(), Vector3::zeros(), Matrix3::zeros(), Vector3::zeros());
        for k in (0..STAGES).rev() {
            // the state cost at x_{k+1}
            let (x, r) = (&states[k + 1], &self.reference[k + 1]);
            let c = stage_weight(w, k + 1);
            let (e_r, e_omega) = errors(x, r);
            lp += (x.position - r.position) * (2.0 * c * w.nmpc_q_p);
            lv += (x.velocity - r.velocity) * (2.0 * c * w.nmpc_q_v);
            let mut g = Matrix3::zeros();
            let q = c * w.nmpc_q_R;
            for (i, (a, b)) in [((2, 1), (1, 2)), ((0, 2), (2, 0)), ((1, 0), (0, 1))]
                .into_iter()
                .enumerate()
            {
                g[a] += q * e_r[i];
                g[b] -= q * e_r[i];
            }
            lr += r.rotation * g - r.world_rates * e_omega.transpose() * (2.0 * c * w.nmpc_q_omega);
            lw += e_omega * (2.0 * c * w.nmpc_q_omega);
            // the input of stage k
            let x = &states[k];
            let (f, t) = wrench(p, z, k);
            let r = &self.reference[k];
            let mu = lw.component_div(&p.inertia);
            let mut grad_f = x.rotation.transpose() * lv * (h / p.mass) + (f - r.force) * (2.0 * w.nmpc_r_f);
            let mut grad_t = mu * h + (t - r.torque) * (2.0 * w.nmpc_r_tau);
            let (_, du) = bound_excess(p, &f, &t);
            let dv = p.allocation.transpose() * du * w.nmpc_penalty;
            grad_f += dv.fixed_rows::<3>(0);
            grad_t += dv.fixed_rows::<3>(3);
            for i in 0..3 {
                gradient[INPUTS * k + i] = grad_f[i] * scales[i];
                gradient[INPUTS * k + 3 + i] = grad_t[i] * scales[3 + i];
            }
            // back through the step from x_k
            let rot = &x.rotation;
            let a_t = Matrix3::from_diagonal(&p.drag);
            let drag_v = rot * a_t * rot.transpose() * lv;
            let next_lr = lr * (Matrix3::identity() + skew(&x.rates) * h).transpose()
                + lv * f.transpose() * (h / p.mass)
                - (lv * x.velocity.transpose() + x.velocity * lv.transpose()) * rot * a_t * (h / p.mass);
            let j_omega = p.inertia.component_mul(&x.rates);
            let next_lw = lw
                + skew_gradient(&(rot.transpose() * lr)) * h
                + (p.inertia.component_mul(&x.rates.cross(&mu)) - j_omega.cross(&mu)) * h
                - p.rotational_drag.component_mul(&mu) * h;
            lv += lp * h - drag_v * (h / p.mass);
            lr = next_lr;
            lw = next_lw;
        }
    }
}

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solved {
    /// True when PANOC met the tolerance within the budget.
    pub converged: bool,
    pub iterations: usize,
    /// The fixed-point residual reached and the cost.
    pub residual: f64,
    pub cost: f64,
}

/// PANOC's memory (no state: every solve starts from the plan it is given). Made once per
/// instance, so that a solve allocates nothing.
#[derive(Debug)]
pub struct Solver {
    cache: PANOCCache<f64>,
}

impl Default for Solver {
    fn default() -> Self {
        Self {
            cache: PANOCCache::new(DECISIONS, 1e-4, LBFGS_MEMORY),
        }
    }
}

impl Clone for Solver {
    fn clone(&self) -> Self {
        Self::default()
    }
}

/// The box PANOC projects on, in the decision's scaled units: each force component within four
/// rotors' largest force, each torque within four times one rotor's at the arm (the allocation
/// penalty does the rest).
fn decision_box(p: &Prediction, arm_length: f64) -> ([f64; DECISIONS], [f64; DECISIONS]) {
    let s = p.scales();
    let force = 4.0 * p.force_max / s[0];
    let torque = 4.0 * p.force_max * arm_length.max(0.0) / s[3] + 1.0;
    let per_stage = [force, force, force, torque, torque, torque];
    let hi: [f64; DECISIONS] = std::array::from_fn(|i| per_stage[i % INPUTS]);
    (hi.map(|x| -x), hi)
}

impl Solver {
    /// Solves the horizon problem from `plan` (the warm start: each stage's wrench in N and
    /// N m), leaving the solution in it. `Err` for a non-finite cost or gradient (the caller
    /// falls back).
    pub fn solve(
        &mut self,
        problem: &HorizonProblem,
        arm_length: f64,
        plan: &mut [f64; DECISIONS],
    ) -> Result<Solved, SolverError> {
        let (lo, hi) = decision_box(problem.model, arm_length);
        let scaled = problem.model.scales();
        if !hi.iter().chain(&scaled).all(|x| x.is_finite() && *x > 0.0) {
            // a model no box can be made for (no mass, no inertia, no rotor force)
            return Err(SolverError::NotFiniteComputation(
                "the decision's scales or bounds are not positive",
            ));
        }
        let bounds = Rectangle::new(Some(&lo), Some(&hi));
        let weights = problem.weights;
        let cost = |u: &[f64], c: &mut f64| {
            *c = problem.cost(u);
            Ok(())
        };
        let gradient = |u: &[f64], g: &mut [f64]| {
            problem.gradient(u, g);
            Ok(())
        };
        // the setters refuse a tolerance <= 0 or a budget of 0 (the rows' ranges exclude them)
        let tolerance = if weights.nmpc_tolerance > 0.0 {
            weights.nmpc_tolerance
        } else {
            1e-4
        };
        let budget = weights.nmpc_max_iterations.clamp(1.0, 1e3) as usize;
        let mut z = to_decision(problem.model, plan);
        let mut optimizer = PANOCOptimizer::new(Problem::new(&bounds, gradient, cost), &mut self.cache)
            .with_tolerance(tolerance)
            .with_max_iter(budget);
        let status = optimizer.solve(&mut z)?;
        let s = problem.model.scales();
        for (i, value) in plan.iter_mut().enumerate() {
            *value = z[i] * s[i % INPUTS];
        }
        Ok(Solved {
            converged: status.has_converged(),
            iterations: status.iterations(),
            residual: status.norm_fpr(),
            cost: status.cost_value(),
        })
    }
}

/// A plan (N, N m) as the solver's scaled decision.
fn to_decision(p: &Prediction, plan: &[f64; DECISIONS]) -> [f64; DECISIONS] {
    let s = p.scales();
    std::array::from_fn(|i| plan[i] / s[i % INPUTS])
}

/// The plan shifted by `stages` stages (the last stage repeated): the next solve's warm start.
pub fn shifted(plan: &[f64; DECISIONS], stages: usize) -> [f64; DECISIONS] {
    let by = stages.min(STAGES - 1) * INPUTS;
    std::array::from_fn(|i| plan[(i + by).min(DECISIONS - INPUTS + i % INPUTS)])
}

/// The reference wrench over the horizon (N, N m): the first solve's start.
pub fn reference_plan(reference: &Horizon) -> [f64; DECISIONS] {
    std::array::from_fn(|i| {
        let (k, j) = (i / INPUTS, i % INPUTS);
        let r = &reference[k];
        if j < 3 { r.force[j] } else { r.torque[j - 3] }
    })
}

/// The first stage's wrench of a plan (N, N m).
pub fn first_wrench(plan: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(plan[0], plan[1], plan[2]),
        Vector3::new(plan[3], plan[4], plan[5]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::tilting::effectiveness_of;

    fn prediction() -> Prediction {
        let b: SMatrix<f64, 6, 8> = effectiveness_of(0.255, 0.06, true);
        let allocation = b.transpose() * (b * b.transpose()).try_inverse().unwrap_or_default();
        Prediction {
            mass: 1.5,
            gravity: 9.81,
            inertia: Vector3::new(0.029, 0.029, 0.055),
            drag: Vector3::new(0.1, 0.1, 0.2),
            rotational_drag: Vector3::new(0.002, 0.002, 0.002),
            stage: 0.02,
            allocation,
            force_max: 5.84e-6 * 1100.0 * 1100.0,
            force_min: 0.5,
            tan_tilt: 1.0,
        }
    }

    fn present(eta: Vector3<f64>) -> PresentReference {
        PresentReference {
            position: Vector3::new(0.0, 0.0, 2.0),
            velocity: Vector3::new(0.3, -0.2, 0.1),
            acceleration: Vector3::new(0.1, 0.2, 0.0),
            jerk: Vector3::new(0.0, 0.05, 0.1),
            eta,
            eta_dot: Vector3::new(0.1, -0.2, 0.05),
            eta_ddot: Vector3::new(0.0, 0.1, 0.0),
        }
    }

    fn start() -> State {
        let rotation: Matrix3<f64> = rotation_matrix(&quaternion_from_euler(0.1, -0.2, 0.4));
        State {
            position: Vector3::new(0.1, -0.1, 1.8),
            velocity: Vector3::new(0.2, 0.1, -0.1),
            rotation,
            rates: Vector3::new(0.3, -0.2, 0.1),
        }
    }

    /// The adjoint gradient is the cost's: central differences of 1e-6 agree to 1e-5 relative
    /// (their own error is O(1e-12) / 1e-6 plus the curvature's O(1e-12)), penalty terms active.
    #[test]
    fn the_gradient_is_the_costs() {
        let p = prediction();
        let w = NmpcWeights::defaults();
        let reference = horizon(&p, &present(Vector3::new(0.2, 0.1, 0.3)));
        let x0 = start();
        let problem = HorizonProblem {
            model: &p,
            weights: &w,
            start: &x0,
            reference: &reference,
        };
        let mut rng = crate::math::rng::SplitMix64::new(7);
        let mut z = to_decision(&p, &reference_plan(&reference));
        for v in z.iter_mut() {
            *v += rng.uniform(-0.3, 0.3);
        }
        // stage 0 asks for more than the rotors give, stage 1 for a tilt beyond tilt_max,
        // stage 2 for less upward force than w_min gives: each branch of the penalty acts
        z[2] += 1.5;
        z[INPUTS] += 1.2;
        z[2 * INPUTS + 2] = 0.02;
        for k in 0..3 {
            let (f, t) = wrench(&p, &z, k);
            assert!(bound_excess(&p, &f, &t).0 > 0.0, "stage {k}: {f} {t}");
        }
        let mut g = [0.0; DECISIONS];
        problem.gradient(&z, &mut g);
        // central differences of 1e-6 on a cost of order 1e4: rounding 1e-16 x 1e4 / 1e-6 =
        // 1e-6, the curvature's error smaller; 1e-8 of the largest entry (~1e5) is 1e-3
        let scale = g.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        for i in 0..DECISIONS {
            let (mut up, mut down) = (z, z);
            up[i] += 1e-6;
            down[i] -= 1e-6;
            let fd = (problem.cost(&up) - problem.cost(&down)) / 2e-6;
            assert!((fd - g[i]).abs() <= 1e-8 * scale, "{i}: {fd} vs {}", g[i]);
        }
    }

    /// At hover on a hover reference the reference wrench is the solution: PANOC converges at
    /// once and keeps it (m g up, no torque).
    #[test]
    fn hover_is_a_fixed_point() {
        let p = Prediction {
            drag: Vector3::zeros(),
            ..prediction()
        };
        let w = NmpcWeights::defaults();
        let r = PresentReference {
            position: Vector3::new(0.0, 0.0, 2.0),
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
            jerk: Vector3::zeros(),
            eta: Vector3::zeros(),
            eta_dot: Vector3::zeros(),
            eta_ddot: Vector3::zeros(),
        };
        let reference = horizon(&p, &r);
        let x0 = State {
            position: r.position,
            velocity: Vector3::zeros(),
            rotation: Matrix3::identity(),
            rates: Vector3::zeros(),
        };
        let problem = HorizonProblem {
            model: &p,
            weights: &w,
            start: &x0,
            reference: &reference,
        };
        let mut plan = reference_plan(&reference);
        let solved = Solver::default().solve(&problem, 0.255, &mut plan);
        assert!(matches!(solved, Ok(s) if s.converged), "{solved:?}");
        // within the tolerance's reach (1e-4 of m g)
        let (f, t) = first_wrench(&plan);
        assert!(
            (f - Vector3::new(0.0, 0.0, 1.5 * 9.81)).norm() < 1.5e-3 && t.norm() < 1e-9,
            "{f} {t}"
        );
    }

    /// Off the reference, the solve converges within its budget and pushes back: a vehicle
    /// 0.2 m too low is given more than m g; one rolled right is given a negative roll torque.
    #[test]
    fn an_error_is_corrected() {
        let p = prediction();
        let w = NmpcWeights::defaults();
        let reference = horizon(
            &p,
            &PresentReference {
                jerk: Vector3::zeros(),
                ..present(Vector3::zeros())
            },
        );
        let x0 = State {
            position: Vector3::new(0.0, 0.0, 1.8),
            velocity: Vector3::new(0.3, -0.2, 0.1),
            rotation: rotation_matrix(&quaternion_from_euler(0.2, 0.0, 0.0)),
            rates: Vector3::zeros(),
        };
        let problem = HorizonProblem {
            model: &p,
            weights: &w,
            start: &x0,
            reference: &reference,
        };
        let mut plan = reference_plan(&reference);
        let solved = Solver::default().solve(&problem, 0.255, &mut plan);
        assert!(matches!(solved, Ok(s) if s.converged), "{solved:?}");
        let (f, t) = first_wrench(&plan);
        assert!(f.z > 1.5 * 9.81 && t.x < 0.0, "{f} {t}");
    }

    #[test]
    fn the_shift_drops_the_first_stage_and_repeats_the_last() {
        let z: [f64; DECISIONS] = std::array::from_fn(|i| i as f64);
        let s = shifted(&z, 1);
        assert_eq!(s[0], INPUTS as f64);
        assert_eq!(s[DECISIONS - 1], z[DECISIONS - 1]);
        assert_eq!(s[DECISIONS - INPUTS], z[DECISIONS - INPUTS]);
        assert_eq!(shifted(&z, 0), z);
        assert_eq!(shifted(&z, 3)[0], 3.0 * INPUTS as f64);
    }
}
