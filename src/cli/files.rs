//! Output files written whole or not at all.

use std::path::{Path, PathBuf};

use anyhow::Context;

/// Writes `out` by calling `write` on a temporary file beside it, then renaming it into place:
/// a failure (of `write` or of the rename) never leaves a half-written file where a good one
/// was, and removes the temporary file.
pub fn write_replacing(
    out: &Path,
    write: impl FnOnce(&Path) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let tmp = temporary_beside(out);
    if let Err(e) = write(&tmp) {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, out).with_context(|| {
        let _ = std::fs::remove_file(&tmp);
        format!("{}: cannot move output into place", out.display())
    })
}

fn temporary_beside(out: &Path) -> PathBuf {
    let mut name = out
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(format!(".tmp{}", std::process::id()));
    out.with_file_name(name)
}
