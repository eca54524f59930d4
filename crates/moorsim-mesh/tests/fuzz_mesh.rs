//! Mutation fuzzing of the mesh readers (GDF, STL ASCII and binary, Nemoh)
//! over a corpus of the bundled test meshes and the bundled examples' meshes
//! written in each format: no panic, no input over the time limit, every
//! refusal names the file and the line (byte offset for binary STL) or is a
//! whole-file condition. A mesh that reads is also checked
//! (`Mesh::check`) and its hydrostatics computed, to catch panics downstream.
//! `MOORSIM_FUZZ_INPUTS=N` for a longer campaign (docs/validation/robustness.md).

#[path = "../../moorsim-core/tests/common/mutate.rs"]
mod mutate;

use std::time::Duration;

use moorsim_mesh::generators::{box_barge, hemisphere, vertical_cylinder};
use moorsim_mesh::io::{write_gdf, write_nemoh, write_stl_ascii, write_stl_binary};
use moorsim_mesh::{Hydrostatics, Mesh, MeshFormat, read_mesh};
use mutate::{Tally, assert_clean, campaign, input_count, names_line};

/// The meshes of the bundled BEM examples (examples/bem-*.toml), coarsened
/// where the example is large so that one parse stays in milliseconds.
fn example_meshes() -> Vec<(&'static str, Mesh)> {
    vec![
        ("hemisphere", hemisphere(1.0, 24, 8, true).unwrap()),
        ("box-barge", box_barge(40.0, 10.0, 5.0, 16, 4, 2, true).unwrap()),
        (
            "cylinder",
            vertical_cylinder(1.0, 3.0, 32, 0, 10, true, true).unwrap(),
        ),
    ]
}

fn test_file(name: &str) -> Vec<u8> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn corpus(format: &str) -> Vec<(String, Vec<u8>)> {
    let meshes = example_meshes();
    let mut out: Vec<(String, Vec<u8>)> = match format {
        "gdf" => vec![("box_split_lines.gdf".into(), test_file("box_split_lines.gdf"))],
        "dat" => vec![("half_box_nemoh.dat".into(), test_file("half_box_nemoh.dat"))],
        _ => vec![],
    };
    for (name, m) in &meshes {
        let bytes = match format {
            "gdf" => write_gdf(m, name, 9.81).into_bytes(),
            "dat" => write_nemoh(m).into_bytes(),
            "stl-ascii" => write_stl_ascii(m, name).into_bytes(),
            _ => write_stl_binary(m),
        };
        let ext = if format.starts_with("stl") { "stl" } else { format };
        out.push((format!("{name}.{ext}"), bytes));
    }
    out
}

/// Where a mesh refusal says the problem is: a line or byte offset, or one of
/// the conditions of the whole file.
fn judge(m: &str, file: &str) -> Result<bool, ()> {
    const WHOLE_FILE: [&str; 7] = [
        "STL file has no triangles",
        "Nemoh mesh has no panels",
        "empty Nemoh mesh file",
        "the node list is not ended",
        "file ends before the",
        "shorter than the 84-byte header",
        "not a text file (invalid UTF-8 at byte",
    ];
    if names_line(m, file) || m.contains("byte offset") {
        Ok(true)
    } else if WHOLE_FILE.iter().any(|w| m.contains(w)) {
        Ok(false)
    } else {
        Err(())
    }
}

fn run(format: &str, mesh_format: MeshFormat) -> Tally {
    let parse = move |data: &[u8], file: &str| {
        let mesh = read_mesh(data, file, Some(mesh_format)).map_err(|e| e.to_string())?;
        // Downstream of a successful read: checks and hydrostatics must not panic either.
        let _ = mesh.check();
        let _ = Hydrostatics::compute(&mesh, 1025.0, 9.81, [0.0; 3], None);
        Ok(())
    };
    let name = format!("mesh {format}");
    let t = campaign(
        &name,
        &corpus(format),
        input_count(300),
        Duration::from_secs(5),
        &parse,
        &judge,
    );
    assert_clean(&name, &t);
    t
}

#[test]
fn gdf_reader_survives_mutation() {
    run("gdf", MeshFormat::Gdf);
}

#[test]
fn nemoh_reader_survives_mutation() {
    run("dat", MeshFormat::NemohDat);
}

#[test]
fn stl_ascii_reader_survives_mutation() {
    run("stl-ascii", MeshFormat::Stl);
}

#[test]
fn stl_binary_reader_survives_mutation() {
    run("stl-binary", MeshFormat::Stl);
}
