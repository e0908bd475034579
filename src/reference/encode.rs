//! Twin of kernels/lib/encode.wgsl. The rules (NaN -> 0, saturation, no Inf
//! or NaN out) are documented there.

use super::float::{sanitized_bits, F32_SIGN};

/// A texel encoding of an RGB triple.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Encoding {
    F32,
    F16,
    R11G11B10F,
    Rgb9e5,
}

impl Encoding {
    pub const ALL: [Encoding; 4] = [Self::F32, Self::F16, Self::R11G11B10F, Self::Rgb9e5];

    /// u32 words per texel.
    pub fn words(self) -> usize {
        match self {
            Self::F32 => 3,
            Self::F16 => 2,
            Self::R11G11B10F | Self::Rgb9e5 => 1,
        }
    }

    /// Largest finite value of each channel.
    pub fn max_values(self) -> [f32; 3] {
        match self {
            Self::F32 => [f32::MAX; 3],
            Self::F16 => [F16_MAX; 3],
            // 6-bit mantissas for red and green, 5 bits for blue.
            Self::R11G11B10F => [65024.0, 65024.0, 64512.0],
            Self::Rgb9e5 => [65408.0; 3],
        }
    }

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

pub const F16_MAX: f32 = 65504.0;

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
}
