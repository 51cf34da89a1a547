//! The input angles: where segments meet, at what angles (for the concentric shells and
//! the small-angle rules of [`crate::refine`], and for the report).

use crate::cdt::{SegMap, key};
use crate::refine::{Angles, V_INPUT};
use crate::tri::{GHOST, NEXT, NONE, Tri};

/// An input angle below the requested minimum.
#[derive(Debug, Clone, PartialEq)]
pub struct SmallAngle {
    /// The triangulation vertex at the apex.
    pub vertex: u32,
    /// The apex's coordinates.
    pub point: [f64; 2],
    /// The angle between the two segments, degrees.
    pub angle: f64,
}

/// Angles between angularly consecutive segments at every input vertex; those under
/// `report_below` degrees are listed.
pub fn analyse(
    tri: &Tri,
    segs: &SegMap,
    vseg: &[u32],
    report_below: f64,
) -> (Angles, Vec<SmallAngle>) {
    let mut out = Angles::default();
    let mut small = Vec::new();
    let mut ends: Vec<u32> = segs
        .map
        .keys()
        .flat_map(|&k| [(k >> 32) as u32, k as u32])
        .collect();
    ends.sort_unstable();
    ends.dedup();
    for v in ends {
        if vseg[v as usize] != V_INPUT || tri.vtri[v as usize] == NONE {
            continue;
        }
        // Constrained edges about v: (direction angle, segment).
        let mut dirs: Vec<(f64, u32)> = Vec::new();
        let t0 = tri.vtri[v as usize];
        let mut t = t0;
        for _ in 0..1_000_000 {
            let vv = tri.v[t as usize];
            let Some(i) = (0..3).find(|&k| vv[k] == v) else {
                break;
            };
            // Side opposite vv[NEXT[i]] is (vv[PREV[i]], v): the edge v–y.
            let s = NEXT[i];
            let y = vv[crate::tri::PREV[i]];
            if y != GHOST && tri.is_cons(t, s) {
                let (p, q) = (tri.p(v), tri.p(y));
                let seg = segs.map.get(&key(v, y)).map_or(NONE, |e| e.seg);
                dirs.push(((q[1] - p[1]).atan2(q[0] - p[0]), seg));
            }
            t = tri.n[t as usize][s];
            if t == t0 {
                break;
            }
        }
        if dirs.is_empty() {
            continue;
        }
        dirs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let inc: Vec<u32> = {
            let mut s: Vec<u32> = dirs.iter().map(|d| d.1).filter(|&s| s != NONE).collect();
            s.sort_unstable();
            s.dedup();
            s
        };
        out.incident.insert(v, inc);
        if dirs.len() < 2 {
            continue;
        }
        for k in 0..dirs.len() {
            let (a, sa) = dirs[k];
            let (b, sb) = dirs[(k + 1) % dirs.len()];
            let mut d = (b - a).to_degrees();
            if d <= 0.0 {
                d += 360.0;
            }
            if d < 90.0 {
                out.shell.insert(v);
            }
            if d < 60.0 && sa != sb && sa != NONE && sb != NONE {
                out.acute
                    .entry((sa.min(sb), sa.max(sb)))
                    .or_default()
                    .push(v);
                out.cluster.insert(sa);
                out.cluster.insert(sb);
            }
            if d < report_below {
                small.push(SmallAngle {
                    vertex: v,
                    point: tri.p(v),
                    angle: d,
                });
            }
        }
    }
    (out, small)
}
