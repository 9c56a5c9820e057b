//! `package-drive-fmu`: packs `<target>/fmu/DcMotorDrive.fmu` from the drive's cdylib
//! (`libdc_motor_drive.so` next to this executable unless `--lib`) and the documents
//! generated from its variable table. Options: `--lib PATH`, `--out PATH`.
//! Archive: `modelDescription.xml`, `binaries/linux64/DcMotorDrive.so`,
//! `documentation/index.html`; deflate, fixed timestamps (same input, same bytes).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use dc_motor_drive::description;
use dc_motor_drive::fmu::MODEL_IDENTIFIER;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

fn pack(lib: &Path, out: &Path) -> Result<(), String> {
    let so = std::fs::read(lib).map_err(|e| {
        format!(
            "{}: {e} (build it first: cargo build -p dc-motor-drive --lib)",
            lib.display()
        )
    })?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let tmp = out.with_extension("fmu.part");
    let file = File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let entries: [(String, Vec<u8>, u32); 3] = [
        (
            "modelDescription.xml".into(),
            description::model_description().into_bytes(),
            0o644,
        ),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), so, 0o755),
        (
            "documentation/index.html".into(),
            description::documentation_html().into_bytes(),
            0o644,
        ),
    ];
    for (name, bytes, mode) in entries {
        zip.start_file(name.as_str(), opts.unix_permissions(mode))
            .and_then(|()| zip.write_all(&bytes).map_err(Into::into))
            .map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, out).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(())
}

fn main() -> ExitCode {
    let exe_dir = std::env::current_exe()
        .ok()
        .and_then(|p| p.parent().map(Path::to_path_buf))
        .unwrap_or_else(|| PathBuf::from("."));
    let mut lib = exe_dir.join("libdc_motor_drive.so");
    let mut out = exe_dir
        .parent()
        .unwrap_or(&exe_dir)
        .join("fmu")
        .join(format!("{MODEL_IDENTIFIER}.fmu"));
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match (a.as_str(), args.next()) {
            ("--lib", Some(p)) => lib = PathBuf::from(p),
            ("--out", Some(p)) => out = PathBuf::from(p),
            _ => {
                eprintln!("usage: package-drive-fmu [--lib libdc_motor_drive.so] [--out DcMotorDrive.fmu]");
                return ExitCode::from(2);
            }
        }
    }
    match pack(&lib, &out) {
        Ok(()) => {
            println!("{}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("package-drive-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
