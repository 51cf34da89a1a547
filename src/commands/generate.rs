//! `pymesh generate box|icosphere|cylinder|tube|tetrahedron|dodecahedron`.

use std::time::Instant;

use anyhow::Result;
use pymesh_algo::generate::{
    BoxParams, TubeParams, generate_box_mesh, generate_cylinder, generate_dodecahedron,
    generate_icosphere, generate_regular_tetrahedron, generate_tube,
};
use pymesh_core::Mesh;
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Generate, Global, OutputArgs};
use crate::io_plan::OutputPlan;
use crate::report::{envelope, output_entry, write_report};

/// Runs one generator and writes its mesh (and report).
pub fn run(_g: &Global, args: Generate) -> Result<Status> {
    let start = Instant::now();
    let (name, params, mesh, out): (&str, Value, Result<Mesh, _>, OutputArgs) = match args {
        Generate::Box(a) => {
            let p = BoxParams {
                box_min: a.box_min.clone(),
                box_max: a.box_max.clone(),
                num_samples: a.num_samples.clone(),
                keep_symmetry: a.keep_symmetry,
                subdiv_order: a.subdiv_order,
                using_simplex: a.using_simplex,
            };
            let params = json!({
                "box_min": a.box_min, "box_max": a.box_max, "num_samples": a.num_samples,
                "keep_symmetry": a.keep_symmetry, "subdiv_order": a.subdiv_order,
                "using_simplex": a.using_simplex,
            });
            ("box", params, generate_box_mesh(&p), a.out)
        }
        Generate::Icosphere(a) => (
            "icosphere",
            json!({"radius": a.radius, "center": a.center, "refinement_order": a.refinement_order}),
            generate_icosphere(a.radius, &a.center, a.refinement_order),
            a.out,
        ),
        Generate::Cylinder(a) => (
            "cylinder",
            json!({"p0": a.p0, "p1": a.p1, "r0": a.r0, "r1": a.r1, "num_segments": a.num_segments}),
            generate_cylinder(&a.p0, &a.p1, a.r0, a.r1, a.num_segments),
            a.out,
        ),
        Generate::Tube(a) => {
            let p = TubeParams {
                p0: a.p0.clone(),
                p1: a.p1.clone(),
                r0_out: a.r0_out,
                r1_out: a.r1_out,
                r0_in: a.r0_in,
                r1_in: a.r1_in,
                num_segments: a.num_segments,
                with_quad: a.with_quad,
            };
            let params = json!({
                "p0": a.p0, "p1": a.p1, "r0_out": a.r0_out, "r1_out": a.r1_out,
                "r0_in": a.r0_in, "r1_in": a.r1_in, "num_segments": a.num_segments,
                "with_quad": a.with_quad,
            });
            ("tube", params, generate_tube(&p), a.out)
        }
        Generate::Tetrahedron(a) => (
            "tetrahedron",
            json!({"edge_length": a.edge_length, "center": a.center}),
            generate_regular_tetrahedron(a.edge_length, &a.center),
            a.out,
        ),
        Generate::Dodecahedron(a) => (
            "dodecahedron",
            json!({"radius": a.radius, "center": a.center}),
            generate_dodecahedron(a.radius, &a.center),
            a.out,
        ),
    };
    let plan = OutputPlan::new(&out, None)?;
    let mut mesh = mesh?;
    // A surface format gets the boundary surface; `cell_index` needs PLY. Documented, so silent.
    let dropped = plan.fit(&mut mesh);
    let generated = start.elapsed().as_secs_f64();
    // Checked before writing: a refused report must leave no output behind.
    if let Some(path) = &out.report {
        anyhow::ensure!(
            !(plan.is_stdout() && path.as_os_str() == "-"),
            "--report - needs the mesh to go to a file (-o PATH)"
        );
    }
    plan.write(&mesh)?;
    if let Some(path) = &out.report {
        let mut fields = Map::new();
        fields.insert("parameters".into(), params);
        fields.insert("num_vertices".into(), json!(mesh.num_vertices()));
        fields.insert("num_faces".into(), json!(mesh.num_faces()));
        fields.insert("num_voxels".into(), json!(mesh.num_voxels()));
        fields.insert("dropped".into(), json!(dropped));
        fields.insert(
            "attributes".into(),
            json!(mesh.attributes.keys().collect::<Vec<_>>()),
        );
        if out.timings {
            fields.insert(
                "timings".into(),
                json!({"generate": generated, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(
            &format!("generate {name}"),
            vec![],
            Some(output_entry(&plan)),
            fields,
        );
        write_report(path, report, out.pretty)?;
    }
    Ok(Status::Success)
}
