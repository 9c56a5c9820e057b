//! `fmuResourceLocation`: a URI to the unzipped FMU's `resources/` directory.

use std::path::{Path, PathBuf};

/// The local directory named by a `file:` URI. Accepts `file:///p`, `file:/p`, `file:////p`,
/// `file://localhost/p` and percent-encoded paths; the result has repeated slashes collapsed.
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let url =
        url::Url::parse(uri).map_err(|e| format!("resource location {uri:?} is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("resource location {uri:?} is not a file: URI"));
    }
    let path = url
        .to_file_path()
        .map_err(|()| format!("resource location {uri:?} does not name a local path"))?;
    // `file:////p` parses to the path `//p`; components() collapses it to `/p`.
    Ok(path.components().collect::<PathBuf>())
}

/// Convenience for messages.
pub fn display(p: Option<&Path>) -> String {
    p.map_or_else(
        || "none".to_string(),
        |p| format!("{:?}", p.display().to_string()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_importer_forms_parse() {
        let want = PathBuf::from("/tmp/fmu x/resources");
        for uri in [
            "file:///tmp/fmu%20x/resources",
            "file:/tmp/fmu%20x/resources",
            "file:////tmp/fmu%20x/resources",
            "file://localhost/tmp/fmu%20x/resources",
            "file:///tmp/fmu%20x/resources/",
        ] {
            assert_eq!(resource_dir(uri).unwrap(), want, "{uri}");
        }
        assert_eq!(
            resource_dir("file:///tmp/%C3%A9").unwrap(),
            PathBuf::from("/tmp/é")
        );
    }

    #[test]
    fn other_forms_are_refused_with_reason() {
        assert!(resource_dir("http://x/y")
            .unwrap_err()
            .contains("not a file"));
        assert!(resource_dir("/tmp/plain")
            .unwrap_err()
            .contains("not a URI"));
        assert!(resource_dir("file://otherhost/p").is_err());
    }
}
