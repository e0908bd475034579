//! Host side of kernels/lib/shade.wgsl: the scene's materials, lights,
//! sky and emitting triangles in the layouts the kernel reads (bindings
//! 11..13 and 18).

use crate::scene::emitters::{sub, weight, Emitters};
use crate::scene::{Light, Scene, Sky};
use bytemuck::{Pod, Zeroable};

/// How light from emissive surfaces reaches what the probes and the
/// renderer shade.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum EmitterMode {
    /// Emissive triangles are lights: every shaded point samples them with
    /// shadow rays (one per probe ray hit, `CAMERA_EMITTER_SAMPLES` per
    /// pixel in the camera), and a ray that hits an emitter returns only
    /// what the surface reflects. The probes then hold indirect light
    /// only: a renderer adds the emitters' direct light itself, as it adds
    /// the punctual lights'.
    #[default]
    Sampled,
    /// Emitters are found only by rays that hit them: the probes hold
    /// their light, and a renderer adds nothing for them.
    SeenByRays,
}

impl EmitterMode {
    pub const ALL: [EmitterMode; 2] = [EmitterMode::Sampled, EmitterMode::SeenByRays];

    pub fn name(self) -> &'static str {
        match self {
            EmitterMode::Sampled => "sampled",
            EmitterMode::SeenByRays => "seen-by-rays",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// 64 bytes, as `ShadeEmitter`: one emitting triangle in world space.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct ShadeEmitter {
    pub corner: [f32; 3],
    /// The summed pick probability of emitters 0..=this one; the last is 1.
    pub cdf: f32,
    pub edge1: [f32; 3],
    /// The probability this emitter is picked: its power over the total.
    pub probability: f32,
    /// cross(edge1, edge2) points out of the emitting (front) side.
    pub edge2: [f32; 3],
    pub pad0: u32,
    /// W/(m^2 sr).
    pub radiance: [f32; 3],
    pub pad1: u32,
}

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

/// 48 bytes, as `ShadeParams` (a uniform).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct ShadeParams {
    pub sky_zenith: [f32; 3],
    pub light_count: u32,
    pub sky_horizon: [f32; 3],
    pub sky_gradient: u32,
    pub emitter_count: u32,
    /// 1: [`EmitterMode::Sampled`]; 0: [`EmitterMode::SeenByRays`].
    pub emitters_sampled: u32,
    pub pad: [u32; 2],
}

/// Everything lib/shade.wgsl binds, for one scene.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadeBuffers {
    pub materials: Vec<ShadeMaterial>,
    pub lights: Vec<ShadeLight>,
    /// Empty unless the mode is [`EmitterMode::Sampled`].
    pub emitters: Vec<ShadeEmitter>,
    pub params: ShadeParams,
}

fn unit(v: [f32; 3]) -> [f32; 3] {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / len)
}

impl ShadeBuffers {
    /// From a validated scene (directions nonzero, values finite).
    pub fn from_scene(scene: &Scene, mode: EmitterMode) -> Self {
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
        let emitters = match mode {
            EmitterMode::Sampled => shade_emitters(&Emitters::from_scene(scene)),
            EmitterMode::SeenByRays => Vec::new(),
        };
        let params = ShadeParams {
            sky_zenith,
            light_count: lights.len() as u32,
            sky_horizon,
            sky_gradient,
            emitter_count: emitters.len() as u32,
            emitters_sampled: u32::from(mode == EmitterMode::Sampled),
            pad: [0; 2],
        };
        Self {
            materials,
            lights,
            emitters,
            params,
        }
    }
}

/// The kernel's emitter list: corners and edges in f32, the pick CDF
/// normalised so the last entry is exactly 1 (a u in [0, 1) always finds one).
fn shade_emitters(emitters: &Emitters) -> Vec<ShadeEmitter> {
    let total = emitters.total();
    let mut summed = 0.0;
    let count = emitters.triangles.len();
    emitters
        .triangles
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let probability = weight(t.radiance) * t.area / total;
            summed += probability;
            // Wound to face the emitting side (see EmissiveTriangle).
            let [a, b, c] = t.corners;
            ShadeEmitter {
                corner: a.map(|v| v as f32),
                cdf: if i + 1 == count { 1.0 } else { summed as f32 },
                edge1: sub(b, a).map(|v| v as f32),
                probability: probability as f32,
                edge2: sub(c, a).map(|v| v as f32),
                pad0: 0,
                radiance: t.radiance,
                pad1: 0,
            }
        })
        .collect()
}
