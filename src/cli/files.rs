//! Output files: checked before the work starts, written whole or not at all, never over
//! something that is not a regular file; `-` is standard output.
//!
//! A file is written to a temporary file beside it (`OUT.csv.tmpPID`) and renamed into place at
//! the end, so a failure never leaves a half-written file where a good one was. Every temporary
//! file is registered while it exists; Ctrl-C (SIGINT) or SIGTERM removes them all and ends the
//! process with exit code 130, so an interrupted batch leaves nothing behind.

use std::fmt;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, Once};

use anyhow::{anyhow, bail};
use wobble::input_file::non_regular_kind;

/// Exit code after Ctrl-C or SIGTERM (128 + SIGINT, as shells report an interrupted command).
pub const EXIT_INTERRUPTED: u8 = 130;

/// Where a command writes one output: a regular file (created or replaced) or standard output.
#[derive(Debug, Clone)]
pub enum Output {
    /// `-`: standard output. The command's report then goes to standard error.
    Stdout,
    /// A regular file, symlinks resolved (a link is kept and its target replaced).
    File(PathBuf),
}

impl Output {
    /// Checks the output `path` before the work that produces it: `-` is standard output;
    /// otherwise the path must be a regular file or not exist yet, in an existing, writable
    /// directory. The error names the path and what is wrong (exit 2 for the caller).
    pub fn check(path: &Path) -> anyhow::Result<Output> {
        if path.as_os_str() == "-" {
            super::output::reserve_stdout();
            return Ok(Output::Stdout);
        }
        let target = resolve_link(path)?;
        check_replaceable(path, &target)?;
        if target.file_name().is_none() {
            bail!(
                "`{}`: not a file name; give the output file's path (or `-` for standard output)",
                path.display()
            );
        }
        let dir = parent(&target);
        check_directory_exists(path, dir)?;
        probe_writable(path, &target)?;
        Ok(Output::File(target))
    }

    /// Writes the output with `write`. A file goes through a temporary file renamed into place
    /// when `write` succeeded (the target is checked again just before); on failure the
    /// temporary file is removed and the previous file, if any, is left as it was. I/O errors
    /// of `write` are reported with the output's name.
    pub fn write(
        &self,
        write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        match self {
            Output::Stdout => write_stdout(write),
            Output::File(path) => write_file(path, write),
        }
    }
}

impl fmt::Display for Output {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Output::Stdout => f.write_str("standard output"),
            Output::File(path) => write!(f, "{}", path.display()),
        }
    }
}

/// Checks a directory that a command will create if needed (`--plot DIR`) before the work:
/// it, or its nearest existing ancestor, must be a directory.
pub fn check_directory(dir: &Path) -> anyhow::Result<()> {
    let mut at = dir;
    loop {
        match std::fs::metadata(at) {
            Ok(meta) if meta.is_dir() => return Ok(()),
            Ok(meta) => {
                let kind = non_regular_kind(&meta.file_type()).unwrap_or("a regular file");
                bail!(
                    "{}: cannot write into it: {} is {kind}, not a directory",
                    dir.display(),
                    at.display()
                );
            }
            Err(e) if absent(&e) => match at.parent() {
                Some(up) if !up.as_os_str().is_empty() => at = up,
                _ => return Ok(()),
            },
            Err(e) => bail!("{}: cannot write into it: {e}", dir.display()),
        }
    }
}

/// `path` with a symbolic link (or a chain of them) resolved, so that the link is kept and its
/// target written; a path that is not a link is returned as it is.
fn resolve_link(path: &Path) -> anyhow::Result<PathBuf> {
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_symlink() => std::fs::canonicalize(path).map_err(|e| {
            anyhow!(
                "{}: a symbolic link whose target cannot be used: {e}",
                path.display()
            )
        }),
        _ => Ok(path.to_path_buf()),
    }
}

/// `target` (the resolved `path`) is a regular file or does not exist.
fn check_replaceable(path: &Path, target: &Path) -> anyhow::Result<()> {
    match std::fs::metadata(target) {
        Ok(meta) => match non_regular_kind(&meta.file_type()) {
            None => Ok(()),
            Some(kind) => bail!(
                "{}: is {kind}, not a regular file; an output is written only to a regular file \
                 (or `-` for standard output), and this one is left as it is",
                path.display()
            ),
        },
        Err(e) if absent(&e) => Ok(()),
        Err(e) => bail!("{}: cannot write the output: {e}", path.display()),
    }
}

/// The error of looking up a path that does not exist (or whose parent is not a directory).
fn absent(e: &std::io::Error) -> bool {
    matches!(
        e.kind(),
        std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
    )
}

/// The directory `dir` that the output `path` goes into exists and is a directory.
fn check_directory_exists(path: &Path, dir: &Path) -> anyhow::Result<()> {
    match std::fs::metadata(dir) {
        Ok(meta) if meta.is_dir() => Ok(()),
        Ok(_) => bail!(
            "{}: cannot write the output: {} is not a directory",
            path.display(),
            dir.display()
        ),
        Err(e) if absent(&e) => bail!(
            "{}: cannot write the output: the directory {} does not exist",
            path.display(),
            dir.display()
        ),
        Err(e) => bail!(
            "{}: cannot write the output: {}: {e}",
            path.display(),
            dir.display()
        ),
    }
}

/// Creates and removes the temporary file beside `target`: the directory takes new files.
fn probe_writable(path: &Path, target: &Path) -> anyhow::Result<()> {
    let tmp = temporary_beside(target);
    create_temporary(&tmp)
        .map_err(|e| anyhow!("{}: cannot write the output: {e}", path.display()))?;
    discard_temporary(&tmp);
    Ok(())
}

fn write_file(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let tmp = temporary_beside(path);
    let file = create_temporary(&tmp)
        .map_err(|e| anyhow!("{}: cannot create output: {e}", tmp.display()))?;
    let mut w = BufWriter::with_capacity(1 << 20, file);
    let written = write(&mut w)
        .and_then(|()| w.flush().map_err(anyhow::Error::from))
        .map_err(|e| name_io_error(e, &Output::File(path.to_path_buf())));
    drop(w);
    let result = written.and_then(|()| check_replaceable(path, path));
    if result.is_err() {
        discard_temporary(&tmp);
        return result;
    }
    finish_temporary(&tmp, path)
        .map_err(|e| anyhow!("{}: cannot move output into place: {e}", path.display()))
}

fn write_stdout(write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>) -> anyhow::Result<()> {
    let stdout = std::io::stdout();
    let mut w = BufWriter::with_capacity(1 << 20, stdout.lock());
    let result = write(&mut w).and_then(|()| w.flush().map_err(anyhow::Error::from));
    if let Err(e) = &result {
        if let Some(io) = e.downcast_ref::<std::io::Error>() {
            if io.kind() == std::io::ErrorKind::BrokenPipe {
                // the reader has gone (`wobble … --csv - | head`): end quietly, as `say!` does
                std::process::exit(0);
            }
        }
    }
    result.map_err(|e| name_io_error(e, &Output::Stdout))
}

/// An I/O error from writing `out` with the output's name; other errors as they are.
fn name_io_error(e: anyhow::Error, out: &Output) -> anyhow::Error {
    match e.downcast::<std::io::Error>() {
        Ok(io) => anyhow!("{out}: cannot write: {io}"),
        Err(e) => e,
    }
}

/// The directory `path` is in (`.` for a bare file name).
fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    }
}

fn temporary_beside(out: &Path) -> PathBuf {
    let mut name = out
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(format!(".tmp{}", std::process::id()));
    out.with_file_name(name)
}

/// Temporary files that exist now; removed by the Ctrl-C / SIGTERM handler. Held while a
/// temporary file is created, renamed or removed, and by the handler until the process ends,
/// so none is created after the handler has cleaned up.
static TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn temporaries() -> MutexGuard<'static, Vec<PathBuf>> {
    TEMPORARIES
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// From now on the first Ctrl-C / SIGTERM asks the running simulations to stop
/// ([`wobble::sim::watch`]) so that what they computed is written; a second one ends the
/// process as usual.
pub fn stop_simulations_on_interrupt() {
    GRACEFUL.store(true, std::sync::atomic::Ordering::SeqCst);
    install_handler();
}

/// Whether the first interrupt stops the simulations instead of the process.
static GRACEFUL: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Installs the Ctrl-C / SIGTERM handler, once.
fn install_handler() {
    static HANDLER: Once = Once::new();
    HANDLER.call_once(|| {
        // fails only when a handler is already set, which this binary never does elsewhere
        let _ = ctrlc::set_handler(on_interrupt);
    });
}

/// The handler: in a simulation, the first interrupt asks it to stop; otherwise (and at the
/// second) the temporaries go and the process ends.
fn on_interrupt() {
    if GRACEFUL.load(std::sync::atomic::Ordering::SeqCst) && !wobble::sim::watch::request_stop() {
        eprintln!("\ninterrupted: stopping the simulation and writing what was computed (Ctrl-C again to abort)");
        return;
    }
    remove_temporaries_and_exit();
}

/// Creates the temporary file `tmp` (a new file: a leftover regular file of that name is
/// replaced, anything else refused) and registers it, installing the signal handler once.
fn create_temporary(tmp: &Path) -> std::io::Result<File> {
    install_handler();
    let mut list = temporaries();
    let create = || File::options().write(true).create_new(true).open(tmp);
    let file = match create() {
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
            let leftover = std::fs::symlink_metadata(tmp)?;
            if !leftover.file_type().is_file() {
                return Err(std::io::Error::other(format!(
                    "{} exists and is not a regular file",
                    tmp.display()
                )));
            }
            std::fs::remove_file(tmp)?;
            create()?
        }
        other => other?,
    };
    list.push(tmp.to_path_buf());
    Ok(file)
}

/// Renames `tmp` over `out` and unregisters it (removing it if the rename failed).
fn finish_temporary(tmp: &Path, out: &Path) -> std::io::Result<()> {
    let mut list = temporaries();
    let renamed = std::fs::rename(tmp, out);
    if renamed.is_err() {
        let _ = std::fs::remove_file(tmp);
    }
    list.retain(|p| p != tmp);
    renamed
}

/// Removes `tmp` and unregisters it.
fn discard_temporary(tmp: &Path) {
    let mut list = temporaries();
    let _ = std::fs::remove_file(tmp);
    list.retain(|p| p != tmp);
}

/// The Ctrl-C / SIGTERM handler: removes every temporary file and ends the process, holding
/// the registry so that no new temporary file appears meanwhile.
fn remove_temporaries_and_exit() {
    let list = temporaries();
    for tmp in list.iter() {
        let _ = std::fs::remove_file(tmp);
    }
    eprintln!("interrupted");
    std::process::exit(i32::from(EXIT_INTERRUPTED));
}

/// The up-front check of a command's `--csv FILE` and `--plot DIR` (bad targets are bad input,
/// exit 2, before any work is done; so is `--csv -` with `--json`, which both want standard
/// output); returns the CSV output.
pub fn check_outputs(
    csv: Option<&Path>,
    plot: Option<&Path>,
    json: bool,
) -> Result<Option<Output>, super::Failure> {
    if json && csv.is_some_and(|p| p.as_os_str() == "-") {
        return Err(super::Failure::input(anyhow!(
            "--csv - and --json both write to standard output: give the CSV a file name"
        )));
    }
    if let Some(dir) = plot {
        check_directory(dir).map_err(super::Failure::input)?;
    }
    csv.map(Output::check)
        .transpose()
        .map_err(super::Failure::input)
}
