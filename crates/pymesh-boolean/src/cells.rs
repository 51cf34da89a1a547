//! The cells of an arrangement: the connected regions of space its faces bound
//! (libigl's `extract_cells`, Zhou, Grinspun, Zorin & Jacobson 2016 §4.2).
//!
//! Each patch ([`crate::winding`]) has two sides; a cell is a set of patch sides. Two
//! steps join them, both exact:
//! 1. Around every edge that three or more groups share, the groups are sorted by
//!    angle about the edge (orient3d on the exact points); the wedge between two
//!    consecutive groups is one cell, so the sides facing into it are joined. Within
//!    an edge-connected component this finds every cell.
//! 2. Components nest. For each component, a segment from one of its faces to a point
//!    far away finds, among the faces it crosses, the last one of the component (its
//!    side facing away is the component's outer cell) and then the first one of any
//!    other component (the cell of that component the whole component lies in); the
//!    two are joined, or the outer cell is joined to the ambient cell when nothing
//!    else is crossed. Crossings are ordered by their exact parameters along the
//!    segment.
//!
//! A patch with a boundary edge (an open surface) does not separate space: its two
//! sides are joined.

use crate::BooleanError;
use crate::bvh::{Aabb, Bvh};
use crate::resolve::Arrangement;
use crate::union_find::UnionFind;
use crate::winding::{Crossing, Labels, segment_crossing};
use pymesh_predicates::implicit::orient3d;
use pymesh_predicates::ring::{Ring, dot3, lift3};
use pymesh_predicates::{Construction, Dyadic, ImplicitPoint, Interval, Plane, PointRef};
use std::cmp::Ordering;

/// The cells of an arrangement; cell 0 is the ambient (unbounded) cell.
pub struct Cells {
    /// Per group of [`Labels`]: the cell in front of its representative, behind it.
    pub front: Vec<u32>,
    pub back: Vec<u32>,
    pub num_cells: usize,
    /// Edge-connected components of the arrangement.
    pub num_components: usize,
    /// Patches with a boundary edge (open surfaces), whose two sides are one cell.
    pub num_open_patches: usize,
}

/// A group sharing an edge `a → b`: its opposite point and whether its representative
/// runs `a → b` (then its normal turns the way the angle about `b − a` grows).
#[derive(Clone, Copy)]
struct Spoke {
    group: u32,
    apex: u32,
    forward: bool,
}

/// Partitions the space around `arr` into cells.
pub fn extract_cells(arr: &Arrangement, labels: &Labels) -> Result<Cells, BooleanError> {
    let ng = labels.num_groups();
    let np = labels.num_patches;
    let pts = &arr.points;
    let rep = |g: usize| arr.faces[labels.group(g)[0] as usize];
    // The patch side in front of (or behind) group g.
    let side =
        |g: usize, front: bool| -> u32 { 2 * labels.patch[g] + u32::from(front == labels.flip[g]) };
    let ambient = 2 * np as u32;
    let mut forest = UnionFind::new(ambient as usize + 1);
    // Components over patches: every shared edge joins.
    let mut comp = UnionFind::new(np);
    // Groups around each vertex (counting sort), to find each edge's users.
    let nverts = pts.len();
    let mut count = vec![0u32; nverts + 1];
    for g in 0..ng {
        for &v in &rep(g) {
            count[v as usize + 1] += 1;
        }
    }
    for v in 0..nverts {
        count[v + 1] += count[v];
    }
    let mut fill = count.clone();
    let mut around = vec![0u32; count[nverts] as usize];
    for g in 0..ng {
        for &v in &rep(g) {
            around[fill[v as usize] as usize] = g as u32;
            fill[v as usize] += 1;
        }
    }
    drop(fill);
    let mut open = vec![false; np];
    let mut spokes: Vec<Spoke> = Vec::new();
    for g in 0..ng {
        let r = rep(g);
        for i in 0..3 {
            let (a, b) = (r[i], r[(i + 1) % 3]);
            spokes.clear();
            spokes.push(Spoke {
                group: g as u32,
                apex: r[(i + 2) % 3],
                forward: true,
            });
            let mut lowest = true;
            for &h in &around[count[a as usize] as usize..count[a as usize + 1] as usize] {
                if h as usize == g {
                    continue;
                }
                let t = rep(h as usize);
                let Some(k) = (0..3).find(|&k| t[k] == a) else {
                    continue;
                };
                let forward = t[(k + 1) % 3] == b;
                if !forward && t[(k + 2) % 3] != b {
                    continue;
                }
                lowest &= h as usize > g;
                let apex = t[if forward { (k + 2) % 3 } else { (k + 1) % 3 }];
                spokes.push(Spoke {
                    group: h,
                    apex,
                    forward,
                });
            }
            match spokes.len() {
                1 => open[labels.patch[g] as usize] = true,
                2 => comp.union(labels.patch[g], labels.patch[spokes[1].group as usize]),
                _ if lowest => {
                    sort_about_edge(pts, a, b, &mut spokes)?;
                    let k = spokes.len();
                    for j in 0..k {
                        let (s, t) = (spokes[j], spokes[(j + 1) % k]);
                        // The wedge from s to t: the side of s facing growing angles,
                        // the side of t facing shrinking ones.
                        forest.union(
                            side(s.group as usize, s.forward),
                            side(t.group as usize, !t.forward),
                        );
                        comp.union(labels.patch[g], labels.patch[t.group as usize]);
                    }
                }
                _ => {}
            }
        }
    }
    for (p, &o) in open.iter().enumerate() {
        if o {
            forest.union(2 * p as u32, 2 * p as u32 + 1);
        }
    }
    // Components, each with its first group.
    let mut comp_of_patch = vec![u32::MAX; np];
    let mut first_group: Vec<usize> = Vec::new();
    let mut comp_root: Vec<u32> = Vec::new();
    for g in 0..ng {
        let p = labels.patch[g] as usize;
        let r = comp.find(p as u32);
        if comp_of_patch[r as usize] == u32::MAX {
            comp_of_patch[r as usize] = first_group.len() as u32;
            first_group.push(g);
            comp_root.push(r);
        }
    }
    let comp_of_group: Vec<u32> = (0..ng)
        .map(|g| comp_of_patch[comp.find(labels.patch[g]) as usize])
        .collect();
    let nc = first_group.len();
    if nc > 0 {
        nest(
            arr,
            labels,
            &comp_of_group,
            &first_group,
            &side,
            ambient,
            &mut forest,
        )?;
    }
    // Cells numbered by first appearance, the ambient cell first.
    let mut id = vec![u32::MAX; ambient as usize + 1];
    let amb = forest.find(ambient);
    id[amb as usize] = 0;
    let mut next = 1u32;
    let mut cell = |x: u32, forest: &mut UnionFind| -> u32 {
        let r = forest.find(x) as usize;
        if id[r] == u32::MAX {
            id[r] = next;
            next += 1;
        }
        id[r]
    };
    let mut front = Vec::with_capacity(ng);
    let mut back = Vec::with_capacity(ng);
    for g in 0..ng {
        front.push(cell(side(g, true), &mut forest));
        back.push(cell(side(g, false), &mut forest));
    }
    Ok(Cells {
        front,
        back,
        num_cells: next as usize,
        num_components: nc,
        num_open_patches: open.iter().filter(|&&o| o).count(),
    })
}

/// Sorts the spokes around edge `a → b` by angle (right-handed about `b − a`),
/// starting with the first.
fn sort_about_edge(
    pts: &crate::store::Points,
    a: u32,
    b: u32,
    spokes: &mut [Spoke],
) -> Result<(), BooleanError> {
    let (pa, pb) = (pts.get(a), pts.get(b));
    let r = pts.get(spokes[0].apex);
    // Half-turns: 0 the reference, 1 within (0, π), 2 at π, 3 within (π, 2π).
    let half = |s: &Spoke| -> u8 {
        if s.apex == spokes[0].apex {
            return 0;
        }
        match orient3d(pa, pb, r, pts.get(s.apex)) {
            1 => 1,
            0 => 2,
            _ => 3,
        }
    };
    let mut keyed: Vec<(u8, Spoke)> = spokes.iter().map(|s| (half(s), *s)).collect();
    let mut tie = false;
    keyed.sort_by(|(h1, s1), (h2, s2)| {
        h1.cmp(h2).then_with(|| {
            if *h1 == 0 || *h1 == 2 || s1.apex == s2.apex {
                tie |= s1.group != s2.group;
                return s1.group.cmp(&s2.group);
            }
            match orient3d(pa, pb, pts.get(s1.apex), pts.get(s2.apex)) {
                1 => Ordering::Less,
                -1 => Ordering::Greater,
                _ => {
                    tie = true;
                    s1.group.cmp(&s2.group)
                }
            }
        })
    });
    if tie {
        // Two groups in one half-plane of the edge would overlap: the arrangement
        // resolves every overlap, so this is a bug, not an input property.
        return Err(BooleanError::Internal(
            "two faces share a half-plane about an edge".into(),
        ));
    }
    for (s, (_, k)) in spokes.iter_mut().zip(keyed) {
        *s = k;
    }
    Ok(())
}

/// A face crossed by a nesting segment `c → q`: its group, the sign of `q` against its
/// plane, and the crossing parameter `t = A / B` in both number types.
struct Hit {
    group: u32,
    q_side: i8,
    approx: (Interval, Interval),
    plane: Plane,
}

/// `(A, B)` with `t = A / B` where the segment from the point with homogeneous
/// coordinates `c` to `q` meets `plane`.
fn crossing_parameter<T: Ring>(plane: &Plane, c: &[T; 4], q: [f64; 3]) -> (T, T) {
    let (n, d) = plane.equation::<T>();
    let xc = [c[0].clone(), c[1].clone(), c[2].clone()];
    let a = dot3(&n, &xc) - d.clone() * c[3].clone();
    let oq = dot3(&n, &lift3::<T>(q)) - d;
    let b = a.clone() - c[3].clone() * oq;
    (a, b)
}

/// Joins each component's outer cell to the cell it lies in.
fn nest(
    arr: &Arrangement,
    labels: &Labels,
    comp_of_group: &[u32],
    first_group: &[usize],
    side: &impl Fn(usize, bool) -> u32,
    ambient: u32,
    forest: &mut UnionFind,
) -> Result<(), BooleanError> {
    let prep = arr.prepared;
    let pts = &arr.points;
    let ng = labels.num_groups();
    let rep = |g: usize| arr.faces[labels.group(g)[0] as usize];
    // Each face lies in its source input face, whose plane and box are explicit.
    let source = |g: usize| arr.sources[labels.group(g)[0] as usize] as usize;
    let corners = |f: usize| prep.faces[f].map(|v| prep.points[v as usize]);
    let boxes: Vec<Aabb> = (0..ng).map(|g| Aabb::of(&corners(source(g)))).collect();
    let scene = boxes.iter().fold(Aabb::EMPTY, |b, x| b.union(x));
    let reach = 8.0
        * scene
            .lo
            .iter()
            .chain(&scene.hi)
            .map(|x| x.abs())
            .fold(1.0f64, f64::max);
    if !(reach * 2.0).is_finite() {
        return Err(BooleanError::OutOfRange(f64::MAX / 16.0));
    }
    let bvh = Bvh::new(boxes);
    for (c_idx, &g0) in first_group.iter().enumerate() {
        let t = rep(g0);
        let c = ImplicitPoint::new(Construction::Centroid(Box::new(
            t.map(|v| pts.get(v).construction()),
        )))
        .ok_or_else(|| BooleanError::Internal("degenerate centroid".into()))?;
        let cref = PointRef::Implicit(&c);
        let cf = cref.to_f64();
        let c_approx = c.construction().homogeneous::<Interval>();
        let own = t.map(|v| pts.get(v));
        let mut done = false;
        'rays: for k in 0..64 {
            let d = crate::winding::direction(k);
            let q = [0, 1, 2].map(|i| cf[i] + d[i] * reach);
            let qref = PointRef::Explicit(q);
            let s = orient3d(own[0], own[1], own[2], qref);
            if s == 0 {
                continue;
            }
            let mut candidates = Vec::new();
            bvh.for_each_on_segment(q, cf, |h| candidates.push(h));
            candidates.sort_unstable();
            let mut hits: Vec<Hit> = Vec::new();
            for h in candidates {
                if h as usize == g0 {
                    continue;
                }
                let t = rep(h as usize).map(|v| pts.get(v));
                match segment_crossing(qref, cref, t) {
                    Crossing::Through(oq) => {
                        let plane = Plane::Triangle(corners(source(h as usize)));
                        hits.push(Hit {
                            group: h,
                            q_side: oq,
                            approx: crossing_parameter(&plane, &c_approx, q),
                            plane,
                        });
                    }
                    Crossing::Misses => {}
                    Crossing::Degenerate => continue 'rays,
                }
            }
            let mut tie = false;
            let exact = c.exact();
            hits.sort_by(|x, y| {
                let o = compare_parameters(x, y, exact, q);
                if o == Ordering::Equal {
                    tie = true;
                }
                o.then(x.group.cmp(&y.group))
            });
            if tie {
                // Two faces crossed at one point: the segment passes through an edge.
                continue 'rays;
            }
            let me = comp_of_group[g0];
            let last_own = hits
                .iter()
                .rposition(|h| comp_of_group[h.group as usize] == me);
            let outer = match last_own {
                None => side(g0, s > 0),
                Some(i) => side(hits[i].group as usize, hits[i].q_side > 0),
            };
            let from = last_own.map_or(0, |i| i + 1);
            match hits[from..]
                .iter()
                .find(|h| comp_of_group[h.group as usize] != me)
            {
                None => forest.union(outer, ambient),
                // The side of that face facing c.
                Some(h) => forest.union(outer, side(h.group as usize, h.q_side < 0)),
            }
            done = true;
            break;
        }
        if !done {
            return Err(BooleanError::Internal(format!(
                "no non-degenerate nesting segment for component {c_idx}"
            )));
        }
    }
    Ok(())
}

/// Orders two crossings by their parameter along `c → q` (smaller = nearer `c`):
/// `sign(t1 − t2) = sign(A1·B2 − A2·B1) · sign(B1) · sign(B2)`, by intervals first.
fn compare_parameters(x: &Hit, y: &Hit, c: &[Dyadic; 4], q: [f64; 3]) -> Ordering {
    let ((a1, b1), (a2, b2)) = (x.approx, y.approx);
    let filtered = (a1 * b2 - a2 * b1)
        .sign()
        .zip(b1.sign())
        .zip(b2.sign())
        .map(|((d, s1), s2)| d * s1 * s2);
    let s = filtered.unwrap_or_else(|| {
        let (a1, b1) = crossing_parameter(&x.plane, c, q);
        let (a2, b2) = crossing_parameter(&y.plane, c, q);
        (a1 * b2.clone() - a2 * b1.clone()).signum() * b1.signum() * b2.signum()
    });
    s.cmp(&0)
}
