// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size0;
    uint size1;
    uint size2;
};

typedef metal::float4 type_7[1];
typedef metal::uint4 type_9[1];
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
    uint bits_1 = as_type<uint>(x);
    uint magnitude = bits_1 & 2147483647u;
    if (magnitude > F32_EXPONENT) {
        return 0u;
    }
    if (magnitude == F32_EXPONENT) {
        return (bits_1 & F32_SIGN) | F32_MAX_BITS;
    }
    if (magnitude < 8388608u) {
        return bits_1 & F32_SIGN;
    }
    return bits_1;
}

uint rgb9e5_channel_bits(
    float x_1
) {
    bool local = {};
    uint _e1 = f32_sanitized_bits(x_1);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local = (_e1 >> 23u) == 0u;
    } else {
        local = true;
    }
    bool _e14 = local;
    if (_e14) {
        return 0u;
    }
    return metal::min(_e1, RGB9E5_MAX_BITS);
}

uint rgb9e5_mantissa(
    uint bits,
    uint shared_exponent
) {
    if (bits == 0u) {
        return 0u;
    }
    uint shift = (126u + shared_exponent) - (bits >> 23u);
    if (shift > 24u) {
        return 0u;
    }
    return (((bits & 8388607u) | 8388608u) + (1u << (shift - 1u))) >> shift;
}

uint encode_rgb9e5_(
    metal::float3 c
) {
    int shared_exponent_1 = {};
    uint _e2 = rgb9e5_channel_bits(c.x);
    uint _e4 = rgb9e5_channel_bits(c.y);
    uint _e6 = rgb9e5_channel_bits(c.z);
    uint largest = metal::max(_e2, metal::max(_e4, _e6));
    if (largest == 0u) {
        return 0u;
    }
    shared_exponent_1 = as_type<int>(as_type<uint>(metal::max(as_type<int>(as_type<uint>(static_cast<int>(largest >> 23u)) - as_type<uint>(127)), -16)) + as_type<uint>(16));
    int _e22 = shared_exponent_1;
    uint _e24 = rgb9e5_mantissa(largest, static_cast<uint>(_e22));
    if (_e24 == 512u) {
        int _e27 = shared_exponent_1;
        shared_exponent_1 = as_type<int>(as_type<uint>(_e27) + as_type<uint>(1));
    }
    int _e30 = shared_exponent_1;
    uint e = static_cast<uint>(_e30);
    uint _e32 = rgb9e5_mantissa(_e2, e);
    uint _e33 = rgb9e5_mantissa(_e4, e);
    uint _e37 = rgb9e5_mantissa(_e6, e);
    return ((_e32 | (_e33 << 9u)) | (_e37 << 18u)) | (e << 27u);
}

metal::float3 decode_rgb9e5_(
    uint w
) {
    float scale = as_type<float>(((w >> 27u) + 103u) << 23u);
    return metal::float3(static_cast<float>(w & 511u), static_cast<float>((w >> 9u) & 511u), static_cast<float>((w >> 18u) & 511u)) * scale;
}

bool in_range(
    uint i,
    device type_7 const& input,
    device type_9 const& packed,
    device type_7 const& decoded,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_1 = {};
    bool local_2 = {};
    if (i < (1 + (_buffer_sizes.size0 - 0 - 16) / 16)) {
        local_1 = i < (1 + (_buffer_sizes.size1 - 0 - 16) / 16);
    } else {
        local_1 = false;
    }
    bool _e10 = local_1;
    if (_e10) {
        local_2 = i < (1 + (_buffer_sizes.size2 - 0 - 16) / 16);
    } else {
        local_2 = false;
    }
    bool _e17 = local_2;
    return _e17;
}

struct rgb9e5_roundtripInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void rgb9e5_roundtrip(
  metal::uint3 id [[thread_position_in_grid]]
, device type_7 const& input [[buffer(0)]]
, device type_9& packed [[buffer(1)]]
, device type_7& decoded [[buffer(2)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(3)]]
) {
    bool _e2 = in_range(id.x, input, packed, decoded, _buffer_sizes);
    if (_e2) {
        metal::float4 _e6 = input[metal::min(unsigned(id.x), (_buffer_sizes.size0 - 0 - 16) / 16)];
        uint _e8 = encode_rgb9e5_(_e6.xyz);
        packed[metal::min(unsigned(id.x), (_buffer_sizes.size1 - 0 - 16) / 16)] = metal::uint4(_e8, 0u, 0u, 0u);
        metal::float3 _e19 = decode_rgb9e5_(_e8);
        decoded[metal::min(unsigned(id.x), (_buffer_sizes.size2 - 0 - 16) / 16)] = metal::float4(_e19, 0.0);
        return;
    } else {
        return;
    }
}
