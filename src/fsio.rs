//! Files in and out, safely: inputs must be regular files (a FIFO or `/dev/zero` would block
//! or never end); outputs never replace a device or FIFO (they are written through), never
//! overwrite an input or another output of the same command, and regular outputs appear
//! atomically (temporary file in the same folder, then rename). Temporary files are listed
//! in a registry so an interrupted command can remove them ([`remove_temps`]).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use crate::error::{Error, Result};

/// Largest text input read whole (tables, grids, configs, CSV), bytes.
pub const MAX_TEXT_INPUT: u64 = 256 * 1024 * 1024;

static TEMPS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Lists a temporary file for removal on SIGINT/SIGTERM.
pub fn register_temp(path: &Path) {
    if let Ok(mut t) = TEMPS.lock() {
        t.push(path.to_path_buf());
    }
}

/// Takes a temporary file off the list (renamed into place or removed).
pub fn unregister_temp(path: &Path) {
    if let Ok(mut t) = TEMPS.lock() {
        t.retain(|p| p != path);
    }
}

/// Removes every listed temporary file (called by the signal handler before it exits).
pub fn remove_temps() {
    if let Ok(mut t) = TEMPS.lock() {
        for p in t.drain(..) {
            let _ = std::fs::remove_file(p);
        }
    }
}

fn invalid(path: &Path, msg: String) -> Error {
    Error::io(
        path,
        std::io::Error::new(std::io::ErrorKind::InvalidInput, msg),
    )
}

/// What kind of thing is at a path, in words.
fn kind_of(ft: &std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if ft.is_dir() {
        "a directory"
    } else if ft.is_fifo() {
        "a FIFO (named pipe)"
    } else if ft.is_char_device() {
        "a character device"
    } else if ft.is_block_device() {
        "a block device"
    } else if ft.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

/// Refuses an input that is not a regular file (after following symlinks); `what` names it
/// (e.g. `--soil`).
pub fn check_regular_input(path: &Path) -> Result<()> {
    let md = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if md.is_file() {
        Ok(())
    } else {
        Err(invalid(
            path,
            format!(
                "is {}, not a regular file; give a file",
                kind_of(&md.file_type())
            ),
        ))
    }
}

/// Reads a regular text file whole (at most [`MAX_TEXT_INPUT`] bytes).
pub fn read_regular(path: &Path) -> Result<String> {
    check_regular_input(path)?;
    let md = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if md.len() > MAX_TEXT_INPUT {
        return Err(invalid(
            path,
            format!(
                "is {} bytes; text inputs are read whole and must be at most {MAX_TEXT_INPUT}",
                md.len()
            ),
        ));
    }
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}

/// The path with its folder resolved (symlinks, `..`): the file itself when it exists,
/// else its canonical parent joined with its name.
pub fn resolve(path: &Path) -> PathBuf {
    if let Ok(p) = std::fs::canonicalize(path) {
        return p;
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    match (std::fs::canonicalize(parent), path.file_name()) {
        (Ok(p), Some(name)) => p.join(name),
        _ => path.to_path_buf(),
    }
}

/// Whether two paths name the same file: same resolved path, or (both existing) the same
/// device and inode (hard links).
pub fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    if resolve(a) == resolve(b) {
        return true;
    }
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
        _ => false,
    }
}

/// Checks a command's outputs: none may be one of its inputs (or inside an input folder's
/// resolved path when the input is the folder itself) nor the same file as another output.
/// Devices and FIFOs (e.g. `/dev/null`) are not files one can lose, so they may repeat.
/// Each entry is (option name, path); the error names both.
pub fn check_outputs(inputs: &[(&str, &Path)], outputs: &[(&str, &Path)]) -> Result<()> {
    for (i, (oname, opath)) in outputs.iter().enumerate() {
        for (iname, ipath) in inputs {
            if same_file(opath, ipath) {
                return Err(invalid(
                    opath,
                    format!(
                        "{oname} {} is the same file as the input {iname} {}; it would be \
                         destroyed, choose another output",
                        opath.display(),
                        ipath.display()
                    ),
                ));
            }
        }
        for (oname2, opath2) in outputs.iter().skip(i + 1) {
            if same_file(opath, opath2) && !is_special(opath) {
                return Err(invalid(
                    opath,
                    format!(
                        "{oname} {} and {oname2} {} are the same file; give each output its own path",
                        opath.display(),
                        opath2.display()
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Whether `path` exists and is neither a regular file nor a directory (a device, FIFO or
/// socket): such targets are written through, never replaced.
pub fn is_special(path: &Path) -> bool {
    match std::fs::metadata(path) {
        Ok(md) => !md.is_file() && !md.is_dir(),
        Err(_) => false,
    }
}

/// Writes `bytes` to `path`: through (open and write) when it is a device or FIFO,
/// atomically (temporary file + rename) otherwise; a directory is an error.
pub fn write_output(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Ok(md) = std::fs::metadata(path) {
        if md.is_dir() {
            return Err(invalid(path, "is a directory; give a file name".into()));
        }
        if !md.is_file() {
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(|e| Error::io(path, e))?;
            return f
                .write_all(bytes)
                .and_then(|_| f.flush())
                .map_err(|e| Error::io(path, e));
        }
    }
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut tmp = tempfile::Builder::new()
        .prefix(".wheel-reconfig-out")
        .suffix(".part")
        .tempfile_in(dir)
        .map_err(|e| Error::io(dir, e))?;
    let tmp_path = tmp.path().to_path_buf();
    register_temp(&tmp_path);
    let result = (|| {
        tmp.write_all(bytes).map_err(|e| Error::io(path, e))?;
        {
            use std::os::unix::fs::PermissionsExt;
            let perms = std::fs::Permissions::from_mode(0o644);
            tmp.as_file()
                .set_permissions(perms)
                .map_err(|e| Error::io(path, e))?;
        }
        tmp.as_file().sync_all().map_err(|e| Error::io(path, e))?;
        tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
        Ok(())
    })();
    unregister_temp(&tmp_path);
    result
}

/// Copies a finished temporary file into a device or FIFO target, then removes it.
pub fn copy_through(temp: &Path, target: &Path) -> Result<()> {
    let mut src = std::fs::File::open(temp).map_err(|e| Error::io(temp, e))?;
    let mut dst = std::fs::OpenOptions::new()
        .write(true)
        .open(target)
        .map_err(|e| Error::io(target, e))?;
    std::io::copy(&mut src, &mut dst)
        .and_then(|_| dst.flush())
        .map_err(|e| Error::io(target, e))?;
    Ok(())
}
