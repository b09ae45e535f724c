//! FMU states: in-memory snapshots and their serialized form.
//!
//! Serialized format, version 1, all integers little-endian, no pointers:
//! ```text
//! magic "QFMUSTAT" | u32 format version | u32 token length | token (UTF-8)
//! | u8 interface (0 ME, 1 CS) | u8 mode | f64 last step time | u32 variable count
//! | per variable: u8 type tag (0 Real, 1 Integer, 2 Boolean, 3 String) + value
//!   (f64 bits / i32 / u8 / u32 length + UTF-8)
//! | u64 FNV-1a checksum of every byte before it
//! ```
//! A blob from another model (token), another format version, another interface, with a
//! wrong length or checksum, non-finite reals or invalid UTF-8 is refused with a message. The
//! checksum catches accidents; a blob that was edited and resealed must also describe a state
//! the instance could be in ([`Instance::check_restorable`]), or it is refused.

use super::instance::Instance;
use super::sequence::Mode;
use super::types::Interface;
use crate::model::{DynModel, Kind, Store};

const MAGIC: &[u8; 8] = b"QFMUSTAT";
const FORMAT_VERSION: u32 = 1;
const SNAPSHOT_COOKIE: u64 = 0x736e_6170_7368_6f74; // "snapshot"

/// An in-memory FMU state (what an `fmi2FMUstate` / `fmi3FMUState` points to).
pub struct Snapshot {
    cookie: u64,
    pub token: &'static str,
    pub interface: Interface,
    pub mode: Mode,
    pub store: Store,
    pub model: Box<dyn DynModel>,
    pub last_step_time: f64,
}

impl Snapshot {
    /// Captures the instance.
    pub fn capture(instance: &Instance) -> Self {
        Self {
            cookie: SNAPSHOT_COOKIE,
            token: &instance.info.token,
            interface: instance.interface,
            mode: instance.mode,
            store: instance.store.clone(),
            model: instance.model.clone_box(),
            last_step_time: instance.last_step_time,
        }
    }

    /// True for a live snapshot (guards against stale or foreign pointers).
    pub fn is_live(&self) -> bool {
        self.cookie == SNAPSHOT_COOKIE
    }

    /// Marks the snapshot dead before its memory is released.
    pub fn kill(&mut self) {
        self.cookie = 0;
    }

    /// Checks the snapshot belongs to `instance`'s model and interface type.
    pub fn check_fits(&self, instance: &Instance) -> Result<(), String> {
        if self.token != instance.info.token {
            return Err(format!(
                "the FMU state belongs to another model (token {}), not {} ({})",
                self.token, instance.info.identifier, instance.info.token
            ));
        }
        if self.interface != instance.interface {
            return Err(interface_mismatch(self.interface, instance.interface));
        }
        Ok(())
    }

    /// Restores the snapshot into `instance`.
    pub fn restore_into(&self, instance: &mut Instance) -> Result<(), String> {
        self.check_fits(instance)?;
        instance.restore(
            self.store.clone(),
            self.model.clone_box(),
            self.mode,
            self.last_step_time,
        );
        Ok(())
    }

    /// The serialized bytes.
    pub fn serialize(&self, instance: &Instance) -> Vec<u8> {
        let mut out = Vec::with_capacity(64 + 9 * self.store.reals.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(self.token.len() as u32).to_le_bytes());
        out.extend_from_slice(self.token.as_bytes());
        out.push(match self.interface {
            Interface::ModelExchange => 0,
            Interface::CoSimulation => 1,
        });
        out.push(self.mode.code());
        out.extend_from_slice(&self.last_step_time.to_bits().to_le_bytes());
        let table = &instance.info.variables;
        out.extend_from_slice(&(table.len() as u32).to_le_bytes());
        for (i, v) in table.iter().enumerate() {
            match v.kind {
                Kind::Real { .. } => {
                    out.push(0);
                    out.extend_from_slice(&self.store.reals[i].to_bits().to_le_bytes());
                }
                Kind::Integer { .. } => {
                    out.push(1);
                    out.extend_from_slice(&self.store.integers[i].to_le_bytes());
                }
                Kind::Boolean { .. } => {
                    out.push(2);
                    out.push(u8::from(self.store.booleans[i]));
                }
                Kind::String { .. } => {
                    out.push(3);
                    let s = self.store.strings[i].as_bytes();
                    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
                    out.extend_from_slice(s);
                }
            }
        }
        let checksum = crate::model::checksum(&out);
        out.extend_from_slice(&checksum.to_le_bytes());
        out
    }

    /// Parses bytes produced by [`Snapshot::serialize`] for `instance`'s model.
    pub fn deserialize(instance: &Instance, bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() < MAGIC.len() + 8 {
            return Err(format!(
                "the serialized FMU state is {} bytes: too short to be one",
                bytes.len()
            ));
        }
        let (body, tail) = bytes.split_at(bytes.len() - 8);
        let mut reader = Reader { bytes: body, at: 0 };
        if reader.take(8)? != MAGIC {
            return Err(
                "the serialized FMU state does not start with the quadfmu magic: not a quadfmu state".to_owned(),
            );
        }
        let version = reader.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "the serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let stored = u64::from_le_bytes(tail.try_into().map_err(|_| "truncated checksum".to_owned())?);
        if stored != crate::model::checksum(body) {
            return Err("the serialized FMU state fails its checksum: it is truncated or corrupted".to_owned());
        }
        let token_len = reader.u32()? as usize;
        let token = std::str::from_utf8(reader.take(token_len)?).map_err(|_| "the token is not UTF-8".to_owned())?;
        if token != instance.info.token {
            let owner = crate::fmus::by_token(token).map_or_else(
                || "an unknown model or interface version".to_owned(),
                |m| m.identifier.to_owned(),
            );
            return Err(format!(
                "the serialized FMU state belongs to {owner} (token {token}), not {} ({})",
                instance.info.identifier, instance.info.token
            ));
        }
        let interface = match reader.u8()? {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            other => return Err(format!("unknown interface code {other}")),
        };
        if interface != instance.interface {
            return Err(interface_mismatch(interface, instance.interface));
        }
        let mode = Mode::from_code(reader.u8()?).ok_or_else(|| "unknown mode code".to_owned())?;
        let last_step_time = f64::from_bits(reader.u64()?);
        let table = &instance.info.variables;
        let count = reader.u32()? as usize;
        if count != table.len() {
            return Err(format!(
                "the serialized FMU state has {count} variables; {} has {}",
                instance.info.identifier,
                table.len()
            ));
        }
        let mut store = instance.info.defaults();
        for (i, v) in table.iter().enumerate() {
            let tag = reader.u8()?;
            match (&v.kind, tag) {
                (Kind::Real { .. }, 0) => {
                    let x = f64::from_bits(reader.u64()?);
                    if !x.is_finite() {
                        return Err(format!("{} is {x} in the serialized FMU state", v.name));
                    }
                    store.reals[i] = x;
                }
                (Kind::Integer { .. }, 1) => store.integers[i] = reader.i32()?,
                (Kind::Boolean { .. }, 2) => {
                    store.booleans[i] = match reader.u8()? {
                        0 => false,
                        1 => true,
                        other => return Err(format!("{} has Boolean code {other}", v.name)),
                    }
                }
                (Kind::String { .. }, 3) => {
                    let len = reader.u32()? as usize;
                    let text =
                        std::str::from_utf8(reader.take(len)?).map_err(|_| format!("{} is not UTF-8", v.name))?;
                    store.set_string(i, text.to_owned());
                }
                _ => return Err(format!("{} has type code {tag}, which does not match its type", v.name)),
            }
        }
        if reader.at != body.len() {
            return Err(format!(
                "{} unexpected bytes after the last variable",
                body.len() - reader.at
            ));
        }
        instance.check_restorable(&store, mode, last_step_time)?;
        let mut model = instance.info.new_model();
        if !matches!(mode, Mode::Instantiated | Mode::InitializationMode) {
            model
                .reload(&store, &instance.context())
                .map_err(|e| format!("restoring the FMU state: {e}"))?;
        }
        let snapshot = Self {
            cookie: SNAPSHOT_COOKIE,
            token: &instance.info.token,
            interface,
            mode,
            store,
            model,
            last_step_time,
        };
        snapshot.check_fits(instance)?;
        Ok(snapshot)
    }
}

fn interface_mismatch(taken: Interface, this: Interface) -> String {
    format!("the FMU state was taken from a {taken:?} instance; this one is {this:?}")
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| format!("the serialized FMU state ends early (at byte {})", self.at))?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        self.take(N)?.try_into().map_err(|_| "internal length error".to_owned())
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
}
