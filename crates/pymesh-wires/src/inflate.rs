//! `Inflator.inflate`: a wire network with thicknesses → a closed triangle mesh, by
//! George Hart's method (G. Hart, "Sculpture based on propellorized polyhedra" /
//! "Creating a Mathematical Museum on your desk", and PyMesh's SimpleInflator,
//! reference pymesh-anchor.md §4.2): a convex joint at each node, a straight pipe of
//! N-gon cross-section per edge.
//!
//! # Method
//! 1. Every edge end gets an *end loop*: the regular N-gon (2D: a segment) of
//!    circumradius ρ = thickness / 2 (the thickness is a diameter, as PyMesh's) centred on
//!    the edge at distance `d` from its vertex, perpendicular to it, in a frame shared by
//!    both ends of the edge.
//! 2. The offsets `d` are computed per edge end, not per vertex (PyMesh uses one offset per
//!    vertex from the smallest angle there, which makes blobs at high valence, its issue
//!    #154): the loop of end i must lie in a supporting plane of the joint's hull, i.e.
//!    every other point of the joint lies strictly below its plane. For loops j at the
//!    same joint that means `d_i ≥ (o_j − o_i)·u_i + d_j cos θ_ij + ρ_j sin θ_ij + margin`,
//!    solved by a fixed-point iteration started at the pairwise closed form
//!    `(ρ sin θ + margin) / (1 − cos θ)` (= ρ / tan(θ/2) + …, PyMesh's formula).
//! 3. An edge too short for its two offsets (PyMesh's fatal "Edge i is too short") is not
//!    an error: its two vertices are merged into one joint, and the merged joint's hull
//!    also holds an octahedron of the vertex's radius around each merged vertex, so the
//!    absorbed strut keeps its thickness. Merging repeats until every remaining edge fits.
//! 4. Joint = the exact convex hull (`pymesh_algo::hull`) of the joint's vertices (and
//!    octahedra) and its loops, minus the hull faces spanned by a single loop (the
//!    openings). Each opening's boundary is exactly its loop, so pipes weld to joints
//!    by shared vertices: no merging tolerance.
//! 5. Pipe = the loops joined by `n = max(1, round(length / (mean thickness · aspect)))`
//!    segments, two triangles per profile side (2D: one quad strip).
//! 6. Optional refinement: `order` subdivisions, Loop or simple (midpoint).
//!
//! Output: a 3D closed, oriented (outward), manifold triangle mesh for a 3D network (2D:
//! a planar triangulated region, counter-clockwise), with the face attribute
//! `source_wire_id` = +(v + 1) for faces of the joint of vertex v (a merged joint: its
//! smallest vertex), −(e + 1) for faces of the pipe of edge e (PyMesh's attribute).
//! Deterministic: joints and pipes are built in parallel and concatenated in index order.

use pymesh_algo::hull::{Degeneracy, convex_hull};
use pymesh_algo::remesh::{SubdivisionMethod, subdivide};
use pymesh_core::topology::UnionFind;
use pymesh_core::{Domain, Mesh};
use rayon::prelude::*;

use crate::WireError;
use crate::network::{Network, cross, dist, dot, norm, sub, unit};

/// How thick each wire is (a diameter).
#[derive(Debug, Clone, PartialEq)]
pub enum Thickness {
    /// One thickness everywhere.
    Uniform(f64),
    /// One per vertex (PyMesh's default `per_vertex_thickness=True`): an edge tapers
    /// from one end's thickness to the other's.
    PerVertex(Vec<f64>),
    /// One per edge; a joint takes the largest of its edges'.
    PerEdge(Vec<f64>),
}

/// Options of [`inflate`].
#[derive(Debug, Clone, PartialEq)]
pub struct InflateOptions {
    /// Sides of the regular cross-section polygon (3D; ≥ 3; default 4, PyMesh's square).
    pub profile: usize,
    /// Subdivision steps after inflation.
    pub refine_order: usize,
    /// Subdivision scheme.
    pub refine_method: SubdivisionMethod,
    /// PyMesh's `aspect_max`: pipe segments are about `aspect × thickness` long
    /// (0: one segment per pipe).
    pub pipe_aspect: f64,
}

impl Default for InflateOptions {
    fn default() -> Self {
        InflateOptions {
            profile: 4,
            refine_order: 0,
            refine_method: SubdivisionMethod::Simple,
            pipe_aspect: 1.0,
        }
    }
}

/// What [`inflate`] did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InflateInfo {
    /// Joints built (merged vertices count once).
    pub num_joints: usize,
    /// Pipes built (edges not absorbed by a merged joint).
    pub num_pipes: usize,
    /// Edges too short for their joints, absorbed by merging their ends.
    pub num_short_edges: usize,
    /// Vertices that share a joint with another vertex.
    pub num_merged_vertices: usize,
    /// Vertices without edges (no geometry).
    pub num_isolated_vertices: usize,
    /// Edges joining a vertex to itself, dropped.
    pub num_self_loops: usize,
    /// Edges repeating an earlier one, dropped.
    pub num_duplicated_edges: usize,
}

/// One end of a pipe at a joint.
#[derive(Debug, Clone, Copy)]
struct End {
    /// The edge.
    edge: usize,
    /// 0: the edge's first vertex, 1: its second.
    side: usize,
    /// Origin (the vertex).
    o: [f64; 3],
    /// Unit direction into the edge.
    u: [f64; 3],
    /// Loop radius.
    rho: f64,
}

/// Radius of each edge end: [edge][side].
fn end_radii(n: &Network, t: &Thickness) -> Result<Vec<[f64; 2]>, WireError> {
    let check = |x: f64, what: &str, i: usize| {
        if x.is_finite() && x > 0.0 {
            Ok(())
        } else {
            Err(WireError::Invalid(format!(
                "thickness {x} of {what} {i}: thicknesses must be positive and finite"
            )))
        }
    };
    let ne = n.num_edges();
    match t {
        Thickness::Uniform(x) => {
            check(*x, "the network", 0)?;
            Ok(vec![[0.5 * x; 2]; ne])
        }
        Thickness::PerVertex(v) => {
            if v.len() != n.num_vertices() {
                return Err(WireError::Invalid(format!(
                    "{} per-vertex thicknesses for {} vertices",
                    v.len(),
                    n.num_vertices()
                )));
            }
            let used = n.used_vertices();
            for (i, &x) in v.iter().enumerate().filter(|(i, _)| used[*i]) {
                check(x, "vertex", i)?;
            }
            Ok((0..ne)
                .map(|e| {
                    let [a, b] = n.edge(e);
                    [0.5 * v[a], 0.5 * v[b]]
                })
                .collect())
        }
        Thickness::PerEdge(v) => {
            if v.len() != ne {
                return Err(WireError::Invalid(format!(
                    "{} per-edge thicknesses for {ne} edges",
                    v.len()
                )));
            }
            for (i, &x) in v.iter().enumerate() {
                check(x, "edge", i)?;
            }
            Ok(v.iter().map(|&x| [0.5 * x; 2]).collect())
        }
    }
}

/// The profile frame of an edge: X, Y with (X, Y, u) right-handed. The reference axis is
/// the coordinate axis least aligned with u, so the frame is a fixed function of u.
fn frame(u: [f64; 3], dim: usize) -> ([f64; 3], [f64; 3]) {
    if dim == 2 {
        // Left normal.
        return ([-u[1], u[0], 0.0], [0.0; 3]);
    }
    let a = [u[0].abs(), u[1].abs(), u[2].abs()];
    let r = if a[2] <= a[0] && a[2] <= a[1] {
        [0.0, 0.0, 1.0]
    } else if a[1] <= a[0] {
        [0.0, 1.0, 0.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let x = unit(cross(r, u));
    let y = cross(u, x);
    (x, y)
}

/// Profile points of an end loop (N in 3D, 2 in 2D), counter-clockwise about the edge's
/// direction (first → second vertex).
fn loop_points(
    c: [f64; 3],
    x: [f64; 3],
    y: [f64; 3],
    rho: f64,
    dim: usize,
    sides: usize,
    out: &mut Vec<[f64; 3]>,
) {
    if dim == 2 {
        out.push([c[0] + rho * x[0], c[1] + rho * x[1], 0.0]);
        out.push([c[0] - rho * x[0], c[1] - rho * x[1], 0.0]);
        return;
    }
    for k in 0..sides {
        let phi = std::f64::consts::TAU * k as f64 / sides as f64;
        let (s, co) = phi.sin_cos();
        out.push([
            c[0] + rho * (co * x[0] + s * y[0]),
            c[1] + rho * (co * x[1] + s * y[1]),
            c[2] + rho * (co * x[2] + s * y[2]),
        ]);
    }
}

/// A joint: its member vertices, extra hull points and ends.
struct Joint {
    /// Smallest member vertex (the joint's id).
    id: usize,
    members: Vec<usize>,
    ends: Vec<End>,
    /// Hull points that are not loop points (vertices, merged octahedra).
    extra: Vec<[f64; 3]>,
    /// Largest loop radius at the joint.
    rho_max: f64,
}

/// Offsets of the ends of one joint (step 2 of the method); `margin` relative to ρ_max.
// Pairs (i, k) of ends index two rows of `d` at once: index loops read best.
#[allow(clippy::needless_range_loop)]
fn offsets(j: &Joint, margin: f64) -> Vec<f64> {
    let m = j.ends.len();
    let mg = margin * j.rho_max;
    // Lower bound from the joint's own points and a minimum length of ρ/2.
    let mut d: Vec<f64> = j
        .ends
        .iter()
        .map(|e| {
            let mut lo = 0.5 * e.rho;
            for p in &j.extra {
                lo = lo.max(dot(sub(*p, e.o), e.u) + mg);
            }
            lo
        })
        .collect();
    // Pairwise closed form for ends sharing an origin.
    let pair = |a: &End, b: &End| -> (f64, f64) {
        let c = dot(a.u, b.u);
        let s = norm(cross(a.u, b.u));
        (c, s)
    };
    for i in 0..m {
        for k in 0..m {
            if i == k || j.ends[i].o != j.ends[k].o {
                continue;
            }
            let (c, s) = pair(&j.ends[i], &j.ends[k]);
            if c > 0.0 {
                let one_minus_c = s * s / (1.0 + c);
                let r = j.ends[i].rho.max(j.ends[k].rho);
                if one_minus_c > 0.0 {
                    d[i] = d[i].max((r * s + mg) / one_minus_c);
                } else {
                    // Parallel ends from one vertex (a repeated direction): no convex
                    // joint separates them; the caller merges or widens.
                    d[i] = d[i].max(1e6 * r.max(mg));
                }
            }
        }
    }
    // Fixed point of the general condition (ends of merged joints have other origins).
    for _ in 0..64 {
        let mut changed = false;
        for i in 0..m {
            let mut need = d[i];
            for k in 0..m {
                if i == k {
                    continue;
                }
                let (c, s) = pair(&j.ends[i], &j.ends[k]);
                let b = dot(sub(j.ends[k].o, j.ends[i].o), j.ends[i].u)
                    + d[k] * c
                    + j.ends[k].rho * s
                    + mg;
                need = need.max(b);
            }
            if need > d[i] * (1.0 + 1e-12) {
                d[i] = need;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    d
}

/// The ends and points of every joint for the current merge state.
fn joints(
    n: &Network,
    radii: &[[f64; 2]],
    live: &[bool],
    uf: &mut UnionFind,
) -> (Vec<Joint>, Vec<[usize; 2]>) {
    let nv = n.num_vertices();
    let (labels, k) = uf.labels();
    let mut joints: Vec<Joint> = Vec::with_capacity(k);
    let mut slot = vec![usize::MAX; k];
    for (v, &l) in labels.iter().enumerate().take(nv) {
        let l = l as usize;
        if slot[l] == usize::MAX {
            slot[l] = joints.len();
            joints.push(Joint {
                id: v,
                members: Vec::new(),
                ends: Vec::new(),
                extra: Vec::new(),
                rho_max: 0.0,
            });
        }
        joints[slot[l]].members.push(v);
    }
    // Vertex radius: the largest of its edge ends (internal edges too).
    let mut vr = vec![0.0f64; nv];
    let mut where_end = vec![[usize::MAX; 2]; n.num_edges()];
    for e in (0..n.num_edges()).filter(|&e| live[e]) {
        let ab = n.edge(e);
        for s in 0..2 {
            vr[ab[s]] = vr[ab[s]].max(radii[e][s]);
        }
        let (ja, jb) = (slot[labels[ab[0]] as usize], slot[labels[ab[1]] as usize]);
        if ja == jb {
            continue;
        }
        let (pa, pb) = (n.point(ab[0]), n.point(ab[1]));
        let u = unit(sub(pb, pa));
        for (s, (jj, o, dir)) in [(ja, pa, u), (jb, pb, [-u[0], -u[1], -u[2]])]
            .into_iter()
            .enumerate()
        {
            where_end[e][s] = joints[jj].ends.len();
            let rho = radii[e][s];
            joints[jj].rho_max = joints[jj].rho_max.max(rho);
            joints[jj].ends.push(End {
                edge: e,
                side: s,
                o,
                u: dir,
                rho,
            });
        }
    }
    let dim = n.dim;
    for j in joints.iter_mut() {
        for &v in &j.members {
            let p = n.point(v);
            j.extra.push(p);
            j.rho_max = j.rho_max.max(vr[v]);
            if j.members.len() > 1 {
                let r = vr[v];
                for a in 0..dim {
                    for sg in [-1.0, 1.0] {
                        let mut q = p;
                        q[a] += sg * r;
                        j.extra.push(q);
                    }
                }
            }
        }
    }
    let _ = slot;
    (joints, where_end)
}

/// Margin of the loop planes above the rest of a joint, relative to its largest radius.
const MARGIN: f64 = 0.05;

/// Inflates `n` with thickness `t` (see the [module documentation](self)).
///
/// # Errors
/// [`WireError::Invalid`] for a bad thickness (count, non-positive, non-finite), a profile
/// below 3 sides, or an invalid network; [`WireError::Empty`] when no edge is left;
/// [`WireError::Internal`] if a joint's hull misses a loop after widening (a bug).
pub fn inflate(
    n: &Network,
    t: &Thickness,
    o: &InflateOptions,
) -> Result<(Mesh, InflateInfo), WireError> {
    n.validate()?;
    if n.dim == 3 && !(3..=4096).contains(&o.profile) {
        return Err(WireError::Invalid(format!(
            "a profile has 3 to 4096 sides, not {}",
            o.profile
        )));
    }
    if !o.pipe_aspect.is_finite() || o.pipe_aspect < 0.0 {
        return Err(WireError::Invalid("the pipe aspect must be ≥ 0".into()));
    }
    let radii = end_radii(n, t)?;
    let nv = n.num_vertices();
    let ne = n.num_edges();
    let dim = n.dim;
    let sides = if dim == 2 { 2 } else { o.profile };
    let mut info = InflateInfo::default();
    // Live edges: no self-loops, no repeats.
    let mut live = vec![true; ne];
    let mut seen = std::collections::HashSet::with_capacity(ne);
    let mut uf = UnionFind::new(nv);
    for (e, l) in live.iter_mut().enumerate() {
        let [a, b] = n.edge(e);
        if a == b {
            *l = false;
            info.num_self_loops += 1;
        } else if !seen.insert((a.min(b), a.max(b))) {
            *l = false;
            info.num_duplicated_edges += 1;
        } else if n.point(a) == n.point(b) {
            // Coincident ends: one joint from the start.
            uf.union(a as u32, b as u32);
        }
    }
    let mut deg = vec![0usize; nv];
    for e in (0..ne).filter(|&e| live[e]) {
        let [a, b] = n.edge(e);
        deg[a] += 1;
        deg[b] += 1;
    }
    info.num_isolated_vertices = deg.iter().filter(|&&d| d == 0).count();
    if deg.iter().all(|&d| d == 0) {
        return Err(WireError::Empty(
            "the network has no edges to inflate".into(),
        ));
    }
    // Merge until every pipe fits between its joints' loops.
    let (joints, where_end, offs) = loop {
        let (joints, where_end) = joints(n, &radii, &live, &mut uf);
        let offs: Vec<Vec<f64>> = joints.par_iter().map(|j| offsets(j, MARGIN)).collect();
        // Owner joint of each vertex.
        let mut owner = vec![usize::MAX; nv];
        for (ji, j) in joints.iter().enumerate() {
            for &v in &j.members {
                owner[v] = ji;
            }
        }
        let mut short = Vec::new();
        for e in (0..ne).filter(|&e| live[e]) {
            if where_end[e][0] == usize::MAX {
                continue;
            }
            let [a, b] = n.edge(e);
            let da = offs[owner[a]][where_end[e][0]];
            let db = offs[owner[b]][where_end[e][1]];
            let gap = 0.05 * (radii[e][0] + radii[e][1]);
            if da + db + gap > dist(n.point(a), n.point(b)) {
                short.push((a, b));
            }
        }
        if short.is_empty() {
            break (joints, where_end, offs);
        }
        for (a, b) in short {
            uf.union(a as u32, b as u32);
        }
    };
    for j in &joints {
        if j.members.len() > 1 {
            info.num_merged_vertices += j.members.len();
        }
    }
    info.num_short_edges = (0..ne)
        .filter(|&e| live[e] && where_end[e][0] == usize::MAX)
        .count();
    // Global vertex numbering: loops first (edge-major, side, profile order), then pipe
    // rings, then joint points.
    let mut loop_base = vec![u32::MAX; ne];
    let mut pipes: Vec<usize> = Vec::new();
    let mut count = 0u64;
    for e in 0..ne {
        if live[e] && where_end[e][0] != usize::MAX {
            loop_base[e] = count as u32;
            count += 2 * sides as u64;
            pipes.push(e);
        }
    }
    // Loop positions.
    let owner: Vec<usize> = {
        let mut ow = vec![usize::MAX; nv];
        for (ji, j) in joints.iter().enumerate() {
            for &v in &j.members {
                ow[v] = ji;
            }
        }
        ow
    };
    let loops: Vec<Vec<[f64; 3]>> = pipes
        .par_iter()
        .map(|&e| {
            let [a, b] = n.edge(e);
            let (pa, pb) = (n.point(a), n.point(b));
            let u = unit(sub(pb, pa));
            let (x, y) = frame(u, dim);
            let da = offs[owner[a]][where_end[e][0]];
            let db = offs[owner[b]][where_end[e][1]];
            let ca = [pa[0] + da * u[0], pa[1] + da * u[1], pa[2] + da * u[2]];
            let cb = [pb[0] - db * u[0], pb[1] - db * u[1], pb[2] - db * u[2]];
            let mut pts = Vec::with_capacity(2 * sides);
            loop_points(ca, x, y, radii[e][0], dim, sides, &mut pts);
            loop_points(cb, x, y, radii[e][1], dim, sides, &mut pts);
            pts
        })
        .collect();
    let mut pipe_of = vec![usize::MAX; ne];
    for (k, &e) in pipes.iter().enumerate() {
        pipe_of[e] = k;
    }
    // Joints: hull faces in global numbering; extra points get local numbers (patched).
    let built: Vec<Result<JointFaces, WireError>> = joints
        .par_iter()
        .enumerate()
        .filter(|(_, j)| !j.ends.is_empty() || j.members.len() > 1)
        .map(|(_, j)| build_joint(j, &loops, &pipe_of, &loop_base, dim, sides))
        .collect();
    // Pipe rings and faces.
    let pipe_parts: Vec<(Vec<[f64; 3]>, Vec<u32>)> = pipes
        .par_iter()
        .enumerate()
        .map(|(k, &e)| {
            let l = &loops[k];
            let len = dist(centroid(&l[..sides]), centroid(&l[sides..]));
            let segs = if o.pipe_aspect > 0.0 {
                let mean = radii[e][0] + radii[e][1];
                ((len / (mean * o.pipe_aspect)).round() as usize).clamp(1, 1000)
            } else {
                1
            };
            let mut ring_pts = Vec::new();
            for s in 1..segs {
                let w = s as f64 / segs as f64;
                for i in 0..sides {
                    let (p, q) = (l[i], l[sides + i]);
                    ring_pts.push([
                        p[0] + w * (q[0] - p[0]),
                        p[1] + w * (q[1] - p[1]),
                        p[2] + w * (q[2] - p[2]),
                    ]);
                }
            }
            (ring_pts, pipe_faces(segs, sides, dim))
        })
        .collect();
    // Assemble.
    let mut pts: Vec<[f64; 3]> = loops.iter().flatten().copied().collect();
    let mut faces: Vec<u32> = Vec::new();
    let mut source: Vec<f64> = Vec::new();
    for (k, (ring_pts, f)) in pipe_parts.iter().enumerate() {
        let e = pipes[k];
        let base = pts.len() as u32;
        pts.extend_from_slice(ring_pts);
        let lb = loop_base[e];
        let segs = ring_pts.len() / sides + 1;
        // Local index: ring r (0 = first loop, segs = second loop), position i.
        for &li in f {
            let (r, i) = (li as usize / sides, li as usize % sides);
            let g = if r == 0 {
                lb + i as u32
            } else if r == segs {
                lb + (sides + i) as u32
            } else {
                base + ((r - 1) * sides + i) as u32
            };
            faces.push(g);
        }
        source.extend(std::iter::repeat_n(-(e as f64 + 1.0), f.len() / 3));
    }
    let live_joints: Vec<&Joint> = joints
        .iter()
        .filter(|j| !j.ends.is_empty() || j.members.len() > 1)
        .collect();
    for (j, b) in live_joints.iter().zip(built) {
        let (extra, f) = b?;
        let base = pts.len() as u32;
        pts.extend_from_slice(&extra);
        for &g in &f {
            // Extra points are numbered from u32::MAX downwards by build_joint.
            faces.push(if g >= EXTRA_FLAG {
                base + (g - EXTRA_FLAG)
            } else {
                g
            });
        }
        source.extend(std::iter::repeat_n(j.id as f64 + 1.0, f.len() / 3));
    }
    info.num_joints = live_joints.len();
    info.num_pipes = pipes.len();
    if pts.len() >= EXTRA_FLAG as usize {
        return Err(WireError::Invalid(
            "the inflated mesh would be too large".into(),
        ));
    }
    let mut mesh = Mesh::empty(dim);
    mesh.vertices = pts.iter().flat_map(|p| p[..dim].iter().copied()).collect();
    mesh.faces = faces;
    mesh.set_attribute("source_wire_id", Domain::Face, 1, source)
        .map_err(|e| WireError::Internal(e.to_string()))?;
    if o.refine_order > 0 {
        mesh = subdivide(&mesh, o.refine_order, o.refine_method)
            .map_err(|e| WireError::Invalid(format!("refinement: {e}")))?
            .0;
    }
    Ok((mesh, info))
}

/// A built joint: its extra points used, its faces (extra points flagged).
type JointFaces = (Vec<[f64; 3]>, Vec<u32>);

/// Joint-local numbers at or above this flag index the joint's extra points.
const EXTRA_FLAG: u32 = 1 << 31;

fn centroid(p: &[[f64; 3]]) -> [f64; 3] {
    let mut c = [0.0; 3];
    for q in p {
        for k in 0..3 {
            c[k] += q[k];
        }
    }
    let n = p.len().max(1) as f64;
    [c[0] / n, c[1] / n, c[2] / n]
}

/// Triangles of a pipe of `segs` segments in ring-local numbering (ring r, position i →
/// r·sides + i), outward (3D) or counter-clockwise (2D).
fn pipe_faces(segs: usize, sides: usize, dim: usize) -> Vec<u32> {
    let mut f = Vec::new();
    let id = |r: usize, i: usize| (r * sides + i) as u32;
    for r in 0..segs {
        if dim == 2 {
            // Point 0 is on the left of the edge, 1 on the right.
            let (a0, a1, b0, b1) = (id(r, 0), id(r, 1), id(r + 1, 0), id(r + 1, 1));
            f.extend_from_slice(&[a1, b1, b0, a1, b0, a0]);
        } else {
            for i in 0..sides {
                let k = (i + 1) % sides;
                let (a, a2, b, b2) = (id(r, i), id(r, k), id(r + 1, i), id(r + 1, k));
                f.extend_from_slice(&[a, a2, b2, a, b2, b]);
            }
        }
    }
    f
}

/// The hull of one joint, openings removed: (extra points used, faces in global numbers
/// with extra points flagged).
fn build_joint(
    j: &Joint,
    loops: &[Vec<[f64; 3]>],
    pipe_of: &[usize],
    loop_base: &[u32],
    dim: usize,
    sides: usize,
) -> Result<JointFaces, WireError> {
    // Hull input: extra points, then each end's loop.
    let mut input: Vec<f64> = Vec::with_capacity((j.extra.len() + j.ends.len() * sides) * dim);
    for p in &j.extra {
        input.extend_from_slice(&p[..dim]);
    }
    // Global id of each loop point, and its end.
    let mut gid: Vec<u32> = Vec::with_capacity(j.ends.len() * sides);
    for e in &j.ends {
        let k = pipe_of[e.edge];
        let l = &loops[k][e.side * sides..(e.side + 1) * sides];
        for (i, p) in l.iter().enumerate() {
            input.extend_from_slice(&p[..dim]);
            gid.push(loop_base[e.edge] + (e.side * sides + i) as u32);
        }
    }
    let nx = j.extra.len();
    let hull =
        convex_hull(&input, dim).map_err(|e| WireError::Internal(format!("joint hull: {e}")))?;
    if hull.degeneracy != Degeneracy::None {
        return Err(WireError::Internal(format!(
            "the joint of vertex {} is flat",
            j.id
        )));
    }
    // Which end a hull input index belongs to (None: extra point).
    let end_of = |i: u32| -> Option<usize> {
        let i = i as usize;
        (i >= nx).then(|| (i - nx) / sides)
    };
    let nloop = j.ends.len() * sides;
    let on_hull = hull
        .source_vertex
        .iter()
        .filter(|&&s| s as usize >= nx)
        .count();
    if on_hull != nloop {
        return Err(WireError::Internal(format!(
            "the joint of vertex {} hides {} loop point(s)",
            j.id,
            nloop - on_hull
        )));
    }
    let mut extra_map = vec![u32::MAX; nx];
    let mut extra_pts = Vec::new();
    let mut faces = Vec::with_capacity(hull.faces.len());
    let mut dropped = 0usize;
    for f in hull.faces.chunks_exact(3) {
        let s = [
            hull.source_vertex[f[0] as usize],
            hull.source_vertex[f[1] as usize],
            hull.source_vertex[f[2] as usize],
        ];
        if dim == 3 {
            let ends = [end_of(s[0]), end_of(s[1]), end_of(s[2])];
            if ends[0].is_some() && ends[0] == ends[1] && ends[1] == ends[2] {
                dropped += 1;
                continue;
            }
        }
        for &si in &s {
            let g = if (si as usize) < nx {
                if extra_map[si as usize] == u32::MAX {
                    extra_map[si as usize] = EXTRA_FLAG + extra_pts.len() as u32;
                    extra_pts.push(j.extra[si as usize]);
                }
                extra_map[si as usize]
            } else {
                gid[si as usize - nx]
            };
            faces.push(g);
        }
    }
    if dim == 3 && dropped != j.ends.len() * (sides - 2) {
        return Err(WireError::Internal(format!(
            "the joint of vertex {} has {dropped} opening triangles, expected {}",
            j.id,
            j.ends.len() * (sides - 2)
        )));
    }
    Ok((extra_pts, faces))
}

#[cfg(test)]
mod tests {
    use super::*;
    use pymesh_core::topology::EdgeTable;

    fn star(dirs: &[[f64; 3]]) -> Network {
        let mut v = vec![0.0, 0.0, 0.0];
        let mut e = Vec::new();
        for (i, d) in dirs.iter().enumerate() {
            v.extend_from_slice(d);
            e.extend_from_slice(&[0, i as u32 + 1]);
        }
        Network::new(3, v, e).unwrap()
    }

    pub(crate) fn closed_manifold_oriented(m: &Mesh) -> bool {
        let t = EdgeTable::new(m);
        t.boundary_edges().is_empty() && t.is_edge_manifold() && t.is_oriented()
    }

    #[test]
    fn single_edge_is_a_closed_pipe() {
        let n = Network::new(3, vec![0., 0., 0., 1., 0., 0.], vec![0, 1]).unwrap();
        for p in 3..=8 {
            let o = InflateOptions {
                profile: p,
                ..Default::default()
            };
            let (m, info) = inflate(&n, &Thickness::Uniform(0.1), &o).unwrap();
            assert!(closed_manifold_oriented(&m), "profile {p}");
            assert_eq!(info.num_pipes, 1);
            assert!(pymesh_core::geometry::enclosed_volume(&m) > 0.0);
        }
    }

    #[test]
    fn high_valence_star() {
        let mut dirs = Vec::new();
        for i in 0..20 {
            let a = i as f64 * 0.9;
            let z = (i as f64 / 19.0) * 1.8 - 0.9;
            let r = (1.0 - z * z).sqrt();
            dirs.push([r * a.cos(), r * a.sin(), z]);
        }
        let n = star(&dirs);
        let (m, info) = inflate(&n, &Thickness::Uniform(0.05), &InflateOptions::default()).unwrap();
        assert!(closed_manifold_oriented(&m));
        assert_eq!(info.num_short_edges, 0);
    }

    #[test]
    fn short_edges_merge_instead_of_failing() {
        // A path with one edge much shorter than the thickness.
        let n = Network::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 1.01, 0.0, 0.0, 2.0, 0.3, 0.0],
            vec![0, 1, 1, 2, 2, 3],
        )
        .unwrap();
        let (m, info) = inflate(&n, &Thickness::Uniform(0.2), &InflateOptions::default()).unwrap();
        assert!(closed_manifold_oriented(&m));
        assert_eq!(info.num_short_edges, 1);
        assert_eq!(info.num_merged_vertices, 2);
    }

    #[test]
    fn near_parallel_struts() {
        let n = star(&[[1.0, 0.0, 0.0], [1.0, 0.01, 0.0], [-1.0, 0.0, 0.3]]);
        let (m, _) = inflate(&n, &Thickness::Uniform(0.1), &InflateOptions::default()).unwrap();
        assert!(closed_manifold_oriented(&m));
    }

    #[test]
    fn two_d_region() {
        let n = Network::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1.],
            vec![0, 1, 1, 2, 2, 3, 3, 0],
        )
        .unwrap();
        let (m, _) = inflate(&n, &Thickness::Uniform(0.1), &InflateOptions::default()).unwrap();
        let t = EdgeTable::new(&m);
        assert!(t.is_edge_manifold() && t.is_oriented());
        // Signed area is positive (counter-clockwise) and close to perimeter × thickness.
        let area: f64 = m
            .faces
            .chunks_exact(3)
            .map(|f| {
                let p = |i: u32| [m.vertices[2 * i as usize], m.vertices[2 * i as usize + 1]];
                let (a, b, c) = (p(f[0]), p(f[1]), p(f[2]));
                0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
            })
            .sum();
        assert!(m.faces.chunks_exact(3).count() > 0);
        assert!(area > 0.3 && area < 0.45, "area {area}");
    }

    #[test]
    fn bad_thickness() {
        let n = Network::new(3, vec![0., 0., 0., 1., 0., 0.], vec![0, 1]).unwrap();
        assert!(inflate(&n, &Thickness::Uniform(0.0), &InflateOptions::default()).is_err());
        assert!(
            inflate(
                &n,
                &Thickness::PerVertex(vec![1.0]),
                &InflateOptions::default()
            )
            .is_err()
        );
    }
}
