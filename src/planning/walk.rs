//! Walking the path: constant speed with bounded acceleration at the start and the stop
//! (a trapezoidal speed profile in time), yaw along the tangent.

use super::path::SmoothPath;

/// The person at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkState {
    pub position: [f64; 2],
    pub velocity: [f64; 2],
    pub speed: f64,
    /// Unwrapped yaw = tangent angle [rad].
    pub yaw: f64,
    pub yaw_rate: f64,
    pub arrived: bool,
}

/// A path with a speed profile.
#[derive(Clone, Debug, PartialEq)]
pub struct Walk {
    pub path: SmoothPath,
    /// Cruise speed [m/s].
    pub speed: f64,
    /// Acceleration limit at start and stop [m/s^2].
    pub acceleration: f64,
}

impl Walk {
    /// Peak speed, ramp duration and ramp length (a triangle on short open paths).
    fn profile(&self) -> (f64, f64, f64) {
        let total = self.path.length();
        let ramp = self.speed * self.speed / (2.0 * self.acceleration);
        let peak = if !self.path.closed && 2.0 * ramp > total {
            (self.acceleration * total).sqrt()
        } else {
            self.speed
        };
        (peak, peak / self.acceleration, peak * peak / (2.0 * self.acceleration))
    }

    /// When the person reaches the goal (infinite on a closed loop).
    pub fn arrival_time(&self) -> f64 {
        if self.path.closed {
            return f64::INFINITY;
        }
        let (peak, ramp_time, ramp_length) = self.profile();
        2.0 * ramp_time + (self.path.length() - 2.0 * ramp_length) / peak
    }

    /// Arc length and speed at time t >= 0.
    fn progress(&self, t: f64) -> (f64, f64) {
        let (peak, ramp_time, ramp_length) = self.profile();
        let a = self.acceleration;
        let t = t.max(0.0);
        if t < ramp_time {
            return (0.5 * a * t * t, a * t);
        }
        if self.path.closed {
            return (ramp_length + peak * (t - ramp_time), peak);
        }
        let arrival = self.arrival_time();
        let brake = arrival - ramp_time;
        if t < brake {
            (ramp_length + peak * (t - ramp_time), peak)
        } else if t < arrival {
            let left = arrival - t;
            (self.path.length() - 0.5 * a * left * left, a * left)
        } else {
            (self.path.length(), 0.0)
        }
    }

    /// The person at time t (the walk starts at t = 0).
    pub fn at(&self, t: f64) -> WalkState {
        let (s, speed) = self.progress(t);
        let p = self.path.at(s);
        WalkState {
            position: p.position,
            velocity: [p.tangent[0] * speed, p.tangent[1] * speed],
            speed,
            yaw: p.heading,
            yaw_rate: p.curvature * speed,
            arrived: !self.path.closed && t >= self.arrival_time(),
        }
    }
}
