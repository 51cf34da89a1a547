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

/// For each node, the (element, local index) pairs of the elements using it, in element
/// order: a CSR of `num_vertices + 1` offsets and the packed pairs.
fn incidence(el: &Elements) -> (Vec<usize>, Vec<(u32, u8)>) {
    let n = el.num_vertices();
    let k = el.per();
    let mut start = vec![0usize; n + 1];
    for &v in el.nodes {
        start[v as usize + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut next = start.clone();
    let mut pairs = vec![(0u32, 0u8); el.nodes.len()];
    for (p, &v) in el.nodes.iter().enumerate() {
        let slot = &mut next[v as usize];
        pairs[*slot] = ((p / k) as u32, (p % k) as u8);
        *slot += 1;
    }
    (start, pairs)
}

/// Sums element matrices into the global matrix. `local` holds, per element, a
/// (k·d)×(k·d) row-major block over the element's node-major unknowns. Each global row is
/// gathered from the elements around its node (in element order), sorted by column and
/// summed, so the sums are the same for any thread count.
fn gather(el: &Elements, d: usize, local: &[f64]) -> SparseMatrix {
    let n = el.num_vertices();
    let k = el.per();
    let kd = k * d;
    let (start, pairs) = incidence(el);
    const CHUNK: usize = 2048;
    let chunks: Vec<(Vec<usize>, Vec<u32>, Vec<f64>)> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let (lo, hi) = (c * CHUNK, ((c + 1) * CHUNK).min(n));
            let mut lens = Vec::with_capacity((hi - lo) * d);
            let mut cols = Vec::new();
            let mut vals = Vec::new();
            // (neighbour node j, element e, local index of i, local index of j), sorted by
            // (j, e, lj): runs of one j in element order — the order every sum follows.
            let mut nb: Vec<(u32, u32, u8, u8)> = Vec::new();
            for i in lo..hi {
                nb.clear();
                for &(e, li) in &pairs[start[i]..start[i + 1]] {
                    for (lj, &j) in el.element(e as usize).iter().enumerate() {
                        nb.push((j, e, li, lj as u8));
                    }
                }
                nb.sort_unstable_by_key(|&(j, e, _, lj)| (j, e, lj));
                for a in 0..d {
                    let before = cols.len();
                    let mut r = 0;
                    while r < nb.len() {
                        let j = nb[r].0;
                        let end = r + nb[r..].iter().take_while(|t| t.0 == j).count();
                        for b in 0..d {
                            let mut sum = 0.0;
                            for &(_, e, li, lj) in &nb[r..end] {
                                let row = e as usize * kd * kd + (li as usize * d + a) * kd;
                                sum += local[row + lj as usize * d + b];
                            }
                            cols.push(j * d as u32 + b as u32);
                            vals.push(sum);
                        }
                        r = end;
                    }
                    lens.push(cols.len() - before);
                }
            }
            (lens, cols, vals)
        })
        .collect();
    let total: usize = chunks.iter().map(|c| c.1.len()).sum();
    let mut indptr = Vec::with_capacity(n * d + 1);
    indptr.push(0);
    let mut indices = Vec::with_capacity(total);
    let mut data = Vec::with_capacity(total);
    for (lens, cols, vals) in chunks {
        for l in lens {
            indptr.push(indptr.last().unwrap() + l);
        }
        indices.extend_from_slice(&cols);
        data.extend_from_slice(&vals);
    }
    SparseMatrix {
        rows: n * d,
        cols: n * d,
        indptr,
        indices,
        data,
    }
}

/// Per-element local matrices computed in parallel (`f` fills one block of `len` values).
fn locals(
    el: &Elements,
    len: usize,
    f: impl Fn(usize, &mut [f64]) -> Result<(), FemError> + Sync,
) -> Result<Vec<f64>, FemError> {
    let mut out = vec![0.0; el.num_elements() * len];
    out.par_chunks_mut(len)
        .with_min_len(1024)
        .enumerate()
        .try_for_each(|(e, block)| f(e, block))?;
    Ok(out)
}

/// The cotangent weights of element `e`'s node pairs: for a triangle ½·cot of the angle
/// opposite each pair; for a tet the FEM weight −V·∇φ_i·∇φ_j (= l_ij·cot θ_ij / 6 with θ
/// the dihedral angle at the opposite edge). Row-major k×k, diagonal = −Σ of the row, so
/// the block is libigl's cotmatrix block (negative semidefinite, rows sum to 0).
fn cot_block(el: &Elements, e: usize, out: &mut [f64]) -> Result<(), FemError> {
    let k = el.per();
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
                let w = 0.5 * dot(sub(p[i], p[c]), sub(p[j], p[c])) / a2;
                out[i * 3 + j] = w;
                out[j * 3 + i] = w;
            }
        }
        ElementKind::Tetrahedron => {
            let (g, vol) = el.gradients(e)?;
            for i in 0..4 {
                for j in i + 1..4 {
                    let w = -vol * dot(g[i], g[j]);
                    out[i * 4 + j] = w;
                    out[j * 4 + i] = w;
                }
            }
        }
    }
    for i in 0..k {
        let s: f64 = (0..k).filter(|&j| j != i).map(|j| out[i * k + j]).sum();
        out[i * k + i] = -s;
    }
    Ok(())
}

/// libigl's `cotmatrix`: n×n, off-diagonal ½(cot α + cot β) per edge (triangles) or the
/// tets' cotangent weights, diagonal −Σ of the row: negative semidefinite.
///
/// # Errors
/// [`FemError::DegenerateElement`] for a zero-area triangle or zero-volume tet.
pub fn cotmatrix(el: &Elements) -> Result<SparseMatrix, FemError> {
    let k = el.per();
    let local = locals(el, k * k, |e, b| cot_block(el, e, b))?;
    Ok(gather(el, 1, &local))
}

/// PyMesh's `laplacian`: ∫ ∇φ_j·∇φ_k · ρ, n×n, positive semidefinite (= −ρ·cotmatrix).
///
/// # Errors
/// As [`cotmatrix`].
pub fn laplacian(el: &Elements, density: f64) -> Result<SparseMatrix, FemError> {
    let k = el.per();
    let local = locals(el, k * k, |e, b| {
        cot_block(el, e, b)?;
        for v in b.iter_mut() {
            *v *= -density;
        }
        Ok(())
    })?;
    Ok(gather(el, 1, &local))
}

/// PyMesh's `mass`: consistent mass ∫ φ_j φ_k · ρ — triangle area·(1/6 diagonal, 1/12
/// off), tet volume·(1/10, 1/20). Entries sum to ρ·(total area or volume).
///
/// # Errors
/// None today (zero-measure elements contribute zeros); kept fallible like the others.
pub fn mass(el: &Elements, density: f64) -> Result<SparseMatrix, FemError> {
    let k = el.per();
    let (dg, off) = match el.kind {
        ElementKind::Triangle => (1.0 / 6.0, 1.0 / 12.0),
        ElementKind::Tetrahedron => (1.0 / 10.0, 1.0 / 20.0),
    };
    let local = locals(el, k * k, |e, b| {
        let m = el.measure(e) * density;
        for i in 0..k {
            for j in 0..k {
                b[i * k + j] = m * if i == j { dg } else { off };
            }
        }
        Ok(())
    })?;
    Ok(gather(el, 1, &local))
}

/// Sums per-element node values (`per` values per element) into each node, in element
/// order: a diagonal matrix.
fn node_sums(el: &Elements, per_node: &[f64]) -> SparseMatrix {
    let n = el.num_vertices();
    let k = el.per();
    let (start, pairs) = incidence(el);
    let d: Vec<f64> = (0..n)
        .into_par_iter()
        .with_min_len(4096)
        .map(|i| {
            pairs[start[i]..start[i + 1]]
                .iter()
                .map(|&(e, li)| per_node[e as usize * k + li as usize])
                .sum()
        })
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
    let (start, pairs) = incidence(el);
    let rows: Vec<Vec<u32>> = (0..n)
        .into_par_iter()
        .with_min_len(1024)
        .map(|i| {
            let mut nb: Vec<u32> = pairs[start[i]..start[i + 1]]
                .iter()
                .flat_map(|&(e, _)| el.element(e as usize).iter().copied())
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
/// # Errors
/// [`FemError::Unsupported`] on a surface in 3D; [`FemError::DegenerateElement`].
pub fn stiffness(el: &Elements, material: &Material) -> Result<SparseMatrix, FemError> {
    check_solid(el, "stiffness")?;
    let (k, d) = (el.per(), el.dim);
    let s = voigt_size(d);
    let kd = k * d;
    let c = material.tensor_voigt(d);
    let normal = d;
    let local = locals(el, kd * kd, |e, out| {
        let (g, vol) = el.gradients(e)?;
        // s ≤ 6 rows of k·d ≤ 12 columns: fixed arrays, no allocation per element.
        let mut bm = [0.0; 72];
        strain_block(&g, k, d, &mut bm[..s * kd]);
        // wcb = W C B (s × kd).
        let mut wcb = [0.0; 72];
        for r in 0..s {
            let w = if r < normal { 1.0 } else { 2.0 };
            for q in 0..s {
                let crq = c[r * s + q] * w;
                if crq != 0.0 {
                    for x in 0..kd {
                        wcb[r * kd + x] += crq * bm[q * kd + x];
                    }
                }
            }
        }
        let f = vol * material.density;
        for x in 0..kd {
            for y in x..kd {
                let v: f64 = (0..s)
                    .map(|r| bm[r * kd + x] * wcb[r * kd + y])
                    .sum::<f64>()
                    * f;
                out[x * kd + y] = v;
                out[y * kd + x] = v;
            }
        }
        Ok(())
    })?;
    Ok(gather(el, d, &local))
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
