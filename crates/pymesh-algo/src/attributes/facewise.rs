//! Face attributes that are a function of one face's own measures (its points,
//! edge lengths, area, normal, corner angles and cotangents): each is a [`Kernel`],
//! and any set of them is filled in one parallel pass over the faces, so that
//! asking for many (`--all`, `info --quality`) reads each face's measures once
//! instead of once per attribute. A single attribute takes the same pass with one
//! kernel; the values are the same either way, for any thread count.

use rayon::prelude::*;

use super::context::{CornerBasics, FaceBasics, Geo};
use super::linalg::V3;
use super::par::CHUNK;

/// What a kernel sees of face `f`. `p` holds the corner points only when some
/// kernel of the pass [`Kernel::points`]; `ang`/`cot` only when some needs corners.
pub(crate) struct Row<'a> {
    pub g: Geo<'a>,
    pub p: [V3; 4],
    /// k edge lengths, edge (i, i+1).
    pub l: &'a [f64],
    pub area: f64,
    pub normal: V3,
    /// k corner angles, or empty.
    pub ang: &'a [f64],
    /// k corner cotangents, or empty.
    pub cot: &'a [f64],
}

/// One face attribute as a per-face function.
pub(crate) struct Kernel {
    /// Values per face, from the mesh's dimension and face arity.
    pub width: fn(&Geo) -> usize,
    /// Reads the corner points.
    pub points: bool,
    /// Reads corner angles or cotangents.
    pub corners: bool,
    /// Writes face `row.f`'s values into `out` (`width` long); `true` when the
    /// value is undefined (counted by the caller).
    pub eval: fn(&Row, &mut [f64]) -> bool,
}

/// Fills every kernel's #F × width values in one pass; per kernel, the values and
/// the count of undefined rows. `corners` must be given when a kernel needs them.
pub(crate) fn fill(
    g: Geo,
    fb: &FaceBasics,
    corners: Option<&CornerBasics>,
    kernels: &[&Kernel],
) -> Vec<(Vec<f64>, usize)> {
    let (nf, k) = (g.nf, g.k);
    let points = kernels.iter().any(|q| q.points);
    let widths: Vec<usize> = kernels.iter().map(|q| (q.width)(&g)).collect();
    let mut values: Vec<Vec<f64>> = widths.iter().map(|&w| vec![0.0; nf * w]).collect();
    // chunks[c][q]: kernel q's output rows of face chunk c.
    let mut chunks: Vec<Vec<&mut [f64]>> = (0..nf.div_ceil(CHUNK)).map(|_| Vec::new()).collect();
    for (v, &w) in values.iter_mut().zip(&widths) {
        for (c, part) in v.chunks_mut(w * CHUNK).enumerate() {
            chunks[c].push(part);
        }
    }
    let bad = chunks
        .into_par_iter()
        .enumerate()
        .map(|(c, mut outs)| {
            let mut bad = vec![0usize; kernels.len()];
            let first = c * CHUNK;
            let last = (first + CHUNK).min(nf);
            for f in first..last {
                let (ang, cot): (&[f64], &[f64]) = match corners {
                    Some(cb) => (&cb.angle[k * f..k * (f + 1)], &cb.cot[k * f..k * (f + 1)]),
                    None => (&[], &[]),
                };
                let row = Row {
                    g,
                    p: if points {
                        g.face_points(f)
                    } else {
                        [[0.0; 3]; 4]
                    },
                    l: &fb.edge_len[k * f..k * (f + 1)],
                    area: fb.area[f],
                    normal: fb.normal[f],
                    ang,
                    cot,
                };
                let r = f - first;
                for (q, kernel) in kernels.iter().enumerate() {
                    let w = widths[q];
                    if (kernel.eval)(&row, &mut outs[q][r * w..(r + 1) * w]) {
                        bad[q] += 1;
                    }
                }
            }
            bad
        })
        .reduce(
            || vec![0usize; kernels.len()],
            |a, b| a.iter().zip(&b).map(|(x, y)| x + y).collect(),
        );
    values.into_iter().zip(bad).collect()
}
