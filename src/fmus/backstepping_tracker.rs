//! The `BacksteppingTracker` FMU: seed 002's follower law (backstepping position and attitude
//! loops; [`crate::control::backstepping`]) on the tracking family's interface
//! ([`super::tracker`]), with the family's switchable estimators: seed 002's extended state
//! observer (`eso`) and seed 001's wrench estimator.

use crate::control::backstepping::{Backstepping, BacksteppingGains};

crate::tracker_member! {
    /// Seed 002's backstepping law as a member of the tracking family.
    BacksteppingTracker = Backstepping<BacksteppingGains> {
        identifier: "BacksteppingTracker",
        description: "Tracking law: seed 002's follower law (position loop U^P = p_ddot_d - Gamma_1 P_tilde - Gamma_2 V_tilde, thrust and desired roll and pitch from it, backstepping attitude loop on the Euler-angle dynamics) on the tracking family's interface, with seed 002's extended state observer and seed 001's wrench estimator switchable",
        states: 0, crate::fmus::tracker::no_state_rows,
        euler_rates: true,
        est_c0_torque: 10.0,
    }
}
