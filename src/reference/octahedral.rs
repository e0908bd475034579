//! Twin of kernels/lib/octahedral.wgsl, operation for operation.

use super::float::{flush_subnormal, is_finite};

fn sign_not_zero(v: f32) -> f32 {
    if v >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Direction (any nonzero finite length) to uv in [-1, 1]^2; zero,
/// subnormal-only and non-finite input map to the centre (+z).
pub fn encode(direction: [f32; 3]) -> [f32; 2] {
    let mut d = direction.map(flush_subnormal);
    if !d.iter().all(|c| is_finite(*c)) {
        return [0.0, 0.0];
    }
    let mut l1 = d[0].abs() + d[1].abs() + d[2].abs();
    if l1 == 0.0 {
        return [0.0, 0.0];
    }
    if !is_finite(l1) {
        d = d.map(|c| c * 2f32.powi(-64));
        l1 = d[0].abs() + d[1].abs() + d[2].abs();
    }
    let p = [d[0] / l1, d[1] / l1];
    if d[2] < 0.0 {
        [
            (1.0 - p[1].abs()) * sign_not_zero(p[0]),
            (1.0 - p[0].abs()) * sign_not_zero(p[1]),
        ]
    } else {
        p
    }
}

/// uv (clamped to [-1, 1]^2; non-finite reads as the centre) to a unit direction.
pub fn decode(uv: [f32; 2]) -> [f32; 3] {
    let uv = if is_finite(uv[0]) && is_finite(uv[1]) {
        uv.map(|c| c.clamp(-1.0, 1.0))
    } else {
        [0.0, 0.0]
    };
    let mut d = [uv[0], uv[1], 1.0 - uv[0].abs() - uv[1].abs()];
    if d[2] < 0.0 {
        let (x, y) = (d[0], d[1]);
        d[0] = (1.0 - y.abs()) * sign_not_zero(x);
        d[1] = (1.0 - x.abs()) * sign_not_zero(y);
    }
    normalize(d)
}

/// WGSL's normalize: x * inverseSqrt(dot(x, x)).
pub fn normalize(d: [f32; 3]) -> [f32; 3] {
    let inv = 1.0 / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|c| c * inv)
}

/// Centre of interior texel (x, y) of a resolution x resolution map, in uv.
pub fn texel_uv(texel: [u32; 2], resolution: u32) -> [f32; 2] {
    texel.map(|t| (2 * t + 1) as f32 / resolution as f32 - 1.0)
}

pub fn texel_direction(texel: [u32; 2], resolution: u32) -> [f32; 3] {
    decode(texel_uv(texel, resolution))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f32; 3], b: [f32; 3], tol: f32) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn axes_land_where_the_map_says() {
        assert_eq!(encode([0.0, 0.0, 1.0]), [0.0, 0.0]);
        assert_eq!(encode([1.0, 0.0, 0.0]), [1.0, 0.0]);
        assert_eq!(encode([0.0, -1.0, 0.0]), [0.0, -1.0]);
        assert_eq!(encode([0.0, 0.0, -1.0]), [1.0, 1.0]);
    }

    #[test]
    fn decode_inverts_encode_over_the_sphere() {
        for i in 0..2000u32 {
            let d = super::super::sfib::direction(i, 2000);
            let back = decode(encode(d));
            assert!(close(back, d, 4e-6), "{d:?} -> {back:?}");
        }
    }

    #[test]
    fn degenerate_input_maps_to_the_pole_never_nan() {
        for d in [
            [0.0; 3],
            [1e-40, 0.0, 0.0],
            [f32::NAN, 0.0, 1.0],
            [f32::INFINITY, 0.0, 0.0],
        ] {
            assert_eq!(encode(d), [0.0, 0.0], "{d:?}");
        }
        assert_eq!(decode([f32::NAN, 0.5]), [0.0, 0.0, 1.0]);
        let huge = encode([3e38, 3e38, 3e38]);
        assert!(
            close([huge[0], huge[1], 0.0], [1.0 / 3.0, 1.0 / 3.0, 0.0], 1e-7),
            "{huge:?}"
        );
    }
}
