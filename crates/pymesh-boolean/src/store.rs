//! The arrangement's points: the input positions, then the implicit points, each
//! stored once.
//!
//! A point is looked up first by how it was made ([`PointKey`]); two different
//! constructions of one point (the same crossing seen from two triangles through
//! different planes) are merged by an exact comparison among the points whose
//! enclosures share a grid cell, so every point has exactly one id.

use pymesh_predicates::implicit::same_point;
use pymesh_predicates::{Construction, ImplicitPoint, Plane, PointRef};
use std::collections::HashMap;

/// A plane of the arrangement, by the input elements that span it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PlaneKey {
    /// The plane of a face.
    Face(u32),
    /// The plane through edge `(a, b)` parallel to axis `axis`.
    EdgeAxis(u32, u32, u8),
}

/// How a point is made, by input ids.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PointKey {
    Vertex(u32),
    EdgeFace(u32, u32, u32),
    ThreePlanes([PlaneKey; 3]),
}

/// The point store.
pub struct Points<'a> {
    explicit: &'a [[f64; 3]],
    faces: &'a [[u32; 3]],
    implicit: Vec<ImplicitPoint>,
    /// For each implicit point, its coordinates when they are exactly doubles (an
    /// axis-aligned cut of input doubles, say): it is then used as an explicit point,
    /// so every predicate on it takes the fast path.
    snapped: Vec<Option<[f64; 3]>>,
    by_key: HashMap<PointKey, u32>,
    grid: HashMap<[i64; 3], Vec<u32>>,
    cell: f64,
    in_grid: Vec<bool>,
}

impl<'a> Points<'a> {
    /// A store over the input positions and faces (ids `0..explicit.len()` are the
    /// positions).
    pub fn new(explicit: &'a [[f64; 3]], faces: &'a [[u32; 3]]) -> Self {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in explicit {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let diag = (0..3).map(|k| (hi[k] - lo[k]).max(0.0)).fold(0.0, f64::max);
        // Far wider than any enclosure the filter makes (a few ulps), so a point
        // usually falls in one cell.
        let cell = if diag > 0.0 && diag.is_finite() {
            diag * (2f64).powi(-20)
        } else {
            1.0
        };
        Points {
            explicit,
            faces,
            implicit: Vec::new(),
            snapped: Vec::new(),
            by_key: HashMap::new(),
            grid: HashMap::new(),
            cell,
            in_grid: vec![false; explicit.len()],
        }
    }

    pub fn len(&self) -> usize {
        self.explicit.len() + self.implicit.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Point `id`.
    #[inline]
    pub fn get(&self, id: u32) -> PointRef<'_> {
        let n = self.explicit.len();
        if (id as usize) < n {
            PointRef::Explicit(self.explicit[id as usize])
        } else if let Some(p) = self.snapped[id as usize - n] {
            PointRef::Explicit(p)
        } else {
            PointRef::Implicit(&self.implicit[id as usize - n])
        }
    }

    /// Whether point `id` has exactly double coordinates (an input position, or a
    /// constructed point that happens to be one): it needs no rounding.
    #[inline]
    pub fn is_explicit(&self, id: u32) -> bool {
        let n = self.explicit.len();
        (id as usize) < n || self.snapped[id as usize - n].is_some()
    }

    /// Whether `id` is an input position (not a constructed point).
    #[inline]
    pub fn is_input(&self, id: u32) -> bool {
        (id as usize) < self.explicit.len()
    }

    /// The plane a key names.
    pub fn plane(&self, key: PlaneKey) -> Plane {
        match key {
            PlaneKey::Face(f) => {
                Plane::Triangle(self.faces[f as usize].map(|v| self.explicit[v as usize]))
            }
            PlaneKey::EdgeAxis(a, b, k) => {
                Plane::EdgeAxis([self.explicit[a as usize], self.explicit[b as usize]], k)
            }
        }
    }

    fn construction(&self, key: PointKey) -> Construction {
        match key {
            PointKey::Vertex(v) => Construction::Explicit(self.explicit[v as usize]),
            PointKey::EdgeFace(a, b, f) => Construction::LinePlane {
                p: self.explicit[a as usize],
                q: self.explicit[b as usize],
                plane: self.plane(PlaneKey::Face(f)),
            },
            PointKey::ThreePlanes(p) => Construction::ThreePlanes(p.map(|k| self.plane(k))),
        }
    }

    /// Grid cells overlapped by a box.
    fn cells(&self, lo: [f64; 3], hi: [f64; 3]) -> Vec<[i64; 3]> {
        let c = |x: f64| (x / self.cell).floor() as i64;
        let mut out = Vec::new();
        for x in c(lo[0])..=c(hi[0]) {
            for y in c(lo[1])..=c(hi[1]) {
                for z in c(lo[2])..=c(hi[2]) {
                    out.push([x, y, z]);
                }
            }
        }
        out
    }

    /// A box around the point, narrow enough to touch at most a few cells.
    fn enclosure(&self, p: &PointRef) -> ([f64; 3], [f64; 3]) {
        if let PointRef::Implicit(q) = p
            && let Some(a) = q.approx()
            && a.iter().all(|i| i.hi - i.lo < self.cell)
        {
            return (a.map(|i| i.lo), a.map(|i| i.hi));
        }
        let r = p.to_f64();
        (r.map(f64::next_down), r.map(f64::next_up))
    }

    fn add_to_grid(&mut self, id: u32) {
        let p = self.get(id);
        let (lo, hi) = self.enclosure(&p);
        for c in self.cells(lo, hi) {
            self.grid.entry(c).or_default().push(id);
        }
    }

    fn find(&self, p: PointRef) -> Option<u32> {
        let (lo, hi) = self.enclosure(&p);
        for c in self.cells(lo, hi) {
            if let Some(ids) = self.grid.get(&c) {
                for &id in ids {
                    if same_point(self.get(id), p) {
                        return Some(id);
                    }
                }
            }
        }
        None
    }

    /// The id of the point made by `key`, adding it if it is new.
    ///
    /// Input positions must all be interned (by `PointKey::Vertex`) before any
    /// implicit point they could coincide with.
    pub fn intern(&mut self, key: PointKey) -> u32 {
        if let PointKey::Vertex(v) = key {
            if !self.in_grid[v as usize] {
                self.in_grid[v as usize] = true;
                self.add_to_grid(v);
            }
            return v;
        }
        if let Some(&id) = self.by_key.get(&key) {
            return id;
        }
        let id = match ImplicitPoint::new(self.construction(key)) {
            None => u32::MAX,
            Some(q) => match self.find(PointRef::Implicit(&q)) {
                Some(id) => id,
                None => {
                    self.snapped.push(exactly_doubles(&q));
                    self.implicit.push(q);
                    let id = (self.len() - 1) as u32;
                    self.add_to_grid(id);
                    id
                }
            },
        };
        self.by_key.insert(key, id);
        id
    }
}

/// The point's coordinates, when they are exactly doubles.
fn exactly_doubles(q: &ImplicitPoint) -> Option<[f64; 3]> {
    let h = q.exact();
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let f = h[k].ratio_to_f64(&h[3])?;
        let back = pymesh_predicates::Dyadic::from_f64(f)? * h[3].clone();
        if back != h[k] {
            return None;
        }
        *o = f + 0.0;
    }
    Some(out)
}
