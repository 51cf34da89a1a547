//! Carrying a mesh's attributes through an operation that maps its elements: each
//! output element names its source (copied row) or its group of merged sources
//! (averaged rows). Used by every cleanup and remeshing operation, so that what
//! the user attached to the input is still there afterwards wherever the
//! operation defines where it goes.

use pymesh_core::{Attribute, Domain, Mesh};

/// An index map stored as a one-column attribute of `domain` (PyMesh keeps
/// `ori_*`, `*_sources` and `component_index` as float attributes).
pub fn index_attribute(domain: Domain, indices: &[u32]) -> Attribute {
    Attribute::new(domain, 1, indices.iter().map(|&i| f64::from(i)).collect())
}

/// Rows `sources[i]` of `attr`, in that order: #sources × width.
pub fn pick_rows(attr: &Attribute, sources: &[u32]) -> Vec<f64> {
    let w = attr.width;
    let mut out = Vec::with_capacity(sources.len() * w);
    for &s in sources {
        let s = s as usize;
        out.extend_from_slice(&attr.values[s * w..(s + 1) * w]);
    }
    out
}

/// Per output row `j`, the mean of the rows `i` of `attr` with `index_map[i] == j`
/// (`n` output rows; a row without sources is 0): n × width. Sums run in input
/// order, so the result is deterministic.
pub fn average_rows(attr: &Attribute, index_map: &[u32], n: usize) -> Vec<f64> {
    let w = attr.width;
    let mut out = vec![0.0; n * w];
    let mut count = vec![0u32; n];
    for (i, &j) in index_map.iter().enumerate() {
        let j = j as usize;
        count[j] += 1;
        for c in 0..w {
            out[j * w + c] += attr.values[i * w + c];
        }
    }
    for (j, &k) in count.iter().enumerate() {
        if k > 1 {
            for c in 0..w {
                out[j * w + c] /= f64::from(k);
            }
        }
    }
    out
}

/// Copies every `domain` attribute of `src` into `dst`, row `sources[i]` becoming
/// row `i`. Attributes whose row count does not match `src` are skipped.
pub fn carry(src: &Mesh, dst: &mut Mesh, domain: Domain, sources: &[u32]) {
    let n = src.count(domain);
    for (name, a) in &src.attributes {
        if a.domain == domain && a.rows() == n && sources.iter().all(|&s| (s as usize) < n) {
            dst.attributes.insert(
                name.clone(),
                Attribute::new(domain, a.width, pick_rows(a, sources)),
            );
        }
    }
}

/// Copies every `domain` attribute of `src` into `dst` averaged over the groups of
/// `index_map` (input row → output row, `n` output rows).
pub fn carry_averaged(src: &Mesh, dst: &mut Mesh, domain: Domain, index_map: &[u32], n: usize) {
    let rows = src.count(domain);
    for (name, a) in &src.attributes {
        if a.domain == domain && a.rows() == rows && index_map.len() == rows {
            dst.attributes.insert(
                name.clone(),
                Attribute::new(domain, a.width, average_rows(a, index_map, n)),
            );
        }
    }
}

/// [`carry`] for all three domains: vertex, face and voxel sources (`None` where
/// the operation keeps that domain's rows as they are, which copies them whole).
pub fn carry_all(
    src: &Mesh,
    dst: &mut Mesh,
    vertices: Option<&[u32]>,
    faces: Option<&[u32]>,
    voxels: Option<&[u32]>,
) {
    for (domain, sources) in [
        (Domain::Vertex, vertices),
        (Domain::Face, faces),
        (Domain::Voxel, voxels),
    ] {
        match sources {
            Some(s) => carry(src, dst, domain, s),
            None => {
                for (name, a) in &src.attributes {
                    if a.domain == domain && a.rows() == dst.count(domain) {
                        dst.attributes.insert(name.clone(), a.clone());
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_and_averages_rows() {
        let a = Attribute::new(Domain::Vertex, 2, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(
            pick_rows(&a, &[2, 0, 2]),
            vec![4.0, 5.0, 0.0, 1.0, 4.0, 5.0]
        );
        assert_eq!(average_rows(&a, &[1, 0, 1], 2), vec![2.0, 3.0, 2.0, 3.0]);
        assert_eq!(average_rows(&a, &[0, 0, 0], 2), vec![2.0, 3.0, 0.0, 0.0]);
    }
}
