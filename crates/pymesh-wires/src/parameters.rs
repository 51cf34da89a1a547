//! PyMesh's `Parameters` / `ParameterManager` (reference pymesh-anchor.md §4.5):
//! thickness per symmetry orbit and vertex offsets per orbit, their DOF layouts, and the
//! JSON files that set them.
//!
//! DOF layout (`create` / `create_isotropic`): one thickness parameter per orbit
//! (reflective orbits for `orthotropic`, cubic for `isotropic`; vertex or edge orbits by
//! the thickness type), then the offset parameters:
//! - orthotropic: one per (vertex orbit, axis) where the orbit is not entirely on the
//!   cell's mid-plane of that axis and lies strictly inside the cell along it;
//! - isotropic: for each cubic vertex orbit, the absolute reduced coordinates of its
//!   smallest vertex, skipping 0 and the cell boundary, equal values grouped: one
//!   parameter per group; it moves every coordinate of the orbit with that magnitude.
//!
//! An offset value is a fraction of the half cell: vertex coordinate a moves by
//! `sign(x_a − c_a) · half_a · value`.
//!
//! Files: a *modifier* (PyMesh's `load_modifier` JSON):
//! `{"orbit_type": "orthotropic"|"isotropic", "thickness": {"type": "vertex_orbit"|
//! "edge_orbit", "default": t, "effective_orbits": [ids], "thickness": [value|"{var}"]},
//! "vertex_offset": {"type": "vertex_orbit", "effective_orbits": [ids],
//! "offset_percentages": [[dx, dy, dz] | [x, y]]}}`, or a *DOF file*
//! `{"dof_type": "isotropic"|"orthotropic", "thickness_type": "vertex"|"edge", "dof": [..]}`
//! (values in layout order; extra values ignored, as PyMesh). `"default_thickness"` at the
//! top level sets the default of either. A value `"{name}"` is a variable, bound per cell
//! from the guide mesh's cell attribute `name`.

use std::collections::BTreeMap;

use serde_json::Value as Json;

use crate::WireError;
use crate::network::Network;
use crate::symmetry::{Orbits, compute_symmetry_orbits, count};

/// Relative tolerance (of the largest extent) for "on the mid-plane / boundary" and
/// equal magnitudes: the symmetry snapping step.
const TOL: f64 = 1e-7;

/// Which symmetry group the orbits come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OrbitType {
    /// Reflections in the axis planes.
    Orthotropic,
    /// The cube's symmetries.
    Isotropic,
}

/// What a thickness parameter is attached to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThicknessType {
    /// Vertex orbits → per-vertex thickness.
    Vertex,
    /// Edge orbits → per-edge thickness.
    Edge,
}

/// A parameter value: a number or a variable bound per cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number.
    Const(f64),
    /// `{name}`: the cell's attribute `name`.
    Var(String),
}

impl Value {
    fn eval(&self, vars: &BTreeMap<String, f64>) -> Result<f64, WireError> {
        match self {
            Value::Const(x) => Ok(*x),
            Value::Var(v) => vars.get(v).copied().ok_or_else(|| {
                WireError::Parameters(format!(
                    "variable {{{v}}} is not a cell attribute of the guide (known: {})",
                    if vars.is_empty() {
                        "none".to_string()
                    } else {
                        vars.keys().cloned().collect::<Vec<_>>().join(", ")
                    }
                ))
            }),
        }
    }

    fn parse(j: &Json, what: &str) -> Result<Value, WireError> {
        match j {
            Json::Number(x) => Ok(Value::Const(x.as_f64().unwrap_or(f64::NAN))),
            Json::String(s) => {
                let t = s.trim();
                if let Some(inner) = t.strip_prefix('{').and_then(|r| r.strip_suffix('}')) {
                    Ok(Value::Var(inner.trim().to_string()))
                } else {
                    t.parse::<f64>().map(Value::Const).map_err(|_| {
                        WireError::Parameters(format!("{what}: {s:?} is not a number or {{var}}"))
                    })
                }
            }
            _ => Err(WireError::Parameters(format!(
                "{what}: expected a number or \"{{var}}\""
            ))),
        }
    }
}

/// How an offset parameter moves the vertices of its orbit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OffsetKind {
    /// Orthotropic: along one axis.
    Axis(usize),
    /// Isotropic: every coordinate whose |reduced value| equals this magnitude.
    Magnitude(f64),
}

/// One offset parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct OffsetParam {
    /// The vertex orbit it moves.
    pub orbit: u32,
    /// Which coordinates.
    pub kind: OffsetKind,
    /// The value (fraction of the half cell).
    pub value: Value,
}

/// Thickness and offset parameters of a unit pattern.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// Thickness where no parameter applies (PyMesh's default 0.5).
    pub default_thickness: f64,
    /// The orbits' group.
    pub orbit_type: OrbitType,
    /// Per-vertex or per-edge thickness.
    pub thickness_type: ThicknessType,
    /// (orbit, value) thickness parameters.
    pub thickness: Vec<(u32, Value)>,
    /// Offset parameters.
    pub offsets: Vec<OffsetParam>,
}

/// The DOF layout of a pattern: how many thickness and offset parameters it has.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Number of thickness parameters (one per orbit).
    pub num_thickness: usize,
    /// The offset parameters (values 0).
    pub offsets: Vec<(u32, OffsetKind)>,
}

impl Layout {
    /// Thickness parameters + offset parameters.
    pub fn num_dofs(&self) -> usize {
        self.num_thickness + self.offsets.len()
    }
}

/// Reduced coordinates (about the bbox centre), half sizes and tolerance.
struct Cell {
    r: Vec<[f64; 3]>,
    half: [f64; 3],
    tol: f64,
}

fn cell(n: &Network) -> Cell {
    let (lo, hi) = n.bbox().unwrap_or((vec![0.0; n.dim], vec![0.0; n.dim]));
    let d = n.dim;
    let mut half = [0.0; 3];
    let mut c = [0.0; 3];
    for a in 0..d {
        half[a] = 0.5 * (hi[a] - lo[a]);
        c[a] = 0.5 * (hi[a] + lo[a]);
    }
    let ext = 2.0 * half.iter().fold(0.0f64, |m, &x| m.max(x));
    let r = (0..n.num_vertices())
        .map(|i| {
            let p = n.point(i);
            [
                p[0] - c[0],
                p[1] - c[1],
                if d == 3 { p[2] - c[2] } else { 0.0 },
            ]
        })
        .collect();
    Cell {
        r,
        half,
        tol: TOL * ext.max(f64::MIN_POSITIVE),
    }
}

fn members(labels: &[u32], k: usize) -> Vec<Vec<usize>> {
    let mut m = vec![Vec::new(); k];
    for (i, &l) in labels.iter().enumerate() {
        m[l as usize].push(i);
    }
    m
}

/// The DOF layout of `n` for an orbit and thickness type (`create` / `create_isotropic`).
pub fn layout(n: &Network, orbits: &Orbits, ot: OrbitType, tt: ThicknessType) -> Layout {
    let (v_orb, e_orb) = match ot {
        OrbitType::Orthotropic => (&orbits.vertex, &orbits.edge),
        OrbitType::Isotropic => (&orbits.vertex_cubic, &orbits.edge_cubic),
    };
    let num_thickness = match tt {
        ThicknessType::Vertex => count(v_orb),
        ThicknessType::Edge => count(e_orb),
    };
    let c = cell(n);
    let mut offsets = Vec::new();
    for (o, m) in members(v_orb, count(v_orb)).iter().enumerate() {
        match ot {
            OrbitType::Orthotropic => {
                for a in 0..n.dim {
                    let all_mid = m.iter().all(|&v| c.r[v][a].abs() <= c.tol);
                    let inside = m.iter().all(|&v| c.r[v][a].abs() < c.half[a] - c.tol);
                    if !all_mid && inside {
                        offsets.push((o as u32, OffsetKind::Axis(a)));
                    }
                }
            }
            OrbitType::Isotropic => {
                let seed = m[0];
                let mut mags: Vec<f64> = Vec::new();
                for a in 0..n.dim {
                    let x = c.r[seed][a].abs();
                    if x <= c.tol || x >= c.half[a] - c.tol {
                        continue;
                    }
                    if !mags.iter().any(|&y| (y - x).abs() <= c.tol) {
                        mags.push(x);
                    }
                }
                for x in mags {
                    offsets.push((o as u32, OffsetKind::Magnitude(x)));
                }
            }
        }
    }
    Layout {
        num_thickness,
        offsets,
    }
}

impl Parameters {
    /// Default thickness only (PyMesh's `Parameters(network, default_thickness)` in 3D).
    pub fn uniform(default_thickness: f64) -> Self {
        Parameters {
            default_thickness,
            orbit_type: OrbitType::Orthotropic,
            thickness_type: ThicknessType::Vertex,
            thickness: Vec::new(),
            offsets: Vec::new(),
        }
    }

    /// Parses a modifier or DOF JSON (see the [module documentation](self)) for the
    /// pattern `n`.
    ///
    /// # Errors
    /// [`WireError::Parameters`] for malformed JSON, unknown keys' values, orbit ids out of
    /// range, mismatched list lengths, non-positive default thickness.
    pub fn from_json(text: &str, n: &Network) -> Result<Self, WireError> {
        let j: Json = serde_json::from_str(text)
            .map_err(|e| WireError::Parameters(format!("not JSON: {e}")))?;
        let obj = j
            .as_object()
            .ok_or_else(|| WireError::Parameters("expected a JSON object".into()))?;
        let orbits = compute_symmetry_orbits(n);
        let word = |k: &str| obj.get(k).and_then(Json::as_str);
        let orbit_type = match word("orbit_type").or(word("dof_type")) {
            None | Some("orthotropic") => OrbitType::Orthotropic,
            Some("isotropic") => OrbitType::Isotropic,
            Some(o) => {
                return Err(WireError::Parameters(format!(
                    "orbit type {o:?}: orthotropic or isotropic"
                )));
            }
        };
        let mut p = Parameters::uniform(0.5);
        p.orbit_type = orbit_type;
        if let Some(dofs) = obj.get("dof") {
            let tt = match word("thickness_type") {
                None | Some("vertex") => ThicknessType::Vertex,
                Some("edge") => ThicknessType::Edge,
                Some(o) => {
                    return Err(WireError::Parameters(format!(
                        "thickness_type {o:?}: vertex or edge"
                    )));
                }
            };
            p.thickness_type = tt;
            let lay = layout(n, &orbits, orbit_type, tt);
            let vals = dofs
                .as_array()
                .ok_or_else(|| WireError::Parameters("dof: expected a list".into()))?;
            if vals.len() < lay.num_dofs() {
                return Err(WireError::Parameters(format!(
                    "dof: {} values, the pattern has {} DOFs ({} thickness + {} offset)",
                    vals.len(),
                    lay.num_dofs(),
                    lay.num_thickness,
                    lay.offsets.len()
                )));
            }
            for (o, v) in vals.iter().take(lay.num_thickness).enumerate() {
                p.thickness.push((o as u32, Value::parse(v, "dof")?));
            }
            for ((orbit, kind), v) in lay.offsets.iter().zip(&vals[lay.num_thickness..]) {
                p.offsets.push(OffsetParam {
                    orbit: *orbit,
                    kind: *kind,
                    value: Value::parse(v, "dof")?,
                });
            }
        }
        if let Some(t) = obj.get("thickness") {
            let t = t
                .as_object()
                .ok_or_else(|| WireError::Parameters("thickness: expected an object".into()))?;
            p.thickness_type = match t.get("type").and_then(Json::as_str) {
                None | Some("vertex_orbit") => ThicknessType::Vertex,
                Some("edge_orbit") => ThicknessType::Edge,
                Some(o) => {
                    return Err(WireError::Parameters(format!(
                        "thickness type {o:?}: vertex_orbit or edge_orbit"
                    )));
                }
            };
            if let Some(d) = t.get("default") {
                p.default_thickness = num(d, "thickness.default")?;
            }
            let ids = ids(t.get("effective_orbits"), "thickness.effective_orbits")?;
            let vals = t
                .get("thickness")
                .and_then(Json::as_array)
                .cloned()
                .unwrap_or_default();
            if vals.len() != ids.len() {
                return Err(WireError::Parameters(format!(
                    "thickness: {} effective orbits but {} values",
                    ids.len(),
                    vals.len()
                )));
            }
            for (o, v) in ids.iter().zip(&vals) {
                p.thickness.push((*o, Value::parse(v, "thickness")?));
            }
        }
        if let Some(t) = obj.get("vertex_offset") {
            if orbit_type == OrbitType::Isotropic {
                return Err(WireError::Parameters(
                    "vertex_offset is not allowed with isotropic orbits (use a DOF file)".into(),
                ));
            }
            let t = t
                .as_object()
                .ok_or_else(|| WireError::Parameters("vertex_offset: expected an object".into()))?;
            let ids = ids(t.get("effective_orbits"), "vertex_offset.effective_orbits")?;
            let vals = t
                .get("offset_percentages")
                .and_then(Json::as_array)
                .cloned()
                .unwrap_or_default();
            if vals.len() != ids.len() {
                return Err(WireError::Parameters(format!(
                    "vertex_offset: {} effective orbits but {} offsets",
                    ids.len(),
                    vals.len()
                )));
            }
            for (o, v) in ids.iter().zip(&vals) {
                let row = v.as_array().filter(|r| r.len() == n.dim).ok_or_else(|| {
                    WireError::Parameters(format!(
                        "vertex_offset: each offset has {} components",
                        n.dim
                    ))
                })?;
                for (a, x) in row.iter().enumerate() {
                    let val = Value::parse(x, "offset_percentages")?;
                    if val != Value::Const(0.0) {
                        p.offsets.push(OffsetParam {
                            orbit: *o,
                            kind: OffsetKind::Axis(a),
                            value: val,
                        });
                    }
                }
            }
        }
        if let Some(d) = obj.get("default_thickness") {
            p.default_thickness = num(d, "default_thickness")?;
        }
        if !(p.default_thickness.is_finite() && p.default_thickness > 0.0) {
            return Err(WireError::Parameters(format!(
                "default thickness {} must be positive",
                p.default_thickness
            )));
        }
        // Orbit ids in range.
        let nvo = count(match orbit_type {
            OrbitType::Orthotropic => &orbits.vertex,
            OrbitType::Isotropic => &orbits.vertex_cubic,
        });
        let neo = count(match orbit_type {
            OrbitType::Orthotropic => &orbits.edge,
            OrbitType::Isotropic => &orbits.edge_cubic,
        });
        let nt = match p.thickness_type {
            ThicknessType::Vertex => nvo,
            ThicknessType::Edge => neo,
        };
        for (o, _) in &p.thickness {
            if *o as usize >= nt {
                return Err(WireError::Parameters(format!(
                    "thickness orbit {o} out of range: the pattern has {nt}"
                )));
            }
        }
        for op in &p.offsets {
            if op.orbit as usize >= nvo {
                return Err(WireError::Parameters(format!(
                    "offset orbit {} out of range: the pattern has {nvo} vertex orbits",
                    op.orbit
                )));
            }
        }
        Ok(p)
    }

    /// The variables the parameters use.
    pub fn variables(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .thickness
            .iter()
            .map(|(_, x)| x)
            .chain(self.offsets.iter().map(|o| &o.value))
            .filter_map(|x| match x {
                Value::Var(s) => Some(s.clone()),
                Value::Const(_) => None,
            })
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// Evaluates the parameters on the pattern `n` (whose orbits are `orbits`) with the
    /// cell's variables: (thickness per vertex or per edge, #V × dim offsets in the
    /// pattern's coordinates).
    ///
    /// # Errors
    /// [`WireError::Parameters`] for an unbound variable or a non-positive thickness.
    pub fn evaluate(
        &self,
        n: &Network,
        orbits: &Orbits,
        vars: &BTreeMap<String, f64>,
    ) -> Result<(Vec<f64>, Vec<f64>), WireError> {
        let (v_orb, e_orb) = match self.orbit_type {
            OrbitType::Orthotropic => (&orbits.vertex, &orbits.edge),
            OrbitType::Isotropic => (&orbits.vertex_cubic, &orbits.edge_cubic),
        };
        let labels = match self.thickness_type {
            ThicknessType::Vertex => v_orb,
            ThicknessType::Edge => e_orb,
        };
        let mut per_orbit = vec![self.default_thickness; count(labels)];
        for (o, v) in &self.thickness {
            let x = v.eval(vars)?;
            if !(x.is_finite() && x > 0.0) {
                return Err(WireError::Parameters(format!(
                    "thickness {x} of orbit {o} must be positive"
                )));
            }
            per_orbit[*o as usize] = x;
        }
        let thickness = labels.iter().map(|&l| per_orbit[l as usize]).collect();
        let d = n.dim;
        let mut off = vec![0.0; n.num_vertices() * d];
        if !self.offsets.is_empty() {
            let c = cell(n);
            for op in &self.offsets {
                let x = op.value.eval(vars)?;
                if !x.is_finite() {
                    return Err(WireError::Parameters(format!(
                        "offset {x} of orbit {} is not finite",
                        op.orbit
                    )));
                }
                for (v, _) in v_orb.iter().enumerate().filter(|(_, l)| **l == op.orbit) {
                    for a in 0..d {
                        let r = c.r[v][a];
                        let hit = match op.kind {
                            OffsetKind::Axis(k) => k == a,
                            OffsetKind::Magnitude(m) => (r.abs() - m).abs() <= c.tol,
                        };
                        if hit && r.abs() > c.tol {
                            off[v * d + a] += r.signum() * c.half[a] * x;
                        }
                    }
                }
            }
        }
        Ok((thickness, off))
    }
}

fn num(j: &Json, what: &str) -> Result<f64, WireError> {
    j.as_f64()
        .ok_or_else(|| WireError::Parameters(format!("{what}: expected a number")))
}

fn ids(j: Option<&Json>, what: &str) -> Result<Vec<u32>, WireError> {
    let Some(j) = j else {
        return Ok(Vec::new());
    };
    j.as_array()
        .ok_or_else(|| WireError::Parameters(format!("{what}: expected a list")))?
        .iter()
        .map(|x| {
            x.as_u64()
                .filter(|&v| v <= u32::MAX as u64)
                .map(|v| v as u32)
                .ok_or_else(|| WireError::Parameters(format!("{what}: ids are integers ≥ 0")))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::symmetry::tests::cube;

    #[test]
    fn cube_and_square_dof_counts() {
        // PyMesh's ParameterManager tests: cube 1 (vertex) / 3 (edge), isotropic 1 / 1;
        // square 1 / 2.
        let c = cube();
        let o = compute_symmetry_orbits(&c);
        let n = |ot, tt| layout(&c, &o, ot, tt).num_dofs();
        assert_eq!(n(OrbitType::Orthotropic, ThicknessType::Vertex), 1);
        assert_eq!(n(OrbitType::Orthotropic, ThicknessType::Edge), 3);
        assert_eq!(n(OrbitType::Isotropic, ThicknessType::Vertex), 1);
        assert_eq!(n(OrbitType::Isotropic, ThicknessType::Edge), 1);
        let sq = Network::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1.],
            vec![0, 1, 1, 2, 2, 3, 3, 0],
        )
        .unwrap();
        let o = compute_symmetry_orbits(&sq);
        assert_eq!(
            layout(&sq, &o, OrbitType::Orthotropic, ThicknessType::Vertex).num_dofs(),
            1
        );
        assert_eq!(
            layout(&sq, &o, OrbitType::Orthotropic, ThicknessType::Edge).num_dofs(),
            2
        );
    }

    #[test]
    fn modifier_and_dof_files() {
        let c = cube();
        let p = Parameters::from_json(
            r#"{"thickness": {"type": "edge_orbit", "default": 0.3, "effective_orbits": [1],
                "thickness": ["{dof_0}"]}}"#,
            &c,
        )
        .unwrap();
        assert_eq!(p.variables(), vec!["dof_0".to_string()]);
        let o = compute_symmetry_orbits(&c);
        let vars = BTreeMap::from([("dof_0".to_string(), 0.9)]);
        let (t, off) = p.evaluate(&c, &o, &vars).unwrap();
        assert_eq!(t.len(), 12);
        assert_eq!(t.iter().filter(|&&x| x == 0.9).count(), 4);
        assert_eq!(t.iter().filter(|&&x| x == 0.3).count(), 8);
        assert!(off.iter().all(|&x| x == 0.0));
        assert!(p.evaluate(&c, &o, &BTreeMap::new()).is_err());
        let short = Parameters::from_json(r#"{"dof_type": "orthotropic", "dof": []}"#, &c);
        assert!(matches!(short, Err(WireError::Parameters(_))));
        let bad = Parameters::from_json(
            r#"{"thickness": {"effective_orbits": [5], "thickness": [1]}}"#,
            &c,
        );
        assert!(bad.is_err());
    }
}
