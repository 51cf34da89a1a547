//! Insertion order: points sorted along a Hilbert curve, so that each point lands next
//! to the previous one and the walk that locates it takes a step or two (Amenta, Choi &
//! Rote 2003 use a BRIO of such orders; one curve is enough for the walk here).

use crate::pred::P2;

/// The index of cell `(x, y)` on the Hilbert curve of a `2^order` grid.
fn hilbert(order: u32, mut x: u32, mut y: u32) -> u64 {
    let mut d: u64 = 0;
    let mut s = 1u32 << (order - 1);
    while s > 0 {
        let rx = u32::from(x & s > 0);
        let ry = u32::from(y & s > 0);
        d += u64::from(s) * u64::from(s) * u64::from((3 * rx) ^ ry);
        // Rotate the quadrant.
        if ry == 0 {
            if rx == 1 {
                x = s.wrapping_mul(2).wrapping_sub(1).wrapping_sub(x) & (s * 2 - 1);
                y = s.wrapping_mul(2).wrapping_sub(1).wrapping_sub(y) & (s * 2 - 1);
            }
            std::mem::swap(&mut x, &mut y);
        }
        s >>= 1;
    }
    d
}

/// A biased randomized insertion order (Amenta, Choi & Rote 2003): a fixed-seed shuffle
/// cut into rounds of doubling size, each round in Hilbert order. The shuffle keeps
/// cavities small on adversarial inputs (points along a convex curve); the curve keeps
/// the walks short. Deterministic.
pub fn brio_order(pts: &[P2]) -> Vec<u32> {
    let n = pts.len();
    let mut perm: Vec<u32> = (0..n as u32).collect();
    let mut s = 0x2545_f491_4f6c_dd1du64;
    for i in (1..n).rev() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        perm.swap(i, (s % (i as u64 + 1)) as usize);
    }
    let keys = hilbert_keys(pts);
    let mut out = Vec::with_capacity(n);
    let mut bounds = vec![n];
    while *bounds.last().unwrap_or(&0) > 1000 {
        let b = bounds.last().copied().unwrap_or(0) / 2;
        bounds.push(b);
    }
    bounds.push(0);
    bounds.reverse();
    for w in bounds.windows(2) {
        let mut round: Vec<u64> = perm[w[0]..w[1]]
            .iter()
            .map(|&i| (keys[i as usize] << 32) | u64::from(i))
            .collect();
        round.sort_unstable();
        out.extend(round.into_iter().map(|k| k as u32));
    }
    out
}

fn hilbert_keys(pts: &[P2]) -> Vec<u64> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    const ORDER: u32 = 16;
    let cells = f64::from((1u32 << ORDER) - 1);
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let scale = if span > 0.0 { cells / span } else { 0.0 };
    pts.iter()
        .map(|p| {
            let qx = (((p[0] - lo[0]) * scale) as u32).min(cells as u32);
            let qy = (((p[1] - lo[1]) * scale) as u32).min(cells as u32);
            hilbert(ORDER, qx, qy)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_is_a_permutation_of_adjacent_cells() {
        let order = 3;
        let n = 1u32 << order;
        let mut cells = vec![(0u32, 0u32); (n * n) as usize];
        for x in 0..n {
            for y in 0..n {
                cells[hilbert(order, x, y) as usize] = (x, y);
            }
        }
        for w in cells.windows(2) {
            let d = w[0].0.abs_diff(w[1].0) + w[0].1.abs_diff(w[1].1);
            assert_eq!(d, 1, "{:?}", w);
        }
    }

    #[test]
    fn order_is_a_permutation() {
        let pts: Vec<P2> = (0..100)
            .map(|i| [(i * 37 % 101) as f64, (i * 53 % 97) as f64])
            .collect();
        let mut o = brio_order(&pts);
        o.sort_unstable();
        assert_eq!(o, (0..100).collect::<Vec<u32>>());
    }
}
