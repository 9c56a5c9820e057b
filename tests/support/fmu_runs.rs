//! Runs of the gearbox FMU through either standard for `tests/fmu_inprocess.rs` and
//! `tests/fmu_tunables.rs`: every check through both standards, a run with its outputs as
//! bits, the expected refusal, and FMU state objects (taken, serialised, deserialised, set,
//! freed) on a [`Session`] of the framework's driver.

#![allow(dead_code)]

use std::ffi::c_void;
use std::ptr;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::Session;
use gearbox::fmi::types::Status;
use gearbox::fmi::VarType;

use super::in_process::{outputs, vr, STANDARDS};

/// Runs `check` through FMI 2.0, then through FMI 3.0 (the captured output of a failing test
/// names the standard it failed in).
pub fn through_both(check: impl Fn(Standard)) {
    for standard in STANDARDS {
        eprintln!("through {}", standard.prefix());
        check(standard);
    }
}

/// `n` steps of `h` from `t0` (clock t0 + i h, input speed ramped a little); the bits of
/// every Real output after each step.
pub fn run(s: &mut Session, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let reals = outputs(VarType::Real);
    let speed = vr("input.speed");
    (0..n)
        .map(|i| {
            let t = t0 + i as f64 * h;
            assert_eq!(s.set_reals(&[speed], &[52.0 + 10.0 * t]), Status::OK);
            assert_eq!(s.do_step(t, h), Status::OK, "{}", s.last_log());
            let mut out = vec![0.0; reals.len()];
            assert_eq!(s.get_reals(&reals, &mut out), Status::OK);
            out.iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

/// The steps `steps` of `h` (step i from i h), without inputs; each must succeed.
pub fn step_through(s: &mut Session, steps: std::ops::Range<usize>, h: f64) {
    for i in steps {
        assert_eq!(s.do_step(i as f64 * h, h), Status::OK, "{}", s.last_log());
    }
}

/// The call answered the standard's error with an error line holding `needle`.
pub fn expect_error(status: Status, s: &Session, needle: &str) {
    let line = s.last_log();
    assert_eq!(
        status,
        Status::Error,
        "{}: expected Error; log: {line}",
        s.standard().prefix()
    );
    assert!(line.starts_with("Error [logStatusError] "), "{line}");
    assert!(line.contains(needle), "log line {line:?} lacks {needle:?}");
}

/// A new FMU state object of `s`.
pub fn take_state(s: &mut Session) -> *mut c_void {
    let mut p = ptr::null_mut();
    assert_eq!(s.get_state(&mut p), Status::OK, "{}", s.last_log());
    p
}

/// `state` (a live state object of `s`) serialised.
pub fn serialize(s: &mut Session, state: *mut c_void) -> Vec<u8> {
    // SAFETY: the callers pass a live state object of `s`.
    unsafe { s.serialize(state) }.unwrap_or_else(|st| panic!("{}: {}", st.name(), s.last_log()))
}

/// `bytes` deserialised into a new state object of `s`.
pub fn deserialize(s: &mut Session, bytes: &[u8]) -> (Status, *mut c_void) {
    let mut p = ptr::null_mut();
    // SAFETY: `p` starts NULL.
    let st = unsafe { s.deserialize_state(bytes, &mut p) };
    (st, p)
}

/// Sets the live state object `state` of `s`; asserts OK.
pub fn set_state(s: &mut Session, state: *mut c_void) {
    // SAFETY: a live state object of `s` (the callers' states).
    let st = unsafe { s.set_state(state) };
    assert_eq!(st, Status::OK, "{}", s.last_log());
}

/// Frees the live state object `state` of `s`; asserts OK.
pub fn free_state(s: &mut Session, mut state: *mut c_void) {
    // SAFETY: a live state object of `s`, freed once.
    assert_eq!(unsafe { s.free_state(&mut state) }, Status::OK);
}
