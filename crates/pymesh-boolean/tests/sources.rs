//! Every face of an arrangement lies exactly in the plane of its source face (and is
//! oriented like it), and a boolean's `source` / `source_face` name that face.

mod common;
use common::*;
use pymesh_boolean::resolve::arrange;
use pymesh_boolean::{BooleanOp, Prepared, boolean};
use pymesh_predicates::PointRef;
use pymesh_predicates::implicit::orient3d;

fn check_arrangement(m: &pymesh_core::Mesh) {
    let prep = Prepared::new(m).unwrap();
    let arr = arrange(&prep).unwrap();
    for (f, t) in arr.faces.iter().enumerate() {
        let src = prep.faces[arr.sources[f] as usize]
            .map(|v| PointRef::Explicit(prep.points[v as usize]));
        for &v in t {
            assert_eq!(
                orient3d(src[0], src[1], src[2], arr.points.get(v)),
                0,
                "face {f} off its source plane"
            );
        }
    }
}

#[test]
fn arrangement_faces_lie_in_their_source_planes() {
    let a = icosphere(1.0, [0.0; 3], 3);
    let b = icosphere(1.0, [0.3, 0.2, 0.1], 3);
    check_arrangement(&merge(&[&a, &b]));
    let c = cube([-1.0; 3], [1.0; 3]);
    check_arrangement(&merge(&[&c, &map(&c, rotate([1.0, 2.0, 3.0], 0.7))]));
    check_arrangement(&merge(&[&c, &cube([0.0, 0.0, -1.0], [2.0, 2.0, 1.0])]));
}

#[test]
fn boolean_sources_name_the_supporting_face() {
    let a = icosphere(1.0, [0.0; 3], 2);
    let b = map(&cube([-0.6; 3], [0.6; 3]), rotate([1.0, 1.0, 0.0], 0.3));
    let nfa = a.num_faces();
    for op in [
        BooleanOp::Union,
        BooleanOp::Intersection,
        BooleanOp::Difference,
        BooleanOp::SymmetricDifference,
    ] {
        let (m, _) = boolean(&a, &b, op).unwrap();
        let src = &m.attribute("source").unwrap().values;
        let sf = &m.attribute("source_face").unwrap().values;
        for (k, f) in m.face_iter().enumerate() {
            let s = sf[k] as usize;
            assert_eq!(src[k], if s < nfa { 0.0 } else { 1.0 });
            let (mesh, local) = if s < nfa { (&a, s) } else { (&b, s - nfa) };
            let c = [0, 1, 2].map(|i| mesh.point3(mesh.face(local)[i] as usize));
            // Rounded output vertices: within rounding of the source plane.
            let n = {
                let u = [0, 1, 2].map(|i| c[1][i] - c[0][i]);
                let v = [0, 1, 2].map(|i| c[2][i] - c[0][i]);
                [
                    u[1] * v[2] - u[2] * v[1],
                    u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0],
                ]
            };
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            for &v in f {
                let p = m.point3(v as usize);
                let d = (0..3).map(|i| n[i] * (p[i] - c[0][i])).sum::<f64>() / len;
                assert!(
                    d.abs() < 1e-14,
                    "{op:?}: face {k} is {d:e} off its source plane"
                );
            }
        }
    }
}
