//! PyMesh's `Assembler`: the FEM matrices of linear (P1) elements — triangles in 2D or on a
//! 3D surface, tets — for an isotropic material (reference: PyMesh's tools/Assembler;
//! cotangent formulas as in Pinkall & Polthier 1993, Meyer et al. 2003).
//!
//! Degrees of freedom of vector fields (stiffness, displacement_strain, rigid_motion) are
//! node-major: component `a` of node `i` is unknown `i·d + a`. Every matrix is built by
//! computing per-element local matrices in parallel and then summing, per row and in
//! element order, the contributions of the elements around each node: the sums never
//! depend on thread scheduling.

use rayon::prelude::*;

use crate::FemError;
use crate::elements::{ElementKind, Elements, cross, dot, norm, sub};
use crate::material::{Material, voigt_pairs, voigt_size};
use crate::sparse::SparseMatrix;

/// The matrices PyMesh's `Assembler.assemble(name)` knows, plus libigl's conventions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixType {
    /// (nd)×(nd) linear-elasticity stiffness.
    Stiffness,
    /// n×n consistent mass.
    Mass,
    /// n×n diagonal lumped (barycentric) mass.
    LumpedMass,
    /// n×n diagonal Voronoi mass, libigl's `MASSMATRIX_TYPE_VORONOI` (triangles only).
    VoronoiMass,
    /// n×n cotangent Laplacian, PyMesh's sign: positive semidefinite.
    Laplacian,
    /// n×n cotangent Laplacian, libigl's `cotmatrix` sign: negative semidefinite.
    Cotmatrix,
    /// n×n random-walk graph Laplacian: −1 on the diagonal, 1/deg per neighbour.
    GraphLaplacian,
    /// (m·s)×(nd) per-element strain of a displacement.
    DisplacementStrain,
    /// (m·s)×(m·s) block-diagonal elasticity tensor.
    ElasticityTensor,
    /// (m·s)×(m·s) elasticity tensor with shear columns doubled.
    EngineerStrainStress,
    /// (d + r)×(nd) rigid motions (translations, infinitesimal rotations).
    RigidMotion,
    /// (m·d)×n per-element gradient of a P1 scalar field.
    Gradient,
}

impl MatrixType {
    /// Every type, in PyMesh's order then libigl's additions.
    pub const ALL: [MatrixType; 12] = [
        MatrixType::Stiffness,
        MatrixType::Mass,
        MatrixType::LumpedMass,
        MatrixType::Laplacian,
        MatrixType::DisplacementStrain,
        MatrixType::ElasticityTensor,
        MatrixType::EngineerStrainStress,
        MatrixType::RigidMotion,
        MatrixType::Gradient,
        MatrixType::GraphLaplacian,
        MatrixType::VoronoiMass,
        MatrixType::Cotmatrix,
    ];

    /// PyMesh's name (`lumped_mass`, ...).
    pub fn name(self) -> &'static str {
        match self {
            MatrixType::Stiffness => "stiffness",
            MatrixType::Mass => "mass",
            MatrixType::LumpedMass => "lumped_mass",
            MatrixType::VoronoiMass => "voronoi_mass",
            MatrixType::Laplacian => "laplacian",
            MatrixType::Cotmatrix => "cotmatrix",
            MatrixType::GraphLaplacian => "graph_laplacian",
            MatrixType::DisplacementStrain => "displacement_strain",
            MatrixType::ElasticityTensor => "elasticity_tensor",
            MatrixType::EngineerStrainStress => "engineer_strain_stress",
            MatrixType::RigidMotion => "rigid_motion",
            MatrixType::Gradient => "gradient",
        }
    }

    /// The type called `name` (PyMesh's spelling; `-` accepted for `_`).
    pub fn from_name(name: &str) -> Option<Self> {
        let n = name.replace('-', "_");
        Self::ALL.into_iter().find(|t| t.name() == n)
    }

    /// Whether the matrix is symmetric by construction (stored as such in Matrix Market).
    pub fn is_symmetric(self) -> bool {
        matches!(
            self,
            MatrixType::Stiffness
                | MatrixType::Mass
                | MatrixType::LumpedMass
                | MatrixType::VoronoiMass
                | MatrixType::Laplacian
                | MatrixType::Cotmatrix
                | MatrixType::ElasticityTensor
        )
    }
}

/// Assembles the matrix `t` over `el` with `material`.
///
/// # Errors
/// [`FemError::InvalidParameter`] for a bad material; [`FemError::Unsupported`] for
/// elasticity matrices on a surface in 3D (PyMesh's elements must fill their dimension) or
/// Voronoi mass on tets; [`FemError::DegenerateElement`] for a zero-measure element where
/// gradients are needed.
pub fn assemble(
    el: &Elements,
    t: MatrixType,
    material: &Material,
) -> Result<SparseMatrix, FemError> {
    material.validate(el.dim)?;
    match t {
        MatrixType::Stiffness => stiffness(el, material),
        MatrixType::Mass => mass(el, material.density),
        MatrixType::LumpedMass => lumped_mass(el, material.density),
        MatrixType::VoronoiMass => voronoi_mass(el),
        MatrixType::Laplacian => laplacian(el, material.density),
        MatrixType::Cotmatrix => cotmatrix(el),
        MatrixType::GraphLaplacian => Ok(graph_laplacian(el)),
        MatrixType::DisplacementStrain => displacement_strain(el),
        MatrixType::ElasticityTensor => elasticity_tensor(el, material, false),
        MatrixType::EngineerStrainStress => elasticity_tensor(el, material, true),
        MatrixType::RigidMotion => rigid_motion(el),
        MatrixType::Gradient => gradient(el),
    }
}

/// For each node, the corners that use it, packed as `e << 2 | li` (no division when
/// read), in element order. `Elements::from_mesh` guarantees fewer than 2³⁰ elements, so
/// a part's offsets fit in u32.
///
/// Built as one CSR per contiguous element range (one range per thread): each range
/// counts and fills only its own elements, and a node's corners are its rows in the
/// ranges in order, which is element order whatever the number of ranges.
struct Incidence {
    parts: Vec<IncidencePart>,
}

/// The incidence of one element range: node `i` has `uses[start[i]..start[i + 1]]`.
struct IncidencePart {
    start: Vec<u32>,
    uses: Vec<u32>,
}

impl Incidence {
    fn new(el: &Elements) -> Self {
        let n = el.num_vertices();
        let k = el.per();
        let m = el.num_elements();
        let ranges = rayon::current_num_threads().clamp(1, m.max(1));
        let bound = |r: usize| r * m / ranges;
        let parts = (0..ranges)
            .into_par_iter()
            .map(|r| {
                let (e0, e1) = (bound(r), bound(r + 1));
                let nodes = &el.nodes[e0 * k..e1 * k];
                let mut start = vec![0u32; n + 1];
                for &v in nodes {
                    start[v as usize + 1] += 1;
                }
                for i in 0..n {
                    start[i + 1] += start[i];
                }
                let mut next = start[..n].to_vec();
                let mut uses = vec![0u32; nodes.len()];
                for (le, corners) in nodes.chunks_exact(k).enumerate() {
                    let e = ((e0 + le) << 2) as u32;
                    for (li, &v) in corners.iter().enumerate() {
                        let slot = &mut next[v as usize];
                        uses[*slot as usize] = e | li as u32;
                        *slot += 1;
                    }
                }
                IncidencePart { start, uses }
            })
            .collect();
        Self { parts }
    }

    /// The (element, local index) pairs of node `i`, in element order.
    fn of(&self, i: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.parts
            .iter()
            .flat_map(move |p| &p.uses[p.start[i] as usize..p.start[i + 1] as usize])
            .map(|&u| ((u >> 2) as usize, (u & 3) as usize))
    }
}

/// Sums element matrices into the global matrix. `row(e, li, out)` writes the d rows of
/// element `e`'s matrix that belong to its local node `li`: `out[a·k·d + lj·d + b]` is the
/// entry between unknowns (li, a) and (lj, b); it returns false when the element cannot
/// give them (degenerate), and gather then returns `None`. Each global row block is
/// gathered from the elements around its node: a first pass finds and sorts the distinct
/// neighbours (so the CSR arrays are allocated once, at their final size), a second adds
/// the element rows in element order (then `li`, `lj`), so the sums are the same for any
/// thread count.
///
/// `row` may compute its element's geometry on the spot, once per node of the element:
/// the same arithmetic each time, so the same bits, and no per-element array to write and
/// read back (stiffness: 104 bytes a tet).
fn gather<const D: usize, const K: usize>(
    el: &Elements,
    row: impl Fn(usize, usize, &mut [f64; 36]) -> bool + Sync,
) -> Option<SparseMatrix> {
    debug_assert_eq!(el.per(), K);
    let (d, kd) = (D, K * D);
    let n = el.num_vertices();
    let inc = Incidence::new(el);
    const CHUNK: usize = 2048;
    let num_chunks = n.div_ceil(CHUNK);
    let span = |c: usize| (c * CHUNK, ((c + 1) * CHUNK).min(n));
    // Per chunk, each node's sorted distinct neighbours (itself included), back to back,
    // and their counts.
    let patterns: Vec<(Vec<u32>, Vec<u32>)> = (0..num_chunks)
        .into_par_iter()
        .map(|c| {
            let (lo, hi) = span(c);
            with_marks(n, |mark| {
                let mut lens = Vec::with_capacity(hi - lo);
                let mut all: Vec<u32> = Vec::new();
                for i in lo..hi {
                    let before = all.len();
                    for (e, _) in inc.of(i) {
                        for &j in &el.nodes[e * K..e * K + K] {
                            if mark[j as usize] == NONE {
                                mark[j as usize] = 0;
                                all.push(j);
                            }
                        }
                    }
                    let u = &mut all[before..];
                    for &j in u.iter() {
                        mark[j as usize] = NONE;
                    }
                    u.sort_unstable();
                    lens.push(u.len() as u32);
                }
                (lens, all)
            })
        })
        .collect();
    let mut indptr = Vec::with_capacity(n * d + 1);
    indptr.push(0usize);
    for &m in patterns.iter().flat_map(|p| &p.0) {
        for _ in 0..d {
            indptr.push(indptr.last().unwrap() + m as usize * d);
        }
    }
    let nnz = indptr[n * d];
    let mut indices = vec![0u32; nnz];
    let mut data = vec![0.0f64; nnz];
    // Each chunk owns the contiguous entries of its rows.
    let mut pieces = Vec::with_capacity(num_chunks);
    let (mut ri, mut rd) = (&mut indices[..], &mut data[..]);
    for (c, pattern) in patterns.iter().enumerate() {
        let (lo, hi) = span(c);
        let len = indptr[hi * d] - indptr[lo * d];
        let (ci, rest_i) = ri.split_at_mut(len);
        let (cd, rest_d) = rd.split_at_mut(len);
        pieces.push((c, pattern, ci, cd));
        (ri, rd) = (rest_i, rest_d);
    }
    let failed = std::sync::atomic::AtomicBool::new(false);
    pieces
        .into_par_iter()
        .for_each(|(c, (lens, all), cols, vals)| {
            let (lo, hi) = span(c);
            with_marks(n, |mark| {
                // d ≤ 3 rows of k·d ≤ 12 entries.
                let mut buf = [0.0; 36];
                let (mut at, mut from) = (0, 0);
                for (i, &len) in (lo..hi).zip(lens) {
                    let u = &all[from..from + len as usize];
                    from += u.len();
                    for (s, &j) in u.iter().enumerate() {
                        mark[j as usize] = s as u32;
                    }
                    let m = u.len() * d;
                    for a in 0..d {
                        let row = &mut cols[at + a * m..at + (a + 1) * m];
                        for (s, &j) in u.iter().enumerate() {
                            for b in 0..d {
                                row[s * d + b] = j * d as u32 + b as u32;
                            }
                        }
                    }
                    let rows = &mut vals[at..at + d * m];
                    // The node's own block gets a term from every element: summed in
                    // registers, not through memory (a chain of dependent adds).
                    let mut diag = [[0.0f64; D]; D];
                    for (e, li) in inc.of(i) {
                        if !row(e, li, &mut buf) {
                            failed.store(true, std::sync::atomic::Ordering::Relaxed);
                            for &j in u {
                                mark[j as usize] = NONE;
                            }
                            return;
                        }
                        let nodes: &[u32; K] = el.nodes[e * K..e * K + K].try_into().unwrap();
                        for (lj, &j) in nodes.iter().enumerate() {
                            // Every term of the own block (an element that repeats
                            // the node gives it more than one), in (element, lj) order.
                            if j as usize == i {
                                for (a, da) in diag.iter_mut().enumerate() {
                                    for (b, x) in da.iter_mut().enumerate() {
                                        *x += buf[a * kd + lj * d + b];
                                    }
                                }
                                continue;
                            }
                            let s = mark[j as usize] as usize;
                            for a in 0..d {
                                for b in 0..d {
                                    rows[a * m + s * d + b] += buf[a * kd + lj * d + b];
                                }
                            }
                        }
                    }
                    // An unused node has no elements, no entries and no own slot.
                    if !u.is_empty() {
                        let own = mark[i] as usize;
                        for (a, da) in diag.iter().enumerate() {
                            for (b, &x) in da.iter().enumerate() {
                                rows[a * m + own * d + b] = x;
                            }
                        }
                    }
                    for &j in u {
                        mark[j as usize] = NONE;
                    }
                    at += d * m;
                }
            })
        });
    if failed.into_inner() {
        return None;
    }
    Some(SparseMatrix {
        rows: n * d,
        cols: n * d,
        indptr,
        indices,
        data,
    })
}

/// The error of the first element (in element order) for which `check` fails: what a
/// [`gather`] that returned `None` reports, the same on every run.
fn first_error(el: &Elements, check: impl Fn(usize) -> Result<(), FemError> + Sync) -> FemError {
    (0..el.num_elements())
        .into_par_iter()
        .find_map_first(|e| check(e).err())
        .unwrap_or_else(|| FemError::InvalidMesh("an element failed without an error".into()))
}

/// "Not seen" in the per-thread node marks of [`gather`].
const NONE: u32 = u32::MAX;

thread_local! {
    /// One node mark per vertex and worker thread, all [`NONE`] between uses: reused so a
    /// chunk costs no n-sized allocation.
    static MARKS: std::cell::RefCell<Vec<u32>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Runs `f` on this thread's marks for `n` nodes (all [`NONE`]; `f` must leave them so).
fn with_marks<R>(n: usize, f: impl FnOnce(&mut [u32]) -> R) -> R {
    MARKS.with(|m| {
        let mut m = m.borrow_mut();
        if m.len() < n {
            m.resize(n, NONE);
        }
        f(&mut m[..n])
    })
}

/// Per-element local matrices computed in parallel (`f` fills one block of `len` values).
fn locals(
    el: &Elements,
    len: usize,
    f: impl Fn(usize, &mut [f64]) -> Result<(), FemError> + Sync,
) -> Result<Vec<f64>, FemError> {
    let mut out = vec![0.0; el.num_elements() * len];
    let failed = out
        .par_chunks_mut(len)
        .with_min_len(1024)
        .enumerate()
        .try_for_each(|(e, block)| f(e, block))
        .is_err();
    if failed {
        // Which error a parallel loop stops at depends on the schedule: name the first.
        return Err(first_error(el, |e| f(e, &mut vec![0.0; len])));
    }
    Ok(out)
}

/// Slot of the node pair {i, j} (i ≠ j) among an element's k(k−1)/2 pairs, in the order
/// (0,1), (0,2), (0,3), (1,2), (1,3), (2,3) (triangles: the first two, then (1,2)).
const fn pair_slot(k: usize, i: usize, j: usize) -> usize {
    let (i, j) = if i < j { (i, j) } else { (j, i) };
    i * (2 * k - i - 1) / 2 + (j - i - 1)
}

/// The cotangent weights of element `e`'s node pairs, one per [`pair_slot`]: for a triangle
/// ½·cot of the angle opposite each pair; for a tet the FEM weight −V·∇φ_i·∇φ_j
/// (= l_ij·cot θ_ij / 6 with θ the dihedral angle at the opposite edge).
fn cot_weights(el: &Elements, e: usize, out: &mut [f64]) -> Result<(), FemError> {
    match el.kind {
        ElementKind::Triangle => {
            let n = el.element(e);
            let p = [el.point(n[0]), el.point(n[1]), el.point(n[2])];
            let a2 = norm(cross(sub(p[1], p[0]), sub(p[2], p[0])));
            if a2 == 0.0 || !a2.is_finite() {
                return Err(FemError::DegenerateElement(e));
            }
            for c in 0..3 {
                let (i, j) = ((c + 1) % 3, (c + 2) % 3);
                // cot of the angle at c = (u·v)/|u×v|, u, v the edges from c.
                out[pair_slot(3, i, j)] = 0.5 * dot(sub(p[i], p[c]), sub(p[j], p[c])) / a2;
            }
        }
        ElementKind::Tetrahedron => {
            // ∇φ_i = c_i / det with c_1..3 = b×c, c×a, a×b, c_0 = −Σ, and V = |det|/6, so
            // −V ∇φ_i·∇φ_j = −(c_i·c_j) / (6|det|): one division per tet.
            let (c, det) = el.tet_cofactors(e)?;
            let g = [
                std::array::from_fn(|x| -(c[0][x] + c[1][x] + c[2][x])),
                c[0],
                c[1],
                c[2],
            ];
            let f = -1.0 / (6.0 * det.abs());
            for i in 0..4 {
                for j in i + 1..4 {
                    out[pair_slot(4, i, j)] = f * dot(g[i], g[j]);
                }
            }
        }
    }
    Ok(())
}

/// Row `li` of an element's libigl cotmatrix block from its [`cot_weights`] `w`, times
/// `scale`: the weights off the diagonal, −Σ of the row's weights on it (negative
/// semidefinite, rows sum to 0). Only the weights are stored: 3 or 6 values per element,
/// not 9 or 16.
fn cot_row<const K: usize>(w: &[f64], li: usize, scale: f64, out: &mut [f64; 36]) {
    // pair_slot(K, li, lj) by table: this runs once per (node, element) and the
    // arithmetic form costs more than the lookup.
    const SLOTS: [[[usize; 4]; 4]; 2] = {
        let mut t = [[[0; 4]; 4]; 2];
        let mut k = 3;
        while k <= 4 {
            let mut i = 0;
            while i < k {
                let mut j = 0;
                while j < k {
                    if i != j {
                        t[k - 3][i][j] = pair_slot(k, i, j);
                    }
                    j += 1;
                }
                i += 1;
            }
            k += 1;
        }
        t
    };
    let slots = &SLOTS[K - 3][li];
    let mut s = 0.0;
    for lj in (0..K).filter(|&lj| lj != li) {
        let x = w[slots[lj]];
        s += x;
        out[lj] = x * scale;
    }
    out[li] = -s * scale;
}

/// The cotangent matrix times `scale` (1: libigl's cotmatrix; −ρ: PyMesh's laplacian).
fn scaled_cotmatrix(el: &Elements, scale: f64) -> Result<SparseMatrix, FemError> {
    fn with<const K: usize>(el: &Elements, scale: f64) -> Result<SparseMatrix, FemError> {
        // Kept per element (3 or 6 values): recomputing them at each of the k nodes costs
        // more than writing and reading them back (measured on the 1M-tet box).
        let np = K * (K - 1) / 2;
        let w = locals(el, np, |e, b| cot_weights(el, e, b))?;
        Ok(gather::<1, K>(el, |e, li, out| {
            cot_row::<K>(&w[e * np..(e + 1) * np], li, scale, out);
            true
        })
        .expect("cotangent rows never fail"))
    }
    match el.kind {
        ElementKind::Triangle => with::<3>(el, scale),
        ElementKind::Tetrahedron => with::<4>(el, scale),
    }
}

/// libigl's `cotmatrix`: n×n, off-diagonal ½(cot α + cot β) per edge (triangles) or the
/// tets' cotangent weights, diagonal −Σ of the row: negative semidefinite.
///
/// # Errors
/// [`FemError::DegenerateElement`] for a zero-area triangle or zero-volume tet.
pub fn cotmatrix(el: &Elements) -> Result<SparseMatrix, FemError> {
    scaled_cotmatrix(el, 1.0)
}

/// PyMesh's `laplacian`: ∫ ∇φ_j·∇φ_k · ρ, n×n, positive semidefinite (= −ρ·cotmatrix).
///
/// # Errors
/// As [`cotmatrix`].
pub fn laplacian(el: &Elements, density: f64) -> Result<SparseMatrix, FemError> {
    scaled_cotmatrix(el, -density)
}

/// PyMesh's `mass`: consistent mass ∫ φ_j φ_k · ρ — triangle area·(1/6 diagonal, 1/12
/// off), tet volume·(1/10, 1/20). Entries sum to ρ·(total area or volume).
///
/// # Errors
/// None today (zero-measure elements contribute zeros); kept fallible like the others.
pub fn mass(el: &Elements, density: f64) -> Result<SparseMatrix, FemError> {
    let (dg, off) = match el.kind {
        ElementKind::Triangle => (1.0 / 6.0, 1.0 / 12.0),
        ElementKind::Tetrahedron => (1.0 / 10.0, 1.0 / 20.0),
    };
    let measure = locals(el, 1, |e, b| {
        b[0] = el.measure(e) * density;
        Ok(())
    })?;
    fn with<const K: usize>(el: &Elements, measure: &[f64], dg: f64, off: f64) -> SparseMatrix {
        gather::<1, K>(el, |e, li, out| {
            for (lj, o) in out.iter_mut().take(K).enumerate() {
                *o = measure[e] * if li == lj { dg } else { off };
            }
            true
        })
        .expect("mass rows never fail")
    }
    Ok(match el.kind {
        ElementKind::Triangle => with::<3>(el, &measure, dg, off),
        ElementKind::Tetrahedron => with::<4>(el, &measure, dg, off),
    })
}

/// Sums per-element node values (`per` values per element) into each node, in element
/// order: a diagonal matrix.
fn node_sums(el: &Elements, per_node: &[f64]) -> SparseMatrix {
    let n = el.num_vertices();
    let k = el.per();
    let inc = Incidence::new(el);
    let d: Vec<f64> = (0..n)
        .into_par_iter()
        .with_min_len(4096)
        .map(|i| inc.of(i).map(|(e, li)| per_node[e * k + li]).sum())
        .collect();
    SparseMatrix::diagonal(&d)
}

/// PyMesh's `lumped_mass` (= libigl's `MASSMATRIX_TYPE_BARYCENTRIC`): diagonal, each node
/// gets ρ·measure/k from every element around it (k = 3 or 4).
///
/// # Errors
/// None today; fallible like the others.
pub fn lumped_mass(el: &Elements, density: f64) -> Result<SparseMatrix, FemError> {
    let k = el.per();
    let per = locals(el, k, |e, b| {
        b.fill(el.measure(e) * density / k as f64);
        Ok(())
    })?;
    Ok(node_sums(el, &per))
}

/// libigl's `MASSMATRIX_TYPE_VORONOI` for triangles: the mixed Voronoi area of Meyer et
/// al. 2003 — per non-obtuse triangle the Voronoi cell of each corner,
/// ⅛(|e_ij|² cot θ_k + |e_ik|² cot θ_j); in an obtuse triangle A/2 to the obtuse corner and
/// A/4 to the others. Diagonal.
///
/// # Errors
/// [`FemError::Unsupported`] on tets (libigl has no Voronoi mass for them).
pub fn voronoi_mass(el: &Elements) -> Result<SparseMatrix, FemError> {
    if el.kind != ElementKind::Triangle {
        return Err(FemError::Unsupported(
            "voronoi_mass is defined for triangles only (use lumped_mass on tets)".into(),
        ));
    }
    let per = locals(el, 3, |e, b| {
        let n = el.element(e);
        let p = [el.point(n[0]), el.point(n[1]), el.point(n[2])];
        let a2 = norm(cross(sub(p[1], p[0]), sub(p[2], p[0])));
        let area = 0.5 * a2;
        // dots[c] = (p_i − p_c)·(p_j − p_c); the angle at c is obtuse iff dots[c] < 0.
        let mut dots = [0.0; 3];
        for c in 0..3 {
            let (i, j) = ((c + 1) % 3, (c + 2) % 3);
            dots[c] = dot(sub(p[i], p[c]), sub(p[j], p[c]));
        }
        if let Some(c) = (0..3).find(|&c| dots[c] < 0.0) {
            b.fill(0.25 * area);
            b[c] = 0.5 * area;
            return Ok(());
        }
        if a2 == 0.0 {
            b.fill(0.0);
            return Ok(());
        }
        for c in 0..3 {
            let (i, j) = ((c + 1) % 3, (c + 2) % 3);
            let l2 = |u: [f64; 3], v: [f64; 3]| dot(sub(u, v), sub(u, v));
            // cot θ_x = dots[x] / a2.
            b[c] = (l2(p[c], p[i]) * dots[j] + l2(p[c], p[j]) * dots[i]) / (8.0 * a2);
        }
        Ok(())
    })?;
    Ok(node_sums(el, &per))
}

/// PyMesh's `graph_laplacian`: −1 on the diagonal and 1/deg(i) for each neighbour j of i
/// (nodes sharing an element edge); an isolated node's row is just −1.
pub fn graph_laplacian(el: &Elements) -> SparseMatrix {
    let n = el.num_vertices();
    let inc = Incidence::new(el);
    let rows: Vec<Vec<u32>> = (0..n)
        .into_par_iter()
        .with_min_len(1024)
        .map(|i| {
            let mut nb: Vec<u32> = inc
                .of(i)
                .flat_map(|(e, _)| el.element(e).iter().copied())
                .filter(|&j| j as usize != i)
                .collect();
            nb.push(i as u32);
            nb.sort_unstable();
            nb.dedup();
            nb
        })
        .collect();
    let mut indptr = Vec::with_capacity(n + 1);
    indptr.push(0);
    let mut indices = Vec::new();
    let mut data = Vec::new();
    for (i, nb) in rows.iter().enumerate() {
        let deg = (nb.len() - 1) as f64;
        for &j in nb {
            indices.push(j);
            data.push(if j as usize == i { -1.0 } else { 1.0 / deg });
        }
        indptr.push(indices.len());
    }
    SparseMatrix {
        rows: n,
        cols: n,
        indptr,
        indices,
        data,
    }
}

/// Elasticity needs elements that fill the space: triangles in 2D or tets in 3D.
fn check_solid(el: &Elements, what: &str) -> Result<(), FemError> {
    let ok = match el.kind {
        ElementKind::Triangle => el.dim == 2,
        ElementKind::Tetrahedron => el.dim == 3,
    };
    if ok {
        Ok(())
    } else {
        Err(FemError::Unsupported(format!(
            "{what} needs a 2D triangle mesh or a tet mesh, not a surface in 3D"
        )))
    }
}

/// The s×(k·d) tensor-strain operator of element `e` (row-major): row v is the Voigt slot
/// (a, b) of ½(∇u + ∇uᵀ), column j·d + c the component c of node j.
fn strain_block(g: &[[f64; 3]; 4], k: usize, d: usize, out: &mut [f64]) {
    let kd = k * d;
    for (v, &(a, b)) in voigt_pairs(d).iter().enumerate() {
        for j in 0..k {
            if a == b {
                out[v * kd + j * d + a] = g[j][a];
            } else {
                out[v * kd + j * d + a] = 0.5 * g[j][b];
                out[v * kd + j * d + b] = 0.5 * g[j][a];
            }
        }
    }
}

/// PyMesh's `stiffness`: for element e, K_e = ρ·|e|·Bᵀ W C B with B the tensor-strain
/// operator, C the Voigt tensor of [`Material::tensor_voigt`] and W = diag(1, …, 2, …)
/// (shear slots count twice in σ:ε). (nd)×(nd), symmetric PSD with the rigid motions in its
/// null space. Plane stress in 2D.
///
/// For the isotropic C that product has the closed form used here, block (i, j) entry
/// (a, b) = ρ|e|·(λ ∂_a φ_i ∂_b φ_j + μ ∂_b φ_i ∂_a φ_j + μ δ_ab ∇φ_i·∇φ_j), so only the
/// gradients are kept per element (13 values, not the 144 of a 12×12 block).
///
/// # Errors
/// [`FemError::Unsupported`] on a surface in 3D; [`FemError::DegenerateElement`].
pub fn stiffness(el: &Elements, material: &Material) -> Result<SparseMatrix, FemError> {
    check_solid(el, "stiffness")?;
    let d = el.dim;
    let (lambda, mu) = material.lame(d);
    fn with<const D: usize, const K: usize>(
        el: &Elements,
        density: f64,
        lambda: f64,
        mu: f64,
    ) -> Result<SparseMatrix, FemError> {
        let kd = K * D;
        gather::<D, K>(el, |e, li, out| {
            let Ok((g, vol)) = el.gradients(e) else {
                return false;
            };
            let (gi, f) = (g[li], vol * density);
            for (lj, gj) in g.iter().take(K).enumerate() {
                let gg: f64 = (0..D).map(|x| gi[x] * gj[x]).sum();
                for a in 0..D {
                    for b in 0..D {
                        let diag = if a == b { gg } else { 0.0 };
                        // Products paired so block (j, i) is bitwise the transpose of (i, j).
                        out[a * kd + lj * D + b] =
                            f * (lambda * (gi[a] * gj[b]) + mu * (gi[b] * gj[a] + diag));
                    }
                }
            }
            true
        })
        .ok_or_else(|| first_error(el, |e| el.gradients(e).map(|_| ())))
    }
    if d == 2 {
        with::<2, 3>(el, material.density, lambda, mu)
    } else {
        with::<3, 4>(el, material.density, lambda, mu)
    }
}

/// PyMesh's `displacement_strain`: (m·s)×(n·d), row e·s + v gives the Voigt slot v of the
/// strain ½(∇u + ∇uᵀ) of element e for the node-major displacement u.
///
/// # Errors
/// As [`stiffness`].
pub fn displacement_strain(el: &Elements) -> Result<SparseMatrix, FemError> {
    check_solid(el, "displacement_strain")?;
    let (k, d) = (el.per(), el.dim);
    let s = voigt_size(d);
    let kd = k * d;
    let local = locals(el, s * kd, |e, out| {
        let (g, _) = el.gradients(e)?;
        strain_block(&g, k, d, out);
        Ok(())
    })?;
    let m = el.num_elements();
    let mut ri = Vec::with_capacity(local.len());
    let mut ci = Vec::with_capacity(local.len());
    for e in 0..m {
        let nodes = el.element(e);
        for v in 0..s {
            for &node in nodes {
                for c in 0..d {
                    ri.push((e * s + v) as u32);
                    ci.push(node * d as u32 + c as u32);
                }
            }
        }
    }
    let mut m = SparseMatrix::from_triplets(m * s, el.num_vertices() * d, &ri, &ci, &local)?;
    drop_zeros(&mut m);
    Ok(m)
}

/// PyMesh's `elasticity_tensor` (block diagonal, per element the Voigt tensor of
/// [`Material::tensor_voigt`]); with `engineering`, `engineer_strain_stress`: the same with
/// the shear columns doubled, as PyMesh's EngineerStrainStressAssembler.
///
/// # Errors
/// As [`stiffness`] (except degeneracy: the tensor does not depend on the geometry).
pub fn elasticity_tensor(
    el: &Elements,
    material: &Material,
    engineering: bool,
) -> Result<SparseMatrix, FemError> {
    check_solid(el, "elasticity_tensor")?;
    let d = el.dim;
    let s = voigt_size(d);
    let mut c = material.tensor_voigt(d);
    if engineering {
        for r in 0..s {
            for q in d..s {
                c[r * s + q] *= 2.0;
            }
        }
    }
    let m = el.num_elements();
    let nz: Vec<(usize, usize, f64)> = (0..s)
        .flat_map(|r| (0..s).map(move |q| (r, q)))
        .filter(|&(r, q)| c[r * s + q] != 0.0)
        .map(|(r, q)| (r, q, c[r * s + q]))
        .collect();
    let mut ri = Vec::with_capacity(m * nz.len());
    let mut ci = Vec::with_capacity(m * nz.len());
    let mut vals = Vec::with_capacity(m * nz.len());
    for e in 0..m {
        for &(r, q, v) in &nz {
            ri.push((e * s + r) as u32);
            ci.push((e * s + q) as u32);
            vals.push(v);
        }
    }
    SparseMatrix::from_triplets(m * s, m * s, &ri, &ci, &vals)
}

/// PyMesh's `rigid_motion`: (d + r)×(n·d) — the d translations (row a has 1 at every
/// unknown of component a), then the r infinitesimal rotations (r = 1 in 2D: (−y, x); 3D:
/// e_q × x for each axis q). K·Rᵀ = 0 for the stiffness K.
///
/// # Errors
/// As [`stiffness`] (except degeneracy).
pub fn rigid_motion(el: &Elements) -> Result<SparseMatrix, FemError> {
    check_solid(el, "rigid_motion")?;
    let d = el.dim;
    let n = el.num_vertices();
    let r = if d == 2 { 1 } else { 3 };
    let mut ri = Vec::new();
    let mut ci = Vec::new();
    let mut vals = Vec::new();
    for a in 0..d {
        for i in 0..n {
            ri.push(a as u32);
            ci.push((i * d + a) as u32);
            vals.push(1.0);
        }
    }
    for q in 0..r {
        for i in 0..n {
            let p = el.point(i as u32);
            let u = if d == 2 {
                [-p[1], p[0], 0.0]
            } else {
                let mut axis = [0.0; 3];
                axis[q] = 1.0;
                cross(axis, p)
            };
            for (a, &ua) in u.iter().enumerate().take(d) {
                if ua != 0.0 {
                    ri.push((d + q) as u32);
                    ci.push((i * d + a) as u32);
                    vals.push(ua);
                }
            }
        }
    }
    SparseMatrix::from_triplets(d + r, n * d, &ri, &ci, &vals)
}

/// PyMesh's `gradient`: (m·d)×n, row e·d + a gives ∂_a of the P1 field on element e (d =
/// the mesh's dimension; a surface in 3D has 3D tangent gradients).
///
/// # Errors
/// [`FemError::DegenerateElement`].
pub fn gradient(el: &Elements) -> Result<SparseMatrix, FemError> {
    let (k, d) = (el.per(), el.dim);
    let local = locals(el, k * d, |e, out| {
        let (g, _) = el.gradients(e)?;
        for a in 0..d {
            for j in 0..k {
                out[a * k + j] = g[j][a];
            }
        }
        Ok(())
    })?;
    let m = el.num_elements();
    let mut ri = Vec::with_capacity(local.len());
    let mut ci = Vec::with_capacity(local.len());
    for e in 0..m {
        let nodes = el.element(e);
        for a in 0..d {
            for &node in nodes {
                ri.push((e * d + a) as u32);
                ci.push(node);
            }
        }
    }
    SparseMatrix::from_triplets(m * d, el.num_vertices(), &ri, &ci, &local)
}

/// Removes stored zeros (structural zeros of the element operators).
fn drop_zeros(m: &mut SparseMatrix) {
    let mut w = 0;
    let mut indptr = Vec::with_capacity(m.rows + 1);
    indptr.push(0);
    for i in 0..m.rows {
        for k in m.indptr[i]..m.indptr[i + 1] {
            if m.data[k] != 0.0 {
                m.indices[w] = m.indices[k];
                m.data[w] = m.data[k];
                w += 1;
            }
        }
        indptr.push(w);
    }
    m.indices.truncate(w);
    m.data.truncate(w);
    m.indptr = indptr;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_slots_enumerate_the_pairs() {
        for k in [3, 4] {
            let mut seen = Vec::new();
            for i in 0..k {
                for j in i + 1..k {
                    assert_eq!(pair_slot(k, i, j), pair_slot(k, j, i));
                    seen.push(pair_slot(k, i, j));
                }
            }
            assert_eq!(seen, (0..k * (k - 1) / 2).collect::<Vec<_>>());
        }
    }

    /// The incidence lists every use of a node in corner order, for any number of
    /// ranges (thread counts), including unused nodes and repeated corners.
    #[test]
    fn incidence_matches_the_definition() {
        let vertices = vec![0.0; 3 * 50];
        let nodes: Vec<u32> = (0..4 * 97u32).map(|p| (p * 37 + p / 5) % 47).collect();
        let el = Elements {
            dim: 3,
            vertices: &vertices,
            nodes: &nodes,
            kind: ElementKind::Tetrahedron,
        };
        for threads in 1..=3 {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let inc = pool.install(|| Incidence::new(&el));
            for i in 0..50 {
                let want: Vec<(usize, usize)> = (0..nodes.len())
                    .filter(|&p| nodes[p] as usize == i)
                    .map(|p| (p / 4, p % 4))
                    .collect();
                assert_eq!(inc.of(i).collect::<Vec<_>>(), want, "node {i}");
            }
        }
    }
}
