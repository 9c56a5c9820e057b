//! Deserialising arbitrary bytes as an FMU state (`fmi2DeSerializeFMUstate` or
//! `fmi3DeserializeFMUState`), then setting it, outputs, a step and a reset (see
//! `Driver::restore_bytes` in `tests/support/fmi_driver.rs`).
//!
//! First byte (`tests/support/fuzz_inputs.rs`): bit 0 = initialise the instance first; bit 1 =
//! patch the size field and append a valid checksum, so that mutations of a real state (seed
//! corpus) get past the envelope checks and reach the decoders of the variable values and of
//! the simulation state; bit 2 = FMI 3.0 instead of FMI 2.0.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/support/fmi_driver.rs"]
mod fmi_driver;
#[path = "../../tests/support/fuzz_inputs.rs"]
mod fuzz_inputs;

fuzz_target!(|data: &[u8]| {
    fmi_driver::print_panics();
    if let Err(e) = fuzz_inputs::state(data) {
        panic!("{e}");
    }
});
