//! One file per FMU: its variable table and its `impl Model`. The registry lists them all;
//! the single shared library serves every FMU and picks the model by instantiation token.
#![forbid(unsafe_code)]

pub mod apf_navigator;
pub mod asmc_tracker;
pub mod backstepping_tracker;
pub mod cascade_tracker;
pub mod depth_sections;
pub mod follow_controller;
mod follow_state;
pub mod geometric_tracker;
pub mod hierarchical_tracker;
pub mod holocopter_controller;
pub mod mission_trajectory;
pub mod nmpc_controller;
pub mod passivity_tracker;
pub mod person_following;
pub mod person_target;
pub mod ports;
pub mod proximity_sensors;
pub mod quadrotor;
pub mod section_ports;
pub mod tilting_ports;
pub mod tilting_quadrotor;
pub mod tracker;
pub mod tracking_ports;
pub mod wiring;

use std::sync::OnceLock;

use std::path::PathBuf;

use crate::model::{Context, ModelError, ModelInfo, Store};
use crate::scene::{World, generate};

/// Every FMU this crate exports.
pub fn registry() -> &'static [ModelInfo] {
    static REGISTRY: OnceLock<Vec<ModelInfo>> = OnceLock::new();
    REGISTRY.get_or_init(|| {
        vec![
            ModelInfo::of::<quadrotor::Quadrotor>(),
            ModelInfo::of::<proximity_sensors::ProximitySensors>(),
            ModelInfo::of::<depth_sections::DepthSections>(),
            ModelInfo::of::<person_target::PersonTarget>(),
            ModelInfo::of::<follow_controller::FollowController>(),
            ModelInfo::of::<person_following::PersonFollowing>(),
            ModelInfo::of::<cascade_tracker::CascadeTracker>(),
            ModelInfo::of::<geometric_tracker::GeometricTracker>(),
            ModelInfo::of::<hierarchical_tracker::HierarchicalTracker>(),
            ModelInfo::of::<passivity_tracker::PassivityTracker>(),
            ModelInfo::of::<asmc_tracker::AsmcTracker>(),
            ModelInfo::of::<backstepping_tracker::BacksteppingTracker>(),
            ModelInfo::of::<apf_navigator::ApfNavigator>(),
            ModelInfo::of::<mission_trajectory::MissionTrajectory>(),
            ModelInfo::of::<tilting_quadrotor::TiltingQuadrotor>(),
            ModelInfo::of::<holocopter_controller::HolocopterController>(),
            ModelInfo::of::<nmpc_controller::NmpcController>(),
        ]
    })
}

/// The model whose instantiation token (FMI 2 GUID) is `token`.
pub fn by_token(token: &str) -> Option<&'static ModelInfo> {
    registry().iter().find(|info| info.token == token)
}

/// The model with this `modelIdentifier`.
pub fn by_identifier(identifier: &str) -> Option<&'static ModelInfo> {
    registry().iter().find(|info| info.identifier == identifier)
}

/// Loads the scene a `scene` parameter names: a bundled scene in the FMU's
/// `resources/scenes/`; else, for a bundled name (no resource folder given, or no such file
/// in it), that scene generated in memory, the same scene as its file; else a file path.
/// Errors name the file and the field.
pub fn load_scene(name: &str, context: &Context) -> Result<World, ModelError> {
    if name.trim().is_empty() {
        return Err(ModelError::Failed(format!(
            "scene is empty: give a bundled scene ({}) or the path of a scene file",
            generate::BUNDLED.join(", ")
        )));
    }
    let bundled = context
        .resources
        .as_ref()
        .map(|r| r.join("scenes").join(format!("{name}.json")));
    let path = match bundled {
        Some(path) if path.is_file() => path,
        // without the resource folder, a bundled scene is generated as scene-gen writes it
        // (before any file of that name, so a bundled name means the same scene everywhere)
        _ if generate::BUNDLED.contains(&name) => {
            return generate::bundled(name)
                .map(World::new)
                .map_err(|e| ModelError::Failed(format!("scene = \"{name}\": {e}")));
        }
        _ => PathBuf::from(name),
    };
    crate::scene::Scene::from_file(&path)
        .map(World::new)
        .map_err(|e| ModelError::Failed(format!("scene = \"{name}\": {e}")))
}

/// Parses a list of points "a, b; c, d; ..." (empty entries skipped), each entry `counts`
/// finite numbers (one of the counts given); a bad entry is an error naming `name[i]`, the entry
/// and `expected`.
pub fn parse_points(name: &str, text: &str, counts: &[usize], expected: &str) -> Result<Vec<Vec<f64>>, ModelError> {
    text.split(';')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .enumerate()
        .map(|(i, entry)| {
            let numbers: Option<Vec<f64>> = entry
                .split(',')
                .map(|v| v.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
                .collect();
            match numbers {
                Some(numbers) if counts.contains(&numbers.len()) => Ok(numbers),
                _ => Err(ModelError::Failed(format!(
                    "{name}[{i}] = \"{entry}\": expected {expected}"
                ))),
            }
        })
        .collect()
}

/// Refuses an empty rotor speed range: the real at `w_max` must exceed the one at `w_min`.
pub fn check_speed_range(store: &crate::model::Store, w_min: usize, w_max: usize) -> Result<(), ModelError> {
    let r = &store.reals;
    if r[w_max] <= r[w_min] {
        return Err(ModelError::invalid(
            "w_max",
            r[w_max],
            format!("must exceed w_min = {}", r[w_min]),
        ));
    }
    Ok(())
}

/// The first sample instant k period after `now` (a sampled model's next ME time event).
pub fn next_sample(now: f64, period: f64) -> Option<f64> {
    let mut next = ((now / period).floor() + 1.0) * period;
    if next <= now {
        next += period;
    }
    next.is_finite().then_some(next)
}

/// Normalizes the attitude quaternion at `slots` (w, x, y, z), refusing one of norm ~0.
pub fn normalize_quaternion(store: &mut crate::model::Store, slots: [usize; 4]) -> Result<(), ModelError> {
    let norm = slots
        .iter()
        .map(|&i| store.reals[i] * store.reals[i])
        .sum::<f64>()
        .sqrt();
    if norm.is_nan() || norm <= 1e-6 {
        return Err(ModelError::invalid(
            "qw",
            store.reals[slots[0]],
            format!("the attitude quaternion has norm {norm}; it must be non-zero"),
        ));
    }
    for i in slots {
        store.reals[i] /= norm;
    }
    Ok(())
}

/// Refuses a `layout` parameter that names no rotor layout.
pub fn check_layout(layout: &str) -> Result<(), ModelError> {
    match crate::physics::layout::Layout::parse(layout) {
        Some(_) => Ok(()),
        None => Err(ModelError::InvalidValue {
            name: "layout",
            value: format!("{layout:?}"),
            reason: "must be \"+\" or \"x\"".to_owned(),
        }),
    }
}

/// Probe point `k`'s rotor layout: "+" and "x" in turn, rotor 1's spin flipped every other
/// pair, so the probed structure covers every layout's torque terms.
pub fn vary_rotor_layout(store: &mut crate::model::Store, layout: usize, rotor_1_clockwise: usize, k: usize) {
    store.set_string(layout, if k % 2 == 0 { "+" } else { "x" }.to_owned());
    store.booleans[rotor_1_clockwise] = k % 4 < 2;
}

/// Sample-and-hold of a sensor's inputs in Co-Simulation: with `period` > 0, `current` is
/// copied into the `held` slots at the first evaluation of each sample interval (the multiples
/// of `period`), and the held values are returned until the next; `sample_slot` holds 1 + the
/// index of the last sample (0 before the first). With `period` 0 the current values are
/// returned. The second value is the noise sample index: the sample's index, or with no hold
/// the time's bits.
pub fn sample_and_hold<const N: usize>(
    store: &mut Store,
    period: f64,
    held: [usize; N],
    sample_slot: usize,
    current: [f64; N],
) -> ([f64; N], u64) {
    if period <= 0.0 {
        return (current, store.time().to_bits());
    }
    let index = (store.time() / period + 1e-9).floor().max(0.0);
    if store.reals[sample_slot] != index + 1.0 {
        for (slot, value) in held.iter().zip(current) {
            store.reals[*slot] = value;
        }
        store.reals[sample_slot] = index + 1.0;
    }
    (held.map(|slot| store.reals[slot]), index as u64)
}

/// A restored [`sample_and_hold`] counter must be 0 or 1 + the index of a sample at or before
/// the time.
pub fn check_held_sample(store: &Store, period: f64, sample_slot: usize) -> Result<(), ModelError> {
    let held = store.reals[sample_slot];
    let latest = if period > 0.0 {
        (store.time() / period + 1e-9).floor().max(0.0) + 1.0
    } else {
        0.0
    };
    if held < 0.0 || held.fract() != 0.0 || held > latest {
        return Err(ModelError::Failed(format!(
            "held_sample = {held} is not 0 or 1 + the index of a sample at or before the time {} (at most {latest})",
            store.time()
        )));
    }
    Ok(())
}

/// Sample-and-hold is a Co-Simulation feature: a positive period `name` in Model Exchange is
/// an error.
pub fn check_hold_interface(period: f64, context: &Context, name: &'static str) -> Result<(), ModelError> {
    if period > 0.0 && !context.co_simulation {
        return Err(ModelError::invalid(
            name,
            period,
            "sample-and-hold is a Co-Simulation feature; in Model Exchange set it to 0",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::registry;
    use crate::math::rng::SplitMix64;

    /// An integrator stage's `derivatives` must give every derivative bit for bit as the full
    /// `equations` do, at the start values and at random states and inputs.
    #[test]
    fn derivatives_match_the_equations_in_every_model() {
        let mut rng = SplitMix64::new(17);
        for info in registry() {
            let model = info.new_model();
            for trial in 0..20 {
                let mut store = info.defaults();
                if trial > 0 {
                    for &index in info.states.iter().map(|(s, _)| s).chain(&info.inputs) {
                        store.reals[index] += rng.uniform(-1.0, 1.0);
                    }
                }
                let mut full = store.reals.clone();
                model.equations_f64(&store, &mut full);
                let mut stage = store.reals.clone();
                model.derivatives_f64(&store, &mut stage);
                for &(_, derivative) in &info.states {
                    assert_eq!(
                        full[derivative].to_bits(),
                        stage[derivative].to_bits(),
                        "{}: {}",
                        info.identifier,
                        info.variables[derivative].name
                    );
                }
            }
        }
    }
}
