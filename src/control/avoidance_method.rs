//! FollowController's choice of avoidance (issue 20, item 4): seed 000's repulsive + vortex
//! field ([`super::reference`]), seed 004's fuzzy law on the depth camera's six image sections
//! ([`super::section_avoidance`]) or seed 001's APF repulsion on the range points
//! ([`super::range_apf`]). Every method acts before the safety filter, which projects whatever
//! acceleration results ([`super::safety`]).

use crate::model::Variable;

/// The avoidance a FollowController applies when `avoidance_enabled` is set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AvoidanceMethod {
    /// Seed 000: the repulsive + vortex reference shift, with its heuristics.
    Vortex,
    /// Seed 004: the fuzzy roll / pitch / thrust corrections from the six image sections.
    FuzzySections,
    /// Seed 001: Khatib's repulsion from the rays' detected points.
    Apf,
}

impl AvoidanceMethod {
    /// The names the `avoidance` parameter takes.
    pub const NAMES: [&'static str; 3] = ["vortex", "fuzzy-sections", "apf"];

    /// The method a name means.
    pub fn parse(name: &str) -> Option<Self> {
        match name.trim() {
            "vortex" => Some(Self::Vortex),
            "fuzzy-sections" => Some(Self::FuzzySections),
            "apf" => Some(Self::Apf),
            _ => None,
        }
    }
}

crate::parameter_set! {
    /// The settings of the fuzzy-sections and apf methods (the vortex field's are
    /// [`super::reference::FieldParams`]).
    pub struct AvoidanceGains {
        fuzzy_k_phi_max = Variable::parameter("fuzzy_k_phi_max", 0.3, "rad", "avoidance = fuzzy-sections: the roll correction k_phi at the top of seed 004's Fig. 3b surface (the seed gives no number: 0.3 rad, 2.9 m/s2 sideways)").min(0.0).max(1.0).display("deg"),
        fuzzy_thrust_fraction = Variable::parameter("fuzzy_thrust_fraction", 0.3, "1", "avoidance = fuzzy-sections: the climb k_T as a fraction of the hover thrust (seed 004 eq. 20: 30 % of u1_des)").min(0.0).max(1.0),
        fuzzy_climb_rate = Variable::parameter("fuzzy_climb_rate", 0.5, "m/s", "avoidance = fuzzy-sections: while the manoeuvre climbs, the altitude reference rises at this rate (state climb), so the altitude loop holds the climb instead of pulling it back; the seed climbs 'until free space appears' and gives no rate").min(0.0).max(10.0),
        fuzzy_climb_release = Variable::parameter("fuzzy_climb_release", 2.0, "s", "avoidance = fuzzy-sections: once nothing asks for a climb, the climb returns to 0 with this time constant (the camera no longer sees an obstacle it is passing over; the seed is silent)").min(0.01).max(1000.0),
        fuzzy_climb_max = Variable::parameter("fuzzy_climb_max", 2.0, "m", "avoidance = fuzzy-sections: the largest climb above the follow altitude").min(0.0).max(100.0),
        apf_k_rep = Variable::parameter("apf_k_rep", 0.5, "m4/s", "avoidance = apf: Khatib's gain K_rep of K_rep (1/rho - 1/rho0) / rho^2 per detected point, read as a velocity command (seed 001's city: 0.5)").min(0.0).max(1000.0),
        apf_rho0 = Variable::parameter("apf_rho0", 2.0, "m", "avoidance = apf: influence distance rho0 from the vehicle centre (seed 001's city: 2 m)").min(0.01).max(100.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_parses_to_its_method_and_nothing_else_does() {
        let methods: Vec<_> = AvoidanceMethod::NAMES
            .iter()
            .map(|n| AvoidanceMethod::parse(n))
            .collect();
        assert_eq!(
            methods,
            [
                Some(AvoidanceMethod::Vortex),
                Some(AvoidanceMethod::FuzzySections),
                Some(AvoidanceMethod::Apf)
            ]
        );
        assert_eq!(AvoidanceMethod::parse("fuzzy"), None);
        assert_eq!(AvoidanceMethod::parse(""), None);
    }
}
