//! Random FMI call sequences with random arguments against the gearbox FMU: the bytes are
//! decoded into calls and checked against the state-machine model of
//! `tests/support/fmi_driver.rs` (shared with the property test `tests/fmi_sequences.rs`).
//! A broken invariant or a panic caught at the FMI boundary is a finding (abort).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/support/fmi_driver.rs"]
mod fmi_driver;

fuzz_target!(|data: &[u8]| {
    fmi_driver::print_panics();
    let ops = fmi_driver::decode(data, 48);
    let mut d = fmi_driver::Driver::new();
    if let Err(e) = d.run(&ops) {
        panic!("{e}");
    }
});
