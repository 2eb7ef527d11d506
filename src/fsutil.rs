//! File helpers shared by every writer: atomic writes and the PNG encoder of rasters and plots.
use std::path::{Path, PathBuf};

/// Writes `contents` to `path` through a temp file and a rename, so a killed run never leaves a
/// half-written file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(format!(".{}.tmp", std::process::id()));
    let tmp = PathBuf::from(tmp);
    // A full disk or a failed rename leaves no temporary file behind.
    let written = std::fs::write(&tmp, contents).and_then(|()| std::fs::rename(&tmp, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

/// An 8-bit PNG of `data` (rows top to bottom, `color`'s channels per pixel).
pub fn encode_png(
    width: usize,
    height: usize,
    color: png::ColorType,
    data: &[u8],
) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width as u32, height as u32);
        enc.set_color(color);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header()?;
        w.write_image_data(data)?;
    }
    Ok(out)
}

/// `s` on one line: an error's cause as the CLI prints it.
pub fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// SHA-256 of `bytes` as lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The file in an output folder whose advisory lock its one writer holds.
pub const LOCK_FILE: &str = ".flowsim.lock";

/// An output folder's lock, held while this value lives: one writer per folder. The lock is an
/// advisory `flock` on [`LOCK_FILE`], so the kernel drops it when its holder dies, however it
/// dies, and a stale lock file never blocks anyone.
#[derive(Debug)]
pub struct FolderLock {
    _file: std::fs::File,
}

impl FolderLock {
    /// Locks `dir` (created if missing) for this process, or says which process holds it. Under
    /// the lock, the temporary files that killed writers left in the folder are removed.
    pub fn acquire(dir: &Path) -> std::io::Result<Self> {
        if dir.exists() && !dir.is_dir() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!("{} is a file, not a folder", dir.display()),
            ));
        }
        std::fs::create_dir_all(dir).map_err(|e| {
            std::io::Error::new(
                e.kind(),
                format!("cannot create the folder {}: {e}", dir.display()),
            )
        })?;
        let path = dir.join(LOCK_FILE);
        let mut file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(|e| with_path(&path, e))?;
        match file.try_lock() {
            Ok(()) => {}
            // File systems without flock (some NFS and Lustre mounts): one writer is then the
            // user's to keep, and nothing else stops.
            Err(std::fs::TryLockError::Error(e))
                if matches!(
                    e.raw_os_error(),
                    Some(libc::ENOLCK) | Some(libc::EOPNOTSUPP) | Some(libc::ENOSYS)
                ) =>
            {
                eprintln!(
                    "flowsim: warning: {} cannot be locked on this file system ({e}); run one writer at a time there",
                    path.display()
                );
                return Ok(Self { _file: file });
            }
            Err(std::fs::TryLockError::WouldBlock) => {
                let holder = std::fs::read_to_string(&path).unwrap_or_default();
                let holder = holder.trim();
                let holder = if holder.is_empty() {
                    "another process".to_owned()
                } else {
                    format!("PID {holder}")
                };
                return Err(std::io::Error::new(
                    std::io::ErrorKind::WouldBlock,
                    format!(
                        "{} is being written by {holder}; wait for it to end, or use another folder",
                        dir.display()
                    ),
                ));
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(with_path(&path, e)),
        }
        use std::io::{Seek, Write};
        file.set_len(0)?;
        file.seek(std::io::SeekFrom::Start(0))?;
        write!(file, "{}", std::process::id())?;
        file.flush()?;
        remove_temporaries(dir);
        Ok(Self { _file: file })
    }
}

fn with_path(p: &Path, e: std::io::Error) -> std::io::Error {
    std::io::Error::new(e.kind(), format!("{}: {e}", p.display()))
}

/// Removes, anywhere under `dir`, the temporary files of [`write_atomic`] (`NAME.PID.tmp`) that
/// a killed or failed writer left behind. Only the folder's lock holder may call it.
pub fn remove_temporaries(dir: &Path) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = rd.flatten().collect();
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let p = e.path();
        match e.file_type() {
            // A folder with a lock of its own is another writer's (a shard's eval).
            Ok(t) if t.is_dir() && !p.join(LOCK_FILE).exists() => remove_temporaries(&p),
            Ok(t) if t.is_file() && is_temporary(&p) => {
                let _ = std::fs::remove_file(&p);
            }
            _ => {}
        }
    }
}

/// Whether `p` is named as [`write_atomic`] names its temporary files.
fn is_temporary(p: &Path) -> bool {
    let Some(name) = p.file_name().and_then(|n| n.to_str()) else {
        return false;
    };
    let Some(stem) = name.strip_suffix(".tmp") else {
        return false;
    };
    stem.rsplit_once('.')
        .is_some_and(|(_, pid)| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_writer_is_refused_with_the_holders_pid_and_temporaries_are_swept() {
        let dir = tempfile::tempdir().expect("tempdir");
        let stale = dir.path().join("sub/record.json.4242.tmp");
        write_atomic(&dir.path().join("sub/record.json"), b"{}").expect("write");
        std::fs::write(&stale, b"half").expect("stale");
        std::fs::write(dir.path().join("notes.tmp"), b"kept").expect("other");
        let held = FolderLock::acquire(dir.path()).expect("first lock");
        assert!(!stale.exists(), "a killed writer's temp file is removed");
        assert!(
            dir.path().join("notes.tmp").exists(),
            "other names are kept"
        );
        assert!(dir.path().join("sub/record.json").exists());
        let e = FolderLock::acquire(dir.path()).expect_err("second lock");
        assert_eq!(e.kind(), std::io::ErrorKind::WouldBlock);
        assert!(
            e.to_string()
                .contains(&format!("by PID {}", std::process::id())),
            "{e}"
        );
        drop(held);
        FolderLock::acquire(dir.path()).expect("free again");
    }

    #[test]
    fn a_failed_atomic_write_leaves_no_temporary() {
        let dir = tempfile::tempdir().expect("tempdir");
        // A folder where the file should go: the rename fails after the temp file was written.
        let target = dir.path().join("taken");
        std::fs::create_dir_all(target.join("inside")).expect("dir");
        assert!(write_atomic(&target, b"x").is_err());
        let left: Vec<_> = std::fs::read_dir(dir.path())
            .expect("read")
            .flatten()
            .map(|e| e.file_name())
            .collect();
        assert_eq!(left, vec![std::ffi::OsString::from("taken")]);
    }
}
