//! 2D hulls (Andrew's monotone chain with exact `orient2d`), the hull of coplanar 3D
//! points (the same in a coordinate projection of their plane), and the collinear and
//! single-point cases.

use std::cmp::Ordering;

use pymesh_predicates::orient2d;

use super::filter::Points;
use super::{Degeneracy, Hull};

/// Lexicographic order of two points, then of their indices.
fn lex(a: &[f64], b: &[f64]) -> Ordering {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.partial_cmp(y).unwrap_or(Ordering::Equal))
        .find(|o| o.is_ne())
        .unwrap_or(Ordering::Equal)
}

/// The strictly convex hull polygon of `p`, counter-clockwise from the lexicographically
/// smallest point; indices into `p`. One index when all points are equal, two (the ends)
/// when they are collinear. Duplicates resolve to their smallest index.
fn monotone_chain(p: &[[f64; 2]]) -> Vec<u32> {
    let mut order: Vec<u32> = (0..p.len() as u32).collect();
    order.sort_unstable_by(|&a, &b| lex(&p[a as usize], &p[b as usize]).then(a.cmp(&b)));
    // Equal points are adjacent; keep the first (smallest index). −0 equals +0.
    order.dedup_by(|b, a| p[*a as usize] == p[*b as usize]);
    if order.len() == 1 {
        return order;
    }
    let at = |i: u32| p[i as usize];
    let chain = |it: &mut dyn Iterator<Item = u32>| {
        let mut h: Vec<u32> = Vec::new();
        for i in it {
            while h.len() >= 2 && orient2d(at(h[h.len() - 2]), at(h[h.len() - 1]), at(i)) <= 0 {
                h.pop();
            }
            h.push(i);
        }
        h.pop();
        h
    };
    let mut lower = chain(&mut order.iter().copied());
    let upper = chain(&mut order.iter().rev().copied());
    lower.extend(upper);
    lower
}

fn polygon_hull(dim: usize, vertices: Vec<f64>, source_vertex: Vec<u32>) -> Hull {
    let m = source_vertex.len() as u32;
    let (degeneracy, faces, segments) = match m {
        1 => (Degeneracy::Point, Vec::new(), Vec::new()),
        2 => (Degeneracy::Collinear, Vec::new(), vec![0, 1]),
        _ => (
            if dim == 3 {
                Degeneracy::Coplanar
            } else {
                Degeneracy::None
            },
            (1..m - 1).flat_map(|i| [0, i, i + 1]).collect(),
            (0..m).flat_map(|i| [i, (i + 1) % m]).collect(),
        ),
    };
    let num_facets = usize::from(dim == 3 && m > 2);
    Hull {
        dim,
        vertices,
        faces,
        segments,
        source_vertex,
        degeneracy,
        num_facets,
    }
}

/// The hull of 2D points (n × 2).
pub(crate) fn hull_2d(p: &[[f64; 2]]) -> Hull {
    let poly = monotone_chain(p);
    let vertices = poly.iter().flat_map(|&i| p[i as usize]).collect();
    polygon_hull(2, vertices, poly)
}

/// The hull of 3D points that all lie in the plane of `abc` (local indices, not
/// collinear): the polygon in the projection that drops the coordinate axis `k` most
/// aligned with the plane's normal (among those whose projection keeps `abc` a triangle,
/// decided exactly); the projection `(x_{k+1}, x_{k+2})` preserves orientation relative
/// to `+e_k`, so the counter-clockwise polygon faces `+e_k`.
pub(crate) fn hull_coplanar(pts: &Points, abc: [u32; 3]) -> Hull {
    let proj = |k: usize, p: [f64; 3]| [p[(k + 1) % 3], p[(k + 2) % 3]];
    let pl = pts.plane(abc);
    let o = |i: u32| pts.orig[i as usize];
    let k = (0..3)
        .filter(|&k| orient2d(proj(k, o(abc[0])), proj(k, o(abc[1])), proj(k, o(abc[2]))) != 0)
        .max_by(|&x, &y| {
            pl[x]
                .abs()
                .partial_cmp(&pl[y].abs())
                .unwrap_or(Ordering::Equal)
                .then(y.cmp(&x))
        })
        .expect("three non-collinear points project to a triangle on some axis plane");
    let p2: Vec<[f64; 2]> = pts.orig.iter().map(|&p| proj(k, p)).collect();
    let poly = monotone_chain(&p2);
    let vertices = poly.iter().flat_map(|&l| pts.orig[l as usize]).collect();
    let source = poly.iter().map(|&l| pts.ids[l as usize]).collect();
    polygon_hull(3, vertices, source)
}

/// All points (`ids` of `points`, stride `dim`) on one line, not all equal: the two
/// ends (the lexicographically smallest and largest, smallest index on ties).
pub(crate) fn hull_collinear(points: &[f64], ids: &[u32], dim: usize) -> Hull {
    let at = |i: u32| &points[dim * i as usize..dim * (i as usize + 1)];
    let lo = *ids
        .iter()
        .min_by(|a, b| lex(at(**a), at(**b)).then(a.cmp(b)))
        .expect("collinear points are not empty");
    let hi = *ids
        .iter()
        .max_by(|a, b| lex(at(**a), at(**b)).then(b.cmp(a)))
        .expect("collinear points are not empty");
    let vertices = [at(lo), at(hi)].concat();
    polygon_hull(dim, vertices, vec![lo, hi])
}

/// All points equal: one vertex, input index `id`.
pub(crate) fn single_point(points: &[f64], id: u32, dim: usize) -> Hull {
    let v = points[dim * id as usize..dim * (id as usize + 1)].to_vec();
    polygon_hull(dim, v, vec![id])
}
