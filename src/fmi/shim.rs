//! What every exported function does first: find the instance behind the handle, check the
//! call sequence, turn raw arrays into slices, and catch panics so none crosses the C ABI.

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::handle::{Handle, in_call};
use super::instance::{Instance, Outcome, TypeTag};
use super::logger::Category;
use super::sequence::Op;
use super::snapshot::Snapshot;
use super::types::Status;
use crate::model::Value;

/// The text of a caught panic.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// Runs `body` on the instance behind `handle`: checks the handle and (if given) the call
/// sequence, logs rejections under logStatusError, and turns a panic into a logged Error
/// that moves the instance to the standard's error state.
///
/// # Safety
/// As for [`Handle::acquire`].
pub unsafe fn with_instance(
    handle: *mut c_void,
    function: &str,
    op: Option<Op>,
    body: impl FnOnce(&mut Instance) -> Outcome<Status>,
) -> Status {
    // SAFETY: forwarded contract.
    let Some(in_use) = (unsafe { Handle::acquire(handle, function) }) else {
        return Status::Error;
    };
    let instance = &mut *in_use.instance;
    instance.log(Status::OK, Category::All, function);
    let outcome = in_call(|| {
        catch_unwind(AssertUnwindSafe(|| {
            if let Some(op) = op {
                instance.check_sequence(op)?;
            }
            body(instance)
        }))
    });
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            instance.log(Status::Error, Category::StatusError, &format!("{function}: {message}"));
            Status::Error
        }
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            instance.fail();
            instance.log(
                Status::Error,
                Category::StatusError,
                &format!(
                    "{function}: internal error ({text}); the instance is now in {:?}",
                    instance.mode
                ),
            );
            Status::Error
        }
    }
}

/// Runs `body` with panics caught (for functions without an instance).
pub fn guarded<T>(fallback: T, body: impl FnOnce() -> T) -> T {
    in_call(|| catch_unwind(AssertUnwindSafe(body))).unwrap_or(fallback)
}

/// A slice over an importer's array; NULL is fine only when `n` is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `n` valid elements.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, name: &str) -> Outcome<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("{name} is NULL but its count is {n}"));
    }
    // SAFETY: by the contract above.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A mutable slice over an importer's array; NULL is fine only when `n` is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `n` valid, writable elements.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, name: &str) -> Outcome<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(format!("{name} is NULL but its count is {n}"));
    }
    // SAFETY: by the contract above.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A required output pointer.
///
/// # Safety
/// `ptr` must be NULL or point to writable storage for one `T`.
pub unsafe fn out<'a, T>(ptr: *mut T, name: &str) -> Outcome<&'a mut T> {
    // SAFETY: by the contract above.
    unsafe { ptr.as_mut() }.ok_or_else(|| format!("{name} is NULL"))
}

/// An importer's C string (NULL allowed where `None` is meaningful).
///
/// # Safety
/// A non-NULL `ptr` must point to a NUL-terminated string.
pub unsafe fn text(ptr: *const c_char, name: &str) -> Outcome<Option<String>> {
    if ptr.is_null() {
        return Ok(None);
    }
    // SAFETY: by the contract above.
    let c = unsafe { CStr::from_ptr(ptr) };
    c.to_str()
        .map(|s| Some(s.to_owned()))
        .map_err(|_| format!("{name} is not valid UTF-8"))
}

/// Every string of an importer's array of C strings.
///
/// # Safety
/// A non-NULL `ptr` must point to `n` pointers, each NULL or NUL-terminated.
pub unsafe fn texts(ptr: *const *const c_char, n: usize, name: &str) -> Outcome<Vec<String>> {
    // SAFETY: forwarded contract.
    let pointers = unsafe { slice(ptr, n, name)? };
    pointers
        .iter()
        .enumerate()
        // SAFETY: forwarded contract.
        .map(|(i, &p)| unsafe { text(p, name) }?.ok_or_else(|| format!("{name}[{i}] is NULL")))
        .collect()
}

/// The live FMU-state snapshot behind an importer's pointer. The pointer is checked against
/// the states this instance handed out before it is read, so a freed, foreign or wild pointer
/// is refused without being dereferenced.
///
/// # Safety
/// `ptr` must be NULL or a pointer handed out by our get/deserialize FMU-state functions.
pub unsafe fn snapshot_mut<'a>(instance: &Instance, ptr: *mut c_void) -> Outcome<&'a mut Snapshot> {
    if ptr.is_null() {
        return Err("the FMU state is NULL".to_owned());
    }
    if !instance.fmu_states.contains(&(ptr as usize)) {
        return Err(format!(
            "the FMU state {ptr:p} is not a live state of this instance (freed, foreign, or never handed out)"
        ));
    }
    // SAFETY: a pointer this instance handed out and has not freed: a live boxed Snapshot.
    let snapshot = unsafe { &mut *(ptr as *mut Snapshot) };
    if snapshot.is_live() {
        Ok(snapshot)
    } else {
        Err("the FMU state is not a live state of this FMU (freed, or foreign)".to_owned())
    }
}

/// Hands a snapshot to the importer, remembering it as one of the instance's live states.
pub fn into_handle(instance: &mut Instance, snapshot: Snapshot) -> *mut c_void {
    let ptr = Box::into_raw(Box::new(snapshot)) as *mut c_void;
    instance.fmu_states.insert(ptr as usize);
    ptr
}

/// Frees a snapshot (NULL is ignored).
///
/// # Safety
/// As for [`snapshot_mut`].
pub unsafe fn free_snapshot(instance: &mut Instance, ptr: *mut c_void) -> Outcome {
    if ptr.is_null() {
        return Ok(());
    }
    // SAFETY: forwarded contract.
    let snapshot = unsafe { snapshot_mut(instance, ptr)? };
    snapshot.kill();
    instance.fmu_states.remove(&(ptr as usize));
    // SAFETY: the pointer came from Box::into_raw in into_handle and is live.
    drop(unsafe { Box::from_raw(ptr as *mut Snapshot) });
    Ok(())
}

/// Frees every FMU state the instance still holds (when the instance itself is freed).
pub fn free_all_snapshots(instance: &mut Instance) {
    for ptr in std::mem::take(&mut instance.fmu_states) {
        // SAFETY: every recorded pointer came from Box::into_raw in into_handle and is live.
        let mut snapshot = unsafe { Box::from_raw(ptr as *mut Snapshot) };
        snapshot.kill();
    }
}

/// Reads `n` values of one type into the importer's array.
///
/// # Safety
/// `vr` and `value` must point to `n` valid elements (or be NULL with n = 0).
pub unsafe fn get_values<T>(
    instance: &mut Instance,
    vr: *const u32,
    n: usize,
    value: *mut T,
    tag: TypeTag,
    convert: impl Fn(Value) -> T,
) -> Outcome<Status> {
    // SAFETY: forwarded contract.
    let (vrs, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(value, n, "values")?) };
    instance.get(vrs, tag, |k, v| out[k] = convert(v))?;
    Ok(Status::OK)
}

/// Writes `n` values of one type from the importer's array.
///
/// # Safety
/// `vr` and `value` must point to `n` valid elements (or be NULL with n = 0).
pub unsafe fn set_values<T: Copy>(
    instance: &mut Instance,
    vr: *const u32,
    n: usize,
    value: *const T,
    tag: TypeTag,
    convert: impl Fn(T) -> Value,
) -> Outcome<Status> {
    // SAFETY: forwarded contract.
    let (vrs, input) = unsafe { (slice(vr, n, "vr")?, slice(value, n, "values")?) };
    instance.set(vrs, tag, input, |&x| convert(x))?;
    Ok(Status::OK)
}

/// Reads strings; the returned pointers stay valid until the next string read.
///
/// # Safety
/// `vr` and `value` must point to `n` valid elements (or be NULL with n = 0).
pub unsafe fn get_strings(
    instance: &mut Instance,
    vr: *const u32,
    n: usize,
    value: *mut *const c_char,
) -> Outcome<Status> {
    // SAFETY: forwarded contract.
    let (vrs, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(value, n, "values")?) };
    let mut values = Vec::with_capacity(vrs.len());
    instance.get(vrs, TypeTag::String, |_, v| values.push(v))?;
    for (slot, s) in out.iter_mut().zip(instance.string_buffers(values)) {
        *slot = s.as_ptr();
    }
    Ok(Status::OK)
}

/// Writes strings.
///
/// # Safety
/// `vr` and `value` must point to `n` valid elements (or be NULL with n = 0).
pub unsafe fn set_strings(
    instance: &mut Instance,
    vr: *const u32,
    n: usize,
    value: *const *const c_char,
) -> Outcome<Status> {
    // SAFETY: forwarded contract.
    let (vrs, strings) = unsafe { (slice(vr, n, "vr")?, texts(value, n, "values")?) };
    instance.set(vrs, TypeTag::String, &strings, |s| Value::String(s.clone()))?;
    Ok(Status::OK)
}

/// A real value from a [`Value`] (the getters only return the requested type).
pub fn real(v: Value) -> f64 {
    if let Value::Real(x) = v { x } else { 0.0 }
}

/// An integer value from a [`Value`].
pub fn integer(v: Value) -> i32 {
    if let Value::Integer(x) = v { x } else { 0 }
}

/// A Boolean value from a [`Value`].
pub fn boolean(v: Value) -> bool {
    matches!(v, Value::Boolean(true))
}

/// Snapshot-related operations shared by both standards.
pub mod states {
    use super::*;

    fn refuse_unserializable(instance: &Instance) -> Outcome {
        if instance.info.serializable {
            Ok(())
        } else {
            Err(format!(
                "{} does not serialize its FMU state (canSerializeFMUState = false); get/set FMU state in memory works",
                instance.info.identifier
            ))
        }
    }

    /// Captures the instance into a new snapshot, or into `*state` when it already holds one.
    ///
    /// # Safety
    /// `state` must be NULL or point to NULL or to a live snapshot pointer.
    pub unsafe fn get(instance: &mut Instance, state: *mut *mut c_void) -> Outcome<Status> {
        // SAFETY: forwarded contract.
        let slot = unsafe { out(state, "FMUstate")? };
        let snapshot = Snapshot::capture(instance);
        if slot.is_null() {
            *slot = into_handle(instance, snapshot);
        } else {
            // SAFETY: forwarded contract.
            let existing = unsafe { snapshot_mut(instance, *slot)? };
            *existing = snapshot;
        }
        Ok(Status::OK)
    }

    /// Restores a snapshot.
    ///
    /// # Safety
    /// As for [`snapshot_mut`].
    pub unsafe fn set(instance: &mut Instance, state: *mut c_void) -> Outcome<Status> {
        // SAFETY: forwarded contract.
        let snapshot = unsafe { snapshot_mut(instance, state)? };
        snapshot.restore_into(instance)?;
        Ok(Status::OK)
    }

    /// Frees `*state` and sets it to NULL.
    ///
    /// # Safety
    /// `state` must be NULL or point to NULL or to a live snapshot pointer.
    pub unsafe fn free(instance: &mut Instance, state: *mut *mut c_void) -> Outcome<Status> {
        // SAFETY: forwarded contract.
        let slot = unsafe { out(state, "FMUstate")? };
        // SAFETY: forwarded contract.
        unsafe { free_snapshot(instance, *slot)? };
        *slot = std::ptr::null_mut();
        Ok(Status::OK)
    }

    /// The serialized size of a snapshot.
    ///
    /// # Safety
    /// As for [`snapshot_mut`]; `size` must be NULL or writable.
    pub unsafe fn size(instance: &mut Instance, state: *mut c_void, size: *mut usize) -> Outcome<Status> {
        refuse_unserializable(instance)?;
        // SAFETY: forwarded contract.
        let snapshot = unsafe { snapshot_mut(instance, state)? };
        snapshot.check_fits(instance)?;
        // SAFETY: forwarded contract.
        *unsafe { out(size, "size")? } = snapshot.serialize(instance).len();
        Ok(Status::OK)
    }

    /// Serializes a snapshot into the importer's buffer of `size` bytes.
    ///
    /// # Safety
    /// As for [`snapshot_mut`]; `bytes` must point to `size` writable bytes.
    pub unsafe fn serialize(
        instance: &mut Instance,
        state: *mut c_void,
        bytes: *mut u8,
        size: usize,
    ) -> Outcome<Status> {
        // SAFETY: forwarded contract.
        let snapshot = unsafe { snapshot_mut(instance, state)? };
        snapshot.check_fits(instance)?;
        let data = snapshot.serialize(instance);
        if size != data.len() {
            return Err(format!(
                "size = {size}, but the serialized FMU state has {} bytes (ask SerializedFMUstateSize)",
                data.len()
            ));
        }
        // SAFETY: forwarded contract.
        let buffer = unsafe { slice_mut(bytes, size, "serializedState")? };
        buffer.copy_from_slice(&data);
        Ok(Status::OK)
    }

    /// Parses serialized bytes into a new snapshot at `*state`.
    ///
    /// # Safety
    /// `bytes` must point to `size` bytes; `state` must be NULL or writable.
    pub unsafe fn deserialize(
        instance: &mut Instance,
        bytes: *const u8,
        size: usize,
        state: *mut *mut c_void,
    ) -> Outcome<Status> {
        // SAFETY: forwarded contract.
        let data = unsafe { slice(bytes, size, "serializedState")? };
        // SAFETY: forwarded contract.
        let slot = unsafe { out(state, "FMUstate")? };
        let snapshot = Snapshot::deserialize(instance, data)?;
        *slot = into_handle(instance, snapshot);
        Ok(Status::OK)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::panic)]
    use std::ffi::{CStr, c_char, c_void};
    use std::sync::Mutex;

    use super::*;
    use crate::fmi::logger::{Callback, Logger};
    use crate::fmi::sequence::Mode;
    use crate::fmi::types::{Interface, Version};
    use crate::fmus::by_identifier;

    static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

    unsafe extern "C" fn collect(_: *mut c_void, _: Status, _: *const c_char, message: *const c_char) {
        // SAFETY: the logger passes a valid C string.
        let text = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
        LOG.lock().unwrap().push(text);
    }

    #[test]
    fn a_panic_inside_an_export_becomes_a_logged_error_and_the_error_state() {
        let info = by_identifier("Quadrotor").unwrap();
        for (version, expected) in [(Version::Fmi2, Mode::Error), (Version::Fmi3, Mode::Terminated)] {
            let logger = Logger::new(
                Callback::Fmi3 {
                    log_message: Some(collect),
                    environment: std::ptr::null_mut(),
                },
                "p",
                true,
            );
            let instance = Instance::new(info, version, Interface::CoSimulation, "p", logger, None);
            let handle = Handle::into_raw(instance);
            // SAFETY: a handle we just boxed.
            let status = unsafe { with_instance(handle, "fmiTest", None, |_| panic!("injected failure")) };
            assert_eq!(status, Status::Error);
            // SAFETY: as above; freed right after.
            let in_use = unsafe { Handle::acquire(handle, "fmiTest") }.unwrap();
            assert_eq!(in_use.instance.mode, expected);
            // SAFETY: acquired from this handle, not used afterwards.
            unsafe { Handle::free(in_use, handle) };
            assert!(
                LOG.lock()
                    .unwrap()
                    .iter()
                    .any(|m| m.contains("fmiTest: internal error (injected failure)"))
            );
        }
    }
}
