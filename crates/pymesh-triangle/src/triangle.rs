//! [`Triangle`]: PyMesh's `triangle` class — its fields, its options, its outputs.

use std::collections::HashMap;

use crate::TriangleError;
use crate::angles::{SmallAngle, analyse};
use crate::cdt::{SegMap, delaunay, insert_segment, key};
use crate::domain::{DomainSpec, classify};
use crate::pred::{P2, circumcenter, min_angle_deg};
use crate::refine::{RefineParams, Refiner, V_FREE, V_INPUT};
use crate::sizing::BoundarySizing;
use crate::tri::{GHOST, NEXT, NONE, OUTSIDE, PREV, Tri};

/// A region seed (Triangle's regional attribute and area bound).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Region {
    pub point: [f64; 2],
    pub attribute: f64,
    /// Maximum triangle area inside the region (`None`: the global bound).
    pub max_area: Option<f64>,
}

/// Triangle's Delaunay algorithms; accepted for compatibility (one kernel serves all,
/// the output is the same Delaunay triangulation up to cocircular ties).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    #[default]
    DivideAndConquer,
    Sweepline,
    Incremental,
}

/// PyMesh's `triangle`: set the inputs and options, then [`Triangle::run`].
///
/// Shapes: `points` #P × 2; `segments` #S × 2 indices into `points`; `triangles` #T × 3
/// (an existing triangulation to refine when `segments` is empty); `holes` #H × 2;
/// `point_markers` #P or empty; `segment_markers` #S or empty; `max_areas` #T or empty.
#[derive(Debug, Clone)]
pub struct Triangle {
    pub points: Vec<P2>,
    pub segments: Vec<[u32; 2]>,
    pub triangles: Vec<[u32; 3]>,
    pub holes: Vec<P2>,
    pub regions: Vec<Region>,
    pub point_markers: Vec<i64>,
    pub segment_markers: Vec<i64>,
    /// Lower bound on angles, degrees (PyMesh's default 20; 0 turns quality off).
    pub min_angle: f64,
    /// Global maximum triangle area.
    pub max_area: Option<f64>,
    /// Per input triangle maximum area (≤ 0: none), when refining `triangles`.
    pub max_areas: Vec<f64>,
    /// Keep every triangle of the convex hull (Triangle's -c).
    pub keep_convex_hull: bool,
    /// Make every triangle truly Delaunay (Triangle's -D): no encroached subsegment.
    pub conforming_delaunay: bool,
    /// Whether refinement may split segments on the domain's boundary (Triangle's -Y off).
    pub split_boundary: bool,
    /// Steiner point budget (`None`: unbounded, up to an internal guard).
    pub max_num_steiner_points: Option<usize>,
    /// Holes from the winding numbers of the oriented segments (0 = hole).
    pub auto_hole_detection: bool,
    pub algorithm: Algorithm,
    /// Accepted for compatibility: libraries never print.
    pub verbosity: u8,
    /// Also compute the Voronoi diagram of the output vertices.
    pub voronoi: bool,
    /// A position-dependent area bound, applied at each triangle's centroid on top of
    /// `max_area`/`max_areas` (PyMesh's refine_triangulation.py rule).
    pub sizing: Option<std::sync::Arc<BoundarySizing>>,
}

impl Default for Triangle {
    fn default() -> Self {
        Triangle {
            points: Vec::new(),
            segments: Vec::new(),
            triangles: Vec::new(),
            holes: Vec::new(),
            regions: Vec::new(),
            point_markers: Vec::new(),
            segment_markers: Vec::new(),
            min_angle: 20.0,
            max_area: None,
            max_areas: Vec::new(),
            keep_convex_hull: false,
            conforming_delaunay: false,
            split_boundary: true,
            max_num_steiner_points: None,
            auto_hole_detection: false,
            algorithm: Algorithm::default(),
            verbosity: 0,
            voronoi: false,
            sizing: None,
        }
    }
}

/// The Voronoi diagram (PyMesh's `voronoi_vertices`, `voronoi_edges`).
///
/// Shapes: `vertices` #F × 2 (the circumcentre of output face f is vertex f); `edges`
/// #E × 2 with −1 as the second end of an infinite ray; `ray_directions` #E × 2 (the
/// outward direction of a ray, zero for finite edges); `sites` #E × 2 (the two output
/// vertices whose dual each edge is).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Voronoi {
    pub vertices: Vec<P2>,
    pub edges: Vec<[i64; 2]>,
    pub ray_directions: Vec<P2>,
    pub sites: Vec<[u32; 2]>,
}

/// What a run did (the report).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriangleInfo {
    pub num_input_points: usize,
    pub num_duplicated_points: usize,
    pub num_input_segments: usize,
    pub num_segment_crossings: usize,
    pub num_vertices: usize,
    pub num_faces: usize,
    pub num_steiner_points: usize,
    pub num_segment_splits: usize,
    /// The smallest angle of the output, degrees.
    pub min_angle: f64,
    pub num_triangles_below_min_angle: usize,
    pub num_small_angle_skips: usize,
    pub num_unrefinable: usize,
    pub steiner_cap_reached: bool,
    pub small_input_angles: Vec<SmallAngle>,
    pub num_components: usize,
    pub num_holes_removed: usize,
    pub num_regions_applied: usize,
    pub refined: bool,
}

/// The result.
///
/// Shapes: `vertices` #V × 2 (used input points in input order, then Steiner points);
/// `faces` #F × 3 counter-clockwise; `regions` #F (the regional attribute, 0 outside
/// every region) when regions were given; `vertex_markers` #V and `face_edge_markers`
/// #F × 3 (side k is the edge `(f[k], f[k+1])`; 0 for unconstrained edges) when the
/// input had markers; `source_vertex` #V (input point index, −1 for Steiner points).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriangleOutput {
    pub vertices: Vec<P2>,
    pub faces: Vec<[u32; 3]>,
    pub regions: Option<Vec<f64>>,
    pub vertex_markers: Option<Vec<i64>>,
    pub face_edge_markers: Option<Vec<[i64; 3]>>,
    pub source_vertex: Vec<i64>,
    pub voronoi: Option<Voronoi>,
    pub info: TriangleInfo,
}

const LIMIT: f64 = 1e150;

impl Triangle {
    fn validate(&self) -> Result<(), TriangleError> {
        let np = self.points.len();
        if let Some(i) = self
            .points
            .iter()
            .position(|p| !(p[0].abs() < LIMIT && p[1].abs() < LIMIT))
        {
            return Err(TriangleError::Invalid(format!(
                "point {i} has coordinate ({}, {}): not finite or beyond ±1e150",
                self.points[i][0], self.points[i][1]
            )));
        }
        for (i, s) in self.segments.iter().enumerate() {
            if s.iter().any(|&x| x as usize >= np) {
                return Err(TriangleError::Invalid(format!(
                    "segment {i} refers to point {}, but there are {np} points",
                    s.iter().max().copied().unwrap_or(0)
                )));
            }
        }
        for (i, t) in self.triangles.iter().enumerate() {
            if t.iter().any(|&x| x as usize >= np) {
                return Err(TriangleError::Invalid(format!(
                    "triangle {i} refers to a point beyond the {np} points"
                )));
            }
        }
        if !(0.0..60.0).contains(&self.min_angle) {
            return Err(TriangleError::Invalid(format!(
                "min_angle {} is outside [0, 60) degrees",
                self.min_angle
            )));
        }
        if let Some(a) = self.max_area
            && (a.is_nan() || a <= 0.0 || a.is_infinite())
        {
            return Err(TriangleError::Invalid(format!(
                "max_area {a} must be positive"
            )));
        }
        if !self.max_areas.is_empty() && self.max_areas.len() != self.triangles.len() {
            return Err(TriangleError::Invalid(format!(
                "max_areas has {} values for {} triangles",
                self.max_areas.len(),
                self.triangles.len()
            )));
        }
        if !self.point_markers.is_empty() && self.point_markers.len() != np {
            return Err(TriangleError::Invalid(
                "point_markers must have one value per point".into(),
            ));
        }
        if !self.segment_markers.is_empty() && self.segment_markers.len() != self.segments.len() {
            return Err(TriangleError::Invalid(
                "segment_markers must have one value per segment".into(),
            ));
        }
        for (k, r) in self.regions.iter().enumerate() {
            if let Some(a) = r.max_area
                && (a.is_nan() || a <= 0.0)
            {
                return Err(TriangleError::Invalid(format!(
                    "region {k}: max area {a} must be positive"
                )));
            }
        }
        Ok(())
    }

    /// Segments, regions and options actually used (refinement of `triangles` turns
    /// their boundary — or, with `max_areas`, all their edges — into segments).
    fn plan(&self) -> (Vec<[u32; 2]>, Vec<Region>, bool) {
        if !self.segments.is_empty() || self.triangles.is_empty() {
            return (
                self.segments.clone(),
                self.regions.clone(),
                self.auto_hole_detection,
            );
        }
        let mut count: HashMap<u64, i32> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *count.entry(key(a, b)).or_default() += if a < b { 1 } else { -1 };
            }
        }
        let mut segs = Vec::new();
        let mut seen = std::collections::HashSet::new();
        let all = !self.max_areas.is_empty();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let c = count[&key(a, b)];
                // With `all`, an interior edge goes in once per side, both directions:
                // its windings cancel, so the holes found from the windings are the
                // input's (one direction would flip the winding across it).
                let id = if all {
                    (a as u64) << 32 | b as u64
                } else {
                    key(a, b)
                };
                if (all || c != 0) && seen.insert(id) {
                    segs.push([a, b]);
                }
            }
        }
        let mut regions = self.regions.clone();
        if all {
            for (t, &m) in self.triangles.iter().zip(&self.max_areas) {
                let p = t.map(|i| self.points[i as usize]);
                regions.push(Region {
                    point: [
                        (p[0][0] + p[1][0] + p[2][0]) / 3.0,
                        (p[0][1] + p[1][1] + p[2][1]) / 3.0,
                    ],
                    attribute: 0.0,
                    max_area: (m > 0.0).then_some(m),
                });
            }
        }
        (segs, regions, true)
    }

    /// Triangulates (and refines) the input.
    ///
    /// # Errors
    /// [`TriangleError::Invalid`] for malformed input (indices, non-finite points, bad
    /// options), [`TriangleError::Degenerate`] when the points span no area,
    /// [`TriangleError::Internal`] on a broken invariant.
    pub fn run(&self) -> Result<TriangleOutput, TriangleError> {
        self.validate()?;
        let (segments, regions, auto) = self.plan();
        let n = self.points.len();
        let (mut tri, dup) = delaunay(self.points.clone())?;
        let mut segs = SegMap::default();
        let mut crossings_made = Vec::new();
        let mut crossings = 0;
        for (s, &[a, b]) in segments.iter().enumerate() {
            let (a, b) = (dup[a as usize], dup[b as usize]);
            crossings += insert_segment(&mut tri, &mut segs, a, b, s as u32, &mut crossings_made)?;
        }
        let mut vseg = vec![V_INPUT; tri.pts.len()];
        for v in 0..n {
            if dup[v] != v as u32 {
                vseg[v] = V_FREE;
            }
        }
        let points_only = segments.is_empty();
        let keep_hull = self.keep_convex_hull || points_only;
        let labelled: Vec<(P2, u32)> = regions
            .iter()
            .enumerate()
            .map(|(k, r)| (r.point, k as u32 + 1))
            .collect();
        let dinfo = classify(
            &mut tri,
            &mut segs,
            &DomainSpec {
                holes: &self.holes,
                regions: &labelled,
                keep_convex_hull: keep_hull,
                auto_hole_detection: auto && !points_only,
            },
        );
        let (angles, small) = analyse(&tri, &segs, &vseg, self.min_angle);
        let global = self.max_area.unwrap_or(f64::INFINITY);
        let mut max_area = vec![global];
        max_area.extend(regions.iter().map(|r| r.max_area.unwrap_or(global)));
        let any_area = max_area.iter().any(|a| a.is_finite());
        let refine =
            self.min_angle > 0.0 || any_area || self.conforming_delaunay || self.sizing.is_some();
        let mut info = TriangleInfo {
            num_input_points: n,
            num_duplicated_points: (0..n).filter(|&v| dup[v] != v as u32).count(),
            num_input_segments: self.segments.len(),
            num_segment_crossings: crossings,
            small_input_angles: small,
            num_components: dinfo.num_components,
            num_holes_removed: dinfo.num_holes_removed,
            num_regions_applied: dinfo.num_regions_applied,
            refined: refine,
            ..TriangleInfo::default()
        };
        if refine {
            let domain_area: f64 = (0..tri.v.len() as u32)
                .filter(|&t| tri.alive(t) && tri.label[t as usize] != OUTSIDE)
                .map(|t| {
                    let [a, b, c] = tri.v[t as usize].map(|x| tri.p(x));
                    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs()
                })
                .sum();
            let smallest = max_area.iter().copied().fold(f64::INFINITY, f64::min);
            let by_area = if smallest.is_finite() {
                8.0 * domain_area / smallest
            } else {
                0.0
            };
            let guard = (by_area + 200.0 * tri.pts.len() as f64 + 1e6).min(4e9) as usize;
            let params = RefineParams {
                min_angle: self.min_angle,
                max_area,
                max_steiner: self.max_num_steiner_points.unwrap_or(guard),
                split_boundary: self.split_boundary,
                split_interior: true,
                sizing: self.sizing.clone(),
            };
            let mut r = Refiner::new(&mut tri, &mut segs, &mut vseg, &angles, &params);
            r.run();
            let ri = r.info;
            info.num_steiner_points = ri.num_steiner_points;
            info.num_segment_splits = ri.num_segment_splits;
            info.num_small_angle_skips = ri.num_small_angle_skips;
            info.num_unrefinable = ri.num_unrefinable;
            info.steiner_cap_reached = ri.steiner_cap_reached;
        }
        info.num_steiner_points += crossings_made.len();
        Ok(self.output(&tri, &segs, &vseg, &regions, n, info))
    }

    fn output(
        &self,
        tri: &Tri,
        segs: &SegMap,
        vseg: &[u32],
        regions: &[Region],
        n: usize,
        mut info: TriangleInfo,
    ) -> TriangleOutput {
        let keep: Vec<u32> = (0..tri.v.len() as u32)
            .filter(|&t| tri.alive(t) && !tri.is_ghost(t) && tri.label[t as usize] != OUTSIDE)
            .collect();
        let mut vmap = vec![NONE; tri.pts.len()];
        for &t in &keep {
            for x in tri.v[t as usize] {
                vmap[x as usize] = 0;
            }
        }
        let mut vertices = Vec::new();
        let mut source_vertex = Vec::new();
        for (v, m) in vmap.iter_mut().enumerate() {
            if *m == 0 {
                *m = vertices.len() as u32;
                vertices.push(tri.pts[v]);
                source_vertex.push(if v < n { v as i64 } else { -1 });
            }
        }
        let faces: Vec<[u32; 3]> = keep
            .iter()
            .map(|&t| tri.v[t as usize].map(|x| vmap[x as usize]))
            .collect();
        let has_regions = !self.regions.is_empty();
        let region_attr = has_regions.then(|| {
            keep.iter()
                .map(|&t| {
                    let l = tri.label[t as usize] as usize;
                    if l == 0 || l > self.regions.len() {
                        0.0
                    } else {
                        regions[l - 1].attribute
                    }
                })
                .collect()
        });
        let markers = !self.point_markers.is_empty() || !self.segment_markers.is_empty();
        let seg_marker = |s: u32| -> i64 {
            if s == NONE {
                1
            } else {
                self.segment_markers.get(s as usize).copied().unwrap_or(1)
            }
        };
        let (vertex_markers, face_edge_markers) = if markers {
            let mut vm = vec![0i64; vertices.len()];
            for (v, &m) in vmap.iter().enumerate() {
                if m == NONE {
                    continue;
                }
                vm[m as usize] = match vseg[v] {
                    V_INPUT if v < n => self.point_markers.get(v).copied().unwrap_or(0),
                    V_INPUT | V_FREE => 0,
                    s => seg_marker(s),
                };
            }
            let fm = keep
                .iter()
                .map(|&t| {
                    let v = tri.v[t as usize];
                    // Face side k is (v[k], v[k+1]) = triangle side PREV[k].
                    std::array::from_fn(|k| {
                        let side = PREV[k];
                        if tri.is_cons(t, side) {
                            let (a, b) = (v[k], v[NEXT[k]]);
                            seg_marker(segs.map.get(&key(a, b)).map_or(NONE, |e| e.seg))
                        } else {
                            0
                        }
                    })
                })
                .collect();
            (Some(vm), Some(fm))
        } else {
            (None, None)
        };
        let mut min_angle = f64::INFINITY;
        let mut below = 0;
        for f in &faces {
            let a = min_angle_deg(
                vertices[f[0] as usize],
                vertices[f[1] as usize],
                vertices[f[2] as usize],
            );
            min_angle = min_angle.min(a);
            if a < self.min_angle {
                below += 1;
            }
        }
        info.min_angle = if faces.is_empty() { 0.0 } else { min_angle };
        info.num_triangles_below_min_angle = below;
        info.num_vertices = vertices.len();
        info.num_faces = faces.len();
        for a in &mut info.small_input_angles {
            a.vertex = vmap[a.vertex as usize];
        }
        info.small_input_angles.retain(|a| a.vertex != NONE);
        let voronoi = self.voronoi.then(|| voronoi(tri, &keep, &vmap));
        TriangleOutput {
            vertices,
            faces,
            regions: region_attr,
            vertex_markers,
            face_edge_markers,
            source_vertex,
            voronoi,
            info,
        }
    }
}

/// The dual of the kept triangles: circumcentres joined across shared edges, rays
/// across the domain's boundary edges.
fn voronoi(tri: &Tri, keep: &[u32], vmap: &[u32]) -> Voronoi {
    let mut face_of = HashMap::with_capacity(keep.len());
    for (f, &t) in keep.iter().enumerate() {
        face_of.insert(t, f as i64);
    }
    let mut vd = Voronoi::default();
    for &t in keep {
        let [a, b, c] = tri.v[t as usize].map(|x| tri.p(x));
        vd.vertices.push(circumcenter(a, b, c));
    }
    for (f, &t) in keep.iter().enumerate() {
        for i in 0..3 {
            let (u, w) = tri.edge(t, i);
            let nb = tri.n[t as usize][i];
            let sites = [vmap[u as usize], vmap[w as usize]];
            match face_of.get(&nb) {
                Some(&g) if g > f as i64 => {
                    vd.edges.push([f as i64, g]);
                    vd.ray_directions.push([0.0, 0.0]);
                    vd.sites.push(sites);
                }
                Some(_) => {}
                None => {
                    let (pu, pw) = (tri.p(u), tri.p(w));
                    debug_assert!(u != GHOST && w != GHOST);
                    // Outward: to the right of u → w.
                    let (dx, dy) = (pw[0] - pu[0], pw[1] - pu[1]);
                    let l = (dx * dx + dy * dy).sqrt();
                    vd.edges.push([f as i64, -1]);
                    vd.ray_directions.push([dy / l, -dx / l]);
                    vd.sites.push(sites);
                }
            }
        }
    }
    vd
}
