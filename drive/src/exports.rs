//! The C symbols of `binaries/<platform>/DcMotorDrive.so` (this crate's cdylib): the 34 FMI 2.0
//! and the FMI 3.0 Co-Simulation functions, `#[no_mangle]` items, the only symbols the cdylib
//! exports. One library serves both archives.

fmi_cs::export_fmi2!(crate::fmu::DriveFmu);
fmi_cs::export_fmi3!(crate::fmu::DriveFmu);
