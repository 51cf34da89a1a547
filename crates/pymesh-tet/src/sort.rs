//! Insertion order: a biased randomized insertion order (BRIO, Amenta, Choi & Rote 2003,
//! "Incremental constructions con BRIO"), each round sorted along a 3D Hilbert curve, so
//! that every point lands next to the previous one (the walk that locates it is short)
//! while the rounds keep the expected cavity size of a random order.
//!
//! The Hilbert index is Skilling's transpose form ("Programming the Hilbert curve", AIP
//! Conf. Proc. 707, 2004): the axes are converted to the curve's transposed index with a
//! few bit operations per level, then interleaved. Deterministic: a fixed-seed generator
//! assigns the rounds.

/// Bits per axis of the grid the points are snapped to (3 × 21 = 63 bits of key).
const BITS: u32 = 21;

/// The Hilbert index of grid cell `x` (each coordinate < 2^BITS).
fn hilbert_key(mut x: [u32; 3]) -> u64 {
    let m = 1u32 << (BITS - 1);
    // Inverse undo of the excess work (Skilling's AxestoTranspose).
    let mut q = m;
    while q > 1 {
        let p = q - 1;
        for i in 0..3 {
            if x[i] & q != 0 {
                x[0] ^= p;
            } else {
                let t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
        q >>= 1;
    }
    // Gray encode.
    x[1] ^= x[0];
    x[2] ^= x[1];
    let mut t = 0;
    let mut q = m;
    while q > 1 {
        if x[2] & q != 0 {
            t ^= q - 1;
        }
        q >>= 1;
    }
    for v in &mut x {
        *v ^= t;
    }
    // Interleave: the most significant bit of x[0] first.
    let mut key = 0u64;
    for b in (0..BITS).rev() {
        for v in &x {
            key = (key << 1) | u64::from((v >> b) & 1);
        }
    }
    key
}

/// Hilbert keys of `points[ids]` on a grid over their bounding box.
fn keys(points: &[[f64; 3]], ids: &[u32]) -> Vec<u64> {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &i in ids {
        let p = points[i as usize];
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // One scale for all axes keeps the curve's cells cubes.
    let ext = (0..3).map(|k| hi[k] - lo[k]).fold(0.0f64, f64::max);
    let cells = f64::from(1u32 << BITS);
    let s = if ext > 0.0 { (cells - 1.0) / ext } else { 0.0 };
    ids.iter()
        .map(|&i| {
            let p = points[i as usize];
            let g = |k: usize| (((p[k] - lo[k]) * s) as u32).min((1 << BITS) - 1);
            hilbert_key([g(0), g(1), g(2)])
        })
        .collect()
}

/// `ids` in Hilbert-curve order (ties by index, so the order is total).
pub fn hilbert_order(points: &[[f64; 3]], ids: &[u32]) -> Vec<u32> {
    let k = keys(points, ids);
    let mut order: Vec<(u64, u32)> = k.into_iter().zip(ids.iter().copied()).collect();
    order.sort_unstable();
    order.into_iter().map(|(_, i)| i).collect()
}

/// The BRIO of `ids`: each point is put in round `r` (counted from the last, largest
/// round) with probability 2^-(r+1); the rounds run from the smallest to the largest,
/// each in Hilbert order of its own points.
pub fn brio_order(points: &[[f64; 3]], ids: &[u32]) -> Vec<u32> {
    let n = ids.len();
    if n < 64 {
        return hilbert_order(points, ids);
    }
    let rounds = (usize::BITS - n.leading_zeros()).saturating_sub(6).max(1);
    let mut by_round: Vec<Vec<u32>> = vec![Vec::new(); rounds as usize];
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    for &i in ids {
        // xorshift64*: the round is the number of trailing ones, capped.
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        let r = (s.wrapping_mul(0x2545_f491_4f6c_dd1d))
            .trailing_ones()
            .min(rounds - 1);
        by_round[(rounds - 1 - r) as usize].push(i);
    }
    let mut out = Vec::with_capacity(n);
    for r in &by_round {
        if !r.is_empty() {
            out.extend(hilbert_order(points, r));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilbert_keys_walk_neighbouring_cells() {
        // On a 2^BITS grid, consecutive keys of the first 8^3 cells differ by one cell step.
        let n = 8u32;
        let mut cells: Vec<(u64, [u32; 3])> = Vec::new();
        for x in 0..n {
            for y in 0..n {
                for z in 0..n {
                    // The first n^3 keys fill the corner block of side n (the curve is
                    // self-similar), scaled to the top level.
                    let s = 1u32 << (BITS - 3);
                    cells.push((hilbert_key([x * s, y * s, z * s]), [x, y, z]));
                }
            }
        }
        cells.sort_unstable();
        for w in cells.windows(2) {
            let d: u32 = (0..3).map(|k| w[0].1[k].abs_diff(w[1].1[k])).sum();
            assert_eq!(d, 1, "{:?} -> {:?}", w[0].1, w[1].1);
        }
    }

    #[test]
    fn brio_is_a_permutation() {
        let pts: Vec<[f64; 3]> = (0..1000)
            .map(|i| {
                let t = f64::from(i);
                [(t * 0.37).sin(), (t * 0.11).cos(), (t * 0.07).sin()]
            })
            .collect();
        let ids: Vec<u32> = (0..1000).collect();
        let mut o = brio_order(&pts, &ids);
        o.sort_unstable();
        assert_eq!(o, ids);
    }
}
