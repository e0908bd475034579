//! glTF 2.0 import: triangles, the node hierarchy, Lambertian materials and
//! KHR_lights_punctual lights. Whatever a diffuse GI scene cannot use is
//! reported as a warning, never dropped silently.
//!
//! Units: glTF's photometric quantities are taken as radiometric ones, with
//! no 683 lm/W factor: a directional light's lux become W/m^2 of irradiance
//! and a point or spot light's candela become W/sr. Emission
//! (emissiveFactor x KHR_materials_emissive_strength) is radiance in
//! W/(m^2 sr), as glTF's nits would be.
//!
//! Textures are reduced to one linear-space average per image (the lowest
//! mip level, all a diffuse probe ray sees): base colour multiplies the
//! albedo and emissive colour the emission.
//!
//! The file's JSON is trusted only after gltf's validation, and every
//! buffer range is checked here before it is read: gltf's own accessor
//! readers assume well-formed files.

use super::Scene;
use gltf::mesh::Semantic;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Extensions whose content this importer uses.
pub const HANDLED_EXTENSIONS: &[&str] = &["KHR_lights_punctual", "KHR_materials_emissive_strength"];

/// An imported scene (not yet validated) and what it could not represent.
#[derive(Clone, Debug)]
pub struct Imported {
    pub scene: Scene,
    pub warnings: Vec<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum GltfError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("GLB header declares a length of {length} bytes, less than the header itself")]
    BadGlbHeader { length: u32 },
    #[error("not a valid glTF 2.0 document: {0}")]
    Parse(#[source] gltf::Error),
    #[error("the file requires extension `{name}`, which this importer does not handle")]
    RequiredExtension { name: String },
    #[error("uri `{uri}` does not percent-decode to UTF-8")]
    BadUri { uri: String },
    #[error("buffer {buffer} (`{uri}`) cannot be loaded: {source}")]
    Buffer {
        buffer: usize,
        uri: String,
        source: gltf::Error,
    },
    #[error("{what} needs {needed} bytes, but only {available} are there")]
    OutOfBounds {
        what: String,
        needed: u128,
        available: usize,
    },
    #[error("accessor {accessor}: {reason}")]
    BadAccessor { accessor: usize, reason: String },
    #[error("mesh {mesh} primitive {primitive}: index {index} >= vertex count {vertex_count}")]
    IndexOutOfRange {
        mesh: usize,
        primitive: usize,
        index: u32,
        vertex_count: usize,
    },
    #[error("mesh {mesh} has {vertices} vertices, more than u32 indices address")]
    TooManyVertices { mesh: usize, vertices: usize },
    #[error("node {node} is reached twice from the scene (a cycle or a shared child)")]
    NodeGraph { node: usize },
}

/// Import a .gltf or .glb file; external buffers and images resolve
/// relative to its folder.
pub fn load(path: &Path) -> Result<Imported, GltfError> {
    let bytes = std::fs::read(path).map_err(|source| GltfError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let base = path.parent().unwrap_or_else(|| Path::new("."));
    from_slice(&bytes, Some(base))
}

/// Import glTF JSON or GLB bytes. Without `base_dir` only embedded
/// (data-URI or GLB) buffers and images can be read.
pub fn from_slice(bytes: &[u8], base_dir: Option<&Path>) -> Result<Imported, GltfError> {
    check_glb_header(bytes)?;
    let gltf::Gltf { document, blob } =
        gltf::Gltf::from_slice_without_validation(bytes).map_err(GltfError::Parse)?;
    // Before gltf's validation, so that the error names the extension.
    if let Some(name) = document
        .extensions_required()
        .find(|e| !HANDLED_EXTENSIONS.contains(e))
    {
        return Err(GltfError::RequiredExtension { name: name.into() });
    }
    let json = document.into_json();
    check_positions(&json)?;
    let doc = gltf::Document::from_json(json).map_err(GltfError::Parse)?;
    let buffers = load_buffers(&doc, base_dir, blob)?;
    let mut importer = Importer {
        doc: &doc,
        buffers,
        base: base_dir,
        scene: Scene::default(),
        warnings: document_warnings(&doc),
        meshes: HashMap::new(),
        image_means: HashMap::new(),
        default_material: None,
        metallic: 0,
    };
    importer.materials();
    if importer.metallic > 0 {
        importer.warnings.push(format!(
            "{} material(s) with metallicFactor > 0: metalness ignored, the base colour \
             is taken as diffuse albedo",
            importer.metallic
        ));
    }
    importer.nodes()?;
    Ok(Imported {
        scene: importer.scene,
        warnings: importer.warnings,
    })
}

/// gltf subtracts the header size from the declared length unchecked.
fn check_glb_header(bytes: &[u8]) -> Result<(), GltfError> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let length = bytes
        .get(8..12)
        .and_then(|b| <[u8; 4]>::try_from(b).ok())
        .map_or(0, u32::from_le_bytes);
    if length < 12 {
        return Err(GltfError::BadGlbHeader { length });
    }
    Ok(())
}

/// gltf's validation indexes POSITION accessors unchecked.
fn check_positions(json: &gltf::json::Root) -> Result<(), GltfError> {
    let key = gltf::json::validation::Checked::Valid(Semantic::Positions);
    for (m, mesh) in json.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            match prim.attributes.get(&key) {
                Some(acc) if acc.value() >= json.accessors.len() => {
                    let reason = format!("POSITION of mesh {m} primitive {p}, but there is none");
                    return Err(GltfError::BadAccessor {
                        accessor: acc.value(),
                        reason,
                    });
                }
                _ => {}
            }
        }
    }
    Ok(())
}

/// gltf unwraps the percent-decoding of relative URIs; refuse bad ones here.
fn check_uri(uri: &str) -> Result<(), GltfError> {
    if uri.contains(':') {
        return Ok(());
    }
    let hex = |b: Option<&u8>| b.and_then(|&b| (b as char).to_digit(16));
    let (raw, mut decoded, mut i) = (uri.as_bytes(), Vec::new(), 0);
    while let Some(&b) = raw.get(i) {
        match (b, hex(raw.get(i + 1)), hex(raw.get(i + 2))) {
            (b'%', Some(h), Some(l)) => (decoded.push((h * 16 + l) as u8), i += 3),
            _ => (decoded.push(b), i += 1),
        };
    }
    match std::str::from_utf8(&decoded) {
        Ok(_) => Ok(()),
        Err(_) => Err(GltfError::BadUri { uri: uri.into() }),
    }
}

fn load_buffers(
    doc: &gltf::Document,
    base: Option<&Path>,
    mut blob: Option<Vec<u8>>,
) -> Result<Vec<gltf::buffer::Data>, GltfError> {
    let mut buffers = Vec::new();
    for buffer in doc.buffers() {
        let uri = match buffer.source() {
            gltf::buffer::Source::Uri(uri) => uri,
            gltf::buffer::Source::Bin => "<GLB binary chunk>",
        };
        check_uri(uri)?;
        let data = gltf::buffer::Data::from_source_and_blob(buffer.source(), base, &mut blob)
            .map_err(|source| GltfError::Buffer {
                buffer: buffer.index(),
                uri: shorten(uri),
                source,
            })?;
        if data.len() < buffer.length() {
            return Err(GltfError::OutOfBounds {
                what: format!("buffer {} (byteLength)", buffer.index()),
                needed: buffer.length() as u128,
                available: data.len(),
            });
        }
        buffers.push(data);
    }
    Ok(buffers)
}

/// Data URIs can be megabytes long: keep messages readable.
fn shorten(uri: &str) -> String {
    match uri.char_indices().nth(60) {
        Some((cut, _)) => format!("{}...", &uri[..cut]),
        None => uri.to_owned(),
    }
}

fn label(kind: &str, index: usize, name: Option<&str>) -> String {
    match name {
        Some(name) => format!("{kind} {index} (`{name}`)"),
        None => format!("{kind} {index}"),
    }
}

/// What the whole document holds that the scene cannot.
fn document_warnings(doc: &gltf::Document) -> Vec<String> {
    let mut warnings = Vec::new();
    for ext in doc.extensions_used() {
        if ext == "KHR_texture_transform" {
            warnings.push(
                "KHR_texture_transform ignored: a base colour texture's average is taken \
                 over the whole image"
                    .into(),
            );
        } else if !HANDLED_EXTENSIONS.contains(&ext) {
            warnings.push(format!(
                "extension `{ext}` is not supported; its content is ignored"
            ));
        }
    }
    let other_scenes = doc.scenes().len().saturating_sub(1);
    let used = doc.default_scene().map_or(0, |s| s.index());
    let ignored = [
        (
            doc.skins().len(),
            "skin(s)",
            "skinned meshes are placed unposed, by node transform",
        ),
        (
            doc.animations().len(),
            "animation(s)",
            "the scene is imported at rest",
        ),
        (
            doc.cameras().len(),
            "camera(s)",
            "the scene model has no cameras",
        ),
        (
            other_scenes,
            "other scene(s)",
            &format!("only scene {used} is imported"),
        ),
    ];
    for (n, what, why) in ignored {
        if n > 0 {
            warnings.push(format!("{n} {what} ignored: {why}"));
        }
    }
    warnings
}

mod importer;
#[cfg(test)]
mod tests;
mod texture;

use importer::Importer;
pub use texture::{srgb8_mean, srgb_to_linear};
