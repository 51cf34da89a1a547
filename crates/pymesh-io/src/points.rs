//! Plain point and table files of the query commands: text point lists (`.xyz`,
//! `.csv`, `.txt`) in, NumPy `.npy` and CSV tables out.
//!
//! A point list has one point per line, its numbers separated by whitespace or
//! commas (or semicolons); empty lines and lines starting with `#` or `//` are
//! skipped, and a first line holding no number (`x,y,z`) is a header. Every row
//! must have the same number of columns.

use crate::error::IoError;
use crate::numfmt::push_f64;
use crate::text::{check_no_nul, parse_f64, strip_bom};
use pymesh_core::Matrix;

/// Reads a text point list (see the module documentation) as a #rows × #cols
/// matrix.
///
/// # Errors
/// [`IoError::Parse`] with the line for a token that is not a finite number or a
/// row whose column count differs from the first; [`IoError::Empty`] for no row.
pub fn read_point_list(bytes: &[u8]) -> Result<Matrix, IoError> {
    let b = strip_bom(bytes);
    check_no_nul(b, "a point list")?;
    let mut data = Vec::new();
    let mut cols = 0usize;
    let mut rows = 0usize;
    let mut first = true;
    for (i, line) in b.split(|&c| c == b'\n').enumerate() {
        let n = i + 1;
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        let t = line.trim_ascii();
        if t.is_empty() || t.starts_with(b"#") || t.starts_with(b"//") {
            continue;
        }
        let toks: Vec<&[u8]> = t
            .split(|&c| c == b',' || c == b';' || c.is_ascii_whitespace())
            .filter(|s| !s.is_empty())
            .collect();
        if first {
            first = false;
            if toks.iter().all(|s| parse_f64(s).is_none()) {
                continue; // a header
            }
        }
        if rows == 0 {
            cols = toks.len();
        } else if toks.len() != cols {
            return Err(IoError::parse(
                n,
                format!("{} numbers, the rows before have {cols}", toks.len()),
            ));
        }
        for s in toks {
            match parse_f64(s) {
                Some(v) if v.is_finite() => data.push(v),
                _ => {
                    return Err(IoError::parse(
                        n,
                        format!(
                            "expected a finite number, found '{}'",
                            String::from_utf8_lossy(s)
                        ),
                    ));
                }
            }
        }
        rows += 1;
    }
    if rows == 0 {
        return Err(IoError::Empty);
    }
    Ok(Matrix { rows, cols, data })
}

/// NumPy's `.npy` (format 1.0) of a matrix of doubles, little endian, C order;
/// a one-column matrix is saved with shape `(rows,)`.
pub fn write_npy(m: &Matrix) -> Vec<u8> {
    let shape = if m.cols == 1 {
        format!("({},)", m.rows)
    } else {
        format!("({}, {})", m.rows, m.cols)
    };
    let mut header = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {shape}, }}");
    // Magic (6) + version (2) + length (2) + header + '\n', padded to 64 bytes.
    let total = 10 + header.len() + 1;
    header.push_str(&" ".repeat(total.next_multiple_of(64) - total));
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + 8 * m.data.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for x in &m.data {
        out.extend_from_slice(&x.to_le_bytes());
    }
    out
}

/// A CSV table: the `header` line, then one row per matrix row, numbers in
/// shortest round-trip form.
pub fn write_csv(m: &Matrix, header: &[&str]) -> Vec<u8> {
    let mut out = Vec::with_capacity(16 * m.data.len() + 64);
    if !header.is_empty() {
        out.extend_from_slice(header.join(",").as_bytes());
        out.push(b'\n');
    }
    for r in m.data.chunks(m.cols.max(1)) {
        for (j, x) in r.iter().enumerate() {
            if j > 0 {
                out.push(b',');
            }
            push_f64(&mut out, *x, false);
        }
        out.push(b'\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_lists() {
        let m = read_point_list(b"x,y,z\n1,2,3\n\n# c\n4 5 6\r\n7;8 ,9\n").unwrap();
        assert_eq!((m.rows, m.cols), (3, 3));
        assert_eq!(m.data, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        let e = read_point_list(b"1 2 3\n4 5\n").unwrap_err();
        assert_eq!(e.line(), Some(2));
        let e = read_point_list(b"1 2 3\n4 5 nan\n").unwrap_err();
        assert_eq!(e.line(), Some(2));
        let e = read_point_list(b"1 2 3\n4 5 zz\n").unwrap_err();
        assert!(e.to_string().contains("zz"), "{e}");
        assert!(matches!(read_point_list(b"# only\n"), Err(IoError::Empty)));
    }

    #[test]
    fn npy_header_is_aligned() {
        let m = Matrix {
            rows: 2,
            cols: 3,
            data: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        };
        let b = write_npy(&m);
        let hl = u16::from_le_bytes([b[8], b[9]]) as usize;
        assert_eq!((10 + hl) % 64, 0);
        assert_eq!(b.len(), 10 + hl + 48);
        assert!(String::from_utf8_lossy(&b[10..10 + hl]).contains("'shape': (2, 3)"));
        assert_eq!(
            &write_csv(&m, &["a", "b", "c"])[..],
            b"a,b,c\n1,2,3\n4,5,6\n"
        );
    }
}
