//! Checks of written figure files shared by the plot tests.

use std::path::Path;

/// Width and height from the IHDR chunk of a PNG, checking the signature on the way.
pub fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(
        bytes.len() > 33,
        "too short for a PNG: {} bytes",
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk is IHDR");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20))
}

/// A blank white 1000 × 700 canvas written by the same encoder is about 12 kB; a figure with
/// text, grid and curves is 100 kB or more.
pub const BLANK_PNG_MAX: usize = 30_000;

/// The PNG at `path` is 1000 × 700 and not blank.
pub fn check_png(path: &Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(png_size(&bytes), (1000, 700), "{}", path.display());
    assert!(
        bytes.len() > BLANK_PNG_MAX,
        "{} looks blank: {} bytes",
        path.display(),
        bytes.len()
    );
}

/// The SVG at `path` is an SVG and contains every string of `must_contain`.
pub fn check_svg(path: &Path, must_contain: &[&str]) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(text.contains("<svg"), "{} is not an SVG", path.display());
    for needle in must_contain {
        assert!(
            text.contains(needle),
            "{} does not contain {needle:?}",
            path.display()
        );
    }
}
