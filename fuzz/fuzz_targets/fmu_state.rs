//! `fmi2DeSerializeFMUstate` on arbitrary bytes, then `fmi2SetFMUstate`, outputs, a step and
//! `fmi2Reset` (see `Driver::restore_bytes` in `tests/support/fmi_driver.rs`).
//!
//! First byte: bit 0 = initialise the instance first; bit 1 = patch the size field and append
//! a valid checksum, so that mutations of a real state (seed corpus) get past the envelope
//! checks and reach the decoders of the variable values and of the simulation state.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/support/fmi_driver.rs"]
mod fmi_driver;

fuzz_target!(|data: &[u8]| {
    fmi_driver::print_panics();
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let mut bytes = rest.to_vec();
    if mode & 2 != 0 {
        fmi_driver::seal_state(&mut bytes);
    }
    let mut d = fmi_driver::Driver::new();
    if let Err(e) = d.restore_bytes(&bytes, mode & 1 != 0) {
        panic!("{e}");
    }
});
