//! The arrangement commands: self-intersections, resolve-self-intersection, boolean,
//! csg, self-union.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use pymesh_algo::carry;
use pymesh_boolean::{
    BooleanInfo, BooleanOp, CsgTree, SelfIntersections, csg, detect_self_intersection,
};
use pymesh_core::{Domain, Matrix, Mesh};
use pymesh_io::Data;
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, OutputArgs};
use crate::cli_boolean::*;
use crate::commands::cleanup::{Outcome, counts, fit_and_write, plan_for, read_mesh, run_op};
use crate::io_plan::{LoadedData, OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, to_text, write_report};

/// The meshstat self-intersection keys of a mesh (`info --self-intersection`); `null`s
/// for a mesh that is not a 3D triangle mesh.
pub(crate) fn self_intersection_keys(mesh: &Mesh) -> Map<String, Value> {
    keys_of(detect_self_intersection(mesh).ok().as_ref())
}

fn keys_of(d: Option<&SelfIntersections>) -> Map<String, Value> {
    let mut m = Map::new();
    let (a, b, c) = match d {
        Some(d) => (
            json!(!d.pairs.is_empty()),
            json!(d.pairs.len()),
            json!(d.num_coplanar_faces()),
        ),
        None => (Value::Null, Value::Null, Value::Null),
    };
    m.insert("self_intersect".into(), a);
    m.insert("num_self_intersections".into(), b);
    m.insert("num_coplanar_intersecting_faces".into(), c);
    m
}

/// `pymesh self-intersections MESH`.
pub fn self_intersections(_g: &Global, a: SelfIntersectionsArgs) -> Result<Status> {
    let start = Instant::now();
    let (mesh, loaded) = read_mesh(&a.input, &a.format)?;
    let plan = match &a.output {
        Some(p) => {
            let plan = OutputPlan::new(&matrix_output(p), None)?;
            anyhow::ensure!(
                plan.format == pymesh_io::Format::Dmat,
                "--output writes the pairs as a matrix: give a .dmat path"
            );
            Some(plan)
        }
        None => None,
    };
    let d = detect_self_intersection(&mesh).map_err(|e| anyhow!("self-intersections: {e}"))?;
    if let Some(plan) = &plan {
        let data = Data::Matrix(Matrix {
            rows: d.pairs.len(),
            cols: 2,
            data: d.pairs.iter().flat_map(|p| p.map(f64::from)).collect(),
        });
        plan.write_data(&data)?;
    }
    let mut fields = keys_of(Some(&d));
    fields.insert("pairs".into(), json!(d.pairs));
    fields.insert("num_degenerate_faces".into(), json!(d.degenerate.len()));
    fields.insert("degenerate_faces".into(), json!(d.degenerate));
    if a.timings {
        fields.insert(
            "timings".into(),
            json!({"total": start.elapsed().as_secs_f64()}),
        );
    }
    let report = envelope(
        "self-intersections",
        vec![read_entry(&loaded.info, &loaded.path)],
        plan.as_ref().map(output_entry),
        fields,
    );
    let text = to_text(&Value::Object(report), a.pretty);
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(Status::Success)
}

fn matrix_output(path: &Path) -> OutputArgs {
    OutputArgs {
        output: path.to_path_buf(),
        format: None,
        ascii: false,
        float: false,
        quantization: None,
        msh_version: "2.2".into(),
        report: None,
        pretty: false,
        timings: false,
    }
}

fn boolean_fields(i: &BooleanInfo) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert(
        "num_intersecting_pairs".into(),
        json!(i.num_intersecting_pairs),
    );
    m.insert("num_new_vertices".into(), json!(i.num_new_vertices));
    m.insert(
        "num_degenerate_faces_removed".into(),
        json!(i.num_degenerate_faces_removed),
    );
    rounding_fields(&i.rounding, &mut m);
    m
}

/// What rounding to doubles repaired (sub-ulp slivers collapsed) and left.
fn rounding_fields(r: &pymesh_boolean::resolve::RoundingInfo, m: &mut Map<String, Value>) {
    m.insert("num_rounding_collapses".into(), json!(r.num_collapsed));
    m.insert("num_rounding_intersections_left".into(), json!(r.num_left));
}

fn attribute_map(mesh: &Mesh, name: &str) -> Vec<u32> {
    mesh.attribute(name)
        .map(|a| a.values.iter().map(|&x| x as u32).collect())
        .unwrap_or_default()
}

/// `pymesh resolve-self-intersection MESH -o OUT`.
pub fn resolve(g: &Global, a: ResolveArgs) -> Result<Status> {
    run_op(g, "resolve-self-intersection", &a.io, |m| {
        let (mut out, i) = pymesh_boolean::resolve_self_intersection(m)?;
        let sources = attribute_map(&out, "face_sources");
        // The input's face attributes follow their faces; the output's own
        // face_sources (which an input attribute of that name would overwrite) stays.
        let own = out.attributes.remove("face_sources");
        carry::carry(m, &mut out, Domain::Face, &sources);
        if let Some(a) = own {
            out.attributes.insert("face_sources".into(), a);
        }
        let mut info = Map::new();
        info.insert(
            "num_intersecting_pairs".into(),
            json!(i.num_intersecting_pairs),
        );
        info.insert("num_new_vertices".into(), json!(i.num_new_vertices));
        info.insert(
            "num_degenerate_faces_removed".into(),
            json!(i.num_degenerate_faces_removed),
        );
        rounding_fields(&i.rounding, &mut info);
        Ok(Outcome {
            mesh: out,
            info,
            maps: vec![("face_sources", sources)],
        })
    })
}

/// `pymesh self-union MESH -o OUT`.
pub fn self_union(g: &Global, a: SelfUnionArgs) -> Result<Status> {
    run_op(g, "self-union", &a.io, |m| {
        let (mut out, i) = csg(&[m], &CsgTree::Union(vec![CsgTree::Operand(0)]))?;
        out.attributes.remove("source");
        let sources = attribute_map(&out, "source_face");
        Ok(Outcome {
            mesh: out,
            info: boolean_fields(&i),
            maps: vec![("source_face", sources)],
        })
    })
}

/// The mesh of a loaded file, or why it is not one.
fn into_mesh(mut loaded: LoadedData) -> Result<(Mesh, LoadedData)> {
    match std::mem::replace(&mut loaded.data, Data::Mesh(Mesh::empty(3))) {
        Data::Mesh(m) => Ok((m, loaded)),
        _ => bail!(
            "{}: a {} file holds a {}, not a mesh",
            loaded.path,
            loaded.format,
            kind_name(loaded.format.kind())
        ),
    }
}

/// `pymesh boolean A B --op OP -o OUT`.
pub fn boolean(g: &Global, a: BooleanArgs) -> Result<Status> {
    anyhow::ensure!(
        !(a.a.as_os_str() == "-" && a.b.as_os_str() == "-"),
        "stdin (-) can be read once"
    );
    let op = match a.op {
        OpArg::Union => BooleanOp::Union,
        OpArg::Intersection => BooleanOp::Intersection,
        OpArg::Difference => BooleanOp::Difference,
        OpArg::SymmetricDifference => BooleanOp::SymmetricDifference,
    };
    let start = Instant::now();
    let da = read_data(&a.a, a.format.input_format.as_deref())?;
    let db = read_data(&a.b, a.format.input_format.as_deref())?;
    if crate::commands::planar::wants_2d(a.engine, &da.data, &db.data) {
        return crate::commands::planar::boolean_2d(g, &a, op, da, db, start);
    }
    let (ma, la) = into_mesh(da)?;
    let (mb, lb) = into_mesh(db)?;
    let plan = plan_for(&a.out, la.format)?;
    let read_time = start.elapsed().as_secs_f64();
    let (mut mesh, i) =
        csg(&[&ma, &mb], &CsgTree::binary(op)).map_err(|e| anyhow!("boolean: {e}"))?;
    drop((ma, mb));
    let inputs = vec![
        read_entry(&la.info, &la.path),
        read_entry(&lb.info, &lb.path),
    ];
    finish(
        g,
        "boolean",
        inputs,
        plan,
        &mut mesh,
        boolean_fields(&i),
        &a.out,
        a.maps,
        start,
        read_time,
    )
}

#[allow(clippy::too_many_arguments)]
fn finish(
    g: &Global,
    command: &str,
    inputs: Vec<Value>,
    plan: OutputPlan,
    mesh: &mut Mesh,
    mut fields: Map<String, Value>,
    out: &OutputArgs,
    maps: bool,
    start: Instant,
    read_time: f64,
) -> Result<Status> {
    let compute_time = start.elapsed().as_secs_f64() - read_time;
    let source = attribute_map(mesh, "source");
    let source_face = attribute_map(mesh, "source_face");
    let dropped = fit_and_write(g, &plan, mesh)?;
    if let Some(path) = &out.report {
        counts(mesh, &mut fields);
        fields.insert("dropped".into(), json!(dropped));
        if maps {
            fields.insert("source".into(), json!(source));
            fields.insert("source_face".into(), json!(source_face));
        }
        if out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "compute": compute_time,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(command, inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, out.pretty)?;
    }
    Ok(Status::Success)
}

/// `pymesh csg TREE.json -o OUT`.
pub fn csg_tree(g: &Global, a: CsgArgs) -> Result<Status> {
    let start = Instant::now();
    let (text, base) = if a.tree.as_os_str() == "-" {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut s)
            .context("cannot read stdin")?;
        (s, PathBuf::from("."))
    } else {
        let s = std::fs::read_to_string(&a.tree)
            .with_context(|| format!("cannot read {}", a.tree.display()))?;
        let base = a.tree.parent().map(Path::to_path_buf).unwrap_or_default();
        (s, base)
    };
    let name = a.tree.display().to_string();
    let json: Value =
        serde_json::from_str(&text).map_err(|e| anyhow!("{name}:{}: not JSON: {e}", e.line()))?;
    let mut leaves: Vec<PathBuf> = Vec::new();
    let tree = parse_tree(&json, &base, &mut leaves).map_err(|e| anyhow!("{name}: {e}"))?;
    anyhow::ensure!(!leaves.is_empty(), "{name}: the tree has no mesh");
    let mut meshes = Vec::new();
    let mut inputs = Vec::new();
    let mut first = None;
    for p in &leaves {
        let (m, l) = read_mesh(p, &a.format)?;
        first.get_or_insert(l.format);
        inputs.push(read_entry(&l.info, &l.path));
        meshes.push(m);
    }
    let plan = plan_for(&a.out, first.expect("a leaf"))?;
    let read_time = start.elapsed().as_secs_f64();
    let refs: Vec<&Mesh> = meshes.iter().collect();
    let (mut mesh, i) = csg(&refs, &tree).map_err(|e| anyhow!("csg: {e}"))?;
    drop(meshes);
    let mut fields = boolean_fields(&i);
    fields.insert("num_leaves".into(), json!(leaves.len()));
    finish(
        g, "csg", inputs, plan, &mut mesh, fields, &a.out, a.maps, start, read_time,
    )
}

/// Parses PyMesh's CSG grammar; leaves are numbered in order of appearance.
fn parse_tree(v: &Value, base: &Path, leaves: &mut Vec<PathBuf>) -> Result<CsgTree> {
    let Value::Object(m) = v else {
        bail!("a node must be an object like {{\"mesh\": PATH}} or {{\"union\": [...]}}, not {v}");
    };
    anyhow::ensure!(m.len() == 1, "a node has exactly one key, not {}", m.len());
    let (k, val) = m.iter().next().expect("one key");
    if k == "mesh" {
        let Value::String(p) = val else {
            bail!("\"mesh\" takes a file path (string)");
        };
        let path = Path::new(p);
        let path = if path.is_absolute() {
            path.to_path_buf()
        } else {
            base.join(path)
        };
        leaves.push(path);
        return Ok(CsgTree::Operand(leaves.len() - 1));
    }
    let Value::Array(children) = val else {
        bail!("\"{k}\" takes a list of nodes");
    };
    let mut c = Vec::with_capacity(children.len());
    for child in children {
        c.push(parse_tree(child, base, leaves)?);
    }
    match k.as_str() {
        "union" | "intersection" => {
            anyhow::ensure!(!c.is_empty(), "\"{k}\" needs at least one node");
            Ok(if k == "union" {
                CsgTree::Union(c)
            } else {
                CsgTree::Intersection(c)
            })
        }
        "difference" | "symmetric_difference" => {
            anyhow::ensure!(
                c.len() == 2,
                "\"{k}\" takes exactly two nodes, not {}",
                c.len()
            );
            let b = Box::new(c.pop().expect("two"));
            let a = Box::new(c.pop().expect("two"));
            Ok(if k == "difference" {
                CsgTree::Difference(a, b)
            } else {
                CsgTree::SymmetricDifference(a, b)
            })
        }
        other => bail!(
            "unknown operation \"{other}\" (union, intersection, difference, symmetric_difference, mesh)"
        ),
    }
}
