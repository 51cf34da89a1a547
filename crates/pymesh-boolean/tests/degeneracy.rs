//! The degeneracy suite: every boolean of every configuration gives a valid output —
//! closed, consistently oriented, without self-intersection — and volumes that obey
//! inclusion–exclusion. No tolerance parameter exists to tune.

mod common;
use common::*;
use pymesh_boolean::{BooleanOp, CsgTree, boolean, csg, detect_self_intersection};
use pymesh_core::Mesh;
use pymesh_core::topology::surface_checks;

/// Checks one pair under all four operations; returns a description of what failed.
fn check_pair(a: &Mesh, b: &Mesh) -> Result<(), String> {
    let mut v = [0.0f64; 4];
    for (k, op) in [
        BooleanOp::Union,
        BooleanOp::Intersection,
        BooleanOp::Difference,
        BooleanOp::SymmetricDifference,
    ]
    .into_iter()
    .enumerate()
    {
        let (m, _) = boolean(a, b, op).map_err(|e| format!("{op:?}: {e}"))?;
        if m.num_faces() > 0 {
            let c = surface_checks(&m);
            if !c.closed || !c.oriented {
                return Err(format!(
                    "{op:?}: closed {} oriented {}",
                    c.closed, c.oriented
                ));
            }
            let d = detect_self_intersection(&m).map_err(|e| e.to_string())?;
            if !d.pairs.is_empty() {
                return Err(format!("{op:?}: {} self-intersections", d.pairs.len()));
            }
        }
        v[k] = volume(&m);
    }
    // The measures of the operands as solids (positive winding number): the volume of
    // their self-unions (an inside-out box is empty, a doubly covered region counts once).
    let solid = |m: &Mesh| {
        volume(
            &csg(&[m], &CsgTree::Union(vec![CsgTree::Operand(0)]))
                .unwrap()
                .0,
        )
    };
    let (va, vb) = (solid(a), solid(b));
    let tol = 1e-9 * (va.abs() + vb.abs()).max(1e-300);
    let checks = [
        ("union + intersection", v[0] + v[1] - va - vb),
        ("difference", v[2] - (va - v[1])),
        ("symmetric difference", v[3] - (v[0] - v[1])),
    ];
    for (what, err) in checks {
        if err.abs() > tol {
            return Err(format!(
                "{what}: off by {err:e} (volumes {v:?}, {va}, {vb})"
            ));
        }
    }
    Ok(())
}

fn flipped(m: &Mesh) -> Mesh {
    let mut out = m.clone();
    for f in out.faces.chunks_mut(3) {
        f.swap(1, 2);
    }
    out
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn named_configurations() {
    let unit = cube([0.0; 3], [1.0; 3]);
    let e = f64::EPSILON;
    let cases: Vec<(&str, Mesh, Mesh)> = vec![
        ("identical operands", unit.clone(), unit.clone()),
        (
            "one inside the other",
            unit.clone(),
            cube([0.25; 3], [0.75; 3]),
        ),
        (
            "inside touching a face",
            unit.clone(),
            cube([0.0, 0.25, 0.25], [0.5, 0.75, 0.75]),
        ),
        (
            "touching at a vertex",
            unit.clone(),
            cube([1.0; 3], [2.0; 3]),
        ),
        (
            "touching along an edge",
            unit.clone(),
            cube([1.0, 1.0, 0.0], [2.0, 2.0, 1.0]),
        ),
        (
            "touching on a face",
            unit.clone(),
            cube([1.0, 0.0, 0.0], [2.0, 1.0, 1.0]),
        ),
        (
            "coplanar overlapping faces",
            unit.clone(),
            cube([0.5, 0.0, 0.0], [1.5, 1.0, 1.0]),
        ),
        (
            "coplanar, shifted both ways",
            unit.clone(),
            cube([0.5, 0.5, 0.0], [1.5, 1.5, 1.0]),
        ),
        (
            "coincident edges",
            unit.clone(),
            cube([0.0, 0.0, 0.0], [2.0, 1.0, 2.0]),
        ),
        (
            "one ulp overlap",
            unit.clone(),
            cube([1.0 - e; 3], [2.0; 3]),
        ),
        (
            "one ulp apart",
            unit.clone(),
            cube([1.0 + 2.0 * e; 3], [2.0; 3]),
        ),
        (
            "thin sliver box",
            unit.clone(),
            cube([0.5, -1.0, -1.0], [0.5 + 1e-12, 2.0, 2.0]),
        ),
        (
            "inside-out operand",
            unit.clone(),
            flipped(&cube([0.5; 3], [1.5; 3])),
        ),
        (
            "self-intersecting operand",
            merge(&[&unit, &cube([0.5; 3], [1.5; 3])]),
            cube([0.25, 0.25, -1.0], [0.75, 0.75, 3.0]),
        ),
        (
            "rotated 45 degrees about an edge",
            unit.clone(),
            map(&unit, rotate([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4)),
        ),
    ];
    let mut failed = Vec::new();
    for (name, a, b) in &cases {
        if let Err(e) = check_pair(a, b) {
            failed.push(format!("{name}: {e}"));
        }
    }
    assert!(failed.is_empty(), "{failed:#?}");
}

/// `m` turned about a random axis by a random angle and moved by up to `spread / 2`
/// along each axis.
fn random_motion(m: &Mesh, r: &mut Rng, spread: f64) -> Mesh {
    let axis = [r.next() - 0.5, r.next() - 0.5, r.next() - 0.5];
    let rot = rotate(axis, r.next() * std::f64::consts::TAU);
    let t = [0, 1, 2].map(|_| spread * (r.next() - 0.5));
    map(m, |p| {
        let q = rot(p);
        [q[0] + t[0], q[1] + t[1], q[2] + t[2]]
    })
}

/// Checks `n` random motions of `a` against `a` itself.
fn check_motions(a: &Mesh, seed: u64, n: usize, spread: f64) {
    let mut r = Rng(seed);
    let failed: Vec<String> = (0..n)
        .filter_map(|i| {
            let b = random_motion(a, &mut r, spread);
            check_pair(a, &b).err().map(|e| format!("motion {i}: {e}"))
        })
        .collect();
    assert!(
        failed.is_empty(),
        "{} of {n} failed: {:#?}",
        failed.len(),
        &failed[..failed.len().min(10)]
    );
}

#[test]
fn random_rigid_motions_of_a_cube_pair() {
    check_motions(&cube([-0.5; 3], [0.5; 3]), 2026, 1000, 0.9);
}

#[test]
fn near_coincident_copies() {
    // Rotations that map the cube to itself up to rounding: corners an ulp apart.
    let unit = cube([-1.0; 3], [1.0; 3]);
    let mut failed = Vec::new();
    for (axis, angle) in [
        ([1.0, 1.0, 1.0], 2.0 * std::f64::consts::PI / 3.0),
        ([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2),
        ([1.0, 0.0, 0.0], std::f64::consts::PI),
    ] {
        let b = map(&unit, rotate(axis, angle));
        if let Err(e) = check_pair(&unit, &b) {
            failed.push(format!("{axis:?} {angle}: {e}"));
        }
    }
    assert!(failed.is_empty(), "{failed:#?}");
}

#[test]
fn random_motions_of_icospheres() {
    check_motions(&icosphere(1.0, [0.0; 3], 2), 7, 40, 1.0);
}
