//! A compressed sparse row matrix with sorted, unique column indices per row, and its
//! deterministic assembly from triplets.
//!
//! Assembly sums duplicate entries in the order the triplets were given (a stable counting
//! sort by row, then a stable sort by column within each row), so the result does not
//! depend on the number of threads: the parallel part only sorts disjoint rows.

use rayon::prelude::*;

use crate::FemError;

/// A sparse `rows × cols` matrix in CSR form: row `i` holds the columns
/// `indices[indptr[i]..indptr[i + 1]]` (strictly increasing) with the values `data[..]`.
#[derive(Clone, Debug, PartialEq)]
pub struct SparseMatrix {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// Row starts, `rows + 1` offsets into `indices` and `data`.
    pub indptr: Vec<usize>,
    /// Column of each stored entry.
    pub indices: Vec<u32>,
    /// Value of each stored entry.
    pub data: Vec<f64>,
}

impl SparseMatrix {
    /// The `rows × cols` matrix without entries.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self {
            rows,
            cols,
            indptr: vec![0; rows + 1],
            indices: Vec::new(),
            data: Vec::new(),
        }
    }

    /// The `n × n` identity.
    pub fn identity(n: usize) -> Self {
        Self::diagonal(&vec![1.0; n])
    }

    /// The square matrix with `d` on its diagonal (zeros kept as stored entries).
    pub fn diagonal(d: &[f64]) -> Self {
        let n = d.len();
        Self {
            rows: n,
            cols: n,
            indptr: (0..=n).collect(),
            indices: (0..n as u32).collect(),
            data: d.to_vec(),
        }
    }

    /// Sums the triplets `(rows[k], cols[k], vals[k])` into a matrix; duplicates are added
    /// in the order given, so the result is the same on every run and thread count.
    ///
    /// # Errors
    /// [`FemError::InvalidMatrix`] when the arrays differ in length, an index is out of
    /// range, or a dimension exceeds `u32`.
    pub fn from_triplets(
        rows: usize,
        cols: usize,
        ri: &[u32],
        ci: &[u32],
        vals: &[f64],
    ) -> Result<Self, FemError> {
        if ri.len() != ci.len() || ri.len() != vals.len() {
            return Err(FemError::InvalidMatrix(format!(
                "{} rows, {} columns and {} values in the triplets",
                ri.len(),
                ci.len(),
                vals.len()
            )));
        }
        if rows > u32::MAX as usize || cols > u32::MAX as usize {
            return Err(FemError::InvalidMatrix(format!(
                "a {rows}×{cols} matrix is larger than 2^32 rows or columns"
            )));
        }
        let bad = ri
            .par_iter()
            .zip(ci.par_iter())
            .position_first(|(&r, &c)| r as usize >= rows || c as usize >= cols);
        if let Some(k) = bad {
            return Err(FemError::InvalidMatrix(format!(
                "entry ({}, {}) is outside the {rows}×{cols} matrix",
                ri[k], ci[k]
            )));
        }
        // Stable counting sort by row.
        let mut start = vec![0usize; rows + 1];
        for &r in ri {
            start[r as usize + 1] += 1;
        }
        for i in 0..rows {
            start[i + 1] += start[i];
        }
        let mut next = start.clone();
        let mut col = vec![0u32; ri.len()];
        let mut val = vec![0f64; ri.len()];
        for k in 0..ri.len() {
            let r = ri[k] as usize;
            let p = next[r];
            next[r] += 1;
            col[p] = ci[k];
            val[p] = vals[k];
        }
        drop(next);
        // Per row: stable sort by column, then sum runs in place; count what is kept.
        let mut kept = vec![0usize; rows];
        let mut col_rows = split_rows(&mut col, &start);
        let mut val_rows = split_rows(&mut val, &start);
        col_rows
            .par_iter_mut()
            .zip(val_rows.par_iter_mut())
            .zip(kept.par_iter_mut())
            .for_each(|((c, v), kept)| *kept = sort_and_sum(c, v));
        drop(col_rows);
        drop(val_rows);
        // Compact.
        let mut indptr = Vec::with_capacity(rows + 1);
        indptr.push(0);
        let total: usize = kept.iter().sum();
        let mut indices = Vec::with_capacity(total);
        let mut data = Vec::with_capacity(total);
        for i in 0..rows {
            let s = start[i];
            indices.extend_from_slice(&col[s..s + kept[i]]);
            data.extend_from_slice(&val[s..s + kept[i]]);
            indptr.push(indices.len());
        }
        Ok(Self {
            rows,
            cols,
            indptr,
            indices,
            data,
        })
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.data.len()
    }

    /// Iterates over the stored entries of row `i` as `(column, value)`.
    pub fn row(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let r = self.indptr[i]..self.indptr[i + 1];
        self.indices[r.clone()]
            .iter()
            .zip(&self.data[r])
            .map(|(&c, &v)| (c as usize, v))
    }

    /// The stored value at `(i, j)`, 0 when absent.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let r = self.indptr[i]..self.indptr[i + 1];
        match self.indices[r.clone()].binary_search(&(j as u32)) {
            Ok(k) => self.data[r.start + k],
            Err(_) => 0.0,
        }
    }

    /// `y = A x` (`x` has `cols` values, `y` gets `rows`); rows in parallel, each row
    /// summed in column order, so the result is deterministic.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.rows];
        self.mul_vec_into(x, &mut y);
        y
    }

    /// `y = A x` into `y`.
    pub fn mul_vec_into(&self, x: &[f64], y: &mut [f64]) {
        y.par_iter_mut()
            .with_min_len(4096)
            .enumerate()
            .for_each(|(i, yi)| {
                let mut s = 0.0;
                for k in self.indptr[i]..self.indptr[i + 1] {
                    s += self.data[k] * x[self.indices[k] as usize];
                }
                *yi = s;
            });
    }

    /// The transpose (CSR of Aᵀ, i.e. A in CSC).
    pub fn transpose(&self) -> Self {
        let mut start = vec![0usize; self.cols + 1];
        for &c in &self.indices {
            start[c as usize + 1] += 1;
        }
        for j in 0..self.cols {
            start[j + 1] += start[j];
        }
        let mut next = start.clone();
        let mut indices = vec![0u32; self.nnz()];
        let mut data = vec![0.0; self.nnz()];
        for i in 0..self.rows {
            for k in self.indptr[i]..self.indptr[i + 1] {
                let c = self.indices[k] as usize;
                indices[next[c]] = i as u32;
                data[next[c]] = self.data[k];
                next[c] += 1;
            }
        }
        Self {
            rows: self.cols,
            cols: self.rows,
            indptr: start,
            indices,
            data,
        }
    }

    /// `a·A + b·B` (same shape), entries summed per row in column order.
    ///
    /// # Errors
    /// [`FemError::InvalidMatrix`] when the shapes differ.
    pub fn add_scaled(&self, a: f64, other: &Self, b: f64) -> Result<Self, FemError> {
        if self.rows != other.rows || self.cols != other.cols {
            return Err(FemError::InvalidMatrix(format!(
                "cannot add a {}×{} and a {}×{} matrix",
                self.rows, self.cols, other.rows, other.cols
            )));
        }
        let mut indptr = Vec::with_capacity(self.rows + 1);
        indptr.push(0);
        let mut indices = Vec::with_capacity(self.nnz().max(other.nnz()));
        let mut data = Vec::with_capacity(self.nnz().max(other.nnz()));
        for i in 0..self.rows {
            let (mut p, pe) = (self.indptr[i], self.indptr[i + 1]);
            let (mut q, qe) = (other.indptr[i], other.indptr[i + 1]);
            while p < pe || q < qe {
                let cp = if p < pe { self.indices[p] } else { u32::MAX };
                let cq = if q < qe { other.indices[q] } else { u32::MAX };
                if cp == cq {
                    indices.push(cp);
                    data.push(a * self.data[p] + b * other.data[q]);
                    p += 1;
                    q += 1;
                } else if cp < cq {
                    indices.push(cp);
                    data.push(a * self.data[p]);
                    p += 1;
                } else {
                    indices.push(cq);
                    data.push(b * other.data[q]);
                    q += 1;
                }
            }
            indptr.push(indices.len());
        }
        Ok(Self {
            rows: self.rows,
            cols: self.cols,
            indptr,
            indices,
            data,
        })
    }

    /// Whether the matrix equals its transpose exactly (bit for bit, absent = 0).
    pub fn is_symmetric(&self) -> bool {
        if self.rows != self.cols {
            return false;
        }
        (0..self.rows).into_par_iter().all(|i| {
            self.row(i).all(|(j, v)| {
                j == i
                    || v.to_bits() == self.get(j, i).to_bits()
                    || v == 0.0 && self.get(j, i) == 0.0
            })
        })
    }

    /// The diagonal (`min(rows, cols)` values; absent entries are 0).
    pub fn diagonal_values(&self) -> Vec<f64> {
        (0..self.rows.min(self.cols))
            .map(|i| self.get(i, i))
            .collect()
    }

    /// The dense row-major values (`rows × cols`).
    pub fn to_dense(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.rows * self.cols];
        for i in 0..self.rows {
            for (j, v) in self.row(i) {
                d[i * self.cols + j] = v;
            }
        }
        d
    }

    /// The rows and columns `keep` (sorted, unique) of a square matrix, renumbered.
    pub fn principal_submatrix(&self, keep: &[usize]) -> Self {
        let mut map = vec![u32::MAX; self.cols];
        for (k, &i) in keep.iter().enumerate() {
            map[i] = k as u32;
        }
        let mut indptr = Vec::with_capacity(keep.len() + 1);
        indptr.push(0);
        let mut indices = Vec::new();
        let mut data = Vec::new();
        for &i in keep {
            for (j, v) in self.row(i) {
                if map[j] != u32::MAX {
                    indices.push(map[j]);
                    data.push(v);
                }
            }
            indptr.push(indices.len());
        }
        Self {
            rows: keep.len(),
            cols: keep.len(),
            indptr,
            indices,
            data,
        }
    }
}

/// Splits `v` into the disjoint row slices given by the offsets `start`.
fn split_rows<'a, T>(mut v: &'a mut [T], start: &[usize]) -> Vec<&'a mut [T]> {
    let mut out = Vec::with_capacity(start.len().saturating_sub(1));
    for w in start.windows(2) {
        let (head, tail) = v.split_at_mut(w[1] - w[0]);
        out.push(head);
        v = tail;
    }
    out
}

/// Sorts one row by column (stable: equal columns keep their input order), sums equal
/// columns left to right, packs the result at the front; returns its length.
fn sort_and_sum(c: &mut [u32], v: &mut [f64]) -> usize {
    let n = c.len();
    if n == 0 {
        return 0;
    }
    // Rows are short (a few dozen entries): insertion sort, stable and allocation-free.
    for i in 1..n {
        let (ck, vk) = (c[i], v[i]);
        let mut j = i;
        while j > 0 && c[j - 1] > ck {
            c[j] = c[j - 1];
            v[j] = v[j - 1];
            j -= 1;
        }
        c[j] = ck;
        v[j] = vk;
    }
    let mut w = 0;
    for i in 1..n {
        if c[i] == c[w] {
            v[w] += v[i];
        } else {
            w += 1;
            c[w] = c[i];
            v[w] = v[i];
        }
    }
    w + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triplets_sum_duplicates_and_sort_columns() {
        let m = SparseMatrix::from_triplets(
            2,
            3,
            &[1, 0, 1, 0, 1],
            &[2, 1, 0, 1, 2],
            &[1.0, 2.0, 3.0, 4.0, 5.0],
        )
        .unwrap();
        assert_eq!(m.indptr, vec![0, 1, 3]);
        assert_eq!(m.indices, vec![1, 0, 2]);
        assert_eq!(m.data, vec![6.0, 3.0, 6.0]);
        assert_eq!(m.transpose().to_dense(), vec![0.0, 3.0, 6.0, 0.0, 0.0, 6.0]);
        assert!(SparseMatrix::from_triplets(2, 2, &[2], &[0], &[1.0]).is_err());
    }

    #[test]
    fn add_and_multiply() {
        let a = SparseMatrix::identity(2);
        let b = SparseMatrix::from_triplets(2, 2, &[0, 1], &[1, 1], &[2.0, 3.0]).unwrap();
        let c = a.add_scaled(2.0, &b, 1.0).unwrap();
        assert_eq!(c.to_dense(), vec![2.0, 2.0, 0.0, 5.0]);
        assert_eq!(c.mul_vec(&[1.0, 1.0]), vec![4.0, 5.0]);
        assert!(!c.is_symmetric());
        assert!(a.is_symmetric());
    }
}
