//! Seed 003's inspection missions (its Table 1): a vertical ascent, then a square or a circle,
//! then 10 s of dead time, for the co-planar and the tilting airframe. Every transition is the
//! seed's 7th-degree polynomial with zero velocity, acceleration and jerk at both ends,
//! s(tau) = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7, so position, velocity, acceleration and
//! jerk are continuous at every joint; the circle's angle runs on the same timing law.
//!
//! Frames: the seed writes NED (z down: "z: -1 -> -4"). Here the table's x and y are the ENU x
//! and y and its -z is the altitude (1 m -> 4 m up); yaw, roll and pitch keep the table's
//! numbers as ZYX angles in ENU/FLU. This is the seed's mission mirrored through the
//! horizontal plane, which keeps what its text says of it: the yaw turns x toward y, and on
//! the tilting circle roll = -15 deg sin(alpha), pitch = 15 deg cos(alpha) lean the thrust
//! axis outward, away from the centre (in the heading frame R e3 ~ (theta, -phi, 1) = 15 deg
//! (cos, sin) alpha; in the world the lean is turned by the 5 deg yaw), so a downward camera
//! looks at the centre.

use std::f64::consts::PI;

/// The four missions of Table 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mission {
    /// Ascent 0-10 s; sides of 2 m along +x, +y, -x, -y, 5 s each (10-30 s); yaw 0 -> 20 deg
    /// over 0-30 s; dead time to 40 s.
    CoplanarSquare,
    /// Ascent 0-10 s; one turn counter-clockwise of the circle R = 1 m about (1, 0) from the
    /// origin (10-30 s); yaw 0 -> 20 deg over 0-30 s; dead time to 40 s.
    CoplanarCircle,
    /// Ascent with yaw 0 -> 5 deg (0-10 s); sides of 10 s (10-50 s) with the table's roll and
    /// pitch transitions; dead time to 60 s.
    TiltingSquare,
    /// Ascent with yaw 0 -> 5 deg (0-10 s); one turn of the circle R = sqrt(2) m about (1, 1)
    /// (10-50 s) with roll = -15 deg sin(alpha), pitch = 15 deg cos(alpha), eased in over
    /// [`EASE_IN`]; dead time to 60 s.
    TiltingCircle,
}

/// The tilting circle's ease-in of the tilt [s] (the seed names an ease-in, not its length):
/// the 7th-degree transition from 0 to the full tilt over the first 5 s of the circle.
pub const EASE_IN: f64 = 5.0;

/// A quantity and its first three time derivatives.
pub type Derivatives = [f64; 4];

/// The mission at one instant: per axis (world ENU x, y, z) the position and its derivatives
/// up to the jerk, and the ZYX yaw, roll and pitch with theirs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MissionSample {
    pub axes: [Derivatives; 3],
    pub yaw: Derivatives,
    pub roll: Derivatives,
    pub pitch: Derivatives,
}

/// s(tau) and its first three derivatives in tau, for 0 <= tau <= 1 (held outside).
fn smoothstep(tau: f64) -> Derivatives {
    if tau <= 0.0 {
        return [0.0; 4];
    }
    if tau >= 1.0 {
        return [1.0, 0.0, 0.0, 0.0];
    }
    let t = tau;
    let t2 = t * t;
    let t3 = t2 * t;
    let t4 = t3 * t;
    [
        t4 * (35.0 - 84.0 * t + 70.0 * t2 - 20.0 * t3),
        t3 * (140.0 - 420.0 * t + 420.0 * t2 - 140.0 * t3),
        t2 * (420.0 - 1680.0 * t + 2100.0 * t2 - 840.0 * t3),
        t * (840.0 - 5040.0 * t + 8400.0 * t2 - 4200.0 * t3),
    ]
}

/// A change by `delta` over [start, end] on the 7th-degree law, at time `t`, with its time
/// derivatives.
fn transition(t: f64, start: f64, end: f64, delta: f64) -> Derivatives {
    let duration = end - start;
    let s = smoothstep((t - start) / duration);
    let mut scale = delta;
    s.map(|value| {
        let out = value * scale;
        scale /= duration;
        out
    })
}

/// `start` plus every transition (start, end, change) reached by `t`: contiguous changes of
/// one quantity, so the sum is the piecewise polynomial and is as smooth as each piece.
fn profile(t: f64, start: f64, changes: &[(f64, f64, f64)]) -> Derivatives {
    let mut sum = [start, 0.0, 0.0, 0.0];
    for &(t0, t1, delta) in changes {
        for (total, part) in sum.iter_mut().zip(transition(t, t0, t1, delta)) {
            *total += part;
        }
    }
    sum
}

/// cos(theta(t)) and sin(theta(t)) with their first three time derivatives (the chain rule).
fn cos_sin(theta: &Derivatives) -> (Derivatives, Derivatives) {
    let (s, c) = theta[0].sin_cos();
    let [_, w1, w2, w3] = *theta;
    let cos = [
        c,
        -s * w1,
        -c * w1 * w1 - s * w2,
        s * w1 * w1 * w1 - 3.0 * c * w1 * w2 - s * w3,
    ];
    let sin = [
        s,
        c * w1,
        -s * w1 * w1 + c * w2,
        -c * w1 * w1 * w1 - 3.0 * s * w1 * w2 + c * w3,
    ];
    (cos, sin)
}

/// The product f g with its first three derivatives (Leibniz).
fn product(f: &Derivatives, g: &Derivatives) -> Derivatives {
    [
        f[0] * g[0],
        f[1] * g[0] + f[0] * g[1],
        f[2] * g[0] + 2.0 * f[1] * g[1] + f[0] * g[2],
        f[3] * g[0] + 3.0 * f[2] * g[1] + 3.0 * f[1] * g[2] + f[0] * g[3],
    ]
}

/// A scaled copy.
fn scaled(f: &Derivatives, k: f64) -> Derivatives {
    f.map(|x| x * k)
}

/// The circle about `centre` through the origin, one counter-clockwise turn over [start, end]:
/// the x and y axes (the origin minus the centre's offset is exact at the start).
fn circle(t: f64, centre: [f64; 2], start: f64, end: f64) -> ([Derivatives; 2], Derivatives) {
    let radius = centre[0].hypot(centre[1]);
    let theta0 = (-centre[1]).atan2(-centre[0]);
    let theta = profile(t, theta0, &[(start, end, 2.0 * PI)]);
    let (cos, sin) = cos_sin(&theta);
    let (c0, s0) = (theta0.cos(), theta0.sin());
    let mut x = scaled(&cos, radius);
    let mut y = scaled(&sin, radius);
    x[0] = radius * (cos[0] - c0);
    y[0] = radius * (sin[0] - s0);
    ([x, y], theta)
}

const ASCENT: [(f64, f64, f64); 1] = [(0.0, 10.0, 3.0)];
const START_ALTITUDE: f64 = 1.0;

impl Mission {
    /// Every mission and its parameter value.
    pub const ALL: [(Mission, &'static str); 4] = [
        (Mission::CoplanarSquare, "coplanar-square"),
        (Mission::CoplanarCircle, "coplanar-circle"),
        (Mission::TiltingSquare, "tilting-square"),
        (Mission::TiltingCircle, "tilting-circle"),
    ];

    /// The mission a parameter value names.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(_, n)| *n == name).map(|(m, _)| *m)
    }

    /// Its parameter value.
    pub fn name(self) -> &'static str {
        Self::ALL.iter().find(|(m, _)| *m == self).map_or("", |(_, n)| n)
    }

    /// The end of the mission, dead time included [s].
    pub fn duration(self) -> f64 {
        match self {
            Mission::CoplanarSquare | Mission::CoplanarCircle => 40.0,
            Mission::TiltingSquare | Mission::TiltingCircle => 60.0,
        }
    }

    /// The instants where one polynomial piece meets the next [s].
    pub fn joints(self) -> Vec<f64> {
        match self {
            Mission::CoplanarSquare => vec![0.0, 10.0, 15.0, 20.0, 25.0, 30.0],
            Mission::CoplanarCircle => vec![0.0, 10.0, 30.0],
            Mission::TiltingSquare => vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0],
            Mission::TiltingCircle => vec![0.0, 10.0, 10.0 + EASE_IN, 50.0],
        }
    }

    /// The mission at mission time `t` [s] (held at the start before 0 and at the end after).
    pub fn at(self, t: f64) -> MissionSample {
        let deg = PI / 180.0;
        let z = profile(t, START_ALTITUDE, &ASCENT);
        let zero = [0.0; 4];
        match self {
            Mission::CoplanarSquare => MissionSample {
                axes: [
                    profile(t, 0.0, &[(10.0, 15.0, 2.0), (20.0, 25.0, -2.0)]),
                    profile(t, 0.0, &[(15.0, 20.0, 2.0), (25.0, 30.0, -2.0)]),
                    z,
                ],
                yaw: profile(t, 0.0, &[(0.0, 30.0, 20.0 * deg)]),
                roll: zero,
                pitch: zero,
            },
            Mission::CoplanarCircle => {
                let ([x, y], _) = circle(t, [1.0, 0.0], 10.0, 30.0);
                MissionSample {
                    axes: [x, y, z],
                    yaw: profile(t, 0.0, &[(0.0, 30.0, 20.0 * deg)]),
                    roll: zero,
                    pitch: zero,
                }
            }
            Mission::TiltingSquare => {
                let tilt = 15.0 * deg;
                MissionSample {
                    axes: [
                        profile(t, 0.0, &[(10.0, 20.0, 2.0), (30.0, 40.0, -2.0)]),
                        profile(t, 0.0, &[(20.0, 30.0, 2.0), (40.0, 50.0, -2.0)]),
                        z,
                    ],
                    yaw: profile(t, 0.0, &[(0.0, 10.0, 5.0 * deg)]),
                    roll: profile(
                        t,
                        0.0,
                        &[
                            (10.0, 20.0, -tilt),
                            (20.0, 30.0, tilt),
                            (30.0, 40.0, -tilt),
                            (40.0, 50.0, tilt),
                        ],
                    ),
                    pitch: profile(t, 0.0, &[(20.0, 30.0, tilt), (30.0, 40.0, -tilt), (40.0, 50.0, -tilt)]),
                }
            }
            Mission::TiltingCircle => {
                let ([x, y], alpha) = circle(t, [1.0, 1.0], 10.0, 50.0);
                let (cos, sin) = cos_sin(&alpha);
                let ease = profile(t, 0.0, &[(10.0, 10.0 + EASE_IN, 15.0 * deg)]);
                MissionSample {
                    axes: [x, y, z],
                    yaw: profile(t, 0.0, &[(0.0, 10.0, 5.0 * deg)]),
                    roll: scaled(&product(&sin, &ease), -1.0),
                    pitch: product(&cos, &ease),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every quantity of a sample, each with its derivatives.
    fn channels(s: &MissionSample) -> [Derivatives; 6] {
        [s.axes[0], s.axes[1], s.axes[2], s.yaw, s.roll, s.pitch]
    }

    /// Position, velocity, acceleration and jerk are continuous at every joint: the two sides,
    /// 2e-12 s apart, differ by at most 1e-9. The largest snap on these missions is the 2 m
    /// square side in 5 s, 2 * 840 / 5^4 = 2.7 m/s^4, so a continuous jerk moves < 1e-11 over
    /// the gap; a piece that started with a non-zero derivative would jump by its value.
    #[test]
    fn every_channel_is_continuous_through_the_jerk_at_every_joint() {
        for (mission, name) in Mission::ALL {
            for joint in mission.joints() {
                let (before, after) = (mission.at(joint - 1e-12), mission.at(joint + 1e-12));
                for (k, (b, a)) in channels(&before).iter().zip(channels(&after)).enumerate() {
                    for order in 0..4 {
                        let jump = (b[order] - a[order]).abs();
                        assert!(
                            jump <= 1e-9,
                            "{name} at {joint} s: channel {k} derivative {order} jumps {jump}"
                        );
                    }
                }
            }
        }
    }

    /// Each derivative is the time derivative of the one before: central differences with
    /// h = 1e-5 s have a truncation error ~ h^2 |f'''| / 6 < 1e-7 and a rounding error ~
    /// 1e-16 * 4 / h < 1e-10, so 1e-6 relative to the derivative's magnitude there (or to 1).
    #[test]
    fn the_derivatives_are_the_derivatives() {
        let h = 1e-5;
        for (mission, name) in Mission::ALL {
            let mut t = 0.05;
            while t < mission.duration() {
                let (minus, plus) = (mission.at(t - h), mission.at(t + h));
                let now = mission.at(t);
                for (k, ((m, p), n)) in channels(&minus)
                    .iter()
                    .zip(channels(&plus))
                    .zip(channels(&now))
                    .enumerate()
                {
                    for order in 0..3 {
                        let numeric = (p[order] - m[order]) / (2.0 * h);
                        let error = (numeric - n[order + 1]).abs();
                        assert!(
                            error <= 1e-6 * n[order + 1].abs().max(1.0),
                            "{name} at {t} s: channel {k} d{order}/dt {numeric} vs {}",
                            n[order + 1]
                        );
                    }
                }
                t += 0.37;
            }
        }
    }

    #[test]
    fn the_table_is_met() {
        let deg = PI / 180.0;
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        for (mission, _) in Mission::ALL {
            let start = mission.at(0.0);
            assert!(close(start.axes[2][0], 1.0) && close(start.axes[0][0], 0.0) && close(start.axes[1][0], 0.0));
            let top = mission.at(10.0);
            assert!(close(top.axes[2][0], 4.0) && close(top.axes[0][0], 0.0) && close(top.axes[1][0], 0.0));
            let end = mission.at(mission.duration());
            assert!(close(end.axes[0][0], 0.0) && close(end.axes[1][0], 0.0) && close(end.axes[2][0], 4.0));
            assert!(end.axes.iter().all(|a| a[1..].iter().all(|&d| d == 0.0)));
        }
        let square = Mission::CoplanarSquare;
        for (t, x, y) in [(15.0, 2.0, 0.0), (20.0, 2.0, 2.0), (25.0, 0.0, 2.0)] {
            let s = square.at(t);
            assert!(close(s.axes[0][0], x) && close(s.axes[1][0], y), "{t}: {s:?}");
        }
        assert!(close(square.at(30.0).yaw[0], 20.0 * deg));
        // the circle: R = 1 about (1, 0), half way round at (2, 0)
        let s = Mission::CoplanarCircle.at(20.0);
        assert!(close(s.axes[0][0], 2.0) && close(s.axes[1][0], 0.0), "{s:?}");
        for t in [12.0, 17.0, 26.0] {
            let s = Mission::CoplanarCircle.at(t);
            assert!(close((s.axes[0][0] - 1.0).hypot(s.axes[1][0]), 1.0));
        }
        // the tilting square's attitude at the corners
        let tilting = Mission::TiltingSquare;
        for (t, roll, pitch) in [
            (20.0, -15.0, 0.0),
            (30.0, 0.0, 15.0),
            (40.0, -15.0, 0.0),
            (50.0, 0.0, -15.0),
        ] {
            let s = tilting.at(t);
            assert!(
                close(s.roll[0], roll * deg) && close(s.pitch[0], pitch * deg),
                "{t}: {s:?}"
            );
            assert!(close(s.yaw[0], 5.0 * deg));
        }
        // the tilting circle leans its thrust axis outward by 15 deg once eased in: R e3 of the
        // attitude, in the world, points away from the centre within the 5 deg yaw (plus < 1 deg
        // from composing roll and pitch of up to 15 deg in ZYX order), and its tilt
        // from the vertical is 15 deg within 0.1 deg (roll and pitch of 10.6 deg compose to
        // slightly less than their root sum square)
        let circle = Mission::TiltingCircle;
        for t in [16.0, 23.0, 31.0, 44.0] {
            let s = circle.at(t);
            let (dx, dy) = (s.axes[0][0] - 1.0, s.axes[1][0] - 1.0);
            assert!(close(dx.hypot(dy), 2f64.sqrt()));
            let q = crate::math::attitude::quaternion_from_euler(s.roll[0], s.pitch[0], s.yaw[0]);
            let up = crate::math::attitude::rotation_matrix(&q).column(2).into_owned();
            let off_radial = ((up.x * dx + up.y * dy) / (up.xy().norm() * dx.hypot(dy))).acos();
            assert!(off_radial <= 6.0 * deg, "{t}: {} deg off radial", off_radial / deg);
            assert!(
                (up.z.acos() - 15.0 * deg).abs() < 0.1 * deg,
                "{t}: tilt {} deg",
                up.z.acos() / deg
            );
        }
        assert_eq!(circle.at(10.0).roll[0], 0.0);
    }

    #[test]
    fn names_round_trip() {
        for (mission, name) in Mission::ALL {
            assert_eq!(Mission::parse(name), Some(mission));
            assert_eq!(mission.name(), name);
        }
        assert_eq!(Mission::parse("square"), None);
    }
}
