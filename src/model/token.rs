//! The instantiation token (FMI 3) / GUID (FMI 2): a hash of the generated interface.

use super::variables::{Kind, Variable};

/// FNV-1a over `bytes` from the given offset basis (64-bit).
pub(crate) fn fnv1a64(bytes: &[u8], basis: u64) -> u64 {
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes
        .iter()
        .fold(basis, |hash, &b| (hash ^ u64::from(b)).wrapping_mul(PRIME))
}

/// The standard FNV-1a 64 offset basis.
pub(crate) const FNV_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

/// A checksum of `bytes` (FNV-1a 64): detects truncation and corruption of serialized states.
pub fn checksum(bytes: &[u8]) -> u64 {
    fnv1a64(bytes, FNV_BASIS)
}

/// A GUID-formatted hash of everything an importer relies on: the model identifier and,
/// per variable, name, value reference, type, causality, variability, initial, unit and start.
/// Any change to the interface changes the token, so a stale modelDescription is refused.
pub fn interface_token(identifier: &str, table: &[Variable]) -> String {
    let mut canonical = format!("quadfmu-interface-v1;{identifier};");
    for (vr, v) in table.iter().enumerate() {
        let start = match &v.kind {
            Kind::Real { start, .. } => start.map(|s| format!("{:016x}", s.to_bits())),
            Kind::Integer { start, .. } => start.map(|s| s.to_string()),
            Kind::Boolean { start } => start.map(|s| s.to_string()),
            Kind::String { start } => start.map(str::to_owned),
        };
        canonical.push_str(&format!(
            "{vr}|{}|{:?}|{:?}|{:?}|{:?}|{}|{:?};",
            v.name,
            v.type_names(),
            v.causality,
            v.variability,
            v.initial,
            v.unit(),
            start
        ));
    }
    let high = fnv1a64(canonical.as_bytes(), FNV_BASIS);
    let low = fnv1a64(canonical.as_bytes(), FNV_BASIS ^ 0x5bd1_e995_9e37_79b9);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        high >> 32,
        (high >> 16) & 0xffff,
        high & 0xffff,
        low >> 48,
        low & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{internal_step_variable, time_variable};

    #[test]
    fn token_is_guid_shaped_and_changes_with_the_interface() {
        let table = vec![time_variable(), internal_step_variable()];
        let token = interface_token("M", &table);
        assert_eq!(token.len(), 38);
        assert!(token.starts_with('{') && token.ends_with('}'));
        assert_ne!(token, interface_token("N", &table));
        let mut changed = table.clone();
        changed[1].name = "h".into();
        assert_ne!(token, interface_token("M", &changed));
        assert_eq!(token, interface_token("M", &table));
    }
}
