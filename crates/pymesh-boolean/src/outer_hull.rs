//! PyMesh's `partition_into_cells` and `compute_outer_hull` on the exact arrangement.
//!
//! Both resolve the mesh's self-intersections, find its cells ([`crate::cells`]) and
//! winding numbers ([`crate::winding`]), then read faces off the cells:
//! - `partition_into_cells`: every face of the resolved mesh, with the patch it
//!   belongs to and the cell and winding number on its positive side; optionally the
//!   boundary of each cell as a mesh.
//! - `compute_outer_hull`: the faces between the ambient cell and the rest, oriented
//!   outwards (libigl's `outer_hull`); with layers, the faces between cells at depth
//!   k − 1 and k (depth = the fewest faces a path to the ambient cell crosses), which
//!   is what peeling the outer hull off again and again leaves (libigl's
//!   `peel_outer_hull_layers`).

use crate::BooleanError;
use crate::cells::{Cells, extract_cells};
use crate::prepare::Prepared;
use crate::resolve::{Arrangement, RoundingInfo, arrange};
use crate::winding::{Labels, label};
use pymesh_core::{Domain, Mesh};

/// What [`partition_into_cells`] and [`compute_outer_hull`] report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CellsInfo {
    pub num_intersecting_pairs: usize,
    pub num_degenerate_faces_removed: usize,
    pub num_patches: usize,
    /// Cells, the ambient one included.
    pub num_cells: usize,
    /// Edge-connected components of the resolved mesh.
    pub num_components: usize,
    /// Patches with a boundary edge (their two sides are one cell).
    pub num_open_patches: usize,
    pub rounding: RoundingInfo,
}

/// The output of [`partition_into_cells`].
pub struct Partition {
    /// The resolved mesh, attributes `source_face`, `patches`, `cells`,
    /// `winding_number` (per face, on its positive side).
    pub mesh: Mesh,
    /// With `cell_meshes`: the boundary of each cell (index = cell id, 0 = ambient),
    /// oriented with normals out of the cell, attribute `face_sources`.
    pub cells: Vec<Mesh>,
    /// The winding number of each cell (0 for the ambient cell; of an open surface,
    /// the value on one of its sides).
    pub cell_winding: Vec<i32>,
    pub info: CellsInfo,
}

/// The arrangement of one mesh with its labels and cells.
struct Analysis<'a> {
    arr: Arrangement<'a>,
    labels: Labels,
    cells: Cells,
    group_of: Vec<u32>,
}

fn analyse(prep: &Prepared) -> Result<Analysis<'_>, BooleanError> {
    let arr = arrange(prep)?;
    let operand = vec![0u32; prep.faces.len()];
    let labels = label(&arr, &operand, 1)?;
    let cells = extract_cells(&arr, &labels)?;
    let mut group_of = vec![0u32; arr.faces.len()];
    for g in 0..labels.num_groups() {
        for &f in labels.group(g) {
            group_of[f as usize] = g as u32;
        }
    }
    Ok(Analysis {
        arr,
        labels,
        cells,
        group_of,
    })
}

impl Analysis<'_> {
    fn info(&self, prep: &Prepared, rounding: RoundingInfo) -> CellsInfo {
        CellsInfo {
            num_intersecting_pairs: self.arr.num_pairs,
            num_degenerate_faces_removed: prep.degenerate.len(),
            num_patches: self.labels.num_patches,
            num_cells: self.cells.num_cells,
            num_components: self.cells.num_components,
            num_open_patches: self.cells.num_open_patches,
            rounding,
        }
    }

    /// Whether face `f` runs the way its group's representative does.
    fn same_way(&self, g: usize, f: u32) -> bool {
        let r = self.arr.faces[self.labels.group(g)[0] as usize];
        let t = self.arr.faces[f as usize];
        (0..3).any(|i| t[i] == r[0] && t[(i + 1) % 3] == r[1])
    }

    /// Group `g` oriented with its normal towards its front (`towards_front`) or
    /// back, and the member face to name as its source: one that runs that way if
    /// any does (then not flipped), else the representative (flipped).
    fn oriented(&self, g: usize, towards_front: bool) -> ([u32; 3], u32, bool) {
        let members = self.labels.group(g);
        let r = self.arr.faces[members[0] as usize];
        let t = if towards_front { r } else { [r[0], r[2], r[1]] };
        let found = members
            .iter()
            .copied()
            .find(|&f| self.same_way(g, f) == towards_front);
        match found {
            Some(f) => (t, f, false),
            None => (t, members[0], true),
        }
    }
}

/// Resolves `mesh` and partitions space into the cells its faces bound (PyMesh's
/// `partition_into_cells`). Exact; cell 0 is the ambient cell. Degenerate faces are
/// dropped. Errors: a mesh that is not 3D or not made of triangles.
pub fn partition_into_cells(mesh: &Mesh, cell_meshes: bool) -> Result<Partition, BooleanError> {
    let prep = Prepared::new(mesh)?;
    let an = analyse(&prep)?;
    let arr = &an.arr;
    // All faces; face_sources carries indices into arr.faces through the rounding.
    let (mut out, rounding) = arr.to_mesh(&arr.faces, |i| i as u32);
    let kept: Vec<usize> = out
        .attributes
        .remove("face_sources")
        .map(|a| a.values.iter().map(|&x| x as usize).collect())
        .unwrap_or_default();
    let mut source = Vec::with_capacity(kept.len());
    let mut patches = Vec::with_capacity(kept.len());
    let mut cells = Vec::with_capacity(kept.len());
    let mut winding = Vec::with_capacity(kept.len());
    for &f in &kept {
        let g = an.group_of[f] as usize;
        let forward = an.same_way(g, f as u32);
        source.push(f64::from(prep.original[arr.sources[f] as usize]));
        patches.push(f64::from(an.labels.patch[g]));
        let (c, w) = if forward {
            (an.cells.front[g], an.labels.front(g)[0])
        } else {
            (an.cells.back[g], an.labels.back(g)[0])
        };
        cells.push(f64::from(c));
        winding.push(f64::from(w));
    }
    // One value per face each: the shapes always match.
    let _ = out.set_attribute("source_face", Domain::Face, 1, source);
    let _ = out.set_attribute("patches", Domain::Face, 1, patches);
    let _ = out.set_attribute("cells", Domain::Face, 1, cells);
    let _ = out.set_attribute("winding_number", Domain::Face, 1, winding);
    // Winding numbers are constant on a cell when every patch is closed: a mismatch
    // would be a bug, reported as such.
    let mut cell_winding = vec![None; an.cells.num_cells];
    for g in 0..an.labels.num_groups() {
        for (c, w) in [
            (an.cells.front[g], an.labels.front(g)[0]),
            (an.cells.back[g], an.labels.back(g)[0]),
        ] {
            match cell_winding[c as usize] {
                None => cell_winding[c as usize] = Some(w),
                Some(x) if x != w && an.cells.num_open_patches == 0 => {
                    return Err(BooleanError::Internal(format!(
                        "cell {c} has winding numbers {x} and {w}"
                    )));
                }
                _ => {}
            }
        }
    }
    let cell_winding: Vec<i32> = cell_winding.into_iter().map(|w| w.unwrap_or(0)).collect();
    let mut cell_list = Vec::new();
    if cell_meshes {
        let mut faces: Vec<Vec<[u32; 3]>> = vec![Vec::new(); an.cells.num_cells];
        let mut srcs: Vec<Vec<u32>> = vec![Vec::new(); an.cells.num_cells];
        for g in 0..an.labels.num_groups() {
            let (fc, bc) = (an.cells.front[g], an.cells.back[g]);
            if fc == bc {
                continue;
            }
            // Out of the back cell: towards the front; out of the front: backwards.
            for (cell, towards_front) in [(bc, true), (fc, false)] {
                let (t, src, _) = an.oriented(g, towards_front);
                faces[cell as usize].push(t);
                srcs[cell as usize].push(src);
            }
        }
        for (fs, ss) in faces.iter().zip(&srcs) {
            let (m, _) = arr.to_mesh(fs, |i| prep.original[arr.sources[ss[i] as usize] as usize]);
            cell_list.push(m);
        }
    }
    let info = an.info(&prep, rounding);
    Ok(Partition {
        mesh: out,
        cells: cell_list,
        cell_winding,
        info,
    })
}

/// The faces of one layer (on point ids), their source faces and flipped flags.
#[derive(Clone, Default)]
struct Layer {
    faces: Vec<[u32; 3]>,
    sources: Vec<u32>,
    flipped: Vec<f64>,
}

/// The outer hull of `mesh` (PyMesh's `compute_outer_hull`): the faces between the
/// ambient cell and the rest, oriented outwards, attributes `flipped` (1 where the
/// face runs against its input face) and `face_sources`. With `all_layers`, one mesh
/// per layer from the outermost inwards (see the module docs). Exact; the new
/// vertices are rounded at the end. Errors: a mesh that is not 3D triangles.
pub fn compute_outer_hull(
    mesh: &Mesh,
    all_layers: bool,
) -> Result<(Vec<Mesh>, CellsInfo), BooleanError> {
    let prep = Prepared::new(mesh)?;
    let an = analyse(&prep)?;
    let arr = &an.arr;
    let ng = an.labels.num_groups();
    let nc = an.cells.num_cells;
    // Depth of every cell: breadth-first from the ambient cell over shared faces.
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); nc];
    for g in 0..ng {
        let (f, b) = (an.cells.front[g], an.cells.back[g]);
        if f != b {
            adj[f as usize].push(b);
            adj[b as usize].push(f);
        }
    }
    let mut depth = vec![u32::MAX; nc];
    let mut queue = std::collections::VecDeque::new();
    if nc > 0 {
        depth[0] = 0;
        queue.push_back(0u32);
    }
    while let Some(c) = queue.pop_front() {
        for &n in &adj[c as usize] {
            if depth[n as usize] == u32::MAX {
                depth[n as usize] = depth[c as usize] + 1;
                queue.push_back(n);
            }
        }
    }
    let num_layers = if all_layers {
        depth
            .iter()
            .copied()
            .filter(|&d| d != u32::MAX)
            .max()
            .unwrap_or(0) as usize
    } else {
        1
    };
    let mut layers: Vec<Layer> = vec![Layer::default(); num_layers];
    for g in 0..ng {
        let (df, db) = (
            depth[an.cells.front[g] as usize],
            depth[an.cells.back[g] as usize],
        );
        if df == db || df.max(db) as usize > num_layers {
            continue;
        }
        // Normal towards the shallower side.
        let (t, src, flipped) = an.oriented(g, df < db);
        let layer = &mut layers[df.max(db) as usize - 1];
        layer.faces.push(t);
        layer.sources.push(src);
        layer.flipped.push(f64::from(u8::from(flipped)));
    }
    let mut out = Vec::with_capacity(num_layers);
    let mut rounding = RoundingInfo::default();
    for Layer {
        faces,
        sources: srcs,
        flipped,
    } in layers
    {
        // face_sources carries indices into `faces` through the rounding first.
        let (mut m, r) = arr.to_mesh(&faces, |i| i as u32);
        rounding.num_new_vertices += r.num_new_vertices;
        rounding.num_collapsed += r.num_collapsed;
        rounding.num_left += r.num_left;
        let kept: Vec<usize> = m
            .attributes
            .remove("face_sources")
            .map(|a| a.values.iter().map(|&x| x as usize).collect())
            .unwrap_or_default();
        let fl: Vec<f64> = kept.iter().map(|&i| flipped[i]).collect();
        let fs: Vec<f64> = kept
            .iter()
            .map(|&i| f64::from(prep.original[arr.sources[srcs[i] as usize] as usize]))
            .collect();
        let _ = m.set_attribute("flipped", Domain::Face, 1, fl);
        let _ = m.set_attribute("face_sources", Domain::Face, 1, fs);
        out.push(m);
    }
    let info = an.info(&prep, rounding);
    Ok((out, info))
}
