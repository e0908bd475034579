//! Twin of kernels/lib/float.wgsl: sanitation on the bit pattern.

pub const F32_SIGN: u32 = 0x8000_0000;
pub const F32_EXPONENT: u32 = 0x7f80_0000;
pub const F32_MAX_BITS: u32 = 0x7f7f_ffff;

pub fn is_finite(x: f32) -> bool {
    x.to_bits() & F32_EXPONENT != F32_EXPONENT
}

/// Subnormals become a zero of the same sign.
pub fn flush_subnormal(x: f32) -> f32 {
    let bits = x.to_bits();
    if bits & F32_EXPONENT == 0 {
        f32::from_bits(bits & F32_SIGN)
    } else {
        x
    }
}

/// NaN -> +0, +-Inf -> +-f32::MAX, subnormal -> signed zero, the rest as is.
pub fn sanitized_bits(x: f32) -> u32 {
    let bits = x.to_bits();
    let magnitude = bits & !F32_SIGN;
    if magnitude > F32_EXPONENT {
        0
    } else if magnitude == F32_EXPONENT {
        (bits & F32_SIGN) | F32_MAX_BITS
    } else if magnitude < 0x0080_0000 {
        bits & F32_SIGN
    } else {
        bits
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sanitation_cases() {
        assert_eq!(sanitized_bits(f32::NAN), 0);
        assert_eq!(sanitized_bits(-f32::NAN), 0);
        assert_eq!(f32::from_bits(sanitized_bits(f32::INFINITY)), f32::MAX);
        assert_eq!(f32::from_bits(sanitized_bits(f32::NEG_INFINITY)), -f32::MAX);
        assert_eq!(sanitized_bits(-1e-40), F32_SIGN);
        assert_eq!(sanitized_bits(1.5), 1.5f32.to_bits());
        assert_eq!(flush_subnormal(1e-40), 0.0);
        assert!(!is_finite(f32::NAN) && !is_finite(f32::INFINITY) && is_finite(f32::MAX));
    }
}
