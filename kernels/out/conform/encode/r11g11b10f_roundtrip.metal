// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size0;
    uint size1;
    uint size2;
};

typedef metal::float4 type_6[1];
typedef metal::uint4 type_8[1];
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant float F16_MAX = 65504.0;
constant uint RGB9E5_MAX_BITS = 1199538176u;
constant uint ENCODING_F32_ = 0u;
constant uint ENCODING_F16_ = 1u;
constant uint ENCODING_R11G11B10F = 2u;
constant uint ENCODING_RGB9E5_ = 3u;
constant uint WORKGROUP_SIZE = 64u;

uint f32_sanitized_bits(
    float x
) {
    uint bits = as_type<uint>(x);
    uint magnitude = bits & 2147483647u;
    if (magnitude > F32_EXPONENT) {
        return 0u;
    }
    if (magnitude == F32_EXPONENT) {
        return (bits & F32_SIGN) | F32_MAX_BITS;
    }
    if (magnitude < 8388608u) {
        return bits & F32_SIGN;
    }
    return bits;
}

uint shift_round_even(
    uint full,
    uint shift
) {
    if (shift == 0u) {
        return full;
    }
    if (shift > 24u) {
        return 0u;
    }
    uint half_ = 1u << (shift - 1u);
    return (((full + half_) - 1u) + ((full >> shift) & 1u)) >> shift;
}

uint ufloat_from_f32_(
    float x_1,
    uint mantissa_bits
) {
    uint encoded = {};
    uint max_finite = (30u << mantissa_bits) | ((1u << mantissa_bits) - 1u);
    uint _e9 = f32_sanitized_bits(x_1);
    if ((_e9 & F32_SIGN) != 0u) {
        return 0u;
    }
    uint exponent = _e9 >> 23u;
    if (exponent == 0u) {
        return 0u;
    }
    uint mantissa = _e9 & 8388607u;
    if (exponent >= 113u) {
        uint rebiased = ((exponent - 112u) << 23u) | mantissa;
        uint shift_1 = 23u - mantissa_bits;
        uint half_1 = 1u << (shift_1 - 1u);
        encoded = (((rebiased + half_1) - 1u) + ((rebiased >> shift_1) & 1u)) >> shift_1;
    } else {
        uint _e49 = shift_round_even(mantissa | 8388608u, (136u - mantissa_bits) - exponent);
        encoded = _e49;
    }
    uint _e50 = encoded;
    return metal::min(_e50, max_finite);
}

float ufloat_to_f32_(
    uint w,
    uint mantissa_bits_1
) {
    uint exponent_1 = w >> mantissa_bits_1;
    uint mantissa_1 = w & ((1u << mantissa_bits_1) - 1u);
    if (exponent_1 == 0u) {
        return static_cast<float>(mantissa_1) * as_type<float>((113u - mantissa_bits_1) << 23u);
    }
    if (exponent_1 == 31u) {
        return as_type<float>(1191182336u | (((1u << mantissa_bits_1) - 1u) << (23u - mantissa_bits_1)));
    }
    return as_type<float>(((exponent_1 + 112u) << 23u) | (mantissa_1 << (23u - mantissa_bits_1)));
}

uint encode_r11g11b10f(
    metal::float3 c
) {
    uint _e3 = ufloat_from_f32_(c.x, 6u);
    uint _e6 = ufloat_from_f32_(c.y, 6u);
    uint _e12 = ufloat_from_f32_(c.z, 5u);
    return (_e3 | (_e6 << 11u)) | (_e12 << 22u);
}

metal::float3 decode_r11g11b10f(
    uint w_1
) {
    float _e4 = ufloat_to_f32_(w_1 & 2047u, 6u);
    float _e10 = ufloat_to_f32_((w_1 >> 11u) & 2047u, 6u);
    float _e14 = ufloat_to_f32_(w_1 >> 22u, 5u);
    return metal::float3(_e4, _e10, _e14);
}

bool in_range(
    uint i,
    device type_6 const& input,
    device type_8 const& packed,
    device type_6 const& decoded,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local = {};
    bool local_1 = {};
    if (i < (1 + (_buffer_sizes.size0 - 0 - 16) / 16)) {
        local = i < (1 + (_buffer_sizes.size1 - 0 - 16) / 16);
    } else {
        local = false;
    }
    bool _e10 = local;
    if (_e10) {
        local_1 = i < (1 + (_buffer_sizes.size2 - 0 - 16) / 16);
    } else {
        local_1 = false;
    }
    bool _e17 = local_1;
    return _e17;
}

struct r11g11b10f_roundtripInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void r11g11b10f_roundtrip(
  metal::uint3 id [[thread_position_in_grid]]
, device type_6 const& input [[buffer(0)]]
, device type_8& packed [[buffer(1)]]
, device type_6& decoded [[buffer(2)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(3)]]
) {
    bool _e2 = in_range(id.x, input, packed, decoded, _buffer_sizes);
    if (_e2) {
        metal::float4 _e6 = input[metal::min(unsigned(id.x), (_buffer_sizes.size0 - 0 - 16) / 16)];
        uint _e8 = encode_r11g11b10f(_e6.xyz);
        packed[metal::min(unsigned(id.x), (_buffer_sizes.size1 - 0 - 16) / 16)] = metal::uint4(_e8, 0u, 0u, 0u);
        metal::float3 _e19 = decode_r11g11b10f(_e8);
        decoded[metal::min(unsigned(id.x), (_buffer_sizes.size2 - 0 - 16) / 16)] = metal::float4(_e19, 0.0);
        return;
    } else {
        return;
    }
}
