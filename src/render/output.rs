//! Writing a picture file: whole or not at all, never over a source of the session, and in
//! place when the target is not a regular file.
//!
//! A regular file (or a new name) is replaced atomically: a temporary file with a short name
//! of its own is made in the same directory before drawing starts, filled, synced and renamed
//! over the target. Through a symbolic link, the link's target is replaced, so the link stays.
//! Anything else — `/dev/null`, a terminal, a FIFO, `/dev/stdout` on a pipe — is opened and
//! written in place: renaming over it would put a regular file where the device node was.

use super::RenderError;
use crate::files::{FileIdentity, SessionFiles};
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The temporary files being written now (one per picture in progress), for a process that
/// must exit in the middle of one (see [`exit_removing_partial_files`]).
static PARTIAL: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Removes the temporary files of the writes in progress and ends the process with `code`:
/// for a signal that ends `dq` while it draws or writes, so that no half file is left. The
/// list stays locked until the process is gone, so no write starts another file meanwhile.
pub fn exit_removing_partial_files(code: i32) -> ! {
    let partial = PARTIAL
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    for tmp in partial.iter() {
        let _ = std::fs::remove_file(tmp);
    }
    std::process::exit(code)
}

fn overwrites_source(path: &Path, source: &Path) -> RenderError {
    let what = if path == source {
        format!("'{}' is", path.display())
    } else {
        format!(
            "'{}' is the same file as '{}',",
            path.display(),
            source.display()
        )
    };
    RenderError::new(format!(
        "will not write the picture: {what} a source of this run (the script or an import), \
         and the picture would destroy it; give the picture another name (-o OUT.png, or \
         shipout(\"name\") in the script)"
    ))
}

/// A picture file open for writing, made before drawing so that a target that cannot be
/// written is reported before the work. Dropped without [`OutputFile::commit`], it leaves the
/// target as it was.
pub(super) struct OutputFile {
    path: PathBuf,
    file: File,
    /// For an atomic replacement: the temporary file and the file it replaces.
    replace: Option<(PathBuf, PathBuf)>,
}

impl OutputFile {
    /// Opens `path` for the picture, refusing a source the session has read.
    pub(super) fn open(path: &Path, sources: &SessionFiles) -> Result<OutputFile, RenderError> {
        let fail =
            |what: String| RenderError::new(format!("cannot write '{}': {what}", path.display()));
        if path.file_name().is_none() {
            return Err(fail("not a file name".into()));
        }
        match std::fs::metadata(path) {
            Ok(meta) => {
                if let Some(source) = sources.source_at(FileIdentity::of(&meta)) {
                    return Err(overwrites_source(path, &source));
                }
                if meta.is_dir() {
                    return Err(fail("it is a directory".into()));
                }
                // A device, a FIFO, or a descriptor named through /dev or /proc
                // (`-o /dev/stdout` with standard output redirected to a file): written in
                // place, since replacing it would unlink the file the descriptor holds.
                let descriptor = path.starts_with("/dev/") || path.starts_with("/proc/");
                if !meta.is_file() || descriptor {
                    let file = OpenOptions::new()
                        .write(true)
                        .truncate(meta.is_file())
                        .open(path)
                        .map_err(|e| fail(e.to_string()))?;
                    return Ok(OutputFile {
                        path: path.to_path_buf(),
                        file,
                        replace: None,
                    });
                }
                // Through a symbolic link: replace the file it leads to, keeping its mode (a
                // private picture stays private).
                let real = std::fs::canonicalize(path).map_err(|e| fail(e.to_string()))?;
                Self::replacing(path, real, Some(meta.permissions()))
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                if std::fs::symlink_metadata(path).is_ok() {
                    return Err(fail(format!(
                        "it is a symbolic link to '{}', which does not exist",
                        std::fs::read_link(path).unwrap_or_default().display()
                    )));
                }
                Self::replacing(path, path.to_path_buf(), None)
            }
            Err(e) => Err(fail(e.to_string())),
        }
    }

    /// A temporary file beside `target`, to be renamed over it; with the permissions of the
    /// file it replaces, if there is one.
    fn replacing(
        path: &Path,
        target: PathBuf,
        permissions: Option<std::fs::Permissions>,
    ) -> Result<OutputFile, RenderError> {
        use std::sync::atomic::{AtomicU32, Ordering};
        static COUNTER: AtomicU32 = AtomicU32::new(0);
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !dir.is_dir() {
            return Err(RenderError::new(format!(
                "cannot write '{}': directory '{}' does not exist",
                path.display(),
                dir.display()
            )));
        }
        // Registered while the list is locked, so that a signal's cleanup sees every file made.
        let mut partial = PARTIAL
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        loop {
            // A short name of fixed length: the target's own name may be as long as the file
            // system allows.
            let tmp = dir.join(format!(
                ".dq-{:08x}-{:08x}.tmp",
                std::process::id(),
                COUNTER.fetch_add(1, Ordering::Relaxed)
            ));
            match OpenOptions::new().write(true).create_new(true).open(&tmp) {
                Ok(file) => {
                    partial.push(tmp.clone());
                    if let Some(p) = permissions {
                        if let Err(e) = file.set_permissions(p) {
                            let _ = std::fs::remove_file(&tmp);
                            partial.pop();
                            return Err(RenderError::new(format!(
                                "cannot write '{}': cannot give the temporary file the \
                                 target's permissions: {e}",
                                path.display()
                            )));
                        }
                    }
                    return Ok(OutputFile {
                        path: path.to_path_buf(),
                        file,
                        replace: Some((tmp, target)),
                    });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => {
                    return Err(RenderError::new(format!(
                        "cannot write '{}': cannot create a temporary file in '{}': {e}",
                        path.display(),
                        dir.display()
                    )))
                }
            }
        }
    }

    /// Writes the picture's bytes and puts the file in place.
    pub(super) fn commit(mut self, bytes: &[u8]) -> Result<(), RenderError> {
        let fail = |what: &str, e: std::io::Error| {
            RenderError::new(format!(
                "cannot write '{}': {what}: {e}",
                self.path.display()
            ))
        };
        self.file
            .write_all(bytes)
            .and_then(|()| self.file.flush())
            .map_err(|e| fail("write failed", e))?;
        let Some((tmp, target)) = &self.replace else {
            return Ok(());
        };
        self.file.sync_all().map_err(|e| fail("sync failed", e))?;
        std::fs::rename(tmp, target).map_err(|e| fail("rename failed", e))?;
        forget_partial(tmp);
        self.replace = None;
        Ok(())
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        if let Some((tmp, _)) = &self.replace {
            let _ = std::fs::remove_file(tmp);
            forget_partial(tmp);
        }
    }
}

fn forget_partial(tmp: &Path) {
    let mut partial = PARTIAL
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    partial.retain(|p| p != tmp);
}
