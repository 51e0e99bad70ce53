//! Text input as the parsers see it: a leading UTF-8 byte order mark removed and every line
//! ending (CR LF, lone CR as written by old Mac tools, LF) made LF. Shared by the OBJ reader
//! and the job reader so that files saved by any editor read the same.

use std::borrow::Cow;

/// The UTF-8 byte order mark.
pub const BOM: char = '\u{feff}';

/// `text` without a leading byte order mark and with LF line endings only.
pub fn normalize(text: &str) -> Cow<'_, str> {
    let t = text.strip_prefix(BOM).unwrap_or(text);
    if !t.contains('\r') {
        return Cow::Borrowed(t);
    }
    Cow::Owned(t.replace("\r\n", "\n").replace('\r', "\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bom_and_line_endings() {
        assert_eq!(normalize("\u{feff}v 0 0 0\n"), "v 0 0 0\n");
        assert_eq!(normalize("a\rb\r\nc\n"), "a\nb\nc\n");
        assert_eq!(normalize("a\r\r\nb"), "a\n\nb");
        assert!(matches!(normalize("plain\n"), Cow::Borrowed(_)));
    }
}
