//! Matrix Market exchange format (NIST's "The Matrix Market Exchange Formats: Initial
//! Design", Boisvert, Pozo & Remington 1996): `coordinate` (sparse) and `array` (dense)
//! matrices of `real`, `integer` or `pattern` values, `general`, `symmetric` or
//! `skew-symmetric`.
//!
//! Writing: `coordinate real general`, or `symmetric` with only the lower triangle stored
//! (as scipy.io.mmwrite does); dense matrices as `array real general` (column-major).
//! Values print in the shortest form that reads back to the same double.
//! Reading checks every count against the file's size before allocating, and reports
//! `line: what` for malformed input.

use std::io::Write;

use crate::FemError;
use crate::sparse::SparseMatrix;

/// A matrix read from a Matrix Market file.
#[derive(Clone, Debug, PartialEq)]
pub enum MtxMatrix {
    /// A `coordinate` matrix (symmetric storage expanded to both triangles).
    Sparse(SparseMatrix),
    /// An `array` matrix: rows, cols and the values row-major.
    Dense {
        /// Rows.
        rows: usize,
        /// Columns.
        cols: usize,
        /// Row-major values.
        data: Vec<f64>,
    },
}

fn perr(line: usize, msg: impl Into<String>) -> FemError {
    FemError::Parse {
        line,
        msg: msg.into(),
    }
}

/// Writes `v` in the shortest round-trip form (exponent form outside [1e-5, 1e16)).
pub(crate) fn fmt_num(v: f64, out: &mut String) {
    use std::fmt::Write as _;
    let a = v.abs();
    if v == 0.0 || (1e-5..1e16).contains(&a) || !v.is_finite() {
        let _ = write!(out, "{v}");
    } else {
        let _ = write!(out, "{v:e}");
    }
}

/// Writes `m` as `coordinate real general`, or `symmetric` (lower triangle) when
/// `symmetric` is set — the caller vouches that `m` is symmetric.
///
/// # Errors
/// [`FemError::InvalidMatrix`] when `symmetric` is set on a non-square matrix; I/O errors.
pub fn write_sparse(m: &SparseMatrix, symmetric: bool, w: &mut dyn Write) -> Result<(), FemError> {
    if symmetric && m.rows != m.cols {
        return Err(FemError::InvalidMatrix(
            "a symmetric matrix must be square".into(),
        ));
    }
    let kept = |i: usize, j: usize| !symmetric || j <= i;
    let nnz: usize = (0..m.rows)
        .map(|i| m.row(i).filter(|&(j, _)| kept(i, j)).count())
        .sum();
    let mut s = String::with_capacity(1 << 16);
    s.push_str(&format!(
        "%%MatrixMarket matrix coordinate real {}\n%written by pymesh\n{} {} {}\n",
        if symmetric { "symmetric" } else { "general" },
        m.rows,
        m.cols,
        nnz
    ));
    for i in 0..m.rows {
        for (j, v) in m.row(i) {
            if kept(i, j) {
                use std::fmt::Write as _;
                let _ = write!(s, "{} {} ", i + 1, j + 1);
                fmt_num(v, &mut s);
                s.push('\n');
                if s.len() > (1 << 16) - 64 {
                    w.write_all(s.as_bytes())?;
                    s.clear();
                }
            }
        }
    }
    w.write_all(s.as_bytes())?;
    Ok(())
}

/// Writes a dense `rows × cols` matrix (row-major `data`) as `array real general`.
///
/// # Errors
/// I/O errors.
pub fn write_dense(
    rows: usize,
    cols: usize,
    data: &[f64],
    w: &mut dyn Write,
) -> Result<(), FemError> {
    let mut s = format!("%%MatrixMarket matrix array real general\n{rows} {cols}\n");
    for j in 0..cols {
        for i in 0..rows {
            fmt_num(data[i * cols + j], &mut s);
            s.push('\n');
        }
        if s.len() > 1 << 16 {
            w.write_all(s.as_bytes())?;
            s.clear();
        }
    }
    w.write_all(s.as_bytes())?;
    Ok(())
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Field {
    Real,
    Integer,
    Pattern,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Symmetry {
    General,
    Symmetric,
    Skew,
}

/// Reads a Matrix Market file.
///
/// # Errors
/// [`FemError::Parse`] with the line for a bad banner, size line, entry, an index out of
/// range, a count that the file cannot hold, or complex/Hermitian matrices.
pub fn read(bytes: &[u8]) -> Result<MtxMatrix, FemError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&c| c == b'\n')
            .count();
        perr(line, "not UTF-8 text")
    })?;
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    let (_, banner) = lines.next().ok_or_else(|| perr(1, "empty file"))?;
    let toks: Vec<String> = banner
        .split_whitespace()
        .map(str::to_ascii_lowercase)
        .collect();
    if toks.len() != 5 || toks[0] != "%%matrixmarket" || toks[1] != "matrix" {
        return Err(perr(
            1,
            "expected the banner '%%MatrixMarket matrix coordinate|array real|integer|pattern general|symmetric'",
        ));
    }
    let coordinate = match toks[2].as_str() {
        "coordinate" => true,
        "array" => false,
        o => {
            return Err(perr(
                1,
                format!("unknown format '{o}' (coordinate or array)"),
            ));
        }
    };
    let field = match toks[3].as_str() {
        "real" | "double" => Field::Real,
        "integer" => Field::Integer,
        "pattern" if coordinate => Field::Pattern,
        o => {
            return Err(perr(
                1,
                format!("unsupported field '{o}' (real, integer, or pattern for coordinate)"),
            ));
        }
    };
    let sym = match toks[4].as_str() {
        "general" => Symmetry::General,
        "symmetric" => Symmetry::Symmetric,
        "skew-symmetric" => Symmetry::Skew,
        o => return Err(perr(1, format!("unsupported symmetry '{o}'"))),
    };
    let mut data_lines = lines.filter(|(_, l)| {
        let t = l.trim_start();
        !t.is_empty() && !t.starts_with('%')
    });
    let (sl, size) = data_lines
        .next()
        .ok_or_else(|| perr(2, "missing the size line"))?;
    let nums: Vec<&str> = size.split_whitespace().collect();
    let want = if coordinate { 3 } else { 2 };
    if nums.len() != want {
        return Err(perr(
            sl,
            if coordinate {
                "expected the size line 'rows cols entries'"
            } else {
                "expected the size line 'rows cols'"
            },
        ));
    }
    let parse_count = |t: &str| -> Result<usize, FemError> {
        t.parse::<usize>()
            .map_err(|_| perr(sl, format!("expected a count, found '{t}'")))
    };
    let rows = parse_count(nums[0])?;
    let cols = parse_count(nums[1])?;
    if rows > u32::MAX as usize || cols > u32::MAX as usize {
        return Err(perr(sl, "more than 2^32 rows or columns"));
    }
    if sym != Symmetry::General && rows != cols {
        return Err(perr(sl, "a symmetric matrix must be square"));
    }
    // Each entry takes at least 2 bytes ("v\n"), a coordinate entry at least 6 ("i j v\n").
    let min_bytes = if coordinate { 4 } else { 2 };
    let entries = if coordinate {
        parse_count(nums[2])?
    } else if sym == Symmetry::General {
        rows.checked_mul(cols)
            .ok_or_else(|| perr(sl, "the size overflows"))?
    } else {
        // Packed lower triangle (the diagonal excluded for skew-symmetric).
        let n = rows;
        if sym == Symmetry::Skew {
            n * n.saturating_sub(1) / 2
        } else {
            n * (n + 1) / 2
        }
    };
    if entries.saturating_mul(min_bytes) > bytes.len() {
        return Err(perr(
            sl,
            format!(
                "the header declares {entries} entries but the file has only {} bytes",
                bytes.len()
            ),
        ));
    }
    let num = |line: usize, t: Option<&str>, what: &str| -> Result<f64, FemError> {
        let t = t.ok_or_else(|| perr(line, format!("missing the {what}")))?;
        let v: f64 = t.parse().map_err(|_| {
            perr(
                line,
                format!("expected a number for the {what}, found '{t}'"),
            )
        })?;
        if field == Field::Integer && v.fract() != 0.0 {
            return Err(perr(line, format!("'{t}' is not an integer")));
        }
        Ok(v)
    };
    if coordinate {
        let mut ri = Vec::with_capacity(entries);
        let mut ci = Vec::with_capacity(entries);
        let mut vals = Vec::with_capacity(entries);
        for k in 0..entries {
            let (ln, l) = data_lines.next().ok_or_else(|| {
                perr(
                    text.lines().count() + 1,
                    format!("the file ends after {k} of {entries} entries"),
                )
            })?;
            let mut t = l.split_whitespace();
            let idx = |t: Option<&str>, n: usize, what: &str| -> Result<u32, FemError> {
                let s = t.ok_or_else(|| perr(ln, format!("missing the {what} index")))?;
                let v: usize = s
                    .parse()
                    .map_err(|_| perr(ln, format!("expected a {what} index, found '{s}'")))?;
                if v == 0 || v > n {
                    return Err(perr(ln, format!("{what} index {v} is outside 1..={n}")));
                }
                Ok((v - 1) as u32)
            };
            let i = idx(t.next(), rows, "row")?;
            let j = idx(t.next(), cols, "column")?;
            let v = if field == Field::Pattern {
                1.0
            } else {
                num(ln, t.next(), "value")?
            };
            if t.next().is_some() {
                return Err(perr(
                    ln,
                    "trailing text after the entry (complex values are not supported)",
                ));
            }
            if sym != Symmetry::General && j > i {
                return Err(perr(
                    ln,
                    "a symmetric file stores the lower triangle only (row >= column)",
                ));
            }
            ri.push(i);
            ci.push(j);
            vals.push(v);
            if sym != Symmetry::General && i != j {
                ri.push(j);
                ci.push(i);
                vals.push(if sym == Symmetry::Skew { -v } else { v });
            }
        }
        if let Some((ln, _)) = data_lines.next() {
            return Err(perr(
                ln,
                format!("more entries than the {entries} declared"),
            ));
        }
        Ok(MtxMatrix::Sparse(SparseMatrix::from_triplets(
            rows, cols, &ri, &ci, &vals,
        )?))
    } else {
        let mut data = vec![0.0; rows * cols];
        let mut count = 0;
        for (ln, l) in data_lines {
            for t in l.split_whitespace() {
                if count == entries {
                    return Err(perr(ln, format!("more values than the {entries} declared")));
                }
                let v = num(ln, Some(t), "value")?;
                if sym == Symmetry::General {
                    let (i, j) = (count % rows, count / rows);
                    data[i * cols + j] = v;
                } else {
                    // Column-major lower triangle.
                    let (i, j) = packed_lower(count, rows, sym == Symmetry::Skew);
                    data[i * cols + j] = v;
                    data[j * cols + i] = if sym == Symmetry::Skew { -v } else { v };
                }
                count += 1;
            }
        }
        if count != entries {
            return Err(perr(
                text.lines().count() + 1,
                format!("the file ends after {count} of {entries} values"),
            ));
        }
        Ok(MtxMatrix::Dense { rows, cols, data })
    }
}

/// The (row, col) of the k-th value of a column-major packed lower triangle.
fn packed_lower(mut k: usize, n: usize, strict: bool) -> (usize, usize) {
    for j in 0..n {
        let first = if strict { j + 1 } else { j };
        let len = n - first;
        if k < len {
            return (first + k, j);
        }
        k -= len;
    }
    (n, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sparse_round_trip_general_and_symmetric() {
        let m = SparseMatrix::from_triplets(
            3,
            3,
            &[0, 1, 1, 2, 0],
            &[0, 0, 1, 2, 1],
            &[2.0, -1.0 / 3.0, 1e-300, 4.5e20, -1.0 / 3.0],
        )
        .unwrap();
        for sym in [false, true] {
            let mut out = Vec::new();
            write_sparse(&m, sym, &mut out).unwrap();
            let back = read(&out).unwrap();
            assert_eq!(back, MtxMatrix::Sparse(m.clone()), "symmetric={sym}");
        }
    }

    #[test]
    fn dense_round_trip() {
        let d = vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut out = Vec::new();
        write_dense(2, 3, &d, &mut out).unwrap();
        assert_eq!(
            read(&out).unwrap(),
            MtxMatrix::Dense {
                rows: 2,
                cols: 3,
                data: d
            }
        );
    }

    #[test]
    fn malformed_input_names_the_line() {
        let cases: [(&str, usize); 6] = [
            (
                "%%MatrixMarket matrix coordinate real general\n2 2 1\n3 1 1.0\n",
                3,
            ),
            (
                "%%MatrixMarket matrix coordinate real general\n% c\n2 2 2\n1 1 1.0\n1 2 x\n",
                5,
            ),
            (
                "%%MatrixMarket matrix coordinate complex general\n1 1 1\n1 1 1 0\n",
                1,
            ),
            ("%%MatrixMarket matrix coordinate real general\n2 2\n", 2),
            (
                "%%MatrixMarket matrix coordinate real general\n2 2 99999999\n1 1 1\n",
                2,
            ),
            (
                "%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n1 2 1\n",
                3,
            ),
        ];
        for (text, line) in cases {
            match read(text.as_bytes()) {
                Err(FemError::Parse { line: l, .. }) => assert_eq!(l, line, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
    }

    #[test]
    fn symmetric_array_and_pattern() {
        let t = "%%MatrixMarket matrix array real symmetric\n2 2\n1\n2\n3\n";
        assert_eq!(
            read(t.as_bytes()).unwrap(),
            MtxMatrix::Dense {
                rows: 2,
                cols: 2,
                data: vec![1.0, 2.0, 2.0, 3.0]
            }
        );
        let p = "%%MatrixMarket matrix coordinate pattern general\n2 2 1\n2 1\n";
        let MtxMatrix::Sparse(m) = read(p.as_bytes()).unwrap() else {
            panic!()
        };
        assert_eq!(m.to_dense(), vec![0.0, 0.0, 1.0, 0.0]);
    }
}
