//! One file per FMU: its variable table and its `impl Model`. The registry lists them all;
//! the single shared library serves every FMU and picks the model by instantiation token.
#![forbid(unsafe_code)]

pub mod follow_controller;
pub mod person_following;
pub mod person_target;
pub mod proximity_sensors;
pub mod quadrotor;
pub mod wiring;

use std::sync::OnceLock;

use std::path::PathBuf;

use crate::model::{Context, ModelError, ModelInfo};
use crate::scene::{World, generate};

/// Every FMU this crate exports.
pub fn registry() -> &'static [ModelInfo] {
    static REGISTRY: OnceLock<Vec<ModelInfo>> = OnceLock::new();
    REGISTRY.get_or_init(|| {
        vec![
            ModelInfo::of::<quadrotor::Quadrotor>(),
            ModelInfo::of::<proximity_sensors::ProximitySensors>(),
            ModelInfo::of::<person_target::PersonTarget>(),
            ModelInfo::of::<follow_controller::FollowController>(),
            ModelInfo::of::<person_following::PersonFollowing>(),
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
/// `resources/scenes/`, else a file path. Errors name the file and the field.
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
        _ => PathBuf::from(name),
    };
    crate::scene::Scene::from_file(&path)
        .map(World::new)
        .map_err(|e| ModelError::Failed(format!("scene = \"{name}\": {e}")))
}
