//! rosbag2 FILE compression (`compression_mode: FILE`): each storage file is one zstd frame
//! sequence (`bag_0.mcap.zstd`, `bag_0.db3.zstd`). It is streamed into a temporary file that
//! lives as long as the reader, so both storages read it as if it were never compressed.

use super::bag_error;
use crate::error::{Error, Result};
use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;

/// First bytes of a zstd frame.
pub(crate) const ZSTD_MAGIC: &[u8] = &[0x28, 0xb5, 0x2f, 0xfd];

/// A decompressed copy of a FILE-compressed storage file, removed when dropped.
pub(crate) struct Decompressed {
    pub temp: tempfile::TempPath,
}

impl Drop for Decompressed {
    fn drop(&mut self) {
        crate::fsio::unregister_temp(&self.temp);
    }
}

/// Whether the file at `path` starts with `magic`.
pub(crate) fn starts_with(path: &Path, magic: &[u8]) -> Result<bool> {
    let mut f = File::open(path).map_err(|e| Error::io(path, e))?;
    let mut head = vec![0u8; magic.len()];
    let mut got = 0;
    while got < head.len() {
        match f.read(&mut head[got..]) {
            Ok(0) => return Ok(false),
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(Error::io(path, e)),
        }
    }
    Ok(head == magic)
}

/// Streams the zstd file `path` into a temporary file.
pub(crate) fn decompress(path: &Path) -> Result<Decompressed> {
    let input = File::open(path).map_err(|e| Error::io(path, e))?;
    let dir = std::env::temp_dir();
    let mut out = tempfile::Builder::new()
        .prefix(".wheel-reconfig-unzstd")
        .tempfile_in(&dir)
        .map_err(|e| Error::io(&dir, e))?;
    crate::fsio::register_temp(out.path());
    let result = zstd::stream::read::Decoder::new(BufReader::new(input))
        .and_then(|mut dec| std::io::copy(&mut dec, out.as_file_mut()));
    let temp = out.into_temp_path();
    let guard = Decompressed { temp };
    result.map_err(|e| {
        bag_error(
            path,
            format!("FILE-compressed (zstd) storage file cannot be decompressed: {e}"),
        )
    })?;
    Ok(guard)
}
