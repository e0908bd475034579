//! Conformance of kernels/blend.wgsl (blend and borders) against
//! src/reference/blend.rs, on synthetic ray buffers with hard rays in them.

use super::trace::empty_maps;
use super::{as_f32, u32_bytes, Gpu, Io, Lcg};
use crate::compare::{check_finite, code_step, compare_f32, Check, Tolerance};
use ddgi::backend::{groups_2d, Backend, BufferKind};
use ddgi::reference::blend as twin;
use ddgi::reference::budget as budget_twin;
use ddgi::encoding::Encoding;
use ddgi::volume::{PROBE_INACTIVE, PROBE_REACTIVATED};
use ddgi::volume::{ray_rotation, ProbeGrid, VolumeParams, VolumeSettings};

cases! {
    blend_irradiance: kernel(ddgi::kernels::blend::blend_irradiance) => |gpu| blend(gpu, false);
    blend_distance: kernel(ddgi::kernels::blend::blend_distance) => |gpu| blend(gpu, true);
}

/// Each texel sums ~100 weighted rays in the same order on both sides, but
/// the GPU may fuse each product-add (1 ULP apiece, mostly cancelling),
/// then pow (Vulkan: inherited from exp2/log2, a few ULP) and the
/// hysteresis mix: 64 ULP, or 2^-20 of the map's peak for small values.
fn map_tolerance(peak: f32) -> Tolerance {
    Tolerance {
        ulp: 64,
        abs: peak * 9.536_743e-7,
        reason: "ray sums with possible fma, then pow and mix",
    }
}

/// Distance weights are cos^50: pow is exp2(50 log2 cos), and the 3 ULP
/// that Vulkan and GL allow log2 grow 50-fold, so weights carry up to ~150
/// ULP of relative error (GL shows ~70); their weighted means inherit it.
fn distance_tolerance(peak: f32) -> Tolerance {
    Tolerance {
        ulp: 256,
        abs: peak * 9.536_743e-7,
        reason: "cos^50 weights: pow's log2 error times the exponent",
    }
}

/// Each texel's ray sums have ~200 terms: in f32 each partial sum rounds
/// (relative error up to R epsilon in the worst case for each of the two
/// sums), so the ratio may be off by 2 R = 400 ULP against f64.
fn f32_vs_f64(params: &VolumeParams, rays: &[u32], distance_map: bool) -> Check {
    let res = if distance_map {
        params.distance_res
    } else {
        params.irradiance_res
    };
    let (mut single, mut double) = (Vec::new(), Vec::new());
    for probe in 0..params.probe_count() {
        for y in 0..res {
            for x in 0..res {
                if let Some((a, b)) = twin::fresh_texel(params, rays, probe, [x, y], !distance_map)
                {
                    single.extend(a);
                    double.extend(b.map(|v| v as f32));
                }
            }
        }
    }
    let peak = double.iter().copied().fold(0.0f32, f32::max);
    let tolerance = Tolerance {
        ulp: 400,
        abs: peak * 5.96e-8,
        reason: "2 R epsilon for R = 200-term f32 sums",
    };
    compare_f32(
        "f32 twin vs f64 twin, fresh texels",
        &single,
        &double,
        tolerance,
        |i| format!("value {i}"),
    )
}

fn params(encoding: Encoding, distance_encoding: Encoding, ray_encoding: Encoding) -> VolumeParams {
    let grid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0; 3],
        counts: [3, 2, 2],
    };
    // 200 rays: not a multiple of either tile's thread count, so the last
    // chunk of the workgroup cache is partial.
    let settings = VolumeSettings {
        rays_per_probe: 200,
        irradiance_encoding: encoding,
        distance_encoding,
        ray_encoding,
        hysteresis: 0.9,
        distance_clamp: Some(6.0),
        ..Default::default()
    };
    VolumeParams::new(&grid, &settings, &ray_rotation(3, 1))
}

/// Rays with radiance over a wide range, backfaces (negative distance),
/// distances past the maximum, NaN and Inf radiance and distances.
fn rays(params: &VolumeParams, rng: &mut Lcg, bright: f32) -> Vec<u32> {
    ray_slots(params, rng, bright, params.probe_count() * params.rays_per_probe)
}

/// The ray buffer under an adaptive budget: the twin's allocation for
/// these statistics and importances, then as many rays.
fn budgeted_rays(
    params: &VolumeParams,
    rng: &mut Lcg,
    bright: f32,
    probes: &[[f32; 4]],
    variability: &[[f32; 4]],
) -> Vec<u32> {
    let importance: Vec<f32> = (0..params.probe_count())
        .map(|_| 1.0 + rng.next_signed())
        .collect();
    let mut buffer = budget_twin::allocate_rays(params, probes, variability, &importance, &[]);
    let total = buffer[buffer.len() - 2];
    buffer.extend(ray_slots(params, rng, bright, total));
    buffer
}

fn ray_slots(params: &VolumeParams, rng: &mut Lcg, bright: f32, slots: u32) -> Vec<u32> {
    let encoding = params.ray_encoding();
    let mut out = Vec::new();
    for i in 0..slots {
        let mut radiance = [0, 1, 2].map(|_| bright * rng.next_signed().abs());
        let mut distance = 8.0 * rng.next_signed();
        match i % 97 {
            0 => radiance[1] = f32::NAN,
            1 => radiance[0] = f32::INFINITY,
            2 => distance = f32::NAN,
            3 => distance = 1e30,
            _ => {}
        }
        // NaN/Inf are encoded as the GPU's trace would (f32 keeps Inf).
        let mut words = if encoding == Encoding::F32 {
            radiance.map(f32::to_bits).to_vec()
        } else {
            encoding.encode(radiance)
        };
        words.push(distance.to_bits());
        out.extend(words);
    }
    out
}

fn decode_irradiance(params: &VolumeParams, words: &[u32]) -> Vec<f32> {
    let e = params.irradiance_encoding();
    words.chunks(e.words()).flat_map(|w| e.decode(w)).collect()
}

fn decode_distance(params: &VolumeParams, words: &[u32]) -> Vec<f32> {
    if params.distance_encoding() == Encoding::F32 {
        as_f32(words)
    } else {
        words
            .iter()
            .flat_map(|w| {
                [
                    ddgi::reference::encode::f16_to_f32(w & 0xffff),
                    ddgi::reference::encode::f16_to_f32(w >> 16),
                ]
            })
            .collect()
    }
}

fn io(
    params: &VolumeParams,
    rays: &[u32],
    probes: &[[f32; 4]],
    irradiance: &[u32],
    distance: &[u32],
    variability: &[[f32; 4]],
) -> Vec<(u32, Io)> {
    vec![
        (1, Io::Input(BufferKind::Storage, u32_bytes(rays))),
        (
            14,
            Io::Input(BufferKind::Uniform, bytemuck::bytes_of(params).to_vec()),
        ),
        (15, Io::InOut(u32_bytes(irradiance))),
        (16, Io::InOut(u32_bytes(distance))),
        (
            17,
            Io::Input(BufferKind::Storage, bytemuck::cast_slice(probes).to_vec()),
        ),
        (19, Io::InOut(bytemuck::cast_slice(variability).to_vec())),
    ]
}

fn stats(words: &[u32]) -> Vec<[f32; 4]> {
    bytemuck::pod_collect_to_vec(&u32_bytes(words))
}

/// f32's relative step at 64 ULP: the fresh luminance of a probe may differ
/// by this much between the GPU and the twin (map_tolerance's reasons).
const FRESH_RELATIVE: f32 = 64.0 * f32::EPSILON / 2.0;

/// blend_irradiance's probe statistics against the twin's. The mean is a
/// weighted mean of fresh luminances x, each off by at most d = FRESH_RELATIVE
/// x: 64 ULP. The variance sums weights (total <= 1) times (x - mean)^2,
/// whose error is at most 2 |x - mean| 2 d peak <= 4 d peak^2. The two
/// update counts (the irradiance's since it started over, the
/// statistics') are whole numbers: exact.
fn variability_checks(label: &str, got: &[[f32; 4]], want: &[[f32; 4]]) -> Vec<Check> {
    let column = |v: &[[f32; 4]], k: usize| v.iter().map(|s| s[k]).collect::<Vec<f32>>();
    let peak = want.iter().map(|s| s[0]).fold(0.0f32, f32::max);
    let d = FRESH_RELATIVE;
    let variance_abs = 4.0 * d * peak * peak;
    let probe = |i: usize| format!("probe {i}");
    vec![
        compare_f32(
            &format!("{label}: variability mean"),
            &column(got, 0),
            &column(want, 0),
            Tolerance {
                ulp: 64,
                abs: peak * 9.536_743e-7,
                reason: "a weighted mean of fresh luminances, each within 64 ULP",
            },
            probe,
        ),
        compare_f32(
            &format!("{label}: variability variance"),
            &column(got, 1),
            &column(want, 1),
            Tolerance {
                ulp: 64,
                abs: variance_abs,
                reason: "(x - mean)^2 terms: 4 x 64 ULP x peak^2",
            },
            probe,
        ),
        compare_f32(
            &format!("{label}: irradiance updates"),
            &column(got, 2),
            &column(want, 2),
            Tolerance::EXACT,
            probe,
        ),
        compare_f32(
            &format!("{label}: variability updates"),
            &column(got, 3),
            &column(want, 3),
            Tolerance::EXACT,
            probe,
        ),
    ]
}

/// Every fourth probe inactive (its maps must stay as they were) and the
/// next one just woken (hysteresis 0); the volume scrolled one cell along
/// x, so the probes that wrapped to the last column restart too.
fn probe_states(params: &mut VolumeParams) -> Vec<[f32; 4]> {
    params.scroll = [1, 0, 0];
    params.scroll_delta = [1, 0, 0];
    (0..params.probe_count())
        .map(|p| match p % 4 {
            1 => [0.0, 0.0, 0.0, PROBE_INACTIVE],
            2 => [0.0, 0.0, 0.0, PROBE_REACTIVATED],
            _ => [0.0; 4],
        })
        .collect()
}

pub(crate) fn blend<B: Backend>(
    gpu: &mut Gpu<'_, B>,
    distance_map: bool,
) -> Result<Vec<Check>, String> {
    let mut checks = Vec::new();
    let mut rng = Lcg::new(if distance_map { 8 } else { 7 });
    let cases: Vec<(Encoding, Encoding, Encoding, f32)> = if distance_map {
        vec![
            (Encoding::F32, Encoding::F32, Encoding::F32, 4.0),
            (Encoding::F32, Encoding::F16, Encoding::F32, 4.0),
        ]
    } else {
        let mut c: Vec<_> = Encoding::ALL
            .iter()
            .map(|e| (*e, Encoding::F32, Encoding::F32, 4.0))
            .collect();
        // Radiance 1e5 through R11G11B10F rays and map: saturates, no Inf.
        c.push((
            Encoding::R11G11B10F,
            Encoding::F32,
            Encoding::R11G11B10F,
            1e5,
        ));
        c
    };
    let res_of = |p: &VolumeParams| {
        if distance_map {
            p.distance_res
        } else {
            p.irradiance_res
        }
    };
    // Both blend variants: rays cached in workgroup memory, and read directly.
    let variants = cases.iter().flat_map(|c| [(*c, true), (*c, false)]);
    for ((encoding, distance_encoding, ray_encoding, bright), cache) in variants {
        let mut params = params(encoding, distance_encoding, ray_encoding);
        gpu.recompile(&[
            ("TILE", f64::from(res_of(&params) + 2)),
            ("CACHE_RAYS", f64::from(u8::from(cache))),
        ])?;
        let (mut irradiance, mut distance) = empty_maps(&params);
        let mut variability = vec![[0.0f32; 4]; params.probe_count() as usize];
        // A first update (hysteresis 0), then one that blends with it,
        // then one over probes in every state, then those states under an
        // adaptive budget: uneven ray counts (restarted probes get all 200,
        // inactive ones their 32 fixed rays), each blending its rotated
        // rays at h^((count - fixed) / (mean - fixed)); last, the same with
        // the untouched probes at rest (their floors, never a step).
        let steps = ["first update", "with hysteresis", "probe states", "ray budget", "at rest"];
        for step in steps {
            let first = step == "first update";
            params.first_update = u32::from(first);
            let budgeted = step == "ray budget" || step == "at rest";
            let probes = if step == "probe states" || budgeted {
                probe_states(&mut params)
            } else {
                vec![[0.0; 4]; params.probe_count() as usize]
            };
            let rays = if budgeted {
                params.ray_budget = 90 * params.probe_count();
                params.min_rotated_rays = 8;
                params.age_priority = 1.0;
                // Statistics a few updates old: past 0.01 windows.
                params.rest_after_windows = if step == "at rest" { 0.01 } else { f32::MAX };
                budgeted_rays(&params, &mut rng, bright, &probes, &variability)
            } else {
                rays(&params, &mut rng, bright)
            };
            let out = gpu.run_groups(
                &io(&params, &rays, &probes, &irradiance, &distance, &variability),
                groups_2d(params.probe_count()),
                1,
            )?;
            if distance_map {
                twin::blend_distance(&params, &rays, &probes, &mut distance);
            } else {
                twin::blend_irradiance(&params, &rays, &probes, &mut irradiance, &mut variability);
            }
            let label = format!("{encoding:?} map, {ray_encoding:?} rays, cache {cache}, {step}");
            let (got, want) = if distance_map {
                (
                    decode_distance(&params, &out[1]),
                    decode_distance(&params, &distance),
                )
            } else {
                (
                    decode_irradiance(&params, &out[0]),
                    decode_irradiance(&params, &irradiance),
                )
            };
            let peak = want.iter().copied().fold(0.0f32, f32::max);
            let tolerance = match (distance_map, distance_encoding) {
                (true, Encoding::F32) => distance_tolerance(peak),
                (true, e) => code_step(e, peak, map_tolerance(peak)),
                (false, _) => code_step(encoding, peak, map_tolerance(peak)),
            };
            checks.push(compare_f32(
                &format!("{label}: texels"),
                &got,
                &want,
                tolerance,
                |i| format!("texel word {i}"),
            ));
            checks.push(check_finite(
                &format!("{label}: finite despite NaN/Inf rays"),
                &got,
            ));
            if first && cache && encoding == Encoding::F32 && distance_encoding == Encoding::F32 {
                checks.push(f32_vs_f64(&params, &rays, distance_map));
            }
            // Continue from the GPU's own map so later steps compare one step each.
            if distance_map {
                distance = out[1].clone();
            } else {
                irradiance = out[0].clone();
                let got = stats(&out[2]);
                checks.extend(variability_checks(&label, &got, &variability));
                variability = got;
            }
        }
    }
    if !distance_map {
        checks.extend(long_hysteresis(gpu)?);
    }
    Ok(checks)
}

/// 10^4 updates of hysteresis on one probe, in one run: a constant input
/// stays put (no drift beyond the rounding of the mix), and a light
/// switched off decays step for step with the twin, which reaches exactly
/// 0 (f32 subnormals flush to 0 on store: no denormal stall). One run of
/// one repeated pass binds once; lavapipe pays ~5 ms a rebind, which used
/// to cap this at 300 updates.
const GPU_UPDATES: usize = 10_000;

fn long_hysteresis<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let grid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0; 3],
        counts: [1, 1, 1],
    };
    let settings = VolumeSettings {
        rays_per_probe: 64,
        hysteresis: 0.97,
        ..Default::default()
    };
    let mut params = VolumeParams::new(&grid, &settings, &ray_rotation(5, 0));
    gpu.recompile(&[("TILE", f64::from(params.irradiance_res + 2))])?;
    let constant = |value: f32| -> Vec<u32> {
        (0..64)
            .flat_map(|_| {
                [
                    value.to_bits(),
                    value.to_bits(),
                    value.to_bits(),
                    1.0f32.to_bits(),
                ]
            })
            .collect()
    };
    let updates = GPU_UPDATES;
    let mut checks = Vec::new();
    for (label, start, after) in [("constant input", 2.0f32, 2.0f32), ("light off", 2.0, 0.0)] {
        let label = format!("{label}, {updates} updates");
        let label = label.as_str();
        let (irradiance, distance) = empty_maps(&params);
        params.first_update = 1;
        let first = gpu.run_groups(
            &io(
                &params,
                &constant(start),
                &[[0.0; 4]],
                &irradiance,
                &distance,
                &[[0.0; 4]],
            ),
            [1, 1, 1],
            1,
        )?;
        params.first_update = 0;
        let out = gpu.run_groups(
            &io(
                &params,
                &constant(after),
                &[[0.0; 4]],
                &first[0],
                &first[1],
                &stats(&first[2]),
            ),
            [1, 1, 1],
            updates,
        )?;
        let first_stats = stats(&first[2]);
        let got_stats = stats(&out[2]);
        let got = decode_irradiance(&params, &out[0]);
        if after > 0.0 {
            // A uniform radiance L gives pi L in every texel, stored as
            // (pi L)^(1/gamma): the analytic fixed point.
            let want = vec![(std::f32::consts::PI * after).powf(1.0 / params.gamma); got.len()];
            let tolerance = Tolerance {
                ulp: 64,
                abs: 0.0,
                reason:
                    "a contracting mix settles within ~1 ULP / (1 - h) = 33 ULP of the fixed point",
            };
            checks.push(compare_f32(label, &got, &want, tolerance, |i| {
                format!("texel word {i}")
            }));
            // The same fresh luminance every update: the running mean stays
            // on it bit for bit and the variance at exactly 0 (a difference
            // of raw moments would not), one count per update.
            let want_stats = [
                first_stats[0][0],
                0.0,
                (updates + 1) as f32,
                (updates + 1) as f32,
            ];
            checks.push(compare_f32(
                &format!("{label}: variability of a constant input"),
                &got_stats[0],
                &want_stats,
                Tolerance::EXACT,
                |i| ["mean", "variance", "irradiance updates", "updates"][i].to_string(),
            ));
        } else {
            // The decay itself, step for step with the twin.
            let mut want_words = first[0].clone();
            let mut want_stats = first_stats.clone();
            for _ in 0..updates {
                twin::blend_irradiance(
                    &params,
                    &constant(after),
                    &[],
                    &mut want_words,
                    &mut want_stats,
                );
            }
            checks.extend(variability_checks(label, &got_stats, &want_stats));
            let want = decode_irradiance(&params, &want_words);
            checks.push(compare_f32(label, &got, &want, map_tolerance(start), |i| {
                format!("texel word {i}")
            }));
            checks.push(check_finite(&format!("{label}: finite"), &got));
        }
    }
    Ok(checks)
}
