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

use super::{Affine, Instance, Light, Material, Mesh, Scene};
use glam::{Mat3, Mat4, Vec3};
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::{Mode, Semantic};
use std::collections::{HashMap, HashSet};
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

struct Importer<'a> {
    doc: &'a gltf::Document,
    buffers: Vec<gltf::buffer::Data>,
    base: Option<&'a Path>,
    scene: Scene,
    warnings: Vec<String>,
    /// glTF mesh -> scene mesh; None for a mesh with no triangles.
    meshes: HashMap<usize, Option<u32>>,
    /// glTF image -> linear mean colour (white when it cannot be decoded).
    image_means: HashMap<usize, [f32; 3]>,
    default_material: Option<u32>,
    /// Materials with metallicFactor > 0 (glTF's default is 1).
    metallic: usize,
}

impl Importer<'_> {
    /// glTF material i becomes scene material i.
    fn materials(&mut self) {
        for m in self.doc.materials() {
            let material = self.material(&m);
            self.scene.materials.push(material);
        }
    }

    fn material(&mut self, m: &gltf::Material) -> Material {
        let label = label("material", m.index().unwrap_or(0), m.name());
        let pbr = m.pbr_metallic_roughness();
        let [r, g, b, _] = pbr.base_color_factor();
        let mut albedo = [r, g, b];
        if let Some(info) = pbr.base_color_texture() {
            let mean = self.image_mean(&info.texture().source(), &label, "baseColorTexture");
            albedo = std::array::from_fn(|c| albedo[c] * mean[c]);
        }
        let strength = m.emissive_strength().unwrap_or(1.0);
        let mut emission = m.emissive_factor().map(|e| e * strength);
        // Exporters write emissiveFactor 1 beside an emissive texture: the
        // factor alone would make the whole surface glow at full strength.
        if let Some(info) = m.emissive_texture() {
            let mean = self.image_mean(&info.texture().source(), &label, "emissiveTexture");
            emission = std::array::from_fn(|c| emission[c] * mean[c]);
        }
        let mut warn = |what: String| self.warnings.push(format!("{label}: {what}"));
        let ignored = |what: &str, present: bool| present.then(|| format!("{what} ignored"));
        let textures = [
            ignored("normalTexture", m.normal_texture().is_some()),
            ignored("occlusionTexture", m.occlusion_texture().is_some()),
            ignored(
                "metallicRoughnessTexture",
                pbr.metallic_roughness_texture().is_some(),
            ),
            m.emissive_texture()
                .map(|_| "emissiveTexture averaged: emission is uniform over the surface".into()),
        ];
        textures.into_iter().flatten().for_each(&mut warn);
        if pbr.metallic_factor() > 0.0 {
            self.metallic += 1;
        }
        match m.alpha_mode() {
            gltf::material::AlphaMode::Opaque => {}
            mode => warn(format!("alphaMode {mode:?} ignored: traced as opaque")),
        }
        if m.double_sided() {
            warn("doubleSided ignored: surfaces are traced one-sided".into());
        }
        Material {
            // NaN passes through clamp; validation reports it.
            albedo: albedo.map(|c| c.clamp(0.0, 1.0)),
            emission,
        }
    }

    /// glTF's default material: white, not emissive.
    fn default_material(&mut self) -> u32 {
        *self
            .default_material
            .get_or_insert_with(|| self.scene.add_material(Material::diffuse([1.0; 3])))
    }

    /// An image's linear mean, or white (the factor alone) when it cannot
    /// be decoded.
    fn image_mean(&mut self, image: &gltf::Image, user: &str, role: &str) -> [f32; 3] {
        if let Some(&mean) = self.image_means.get(&image.index()) {
            return mean;
        }
        let mean = self.decode_image(image).unwrap_or_else(|e| {
            let what = label("image", image.index(), image.name());
            self.warnings.push(format!(
                "{what} ({role} of {user}) cannot be used, so the factor stands alone: {e}"
            ));
            [1.0; 3]
        });
        self.image_means.insert(image.index(), mean);
        mean
    }

    fn decode_image(&self, image: &gltf::Image) -> Result<[f32; 3], String> {
        // gltf's `source()` unwraps these.
        let json = self.doc.as_json().images.get(image.index());
        match json.map(|i| {
            (
                i.buffer_view.is_some(),
                i.mime_type.is_some(),
                i.uri.is_some(),
            )
        }) {
            Some((true, false, _)) => return Err("a bufferView image needs a mimeType".into()),
            Some((false, _, false)) | None => return Err("no uri and no bufferView".into()),
            _ => {}
        }
        let source = image.source();
        let base = match source {
            gltf::image::Source::Uri { uri, .. } => {
                check_uri(uri).map_err(|e| e.to_string())?;
                // gltf refuses even data URIs without a base; they never
                // touch the file system, so any base will do.
                match (self.base, uri.starts_with("data:")) {
                    (None, true) => Some(Path::new(".")),
                    (base, _) => base,
                }
            }
            gltf::image::Source::View { ref view, .. } => {
                // gltf slices the view unchecked.
                self.view_bytes(view).map_err(|e| e.to_string())?;
                self.base
            }
        };
        let data = gltf::image::Data::from_source(source, base, &self.buffers)
            .map_err(|e| e.to_string())?;
        linear_mean(&data).ok_or_else(|| "it has no texels".into())
    }

    fn view_bytes(&self, view: &gltf::buffer::View) -> Result<&[u8], GltfError> {
        let buffer = self
            .buffers
            .get(view.buffer().index())
            .map_or(&[][..], |b| &b.0[..]);
        let end = view.offset() as u128 + view.length() as u128;
        buffer
            .get(view.offset()..view.offset().saturating_add(view.length()))
            .ok_or_else(|| GltfError::OutOfBounds {
                what: format!("buffer view {}", view.index()),
                needed: end,
                available: buffer.len(),
            })
    }

    /// Every element of a non-sparse accessor, bounds checked first.
    fn read<T>(
        &self,
        acc: &gltf::Accessor,
        decode: &dyn Fn(&[u8]) -> T,
    ) -> Result<Vec<T>, GltfError> {
        let (Some(view), None) = (acc.view(), acc.sparse()) else {
            let reason = "sparse accessors are not supported".into();
            return Err(GltfError::BadAccessor {
                accessor: acc.index(),
                reason,
            });
        };
        let bytes = self.view_bytes(&view)?;
        let (offset, count, size) = (acc.offset(), acc.count(), acc.size());
        let stride = view.stride().unwrap_or(size).max(size);
        let needed =
            offset as u128 + (count as u128).saturating_sub(1) * stride as u128 + size as u128;
        if count > 0 && needed > bytes.len() as u128 {
            let what = format!("accessor {}", acc.index());
            return Err(GltfError::OutOfBounds {
                what,
                needed,
                available: bytes.len(),
            });
        }
        let element = |i: usize| &bytes[offset + i * stride..offset + i * stride + size];
        Ok((0..count).map(|i| decode(element(i))).collect())
    }

    /// An accessor's type must be what its use requires.
    fn check_type(acc: &gltf::Accessor, ok: bool, want: &str) -> Result<(), GltfError> {
        let (d, t) = (acc.dimensions(), acc.data_type());
        let reason = format!("is {d:?} {t:?}, but {want}");
        ok.then_some(()).ok_or(GltfError::BadAccessor {
            accessor: acc.index(),
            reason,
        })
    }

    /// The scene mesh for a glTF mesh, converted on first use.
    fn mesh(&mut self, mesh: &gltf::Mesh) -> Result<Option<u32>, GltfError> {
        if let Some(&done) = self.meshes.get(&mesh.index()) {
            return Ok(done);
        }
        let label = label("mesh", mesh.index(), mesh.name());
        let mut out = Mesh {
            name: mesh
                .name()
                .map_or_else(|| format!("mesh {}", mesh.index()), str::to_owned),
            ..Mesh::default()
        };
        for prim in mesh.primitives() {
            let p = prim.index();
            if prim.morph_targets().len() > 0 {
                self.warnings.push(format!(
                    "{label} primitive {p}: morph targets ignored (base shape used)"
                ));
            }
            if prim.get(&Semantic::Colors(0)).is_some() {
                self.warnings.push(format!(
                    "{label} primitive {p}: COLOR_0 ignored (albedo is the material's)"
                ));
            }
            if !matches!(
                prim.mode(),
                Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
            ) {
                self.warnings.push(format!(
                    "{label} primitive {p}: mode {:?} skipped (not triangles)",
                    prim.mode()
                ));
                continue;
            }
            let Some(acc) = prim.get(&Semantic::Positions) else {
                continue; // validation requires POSITION
            };
            let vec3 = (acc.data_type(), acc.dimensions()) == (DataType::F32, Dimensions::Vec3);
            Self::check_type(&acc, vec3, "POSITION must be VEC3 FLOAT")?;
            let f32_at =
                |b: &[u8], k: usize| f32::from_le_bytes([b[k], b[k + 1], b[k + 2], b[k + 3]]);
            let positions: Vec<[f32; 3]> = self.read(&acc, &|b| [0, 4, 8].map(|k| f32_at(b, k)))?;
            let indices: Vec<u32> = match prim.indices() {
                Some(acc) => {
                    let unsigned = matches!(
                        acc.data_type(),
                        DataType::U8 | DataType::U16 | DataType::U32
                    );
                    let ok = unsigned && acc.dimensions() == Dimensions::Scalar;
                    Self::check_type(&acc, ok, "indices must be unsigned SCALAR")?;
                    self.read(&acc, &le_uint)?
                }
                None => (0..positions.len() as u32).collect(),
            };
            if let Some(&index) = indices.iter().find(|&&i| i as usize >= positions.len()) {
                return Err(GltfError::IndexOutOfRange {
                    mesh: mesh.index(),
                    primitive: p,
                    index,
                    vertex_count: positions.len(),
                });
            }
            let base = out.positions.len();
            let vertices = base + positions.len();
            if vertices > u32::MAX as usize {
                return Err(GltfError::TooManyVertices {
                    mesh: mesh.index(),
                    vertices,
                });
            }
            let material = match prim.material().index() {
                Some(i) => i as u32,
                None => self.default_material(),
            };
            let triangles = assemble(prim.mode(), &indices);
            let trailing = indices.len() % 3; // is_multiple_of is newer than our MSRV
            if prim.mode() == Mode::Triangles && trailing > 0 {
                self.warnings.push(format!(
                    "{label} primitive {p}: {trailing} trailing indices ignored (not a multiple of 3)"
                ));
            }
            out.positions.extend(positions);
            out.materials
                .extend(std::iter::repeat_n(material, triangles.len()));
            out.triangles
                .extend(triangles.into_iter().map(|t| t.map(|i| i + base as u32)));
        }
        let index = if out.triangles.is_empty() {
            self.warnings.push(format!(
                "{label} has no triangles; its instances are skipped"
            ));
            None
        } else {
            self.scene.meshes.push(out);
            Some(self.scene.meshes.len() as u32 - 1)
        };
        self.meshes.insert(mesh.index(), index);
        Ok(index)
    }

    /// Walk the imported scene's node trees, parents before children.
    fn nodes(&mut self) -> Result<(), GltfError> {
        let doc = self.doc;
        let roots: Vec<gltf::Node> = match doc.default_scene().or_else(|| doc.scenes().next()) {
            Some(scene) => scene.nodes().collect(),
            None => {
                self.warnings
                    .push("the file has no scene: every root node is imported".into());
                let children: HashSet<usize> = doc
                    .nodes()
                    .flat_map(|n| n.children())
                    .map(|c| c.index())
                    .collect();
                doc.nodes()
                    .filter(|n| !children.contains(&n.index()))
                    .collect()
            }
        };
        let mut seen = vec![false; doc.nodes().len()];
        let mut stack: Vec<(gltf::Node, Mat4)> = roots
            .into_iter()
            .rev()
            .map(|n| (n, Mat4::IDENTITY))
            .collect();
        while let Some((node, parent)) = stack.pop() {
            match seen.get_mut(node.index()) {
                Some(s) if !*s => *s = true,
                _ => return Err(GltfError::NodeGraph { node: node.index() }),
            }
            let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
            if let Some(mesh) = node.mesh() {
                if let Some(mesh) = self.mesh(&mesh)? {
                    self.instance(&node, mesh, &world);
                }
            }
            if let Some(light) = node.light() {
                self.scene.lights.push(convert_light(&light, &world));
            }
            let children: Vec<_> = node.children().collect();
            stack.extend(children.into_iter().rev().map(|c| (c, world)));
        }
        Ok(())
    }

    fn instance(&mut self, node: &gltf::Node, mesh: u32, world: &Mat4) {
        let det = Mat3::from_mat4(*world).as_dmat3().determinant();
        // Zero scale hides a node: nothing to hit, and validation would
        // reject the transform. Non-finite ones are left to validation.
        if det.is_finite() && det.abs() < 1e-30 {
            let node = label("node", node.index(), node.name());
            self.warnings.push(format!(
                "{node}: singular transform (zero scale?); its mesh is skipped"
            ));
            return;
        }
        let c = world.to_cols_array_2d();
        let transform: Affine = std::array::from_fn(|r| [c[0][r], c[1][r], c[2][r], c[3][r]]);
        self.scene.instances.push(Instance { mesh, transform });
    }
}

/// Little-endian unsigned integer of 1, 2 or 4 bytes.
fn le_uint(b: &[u8]) -> u32 {
    b.iter()
        .rev()
        .fold(0, |acc, &byte| (acc << 8) | u32::from(byte))
}

/// Triangles from a triangle list, strip or fan (glTF 2.0 section 3.7.2.1).
fn assemble(mode: Mode, idx: &[u32]) -> Vec<[u32; 3]> {
    let n = idx.len();
    match mode {
        Mode::Triangles => idx.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
        Mode::TriangleStrip => (0..n.saturating_sub(2))
            .map(|i| [idx[i], idx[i + 1 + i % 2], idx[i + 2 - i % 2]])
            .collect(),
        Mode::TriangleFan => (0..n.saturating_sub(2))
            .map(|i| [idx[i + 1], idx[i + 2], idx[0]])
            .collect(),
        _ => Vec::new(),
    }
}

fn convert_light(light: &gltf::khr_lights_punctual::Light, world: &Mat4) -> Light {
    use gltf::khr_lights_punctual::Kind;
    let power = light.color().map(|c| c * light.intensity());
    let position = world.transform_point3(Vec3::ZERO).to_array();
    // The light's -Z axis; a zero vector (zero scale) fails validation.
    let direction = world
        .transform_vector3(Vec3::NEG_Z)
        .normalize_or_zero()
        .to_array();
    let range = light.range().unwrap_or(f32::INFINITY);
    match light.kind() {
        Kind::Directional => Light::Sun {
            direction,
            irradiance: power,
        },
        Kind::Point => Light::Point {
            position,
            intensity: power,
            range,
        },
        Kind::Spot {
            inner_cone_angle,
            outer_cone_angle,
        } => Light::Spot {
            position,
            direction,
            intensity: power,
            range,
            inner_angle: inner_cone_angle,
            outer_angle: outer_cone_angle,
        },
    }
}

/// sRGB transfer function, decoded.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Mean linear RGB of sRGB-encoded 8-bit texels with `channels` channels
/// (1: grey, 2: grey + alpha, 3: RGB, 4: RGBA; alpha is ignored).
pub fn srgb8_mean(texels: &[u8], channels: usize) -> Option<[f32; 3]> {
    mean_of(texels, channels, 1, &|b| {
        srgb_to_linear(f32::from(b[0]) / 255.0)
    })
}

/// One average per image, sRGB decoded (as baseColor and emissive are).
fn linear_mean(data: &gltf::image::Data) -> Option<[f32; 3]> {
    use gltf::image::Format as F;
    let (channels, size) = match data.format {
        F::R8 => (1, 1),
        F::R8G8 => (2, 1),
        F::R8G8B8 => (3, 1),
        F::R8G8B8A8 => (4, 1),
        F::R16 => (1, 2),
        F::R16G16 => (2, 2),
        F::R16G16B16 => (3, 2),
        F::R16G16B16A16 => (4, 2),
        F::R32G32B32FLOAT => (3, 4),
        F::R32G32B32A32FLOAT => (4, 4),
    };
    let decode = |b: &[u8]| match *b {
        [v] => srgb_to_linear(f32::from(v) / 255.0),
        [a, b] => srgb_to_linear(f32::from(u16::from_ne_bytes([a, b])) / 65535.0),
        [a, b, c, d] => f32::from_ne_bytes([a, b, c, d]), // float images are linear
        _ => 0.0,
    };
    mean_of(&data.pixels, channels, size, &decode)
}

fn mean_of(
    px: &[u8],
    channels: usize,
    size: usize,
    linear: &dyn Fn(&[u8]) -> f32,
) -> Option<[f32; 3]> {
    let texel = channels * size;
    if texel == 0 || px.len() < texel {
        return None;
    }
    let mut sum = [0.0f64; 3];
    let mut n = 0u64;
    for t in px.chunks_exact(texel) {
        let c = |k: usize| f64::from(linear(&t[k * size..(k + 1) * size]));
        let rgb = if channels < 3 {
            [c(0); 3]
        } else {
            [c(0), c(1), c(2)]
        };
        for k in 0..3 {
            sum[k] += rgb[k];
        }
        n += 1;
    }
    Some(sum.map(|s| (s / n as f64) as f32))
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::ImageEncoder;

    fn base64(bytes: &[u8]) -> String {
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
    fn document(indices: &[u16], index_count: usize, rest: &str) -> String {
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
        // default (white) material appended after the file's.
        assert_eq!(scene.meshes.len(), 1);
        let mesh = &scene.meshes[0];
        assert_eq!(
            mesh.triangles,
            vec![[0, 1, 2], [2, 1, 3], [4, 5, 6], [5, 7, 6]]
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
            GltfError::NodeGraph { node: 0 }
        );
        fails!(
            from_slice(b"glTF\x02\0\0\0\x04\0\0\0", None),
            GltfError::BadGlbHeader { length: 4 }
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
}
