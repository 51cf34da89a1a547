//! PyMesh's `WireNetwork`: vertices, edges and named vertex/edge attributes, with the
//! methods of its documentation (dim, bbox, bbox_center, centroid, wire_lengths,
//! total_wire_length, get_vertex_neighbors, trim, filter_vertices, filter_edges, scale,
//! offset, center_at_origin).

use std::collections::BTreeMap;

use pymesh_core::WireNetwork;

use crate::WireError;

/// A named per-vertex or per-edge field of a [`Network`].
#[derive(Debug, Clone, PartialEq)]
pub struct WireAttribute {
    /// One row per vertex (`true`) or per edge (`false`).
    pub vertex_wise: bool,
    /// Values per row.
    pub width: usize,
    /// rows × width values.
    pub values: Vec<f64>,
}

/// A wire network with attributes (PyMesh's `pymesh.wires.WireNetwork`).
///
/// Shapes: `vertices` #V × dim, `edges` #E × 2 (flat).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Network {
    /// 2 or 3.
    pub dim: usize,
    /// #V × dim coordinates.
    pub vertices: Vec<f64>,
    /// #E × 2 vertex indices.
    pub edges: Vec<u32>,
    /// Attributes by name (deterministic order).
    pub attributes: BTreeMap<String, WireAttribute>,
}

impl Network {
    /// `create_from_data`: checks the dimension, finiteness and the edge indices.
    ///
    /// # Errors
    /// [`WireError::Invalid`] for a dimension other than 2/3, ragged arrays, non-finite
    /// coordinates or out-of-range indices.
    pub fn new(dim: usize, vertices: Vec<f64>, edges: Vec<u32>) -> Result<Self, WireError> {
        let n = Network {
            dim,
            vertices,
            edges,
            attributes: BTreeMap::new(),
        };
        n.validate()?;
        Ok(n)
    }

    /// A network from the reader's [`WireNetwork`] (validated).
    ///
    /// # Errors
    /// As [`Network::new`].
    pub fn from_wire(w: WireNetwork) -> Result<Self, WireError> {
        Network::new(w.dim, w.vertices, w.edges)
    }

    /// The plain network (attributes dropped), for the writers.
    pub fn to_wire(&self) -> WireNetwork {
        WireNetwork {
            dim: self.dim,
            vertices: self.vertices.clone(),
            edges: self.edges.clone(),
        }
    }

    /// Checks the invariants [`Network::new`] promises.
    ///
    /// # Errors
    /// [`WireError::Invalid`] with the reason.
    pub fn validate(&self) -> Result<(), WireError> {
        if self.dim != 2 && self.dim != 3 {
            return Err(WireError::Invalid(format!(
                "a wire network is 2D or 3D, not {}D",
                self.dim
            )));
        }
        if !self.vertices.len().is_multiple_of(self.dim) || !self.edges.len().is_multiple_of(2) {
            return Err(WireError::Invalid("ragged vertex or edge array".into()));
        }
        if let Some(i) = self.vertices.iter().position(|x| !x.is_finite()) {
            return Err(WireError::Invalid(format!(
                "vertex {} has a non-finite coordinate",
                i / self.dim
            )));
        }
        let nv = self.num_vertices();
        if let Some(i) = self.edges.iter().position(|&v| v as usize >= nv) {
            return Err(WireError::Invalid(format!(
                "edge {} uses vertex {} of {nv}",
                i / 2,
                self.edges[i]
            )));
        }
        Ok(())
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.vertices.len().checked_div(self.dim).unwrap_or(0)
    }

    /// Number of edges.
    pub fn num_edges(&self) -> usize {
        self.edges.len() / 2
    }

    /// Vertex `i` as a 3D point (z = 0 in 2D).
    pub fn point(&self, i: usize) -> [f64; 3] {
        let d = self.dim;
        let v = &self.vertices[d * i..d * i + d];
        [v[0], v[1], if d == 3 { v[2] } else { 0.0 }]
    }

    /// Edge `e` as its two vertex indices.
    pub fn edge(&self, e: usize) -> [usize; 2] {
        [self.edges[2 * e] as usize, self.edges[2 * e + 1] as usize]
    }

    /// `bbox`: (min, max) corners, each `dim` values; `None` without vertices.
    pub fn bbox(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        let d = self.dim;
        let mut it = self.vertices.chunks_exact(d);
        let first = it.next()?;
        let (mut lo, mut hi) = (first.to_vec(), first.to_vec());
        for v in it {
            for k in 0..d {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        Some((lo, hi))
    }

    /// `bbox_center`: the middle of the bounding box (zeros without vertices).
    pub fn bbox_center(&self) -> Vec<f64> {
        match self.bbox() {
            Some((lo, hi)) => lo.iter().zip(&hi).map(|(a, b)| 0.5 * (a + b)).collect(),
            None => vec![0.0; self.dim],
        }
    }

    /// `centroid`: the mean of the vertices (zeros without vertices).
    pub fn centroid(&self) -> Vec<f64> {
        let d = self.dim;
        let n = self.num_vertices();
        let mut c = vec![0.0; d];
        for v in self.vertices.chunks_exact(d) {
            for k in 0..d {
                c[k] += v[k];
            }
        }
        if n > 0 {
            c.iter_mut().for_each(|x| *x /= n as f64);
        }
        c
    }

    /// `wire_lengths`: #E edge lengths.
    pub fn wire_lengths(&self) -> Vec<f64> {
        (0..self.num_edges())
            .map(|e| {
                let [a, b] = self.edge(e);
                dist(self.point(a), self.point(b))
            })
            .collect()
    }

    /// `total_wire_length`: the sum of [`Network::wire_lengths`].
    pub fn total_wire_length(&self) -> f64 {
        pymesh_core::geometry::accurate_sum(&self.wire_lengths())
    }

    /// Per-vertex neighbour lists (CSR): `(offsets #V+1, neighbours)`, each list in edge
    /// order; an edge used twice lists its neighbour twice.
    pub fn adjacency(&self) -> (Vec<usize>, Vec<u32>) {
        let nv = self.num_vertices();
        let mut off = vec![0usize; nv + 1];
        for &v in &self.edges {
            off[v as usize + 1] += 1;
        }
        for i in 0..nv {
            off[i + 1] += off[i];
        }
        let mut fill = off.clone();
        let mut nb = vec![0u32; self.edges.len()];
        for e in self.edges.chunks_exact(2) {
            nb[fill[e[0] as usize]] = e[1];
            fill[e[0] as usize] += 1;
            nb[fill[e[1] as usize]] = e[0];
            fill[e[1] as usize] += 1;
        }
        (off, nb)
    }

    /// `get_vertex_neighbors(i)`: the vertices joined to `i` by an edge, in edge order.
    pub fn get_vertex_neighbors(&self, i: usize) -> Vec<u32> {
        let mut out = Vec::new();
        for e in self.edges.chunks_exact(2) {
            if e[0] as usize == i {
                out.push(e[1]);
            } else if e[1] as usize == i {
                out.push(e[0]);
            }
        }
        out
    }

    /// Per-vertex valence (`vertex_valance`): the number of edge ends at each vertex.
    pub fn valences(&self) -> Vec<u32> {
        let mut d = vec![0u32; self.num_vertices()];
        for &v in &self.edges {
            d[v as usize] += 1;
        }
        d
    }

    /// `scale(factors)`: `factors` has 1 value (uniform) or `dim` values.
    ///
    /// # Errors
    /// [`WireError::Invalid`] for another count or a non-finite factor.
    pub fn scale(&mut self, factors: &[f64]) -> Result<(), WireError> {
        let d = self.dim;
        let f: Vec<f64> = match factors.len() {
            1 => vec![factors[0]; d],
            k if k == d => factors.to_vec(),
            k => {
                return Err(WireError::Invalid(format!(
                    "{k} scale factors for a {d}D network (give 1 or {d})"
                )));
            }
        };
        if f.iter().any(|x| !x.is_finite()) {
            return Err(WireError::Invalid("scale factors must be finite".into()));
        }
        for v in self.vertices.chunks_exact_mut(d) {
            for k in 0..d {
                v[k] *= f[k];
            }
        }
        Ok(())
    }

    /// Translates every vertex by `t` (`dim` values).
    pub fn translate(&mut self, t: &[f64]) {
        let d = self.dim;
        for v in self.vertices.chunks_exact_mut(d) {
            for k in 0..d {
                v[k] += t[k];
            }
        }
    }

    /// `offset(offset_vectors)`: adds #V × dim per-vertex offsets.
    ///
    /// # Errors
    /// [`WireError::Invalid`] when the array is not #V × dim.
    pub fn offset(&mut self, offsets: &[f64]) -> Result<(), WireError> {
        if offsets.len() != self.vertices.len() {
            return Err(WireError::Invalid(format!(
                "{} offset values for {} vertices of dimension {}",
                offsets.len(),
                self.num_vertices(),
                self.dim
            )));
        }
        for (v, o) in self.vertices.iter_mut().zip(offsets) {
            *v += o;
        }
        Ok(())
    }

    /// `center_at_origin`: translates the bbox centre to the origin.
    pub fn center_at_origin(&mut self) {
        let c: Vec<f64> = self.bbox_center().iter().map(|x| -x).collect();
        self.translate(&c);
    }

    /// `filter_vertices(to_keep)`: keeps the marked vertices (renumbered in order) and the
    /// edges between two kept vertices; vertex and edge attributes follow.
    ///
    /// # Errors
    /// [`WireError::Invalid`] when `to_keep` is not one flag per vertex.
    pub fn filter_vertices(&mut self, to_keep: &[bool]) -> Result<(), WireError> {
        let nv = self.num_vertices();
        if to_keep.len() != nv {
            return Err(WireError::Invalid(format!(
                "{} flags for {nv} vertices",
                to_keep.len()
            )));
        }
        let mut map = vec![u32::MAX; nv];
        for (next, (i, _)) in to_keep.iter().enumerate().filter(|(_, k)| **k).enumerate() {
            map[i] = next as u32;
        }
        let d = self.dim;
        let vertices: Vec<f64> = (0..nv)
            .filter(|&i| to_keep[i])
            .flat_map(|i| self.vertices[d * i..d * i + d].iter().copied())
            .collect();
        let kept_edges: Vec<bool> = self
            .edges
            .chunks_exact(2)
            .map(|e| to_keep[e[0] as usize] && to_keep[e[1] as usize])
            .collect();
        self.keep_edges(&kept_edges);
        for e in self.edges.iter_mut() {
            *e = map[*e as usize];
        }
        self.vertices = vertices;
        for a in self.attributes.values_mut().filter(|a| a.vertex_wise) {
            a.values = keep_rows(&a.values, a.width, to_keep);
        }
        Ok(())
    }

    /// `filter_edges(to_keep)`: keeps the marked edges; vertices are left unchanged.
    ///
    /// # Errors
    /// [`WireError::Invalid`] when `to_keep` is not one flag per edge.
    pub fn filter_edges(&mut self, to_keep: &[bool]) -> Result<(), WireError> {
        if to_keep.len() != self.num_edges() {
            return Err(WireError::Invalid(format!(
                "{} flags for {} edges",
                to_keep.len(),
                self.num_edges()
            )));
        }
        self.keep_edges(to_keep);
        Ok(())
    }

    fn keep_edges(&mut self, to_keep: &[bool]) {
        self.edges = keep_rows(&self.edges, 2, to_keep);
        for a in self.attributes.values_mut().filter(|a| !a.vertex_wise) {
            a.values = keep_rows(&a.values, a.width, to_keep);
        }
    }

    /// `trim`: repeatedly removes the edges with an end of valence ≤ 1 (dangling
    /// edges), then the vertices left without edges. Returns (vertices, edges) removed.
    ///
    /// # Errors
    /// [`WireError::Empty`] when nothing remains (a tree trims to nothing), as PyMesh.
    pub fn trim(&mut self) -> Result<(usize, usize), WireError> {
        let (nv0, ne0) = (self.num_vertices(), self.num_edges());
        let mut alive = vec![true; ne0];
        let mut deg = self.valences();
        let (off, _) = self.adjacency();
        // Incident edges per vertex, for the peeling queue.
        let mut inc = vec![0u32; 2 * ne0];
        let mut fill = off.clone();
        for (e, ends) in self.edges.chunks_exact(2).enumerate() {
            for &v in ends {
                inc[fill[v as usize]] = e as u32;
                fill[v as usize] += 1;
            }
        }
        let mut queue: Vec<u32> = (0..nv0 as u32).filter(|&v| deg[v as usize] == 1).collect();
        while let Some(v) = queue.pop() {
            for &e in &inc[off[v as usize]..off[v as usize + 1]] {
                if !alive[e as usize] {
                    continue;
                }
                alive[e as usize] = false;
                for &w in &self.edges[2 * e as usize..2 * e as usize + 2] {
                    deg[w as usize] -= 1;
                    if deg[w as usize] == 1 {
                        queue.push(w);
                    }
                }
            }
        }
        if !alive.iter().any(|&a| a) {
            return Err(WireError::Empty(
                "trim removed every edge: the network has no cycle".into(),
            ));
        }
        self.keep_edges(&alive);
        let used = self.used_vertices();
        self.filter_vertices(&used)?;
        Ok((nv0 - self.num_vertices(), ne0 - self.num_edges()))
    }

    /// Which vertices an edge uses.
    pub fn used_vertices(&self) -> Vec<bool> {
        let mut used = vec![false; self.num_vertices()];
        for &v in &self.edges {
            used[v as usize] = true;
        }
        used
    }

    /// Sets (or replaces) an attribute.
    ///
    /// # Errors
    /// [`WireError::Invalid`] when the value count is not rows × width.
    pub fn set_attribute(
        &mut self,
        name: &str,
        vertex_wise: bool,
        width: usize,
        values: Vec<f64>,
    ) -> Result<(), WireError> {
        let rows = if vertex_wise {
            self.num_vertices()
        } else {
            self.num_edges()
        };
        if width == 0 || values.len() != rows * width {
            return Err(WireError::Invalid(format!(
                "attribute {name}: {} values for {rows} rows of width {width}",
                values.len()
            )));
        }
        self.attributes.insert(
            name.to_string(),
            WireAttribute {
                vertex_wise,
                width,
                values,
            },
        );
        Ok(())
    }

    /// An attribute by name.
    pub fn attribute(&self, name: &str) -> Option<&WireAttribute> {
        self.attributes.get(name)
    }

    /// Connected components over the edges (isolated vertices are their own).
    pub fn num_components(&self) -> usize {
        let mut uf = pymesh_core::topology::UnionFind::new(self.num_vertices());
        for e in self.edges.chunks_exact(2) {
            uf.union(e[0], e[1]);
        }
        uf.labels().1
    }

    /// `vertex_min_angle`: the smallest angle (radians) between two edges at each
    /// vertex; π where the valence is below 2 (PyMesh's attribute).
    pub fn vertex_min_angles(&self) -> Vec<f64> {
        let (off, nb) = self.adjacency();
        (0..self.num_vertices())
            .map(|v| {
                let p = self.point(v);
                let dirs: Vec<[f64; 3]> = nb[off[v]..off[v + 1]]
                    .iter()
                    .map(|&w| unit(sub(self.point(w as usize), p)))
                    .collect();
                let mut best = std::f64::consts::PI;
                for i in 0..dirs.len() {
                    for j in i + 1..dirs.len() {
                        best = best.min(angle(dirs[i], dirs[j]));
                    }
                }
                best
            })
            .collect()
    }
}

fn keep_rows<T: Copy>(v: &[T], width: usize, keep: &[bool]) -> Vec<T> {
    v.chunks_exact(width)
        .zip(keep)
        .filter(|(_, k)| **k)
        .flat_map(|(r, _)| r.iter().copied())
        .collect()
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

pub(crate) fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

pub(crate) fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        a
    }
}

/// The angle between two unit vectors, accurate near 0 and π (atan2 of |a×b| and a·b).
pub(crate) fn angle(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(cross(a, b)).atan2(dot(a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Network {
        Network::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0.],
            vec![0, 1, 1, 3, 2, 3, 2, 0],
        )
        .unwrap()
    }

    #[test]
    fn docs_example_square() {
        let n = square();
        assert_eq!(n.bbox(), Some((vec![0., 0., 0.], vec![1., 1., 0.])));
        assert_eq!(n.bbox_center(), vec![0.5, 0.5, 0.0]);
        assert_eq!(n.centroid(), vec![0.5, 0.5, 0.0]);
        assert_eq!(n.wire_lengths(), vec![1.0; 4]);
        assert_eq!(n.total_wire_length(), 4.0);
        assert_eq!(n.get_vertex_neighbors(0), vec![1, 2]);
        assert_eq!(n.valences(), vec![2; 4]);
    }

    #[test]
    fn trim_peels_trees_and_keeps_cycles() {
        let mut n = square();
        // A dangling path 3-4-5 hanging off the square.
        n.vertices.extend_from_slice(&[2., 2., 0., 3., 3., 0.]);
        n.edges.extend_from_slice(&[3, 4, 4, 5]);
        assert_eq!(n.trim().unwrap(), (2, 2));
        assert_eq!((n.num_vertices(), n.num_edges()), (4, 4));
        let mut path = Network::new(2, vec![0., 0., 1., 0., 2., 0.], vec![0, 1, 1, 2]).unwrap();
        assert!(matches!(path.trim(), Err(WireError::Empty(_))));
    }

    #[test]
    fn scale_offset_center_filter() {
        let mut n = square();
        n.scale(&[2.0, 3.0, 1.0]).unwrap();
        assert_eq!(n.bbox().unwrap().1, vec![2.0, 3.0, 0.0]);
        n.center_at_origin();
        assert_eq!(n.bbox_center(), vec![0.0, 0.0, 0.0]);
        assert!(n.scale(&[1.0, 2.0]).is_err());
        n.offset(&[1.0; 12]).unwrap();
        assert_eq!(n.bbox_center(), vec![1.0, 1.0, 1.0]);
        n.filter_vertices(&[true, true, false, true]).unwrap();
        assert_eq!((n.num_vertices(), n.num_edges()), (3, 2));
        assert_eq!(n.edges, vec![0, 1, 1, 2]);
        n.filter_edges(&[false, true]).unwrap();
        assert_eq!((n.num_vertices(), n.num_edges()), (3, 1));
    }

    #[test]
    fn min_angles() {
        let n = square();
        for a in n.vertex_min_angles() {
            assert!((a - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        }
    }

    #[test]
    fn rejects_bad_data() {
        assert!(Network::new(4, vec![0.; 4], vec![]).is_err());
        assert!(Network::new(2, vec![0., f64::NAN], vec![]).is_err());
        assert!(Network::new(2, vec![0., 0.], vec![0, 1]).is_err());
    }
}
