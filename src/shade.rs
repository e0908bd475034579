//! Host side of kernels/lib/shade.wgsl: the scene's materials, lights and
//! sky in the layouts the kernel reads (bindings 11..13).

use crate::scene::{Light, Scene, Sky};
use bytemuck::{Pod, Zeroable};

/// 32 bytes, as `ShadeMaterial`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct ShadeMaterial {
    pub albedo: [f32; 3],
    pub pad0: u32,
    pub emission: [f32; 3],
    pub pad1: u32,
}

pub const LIGHT_SUN: u32 = 0;
pub const LIGHT_POINT: u32 = 1;
pub const LIGHT_SPOT: u32 = 2;

/// 64 bytes, as `ShadeLight`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct ShadeLight {
    /// Sun: the unit direction light travels. Point, spot: the position.
    pub vector: [f32; 3],
    pub kind: u32,
    pub power: [f32; 3],
    pub range: f32,
    pub spot_direction: [f32; 3],
    pub cos_outer: f32,
    pub cos_inner: f32,
    pub pad: [u32; 3],
}

/// 32 bytes, as `ShadeParams` (a uniform).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct ShadeParams {
    pub sky_zenith: [f32; 3],
    pub light_count: u32,
    pub sky_horizon: [f32; 3],
    pub sky_gradient: u32,
}

/// Everything lib/shade.wgsl binds, for one scene.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadeBuffers {
    pub materials: Vec<ShadeMaterial>,
    pub lights: Vec<ShadeLight>,
    pub params: ShadeParams,
}

fn unit(v: [f32; 3]) -> [f32; 3] {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / len)
}

impl ShadeBuffers {
    /// From a validated scene (directions nonzero, values finite).
    pub fn from_scene(scene: &Scene) -> Self {
        let materials = scene
            .materials
            .iter()
            .map(|m| ShadeMaterial {
                albedo: m.albedo,
                emission: m.emission,
                ..Default::default()
            })
            .collect();
        let lights: Vec<ShadeLight> = scene
            .lights
            .iter()
            .map(|light| match *light {
                Light::Sun {
                    direction,
                    irradiance,
                } => ShadeLight {
                    vector: unit(direction),
                    kind: LIGHT_SUN,
                    power: irradiance,
                    range: f32::INFINITY,
                    ..Default::default()
                },
                Light::Point {
                    position,
                    intensity,
                    range,
                } => ShadeLight {
                    vector: position,
                    kind: LIGHT_POINT,
                    power: intensity,
                    range,
                    ..Default::default()
                },
                Light::Spot {
                    position,
                    direction,
                    intensity,
                    range,
                    inner_angle,
                    outer_angle,
                } => ShadeLight {
                    vector: position,
                    kind: LIGHT_SPOT,
                    power: intensity,
                    range,
                    spot_direction: unit(direction),
                    cos_outer: outer_angle.cos(),
                    cos_inner: inner_angle.cos(),
                    pad: [0; 3],
                },
            })
            .collect();
        let (sky_zenith, sky_horizon, sky_gradient) = match scene.sky {
            Sky::Uniform(l) => (l, l, 0),
            Sky::Gradient { zenith, horizon } => (zenith, horizon, 1),
        };
        let params = ShadeParams {
            sky_zenith,
            light_count: lights.len() as u32,
            sky_horizon,
            sky_gradient,
        };
        Self {
            materials,
            lights,
            params,
        }
    }
}
