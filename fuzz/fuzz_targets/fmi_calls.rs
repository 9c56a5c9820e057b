//! Random FMI call sequences with random arguments against the gearbox FMU, through FMI 2.0 or
//! FMI 3.0 (bit 0 of the first byte): the bytes are decoded into calls and checked against the
//! state-machine model of `tests/support/fmi_driver.rs` (shared with the property test
//! `tests/fmi_sequences.rs`); what the bytes mean is `tests/support/fuzz_inputs.rs`.
//! A broken invariant or a panic caught at the FMI boundary is a finding (abort).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/support/fmi_driver.rs"]
mod fmi_driver;
#[path = "../../tests/support/fuzz_inputs.rs"]
mod fuzz_inputs;

fuzz_target!(|data: &[u8]| {
    fmi_driver::print_panics();
    if let Err(e) = fuzz_inputs::calls(data) {
        panic!("{e}");
    }
});
