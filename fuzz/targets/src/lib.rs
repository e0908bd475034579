//! The bodies of ddgi's fuzz targets, one function each, so that two
//! drivers run exactly the same code: cargo-fuzz's libFuzzer targets
//! (fuzz/fuzz_targets/, nightly, coverage-guided, AddressSanitizer) and
//! [`driver`], a mutation loop on the stable toolchain (no coverage, no
//! sanitizer) that `cargo xtask test` falls back to.
//!
//! Each body returns an [`Outcome`]: libFuzzer ignores it; the stable
//! driver keeps an input in its corpus when its outcome is new, a crude
//! stand-in for coverage.

pub mod driver;
pub mod folder;
mod scene;

use ddgi::bvh::SceneBvh;
use ddgi::scene::gltf;
use ddgi::shade::ShadeBuffers;
use std::hash::{Hash, Hasher};

/// How far an input got, and how it failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Outcome {
    /// 0: refused by import or decoding, 1: refused by validation,
    /// 2: accepted and processed.
    pub depth: u8,
    /// A hash of the error's first words, letters only: the kind of error,
    /// not the offset or the bytes it quotes.
    pub class: u64,
}

/// One fuzz target: its name (as cargo-fuzz lists it), its body, and
/// tokens the stable driver splices into inputs.
#[derive(Clone, Copy)]
pub struct Target {
    pub name: &'static str,
    pub run: fn(&[u8]) -> Outcome,
    pub dictionary: &'static [&'static [u8]],
}

pub const TARGETS: [Target; 2] = [
    Target {
        name: "gltf",
        run: gltf,
        dictionary: GLTF_TOKENS,
    },
    Target {
        name: "scene_validate",
        run: scene_validate,
        dictionary: &[],
    },
];

/// glTF names and values the importer branches on.
const GLTF_TOKENS: &[&[u8]] = &[
    b"\"accessors\"",
    b"\"bufferViews\"",
    b"\"buffers\"",
    b"\"byteOffset\"",
    b"\"byteLength\"",
    b"\"byteStride\"",
    b"\"count\"",
    b"\"componentType\"",
    b"5123",
    b"5125",
    b"5126",
    b"\"VEC3\"",
    b"\"SCALAR\"",
    b"\"MAT4\"",
    b"\"POSITION\"",
    b"\"indices\"",
    b"\"mode\"",
    b"\"material\"",
    b"\"matrix\"",
    b"\"scale\"",
    b"\"rotation\"",
    b"\"translation\"",
    b"\"children\"",
    b"\"nodes\"",
    b"\"mesh\"",
    b"\"scene\"",
    b"\"extensions\"",
    b"\"KHR_lights_punctual\"",
    b"\"KHR_materials_emissive_strength\"",
    b"\"spot\"",
    b"\"point\"",
    b"\"directional\"",
    b"\"range\"",
    b"\"intensity\"",
    b"\"emissiveFactor\"",
    b"\"baseColorFactor\"",
    b"\"uri\"",
    b"\"data:application/octet-stream;base64,",
    b"quad.bin",
    b"tile.png",
    b"link.bin",
    b"fifo.bin",
    b"up/secret.bin",
    b"../secret.bin",
    b"%2e%2e/",
    b"sub",
    b"file:",
    b"/dev/zero",
    b"\"images\"",
    b"\"textures\"",
    b"\"baseColorTexture\"",
    b"glTF",
    b"JSON",
    b"BIN\0",
    b"1e39",
    b"-1",
    b"4294967295",
    b"null",
];

fn outcome(depth: u8, error: Option<&dyn std::fmt::Display>) -> Outcome {
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    if let Some(e) = error {
        for word in e.to_string().split_whitespace().take(4) {
            word.chars()
                .filter(char::is_ascii_alphabetic)
                .for_each(|c| c.hash(&mut hasher));
        }
    }
    Outcome {
        depth,
        class: hasher.finish(),
    }
}

/// Budgets small enough that the fuzzer reaches every one of them.
fn fuzz_options() -> gltf::ImportOptions {
    gltf::ImportOptions {
        extra_roots: Vec::new(),
        budget: gltf::ImportBudget {
            bytes_read: 1 << 20,
            vertices: 1 << 16,
            indices: 1 << 16,
            triangles: 1 << 16,
            image_pixels: 1 << 16,
            instanced_triangles: 1 << 17,
            lights: 8,
        },
    }
}

/// glTF import from arbitrary bytes (JSON or GLB), in the folder of
/// [`folder`], under small budgets. Import must return Ok or Err, never
/// panic or hang, and never read outside the folder (a vertex from
/// `secret.bin` is a crash); a scene it returns that passes validation
/// must also survive what a volume does with it (BVH and shading buffers).
pub fn gltf(data: &[u8]) -> Outcome {
    let base = folder::scene_folder();
    let imported = match gltf::from_slice_with(data, Some(base), &fuzz_options()) {
        Ok(i) => i,
        Err(e) => return outcome(0, Some(&e)),
    };
    let leaked = imported
        .scene
        .meshes
        .iter()
        .flat_map(|m| &m.positions)
        .flatten();
    if leaked
        .into_iter()
        .any(|c| c.to_bits() == folder::SECRET_BITS)
    {
        panic!("the import read secret.bin, outside its folder");
    }
    validated(imported.scene)
}

/// Validate, and run what trusts a validated scene (bounds, BVH build,
/// shading buffers) on whatever passes.
fn validated(scene: ddgi::scene::Scene) -> Outcome {
    match scene.validate() {
        Ok((scene, _)) => {
            let _ = scene.bounds();
            let _ = SceneBvh::build(&scene);
            for mode in ddgi::shade::EmitterMode::ALL {
                let _ = ShadeBuffers::from_scene(&scene, mode);
            }
            outcome(2, None)
        }
        Err(e) => outcome(1, Some(&e)),
    }
}

/// Scene validation on scenes decoded from the bytes: `validate` must
/// return Ok or Err, never panic, and whatever it accepts must survive the
/// code that trusts it (bounds, BVH build, shading buffers).
pub fn scene_validate(data: &[u8]) -> Outcome {
    let mut u = arbitrary::Unstructured::new(data);
    let Ok(scene) = scene::scene(&mut u) else {
        return outcome(0, None);
    };
    // Accessors on unvalidated scenes must not panic either.
    let _ = scene.triangle_count();
    let _ = scene.bounds();
    validated(scene)
}
