//! The `GeometricTracker` FMU: seed 001's geometric control on SO(3) (Lee, Leok and McClamroch;
//! [`crate::control::geometric`]) on the tracking family's interface ([`super::tracker`]).

use crate::control::geometric::{Geometric, GeometricGains};

crate::tracker_member! {
    /// Seed 001's geometric control as a member of the tracking family.
    GeometricTracker = Geometric<GeometricGains> {
        identifier: "GeometricTracker",
        description: "Tracking law: seed 001's geometric control on SO(3) (Lee, Leok and McClamroch: thrust along the desired b3, attitude error on the rotation group) on the tracking family's interface, with seed 001's wrench estimator switchable",
        states: 0, crate::fmus::tracker::no_state_rows,
        euler_rates: false,
        est_c0_torque: 10.0,
    }
}
