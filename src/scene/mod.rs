//! The scene model: only what diffuse GI needs. Triangle meshes with a
//! material per triangle, rigid instances, a sun, point and spot lights,
//! and a sky. Units: metres, radiance in W/(m^2 sr), irradiance in W/m^2;
//! y is up (as in glTF and the Cornell data).

pub mod builtin;
pub mod emitters;
pub mod gltf;
mod validate;

pub use validate::{
    validate_instances, validate_lights, validate_materials, SceneError, ValidationReport,
    MAX_COORDINATE,
};

/// A Lambertian surface: albedo in [0, 1] per channel, emitted radiance >= 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub albedo: [f32; 3],
    pub emission: [f32; 3],
}

impl Material {
    pub const fn diffuse(albedo: [f32; 3]) -> Self {
        Self {
            albedo,
            emission: [0.0; 3],
        }
    }

    pub const fn emitter(emission: [f32; 3]) -> Self {
        Self {
            albedo: [0.0; 3],
            emission,
        }
    }
}

/// Triangles in object space. A triangle's front face is the side from
/// which its vertices appear counter-clockwise (glTF's convention).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub name: String,
    pub positions: Vec<[f32; 3]>,
    pub triangles: Vec<[u32; 3]>,
    /// Index into [`Scene::materials`] for each triangle.
    pub materials: Vec<u32>,
}

impl Mesh {
    /// Append a planar convex polygon (counter-clockwise seen from its
    /// front) as a triangle fan.
    pub fn add_polygon(&mut self, corners: &[[f32; 3]], material: u32) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(corners);
        for i in 1..corners.len().saturating_sub(1) as u32 {
            self.triangles.push([base, base + i, base + i + 1]);
            self.materials.push(material);
        }
    }

    /// Append an axis-aligned box with outward-facing triangles.
    pub fn add_box(&mut self, min: [f32; 3], max: [f32; 3], material: u32) {
        let [x0, y0, z0] = min;
        let [x1, y1, z1] = max;
        let faces = [
            [[x0, y0, z0], [x0, y0, z1], [x0, y1, z1], [x0, y1, z0]], // -x
            [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]], // +x
            [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]], // -y
            [[x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0]], // +y
            [[x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0]], // -z
            [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]], // +z
        ];
        for face in faces {
            self.add_polygon(&face, material);
        }
    }
}

/// A row-major 3x4 affine transform, object to world.
pub type Affine = [[f32; 4]; 3];

pub const IDENTITY: Affine = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// A placed copy of a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    pub mesh: u32,
    pub transform: Affine,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    /// Light arriving along `direction` (pointing from the sun into the
    /// scene), with `irradiance` on a surface facing it.
    Sun {
        direction: [f32; 3],
        irradiance: [f32; 3],
    },
    /// Radiant intensity in W/sr; no light beyond `range` metres.
    Point {
        position: [f32; 3],
        intensity: [f32; 3],
        range: f32,
    },
    /// A point light limited to a cone around `direction`: full inside
    /// `inner_angle`, none outside `outer_angle` (radians from the axis).
    Spot {
        position: [f32; 3],
        direction: [f32; 3],
        intensity: [f32; 3],
        range: f32,
        inner_angle: f32,
        outer_angle: f32,
    },
}

/// Radiance arriving from directions that hit nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sky {
    Uniform([f32; 3]),
    /// Blend from `horizon` (and below) to `zenith` by the up (y) component.
    Gradient {
        zenith: [f32; 3],
        horizon: [f32; 3],
    },
}

impl Sky {
    pub const BLACK: Sky = Sky::Uniform([0.0; 3]);

    pub fn radiance(&self, direction: [f32; 3]) -> [f32; 3] {
        match *self {
            Sky::Uniform(l) => l,
            Sky::Gradient { zenith, horizon } => {
                let t = direction[1].clamp(0.0, 1.0);
                std::array::from_fn(|c| horizon[c] + (zenith[c] - horizon[c]) * t)
            }
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub meshes: Vec<Mesh>,
    pub materials: Vec<Material>,
    pub instances: Vec<Instance>,
    pub lights: Vec<Light>,
    pub sky: Sky,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            meshes: Vec::new(),
            materials: Vec::new(),
            instances: Vec::new(),
            lights: Vec::new(),
            sky: Sky::BLACK,
        }
    }
}

/// Apply an affine transform to a point.
pub fn transform_point(m: &Affine, p: [f32; 3]) -> [f32; 3] {
    std::array::from_fn(|r| m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3])
}

impl Scene {
    /// Add a mesh placed once at the identity; returns its mesh index.
    pub fn add_mesh(&mut self, mesh: Mesh) -> u32 {
        self.meshes.push(mesh);
        let index = self.meshes.len() as u32 - 1;
        self.instances.push(Instance {
            mesh: index,
            transform: IDENTITY,
        });
        index
    }

    pub fn add_material(&mut self, material: Material) -> u32 {
        self.materials.push(material);
        self.materials.len() as u32 - 1
    }

    /// Triangles over all instances.
    pub fn triangle_count(&self) -> usize {
        self.instances
            .iter()
            .filter_map(|i| self.meshes.get(i.mesh as usize))
            .map(|m| m.triangles.len())
            .sum()
    }

    /// World-space bounds of all instanced geometry; None without geometry.
    pub fn bounds(&self) -> Option<([f32; 3], [f32; 3])> {
        self.instances
            .iter()
            .filter_map(|i| self.instance_bounds(i, |_| true))
            .reduce(|(lo, hi), (l, h)| {
                (
                    std::array::from_fn(|k| lo[k].min(l[k])),
                    std::array::from_fn(|k| hi[k].max(h[k])),
                )
            })
    }

    /// World-space bounds of one instance's triangles whose material
    /// `keep` accepts (a triangle without one passes u32::MAX); None when
    /// there are none. Indices out of range are skipped, as validation
    /// would refuse them.
    pub fn instance_bounds(
        &self,
        instance: &Instance,
        keep: impl Fn(u32) -> bool,
    ) -> Option<([f32; 3], [f32; 3])> {
        let mesh = self.meshes.get(instance.mesh as usize)?;
        let mut bounds: Option<([f32; 3], [f32; 3])> = None;
        for (i, t) in mesh.triangles.iter().enumerate() {
            if !keep(mesh.materials.get(i).copied().unwrap_or(u32::MAX)) {
                continue;
            }
            for &v in t {
                let Some(p) = mesh.positions.get(v as usize) else {
                    continue;
                };
                let w = transform_point(&instance.transform, *p);
                // From +-inf, as min and max pass over a NaN coordinate.
                let (lo, hi) = bounds.get_or_insert(([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]));
                for k in 0..3 {
                    lo[k] = lo[k].min(w[k]);
                    hi[k] = hi[k].max(w[k]);
                }
            }
        }
        bounds
    }
}
