//! Walks a validated glTF document into the scene model.

use super::super::{Affine, Instance, Light, Material, Mesh};
use super::resources::{BudgetKind, Resources, UriRule};
use super::*;
use crate::scene::validate::zero_area;
use glam::{Mat3, Mat4, Vec3};
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::{Mode, Semantic};
use std::collections::{HashMap, HashSet};

pub(super) struct Importer<'a> {
    pub(super) doc: &'a gltf::Document,
    pub(super) buffers: Vec<Rc<Vec<u8>>>,
    pub(super) resources: Resources,
    pub(super) scene: Scene,
    pub(super) warnings: Vec<String>,
    /// glTF mesh -> scene mesh; None for a mesh with no triangles.
    pub(super) meshes: HashMap<usize, Option<u32>>,
    /// Decoded accessors, each decoded once however many primitives use it.
    pub(super) positions: HashMap<usize, Rc<Vec<[f32; 3]>>>,
    pub(super) indices: HashMap<usize, Rc<Vec<u32>>>,
    /// An image's source (its uri, or `view N`) -> linear mean colour,
    /// white when it cannot be decoded: each source decoded once.
    pub(super) image_means: HashMap<String, [f32; 3]>,
    pub(super) default_material: Option<u32>,
    /// Materials with metallicFactor > 0 (glTF's default is 1).
    pub(super) metallic: usize,
}

impl Importer<'_> {
    /// glTF material i becomes scene material i.
    pub(super) fn materials(&mut self) -> Result<(), GltfError> {
        for m in self.doc.materials() {
            let material = self.material(&m)?;
            self.scene.materials.push(material);
        }
        Ok(())
    }

    pub(super) fn material(&mut self, m: &gltf::Material) -> Result<Material, GltfError> {
        let label = label("material", m.index().unwrap_or(0), m.name());
        let pbr = m.pbr_metallic_roughness();
        let [r, g, b, _] = pbr.base_color_factor();
        let mut albedo = [r, g, b];
        if let Some(info) = pbr.base_color_texture() {
            let mean = self.image_mean(&info.texture().source(), &label, "baseColorTexture")?;
            albedo = std::array::from_fn(|c| albedo[c] * mean[c]);
        }
        let strength = m.emissive_strength().unwrap_or(1.0);
        let mut emission = m.emissive_factor().map(|e| e * strength);
        // Exporters write emissiveFactor 1 beside an emissive texture: the
        // factor alone would make the whole surface glow at full strength.
        if let Some(info) = m.emissive_texture() {
            let mean = self.image_mean(&info.texture().source(), &label, "emissiveTexture")?;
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
        Ok(Material {
            // Factors are in [0, 1] (spec.rs) and texture means too.
            albedo,
            emission,
        })
    }

    /// glTF's default material: white, not emissive.
    pub(super) fn default_material(&mut self) -> u32 {
        *self
            .default_material
            .get_or_insert_with(|| self.scene.add_material(Material::diffuse([1.0; 3])))
    }

    /// An image's linear mean, or white (the factor alone) when it cannot
    /// be decoded or its file is missing. A refused uri or a budget is an
    /// error, not a warning.
    pub(super) fn image_mean(
        &mut self,
        image: &gltf::Image,
        user: &str,
        role: &str,
    ) -> Result<[f32; 3], GltfError> {
        let source = match self.image_source(image) {
            Ok(source) => source,
            Err(why) => return Ok(self.unusable(image, user, role, why)),
        };
        let key = match &source {
            gltf::image::Source::Uri { uri, .. } => format!("uri {uri}"),
            gltf::image::Source::View { view, .. } => format!("view {}", view.index()),
        };
        if let Some(&mean) = self.image_means.get(&key) {
            return Ok(mean);
        }
        let mean = match self.decode_image(source)? {
            Ok(mean) => mean,
            Err(why) => self.unusable(image, user, role, why),
        };
        self.image_means.insert(key, mean);
        Ok(mean)
    }

    /// White, with a warning that says why the image cannot be used.
    fn unusable(&mut self, image: &gltf::Image, user: &str, role: &str, why: String) -> [f32; 3] {
        let what = label("image", image.index(), image.name());
        self.warnings.push(format!(
            "{what} ({role} of {user}) cannot be used, so the factor stands alone: {why}"
        ));
        [1.0; 3]
    }

    /// The image's source, checked first: gltf's `source()` unwraps a
    /// missing uri and a bufferView image's missing mimeType.
    fn image_source<'d>(&self, image: &gltf::Image<'d>) -> Result<gltf::image::Source<'d>, String> {
        let json = self.doc.as_json().images.get(image.index());
        match json.map(|i| {
            (
                i.buffer_view.is_some(),
                i.mime_type.is_some(),
                i.uri.is_some(),
            )
        }) {
            Some((true, false, _)) => Err("a bufferView image needs a mimeType".into()),
            Some((false, _, false)) | None => Err("no uri and no bufferView".into()),
            _ => Ok(image.source()),
        }
    }

    /// Ok(Err(why)) for an image that cannot be used (a warning).
    fn decode_image(
        &mut self,
        source: gltf::image::Source,
    ) -> Result<Result<[f32; 3], String>, GltfError> {
        match source {
            gltf::image::Source::Uri { uri, mime_type } => {
                let mime = mime_type.map(str::to_owned).or_else(|| {
                    let (head, _) = uri.strip_prefix("data:")?.split_once(';')?;
                    Some(head.to_owned())
                });
                let bytes = match self.resources.fetch(uri, None) {
                    Ok(bytes) => bytes,
                    // A missing texture is common in downloaded scenes.
                    Err(GltfError::Refused {
                        rule: UriRule::NotFound,
                        ..
                    }) => return Ok(Err(format!("`{}` is not there", resources::shown(uri)))),
                    Err(GltfError::Io { source, .. }) => return Ok(Err(source.to_string())),
                    Err(e) => return Err(e),
                };
                texture::decode_mean(&bytes, mime.as_deref(), &mut self.resources.spent)
            }
            gltf::image::Source::View { view, mime_type } => {
                // The buffer's bytes in place: no copy of the image.
                let bytes = view_bytes(&self.buffers, &view)?;
                texture::decode_mean(bytes, Some(mime_type), &mut self.resources.spent)
            }
        }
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
        let bytes = view_bytes(&self.buffers, &view)?;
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

    /// A POSITION accessor's vertices, decoded once.
    fn positions(&mut self, acc: &gltf::Accessor) -> Result<Rc<Vec<[f32; 3]>>, GltfError> {
        if let Some(done) = self.positions.get(&acc.index()) {
            return Ok(done.clone());
        }
        let vec3 = (acc.data_type(), acc.dimensions()) == (DataType::F32, Dimensions::Vec3);
        Self::check_type(acc, vec3, "POSITION must be VEC3 FLOAT")?;
        // Held by a mesh once decoded: no decoding past the budget.
        self.resources
            .spent
            .check(BudgetKind::Vertices, acc.count() as u64)?;
        let f32_at = |b: &[u8], k: usize| f32::from_le_bytes([b[k], b[k + 1], b[k + 2], b[k + 3]]);
        let positions = Rc::new(self.read(acc, &|b| [0, 4, 8].map(|k| f32_at(b, k)))?);
        self.positions.insert(acc.index(), positions.clone());
        Ok(positions)
    }

    /// An index accessor's elements, decoded once.
    fn indices(&mut self, acc: &gltf::Accessor) -> Result<Rc<Vec<u32>>, GltfError> {
        if let Some(done) = self.indices.get(&acc.index()) {
            return Ok(done.clone());
        }
        let unsigned = matches!(
            acc.data_type(),
            DataType::U8 | DataType::U16 | DataType::U32
        );
        let ok = unsigned && acc.dimensions() == Dimensions::Scalar;
        Self::check_type(acc, ok, "indices must be unsigned SCALAR")?;
        self.resources
            .spent
            .charge(BudgetKind::Indices, acc.count() as u64)?;
        let indices = Rc::new(self.read(acc, &le_uint)?);
        self.indices.insert(acc.index(), indices.clone());
        Ok(indices)
    }

    /// An accessor's type must be what its use requires.
    pub(super) fn check_type(acc: &gltf::Accessor, ok: bool, want: &str) -> Result<(), GltfError> {
        let (d, t) = (acc.dimensions(), acc.data_type());
        let reason = format!("is {d:?} {t:?}, but {want}");
        ok.then_some(()).ok_or(GltfError::BadAccessor {
            accessor: acc.index(),
            reason,
        })
    }

    /// The scene mesh for a glTF mesh, converted on first use.
    pub(super) fn mesh(&mut self, mesh: &gltf::Mesh) -> Result<Option<u32>, GltfError> {
        if let Some(&done) = self.meshes.get(&mesh.index()) {
            return Ok(done);
        }
        let label = label("mesh", mesh.index(), mesh.name());
        // POSITION accessor -> where its copy starts in `out`.
        let mut shared: HashMap<usize, usize> = HashMap::new();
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
            let positions = self.positions(&acc)?;
            let indices = match prim.indices() {
                Some(acc) => self.indices(&acc)?,
                None => Rc::new((0..positions.len() as u32).collect()),
            };
            if let Some(&index) = indices.iter().find(|&&i| i as usize >= positions.len()) {
                return Err(GltfError::IndexOutOfRange {
                    mesh: mesh.index(),
                    primitive: p,
                    index,
                    vertex_count: positions.len(),
                });
            }
            // Primitives that share a POSITION accessor share its copy.
            let base = match shared.get(&acc.index()) {
                Some(&base) => base,
                None => {
                    let base = out.positions.len();
                    let vertices = base + positions.len();
                    if vertices > u32::MAX as usize {
                        return Err(GltfError::TooManyVertices {
                            mesh: mesh.index(),
                            vertices,
                        });
                    }
                    self.resources
                        .spent
                        .charge(BudgetKind::Vertices, positions.len() as u64)?;
                    out.positions.extend_from_slice(&positions);
                    shared.insert(acc.index(), base);
                    base
                }
            };
            let material = match prim.material().index() {
                Some(i) => i as u32,
                None => self.default_material(),
            };
            let count = match prim.mode() {
                Mode::Triangles => indices.len() / 3,
                _ => indices.len().saturating_sub(2),
            };
            self.resources
                .spent
                .charge(BudgetKind::Triangles, count as u64)?;
            let triangles = assemble(prim.mode(), &indices);
            let trailing = indices.len() % 3; // is_multiple_of is newer than our MSRV
            if prim.mode() == Mode::Triangles && trailing > 0 {
                self.warnings.push(format!(
                    "{label} primitive {p}: {trailing} trailing indices ignored (not a multiple of 3)"
                ));
            }
            out.materials
                .extend(std::iter::repeat_n(material, triangles.len()));
            out.triangles
                .extend(triangles.into_iter().map(|t| t.map(|i| i + base as u32)));
        }
        let degenerate = |t: &[u32; 3]| {
            let [a, b, c] = t.map(|i| out.positions[i as usize]);
            zero_area(a, b, c)
        };
        let index = if out.triangles.is_empty() {
            self.warnings.push(format!(
                "{label} has no triangles; its instances are skipped"
            ));
            None
        } else if out.triangles.iter().all(degenerate) {
            self.warnings.push(format!(
                "{label} has only degenerate (zero-area) triangles; it is dropped and its \
                 instances are skipped"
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
    pub(super) fn nodes(&mut self) -> Result<(), GltfError> {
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
            let world = parent * super::spec::local_matrix(&node);
            if let Some(mesh) = node.mesh() {
                if let Some(mesh) = self.mesh(&mesh)? {
                    self.instance(&node, mesh, &world)?;
                }
            }
            if let Some(light) = node.light() {
                self.resources.spent.charge(BudgetKind::Lights, 1)?;
                self.scene.lights.push(convert_light(&light, &world));
            }
            let children: Vec<_> = node.children().collect();
            stack.extend(children.into_iter().rev().map(|c| (c, world)));
        }
        Ok(())
    }

    pub(super) fn instance(
        &mut self,
        node: &gltf::Node,
        mesh: u32,
        world: &Mat4,
    ) -> Result<(), GltfError> {
        let det = Mat3::from_mat4(*world).as_dmat3().determinant();
        // Zero scale hides a node: nothing to hit, and validation would
        // reject the transform. Non-finite ones are left to validation.
        if det.is_finite() && det.abs() < 1e-30 {
            let node = label("node", node.index(), node.name());
            self.warnings.push(format!(
                "{node}: singular transform (zero scale?); its mesh is skipped"
            ));
            return Ok(());
        }
        let triangles = self.scene.meshes[mesh as usize].triangles.len();
        self.resources
            .spent
            .charge(BudgetKind::InstancedTriangles, triangles as u64)?;
        let c = world.to_cols_array_2d();
        let transform: Affine = std::array::from_fn(|r| [c[0][r], c[1][r], c[2][r], c[3][r]]);
        self.scene.instances.push(Instance { mesh, transform });
        Ok(())
    }
}

/// A buffer view's bytes, bounds checked (gltf slices views unchecked).
fn view_bytes<'b>(
    buffers: &'b [Rc<Vec<u8>>],
    view: &gltf::buffer::View,
) -> Result<&'b [u8], GltfError> {
    let buffer = buffers
        .get(view.buffer().index())
        .map_or(&[][..], |b| &b[..]);
    let end = view.offset() as u128 + view.length() as u128;
    buffer
        .get(view.offset()..view.offset().saturating_add(view.length()))
        .ok_or_else(|| GltfError::OutOfBounds {
            what: format!("buffer view {}", view.index()),
            needed: end,
            available: buffer.len(),
        })
}

/// Little-endian unsigned integer of 1, 2 or 4 bytes.
pub(super) fn le_uint(b: &[u8]) -> u32 {
    b.iter()
        .rev()
        .fold(0, |acc, &byte| (acc << 8) | u32::from(byte))
}

/// Triangles from a triangle list, strip or fan (glTF 2.0 section 3.7.2.1).
pub(super) fn assemble(mode: Mode, idx: &[u32]) -> Vec<[u32; 3]> {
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

pub(super) fn convert_light(light: &gltf::khr_lights_punctual::Light, world: &Mat4) -> Light {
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
