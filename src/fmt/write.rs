//! Replacing a source file atomically: the new text goes to a temporary file beside it (same
//! directory, so the same file system), is synced, takes the old file's permissions and is
//! renamed over it. A crash leaves the old file or the new one, never half of either. A
//! symbolic link is followed, so the link stays and the file it names is replaced.

use std::io::Write;
use std::path::{Path, PathBuf};

pub fn replace(path: &Path, text: &str) -> Result<(), String> {
    let target = std::fs::canonicalize(path).map_err(|e| e.to_string())?;
    let meta = std::fs::metadata(&target).map_err(|e| e.to_string())?;
    let temp = temp_beside(&target);
    let written = (|| {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)?;
        f.write_all(text.as_bytes())?;
        f.set_permissions(meta.permissions())?;
        f.sync_all()?;
        std::fs::rename(&temp, &target)
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&temp);
        return Err(e.to_string());
    }
    Ok(())
}

fn temp_beside(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map_or_else(|| "source".into(), |n| n.to_string_lossy().into_owned());
    target.with_file_name(format!(".{name}.dq-fmt-{}", std::process::id()))
}
