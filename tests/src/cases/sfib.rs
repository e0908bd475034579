//! Conformance of kernels/lib/sfib.wgsl against src/reference/sfib.rs.

use super::{as_f32, Gpu, Io, Lcg};
use crate::compare::{check_finite, compare_f32, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::math::Mat3;
use ddgi::reference::sfib;
use ddgi::volume::rotation_from_quaternion;

cases! {
    sfib_probe_rays: kernel(crate::kernels::sfib::probe_rays) => |gpu| probe_rays(gpu);
}

/// phi comes from integer arithmetic (exact everywhere) and sin/cos from a
/// polynomial of adds and multiplies (each correctly rounded, but the
/// driver may contract pairs into fma: about 1 ULP each over ~12 steps).
/// cos(theta) costs one division (2.5 ULP), sin(theta) a sqrt (inherited
/// from inverseSqrt: 2 ULP) and a division, and the rotation 3 products
/// and 2 sums per component. Components near 0 come out of cancellation,
/// so the floor is absolute: 16 * 2^-24 on unit-length output.
const RAYS: Tolerance = Tolerance {
    ulp: 8,
    abs: 9.536_743e-7, // 16 * 2^-24
    reason: "polynomial sin/cos with possible fma contraction, one div, one sqrt, rotation",
};

/// (rays, fixed rays) sets: the single-ray and two-ray extremes, fewer rays
/// than fixed rays, the defaults, and a large set.
const SETS: [(u32, u32); 7] = [
    (1, 0),
    (2, 0),
    (1, 32),
    (7, 32),
    (256, 0),
    (256, 32),
    (4096, 32),
];

fn random_rotation(rng: &mut Lcg) -> Mat3 {
    // A unit quaternion from four uniform numbers, then its matrix.
    let q = [
        rng.next_signed(),
        rng.next_signed(),
        rng.next_signed(),
        rng.next_signed(),
    ];
    let n = q.iter().map(|c| c * c).sum::<f32>().sqrt();
    rotation_from_quaternion(q.map(|c| c / n))
}

/// SfibParams: mat3x3f (three 16-byte columns), ray_count, fixed_count.
fn params_bytes(rotation: &Mat3, rays: u32, fixed: u32) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(64);
    for column in rotation {
        for c in column.iter().chain(&[0.0]) {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    for w in [rays, fixed, 0, 0] {
        bytes.extend_from_slice(&w.to_le_bytes());
    }
    bytes
}

pub(crate) fn probe_rays<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let identity: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut rng = Lcg::new(3);
    let (mut got, mut expected, mut labels) = (Vec::new(), Vec::new(), Vec::new());
    for (rays, fixed) in SETS {
        for rotation in [identity, random_rotation(&mut rng)] {
            let out = gpu.run(
                &[
                    (
                        0,
                        Io::Input(BufferKind::Uniform, params_bytes(&rotation, rays, fixed)),
                    ),
                    (1, Io::Output(16 * rays as usize)),
                ],
                rays,
            )?;
            got.extend(as_f32(&out[0]).chunks(4).flat_map(|v| [v[0], v[1], v[2]]));
            for i in 0..rays {
                expected.extend(sfib::probe_ray_direction(i, rays, fixed, &rotation));
                labels.push(format!("ray {i} of {rays} ({fixed} fixed)"));
            }
        }
    }
    Ok(vec![
        compare_f32("direction", &got, &expected, RAYS, |i| {
            labels[i / 3].clone()
        }),
        check_finite("direction finite", &got),
    ])
}
