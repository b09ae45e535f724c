//! The `PassivityTracker` FMU: seed 001's passivity-based control
//! ([`crate::control::passivity`]) on the tracking family's interface ([`super::tracker`]).

use crate::control::passivity::{Passivity, PassivityGains};

crate::tracker_member! {
    /// Seed 001's passivity-based control as a member of the tracking family.
    PassivityTracker = Passivity<PassivityGains> {
        identifier: "PassivityTracker",
        description: "Tracking law: seed 001's passivity-based control (outer PD with feed-forward, an inner loop shaping the Euler-angle dynamics without cancelling them; the seed's gains) on the tracking family's interface, with seed 001's wrench estimator switchable",
        states: 0, crate::fmus::tracker::no_state_rows,
        euler_rates: true,
        est_c0_torque: 10.0,
    }
}
