//! libFuzzer target: the gdf mesh reader must never panic, and a refusal
//! names the file; a mesh that reads is checked too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use moorsim_mesh::{MeshFormat, read_mesh};

fuzz_target!(|data: &[u8]| {
    match read_mesh(data, "fuzz.gdf", Some(MeshFormat::Gdf)) {
        Ok(mesh) => {
            let _ = mesh.check();
        }
        Err(e) => assert!(e.to_string().contains("fuzz.gdf"), "{e}"),
    }
});
