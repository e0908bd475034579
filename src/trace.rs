//! Host side of kernels/trace.wgsl: the probe grid, the per-update ray
//! rotation drawn from a seeded generator, and the kernel's parameters.

use crate::reference::encode::Encoding;
use crate::reference::sfib::Mat3;
use bytemuck::{Pod, Zeroable};

/// A regular grid of probes: probe (x, y, z) sits at origin + spacing * (x, y, z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeGrid {
    pub origin: [f32; 3],
    pub spacing: [f32; 3],
    pub counts: [u32; 3],
}

impl ProbeGrid {
    pub fn probe_count(&self) -> u32 {
        self.counts.iter().product()
    }
}

/// How probes trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSettings {
    pub rays_per_probe: u32,
    /// The first rays of each probe that stay unrotated (DESIGN: 32).
    pub fixed_rays: u32,
    /// Misses report this distance; hits beyond it are misses.
    pub max_distance: f32,
    pub encoding: Encoding,
    /// Backface hits store -backface_scale * t (the reference SDK: 0.2).
    pub backface_scale: f32,
}

impl Default for TraceSettings {
    fn default() -> Self {
        Self {
            rays_per_probe: 256,
            fixed_rays: 32,
            max_distance: 1e4,
            encoding: Encoding::F32,
            backface_scale: 0.2,
        }
    }
}

/// 112 bytes, as `TraceParams` in trace.wgsl (a uniform).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct TraceParams {
    /// Columns of the rotation, each padded to 16 bytes.
    pub rotation: [[f32; 4]; 3],
    pub origin: [f32; 3],
    pub rays_per_probe: u32,
    pub spacing: [f32; 3],
    pub fixed_rays: u32,
    pub counts: [u32; 3],
    pub max_distance: f32,
    pub backface_scale: f32,
    pub pad: [u32; 3],
}

impl TraceParams {
    pub fn new(grid: &ProbeGrid, settings: &TraceSettings, rotation: &Mat3) -> Self {
        Self {
            rotation: rotation.map(|c| [c[0], c[1], c[2], 0.0]),
            origin: grid.origin,
            rays_per_probe: settings.rays_per_probe,
            spacing: grid.spacing,
            fixed_rays: settings.fixed_rays,
            counts: grid.counts,
            max_distance: settings.max_distance,
            backface_scale: settings.backface_scale,
            pad: [0; 3],
        }
    }

    pub fn rotation(&self) -> Mat3 {
        self.rotation.map(|c| [c[0], c[1], c[2]])
    }
}

/// The encoding's id in lib/encode.wgsl (the RAY_ENCODING override).
pub fn encoding_id(encoding: Encoding) -> u32 {
    match encoding {
        Encoding::F32 => 0,
        Encoding::F16 => 1,
        Encoding::R11G11B10F => 2,
        Encoding::Rgb9e5 => 3,
    }
}

/// u32 words per ray in the ray buffer: the radiance, then the distance.
pub fn ray_stride(encoding: Encoding) -> usize {
    encoding.words() + 1
}

/// SplitMix64: a tiny, well-mixed generator, so runs are reproducible
/// from a seed without an RNG dependency.
fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The rotation of update `update` for a run seeded with `seed`: uniform
/// over rotations (Shoemake's quaternion from three uniforms).
pub fn ray_rotation(seed: u64, update: u64) -> Mat3 {
    let mut state = seed ^ update.wrapping_mul(0xd1b5_4a32_d192_ed03);
    let mut uniform = || (splitmix(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
    let (u1, u2, u3) = (uniform(), uniform(), uniform());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let [x, y, z, w] = [
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
        b * (tau * u3).cos(),
    ];
    let m = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + w * z),
            2.0 * (x * z - w * y),
        ],
        [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ],
        [
            2.0 * (x * z + w * y),
            2.0 * (y * z - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    m.map(|c| c.map(|v| v as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_are_orthonormal_reproducible_and_vary() {
        let r = ray_rotation(7, 3);
        assert_eq!(r, ray_rotation(7, 3));
        assert_ne!(r, ray_rotation(7, 4));
        for i in 0..3 {
            for j in 0..3 {
                let d: f32 = (0..3).map(|k| r[i][k] * r[j][k]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn params_match_the_wgsl_layout() {
        assert_eq!(std::mem::size_of::<TraceParams>(), 112);
    }
}
