//! Twin of kernels/lib/sfib.wgsl, operation for operation.

const GOLDEN_Q32: u32 = 0x9e37_79b9;
const HALF_PI: f32 = std::f32::consts::FRAC_PI_2;
const SQRT_HALF: f32 = std::f32::consts::FRAC_1_SQRT_2;

/// (cos, sin) of 2 pi turns / 2^24, by the kernel's own polynomial.
pub fn cos_sin_turns(turns: u32) -> [f32; 2] {
    let quadrant = turns >> 22;
    let f = (turns & 0x3f_ffff) as f32 * 2f32.powi(-22);
    let x = (f - 0.5) * HALF_PI;
    let x2 = x * x;
    let s = x
        * (1.0
            + x2 * (-1.0 / 6.0
                + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0)))));
    let c = 1.0
        + x2 * (-0.5
            + x2 * (1.0 / 24.0
                + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
    let cos_a = (c - s) * SQRT_HALF;
    let sin_a = (s + c) * SQRT_HALF;
    match quadrant {
        0 => [cos_a, sin_a],
        1 => [-sin_a, cos_a],
        2 => [-cos_a, -sin_a],
        _ => [sin_a, -cos_a],
    }
}

/// Unrotated direction i of an n-direction spherical Fibonacci set, z up.
pub fn direction(i: u32, n: u32) -> [f32; 3] {
    let turns = i.wrapping_mul(GOLDEN_Q32) >> 8;
    let [cos_phi, sin_phi] = cos_sin_turns(turns);
    let nf = n as f32;
    let cos_theta = (n as i32 - 2 * i as i32 - 1) as f32 / nf;
    let sin_theta = ((2 * i + 1) as f32 * (2 * n - 2 * i - 1) as f32).sqrt() / nf;
    [cos_phi * sin_theta, sin_phi * sin_theta, cos_theta]
}

/// Column-major 3x3 rotation, as WGSL's mat3x3f.
use super::math::Mat3;

pub fn rotate(m: &Mat3, d: [f32; 3]) -> [f32; 3] {
    std::array::from_fn(|r| m[0][r] * d[0] + m[1][r] * d[1] + m[2][r] * d[2])
}

/// Ray i of n: the first `fixed` rays unrotated, the rest turned by `rotation`.
pub fn probe_ray_direction(i: u32, n: u32, fixed: u32, rotation: &Mat3) -> [f32; 3] {
    let fixed_count = fixed.min(n);
    if i < fixed_count {
        direction(i, fixed_count)
    } else {
        rotate(rotation, direction(i - fixed_count, n - fixed_count))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_cos_sin_is_within_3e_7_of_f64() {
        for turns in (0..1u32 << 24).step_by(997) {
            let angle = std::f64::consts::TAU * f64::from(turns) / f64::from(1u32 << 24);
            let [c, s] = cos_sin_turns(turns);
            assert!((f64::from(c) - angle.cos()).abs() < 3e-7, "{turns}");
            assert!((f64::from(s) - angle.sin()).abs() < 3e-7, "{turns}");
        }
    }

    #[test]
    fn directions_are_unit_and_balanced() {
        for n in [1u32, 2, 7, 256, 4096] {
            let mut sum = [0.0f64; 3];
            for i in 0..n {
                let d = direction(i, n);
                let len = d.iter().map(|c| f64::from(*c).powi(2)).sum::<f64>().sqrt();
                assert!((len - 1.0).abs() < 1e-6, "n={n} i={i} |d|={len}");
                for k in 0..3 {
                    sum[k] += f64::from(d[k]);
                }
            }
            // A Fibonacci set has no net direction (up to its O(1/n) z bias).
            if n >= 256 {
                assert!(
                    sum.iter().all(|s| s.abs() / f64::from(n) < 0.01),
                    "n={n}: {sum:?}"
                );
            }
        }
    }
}
