//! A scene decoded from fuzz bytes with `arbitrary::Unstructured`.

use arbitrary::{Result, Unstructured};
use ddgi::scene::{Instance, Light, Material, Mesh, Scene, Sky};

/// Mostly small, exactly representable values (so that valid scenes are
/// common), sometimes any f32 bit pattern (NaN, Inf, subnormal, huge).
fn float(u: &mut Unstructured) -> Result<f32> {
    Ok(if u.ratio(7, 8)? {
        f32::from(u.arbitrary::<i16>()?) / 256.0
    } else {
        f32::from_bits(u.arbitrary()?)
    })
}

fn vec3(u: &mut Unstructured) -> Result<[f32; 3]> {
    Ok([float(u)?, float(u)?, float(u)?])
}

/// Mostly an index below `n` + 2 (in range or just past it), sometimes any u32.
fn index(u: &mut Unstructured, n: usize) -> Result<u32> {
    Ok(if u.ratio(15, 16)? {
        u.int_in_range(0..=(n as u32).saturating_add(1))?
    } else {
        u.arbitrary()?
    })
}

pub(crate) fn scene(u: &mut Unstructured) -> Result<Scene> {
    let mut scene = Scene::default();
    for _ in 0..u.int_in_range(0..=4u8)? {
        // Albedo from a byte, so most lie in [0, 1] (255 -> 1.0), a few not.
        let mut albedo = [0.0; 3];
        for a in &mut albedo {
            *a = if u.ratio(15, 16)? {
                f32::from(u.arbitrary::<u8>()?) / 255.0
            } else {
                float(u)?
            };
        }
        let emission = if u.ratio(3, 4)? { [0.0; 3] } else { vec3(u)? };
        scene.materials.push(Material { albedo, emission });
    }
    for m in 0..u.int_in_range(0..=3u8)? {
        let mut mesh = Mesh {
            name: format!("mesh{m}"),
            ..Mesh::default()
        };
        for _ in 0..u.int_in_range(0..=32u8)? {
            mesh.positions.push(vec3(u)?);
        }
        for _ in 0..u.int_in_range(0..=32u8)? {
            let n = mesh.positions.len();
            mesh.triangles
                .push([index(u, n)?, index(u, n)?, index(u, n)?]);
            mesh.materials.push(index(u, scene.materials.len())?);
        }
        // Now and then a material list of the wrong length.
        if u.ratio(1, 16)? {
            mesh.materials.push(0);
        }
        scene.meshes.push(mesh);
    }
    for _ in 0..u.int_in_range(0..=4u8)? {
        let mesh = index(u, scene.meshes.len())?;
        let mut transform = ddgi::scene::IDENTITY;
        if u.ratio(1, 2)? {
            for row in &mut transform {
                for c in row.iter_mut() {
                    *c = float(u)?;
                }
            }
        }
        scene.instances.push(Instance { mesh, transform });
    }
    for _ in 0..u.int_in_range(0..=3u8)? {
        let light = match u.int_in_range(0..=2u8)? {
            0 => Light::Sun {
                direction: vec3(u)?,
                irradiance: vec3(u)?,
            },
            1 => Light::Point {
                position: vec3(u)?,
                intensity: vec3(u)?,
                range: float(u)?,
            },
            _ => Light::Spot {
                position: vec3(u)?,
                direction: vec3(u)?,
                intensity: vec3(u)?,
                range: float(u)?,
                inner_angle: float(u)?,
                outer_angle: float(u)?,
            },
        };
        scene.lights.push(light);
    }
    scene.sky = if u.ratio(1, 2)? {
        Sky::Uniform(vec3(u)?)
    } else {
        Sky::Gradient {
            zenith: vec3(u)?,
            horizon: vec3(u)?,
        }
    };
    Ok(scene)
}
