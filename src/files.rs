//! The files a session touches. Scripts and imports are read whole, only from regular files
//! and only up to a size limit (a FIFO would block, `/dev/zero` never ends); every file read
//! is remembered, so that no picture is written over a source of the session; and the
//! pictures `shipout` writes in a run are counted against a limit.

use std::cell::RefCell;
use std::fs::Metadata;
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// The default bound on the size of a script or an import, in bytes.
pub const DEFAULT_MAX_SOURCE: usize = 16 << 20;

/// The default bound on the pictures `shipout` may write in one run.
pub const DEFAULT_MAX_FILES: usize = 100;

/// Which file a path names: two paths (a hard link, a symbolic link, `./a` and `a`) name the
/// same file exactly when device and inode agree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FileIdentity {
    device: u64,
    inode: u64,
}

impl FileIdentity {
    pub fn of(metadata: &Metadata) -> Self {
        FileIdentity {
            device: metadata.dev(),
            inode: metadata.ino(),
        }
    }
}

/// The file bookkeeping of a session, shared by its checker (which reads imports) and its
/// evaluator (whose `shipout` writes pictures). Clones share one record, so a file read by a
/// check that is later undone stays protected.
#[derive(Clone, Debug, Default)]
pub struct SessionFiles(Rc<RefCell<Record>>);

#[derive(Debug)]
struct Record {
    /// Every source read, as it was named, with the file it was.
    sources: Vec<(PathBuf, FileIdentity)>,
    max_source: usize,
    /// Pictures `shipout` wrote in the current run.
    pictures: usize,
}

impl Default for Record {
    fn default() -> Self {
        Record {
            sources: Vec::new(),
            max_source: DEFAULT_MAX_SOURCE,
            pictures: 0,
        }
    }
}

impl SessionFiles {
    /// The largest source [`SessionFiles::read_source`] accepts, in bytes.
    pub fn set_max_source(&self, bytes: usize) {
        self.0.borrow_mut().max_source = bytes;
    }

    /// The current bound of [`SessionFiles::set_max_source`].
    pub fn max_source(&self) -> usize {
        self.0.borrow().max_source
    }

    /// Reads a script or an import: a regular file of at most the size limit, as UTF-8 text.
    /// The error says why not, without the path (the caller names the file).
    pub fn read_source(&self, path: &Path) -> Result<String, String> {
        let limit = self.0.borrow().max_source;
        // Ask before opening: opening a FIFO for reading waits for a writer.
        let before = std::fs::metadata(path).map_err(|e| e.to_string())?;
        regular(&before)?;
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        let meta = file.metadata().map_err(|e| e.to_string())?;
        regular(&meta)?;
        if meta.len() > limit as u64 {
            return Err(too_large(limit));
        }
        let text = read_bounded(file, limit)?;
        self.protect(path.to_path_buf(), FileIdentity::of(&meta));
        Ok(text)
    }

    /// Remembers a source read some other way (standard input redirected from a file).
    pub fn protect(&self, name: PathBuf, identity: FileIdentity) {
        let mut record = self.0.borrow_mut();
        if !record.sources.iter().any(|(_, id)| *id == identity) {
            record.sources.push((name, identity));
        }
    }

    /// The name of the source that is this file, if the session read it.
    pub fn source_at(&self, identity: FileIdentity) -> Option<PathBuf> {
        let record = self.0.borrow();
        let found = record.sources.iter().find(|(_, id)| *id == identity);
        found.map(|(name, _)| name.clone())
    }

    /// A run starts: no pictures written yet.
    pub fn start_run(&self) {
        self.0.borrow_mut().pictures = 0;
    }

    /// Counts one more picture written by `shipout`, refusing it past `max` in this run.
    pub fn count_picture(&self, max: usize) -> Result<(), String> {
        let mut record = self.0.borrow_mut();
        if record.pictures >= max {
            return Err(format!(
                "file limit reached: shipout already wrote {max} files in this run \
                 (raise it with --max-files)"
            ));
        }
        record.pictures += 1;
        Ok(())
    }
}

/// Only a regular file can be read whole safely.
fn regular(meta: &Metadata) -> Result<(), String> {
    let t = meta.file_type();
    let what = if t.is_file() {
        return Ok(());
    } else if t.is_dir() {
        "a directory"
    } else if t.is_fifo() {
        "a FIFO (named pipe)"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a file"
    };
    Err(format!("it is {what}, not a regular file"))
}

fn too_large(limit: usize) -> String {
    format!(
        "it is larger than the limit of {} for a source (raise it with --max-source)",
        crate::guard::human_bytes(limit)
    )
}

/// Reads at most `limit` bytes of UTF-8 text; more is an error, found after reading one byte
/// past the limit (so a reader that never ends, such as `/dev/zero`, costs `limit` bytes).
pub fn read_bounded(reader: impl Read, limit: usize) -> Result<String, String> {
    let mut bytes = Vec::new();
    reader
        .take((limit as u64).saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() > limit {
        return Err(too_large(limit));
    }
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}

/// The file standard input reads, when it is a regular file (`dq - < script`).
pub fn stdin_identity() -> Option<FileIdentity> {
    use std::os::fd::AsFd;
    let fd = std::io::stdin().as_fd().try_clone_to_owned().ok()?;
    let meta = std::fs::File::from(fd).metadata().ok()?;
    meta.is_file().then(|| FileIdentity::of(&meta))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bounded_read_stops_one_byte_past_the_limit() {
        assert_eq!(read_bounded(&b"write(1);"[..], 9).unwrap(), "write(1);");
        let err = read_bounded(std::io::repeat(b'a'), 1000).unwrap_err();
        assert!(err.contains("larger than the limit of 1000 bytes"), "{err}");
        let err = read_bounded(&b"ok \xff"[..], 100).unwrap_err();
        assert!(
            err.contains("not UTF-8 text (invalid byte at offset 3)"),
            "{err}"
        );
    }

    #[test]
    fn shipouts_are_counted_per_run() {
        let files = SessionFiles::default();
        assert!(files.count_picture(2).is_ok());
        assert!(files.clone().count_picture(2).is_ok());
        let err = files.count_picture(2).unwrap_err();
        assert!(err.contains("already wrote 2 files"), "{err}");
        files.start_run();
        assert!(files.count_picture(2).is_ok());
    }

    #[test]
    fn a_source_read_is_known_by_its_identity() {
        let dir = std::env::temp_dir().join(format!("dq-files-unit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let script = dir.join("s.png");
        std::fs::write(&script, "write(1);").unwrap();
        let link = dir.join("link.png");
        let _ = std::fs::remove_file(&link);
        std::fs::hard_link(&script, &link).unwrap();
        let files = SessionFiles::default();
        assert_eq!(files.read_source(&script).unwrap(), "write(1);");
        let other = std::fs::metadata(&link).unwrap();
        assert_eq!(
            files.source_at(FileIdentity::of(&other)),
            Some(script.clone())
        );
        let dir_meta = std::fs::metadata(&dir).unwrap();
        assert_eq!(files.source_at(FileIdentity::of(&dir_meta)), None);
        let err = files.read_source(&dir).unwrap_err();
        assert!(err.contains("a directory, not a regular file"), "{err}");
        files.set_max_source(4);
        assert!(files
            .read_source(&script)
            .unwrap_err()
            .contains("limit of 4 bytes"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
