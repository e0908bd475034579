//! `cargo xtask scene info <builtin name | file.gltf | file.glb>`: what a
//! scene holds after validation, and every warning from its import.
//!
//! `cargo xtask scene export <target> <out.json> [--sky r,g,b]`: the
//! validated scene as JSON for another renderer: per material its albedo,
//! emission and world-space triangles (9 floats each, front face
//! counter-clockwise), plus the lights and the sky. xtask/mitsuba/ reads it.

use clap::{Args, Subcommand};
use ddgi::bvh::SceneBvh;
use ddgi::scene::{builtin, gltf, transform_point, Light, Scene, Sky};
use serde_json::json;
use std::path::Path;

#[derive(Args, Debug)]
pub struct SceneArgs {
    #[command(subcommand)]
    command: SceneCommand,
}

#[derive(Subcommand, Debug)]
enum SceneCommand {
    /// What a scene holds after validation, and every warning from its import
    Info {
        /// A built-in scene's name (two_rooms:T included) or a .gltf/.glb file
        target: String,
    },
    /// The validated scene as JSON for another renderer (xtask/mitsuba/ reads it)
    Export {
        /// A built-in scene's name (two_rooms:T included) or a .gltf/.glb file
        target: String,
        /// Where the JSON goes
        out: String,
        /// A uniform sky radiance, each >= 0 [default: the scene's own]
        #[arg(long, value_name = "r,g,b", allow_hyphen_values = true, value_parser = sky)]
        sky: Option<[f32; 3]>,
    },
}

fn sky(v: &str) -> Result<[f32; 3], String> {
    crate::args::numbers3("--sky", v, crate::args::NON_NEGATIVE)
}

pub fn run(args: SceneArgs) -> anyhow::Result<()> {
    match args.command {
        SceneCommand::Info { target } => info(&target),
        SceneCommand::Export { target, out, sky } => export(&target, &out, sky),
    }
}

/// Wall thicknesses (metres) `two_rooms:T` takes: builtin::two_rooms
/// clamps thinner walls to 1 mm, and the sun (45 degrees down) crosses
/// the 1.4 m tall window only through a wall thinner than 1.4 m: past
/// that the lit room gets no direct sun and the leak ratio means nothing.
const WALL_RANGE: crate::args::Real = crate::args::Real {
    ok: |t| (1e-3..1.4).contains(&t),
    rule: "a wall thickness in [0.001, 1.4) m (thinner is clamped; through 1.4 m or more \
           the sun no longer enters the lit room's window)",
};

/// The wall thickness a `two_rooms` or `two_rooms:T` name asks for; None
/// for any other name.
pub fn two_rooms_wall(target: &str) -> Option<Result<f32, String>> {
    match target.split_once(':') {
        None if target == "two_rooms" => Some(Ok(builtin::TWO_ROOMS_WALL)),
        Some(("two_rooms", t)) => Some(crate::args::number("two_rooms:T", t, WALL_RANGE)),
        _ => None,
    }
}

/// A scene a command runs on, resolved once: the validated scene, its BVH
/// (what the CPU's shadow rays need), and what its name says (built-in or
/// file, two_rooms' wall).
pub struct Resolved {
    pub scene: Scene,
    pub bvh: SceneBvh,
    /// Its wall thickness, for `two_rooms` and `two_rooms:T`.
    pub two_rooms_wall: Option<f32>,
}

impl Resolved {
    /// Resolve `target` (see [`resolve`]), print its import warnings, set
    /// the sky (`sky` if given; else a built-in keeps its own and a file's
    /// is black), validate it, and build its BVH and shading buffers.
    pub fn new(target: &str, sky: Option<[f32; 3]>) -> anyhow::Result<Self> {
        let (mut scene, warnings, origin) = load(target)?;
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        let wall = match origin {
            Origin::Builtin { wall } => wall,
            Origin::File => None,
        };
        if let Some(l) = sky {
            scene.sky = Sky::Uniform(l);
        } else if matches!(origin, Origin::File) {
            scene.sky = Sky::BLACK;
        }
        let (scene, _) = scene
            .validate()
            .map_err(|e| anyhow::anyhow!("{target}: {e}"))?;
        Ok(Self::of(scene, wall))
    }

    /// A validated scene with its BVH built.
    pub fn of(scene: Scene, two_rooms_wall: Option<f32>) -> Self {
        Self {
            bvh: SceneBvh::build(&scene),
            scene,
            two_rooms_wall,
        }
    }
}

/// A built-in scene by name, else a glTF file by path.
pub fn resolve(target: &str) -> anyhow::Result<(Scene, Vec<String>)> {
    load(target).map(|(scene, warnings, _)| (scene, warnings))
}

/// Where a scene came from.
enum Origin {
    /// A built-in; `wall` for two_rooms and two_rooms:T.
    Builtin {
        wall: Option<f32>,
    },
    File,
}

/// [`resolve`], also saying where the scene came from: the name is read
/// here, once.
fn load(target: &str) -> anyhow::Result<(Scene, Vec<String>, Origin)> {
    if let Some(wall) = two_rooms_wall(target) {
        let wall = wall.map_err(anyhow::Error::msg)?;
        let origin = Origin::Builtin { wall: Some(wall) };
        return Ok((builtin::two_rooms(wall), Vec::new(), origin));
    }
    if let Some(scene) = builtin::by_name(target) {
        return Ok((scene, Vec::new(), Origin::Builtin { wall: None }));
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
        return Err(anyhow::anyhow!(
            "`{target}` is neither a built-in scene ({}) nor a .gltf/.glb file",
            builtin::NAMES.join(", ")
        ));
    }
    let imported = gltf::load(path).map_err(|e| anyhow::anyhow!("{target}: {e}"))?;
    Ok((imported.scene, imported.warnings, Origin::File))
}

fn info(target: &str) -> anyhow::Result<()> {
    let (scene, warnings) = resolve(target)?;
    // Warnings first: they explain a validation error as often as not.
    for w in &warnings {
        println!("warning: {w}");
    }
    let (scene, report) = scene
        .validate()
        .map_err(|e| anyhow::anyhow!("{target}: invalid scene: {e}"))?;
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

fn export(target: &str, out: &str, sky: Option<[f32; 3]>) -> anyhow::Result<()> {
    let (mut scene, _) = resolve(target)?;
    if let Some(l) = sky {
        scene.sky = Sky::Uniform(l);
    }
    let (scene, _) = scene
        .validate()
        .map_err(|e| anyhow::anyhow!("{target}: invalid scene: {e}"))?;
    let mut triangles: Vec<Vec<f32>> = vec![Vec::new(); scene.materials.len()];
    for instance in &scene.instances {
        let mesh = &scene.meshes[instance.mesh as usize];
        for (t, &m) in mesh.triangles.iter().zip(&mesh.materials) {
            for &i in t {
                let p = transform_point(&instance.transform, mesh.positions[i as usize]);
                triangles[m as usize].extend_from_slice(&p);
            }
        }
    }
    let materials: Vec<_> = scene
        .materials
        .iter()
        .zip(&triangles)
        .map(|(m, t)| json!({ "albedo": m.albedo, "emission": m.emission, "triangles": t }))
        .collect();
    let lights: Vec<_> = scene
        .lights
        .iter()
        .map(|l| match *l {
            Light::Sun {
                direction,
                irradiance,
            } => {
                json!({ "type": "sun", "direction": direction, "irradiance": irradiance })
            }
            Light::Point {
                position,
                intensity,
                range,
            } => json!({
                "type": "point", "position": position, "intensity": intensity,
                "range": if range.is_finite() { json!(range) } else { json!(null) },
            }),
            Light::Spot {
                position,
                direction,
                intensity,
                range,
                inner_angle,
                outer_angle,
            } => json!({
                "type": "spot", "position": position, "direction": direction,
                "intensity": intensity, "inner_angle": inner_angle, "outer_angle": outer_angle,
                "range": if range.is_finite() { json!(range) } else { json!(null) },
            }),
        })
        .collect();
    let sky = match scene.sky {
        Sky::Uniform(l) => json!({ "uniform": l }),
        Sky::Gradient { zenith, horizon } => json!({ "zenith": zenith, "horizon": horizon }),
    };
    let doc = json!({ "materials": materials, "lights": lights, "sky": sky });
    std::fs::write(out, doc.to_string()).map_err(|e| anyhow::anyhow!("{out}: {e}"))?;
    eprintln!("wrote {out}: {} triangles", scene.triangle_count());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_rooms_walls_outside_the_scene_s_range_are_refused() {
        let rule = "must be a wall thickness in [0.001, 1.4) m (thinner is clamped; \
                    through 1.4 m or more the sun no longer enters the lit room's window)";
        for t in ["NaN", "inf", "-0.2", "0", "0.0009", "1.4", "10", "x", ""] {
            let e = two_rooms_wall(&format!("two_rooms:{t}"))
                .unwrap()
                .unwrap_err()
                .to_string();
            assert_eq!(e, format!("two_rooms:T {t:?}: {rule}"));
            assert!(resolve(&format!("two_rooms:{t}")).is_err());
        }
        assert_eq!(two_rooms_wall("two_rooms:0.001"), Some(Ok(0.001)));
        assert_eq!(two_rooms_wall("two_rooms:1.39"), Some(Ok(1.39)));
        assert_eq!(
            two_rooms_wall("two_rooms"),
            Some(Ok(builtin::TWO_ROOMS_WALL))
        );
        assert_eq!(two_rooms_wall("cornell"), None);
    }

    #[test]
    fn bad_arguments_are_refused_before_any_file_is_touched() {
        use clap::Parser;
        use std::error::Error as _;
        #[derive(Parser)]
        struct Cli {
            #[command(flatten)]
            scene: SceneArgs,
        }
        let parse = |args: &[&str]| {
            Cli::try_parse_from(std::iter::once("scene").chain(args.iter().copied()))
                .map(|c| c.scene)
                .map_err(|e| e.source().map_or_else(|| e.to_string(), |s| s.to_string()))
        };
        let e = parse(&["info"]).err().unwrap_or_default();
        assert!(e.contains("<TARGET>") && e.contains("Usage:"), "{e}");
        let e = parse(&[
            "export",
            "cornell",
            "/nonexistent/x.json",
            "--sky",
            "1,NaN,1",
        ])
        .err()
        .unwrap_or_default();
        assert_eq!(
            e,
            "--sky \"1,NaN,1\": must be three comma-separated values, each a finite number >= 0"
        );
    }
}
