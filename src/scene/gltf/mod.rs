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
//! The file is hostile until checked (README "Hostile input"): GLB
//! framing and the glTF rules gltf leaves open are checked here
//! (`glb.rs`, `spec.rs`), every buffer range before it is read (gltf's
//! own accessor readers assume well-formed files), and external files
//! only through the resource policy and budgets of `resources.rs`.

use super::Scene;
use gltf::mesh::Semantic;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

pub use resources::{BudgetKind, ImportBudget, ImportOptions, UriRule};

/// Extensions whose content this importer uses.
pub const HANDLED_EXTENSIONS: &[&str] = &["KHR_lights_punctual", "KHR_materials_emissive_strength"];

/// An imported scene (not yet validated) and what it could not represent.
#[derive(Clone, Debug)]
pub struct Imported {
    pub scene: Scene,
    pub warnings: Vec<String>,
}

/// Why an import failed. No message quotes bytes of a file the importer
/// refused to read: uris are shown (shortened, escaped) because they are
/// the scene file's own text.
#[derive(Debug, thiserror::Error)]
pub enum GltfError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path} is a {kind}, not a regular file")]
    NotAFile { path: PathBuf, kind: &'static str },
    #[error("GLB framing at byte {at}: {problem}")]
    Glb { at: usize, problem: String },
    #[error("{field} `{version}`: this importer reads glTF 2.x only")]
    Version {
        field: &'static str,
        version: String,
    },
    #[error("not a valid glTF 2.0 document: {0}")]
    Parse(#[source] gltf::Error),
    #[error("the file requires extension `{name}`, which this importer does not handle")]
    RequiredExtension { name: String },
    #[error("uri `{uri}` does not percent-decode to UTF-8")]
    BadUri { uri: String },
    #[error("uri `{uri}` refused: {rule}")]
    Refused { uri: String, rule: UriRule },
    #[error("`{uri}` is shorter than the {declared} bytes the glTF declares for it")]
    ShortFile { uri: String, declared: u64 },
    #[error(
        "import budget ImportBudget::{budget} exceeded: {needed} needed, the limit is {limit}"
    )]
    Budget {
        budget: BudgetKind,
        needed: u64,
        limit: u64,
    },
    #[error("{what} needs {needed} bytes, but only {available} are there")]
    OutOfBounds {
        what: String,
        needed: u128,
        available: usize,
    },
    #[error("accessor {accessor}: {reason}")]
    BadAccessor { accessor: usize, reason: String },
    #[error("{what}: {rule}")]
    Spec { what: String, rule: &'static str },
    #[error("mesh {mesh} primitive {primitive}: index {index} >= vertex count {vertex_count}")]
    IndexOutOfRange {
        mesh: usize,
        primitive: usize,
        index: u32,
        vertex_count: usize,
    },
    #[error("mesh {mesh} has {vertices} vertices, more than u32 indices address")]
    TooManyVertices { mesh: usize, vertices: usize },
    #[error("node {node} is its own ancestor: the node hierarchy has a cycle")]
    NodeCycle { node: usize },
    #[error(
        "node {node} is reached twice from the scene (listed twice, or a child of two parents)"
    )]
    NodeGraph { node: usize },
}

impl GltfError {
    fn refused(uri: &str, rule: UriRule) -> Self {
        GltfError::Refused {
            uri: resources::shown(uri),
            rule,
        }
    }
}

/// Import a .gltf or .glb file under the default [`ImportOptions`]:
/// external buffers and images only from its own folder, default budgets.
pub fn load(path: &Path) -> Result<Imported, GltfError> {
    load_with(path, &ImportOptions::default())
}

/// Import a .gltf or .glb file: external buffers and images resolve
/// relative to its folder, under `options`' roots and budgets.
pub fn load_with(path: &Path, options: &ImportOptions) -> Result<Imported, GltfError> {
    let bytes = resources::read_scene_file(path, &options.budget)?;
    let base = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    import(&bytes, Some(base), options)
}

/// Import glTF JSON or GLB bytes under the default options. Without
/// `base_dir` only embedded (data-URI or GLB) buffers and images can be
/// read.
pub fn from_slice(bytes: &[u8], base_dir: Option<&Path>) -> Result<Imported, GltfError> {
    from_slice_with(bytes, base_dir, &ImportOptions::default())
}

/// [`from_slice`] under `options`.
pub fn from_slice_with(
    bytes: &[u8],
    base_dir: Option<&Path>,
    options: &ImportOptions,
) -> Result<Imported, GltfError> {
    import(bytes, base_dir, options)
}

fn import(
    bytes: &[u8],
    base_dir: Option<&Path>,
    options: &ImportOptions,
) -> Result<Imported, GltfError> {
    let mut resources = resources::Resources::new(base_dir, options)?;
    // The file's own bytes count first: a scene over the budget is
    // refused before anything parses it.
    resources
        .spent
        .charge(BudgetKind::BytesRead, bytes.len() as u64)?;
    glb::check(bytes)?;
    let gltf::Gltf { document, blob } =
        gltf::Gltf::from_slice_without_validation(bytes).map_err(GltfError::Parse)?;
    let json = document.into_json();
    spec::check_version(&json.asset)?;
    // Before gltf's validation, so that the error names the extension.
    if let Some(name) = json
        .extensions_required
        .iter()
        .find(|e| !HANDLED_EXTENSIONS.contains(&e.as_str()))
    {
        return Err(GltfError::RequiredExtension { name: name.clone() });
    }
    check_positions(&json)?;
    let doc = gltf::Document::from_json(json).map_err(GltfError::Parse)?;
    let mut warnings = document_warnings(&doc);
    spec::check_document(&doc, &mut warnings)?;
    let buffers = load_buffers(&doc, &mut resources, blob)?;
    let mut importer = Importer {
        doc: &doc,
        buffers,
        resources,
        scene: Scene::default(),
        warnings,
        meshes: HashMap::new(),
        positions: HashMap::new(),
        indices: HashMap::new(),
        image_means: HashMap::new(),
        default_material: None,
        metallic: 0,
    };
    importer.materials()?;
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

/// Every buffer's bytes, each file read once and only up to its
/// byteLength.
fn load_buffers(
    doc: &gltf::Document,
    resources: &mut resources::Resources,
    blob: Option<Vec<u8>>,
) -> Result<Vec<Rc<Vec<u8>>>, GltfError> {
    let blob = blob.map(Rc::new);
    let mut buffers = Vec::new();
    for buffer in doc.buffers() {
        let declared = buffer.length() as u64;
        let data = match buffer.source() {
            gltf::buffer::Source::Uri(uri) => resources.fetch(uri, Some(declared))?,
            gltf::buffer::Source::Bin => blob.clone().ok_or_else(|| GltfError::OutOfBounds {
                what: format!("buffer {} (the GLB binary chunk, absent)", buffer.index()),
                needed: declared.into(),
                available: 0,
            })?,
        };
        if (data.len() as u64) < declared {
            return Err(GltfError::OutOfBounds {
                what: format!("buffer {} (byteLength)", buffer.index()),
                needed: declared.into(),
                available: data.len(),
            });
        }
        buffers.push(data);
    }
    Ok(buffers)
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

mod glb;
#[cfg(test)]
mod hostile_tests;
mod importer;
mod resources;
mod spec;
#[cfg(test)]
mod tests;
mod texture;

use importer::Importer;
pub use texture::{srgb8_mean, srgb_to_linear};
