//! Locating the FMU's `resources/` folder: FMI 2 passes a file URI, FMI 3 a path.

use std::path::PathBuf;

/// Decodes `%XX` escapes of a URI path.
fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3)?;
            let hex = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The folder named by FMI 2's `fmuResourceLocation` ("file:///abs/path", "file:/abs/path"
/// or "file://localhost/abs/path"). `None` for anything that is not a local file URI.
pub fn from_fmi2_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/')?;
        let (host, path) = after.split_at(slash);
        if !(host.is_empty() || host == "localhost") {
            return None;
        }
        path
    } else {
        rest
    };
    Some(PathBuf::from(percent_decode(path)?))
}

/// The folder named by FMI 3's `resourcePath` (an absolute path, normally with a trailing
/// separator).
pub fn from_fmi3_path(path: &str) -> Option<PathBuf> {
    if path.is_empty() {
        None
    } else {
        Some(PathBuf::from(path))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_in_every_spelling() {
        assert_eq!(
            from_fmi2_uri("file:///tmp/a%20b/resources"),
            Some(PathBuf::from("/tmp/a b/resources"))
        );
        assert_eq!(from_fmi2_uri("file:/tmp/x"), Some(PathBuf::from("/tmp/x")));
        assert_eq!(from_fmi2_uri("file://localhost/tmp/x"), Some(PathBuf::from("/tmp/x")));
        assert_eq!(from_fmi2_uri("http://example.com/x"), None);
        assert_eq!(from_fmi2_uri("file://server/share"), None);
        assert_eq!(from_fmi2_uri("file:///bad%zz"), None);
        assert_eq!(from_fmi3_path("/tmp/r/"), Some(PathBuf::from("/tmp/r/")));
    }
}
