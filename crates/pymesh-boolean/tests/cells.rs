//! Cells and outer hulls: counts and winding numbers of known configurations, outer
//! hulls against the union, layers of nested shells.

mod common;
use common::*;
use pymesh_boolean::{BooleanOp, boolean, compute_outer_hull, partition_into_cells};
use pymesh_core::Mesh;
use pymesh_core::topology::surface_checks;

/// The inside-out copy of a mesh.
fn flipped(m: &Mesh) -> Mesh {
    let mut o = m.clone();
    for f in o.faces.chunks_mut(3) {
        f.swap(1, 2);
    }
    o
}

/// (cell, winding number) of every face's positive side, sorted and deduplicated by
/// cell; also checks that each cell has one winding number.
fn cell_windings(m: &Mesh) -> Vec<(u32, i32)> {
    let cells = &m.attribute("cells").unwrap().values;
    let wind = &m.attribute("winding_number").unwrap().values;
    let mut v: Vec<(u32, i32)> = cells
        .iter()
        .zip(wind)
        .map(|(&c, &w)| (c as u32, w as i32))
        .collect();
    v.sort_unstable();
    v.dedup();
    for w in v.windows(2) {
        assert_ne!(w[0].0, w[1].0, "cell {} has two winding numbers", w[0].0);
    }
    v
}

fn windings_of_cells(m: &Mesh) -> (usize, Vec<i32>) {
    let p = partition_into_cells(m, true).unwrap();
    assert_eq!(p.cells.len(), p.info.num_cells);
    // Every cell's boundary, normals out of the cell: bounded cells enclose positive
    // volume, the ambient cell's boundary encloses minus the solid's.
    for (k, c) in p.cells.iter().enumerate() {
        let ch = surface_checks(c);
        assert!(ch.closed, "cell {k} not closed");
        if k > 0 {
            assert!(volume(c) > 0.0, "cell {k} volume {}", volume(c));
        } else {
            assert!(volume(c) < 0.0);
        }
    }
    assert_eq!(p.cell_winding[0], 0);
    cell_windings(&p.mesh);
    let w = p.cell_winding.clone();
    (p.info.num_cells, w)
}

#[test]
fn two_overlapping_spheres_have_four_cells() {
    let a = icosphere(1.0, [0.0; 3], 2);
    let b = icosphere(1.0, [0.7, 0.1, 0.05], 2);
    let (n, mut w) = windings_of_cells(&merge(&[&a, &b]));
    assert_eq!(n, 4);
    assert_eq!(w[0], 0);
    w.sort_unstable();
    assert_eq!(w, vec![0, 1, 1, 2]);
    // A small sphere inside the lens A ∩ B, another inside A only, a third outside:
    // each is its own component, nested in the right cell.
    let lens = icosphere(0.1, [0.35, 0.05, 0.02], 1);
    let in_a = icosphere(0.1, [-0.6, 0.0, 0.0], 1);
    let out = icosphere(0.1, [3.0, 0.0, 0.0], 1);
    let (n, mut w) = windings_of_cells(&merge(&[&a, &b, &lens, &in_a, &out]));
    assert_eq!(n, 7);
    w.sort_unstable();
    assert_eq!(w, vec![0, 1, 1, 1, 2, 2, 3]);
}

#[test]
fn separate_and_touching_boxes() {
    let a = cube([0.0; 3], [1.0; 3]);
    for b in [
        cube([2.0; 3], [3.0; 3]),
        // Touching at a corner, along an edge, on a whole face.
        cube([1.0; 3], [2.0; 3]),
        cube([0.0, 1.0, 1.0], [1.0, 2.0, 2.0]),
    ] {
        let (n, w) = windings_of_cells(&merge(&[&a, &b]));
        assert_eq!((n, w), (3, vec![0, 1, 1]));
    }
    // Sharing a face: the shared square separates the two unit cells.
    let b = cube([0.0, 0.0, 1.0], [1.0, 1.0, 2.0]);
    let (n, w) = windings_of_cells(&merge(&[&a, &b]));
    assert_eq!((n, w), (3, vec![0, 1, 1]));
}

#[test]
fn nested_shells_nest_their_cells() {
    let outer = icosphere(2.0, [0.0; 3], 2);
    let inner = icosphere(1.0, [0.1, 0.0, 0.0], 1);
    let (n, w) = windings_of_cells(&merge(&[&outer, &inner]));
    assert_eq!(n, 3);
    let mut s = w.clone();
    s.sort_unstable();
    assert_eq!(s, vec![0, 1, 2]);
    // An inside-out inner shell: its inside has winding number 0 but is its own cell.
    let (n, w) = windings_of_cells(&merge(&[&outer, &flipped(&inner)]));
    assert_eq!(n, 3);
    let mut s = w.clone();
    s.sort_unstable();
    assert_eq!(s, vec![0, 0, 1]);
    // Two levels inside a box with a box-shaped cavity holding a third box: the
    // nesting segment of the innermost crosses several faces of the others.
    let shell = merge(&[
        &cube([-3.0; 3], [3.0; 3]),
        &flipped(&cube([-2.0; 3], [2.0; 3])),
        &cube([-1.0; 3], [1.0; 3]),
    ]);
    let (n, w) = windings_of_cells(&shell);
    assert_eq!(n, 4);
    let mut s = w.clone();
    s.sort_unstable();
    assert_eq!(s, vec![0, 0, 1, 1]);
}

#[test]
fn open_surfaces_do_not_separate() {
    let t = mesh(
        vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        vec![0, 1, 2],
    );
    let p = partition_into_cells(&t, false).unwrap();
    assert_eq!(p.info.num_cells, 1);
    assert_eq!(p.info.num_open_patches, 1);
    // A box with one face removed is open too: one cell.
    let mut b = cube([0.0; 3], [1.0; 3]);
    b.faces.truncate(b.faces.len() - 6);
    assert_eq!(partition_into_cells(&b, false).unwrap().info.num_cells, 1);
}

fn union_volume(a: &Mesh, b: &Mesh) -> f64 {
    volume(&boolean(a, b, BooleanOp::Union).unwrap().0)
}

#[test]
fn outer_hull_is_the_union_boundary() {
    let a = cube([0.0; 3], [2.0; 3]);
    let b = map(&cube([1.0; 3], [3.0; 3]), rotate([1.0, 2.0, 3.0], 0.3));
    let (hull, info) = compute_outer_hull(&merge(&[&a, &b]), false).unwrap();
    assert_eq!(hull.len(), 1);
    let h = &hull[0];
    let c = surface_checks(h);
    assert!(c.closed && c.edge_manifold);
    assert!(info.num_intersecting_pairs > 0);
    assert!((volume(h) - union_volume(&a, &b)).abs() < 1e-12);
    // An inside-out operand: the hull is still the outer boundary, its faces flipped.
    let (hull, _) = compute_outer_hull(&merge(&[&a, &flipped(&b)]), false).unwrap();
    assert!((volume(&hull[0]) - union_volume(&a, &b)).abs() < 1e-12);
    let fl = &hull[0].attribute("flipped").unwrap().values;
    let src = &hull[0].attribute("face_sources").unwrap().values;
    for (&f, &s) in fl.iter().zip(src) {
        // Faces of the flipped operand come after a's 12.
        assert_eq!(f, if s >= 12.0 { 1.0 } else { 0.0 });
    }
    // Icospheres: closed, no self-intersections, union volume.
    let a = icosphere(1.0, [0.0; 3], 3);
    let b = icosphere(1.0, [0.3, 0.2, 0.1], 3);
    let (hull, _) = compute_outer_hull(&merge(&[&a, &b]), false).unwrap();
    assert!(surface_checks(&hull[0]).closed);
    assert_eq!(
        pymesh_boolean::detect_self_intersection(&hull[0])
            .unwrap()
            .pairs
            .len(),
        0
    );
    assert!((volume(&hull[0]) - union_volume(&a, &b)).abs() < 1e-12);
}

#[test]
fn layers_peel_nested_spheres() {
    let radii = [3.0, 2.0, 1.0];
    let shells: Vec<Mesh> = radii
        .iter()
        .map(|&r| icosphere(r, [0.05 * r, 0.0, 0.0], 2))
        .collect();
    let all = merge(&shells.iter().collect::<Vec<_>>());
    let (layers, info) = compute_outer_hull(&all, true).unwrap();
    assert_eq!(info.num_cells, 4);
    assert_eq!(layers.len(), 3);
    for (l, s) in layers.iter().zip(&shells) {
        assert_eq!(l.num_faces(), s.num_faces());
        // Each layer is its shell, outward.
        assert!((volume(l) - volume(s)).abs() < 1e-12);
        assert!(
            l.attribute("flipped")
                .unwrap()
                .values
                .iter()
                .all(|&x| x == 0.0)
        );
    }
    let (one, _) = compute_outer_hull(&all, false).unwrap();
    assert_eq!(one.len(), 1);
    assert_eq!(one[0].num_faces(), shells[0].num_faces());
}

#[test]
fn cells_of_random_cube_pairs_match_booleans() {
    let a = cube([-1.0; 3], [1.0; 3]);
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..20 {
        let axis = [next() - 0.5, next() - 0.5, next() - 0.5];
        let t = [next() - 0.5, next() - 0.5, next() - 0.5];
        let r = rotate(axis, next() * 3.0);
        let b = map(&a, |p| {
            let q = r(p);
            [q[0] + t[0], q[1] + t[1], q[2] + t[2]]
        });
        let all = merge(&[&a, &b]);
        let (hull, _) = compute_outer_hull(&all, false).unwrap();
        assert!((volume(&hull[0]) - union_volume(&a, &b)).abs() < 1e-9);
        // Each solid piece of A − B, B − A and A ∩ B is one cell (convex operands:
        // no piece has a cavity), with winding number 1, 1 and 2.
        let pieces = |op| vertex_components(&boolean(&a, &b, op).unwrap().0);
        let ones = pieces(BooleanOp::Difference) + {
            let (m, _) = boolean(&b, &a, BooleanOp::Difference).unwrap();
            vertex_components(&m)
        };
        let twos = pieces(BooleanOp::Intersection);
        let (n, mut w) = windings_of_cells(&all);
        w.sort_unstable();
        let mut expect = vec![0];
        expect.extend(std::iter::repeat_n(1, ones));
        expect.extend(std::iter::repeat_n(2, twos));
        assert_eq!((n, w), (1 + ones + twos, expect));
    }
}
