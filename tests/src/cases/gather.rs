//! Conformance of kernels/gather.wgsl and lib/irradiance.wgsl against their
//! twins (src/reference/gather.rs, irradiance.rs), on synthetic maps built
//! to reach every branch of the weights.

use super::trace::empty_maps;
use super::{as_f32, f32_bytes, u32_bytes, Gpu, Io, Lcg};
use crate::compare::{check_finite, compare_f32, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::encoding::Encoding;
use ddgi::reference::irradiance::{self as twin, Maps};
use ddgi::volume::PROBE_INACTIVE;
use ddgi::volume::{distance_words, ray_rotation, Bias, ProbeGrid, VolumeParams, VolumeSettings};

cases! {
    gather: kernel(ddgi::kernels::gather::main) => |gpu| gather(gpu);
}

/// The result is (sum w e / sum w)^gamma: e carries ~30 roundings
/// (bilinear taps, wrap, Chebyshev's ratio and cube, the crush, two 8-term
/// sums, a division), some fused on the GPU, and the power 5 multiplies
/// relative error by 5: 256 ULP, or 2^-20 of the largest result.
pub(crate) const SAMPLING_ULP: u32 = 256;

fn tolerance(peak: f32) -> Tolerance {
    Tolerance {
        ulp: SAMPLING_ULP,
        abs: peak * 9.536_743e-7,
        reason: "~30 roundings, then x^5 multiplies relative error by 5",
    }
}

/// The f32 twin's own rounding, against the same math in f64: the ~30
/// roundings of the GPU tolerance, without fma, times 5 for the power.
fn f64_tolerance(peak: f32) -> Tolerance {
    Tolerance {
        ulp: 256,
        abs: peak * 9.536_743e-7,
        reason: "f32 rounding of ~30 operations, x5 by the power",
    }
}

fn params(encoding: Encoding, bias: Bias) -> VolumeParams {
    let grid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [2.0; 3],
        counts: [3, 3, 3],
    };
    let settings = VolumeSettings {
        irradiance_encoding: encoding,
        bias,
        ..Default::default()
    };
    VolumeParams::new(&grid, &settings, &ray_rotation(2, 0))
}

/// Random maps; probe 0 has a constant distance map with mean = 1 and
/// mean square = 1 (variance exactly 0). `short`: every mean 0.01, so
/// every probe looks occluded and all 8 weights are crushed toward 0.
fn maps(
    params: &VolumeParams,
    rng: &mut Lcg,
    short: bool,
    brightness: f32,
) -> (Vec<u32>, Vec<u32>) {
    let (mut irradiance, mut distance) = empty_maps(params);
    let e = params.irradiance_encoding();
    for texel in irradiance.chunks_mut(e.words()) {
        let value = [0, 1, 2].map(|_| brightness * (0.5 + rng.next_signed().abs()));
        texel.copy_from_slice(&e.encode(value)[..e.words()]);
    }
    let words = distance_words(params.distance_encoding());
    let (dw, dh) = params.atlas_size(params.distance_res);
    for i in 0..(dw * dh) as usize {
        let mean = if short {
            0.01
        } else {
            0.3 + 2.0 * rng.next_signed().abs()
        };
        let square = mean * mean
            + if short {
                1e-6
            } else {
                0.2 * rng.next_signed().abs()
            };
        distance[i * words] = mean.to_bits();
        distance[i * words + 1] = square.to_bits();
    }
    let res = params.distance_res;
    for y in 0..res + 2 {
        for x in 0..res + 2 {
            let i = params.atlas_texel(0, res, [x, y]) as usize * words;
            distance[i] = 1.0f32.to_bits();
            distance[i + 1] = 1.0f32.to_bits();
        }
    }
    (irradiance, distance)
}

fn unit(v: [f32; 3]) -> [f32; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / l)
}

/// (position, normal, view): the hard points first, then random ones.
fn points(rng: &mut Lcg) -> Vec<([f32; 3], [f32; 3], [f32; 3])> {
    let up = [0.0, 1.0, 0.0];
    let mut p = vec![
        ([2.0, 2.0, 2.0], up, [0.0, 0.0, 1.0]), // exactly on probe 13
        ([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), // r == mean of probe 0
        ([1.001, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), // just beyond it
        ([-5.0, 7.0, 30.0], up, up),            // outside: clamped
        ([1.0, 1.0, 1.0], [0.0; 3], up),        // normal of length 0
        ([3.0, 1.0, 2.5], up, [0.0; 3]),        // view of length 0
    ];
    for _ in 0..512 {
        let pos = [0, 1, 2].map(|_| 2.0 + 2.2 * rng.next_signed());
        let n = unit([rng.next_signed(), rng.next_signed(), rng.next_signed()]);
        let v = unit([rng.next_signed(), rng.next_signed(), rng.next_signed()]);
        p.push((pos, n, v));
    }
    p
}

struct Run {
    name: &'static str,
    encoding: Encoding,
    bias: Bias,
    /// Every mean distance 0.01: all 8 weights crushed.
    short: bool,
    brightness: f32,
    visibility: bool,
}

pub(crate) fn gather<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let mut rng = Lcg::new(9);
    let points = points(&mut rng);
    let mut input = Vec::new();
    for (p, n, v) in &points {
        for x in [p, n, v] {
            input.extend_from_slice(x);
            input.push(0.0);
        }
    }
    let self_shadow = Bias::SelfShadow { k: 0.3 };
    let run = |name, encoding, bias| Run {
        name,
        encoding,
        bias,
        short: false,
        brightness: 1.0,
        visibility: true,
    };
    let runs = [
        run(
            "no bias",
            Encoding::F32,
            Bias::NormalView {
                normal: 0.0,
                view: 0.0,
            },
        ),
        run("self-shadow bias", Encoding::F32, self_shadow),
        run(
            "normal and view bias",
            Encoding::F16,
            Bias::NormalView {
                normal: 0.2,
                view: 0.2,
            },
        ),
        Run {
            short: true,
            ..run("all weights crushed", Encoding::F32, self_shadow)
        },
        // Stored E^(1/5) near 10: E near 1e5 through R11G11B10F.
        Run {
            brightness: 10.0,
            ..run("1e5 in R11G11B10F", Encoding::R11G11B10F, self_shadow)
        },
        run("inactive probes", Encoding::F32, self_shadow),
        run(
            "relocated probes, scrolled grid",
            Encoding::F32,
            self_shadow,
        ),
        Run {
            visibility: false,
            ..run("classic probes (no visibility)", Encoding::F32, self_shadow)
        },
    ];
    let mut checks = Vec::new();
    for Run {
        name,
        encoding,
        bias,
        short,
        brightness,
        visibility,
    } in runs
    {
        let mut params = params(encoding, bias);
        params.visibility = u32::from(visibility);
        let (irradiance, distance) = maps(&params, &mut rng, short, brightness);
        // Every third probe of the bottom layer inactive, and both upper
        // layers: cells in the upper half have no active probe at all (0).
        let inactive = |p: u32| name.starts_with("inactive") && (p.is_multiple_of(3) || p >= 9);
        let probes: Vec<[f32; 4]> = (0..params.probe_count())
            .map(|p| {
                let mut d = [0.0; 4];
                if inactive(p) {
                    d[3] = PROBE_INACTIVE;
                }
                if name.starts_with("relocated") {
                    // Offsets within the 0.45-cell limit, and a scrolled grid.
                    d = [
                        0.4 * rng.next_signed(),
                        0.4 * rng.next_signed(),
                        0.4 * rng.next_signed(),
                        0.0,
                    ];
                    params.scroll = [1, 2, 0];
                }
                d
            })
            .collect();
        let start: Vec<f32> = points.iter().flat_map(|_| [0.0, 0.0, 0.0, 1.0]).collect();
        let io = vec![
            (0, Io::Input(BufferKind::Storage, f32_bytes(&input))),
            (1, Io::InOut(f32_bytes(&start))),
            (
                14,
                Io::Input(BufferKind::Uniform, bytemuck::bytes_of(&params).to_vec()),
            ),
            (15, Io::Input(BufferKind::Storage, u32_bytes(&irradiance))),
            (16, Io::Input(BufferKind::Storage, u32_bytes(&distance))),
            (
                17,
                Io::Input(BufferKind::Storage, bytemuck::cast_slice(&probes).to_vec()),
            ),
        ];
        let out = gpu.run(&io, points.len() as u32)?;
        let got: Vec<f32> = as_f32(&out[0])
            .chunks(4)
            .flat_map(|c| [c[0], c[1], c[2]])
            .collect();
        let maps = Maps {
            params: &params,
            irradiance: &irradiance,
            distance: &distance,
            probes: &probes,
        };
        let want: Vec<f32> = points
            .iter()
            .flat_map(|(p, n, v)| twin::irradiance(&maps, *p, *n, *v))
            .collect();
        let peak = want.iter().copied().fold(0.0f32, f32::max);
        checks.push(compare_f32(
            &format!("{name}: irradiance"),
            &got,
            &want,
            tolerance(peak),
            |i| format!("point {}", i / 3),
        ));
        checks.push(check_finite(&format!("{name}: finite"), &got));
        let exact: Vec<f32> = points
            .iter()
            .flat_map(|(p, n, v)| twin::irradiance_f64(&maps, *p, *n, *v).map(|x| x as f32))
            .collect();
        checks.push(compare_f32(
            &format!("{name}: f32 twin vs f64 twin"),
            &want,
            &exact,
            f64_tolerance(peak),
            |i| format!("point {}", i / 3),
        ));
    }
    Ok(checks)
}
