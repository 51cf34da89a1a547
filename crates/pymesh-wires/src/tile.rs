//! PyMesh's `Tiler` (reference pymesh-anchor.md §4.4): copies of a unit pattern per
//! cell of a guide — a box split into reps (`tile_with_guide_bbox`), or the cells of a
//! guide mesh warped trilinearly (`tile_with_guide_mesh`: hexes; also tets, each split
//! into 4 hexes, and in 2D quads and triangles, each split into 3 quads) — then vertices
//! within a tolerance merged and repeated edges removed.
//!
//! Per-cell parameters: [`Parameters`] evaluated per cell with the guide's scalar cell
//! attributes as variables give the `thickness` attribute (per vertex or per edge) and
//! offsets (applied to the vertices in the cell's own coordinates, so warped cells move
//! their vertices consistently; `vertex_offset` records the displacement). Mixed
//! patterns: a cell attribute `pattern_id` picks each cell's pattern.
//!
//! Output attributes: the pattern's attributes copied per copy, `thickness`,
//! `vertex_offset`, `edge_cell` (the cell each edge came from).

use std::collections::{BTreeMap, HashMap};

use pymesh_core::{Domain, Mesh};

use crate::WireError;
use crate::network::Network;
use crate::parameters::{Parameters, ThicknessType};
use crate::symmetry::{Orbits, compute_symmetry_orbits};

/// Vertices closer than this fraction of the guide's bbox diagonal are merged.
pub const MERGE_TOL: f64 = 1e-6;

/// Largest number of cells × pattern edges a tiling may produce.
pub const MAX_EDGES: u64 = 50_000_000;

/// One cell of a guide: its corners (4 in 2D, 8 in 3D, PyMesh's / Gmsh's corner order),
/// pattern and variables.
#[derive(Debug, Clone)]
pub struct Cell {
    /// dim × 2^dim corner coordinates.
    pub corners: Vec<[f64; 3]>,
    /// Index of the pattern.
    pub pattern: usize,
    /// Variables for the parameters (the guide's cell attributes).
    pub vars: BTreeMap<String, f64>,
    /// Index of the cell in the guide (tets/triangles: the source element).
    pub source: u32,
}

/// Maps unit-box coordinates `t` ∈ [0,1]^dim into the cell (bi/trilinear).
fn warp(c: &[[f64; 3]], t: [f64; 3], dim: usize) -> [f64; 3] {
    let mut p = [0.0; 3];
    let w: Vec<f64> = if dim == 2 {
        let (x, y) = (t[0], t[1]);
        vec![(1. - x) * (1. - y), x * (1. - y), x * y, (1. - x) * y]
    } else {
        let (x, y, z) = (t[0], t[1], t[2]);
        vec![
            (1. - x) * (1. - y) * (1. - z),
            x * (1. - y) * (1. - z),
            x * y * (1. - z),
            (1. - x) * y * (1. - z),
            (1. - x) * (1. - y) * z,
            x * (1. - y) * z,
            x * y * z,
            (1. - x) * y * z,
        ]
    };
    for (k, wk) in w.iter().enumerate() {
        for a in 0..3 {
            p[a] += wk * c[k][a];
        }
    }
    p
}

/// The cells of an axis-aligned box split into `reps` (x fastest, then y, then z).
///
/// # Errors
/// [`WireError::Invalid`] for mismatched lengths, zero reps or an empty box.
pub fn bbox_cells(min: &[f64], max: &[f64], reps: &[usize]) -> Result<Vec<Cell>, WireError> {
    let d = min.len();
    if !(d == 2 || d == 3) || max.len() != d || reps.len() != d {
        return Err(WireError::Invalid(
            "--bbox takes MIN and MAX of 2 or 3 numbers each and --reps as many counts".into(),
        ));
    }
    if reps.contains(&0) {
        return Err(WireError::Invalid("repetitions must be at least 1".into()));
    }
    for a in 0..d {
        if !(min[a].is_finite() && max[a].is_finite() && max[a] > min[a]) {
            return Err(WireError::Invalid(format!(
                "the box is empty along axis {a}: {} .. {}",
                min[a], max[a]
            )));
        }
    }
    let total: u64 = reps.iter().map(|&r| r as u64).product();
    if total > MAX_EDGES {
        return Err(WireError::Invalid(format!("{total} cells are too many")));
    }
    let step: Vec<f64> = (0..d).map(|a| (max[a] - min[a]) / reps[a] as f64).collect();
    let nz = if d == 3 { reps[2] } else { 1 };
    let mut cells = Vec::with_capacity(total as usize);
    for k in 0..nz {
        for j in 0..reps[1] {
            for i in 0..reps[0] {
                let idx = [i, j, k];
                let lo: Vec<f64> = (0..d).map(|a| min[a] + step[a] * idx[a] as f64).collect();
                let hi: Vec<f64> = (0..d)
                    .map(|a| {
                        if idx[a] + 1 == reps[a] {
                            max[a]
                        } else {
                            min[a] + step[a] * (idx[a] + 1) as f64
                        }
                    })
                    .collect();
                let corner = |bits: [usize; 3]| -> [f64; 3] {
                    let mut p = [0.0; 3];
                    for a in 0..d {
                        p[a] = if bits[a] == 1 { hi[a] } else { lo[a] };
                    }
                    p
                };
                let corners = if d == 2 {
                    vec![
                        corner([0, 0, 0]),
                        corner([1, 0, 0]),
                        corner([1, 1, 0]),
                        corner([0, 1, 0]),
                    ]
                } else {
                    vec![
                        corner([0, 0, 0]),
                        corner([1, 0, 0]),
                        corner([1, 1, 0]),
                        corner([0, 1, 0]),
                        corner([0, 0, 1]),
                        corner([1, 0, 1]),
                        corner([1, 1, 1]),
                        corner([0, 1, 1]),
                    ]
                };
                cells.push(Cell {
                    corners,
                    pattern: 0,
                    vars: BTreeMap::new(),
                    source: cells.len() as u32,
                });
            }
        }
    }
    Ok(cells)
}

/// The cells of a guide mesh: 3D hexes (tets split into 4 hexes each), 2D quads
/// (triangles split into 3 quads each). Scalar cell attributes (voxel attributes in 3D,
/// face attributes in 2D) become variables; `pattern_id` picks the pattern.
///
/// # Errors
/// [`WireError::Invalid`] for a guide without cells of a supported kind.
pub fn guide_cells(guide: &Mesh) -> Result<Vec<Cell>, WireError> {
    let d = guide.dim;
    let (elems, per, domain) = if d == 3 {
        if guide.voxels.is_empty() {
            return Err(WireError::Invalid(
                "a 3D guide mesh needs hex or tet voxels (this one has only faces)".into(),
            ));
        }
        (&guide.voxels, guide.vertex_per_voxel, Domain::Voxel)
    } else {
        if guide.faces.is_empty() {
            return Err(WireError::Invalid(
                "a 2D guide mesh needs quad or triangle faces".into(),
            ));
        }
        (&guide.faces, guide.vertex_per_face, Domain::Face)
    };
    let p = |i: u32| -> [f64; 3] {
        let i = i as usize;
        let v = &guide.vertices[d * i..d * i + d];
        [v[0], v[1], if d == 3 { v[2] } else { 0.0 }]
    };
    let ne = elems.len() / per;
    let scalars: Vec<(&String, &Vec<f64>)> = guide
        .attributes
        .iter()
        .filter(|(_, a)| a.domain == domain && a.width == 1 && a.values.len() == ne)
        .map(|(k, a)| (k, &a.values))
        .collect();
    let mut cells = Vec::new();
    for (ei, el) in elems.chunks_exact(per).enumerate() {
        let mut vars = BTreeMap::new();
        for (k, v) in &scalars {
            // PyMesh's MSH reader names cell attributes plainly; both spellings work.
            let plain = k
                .strip_prefix(if d == 3 { "voxel_" } else { "face_" })
                .unwrap_or(k);
            vars.insert(plain.to_string(), v[ei]);
            vars.insert((*k).clone(), v[ei]);
        }
        let pattern = vars.get("pattern_id").copied().unwrap_or(0.0);
        if !(pattern.is_finite() && pattern >= 0.0) {
            return Err(WireError::Invalid(format!(
                "cell {ei}: pattern_id {pattern} is not an index"
            )));
        }
        let pattern = pattern as usize;
        let pts: Vec<[f64; 3]> = el.iter().map(|&i| p(i)).collect();
        let mut push = |corners: Vec<[f64; 3]>| {
            cells.push(Cell {
                corners,
                pattern,
                vars: vars.clone(),
                source: ei as u32,
            })
        };
        match (d, per) {
            (3, 8) | (2, 4) => push(pts),
            (3, 4) => {
                // A tet into 4 hexes (as tet_to_hex): corner i, edge midpoints, face
                // centroids and the centroid; (i, j, k, l) even permutations.
                let mid = |a: usize, b: usize| avg(&[pts[a], pts[b]]);
                let fc = |a: usize, b: usize, c: usize| avg(&[pts[a], pts[b], pts[c]]);
                let c = avg(&pts);
                for (i, j, k, l) in [(0, 1, 2, 3), (1, 0, 3, 2), (2, 0, 1, 3), (3, 0, 2, 1)] {
                    push(vec![
                        pts[i],
                        mid(i, j),
                        fc(i, j, k),
                        mid(i, k),
                        mid(i, l),
                        fc(i, j, l),
                        c,
                        fc(i, k, l),
                    ]);
                }
            }
            (2, 3) => {
                let c = avg(&pts);
                for i in 0..3 {
                    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                    push(vec![
                        pts[i],
                        avg(&[pts[i], pts[j]]),
                        c,
                        avg(&[pts[i], pts[k]]),
                    ]);
                }
            }
            _ => {
                return Err(WireError::Invalid(format!(
                    "a {d}D guide mesh of {per}-corner cells is not supported"
                )));
            }
        }
    }
    Ok(cells)
}

fn avg(p: &[[f64; 3]]) -> [f64; 3] {
    let mut c = [0.0; 3];
    for q in p {
        for a in 0..3 {
            c[a] += q[a];
        }
    }
    let n = p.len() as f64;
    [c[0] / n, c[1] / n, c[2] / n]
}

/// What [`tile`] did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TileInfo {
    /// Cells tiled.
    pub num_cells: usize,
    /// Vertices merged into another (shared cell boundaries).
    pub num_merged_vertices: usize,
    /// Edges dropped as repeats after merging (or collapsed to a point).
    pub num_removed_edges: usize,
}

/// Tiles `patterns` into `cells`, with per-pattern parameters (None: no thickness).
///
/// # Errors
/// [`WireError::Invalid`] for a pattern of another dimension than the cells, an empty
/// pattern, a cell naming a missing pattern, too large an output;
/// [`WireError::Parameters`] from evaluating the parameters.
pub fn tile(
    patterns: &[Network],
    params: &[Option<Parameters>],
    cells: &[Cell],
) -> Result<(Network, TileInfo), WireError> {
    let Some(first) = patterns.first() else {
        return Err(WireError::Invalid("no pattern to tile".into()));
    };
    let d = first.dim;
    for (i, p) in patterns.iter().enumerate() {
        p.validate()?;
        if p.dim != d {
            return Err(WireError::Invalid(format!(
                "pattern {i} is {}D, pattern 0 is {d}D",
                p.dim
            )));
        }
        if p.num_vertices() == 0 {
            return Err(WireError::Invalid(format!("pattern {i} has no vertices")));
        }
    }
    let cd = cells
        .first()
        .map_or(d, |c| if c.corners.len() == 8 { 3 } else { 2 });
    if cd != d {
        return Err(WireError::Invalid(format!(
            "a {d}D pattern cannot tile {cd}D cells"
        )));
    }
    let mut total: u64 = 0;
    for c in cells {
        let p = patterns.get(c.pattern).ok_or_else(|| {
            WireError::Invalid(format!(
                "a cell asks for pattern {} of {}",
                c.pattern,
                patterns.len()
            ))
        })?;
        total += p.num_edges() as u64 + p.num_vertices() as u64;
    }
    if total > MAX_EDGES {
        return Err(WireError::Invalid(format!(
            "the tiling would have {total} vertices and edges: too many"
        )));
    }
    // Each pattern in unit-box coordinates.
    let unit: Vec<(Vec<[f64; 3]>, Vec<f64>)> = patterns
        .iter()
        .map(|p| {
            let (lo, hi) = p.bbox().expect("vertices");
            let mut half = vec![0.0; d];
            let pts = (0..p.num_vertices())
                .map(|i| {
                    let q = p.point(i);
                    let mut t = [0.0; 3];
                    for a in 0..d {
                        let ext = hi[a] - lo[a];
                        half[a] = 0.5 * ext;
                        t[a] = if ext > 0.0 { (q[a] - lo[a]) / ext } else { 0.5 };
                    }
                    t
                })
                .collect();
            (pts, half)
        })
        .collect();
    let orbits: Vec<Option<Orbits>> = params
        .iter()
        .zip(patterns)
        .map(|(pp, p)| pp.as_ref().map(|_| compute_symmetry_orbits(p)))
        .collect();
    let thickness_type = params
        .iter()
        .flatten()
        .map(|p| p.thickness_type)
        .next()
        .unwrap_or(ThicknessType::Vertex);
    if params
        .iter()
        .flatten()
        .any(|p| p.thickness_type != thickness_type)
    {
        return Err(WireError::Parameters(
            "mixed patterns must share one thickness type (vertex or edge)".into(),
        ));
    }
    let has_params = params.iter().any(Option::is_some);
    let mut verts: Vec<[f64; 3]> = Vec::new();
    let mut moved: Vec<[f64; 3]> = Vec::new();
    let mut edges: Vec<u32> = Vec::new();
    let mut vthick: Vec<f64> = Vec::new();
    let mut ethick: Vec<f64> = Vec::new();
    let mut edge_cell: Vec<f64> = Vec::new();
    let mut vattr: BTreeMap<String, (usize, Vec<f64>)> = BTreeMap::new();
    let mut eattr: BTreeMap<String, (usize, Vec<f64>)> = BTreeMap::new();
    // Pattern attributes shared by every pattern are carried.
    for (name, a) in &first.attributes {
        if patterns.iter().all(|p| {
            p.attributes
                .get(name)
                .is_some_and(|b| b.width == a.width && b.vertex_wise == a.vertex_wise)
        }) {
            let target = if a.vertex_wise {
                &mut vattr
            } else {
                &mut eattr
            };
            target.insert(name.clone(), (a.width, Vec::new()));
        }
    }
    for c in cells {
        let pi = c.pattern;
        let p = &patterns[pi];
        let (upts, half) = &unit[pi];
        let base = verts.len() as u32;
        let (thick, off) = match (&params[pi], &orbits[pi]) {
            (Some(pp), Some(o)) => {
                let (t, off) = pp.evaluate(p, o, &c.vars)?;
                (Some(t), off)
            }
            _ => (None, vec![0.0; p.num_vertices() * d]),
        };
        for (i, t) in upts.iter().enumerate() {
            let q = warp(&c.corners, *t, d);
            let mut t2 = *t;
            for a in 0..d {
                if half[a] > 0.0 {
                    t2[a] += off[i * d + a] / (2.0 * half[a]);
                }
            }
            let q2 = warp(&c.corners, t2, d);
            verts.push(q2);
            moved.push([q2[0] - q[0], q2[1] - q[1], q2[2] - q[2]]);
        }
        for e in p.edges.chunks_exact(2) {
            edges.extend_from_slice(&[base + e[0], base + e[1]]);
            edge_cell.push(f64::from(c.source));
        }
        match (thick, thickness_type) {
            (Some(t), ThicknessType::Vertex) => vthick.extend(t),
            (Some(t), ThicknessType::Edge) => ethick.extend(t),
            (None, ThicknessType::Vertex) if has_params => {
                vthick.extend(std::iter::repeat_n(f64::NAN, p.num_vertices()))
            }
            (None, ThicknessType::Edge) if has_params => {
                ethick.extend(std::iter::repeat_n(f64::NAN, p.num_edges()))
            }
            _ => {}
        }
        for (name, (_, vals)) in vattr.iter_mut() {
            vals.extend_from_slice(&p.attributes[name].values);
        }
        for (name, (_, vals)) in eattr.iter_mut() {
            vals.extend_from_slice(&p.attributes[name].values);
        }
    }
    // Merge vertices within the tolerance (first occurrence kept).
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for v in &verts {
        for a in 0..d {
            lo[a] = lo[a].min(v[a]);
            hi[a] = hi[a].max(v[a]);
        }
    }
    let diag = (0..d).map(|a| (hi[a] - lo[a]).powi(2)).sum::<f64>().sqrt();
    let tol = MERGE_TOL * if diag > 0.0 { diag } else { 1.0 };
    let (map, keep) = merge(&verts, d, tol);
    let mut info = TileInfo {
        num_cells: cells.len(),
        num_merged_vertices: verts.len() - keep.len(),
        ..Default::default()
    };
    let mut seen: HashMap<(u32, u32), ()> = HashMap::with_capacity(edges.len() / 2);
    let mut kept_edges: Vec<usize> = Vec::new();
    let mut new_edges: Vec<u32> = Vec::new();
    for (ei, e) in edges.chunks_exact(2).enumerate() {
        let (a, b) = (map[e[0] as usize], map[e[1] as usize]);
        if a == b || seen.insert((a.min(b), a.max(b)), ()).is_some() {
            info.num_removed_edges += 1;
            continue;
        }
        kept_edges.push(ei);
        new_edges.extend_from_slice(&[a, b]);
    }
    let vertices: Vec<f64> = keep.iter().flat_map(|&i| verts[i][..d].to_vec()).collect();
    let mut out = Network::new(d, vertices, new_edges)?;
    let rows = |vals: &[f64], w: usize, idx: &[usize]| -> Vec<f64> {
        idx.iter()
            .flat_map(|&i| vals[i * w..i * w + w].iter().copied())
            .collect()
    };
    for (name, (w, vals)) in vattr {
        out.set_attribute(&name, true, w, rows(&vals, w, &keep))?;
    }
    for (name, (w, vals)) in eattr {
        out.set_attribute(&name, false, w, rows(&vals, w, &kept_edges))?;
    }
    if has_params {
        if thickness_type == ThicknessType::Vertex {
            out.set_attribute("thickness", true, 1, rows(&vthick, 1, &keep))?;
        } else {
            out.set_attribute("thickness", false, 1, rows(&ethick, 1, &kept_edges))?;
        }
        let off: Vec<f64> = keep.iter().flat_map(|&i| moved[i][..d].to_vec()).collect();
        out.set_attribute("vertex_offset", true, d, off)?;
    }
    out.set_attribute("edge_cell", false, 1, rows(&edge_cell, 1, &kept_edges))?;
    Ok((out, info))
}

/// Merges points within `tol` (L∞) into the first of them: (old → new index, kept old
/// indices in order). A hash grid of cell `tol`; each point looks in its 3^dim cells.
fn merge(pts: &[[f64; 3]], d: usize, tol: f64) -> (Vec<u32>, Vec<usize>) {
    let key = |p: &[f64; 3]| -> [i64; 3] {
        let mut k = [0i64; 3];
        for a in 0..d {
            k[a] = (p[a] / tol).floor() as i64;
        }
        k
    };
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::with_capacity(pts.len());
    let mut map = vec![0u32; pts.len()];
    let mut keep: Vec<usize> = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let k = key(p);
        let mut found = None;
        let range = |a: usize| if a < d { -1..=1 } else { 0..=0 };
        'search: for dx in range(0) {
            for dy in range(1) {
                for dz in range(2) {
                    if let Some(list) = grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                        for &j in list {
                            let q = &pts[keep[j as usize]];
                            if (0..d).all(|a| (q[a] - p[a]).abs() <= tol) {
                                found = Some(j);
                                break 'search;
                            }
                        }
                    }
                }
            }
        }
        match found {
            Some(j) => map[i] = j,
            None => {
                let j = keep.len() as u32;
                keep.push(i);
                grid.entry(k).or_default().push(j);
                map[i] = j;
            }
        }
    }
    (map, keep)
}

/// `tile_with_guide_bbox`: `pattern` tiled `reps` times over `[min, max]`.
///
/// # Errors
/// As [`bbox_cells`] and [`tile`].
pub fn tile_with_guide_bbox(
    pattern: &Network,
    min: &[f64],
    max: &[f64],
    reps: &[usize],
    params: Option<&Parameters>,
) -> Result<(Network, TileInfo), WireError> {
    if min.len() != pattern.dim {
        return Err(WireError::Invalid(format!(
            "a {}D pattern needs a {}D box",
            pattern.dim, pattern.dim
        )));
    }
    let cells = bbox_cells(min, max, reps)?;
    tile(std::slice::from_ref(pattern), &[params.cloned()], &cells)
}

/// `tile_with_guide_mesh`: `pattern` warped into every cell of `guide`.
///
/// # Errors
/// As [`guide_cells`] and [`tile`].
pub fn tile_with_guide_mesh(
    pattern: &Network,
    guide: &Mesh,
    params: Option<&Parameters>,
) -> Result<(Network, TileInfo), WireError> {
    let mut cells = guide_cells(guide)?;
    for c in &mut cells {
        c.pattern = 0;
    }
    tile(std::slice::from_ref(pattern), &[params.cloned()], &cells)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::symmetry::tests::cube;

    #[test]
    fn cube_3x3x3_and_square_3x3() {
        // The cube's edges tiled n³ form the cubic grid: (n+1)³ vertices, 3n(n+1)² edges;
        // the square's n² tiling (n+1)² vertices, 2n(n+1) edges.
        let (t, _) = tile_with_guide_bbox(&cube(), &[0.; 3], &[3.; 3], &[3, 3, 3], None).unwrap();
        assert_eq!(t.num_vertices(), 64);
        assert_eq!(t.num_edges(), 3 * 3 * 16);
        let sq = Network::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1.],
            vec![0, 1, 1, 2, 2, 3, 3, 0],
        )
        .unwrap();
        let (t, _) = tile_with_guide_bbox(&sq, &[0.; 2], &[1.; 2], &[3, 3], None).unwrap();
        assert_eq!((t.num_vertices(), t.num_edges()), (16, 24));
        assert_eq!(t.bbox(), Some((vec![0.0, 0.0], vec![1.0, 1.0])));
    }

    #[test]
    fn one_hex_reproduces_the_pattern_in_its_box() {
        let mut g = Mesh::empty(3);
        g.vertices = vec![
            0., 0., 0., 2., 0., 0., 2., 2., 0., 0., 2., 0., 0., 0., 2., 2., 0., 2., 2., 2., 2., 0.,
            2., 2.,
        ];
        g.voxels = (0..8).collect();
        g.vertex_per_voxel = 8;
        let (t, _) = tile_with_guide_mesh(&cube(), &g, None).unwrap();
        assert_eq!((t.num_vertices(), t.num_edges()), (8, 12));
        assert_eq!(t.bbox(), Some((vec![0.0; 3], vec![2.0; 3])));
        // A tet guide: 4 hexes per tet.
        let mut tet = Mesh::empty(3);
        tet.vertices = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.];
        tet.voxels = vec![0, 1, 2, 3];
        let (t, info) = tile_with_guide_mesh(&cube(), &tet, None).unwrap();
        assert_eq!(info.num_cells, 4);
        // 4 cubes sharing faces pairwise: 15 distinct corners (tet_to_hex's vertices).
        assert_eq!(t.num_vertices(), 15);
    }
}
