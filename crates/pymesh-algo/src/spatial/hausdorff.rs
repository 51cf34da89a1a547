//! Distances between two surfaces, by their vertices: how far each vertex of one
//! mesh is from the other surface (closest points through an [`AabbTree`]).

use pymesh_core::Mesh;
use rayon::prelude::*;

use super::AabbTree;
use crate::AlgoError;

/// Largest distance from a vertex of `from` to the surface `to` (0 when `from` has
/// no vertex; ∞ when `to` has no face; a non-finite vertex counts for nothing).
/// The queries are batched in Morton order ([`AabbTree::farthest_squared_distance`]).
fn one_sided(from: &Mesh, to: &AabbTree) -> f64 {
    let d = from.dim;
    let points: Vec<[f64; 3]> = from
        .vertices
        .par_chunks_exact(d)
        .map(|p| [p[0], p[1], if d == 3 { p[2] } else { 0.0 }])
        .collect();
    if points.is_empty() {
        return 0.0;
    }
    if to.is_empty() {
        return f64::INFINITY;
    }
    to.farthest_squared_distance(&points).sqrt()
}

/// The symmetric vertex-sampled Hausdorff distance between the surfaces of `a`
/// and `b`: the larger of the two one-sided maxima of vertex-to-surface distance
/// (the exact Hausdorff distance can be larger only inside faces, by at most the
/// surfaces' sampling). Returns `(a → b, b → a)`.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for meshes the tree cannot hold (quads, bad indices).
pub fn vertex_hausdorff(a: &Mesh, b: &Mesh) -> Result<(f64, f64), AlgoError> {
    let (ta, tb) = rayon::join(|| AabbTree::from_mesh(a), || AabbTree::from_mesh(b));
    let (ta, tb) = (ta?, tb?);
    Ok(rayon::join(|| one_sided(a, &tb), || one_sided(b, &ta)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An n × n grid of the unit square at height `z`, with vertex `bump` raised by `h`.
    fn grid(n: usize, z: f64, bump: usize, h: f64) -> Mesh {
        let mut v = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let lift = if j * n + i == bump { h } else { 0.0 };
                v.extend([
                    i as f64 / (n - 1) as f64,
                    j as f64 / (n - 1) as f64,
                    z + lift,
                ]);
            }
        }
        let mut f = Vec::new();
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                let a = (j * n + i) as u32;
                let (b, c, d) = (a + 1, a + n as u32 + 1, a + n as u32);
                f.extend([a, b, c, a, c, d]);
            }
        }
        Mesh::from_faces(3, v, f, 3).unwrap()
    }

    /// One side by brute force: every vertex against every triangle.
    fn brute(from: &Mesh, to: &Mesh) -> f64 {
        let p = |m: &Mesh, i: u32| -> [f64; 3] {
            let v = m.vertex(i as usize);
            [v[0], v[1], v[2]]
        };
        (0..from.num_vertices() as u32)
            .map(|i| {
                let q = p(from, i);
                to.face_iter()
                    .map(|f| {
                        let c = super::super::closest_point_on_triangle(
                            q,
                            p(to, f[0]),
                            p(to, f[1]),
                            p(to, f[2]),
                        );
                        (0..3).map(|k| (c[k] - q[k]) * (c[k] - q[k])).sum::<f64>()
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
            .sqrt()
    }

    #[test]
    fn the_farthest_vertex_decides_each_side() {
        // 20 × 20 vertices: two query chunks. The bumped grid is 0.25 above the flat
        // one and its vertex 217 rises 0.5 higher: exactly 0.75 from the flat plane.
        let flat = grid(20, 0.0, usize::MAX, 0.0);
        let bumped = grid(20, 0.25, 217, 0.5);
        let (ab, ba) = vertex_hausdorff(&flat, &bumped).unwrap();
        assert_eq!(ba, 0.75);
        assert_eq!(ab, brute(&flat, &bumped));
        assert!(ab > 0.25 && ab < 0.26);
        // Same surface: zero both ways.
        assert_eq!(vertex_hausdorff(&flat, &flat).unwrap(), (0.0, 0.0));
    }

    #[test]
    fn empty_sides() {
        let flat = grid(3, 0.0, usize::MAX, 0.0);
        let none = Mesh::empty(3);
        assert_eq!(
            vertex_hausdorff(&none, &flat).unwrap(),
            (0.0, f64::INFINITY)
        );
    }
}
