//! `package-fmu`: packs the FMU archive `<target>/fmu/TwoStageGearbox.fmu` from the release
//! cdylib (`<target>/release/libgearbox.so`) and the documents generated from the variable
//! table. Run through `bash build/fmu.sh` (which builds the library first).
//!
//! Options: `--lib PATH` (the shared library to pack), `--out PATH` (the .fmu to write).
//! Archive layout: [`gearbox::fmi::archive`] (`modelDescription.xml`,
//! `binaries/linux64/TwoStageGearbox.so`, `documentation/index.html`, fixed timestamps).

use std::process::ExitCode;

use gearbox::fmu::{description, MODEL_IDENTIFIER};

fn main() -> ExitCode {
    gearbox::fmi::archive::Package {
        tool: "package-fmu",
        model_identifier: MODEL_IDENTIFIER,
        default_lib: "libgearbox.so",
        build_hint: "cargo build --release --lib",
        model_description: description::model_description(),
        documentation_html: description::documentation_html(),
    }
    .main()
}
