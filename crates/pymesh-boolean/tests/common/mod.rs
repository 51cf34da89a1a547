//! Shared test meshes and checks.
#![allow(dead_code)]

use pymesh_core::Mesh;
use std::collections::HashMap;

/// The axis-aligned box `[lo, hi]` as 8 vertices and 12 outward triangles.
pub fn cube(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    let mut v = Vec::new();
    for i in 0..8 {
        for k in 0..3 {
            v.push(if (i >> k) & 1 == 1 { hi[k] } else { lo[k] });
        }
    }
    let f: Vec<u32> = vec![
        0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1,
        4, 5, 7, 4, 7, 6,
    ];
    mesh(v, f)
}

pub fn mesh(vertices: Vec<f64>, faces: Vec<u32>) -> Mesh {
    let mut m = Mesh::empty(3);
    m.vertices = vertices;
    m.faces = faces;
    m.vertex_per_face = 3;
    m
}

/// Concatenation of meshes (vertices and faces, no welding).
pub fn merge(meshes: &[&Mesh]) -> Mesh {
    let mut v = Vec::new();
    let mut f = Vec::new();
    for m in meshes {
        let off = (v.len() / 3) as u32;
        v.extend_from_slice(&m.vertices);
        f.extend(m.faces.iter().map(|i| i + off));
    }
    mesh(v, f)
}

/// `m` with every vertex mapped by `t`.
pub fn map(m: &Mesh, t: impl Fn([f64; 3]) -> [f64; 3]) -> Mesh {
    let mut out = m.clone();
    for c in out.vertices.chunks_mut(3) {
        let p = t([c[0], c[1], c[2]]);
        c.copy_from_slice(&p);
    }
    out
}

/// Rotation by `angle` about unit axis `u` (Rodrigues).
pub fn rotate(u: [f64; 3], angle: f64) -> impl Fn([f64; 3]) -> [f64; 3] {
    let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let u = u.map(|x| x / n);
    let (s, c) = angle.sin_cos();
    move |p: [f64; 3]| {
        let d = u[0] * p[0] + u[1] * p[1] + u[2] * p[2];
        let x = [
            u[1] * p[2] - u[2] * p[1],
            u[2] * p[0] - u[0] * p[2],
            u[0] * p[1] - u[1] * p[0],
        ];
        [0, 1, 2].map(|k| p[k] * c + x[k] * s + u[k] * d * (1.0 - c))
    }
}

pub fn area(m: &Mesh) -> f64 {
    m.face_iter()
        .map(|f| {
            let [a, b, c] = [0, 1, 2].map(|k| m.point3(f[k] as usize));
            let u = [0, 1, 2].map(|k| b[k] - a[k]);
            let v = [0, 1, 2].map(|k| c[k] - a[k]);
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
        })
        .sum()
}

/// Signed volume (divergence theorem).
pub fn volume(m: &Mesh) -> f64 {
    m.face_iter()
        .map(|f| {
            let [a, b, c] = [0, 1, 2].map(|k| m.point3(f[k] as usize));
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum()
}

/// Incident faces per undirected edge.
pub fn edge_valences(m: &Mesh) -> HashMap<(u32, u32), usize> {
    let mut e = HashMap::new();
    for f in m.face_iter() {
        for i in 0..3 {
            let (a, b) = (f[i], f[(i + 1) % 3]);
            *e.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    e
}

pub fn bbox(m: &Mesh) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for i in 0..m.num_vertices() {
        let p = m.point3(i);
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

pub fn icosphere(r: f64, c: [f64; 3], order: u32) -> Mesh {
    pymesh_algo::generate::generate_icosphere(r, &c, order).unwrap()
}

/// Components of the faces connected through shared vertices (PyMesh's
/// `num_components`), not counting isolated vertices.
pub fn vertex_components(m: &Mesh) -> usize {
    let n = m.num_vertices();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let mut used = vec![false; n];
    for f in m.face_iter() {
        for &v in f {
            used[v as usize] = true;
        }
        for w in f.windows(2) {
            let (a, b) = (
                find(&mut parent, w[0] as usize),
                find(&mut parent, w[1] as usize),
            );
            parent[a] = b;
        }
    }
    (0..n)
        .filter(|&v| used[v] && find(&mut parent, v) == v)
        .count()
}
