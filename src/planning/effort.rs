//! The planner's work limit: every clearance test the search, the pruning and the corner
//! rounding make is counted, and planning stops with an error when it has made too many or
//! has run longer than its wall-clock limit. A plan either finishes within both, with a result
//! that depends only on the scene and the parameters, or fails with [`PlanError::TooMuchWork`].

use std::cell::Cell;
use std::time::{Duration, Instant};

use super::search::PlanError;

/// The most clearance tests one plan may make. Each adds at most one vertex to a search tree,
/// so this also bounds the planner's memory (about 150 bytes per vertex: under 0.5 GiB).
pub const MAX_CLEARANCE_TESTS: u64 = 3_000_000;
/// The most obstacle-distance evaluations one plan may make (a test costs one per obstacle
/// in the scene, plus one for the bounds): a few seconds of work.
pub const MAX_DISTANCE_EVALUATIONS: u64 = 1_500_000_000;
/// How often the clock is read [clearance tests].
const CLOCK_EVERY: u64 = 64;

/// The budget of one plan.
#[derive(Debug)]
pub struct Effort {
    tests: Cell<u64>,
    evaluations: Cell<u64>,
    started: Instant,
    time_limit: Duration,
    exceeded: Cell<Option<&'static str>>,
}

impl Effort {
    /// A fresh budget with a wall-clock limit of `time_limit_s` seconds.
    pub fn new(time_limit_s: f64) -> Self {
        Self {
            tests: Cell::new(0),
            evaluations: Cell::new(0),
            started: Instant::now(),
            // NaN (which clamp keeps) reads as no time at all
            time_limit: Duration::from_secs_f64(if time_limit_s >= 0.0 {
                time_limit_s.min(1e6)
            } else {
                0.0
            }),
            exceeded: Cell::new(None),
        }
    }

    /// Spends one clearance test over `obstacles` obstacles; false once any limit is passed
    /// (and from then on).
    pub fn spend(&self, obstacles: usize) -> bool {
        if self.exceeded.get().is_some() {
            return false;
        }
        let tests = self.tests.get() + 1;
        let evaluations = self.evaluations.get() + obstacles as u64 + 1;
        self.tests.set(tests);
        self.evaluations.set(evaluations);
        let exceeded = if tests > MAX_CLEARANCE_TESTS {
            Some("clearance tests")
        } else if evaluations > MAX_DISTANCE_EVALUATIONS {
            Some("obstacle-distance evaluations")
        } else if tests % CLOCK_EVERY == 0 && self.started.elapsed() > self.time_limit {
            Some("time")
        } else {
            None
        };
        self.exceeded.set(exceeded);
        exceeded.is_none()
    }

    /// Starts one search iteration: reads the clock (a nearest-vertex query far from a large
    /// tree can be slow) and returns false once any limit is passed.
    pub fn iterate(&self) -> bool {
        if self.exceeded.get().is_none() && self.started.elapsed() > self.time_limit {
            self.exceeded.set(Some("time"));
        }
        self.exceeded.get().is_none()
    }

    /// The clearance tests made so far.
    pub fn tests(&self) -> u64 {
        self.tests.get()
    }

    /// Err when a limit was passed.
    pub fn check(&self) -> Result<(), PlanError> {
        match self.exceeded.get() {
            None => Ok(()),
            Some(what) => Err(PlanError::TooMuchWork {
                what: what.to_owned(),
                detail: format!(
                    "{} clearance tests and {} obstacle-distance evaluations in {:.2} s (limits: {MAX_CLEARANCE_TESTS} tests, {MAX_DISTANCE_EVALUATIONS} evaluations, plan_time_limit = {} s)",
                    self.tests.get(),
                    self.evaluations.get(),
                    self.started.elapsed().as_secs_f64(),
                    self.time_limit.as_secs_f64()
                ),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_refuses_once_a_limit_is_passed_and_stays_refused() {
        let effort = Effort::new(60.0);
        let per_test = (MAX_DISTANCE_EVALUATIONS / 10) as usize;
        assert!((0..9).all(|_| effort.spend(per_test)));
        assert!(!effort.spend(per_test));
        assert!(!effort.spend(0));
        let error = effort.check().err().map(|e| e.to_string()).unwrap_or_default();
        assert!(error.contains("obstacle-distance evaluations"), "{error}");
    }

    #[test]
    fn a_zero_time_limit_stops_at_the_first_clock_reading() {
        let effort = Effort::new(0.0);
        let made = (0..10 * CLOCK_EVERY).take_while(|_| effort.spend(1)).count() as u64;
        assert_eq!(made, CLOCK_EVERY - 1);
        let error = effort.check().err().map(|e| e.to_string()).unwrap_or_default();
        assert!(error.contains("time"), "{error}");
    }
}
