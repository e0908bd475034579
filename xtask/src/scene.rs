//! `cargo xtask scene info <builtin name | file.gltf | file.glb>`: what a
//! scene holds after validation, and every warning from its import.

use ddgi::scene::{builtin, gltf, Light, Scene};
use std::path::Path;

const USAGE: &str = "usage: cargo xtask scene info <builtin name | file.gltf | file.glb>";

pub fn run(args: &[&str]) -> Result<(), String> {
    match args {
        ["info", target] => info(target),
        _ => Err(USAGE.into()),
    }
}

/// A built-in scene by name, else a glTF file by path.
pub fn resolve(target: &str) -> Result<(Scene, Vec<String>), String> {
    if let Some(scene) = builtin::by_name(target) {
        return Ok((scene, Vec::new()));
    }
    let path = Path::new(target);
    let is_gltf = matches!(
        path.extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref(),
        Some("gltf" | "glb")
    );
    if !is_gltf && !path.exists() {
        return Err(format!(
            "`{target}` is neither a built-in scene ({}) nor a .gltf/.glb file",
            builtin::NAMES.join(", ")
        ));
    }
    let imported = gltf::load(path).map_err(|e| format!("{target}: {e}"))?;
    Ok((imported.scene, imported.warnings))
}

fn info(target: &str) -> Result<(), String> {
    let (scene, warnings) = resolve(target)?;
    // Warnings first: they explain a validation error as often as not.
    for w in &warnings {
        println!("warning: {w}");
    }
    let (scene, report) = scene
        .validate()
        .map_err(|e| format!("{target}: invalid scene: {e}"))?;
    let emissive = scene
        .materials
        .iter()
        .filter(|m| m.emission.iter().any(|&e| e > 0.0))
        .count();
    let count = |f: fn(&Light) -> bool| scene.lights.iter().filter(|l| f(l)).count();
    println!("scene {target}");
    println!("  triangles   {} (over instances)", scene.triangle_count());
    println!("  meshes      {}", scene.meshes.len());
    println!(
        "  materials   {} ({emissive} emissive)",
        scene.materials.len()
    );
    println!("  instances   {}", scene.instances.len());
    println!(
        "  lights      {} sun, {} point, {} spot",
        count(|l| matches!(l, Light::Sun { .. })),
        count(|l| matches!(l, Light::Point { .. })),
        count(|l| matches!(l, Light::Spot { .. })),
    );
    println!("  sky         {:?}", scene.sky);
    match scene.bounds() {
        Some((lo, hi)) => {
            let size: [f32; 3] = std::array::from_fn(|k| hi[k] - lo[k]);
            println!("  bounds      {lo:?} .. {hi:?} m (size {size:?})");
        }
        None => println!("  bounds      none (no geometry)"),
    }
    println!(
        "  degenerate  {} triangle(s) dropped",
        report.degenerate_triangles_dropped
    );
    println!("  warnings    {}", warnings.len());
    Ok(())
}
