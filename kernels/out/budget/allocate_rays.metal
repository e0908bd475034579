// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
    uint size2;
    uint size3;
    uint size4;
    uint size5;
};

struct VolumeParams {
    metal::float3x3 rotation;
    metal::packed_float3 origin;
    uint rays_per_probe;
    metal::packed_float3 spacing;
    uint fixed_rays;
    metal::packed_uint3 counts;
    float max_distance;
    uint irradiance_res;
    uint distance_res;
    uint irradiance_encoding;
    uint distance_encoding;
    float hysteresis;
    float gamma;
    float distance_exponent;
    float backface_scale;
    uint bias_mode;
    float self_shadow_bias;
    float normal_bias;
    float view_bias;
    uint first_update;
    float adaptive_threshold;
    uint bounce;
    uint ray_encoding;
    float distance_clamp;
    uint visibility;
    float cascade_band;
    float backface_threshold;
    metal::packed_uint3 scroll;
    float min_frontface_distance;
    metal::packed_int3 scroll_delta;
    uint frame;
    uint ray_budget;
    uint min_rotated_rays;
    float age_priority;
    uint reserved;
};
typedef uint type_10[1];
typedef metal::float4 type_12[1];
typedef float type_13[1];
struct type_14 {
    uint inner[256];
};
struct ProbeNeed {
    uint floor;
    float weight;
};
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant float F16_MAX = 65504.0;
constant uint RGB9E5_MAX_BITS = 1199538176u;
constant uint ENCODING_F32_ = 0u;
constant uint ENCODING_F16_ = 1u;
constant uint ENCODING_R11G11B10F = 2u;
constant uint ENCODING_RGB9E5_ = 3u;
constant float PI = 3.1415927;
constant uint BUDGET_THREADS = 256u;
constant uint LAMBDA_STEPS = 31u;
constant float SETTLED_WINDOWS = 3.0;
constant uint RAY_GRANULE = 8u;
constant uint EVENT_SWITCHED = 2u;
constant float PROBE_INACTIVE = 1.0;
constant float PROBE_REACTIVATED = 2.0;

bool f32_is_finite(
    float x
) {
    return (as_type<uint>(x) & F32_EXPONENT) != F32_EXPONENT;
}

bool f32_all_finite3_(
    metal::float3 v
) {
    bool local_4 = {};
    bool local_5 = {};
    bool _e2 = f32_is_finite(v.x);
    if (_e2) {
        bool _e6 = f32_is_finite(v.y);
        local_4 = _e6;
    } else {
        local_4 = false;
    }
    bool _e8 = local_4;
    if (_e8) {
        bool _e12 = f32_is_finite(v.z);
        local_5 = _e12;
    } else {
        local_5 = false;
    }
    bool _e14 = local_5;
    return _e14;
}

float f32_flush_subnormal(
    float x_1
) {
    uint bits_1 = as_type<uint>(x_1);
    return ((bits_1 & F32_EXPONENT) == 0u) ? as_type<float>(bits_1 & F32_SIGN) : x_1;
}

metal::float3 f32_flush_subnormal3_(
    metal::float3 v_1
) {
    float _e2 = f32_flush_subnormal(v_1.x);
    float _e4 = f32_flush_subnormal(v_1.y);
    float _e6 = f32_flush_subnormal(v_1.z);
    return metal::float3(_e2, _e4, _e6);
}

uint f32_sanitized_bits(
    float x_2
) {
    uint bits_2 = as_type<uint>(x_2);
    uint magnitude = bits_2 & 2147483647u;
    if (magnitude > F32_EXPONENT) {
        return 0u;
    }
    if (magnitude == F32_EXPONENT) {
        return (bits_2 & F32_SIGN) | F32_MAX_BITS;
    }
    if (magnitude < 8388608u) {
        return bits_2 & F32_SIGN;
    }
    return bits_2;
}

metal::uint3 encode_f32_(
    metal::float3 c
) {
    uint _e2 = f32_sanitized_bits(c.x);
    uint _e4 = f32_sanitized_bits(c.y);
    uint _e6 = f32_sanitized_bits(c.z);
    return metal::uint3(_e2, _e4, _e6);
}

metal::float3 decode_f32_(
    metal::uint3 w
) {
    return as_type<metal::float3>(w);
}

metal::uint2 encode_f16_(
    metal::float3 c_1
) {
    metal::uint3 _e1 = encode_f32_(c_1);
    metal::float3 s = metal::clamp(as_type<metal::float3>(_e1), metal::float3(-65504.0), metal::float3(65504.0));
    return metal::uint2(as_type<uint>(half2(s.xy)), as_type<uint>(half2(metal::float2(s.z, 0.0))));
}

metal::float3 decode_f16_(
    metal::uint2 w_1
) {
    return metal::float3(float2(as_type<half2>(w_1.x)), float2(as_type<half2>(w_1.y)).x);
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
    float x_3,
    uint mantissa_bits
) {
    uint encoded = {};
    uint max_finite = (30u << mantissa_bits) | ((1u << mantissa_bits) - 1u);
    uint _e9 = f32_sanitized_bits(x_3);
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
    uint w_2,
    uint mantissa_bits_1
) {
    uint exponent_1 = w_2 >> mantissa_bits_1;
    uint mantissa_1 = w_2 & ((1u << mantissa_bits_1) - 1u);
    if (exponent_1 == 0u) {
        return static_cast<float>(mantissa_1) * as_type<float>((113u - mantissa_bits_1) << 23u);
    }
    if (exponent_1 == 31u) {
        return as_type<float>(1191182336u | (((1u << mantissa_bits_1) - 1u) << (23u - mantissa_bits_1)));
    }
    return as_type<float>(((exponent_1 + 112u) << 23u) | (mantissa_1 << (23u - mantissa_bits_1)));
}

uint encode_r11g11b10f(
    metal::float3 c_2
) {
    uint _e3 = ufloat_from_f32_(c_2.x, 6u);
    uint _e6 = ufloat_from_f32_(c_2.y, 6u);
    uint _e12 = ufloat_from_f32_(c_2.z, 5u);
    return (_e3 | (_e6 << 11u)) | (_e12 << 22u);
}

metal::float3 decode_r11g11b10f(
    uint w_3
) {
    float _e4 = ufloat_to_f32_(w_3 & 2047u, 6u);
    float _e10 = ufloat_to_f32_((w_3 >> 11u) & 2047u, 6u);
    float _e14 = ufloat_to_f32_(w_3 >> 22u, 5u);
    return metal::float3(_e4, _e10, _e14);
}

uint rgb9e5_channel_bits(
    float x_4
) {
    bool local_6 = {};
    uint _e1 = f32_sanitized_bits(x_4);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local_6 = (_e1 >> 23u) == 0u;
    } else {
        local_6 = true;
    }
    bool _e14 = local_6;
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
    uint shift_2 = (126u + shared_exponent) - (bits >> 23u);
    if (shift_2 > 24u) {
        return 0u;
    }
    return (((bits & 8388607u) | 8388608u) + (1u << (shift_2 - 1u))) >> shift_2;
}

uint encode_rgb9e5_(
    metal::float3 c_3
) {
    int shared_exponent_1 = {};
    uint _e2 = rgb9e5_channel_bits(c_3.x);
    uint _e4 = rgb9e5_channel_bits(c_3.y);
    uint _e6 = rgb9e5_channel_bits(c_3.z);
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
    uint w_4
) {
    float scale = as_type<float>(((w_4 >> 27u) + 103u) << 23u);
    return metal::float3(static_cast<float>(w_4 & 511u), static_cast<float>((w_4 >> 9u) & 511u), static_cast<float>((w_4 >> 18u) & 511u)) * scale;
}

uint encoding_words(
    uint encoding
) {
    switch(encoding) {
        case 0u: {
            return 3u;
        }
        case 1u: {
            return 2u;
        }
        default: {
            return 1u;
        }
    }
}

metal::uint3 encode_words(
    uint encoding_1,
    metal::float3 c_4
) {
    switch(encoding_1) {
        case 0u: {
            metal::uint3 _e2 = encode_f32_(c_4);
            return _e2;
        }
        case 1u: {
            metal::uint2 _e3 = encode_f16_(c_4);
            return metal::uint3(_e3, 0u);
        }
        case 2u: {
            uint _e6 = encode_r11g11b10f(c_4);
            return metal::uint3(_e6, 0u, 0u);
        }
        default: {
            uint _e10 = encode_rgb9e5_(c_4);
            return metal::uint3(_e10, 0u, 0u);
        }
    }
}

metal::float3 decode_words(
    uint encoding_2,
    metal::uint3 w_5
) {
    switch(encoding_2) {
        case 0u: {
            metal::float3 _e2 = decode_f32_(w_5);
            return _e2;
        }
        case 1u: {
            metal::float3 _e4 = decode_f16_(w_5.xy);
            return _e4;
        }
        case 2u: {
            metal::float3 _e6 = decode_r11g11b10f(w_5.x);
            return _e6;
        }
        default: {
            metal::float3 _e8 = decode_rgb9e5_(w_5.x);
            return _e8;
        }
    }
}

uint volume_probe_count(
    constant VolumeParams& volume
) {
    uint _e3 = volume.counts[0];
    uint _e7 = volume.counts[1];
    uint _e12 = volume.counts[2];
    return (_e3 * _e7) * _e12;
}

uint naga_mod(uint lhs, uint rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

uint naga_div(uint lhs, uint rhs) {
    return lhs / metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_index3_(
    uint probe,
    constant VolumeParams& volume
) {
    metal::uint3 c_5 = volume.counts;
    return metal::uint3(naga_mod(probe, c_5.x), naga_mod(naga_div(probe, c_5.x), c_5.y), naga_div(probe, c_5.x * c_5.y));
}

metal::uint3 naga_mod(metal::uint3 lhs, metal::uint3 rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_logical(
    uint probe_1,
    constant VolumeParams& volume
) {
    metal::uint3 c_6 = volume.counts;
    metal::uint3 _e4 = volume_probe_index3_(probe_1, volume);
    metal::uint3 _e8 = volume.scroll;
    return naga_mod((_e4 + c_6) - _e8, c_6);
}

uint volume_probe_slot(
    metal::uint3 index,
    constant VolumeParams& volume
) {
    metal::uint3 c_7 = volume.counts;
    metal::uint3 _e6 = volume.scroll;
    metal::uint3 s_1 = naga_mod(index + _e6, c_7);
    return s_1.x + (c_7.x * (s_1.y + (c_7.y * s_1.z)));
}

metal::float3 volume_probe_position(
    uint probe_2,
    constant VolumeParams& volume
) {
    metal::float3 _e3 = volume.origin;
    metal::float3 _e6 = volume.spacing;
    metal::uint3 _e7 = volume_probe_logical(probe_2, volume);
    return _e3 + (_e6 * static_cast<metal::float3>(_e7));
}

metal::int3 naga_neg(metal::int3 val) {
    return as_type<metal::int3>(-as_type<metal::uint3>(val));
}

bool volume_probe_restarted(
    uint probe_3,
    constant VolumeParams& volume
) {
    metal::uint3 _e1 = volume_probe_logical(probe_3, volume);
    metal::int3 l = static_cast<metal::int3>(_e1);
    metal::uint3 _e5 = volume.counts;
    metal::int3 c_8 = static_cast<metal::int3>(_e5);
    metal::int3 d = volume.scroll_delta;
    metal::bool3 entered = ((d > metal::int3(0)) & (l >= as_type<metal::int3>(as_type<metal::uint3>(c_8) - as_type<metal::uint3>(d)))) | ((d < metal::int3(0)) & (l < naga_neg(d)));
    return metal::any(entered);
}

uint atlas_texel(
    uint probe_4,
    uint res,
    metal::uint2 t,
    constant VolumeParams& volume
) {
    uint tile = res + 2u;
    metal::uint3 _e5 = volume_probe_index3_(probe_4, volume);
    uint _e10 = volume.counts[0];
    uint column = _e5.x + (_e10 * _e5.z);
    uint _e17 = volume.counts[0];
    uint _e22 = volume.counts[2];
    uint width = (tile * _e17) * _e22;
    return ((((_e5.y * tile) + t.y) * width) + (column * tile)) + t.x;
}

uint distance_words(
    uint encoding_3
) {
    return (encoding_3 == ENCODING_F32_) ? 2u : 1u;
}

float usable(
    float x_5
) {
    bool local_7 = {};
    bool _e1 = f32_is_finite(x_5);
    if (_e1) {
        local_7 = x_5 > 0.0;
    } else {
        local_7 = false;
    }
    bool _e7 = local_7;
    return _e7 ? x_5 : 0.0;
}

ProbeNeed probe_need(
    uint probe_5,
    constant VolumeParams& volume,
    device type_12 const& probe_data,
    device type_12 const& probe_variability,
    device type_13 const& probe_importance,
    device type_10 const& probe_events,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_8 = {};
    bool local_9 = {};
    metal::float4 stats = {};
    uint full_1 = volume.rays_per_probe;
    uint _e6 = volume.fixed_rays;
    uint fixed = metal::min(_e6, full_1);
    bool _e8 = volume_probe_restarted(probe_5, volume);
    if (!(_e8)) {
        float _e15 = probe_data[metal::min(unsigned(probe_5), (_buffer_sizes.size2 - 0 - 16) / 16)].w;
        local_8 = _e15 == PROBE_INACTIVE;
    } else {
        local_8 = false;
    }
    bool _e19 = local_8;
    if (_e19) {
        return ProbeNeed {fixed, 0.0};
    }
    if (!(_e8)) {
        uint _e27 = probe_events[metal::min(unsigned(probe_5), (_buffer_sizes.size5 - 0 - 4) / 4)];
        local_9 = _e27 != 0u;
    } else {
        local_9 = true;
    }
    bool young = local_9;
    metal::float4 _e34 = probe_variability[metal::min(unsigned(probe_5), (_buffer_sizes.size3 - 0 - 16) / 16)];
    stats = _e34;
    if (young) {
        stats = metal::float4(0.0);
    }
    float _e39 = stats.w;
    float age = metal::max(_e39, 0.0);
    float _e44 = volume.hysteresis;
    float windows = age * (1.0 - _e44);
    bool settled = windows >= SETTLED_WINDOWS;
    float _e51 = stats.y;
    float _e54 = stats.x;
    float _e57 = stats.x;
    float cv = (_e57 > 0.000000000000000000000000000001) ? (metal::sqrt(_e51) / _e54) : 0.0;
    float _e62 = usable(cv);
    float variability = settled ? _e62 : 0.0;
    float _e67 = probe_importance[metal::min(unsigned(probe_5), (_buffer_sizes.size4 - 0 - 4) / 4)];
    float _e68 = usable(_e67);
    float _e71 = volume.age_priority;
    float weight = _e68 * (variability + (_e71 / (1.0 + windows)));
    uint _e79 = volume.min_rotated_rays;
    float _e82 = usable(weight);
    return ProbeNeed {metal::min(fixed + _e79, full_1), _e82};
}

uint naga_f2u32(float value) {
    return static_cast<uint>(metal::clamp(value, 0.0, 4294967000.0));
}

uint probe_share(
    ProbeNeed need,
    float lambda,
    constant VolumeParams& volume
) {
    if (need.weight == 0.0) {
        return 0u;
    }
    uint _e8 = volume.rays_per_probe;
    uint cap = _e8 - need.floor;
    float granules = metal::min(metal::floor(lambda * need.weight), static_cast<float>(naga_div(cap, RAY_GRANULE) + 1u));
    return metal::min(RAY_GRANULE * naga_f2u32(granules), cap);
}

uint workgroup_sum(
    uint lane_1,
    uint rays,
    threadgroup type_14& lane_rays
) {
    uint stride = 128u;
    lane_rays.inner[metal::min(unsigned(lane_1), 255u)] = rays;
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            uint _e22 = stride;
            stride = naga_div(_e22, 2u);
        }
        loop_init = false;
        uint _e6 = stride;
        if (_e6 > 0u) {
        } else {
            break;
        }
        {
            uint _e9 = stride;
            if (lane_1 < _e9) {
                uint _e15 = lane_rays.inner[metal::min(unsigned(lane_1), 255u)];
                uint _e17 = stride;
                uint _e20 = lane_rays.inner[metal::min(unsigned(lane_1 + _e17), 255u)];
                lane_rays.inner[metal::min(unsigned(lane_1), 255u)] = _e15 + _e20;
            }
            metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
        }
    }
    uint sum = lane_rays.inner[0];
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    return sum;
}

metal::uint2 workgroup_scan(
    uint lane_2,
    uint value,
    threadgroup type_14& lane_rays
) {
    uint offset = 1u;
    uint add = {};
    lane_rays.inner[metal::min(unsigned(lane_2), 255u)] = value;
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    uint2 loop_bound_1 = uint2(4294967295u);
    bool loop_init_1 = true;
    while(true) {
        if (metal::all(loop_bound_1 == uint2(0u))) { break; }
        loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
        if (!loop_init_1) {
            uint _e25 = offset;
            offset = _e25 * 2u;
        }
        loop_init_1 = false;
        uint _e6 = offset;
        if (_e6 < BUDGET_THREADS) {
        } else {
            break;
        }
        {
            add = 0u;
            uint _e11 = offset;
            if (lane_2 >= _e11) {
                uint _e14 = offset;
                uint _e17 = lane_rays.inner[metal::min(unsigned(lane_2 - _e14), 255u)];
                add = _e17;
            }
            metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
            uint _e22 = lane_rays.inner[metal::min(unsigned(lane_2), 255u)];
            uint _e23 = add;
            lane_rays.inner[metal::min(unsigned(lane_2), 255u)] = _e22 + _e23;
            metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
        }
    }
    uint _e30 = lane_rays.inner[metal::min(unsigned(lane_2), 255u)];
    uint _e33 = lane_rays.inner[255];
    metal::uint2 scan = metal::uint2(_e30, _e33);
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    return scan;
}

struct allocate_raysInput {
};
[[max_total_threads_per_threadgroup(256)]] kernel void allocate_rays(
  uint lane [[thread_index_in_threadgroup]]
, constant VolumeParams& volume [[buffer(1)]]
, device type_10& ray_data_ [[buffer(0)]]
, device type_12 const& probe_data [[buffer(2)]]
, device type_12& probe_variability [[buffer(3)]]
, device type_13 const& probe_importance [[buffer(4)]]
, device type_10& probe_events [[buffer(5)]]
, threadgroup type_14& lane_rays
, constant _mslBufferSizes& _buffer_sizes [[buffer(6)]]
) {
    bool local = {};
    bool local_1 = {};
    bool local_2 = {};
    bool local_3 = {};
    uint floors = 0u;
    uint p = {};
    uint lo = 0u;
    uint hi = 2139095040u;
    uint spent_lo = 0u;
    uint step = 0u;
    uint spent = {};
    uint p_1 = {};
    uint base = 0u;
    uint steps_before = 0u;
    uint start = 0u;
    uint count = {};
    uint step_1 = {};
    uint p_2 = {};
    uint _e1 = volume_probe_count(volume);
    if (!((((2u * _e1) + 2u) > (1 + (_buffer_sizes.size1 - 0 - 4) / 4)))) {
        local = _e1 > (1 + (_buffer_sizes.size2 - 0 - 16) / 16);
    } else {
        local = true;
    }
    bool _e16 = local;
    if (!(_e16)) {
        local_1 = _e1 > (1 + (_buffer_sizes.size3 - 0 - 16) / 16);
    } else {
        local_1 = true;
    }
    bool _e24 = local_1;
    if (!(_e24)) {
        local_2 = _e1 > (1 + (_buffer_sizes.size4 - 0 - 4) / 4);
    } else {
        local_2 = true;
    }
    bool _e32 = local_2;
    if (!(_e32)) {
        local_3 = _e1 > (1 + (_buffer_sizes.size5 - 0 - 4) / 4);
    } else {
        local_3 = true;
    }
    bool _e40 = local_3;
    if (_e40) {
        return;
    }
    p = lane;
    uint2 loop_bound_2 = uint2(4294967295u);
    bool loop_init_2 = true;
    while(true) {
        if (metal::all(loop_bound_2 == uint2(0u))) { break; }
        loop_bound_2 -= uint2(loop_bound_2.y == 0u, 1u);
        if (!loop_init_2) {
            uint _e51 = p;
            p = _e51 + BUDGET_THREADS;
        }
        loop_init_2 = false;
        uint _e44 = p;
        if (_e44 < _e1) {
        } else {
            break;
        }
        {
            uint _e46 = floors;
            uint _e47 = p;
            ProbeNeed _e48 = probe_need(_e47, volume, probe_data, probe_variability, probe_importance, probe_events, _buffer_sizes);
            floors = _e46 + _e48.floor;
        }
    }
    uint _e54 = floors;
    uint _e55 = workgroup_sum(lane, _e54, lane_rays);
    uint _e59 = volume.ray_budget;
    uint _e63 = volume.ray_budget;
    uint spare = (_e63 > _e55) ? (_e59 - _e55) : 0u;
    uint2 loop_bound_3 = uint2(4294967295u);
    bool loop_init_3 = true;
    while(true) {
        if (metal::all(loop_bound_3 == uint2(0u))) { break; }
        loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
        if (!loop_init_3) {
            uint _e101 = step;
            step = _e101 + 1u;
        }
        loop_init_3 = false;
        uint _e74 = step;
        if (_e74 < LAMBDA_STEPS) {
        } else {
            break;
        }
        {
            uint _e77 = lo;
            uint _e78 = hi;
            uint _e79 = lo;
            uint mid = _e77 + naga_div(_e78 - _e79, 2u);
            spent = 0u;
            p_1 = lane;
            uint2 loop_bound_4 = uint2(4294967295u);
            bool loop_init_4 = true;
            while(true) {
                if (metal::all(loop_bound_4 == uint2(0u))) { break; }
                loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
                if (!loop_init_4) {
                    uint _e95 = p_1;
                    p_1 = _e95 + BUDGET_THREADS;
                }
                loop_init_4 = false;
                uint _e87 = p_1;
                if (_e87 < _e1) {
                } else {
                    break;
                }
                {
                    uint _e89 = spent;
                    uint _e90 = p_1;
                    ProbeNeed _e91 = probe_need(_e90, volume, probe_data, probe_variability, probe_importance, probe_events, _buffer_sizes);
                    uint _e93 = probe_share(_e91, as_type<float>(mid), volume);
                    spent = _e89 + _e93;
                }
            }
            uint _e98 = spent;
            uint _e99 = workgroup_sum(lane, _e98, lane_rays);
            if (_e99 <= spare) {
                lo = mid;
                spent_lo = _e99;
            } else {
                hi = mid;
            }
        }
    }
    uint _e104 = spent_lo;
    uint left = spare - metal::min(_e104, spare);
    uint2 loop_bound_5 = uint2(4294967295u);
    bool loop_init_5 = true;
    while(true) {
        if (metal::all(loop_bound_5 == uint2(0u))) { break; }
        loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
        if (!loop_init_5) {
            uint _e166 = start;
            start = _e166 + BUDGET_THREADS;
        }
        loop_init_5 = false;
        uint _e113 = start;
        if (_e113 < _e1) {
        } else {
            break;
        }
        {
            uint _e115 = start;
            uint p_3 = _e115 + lane;
            count = 0u;
            step_1 = 0u;
            if (p_3 < _e1) {
                ProbeNeed _e122 = probe_need(p_3, volume, probe_data, probe_variability, probe_importance, probe_events, _buffer_sizes);
                uint _e123 = lo;
                uint _e125 = probe_share(_e122, as_type<float>(_e123), volume);
                count = _e122.floor + _e125;
                uint _e128 = hi;
                uint _e130 = probe_share(_e122, as_type<float>(_e128), volume);
                step_1 = _e130 - _e125;
            }
            uint _e132 = step_1;
            metal::uint2 _e133 = workgroup_scan(lane, _e132, lane_rays);
            uint _e134 = steps_before;
            if ((_e134 + _e133.x) <= left) {
                uint _e138 = count;
                uint _e139 = step_1;
                count = _e138 + _e139;
            }
            uint _e141 = steps_before;
            steps_before = _e141 + _e133.y;
            uint _e144 = count;
            metal::uint2 _e145 = workgroup_scan(lane, _e144, lane_rays);
            if (p_3 < _e1) {
                uint _e151 = base;
                uint _e154 = count;
                ray_data_[metal::min(unsigned(2u * p_3), (_buffer_sizes.size1 - 0 - 4) / 4)] = (_e151 + _e145.x) - _e154;
                uint _e162 = count;
                ray_data_[metal::min(unsigned((2u * p_3) + 1u), (_buffer_sizes.size1 - 0 - 4) / 4)] = _e162;
            }
            uint _e163 = base;
            base = _e163 + _e145.y;
        }
    }
    if (lane == 0u) {
        uint _e175 = base;
        ray_data_[metal::min(unsigned(2u * _e1), (_buffer_sizes.size1 - 0 - 4) / 4)] = _e175;
        ray_data_[metal::min(unsigned((2u * _e1) + 1u), (_buffer_sizes.size1 - 0 - 4) / 4)] = 0u;
    }
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    p_2 = lane;
    uint2 loop_bound_6 = uint2(4294967295u);
    bool loop_init_6 = true;
    while(true) {
        if (metal::all(loop_bound_6 == uint2(0u))) { break; }
        loop_bound_6 -= uint2(loop_bound_6.y == 0u, 1u);
        if (!loop_init_6) {
            uint _e214 = p_2;
            p_2 = _e214 + BUDGET_THREADS;
        }
        loop_init_6 = false;
        uint _e184 = p_2;
        if (_e184 < _e1) {
        } else {
            break;
        }
        {
            uint _e187 = p_2;
            uint _e189 = probe_events[metal::min(unsigned(_e187), (_buffer_sizes.size5 - 0 - 4) / 4)];
            if (_e189 != 0u) {
                uint _e193 = p_2;
                probe_variability[metal::min(unsigned(_e193), (_buffer_sizes.size3 - 0 - 16) / 16)].w = 0.0;
            }
            uint _e198 = p_2;
            uint _e200 = probe_events[metal::min(unsigned(_e198), (_buffer_sizes.size5 - 0 - 4) / 4)];
            if ((_e200 & EVENT_SWITCHED) != 0u) {
                uint _e206 = p_2;
                probe_variability[metal::min(unsigned(_e206), (_buffer_sizes.size3 - 0 - 16) / 16)].z = 0.0;
            }
            uint _e211 = p_2;
            probe_events[metal::min(unsigned(_e211), (_buffer_sizes.size5 - 0 - 4) / 4)] = 0u;
        }
    }
    return;
}
