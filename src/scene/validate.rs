//! Host-side validation: every error carries the offending value and
//! where it is. Degenerate triangles are dropped and counted, not rejected:
//! real meshes have them, and a ray can never hit one.

use super::{Instance, Light, Material, Mesh, Scene, Sky};

/// Coordinates beyond this (metres) are rejected: f32 spacing there
/// exceeds a metre, far past what a probe volume can resolve.
pub const MAX_COORDINATE: f32 = 1.0e7;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    #[error("the scene is empty: no triangles, no lights and a black sky")]
    Empty,
    #[error("mesh {mesh} (`{name}`) has no triangles")]
    EmptyMesh { mesh: usize, name: String },
    #[error("mesh {mesh}: vertex {vertex} is not finite: {value:?}")]
    NonFiniteVertex {
        mesh: usize,
        vertex: usize,
        value: [f32; 3],
    },
    #[error("mesh {mesh}: vertex {vertex} = {value:?} lies beyond {MAX_COORDINATE} m")]
    HugeCoordinate {
        mesh: usize,
        vertex: usize,
        value: [f32; 3],
    },
    /// A vertex within the limit in object space that an instance's
    /// transform carries beyond it (world position in f64, which cannot
    /// overflow).
    #[error(
        "instance {instance}: vertex {vertex} of mesh {mesh} lands at {value:?}, beyond {MAX_COORDINATE} m"
    )]
    HugeWorldCoordinate {
        instance: usize,
        mesh: u32,
        vertex: usize,
        value: [f64; 3],
    },
    #[error("mesh {mesh}: triangle {triangle} uses vertex {index}, but there are {vertex_count}")]
    IndexOutOfRange {
        mesh: usize,
        triangle: usize,
        index: u32,
        vertex_count: usize,
    },
    #[error("mesh {mesh}: {materials} material ids for {triangles} triangles")]
    MaterialCount {
        mesh: usize,
        materials: usize,
        triangles: usize,
    },
    #[error(
        "mesh {mesh}: triangle {triangle} uses material {material}, but there are {material_count}"
    )]
    MaterialOutOfRange {
        mesh: usize,
        triangle: usize,
        material: u32,
        material_count: usize,
    },
    #[error("material {material}: albedo {value:?} is outside [0, 1]")]
    AlbedoOutOfRange { material: usize, value: [f32; 3] },
    #[error("material {material}: emission {value:?} is negative or not finite")]
    BadEmission { material: usize, value: [f32; 3] },
    #[error("instance {instance}: mesh {mesh} does not exist ({mesh_count} meshes)")]
    InstanceMeshOutOfRange {
        instance: usize,
        mesh: u32,
        mesh_count: usize,
    },
    #[error("instance {instance}: transform is not finite or not invertible: {value:?}")]
    BadTransform {
        instance: usize,
        value: [[f32; 4]; 3],
    },
    #[error("light {light}: {what} {value:?} is invalid")]
    BadLight {
        light: usize,
        what: &'static str,
        value: [f32; 3],
    },
    #[error("sky radiance {value:?} is negative or not finite")]
    BadSky { value: [f32; 3] },
}

/// What validation changed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ValidationReport {
    /// Zero-area triangles (repeated index or collinear vertices) removed.
    pub degenerate_triangles_dropped: usize,
}

fn finite3(v: [f32; 3]) -> bool {
    v.iter().all(|c| c.is_finite())
}

fn non_negative3(v: [f32; 3]) -> bool {
    finite3(v) && v.iter().all(|c| *c >= 0.0)
}

pub(crate) fn zero_area(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> bool {
    // In f64, so that only truly collinear (or repeated) vertices count.
    let d = |p: [f32; 3], q: [f32; 3]| [0, 1, 2].map(|k| f64::from(p[k]) - f64::from(q[k]));
    let (u, v) = (d(b, a), d(c, a));
    let cross = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    cross == [0.0; 3]
}

/// The 3x3 part's determinant, in f64 (exact sign for any f32 input).
pub(crate) fn determinant(m: &[[f32; 4]; 3]) -> f64 {
    let e = |r: usize, c: usize| f64::from(m[r][c]);
    e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1))
        - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0))
        + e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0))
}

/// An affine transform applied in f64: finite for any finite f32 input.
fn world_f64(m: &[[f32; 4]; 3], p: [f32; 3]) -> [f64; 3] {
    std::array::from_fn(|r| {
        let e = |c: usize| f64::from(m[r][c]);
        e(0) * f64::from(p[0]) + e(1) * f64::from(p[1]) + e(2) * f64::from(p[2]) + e(3)
    })
}

/// Albedo in [0, 1] and emission finite and >= 0, per material.
pub fn validate_materials(materials: &[Material]) -> Result<(), SceneError> {
    for (m, material) in materials.iter().enumerate() {
        let a = material.albedo;
        if !a.iter().all(|c| (0.0..=1.0).contains(c)) {
            return Err(SceneError::AlbedoOutOfRange {
                material: m,
                value: a,
            });
        }
        if !non_negative3(material.emission) {
            return Err(SceneError::BadEmission {
                material: m,
                value: material.emission,
            });
        }
    }
    Ok(())
}

/// Each instance names a mesh, has an invertible finite transform and
/// keeps its vertices within MAX_COORDINATE.
pub fn validate_instances(instances: &[Instance], meshes: &[Mesh]) -> Result<(), SceneError> {
    for (i, instance) in instances.iter().enumerate() {
        if instance.mesh as usize >= meshes.len() {
            return Err(SceneError::InstanceMeshOutOfRange {
                instance: i,
                mesh: instance.mesh,
                mesh_count: meshes.len(),
            });
        }
        let t = instance.transform;
        let finite = t.iter().flatten().all(|c| c.is_finite());
        if !finite || determinant(&t).abs() < 1e-30 {
            return Err(SceneError::BadTransform {
                instance: i,
                value: t,
            });
        }
        let positions = meshes
            .get(instance.mesh as usize)
            .map_or(&[][..], |m| &m.positions[..]);
        for (vertex, p) in positions.iter().enumerate() {
            let w = world_f64(&t, *p);
            if w.iter().any(|c| c.abs() > f64::from(MAX_COORDINATE)) {
                return Err(SceneError::HugeWorldCoordinate {
                    instance: i,
                    mesh: instance.mesh,
                    vertex,
                    value: w,
                });
            }
        }
    }
    Ok(())
}

/// Finite directions and positions, non-negative powers, sane cones.
pub fn validate_lights(lights: &[Light]) -> Result<(), SceneError> {
    for (i, light) in lights.iter().enumerate() {
        let bad = |what, value| {
            Err(SceneError::BadLight {
                light: i,
                what,
                value,
            })
        };
        match *light {
            Light::Sun {
                direction,
                irradiance,
            } => {
                if !finite3(direction) || direction == [0.0; 3] {
                    return bad("direction", direction);
                }
                if !non_negative3(irradiance) {
                    return bad("irradiance", irradiance);
                }
            }
            Light::Point {
                position,
                intensity,
                range,
            }
            | Light::Spot {
                position,
                intensity,
                range,
                ..
            } => {
                let huge = position.iter().any(|c| c.abs() > MAX_COORDINATE);
                if !finite3(position) || huge {
                    return bad("position", position);
                }
                if !non_negative3(intensity) {
                    return bad("intensity", intensity);
                }
                if range.is_nan() || range <= 0.0 {
                    return bad("range", [range; 3]);
                }
                if let Light::Spot {
                    direction,
                    inner_angle,
                    outer_angle,
                    ..
                } = *light
                {
                    if !finite3(direction) || direction == [0.0; 3] {
                        return bad("direction", direction);
                    }
                    if !(0.0 <= inner_angle
                        && inner_angle <= outer_angle
                        && outer_angle <= std::f32::consts::PI)
                    {
                        return bad("cone angles", [inner_angle, outer_angle, 0.0]);
                    }
                }
            }
        }
    }
    Ok(())
}

impl Scene {
    /// Check everything a kernel will rely on; drop degenerate triangles.
    pub fn validate(mut self) -> Result<(Scene, ValidationReport), SceneError> {
        let mut report = ValidationReport::default();
        validate_materials(&self.materials)?;
        let material_count = self.materials.len();
        for (index, mesh) in self.meshes.iter_mut().enumerate() {
            for (vertex, p) in mesh.positions.iter().enumerate() {
                if !finite3(*p) {
                    return Err(SceneError::NonFiniteVertex {
                        mesh: index,
                        vertex,
                        value: *p,
                    });
                }
                if p.iter().any(|c| c.abs() > MAX_COORDINATE) {
                    return Err(SceneError::HugeCoordinate {
                        mesh: index,
                        vertex,
                        value: *p,
                    });
                }
            }
            if mesh.materials.len() != mesh.triangles.len() {
                return Err(SceneError::MaterialCount {
                    mesh: index,
                    materials: mesh.materials.len(),
                    triangles: mesh.triangles.len(),
                });
            }
            let vertex_count = mesh.positions.len();
            let mut keep = Vec::with_capacity(mesh.triangles.len());
            for (triangle, (t, &material)) in mesh.triangles.iter().zip(&mesh.materials).enumerate()
            {
                if let Some(&bad) = t.iter().find(|&&i| i as usize >= vertex_count) {
                    return Err(SceneError::IndexOutOfRange {
                        mesh: index,
                        triangle,
                        index: bad,
                        vertex_count,
                    });
                }
                if material as usize >= material_count {
                    return Err(SceneError::MaterialOutOfRange {
                        mesh: index,
                        triangle,
                        material,
                        material_count,
                    });
                }
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                keep.push(!zero_area(a, b, c));
            }
            report.degenerate_triangles_dropped += keep.iter().filter(|k| !**k).count();
            let mut flags = keep.iter();
            mesh.triangles.retain(|_| *flags.next().unwrap_or(&true));
            let mut flags = keep.iter();
            mesh.materials.retain(|_| *flags.next().unwrap_or(&true));
            if mesh.triangles.is_empty() {
                return Err(SceneError::EmptyMesh {
                    mesh: index,
                    name: mesh.name.clone(),
                });
            }
        }
        validate_instances(&self.instances, &self.meshes)?;
        validate_lights(&self.lights)?;
        let sky = match self.sky {
            Sky::Uniform(l) => vec![l],
            Sky::Gradient { zenith, horizon } => vec![zenith, horizon],
        };
        if let Some(bad) = sky.iter().find(|l| !non_negative3(**l)) {
            return Err(SceneError::BadSky { value: *bad });
        }
        let dark = sky.iter().all(|l| *l == [0.0; 3]);
        if self.triangle_count() == 0 && self.lights.is_empty() && dark {
            return Err(SceneError::Empty);
        }
        Ok((self, report))
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Material, Mesh, Scene, Sky};
    use super::*;

    fn one_triangle() -> Scene {
        let mut scene = Scene::default();
        let white = scene.add_material(Material::diffuse([0.5; 3]));
        let mut mesh = Mesh::default();
        mesh.add_polygon(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], white);
        scene.add_mesh(mesh);
        scene
    }

    #[test]
    fn each_bad_input_gets_its_own_error() {
        assert!(one_triangle().validate().is_ok());
        assert_eq!(Scene::default().validate().unwrap_err(), SceneError::Empty);
        let sky_only = Scene {
            sky: Sky::Uniform([1.0; 3]),
            ..Scene::default()
        };
        assert!(sky_only.validate().is_ok());

        let mut s = one_triangle();
        s.meshes[0].positions[1][0] = f32::NAN;
        assert!(matches!(
            s.validate(),
            Err(SceneError::NonFiniteVertex { vertex: 1, .. })
        ));
        let mut s = one_triangle();
        s.meshes[0].positions[2][2] = 3e7;
        assert!(matches!(
            s.validate(),
            Err(SceneError::HugeCoordinate { vertex: 2, .. })
        ));
        let mut s = one_triangle();
        s.meshes[0].triangles[0][2] = 9;
        assert!(matches!(
            s.validate(),
            Err(SceneError::IndexOutOfRange {
                index: 9,
                vertex_count: 3,
                ..
            })
        ));
        let mut s = one_triangle();
        s.materials[0].albedo = [0.5, 1.5, 0.5];
        assert!(matches!(
            s.validate(),
            Err(SceneError::AlbedoOutOfRange { .. })
        ));
        let mut s = one_triangle();
        s.materials[0].emission = [0.0, -1.0, 0.0];
        assert!(matches!(s.validate(), Err(SceneError::BadEmission { .. })));
        let mut s = one_triangle();
        s.instances[0].transform[1][1] = 0.0;
        s.instances[0].transform[0][0] = 0.0;
        assert!(matches!(s.validate(), Err(SceneError::BadTransform { .. })));
    }

    /// What the first test leaves open, each error compared whole, so the
    /// carried value and location must be right too.
    #[test]
    fn each_error_carries_the_offending_value() {
        let check = |s: Scene, want: SceneError| assert_eq!(s.validate().unwrap_err(), want);
        let mut s = one_triangle();
        s.meshes[0].positions[0] = [0.0, f32::INFINITY, 0.0];
        check(
            s,
            SceneError::NonFiniteVertex {
                mesh: 0,
                vertex: 0,
                value: [0.0, f32::INFINITY, 0.0],
            },
        );
        let mut s = one_triangle();
        s.meshes[0].positions[1] = [-1.5e7, 0.0, 0.0];
        check(
            s,
            SceneError::HugeCoordinate {
                mesh: 0,
                vertex: 1,
                value: [-1.5e7, 0.0, 0.0],
            },
        );
        // Object space is fine; a 1e7 translation puts vertex 1 (x = 1) past the limit.
        let mut s = one_triangle();
        s.instances[0].transform[0][3] = 1.0e7;
        check(
            s,
            SceneError::HugeWorldCoordinate {
                instance: 0,
                mesh: 0,
                vertex: 1,
                value: [1.0e7 + 1.0, 0.0, 0.0],
            },
        );
        // A huge scale in f32 would overflow to Inf; in f64 it is reported as is.
        let mut s = one_triangle();
        s.instances[0].transform[0][0] = 3e38;
        s.instances[0].transform[1][1] = 3e38;
        s.instances[0].transform[2][2] = 3e38;
        check(
            s,
            SceneError::HugeWorldCoordinate {
                instance: 0,
                mesh: 0,
                vertex: 1,
                value: [f64::from(3e38f32), 0.0, 0.0],
            },
        );
        let mut s = one_triangle();
        s.meshes[0].triangles.clear();
        s.meshes[0].materials.clear();
        s.meshes[0].name = "floor".into();
        check(
            s,
            SceneError::EmptyMesh {
                mesh: 0,
                name: "floor".into(),
            },
        );
        let mut s = one_triangle();
        s.meshes[0].materials.push(0);
        check(
            s,
            SceneError::MaterialCount {
                mesh: 0,
                materials: 2,
                triangles: 1,
            },
        );
        let mut s = one_triangle();
        s.meshes[0].materials[0] = 7;
        check(
            s,
            SceneError::MaterialOutOfRange {
                mesh: 0,
                triangle: 0,
                material: 7,
                material_count: 1,
            },
        );
        // u32::MAX as an index: no overflow on the way to the range check.
        let mut s = one_triangle();
        s.meshes[0].triangles[0][1] = u32::MAX;
        check(
            s,
            SceneError::IndexOutOfRange {
                mesh: 0,
                triangle: 0,
                index: u32::MAX,
                vertex_count: 3,
            },
        );
        let mut s = one_triangle();
        s.instances[0].mesh = 4;
        check(
            s,
            SceneError::InstanceMeshOutOfRange {
                instance: 0,
                mesh: 4,
                mesh_count: 1,
            },
        );
        let lit = |light: Light| {
            let mut s = one_triangle();
            s.lights.push(light);
            s
        };
        let point = |position: [f32; 3], range: f32| Light::Point {
            position,
            intensity: [1.0; 3],
            range,
        };
        let bad = |what, value| SceneError::BadLight {
            light: 0,
            what,
            value,
        };
        let far = [0.0, 2e7, 0.0];
        check(lit(point(far, 1.0)), bad("position", far));
        let inf = [f32::NEG_INFINITY, 0.0, 0.0];
        check(lit(point(inf, 1.0)), bad("position", inf));
        check(lit(point([0.0; 3], 0.0)), bad("range", [0.0; 3]));
        let sun = Light::Sun {
            direction: [0.0; 3],
            irradiance: [1.0; 3],
        };
        check(lit(sun), bad("direction", [0.0; 3]));
        let spot = Light::Spot {
            position: [0.0; 3],
            direction: [0.0, -1.0, 0.0],
            intensity: [1.0; 3],
            range: 1.0,
            inner_angle: 1.0,
            outer_angle: 0.5,
        };
        check(lit(spot), bad("cone angles", [1.0, 0.5, 0.0]));
        let mut s = one_triangle();
        s.sky = Sky::Gradient {
            zenith: [1.0; 3],
            horizon: [0.0, f32::INFINITY, 0.0],
        };
        check(
            s,
            SceneError::BadSky {
                value: [0.0, f32::INFINITY, 0.0],
            },
        );
    }

    #[test]
    fn degenerate_triangles_are_dropped_and_counted() {
        let mut s = one_triangle();
        let mesh = &mut s.meshes[0];
        mesh.positions.push([2.0, 0.0, 0.0]);
        mesh.triangles.push([0, 1, 3]); // collinear
        mesh.triangles.push([0, 0, 2]); // repeated index
        mesh.materials.extend([0, 0]);
        let (s, report) = s.validate().unwrap();
        assert_eq!(report.degenerate_triangles_dropped, 2);
        assert_eq!(s.meshes[0].triangles.len(), 1);
        let mut only_degenerate = one_triangle();
        only_degenerate.meshes[0].triangles[0] = [0, 0, 1];
        assert!(matches!(
            only_degenerate.validate(),
            Err(SceneError::EmptyMesh { .. })
        ));
    }
}
