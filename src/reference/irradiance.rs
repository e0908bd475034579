//! Twin of kernels/lib/irradiance.wgsl: the sampling function over the
//! same atlas words.

use super::math::{mix, V3};
use super::octahedral;
use crate::encoding::Encoding;
use crate::volume::{distance_words, VolumeParams};
use num_traits::Float;

/// The maps a sampling call reads, as the GPU holds them.
#[derive(Clone, Copy, Debug)]
pub struct Maps<'a> {
    pub params: &'a VolumeParams,
    pub irradiance: &'a [u32],
    pub distance: &'a [u32],
    /// Per probe (storage slot): relocation offset (xyz) and state (w, as
    /// in crate::volume). Empty: every probe active at its grid place.
    pub probes: &'a [[f32; 4]],
}

fn f16_pair(w: u32) -> [f32; 2] {
    [
        super::encode::f16_to_f32(w & 0xffff),
        super::encode::f16_to_f32(w >> 16),
    ]
}

impl Maps<'_> {
    /// The probe's offset and state ([0; 4] when the maps carry none).
    pub fn probe_data(&self, probe: u32) -> [f32; 4] {
        self.probes.get(probe as usize).copied().unwrap_or([0.0; 4])
    }

    /// As `ddgi_probe_active`.
    pub fn probe_active(&self, probe: u32) -> bool {
        self.probe_data(probe)[3] != crate::volume::PROBE_INACTIVE
    }

    /// As `ddgi_probe_position`: grid place plus relocation offset.
    pub fn probe_position(&self, probe: u32) -> [f32; 3] {
        let grid = self.params.probe_grid_position(probe);
        let data = self.probe_data(probe);
        std::array::from_fn(|k| grid[k] + data[k])
    }

    fn irradiance_texel(&self, probe: u32, t: [u32; 2]) -> V3 {
        let e = self.params.irradiance_encoding();
        let words = e.words();
        let base = self
            .params
            .atlas_texel(probe, self.params.irradiance_res, t) as usize
            * words;
        e.decode(&self.irradiance[base..base + words])
    }

    fn distance_texel(&self, probe: u32, t: [u32; 2]) -> [f32; 2] {
        let e = self.params.distance_encoding();
        let words = distance_words(e);
        let base = self.params.atlas_texel(probe, self.params.distance_res, t) as usize * words;
        if e == Encoding::F32 {
            [
                f32::from_bits(self.distance[base]),
                f32::from_bits(self.distance[base + 1]),
            ]
        } else {
            f16_pair(self.distance[base])
        }
    }
}

/// WGSL's mix(a, b, t) = a * (1 - t) + b * t, per component.
fn mix3(a: V3, b: V3, t: f32) -> V3 {
    std::array::from_fn(|k| mix(a[k], b[k], t))
}

fn tile_position(d: V3, res: u32) -> [f32; 2] {
    let uv = octahedral::encode(d);
    uv.map(|c| ((c * 0.5 + 0.5) * res as f32).clamp(0.0, res as f32) + 0.5)
}

fn bilinear<T: Copy>(
    p: [f32; 2],
    fetch: impl Fn([u32; 2]) -> T,
    lerp: impl Fn(T, T, f32) -> T,
) -> T {
    let i = p.map(|c| c.floor() as u32);
    let f = [p[0] - p[0].floor(), p[1] - p[1].floor()];
    let (a, b) = (fetch(i), fetch([i[0] + 1, i[1]]));
    let (c, e) = (fetch([i[0], i[1] + 1]), fetch([i[0] + 1, i[1] + 1]));
    lerp(lerp(a, b, f[0]), lerp(c, e, f[0]), f[1])
}

pub fn bilinear_irradiance(maps: &Maps, probe: u32, d: V3) -> V3 {
    let p = tile_position(d, maps.params.irradiance_res);
    bilinear(p, |t| maps.irradiance_texel(probe, t), mix3)
}

pub fn bilinear_distance(maps: &Maps, probe: u32, d: V3) -> [f32; 2] {
    let p = tile_position(d, maps.params.distance_res);
    bilinear(
        p,
        |t| maps.distance_texel(probe, t),
        |a, b, t| [mix(a[0], b[0], t), mix(a[1], b[1], t)],
    )
}

pub fn biased_position(params: &VolumeParams, p: V3, n: V3, v: V3) -> V3 {
    if params.bias_mode == 0 {
        let s = params.spacing;
        let min_spacing = s[0].min(s[1].min(s[2]));
        let scale = 0.75 * min_spacing * params.self_shadow_bias;
        std::array::from_fn(|k| p[k] + (0.2 * n[k] + 0.8 * v[k]) * scale)
    } else {
        std::array::from_fn(|k| p[k] + n[k] * params.normal_bias + v[k] * params.view_bias)
    }
}

/// Irradiance at p (unit normal n, unit view direction v), as the kernel.
pub fn irradiance(maps: &Maps, p: V3, n: V3, v: V3) -> V3 {
    irradiance_in::<f32>(maps, p, n, v)
}

/// The same in f64 (weights, sums, division and power; texel addressing
/// stays the f32 lookup): it measures the f32 twin's own rounding error.
pub fn irradiance_f64(maps: &Maps, p: V3, n: V3, v: V3) -> [f64; 3] {
    irradiance_in::<f64>(maps, p, n, v)
}

/// `x` (a literal or an f32 value) in the arithmetic type F.
fn k<F: Float, X: num_traits::ToPrimitive>(x: X) -> F {
    F::from(x).unwrap_or_else(F::nan)
}

fn irradiance_in<F: Float>(maps: &Maps, p: V3, n: V3, v: V3) -> [F; 3] {
    let params = maps.params;
    let f3 = |a: V3| a.map(k::<F, f32>);
    let (pf, nf, vf) = (f3(p), f3(n), f3(v));
    let (origin, spacing) = (f3(params.origin), f3(params.spacing));
    let biased: [F; 3] = if params.bias_mode == 0 {
        let min_spacing = spacing[0].min(spacing[1].min(spacing[2]));
        let scale = k::<F, _>(0.75) * min_spacing * k(params.self_shadow_bias);
        std::array::from_fn(|i| pf[i] + (k::<F, _>(0.2) * nf[i] + k::<F, _>(0.8) * vf[i]) * scale)
    } else {
        std::array::from_fn(|i| pf[i] + nf[i] * k(params.normal_bias) + vf[i] * k(params.view_bias))
    };
    let c = params.counts;
    let (zero, one) = (F::zero(), F::one());
    let last: [F; 3] = std::array::from_fn(|i| k((c[i] as i32 - 2).max(0)));
    let grid: [F; 3] = std::array::from_fn(|i| (biased[i] - origin[i]) / spacing[i]);
    let base: [F; 3] = std::array::from_fn(|i| grid[i].floor().max(zero).min(last[i]));
    let alpha: [F; 3] = std::array::from_fn(|i| (grid[i] - base[i]).max(zero).min(one));
    let length = |a: [F; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let (mut sum, mut weight_sum, mut plain_sum) = ([zero; 3], zero, [zero; 3]);
    for corner in 0..8u32 {
        let offset = [corner & 1, (corner >> 1) & 1, corner >> 2];
        let index: [u32; 3] =
            std::array::from_fn(|i| (base[i].to_u32().unwrap_or(0) + offset[i]).min(c[i] - 1));
        let probe = params.probe_slot(index);
        let relocated = maps.probe_data(probe);
        let probe_pos: [F; 3] =
            std::array::from_fn(|i| origin[i] + spacing[i] * k(index[i]) + k(relocated[i]));
        let tri: [F; 3] = std::array::from_fn(|i| {
            if offset[i] == 1 {
                alpha[i]
            } else {
                one - alpha[i]
            }
        });
        let trilinear = if maps.probe_active(probe) {
            tri[0] * tri[1] * tri[2]
        } else {
            zero
        };
        // As the kernel: a probe of zero weight adds exactly 0 (its maps
        // hold finite values), so its lookups are skipped.
        if trilinear == zero {
            continue;
        }
        let value = f3(bilinear_irradiance(maps, probe, n));
        for i in 0..3 {
            plain_sum[i] = plain_sum[i] + value[i] * trilinear;
        }
        let to_probe: [F; 3] = std::array::from_fn(|i| probe_pos[i] - pf[i]);
        let to_probe_len = length(to_probe);
        let mut weight = one;
        if to_probe_len > zero {
            let dir = to_probe.map(|x| x / to_probe_len);
            let wrap = (dir[0] * nf[0] + dir[1] * nf[1] + dir[2] * nf[2] + one) * k(0.5);
            weight = wrap * wrap + k(0.2);
        }
        let from_probe: [F; 3] = std::array::from_fn(|i| biased[i] - probe_pos[i]);
        let r = length(from_probe);
        if r > zero && params.visibility != 0 {
            // The map lookup direction, in f32 like the kernel's.
            let d = from_probe.map(|x| (x / r).to_f32().unwrap_or(0.0));
            let [mean, mean2] = bilinear_distance(maps, probe, d).map(k::<F, f32>);
            if r > mean {
                let variance = (mean2 - mean * mean).abs();
                let excess = r - mean;
                let chebyshev = variance / (variance + excess * excess).max(k(1e-30));
                weight = weight * (chebyshev * chebyshev * chebyshev).max(k(0.05));
            }
        }
        if weight < k(0.2) {
            weight = weight * weight * weight * k(25.0);
        }
        let weight = weight.max(k(1e-6)) * trilinear;
        for i in 0..3 {
            sum[i] = sum[i] + value[i] * weight;
        }
        weight_sum = weight_sum + weight;
    }
    let encoded = if weight_sum > k(1e-20) {
        sum.map(|s| s / weight_sum)
    } else {
        plain_sum
    };
    encoded.map(|e| e.max(zero).powf(k(params.gamma)))
}

/// As `ddgi_cascade_weight`: this volume's share at p among cascades.
pub fn cascade_weight(params: &VolumeParams, p: V3) -> f32 {
    if params.cascade_band <= 0.0 {
        return 1.0;
    }
    let inside = (0..3)
        .map(|k| {
            let g = (p[k] - params.origin[k]) / params.spacing[k];
            g.min((params.counts[k] - 1) as f32 - g)
        })
        .fold(f32::INFINITY, f32::min);
    (inside / params.cascade_band).clamp(0.0, 1.0)
}
