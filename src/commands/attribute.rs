//! `pymesh attribute MESH -o OUT --add ... --convert ... --formula ...` and
//! `pymesh attribute --list`.
//!
//! Operations run in a fixed order: import, add/all, formula, convert, rename,
//! remove (see the command's `--help`).

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use pymesh_algo::AlgoError;
use pymesh_algo::attributes::{
    attribute_names, compute_all, compute_attributes, convert_attribute_counted, formula_attribute,
    remove_attribute, rename_attribute,
};
use pymesh_core::{Attribute, Domain, Mesh};
use pymesh_io::{Data, Format};
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{AttributeArgs, Global};
use crate::io_plan::{OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, to_text, write_report};

/// What the command did to an attribute of the output, for the report.
struct Touched {
    /// `import`, `add`, `formula`, `convert` or `rename` (of one of these or of an input one).
    operation: &'static str,
    /// Undefined rows as the computation counted them (`None`: count non-finite rows).
    undefined: Option<usize>,
}

/// Runs the command.
pub fn run(g: &Global, a: AttributeArgs) -> Result<Status> {
    if a.list {
        return list(a.json);
    }
    let start = Instant::now();
    let input = a.input.as_deref().context("give a MESH (or --list)")?;
    let out = a.out.as_ref().ok_or_else(|| {
        anyhow!("the following required argument was not provided: --output <PATH>")
    })?;
    if (a.name.is_some() || a.domain.is_some()) && a.import.is_none() && a.formula.is_none() {
        bail!("--name and --domain name the attribute of --import or --formula; give one of them");
    }
    let nothing = a.add.is_empty()
        && !a.all
        && a.convert.is_none()
        && a.rename.is_empty()
        && a.remove.is_empty()
        && a.import.is_none()
        && a.formula.is_none();
    if nothing {
        bail!(
            "nothing to do: give --add, --all, --convert, --import, --formula, --rename or \
             --remove (--list shows the predefined attributes)"
        );
    }

    let loaded = read_data(input, a.format.input_format.as_deref())?;
    let mut mesh = match loaded.data {
        Data::Mesh(m) => m,
        _ => bail!(
            "{}: a {} file holds a {}, not a mesh",
            loaded.path,
            loaded.format,
            kind_name(loaded.format.kind())
        ),
    };
    let plan = OutputPlan::new(out, Some(loaded.format))?;
    anyhow::ensure!(
        plan.format.kind() == pymesh_io::Kind::Mesh,
        "cannot write a mesh as {}",
        plan.format
    );
    anyhow::ensure!(
        !(plan.is_stdout() && out.report.as_deref().is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the mesh to go to a file (-o PATH)"
    );
    let read_time = start.elapsed().as_secs_f64();
    let mut touched: BTreeMap<String, Touched> = BTreeMap::new();

    // 1. import
    if let (Some(file), Some(name), Some(domain)) = (&a.import, &a.name, a.domain) {
        let domain = Domain::from(domain);
        let (rows, cols, values) = read_table(file)?;
        let n = mesh.count(domain);
        anyhow::ensure!(
            rows == n,
            "--import {}: {rows} rows, but the mesh has {n} {}",
            file.display(),
            match (domain, n) {
                (_, 1) => domain.name(),
                (Domain::Vertex, _) => "vertices",
                (Domain::Face, _) => "faces",
                (Domain::Voxel, _) => "voxels",
            }
        );
        anyhow::ensure!(
            cols > 0,
            "--import {}: the matrix has no columns",
            file.display()
        );
        mesh.attributes
            .insert(name.clone(), Attribute::new(domain, cols, values));
        touched.insert(
            name.clone(),
            Touched {
                operation: "import",
                undefined: None,
            },
        );
    }

    // 2. add / all
    let mut skipped = Vec::new();
    if a.all {
        let mut not_defined = Vec::new();
        for (name, r) in compute_all(&mesh) {
            match r {
                Ok(c) => {
                    mesh.attributes.insert(name.to_string(), c.attribute);
                    touched.insert(
                        name.to_string(),
                        Touched {
                            operation: "add",
                            undefined: Some(c.undefined),
                        },
                    );
                }
                Err(AlgoError::Undefined { why, .. }) => {
                    not_defined.push(name);
                    skipped.push(json!({"name": name, "why": why}));
                }
                Err(e) => bail!("--all: {e}"),
            }
        }
        if !not_defined.is_empty() && !g.quiet {
            eprintln!(
                "pymesh: note: --all skipped {} attributes not defined on this mesh: {}",
                not_defined.len(),
                not_defined.join(", ")
            );
        }
    }
    // All --add names in one shared computation (curvatures share angles, cotangents
    // and Voronoi areas).
    let wanted: Vec<&str> = a
        .add
        .iter()
        .filter(|n| !(a.all && touched.get(*n).is_some_and(|t| t.operation == "add")))
        .map(String::as_str)
        .collect();
    if !wanted.is_empty() {
        for (name, c) in compute_attributes(&mesh, &wanted).map_err(|e| anyhow!("--add: {e}"))? {
            mesh.attributes.insert(name.clone(), c.attribute);
            touched.insert(
                name,
                Touched {
                    operation: "add",
                    undefined: Some(c.undefined),
                },
            );
        }
    }

    // 3. formula
    if let (Some(expr), Some(name), Some(domain)) = (&a.formula, &a.name, a.domain) {
        let attr = formula_attribute(&mesh, domain.into(), expr).map_err(|e| match e {
            AlgoError::Formula { column, why } => {
                anyhow!("--formula '{expr}': column {column}: {why}")
            }
            other => anyhow!("--formula '{expr}': {other}"),
        })?;
        mesh.attributes.insert(name.clone(), attr);
        touched.insert(
            name.clone(),
            Touched {
                operation: "formula",
                undefined: None,
            },
        );
    }

    // 4. convert
    if let (Some(name), Some(to)) = (&a.convert, a.to) {
        let to = Domain::from(to);
        let from = mesh
            .attribute(name)
            .map(|x| x.domain)
            .or_else(|| {
                attribute_names()
                    .iter()
                    .find(|i| i.name == name)
                    .map(|i| i.domain)
            })
            .ok_or_else(|| {
                anyhow!(
                    "--convert: the mesh has no attribute '{name}' and no predefined attribute \
                     has that name{}",
                    suggestion(name, stored_and_predefined(&mesh), &stored(&mesh))
                )
            })?;
        anyhow::ensure!(
            from != to,
            "--convert: '{name}' is already a {} attribute",
            to.name()
        );
        let target = a
            .as_name
            .clone()
            .unwrap_or_else(|| converted_name(name, to));
        let c =
            convert_attribute_counted(&mesh, name, to).map_err(|e| anyhow!("--convert: {e}"))?;
        mesh.attributes.insert(target.clone(), c.attribute);
        touched.insert(
            target,
            Touched {
                operation: "convert",
                undefined: Some(c.undefined),
            },
        );
    }

    // 5. rename
    let mut renamed = Vec::new();
    for (old, new) in &a.rename {
        if mesh.attribute(old).is_none() {
            bail!(
                "--rename {old}={new}: the mesh has no attribute '{old}'{}",
                suggestion(old, stored(&mesh), &stored(&mesh))
            );
        }
        if old != new && mesh.attribute(new).is_some() {
            bail!("--rename {old}={new}: the mesh already has an attribute '{new}'");
        }
        rename_attribute(&mut mesh, old, new).map_err(|e| anyhow!("--rename {old}={new}: {e}"))?;
        let t = touched.remove(old);
        touched.insert(
            new.clone(),
            Touched {
                operation: t.as_ref().map_or("rename", |t| t.operation),
                undefined: t.and_then(|t| t.undefined),
            },
        );
        renamed.push(json!([old, new]));
    }

    // 6. remove
    let mut removed = Vec::new();
    for name in &a.remove {
        if mesh.attribute(name).is_none() {
            bail!(
                "--remove: the mesh has no attribute '{name}'{}",
                suggestion(name, stored(&mesh), &stored(&mesh))
            );
        }
        remove_attribute(&mut mesh, name).map_err(|e| anyhow!("--remove: {e}"))?;
        touched.remove(name);
        removed.push(name.clone());
    }

    let dropped = plan.fit(&mut mesh);
    if !dropped.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: {} cannot hold {}; dropped",
            plan.format.name().to_uppercase(),
            dropped.join(", ")
        );
    }
    if plan.format == Format::Ply && !g.quiet {
        // PLY names properties by element: `w` of the vertices reads back as `vertex_w`.
        for (name, attr) in &mesh.attributes {
            let prefix = format!("{}_", attr.domain.name());
            if touched.contains_key(name) && !name.starts_with(&prefix) {
                eprintln!(
                    "pymesh: note: PLY stores attribute '{name}' as {} property '{name}'; \
                     it reads back as '{prefix}{name}'",
                    attr.domain.name()
                );
            }
        }
    }
    let compute_time = start.elapsed().as_secs_f64() - read_time;
    plan.write(&mesh)?;
    let write_time = start.elapsed().as_secs_f64() - read_time - compute_time;

    if let Some(path) = &out.report {
        let mut fields = Map::new();
        let mut attrs = Map::new();
        for (name, attr) in &mesh.attributes {
            attrs.insert(name.clone(), describe(attr, touched.get(name)));
        }
        fields.insert("attributes".into(), Value::Object(attrs));
        fields.insert("skipped".into(), json!(skipped));
        fields.insert("renamed".into(), json!(renamed));
        fields.insert("removed".into(), json!(removed));
        fields.insert("dropped".into(), json!(dropped));
        fields.insert("dim".into(), json!(mesh.dim));
        fields.insert("num_vertices".into(), json!(mesh.num_vertices()));
        fields.insert("num_faces".into(), json!(mesh.num_faces()));
        fields.insert("num_voxels".into(), json!(mesh.num_voxels()));
        if out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "compute": compute_time, "write": write_time,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope("attribute", inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, out.pretty)?;
    }
    Ok(Status::Success)
}

/// `--list`: name, domain and meaning of every predefined attribute.
fn list(as_json: bool) -> Result<Status> {
    let mut out = std::io::stdout().lock();
    if as_json {
        let items: Vec<Value> = attribute_names()
            .iter()
            .map(|a| json!({"name": a.name, "domain": a.domain.name(), "meaning": a.meaning}))
            .collect();
        out.write_all(to_text(&Value::Array(items), false).as_bytes())?;
    } else {
        let width = attribute_names()
            .iter()
            .map(|a| a.name.len())
            .max()
            .unwrap_or(0);
        for a in attribute_names() {
            writeln!(
                out,
                "{:<width$}  {:<6}  {}",
                a.name,
                a.domain.name(),
                a.meaning
            )?;
        }
    }
    out.flush()?;
    Ok(Status::Success)
}

/// The default name of `name` converted to `to`: its domain prefix replaced
/// (`vertex_x` → `face_x`), else `<to>_<name>`.
fn converted_name(name: &str, to: Domain) -> String {
    for d in [Domain::Vertex, Domain::Face, Domain::Voxel] {
        if let Some(rest) = name
            .strip_prefix(d.name())
            .and_then(|r| r.strip_prefix('_'))
            && !rest.is_empty()
        {
            return format!("{}_{rest}", to.name());
        }
    }
    format!("{}_{name}", to.name())
}

/// Domain, width, undefined count and min/max/mean of the finite values.
fn describe(attr: &Attribute, touched: Option<&Touched>) -> Value {
    let w = attr.width.max(1);
    let non_finite_rows = attr
        .values
        .chunks(w)
        .filter(|r| r.iter().any(|x| !x.is_finite()))
        .count();
    let undefined = touched.and_then(|t| t.undefined).unwrap_or(non_finite_rows);
    let finite: Vec<f64> = attr
        .values
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .collect();
    let (min, max, mean) = if finite.is_empty() {
        (Value::Null, Value::Null, Value::Null)
    } else {
        let min = finite.iter().copied().fold(f64::INFINITY, f64::min);
        let max = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = pymesh_core::geometry::accurate_sum(&finite) / finite.len() as f64;
        (json!(min), json!(max), json!(mean))
    };
    json!({
        "domain": attr.domain.name(),
        "width": attr.width,
        "rows": attr.rows(),
        "undefined": undefined,
        "min": min,
        "max": max,
        "mean": mean,
        "operation": touched.map_or("input", |t| t.operation),
    })
}

fn stored(mesh: &Mesh) -> Vec<String> {
    mesh.attributes.keys().cloned().collect()
}

fn stored_and_predefined(mesh: &Mesh) -> Vec<String> {
    let mut v = stored(mesh);
    v.extend(attribute_names().iter().map(|a| a.name.to_string()));
    v
}

/// `; did you mean 'x'?` for a close candidate, else what the mesh holds.
fn suggestion(name: &str, candidates: Vec<String>, stored: &[String]) -> String {
    let close = candidates
        .iter()
        .map(|c| (levenshtein(name, c), c))
        .min()
        .filter(|(d, _)| *d <= name.chars().count().max(3) / 2 + 1);
    match close {
        Some((_, c)) => format!("; did you mean '{c}'?"),
        None if stored.is_empty() => " (it has no attributes)".to_string(),
        None => format!(" (it has {})", stored.join(", ")),
    }
}

/// Edit distance over chars.
fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let up = row[j + 1];
            row[j + 1] = (diag + usize::from(ca != cb)).min(up + 1).min(row[j] + 1);
            diag = up;
        }
    }
    row[b.len()]
}

/// Reads a matrix for `--import`: a .dmat through the dmat reader, or a text table
/// (.csv, .tsv, .txt): one row per line, values separated by commas or whitespace,
/// blank lines and `#` comments skipped. Returns (rows, cols, row-major values).
fn read_table(path: &Path) -> Result<(usize, usize, Vec<f64>)> {
    let shown = path.display();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if Format::from_path(path) == Some(Format::Dmat) {
        let loaded = read_data(path, Some("dmat"))?;
        return match loaded.data {
            Data::Matrix(m) => Ok((m.rows, m.cols, m.data)),
            _ => bail!("--import {shown}: not a matrix"),
        };
    }
    if !matches!(ext.as_deref(), Some("csv" | "tsv" | "txt")) {
        bail!("--import {shown}: expected a .dmat, .csv, .tsv or .txt file");
    }
    let text = std::fs::read_to_string(path).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?;
    parse_table(&text).map_err(|(line, why)| anyhow!("{shown}:{line}: {why}"))
}

/// Parses a text table (see [`read_table`]); errors are (1-based line, why).
fn parse_table(text: &str) -> std::result::Result<(usize, usize, Vec<f64>), (usize, String)> {
    let mut values = Vec::new();
    let mut cols = None;
    let mut rows = 0;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let tokens: Vec<&str> = if line.contains(',') {
            line.split(',').map(str::trim).collect()
        } else {
            line.split_whitespace().collect()
        };
        for (k, t) in tokens.iter().enumerate() {
            if t.is_empty() {
                return Err((i + 1, format!("value {} is empty", k + 1)));
            }
            let x: f64 = t.parse().map_err(|_| {
                let hint = if rows == 0 {
                    " (a header line? comment it out with #)"
                } else {
                    ""
                };
                (i + 1, format!("'{t}' is not a number{hint}"))
            })?;
            values.push(x);
        }
        match cols {
            None => cols = Some(tokens.len()),
            Some(c) if c != tokens.len() => {
                return Err((
                    i + 1,
                    format!("{} values, but the first row has {c}", tokens.len()),
                ));
            }
            _ => {}
        }
        rows += 1;
    }
    if rows == 0 {
        return Err((1, "no rows of numbers".to_string()));
    }
    Ok((rows, cols.unwrap_or(0), values))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables() {
        assert_eq!(
            parse_table("# w\n1, 2\n\n3,4\n").unwrap(),
            (2, 2, vec![1., 2., 3., 4.])
        );
        assert_eq!(parse_table("1 2 3\n4\t5 6").unwrap().0, 2);
        assert_eq!(parse_table("x,y\n1,2").unwrap_err().0, 1);
        assert_eq!(
            parse_table("1,2\n3").unwrap_err(),
            (2, "1 values, but the first row has 2".to_string())
        );
        assert_eq!(parse_table("1,,2").unwrap_err().0, 1);
    }

    #[test]
    fn names() {
        assert_eq!(converted_name("vertex_x", Domain::Face), "face_x");
        assert_eq!(converted_name("face_area", Domain::Vertex), "vertex_area");
        assert_eq!(converted_name("weight", Domain::Voxel), "voxel_weight");
        assert_eq!(
            converted_name("edge_length", Domain::Vertex),
            "vertex_edge_length"
        );
        assert_eq!(converted_name("vertex_", Domain::Face), "face_vertex_");
    }
}
