//! One file per FMU: its variable table and its `impl Model`. The registry lists them all;
//! the single shared library serves every FMU and picks the model by instantiation token.
#![forbid(unsafe_code)]

pub mod proximity_sensors;
pub mod quadrotor;

use std::sync::OnceLock;

use crate::model::ModelInfo;

/// Every FMU this crate exports.
pub fn registry() -> &'static [ModelInfo] {
    static REGISTRY: OnceLock<Vec<ModelInfo>> = OnceLock::new();
    REGISTRY.get_or_init(|| {
        vec![
            ModelInfo::of::<quadrotor::Quadrotor>(),
            ModelInfo::of::<proximity_sensors::ProximitySensors>(),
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
