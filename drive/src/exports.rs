//! The 34 FMI 2.0 functions of `binaries/linux64/DcMotorDrive.so` (this crate's cdylib):
//! `#[no_mangle]` items, the only symbols the cdylib exports.

fmi2::export_fmi2!(crate::fmu::DriveFmu);
