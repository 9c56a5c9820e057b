//! Where a test's FMU library comes from: extracted from a packed archive, or the cdylib of the
//! test's own build.

use std::path::Path;
use std::sync::Mutex;

use crate::description::Standard;

/// The library of `model_identifier` for `standard` extracted from the archive `fmu` into
/// `dir` (the archive's `binaries/linux64/` or `binaries/x86_64-linux/` entry), and the
/// archive's `modelDescription.xml`.
pub fn extract_library(
    fmu: &Path,
    model_identifier: &str,
    standard: Standard,
    dir: &Path,
) -> Result<(std::path::PathBuf, String), String> {
    use std::io::Read;
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.display()))?
        .read_to_string(&mut xml)
        .map_err(|e| e.to_string())?;
    let folder = match standard {
        Standard::Fmi2 => "linux64",
        Standard::Fmi3 => "x86_64-linux",
    };
    let entry = format!("binaries/{folder}/{model_identifier}.so");
    let mut so = Vec::new();
    zip.by_name(&entry)
        .map_err(|e| format!("{}: {entry}: {e}", fmu.display()))?
        .read_to_end(&mut so)
        .map_err(|e| e.to_string())?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{model_identifier}.so"));
    // A new file, renamed into place: a library already loaded from `path` keeps its own
    // (unchanged) file, so rewriting never changes code a process has mapped.
    let part = dir.join(format!("{model_identifier}.so.part"));
    std::fs::write(&part, so).map_err(|e| format!("{}: {e}", part.display()))?;
    std::fs::rename(&part, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((path, xml))
}

/// The library a dlopen test runs: the one of `standard` extracted from the archive that the
/// environment variable `var` names (its `modelDescription.xml` must be `expected_xml`, when
/// given: the packed description is current), else the cdylib `cdylib` of the test's own
/// profile (`<target>/<profile>/<cdylib>`, next to the test executable's `deps/`).
pub fn test_library(
    var: &str,
    model_identifier: &str,
    standard: Standard,
    cdylib: &str,
    expected_xml: Option<&str>,
) -> std::path::PathBuf {
    if let Some(fmu) = std::env::var_os(var) {
        // Extracted once per process and archive (the tests of a binary run in parallel).
        static DONE: Mutex<Vec<(String, std::path::PathBuf, String)>> = Mutex::new(Vec::new());
        let mut done = DONE.lock().unwrap_or_else(|e| e.into_inner());
        let key = format!("{var}={}", fmu.to_string_lossy());
        let (path, xml) = match done.iter().find(|(k, _, _)| *k == key) {
            Some((_, p, x)) => (p.clone(), x.clone()),
            None => {
                let dir = std::env::temp_dir().join(format!(
                    "{model_identifier}_{}_{}",
                    standard.prefix(),
                    std::process::id()
                ));
                let (p, x) = extract_library(fmu.as_ref(), model_identifier, standard, &dir)
                    .unwrap_or_else(|e| panic!("{var}: {e}"));
                done.push((key, p.clone(), x.clone()));
                (p, x)
            }
        };
        drop(done);
        if let Some(want) = expected_xml {
            assert_eq!(
                xml, want,
                "{var}: the packed modelDescription.xml is current"
            );
        }
        return path;
    }
    let exe = std::env::current_exe().expect("the test executable");
    let so = exe
        .parent()
        .and_then(Path::parent)
        .expect("<target>/<profile>/deps/<test>")
        .join(cdylib);
    assert!(
        so.exists(),
        "{} missing (build it: cargo build --lib)",
        so.display()
    );
    so
}

/// Panics unless the shared library `library` defines exactly the functions of both standards
/// ([`crate::archive::EXPORT_NAMES`] and [`crate::export3::EXPORT_NAMES3`]) and nothing else,
/// as `nm -D --defined-only` (binutils) lists its dynamic symbols.
pub fn assert_exports_both_standards(library: &Path) {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library)
        .output()
        .expect("nm (binutils) runs");
    assert!(
        out.status.success(),
        "nm {}: {}",
        library.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let mut defined: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    defined.sort();
    defined.dedup();
    let mut want: Vec<&str> = crate::archive::EXPORT_NAMES
        .iter()
        .chain(crate::export3::EXPORT_NAMES3.iter())
        .copied()
        .collect();
    want.sort();
    assert_eq!(defined, want, "{}: the exported symbols", library.display());
}
