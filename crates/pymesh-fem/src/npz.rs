//! scipy.sparse's `save_npz` layout: a zip archive (stored, uncompressed — as
//! `save_npz(compressed=False)`) of the `.npy` arrays `format` ('csr', `<U3`), `shape`
//! (int64 ×2), `data` (`<f8`), `indices` and `indptr` (`<i4`, or `<i8` when the counts
//! exceed 2³¹ − 1), readable by `scipy.sparse.load_npz`.
//!
//! The NPY format is numpy's NEP 1 (version 1.0: magic, header length, a Python-literal
//! dict padded to 64 bytes); the archive follows PKWARE's APPNOTE (local headers, central
//! directory, end record; no zip64, so members and the archive must stay below 4 GiB).

use std::io::Write;

use crate::FemError;
use crate::sparse::SparseMatrix;

/// An NPY 1.0 file for a little-endian array of `descr` with `shape` and the raw `body`.
fn npy(descr: &str, shape: &[usize], body: &[u8]) -> Vec<u8> {
    let shape_s = match shape {
        [] => "()".to_string(),
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let mut header =
        format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape_s}, }}");
    // magic(6) + version(2) + len(2) + header + '\n' is a multiple of 64.
    let total = 10 + header.len() + 1;
    header.push_str(&" ".repeat(total.next_multiple_of(64) - total));
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + body.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(body);
    out
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as zip requires.
fn crc32(bytes: &[u8]) -> u32 {
    static TABLE: std::sync::OnceLock<[[u32; 256]; 8]> = std::sync::OnceLock::new();
    let t = TABLE.get_or_init(|| {
        let mut t = [[0u32; 256]; 8];
        for i in 0..256u32 {
            let mut c = i;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            t[0][i as usize] = c;
        }
        for i in 0..256 {
            for k in 1..8 {
                let prev = t[k - 1][i];
                t[k][i] = (prev >> 8) ^ t[0][(prev & 0xff) as usize];
            }
        }
        t
    });
    let mut c = !0u32;
    let mut chunks = bytes.chunks_exact(8);
    for ch in &mut chunks {
        let lo = u32::from_le_bytes([ch[0], ch[1], ch[2], ch[3]]) ^ c;
        let hi = u32::from_le_bytes([ch[4], ch[5], ch[6], ch[7]]);
        c = t[7][(lo & 0xff) as usize]
            ^ t[6][((lo >> 8) & 0xff) as usize]
            ^ t[5][((lo >> 16) & 0xff) as usize]
            ^ t[4][(lo >> 24) as usize]
            ^ t[3][(hi & 0xff) as usize]
            ^ t[2][((hi >> 8) & 0xff) as usize]
            ^ t[1][((hi >> 16) & 0xff) as usize]
            ^ t[0][(hi >> 24) as usize];
    }
    for &b in chunks.remainder() {
        c = (c >> 8) ^ t[0][((c ^ u32::from(b)) & 0xff) as usize];
    }
    !c
}

/// Writes a stored (uncompressed) zip archive of `members` (name, bytes). The timestamp
/// is fixed (1980-01-01) so the archive is byte-identical on every run.
fn write_zip(members: &[(&str, Vec<u8>)], w: &mut dyn Write) -> Result<(), FemError> {
    let too_big = || {
        FemError::InvalidMatrix("the .npz archive would exceed 4 GiB (zip64 is not written)".into())
    };
    let mut central = Vec::new();
    let mut offset: u64 = 0;
    const DOS_DATE: u16 = (1 << 5) | 1; // 1980-01-01
    for (name, body) in members {
        let crc = crc32(body);
        let size = u32::try_from(body.len()).map_err(|_| too_big())?;
        let off = u32::try_from(offset).map_err(|_| too_big())?;
        let mut local = Vec::with_capacity(30 + name.len());
        local.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        local.extend_from_slice(&20u16.to_le_bytes()); // version needed
        local.extend_from_slice(&0u16.to_le_bytes()); // flags
        local.extend_from_slice(&0u16.to_le_bytes()); // stored
        local.extend_from_slice(&0u16.to_le_bytes()); // time
        local.extend_from_slice(&DOS_DATE.to_le_bytes());
        local.extend_from_slice(&crc.to_le_bytes());
        local.extend_from_slice(&size.to_le_bytes());
        local.extend_from_slice(&size.to_le_bytes());
        local.extend_from_slice(&(name.len() as u16).to_le_bytes());
        local.extend_from_slice(&0u16.to_le_bytes()); // extra
        local.extend_from_slice(name.as_bytes());
        w.write_all(&local)?;
        w.write_all(body)?;
        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&20u16.to_le_bytes()); // made by
        central.extend_from_slice(&20u16.to_le_bytes()); // needed
        central.extend_from_slice(&0u16.to_le_bytes());
        central.extend_from_slice(&0u16.to_le_bytes());
        central.extend_from_slice(&0u16.to_le_bytes());
        central.extend_from_slice(&DOS_DATE.to_le_bytes());
        central.extend_from_slice(&crc.to_le_bytes());
        central.extend_from_slice(&size.to_le_bytes());
        central.extend_from_slice(&size.to_le_bytes());
        central.extend_from_slice(&(name.len() as u16).to_le_bytes());
        central.extend_from_slice(&[0u8; 8]); // extra and comment lengths, disk, internal attributes
        central.extend_from_slice(&[0u8; 4]); // external attributes
        central.extend_from_slice(&off.to_le_bytes());
        central.extend_from_slice(name.as_bytes());
        offset += local.len() as u64 + body.len() as u64;
    }
    let cd_off = u32::try_from(offset).map_err(|_| too_big())?;
    w.write_all(&central)?;
    let mut end = Vec::with_capacity(22);
    end.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    end.extend_from_slice(&[0u8; 4]); // disk numbers
    end.extend_from_slice(&(members.len() as u16).to_le_bytes());
    end.extend_from_slice(&(members.len() as u16).to_le_bytes());
    end.extend_from_slice(&(central.len() as u32).to_le_bytes());
    end.extend_from_slice(&cd_off.to_le_bytes());
    end.extend_from_slice(&0u16.to_le_bytes());
    w.write_all(&end)?;
    Ok(())
}

/// Writes `m` as scipy's `save_npz` of a CSR matrix.
///
/// # Errors
/// [`FemError::InvalidMatrix`] when the archive would need zip64; I/O errors.
pub fn write_csr(m: &SparseMatrix, w: &mut dyn Write) -> Result<(), FemError> {
    let wide = m.nnz() > i32::MAX as usize || m.cols > i32::MAX as usize;
    let (idx_descr, indices, indptr): (&str, Vec<u8>, Vec<u8>) = if wide {
        (
            "<i8",
            m.indices
                .iter()
                .flat_map(|&c| i64::from(c).to_le_bytes())
                .collect(),
            m.indptr
                .iter()
                .flat_map(|&p| (p as i64).to_le_bytes())
                .collect(),
        )
    } else {
        (
            "<i4",
            m.indices
                .iter()
                .flat_map(|&c| (c as i32).to_le_bytes())
                .collect(),
            m.indptr
                .iter()
                .flat_map(|&p| (p as i32).to_le_bytes())
                .collect(),
        )
    };
    let data: Vec<u8> = m.data.iter().flat_map(|v| v.to_le_bytes()).collect();
    let shape: Vec<u8> = [m.rows as i64, m.cols as i64]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let format: Vec<u8> = "csr"
        .chars()
        .flat_map(|c| (c as u32).to_le_bytes())
        .collect();
    let members = [
        ("indices.npy", npy(idx_descr, &[m.indices.len()], &indices)),
        ("indptr.npy", npy(idx_descr, &[m.indptr.len()], &indptr)),
        ("format.npy", npy("<U3", &[], &format)),
        ("shape.npy", npy("<i8", &[2], &shape)),
        ("data.npy", npy("<f8", &[m.data.len()], &data)),
    ];
    write_zip(&members, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc_matches_the_check_value() {
        // The standard CRC-32 check value of "123456789".
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
        let long: Vec<u8> = (0..1000u32).map(|i| (i * 7) as u8).collect();
        let mut c = !0u32;
        for &b in &long {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        assert_eq!(crc32(&long), !c);
    }

    #[test]
    fn npy_header_is_aligned() {
        let a = npy("<f8", &[3], &[0; 24]);
        assert_eq!(&a[..8], b"\x93NUMPY\x01\x00");
        let hl = u16::from_le_bytes([a[8], a[9]]) as usize;
        assert_eq!((10 + hl) % 64, 0);
        assert_eq!(a[9 + hl], b'\n');
    }

    #[test]
    fn archive_lists_every_member() {
        let m = SparseMatrix::identity(3);
        let mut out = Vec::new();
        write_csr(&m, &mut out).unwrap();
        let n = out.len();
        assert_eq!(&out[n - 22..n - 18], &0x0605_4b50u32.to_le_bytes());
        assert_eq!(u16::from_le_bytes([out[n - 12], out[n - 11]]), 5);
        for name in [
            "data.npy",
            "indices.npy",
            "indptr.npy",
            "format.npy",
            "shape.npy",
        ] {
            assert!(out.windows(name.len()).any(|w| w == name.as_bytes()));
        }
    }
}
