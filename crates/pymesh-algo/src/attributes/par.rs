//! Deterministic parallel loops: every row is computed on its own, so the output is
//! the same for any thread count; per-vertex sums gather over a fixed-order CSR
//! (never scatter with atomics, whose float sums depend on scheduling).

use rayon::prelude::*;

/// Rows per rayon task: large enough to amortise scheduling, small enough to balance.
pub(crate) const CHUNK: usize = 2048;

/// Fills `n` rows of `width` values in parallel. `f(row, out)` writes row `row`
/// into `out` and returns `true` when the value is undefined; the count is returned.
pub(crate) fn rows<F>(n: usize, width: usize, f: F) -> (Vec<f64>, usize)
where
    F: Fn(usize, &mut [f64]) -> bool + Sync + Send,
{
    rows_with(n, width, || (), |_, i, out| f(i, out))
}

/// [`rows`] with a scratch value made once per task (to avoid allocating per row).
///
/// Rows are collected straight into the output (no zero-filling first: on
/// million-element meshes, first-touch memory is the largest single cost).
pub(crate) fn rows_with<S, I, F>(n: usize, width: usize, init: I, f: F) -> (Vec<f64>, usize)
where
    I: Fn() -> S + Sync + Send,
    F: Fn(&mut S, usize, &mut [f64]) -> bool + Sync + Send,
{
    match width {
        1 => fixed::<1, S, I, F>(n, init, f),
        2 => fixed::<2, S, I, F>(n, init, f),
        3 => fixed::<3, S, I, F>(n, init, f),
        4 => fixed::<4, S, I, F>(n, init, f),
        6 => fixed::<6, S, I, F>(n, init, f),
        _ => {
            let width = width.max(1);
            let mut values = vec![0.0; n * width];
            let undefined = values
                .par_chunks_mut(width * CHUNK)
                .enumerate()
                .map(|(ci, chunk)| {
                    let mut scratch = init();
                    let mut bad = 0;
                    for (r, out) in chunk.chunks_exact_mut(width).enumerate() {
                        if f(&mut scratch, ci * CHUNK + r, out) {
                            bad += 1;
                        }
                    }
                    bad
                })
                .sum();
            (values, undefined)
        }
    }
}

fn fixed<const W: usize, S, I, F>(n: usize, init: I, f: F) -> (Vec<f64>, usize)
where
    I: Fn() -> S + Sync + Send,
    F: Fn(&mut S, usize, &mut [f64]) -> bool + Sync + Send,
{
    let mut values: Vec<[f64; W]> = Vec::new();
    let mut bad: Vec<bool> = Vec::new();
    (0..n)
        .into_par_iter()
        .with_min_len(CHUNK)
        .map_init(init, |scratch, i| {
            let mut row = [0.0; W];
            let b = f(scratch, i, &mut row);
            (row, b)
        })
        .unzip_into_vecs(&mut values, &mut bad);
    (values.into_flattened(), bad.iter().filter(|b| **b).count())
}

/// One entry of a [`Csr`]: a corner at the vertex, `element·k + local` in the flat
/// element array, and the element's vertices after and before it (the corner's two
/// spokes, for faces), packed so that a scan reads one contiguous run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct Slot {
    pub corner: u32,
    pub next: u32,
    pub prev: u32,
}

/// `(j + 1) % k` for `j < k`, without a division (k is not a constant here).
#[inline(always)]
pub(crate) fn succ(j: usize, k: usize) -> usize {
    if j + 1 == k { 0 } else { j + 1 }
}

/// `(j + k − 1) % k` for `j < k`, without a division.
#[inline(always)]
pub(crate) fn pred(j: usize, k: usize) -> usize {
    if j == 0 { k - 1 } else { j - 1 }
}

impl Slot {
    /// `(element, local corner)` of this slot for elements of `k` vertices. The
    /// arities are matched so each division is by a constant (a multiply and a
    /// shift): a division by a runtime `k` costs more than the rest of a gather.
    #[inline(always)]
    pub fn split(&self, k: usize) -> (usize, usize) {
        let c = self.corner as usize;
        match k {
            3 => (c / 3, c % 3),
            4 => (c / 4, c % 4),
            8 => (c / 8, c % 8),
            _ => (c / k, c % k),
        }
    }

    /// The element of this slot (see [`Slot::split`]).
    #[inline(always)]
    pub fn element(&self, k: usize) -> usize {
        self.split(k).0
    }
}

/// Vertex → element corners, compressed: the slots of vertex `v` are
/// `slots[offsets[v]..offsets[v + 1]]`, in increasing corner order.
#[derive(Debug, Clone, Default)]
pub(crate) struct Csr {
    pub offsets: Vec<usize>,
    pub slots: Vec<Slot>,
}

impl Csr {
    /// Counting sort of the flat element array (`k` per element) by vertex:
    /// O(len), serial, in order. The caller guarantees `elements.len() <= u32::MAX`
    /// and indices below `nv`.
    pub fn new(elements: &[u32], nv: usize, k: usize) -> Self {
        let k = k.max(1);
        let mut offsets = vec![0usize; nv + 1];
        for &i in elements {
            offsets[i as usize + 1] += 1;
        }
        for i in 0..nv {
            offsets[i + 1] += offsets[i];
        }
        let mut fill = offsets[..nv].to_vec();
        let mut slots = vec![Slot::default(); elements.len()];
        for (e, el) in elements.chunks_exact(k).enumerate() {
            for (j, &i) in el.iter().enumerate() {
                let at = &mut fill[i as usize];
                slots[*at] = Slot {
                    corner: (e * k + j) as u32,
                    next: el[succ(j, k)],
                    prev: el[pred(j, k)],
                };
                *at += 1;
            }
        }
        Csr { offsets, slots }
    }

    /// Slots of vertex `v`.
    #[inline]
    pub fn of(&self, v: usize) -> &[Slot] {
        &self.slots[self.offsets[v]..self.offsets[v + 1]]
    }
}

#[cfg(test)]
mod csr_tests {
    use super::*;

    #[test]
    fn csr_is_the_counting_sort_for_any_split() {
        // Enough elements for the parallel split; random indices over few vertices.
        let mut state = 5u64;
        let (nv, k) = (1000usize, 3usize);
        let elements: Vec<u32> = (0..k * 100_000)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((state >> 33) % nv as u64) as u32
            })
            .collect();
        // The definition: for each vertex, its corners in increasing order.
        let mut want: Vec<Vec<Slot>> = vec![Vec::new(); nv];
        for (e, el) in elements.chunks_exact(k).enumerate() {
            for (j, &i) in el.iter().enumerate() {
                want[i as usize].push(Slot {
                    corner: (e * k + j) as u32,
                    next: el[succ(j, k)],
                    prev: el[pred(j, k)],
                });
            }
        }
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let csr = pool.install(|| Csr::new(&elements, nv, k));
            for (v, w) in want.iter().enumerate() {
                assert_eq!(csr.of(v), w.as_slice(), "vertex {v}, {threads} threads");
            }
        }
    }
}
