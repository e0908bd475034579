//! Conformance of kernels/lib/octahedral.wgsl against src/reference/octahedral.rs.

use super::{as_f32, f32_bytes, u32_bytes, Gpu, Io, Lcg};
use crate::compare::{check_finite, compare_f32, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::reference::{octahedral, sfib};

cases! {
    octahedral_encode: kernel(crate::kernels::octahedral::encode) => |gpu| encode(gpu);
    octahedral_decode: kernel(crate::kernels::octahedral::decode) => |gpu| decode(gpu);
    octahedral_texel_direction: kernel(crate::kernels::octahedral::texel_direction)
        => |gpu| texel_direction(gpu);
}

/// uv = d.xy / |d|_1 costs one division (Vulkan and GL allow 2.5 ULP) and
/// the lower-half fold 1 - |p| turns that into an absolute error of up to
/// 2.5 * 2^-24 on a value near 0; contraction of the L1 sum into fma may
/// add one rounding of 2^-24. Hence 3 ULP, or 4 * 2^-24 absolute.
const ENCODE: Tolerance = Tolerance {
    ulp: 3,
    abs: 2.384_185_8e-7, // 4 * 2^-24
    reason: "x/y within 2.5 ULP, absolute after the fold's cancellation",
};

/// normalize = v * inverseSqrt(dot(v, v)): inverseSqrt is allowed 2 ULP,
/// the product rounds once more, and dot may be contracted: 4 ULP, or
/// 4 * 2^-24 absolute for components near zero.
const DECODE: Tolerance = Tolerance {
    ulp: 4,
    abs: 2.384_185_8e-7,
    reason: "inverseSqrt within 2 ULP, plus product and contraction roundings",
};

/// The texel centre adds one division (2.5 ULP) before decode; its error
/// is below 2^-23 absolute on uv, moving the direction by at most that.
const TEXEL: Tolerance = Tolerance {
    ulp: 6,
    abs: 4.768_371_6e-7, // 8 * 2^-24
    reason: "one division for the texel centre (2.5 ULP), then decode",
};

fn label3(v: &[[f32; 3]]) -> impl Fn(usize) -> String + '_ {
    move |i| format!("{:?}", v[i / 2])
}

/// Directions chosen to break an octahedral map.
fn hard_directions() -> Vec<[f32; 3]> {
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let mut d = vec![
        // The six axes, and signed zeros on them.
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
        [-0.0, -0.0, -1.0],
        [-0.0, 0.0, 1.0],
        // Octahedron edges: the equator diamond and the meridians.
        [s, s, 0.0],
        [-s, s, 0.0],
        [s, -s, -0.0],
        [s, 0.0, s],
        [0.0, -s, s],
        [s, 0.0, -s],
        [0.0, s, -s],
        [-s, 0.0, -s],
        // Folded lower half, each quadrant.
        [0.3, 0.5, -0.8],
        [-0.3, 0.5, -0.8],
        [0.3, -0.5, -0.8],
        [-0.3, -0.5, -0.8],
        // Just either side of the equator.
        [0.6, 0.8, 1e-7],
        [0.6, 0.8, -1e-7],
        // Near-zero and subnormal components (subnormals read as zero).
        [1e-30, 1e-30, 1.0],
        [1e-30, -1e-30, -1.0],
        [1e-38, 0.0, 0.0],
        [1.5e-38, 0.0, 0.0],
        [1e-40, 1e-40, -1e-40],
        [1e-40, 1.0, 0.0],
        [0.0, 0.0, 0.0],
        // Not normalized: large, small, overflowing the L1 norm.
        [10.0, 20.0, -30.0],
        [1e-20, 2e-20, 3e-20],
        [3e38, 3e38, -3e38],
        [f32::MAX, 0.0, f32::MAX],
        // Non-finite: all map to the +z pole (0, 0).
        [f32::NAN, 0.0, 1.0],
        [0.0, f32::NAN, -1.0],
        [f32::INFINITY, 0.0, 0.0],
        [0.0, f32::NEG_INFINITY, 1.0],
    ];
    let mut rng = Lcg::new(1);
    for i in 0..1024 {
        d.push(sfib::direction(i, 1024));
        d.push([rng.next_signed(), rng.next_signed(), rng.next_signed()]);
    }
    d
}

pub(crate) fn encode<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let dirs = hard_directions();
    let input: Vec<f32> = dirs.iter().flat_map(|d| [d[0], d[1], d[2], 0.0]).collect();
    let out = gpu.run(
        &[
            (0, Io::Input(BufferKind::Storage, f32_bytes(&input))),
            (1, Io::Output(16 * dirs.len())),
        ],
        dirs.len() as u32,
    )?;
    let got: Vec<f32> = as_f32(&out[0])
        .chunks(4)
        .flat_map(|v| [v[0], v[1]])
        .collect();
    let expected: Vec<f32> = dirs.iter().flat_map(|d| octahedral::encode(*d)).collect();
    Ok(vec![
        compare_f32("uv", &got, &expected, ENCODE, label3(&dirs)),
        check_finite("uv finite", &got),
    ])
}

fn hard_uvs() -> Vec<[f32; 2]> {
    let mut uv = vec![
        [0.0, 0.0],
        [-0.0, -0.0],
        [1.0, 1.0],
        [-1.0, 1.0],
        [1.0, -1.0],
        [-1.0, -1.0],
        [1.0, 0.0],
        [0.0, -1.0],
        [0.5, 0.5],
        [-0.25, 0.75],
        [0.5, -0.5000001],
        [1e-40, 0.0],
        [1e-30, -1e-30],
        // Outside the square: clamped.
        [1.5, -2.0],
        [1e30, 0.25],
        // Non-finite: decodes to +z.
        [f32::NAN, 0.5],
        [0.5, f32::INFINITY],
    ];
    let mut rng = Lcg::new(2);
    for _ in 0..2048 {
        uv.push([rng.next_signed(), rng.next_signed()]);
    }
    uv
}

pub(crate) fn decode<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let uvs = hard_uvs();
    let input: Vec<f32> = uvs.iter().flat_map(|u| [u[0], u[1], 0.0, 0.0]).collect();
    let out = gpu.run(
        &[
            (0, Io::Input(BufferKind::Storage, f32_bytes(&input))),
            (1, Io::Output(16 * uvs.len())),
        ],
        uvs.len() as u32,
    )?;
    let got: Vec<f32> = as_f32(&out[0])
        .chunks(4)
        .flat_map(|v| [v[0], v[1], v[2]])
        .collect();
    let expected: Vec<f32> = uvs.iter().flat_map(|u| octahedral::decode(*u)).collect();
    Ok(vec![
        compare_f32("direction", &got, &expected, DECODE, |i| {
            format!("{:?}", uvs[i / 3])
        }),
        check_finite("direction finite", &got),
    ])
}

/// Map resolutions: 1 (a single texel), the irradiance and distance
/// interiors (6, 14) and their bordered sizes (8, 16), and a large one.
const RESOLUTIONS: [u32; 6] = [1, 6, 8, 14, 16, 64];

pub(crate) fn texel_direction<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let (mut got, mut expected, mut labels) = (Vec::new(), Vec::new(), Vec::new());
    for n in RESOLUTIONS {
        let texels = (n * n) as usize;
        let params = u32_bytes(&[n, 0, 0, 0]);
        let out = gpu.run(
            &[
                (1, Io::Output(16 * texels)),
                (2, Io::Input(BufferKind::Uniform, params)),
            ],
            n * n,
        )?;
        got.extend(as_f32(&out[0]).chunks(4).flat_map(|v| [v[0], v[1], v[2]]));
        for t in 0..n * n {
            expected.extend(octahedral::texel_direction([t % n, t / n], n));
            labels.push(format!("n={n} texel ({}, {})", t % n, t / n));
        }
    }
    Ok(vec![
        compare_f32("texel direction", &got, &expected, TEXEL, |i| {
            labels[i / 3].clone()
        }),
        check_finite("texel direction finite", &got),
    ])
}
