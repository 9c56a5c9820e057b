//! The `.fmu` archive of a model and the command line of its packer (`package-fmu`,
//! `package-drive-fmu`): `modelDescription.xml`, one shared library per platform under
//! `binaries/<platform>/<modelIdentifier>.<so|dll|dylib>` (no `lib` prefix),
//! `documentation/index.html`; deflate, forward slashes, fixed timestamps (same input, same
//! bytes), written to `<out>.part` and renamed (no half-written archive).
//!
//! The same packer writes the FMI 3.0 archive (`--fmi3`): the FMI 3 model description and
//! documentation, and the same libraries under the FMI 3 platform folders (`x86_64-linux`,
//! `x86_64-windows`, `x86_64-darwin` / `aarch64-darwin`, `aarch64-linux`), each checked for the
//! FMI 3.0 functions.
//!
//! The linux64 library is this build's; libraries for the other platforms are built on those
//! platforms and handed to the packer (`--binary win64=PATH`), which checks each one (file
//! format and architecture of its platform, the 34 FMI 2.0 functions exported) before packing.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use object::{Architecture, BinaryFormat, Object};

use super::description::Standard;
use super::export3::EXPORT_NAMES3;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The 34 functions an FMI 2.0 Co-Simulation binary exports.
pub const EXPORT_NAMES: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// A platform folder of `binaries/` and what its library must be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// Folder name under `binaries/`.
    pub folder: &'static str,
    /// File extension of the library.
    pub extension: &'static str,
    format: BinaryFormat,
    architectures: &'static [Architecture],
    /// What the library is, for messages.
    pub kind: &'static str,
}

/// The platforms the packer accepts: the FMI 2.0 folders of 64-bit Linux, Windows and macOS
/// (Intel or Apple silicon library), and `aarch64-linux` (the FMI 3.0 name, which FMPy also
/// looks up for FMI 2.0 FMUs on 64-bit ARM Linux).
pub const PLATFORMS: [Platform; 4] = [
    Platform {
        folder: "linux64",
        extension: "so",
        format: BinaryFormat::Elf,
        architectures: &[Architecture::X86_64],
        kind: "an ELF x86-64 shared library",
    },
    Platform {
        folder: "win64",
        extension: "dll",
        format: BinaryFormat::Pe,
        architectures: &[Architecture::X86_64],
        kind: "a PE x86-64 DLL",
    },
    Platform {
        folder: "darwin64",
        extension: "dylib",
        format: BinaryFormat::MachO,
        architectures: &[Architecture::X86_64, Architecture::Aarch64],
        kind: "a Mach-O x86-64 or arm64 dynamic library",
    },
    Platform {
        folder: "aarch64-linux",
        extension: "so",
        format: BinaryFormat::Elf,
        architectures: &[Architecture::Aarch64],
        kind: "an ELF AArch64 shared library",
    },
];

/// The platform of a `binaries/` folder name.
pub fn platform(folder: &str) -> Result<Platform, String> {
    PLATFORMS
        .iter()
        .find(|p| p.folder == folder)
        .copied()
        .ok_or_else(|| {
            let names: Vec<&str> = PLATFORMS.iter().map(|p| p.folder).collect();
            format!(
                "platform {folder:?} unknown: must be one of {}",
                names.join(", ")
            )
        })
}

/// "an ELF x86-64", "a PE AArch64", ... for messages.
fn describe(format: BinaryFormat, arch: Architecture) -> String {
    let f = match format {
        BinaryFormat::Elf => "ELF".to_string(),
        BinaryFormat::Pe => "PE".to_string(),
        BinaryFormat::MachO => "Mach-O".to_string(),
        BinaryFormat::Coff => "COFF".to_string(),
        other => format!("{other:?}"),
    };
    let a = match arch {
        Architecture::X86_64 => "x86-64".to_string(),
        Architecture::Aarch64 => "AArch64".to_string(),
        Architecture::I386 => "x86".to_string(),
        Architecture::Arm => "ARM".to_string(),
        other => format!("{other:?}"),
    };
    let article = if f.starts_with(['E', 'A']) { "an" } else { "a" };
    format!("{article} {f} {a}")
}

/// The FMI 3.0 `binaries/` folder of a library of `platform` (macOS by its architecture).
pub fn fmi3_folder(platform: &Platform, bytes: &[u8]) -> &'static str {
    let arm = object::File::parse(bytes).is_ok_and(|f| f.architecture() == Architecture::Aarch64);
    match (platform.folder, arm) {
        ("linux64", _) => "x86_64-linux",
        ("win64", _) => "x86_64-windows",
        ("darwin64", false) => "x86_64-darwin",
        ("darwin64", true) => "aarch64-darwin",
        _ => "aarch64-linux",
    }
}

/// Checks that `bytes` (the file `name`) is a library of `platform` exporting the 34 FMI 2.0
/// functions; the error says what is wrong in one line.
pub fn check_binary(platform: &Platform, name: &str, bytes: &[u8]) -> Result<(), String> {
    check_binary_in(Standard::Fmi2, platform, name, bytes)
}

/// [`check_binary`] for the functions of `standard`.
pub fn check_binary_in(
    standard: Standard,
    platform: &Platform,
    name: &str,
    bytes: &[u8],
) -> Result<(), String> {
    let file = object::File::parse(bytes).map_err(|e| {
        format!(
            "{name} for {}: not a shared library ({e}): must be {}",
            platform.folder, platform.kind
        )
    })?;
    if file.format() != platform.format || !platform.architectures.contains(&file.architecture()) {
        return Err(format!(
            "{name} for {}: is {} file: must be {}",
            platform.folder,
            describe(file.format(), file.architecture()),
            platform.kind
        ));
    }
    let exports = file
        .exports()
        .map_err(|e| format!("{name}: its export table cannot be read: {e}"))?;
    let names: Vec<&[u8]> = exports
        .iter()
        .map(|e| {
            let n = e.name();
            // Mach-O symbol names carry the C leading underscore.
            match (platform.format, n.strip_prefix(b"_")) {
                (BinaryFormat::MachO, Some(rest)) => rest,
                _ => n,
            }
        })
        .collect();
    let wanted: &[&str] = match standard {
        Standard::Fmi2 => &EXPORT_NAMES,
        Standard::Fmi3 => &EXPORT_NAMES3,
    };
    let missing: Vec<&str> = wanted
        .iter()
        .copied()
        .filter(|want| !names.contains(&want.as_bytes()))
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{name} for {}: {} of the {} FMI {}.0 functions not exported (must export all): {}",
            platform.folder,
            missing.len(),
            wanted.len(),
            &standard.version()[..1],
            missing.join(", ")
        ));
    }
    Ok(())
}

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
    /// The FMI 3.0 model description and documentation (written with `--fmi3`).
    pub fmi3: Option<(String, String)>,
    /// Files packed under `resources/` (name inside that folder, bytes), e.g. the system
    /// file a model builds its instance from.
    pub resources: Vec<(String, Vec<u8>)>,
}

impl Package<'_> {
    /// Writes the archive `out` with the linux64 shared library `lib` only.
    pub fn write(&self, lib: &Path, out: &Path) -> Result<(), String> {
        self.write_platforms(&[(platform("linux64")?, lib.to_path_buf())], out)
    }

    /// Writes the archive `out` of `standard` (see [`Self::write_platforms_in`]).
    pub fn write_in(&self, standard: Standard, lib: &Path, out: &Path) -> Result<(), String> {
        self.write_platforms_in(standard, &[(platform("linux64")?, lib.to_path_buf())], out)
    }

    /// Writes the archive `out` with one library per platform (each checked with
    /// [`check_binary`]; a platform given twice is refused).
    pub fn write_platforms(&self, libs: &[(Platform, PathBuf)], out: &Path) -> Result<(), String> {
        self.write_platforms_in(Standard::Fmi2, libs, out)
    }

    /// Writes the archive of `standard`: for FMI 3 the FMI 3 documents (an error if the model
    /// has none) and the FMI 3 platform folders ([`fmi3_folder`]).
    pub fn write_platforms_in(
        &self,
        standard: Standard,
        libs: &[(Platform, PathBuf)],
        out: &Path,
    ) -> Result<(), String> {
        let (description, documentation) = match standard {
            Standard::Fmi2 => (&self.model_description, &self.documentation_html),
            Standard::Fmi3 => match &self.fmi3 {
                Some((d, h)) => (d, h),
                None => {
                    return Err(format!(
                        "{} has no FMI 3.0 model description: --fmi3 is not available",
                        self.model_identifier
                    ))
                }
            },
        };
        if libs.is_empty() {
            return Err("no binary to pack: give at least one --lib or --binary".into());
        }
        let mut binaries = Vec::new();
        for (i, (p, path)) in libs.iter().enumerate() {
            if libs[..i].iter().any(|(q, _)| q == p) {
                return Err(format!(
                    "binary for {} given twice: one library per platform",
                    p.folder
                ));
            }
            let bytes = std::fs::read(path).map_err(|e| {
                if p.folder == "linux64" {
                    format!("{}: {e} (build it first: {})", path.display(), self.build_hint)
                } else {
                    format!(
                        "{}: {e} (the {} library is built on that platform: see the packaging documentation)",
                        path.display(),
                        p.folder
                    )
                }
            })?;
            check_binary_in(standard, p, &path.display().to_string(), &bytes)?;
            let folder = match standard {
                Standard::Fmi2 => p.folder,
                Standard::Fmi3 => fmi3_folder(p, &bytes),
            };
            binaries.push((
                format!(
                    "binaries/{folder}/{}.{}",
                    self.model_identifier, p.extension
                ),
                bytes,
            ));
        }
        binaries.sort_by(|a, b| a.0.cmp(&b.0));
        if let Some(dir) = out.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let tmp = out.with_extension("fmu.part");
        let file = File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
        let mut zip = ZipWriter::new(file);
        let opts = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default());
        let mut entries: Vec<(String, &[u8], u32)> =
            vec![("modelDescription.xml".into(), description.as_bytes(), 0o644)];
        for (name, bytes) in &binaries {
            entries.push((name.clone(), bytes, 0o755));
        }
        entries.push((
            "documentation/index.html".into(),
            documentation.as_bytes(),
            0o644,
        ));
        for (name, bytes) in &self.resources {
            entries.push((format!("resources/{name}"), bytes, 0o644));
        }
        for (name, bytes, mode) in entries {
            zip.start_file(name.as_str(), opts.unix_permissions(mode))
                .and_then(|()| zip.write_all(bytes).map_err(Into::into))
                .map_err(|e| format!("{name}: {e}"))?;
        }
        zip.finish()
            .map_err(|e| format!("{}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, out).map_err(|e| format!("{}: {e}", out.display()))
    }

    /// Parses the packer's options: `--lib PATH` (the linux64 library; default
    /// [`Self::default_lib`] next to the executable), `--binary PLATFORM=PATH` (repeatable; a
    /// library of another platform, or `linux64=PATH` instead of `--lib`), `--out PATH`
    /// (default: `<dir of the executable>/../fmu/<id>.fmu`, with `--fmi3`
    /// `<dir of the executable>/../fmu/fmi3/<id>.fmu`), `--fmi3` (the FMI 3.0 archive).
    pub fn parse_args(
        &self,
        exe_dir: &Path,
        args: &[String],
    ) -> Result<(Vec<(Platform, PathBuf)>, PathBuf), String> {
        self.parse_args_in(exe_dir, args).map(|(_, l, o)| (l, o))
    }

    /// [`Self::parse_args`] with the standard the options choose.
    pub fn parse_args_in(
        &self,
        exe_dir: &Path,
        args: &[String],
    ) -> Result<(Standard, Vec<(Platform, PathBuf)>, PathBuf), String> {
        let mut lib: Option<PathBuf> = None;
        let mut others: Vec<(Platform, PathBuf)> = Vec::new();
        let standard = if args.iter().any(|a| a == "--fmi3") {
            Standard::Fmi3
        } else {
            Standard::Fmi2
        };
        let fmu_dir = exe_dir.parent().unwrap_or(exe_dir).join("fmu");
        let mut out = match standard {
            Standard::Fmi2 => fmu_dir,
            Standard::Fmi3 => fmu_dir.join("fmi3"),
        }
        .join(format!("{}.fmu", self.model_identifier));
        let mut it = args.iter();
        while let Some(a) = it.next() {
            let value = |it: &mut std::slice::Iter<String>| {
                it.next()
                    .cloned()
                    .ok_or_else(|| format!("{a} needs a value"))
            };
            match a.as_str() {
                "--fmi3" => {}
                "--lib" => lib = Some(PathBuf::from(value(&mut it)?)),
                "--out" => out = PathBuf::from(value(&mut it)?),
                "--binary" => {
                    let v = value(&mut it)?;
                    let (folder, path) = v.split_once('=').ok_or_else(|| {
                        format!(
                            "--binary {v:?}: must be PLATFORM=PATH, e.g. win64=TwoStageGearbox.dll"
                        )
                    })?;
                    let p = platform(folder).map_err(|e| format!("--binary {v:?}: {e}"))?;
                    others.push((p, PathBuf::from(path)));
                }
                other => return Err(format!("unknown option {other:?}")),
            }
        }
        let has_linux64 = others.iter().any(|(p, _)| p.folder == "linux64");
        let mut libs = Vec::new();
        match (lib, has_linux64) {
            (Some(_), true) => {
                return Err(
                    "--lib and --binary linux64=... both given: one library per platform".into(),
                )
            }
            (Some(l), false) => libs.push((platform("linux64")?, l)),
            (None, false) => libs.push((platform("linux64")?, exe_dir.join(self.default_lib))),
            (None, true) => {}
        }
        libs.extend(others);
        Ok((standard, libs, out))
    }

    /// The packer's `main` (options: [`Self::parse_args`]); prints the archive's path.
    pub fn main(&self) -> ExitCode {
        let exe_dir = std::env::current_exe()
            .ok()
            .and_then(|p| p.parent().map(Path::to_path_buf))
            .unwrap_or_else(|| PathBuf::from("."));
        let args: Vec<String> = std::env::args().skip(1).collect();
        let (standard, libs, out) = match self.parse_args_in(&exe_dir, &args) {
            Ok(x) => x,
            Err(e) => {
                eprintln!(
                    "{}: {e} (usage: {} [--fmi3] [--lib {}] [--binary PLATFORM=PATH]... [--out {}.fmu])",
                    self.tool, self.tool, self.default_lib, self.model_identifier
                );
                return ExitCode::from(2);
            }
        };
        match self.write_platforms_in(standard, &libs, &out) {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn pkg() -> Package<'static> {
        Package {
            tool: "t",
            model_identifier: "M",
            default_lib: "libm_model.so",
            build_hint: "cargo build",
            model_description: String::new(),
            documentation_html: String::new(),
            fmi3: None,
            resources: Vec::new(),
        }
    }

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn platforms_and_options() {
        let p = pkg();
        let dir = Path::new("/x/release");
        let (libs, out) = p.parse_args(dir, &[]).unwrap();
        assert_eq!(
            libs,
            [(platform("linux64").unwrap(), dir.join("libm_model.so"))]
        );
        assert_eq!(out, Path::new("/x/fmu/M.fmu"));
        let (libs, _) = p
            .parse_args(
                dir,
                &args(&[
                    "--lib",
                    "a.so",
                    "--binary",
                    "win64=b.dll",
                    "--binary",
                    "darwin64=c.dylib",
                ]),
            )
            .unwrap();
        let folders: Vec<&str> = libs.iter().map(|(p, _)| p.folder).collect();
        assert_eq!(folders, ["linux64", "win64", "darwin64"]);
        let (libs, _) = p
            .parse_args(dir, &args(&["--binary", "linux64=a.so"]))
            .unwrap();
        assert_eq!(libs.len(), 1);
    }

    #[test]
    fn bad_options_are_one_line_errors_naming_the_value() {
        let p = pkg();
        let dir = Path::new("/x/release");
        let e = p
            .parse_args(dir, &args(&["--binary", "win32=a.dll"]))
            .unwrap_err();
        assert_eq!(
            e,
            "--binary \"win32=a.dll\": platform \"win32\" unknown: must be one of linux64, win64, darwin64, aarch64-linux"
        );
        let e = p
            .parse_args(dir, &args(&["--binary", "a.dll"]))
            .unwrap_err();
        assert!(e.contains("must be PLATFORM=PATH"), "{e}");
        let e = p
            .parse_args(dir, &args(&["--lib", "a.so", "--binary", "linux64=b.so"]))
            .unwrap_err();
        assert!(e.contains("one library per platform"), "{e}");
        let e = p.parse_args(dir, &args(&["--lib"])).unwrap_err();
        assert_eq!(e, "--lib needs a value");
        for e in [
            p.parse_args(dir, &args(&["--binary", "win32=a.dll"]))
                .unwrap_err(),
            p.parse_args(dir, &args(&["--frob"])).unwrap_err(),
        ] {
            assert!(!e.contains('\n'), "{e}");
        }
    }

    #[test]
    fn a_file_that_is_no_library_is_refused() {
        let win = platform("win64").unwrap();
        let e = check_binary(&win, "M.dll", b"MZ not really").unwrap_err();
        assert!(
            e.starts_with("M.dll for win64: not a shared library"),
            "{e}"
        );
        assert!(e.ends_with("must be a PE x86-64 DLL"), "{e}");
        assert!(!e.contains('\n'));
    }

    #[test]
    fn this_test_binary_is_no_fmu_library() {
        // An ELF x86-64 executable: the right format for linux64, the wrong one for the others,
        // and without the FMI functions.
        let exe = std::env::current_exe().unwrap();
        let bytes = std::fs::read(&exe).unwrap();
        if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
            let e = check_binary(&platform("linux64").unwrap(), "t", &bytes).unwrap_err();
            assert!(
                e.starts_with("t for linux64: 34 of the 34 FMI 2.0 functions not exported (must export all): fmi2GetTypesPlatform, fmi2GetVersion,"),
                "{e}"
            );
            let e = check_binary(&platform("win64").unwrap(), "t", &bytes).unwrap_err();
            assert_eq!(
                e,
                "t for win64: is an ELF x86-64 file: must be a PE x86-64 DLL"
            );
            let e = check_binary(&platform("aarch64-linux").unwrap(), "t", &bytes).unwrap_err();
            assert!(e.ends_with("must be an ELF AArch64 shared library"), "{e}");
        }
    }
}
