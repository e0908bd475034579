//! Twin of kernels/lib/encode.wgsl. The rules (NaN -> 0, saturation, no Inf
//! or NaN out) are documented there.

use super::float::{sanitized_bits, F32_SIGN};
use crate::encoding::Encoding;
pub use crate::encoding::F16_MAX;

// Encoding (crate::encoding) is shared by the host; its twin methods live here.
impl Encoding {
    pub fn encode(self, c: [f32; 3]) -> Vec<u32> {
        match self {
            Self::F32 => encode_f32(c).to_vec(),
            Self::F16 => encode_f16(c).to_vec(),
            Self::R11G11B10F => vec![encode_r11g11b10f(c)],
            Self::Rgb9e5 => vec![encode_rgb9e5(c)],
        }
    }

    pub fn decode(self, w: &[u32]) -> [f32; 3] {
        match self {
            Self::F32 => decode_f32([w[0], w[1], w[2]]),
            Self::F16 => decode_f16([w[0], w[1]]),
            Self::R11G11B10F => decode_r11g11b10f(w[0]),
            Self::Rgb9e5 => decode_rgb9e5(w[0]),
        }
    }
}

pub fn encode_f32(c: [f32; 3]) -> [u32; 3] {
    c.map(sanitized_bits)
}

pub fn decode_f32(w: [u32; 3]) -> [f32; 3] {
    w.map(f32::from_bits)
}

/// f32 -> binary16 bits, rounded to nearest even (what pack2x16float does
/// on the drivers we test; GLSL.std.450 leaves the rounding mode open).
pub fn f16_bits(x: f32) -> u32 {
    let bits = x.to_bits();
    (bits >> 16 & 0x8000) | ufloat_from_f32(f32::from_bits(bits & !F32_SIGN), 10)
}

pub fn f16_to_f32(h: u32) -> f32 {
    let magnitude = ufloat_to_f32(h & 0x7fff, 10);
    if h & 0x8000 != 0 {
        -magnitude
    } else {
        magnitude
    }
}

pub fn encode_f16(c: [f32; 3]) -> [u32; 2] {
    let s = encode_f32(c).map(|b| f32::from_bits(b).clamp(-F16_MAX, F16_MAX));
    [f16_bits(s[0]) | f16_bits(s[1]) << 16, f16_bits(s[2])]
}

pub fn decode_f16(w: [u32; 2]) -> [f32; 3] {
    [
        f16_to_f32(w[0] & 0xffff),
        f16_to_f32(w[0] >> 16),
        f16_to_f32(w[1] & 0xffff),
    ]
}

fn shift_round_even(full: u32, shift: u32) -> u32 {
    if shift == 0 {
        return full;
    }
    if shift > 24 {
        return 0;
    }
    let half = 1 << (shift - 1);
    (full + half - 1 + ((full >> shift) & 1)) >> shift
}

/// Unsigned float, 5-bit exponent (bias 15), `mantissa_bits` of mantissa.
pub fn ufloat_from_f32(x: f32, mantissa_bits: u32) -> u32 {
    let max_finite = (30 << mantissa_bits) | ((1 << mantissa_bits) - 1);
    let bits = sanitized_bits(x);
    if bits & F32_SIGN != 0 {
        return 0;
    }
    let exponent = bits >> 23;
    if exponent == 0 {
        return 0;
    }
    let mantissa = bits & 0x7f_ffff;
    let encoded = if exponent >= 113 {
        let rebiased = ((exponent - 112) << 23) | mantissa;
        let shift = 23 - mantissa_bits;
        let half = 1 << (shift - 1);
        (rebiased + half - 1 + ((rebiased >> shift) & 1)) >> shift
    } else {
        shift_round_even(mantissa | 0x80_0000, 136 - mantissa_bits - exponent)
    };
    encoded.min(max_finite)
}

pub fn ufloat_to_f32(w: u32, mantissa_bits: u32) -> f32 {
    let exponent = w >> mantissa_bits;
    let mantissa = w & ((1 << mantissa_bits) - 1);
    match exponent {
        0 => mantissa as f32 * f32::from_bits((113 - mantissa_bits) << 23),
        31 => f32::from_bits((142 << 23) | (((1 << mantissa_bits) - 1) << (23 - mantissa_bits))),
        e => f32::from_bits(((e + 112) << 23) | (mantissa << (23 - mantissa_bits))),
    }
}

pub fn encode_r11g11b10f(c: [f32; 3]) -> u32 {
    ufloat_from_f32(c[0], 6) | ufloat_from_f32(c[1], 6) << 11 | ufloat_from_f32(c[2], 5) << 22
}

pub fn decode_r11g11b10f(w: u32) -> [f32; 3] {
    [
        ufloat_to_f32(w & 0x7ff, 6),
        ufloat_to_f32((w >> 11) & 0x7ff, 6),
        ufloat_to_f32(w >> 22, 5),
    ]
}

const RGB9E5_MAX_BITS: u32 = 0x477f_8000;

fn rgb9e5_channel_bits(x: f32) -> u32 {
    let bits = sanitized_bits(x);
    if bits & F32_SIGN != 0 || bits >> 23 == 0 {
        0
    } else {
        bits.min(RGB9E5_MAX_BITS)
    }
}

fn rgb9e5_mantissa(bits: u32, shared: u32) -> u32 {
    if bits == 0 {
        return 0;
    }
    let shift = 126 + shared - (bits >> 23);
    if shift > 24 {
        return 0;
    }
    (((bits & 0x7f_ffff) | 0x80_0000) + (1 << (shift - 1))) >> shift
}

pub fn encode_rgb9e5(c: [f32; 3]) -> u32 {
    let [r, g, b] = c.map(rgb9e5_channel_bits);
    let largest = r.max(g).max(b);
    if largest == 0 {
        return 0;
    }
    let mut shared = ((largest >> 23) as i32 - 127).max(-16) + 16;
    if rgb9e5_mantissa(largest, shared as u32) == 512 {
        shared += 1;
    }
    let e = shared as u32;
    rgb9e5_mantissa(r, e) | rgb9e5_mantissa(g, e) << 9 | rgb9e5_mantissa(b, e) << 18 | e << 27
}

pub fn decode_rgb9e5(w: u32) -> [f32; 3] {
    let scale = f32::from_bits(((w >> 27) + 103) << 23);
    [w & 0x1ff, (w >> 9) & 0x1ff, (w >> 18) & 0x1ff].map(|m| m as f32 * scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f16_matches_known_bit_patterns() {
        assert_eq!(f16_bits(1.0), 0x3c00);
        assert_eq!(f16_bits(-2.0), 0xc000);
        assert_eq!(f16_bits(65504.0), 0x7bff);
        assert_eq!(f16_bits(1e9), 0x7bff, "saturates, never Inf");
        assert_eq!(f16_bits(5.960_464_5e-8), 0x0001, "smallest f16 subnormal");
        assert_eq!(f16_bits(1.0 + 1.0 / 2048.0), 0x3c00, "tie rounds to even");
        assert_eq!(f16_bits(1.0 + 3.0 / 2048.0), 0x3c02, "tie rounds to even");
        for h in (0..0x7c00).step_by(7) {
            assert_eq!(f16_bits(f16_to_f32(h)), h, "{h:#x}");
        }
    }

    #[test]
    fn r11g11b10f_round_trips_every_code_and_saturates() {
        for m in [5, 6] {
            for code in 0..(31 << m) {
                assert_eq!(
                    ufloat_from_f32(ufloat_to_f32(code, m), m),
                    code,
                    "m={m} {code:#x}"
                );
            }
        }
        assert_eq!(
            decode_r11g11b10f(encode_r11g11b10f([1e30, f32::INFINITY, 1e5])),
            [65024.0, 65024.0, 64512.0]
        );
        assert_eq!(
            decode_r11g11b10f(encode_r11g11b10f([-1.0, f32::NAN, 0.0])),
            [0.0; 3]
        );
    }

    #[test]
    fn rgb9e5_matches_the_extension_examples() {
        assert_eq!(
            decode_rgb9e5(encode_rgb9e5([1.0, 0.5, 0.25])),
            [1.0, 0.5, 0.25]
        );
        assert_eq!(
            decode_rgb9e5(encode_rgb9e5([1e9, 0.0, 0.0])),
            [65408.0, 0.0, 0.0]
        );
        // 511.9 rounds its mantissa up to 512: the shared exponent grows by one.
        assert_eq!(
            decode_rgb9e5(encode_rgb9e5([511.9, 0.0, 0.0])),
            [512.0, 0.0, 0.0]
        );
        let c = [3.7, 0.01, 120.0];
        let back = decode_rgb9e5(encode_rgb9e5(c));
        for k in 0..3 {
            // Error at most half a step of the shared exponent: 128 / 512 / 2.
            assert!((back[k] - c[k]).abs() <= 0.125, "{k}: {back:?}");
        }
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

        /// Finite values across the formats' whole ranges: uniform in
        /// log2 |x| from 2^-30 (below every format's smallest step) to 2^20
        /// (past every format's largest value), either sign, and zero.
        fn finite_f32() -> impl Strategy<Value = f32> {
            prop_oneof![
                (-30.0f64..20.0, any::<bool>()).prop_map(|(e, negative)| {
                    let x = 2f64.powf(e) as f32;
                    if negative {
                        -x
                    } else {
                        x
                    }
                }),
                Just(0.0f32),
            ]
        }

        /// The binade exponent floor(log2 |x|) of a normal f32, read off its bits.
        fn exponent(x: f32) -> i32 {
            ((x.to_bits() >> 23) & 0xff) as i32 - 127
        }

        /// Half the spacing of a float format with `mantissa_bits` stored
        /// bits and smallest normal exponent `min_exponent` (its subnormals
        /// keep that spacing) at x: the most round-to-nearest can be off.
        fn half_step(x: f32, mantissa_bits: i32, min_exponent: i32) -> f64 {
            2f64.powi(exponent(x).max(min_exponent) - mantissa_bits - 1)
        }

        /// What the rules make of an input before quantising (kernels/
        /// README.md): NaN -> 0, f32 subnormals -> 0, then into [lo, hi].
        fn sanitised(x: f32, lo: f32, hi: f32) -> f32 {
            if x.is_nan() || x.abs() < f32::MIN_POSITIVE {
                0.0
            } else {
                x.clamp(lo, hi)
            }
        }

        proptest! {
            #![proptest_config(ProptestConfig::with_cases(2000))]

            /// Nothing ever decodes to NaN or Inf, whatever goes in.
            #[test]
            fn no_nan_or_inf_comes_out_of_any_encoding(c in [any_f32(), any_f32(), any_f32()]) {
                for e in Encoding::ALL {
                    let back = e.decode(&e.encode(c));
                    prop_assert!(back.iter().all(|v| v.is_finite()), "{:?}: {:?} -> {:?}", e, c, back);
                    let max = e.max_values();
                    prop_assert!((0..3).all(|k| back[k].abs() <= max[k]), "{:?}: {:?} -> {:?}", e, c, back);
                }
            }

            /// f32 keeps every normal finite value bit for bit; the rest
            /// follow the documented rules.
            #[test]
            fn f32_is_exact(c in [any_f32(), any_f32(), any_f32()]) {
                let back = decode_f32(encode_f32(c));
                for k in 0..3 {
                    let (x, y) = (c[k], back[k]);
                    let want = if x.is_nan() {
                        0.0
                    } else if x.is_infinite() {
                        f32::MAX.copysign(x)
                    } else if x.abs() < f32::MIN_POSITIVE {
                        0.0f32.copysign(x)
                    } else {
                        x
                    };
                    prop_assert_eq!(y.to_bits(), want.to_bits(), "{} -> {}", x, y);
                }
            }

            /// f16: sign kept, magnitude within half a step of binary16 (10
            /// mantissa bits, smallest normal exponent -14) after saturation
            /// to +-65504.
            #[test]
            fn f16_is_within_half_a_step(c in [finite_f32(), finite_f32(), finite_f32()]) {
                let back = decode_f16(encode_f16(c));
                for k in 0..3 {
                    let want = sanitised(c[k], -F16_MAX, F16_MAX);
                    let error = (f64::from(back[k]) - f64::from(want)).abs();
                    prop_assert!(error <= half_step(want, 10, -14), "{} -> {}", c[k], back[k]);
                    prop_assert!(back[k] == 0.0 || back[k].signum() == want.signum(), "{} -> {}", c[k], back[k]);
                }
            }

            /// R11G11B10F: negatives to 0, then within half a step of an
            /// unsigned float with 6 (red, green) or 5 (blue) mantissa bits
            /// and smallest normal exponent -14, after saturation to its max.
            #[test]
            fn r11g11b10f_is_within_half_a_step(c in [finite_f32(), finite_f32(), finite_f32()]) {
                let back = decode_r11g11b10f(encode_r11g11b10f(c));
                let max = Encoding::R11G11B10F.max_values();
                for (k, bits) in [6, 6, 5].into_iter().enumerate() {
                    let want = sanitised(c[k], 0.0, max[k]);
                    let error = (f64::from(back[k]) - f64::from(want)).abs();
                    prop_assert!(error <= half_step(want, bits, -14), "{} -> {}", c[k], back[k]);
                }
            }

            /// RGB9E5: negatives to 0 and saturation to 65408, then every
            /// channel within half a step of the shared exponent. The largest
            /// channel m in [2^e, 2^(e+1)) gets a 9-bit mantissa of step
            /// 2^(e-8), doubled when m's mantissa rounds up to 512; e is
            /// clamped at -16 (the format's smallest exponent). So the error
            /// is at most 2^(max(e, -16) - 8) in every channel.
            #[test]
            fn rgb9e5_is_within_half_a_shared_step(c in [finite_f32(), finite_f32(), finite_f32()]) {
                let back = decode_rgb9e5(encode_rgb9e5(c));
                let want = c.map(|x| sanitised(x, 0.0, 65408.0));
                let largest = want[0].max(want[1]).max(want[2]);
                let bound = if largest == 0.0 {
                    0.0
                } else {
                    2f64.powi(exponent(largest).max(-16) - 8)
                };
                for k in 0..3 {
                    let error = (f64::from(back[k]) - f64::from(want[k])).abs();
                    prop_assert!(error <= bound, "{:?} -> {:?} (channel {})", c, back, k);
                }
            }
        }
    }
}
