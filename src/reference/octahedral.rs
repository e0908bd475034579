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

    mod properties {
        use super::super::*;
        use proptest::prelude::*;

        /// Any f32 bit pattern, or one of proptest's special-value-heavy floats
        /// (NaN, +-Inf, subnormals, zeros), so the edges are hit often.
        fn any_f32() -> impl Strategy<Value = f32> {
            prop_oneof![
                any::<u32>().prop_map(f32::from_bits),
                proptest::num::f32::ANY
            ]
        }

        /// A unit direction: a point in the cube normalised in f64, so `d` is
        /// unit to within an f32 rounding per component.
        fn unit() -> impl Strategy<Value = [f32; 3]> {
            [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0]
                .prop_filter("away from the origin", |v| {
                    v.iter().map(|c| c * c).sum::<f64>() > 1e-6
                })
                .prop_map(|v| {
                    let n = v.iter().map(|c| c * c).sum::<f64>().sqrt();
                    v.map(|c| (c / n) as f32)
                })
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(2000))]

            /// Tolerance 4e-6 per component. Encode and decode take about 20
            /// f32 operations on values of magnitude <= 1, each off by at most
            /// half an ulp of 1 (6e-8): about 1.2e-6 in the L1-normalised
            /// point. That point has L2 norm >= 1/sqrt(3), so `normalize`
            /// scales its error by at most sqrt(3): about 2e-6, doubled for
            /// margin. The unit-sphere sweep above meets the same bound.
            #[test]
            fn decode_inverts_encode_for_unit_directions(d in unit()) {
                let back = decode(encode(d));
                for k in 0..3 {
                    prop_assert!((back[k] - d[k]).abs() <= 4e-6, "{:?} -> {:?}", d, back);
                }
            }

            /// Any input at all: uv inside the square and finite, and the
            /// decoded direction finite and of unit length (to 1e-6: a few
            /// roundings in `normalize`).
            #[test]
            fn any_input_stays_in_the_square_and_decodes_to_a_unit_vector(
                d in [any_f32(), any_f32(), any_f32()],
                uv in [any_f32(), any_f32()],
            ) {
                let e = encode(d);
                prop_assert!(e.iter().all(|c| c.is_finite() && c.abs() <= 1.0), "{:?} -> {:?}", d, e);
                for back in [decode(e), decode(uv)] {
                    prop_assert!(back.iter().all(|c| c.is_finite()), "{:?}", back);
                    let length = back.iter().map(|c| c * c).sum::<f32>().sqrt();
                    prop_assert!((length - 1.0).abs() <= 1e-6, "{:?}", back);
                }
            }
        }
    }
}
