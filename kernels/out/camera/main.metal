// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct _mslBufferSizes {
    uint size1;
    uint size2;
    uint size3;
    uint size5;
    uint size6;
    uint size7;
    uint size8;
    uint size9;
    uint size11;
    uint size12;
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
struct type_3 {
    metal::float4 inner[3];
};
struct BvhInstance {
    type_3 world_to_object;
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
typedef BvhNode type_4[1];
typedef BvhTriangle type_5[1];
typedef BvhInstance type_6[1];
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
struct InstanceRay {
    metal::float3 o;
    metal::float3 d;
    metal::float3 inv;
    Shear sh;
};
struct type_11 {
    uint inner[64];
};
struct type_15 {
    metal::uint2 inner[64];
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
    float rest_after_windows;
};
typedef uint type_18[1];
typedef metal::float4 type_19[1];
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
struct ShadeEmitter {
    metal::packed_float3 corner;
    float cdf;
    metal::packed_float3 edge1_;
    float probability;
    metal::packed_float3 edge2_;
    uint pad0_;
    metal::packed_float3 radiance;
    uint pad1_;
};
struct ShadeParams {
    metal::packed_float3 sky_zenith;
    uint light_count;
    metal::packed_float3 sky_horizon;
    uint sky_gradient;
    uint emitter_count;
    uint emitters_sampled;
    uint pad0_;
    uint pad1_;
};
typedef ShadeMaterial type_20[1];
typedef ShadeLight type_21[1];
typedef ShadeEmitter type_22[1];
struct Camera {
    metal::packed_float3 origin;
    uint width;
    metal::packed_float3 right;
    uint height;
    metal::packed_float3 up;
    uint mode;
    metal::packed_float3 forward;
    float exposure;
    metal::packed_float3 ambient;
    float probe_radius;
    metal::packed_float3 clip_normal;
    float clip_offset;
};
constant uint BVH_NO_HIT = 4294967295u;
constant uint BVH_STACK = 64u;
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
constant float PROBE_ACTIVE = 0.0;
constant float PROBE_INACTIVE = 1.0;
constant float PROBE_REACTIVATED = 2.0;
constant uint LIGHT_SUN = 0u;
constant uint LIGHT_POINT = 1u;
constant uint LIGHT_SPOT = 2u;
constant float SUN_DISTANCE = 1000000000000000000000000000000.0;
constant uint MODE_DIRECT = 0u;
constant uint MODE_FLAT = 1u;
constant uint MODE_PROBES = 2u;
constant uint PIXEL_WORDS = 5u;
constant uint PROBE_SPHERE = 4294967294u;
constant uint CAMERA_EMITTER_STRATA = 6u;
constant uint BVH_TRAVERSAL = 2u;
constant uint DDGI_SKIP_ZERO_WEIGHT = 1u;
constant uint WORKGROUP_SIZE = 64u;

metal::float3 bvh_safe_direction(
    metal::float3 d
) {
    metal::float3 tiny = metal::select(metal::float3(-0.000000000000000000000000000001), metal::float3(0.000000000000000000000000000001), d >= metal::float3(0.0));
    return metal::select(d, tiny, metal::abs(d) < metal::float3(0.000000000000000000000000000001));
}

float bvh_slab(
    metal::float3 lo,
    metal::float3 hi,
    metal::float3 origin_1,
    metal::float3 inv_dir,
    float t_max
) {
    metal::float3 t0_ = (lo - origin_1) * inv_dir;
    metal::float3 t1_ = (hi - origin_1) * inv_dir;
    metal::float3 near = metal::min(t0_, t1_);
    metal::float3 far_2 = metal::max(t0_, t1_);
    float enter = metal::max(metal::max(near.x, near.y), metal::max(near.z, 0.0));
    float exit = metal::min(metal::min(far_2.x, far_2.y), metal::min(far_2.z, t_max));
    return (enter <= exit) ? enter : -1.0;
}

uint naga_mod(uint lhs, uint rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

Shear bvh_shear(
    metal::float3 d_1
) {
    uint kz = 2u;
    bool local_3 = {};
    uint kx = {};
    uint ky = {};
    metal::float3 a = metal::abs(d_1);
    if (a.x > a.y) {
        local_3 = a.x > a.z;
    } else {
        local_3 = false;
    }
    bool _e13 = local_3;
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
    bool local_4 = {};
    bool local_5 = {};
    if (!((p.x < q.x))) {
        if (p.x == q.x) {
            local_5 = p.y < q.y;
        } else {
            local_5 = false;
        }
        bool _e17 = local_5;
        local_4 = _e17;
    } else {
        local_4 = true;
    }
    bool _e19 = local_4;
    if (_e19) {
        return (p.x * q.y) - (p.y * q.x);
    }
    return -(((q.x * p.y) - (q.y * p.x)));
}

metal::float4 bvh_triangle(
    metal::float3 v0_,
    metal::float3 v1_,
    metal::float3 v2_,
    metal::float3 origin_2,
    Shear sh,
    float t_max_1
) {
    bool local_6 = {};
    bool local_7 = {};
    bool local_8 = {};
    bool local_9 = {};
    bool local_10 = {};
    bool local_11 = {};
    metal::float3 a_1 = v0_ - origin_2;
    metal::float3 b = v1_ - origin_2;
    metal::float3 c = v2_ - origin_2;
    metal::float2 a2_ = metal::float2(a_1[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * a_1[metal::min(unsigned(sh.kz), 2u)]), a_1[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * a_1[metal::min(unsigned(sh.kz), 2u)]));
    metal::float2 b2_ = metal::float2(b[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * b[metal::min(unsigned(sh.kz), 2u)]), b[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * b[metal::min(unsigned(sh.kz), 2u)]));
    metal::float2 c2_ = metal::float2(c[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * c[metal::min(unsigned(sh.kz), 2u)]), c[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * c[metal::min(unsigned(sh.kz), 2u)]));
    float _e60 = bvh_edge(c2_, b2_);
    float _e61 = bvh_edge(a2_, c2_);
    float _e62 = bvh_edge(b2_, a2_);
    metal::float4 miss = metal::float4(-1.0, 0.0, 0.0, 0.0);
    if (!((_e60 < 0.0))) {
        local_6 = _e61 < 0.0;
    } else {
        local_6 = true;
    }
    bool _e76 = local_6;
    if (!(_e76)) {
        local_7 = _e62 < 0.0;
    } else {
        local_7 = true;
    }
    bool _e83 = local_7;
    if (_e83) {
        if (!((_e60 > 0.0))) {
            local_9 = _e61 > 0.0;
        } else {
            local_9 = true;
        }
        bool _e94 = local_9;
        if (!(_e94)) {
            local_10 = _e62 > 0.0;
        } else {
            local_10 = true;
        }
        bool _e101 = local_10;
        local_8 = _e101;
    } else {
        local_8 = false;
    }
    bool _e103 = local_8;
    if (_e103) {
        return miss;
    }
    float det = (_e60 + _e61) + _e62;
    if (det == 0.0) {
        return miss;
    }
    float t_scaled = ((_e60 * (sh.s.z * a_1[metal::min(unsigned(sh.kz), 2u)])) + (_e61 * (sh.s.z * b[metal::min(unsigned(sh.kz), 2u)]))) + (_e62 * (sh.s.z * c[metal::min(unsigned(sh.kz), 2u)]));
    float t_3 = t_scaled / det;
    if (t_3 > 0.0) {
        local_11 = t_3 < t_max_1;
    } else {
        local_11 = false;
    }
    bool _e135 = local_11;
    if (!(_e135)) {
        return miss;
    }
    return metal::float4(t_3, _e61 / det, _e62 / det, det);
}

metal::uint3 bvh_push_order(
    uint left,
    float t_left,
    float t_right
) {
    bool local_12 = {};
    bool hit_left = t_left >= 0.0;
    bool hit_right = t_right >= 0.0;
    if (hit_left) {
        local_12 = hit_right;
    } else {
        local_12 = false;
    }
    bool _e10 = local_12;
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
    type_3 m,
    metal::float3 p_1,
    float w
) {
    metal::float4 h = metal::float4(p_1, w);
    return metal::float3(metal::dot(m.inner[0], h), metal::dot(m.inner[1], h), metal::dot(m.inner[2], h));
}

Hit bvh_leaf_triangles(
    BvhNode leaf,
    metal::float3 o,
    metal::float3 d_2,
    Shear sh_1,
    uint instance_index,
    Hit hit_in,
    bool any_hit,
    device type_5 const& bvh_triangles,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit = {};
    uint j = 0u;
    hit = hit_in;
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            uint _e43 = j;
            j = _e43 + 1u;
        }
        loop_init = false;
        uint _e10 = j;
        if (_e10 < leaf.count) {
        } else {
            break;
        }
        {
            uint _e14 = j;
            uint index_1 = leaf.left_or_first + _e14;
            BvhTriangle tri = bvh_triangles[metal::min(unsigned(index_1), (_buffer_sizes.size2 - 0 - 48) / 48)];
            float _e23 = hit.t;
            metal::float4 _e24 = bvh_triangle(tri.v0_, tri.v1_, tri.v2_, o, sh_1, _e23);
            if (_e24.x > 0.0) {
                metal::float3 normal = metal::cross(tri.v1_ - tri.v0_, tri.v2_ - tri.v0_);
                hit = Hit {_e24.x, index_1, _e24.y, _e24.z, metal::dot(normal, d_2) < 0.0, {}, instance_index};
                if (any_hit) {
                    Hit _e42 = hit;
                    return _e42;
                }
            }
        }
    }
    Hit _e46 = hit;
    return _e46;
}

InstanceRay bvh_instance_ray(
    BvhInstance instance,
    metal::float3 origin_3,
    metal::float3 direction
) {
    metal::float3 _e5 = bvh_transform(instance.world_to_object, origin_3, 1.0);
    metal::float3 _e8 = bvh_transform(instance.world_to_object, direction, 0.0);
    metal::float3 _e9 = bvh_safe_direction(_e8);
    metal::float3 _e13 = bvh_safe_direction(_e8);
    Shear _e14 = bvh_shear(_e13);
    return InstanceRay {_e5, _e8, metal::float3(1.0) / _e9, _e14};
}

void bvh_push_children(
    BvhNode n,
    metal::float3 o_1,
    metal::float3 inv,
    float t_max_2,
    thread type_11& stack,
    thread uint& size,
    device type_4 const& bvh_nodes,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint s = 0u;
    bool local_13 = {};
    BvhNode left_1 = bvh_nodes[metal::min(unsigned(n.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
    BvhNode right = bvh_nodes[metal::min(unsigned(n.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
    float _e18 = bvh_slab(left_1.lo, left_1.hi, o_1, inv, t_max_2);
    float _e21 = bvh_slab(right.lo, right.hi, o_1, inv, t_max_2);
    metal::uint3 _e23 = bvh_push_order(n.left_or_first, _e18, _e21);
    uint2 loop_bound_1 = uint2(4294967295u);
    bool loop_init_1 = true;
    while(true) {
        if (metal::all(loop_bound_1 == uint2(0u))) { break; }
        loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
        if (!loop_init_1) {
            uint _e43 = s;
            s = _e43 + 1u;
        }
        loop_init_1 = false;
        uint _e26 = s;
        if (_e26 < _e23.z) {
            uint _e31 = size;
            local_13 = _e31 < BVH_STACK;
        } else {
            local_13 = false;
        }
        bool _e35 = local_13;
        if (_e35) {
        } else {
            break;
        }
        {
            uint _e36 = size;
            uint _e38 = s;
            stack.inner[metal::min(unsigned(_e36), 63u)] = _e23[metal::min(unsigned(_e38), 2u)];
            uint _e40 = size;
            size = _e40 + 1u;
        }
    }
    return;
}

Hit bvh_trace_entry(
    metal::float3 origin_4,
    metal::float3 direction_1,
    float t_max_in,
    bool any_hit_1,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit_1 = {};
    type_15 top_stack = {};
    uint top = 0u;
    BvhNode node = {};
    bool live = {};
    bool local_14 = {};
    metal::uint2 far = {};
    uint k = {};
    type_15 stack_1 = {};
    uint size_1 = {};
    BvhNode n_1 = {};
    bool inside = {};
    bool local_15 = {};
    metal::uint2 far_1 = {};
    bool local_16 = {};
    hit_1 = Hit {t_max_in, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e13 = bvh_params.instance_count;
    if (_e13 == 0u) {
        Hit _e16 = hit_1;
        return _e16;
    }
    metal::float3 _e17 = bvh_safe_direction(direction_1);
    metal::float3 world_inv = metal::float3(1.0) / _e17;
    uint _e27 = bvh_params.tlas_root;
    BvhNode _e29 = bvh_nodes[metal::min(unsigned(_e27), (_buffer_sizes.size1 - 0 - 32) / 32)];
    node = _e29;
    metal::float3 _e32 = node.lo;
    metal::float3 _e34 = node.hi;
    float _e36 = hit_1.t;
    float _e37 = bvh_slab(_e32, _e34, origin_4, world_inv, _e36);
    live = _e37 >= 0.0;
    uint2 loop_bound_2 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_2 == uint2(0u))) { break; }
        loop_bound_2 -= uint2(loop_bound_2.y == 0u, 1u);
        bool _e41 = live;
        if (_e41) {
        } else {
            break;
        }
        {
            uint _e43 = node.count;
            if (_e43 == 0u) {
                uint first = node.left_or_first;
                BvhNode left_2 = bvh_nodes[metal::min(unsigned(first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                BvhNode right_1 = bvh_nodes[metal::min(unsigned(first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                float _e59 = hit_1.t;
                float _e60 = bvh_slab(left_2.lo, left_2.hi, origin_4, world_inv, _e59);
                float _e64 = hit_1.t;
                float _e65 = bvh_slab(right_1.lo, right_1.hi, origin_4, world_inv, _e64);
                if (_e60 >= 0.0) {
                    local_14 = _e65 >= 0.0;
                } else {
                    local_14 = false;
                }
                bool _e73 = local_14;
                if (_e73) {
                    far = metal::uint2(first + 1u, as_type<uint>(_e65));
                    node = left_2;
                    if (_e60 > _e65) {
                        far = metal::uint2(first, as_type<uint>(_e60));
                        node = right_1;
                    }
                    uint _e82 = top;
                    if (_e82 < BVH_STACK) {
                        uint _e85 = top;
                        metal::uint2 _e87 = far;
                        top_stack.inner[metal::min(unsigned(_e85), 63u)] = _e87;
                        uint _e88 = top;
                        top = _e88 + 1u;
                    }
                    continue;
                }
                if (_e60 >= 0.0) {
                    node = left_2;
                    continue;
                }
                if (_e65 >= 0.0) {
                    node = right_1;
                    continue;
                }
            } else {
                k = 0u;
                uint2 loop_bound_3 = uint2(4294967295u);
                bool loop_init_2 = true;
                while(true) {
                    if (metal::all(loop_bound_3 == uint2(0u))) { break; }
                    loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
                    if (!loop_init_2) {
                        uint _e221 = k;
                        k = _e221 + 1u;
                    }
                    loop_init_2 = false;
                    uint _e97 = k;
                    uint _e99 = node.count;
                    if (_e97 < _e99) {
                    } else {
                        break;
                    }
                    {
                        uint _e102 = node.left_or_first;
                        uint _e103 = k;
                        uint instance_index_1 = _e102 + _e103;
                        BvhInstance instance_1 = bvh_instances[metal::min(unsigned(instance_index_1), (_buffer_sizes.size3 - 0 - 64) / 64)];
                        InstanceRay _e108 = bvh_instance_ray(instance_1, origin_4, direction_1);
                        metal::float3 o_2 = _e108.o;
                        metal::float3 d_8 = _e108.d;
                        metal::float3 inv_1 = _e108.inv;
                        Shear sh_2 = _e108.sh;
                        stack_1 = type_15 {};
                        size_1 = 0u;
                        BvhNode _e120 = bvh_nodes[metal::min(unsigned(instance_1.blas_root), (_buffer_sizes.size1 - 0 - 32) / 32)];
                        n_1 = _e120;
                        metal::float3 _e123 = n_1.lo;
                        metal::float3 _e125 = n_1.hi;
                        float _e127 = hit_1.t;
                        float _e128 = bvh_slab(_e123, _e125, o_2, inv_1, _e127);
                        inside = _e128 >= 0.0;
                        uint2 loop_bound_4 = uint2(4294967295u);
                        while(true) {
                            if (metal::all(loop_bound_4 == uint2(0u))) { break; }
                            loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
                            bool _e132 = inside;
                            if (_e132) {
                            } else {
                                break;
                            }
                            {
                                uint _e134 = n_1.count;
                                if (_e134 == 0u) {
                                    uint first_1 = n_1.left_or_first;
                                    BvhNode left_3 = bvh_nodes[metal::min(unsigned(first_1), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    BvhNode right_2 = bvh_nodes[metal::min(unsigned(first_1 + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    float _e150 = hit_1.t;
                                    float _e151 = bvh_slab(left_3.lo, left_3.hi, o_2, inv_1, _e150);
                                    float _e155 = hit_1.t;
                                    float _e156 = bvh_slab(right_2.lo, right_2.hi, o_2, inv_1, _e155);
                                    if (_e151 >= 0.0) {
                                        local_15 = _e156 >= 0.0;
                                    } else {
                                        local_15 = false;
                                    }
                                    bool _e164 = local_15;
                                    if (_e164) {
                                        far_1 = metal::uint2(first_1 + 1u, as_type<uint>(_e156));
                                        n_1 = left_3;
                                        if (_e151 > _e156) {
                                            far_1 = metal::uint2(first_1, as_type<uint>(_e151));
                                            n_1 = right_2;
                                        }
                                        uint _e173 = size_1;
                                        if (_e173 < BVH_STACK) {
                                            uint _e176 = size_1;
                                            metal::uint2 _e178 = far_1;
                                            stack_1.inner[metal::min(unsigned(_e176), 63u)] = _e178;
                                            uint _e179 = size_1;
                                            size_1 = _e179 + 1u;
                                        }
                                        continue;
                                    }
                                    if (_e151 >= 0.0) {
                                        n_1 = left_3;
                                        continue;
                                    }
                                    if (_e156 >= 0.0) {
                                        n_1 = right_2;
                                        continue;
                                    }
                                } else {
                                    BvhNode _e186 = n_1;
                                    Hit _e187 = hit_1;
                                    Hit _e188 = bvh_leaf_triangles(_e186, o_2, d_8, sh_2, instance_index_1, _e187, any_hit_1, bvh_triangles, _buffer_sizes);
                                    hit_1 = _e188;
                                    if (any_hit_1) {
                                        uint _e192 = hit_1.triangle;
                                        local_16 = _e192 != BVH_NO_HIT;
                                    } else {
                                        local_16 = false;
                                    }
                                    bool _e196 = local_16;
                                    if (_e196) {
                                        Hit _e197 = hit_1;
                                        return _e197;
                                    }
                                }
                                inside = false;
                                uint2 loop_bound_5 = uint2(4294967295u);
                                while(true) {
                                    if (metal::all(loop_bound_5 == uint2(0u))) { break; }
                                    loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
                                    uint _e199 = size_1;
                                    if (_e199 > 0u) {
                                    } else {
                                        break;
                                    }
                                    {
                                        uint _e202 = size_1;
                                        size_1 = _e202 - 1u;
                                        uint _e205 = size_1;
                                        uint _e208 = stack_1.inner[metal::min(unsigned(_e205), 63u)].y;
                                        float _e211 = hit_1.t;
                                        if (as_type<float>(_e208) <= _e211) {
                                            uint _e214 = size_1;
                                            uint _e217 = stack_1.inner[metal::min(unsigned(_e214), 63u)].x;
                                            BvhNode _e219 = bvh_nodes[metal::min(unsigned(_e217), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                            n_1 = _e219;
                                            inside = true;
                                            break;
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
            live = false;
            uint2 loop_bound_6 = uint2(4294967295u);
            while(true) {
                if (metal::all(loop_bound_6 == uint2(0u))) { break; }
                loop_bound_6 -= uint2(loop_bound_6.y == 0u, 1u);
                uint _e225 = top;
                if (_e225 > 0u) {
                } else {
                    break;
                }
                {
                    uint _e228 = top;
                    top = _e228 - 1u;
                    uint _e231 = top;
                    uint _e234 = top_stack.inner[metal::min(unsigned(_e231), 63u)].y;
                    float _e237 = hit_1.t;
                    if (as_type<float>(_e234) <= _e237) {
                        uint _e240 = top;
                        uint _e243 = top_stack.inner[metal::min(unsigned(_e240), 63u)].x;
                        BvhNode _e245 = bvh_nodes[metal::min(unsigned(_e243), (_buffer_sizes.size1 - 0 - 32) / 32)];
                        node = _e245;
                        live = true;
                        break;
                    }
                }
            }
        }
    }
    Hit _e247 = hit_1;
    return _e247;
}

Hit bvh_trace_leaves(
    metal::float3 origin_5,
    metal::float3 direction_2,
    float t_max_in_1,
    bool any_hit_2,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit_2 = {};
    type_11 top_stack_1 = {};
    uint top_1 = 1u;
    BvhNode instances = {};
    bool found_instances = {};
    uint k_1 = {};
    type_11 stack_2 = {};
    uint size_2 = {};
    BvhNode leaf_1 = {};
    bool found_leaf = {};
    bool local_17 = {};
    hit_2 = Hit {t_max_in_1, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e13 = bvh_params.instance_count;
    if (_e13 == 0u) {
        Hit _e16 = hit_2;
        return _e16;
    }
    metal::float3 _e17 = bvh_safe_direction(direction_2);
    metal::float3 world_inv_1 = metal::float3(1.0) / _e17;
    uint _e25 = bvh_params.tlas_root;
    top_stack_1.inner[0] = _e25;
    uint2 loop_bound_7 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_7 == uint2(0u))) { break; }
        loop_bound_7 -= uint2(loop_bound_7.y == 0u, 1u);
        uint _e28 = top_1;
        if (_e28 > 0u) {
        } else {
            break;
        }
        {
            instances = BvhNode {};
            found_instances = false;
            uint2 loop_bound_8 = uint2(4294967295u);
            while(true) {
                if (metal::all(loop_bound_8 == uint2(0u))) { break; }
                loop_bound_8 -= uint2(loop_bound_8.y == 0u, 1u);
                uint _e35 = top_1;
                if (_e35 > 0u) {
                } else {
                    break;
                }
                {
                    uint _e38 = top_1;
                    top_1 = _e38 - 1u;
                    uint _e42 = top_1;
                    uint _e44 = top_stack_1.inner[metal::min(unsigned(_e42), 63u)];
                    BvhNode node_1 = bvh_nodes[metal::min(unsigned(_e44), (_buffer_sizes.size1 - 0 - 32) / 32)];
                    float _e50 = hit_2.t;
                    float _e51 = bvh_slab(node_1.lo, node_1.hi, origin_5, world_inv_1, _e50);
                    if (_e51 < 0.0) {
                        continue;
                    }
                    if (node_1.count != 0u) {
                        instances = node_1;
                        found_instances = true;
                        break;
                    }
                    float _e59 = hit_2.t;
                    bvh_push_children(node_1, origin_5, world_inv_1, _e59, top_stack_1, top_1, bvh_nodes, _buffer_sizes);
                }
            }
            bool _e60 = found_instances;
            if (!(_e60)) {
                continue;
            }
            k_1 = 0u;
            uint2 loop_bound_9 = uint2(4294967295u);
            bool loop_init_3 = true;
            while(true) {
                if (metal::all(loop_bound_9 == uint2(0u))) { break; }
                loop_bound_9 -= uint2(loop_bound_9.y == 0u, 1u);
                if (!loop_init_3) {
                    uint _e134 = k_1;
                    k_1 = _e134 + 1u;
                }
                loop_init_3 = false;
                uint _e64 = k_1;
                uint _e66 = instances.count;
                if (_e64 < _e66) {
                } else {
                    break;
                }
                {
                    uint _e69 = instances.left_or_first;
                    uint _e70 = k_1;
                    uint instance_index_2 = _e69 + _e70;
                    BvhInstance instance_2 = bvh_instances[metal::min(unsigned(instance_index_2), (_buffer_sizes.size3 - 0 - 64) / 64)];
                    InstanceRay _e75 = bvh_instance_ray(instance_2, origin_5, direction_2);
                    stack_2 = type_11 {};
                    size_2 = 1u;
                    stack_2.inner[0] = instance_2.blas_root;
                    uint2 loop_bound_10 = uint2(4294967295u);
                    while(true) {
                        if (metal::all(loop_bound_10 == uint2(0u))) { break; }
                        loop_bound_10 -= uint2(loop_bound_10.y == 0u, 1u);
                        uint _e82 = size_2;
                        if (_e82 > 0u) {
                        } else {
                            break;
                        }
                        {
                            leaf_1 = BvhNode {};
                            found_leaf = false;
                            uint2 loop_bound_11 = uint2(4294967295u);
                            while(true) {
                                if (metal::all(loop_bound_11 == uint2(0u))) { break; }
                                loop_bound_11 -= uint2(loop_bound_11.y == 0u, 1u);
                                uint _e89 = size_2;
                                if (_e89 > 0u) {
                                } else {
                                    break;
                                }
                                {
                                    uint _e92 = size_2;
                                    size_2 = _e92 - 1u;
                                    uint _e96 = size_2;
                                    uint _e98 = stack_2.inner[metal::min(unsigned(_e96), 63u)];
                                    BvhNode n_7 = bvh_nodes[metal::min(unsigned(_e98), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    float _e106 = hit_2.t;
                                    float _e107 = bvh_slab(n_7.lo, n_7.hi, _e75.o, _e75.inv, _e106);
                                    if (_e107 < 0.0) {
                                        continue;
                                    }
                                    if (n_7.count != 0u) {
                                        leaf_1 = n_7;
                                        found_leaf = true;
                                        break;
                                    }
                                    float _e117 = hit_2.t;
                                    bvh_push_children(n_7, _e75.o, _e75.inv, _e117, stack_2, size_2, bvh_nodes, _buffer_sizes);
                                }
                            }
                            bool _e118 = found_leaf;
                            if (_e118) {
                                BvhNode _e119 = leaf_1;
                                Hit _e123 = hit_2;
                                Hit _e124 = bvh_leaf_triangles(_e119, _e75.o, _e75.d, _e75.sh, instance_index_2, _e123, any_hit_2, bvh_triangles, _buffer_sizes);
                                hit_2 = _e124;
                                if (any_hit_2) {
                                    uint _e128 = hit_2.triangle;
                                    local_17 = _e128 != BVH_NO_HIT;
                                } else {
                                    local_17 = false;
                                }
                                bool _e132 = local_17;
                                if (_e132) {
                                    Hit _e133 = hit_2;
                                    return _e133;
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    Hit _e137 = hit_2;
    return _e137;
}

Hit bvh_trace(
    metal::float3 origin_6,
    metal::float3 direction_3,
    float t_max_in_2,
    bool any_hit_3,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit_3 = {};
    type_11 top_stack_2 = {};
    uint top_2 = 1u;
    uint k_2 = {};
    type_11 stack_3 = {};
    uint size_3 = {};
    bool local_18 = {};
    if (false) {
        Hit _e8 = bvh_trace_entry(origin_6, direction_3, t_max_in_2, any_hit_3, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
        return _e8;
    }
    if (true) {
        Hit _e13 = bvh_trace_leaves(origin_6, direction_3, t_max_in_2, any_hit_3, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
        return _e13;
    }
    hit_3 = Hit {t_max_in_2, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e23 = bvh_params.instance_count;
    if (_e23 == 0u) {
        Hit _e26 = hit_3;
        return _e26;
    }
    metal::float3 _e27 = bvh_safe_direction(direction_3);
    metal::float3 world_inv_2 = metal::float3(1.0) / _e27;
    uint _e35 = bvh_params.tlas_root;
    top_stack_2.inner[0] = _e35;
    uint2 loop_bound_12 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_12 == uint2(0u))) { break; }
        loop_bound_12 -= uint2(loop_bound_12.y == 0u, 1u);
        uint _e38 = top_2;
        if (_e38 > 0u) {
        } else {
            break;
        }
        {
            uint _e41 = top_2;
            top_2 = _e41 - 1u;
            uint _e45 = top_2;
            uint _e47 = top_stack_2.inner[metal::min(unsigned(_e45), 63u)];
            BvhNode node_2 = bvh_nodes[metal::min(unsigned(_e47), (_buffer_sizes.size1 - 0 - 32) / 32)];
            float _e53 = hit_3.t;
            float _e54 = bvh_slab(node_2.lo, node_2.hi, origin_6, world_inv_2, _e53);
            if (_e54 < 0.0) {
                continue;
            }
            if (node_2.count == 0u) {
                float _e61 = hit_3.t;
                bvh_push_children(node_2, origin_6, world_inv_2, _e61, top_stack_2, top_2, bvh_nodes, _buffer_sizes);
                continue;
            }
            k_2 = 0u;
            uint2 loop_bound_13 = uint2(4294967295u);
            bool loop_init_4 = true;
            while(true) {
                if (metal::all(loop_bound_13 == uint2(0u))) { break; }
                loop_bound_13 -= uint2(loop_bound_13.y == 0u, 1u);
                if (!loop_init_4) {
                    uint _e122 = k_2;
                    k_2 = _e122 + 1u;
                }
                loop_init_4 = false;
                uint _e64 = k_2;
                if (_e64 < node_2.count) {
                } else {
                    break;
                }
                {
                    uint _e68 = k_2;
                    uint instance_index_3 = node_2.left_or_first + _e68;
                    BvhInstance instance_3 = bvh_instances[metal::min(unsigned(instance_index_3), (_buffer_sizes.size3 - 0 - 64) / 64)];
                    InstanceRay _e73 = bvh_instance_ray(instance_3, origin_6, direction_3);
                    stack_3 = type_11 {};
                    size_3 = 1u;
                    stack_3.inner[0] = instance_3.blas_root;
                    uint2 loop_bound_14 = uint2(4294967295u);
                    while(true) {
                        if (metal::all(loop_bound_14 == uint2(0u))) { break; }
                        loop_bound_14 -= uint2(loop_bound_14.y == 0u, 1u);
                        uint _e80 = size_3;
                        if (_e80 > 0u) {
                        } else {
                            break;
                        }
                        {
                            uint _e83 = size_3;
                            size_3 = _e83 - 1u;
                            uint _e87 = size_3;
                            uint _e89 = stack_3.inner[metal::min(unsigned(_e87), 63u)];
                            BvhNode n_8 = bvh_nodes[metal::min(unsigned(_e89), (_buffer_sizes.size1 - 0 - 32) / 32)];
                            float _e97 = hit_3.t;
                            float _e98 = bvh_slab(n_8.lo, n_8.hi, _e73.o, _e73.inv, _e97);
                            if (_e98 < 0.0) {
                                continue;
                            }
                            if (n_8.count == 0u) {
                                float _e107 = hit_3.t;
                                bvh_push_children(n_8, _e73.o, _e73.inv, _e107, stack_3, size_3, bvh_nodes, _buffer_sizes);
                                continue;
                            }
                            Hit _e111 = hit_3;
                            Hit _e112 = bvh_leaf_triangles(n_8, _e73.o, _e73.d, _e73.sh, instance_index_3, _e111, any_hit_3, bvh_triangles, _buffer_sizes);
                            hit_3 = _e112;
                            if (any_hit_3) {
                                uint _e116 = hit_3.triangle;
                                local_18 = _e116 != BVH_NO_HIT;
                            } else {
                                local_18 = false;
                            }
                            bool _e120 = local_18;
                            if (_e120) {
                                Hit _e121 = hit_3;
                                return _e121;
                            }
                        }
                    }
                }
            }
        }
    }
    Hit _e125 = hit_3;
    return _e125;
}

metal::float3 bvh_hit_normal(
    Hit hit_4,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    BvhTriangle tri_1 = bvh_triangles[metal::min(unsigned(hit_4.triangle), (_buffer_sizes.size2 - 0 - 48) / 48)];
    type_3 m_1 = bvh_instances[metal::min(unsigned(hit_4.instance), (_buffer_sizes.size3 - 0 - 64) / 64)].world_to_object;
    metal::float3 n_9 = metal::cross(tri_1.v1_ - tri_1.v0_, tri_1.v2_ - tri_1.v0_);
    metal::float3 world = metal::float3(((m_1.inner[0].x * n_9.x) + (m_1.inner[1].x * n_9.y)) + (m_1.inner[2].x * n_9.z), ((m_1.inner[0].y * n_9.x) + (m_1.inner[1].y * n_9.y)) + (m_1.inner[2].y * n_9.z), ((m_1.inner[0].z * n_9.x) + (m_1.inner[1].z * n_9.y)) + (m_1.inner[2].z * n_9.z));
    return metal::normalize(world);
}

bool f32_is_finite(
    float x
) {
    return (as_type<uint>(x) & F32_EXPONENT) != F32_EXPONENT;
}

bool f32_all_finite3_(
    metal::float3 v
) {
    bool local_19 = {};
    bool local_20 = {};
    bool _e2 = f32_is_finite(v.x);
    if (_e2) {
        bool _e6 = f32_is_finite(v.y);
        local_19 = _e6;
    } else {
        local_19 = false;
    }
    bool _e8 = local_19;
    if (_e8) {
        bool _e12 = f32_is_finite(v.z);
        local_20 = _e12;
    } else {
        local_20 = false;
    }
    bool _e14 = local_20;
    return _e14;
}

float f32_flush_subnormal(
    float x_1
) {
    uint bits = as_type<uint>(x_1);
    return ((bits & F32_EXPONENT) == 0u) ? as_type<float>(bits & F32_SIGN) : x_1;
}

metal::float3 f32_flush_subnormal3_(
    metal::float3 v_1
) {
    float _e2 = f32_flush_subnormal(v_1.x);
    float _e4 = f32_flush_subnormal(v_1.y);
    float _e6 = f32_flush_subnormal(v_1.z);
    return metal::float3(_e2, _e4, _e6);
}

metal::float2 oct_sign_not_zero(
    metal::float2 v_2
) {
    return metal::select(metal::float2(-1.0), metal::float2(1.0), v_2 >= metal::float2(0.0));
}

metal::float2 oct_encode(
    metal::float3 direction_4
) {
    metal::float3 d_3 = {};
    float l1_ = {};
    metal::float3 _e1 = f32_flush_subnormal3_(direction_4);
    d_3 = _e1;
    metal::float3 _e3 = d_3;
    bool _e4 = f32_all_finite3_(_e3);
    if (!(_e4)) {
        return metal::float2(0.0);
    }
    float _e9 = d_3.x;
    float _e12 = d_3.y;
    float _e16 = d_3.z;
    l1_ = (metal::abs(_e9) + metal::abs(_e12)) + metal::abs(_e16);
    float _e20 = l1_;
    if (_e20 == 0.0) {
        return metal::float2(0.0);
    }
    float _e25 = l1_;
    bool _e26 = f32_is_finite(_e25);
    if (!(_e26)) {
        metal::float3 _e28 = d_3;
        d_3 = _e28 * 0.00000000000000000005421011;
        float _e32 = d_3.x;
        float _e35 = d_3.y;
        float _e39 = d_3.z;
        l1_ = (metal::abs(_e32) + metal::abs(_e35)) + metal::abs(_e39);
    }
    metal::float3 _e42 = d_3;
    float _e44 = l1_;
    metal::float2 p_7 = _e42.xy / metal::float2(_e44);
    float _e48 = d_3.z;
    if (_e48 < 0.0) {
        metal::float2 _e56 = oct_sign_not_zero(p_7);
        return (metal::float2(1.0) - metal::abs(p_7.yx)) * _e56;
    }
    return p_7;
}

metal::float3 decode_f32_(
    metal::uint3 w_1
) {
    return as_type<metal::float3>(w_1);
}

metal::float3 decode_f16_(
    metal::uint2 w_2
) {
    return metal::float3(float2(as_type<half2>(w_2.x)), float2(as_type<half2>(w_2.y)).x);
}

float ufloat_to_f32_(
    uint w_3,
    uint mantissa_bits
) {
    uint exponent = w_3 >> mantissa_bits;
    uint mantissa = w_3 & ((1u << mantissa_bits) - 1u);
    if (exponent == 0u) {
        return static_cast<float>(mantissa) * as_type<float>((113u - mantissa_bits) << 23u);
    }
    if (exponent == 31u) {
        return as_type<float>(1191182336u | (((1u << mantissa_bits) - 1u) << (23u - mantissa_bits)));
    }
    return as_type<float>(((exponent + 112u) << 23u) | (mantissa << (23u - mantissa_bits)));
}

metal::float3 decode_r11g11b10f(
    uint w_4
) {
    float _e4 = ufloat_to_f32_(w_4 & 2047u, 6u);
    float _e10 = ufloat_to_f32_((w_4 >> 11u) & 2047u, 6u);
    float _e14 = ufloat_to_f32_(w_4 >> 22u, 5u);
    return metal::float3(_e4, _e10, _e14);
}

metal::float3 decode_rgb9e5_(
    uint w_5
) {
    float scale = as_type<float>(((w_5 >> 27u) + 103u) << 23u);
    return metal::float3(static_cast<float>(w_5 & 511u), static_cast<float>((w_5 >> 9u) & 511u), static_cast<float>((w_5 >> 18u) & 511u)) * scale;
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

metal::float3 decode_words(
    uint encoding_1,
    metal::uint3 w_6
) {
    switch(encoding_1) {
        case 0u: {
            metal::float3 _e2 = decode_f32_(w_6);
            return _e2;
        }
        case 1u: {
            metal::float3 _e4 = decode_f16_(w_6.xy);
            return _e4;
        }
        case 2u: {
            metal::float3 _e6 = decode_r11g11b10f(w_6.x);
            return _e6;
        }
        default: {
            metal::float3 _e8 = decode_rgb9e5_(w_6.x);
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

uint naga_div(uint lhs, uint rhs) {
    return lhs / metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_index3_(
    uint probe_1,
    constant VolumeParams& volume
) {
    metal::uint3 c_1 = volume.counts;
    return metal::uint3(naga_mod(probe_1, c_1.x), naga_mod(naga_div(probe_1, c_1.x), c_1.y), naga_div(probe_1, c_1.x * c_1.y));
}

metal::uint3 naga_mod(metal::uint3 lhs, metal::uint3 rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_logical(
    uint probe_2,
    constant VolumeParams& volume
) {
    metal::uint3 c_2 = volume.counts;
    metal::uint3 _e4 = volume_probe_index3_(probe_2, volume);
    metal::uint3 _e8 = volume.scroll;
    return naga_mod((_e4 + c_2) - _e8, c_2);
}

uint volume_probe_slot(
    metal::uint3 index,
    constant VolumeParams& volume
) {
    metal::uint3 c_3 = volume.counts;
    metal::uint3 _e6 = volume.scroll;
    metal::uint3 s_2 = naga_mod(index + _e6, c_3);
    return s_2.x + (c_3.x * (s_2.y + (c_3.y * s_2.z)));
}

metal::float3 volume_probe_position(
    uint probe_3,
    constant VolumeParams& volume
) {
    metal::float3 _e3 = volume.origin;
    metal::float3 _e6 = volume.spacing;
    metal::uint3 _e7 = volume_probe_logical(probe_3, volume);
    return _e3 + (_e6 * static_cast<metal::float3>(_e7));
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
    uint encoding_2
) {
    return (encoding_2 == ENCODING_F32_) ? 2u : 1u;
}

bool ddgi_probe_active(
    uint probe_5,
    device type_19 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    float _e4 = probe_data[metal::min(unsigned(probe_5), (_buffer_sizes.size7 - 0 - 16) / 16)].w;
    return _e4 != PROBE_INACTIVE;
}

metal::float3 ddgi_probe_position(
    uint probe_6,
    constant VolumeParams& volume,
    device type_19 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float3 _e1 = volume_probe_position(probe_6, volume);
    metal::float4 _e4 = probe_data[metal::min(unsigned(probe_6), (_buffer_sizes.size7 - 0 - 16) / 16)];
    return _e1 + _e4.xyz;
}

metal::float3 read_irradiance_texel(
    uint probe_7,
    metal::uint2 t_1,
    constant VolumeParams& volume,
    device type_18 const& irradiance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::uint3 w_7 = metal::uint3(0u);
    uint k_3 = 0u;
    uint _e4 = volume.irradiance_encoding;
    uint _e5 = encoding_words(_e4);
    uint _e8 = volume.irradiance_res;
    uint _e9 = atlas_texel(probe_7, _e8, t_1, volume);
    uint base = _e9 * _e5;
    uint2 loop_bound_15 = uint2(4294967295u);
    bool loop_init_5 = true;
    while(true) {
        if (metal::all(loop_bound_15 == uint2(0u))) { break; }
        loop_bound_15 -= uint2(loop_bound_15.y == 0u, 1u);
        if (!loop_init_5) {
            uint _e25 = k_3;
            k_3 = _e25 + 1u;
        }
        loop_init_5 = false;
        uint _e16 = k_3;
        if (_e16 < _e5) {
        } else {
            break;
        }
        {
            uint _e18 = k_3;
            uint _e21 = k_3;
            uint _e24 = irradiance_atlas[metal::min(unsigned(base + _e21), (_buffer_sizes.size5 - 0 - 4) / 4)];
            w_7[metal::min(unsigned(_e18), 2u)] = _e24;
        }
    }
    uint _e30 = volume.irradiance_encoding;
    metal::uint3 _e31 = w_7;
    metal::float3 _e32 = decode_words(_e30, _e31);
    return _e32;
}

metal::float2 read_distance_texel(
    uint probe_8,
    metal::uint2 t_2,
    constant VolumeParams& volume,
    device type_18 const& distance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e4 = volume.distance_encoding;
    uint _e5 = distance_words(_e4);
    uint _e8 = volume.distance_res;
    uint _e9 = atlas_texel(probe_8, _e8, t_2, volume);
    uint base_1 = _e9 * _e5;
    if (_e5 == 2u) {
        uint _e15 = distance_atlas[metal::min(unsigned(base_1), (_buffer_sizes.size6 - 0 - 4) / 4)];
        uint _e21 = distance_atlas[metal::min(unsigned(base_1 + 1u), (_buffer_sizes.size6 - 0 - 4) / 4)];
        return metal::float2(as_type<float>(_e15), as_type<float>(_e21));
    }
    uint _e26 = distance_atlas[metal::min(unsigned(base_1), (_buffer_sizes.size6 - 0 - 4) / 4)];
    return float2(as_type<half2>(_e26));
}

metal::float2 tile_position(
    metal::float3 d_4,
    uint res_1
) {
    metal::float2 _e2 = oct_encode(d_4);
    return metal::clamp(((_e2 * 0.5) + metal::float2(0.5)) * static_cast<float>(res_1), metal::float2(0.0), metal::float2(static_cast<float>(res_1))) + metal::float2(0.5);
}

metal::uint2 naga_f2u32(metal::float2 value) {
    return static_cast<metal::uint2>(metal::clamp(value, 0.0, 4294967000.0));
}

metal::float3 bilinear_irradiance(
    uint probe_9,
    metal::float3 d_5,
    constant VolumeParams& volume,
    device type_18 const& irradiance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e4 = volume.irradiance_res;
    metal::float2 _e5 = tile_position(d_5, _e4);
    metal::uint2 i_1 = naga_f2u32(metal::floor(_e5));
    metal::float2 f = _e5 - metal::floor(_e5);
    metal::float3 _e10 = read_irradiance_texel(probe_9, i_1, volume, irradiance_atlas, _buffer_sizes);
    metal::float3 _e15 = read_irradiance_texel(probe_9, i_1 + metal::uint2(1u, 0u), volume, irradiance_atlas, _buffer_sizes);
    metal::float3 _e20 = read_irradiance_texel(probe_9, i_1 + metal::uint2(0u, 1u), volume, irradiance_atlas, _buffer_sizes);
    metal::float3 _e25 = read_irradiance_texel(probe_9, i_1 + metal::uint2(1u, 1u), volume, irradiance_atlas, _buffer_sizes);
    return metal::mix(metal::mix(_e10, _e15, f.x), metal::mix(_e20, _e25, f.x), f.y);
}

metal::float2 bilinear_distance(
    uint probe_10,
    metal::float3 d_6,
    constant VolumeParams& volume,
    device type_18 const& distance_atlas,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint _e4 = volume.distance_res;
    metal::float2 _e5 = tile_position(d_6, _e4);
    metal::uint2 i_2 = naga_f2u32(metal::floor(_e5));
    metal::float2 f_1 = _e5 - metal::floor(_e5);
    metal::float2 _e10 = read_distance_texel(probe_10, i_2, volume, distance_atlas, _buffer_sizes);
    metal::float2 _e15 = read_distance_texel(probe_10, i_2 + metal::uint2(1u, 0u), volume, distance_atlas, _buffer_sizes);
    metal::float2 _e20 = read_distance_texel(probe_10, i_2 + metal::uint2(0u, 1u), volume, distance_atlas, _buffer_sizes);
    metal::float2 _e25 = read_distance_texel(probe_10, i_2 + metal::uint2(1u, 1u), volume, distance_atlas, _buffer_sizes);
    return metal::mix(metal::mix(_e10, _e15, f_1.x), metal::mix(_e20, _e25, f_1.x), f_1.y);
}

metal::float3 ddgi_biased_position(
    metal::float3 p_2,
    metal::float3 n_2,
    metal::float3 v_3,
    constant VolumeParams& volume
) {
    uint _e5 = volume.bias_mode;
    if (_e5 == 0u) {
        metal::float3 s_3 = volume.spacing;
        float min_spacing = metal::min(s_3.x, metal::min(s_3.y, s_3.z));
        float _e25 = volume.self_shadow_bias;
        return p_2 + (((0.2 * n_2) + (0.8 * v_3)) * ((0.75 * min_spacing) * _e25));
    }
    float _e31 = volume.normal_bias;
    float _e36 = volume.view_bias;
    return (p_2 + (n_2 * _e31)) + (v_3 * _e36);
}

metal::uint3 naga_f2u32(metal::float3 value) {
    return static_cast<metal::uint3>(metal::clamp(value, 0.0, 4294967000.0));
}

metal::float3 ddgi_irradiance(
    metal::float3 p_3,
    metal::float3 n_3,
    metal::float3 v_4,
    constant VolumeParams& volume,
    device type_18 const& irradiance_atlas,
    device type_18 const& distance_atlas,
    device type_19 const& probe_data,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float3 sum = metal::float3(0.0);
    float weight_sum = 0.0;
    metal::float3 plain_sum = metal::float3(0.0);
    uint corner = 0u;
    float trilinear = {};
    bool local_21 = {};
    float weight = {};
    bool local_22 = {};
    metal::float3 encoded = {};
    metal::float3 _e3 = ddgi_biased_position(p_3, n_3, v_4, volume);
    metal::uint3 _e6 = volume.counts;
    metal::float3 last = static_cast<metal::float3>(metal::max(as_type<metal::int3>(as_type<metal::uint3>(static_cast<metal::int3>(_e6)) - as_type<metal::uint3>(metal::int3(2))), metal::int3(0)));
    metal::float3 _e17 = volume.origin;
    metal::float3 _e21 = volume.spacing;
    metal::float3 grid = (_e3 - _e17) / _e21;
    metal::float3 base_2 = metal::clamp(metal::floor(grid), metal::float3(0.0), last);
    metal::float3 alpha = metal::clamp(grid - base_2, metal::float3(0.0), metal::float3(1.0));
    uint2 loop_bound_16 = uint2(4294967295u);
    bool loop_init_6 = true;
    while(true) {
        if (metal::all(loop_bound_16 == uint2(0u))) { break; }
        loop_bound_16 -= uint2(loop_bound_16.y == 0u, 1u);
        if (!loop_init_6) {
            uint _e173 = corner;
            corner = _e173 + 1u;
        }
        loop_init_6 = false;
        uint _e43 = corner;
        if (_e43 < 8u) {
        } else {
            break;
        }
        {
            uint _e46 = corner;
            uint _e49 = corner;
            uint _e54 = corner;
            metal::uint3 offset = metal::uint3(_e46 & 1u, (_e49 >> 1u) & 1u, _e54 >> 2u);
            metal::uint3 _e62 = volume.counts;
            metal::uint3 index_2 = metal::min(naga_f2u32(base_2) + offset, _e62 - metal::uint3(1u));
            uint _e67 = volume_probe_slot(index_2, volume);
            metal::float3 _e68 = ddgi_probe_position(_e67, volume, probe_data, _buffer_sizes);
            metal::float3 tri3_ = metal::select(metal::float3(1.0) - alpha, alpha, offset == metal::uint3(1u));
            trilinear = (tri3_.x * tri3_.y) * tri3_.z;
            bool _e82 = ddgi_probe_active(_e67, probe_data, _buffer_sizes);
            if (!(_e82)) {
                trilinear = 0.0;
            }
            float _e85 = trilinear;
            if (_e85 == 0.0) {
                local_21 = true;
            } else {
                local_21 = false;
            }
            bool _e95 = local_21;
            if (_e95) {
                continue;
            }
            metal::float3 _e96 = bilinear_irradiance(_e67, n_3, volume, irradiance_atlas, _buffer_sizes);
            metal::float3 _e97 = plain_sum;
            float _e98 = trilinear;
            plain_sum = _e97 + (_e96 * _e98);
            metal::float3 to_probe = _e68 - p_3;
            float to_probe_len = metal::length(to_probe);
            weight = 1.0;
            if (to_probe_len > 0.0) {
                float wrap = (metal::dot(to_probe / metal::float3(to_probe_len), n_3) + 1.0) * 0.5;
                weight = (wrap * wrap) + 0.2;
            }
            metal::float3 from_probe = _e3 - _e68;
            float r = metal::length(from_probe);
            if (r > 0.0) {
                uint _e125 = volume.visibility;
                local_22 = _e125 != 0u;
            } else {
                local_22 = false;
            }
            bool _e129 = local_22;
            if (_e129) {
                metal::float2 _e132 = bilinear_distance(_e67, from_probe / metal::float3(r), volume, distance_atlas, _buffer_sizes);
                float mean = _e132.x;
                if (r > mean) {
                    float variance = metal::abs(_e132.y - (mean * mean));
                    float excess = r - mean;
                    float chebyshev = variance / metal::max(variance + (excess * excess), 0.000000000000000000000000000001);
                    float _e145 = weight;
                    weight = _e145 * metal::max((chebyshev * chebyshev) * chebyshev, 0.05);
                }
            }
            float _e151 = weight;
            if (_e151 < 0.2) {
                float _e154 = weight;
                float _e155 = weight;
                float _e157 = weight;
                weight = ((_e154 * _e155) * _e157) * 25.0;
            }
            float _e161 = weight;
            float _e164 = trilinear;
            weight = metal::max(_e161, 0.000001) * _e164;
            metal::float3 _e166 = sum;
            float _e167 = weight;
            sum = _e166 + (_e96 * _e167);
            float _e170 = weight_sum;
            float _e171 = weight;
            weight_sum = _e170 + _e171;
        }
    }
    metal::float3 _e176 = plain_sum;
    encoded = _e176;
    float _e178 = weight_sum;
    if (_e178 > 0.00000000000000000001) {
        metal::float3 _e181 = sum;
        float _e182 = weight_sum;
        encoded = _e181 / metal::float3(_e182);
    }
    metal::float3 _e185 = encoded;
    float _e191 = volume.gamma;
    return metal::pow(metal::max(_e185, metal::float3(0.0)), metal::float3(_e191));
}

metal::float3 sky_radiance(
    metal::float3 direction_5,
    constant ShadeParams& shade_params
) {
    uint _e3 = shade_params.sky_gradient;
    if (_e3 == 0u) {
        metal::float3 _e8 = shade_params.sky_zenith;
        return _e8;
    }
    float t_4 = metal::clamp(direction_5.y, 0.0, 1.0);
    metal::float3 _e15 = shade_params.sky_horizon;
    metal::float3 _e18 = shade_params.sky_zenith;
    metal::float3 _e21 = shade_params.sky_horizon;
    return _e15 + ((_e18 - _e21) * t_4);
}

metal::float3 offset_ray_origin(
    metal::float3 p_4,
    metal::float3 n_4
) {
    metal::float3 a_2 = metal::abs(p_4);
    float scale_1 = metal::max(metal::max(a_2.x, a_2.y), metal::max(a_2.z, 0.03125));
    return p_4 + (n_4 * (scale_1 * 0.000015258789));
}

float range_window(
    float distance,
    float range
) {
    float x_3 = distance / range;
    float w_8 = metal::clamp(1.0 - (((x_3 * x_3) * x_3) * x_3), 0.0, 1.0);
    return w_8 * w_8;
}

float spot_cone(
    float cos_angle,
    float cos_outer,
    float cos_inner
) {
    if (cos_inner <= cos_outer) {
        return (cos_angle >= cos_outer) ? 1.0 : 0.0;
    }
    float t_5 = metal::clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
    return (t_5 * t_5) * (3.0 - (2.0 * t_5));
}

metal::float3 direct_irradiance(
    metal::float3 p_5,
    metal::float3 n_5,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    device type_21 const& shade_lights,
    constant ShadeParams& shade_params,
    constant _mslBufferSizes& _buffer_sizes
) {
    metal::float3 total = metal::float3(0.0);
    uint i = 0u;
    bool local_23 = {};
    bool local_24 = {};
    float cone = {};
    bool local_25 = {};
    metal::float3 _e2 = offset_ray_origin(p_5, n_5);
    uint2 loop_bound_17 = uint2(4294967295u);
    bool loop_init_7 = true;
    while(true) {
        if (metal::all(loop_bound_17 == uint2(0u))) { break; }
        loop_bound_17 -= uint2(loop_bound_17.y == 0u, 1u);
        if (!loop_init_7) {
            uint _e91 = i;
            i = _e91 + 1u;
        }
        loop_init_7 = false;
        uint _e8 = i;
        uint _e11 = shade_params.light_count;
        if (_e8 < _e11) {
        } else {
            break;
        }
        {
            uint _e14 = i;
            ShadeLight light = shade_lights[metal::min(unsigned(_e14), (_buffer_sizes.size9 - 0 - 64) / 64)];
            if (light.kind == LIGHT_SUN) {
                metal::float3 l = -(light.vector);
                float cos_n = metal::dot(n_5, l);
                if (cos_n > 0.0) {
                    Hit _e29 = bvh_trace(_e2, l, SUN_DISTANCE, true, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
                    local_23 = _e29.triangle == BVH_NO_HIT;
                } else {
                    local_23 = false;
                }
                bool _e34 = local_23;
                if (_e34) {
                    metal::float3 _e35 = total;
                    total = _e35 + (light.power * cos_n);
                }
                continue;
            }
            metal::float3 to_light = light.vector - _e2;
            float distance2_ = metal::dot(to_light, to_light);
            float distance_1 = metal::sqrt(distance2_);
            if (!((distance_1 == 0.0))) {
                local_24 = distance_1 >= light.range;
            } else {
                local_24 = true;
            }
            bool _e51 = local_24;
            if (_e51) {
                continue;
            }
            metal::float3 l_1 = to_light / metal::float3(distance_1);
            float cos_n_1 = metal::dot(n_5, l_1);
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
                local_25 = _e75.triangle == BVH_NO_HIT;
            } else {
                local_25 = false;
            }
            bool _e80 = local_25;
            if (_e80) {
                metal::float3 _e81 = total;
                float _e83 = cone;
                float _e86 = range_window(distance_1, light.range);
                total = _e81 + (light.power * (((cos_n_1 * _e83) * _e86) / distance2_));
            }
        }
    }
    metal::float3 _e94 = total;
    return _e94;
}

uint pcg_hash(
    uint x_2
) {
    uint state_2 = (x_2 * 747796405u) + 2891336453u;
    uint word = ((state_2 >> ((state_2 >> 28u) + 4u)) ^ state_2) * 277803737u;
    return (word >> 22u) ^ word;
}

float next_uniform(
    thread uint& state
) {
    uint _e1 = state;
    uint _e2 = pcg_hash(_e1);
    state = _e2;
    uint _e3 = state;
    return static_cast<float>(_e3 >> 8u) * 0.000000059604645;
}

uint pick_emitter(
    float u,
    constant ShadeParams& shade_params,
    device type_22 const& shade_emitters,
    constant _mslBufferSizes& _buffer_sizes
) {
    uint lo_1 = 0u;
    uint hi_1 = {};
    uint _e5 = shade_params.emitter_count;
    hi_1 = _e5 - 1u;
    uint2 loop_bound_18 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_18 == uint2(0u))) { break; }
        loop_bound_18 -= uint2(loop_bound_18.y == 0u, 1u);
        uint _e9 = lo_1;
        uint _e10 = hi_1;
        if (_e9 < _e10) {
        } else {
            break;
        }
        {
            uint _e12 = lo_1;
            uint _e13 = hi_1;
            uint mid = naga_div(_e12 + _e13, 2u);
            float _e20 = shade_emitters[metal::min(unsigned(mid), (_buffer_sizes.size11 - 0 - 64) / 64)].cdf;
            if (_e20 > u) {
                hi_1 = mid;
            } else {
                lo_1 = mid + 1u;
            }
        }
    }
    uint _e24 = lo_1;
    return _e24;
}

metal::float3 sampled_emitters(
    metal::float3 p_6,
    metal::float3 n_6,
    uint seed,
    uint strata,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant ShadeParams& shade_params,
    device type_22 const& shade_emitters,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_26 = {};
    bool local_27 = {};
    uint state_1 = {};
    metal::float3 total_1 = metal::float3(0.0);
    uint s_1 = 0u;
    float low = {};
    bool local_28 = {};
    bool local_29 = {};
    uint _e6 = shade_params.emitters_sampled;
    if (!((_e6 == 0u))) {
        uint _e14 = shade_params.emitter_count;
        local_26 = _e14 == 0u;
    } else {
        local_26 = true;
    }
    bool _e18 = local_26;
    if (!(_e18)) {
        local_27 = strata == 0u;
    } else {
        local_27 = true;
    }
    bool _e25 = local_27;
    if (_e25) {
        return metal::float3(0.0);
    }
    metal::float3 _e28 = offset_ray_origin(p_6, n_6);
    uint samples = strata * strata;
    float cell = 1.0 / static_cast<float>(strata);
    state_1 = seed;
    uint2 loop_bound_19 = uint2(4294967295u);
    bool loop_init_8 = true;
    while(true) {
        if (metal::all(loop_bound_19 == uint2(0u))) { break; }
        loop_bound_19 -= uint2(loop_bound_19.y == 0u, 1u);
        if (!loop_init_8) {
            uint _e131 = s_1;
            s_1 = _e131 + 1u;
        }
        loop_init_8 = false;
        uint _e39 = s_1;
        if (_e39 < samples) {
        } else {
            break;
        }
        {
            uint _e41 = s_1;
            float _e44 = next_uniform(state_1);
            float a_3 = (static_cast<float>(naga_mod(_e41, strata)) + _e44) * cell;
            uint _e47 = s_1;
            float _e50 = next_uniform(state_1);
            float u2_ = (static_cast<float>(naga_div(_e47, strata)) + _e50) * cell;
            uint _e53 = pick_emitter(a_3, shade_params, shade_emitters, _buffer_sizes);
            ShadeEmitter e_1 = shade_emitters[metal::min(unsigned(_e53), (_buffer_sizes.size11 - 0 - 64) / 64)];
            low = 0.0;
            if (_e53 > 0u) {
                float _e66 = shade_emitters[metal::min(unsigned(_e53 - 1u), (_buffer_sizes.size11 - 0 - 64) / 64)].cdf;
                low = _e66;
            }
            float _e67 = low;
            float _e70 = low;
            float u1_ = metal::clamp((a_3 - _e67) / metal::max(e_1.cdf - _e70, 0.000000000000000000000000000001), 0.0, 1.0);
            float r_1 = metal::sqrt(u1_);
            metal::float3 q_1 = (e_1.corner + (e_1.edge1_ * (r_1 * (1.0 - u2_)))) + (e_1.edge2_ * (r_1 * u2_));
            metal::float3 to_light_1 = q_1 - _e28;
            float distance2_1 = metal::dot(to_light_1, to_light_1);
            float cos_area = -(metal::dot(to_light_1, metal::cross(e_1.edge1_, e_1.edge2_))) * 0.5;
            float cos_n_2 = metal::dot(n_6, to_light_1);
            if (!((distance2_1 == 0.0))) {
                local_28 = cos_area <= 0.0;
            } else {
                local_28 = true;
            }
            bool _e108 = local_28;
            if (!(_e108)) {
                local_29 = cos_n_2 <= 0.0;
            } else {
                local_29 = true;
            }
            bool _e115 = local_29;
            if (_e115) {
                continue;
            }
            Hit _e118 = bvh_trace(_e28, to_light_1, 0.9999, true, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
            if (_e118.triangle == BVH_NO_HIT) {
                float g = (cos_n_2 / distance2_1) * (cos_area / distance2_1);
                metal::float3 _e125 = total_1;
                total_1 = _e125 + (e_1.radiance * (g / e_1.probability));
            }
        }
    }
    metal::float3 _e134 = total_1;
    return _e134 * (1.0 / static_cast<float>(samples));
}

float sphere_hit(
    metal::float3 origin_7,
    metal::float3 d_7,
    metal::float3 centre,
    float radius
) {
    metal::float3 oc = origin_7 - centre;
    float b_1 = metal::dot(oc, d_7);
    metal::float3 h_1 = oc - (b_1 * d_7);
    float disc = (radius * radius) - metal::dot(h_1, h_1);
    if (disc < 0.0) {
        return -1.0;
    }
    float t_6 = -(b_1) - metal::sqrt(disc);
    return (t_6 > 0.0) ? t_6 : -1.0;
}

uint tone_map(
    metal::float3 radiance_1,
    constant Camera& camera
) {
    float _e3 = camera.exposure;
    metal::float3 x_4 = metal::max(radiance_1 * _e3, metal::float3(0.0));
    metal::float3 y = x_4 / (metal::float3(1.0) + x_4);
    metal::float3 srgb = metal::select((1.055 * metal::pow(y, metal::float3(0.41666666))) - metal::float3(0.055), 12.92 * y, y <= metal::float3(0.0031308));
    metal::uint3 q_2 = naga_f2u32((metal::clamp(srgb, metal::float3(0.0), metal::float3(1.0)) * 255.0) + metal::float3(0.5));
    return ((q_2.x | (q_2.y << 8u)) | (q_2.z << 16u)) | 4278190080u;
}

struct main_Input {
};
[[max_total_threads_per_threadgroup(64)]] kernel void main_(
  metal::uint3 gid [[thread_position_in_grid]]
, metal::uint3 groups [[threadgroups_per_grid]]
, constant BvhParams& bvh_params [[buffer(2)]]
, device type_4 const& bvh_nodes [[buffer(3)]]
, device type_5 const& bvh_triangles [[buffer(4)]]
, device type_6 const& bvh_instances [[buffer(5)]]
, constant VolumeParams& volume [[buffer(9)]]
, device type_18 const& irradiance_atlas [[buffer(10)]]
, device type_18 const& distance_atlas [[buffer(11)]]
, device type_19 const& probe_data [[buffer(12)]]
, device type_20 const& shade_materials [[buffer(6)]]
, device type_21 const& shade_lights [[buffer(7)]]
, constant ShadeParams& shade_params [[buffer(8)]]
, device type_22 const& shade_emitters [[buffer(13)]]
, device type_18& pixels_out [[buffer(0)]]
, constant Camera& camera [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(14)]]
) {
    bool local = {};
    metal::float3 origin = {};
    bool local_1 = {};
    metal::float3 radiance = metal::float3(0.0);
    uint id = {};
    metal::float3 e = {};
    float nearest = {};
    uint probe = 0u;
    bool local_2 = {};
    uint i_3 = gid.x + ((gid.y * groups.x) * WORKGROUP_SIZE);
    uint _e11 = camera.width;
    uint _e14 = camera.height;
    if (!((i_3 >= (_e11 * _e14)))) {
        local = i_3 >= naga_div(1 + (_buffer_sizes.size12 - 0 - 4) / 4, PIXEL_WORDS);
    } else {
        local = true;
    }
    bool _e26 = local;
    if (_e26) {
        return;
    }
    uint _e29 = camera.width;
    float px = static_cast<float>(naga_mod(i_3, _e29)) + 0.5;
    uint _e36 = camera.width;
    float py = static_cast<float>(naga_div(i_3, _e36)) + 0.5;
    uint _e45 = camera.width;
    float u_1 = ((2.0 * px) / static_cast<float>(_e45)) - 1.0;
    uint _e54 = camera.height;
    float v_5 = 1.0 - ((2.0 * py) / static_cast<float>(_e54));
    metal::float3 _e61 = camera.forward;
    metal::float3 _e64 = camera.right;
    metal::float3 _e69 = camera.up;
    metal::float3 d_9 = metal::normalize((_e61 + (u_1 * _e64)) + (v_5 * _e69));
    metal::float3 _e75 = camera.origin;
    origin = _e75;
    metal::float3 _e79 = camera.clip_normal;
    metal::float3 _e80 = origin;
    float _e84 = camera.clip_offset;
    float above = metal::dot(_e79, _e80) - _e84;
    metal::float3 _e88 = camera.clip_normal;
    float toward = metal::dot(_e88, d_9);
    if (above > 0.0) {
        local_1 = toward < 0.0;
    } else {
        local_1 = false;
    }
    bool _e97 = local_1;
    if (_e97) {
        metal::float3 _e98 = origin;
        origin = _e98 + (d_9 * (above / -(toward)));
    }
    metal::float3 _e103 = origin;
    Hit _e106 = bvh_trace(_e103, d_9, 1000000000000000000000000000000.0, false, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
    id = _e106.triangle;
    if (_e106.triangle == BVH_NO_HIT) {
        metal::float3 _e115 = sky_radiance(d_9, shade_params);
        radiance = _e115;
    } else {
        if (_e106.front) {
            metal::float3 _e117 = origin;
            metal::float3 p_8 = _e117 + (d_9 * _e106.t);
            metal::float3 _e121 = bvh_hit_normal(_e106, bvh_triangles, bvh_instances, _buffer_sizes);
            uint _e127 = bvh_triangles[metal::min(unsigned(_e106.triangle), (_buffer_sizes.size2 - 0 - 48) / 48)].material;
            ShadeMaterial m_2 = shade_materials[metal::min(unsigned(_e127), (_buffer_sizes.size8 - 0 - 32) / 32)];
            metal::float3 _e130 = direct_irradiance(p_8, _e121, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, shade_lights, shade_params, _buffer_sizes);
            uint _e131 = pcg_hash(i_3);
            metal::float3 _e133 = sampled_emitters(p_8, _e121, _e131, CAMERA_EMITTER_STRATA, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, shade_params, shade_emitters, _buffer_sizes);
            e = _e130 + _e133;
            uint _e138 = camera.mode;
            if (_e138 == MODE_FLAT) {
                metal::float3 _e141 = e;
                metal::float3 _e144 = camera.ambient;
                e = _e141 + _e144;
            } else {
                uint _e148 = camera.mode;
                if (_e148 == MODE_PROBES) {
                    metal::float3 _e151 = e;
                    metal::float3 _e153 = ddgi_irradiance(p_8, _e121, -(d_9), volume, irradiance_atlas, distance_atlas, probe_data, _buffer_sizes);
                    e = _e151 + _e153;
                }
            }
            metal::float3 _e159 = e;
            radiance = m_2.emission + ((m_2.albedo * 0.31830987) * _e159);
        }
    }
    float _e164 = camera.probe_radius;
    if (_e164 > 0.0) {
        nearest = (_e106.triangle != BVH_NO_HIT) ? _e106.t : 1000000000000000000000000000000.0;
        uint2 loop_bound_20 = uint2(4294967295u);
        bool loop_init_9 = true;
        while(true) {
            if (metal::all(loop_bound_20 == uint2(0u))) { break; }
            loop_bound_20 -= uint2(loop_bound_20.y == 0u, 1u);
            if (!loop_init_9) {
                uint _e215 = probe;
                probe = _e215 + 1u;
            }
            loop_init_9 = false;
            uint _e176 = probe;
            uint _e177 = volume_probe_count(volume);
            if (_e176 < _e177) {
            } else {
                break;
            }
            {
                uint _e179 = probe;
                bool _e180 = ddgi_probe_active(_e179, probe_data, _buffer_sizes);
                if (!(_e180)) {
                    continue;
                }
                uint _e182 = probe;
                metal::float3 _e183 = ddgi_probe_position(_e182, volume, probe_data, _buffer_sizes);
                metal::float3 _e184 = origin;
                float _e187 = camera.probe_radius;
                float _e188 = sphere_hit(_e184, d_9, _e183, _e187);
                if (_e188 > 0.0) {
                    float _e193 = nearest;
                    local_2 = _e188 < _e193;
                } else {
                    local_2 = false;
                }
                bool _e196 = local_2;
                if (_e196) {
                    nearest = _e188;
                    metal::float3 _e197 = origin;
                    metal::float3 n_10 = metal::normalize((_e197 + (d_9 * _e188)) - _e183);
                    uint _e202 = probe;
                    metal::float3 _e203 = bilinear_irradiance(_e202, n_10, volume, irradiance_atlas, _buffer_sizes);
                    float _e209 = volume.gamma;
                    metal::float3 e_2 = metal::pow(metal::max(_e203, metal::float3(0.0)), metal::float3(_e209));
                    radiance = e_2 * 0.31830987;
                    id = PROBE_SPHERE;
                }
            }
        }
    }
    uint at = i_3 * PIXEL_WORDS;
    float _e223 = radiance.x;
    pixels_out[metal::min(unsigned(at), (_buffer_sizes.size12 - 0 - 4) / 4)] = as_type<uint>(_e223);
    float _e230 = radiance.y;
    pixels_out[metal::min(unsigned(at + 1u), (_buffer_sizes.size12 - 0 - 4) / 4)] = as_type<uint>(_e230);
    float _e237 = radiance.z;
    pixels_out[metal::min(unsigned(at + 2u), (_buffer_sizes.size12 - 0 - 4) / 4)] = as_type<uint>(_e237);
    uint _e243 = id;
    pixels_out[metal::min(unsigned(at + 3u), (_buffer_sizes.size12 - 0 - 4) / 4)] = _e243;
    metal::float3 _e248 = radiance;
    uint _e249 = tone_map(_e248, camera);
    pixels_out[metal::min(unsigned(at + 4u), (_buffer_sizes.size12 - 0 - 4) / 4)] = _e249;
    return;
}
