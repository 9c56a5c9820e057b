//! The 34 FMI 2.0 functions of the FMU's shared library (`binaries/linux64/TwoStageGearbox.so`,
//! a copy of this crate's cdylib): `#[no_mangle]` items, so they are the only symbols the
//! cdylib exports. Rust code (tests) may call them as `gearbox::fmu::exports::fmi2DoStep`.

crate::export_fmi2!(super::GearboxFmu);
