//! What the bytes of an input of the FMI fuzz targets mean, and the run each input gets:
//! shared (by `#[path]`) between the targets `fuzz/fuzz_targets/fmi_calls.rs` and
//! `fmu_state.rs` and the replay of their inputs in the test suite (`tests/fmi_sequences.rs`).
//! The first byte chooses the standard the input runs through (FMI 2.0 or FMI 3.0); the run is
//! the same code for both (the state-machine driver of `tests/support/fmi_driver.rs`). A
//! broken invariant is `Err(description)`.

#![allow(dead_code)]

use gearbox::fmi::description::Standard;

use super::fmi_driver::{decode, seal_state, Driver};

/// The most calls one input of `fmi_calls` decodes into.
pub const MAX_CALLS: usize = 48;

/// The standard that bit `bit` of the flag byte `flags` chooses: clear FMI 2.0, set FMI 3.0.
pub fn standard(flags: u8, bit: u32) -> Standard {
    if flags >> bit & 1 == 0 {
        Standard::Fmi2
    } else {
        Standard::Fmi3
    }
}

/// `fmi_calls`: the first byte's bit 0 chooses the standard, the rest decodes into up to
/// [`MAX_CALLS`] calls ([`decode`]), which run against the model of that standard's state
/// machine, followed by reset, initialisation and a step ([`Driver::run`]). An empty input
/// runs no call through FMI 2.0.
pub fn calls(data: &[u8]) -> Result<(), String> {
    let (flags, rest) = data.split_first().map_or((0, data), |(&f, r)| (f, r));
    let ops = decode(rest, MAX_CALLS);
    Driver::of(standard(flags, 0)).run(&ops)
}

/// `fmu_state`: deserialising the bytes after the first as an FMU state, then setting it,
/// outputs, a step and a reset ([`Driver::restore_bytes`]). First byte: bit 0 = initialise the
/// instance first; bit 1 = patch the size field and append a valid checksum ([`seal_state`]),
/// so that mutations of a real state (seed corpus) get past the envelope checks and reach the
/// decoders of the variable values and of the simulation state; bit 2 = the standard (one
/// state format serves both, so the seeds serve both). An empty input does nothing.
pub fn state(data: &[u8]) -> Result<(), String> {
    let Some((&flags, rest)) = data.split_first() else {
        return Ok(());
    };
    let mut bytes = rest.to_vec();
    if flags & 2 != 0 {
        seal_state(&mut bytes);
    }
    Driver::of(standard(flags, 2)).restore_bytes(&bytes, flags & 1 != 0)
}
