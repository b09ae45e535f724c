//! Seed 001's Artificial Potential Field ("Artificial Potential Field", "General Algorithm";
//! "Local Minima Problem", "Optimized APF Algorithm"), pure: the forces on a point at `x` from
//! a goal and the obstacles' nearest surface points, and the local-minimum escapes.
//!
//! - Attraction, F_att = -grad U_att = K_att (x_d - x), normalized "for excessively large error
//!   values" (the seed's footnote 10): F_att = K_att (x_d - x) / max(|x_d - x|, d_norm), so its
//!   magnitude is K_att beyond d_norm and it falls linearly to 0 inside.
//! - Repulsion (Khatib, the seed's F_rep): per obstacle within rho0,
//!   K_rep (1/rho - 1/rho0) (1/rho^2) d rho/d x, d rho/d x = (x - x_o) / rho. x_o is the
//!   obstacle's nearest surface point (Khatib's distance to the obstacle), so rho is the
//!   clearance and the force is summed over the obstacles in range.
//! - The local minimum: F_att + F_rep = 0 away from the goal ("Local Minima Problem").
//! - The virtual-force escape (the seed's "Optimized APF Algorithm", after Ma'arif et al.):
//!   the repulsion becomes K_rep (1 - rho/rho0) (x - x_o) / rho^3 and, once a local minimum is
//!   detected, a virtual force of magnitude K_vir / rho (rho of the nearest obstacle) is added
//!   perpendicular to the goal direction, in the horizontal plane. The seed writes
//!   (x_o - x) / rho^3 and F_vir = -K_vir / rho; taken literally the first points at the
//!   obstacle, so both signs are read as directions: the repulsion points away from the
//!   obstacle, and the minus is the virtual force's default side (clockwise seen from above,
//!   i.e. to the right of the goal direction).
//! - The tangential-force variant (the seed's video "Local Minima Solution with Tangential
//!   Force"; no equation is given): once a local minimum is detected, each obstacle in range adds
//!   a force as large as its Khatib repulsion along the horizontal tangent z x n of its surface
//!   (n the outward normal), all turning the same way round.
//!
//! Where the seed is silent we chose: the detection (see [`StallMonitor`]: the point barely
//! moves for `stall_time` with an obstacle in range and the goal not reached; the seed's "total
//! force zero" is the limit of it), the side (the side the total force already leans to, else
//! the seed's minus sign), and the end of an escape (when no obstacle is within rho0).
//!
//! Units: the forces are read as a velocity command [m/s], as the seed's Simulink feeds them
//! to the desired position and velocity (its "1.2 N" maximum attraction is K_att = 1.25), so
//! K_att [m/s], K_rep [m4/s], K_vir [m2/s]; the virtual variant's repulsion reads K_rep per
//! metre (the seed keeps the same number).

use nalgebra::Vector3;

use crate::model::{Real, Variable};
use crate::scene::SurfacePoint;

crate::parameter_set! {
    /// Seed 001's APF gains (its city: K_att = 1.25, K_rep = 0.5, rho0 = 2 m).
    pub struct ApfGains {
        k_att = Variable::parameter("k_att", 1.25, "m/s", "Attractive gain K_att: the normalized attraction's magnitude beyond att_norm_distance (seed 001's city: 1.25)").min(0.0).max(100.0),
        k_rep = Variable::parameter("k_rep", 0.5, "m4/s", "Repulsive gain K_rep of K_rep (1/rho - 1/rho0) / rho^2 (seed 001's city: 0.5; the virtual variant's K_rep (1 - rho/rho0) / rho^2 reads it per metre)").min(0.0).max(1000.0),
        rho0 = Variable::parameter("rho0", 2.0, "m", "Influence distance rho0 of an obstacle's repulsion (seed 001's city: 2 m)").min(0.01).max(100.0),
        k_vir = Variable::parameter("k_vir", 0.5, "m2/s", "Virtual force gain K_vir of K_vir / rho (escape = virtual; seed 001 gives no value)").min(0.0).max(1000.0),
        att_norm_distance = Variable::parameter("att_norm_distance", 1.0, "m", "The attraction is K_att (x_d - x) / max(|x_d - x|, att_norm_distance): normalized beyond this distance, linear inside").min(0.001).max(1000.0),
    }
}

/// The smallest distance the repulsion divides by [m]: a point on or inside a surface is
/// pushed out with the force it would feel 1 mm outside (finite, the largest there is).
pub const RHO_FLOOR: f64 = 1e-3;

/// How a local minimum is left.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Escape {
    /// Plain APF: the local minimum holds the point.
    None,
    /// The seed's optimized APF: its repulsion and the virtual force.
    Virtual,
    /// The tangential force along the obstacles' surfaces.
    Tangential,
}

impl Escape {
    /// The names the `escape` parameter takes.
    pub const NAMES: [&'static str; 3] = ["none", "virtual", "tangential"];

    /// The escape a name means.
    pub fn parse(name: &str) -> Option<Self> {
        match name.trim() {
            "none" => Some(Self::None),
            "virtual" => Some(Self::Virtual),
            "tangential" => Some(Self::Tangential),
            _ => None,
        }
    }
}

/// The forces at a point, for the command and for inspection [m/s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forces {
    pub attractive: Vector3<f64>,
    pub repulsive: Vector3<f64>,
    /// The virtual or tangential force (zero unless escaping).
    pub escape: Vector3<f64>,
    /// The clearance to the nearest obstacle in range (infinite when none is) [m].
    pub nearest: f64,
}

impl Forces {
    /// F_tot = F_att + F_rep + the escape force.
    pub fn total(&self) -> Vector3<f64> {
        self.attractive + self.repulsive + self.escape
    }

    /// True when some obstacle is within rho0.
    pub fn repelled(&self) -> bool {
        self.nearest.is_finite()
    }
}

/// The attraction towards `goal`, normalized beyond `att_norm_distance`.
pub fn attractive(g: &ApfGains<f64>, x: &Vector3<f64>, goal: &Vector3<f64>) -> Vector3<f64> {
    let e = goal - x;
    e * (g.k_att / e.norm().max(g.att_norm_distance))
}

/// The unit direction away from an obstacle's surface point and the distance to divide by (at
/// least [`RHO_FLOOR`]); none when the point is the query point itself.
fn away(x: &Vector3<f64>, o: &SurfacePoint) -> Option<(Vector3<f64>, f64)> {
    let offset = x - o.point;
    let length = offset.norm();
    if length <= 0.0 {
        return None;
    }
    // inside an obstacle the offset points inwards: out is the other way
    let sign = if o.distance < 0.0 { -1.0 } else { 1.0 };
    Some((offset * (sign / length), o.distance.max(RHO_FLOOR)))
}

/// The magnitude of one obstacle's repulsion at distance `rho` <= rho0.
fn repulsion_magnitude(g: &ApfGains<f64>, escape: Escape, rho: f64) -> f64 {
    match escape {
        // the seed's optimized APF: K_rep (1 - rho/rho0) / rho^2
        Escape::Virtual => g.k_rep * (1.0 - rho / g.rho0) / (rho * rho),
        // Khatib: K_rep (1/rho - 1/rho0) / rho^2
        Escape::None | Escape::Tangential => khatib(g.k_rep, g.rho0, rho),
    }
}

/// Khatib's repulsion magnitude K_rep (1/rho - 1/rho0) / rho^2 at distance `rho` <= rho0 (the
/// seed's F_rep), generic so FollowController's use of it differentiates exactly.
pub fn khatib<T: Real>(k_rep: T, rho0: T, rho: T) -> T {
    k_rep * (rho.recip() - rho0.recip()) / (rho * rho)
}

/// The horizontal unit vector z x u (u turned a quarter counter-clockwise seen from above);
/// none when u has no horizontal part.
fn left_of(u: &Vector3<f64>) -> Option<Vector3<f64>> {
    let turned = Vector3::new(-u.y, u.x, 0.0);
    let length = turned.norm();
    (length > 1e-12).then(|| turned / length)
}

/// An escape in progress: the side it turns to (+1 counter-clockwise, -1 clockwise, seen from
/// above).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Escaping {
    pub side: f64,
}

/// The forces at `x` from `goal` and the obstacles' nearest surface points `obstacles`;
/// `escaping` adds the escape force of `escape`.
pub fn forces(
    g: &ApfGains<f64>,
    escape: Escape,
    escaping: Option<Escaping>,
    x: &Vector3<f64>,
    goal: &Vector3<f64>,
    obstacles: &[SurfacePoint],
) -> Forces {
    let attraction = attractive(g, x, goal);
    let (mut repulsive, mut tangential, mut nearest) = (Vector3::zeros(), Vector3::zeros(), f64::INFINITY);
    for o in obstacles {
        let Some((n, rho)) = away(x, o) else { continue };
        if rho > g.rho0 {
            continue;
        }
        let magnitude = repulsion_magnitude(g, escape, rho);
        nearest = nearest.min(rho);
        repulsive += n * magnitude;
        if let (Some(e), Some(t)) = (escaping, left_of(&n)) {
            tangential += t * (e.side * magnitude);
        }
    }
    let escape_force = match (escape, escaping) {
        (Escape::Virtual, Some(e)) if nearest.is_finite() => {
            left_of(&(goal - x)).map_or(Vector3::zeros(), |l| l * (e.side * g.k_vir / nearest))
        }
        (Escape::Tangential, Some(_)) => tangential,
        _ => Vector3::zeros(),
    };
    Forces {
        attractive: attraction,
        repulsive,
        escape: escape_force,
        nearest,
    }
}

/// The side an escape turns to: the one the total force already leans to across `basis` (the
/// horizontal direction the escape force takes for side +1), else -1 (the seed's minus sign).
pub fn escape_side(total: &Vector3<f64>, basis: Option<Vector3<f64>>, scale: f64) -> f64 {
    match basis.map(|b| b.dot(total)) {
        Some(lean) if lean.abs() > 1e-6 * scale.max(1e-9) => lean.signum(),
        _ => -1.0,
    }
}

/// The basis of [`escape_side`] at `x`: z x (goal - x) for the virtual force, z x n of the
/// nearest obstacle for the tangential one.
pub fn side_basis(
    escape: Escape,
    x: &Vector3<f64>,
    goal: &Vector3<f64>,
    obstacles: &[SurfacePoint],
) -> Option<Vector3<f64>> {
    match escape {
        Escape::None => None,
        Escape::Virtual => left_of(&(goal - x)),
        Escape::Tangential => {
            let nearest = obstacles
                .iter()
                .filter_map(|o| away(x, o))
                .min_by(|a, b| a.1.total_cmp(&b.1))?;
            left_of(&nearest.0)
        }
    }
}

/// Local-minimum detection and the escape's latch, stepped once per sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StallMonitor {
    /// How long the stall condition has held [s].
    pub timer: f64,
    /// A local minimum is detected (plain APF: while the condition holds; with an escape:
    /// until the escape ends).
    pub stalled: bool,
    /// The escape in progress, if any.
    pub escaping: Option<Escaping>,
}

/// When a stall counts as a local minimum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StallRule {
    /// The point's speed below which it counts as not moving [m/s].
    pub speed: f64,
    /// How long it must not move [s].
    pub time: f64,
}

impl StallMonitor {
    /// No stall.
    pub const CLEAR: Self = Self {
        timer: 0.0,
        stalled: false,
        escaping: None,
    };

    /// One sample of `period`: the point moves at `speed`, feels `forces`, its goal is not yet
    /// reached (`seeking`); `side` picks the escape's side when one starts. The condition: an
    /// obstacle within rho0, the goal not reached and the speed below the rule's, for the
    /// rule's time. An escape ends when no obstacle is within rho0.
    pub fn step(
        &mut self,
        rule: &StallRule,
        escape: Escape,
        (forces, speed, seeking): (&Forces, f64, bool),
        period: f64,
        side: impl FnOnce() -> f64,
    ) {
        if self.escaping.is_some() {
            if !forces.repelled() || !seeking {
                *self = Self::CLEAR;
            }
            return;
        }
        let condition = forces.repelled() && seeking && speed < rule.speed;
        self.timer = if condition { self.timer + period } else { 0.0 };
        self.stalled = condition && self.timer >= rule.time - 1e-9 * period;
        if self.stalled && escape != Escape::None {
            self.escaping = Some(Escaping { side: side() });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: ApfGains<f64> = ApfGains {
        k_att: 1.25,
        k_rep: 0.5,
        rho0: 2.0,
        k_vir: 0.5,
        att_norm_distance: 1.0,
    };

    fn wall_point(x: &Vector3<f64>) -> SurfacePoint {
        // a wall x = 9.5 facing -x
        SurfacePoint {
            point: Vector3::new(9.5, x.y, x.z),
            distance: 9.5 - x.x,
        }
    }

    #[test]
    fn the_attraction_is_normalized_far_and_linear_near() {
        let goal = Vector3::new(20.0, 0.0, 7.0);
        let far = attractive(&G, &Vector3::new(0.0, 0.0, 7.0), &goal);
        assert!((far - Vector3::new(1.25, 0.0, 0.0)).norm() < 1e-15, "{far}");
        let near = attractive(&G, &Vector3::new(19.5, 0.0, 7.0), &goal);
        assert!((near - Vector3::new(0.625, 0.0, 0.0)).norm() < 1e-15, "{near}");
    }

    #[test]
    fn the_repulsion_is_khatibs_within_rho0_and_zero_beyond() {
        let goal = Vector3::new(20.0, 0.0, 7.0);
        let x = Vector3::new(8.5, 0.0, 7.0); // 1 m before the wall
        let f = forces(&G, Escape::None, None, &x, &goal, &[wall_point(&x)]);
        // 0.5 (1/1 - 1/2) / 1^2 = 0.25, away from the wall (-x)
        assert!((f.repulsive - Vector3::new(-0.25, 0.0, 0.0)).norm() < 1e-15, "{f:?}");
        assert_eq!(f.nearest, 1.0);
        // the seed's optimized repulsion at the same point: 0.5 (1 - 1/2) / 1 = 0.25 as well;
        // at 0.5 m: Khatib 0.5 (2 - 0.5) / 0.25 = 3, optimized 0.5 (0.75) / 0.25 = 1.5
        let x = Vector3::new(9.0, 0.0, 7.0);
        let khatib = forces(&G, Escape::None, None, &x, &goal, &[wall_point(&x)]);
        let optimized = forces(&G, Escape::Virtual, None, &x, &goal, &[wall_point(&x)]);
        assert!((khatib.repulsive.x + 3.0).abs() < 1e-12 && (optimized.repulsive.x + 1.5).abs() < 1e-12);
        let x = Vector3::new(7.0, 0.0, 7.0); // 2.5 m: out of range
        let f = forces(&G, Escape::None, None, &x, &goal, &[wall_point(&x)]);
        assert_eq!(f.repulsive, Vector3::zeros());
        assert!(!f.repelled());
        // inside the wall the push is still out of it (-x), at the 1 mm floor
        let x = Vector3::new(9.6, 0.0, 7.0);
        let inside = SurfacePoint {
            point: Vector3::new(9.5, 0.0, 7.0),
            distance: -0.1,
        };
        let f = forces(&G, Escape::None, None, &x, &goal, &[inside]);
        assert!(f.repulsive.x < -1e8 && f.repulsive.x.is_finite());
    }

    /// Plain APF moved by its force towards a goal behind a wall stops in front of it: the
    /// local minimum, where 0.5 (1/rho - 1/2) / rho^2 = 1.25 (rho = 0.645 m); each escape
    /// leaves it and reaches the goal.
    #[test]
    fn the_local_minimum_holds_plain_apf_and_the_escapes_leave_it() {
        let goal = Vector3::new(20.0, 0.0, 7.0);
        // the wall: x in [9.5, 10.5], y in [-3, 3]
        let nearest = |x: &Vector3<f64>| {
            let q = Vector3::new(x.x.clamp(9.5, 10.5), x.y.clamp(-3.0, 3.0), x.z);
            let d = (x - q).norm();
            SurfacePoint {
                point: if d > 0.0 { q } else { Vector3::new(9.5, x.y, x.z) },
                distance: if d > 0.0 { d } else { -(x.x - 9.5) },
            }
        };
        let rule = StallRule { speed: 0.05, time: 1.0 };
        let h = 0.01;
        for escape in [Escape::None, Escape::Virtual, Escape::Tangential] {
            let mut x = Vector3::new(0.0, 0.0, 7.0);
            let mut monitor = StallMonitor::CLEAR;
            let (mut detected, mut closest) = (None, f64::INFINITY);
            for k in 0..6000 {
                let o = [nearest(&x)];
                let f = forces(&G, escape, monitor.escaping, &x, &goal, &o);
                let v = f.total();
                let v = v * (1.5 / v.norm().max(1.5));
                let seeking = (goal - x).norm() > 0.3;
                let basis = side_basis(escape, &x, &goal, &o);
                monitor.step(&rule, escape, (&f, v.norm(), seeking), h, || {
                    escape_side(&f.total(), basis, G.k_att)
                });
                if monitor.stalled && detected.is_none() {
                    detected = Some(k as f64 * h);
                }
                closest = closest.min(o[0].distance);
                x += v * h;
            }
            let reached = (goal - x).norm() < 0.3;
            match escape {
                Escape::None => {
                    // stuck at the balance point in front of the wall, flagged
                    assert!(!reached && monitor.stalled, "{x}");
                    assert!((9.5 - x.x - 0.645).abs() < 0.005 && x.y == 0.0, "{x}");
                }
                _ => assert!(reached && detected.is_some(), "{escape:?}: {x}"),
            }
            // the point never touches the wall (the forces alone, no filter here)
            assert!(closest > 0.3, "{escape:?}: {closest}");
        }
    }

    #[test]
    fn the_escape_forces_point_across_the_goal_direction() {
        let goal = Vector3::new(20.0, 0.0, 7.0);
        let x = Vector3::new(8.5, 0.0, 7.0);
        let o = [wall_point(&x)];
        let right = Some(Escaping { side: -1.0 });
        let v = forces(&G, Escape::Virtual, right, &x, &goal, &o);
        // K_vir / rho = 0.5 to the right of +x: -y
        assert!((v.escape - Vector3::new(0.0, -0.5, 0.0)).norm() < 1e-15, "{v:?}");
        let t = forces(&G, Escape::Tangential, right, &x, &goal, &o);
        // as large as the repulsion (0.25), along the wall, clockwise: z x (-x) = -y, times -1
        assert!((t.escape - Vector3::new(0.0, 0.25, 0.0)).norm() < 1e-15, "{t:?}");
        assert!(t.escape.dot(&t.repulsive).abs() < 1e-15);
        assert_eq!(Escape::parse("tangential"), Some(Escape::Tangential));
        assert_eq!(Escape::parse("sideways"), None);
        // the side: the lean of the total force across the basis, else -1
        assert_eq!(
            escape_side(&Vector3::new(-1.0, 0.0, 0.0), left_of(&Vector3::x()), 1.0),
            -1.0
        );
        assert_eq!(
            escape_side(&Vector3::new(-1.0, 0.2, 0.0), left_of(&Vector3::x()), 1.0),
            1.0
        );
    }
}
