//! Conversions between pymesh's data model and [`Triangle`]: a 2D PSLG ([`Plc`]), a
//! point set or a mesh (2D, or planar 3D through a [`Frame`]), and back to a [`Mesh`].

use pymesh_core::{Domain, Mesh, Plc};

use crate::TriangleError;
use crate::triangle::{Region, Triangle, TriangleOutput};

/// An affine frame of a plane in 3D: `p = origin + x·u + y·v`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub origin: [f64; 3],
    pub u: [f64; 3],
    pub v: [f64; 3],
}

impl Frame {
    /// The frame of the plane of `points` (#P × 3, flat), if they are coplanar within
    /// 1e-9 of their bounding box diagonal.
    ///
    /// # Errors
    /// [`TriangleError::Invalid`] when the points are not coplanar, or collinear.
    pub fn of(points: &[f64]) -> Result<Frame, TriangleError> {
        let p: Vec<[f64; 3]> = points.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let o = *p
            .first()
            .ok_or_else(|| TriangleError::Invalid("no points".into()))?;
        // The farthest point from o, then the one farthest from that line.
        let a = p
            .iter()
            .copied()
            .max_by(|x, y| dot(sub(*x, o), sub(*x, o)).total_cmp(&dot(sub(*y, o), sub(*y, o))))
            .unwrap_or(o);
        let ea = sub(a, o);
        let b = p
            .iter()
            .copied()
            .max_by(|x, y| {
                let cx = cross(ea, sub(*x, o));
                let cy = cross(ea, sub(*y, o));
                dot(cx, cx).total_cmp(&dot(cy, cy))
            })
            .unwrap_or(o);
        let nrm = cross(ea, sub(b, o));
        let nl = dot(nrm, nrm).sqrt();
        if nl == 0.0 {
            return Err(TriangleError::Degenerate("the points are collinear".into()));
        }
        let nz = [nrm[0] / nl, nrm[1] / nl, nrm[2] / nl];
        let la = dot(ea, ea).sqrt();
        let u = [ea[0] / la, ea[1] / la, ea[2] / la];
        let v = cross(nz, u);
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for q in &p {
            for k in 0..3 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let diag = dot(sub(hi, lo), sub(hi, lo)).sqrt();
        if let Some(i) = p
            .iter()
            .position(|q| dot(sub(*q, o), nz).abs() > 1e-9 * diag)
        {
            return Err(TriangleError::Invalid(format!(
                "the 3D input is not planar: point {i} is {:.3e} off the plane",
                dot(sub(p[i], o), nz).abs()
            )));
        }
        Ok(Frame { origin: o, u, v })
    }

    /// Plane coordinates of a 3D point.
    pub fn to_2d(&self, q: &[f64]) -> [f64; 2] {
        let d = [
            q[0] - self.origin[0],
            q[1] - self.origin[1],
            q[2] - self.origin[2],
        ];
        [
            d[0] * self.u[0] + d[1] * self.u[1] + d[2] * self.u[2],
            d[0] * self.v[0] + d[1] * self.v[1] + d[2] * self.v[2],
        ]
    }

    /// The 3D point of plane coordinates.
    pub fn to_3d(&self, p: [f64; 2]) -> [f64; 3] {
        std::array::from_fn(|k| self.origin[k] + p[0] * self.u[k] + p[1] * self.v[k])
    }
}

/// A [`Triangle`] of a 2D PSLG (points, segments, holes, regions, markers).
///
/// # Errors
/// [`TriangleError::Invalid`] for a 3D PLC.
pub fn triangle_from_plc(plc: &Plc) -> Result<Triangle, TriangleError> {
    if plc.dim != 2 {
        return Err(TriangleError::Invalid(format!(
            "a {}D PLC is not a planar straight line graph",
            plc.dim
        )));
    }
    let pts = plc.points.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
    Ok(Triangle {
        points: pts,
        segments: plc.segments.chunks_exact(2).map(|s| [s[0], s[1]]).collect(),
        holes: plc.holes.chunks_exact(2).map(|c| [c[0], c[1]]).collect(),
        regions: plc
            .regions
            .iter()
            .map(|r| Region {
                point: [
                    r.point.first().copied().unwrap_or(0.0),
                    r.point.get(1).copied().unwrap_or(0.0),
                ],
                attribute: r.attribute,
                max_area: r.max_size.filter(|&a| a > 0.0),
            })
            .collect(),
        point_markers: plc.point_markers.clone(),
        segment_markers: plc.segment_markers.clone(),
        ..Triangle::default()
    })
}

/// A [`Triangle`] of a mesh: its vertices, and its triangles to refine (quads split);
/// a planar 3D mesh is mapped to its plane (the [`Frame`] returned maps back).
///
/// # Errors
/// [`TriangleError::Invalid`] for a non-planar 3D mesh.
pub fn triangle_from_mesh(mesh: &Mesh) -> Result<(Triangle, Option<Frame>), TriangleError> {
    let (points, frame) = if mesh.dim == 2 {
        (
            mesh.vertices
                .chunks_exact(2)
                .map(|c| [c[0], c[1]])
                .collect(),
            None,
        )
    } else if mesh.vertices.chunks_exact(3).all(|c| c[2] == 0.0) {
        (
            mesh.vertices
                .chunks_exact(3)
                .map(|c| [c[0], c[1]])
                .collect(),
            None,
        )
    } else {
        let f = Frame::of(&mesh.vertices)?;
        (
            mesh.vertices.chunks_exact(3).map(|c| f.to_2d(c)).collect(),
            Some(f),
        )
    };
    let mut triangles = Vec::new();
    for f in mesh.face_iter() {
        triangles.push([f[0], f[1], f[2]]);
        if f.len() == 4 {
            triangles.push([f[0], f[2], f[3]]);
        }
    }
    Ok((
        Triangle {
            points,
            triangles,
            ..Triangle::default()
        },
        frame,
    ))
}

/// The output as a mesh (2D, or 3D through `frame`), with attributes `region` (face),
/// `vertex_marker` (vertex), `face_edge_marker` (face × 3) where the output has them.
///
/// # Errors
/// Never in practice (the mesh is valid by construction); a [`TriangleError::Internal`]
/// if the attribute shapes disagree.
pub fn to_mesh(out: &TriangleOutput, frame: Option<&Frame>) -> Result<Mesh, TriangleError> {
    let (dim, vertices) = match frame {
        None => (2, out.vertices.iter().flat_map(|p| *p).collect()),
        Some(f) => (3, out.vertices.iter().flat_map(|p| f.to_3d(*p)).collect()),
    };
    let mut m = Mesh::empty(dim);
    m.vertices = vertices;
    m.faces = out.faces.iter().flatten().copied().collect();
    let err = |e: pymesh_core::MeshError| TriangleError::Internal(e.to_string());
    if let Some(r) = &out.regions {
        m.set_attribute("region", Domain::Face, 1, r.clone())
            .map_err(err)?;
    }
    if let Some(vm) = &out.vertex_markers {
        m.set_attribute(
            "vertex_marker",
            Domain::Vertex,
            1,
            vm.iter().map(|&x| x as f64).collect(),
        )
        .map_err(err)?;
    }
    if let Some(fm) = &out.face_edge_markers {
        m.set_attribute(
            "face_edge_marker",
            Domain::Face,
            3,
            fm.iter().flatten().map(|&x| x as f64).collect(),
        )
        .map_err(err)?;
    }
    Ok(m)
}
