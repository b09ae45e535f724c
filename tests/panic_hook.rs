//! The panic hook the FMI layer installs keeps a panic inside one of our calls off the host's
//! stderr (the call catches it and logs it through the importer's logger) and hands every
//! other panic of the host process to the hook the host had installed.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, unsafe_code)]

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

static SEEN_BY_HOST: AtomicUsize = AtomicUsize::new(0);

#[test]
fn panics_inside_calls_stay_silent_and_the_hosts_hook_sees_the_rest() {
    std::panic::set_hook(Box::new(|_| {
        SEEN_BY_HOST.fetch_add(1, Ordering::SeqCst);
    }));
    // the first instance installs the library's hook on top of the host's
    let fmu = common::Fmu3::new(true);
    assert!(std::panic::catch_unwind(|| panic!("the host's own panic")).is_err());
    assert_eq!(
        SEEN_BY_HOST.load(Ordering::SeqCst),
        1,
        "the host's hook still sees its panics"
    );
    let inside = quadfmu::fmi::handle::in_call(|| std::panic::catch_unwind(|| panic!("inside a call")));
    assert!(inside.is_err());
    assert_eq!(
        SEEN_BY_HOST.load(Ordering::SeqCst),
        1,
        "a panic inside a call reached the hook"
    );
    drop(fmu);
}
