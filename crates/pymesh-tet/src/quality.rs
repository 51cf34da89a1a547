//! Per-tet quality measures: volume, dihedral angles, radius–edge ratio (the
//! circumradius over the shortest edge, Shewchuk's refinement measure; √6/4 ≈ 0.612 for
//! a regular tet).

type P = [f64; 3];

fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: P, b: P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Signed volume of tet `(a, b, c, d)`: det(b − a, c − a, d − a) / 6.
pub fn volume(a: P, b: P, c: P, d: P) -> f64 {
    dot(sub(b, a), cross(sub(c, a), sub(d, a))) / 6.0
}

/// The six dihedral angles (radians) at edges 01, 02, 03, 12, 13, 23.
pub fn dihedral_angles(p: [P; 4]) -> [f64; 6] {
    // The angle at edge (i, j) is π minus the angle between the outward normals of the
    // two faces that contain the edge (the faces opposite k and l).
    let opp = |i: usize| {
        let f: Vec<usize> = (0..4).filter(|&m| m != i).collect();
        let n = cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]]));
        // Orient away from vertex i.
        if dot(n, sub(p[i], p[f[0]])) > 0.0 {
            [-n[0], -n[1], -n[2]]
        } else {
            n
        }
    };
    let n: Vec<P> = (0..4).map(opp).collect();
    let pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    pairs.map(|(i, j)| {
        let (k, l) = {
            let r: Vec<usize> = (0..4).filter(|&m| m != i && m != j).collect();
            (r[0], r[1])
        };
        let (a, b) = (n[k], n[l]);
        let c = dot(a, b) / (dot(a, a).sqrt() * dot(b, b).sqrt());
        if c.is_finite() {
            std::f64::consts::PI - c.clamp(-1.0, 1.0).acos()
        } else {
            0.0
        }
    })
}

/// Circumradius over shortest edge (infinite for a flat tet).
pub fn radius_edge_ratio(p: [P; 4]) -> f64 {
    // Circumcentre relative to p0: solve 2 [b; c; d] x = [|b|², |c|², |d|²].
    let (b, c, d) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let det = dot(b, cross(c, d));
    if det == 0.0 {
        return f64::INFINITY;
    }
    let (bb, cc, dd) = (dot(b, b), dot(c, c), dot(d, d));
    let num = [
        bb * cross(c, d)[0] + cc * cross(d, b)[0] + dd * cross(b, c)[0],
        bb * cross(c, d)[1] + cc * cross(d, b)[1] + dd * cross(b, c)[1],
        bb * cross(c, d)[2] + cc * cross(d, b)[2] + dd * cross(b, c)[2],
    ];
    let r = dot(num, num).sqrt() / (2.0 * det.abs());
    let mut lmin = f64::INFINITY;
    for i in 0..4 {
        for j in i + 1..4 {
            let e = sub(p[i], p[j]);
            lmin = lmin.min(dot(e, e).sqrt());
        }
    }
    r / lmin
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_tet_measures() {
        let s = 1.0 / 2f64.sqrt();
        let p = [
            [1.0, 0.0, -s],
            [-1.0, 0.0, -s],
            [0.0, 1.0, s],
            [0.0, -1.0, s],
        ];
        for a in dihedral_angles(p) {
            assert!((a.to_degrees() - 70.528_779_365_509_31).abs() < 1e-9, "{a}");
        }
        assert!((radius_edge_ratio(p) - 6f64.sqrt() / 4.0).abs() < 1e-12);
        let v = volume(p[0], p[1], p[2], p[3]).abs();
        // Edge 2: a³ / (6√2).
        assert!((v - 8.0 / (6.0 * 2f64.sqrt())).abs() < 1e-12, "{v}");
    }

    #[test]
    fn corner_tet_angles() {
        let p = [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let a = dihedral_angles(p).map(f64::to_degrees);
        // Three right angles at the axis edges, three of acos(1/√3) at the far ones.
        let far = (1.0 / 3f64.sqrt()).acos().to_degrees();
        for (k, want) in [90.0, 90.0, 90.0, far, far, far].iter().enumerate() {
            assert!((a[k] - want).abs() < 1e-9, "{k}: {}", a[k]);
        }
    }
}
