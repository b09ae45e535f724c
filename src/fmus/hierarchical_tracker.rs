//! The `HierarchicalTracker` FMU: seed 001's hierarchical control (feedback linearization with
//! the virtual input; [`crate::control::hierarchical`]) on the tracking family's interface
//! ([`super::tracker`]).

use crate::control::hierarchical::{Hierarchical, HierarchicalGains};

crate::tracker_member! {
    /// Seed 001's hierarchical control as a member of the tracking family.
    HierarchicalTracker = Hierarchical<HierarchicalGains> {
        identifier: "HierarchicalTracker",
        description: "Tracking law: seed 001's hierarchical control (virtual input mu, thrust and desired roll and pitch from it, feedback linearization of the Euler-angle dynamics) on the tracking family's interface, with seed 001's wrench estimator switchable",
        states: 0, crate::fmus::tracker::no_state_rows,
        euler_rates: true,
        est_c0_torque: 10.0,
    }
}
