//! Input files as bytes: memory-mapped when large, read otherwise.
//!
//! Copying a file into a fresh buffer costs a page fault per 4 KiB of the buffer; on a
//! 50 MB mesh that is 30-50 ms, more than the parse itself. A read-only private map
//! shares the page cache instead (~9 ms for the same file). With `alloc`, one of
//! the two modules that use `unsafe`.
//!
//! The caveat of every mapped reader (ripgrep's too): if another process truncates
//! the file while it is being read, the process gets SIGBUS, and if it rewrites it
//! the bytes change under the parser (which treats them as untrusted anyway). Set
//! `PYMESH_NO_MMAP=1` to read by copy instead.
#![allow(unsafe_code)]

use std::fs::File;
use std::ops::Deref;
use std::path::Path;

/// Below this size a plain read is as fast and needs no map.
const MAP_THRESHOLD: u64 = 1 << 20;

/// The bytes of an input file.
pub enum Bytes {
    /// A read-only map of the file.
    Mapped(memmap2::Mmap),
    /// A copy (small files, stdin, special files, or mapping refused).
    Owned(Vec<u8>),
}

impl Deref for Bytes {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        match self {
            Bytes::Mapped(m) => m,
            Bytes::Owned(v) => v,
        }
    }
}

/// Reads (or maps) the file at `path`.
pub fn read_file(path: &Path) -> std::io::Result<Bytes> {
    let file = File::open(path)?;
    let meta = file.metadata()?;
    if meta.is_file() && meta.len() >= MAP_THRESHOLD && std::env::var_os("PYMESH_NO_MMAP").is_none()
    {
        // SAFETY: the map is read-only and private; it lives as long as the `Bytes`.
        // The remaining hazard (the file changed by another process while mapped) is
        // documented above, as for every reader that maps files.
        if let Ok(m) = unsafe { memmap2::Mmap::map(&file) } {
            return Ok(Bytes::Mapped(m));
        }
    }
    let mut v = Vec::with_capacity(meta.len() as usize);
    std::io::Read::read_to_end(&mut &file, &mut v)?;
    Ok(Bytes::Owned(v))
}
