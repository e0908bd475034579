//! Importer tests on small documents written here.

use super::*;
use crate::scene::{Instance, Light, Material};
use image::ImageEncoder;

pub(super) fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n = c
            .iter()
            .enumerate()
            .fold(0u32, |n, (i, &b)| n | u32::from(b) << (16 - 8 * i));
        for k in 0..4 {
            let digit = A[(n >> (18 - 6 * k) & 63) as usize] as char;
            s.push(if k <= c.len() { digit } else { '=' });
        }
    }
    s
}

/// A unit quad's 4 corners (bytes 0..48), then u16 `indices` (48..).
fn buffer_uri(indices: &[u16]) -> String {
    let corners = [
        [0.0f32, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
    ];
    let mut bytes: Vec<u8> = corners
        .iter()
        .flatten()
        .flat_map(|f| f.to_le_bytes())
        .collect();
    bytes.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    bytes.resize(bytes.len().next_multiple_of(4), 0);
    format!("data:application/octet-stream;base64,{}", base64(&bytes))
}

/// A document on `buffer_uri(indices)`: accessor 0 the corners,
/// accessor 1 the first `index_count` indices; `rest` adds the
/// meshes, nodes, materials and whatever else a test needs.
pub(super) fn document(indices: &[u16], index_count: usize, rest: &str) -> String {
    format!(
        r#"{{"asset": {{"version": "2.0"}},
        "buffers": [{{"byteLength": {len}, "uri": "{uri}"}}],
        "bufferViews": [{{"buffer": 0, "byteLength": 48}},
            {{"buffer": 0, "byteOffset": 48, "byteLength": {ilen}}}],
        "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}},
            {{"bufferView": 1, "componentType": 5123, "count": {index_count}, "type": "SCALAR"}}],
        {rest}}}"#,
        len = 48 + 2 * indices.len(),
        uri = buffer_uri(indices),
        ilen = 2 * indices.len(),
    )
}

fn import(json: &str) -> Result<Imported, GltfError> {
    from_slice(json.as_bytes(), None)
}

#[test]
fn triangle_material_and_lights_import_exactly() {
    let json = document(
        &[0, 1, 2],
        3,
        r#""extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "directional", "color": [1, 0.5, 0.25], "intensity": 2},
            {"type": "point", "intensity": 100, "range": 10},
            {"type": "spot", "color": [0.5, 0.5, 0.5], "intensity": 8,
             "spot": {"innerConeAngle": 0.25, "outerConeAngle": 0.5}}]}},
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1],
            "metallicFactor": 0}, "emissiveFactor": [1, 0.5, 0.25],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "nodes": [{"mesh": 0, "translation": [1, 2, 3], "scale": [2, 2, 2], "children": [1, 2, 3]},
            {"extensions": {"KHR_lights_punctual": {"light": 0}},
             "matrix": [1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1]},
            {"extensions": {"KHR_lights_punctual": {"light": 1}}, "translation": [0, 5, 0]},
            {"extensions": {"KHR_lights_punctual": {"light": 2}}}],
        "scene": 0, "scenes": [{"nodes": [0]}]"#,
    );
    let Imported { scene, warnings } = import(&json).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(scene.meshes.len(), 1);
    assert_eq!(scene.meshes[0].triangles, vec![[0, 1, 2]]);
    assert_eq!(scene.meshes[0].materials, vec![0]);
    let m = scene.materials[0];
    assert_eq!(m.albedo, [0.8, 0.6, 0.4]);
    assert_eq!(m.emission, [4.0, 2.0, 1.0]);
    let expected = [
        [2.0, 0.0, 0.0, 1.0],
        [0.0, 2.0, 0.0, 2.0],
        [0.0, 0.0, 2.0, 3.0],
    ];
    assert_eq!(
        scene.instances,
        vec![Instance {
            mesh: 0,
            transform: expected
        }]
    );
    // The sun's node turns -Z to -Y (its parent's scale drops out).
    let sun = Light::Sun {
        direction: [0.0, -1.0, 0.0],
        irradiance: [2.0, 1.0, 0.5],
    };
    assert_eq!(scene.lights[0], sun);
    // Children of the scaled node: positions are scaled too.
    let point = Light::Point {
        position: [1.0, 12.0, 3.0],
        intensity: [100.0; 3],
        range: 10.0,
    };
    assert_eq!(scene.lights[1], point);
    let spot = Light::Spot {
        position: [1.0, 2.0, 3.0],
        direction: [0.0, 0.0, -1.0],
        intensity: [4.0; 3],
        range: f32::INFINITY,
        inner_angle: 0.25,
        outer_angle: 0.5,
    };
    assert_eq!(scene.lights[2], spot);
    let (scene, report) = scene.validate().unwrap();
    assert_eq!(report.degenerate_triangles_dropped, 0);
    assert_eq!(scene.bounds(), Some(([1.0, 2.0, 3.0], [3.0, 4.0, 3.0])));
}

#[test]
fn primitives_merge_nodes_instance_and_unsupported_features_warn() {
    let json = document(
        &[0, 1, 2, 2, 1, 3],
        6,
        r#""extensionsUsed": ["EXT_made_up"],
        "images": [{"uri": "data:image/png;base64,AAAA"}], "textures": [{"source": 0}],
        "materials": [{"doubleSided": true, "pbrMetallicRoughness": {"metallicFactor": 0}},
            {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0,
                "baseColorFactor": [0.5, 0.5, 0.5, 1]}}],
        "meshes": [{"name": "quad", "primitives": [
            {"attributes": {"POSITION": 0}, "indices": 1, "material": 0},
            {"attributes": {"POSITION": 0}, "mode": 5},
            {"attributes": {"POSITION": 0}, "mode": 1}]}],
        "nodes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1], "children": [1]},
            {"mesh": 0, "translation": [0, 1, 0]}, {"mesh": 0}],
        "scenes": [{"nodes": [0, 2]}]"#,
    );
    let Imported { scene, warnings } = import(&json).unwrap();
    let warned = |s: &str| warnings.iter().any(|w| w.contains(s));
    assert!(warned("doubleSided"), "{warnings:?}");
    assert!(warned("`EXT_made_up`"), "{warnings:?}");
    assert!(
        warned("mesh 0 (`quad`) primitive 2: mode Lines skipped"),
        "{warnings:?}"
    );
    // An image that does not decode leaves the factor alone.
    assert!(warned(
        "image 0 (baseColorTexture of material 1) cannot be used"
    ));
    assert_eq!(scene.materials[1], Material::diffuse([0.5; 3]));
    assert_eq!(warnings.len(), 4, "{warnings:?}");
    // One mesh, two primitives: a list and a strip, the strip on the
    // default (white) material appended after the file's. Both read
    // POSITION 0, which the mesh holds once.
    assert_eq!(scene.meshes.len(), 1);
    let mesh = &scene.meshes[0];
    assert_eq!(mesh.positions.len(), 4);
    assert_eq!(
        mesh.triangles,
        vec![[0, 1, 2], [2, 1, 3], [0, 1, 2], [1, 3, 2]]
    );
    assert_eq!(mesh.materials, vec![0, 0, 2, 2]);
    assert_eq!(scene.materials[2], Material::diffuse([1.0; 3]));
    let moved = [
        [1.0, 0.0, 0.0, 10.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 0.0],
    ];
    let placed: Vec<_> = scene
        .instances
        .iter()
        .map(|i| (i.mesh, i.transform))
        .collect();
    assert_eq!(placed, vec![(0, moved), (0, crate::scene::IDENTITY)]);
    assert_eq!(scene.validate().unwrap().0.triangle_count(), 8);
}

#[test]
fn base_colour_texture_is_averaged_in_linear_space() {
    // Black and white texels: 0.5 in linear light (sRGB 188), not the
    // 0.21 that averaging the encoded values (128) would give.
    let texels = [0, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0];
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&texels, 2, 2, image::ExtendedColorType::Rgb8)
        .unwrap();
    let json = document(
        &[0, 1, 2],
        3,
        &format!(
            r#""images": [{{"uri": "data:image/png;base64,{}"}}], "textures": [{{"source": 0}}],
            "materials": [{{"pbrMetallicRoughness": {{"baseColorFactor": [0.8, 0.6, 0.4, 1],
                "baseColorTexture": {{"index": 0}}, "metallicFactor": 0}},
                "emissiveFactor": [1, 0.5, 1], "emissiveTexture": {{"index": 0}}}}],
            "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1,
                "material": 0}}]}}],
            "nodes": [{{"mesh": 0}}], "scenes": [{{"nodes": [0]}}]"#,
            base64(&png)
        ),
    );
    let Imported { scene, warnings } = import(&json).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("emissiveTexture averaged"));
    let close = |a: [f32; 3], b: [f32; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-6);
    let Material { albedo, emission } = scene.materials[0];
    assert!(close(albedo, [0.4, 0.3, 0.2]), "{albedo:?}");
    assert!(close(emission, [0.5, 0.25, 0.5]), "{emission:?}");
    let grey = srgb8_mean(&[128, 128, 128, 7], 4).unwrap();
    assert!((grey[0] - 0.215_860_5).abs() < 1e-6, "{grey:?}");
    assert_eq!(srgb8_mean(&[255, 0], 1), Some([0.5; 3]));
    assert_eq!(srgb8_mean(&[], 3), None);
}

/// `$result` must be the error `$pattern`.
macro_rules! fails {
    ($result:expr, $pattern:pat $(if $guard:expr)?) => {{
        let result = $result;
        assert!(matches!(&result, Err($pattern) $(if $guard)?), "{result:?}");
    }};
}

#[test]
fn bad_files_are_errors_not_panics() {
    let mesh = r#""meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0"#;
    let with = |indices: &[u16], count, rest: &str| import(&document(indices, count, rest));
    let required = r#""extensionsUsed": ["EXT_x"], "extensionsRequired": ["EXT_x"], "#;
    fails!(with(&[0, 1, 2], 3, &format!("{required}{mesh}}}]")),
        GltfError::RequiredExtension { name } if name == "EXT_x");
    fails!(
        with(&[0, 1, 9], 3, &format!("{mesh}}}]")),
        GltfError::IndexOutOfRange {
            index: 9,
            vertex_count: 4,
            ..
        }
    );
    fails!(
        with(&[0, 1, 2], 30, &format!("{mesh}}}]")),
        GltfError::OutOfBounds {
            needed: 60,
            available: 6,
            ..
        }
    );
    let cycle = format!(r#"{mesh}, "children": [1]}}, {{"children": [0]}}]"#);
    fails!(
        with(&[0, 1, 2], 3, &cycle),
        GltfError::NodeCycle { node: 0 }
    );
    let shared = format!(r#"{mesh}, "children": [2]}}, {{"children": [2]}}, {{}}]"#)
        .replace(r#""nodes": [0]"#, r#""nodes": [0, 1]"#);
    fails!(
        with(&[0, 1, 2], 3, &shared),
        GltfError::NodeGraph { node: 2 }
    );
    fails!(
        from_slice(b"glTF\x02\0\0\0\x04\0\0\0", None),
        GltfError::Glb { at: 8, .. }
    );
    fails!(import("{"), GltfError::Parse(_));
    let position = format!("{mesh}}}]").replace(r#""POSITION": 0"#, r#""POSITION": 7"#);
    fails!(
        with(&[0, 1, 2], 3, &position),
        GltfError::BadAccessor { accessor: 7, .. }
    );
    let uri = document(&[0, 1, 2], 3, r#""scenes": []"#).replace("data:application", "%FF%FE");
    fails!(import(&uri), GltfError::BadUri { .. });
    let missing = Path::new("/nonexistent/scene.gltf");
    fails!(load(missing), GltfError::Io { path, .. } if path.as_path() == missing);
}

/// The fuzzer's seeds (fuzz/seeds/gltf) must import and validate, or the
/// fuzzer would start from inputs that stop at the first error.
#[test]
fn fuzz_seeds_import_and_validate() {
    for (name, bytes) in [
        (
            "quad.gltf",
            &include_bytes!("../../../fuzz/seeds/gltf/quad.gltf")[..],
        ),
        (
            "quad.glb",
            &include_bytes!("../../../fuzz/seeds/gltf/quad.glb")[..],
        ),
    ] {
        let Imported { scene, warnings } =
            from_slice(bytes, None).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
        // Two nodes use the quad mesh; two lights; one material.
        assert_eq!(scene.instances.len(), 2, "{name}");
        assert_eq!(scene.lights.len(), 2, "{name}");
        assert_eq!(scene.materials.len(), 1, "{name}");
        let (scene, _) = scene.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(scene.triangle_count(), 4, "{name}");
    }
}

/// xtask/assets/cornell_box/ (written by its make.py from the measured
/// data, with an external .bin and a millimetre-to-metre root node) holds
/// the built-in cornell's surfaces: the same world triangles, winding and
/// materials, within 1 um (f32 rounding of mm x 0.001 done two ways).
#[test]
fn the_cornell_box_file_matches_the_built_in_scene() {
    use crate::scene::{builtin, transform_point};
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("xtask/assets/cornell_box/cornell_box.gltf");
    let Imported { scene, warnings } = load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(warnings.is_empty(), "{warnings:?}");
    let (file, _) = scene.validate().unwrap();
    let (built_in, _) = builtin::cornell().validate().unwrap();
    // Every triangle in world space, from its smallest corner on (the
    // winding kept), with its material; sorted.
    let triangles = |s: &Scene| {
        let mut out = Vec::new();
        for instance in &s.instances {
            let mesh = &s.meshes[instance.mesh as usize];
            for (t, &m) in mesh.triangles.iter().zip(&mesh.materials) {
                let c = t.map(|i| transform_point(&instance.transform, mesh.positions[i as usize]));
                let first = (0..3)
                    .min_by(|&a, &b| c[a].partial_cmp(&c[b]).unwrap())
                    .unwrap();
                let c: [[f32; 3]; 3] = std::array::from_fn(|k| c[(first + k) % 3]);
                out.push((c, s.materials[m as usize]));
            }
        }
        out.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        out
    };
    let (a, b) = (triangles(&file), triangles(&built_in));
    assert_eq!(a.len(), b.len());
    for ((ta, ma), (tb, mb)) in a.iter().zip(&b) {
        let far = (0..3)
            .flat_map(|v| (0..3).map(move |k| (v, k)))
            .map(|(v, k)| (ta[v][k] - tb[v][k]).abs())
            .fold(0.0, f32::max);
        assert!(far < 1e-6, "{ta:?} vs {tb:?}");
        let close = |x: [f32; 3], y: [f32; 3]| (0..3).all(|k| (x[k] - y[k]).abs() < 1e-5);
        assert!(
            close(ma.albedo, mb.albedo) && close(ma.emission, mb.emission),
            "{ma:?} vs {mb:?}"
        );
    }
}
