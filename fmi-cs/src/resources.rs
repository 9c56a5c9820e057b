//! `fmuResourceLocation`: a URI to the unzipped FMU's `resources/` directory.
//!
//! The conversion from the URI to a path is a pure function of the URI and the path style of
//! the platform ([`resource_path`]), so that the Windows forms are tested on every platform.

use std::path::{Path, PathBuf};

/// How paths are written on a platform.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathStyle {
    /// `/dir/file`: Linux, macOS.
    Unix,
    /// `C:\dir\file` or `\\server\share\file`.
    Windows,
}

impl PathStyle {
    /// The style of the platform this library runs on.
    pub const HOST: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Unix
    };
}

/// Decodes `%XX` escapes (UTF-8).
fn percent_decode(s: &str, uri: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location {uri:?} has a bad %-escape"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("resource location {uri:?} is not UTF-8"))
}

fn is_drive(segment: &str) -> bool {
    let b = segment.as_bytes();
    b.len() == 2 && b[0].is_ascii_alphabetic() && (b[1] == b':' || b[1] == b'|')
}

/// The local path named by a `file:` URI, written in `style`.
///
/// Unix: `file:///p`, `file:/p`, `file:////p`, `file://localhost/p` give `/p` (repeated
/// slashes collapsed); another host is refused. Windows: `file:///C:/p`, `file:/C:/p`,
/// `file://localhost/C:/p` give `C:\p`; `file://server/share/p` and `file:////server/share/p`
/// give the UNC path `\\server\share\p`. Percent escapes are decoded; a trailing slash is
/// dropped.
pub fn resource_path(uri: &str, style: PathStyle) -> Result<String, String> {
    let url =
        url::Url::parse(uri).map_err(|e| format!("resource location {uri:?} is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("resource location {uri:?} is not a file: URI"));
    }
    let host = match url.host_str() {
        None | Some("") | Some("localhost") => None,
        Some(h) => Some(h.to_string()),
    };
    let raw = url.path();
    // A path that starts with two slashes after an empty host (`file:////server/share`).
    // (the URI parser may fold the extra slashes, so the URI's text is read too)
    let after_scheme = uri.get(5..).unwrap_or("");
    let unc_in_path = host.is_none() && (raw.starts_with("//") || after_scheme.starts_with("////"));
    let segments: Vec<String> = raw
        .split('/')
        .filter(|s| !s.is_empty())
        .map(|s| percent_decode(s, uri))
        .collect::<Result<_, _>>()?;
    match style {
        PathStyle::Unix => {
            if let Some(h) = host {
                return Err(format!(
                    "resource location {uri:?} names the host {h:?}: must be a local path"
                ));
            }
            Ok(format!("/{}", segments.join("/")))
        }
        PathStyle::Windows => {
            if let Some(h) = host {
                if segments.is_empty() {
                    return Err(format!("resource location {uri:?} names no share on {h:?}"));
                }
                return Ok(format!("\\\\{h}\\{}", segments.join("\\")));
            }
            match segments.first() {
                Some(d) if is_drive(d) => {
                    let drive = format!("{}:", &d[..1].to_ascii_uppercase());
                    let rest = &segments[1..];
                    Ok(format!("{drive}\\{}", rest.join("\\")))
                }
                Some(_) if unc_in_path && segments.len() >= 2 => {
                    Ok(format!("\\\\{}", segments.join("\\")))
                }
                _ => Err(format!(
                    "resource location {uri:?} has no drive letter or server: must be file:///C:/... or file://server/share/..."
                )),
            }
        }
    }
}

/// The local directory named by a `file:` URI on this platform ([`resource_path`] in the
/// host's style).
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    resource_path(uri, PathStyle::HOST).map(PathBuf::from)
}

/// The resource directory an importer names in `standard`: FMI 2 passes a `file:` URI
/// ([`resource_dir`]), FMI 3 an absolute path with a trailing separator (taken as it is; a
/// `file:` URI is still understood, as some FMI 2 hosts ported to FMI 3 send one).
pub fn resource_dir_in(
    standard: super::description::Standard,
    location: &str,
) -> Result<PathBuf, String> {
    match standard {
        super::description::Standard::Fmi3 if !location.starts_with("file:") => {
            Ok(PathBuf::from(location))
        }
        _ => resource_dir(location),
    }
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
        let want = "/tmp/fmu x/resources";
        for uri in [
            "file:///tmp/fmu%20x/resources",
            "file:/tmp/fmu%20x/resources",
            "file:////tmp/fmu%20x/resources",
            "file://localhost/tmp/fmu%20x/resources",
            "file:///tmp/fmu%20x/resources/",
        ] {
            assert_eq!(resource_path(uri, PathStyle::Unix).unwrap(), want, "{uri}");
        }
        assert_eq!(
            resource_path("file:///tmp/%C3%A9", PathStyle::Unix).unwrap(),
            "/tmp/é"
        );
        if cfg!(unix) {
            assert_eq!(
                resource_dir("file:///tmp/fmu%20x/resources").unwrap(),
                PathBuf::from(want)
            );
        }
    }

    #[test]
    fn windows_drive_and_unc_forms() {
        let w = PathStyle::Windows;
        for uri in [
            "file:///C:/Users/a%20b/fmu/resources",
            "file:/C:/Users/a%20b/fmu/resources",
            "file://localhost/C:/Users/a%20b/fmu/resources",
            "file:///c:/Users/a%20b/fmu/resources/",
            "file:///C|/Users/a%20b/fmu/resources",
        ] {
            assert_eq!(
                resource_path(uri, w).unwrap(),
                r"C:\Users\a b\fmu\resources",
                "{uri}"
            );
        }
        for uri in [
            "file://server/share/fmu/resources",
            "file:////server/share/fmu/resources",
        ] {
            assert_eq!(
                resource_path(uri, w).unwrap(),
                r"\\server\share\fmu\resources",
                "{uri}"
            );
        }
        assert_eq!(resource_path("file:///D:/", w).unwrap(), r"D:\");
        assert_eq!(resource_path("file:///C:/%C3%A9", w).unwrap(), "C:\\é");
    }

    #[test]
    fn other_forms_are_refused_with_reason() {
        let u = PathStyle::Unix;
        assert!(resource_path("http://x/y", u)
            .unwrap_err()
            .contains("not a file"));
        assert!(resource_path("/tmp/plain", u)
            .unwrap_err()
            .contains("not a URI"));
        assert_eq!(
            resource_path("file://otherhost/p", u).unwrap_err(),
            "resource location \"file://otherhost/p\" names the host \"otherhost\": must be a local path"
        );
        assert!(resource_path("file:///tmp/%ZZ", u)
            .unwrap_err()
            .contains("bad %-escape"));
        assert!(resource_path("file:///tmp/%FF", u)
            .unwrap_err()
            .contains("not UTF-8"));
        let e = resource_path("file:///tmp/x", PathStyle::Windows).unwrap_err();
        assert!(e.contains("no drive letter or server"), "{e}");
        assert!(!e.contains('\n'));
    }
}
