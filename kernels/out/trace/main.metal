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
    uint size8;
};

struct BvhNode {
    metal::packed_float3 lo;
    uint left_or_first;
    metal::packed_float3 hi;
    uint count;
};
struct BvhTriangle {
    metal::packed_float3 v0_;
    uint material;
    metal::packed_float3 v1_;
    uint source;
    metal::packed_float3 v2_;
    uint mesh;
};
struct type_10 {
    metal::float4 inner[3];
};
struct BvhInstance {
    type_10 world_to_object;
    uint blas_root;
    uint source;
    uint pad0_;
    uint pad1_;
};
struct BvhParams {
    uint tlas_root;
    uint instance_count;
    uint pad0_;
    uint pad1_;
};
typedef BvhNode type_11[1];
typedef BvhTriangle type_12[1];
typedef BvhInstance type_13[1];
struct Hit {
    float t;
    uint triangle;
    float u;
    float v;
    bool front;
    char _pad5[3];
    uint instance;
};
struct Shear {
    uint kx;
    uint ky;
    uint kz;
    char _pad3[4];
    metal::float3 s;
};
struct type_14 {
    uint inner[64];
};
struct ShadeMaterial {
    metal::packed_float3 albedo;
    uint pad0_;
    metal::packed_float3 emission;
    uint pad1_;
};
struct ShadeLight {
    metal::packed_float3 vector;
    uint kind;
    metal::packed_float3 power;
    float range;
    metal::packed_float3 spot_direction;
    float cos_outer;
    float cos_inner;
    uint pad0_;
    uint pad1_;
    uint pad2_;
};
struct ShadeParams {
    metal::packed_float3 sky_zenith;
    uint light_count;
    metal::packed_float3 sky_horizon;
    uint sky_gradient;
};
typedef ShadeMaterial type_15[1];
typedef ShadeLight type_16[1];
struct TraceParams {
    metal::float3x3 rotation;
    metal::packed_float3 origin;
    uint rays_per_probe;
    metal::packed_float3 spacing;
    uint fixed_rays;
    metal::packed_uint3 counts;
    float max_distance;
    float backface_scale;
    uint pad0_;
    uint pad1_;
    uint pad2_;
};
typedef uint type_17[1];
constant uint SFIB_GOLDEN_Q32_ = 2654435769u;
constant float SFIB_HALF_PI = 1.5707964;
constant float SFIB_SQRT_HALF = 0.70710677;
constant uint F32_SIGN = 2147483648u;
constant uint F32_EXPONENT = 2139095040u;
constant uint F32_MAX_BITS = 2139095039u;
constant float F16_MAX = 65504.0;
constant uint RGB9E5_MAX_BITS = 1199538176u;
constant uint ENCODING_F32_ = 0u;
constant uint ENCODING_F16_ = 1u;
constant uint ENCODING_R11G11B10F = 2u;
constant uint ENCODING_RGB9E5_ = 3u;
constant uint BVH_NO_HIT = 4294967295u;
constant uint BVH_STACK = 64u;
constant float PI = 3.1415927;
constant uint LIGHT_SUN = 0u;
constant uint LIGHT_POINT = 1u;
constant uint LIGHT_SPOT = 2u;
constant float SUN_DISTANCE = 1000000000000000000000000000000.0;
constant uint WORKGROUP_SIZE = 64u;
constant uint RAY_ENCODING = 0u;

metal::float2 sfib_cos_sin_turns(
    uint turns
) {
    uint quadrant = turns >> 22u;
    float f = static_cast<float>(turns & 4194303u) * 0.00000023841858;
    float x_3 = (f - 0.5) * SFIB_HALF_PI;
    float x2_ = x_3 * x_3;
    float s_2 = x_3 * (1.0 + (x2_ * (-0.16666667 + (x2_ * (0.008333334 + (x2_ * (-0.0001984127 + (x2_ * 0.0000027557319))))))));
    float c_5 = 1.0 + (x2_ * (-0.5 + (x2_ * (0.041666668 + (x2_ * (-0.0013888889 + (x2_ * (0.000024801588 + (x2_ * -0.0000002755732)))))))));
    float cos_a = (c_5 - s_2) * SFIB_SQRT_HALF;
    float sin_a = (s_2 + c_5) * SFIB_SQRT_HALF;
    switch(quadrant) {
        case 0u: {
            return metal::float2(cos_a, sin_a);
        }
        case 1u: {
            return metal::float2(-(sin_a), cos_a);
        }
        case 2u: {
            return metal::float2(-(cos_a), -(sin_a));
        }
        default: {
            return metal::float2(sin_a, -(cos_a));
        }
    }
}

metal::float3 sfib_direction(
    uint i,
    uint n
) {
    uint turns_1 = (i * SFIB_GOLDEN_Q32_) >> 8u;
    metal::float2 _e6 = sfib_cos_sin_turns(turns_1);
    float nf = static_cast<float>(n);
    float cos_theta = static_cast<float>(as_type<int>(as_type<uint>(as_type<int>(as_type<uint>(static_cast<int>(n)) - as_type<uint>(as_type<int>(as_type<uint>(2) * as_type<uint>(static_cast<int>(i)))))) - as_type<uint>(1))) / nf;
    float sin_theta = metal::sqrt(static_cast<float>((2u * i) + 1u) * static_cast<float>(((2u * n) - (2u * i)) - 1u)) / nf;
    return metal::float3(_e6.x * sin_theta, _e6.y * sin_theta, cos_theta);
}

metal::float3 probe_ray_direction(
    uint i_1,
    uint n_1,
    uint fixed,
    metal::float3x3 rotation
) {
    uint fixed_count = metal::min(fixed, n_1);
    if (i_1 < fixed_count) {
        metal::float3 _e6 = sfib_direction(i_1, fixed_count);
        return _e6;
    }
    metal::float3 _e9 = sfib_direction(i_1 - fixed_count, n_1 - fixed_count);
    return rotation * _e9;
}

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

metal::uint3 encode_f32_(
    metal::float3 c
) {
    uint _e2 = f32_sanitized_bits(c.x);
    uint _e4 = f32_sanitized_bits(c.y);
    uint _e6 = f32_sanitized_bits(c.z);
    return metal::uint3(_e2, _e4, _e6);
}

metal::uint2 encode_f16_(
    metal::float3 c_1
) {
    metal::uint3 _e1 = encode_f32_(c_1);
    metal::float3 s_3 = metal::clamp(as_type<metal::float3>(_e1), metal::float3(-65504.0), metal::float3(65504.0));
    return metal::uint2(as_type<uint>(half2(s_3.xy)), as_type<uint>(half2(metal::float2(s_3.z, 0.0))));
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

uint encode_r11g11b10f(
    metal::float3 c_2
) {
    uint _e3 = ufloat_from_f32_(c_2.x, 6u);
    uint _e6 = ufloat_from_f32_(c_2.y, 6u);
    uint _e12 = ufloat_from_f32_(c_2.z, 5u);
    return (_e3 | (_e6 << 11u)) | (_e12 << 22u);
}

uint rgb9e5_channel_bits(
    float x_2
) {
    bool local_1 = {};
    uint _e1 = f32_sanitized_bits(x_2);
    if (!(((_e1 & F32_SIGN) != 0u))) {
        local_1 = (_e1 >> 23u) == 0u;
    } else {
        local_1 = true;
    }
    bool _e14 = local_1;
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

metal::float3 bvh_safe_direction(
    metal::float3 d
) {
    metal::float3 tiny = metal::select(metal::float3(-0.000000000000000000000000000001), metal::float3(0.000000000000000000000000000001), d >= metal::float3(0.0));
    return metal::select(d, tiny, metal::abs(d) < metal::float3(0.000000000000000000000000000001));
}

float bvh_slab(
    metal::float3 lo,
    metal::float3 hi,
    metal::float3 origin,
    metal::float3 inv_dir,
    float t_max
) {
    metal::float3 t0_ = (lo - origin) * inv_dir;
    metal::float3 t1_ = (hi - origin) * inv_dir;
    metal::float3 near = metal::min(t0_, t1_);
    metal::float3 far = metal::max(t0_, t1_);
    float enter = metal::max(metal::max(near.x, near.y), metal::max(near.z, 0.0));
    float exit = metal::min(metal::min(far.x, far.y), metal::min(far.z, t_max));
    return (enter <= exit) ? enter : -1.0;
}

uint naga_mod(uint lhs, uint rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

Shear bvh_shear(
    metal::float3 d_1
) {
    uint kz = 2u;
    bool local_2 = {};
    uint kx = {};
    uint ky = {};
    metal::float3 a = metal::abs(d_1);
    if (a.x > a.y) {
        local_2 = a.x > a.z;
    } else {
        local_2 = false;
    }
    bool _e13 = local_2;
    if (_e13) {
        kz = 0u;
    } else {
        if (a.y > a.z) {
            kz = 1u;
        }
    }
    uint _e19 = kz;
    kx = naga_mod(_e19 + 1u, 3u);
    uint _e25 = kx;
    ky = naga_mod(_e25 + 1u, 3u);
    uint _e31 = kz;
    if (d_1[metal::min(unsigned(_e31), 2u)] < 0.0) {
        uint swap = kx;
        uint _e36 = ky;
        kx = _e36;
        ky = swap;
    }
    uint _e37 = kx;
    uint _e38 = ky;
    uint _e39 = kz;
    uint _e40 = kx;
    uint _e42 = kz;
    uint _e45 = ky;
    uint _e47 = kz;
    uint _e50 = kz;
    return Shear {_e37, _e38, _e39, {}, metal::float3(d_1[metal::min(unsigned(_e40), 2u)] / d_1[metal::min(unsigned(_e42), 2u)], d_1[metal::min(unsigned(_e45), 2u)] / d_1[metal::min(unsigned(_e47), 2u)], 1.0 / d_1[metal::min(unsigned(_e50), 2u)])};
}

float bvh_edge(
    metal::float2 p,
    metal::float2 q
) {
    bool local_3 = {};
    bool local_4 = {};
    if (!((p.x < q.x))) {
        if (p.x == q.x) {
            local_4 = p.y < q.y;
        } else {
            local_4 = false;
        }
        bool _e17 = local_4;
        local_3 = _e17;
    } else {
        local_3 = true;
    }
    bool _e19 = local_3;
    if (_e19) {
        return (p.x * q.y) - (p.y * q.x);
    }
    return -(((q.x * p.y) - (q.y * p.x)));
}

metal::float4 bvh_triangle(
    metal::float3 v0_,
    metal::float3 v1_,
    metal::float3 v2_,
    metal::float3 origin_1,
    Shear sh,
    float t_max_1
) {
    bool local_5 = {};
    bool local_6 = {};
    bool local_7 = {};
    bool local_8 = {};
    bool local_9 = {};
    bool local_10 = {};
    metal::float3 a_1 = v0_ - origin_1;
    metal::float3 b = v1_ - origin_1;
    metal::float3 c_6 = v2_ - origin_1;
    metal::float2 a2_ = metal::float2(a_1[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * a_1[metal::min(unsigned(sh.kz), 2u)]), a_1[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * a_1[metal::min(unsigned(sh.kz), 2u)]));
    metal::float2 b2_ = metal::float2(b[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * b[metal::min(unsigned(sh.kz), 2u)]), b[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * b[metal::min(unsigned(sh.kz), 2u)]));
    metal::float2 c2_ = metal::float2(c_6[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * c_6[metal::min(unsigned(sh.kz), 2u)]), c_6[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * c_6[metal::min(unsigned(sh.kz), 2u)]));
    float _e60 = bvh_edge(c2_, b2_);
    float _e61 = bvh_edge(a2_, c2_);
    float _e62 = bvh_edge(b2_, a2_);
    metal::float4 miss = metal::float4(-1.0, 0.0, 0.0, 0.0);
    if (!((_e60 < 0.0))) {
        local_5 = _e61 < 0.0;
    } else {
        local_5 = true;
    }
    bool _e76 = local_5;
    if (!(_e76)) {
        local_6 = _e62 < 0.0;
    } else {
        local_6 = true;
    }
    bool _e83 = local_6;
    if (_e83) {
        if (!((_e60 > 0.0))) {
            local_8 = _e61 > 0.0;
        } else {
            local_8 = true;
        }
        bool _e94 = local_8;
        if (!(_e94)) {
            local_9 = _e62 > 0.0;
        } else {
            local_9 = true;
        }
        bool _e101 = local_9;
        local_7 = _e101;
    } else {
        local_7 = false;
    }
    bool _e103 = local_7;
    if (_e103) {
        return miss;
    }
    float det = (_e60 + _e61) + _e62;
    if (det == 0.0) {
        return miss;
    }
    float t_scaled = ((_e60 * (sh.s.z * a_1[metal::min(unsigned(sh.kz), 2u)])) + (_e61 * (sh.s.z * b[metal::min(unsigned(sh.kz), 2u)]))) + (_e62 * (sh.s.z * c_6[metal::min(unsigned(sh.kz), 2u)]));
    float t = t_scaled / det;
    if (t > 0.0) {
        local_10 = t < t_max_1;
    } else {
        local_10 = false;
    }
    bool _e135 = local_10;
    if (!(_e135)) {
        return miss;
    }
    return metal::float4(t, _e61 / det, _e62 / det, det);
}

metal::uint3 bvh_push_order(
    uint left,
    float t_left,
    float t_right
) {
    bool local_11 = {};
    bool hit_left = t_left >= 0.0;
    bool hit_right = t_right >= 0.0;
    if (hit_left) {
        local_11 = hit_right;
    } else {
        local_11 = false;
    }
    bool _e10 = local_11;
    if (_e10) {
        if (t_left <= t_right) {
            return metal::uint3(left + 1u, left, 2u);
        }
        return metal::uint3(left, left + 1u, 2u);
    }
    if (hit_left) {
        return metal::uint3(left, 0u, 1u);
    }
    if (hit_right) {
        return metal::uint3(left + 1u, 0u, 1u);
    }
    return metal::uint3(0u, 0u, 0u);
}

metal::float3 bvh_transform(
    type_10 m,
    metal::float3 p_1,
    float w_1
) {
    metal::float4 h = metal::float4(p_1, w_1);
    return metal::float3(metal::dot(m.inner[0], h), metal::dot(m.inner[1], h), metal::dot(m.inner[2], h));
}

Hit bvh_trace(
    metal::float3 origin_2,
    metal::float3 direction,
    float t_max_in,
    bool any_hit,
    constant BvhParams& bvh_params,
    device type_11 const& bvh_nodes,
    device type_12 const& bvh_triangles,
    device type_13 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit = {};
    type_14 top_stack = {};
    uint top = 0u;
    uint s = {};
    bool local_12 = {};
    uint k = {};
    type_14 stack = {};
    uint size = {};
    uint s_1 = {};
    bool local_13 = {};
    uint j = {};
    hit = Hit {t_max_in, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e13 = bvh_params.instance_count;
    if (_e13 == 0u) {
        Hit _e16 = hit;
        return _e16;
    }
    metal::float3 _e17 = bvh_safe_direction(direction);
    metal::float3 world_inv = metal::float3(1.0) / _e17;
    uint _e27 = bvh_params.tlas_root;
    top_stack.inner[0] = _e27;
    top = 1u;
    uint2 loop_bound = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        uint _e29 = top;
        if (_e29 > 0u) {
        } else {
            break;
        }
        {
            uint _e32 = top;
            top = _e32 - 1u;
            uint _e36 = top;
            uint _e38 = top_stack.inner[metal::min(unsigned(_e36), 63u)];
            BvhNode node = bvh_nodes[metal::min(unsigned(_e38), (_buffer_sizes.size1 - 0 - 32) / 32)];
            float _e44 = hit.t;
            float _e45 = bvh_slab(node.lo, node.hi, origin_2, world_inv, _e44);
            if (_e45 < 0.0) {
                continue;
            }
            if (node.count == 0u) {
                BvhNode left_1 = bvh_nodes[metal::min(unsigned(node.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                BvhNode right = bvh_nodes[metal::min(unsigned(node.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                float _e64 = hit.t;
                float _e65 = bvh_slab(left_1.lo, left_1.hi, origin_2, world_inv, _e64);
                float _e69 = hit.t;
                float _e70 = bvh_slab(right.lo, right.hi, origin_2, world_inv, _e69);
                metal::uint3 _e72 = bvh_push_order(node.left_or_first, _e65, _e70);
                s = 0u;
                uint2 loop_bound_1 = uint2(4294967295u);
                bool loop_init = true;
                while(true) {
                    if (metal::all(loop_bound_1 == uint2(0u))) { break; }
                    loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
                    if (!loop_init) {
                        uint _e92 = s;
                        s = _e92 + 1u;
                    }
                    loop_init = false;
                    uint _e75 = s;
                    if (_e75 < _e72.z) {
                        uint _e80 = top;
                        local_12 = _e80 < BVH_STACK;
                    } else {
                        local_12 = false;
                    }
                    bool _e84 = local_12;
                    if (_e84) {
                    } else {
                        break;
                    }
                    {
                        uint _e85 = top;
                        uint _e87 = s;
                        top_stack.inner[metal::min(unsigned(_e85), 63u)] = _e72[metal::min(unsigned(_e87), 2u)];
                        uint _e89 = top;
                        top = _e89 + 1u;
                    }
                }
                continue;
            }
            k = 0u;
            uint2 loop_bound_2 = uint2(4294967295u);
            bool loop_init_1 = true;
            while(true) {
                if (metal::all(loop_bound_2 == uint2(0u))) { break; }
                loop_bound_2 -= uint2(loop_bound_2.y == 0u, 1u);
                if (!loop_init_1) {
                    uint _e228 = k;
                    k = _e228 + 1u;
                }
                loop_init_1 = false;
                uint _e97 = k;
                if (_e97 < node.count) {
                } else {
                    break;
                }
                {
                    uint _e101 = k;
                    uint instance_index = node.left_or_first + _e101;
                    BvhInstance instance = bvh_instances[metal::min(unsigned(instance_index), (_buffer_sizes.size3 - 0 - 64) / 64)];
                    metal::float3 _e108 = bvh_transform(instance.world_to_object, origin_2, 1.0);
                    metal::float3 _e111 = bvh_transform(instance.world_to_object, direction, 0.0);
                    metal::float3 _e112 = bvh_safe_direction(_e111);
                    metal::float3 inv = metal::float3(1.0) / _e112;
                    metal::float3 _e116 = bvh_safe_direction(_e111);
                    Shear _e117 = bvh_shear(_e116);
                    stack = type_14 {};
                    size = 1u;
                    stack.inner[0] = instance.blas_root;
                    uint2 loop_bound_3 = uint2(4294967295u);
                    while(true) {
                        if (metal::all(loop_bound_3 == uint2(0u))) { break; }
                        loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
                        uint _e124 = size;
                        if (_e124 > 0u) {
                        } else {
                            break;
                        }
                        {
                            uint _e127 = size;
                            size = _e127 - 1u;
                            uint _e131 = size;
                            uint _e133 = stack.inner[metal::min(unsigned(_e131), 63u)];
                            BvhNode n_6 = bvh_nodes[metal::min(unsigned(_e133), (_buffer_sizes.size1 - 0 - 32) / 32)];
                            float _e139 = hit.t;
                            float _e140 = bvh_slab(n_6.lo, n_6.hi, _e108, inv, _e139);
                            if (_e140 < 0.0) {
                                continue;
                            }
                            if (n_6.count == 0u) {
                                BvhNode left_2 = bvh_nodes[metal::min(unsigned(n_6.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                BvhNode right_1 = bvh_nodes[metal::min(unsigned(n_6.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                float _e159 = hit.t;
                                float _e160 = bvh_slab(left_2.lo, left_2.hi, _e108, inv, _e159);
                                float _e164 = hit.t;
                                float _e165 = bvh_slab(right_1.lo, right_1.hi, _e108, inv, _e164);
                                metal::uint3 _e167 = bvh_push_order(n_6.left_or_first, _e160, _e165);
                                s_1 = 0u;
                                uint2 loop_bound_4 = uint2(4294967295u);
                                bool loop_init_2 = true;
                                while(true) {
                                    if (metal::all(loop_bound_4 == uint2(0u))) { break; }
                                    loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
                                    if (!loop_init_2) {
                                        uint _e187 = s_1;
                                        s_1 = _e187 + 1u;
                                    }
                                    loop_init_2 = false;
                                    uint _e170 = s_1;
                                    if (_e170 < _e167.z) {
                                        uint _e175 = size;
                                        local_13 = _e175 < BVH_STACK;
                                    } else {
                                        local_13 = false;
                                    }
                                    bool _e179 = local_13;
                                    if (_e179) {
                                    } else {
                                        break;
                                    }
                                    {
                                        uint _e180 = size;
                                        uint _e182 = s_1;
                                        stack.inner[metal::min(unsigned(_e180), 63u)] = _e167[metal::min(unsigned(_e182), 2u)];
                                        uint _e184 = size;
                                        size = _e184 + 1u;
                                    }
                                }
                                continue;
                            }
                            j = 0u;
                            uint2 loop_bound_5 = uint2(4294967295u);
                            bool loop_init_3 = true;
                            while(true) {
                                if (metal::all(loop_bound_5 == uint2(0u))) { break; }
                                loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
                                if (!loop_init_3) {
                                    uint _e225 = j;
                                    j = _e225 + 1u;
                                }
                                loop_init_3 = false;
                                uint _e192 = j;
                                if (_e192 < n_6.count) {
                                } else {
                                    break;
                                }
                                {
                                    uint _e196 = j;
                                    uint index = n_6.left_or_first + _e196;
                                    BvhTriangle tri = bvh_triangles[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 48) / 48)];
                                    float _e205 = hit.t;
                                    metal::float4 _e206 = bvh_triangle(tri.v0_, tri.v1_, tri.v2_, _e108, _e117, _e205);
                                    if (_e206.x > 0.0) {
                                        metal::float3 normal = metal::cross(tri.v1_ - tri.v0_, tri.v2_ - tri.v0_);
                                        hit = Hit {_e206.x, index, _e206.y, _e206.z, metal::dot(normal, _e111) < 0.0, {}, instance_index};
                                        if (any_hit) {
                                            Hit _e224 = hit;
                                            return _e224;
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    Hit _e231 = hit;
    return _e231;
}

metal::float3 bvh_hit_normal(
    Hit hit_1,
    device type_12 const& bvh_triangles,
    device type_13 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    BvhTriangle tri_1 = bvh_triangles[metal::min(unsigned(hit_1.triangle), (_buffer_sizes.size2 - 0 - 48) / 48)];
    type_10 m_1 = bvh_instances[metal::min(unsigned(hit_1.instance), (_buffer_sizes.size3 - 0 - 64) / 64)].world_to_object;
    metal::float3 n_7 = metal::cross(tri_1.v1_ - tri_1.v0_, tri_1.v2_ - tri_1.v0_);
    metal::float3 world = metal::float3(((m_1.inner[0].x * n_7.x) + (m_1.inner[1].x * n_7.y)) + (m_1.inner[2].x * n_7.z), ((m_1.inner[0].y * n_7.x) + (m_1.inner[1].y * n_7.y)) + (m_1.inner[2].y * n_7.z), ((m_1.inner[0].z * n_7.x) + (m_1.inner[1].z * n_7.y)) + (m_1.inner[2].z * n_7.z));
    return metal::normalize(world);
}

metal::float3 sky_radiance(
    metal::float3 direction_1,
    constant ShadeParams& shade_params
) {
    uint _e3 = shade_params.sky_gradient;
    if (_e3 == 0u) {
        metal::float3 _e8 = shade_params.sky_zenith;
        return _e8;
    }
    float t_1 = metal::clamp(direction_1.y, 0.0, 1.0);
    metal::float3 _e15 = shade_params.sky_horizon;
    metal::float3 _e18 = shade_params.sky_zenith;
    metal::float3 _e21 = shade_params.sky_horizon;
    return _e15 + ((_e18 - _e21) * t_1);
}

metal::int3 naga_f2i32(metal::float3 value) {
    return static_cast<metal::int3>(metal::clamp(value, -2147483600.0, 2147483500.0));
}

metal::int3 naga_neg(metal::int3 val) {
    return as_type<metal::int3>(-as_type<metal::uint3>(val));
}

metal::float3 offset_ray_origin(
    metal::float3 p_2,
    metal::float3 n_2
) {
    metal::int3 steps = naga_f2i32(256.0 * n_2);
    metal::float3 moved = as_type<metal::float3>(as_type<metal::int3>(as_type<metal::uint3>(as_type<metal::int3>(p_2)) + as_type<metal::uint3>(metal::select(steps, naga_neg(steps), p_2 < metal::float3(0.0)))));
    return metal::select(moved, p_2 + (n_2 * 0.000015258789), metal::abs(p_2) < metal::float3(0.03125));
}

float range_window(
    float distance_1,
    float range
) {
    float x_4 = distance_1 / range;
    float w_2 = metal::clamp(1.0 - (((x_4 * x_4) * x_4) * x_4), 0.0, 1.0);
    return w_2 * w_2;
}

float spot_cone(
    float cos_angle,
    float cos_outer,
    float cos_inner
) {
    if (cos_inner <= cos_outer) {
        return (cos_angle >= cos_outer) ? 1.0 : 0.0;
    }
    float t_2 = metal::clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
    return (t_2 * t_2) * (3.0 - (2.0 * t_2));
}

metal::float3 direct_irradiance(
    metal::float3 p_3,
    metal::float3 n_3,
    constant BvhParams& bvh_params,
    device type_11 const& bvh_nodes,
    device type_12 const& bvh_triangles,
    device type_13 const& bvh_instances,
    device type_16 const& shade_lights,
    constant ShadeParams& shade_params,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float3 total = metal::float3(0.0);
    uint i_2 = 0u;
    bool local_14 = {};
    bool local_15 = {};
    float cone = {};
    bool local_16 = {};
    metal::float3 _e2 = offset_ray_origin(p_3, n_3);
    uint2 loop_bound_6 = uint2(4294967295u);
    bool loop_init_4 = true;
    while(true) {
        if (metal::all(loop_bound_6 == uint2(0u))) { break; }
        loop_bound_6 -= uint2(loop_bound_6.y == 0u, 1u);
        if (!loop_init_4) {
            uint _e91 = i_2;
            i_2 = _e91 + 1u;
        }
        loop_init_4 = false;
        uint _e8 = i_2;
        uint _e11 = shade_params.light_count;
        if (_e8 < _e11) {
        } else {
            break;
        }
        {
            uint _e14 = i_2;
            ShadeLight light = shade_lights[metal::min(unsigned(_e14), (_buffer_sizes.size5 - 0 - 64) / 64)];
            if (light.kind == LIGHT_SUN) {
                metal::float3 l = -(light.vector);
                float cos_n = metal::dot(n_3, l);
                if (cos_n > 0.0) {
                    Hit _e29 = bvh_trace(_e2, l, SUN_DISTANCE, true, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
                    local_14 = _e29.triangle == BVH_NO_HIT;
                } else {
                    local_14 = false;
                }
                bool _e34 = local_14;
                if (_e34) {
                    metal::float3 _e35 = total;
                    total = _e35 + (light.power * cos_n);
                }
                continue;
            }
            metal::float3 to_light = light.vector - _e2;
            float distance2_ = metal::dot(to_light, to_light);
            float distance_2 = metal::sqrt(distance2_);
            if (!((distance_2 == 0.0))) {
                local_15 = distance_2 >= light.range;
            } else {
                local_15 = true;
            }
            bool _e51 = local_15;
            if (_e51) {
                continue;
            }
            metal::float3 l_1 = to_light / metal::float3(distance_2);
            float cos_n_1 = metal::dot(n_3, l_1);
            if (cos_n_1 <= 0.0) {
                continue;
            }
            cone = 1.0;
            if (light.kind == LIGHT_SPOT) {
                float _e67 = spot_cone(metal::dot(-(l_1), light.spot_direction), light.cos_outer, light.cos_inner);
                cone = _e67;
            }
            float _e68 = cone;
            if (_e68 > 0.0) {
                Hit _e75 = bvh_trace(_e2, to_light, 0.9999, true, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
                local_16 = _e75.triangle == BVH_NO_HIT;
            } else {
                local_16 = false;
            }
            bool _e80 = local_16;
            if (_e80) {
                metal::float3 _e81 = total;
                float _e83 = cone;
                float _e86 = range_window(distance_2, light.range);
                total = _e81 + (light.power * (((cos_n_1 * _e83) * _e86) / distance2_));
            }
        }
    }
    metal::float3 _e94 = total;
    return _e94;
}

metal::float3 previous_irradiance(
    metal::float3 p_4,
    metal::float3 n_4
) {
    return metal::float3(0.0);
}

metal::float3 shade_hit(
    uint material,
    metal::float3 p_5,
    metal::float3 n_5,
    constant BvhParams& bvh_params,
    device type_11 const& bvh_nodes,
    device type_12 const& bvh_triangles,
    device type_13 const& bvh_instances,
    device type_15 const& shade_materials,
    device type_16 const& shade_lights,
    constant ShadeParams& shade_params,
    constant _mslBufferSizes& _buffer_sizes
) {
    ShadeMaterial m_2 = shade_materials[metal::min(unsigned(material), (_buffer_sizes.size4 - 0 - 32) / 32)];
    metal::float3 _e6 = direct_irradiance(p_5, n_5, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, shade_lights, shade_params, _buffer_sizes);
    metal::float3 _e7 = previous_irradiance(p_5, n_5);
    metal::float3 irradiance = _e6 + _e7;
    return m_2.emission + ((m_2.albedo * 0.31830987) * irradiance);
}

uint naga_div(uint lhs, uint rhs) {
    return lhs / metal::select(rhs, 1u, rhs == 0u);
}

metal::float3 probe_position(
    uint probe,
    constant TraceParams& trace
) {
    metal::uint3 c_7 = trace.counts;
    metal::uint3 index_1 = metal::uint3(naga_mod(probe, c_7.x), naga_mod(naga_div(probe, c_7.x), c_7.y), naga_div(probe, c_7.x * c_7.y));
    metal::float3 _e17 = trace.origin;
    metal::float3 _e20 = trace.spacing;
    return _e17 + (_e20 * static_cast<metal::float3>(index_1));
}

struct main_Input {
};
[[max_total_threads_per_threadgroup(64)]] kernel void main_(
  metal::uint3 id [[thread_position_in_grid]]
, constant BvhParams& bvh_params [[buffer(2)]]
, device type_11 const& bvh_nodes [[buffer(3)]]
, device type_12 const& bvh_triangles [[buffer(4)]]
, device type_13 const& bvh_instances [[buffer(5)]]
, device type_15 const& shade_materials [[buffer(6)]]
, device type_16 const& shade_lights [[buffer(7)]]
, constant ShadeParams& shade_params [[buffer(8)]]
, constant TraceParams& trace [[buffer(0)]]
, device type_17& ray_data_ [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(9)]]
) {
    bool local = {};
    metal::float3 radiance = metal::float3(0.0);
    float distance = {};
    uint w = 0u;
    uint rays = trace.rays_per_probe;
    uint probe_1 = naga_div(id.x, rays);
    uint ray = naga_mod(id.x, rays);
    uint _e9 = encoding_words(RAY_ENCODING);
    uint stride = _e9 + 1u;
    uint _e15 = trace.counts[0];
    uint _e19 = trace.counts[1];
    uint _e24 = trace.counts[2];
    if (!((probe_1 >= ((_e15 * _e19) * _e24)))) {
        local = ((id.x + 1u) * stride) > (1 + (_buffer_sizes.size8 - 0 - 4) / 4);
    } else {
        local = true;
    }
    bool _e38 = local;
    if (_e38) {
        return;
    }
    metal::float3 _e39 = probe_position(probe_1, trace);
    uint _e42 = trace.fixed_rays;
    metal::float3x3 _e45 = trace.rotation;
    metal::float3 _e46 = probe_ray_direction(ray, rays, _e42, _e45);
    float _e49 = trace.max_distance;
    Hit _e51 = bvh_trace(_e39, _e46, _e49, false, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
    float _e57 = trace.max_distance;
    distance = _e57;
    if (_e51.triangle == BVH_NO_HIT) {
        metal::float3 _e62 = sky_radiance(_e46, shade_params);
        radiance = _e62;
    } else {
        if (!(_e51.front)) {
            float _e67 = trace.backface_scale;
            distance = -(_e67) * _e51.t;
        } else {
            metal::float3 p_6 = _e39 + (_e46 * _e51.t);
            uint _e78 = bvh_triangles[metal::min(unsigned(_e51.triangle), (_buffer_sizes.size2 - 0 - 48) / 48)].material;
            metal::float3 _e79 = bvh_hit_normal(_e51, bvh_triangles, bvh_instances, _buffer_sizes);
            metal::float3 _e80 = shade_hit(_e78, p_6, _e79, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, shade_materials, shade_lights, shade_params, _buffer_sizes);
            radiance = _e80;
            distance = _e51.t;
        }
    }
    metal::float3 _e83 = radiance;
    metal::uint3 _e84 = encode_words(RAY_ENCODING, _e83);
    uint base = id.x * stride;
    uint2 loop_bound_7 = uint2(4294967295u);
    bool loop_init_5 = true;
    while(true) {
        if (metal::all(loop_bound_7 == uint2(0u))) { break; }
        loop_bound_7 -= uint2(loop_bound_7.y == 0u, 1u);
        if (!loop_init_5) {
            uint _e99 = w;
            w = _e99 + 1u;
        }
        loop_init_5 = false;
        uint _e89 = w;
        if ((_e89 + 1u) < stride) {
        } else {
            break;
        }
        {
            uint _e94 = w;
            uint _e97 = w;
            ray_data_[metal::min(unsigned(base + _e94), (_buffer_sizes.size8 - 0 - 4) / 4)] = _e84[metal::min(unsigned(_e97), 2u)];
        }
    }
    float _e107 = distance;
    ray_data_[metal::min(unsigned((base + stride) - 1u), (_buffer_sizes.size8 - 0 - 4) / 4)] = as_type<uint>(_e107);
    return;
}
