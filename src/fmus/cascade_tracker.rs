//! The `CascadeTracker` FMU: seed 000's cascade ([`crate::control::cascade`]) alone, on the
//! tracking family's interface ([`super::tracker`]): the first member of the family, and the
//! law FollowController flies behind its guidance and safety filter.

use crate::control::cascade::{Cascade, CascadeGains};

crate::tracker_member! {
    /// Seed 000's cascade as a member of the tracking family.
    CascadeTracker = Cascade<CascadeGains> {
        identifier: "CascadeTracker",
        description: "Tracking law: seed 000's cascade (heading-frame position PD, altitude PID with anti-windup, attitude and yaw PDs, priority mixer) on the tracking family's interface, with seed 001's wrench estimator switchable",
        states: 1, crate::fmus::tracker::altitude_integral_rows,
        euler_rates: false,
        est_c0_torque: 7.0,
    }
}
