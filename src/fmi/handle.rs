//! What an instance handle points to: the instance behind an in-use flag, so that a second
//! thread calling into the same instance while a call runs (which the standard forbids) is
//! refused with a logged Error instead of racing on the instance's memory; and the panic
//! hook that keeps a caught panic's message off the host's stderr.

use std::cell::{Cell, UnsafeCell};
use std::ffi::c_void;
use std::sync::Once;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use super::instance::Instance;
use super::logger::{Category, Logger};
use super::types::Status;

const HANDLE_COOKIE: u64 = 0x7175_6164_666d_7531; // "quadfmu1"

/// The allocation behind an `fmi2Component` / `fmi3Instance`.
pub struct Handle {
    cookie: AtomicU64,
    busy: AtomicBool,
    /// Logs refusals of concurrent calls: errors only, never the instance's own logger (which
    /// belongs to the call that is running).
    refusals: Logger,
    instance: UnsafeCell<Instance>,
}

/// The instance of a handle, held for the duration of one call; the flag is released when
/// this is dropped.
pub struct InUse<'a> {
    handle: &'a Handle,
    pub instance: &'a mut Instance,
}

impl Drop for InUse<'_> {
    fn drop(&mut self) {
        self.handle.busy.store(false, Ordering::Release);
    }
}

impl Handle {
    /// Boxes `instance` and returns the raw handle for the importer.
    pub fn into_raw(instance: Instance) -> *mut c_void {
        install_panic_hook();
        let refusals = instance.logger.errors_only();
        Box::into_raw(Box::new(Self {
            cookie: AtomicU64::new(HANDLE_COOKIE),
            busy: AtomicBool::new(false),
            refusals,
            instance: UnsafeCell::new(instance),
        })) as *mut c_void
    }

    /// Takes the instance behind `handle` for one call of `function`: None for NULL, a freed
    /// handle, or an instance another thread is calling into right now (logged).
    ///
    /// # Safety
    /// `handle` must be NULL or a pointer returned by [`Handle::into_raw`].
    pub unsafe fn acquire<'a>(handle: *mut c_void, function: &str) -> Option<InUse<'a>> {
        // SAFETY: by the contract above; only shared references to the Handle are made, and
        // its mutable part sits in an UnsafeCell reached only by the thread holding the flag.
        let h = unsafe { (handle as *const Handle).as_ref()? };
        if h.cookie.load(Ordering::Acquire) != HANDLE_COOKIE {
            return None;
        }
        if h.busy.swap(true, Ordering::Acquire) {
            // a logger that calls back into the instance on every message would otherwise
            // recurse through this refusal without end: log the first refusal only
            if !REFUSING.with(|r| r.replace(true)) {
                h.refusals.log(
                    Status::Error,
                    Category::StatusError,
                    &format!("{function}: refused: another call into this instance is running (on another thread, or re-entered from a callback); FMI allows one call at a time per instance"),
                );
                REFUSING.with(|r| r.set(false));
            }
            return None;
        }
        // SAFETY: this thread holds the in-use flag, so no other reference to the instance
        // exists until the returned InUse is dropped.
        let instance = unsafe { &mut *h.instance.get() };
        Some(InUse { handle: h, instance })
    }

    /// Frees the handle held by `in_use`.
    ///
    /// # Safety
    /// `handle` must be the pointer `in_use` was acquired from; it is dangling afterwards.
    pub unsafe fn free(in_use: InUse<'_>, handle: *mut c_void) {
        in_use.handle.cookie.store(0, Ordering::Release);
        std::mem::forget(in_use);
        // SAFETY: the handle came from Box::into_raw in into_raw, and this thread holds its
        // flag, so nothing else uses it.
        drop(unsafe { Box::from_raw(handle as *mut Handle) });
    }
}

thread_local! {
    /// True while this thread runs inside one of the exported functions (and not in a
    /// callback of the importer's that such a function made).
    static IN_CALL: Cell<bool> = const { Cell::new(false) };
    /// True while this thread logs a refusal.
    static REFUSING: Cell<bool> = const { Cell::new(false) };
}

/// Runs `body` marked as inside an exported function (see [`install_panic_hook`]).
pub fn in_call<T>(body: impl FnOnce() -> T) -> T {
    let outer = IN_CALL.with(|c| c.replace(true));
    let result = body();
    IN_CALL.with(|c| c.set(outer));
    result
}

/// Runs `body`, a call out to the importer (its logger), as outside our functions: a panic
/// in the importer's own code then reaches the importer's hook.
pub fn outside_call<T>(body: impl FnOnce() -> T) -> T {
    let inside = IN_CALL.with(|c| c.replace(false));
    let result = body();
    IN_CALL.with(|c| c.set(inside));
    result
}

/// Installs, once per process, a panic hook that stays silent for a panic on a thread inside
/// one of our exported functions (the function catches it and logs it through the importer's
/// logger) and hands every other panic to the hook that was installed before.
fn install_panic_hook() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !IN_CALL.with(Cell::get) {
                previous(info);
            }
        }));
    });
}
