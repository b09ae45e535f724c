//! The `CascadeTracker` FMU: seed 000's cascade ([`crate::control::cascade`]) alone, on the
//! tracking family's interface ([`super::tracker`]): the first member of the family, and the
//! law FollowController flies behind its guidance and safety filter.

use super::tracker::{Tracker, TrackerLaw};
use crate::control::airframe_model::AirframeModel;
use crate::control::cascade::{Cascade, CascadeGains};
use crate::control::tracking::TrackingLaw;
use crate::model::{Real, Variable};

/// Seed 000's cascade as a member of the tracking family.
#[derive(Clone, Debug, Default)]
pub struct CascadeLaw;

impl TrackerLaw for CascadeLaw {
    const IDENTIFIER: &'static str = "CascadeTracker";
    const DESCRIPTION: &'static str = "Tracking law (seed 000's cascade: heading-frame position PD, altitude PID with anti-windup, attitude and yaw PDs, priority mixer) on the tracking family's interface: reference and vehicle state in, rotor speed commands out";
    const GAINS: usize = CascadeGains::ROWS;
    const INTEGRAL: bool = true;

    fn gain_rows() -> Vec<Variable> {
        CascadeGains::rows().to_vec()
    }

    fn law<T: Real>(gains: &[T], airframe: AirframeModel<T>) -> impl TrackingLaw<T> {
        Cascade {
            gains: CascadeGains::read(gains, 0),
            airframe,
        }
    }
}

/// The FMU.
pub type CascadeTracker = Tracker<CascadeLaw>;
