//! Winding numbers of the cells of an arrangement, per operand.
//!
//! Identical output triangles (coplanar overlaps, one per source face) form one
//! *group*; groups joined by edges that exactly two groups use form *patches*, across
//! which the cells on either side do not change. For each patch one exact ray decides
//! everything: a segment from a point far outside the mesh (winding number 0 for every
//! operand) to the centroid of one of its triangles, counting signed crossings of the
//! input triangles (the arrangement subdivides them, so they bound the same cells) with
//! exact predicates; a segment that grazes an edge, a vertex or a plane is replaced by
//! one in another direction. The winding numbers then propagate over the patch. This
//! is Zhou et al. 2016's labelling, with rays in place of their cell propagation.

use crate::BooleanError;
use crate::resolve::Arrangement;
use pymesh_predicates::implicit::orient3d;
use pymesh_predicates::{Construction, ImplicitPoint, PointRef};
use rayon::prelude::*;

/// Winding numbers on both sides of every group.
pub struct Labels {
    /// Faces of the arrangement per group (first = the group's representative), in
    /// order of their representatives: group `g` is `members[start[g]..start[g + 1]]`.
    pub start: Vec<u32>,
    pub members: Vec<u32>,
    /// Per group, flat (`num_operands` per group): winding numbers on the side the
    /// representative's normal points to, then on the other side.
    front: Vec<i32>,
    back: Vec<i32>,
    num_operands: usize,
    /// Per group: its patch (patches numbered by their first group) and whether the
    /// group is oriented against the patch's first group.
    pub patch: Vec<u32>,
    pub flip: Vec<bool>,
    pub num_patches: usize,
}

/// Fixed, irregular ray directions (tried in turn when a ray is degenerate).
pub(crate) fn direction(k: usize) -> [f64; 3] {
    let g = 0.618_033_988_749_894_9_f64;
    let a = (k as f64 + 1.0) * g * std::f64::consts::TAU;
    let z = 1.0 - 2.0 * ((k as f64 * g + 0.377_123) % 1.0);
    let r = (1.0 - z * z).max(0.0).sqrt();
    [r * a.cos(), r * a.sin(), z]
}

/// How the segment `q → c` (`c` on a face of its own) meets another triangle.
pub(crate) enum Crossing {
    /// Through the triangle's interior; the sign of `q` against its plane.
    Through(i8),
    Misses,
    /// Through an edge or a vertex, or ending in the plane: cast another segment.
    Degenerate,
}

/// Classifies `q → c` against triangle `t`, exactly. A plane through `c` is not
/// crossed (faces meet only along edges, so the triangle does not contain `c`).
pub(crate) fn segment_crossing(q: PointRef, c: PointRef, t: [PointRef; 3]) -> Crossing {
    let [h0, h1, h2] = t;
    let oq = orient3d(h0, h1, h2, q);
    if oq == 0 {
        return Crossing::Degenerate;
    }
    let oc = orient3d(h0, h1, h2, c);
    if oc == 0 || oq == oc {
        return Crossing::Misses;
    }
    let e = [
        orient3d(q, c, h0, h1),
        orient3d(q, c, h1, h2),
        orient3d(q, c, h2, h0),
    ];
    let pos = e.iter().filter(|&&x| x > 0).count();
    let neg = e.iter().filter(|&&x| x < 0).count();
    if pos == 3 || neg == 3 {
        Crossing::Through(oq)
    } else if pos == 0 || neg == 0 {
        Crossing::Degenerate
    } else {
        Crossing::Misses
    }
}

/// Union–find with the parity of each element relative to its root.
struct ParityForest {
    parent: Vec<u32>,
    parity: Vec<bool>,
}

impl ParityForest {
    fn new(n: usize) -> Self {
        ParityForest {
            parent: (0..n as u32).collect(),
            parity: vec![false; n],
        }
    }

    fn find(&mut self, x: u32) -> (u32, bool) {
        let mut path = Vec::new();
        let mut r = x;
        while self.parent[r as usize] != r {
            path.push(r);
            r = self.parent[r as usize];
        }
        // Compress: parities accumulate from the root down.
        let mut acc = false;
        for &p in path.iter().rev() {
            acc ^= self.parity[p as usize];
            self.parity[p as usize] = acc;
            self.parent[p as usize] = r;
        }
        (
            r,
            if x == r {
                false
            } else {
                self.parity[x as usize]
            },
        )
    }

    /// Joins `a` and `b` with `b`'s orientation = `a`'s XOR `flipped`.
    fn union(&mut self, a: u32, b: u32, flipped: bool) {
        let (ra, pa) = self.find(a);
        let (rb, pb) = self.find(b);
        if ra == rb {
            return;
        }
        // Smaller root wins, so roots are the minimal members.
        let (root, child, p) = if ra < rb {
            (ra, rb, pa ^ pb ^ flipped)
        } else {
            (rb, ra, pa ^ pb ^ flipped)
        };
        self.parent[child as usize] = root;
        self.parity[child as usize] = p;
    }
}

/// Labels the cells of `arr`; `operand[f]` is the operand of prepared face `f`.
pub fn label(
    arr: &Arrangement,
    operand: &[u32],
    num_operands: usize,
) -> Result<Labels, BooleanError> {
    let faces = &arr.faces;
    let pts = &arr.points;
    let prep = arr.prepared;
    // Groups of identical triangles: only pieces of coplanar clusters can have copies;
    // they are grouped by sorting their vertex sets, every other face is alone.
    let mut keyed: Vec<([u32; 3], u32)> = arr
        .coplanar_pieces
        .iter()
        .map(|&f| {
            let mut k = faces[f as usize];
            k.sort_unstable();
            (k, f)
        })
        .collect();
    keyed.sort_unstable();
    // The first face of each multi-face group and its other members.
    let mut extra: Vec<(u32, Vec<u32>)> = Vec::new();
    let mut absorbed = vec![false; faces.len()];
    let mut i = 0;
    while i < keyed.len() {
        let mut j = i + 1;
        while j < keyed.len() && keyed[j].0 == keyed[i].0 {
            j += 1;
        }
        if j - i > 1 {
            for &(_, f) in &keyed[i + 1..j] {
                absorbed[f as usize] = true;
            }
            extra.push((
                keyed[i].1,
                keyed[i + 1..j].iter().map(|&(_, f)| f).collect(),
            ));
        }
        i = j;
    }
    extra.sort_unstable();
    let mut start = Vec::with_capacity(faces.len() + 1);
    let mut members = Vec::with_capacity(faces.len());
    let mut e = 0;
    for f in 0..faces.len() as u32 {
        if absorbed[f as usize] {
            continue;
        }
        start.push(members.len() as u32);
        members.push(f);
        if e < extra.len() && extra[e].0 == f {
            members.extend_from_slice(&extra[e].1);
            e += 1;
        }
    }
    start.push(members.len() as u32);
    let ng = start.len() - 1;
    let group = |g: usize| &members[start[g] as usize..start[g + 1] as usize];
    let op_of = |f: u32| operand[arr.sources[f as usize] as usize];
    let same_way = |g: usize, f: u32| -> bool {
        let r = faces[group(g)[0] as usize];
        let t = faces[f as usize];
        (0..3).any(|i| t[i] == r[0] && t[(i + 1) % 3] == r[1])
    };
    // Jump of the winding numbers from the front of the representative to its back.
    let jump = |g: usize| -> Vec<i32> {
        let mut j = vec![0i32; num_operands];
        for &f in group(g) {
            j[op_of(f) as usize] += if same_way(g, f) { 1 } else { -1 };
        }
        j
    };
    // Patches: an edge used by exactly two groups joins them (consistently oriented
    // when they use it in opposite directions). The groups around each vertex, by a
    // counting sort, find each edge's users without sorting the edges.
    let nverts = pts.len();
    let mut count = vec![0u32; nverts + 1];
    for g in 0..ng {
        for &v in &faces[group(g)[0] as usize] {
            count[v as usize + 1] += 1;
        }
    }
    for v in 0..nverts {
        count[v + 1] += count[v];
    }
    let mut fill = count.clone();
    let mut around = vec![0u32; count[nverts] as usize];
    for g in 0..ng {
        for &v in &faces[group(g)[0] as usize] {
            around[fill[v as usize] as usize] = g as u32;
            fill[v as usize] += 1;
        }
    }
    let mut forest = ParityForest::new(ng);
    for g in 0..ng {
        let r = faces[group(g)[0] as usize];
        for i in 0..3 {
            let (a, b) = (r[i], r[(i + 1) % 3]);
            // The other groups with both a and b (each edge handled from its lower group).
            let mut users = 0;
            let mut other = (u32::MAX, false);
            for &h in &around[count[a as usize] as usize..count[a as usize + 1] as usize] {
                if h as usize == g {
                    continue;
                }
                let t = faces[group(h as usize)[0] as usize];
                if let Some(k) = (0..3).find(|&k| t[k] == b)
                    && t.contains(&a)
                {
                    users += 1;
                    // h uses the edge a → b when a precedes b in its cycle.
                    other = (h, t[(k + 2) % 3] == a);
                }
            }
            if users == 1 && other.0 > g as u32 {
                forest.union(g as u32, other.0, other.1);
            }
        }
    }
    let mut root = vec![0u32; ng];
    let mut flip = vec![false; ng];
    for g in 0..ng as u32 {
        let (r, p) = forest.find(g);
        root[g as usize] = r;
        flip[g as usize] = p;
    }
    // One ray per patch (its root, the patch's first group), in parallel.
    let roots: Vec<u32> = (0..ng as u32).filter(|&g| root[g as usize] == g).collect();
    let bvh = prep.bvh();
    let scene = bvh
        .boxes()
        .iter()
        .fold(crate::bvh::Aabb::EMPTY, |b, x| b.union(x));
    // Far enough that q = c + reach·d (|d| = 1) is outside the scene's box: some
    // |d_k| ≥ 1/√3, so |q_k| ≥ 8M/√3 − M > M for M ≥ every |coordinate|.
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
    let fronts: Vec<Result<Vec<i32>, BooleanError>> = roots
        .par_iter()
        .map(|&g| {
            let g = g as usize;
            let rep = group(g)[0];
            let t = faces[rep as usize];
            let c = ImplicitPoint::new(Construction::Centroid(Box::new(
                t.map(|v| pts.get(v).construction()),
            )))
            .ok_or_else(|| BooleanError::Internal("degenerate centroid".into()))?;
            let cref = PointRef::Implicit(&c);
            let corners = t.map(|v| pts.get(v));
            let cf = cref.to_f64();
            // The input faces that contain c: the sources of the group.
            let mut own: Vec<u32> = group(g).iter().map(|&f| arr.sources[f as usize]).collect();
            own.sort_unstable();
            'rays: for k in 0..64 {
                let d = direction(k);
                let q = [0, 1, 2].map(|i| cf[i] + d[i] * reach);
                let qref = PointRef::Explicit(q);
                let s = orient3d(corners[0], corners[1], corners[2], qref);
                if s == 0 {
                    continue;
                }
                let mut w = vec![0i32; num_operands];
                let mut hits = Vec::new();
                bvh.for_each_on_segment(q, cf, |h| hits.push(h));
                hits.sort_unstable();
                for h in hits {
                    if own.binary_search(&h).is_ok() {
                        continue;
                    }
                    let [h0, h1, h2] =
                        prep.faces[h as usize].map(|v| PointRef::Explicit(prep.points[v as usize]));
                    match segment_crossing(qref, cref, [h0, h1, h2]) {
                        // Front to back enters the operand's solid.
                        Crossing::Through(oq) => {
                            w[operand[h as usize] as usize] += if oq > 0 { 1 } else { -1 }
                        }
                        Crossing::Misses => {}
                        // Through an edge, a vertex or the plane: another direction.
                        Crossing::Degenerate => continue 'rays,
                    }
                }
                // Arrived on the side of the representative where q is.
                if s > 0 {
                    return Ok(w);
                }
                let j = jump(g);
                return Ok(w.iter().zip(&j).map(|(a, b)| a - b).collect());
            }
            Err(BooleanError::Internal("no non-degenerate ray found".into()))
        })
        .collect();
    // Each patch's (front, back) of its root, by the root's rank among the roots.
    let mut rank = vec![u32::MAX; ng];
    for (k, &g) in roots.iter().enumerate() {
        rank[g as usize] = k as u32;
    }
    let mut patch: Vec<(Vec<i32>, Vec<i32>)> = Vec::with_capacity(roots.len());
    for (&g, f0) in roots.iter().zip(fronts) {
        let f0 = f0?;
        let b0: Vec<i32> = f0
            .iter()
            .zip(jump(g as usize))
            .map(|(a, b)| a + b)
            .collect();
        patch.push((f0, b0));
    }
    let k = num_operands;
    let mut front = vec![0i32; ng * k];
    let mut back = vec![0i32; ng * k];
    front
        .par_chunks_mut(k.max(1))
        .zip(back.par_chunks_mut(k.max(1)))
        .enumerate()
        .for_each(|(g, (fr, bk))| {
            let (f0, b0) = &patch[rank[root[g] as usize] as usize];
            fr.copy_from_slice(if flip[g] { b0 } else { f0 });
            for ((b, f), j) in bk.iter_mut().zip(fr.iter()).zip(jump(g)) {
                *b = f + j;
            }
        });
    let patch = root.iter().map(|&r| rank[r as usize]).collect();
    Ok(Labels {
        start,
        members,
        front,
        back,
        num_operands: k,
        patch,
        flip,
        num_patches: roots.len(),
    })
}

impl Labels {
    /// The faces of group `g`.
    pub fn group(&self, g: usize) -> &[u32] {
        &self.members[self.start[g] as usize..self.start[g + 1] as usize]
    }

    pub fn num_groups(&self) -> usize {
        self.start.len() - 1
    }

    /// Winding numbers (one per operand) in front of group `g`'s representative.
    pub fn front(&self, g: usize) -> &[i32] {
        &self.front[g * self.num_operands..(g + 1) * self.num_operands]
    }

    /// Winding numbers behind group `g`'s representative.
    pub fn back(&self, g: usize) -> &[i32] {
        &self.back[g * self.num_operands..(g + 1) * self.num_operands]
    }
}
