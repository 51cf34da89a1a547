//! The domain: which triangles of the constrained triangulation are kept, and their
//! regions. Triangles are grouped into the components that segments bound; the
//! component touching the hull through unconstrained edges is the exterior (removed
//! unless the convex hull is kept), hole seeds remove theirs, region seeds label theirs
//! (Triangle's semantics: a seed "eats" outwards until it meets segments). With
//! automatic hole detection a component is kept when its winding number — counted
//! across the oriented segments from 0 outside — is not 0.

use crate::cdt::{SegEdge, SegMap, key};
use crate::pred::P2;
use crate::tri::{GHOST, Loc, NONE, OUTSIDE, Tri};

/// What the domain step is told.
pub struct DomainSpec<'a> {
    pub holes: &'a [P2],
    /// Seed point and label (region index + 1).
    pub regions: &'a [(P2, u32)],
    pub keep_convex_hull: bool,
    pub auto_hole_detection: bool,
}

/// What it did.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct DomainInfo {
    pub num_components: usize,
    pub num_holes_removed: usize,
    pub num_regions_applied: usize,
}

/// Labels every triangle: [`OUTSIDE`], 0 (domain, no region) or a region label.
pub fn classify(tri: &mut Tri, segs: &mut SegMap, spec: &DomainSpec) -> DomainInfo {
    let nt = tri.v.len();
    let mut comp = vec![NONE; nt];
    let mut ncomp = 0u32;
    let mut exterior = NONE;
    let mut stack = Vec::new();
    for s in 0..nt as u32 {
        if !tri.alive(s) || comp[s as usize] != NONE {
            continue;
        }
        comp[s as usize] = ncomp;
        stack.push(s);
        while let Some(t) = stack.pop() {
            if tri.is_ghost(t) {
                exterior = ncomp;
            }
            for i in 0..3 {
                let nb = tri.n[t as usize][i];
                if !tri.is_cons(t, i) && comp[nb as usize] == NONE {
                    comp[nb as usize] = ncomp;
                    stack.push(nb);
                }
            }
        }
        ncomp += 1;
    }
    let mut removed = vec![false; ncomp as usize];
    let mut info = DomainInfo {
        num_components: ncomp as usize - usize::from(exterior != NONE),
        ..DomainInfo::default()
    };
    if spec.auto_hole_detection {
        let wind = winding(tri, segs, &comp, ncomp, exterior);
        for c in 0..ncomp as usize {
            if wind[c] == 0 && c as u32 != exterior {
                removed[c] = true;
                info.num_holes_removed += 1;
            }
        }
    }
    if exterior != NONE {
        removed[exterior as usize] = !spec.keep_convex_hull;
    }
    let mut hint = tri.hint;
    let mut comp_of = |tri: &mut Tri, p: P2| -> Option<u32> {
        let t = match tri.locate(p, hint, 10 * nt + 100)? {
            Loc::Inside(t) | Loc::OnEdge(t, _) => t,
            Loc::OnVertex(v) => tri.vtri[v as usize],
            Loc::Outside(_) => return None,
        };
        hint = t;
        Some(comp[t as usize])
    };
    for &h in spec.holes {
        if let Some(c) = comp_of(tri, h)
            && !removed[c as usize]
        {
            removed[c as usize] = true;
            info.num_holes_removed += 1;
        }
    }
    let mut region = vec![0u32; ncomp as usize];
    for &(p, label) in spec.regions {
        if let Some(c) = comp_of(tri, p)
            && !removed[c as usize]
        {
            region[c as usize] = label;
            info.num_regions_applied += 1;
        }
    }
    for t in 0..nt as u32 {
        if !tri.alive(t) {
            continue;
        }
        let c = comp[t as usize] as usize;
        tri.label[t as usize] = if tri.is_ghost(t) || removed[c] {
            OUTSIDE
        } else {
            region[c]
        };
    }
    if spec.keep_convex_hull {
        // Triangle's -c: the hull is enclosed by segments.
        for t in 0..nt as u32 {
            if tri.alive(t) && tri.is_ghost(t) && !tri.is_cons(t, 2) {
                let (u, w) = tri.edge(t, 2);
                tri.constrain(t, 2, true);
                segs.map
                    .entry(key(u, w))
                    .or_insert(SegEdge { seg: NONE, wind: 0 });
            }
        }
    }
    info
}

/// Winding number of each component: 0 for the exterior, changing across segments.
fn winding(tri: &Tri, segs: &SegMap, comp: &[u32], ncomp: u32, exterior: u32) -> Vec<i32> {
    // Component adjacency through constrained edges, with the change in winding.
    let mut wind = vec![i32::MIN; ncomp as usize];
    let mut adj: Vec<Vec<(u32, i32)>> = vec![Vec::new(); ncomp as usize];
    for t in 0..tri.v.len() as u32 {
        if !tri.alive(t) {
            continue;
        }
        for i in 0..3 {
            if !tri.is_cons(t, i) {
                continue;
            }
            let (u, w) = tri.edge(t, i);
            if u == GHOST || w == GHOST {
                continue;
            }
            let nb = tri.n[t as usize][i];
            let (a, b) = (comp[t as usize], comp[nb as usize]);
            adj[a as usize].push((b, segs.crossing(u, w)));
        }
    }
    let mut queue = std::collections::VecDeque::new();
    let start = if exterior == NONE { 0 } else { exterior };
    for s in std::iter::once(start).chain(0..ncomp) {
        if wind[s as usize] != i32::MIN {
            continue;
        }
        wind[s as usize] = 0;
        queue.push_back(s);
        while let Some(c) = queue.pop_front() {
            for &(d, delta) in &adj[c as usize] {
                if wind[d as usize] == i32::MIN {
                    wind[d as usize] = wind[c as usize] + delta;
                    queue.push_back(d);
                }
            }
        }
    }
    wind
}
