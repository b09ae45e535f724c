//! The `MissionTrajectory` FMU: seed 003's inspection missions ([`crate::planning::Mission`])
//! as a reference source for the tracking family (its `ref_*` outputs are the family's
//! reference inputs) and for a fully actuated airframe (the roll and pitch reference). The
//! outputs are functions of time alone: no inputs, no states.

use crate::model::{Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::planning::{Derivatives, Mission};
use crate::variable_table;

use super::{tilting_ports, tracking_ports};

/// What every reference output says of its source.
const NOTE: &str = "; seed 003's mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment";

variable_table! {
    pub enum V {
        mission = Variable::text("mission", "coplanar-square", "Seed 003's mission (Table 1; NED read as ENU x, y with altitude up): coplanar-square (ascent 1 -> 4 m in 10 s, 2 m square sides of 5 s, yaw 0 -> 20 deg, to 40 s), coplanar-circle (ascent, one turn of R = 1 m about (1, 0) in 20 s, to 40 s), tilting-square (ascent with yaw 0 -> 5 deg, 10 s sides with the table's roll and pitch, to 60 s), tilting-circle (ascent, one turn of R = sqrt(2) m about (1, 1) in 40 s with roll -15 deg sin(alpha) and pitch 15 deg cos(alpha) eased in over 5 s, to 60 s)"),
        origin_x = Variable::parameter("origin_x", 0.0, "m", "Offset added to the mission's x (world ENU)").min(-1e6).max(1e6),
        origin_y = Variable::parameter("origin_y", 0.0, "m", "Offset added to the mission's y (world ENU)").min(-1e6).max(1e6),
        origin_z = Variable::parameter("origin_z", 0.0, "m", "Offset added to the mission's altitude z (world ENU; the mission starts 1 m above it)").min(-1e6).max(1e6),
        reference[tracking_ports::REFERENCE] = tracking_ports::reference_outputs(NOTE),
        attitude_reference[tilting_ports::ATTITUDE_REFERENCE] = tilting_ports::attitude_reference_outputs(NOTE, "roll: 0 on the co-planar missions, where the tracking law sets its own", "pitch: 0 on the co-planar missions, where the tracking law sets its own"),
        mission_end = Variable::output("mission_end", "s", "Time at which the mission ends, its 10 s of dead time included (the outputs hold after it)"),
        mission_start = Variable::discrete_local("mission_start", "s", "Simulation time at which the mission starts (the start time of the experiment)"),
    }
}

/// The FMU: the mission its parameter names (set when initialized).
#[derive(Clone, Debug, Default)]
pub struct MissionTrajectory {
    mission: Option<Mission>,
}

fn parse(store: &Store) -> Result<Mission, ModelError> {
    let name = &store.strings[V::mission.i()];
    Mission::parse(name).ok_or_else(|| ModelError::InvalidValue {
        name: "mission",
        value: format!("{name:?}"),
        reason: format!("must be one of {}", Mission::ALL.map(|(_, n)| n).join(", ")),
    })
}

impl Model for MissionTrajectory {
    const IDENTIFIER: &'static str = "MissionTrajectory";
    const DESCRIPTION: &'static str = "Seed 003's inspection missions: a vertical ascent, then a square or a circle with smooth yaw (and roll and pitch for the tilting airframe), 7th-degree polynomials continuous through the jerk; the tracking family's reference";
    const DIFFERENTIABLE: bool = false;

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 40.0,
            tolerance: 1e-6,
            step_size: 2e-3,
        }
    }

    fn new() -> Self {
        Self::default()
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        parse(store).map(|_| ())
    }

    fn initialize(&mut self, store: &mut Store, context: &Context) -> Result<(), ModelError> {
        store.reals[V::mission_start.i()] = store.time();
        self.reload(store, context)
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        let start = store.reals[V::mission_start.i()];
        if !start.is_finite() || start > store.time() + 1e-9 * store.time().abs().max(1.0) {
            return Err(ModelError::Failed(format!(
                "mission_start = {start} is after the time {}",
                store.time()
            )));
        }
        Ok(())
    }

    fn reload(&mut self, store: &Store, _context: &Context) -> Result<(), ModelError> {
        self.mission = Some(parse(store)?);
        Ok(())
    }

    fn equations<T: Real>(&self, _store: &Store, _reals: &mut [T]) {}

    fn discrete_outputs(&self, store: &mut Store) {
        let Some(mission) = self.mission else {
            return;
        };
        let start = store.reals[V::mission_start.i()];
        let sample = mission.at(store.time() - start);
        let r = &mut store.reals;
        let origin = [r[V::origin_x.i()], r[V::origin_y.i()], r[V::origin_z.i()]];
        let reference = V::reference.i();
        for (axis, (d, offset)) in sample.axes.iter().zip(origin).enumerate() {
            for order in 0..4 {
                r[reference + 3 * order + axis] = d[order] + if order == 0 { offset } else { 0.0 };
            }
        }
        r[reference + 12] = sample.yaw[0];
        r[reference + 13] = sample.yaw[1];
        r[V::attitude_reference.i()] = sample.yaw[2];
        let angles: [(usize, &Derivatives); 2] = [
            (V::attitude_reference.i() + 1, &sample.roll),
            (V::attitude_reference.i() + 4, &sample.pitch),
        ];
        for (slot, d) in angles {
            r[slot..slot + 3].copy_from_slice(&d[..3]);
        }
        r[V::mission_end.i()] = start + mission.duration();
    }

    fn parameters_reach_all_outputs() -> bool {
        true
    }

    fn probe_model() -> Self {
        Self {
            mission: Some(Mission::TiltingCircle),
        }
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        [3.0, 12.0, 27.0]
            .into_iter()
            .map(|t| {
                let mut s = defaults.clone();
                s.set_string(V::mission.i(), "tilting-circle".to_owned());
                s.set_time(t);
                s
            })
            .collect()
    }
}
