//! Twin of kernels/blend.wgsl: the same per-texel sums in the same ray
//! order, the same hysteresis and border copies.

use super::budget::{
    hysteresis_for_rays, probe_ray_span, ray_slot_word, rays_over_mean, resting,
    rotated_rays_and_mean,
};
use super::math::{mix, V3};
use super::{octahedral, sfib};
use crate::encoding::Encoding;
use crate::volume::{distance_words, VolumeParams};
use crate::volume::{PROBE_INACTIVE, PROBE_REACTIVATED};
use num_traits::Float;
use std::f32::consts::PI;

/// Ray `ray` of the probe whose rays are `span`: direction, signed
/// distance, radiance, usable.
fn ray(params: &VolumeParams, rays: &[u32], span: [u32; 2], ray: u32) -> (V3, f32, V3, bool) {
    let encoding = params.ray_encoding();
    let stride = encoding.words() + 1;
    let base = ray_slot_word(params, span[0] + ray, stride);
    let radiance = encoding.decode(&rays[base..base + stride - 1]);
    let distance = f32::from_bits(rays[base + stride - 1]);
    let direction = sfib::probe_ray_direction(ray, span[1], params.fixed_rays, &params.rotation());
    let valid = radiance.iter().all(|c| c.is_finite()) && distance.is_finite();
    (direction, distance, radiance, valid)
}

/// As `border_source` in blend.wgsl.
pub fn border_source(t: [u32; 2], res: u32) -> [u32; 2] {
    let last = res + 1;
    let edge = |c: u32| c == 0 || c == last;
    if edge(t[0]) && edge(t[1]) {
        return [
            if t[0] == 0 { res } else { 1 },
            if t[1] == 0 { res } else { 1 },
        ];
    }
    if edge(t[1]) {
        [last - t[0], if t[1] == 0 { 1 } else { res }]
    } else if edge(t[0]) {
        [if t[0] == 0 { 1 } else { res }, last - t[1]]
    } else {
        t
    }
}

/// As `probe_restarts` in blend.wgsl.
fn restarts(params: &VolumeParams, probes: &[[f32; 4]], probe: u32) -> bool {
    params.first_update != 0
        || params.probe_restarted(probe)
        || probes
            .get(probe as usize)
            .is_some_and(|d| d[3] == PROBE_REACTIVATED)
}

/// As `probe_skipped`: inactive probes keep their maps.
fn skipped(probes: &[[f32; 4]], probe: u32) -> bool {
    probes
        .get(probe as usize)
        .is_some_and(|d| d[3] == PROBE_INACTIVE)
}

/// As blend.wgsl: under a budget a probe with fewer rotated rays n than
/// the mean m steps only past the threshold times sqrt(m / n), and one at
/// rest never.
fn hysteresis_for(
    params: &VolumeParams,
    change: f32,
    restart: bool,
    rays: u32,
    resting: bool,
) -> f32 {
    let t = params.adaptive_threshold;
    let (n, m) = rotated_rays_and_mean(params, rays);
    let fewer = params.ray_budget != 0 && n < m;
    if restart {
        0.0
    } else if !resting && change > t && (!fewer || change * change * n > t * t * m) {
        hysteresis_for_rays(params, 0.5 * params.hysteresis, rays)
    } else {
        hysteresis_for_rays(params, params.hysteresis, rays)
    }
}

/// One interior texel's sums over the probe's rays: (weighted values, weight).
fn gather(
    params: &VolumeParams,
    rays: &[u32],
    probe: u32,
    direction: V3,
    irradiance: bool,
) -> [f32; 4] {
    gather_in::<f32>(params, rays, probe, direction, irradiance)
}

/// The same sums in any float type: in f64 they measure the f32 rounding.
fn gather_in<F: Float>(
    params: &VolumeParams,
    rays: &[u32],
    probe: u32,
    direction: V3,
    irradiance: bool,
) -> [F; 4] {
    let k = |x: f32| F::from(x).unwrap_or_else(F::nan);
    let mut acc = [F::zero(); 4];
    let span = probe_ray_span(params, rays, probe);
    // As blend.wgsl: the rotated rays only (the fixed ones repeat).
    for i in params.fixed_rays.min(span[1])..span[1] {
        let (omega, distance, radiance, valid) = ray(params, rays, span, i);
        let cosine = (k(direction[0]) * k(omega[0])
            + k(direction[1]) * k(omega[1])
            + k(direction[2]) * k(omega[2]))
        .max(F::zero());
        if !valid || cosine == F::zero() {
            continue;
        }
        if irradiance {
            if distance >= 0.0 {
                for c in 0..3 {
                    acc[c] = acc[c] + k(radiance[c]) * cosine;
                }
                acc[3] = acc[3] + cosine;
            }
        } else {
            let w = cosine.powf(k(params.distance_exponent));
            let t = k(distance.abs().min(params.distance_clamp));
            acc[0] = acc[0] + w * t;
            acc[1] = acc[1] + w * t * t;
            acc[3] = acc[3] + w;
        }
    }
    acc
}

/// The fresh value of interior texel `texel` (before the perceptual
/// encoding and hysteresis): irradiance (pi sum(cos L) / sum(cos)) or the
/// distance moments (mean, mean square), in f32 and in f64, for measuring
/// the f32 twin's error. None when no ray reaches the texel.
pub fn fresh_texel(
    params: &VolumeParams,
    rays: &[u32],
    probe: u32,
    texel: [u32; 2],
    irradiance: bool,
) -> Option<([f32; 3], [f64; 3])> {
    let res = if irradiance {
        params.irradiance_res
    } else {
        params.distance_res
    };
    let direction = octahedral::texel_direction(texel, res);
    let a32 = gather_in::<f32>(params, rays, probe, direction, irradiance);
    let a64 = gather_in::<f64>(params, rays, probe, direction, irradiance);
    if a32[3] <= 0.0 || a64[3] <= 0.0 {
        return None;
    }
    let scale = if irradiance {
        (PI, std::f64::consts::PI)
    } else {
        (1.0, 1.0)
    };
    Some((
        std::array::from_fn(|c| scale.0 * a32[c] / a32[3]),
        std::array::from_fn(|c| scale.1 * a64[c] / a64[3]),
    ))
}

/// Rec. 709 luminance weights (blend.wgsl LUMINANCE).
const LUMINANCE: V3 = [0.2126, 0.7152, 0.0722];

/// blend.wgsl's `update_variability`: the probe's fresh mean luminance over
/// `luminance` (texels in row order; None where no ray reached one) folded
/// into its statistics (mean, variance, the irradiance's updates since it
/// started over, the statistics' updates), at the hysteresis of a probe
/// with `rays` rays.
pub fn update_variability(
    params: &VolumeParams,
    stats: [f32; 4],
    luminance: &[Option<f32>],
    restart: bool,
    rays: u32,
) -> [f32; 4] {
    let (mut sum, mut count) = (0.0f32, 0u32);
    // As the kernel's marker test (l >= 0): NaN and negatives count as no ray.
    for l in luminance.iter().flatten().filter(|l| **l >= 0.0) {
        sum += l;
        count += 1;
    }
    let mut s = if restart { [0.0; 4] } else { stats };
    if count == 0 {
        return s;
    }
    let x = sum / count as f32;
    let warm = s[2] + 1.0;
    if s[3] == 0.0 {
        s = [x, 0.0, warm, 1.0];
    } else {
        let h = hysteresis_for_rays(params, params.hysteresis, rays);
        let alpha = 1.0 - h;
        let d = x - s[0];
        let mean = s[0] + alpha * d;
        let mean = if mean < 7.888_609e-31 { 0.0 } else { mean };
        s = [mean, h * (s[1] + alpha * d * d), warm, s[3] + 1.0];
    }
    s
}

/// As `warm_up` in blend.wgsl: under a budget at most k / (k + n / m), k
/// the irradiance's updates since it started over (the statistics' z).
fn warm_up(params: &VolumeParams, h: f32, updates: f32, rays: u32) -> f32 {
    if params.ray_budget == 0 {
        h
    } else if updates <= 0.0 {
        0.0
    } else {
        h.min(updates / (updates + rays_over_mean(params, rays)))
    }
}

/// Blend the irradiance atlas (in place) from the ray buffer.
/// `probes`: each probe's offset and state (empty: all active).
/// `variability`: each probe's statistics (blend.wgsl, binding 19), updated
/// in place; empty: not tracked (and under a budget no warm-up, which
/// reads them).
pub fn blend_irradiance(
    params: &VolumeParams,
    rays: &[u32],
    probes: &[[f32; 4]],
    atlas: &mut [u32],
    variability: &mut [[f32; 4]],
) {
    let res = params.irradiance_res;
    let encoding = params.irradiance_encoding();
    let words = encoding.words();
    for probe in 0..params.probe_count() {
        if skipped(probes, probe) {
            continue;
        }
        let restart = restarts(params, probes, probe);
        let count = probe_ray_span(params, rays, probe)[1];
        // Untracked (empty): no warm-up, the hysteresis rule alone.
        let warm = variability
            .get(probe as usize)
            .map_or(f32::INFINITY, |s| s[2]);
        let at_rest = variability
            .get(probe as usize)
            .is_some_and(|s| resting(params, s[3]));
        let tile = res + 2;
        let mut values = vec![[0.0f32; 3]; (tile * tile) as usize];
        let mut luminance = Vec::with_capacity((res * res) as usize);
        for y in 1..=res {
            for x in 1..=res {
                let direction = octahedral::texel_direction([x - 1, y - 1], res);
                let acc = gather(params, rays, probe, direction, true);
                luminance.push((acc[3] > 0.0).then(|| {
                    (0..3)
                        .map(|c| PI * acc[c] / acc[3] * LUMINANCE[c])
                        .sum::<f32>()
                }));
                let index = params.atlas_texel(probe, res, [x, y]) as usize * words;
                let previous = encoding.decode(&atlas[index..index + words]);
                let mut value = previous;
                if acc[3] > 0.0 {
                    let fresh_linear: V3 = std::array::from_fn(|c| PI * acc[c] / acc[3]);
                    let fresh = fresh_linear.map(|e| e.powf(1.0 / params.gamma));
                    let change = (0..3)
                        .map(|c| (fresh[c] - previous[c]).abs())
                        .fold(0.0, f32::max);
                    let peak = previous[0].max(previous[1].max(previous[2])).max(1e-4);
                    let h = hysteresis_for(params, change / peak, restart, count, at_rest);
                    let h = warm_up(params, h, warm, count);
                    // Linear mix (blend.wgsl says why).
                    value = std::array::from_fn(|c| {
                        let previous_linear = previous[c].max(0.0).powf(params.gamma);
                        let mixed = mix(fresh_linear[c], previous_linear, h);
                        let mixed = if mixed < 7.888_609e-31 { 0.0 } else { mixed };
                        mixed.powf(1.0 / params.gamma)
                    });
                } else if restart {
                    value = [0.0; 3];
                }
                values[(y * tile + x) as usize] = value;
            }
        }
        if let Some(stats) = variability.get_mut(probe as usize) {
            *stats = update_variability(params, *stats, &luminance, restart, count);
        }
        for y in 0..tile {
            for x in 0..tile {
                let [sx, sy] = border_source([x, y], res);
                let out = encoding.encode(values[(sy * tile + sx) as usize]);
                let index = params.atlas_texel(probe, res, [x, y]) as usize * words;
                atlas[index..index + words].copy_from_slice(&out[..words]);
            }
        }
    }
}

/// Blend the distance atlas (in place) from the ray buffer.
/// `probes`: each probe's offset and state (empty: all active).
pub fn blend_distance(params: &VolumeParams, rays: &[u32], probes: &[[f32; 4]], atlas: &mut [u32]) {
    let res = params.distance_res;
    let encoding = params.distance_encoding();
    let words = distance_words(encoding);
    let read = |atlas: &[u32], index: usize| -> [f32; 2] {
        if encoding == Encoding::F32 {
            [
                f32::from_bits(atlas[index]),
                f32::from_bits(atlas[index + 1]),
            ]
        } else {
            [
                super::encode::f16_to_f32(atlas[index] & 0xffff),
                super::encode::f16_to_f32(atlas[index] >> 16),
            ]
        }
    };
    for probe in 0..params.probe_count() {
        if skipped(probes, probe) {
            continue;
        }
        let restart = restarts(params, probes, probe);
        let count = probe_ray_span(params, rays, probe)[1];
        let tile = res + 2;
        let mut values = vec![[0.0f32; 2]; (tile * tile) as usize];
        for y in 1..=res {
            for x in 1..=res {
                let direction = octahedral::texel_direction([x - 1, y - 1], res);
                let acc = gather(params, rays, probe, direction, false);
                let index = params.atlas_texel(probe, res, [x, y]) as usize * words;
                let previous = read(atlas, index);
                let mut value = previous;
                if acc[3] > 0.0 {
                    let h = hysteresis_for(params, 0.0, restart, count, false);
                    value = [
                        mix(acc[0] / acc[3], previous[0], h),
                        mix(acc[1] / acc[3], previous[1], h),
                    ];
                } else if restart {
                    value = [
                        params.distance_clamp,
                        params.distance_clamp * params.distance_clamp,
                    ];
                }
                values[(y * tile + x) as usize] = value;
            }
        }
        for y in 0..tile {
            for x in 0..tile {
                let [sx, sy] = border_source([x, y], res);
                let v = values[(sy * tile + sx) as usize];
                let index = params.atlas_texel(probe, res, [x, y]) as usize * words;
                if encoding == Encoding::F32 {
                    atlas[index] = v[0].to_bits();
                    atlas[index + 1] = v[1].to_bits();
                } else {
                    let h = |x: f32| super::encode::f16_bits(x.clamp(0.0, super::encode::F16_MAX));
                    atlas[index] = h(v[0]) | h(v[1]) << 16;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::volume::{ray_rotation, ProbeGrid, VolumeSettings};

    /// One probe at the origin.
    const ONE_PROBE: ProbeGrid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0; 3],
        counts: [1, 1, 1],
    };

    fn dot(a: V3, b: V3) -> f32 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    fn one_probe(value: f32) -> (VolumeParams, Vec<u32>) {
        let settings = VolumeSettings {
            rays_per_probe: 64,
            ..Default::default()
        };
        let params = VolumeParams::new(&ONE_PROBE, &settings, &ray_rotation(5, 0));
        let rays = (0..64)
            .flat_map(|_| {
                [
                    value.to_bits(),
                    value.to_bits(),
                    value.to_bits(),
                    1.0f32.to_bits(),
                ]
            })
            .collect();
        (params, rays)
    }

    /// The worst interior texel's error, and the peak irradiance, of the
    /// mean map of `updates` rotated updates (the first 10% left out) of
    /// one probe with `rotated` rotated rays (and the 32 fixed ones
    /// relocation traces, when `fixed`) under a sun-like cap of radiance
    /// (1 where a direction's z > 0.8, 0 elsewhere), against the cap's
    /// irradiance at each texel's direction, integrated over 2^18
    /// spherical-Fibonacci directions.
    fn cap_error(rotated: u32, fixed: bool, hysteresis: f32, updates: u64) -> (f64, f64) {
        let mut settings = VolumeSettings {
            fixed_rays: 32,
            relocation: fixed,
            hysteresis,
            gamma: 1.0,
            adaptive_threshold: f32::INFINITY,
            ..Default::default()
        };
        // Relocation reads (so traces) the fixed rays.
        let count = rotated + settings.traced_fixed_rays();
        settings.rays_per_probe = count;
        let cap = |d: V3| if d[2] > 0.8 { 1.0f32 } else { 0.0 };
        let res = settings.irradiance_res;
        let (w, h) = VolumeParams::new(&ONE_PROBE, &settings, &ray_rotation(9, 0)).atlas_size(res);
        let mut atlas = vec![0u32; (w * h * 3) as usize];
        let texels: Vec<[u32; 2]> = (1..=res)
            .flat_map(|y| (1..=res).map(move |x| [x, y]))
            .collect();
        let mut sums = vec![0.0f64; texels.len()];
        let first = updates / 10;
        for update in 0..updates {
            let mut params = VolumeParams::new(&ONE_PROBE, &settings, &ray_rotation(9, update));
            params.first_update = u32::from(update == 0);
            let rays: Vec<u32> = (0..count)
                .flat_map(|i| {
                    let d =
                        sfib::probe_ray_direction(i, count, params.fixed_rays, &params.rotation());
                    let l = cap(d).to_bits();
                    [l, l, l, 1.0f32.to_bits()]
                })
                .collect();
            blend_irradiance(&params, &rays, &[], &mut atlas, &mut []);
            if update >= first {
                for (sum, &t) in sums.iter_mut().zip(&texels) {
                    let i = params.atlas_texel(0, res, t) as usize * 3;
                    *sum += f64::from(f32::from_bits(atlas[i]));
                }
            }
        }
        let m = 1u32 << 18;
        let dirs: Vec<V3> = (0..m).map(|i| sfib::direction(i, m)).collect();
        let (mut worst, mut peak) = (0.0f64, 0.0f64);
        for (sum, &t) in sums.iter().zip(&texels) {
            let d = octahedral::texel_direction([t[0] - 1, t[1] - 1], res);
            let exact: f64 = dirs
                .iter()
                .map(|&o| f64::from(cap(o)) * f64::from(dot(d, o).max(0.0)))
                .sum::<f64>()
                * 4.0
                * std::f64::consts::PI
                / f64::from(m);
            let mean = sum / (updates - first) as f64;
            worst = worst.max((mean - exact).abs());
            peak = peak.max(exact);
        }
        println!("worst texel error {worst:.4} of a peak irradiance {peak:.4}");
        (worst, peak)
    }

    /// 32 rotated rays over 2000 updates read the cap to 3% of the peak
    /// (measured: 0.0058 of 1.066). The fixed rays point the same way every
    /// update, so blended (as they were) their quadrature error stays in
    /// the mean whatever the updates: 0.062, and this fails.
    #[test]
    fn a_bright_cap_averages_to_its_irradiance_with_the_fixed_rays_left_out() {
        let (worst, peak) = cap_error(32, true, 0.9, 2000);
        assert!(
            worst < 0.03 * peak,
            "worst texel error {worst} against a peak of {peak}"
        );
    }

    /// 4 rotated rays an update, half the floor of 8 that eval's resting
    /// probes trace: a texel's hemisphere holds about 2, and the cap (10%
    /// of the sphere) meets one ray in about 2.5 updates. Each update's ratio pi sum(cos
    /// L) / sum(cos) could be biased at so few rays (one grazing ray that
    /// meets the cap weighs as much as two that miss it), but under the
    /// rotations the mean still reads the cap within 3% of its peak
    /// (measured: 0.0138 of 1.066; weighing each texel's update by its
    /// sum(cos) over the mean's read 0.0132, so the blend keeps its rule).
    #[test]
    fn four_rays_an_update_average_to_the_caps_irradiance() {
        let (worst, peak) = cap_error(4, false, 0.99, 20000);
        assert!(
            worst < 0.03 * peak,
            "worst texel error {worst} against a peak of {peak}"
        );
    }

    #[test]
    fn ten_thousand_updates_neither_drift_nor_stall_in_denormals() {
        let (mut params, lit) = one_probe(2.0);
        let (_, dark) = one_probe(0.0);
        let mut atlas = vec![0u32; 8 * 8 * 3];
        blend_irradiance(&params, &lit, &[], &mut atlas, &mut []);
        let settled = f32::from_bits(atlas[3 * 9]);
        params.first_update = 0;
        let mut off = atlas.clone();
        for _ in 0..10_000 {
            blend_irradiance(&params, &lit, &[], &mut atlas, &mut []);
            blend_irradiance(&params, &dark, &[], &mut off, &mut []);
        }
        let target = (PI * 2.0f32).powf(0.2);
        for w in atlas.chunks(3) {
            let v = f32::from_bits(w[0]);
            assert!(
                (v - target).abs() <= 64.0 * f32::EPSILON * target,
                "drifted to {v} from {settled}"
            );
        }
        assert!(
            off.iter().all(|w| *w == 0),
            "a dark probe decays to exactly 0"
        );
    }

    #[test]
    fn border_copies_mirror_edges_and_swap_corners() {
        let res = 6;
        assert_eq!(border_source([0, 0], res), [6, 6]);
        assert_eq!(border_source([7, 0], res), [1, 6]);
        assert_eq!(border_source([0, 7], res), [6, 1]);
        assert_eq!(border_source([7, 7], res), [1, 1]);
        assert_eq!(border_source([2, 0], res), [5, 1]);
        assert_eq!(border_source([2, 7], res), [5, 6]);
        assert_eq!(border_source([0, 3], res), [1, 4]);
        assert_eq!(border_source([7, 3], res), [6, 4]);
        assert_eq!(border_source([3, 3], res), [3, 3]);
    }

    #[test]
    fn a_border_texel_looks_where_its_source_looks() {
        // Continuity of the octahedral map across the square's edge: the
        // direction just outside the tile is close to its source's.
        let res = 14;
        for t in 0..res + 2 {
            for b in [[t, 0], [t, res + 1], [0, t], [res + 1, t]] {
                let [sx, sy] = border_source(b, res);
                let uv_out = b.map(|c| (2 * c as i32 - 1) as f32 / res as f32 - 1.0);
                let folded = uv_out.map(|c| c.clamp(-1.0, 1.0));
                let d = octahedral::decode(folded);
                let s = octahedral::texel_direction([sx - 1, sy - 1], res);
                assert!(dot(d, s) > 0.97, "{b:?} -> {sx},{sy}");
            }
        }
    }
    /// The interior texels' mean over updates 50.. of one probe whose rays
    /// each read 10.5 with probability 1/20 and 0.5 otherwise (mean 1,
    /// skewed right like a rare bright hit), less the true pi, relative,
    /// with its 95% interval from the means of 20 batches of updates (a
    /// batch spans ~1000 updates; at h 0.8 updates 50 apart are
    /// independent). 256 rays at gamma 1 give each texel ~23% noise.
    fn bias_on_skewed_noise(adaptive_threshold: f32) -> (f64, f64) {
        let settings = VolumeSettings {
            rays_per_probe: 256,
            hysteresis: 0.8,
            gamma: 1.0,
            adaptive_threshold,
            ..Default::default()
        };
        let mut state = 12345u64;
        let mut bright = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 40).is_multiple_of(20)
        };
        let mut atlas = vec![0u32; 8 * 8 * 3];
        let mut means = Vec::new();
        for update in 0..20_050 {
            let mut params = VolumeParams::new(&ONE_PROBE, &settings, &ray_rotation(7, update));
            params.first_update = u32::from(update == 0);
            let rays: Vec<u32> = (0..settings.rays_per_probe)
                .flat_map(|_| {
                    let v = if bright() { 10.5f32 } else { 0.5 };
                    [v.to_bits(), v.to_bits(), v.to_bits(), 1.0f32.to_bits()]
                })
                .collect();
            blend_irradiance(&params, &rays, &[], &mut atlas, &mut []);
            if update >= 50 {
                let interior = (1..7).flat_map(|y| (1..7).map(move |x| 3 * (y * 8 + x)));
                let sum: f64 = interior.map(|i| f64::from(f32::from_bits(atlas[i]))).sum();
                means.push(sum / 36.0 / std::f64::consts::PI - 1.0);
            }
        }
        let batches: Vec<f64> = means
            .chunks(means.len() / 20)
            .map(|c| c.iter().sum::<f64>() / c.len() as f64)
            .collect();
        let n = batches.len() as f64;
        let mean = batches.iter().sum::<f64>() / n;
        let var = batches.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / (n - 1.0);
        // t(0.975, 19 degrees of freedom) = 2.09.
        (mean, 2.09 * (var / n).sqrt())
    }

    #[test]
    fn the_blend_is_unbiased_on_skewed_noise_but_its_adaptive_step_reads_high() {
        // Without the step the map is a fixed linear filter of the fresh
        // values: unbiased (measured -0.0001 +- 0.0016).
        let (off, interval) = bias_on_skewed_noise(f32::INFINITY);
        eprintln!("step off: {off:+.4} +- {interval:.4}");
        assert!(
            off.abs() <= interval,
            "step off: {off:+.4} +- {interval:.4}"
        );
        // Declared, not silenced: the step halves h where the fresh value
        // left the map by 25%, so it weighs the noise's large deviations
        // more, and a right-skewed noise's are upward (measured +0.0101 +-
        // 0.0016; kernels/README.md, "The adaptive step reads skewed noise
        // high"). Should a new rule remove this, update that section.
        let (on, interval) = bias_on_skewed_noise(0.25);
        eprintln!("step on: {on:+.4} +- {interval:.4}");
        assert!(
            on > 3.0 * interval && on < 0.03,
            "step on: {on:+.4} +- {interval:.4}"
        );
    }

    /// Under a budget (mean 32 rays) the adaptive step needs a change past
    /// the threshold times sqrt(m / n) when a probe has fewer rays n, and a
    /// probe at rest (2 windows at h 0.8: 10 updates untouched) never takes
    /// it (kernels/README.md, "The adaptive step at few rays").
    #[test]
    fn few_rays_step_later_and_a_probe_at_rest_never_steps() {
        let settings = VolumeSettings {
            rays_per_probe: 128,
            hysteresis: 0.8,
            ray_budget: Some(crate::volume::RayBudget {
                total: 32,
                min_rotated_rays: 8,
                age_priority: 0.5,
                event_reach: 0.0,
                light_reach: 0.0,
                rest_after_windows: 2.0,
            }),
            ..Default::default()
        };
        let p = VolumeParams::new(&ONE_PROBE, &settings, &ray_rotation(1, 0));
        let plain = |n| hysteresis_for_rays(&p, 0.8, n);
        let stepped = |n| hysteresis_for_rays(&p, 0.4, n);
        // 0.3 passes 0.25 at the mean, not 0.25 x sqrt(32 / 8) = 0.5 at 8.
        assert_eq!(hysteresis_for(&p, 0.3, false, 32, false), stepped(32));
        assert_eq!(hysteresis_for(&p, 0.3, false, 8, false), plain(8));
        assert_eq!(hysteresis_for(&p, 0.6, false, 8, false), stepped(8));
        // At rest: never, however large the change.
        assert_eq!(hysteresis_for(&p, 100.0, false, 8, true), plain(8));
        // 11 updates are 2.2 windows, 9 are 1.8 (10 would sit on the f32 edge).
        assert!(resting(&p, 11.0) && !resting(&p, 9.0) && !resting(&p, 0.0));
        let fixed = VolumeParams::new(
            &ONE_PROBE,
            &VolumeSettings {
                ray_budget: None,
                ..settings
            },
            &ray_rotation(1, 0),
        );
        assert!(!resting(&fixed, 1e6), "no budget, no rest");
    }
}
