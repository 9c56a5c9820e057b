//! The `.fmu` archive of a model and the command line of its packer (`package-fmu`,
//! `package-drive-fmu`): `modelDescription.xml`, `binaries/linux64/<modelIdentifier>.so`
//! (no `lib` prefix), `documentation/index.html`; deflate, forward slashes, fixed timestamps
//! (same input, same bytes), written to `<out>.part` and renamed (no half-written archive).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// What a packer packs: the model's identifier and its generated documents.
pub struct Package<'a> {
    /// Name of the packer executable (for messages).
    pub tool: &'a str,
    /// `modelIdentifier` of the FMU (the binary's and the archive's name).
    pub model_identifier: &'a str,
    /// File name of the cdylib next to the packer, e.g. `libgearbox.so`.
    pub default_lib: &'a str,
    /// How to build that library, shown when it is missing.
    pub build_hint: &'a str,
    /// The model description XML.
    pub model_description: String,
    /// The HTML documentation.
    pub documentation_html: String,
}

impl Package<'_> {
    /// Writes the archive `out` with the shared library `lib`.
    pub fn write(&self, lib: &Path, out: &Path) -> Result<(), String> {
        let so = std::fs::read(lib).map_err(|e| {
            format!(
                "{}: {e} (build it first: {})",
                lib.display(),
                self.build_hint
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
        let entries: [(String, &[u8], u32); 3] = [
            (
                "modelDescription.xml".into(),
                self.model_description.as_bytes(),
                0o644,
            ),
            (
                format!("binaries/linux64/{}.so", self.model_identifier),
                &so,
                0o755,
            ),
            (
                "documentation/index.html".into(),
                self.documentation_html.as_bytes(),
                0o644,
            ),
        ];
        for (name, bytes, mode) in entries {
            zip.start_file(name.as_str(), opts.unix_permissions(mode))
                .and_then(|()| zip.write_all(bytes).map_err(Into::into))
                .map_err(|e| format!("{name}: {e}"))?;
        }
        zip.finish()
            .map_err(|e| format!("{}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, out).map_err(|e| format!("{}: {e}", out.display()))
    }

    /// The packer's `main`: options `--lib PATH` (default: [`Self::default_lib`] next to the
    /// executable) and `--out PATH` (default: `<dir of the executable>/../fmu/<id>.fmu`);
    /// prints the archive's path.
    pub fn main(&self) -> ExitCode {
        let exe_dir = std::env::current_exe()
            .ok()
            .and_then(|p| p.parent().map(Path::to_path_buf))
            .unwrap_or_else(|| PathBuf::from("."));
        let mut lib = exe_dir.join(self.default_lib);
        let mut out = exe_dir
            .parent()
            .unwrap_or(&exe_dir)
            .join("fmu")
            .join(format!("{}.fmu", self.model_identifier));
        let mut args = std::env::args().skip(1);
        while let Some(a) = args.next() {
            match (a.as_str(), args.next()) {
                ("--lib", Some(p)) => lib = PathBuf::from(p),
                ("--out", Some(p)) => out = PathBuf::from(p),
                _ => {
                    eprintln!(
                        "usage: {} [--lib {}] [--out {}.fmu]",
                        self.tool, self.default_lib, self.model_identifier
                    );
                    return ExitCode::from(2);
                }
            }
        }
        match self.write(&lib, &out) {
            Ok(()) => {
                println!("{}", out.display());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("{}: {e}", self.tool);
                ExitCode::FAILURE
            }
        }
    }
}
