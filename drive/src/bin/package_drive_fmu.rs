//! `package-drive-fmu`: packs `<target>/fmu/DcMotorDrive.fmu` from the drive's cdylib
//! (`libdc_motor_drive.so` next to this executable unless `--lib`) and the documents
//! generated from its variable table. Options: `--lib PATH`, `--binary PLATFORM=PATH`
//! (libraries of other platforms, merged), `--out PATH`.
//! Archive layout: [`fmi_cs::archive`].

use std::process::ExitCode;

use dc_motor_drive::description::{documentation_html, INFO};
use fmi_cs::archive::Package;

/// The library packed unless `--lib` is given (next to this executable), and how to build it.
const LIB: &str = "libdc_motor_drive.so";
const BUILD: &str = "cargo build -p dc-motor-drive --lib";

fn main() -> ExitCode {
    let html = documentation_html();
    Package::of_model(env!("CARGO_BIN_NAME"), LIB, BUILD, &INFO, html).main()
}
