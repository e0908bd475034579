#version 450 core
#extension GL_ARB_compute_shader : require
#extension GL_ARB_shader_storage_buffer_object : require
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

struct BvhNode {
    vec3 lo;
    uint left_or_first;
    vec3 hi;
    uint count;
};
struct BvhTriangle {
    vec3 v0_;
    uint material;
    vec3 v1_;
    uint source;
    vec3 v2_;
    uint mesh;
};
struct BvhInstance {
    vec4 world_to_object[3];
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
struct Hit {
    float t;
    uint triangle;
    float u;
    float v;
    bool front;
    uint instance;
};
struct Shear {
    uint kx;
    uint ky;
    uint kz;
    vec3 s;
};
struct InstanceRay {
    vec3 o;
    vec3 d;
    vec3 inv;
    Shear sh;
};
struct VolumeParams {
    mat3x3 rotation;
    vec3 origin;
    uint rays_per_probe;
    vec3 spacing;
    uint fixed_rays;
    uvec3 counts;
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
    uvec3 scroll;
    float min_frontface_distance;
    ivec3 scroll_delta;
    uint frame;
    uint ray_budget;
    uint min_rotated_rays;
    float age_priority;
    float rest_after_windows;
};
struct ShadeMaterial {
    vec3 albedo;
    uint pad0_;
    vec3 emission;
    uint pad1_;
};
struct ShadeLight {
    vec3 vector;
    uint kind;
    vec3 power;
    float range;
    vec3 spot_direction;
    float cos_outer;
    float cos_inner;
    uint pad0_;
    uint pad1_;
    uint pad2_;
};
struct ShadeEmitter {
    vec3 corner;
    float cdf;
    vec3 edge1_;
    float probability;
    vec3 edge2_;
    uint pad0_;
    vec3 radiance;
    uint pad1_;
};
struct ShadeParams {
    vec3 sky_zenith;
    uint light_count;
    vec3 sky_horizon;
    uint sky_gradient;
    uint emitter_count;
    uint emitters_sampled;
    uint pad0_;
    uint pad1_;
};
struct Camera {
    vec3 origin;
    uint width;
    vec3 right;
    uint height;
    vec3 up;
    uint mode;
    vec3 forward;
    float exposure;
    vec3 ambient;
    float probe_radius;
    vec3 clip_normal;
    float clip_offset;
};
const uint BVH_NO_HIT = 4294967295u;
const uint BVH_STACK = 64u;
const uint F32_SIGN = 2147483648u;
const uint F32_EXPONENT = 2139095040u;
const uint F32_MAX_BITS = 2139095039u;
const float F16_MAX = 65504.0;
const uint RGB9E5_MAX_BITS = 1199538176u;
const uint ENCODING_F32_ = 0u;
const uint ENCODING_F16_ = 1u;
const uint ENCODING_R11G11B10F = 2u;
const uint ENCODING_RGB9E5_ = 3u;
const float PI = 3.1415927;
const float PROBE_ACTIVE = 0.0;
const float PROBE_INACTIVE = 1.0;
const float PROBE_REACTIVATED = 2.0;
const uint LIGHT_SUN = 0u;
const uint LIGHT_POINT = 1u;
const uint LIGHT_SPOT = 2u;
const float SUN_DISTANCE = 1e30;
const uint MODE_DIRECT = 0u;
const uint MODE_FLAT = 1u;
const uint MODE_PROBES = 2u;
const uint PIXEL_WORDS = 5u;
const uint PROBE_SPHERE = 4294967294u;
const uint CAMERA_EMITTER_STRATA = 6u;
const uint BVH_TRAVERSAL = 2u;
const uint DDGI_SKIP_ZERO_WEIGHT = 1u;
const uint WORKGROUP_SIZE = 64u;

layout(std140, binding = 1) uniform BvhParams_block_0Compute { BvhParams _group_0_binding_7_cs; };

layout(std430, binding = 1) readonly buffer type_4_block_1Compute { BvhNode _group_0_binding_8_cs[]; };

layout(std430, binding = 2) readonly buffer type_5_block_2Compute { BvhTriangle _group_0_binding_9_cs[]; };

layout(std430, binding = 3) readonly buffer type_6_block_3Compute { BvhInstance _group_0_binding_10_cs[]; };

layout(std140, binding = 3) uniform VolumeParams_block_4Compute { VolumeParams _group_0_binding_14_cs; };

layout(std430, binding = 6) readonly buffer type_18_block_5Compute { uint _group_0_binding_15_cs[]; };

layout(std430, binding = 7) readonly buffer type_18_block_6Compute { uint _group_0_binding_16_cs[]; };

layout(std430, binding = 8) readonly buffer type_19_block_7Compute { vec4 _group_0_binding_17_cs[]; };

layout(std430, binding = 4) readonly buffer type_20_block_8Compute { ShadeMaterial _group_0_binding_11_cs[]; };

layout(std430, binding = 5) readonly buffer type_21_block_9Compute { ShadeLight _group_0_binding_12_cs[]; };

layout(std140, binding = 2) uniform ShadeParams_block_10Compute { ShadeParams _group_0_binding_13_cs; };

layout(std430, binding = 9) readonly buffer type_22_block_11Compute { ShadeEmitter _group_0_binding_18_cs[]; };

layout(std430, binding = 0) buffer type_18_block_12Compute { uint _group_0_binding_0_cs[]; };

layout(std140, binding = 0) uniform Camera_block_13Compute { Camera _group_0_binding_2_cs; };


vec3 bvh_safe_direction(vec3 d) {
    vec3 tiny = mix(vec3(-1e-30), vec3(1e-30), greaterThanEqual(d, vec3(0.0)));
    return mix(d, tiny, lessThan(abs(d), vec3(1e-30)));
}

float bvh_slab(vec3 lo, vec3 hi, vec3 origin_1, vec3 inv_dir, float t_max) {
    vec3 t0_ = ((lo - origin_1) * inv_dir);
    vec3 t1_ = ((hi - origin_1) * inv_dir);
    vec3 near = min(t0_, t1_);
    vec3 far_2 = max(t0_, t1_);
    float enter = max(max(near.x, near.y), max(near.z, 0.0));
    float exit = min(min(far_2.x, far_2.y), min(far_2.z, t_max));
    return ((enter <= exit) ? enter : -1.0);
}

Shear bvh_shear(vec3 d_1) {
    uint kz = 2u;
    bool local_3 = false;
    uint kx = 0u;
    uint ky = 0u;
    vec3 a = abs(d_1);
    if ((a.x > a.y)) {
        local_3 = (a.x > a.z);
    } else {
        local_3 = false;
    }
    bool _e13 = local_3;
    if (_e13) {
        kz = 0u;
    } else {
        if ((a.y > a.z)) {
            kz = 1u;
        }
    }
    uint _e19 = kz;
    kx = ((_e19 + 1u) % 3u);
    uint _e25 = kx;
    ky = ((_e25 + 1u) % 3u);
    uint _e31 = kz;
    if ((d_1[_e31] < 0.0)) {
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
    return Shear(_e37, _e38, _e39, vec3((d_1[_e40] / d_1[_e42]), (d_1[_e45] / d_1[_e47]), (1.0 / d_1[_e50])));
}

float bvh_edge(vec2 p, vec2 q) {
    bool local_4 = false;
    bool local_5 = false;
    if (!((p.x < q.x))) {
        if ((p.x == q.x)) {
            local_5 = (p.y < q.y);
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
        return ((p.x * q.y) - (p.y * q.x));
    }
    return -(((q.x * p.y) - (q.y * p.x)));
}

vec4 bvh_triangle(vec3 v0_, vec3 v1_, vec3 v2_, vec3 origin_2, Shear sh, float t_max_1) {
    bool local_6 = false;
    bool local_7 = false;
    bool local_8 = false;
    bool local_9 = false;
    bool local_10 = false;
    bool local_11 = false;
    vec3 a_1 = (v0_ - origin_2);
    vec3 b = (v1_ - origin_2);
    vec3 c = (v2_ - origin_2);
    vec2 a2_ = vec2((a_1[sh.kx] - (sh.s.x * a_1[sh.kz])), (a_1[sh.ky] - (sh.s.y * a_1[sh.kz])));
    vec2 b2_ = vec2((b[sh.kx] - (sh.s.x * b[sh.kz])), (b[sh.ky] - (sh.s.y * b[sh.kz])));
    vec2 c2_ = vec2((c[sh.kx] - (sh.s.x * c[sh.kz])), (c[sh.ky] - (sh.s.y * c[sh.kz])));
    float _e60 = bvh_edge(c2_, b2_);
    float _e61 = bvh_edge(a2_, c2_);
    float _e62 = bvh_edge(b2_, a2_);
    vec4 miss = vec4(-1.0, 0.0, 0.0, 0.0);
    if (!((_e60 < 0.0))) {
        local_6 = (_e61 < 0.0);
    } else {
        local_6 = true;
    }
    bool _e76 = local_6;
    if (!(_e76)) {
        local_7 = (_e62 < 0.0);
    } else {
        local_7 = true;
    }
    bool _e83 = local_7;
    if (_e83) {
        if (!((_e60 > 0.0))) {
            local_9 = (_e61 > 0.0);
        } else {
            local_9 = true;
        }
        bool _e94 = local_9;
        if (!(_e94)) {
            local_10 = (_e62 > 0.0);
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
    float det = ((_e60 + _e61) + _e62);
    if ((det == 0.0)) {
        return miss;
    }
    float t_scaled = (((_e60 * (sh.s.z * a_1[sh.kz])) + (_e61 * (sh.s.z * b[sh.kz]))) + (_e62 * (sh.s.z * c[sh.kz])));
    float t_3 = (t_scaled / det);
    if ((t_3 > 0.0)) {
        local_11 = (t_3 < t_max_1);
    } else {
        local_11 = false;
    }
    bool _e135 = local_11;
    if (!(_e135)) {
        return miss;
    }
    return vec4(t_3, (_e61 / det), (_e62 / det), det);
}

uvec3 bvh_push_order(uint left, float t_left, float t_right) {
    bool local_12 = false;
    bool hit_left = (t_left >= 0.0);
    bool hit_right = (t_right >= 0.0);
    if (hit_left) {
        local_12 = hit_right;
    } else {
        local_12 = false;
    }
    bool _e10 = local_12;
    if (_e10) {
        if ((t_left <= t_right)) {
            return uvec3((left + 1u), left, 2u);
        }
        return uvec3(left, (left + 1u), 2u);
    }
    if (hit_left) {
        return uvec3(left, 0u, 1u);
    }
    if (hit_right) {
        return uvec3((left + 1u), 0u, 1u);
    }
    return uvec3(0u, 0u, 0u);
}

vec3 bvh_transform(vec4 m[3], vec3 p_1, float w) {
    vec4 h = vec4(p_1, w);
    return vec3(dot(m[0], h), dot(m[1], h), dot(m[2], h));
}

Hit bvh_leaf_triangles(BvhNode leaf, vec3 o, vec3 d_2, Shear sh_1, uint instance_index, Hit hit_in, bool any_hit) {
    Hit hit = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uint j = 0u;
    hit = hit_in;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e43 = j;
            j = (_e43 + 1u);
        }
        loop_init = false;
        uint _e10 = j;
        if ((_e10 < leaf.count)) {
        } else {
            break;
        }
        {
            uint _e14 = j;
            uint index_1 = (leaf.left_or_first + _e14);
            BvhTriangle tri = _group_0_binding_9_cs[index_1];
            float _e23 = hit.t;
            vec4 _e24 = bvh_triangle(tri.v0_, tri.v1_, tri.v2_, o, sh_1, _e23);
            if ((_e24.x > 0.0)) {
                vec3 normal = cross((tri.v1_ - tri.v0_), (tri.v2_ - tri.v0_));
                hit = Hit(_e24.x, index_1, _e24.y, _e24.z, (dot(normal, d_2) < 0.0), instance_index);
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

InstanceRay bvh_instance_ray(BvhInstance instance, vec3 origin_3, vec3 direction) {
    vec3 _e5 = bvh_transform(instance.world_to_object, origin_3, 1.0);
    vec3 _e8 = bvh_transform(instance.world_to_object, direction, 0.0);
    vec3 _e9 = bvh_safe_direction(_e8);
    vec3 _e13 = bvh_safe_direction(_e8);
    Shear _e14 = bvh_shear(_e13);
    return InstanceRay(_e5, _e8, (vec3(1.0) / _e9), _e14);
}

void bvh_push_children(BvhNode n, vec3 o_1, vec3 inv, float t_max_2, inout uint stack[64], inout uint size) {
    uint s = 0u;
    bool local_13 = false;
    BvhNode left_1 = _group_0_binding_8_cs[n.left_or_first];
    BvhNode right = _group_0_binding_8_cs[(n.left_or_first + 1u)];
    float _e18 = bvh_slab(left_1.lo, left_1.hi, o_1, inv, t_max_2);
    float _e21 = bvh_slab(right.lo, right.hi, o_1, inv, t_max_2);
    uvec3 _e23 = bvh_push_order(n.left_or_first, _e18, _e21);
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            uint _e43 = s;
            s = (_e43 + 1u);
        }
        loop_init_1 = false;
        uint _e26 = s;
        if ((_e26 < _e23.z)) {
            uint _e31 = size;
            local_13 = (_e31 < BVH_STACK);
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
            stack[_e36] = _e23[_e38];
            uint _e40 = size;
            size = (_e40 + 1u);
        }
    }
    return;
}

Hit bvh_trace_entry(vec3 origin_4, vec3 direction_1, float t_max_in, bool any_hit_1) {
    Hit hit_1 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uvec2 top_stack[64] = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
    uint top = 0u;
    BvhNode node = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool live = false;
    bool local_14 = false;
    uvec2 far = uvec2(0u);
    uint k = 0u;
    uvec2 stack_1[64] = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
    uint size_1 = 0u;
    BvhNode n_1 = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool inside = false;
    bool local_15 = false;
    uvec2 far_1 = uvec2(0u);
    bool local_16 = false;
    hit_1 = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    uint _e13 = _group_0_binding_7_cs.instance_count;
    if ((_e13 == 0u)) {
        Hit _e16 = hit_1;
        return _e16;
    }
    vec3 _e17 = bvh_safe_direction(direction_1);
    vec3 world_inv = (vec3(1.0) / _e17);
    uint _e27 = _group_0_binding_7_cs.tlas_root;
    BvhNode _e29 = _group_0_binding_8_cs[_e27];
    node = _e29;
    vec3 _e32 = node.lo;
    vec3 _e34 = node.hi;
    float _e36 = hit_1.t;
    float _e37 = bvh_slab(_e32, _e34, origin_4, world_inv, _e36);
    live = (_e37 >= 0.0);
    while(true) {
        bool _e41 = live;
        if (_e41) {
        } else {
            break;
        }
        {
            uint _e43 = node.count;
            if ((_e43 == 0u)) {
                uint first = node.left_or_first;
                BvhNode left_2 = _group_0_binding_8_cs[first];
                BvhNode right_1 = _group_0_binding_8_cs[(first + 1u)];
                float _e59 = hit_1.t;
                float _e60 = bvh_slab(left_2.lo, left_2.hi, origin_4, world_inv, _e59);
                float _e64 = hit_1.t;
                float _e65 = bvh_slab(right_1.lo, right_1.hi, origin_4, world_inv, _e64);
                if ((_e60 >= 0.0)) {
                    local_14 = (_e65 >= 0.0);
                } else {
                    local_14 = false;
                }
                bool _e73 = local_14;
                if (_e73) {
                    far = uvec2((first + 1u), floatBitsToUint(_e65));
                    node = left_2;
                    if ((_e60 > _e65)) {
                        far = uvec2(first, floatBitsToUint(_e60));
                        node = right_1;
                    }
                    uint _e82 = top;
                    if ((_e82 < BVH_STACK)) {
                        uint _e85 = top;
                        uvec2 _e87 = far;
                        top_stack[_e85] = _e87;
                        uint _e88 = top;
                        top = (_e88 + 1u);
                    }
                    continue;
                }
                if ((_e60 >= 0.0)) {
                    node = left_2;
                    continue;
                }
                if ((_e65 >= 0.0)) {
                    node = right_1;
                    continue;
                }
            } else {
                k = 0u;
                bool loop_init_2 = true;
                while(true) {
                    if (!loop_init_2) {
                        uint _e221 = k;
                        k = (_e221 + 1u);
                    }
                    loop_init_2 = false;
                    uint _e97 = k;
                    uint _e99 = node.count;
                    if ((_e97 < _e99)) {
                    } else {
                        break;
                    }
                    {
                        uint _e102 = node.left_or_first;
                        uint _e103 = k;
                        uint instance_index_1 = (_e102 + _e103);
                        BvhInstance instance_1 = _group_0_binding_10_cs[instance_index_1];
                        InstanceRay _e108 = bvh_instance_ray(instance_1, origin_4, direction_1);
                        vec3 o_2 = _e108.o;
                        vec3 d_8 = _e108.d;
                        vec3 inv_1 = _e108.inv;
                        Shear sh_2 = _e108.sh;
                        stack_1 = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
                        size_1 = 0u;
                        BvhNode _e120 = _group_0_binding_8_cs[instance_1.blas_root];
                        n_1 = _e120;
                        vec3 _e123 = n_1.lo;
                        vec3 _e125 = n_1.hi;
                        float _e127 = hit_1.t;
                        float _e128 = bvh_slab(_e123, _e125, o_2, inv_1, _e127);
                        inside = (_e128 >= 0.0);
                        while(true) {
                            bool _e132 = inside;
                            if (_e132) {
                            } else {
                                break;
                            }
                            {
                                uint _e134 = n_1.count;
                                if ((_e134 == 0u)) {
                                    uint first_1 = n_1.left_or_first;
                                    BvhNode left_3 = _group_0_binding_8_cs[first_1];
                                    BvhNode right_2 = _group_0_binding_8_cs[(first_1 + 1u)];
                                    float _e150 = hit_1.t;
                                    float _e151 = bvh_slab(left_3.lo, left_3.hi, o_2, inv_1, _e150);
                                    float _e155 = hit_1.t;
                                    float _e156 = bvh_slab(right_2.lo, right_2.hi, o_2, inv_1, _e155);
                                    if ((_e151 >= 0.0)) {
                                        local_15 = (_e156 >= 0.0);
                                    } else {
                                        local_15 = false;
                                    }
                                    bool _e164 = local_15;
                                    if (_e164) {
                                        far_1 = uvec2((first_1 + 1u), floatBitsToUint(_e156));
                                        n_1 = left_3;
                                        if ((_e151 > _e156)) {
                                            far_1 = uvec2(first_1, floatBitsToUint(_e151));
                                            n_1 = right_2;
                                        }
                                        uint _e173 = size_1;
                                        if ((_e173 < BVH_STACK)) {
                                            uint _e176 = size_1;
                                            uvec2 _e178 = far_1;
                                            stack_1[_e176] = _e178;
                                            uint _e179 = size_1;
                                            size_1 = (_e179 + 1u);
                                        }
                                        continue;
                                    }
                                    if ((_e151 >= 0.0)) {
                                        n_1 = left_3;
                                        continue;
                                    }
                                    if ((_e156 >= 0.0)) {
                                        n_1 = right_2;
                                        continue;
                                    }
                                } else {
                                    BvhNode _e186 = n_1;
                                    Hit _e187 = hit_1;
                                    Hit _e188 = bvh_leaf_triangles(_e186, o_2, d_8, sh_2, instance_index_1, _e187, any_hit_1);
                                    hit_1 = _e188;
                                    if (any_hit_1) {
                                        uint _e192 = hit_1.triangle;
                                        local_16 = (_e192 != BVH_NO_HIT);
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
                                while(true) {
                                    uint _e199 = size_1;
                                    if ((_e199 > 0u)) {
                                    } else {
                                        break;
                                    }
                                    {
                                        uint _e202 = size_1;
                                        size_1 = (_e202 - 1u);
                                        uint _e205 = size_1;
                                        uint _e208 = stack_1[_e205].y;
                                        float _e211 = hit_1.t;
                                        if ((uintBitsToFloat(_e208) <= _e211)) {
                                            uint _e214 = size_1;
                                            uint _e217 = stack_1[_e214].x;
                                            BvhNode _e219 = _group_0_binding_8_cs[_e217];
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
            while(true) {
                uint _e225 = top;
                if ((_e225 > 0u)) {
                } else {
                    break;
                }
                {
                    uint _e228 = top;
                    top = (_e228 - 1u);
                    uint _e231 = top;
                    uint _e234 = top_stack[_e231].y;
                    float _e237 = hit_1.t;
                    if ((uintBitsToFloat(_e234) <= _e237)) {
                        uint _e240 = top;
                        uint _e243 = top_stack[_e240].x;
                        BvhNode _e245 = _group_0_binding_8_cs[_e243];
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

Hit bvh_trace_leaves(vec3 origin_5, vec3 direction_2, float t_max_in_1, bool any_hit_2) {
    Hit hit_2 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uint top_stack_1[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint top_1 = 1u;
    BvhNode instances = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool found_instances = false;
    uint k_1 = 0u;
    uint stack_2[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint size_2 = 0u;
    BvhNode leaf_1 = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool found_leaf = false;
    bool local_17 = false;
    hit_2 = Hit(t_max_in_1, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    uint _e13 = _group_0_binding_7_cs.instance_count;
    if ((_e13 == 0u)) {
        Hit _e16 = hit_2;
        return _e16;
    }
    vec3 _e17 = bvh_safe_direction(direction_2);
    vec3 world_inv_1 = (vec3(1.0) / _e17);
    uint _e25 = _group_0_binding_7_cs.tlas_root;
    top_stack_1[0] = _e25;
    while(true) {
        uint _e28 = top_1;
        if ((_e28 > 0u)) {
        } else {
            break;
        }
        {
            instances = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
            found_instances = false;
            while(true) {
                uint _e35 = top_1;
                if ((_e35 > 0u)) {
                } else {
                    break;
                }
                {
                    uint _e38 = top_1;
                    top_1 = (_e38 - 1u);
                    uint _e42 = top_1;
                    uint _e44 = top_stack_1[_e42];
                    BvhNode node_1 = _group_0_binding_8_cs[_e44];
                    float _e50 = hit_2.t;
                    float _e51 = bvh_slab(node_1.lo, node_1.hi, origin_5, world_inv_1, _e50);
                    if ((_e51 < 0.0)) {
                        continue;
                    }
                    if ((node_1.count != 0u)) {
                        instances = node_1;
                        found_instances = true;
                        break;
                    }
                    float _e59 = hit_2.t;
                    bvh_push_children(node_1, origin_5, world_inv_1, _e59, top_stack_1, top_1);
                }
            }
            bool _e60 = found_instances;
            if (!(_e60)) {
                continue;
            }
            k_1 = 0u;
            bool loop_init_3 = true;
            while(true) {
                if (!loop_init_3) {
                    uint _e134 = k_1;
                    k_1 = (_e134 + 1u);
                }
                loop_init_3 = false;
                uint _e64 = k_1;
                uint _e66 = instances.count;
                if ((_e64 < _e66)) {
                } else {
                    break;
                }
                {
                    uint _e69 = instances.left_or_first;
                    uint _e70 = k_1;
                    uint instance_index_2 = (_e69 + _e70);
                    BvhInstance instance_2 = _group_0_binding_10_cs[instance_index_2];
                    InstanceRay _e75 = bvh_instance_ray(instance_2, origin_5, direction_2);
                    stack_2 = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
                    size_2 = 1u;
                    stack_2[0] = instance_2.blas_root;
                    while(true) {
                        uint _e82 = size_2;
                        if ((_e82 > 0u)) {
                        } else {
                            break;
                        }
                        {
                            leaf_1 = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
                            found_leaf = false;
                            while(true) {
                                uint _e89 = size_2;
                                if ((_e89 > 0u)) {
                                } else {
                                    break;
                                }
                                {
                                    uint _e92 = size_2;
                                    size_2 = (_e92 - 1u);
                                    uint _e96 = size_2;
                                    uint _e98 = stack_2[_e96];
                                    BvhNode n_7 = _group_0_binding_8_cs[_e98];
                                    float _e106 = hit_2.t;
                                    float _e107 = bvh_slab(n_7.lo, n_7.hi, _e75.o, _e75.inv, _e106);
                                    if ((_e107 < 0.0)) {
                                        continue;
                                    }
                                    if ((n_7.count != 0u)) {
                                        leaf_1 = n_7;
                                        found_leaf = true;
                                        break;
                                    }
                                    float _e117 = hit_2.t;
                                    bvh_push_children(n_7, _e75.o, _e75.inv, _e117, stack_2, size_2);
                                }
                            }
                            bool _e118 = found_leaf;
                            if (_e118) {
                                BvhNode _e119 = leaf_1;
                                Hit _e123 = hit_2;
                                Hit _e124 = bvh_leaf_triangles(_e119, _e75.o, _e75.d, _e75.sh, instance_index_2, _e123, any_hit_2);
                                hit_2 = _e124;
                                if (any_hit_2) {
                                    uint _e128 = hit_2.triangle;
                                    local_17 = (_e128 != BVH_NO_HIT);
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

Hit bvh_trace(vec3 origin_6, vec3 direction_3, float t_max_in_2, bool any_hit_3) {
    Hit hit_3 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uint top_stack_2[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint top_2 = 1u;
    uint k_2 = 0u;
    uint stack_3[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint size_3 = 0u;
    bool local_18 = false;
    if (false) {
        Hit _e8 = bvh_trace_entry(origin_6, direction_3, t_max_in_2, any_hit_3);
        return _e8;
    }
    if (true) {
        Hit _e13 = bvh_trace_leaves(origin_6, direction_3, t_max_in_2, any_hit_3);
        return _e13;
    }
    hit_3 = Hit(t_max_in_2, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    uint _e23 = _group_0_binding_7_cs.instance_count;
    if ((_e23 == 0u)) {
        Hit _e26 = hit_3;
        return _e26;
    }
    vec3 _e27 = bvh_safe_direction(direction_3);
    vec3 world_inv_2 = (vec3(1.0) / _e27);
    uint _e35 = _group_0_binding_7_cs.tlas_root;
    top_stack_2[0] = _e35;
    while(true) {
        uint _e38 = top_2;
        if ((_e38 > 0u)) {
        } else {
            break;
        }
        {
            uint _e41 = top_2;
            top_2 = (_e41 - 1u);
            uint _e45 = top_2;
            uint _e47 = top_stack_2[_e45];
            BvhNode node_2 = _group_0_binding_8_cs[_e47];
            float _e53 = hit_3.t;
            float _e54 = bvh_slab(node_2.lo, node_2.hi, origin_6, world_inv_2, _e53);
            if ((_e54 < 0.0)) {
                continue;
            }
            if ((node_2.count == 0u)) {
                float _e61 = hit_3.t;
                bvh_push_children(node_2, origin_6, world_inv_2, _e61, top_stack_2, top_2);
                continue;
            }
            k_2 = 0u;
            bool loop_init_4 = true;
            while(true) {
                if (!loop_init_4) {
                    uint _e122 = k_2;
                    k_2 = (_e122 + 1u);
                }
                loop_init_4 = false;
                uint _e64 = k_2;
                if ((_e64 < node_2.count)) {
                } else {
                    break;
                }
                {
                    uint _e68 = k_2;
                    uint instance_index_3 = (node_2.left_or_first + _e68);
                    BvhInstance instance_3 = _group_0_binding_10_cs[instance_index_3];
                    InstanceRay _e73 = bvh_instance_ray(instance_3, origin_6, direction_3);
                    stack_3 = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
                    size_3 = 1u;
                    stack_3[0] = instance_3.blas_root;
                    while(true) {
                        uint _e80 = size_3;
                        if ((_e80 > 0u)) {
                        } else {
                            break;
                        }
                        {
                            uint _e83 = size_3;
                            size_3 = (_e83 - 1u);
                            uint _e87 = size_3;
                            uint _e89 = stack_3[_e87];
                            BvhNode n_8 = _group_0_binding_8_cs[_e89];
                            float _e97 = hit_3.t;
                            float _e98 = bvh_slab(n_8.lo, n_8.hi, _e73.o, _e73.inv, _e97);
                            if ((_e98 < 0.0)) {
                                continue;
                            }
                            if ((n_8.count == 0u)) {
                                float _e107 = hit_3.t;
                                bvh_push_children(n_8, _e73.o, _e73.inv, _e107, stack_3, size_3);
                                continue;
                            }
                            Hit _e111 = hit_3;
                            Hit _e112 = bvh_leaf_triangles(n_8, _e73.o, _e73.d, _e73.sh, instance_index_3, _e111, any_hit_3);
                            hit_3 = _e112;
                            if (any_hit_3) {
                                uint _e116 = hit_3.triangle;
                                local_18 = (_e116 != BVH_NO_HIT);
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

vec3 bvh_hit_normal(Hit hit_4) {
    BvhTriangle tri_1 = _group_0_binding_9_cs[hit_4.triangle];
    vec4 m_1[3] = _group_0_binding_10_cs[hit_4.instance].world_to_object;
    vec3 n_9 = cross((tri_1.v1_ - tri_1.v0_), (tri_1.v2_ - tri_1.v0_));
    vec3 world = vec3((((m_1[0].x * n_9.x) + (m_1[1].x * n_9.y)) + (m_1[2].x * n_9.z)), (((m_1[0].y * n_9.x) + (m_1[1].y * n_9.y)) + (m_1[2].y * n_9.z)), (((m_1[0].z * n_9.x) + (m_1[1].z * n_9.y)) + (m_1[2].z * n_9.z)));
    return normalize(world);
}

bool f32_is_finite(float x) {
    return ((floatBitsToUint(x) & F32_EXPONENT) != F32_EXPONENT);
}

bool f32_all_finite3_(vec3 v) {
    bool local_19 = false;
    bool local_20 = false;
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

float f32_flush_subnormal(float x_1) {
    uint bits = floatBitsToUint(x_1);
    return (((bits & F32_EXPONENT) == 0u) ? uintBitsToFloat((bits & F32_SIGN)) : x_1);
}

vec3 f32_flush_subnormal3_(vec3 v_1) {
    float _e2 = f32_flush_subnormal(v_1.x);
    float _e4 = f32_flush_subnormal(v_1.y);
    float _e6 = f32_flush_subnormal(v_1.z);
    return vec3(_e2, _e4, _e6);
}

vec2 oct_sign_not_zero(vec2 v_2) {
    return mix(vec2(-1.0), vec2(1.0), greaterThanEqual(v_2, vec2(0.0)));
}

vec2 oct_encode(vec3 direction_4) {
    vec3 d_3 = vec3(0.0);
    float l1_ = 0.0;
    vec3 _e1 = f32_flush_subnormal3_(direction_4);
    d_3 = _e1;
    vec3 _e3 = d_3;
    bool _e4 = f32_all_finite3_(_e3);
    if (!(_e4)) {
        return vec2(0.0);
    }
    float _e9 = d_3.x;
    float _e12 = d_3.y;
    float _e16 = d_3.z;
    l1_ = ((abs(_e9) + abs(_e12)) + abs(_e16));
    float _e20 = l1_;
    if ((_e20 == 0.0)) {
        return vec2(0.0);
    }
    float _e25 = l1_;
    bool _e26 = f32_is_finite(_e25);
    if (!(_e26)) {
        vec3 _e28 = d_3;
        d_3 = (_e28 * 5.421011e-20);
        float _e32 = d_3.x;
        float _e35 = d_3.y;
        float _e39 = d_3.z;
        l1_ = ((abs(_e32) + abs(_e35)) + abs(_e39));
    }
    vec3 _e42 = d_3;
    float _e44 = l1_;
    vec2 p_7 = (_e42.xy / vec2(_e44));
    float _e48 = d_3.z;
    if ((_e48 < 0.0)) {
        vec2 _e56 = oct_sign_not_zero(p_7);
        return ((vec2(1.0) - abs(p_7.yx)) * _e56);
    }
    return p_7;
}

vec3 decode_f32_(uvec3 w_1) {
    return uintBitsToFloat(w_1);
}

vec3 decode_f16_(uvec2 w_2) {
    return vec3(unpackHalf2x16(w_2.x), unpackHalf2x16(w_2.y).x);
}

float ufloat_to_f32_(uint w_3, uint mantissa_bits) {
    uint exponent = (w_3 >> mantissa_bits);
    uint mantissa = (w_3 & ((1u << mantissa_bits) - 1u));
    if ((exponent == 0u)) {
        return (float(mantissa) * uintBitsToFloat(((113u - mantissa_bits) << 23u)));
    }
    if ((exponent == 31u)) {
        return uintBitsToFloat((1191182336u | (((1u << mantissa_bits) - 1u) << (23u - mantissa_bits))));
    }
    return uintBitsToFloat((((exponent + 112u) << 23u) | (mantissa << (23u - mantissa_bits))));
}

vec3 decode_r11g11b10f(uint w_4) {
    float _e4 = ufloat_to_f32_((w_4 & 2047u), 6u);
    float _e10 = ufloat_to_f32_(((w_4 >> 11u) & 2047u), 6u);
    float _e14 = ufloat_to_f32_((w_4 >> 22u), 5u);
    return vec3(_e4, _e10, _e14);
}

vec3 decode_rgb9e5_(uint w_5) {
    float scale = uintBitsToFloat((((w_5 >> 27u) + 103u) << 23u));
    return (vec3(float((w_5 & 511u)), float(((w_5 >> 9u) & 511u)), float(((w_5 >> 18u) & 511u))) * scale);
}

uint encoding_words(uint encoding) {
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

vec3 decode_words(uint encoding_1, uvec3 w_6) {
    switch(encoding_1) {
        case 0u: {
            vec3 _e2 = decode_f32_(w_6);
            return _e2;
        }
        case 1u: {
            vec3 _e4 = decode_f16_(w_6.xy);
            return _e4;
        }
        case 2u: {
            vec3 _e6 = decode_r11g11b10f(w_6.x);
            return _e6;
        }
        default: {
            vec3 _e8 = decode_rgb9e5_(w_6.x);
            return _e8;
        }
    }
}

uint volume_probe_count() {
    uint _e3 = _group_0_binding_14_cs.counts.x;
    uint _e7 = _group_0_binding_14_cs.counts.y;
    uint _e12 = _group_0_binding_14_cs.counts.z;
    return ((_e3 * _e7) * _e12);
}

uvec3 volume_probe_index3_(uint probe_1) {
    uvec3 c_1 = _group_0_binding_14_cs.counts;
    return uvec3((probe_1 % c_1.x), ((probe_1 / c_1.x) % c_1.y), (probe_1 / (c_1.x * c_1.y)));
}

uvec3 volume_probe_logical(uint probe_2) {
    uvec3 c_2 = _group_0_binding_14_cs.counts;
    uvec3 _e4 = volume_probe_index3_(probe_2);
    uvec3 _e8 = _group_0_binding_14_cs.scroll;
    return (((_e4 + c_2) - _e8) % c_2);
}

uint volume_probe_slot(uvec3 index) {
    uvec3 c_3 = _group_0_binding_14_cs.counts;
    uvec3 _e6 = _group_0_binding_14_cs.scroll;
    uvec3 s_2 = ((index + _e6) % c_3);
    return (s_2.x + (c_3.x * (s_2.y + (c_3.y * s_2.z))));
}

vec3 volume_probe_position(uint probe_3) {
    vec3 _e3 = _group_0_binding_14_cs.origin;
    vec3 _e6 = _group_0_binding_14_cs.spacing;
    uvec3 _e7 = volume_probe_logical(probe_3);
    return (_e3 + (_e6 * vec3(_e7)));
}

uint atlas_texel(uint probe_4, uint res, uvec2 t) {
    uint tile = (res + 2u);
    uvec3 _e5 = volume_probe_index3_(probe_4);
    uint _e10 = _group_0_binding_14_cs.counts.x;
    uint column = (_e5.x + (_e10 * _e5.z));
    uint _e17 = _group_0_binding_14_cs.counts.x;
    uint _e22 = _group_0_binding_14_cs.counts.z;
    uint width = ((tile * _e17) * _e22);
    return (((((_e5.y * tile) + t.y) * width) + (column * tile)) + t.x);
}

uint distance_words(uint encoding_2) {
    return ((encoding_2 == ENCODING_F32_) ? 2u : 1u);
}

bool ddgi_probe_active(uint probe_5) {
    float _e4 = _group_0_binding_17_cs[probe_5].w;
    return (_e4 != PROBE_INACTIVE);
}

vec3 ddgi_probe_position(uint probe_6) {
    vec3 _e1 = volume_probe_position(probe_6);
    vec4 _e4 = _group_0_binding_17_cs[probe_6];
    return (_e1 + _e4.xyz);
}

vec3 read_irradiance_texel(uint probe_7, uvec2 t_1) {
    uvec3 w_7 = uvec3(0u);
    uint k_3 = 0u;
    uint _e4 = _group_0_binding_14_cs.irradiance_encoding;
    uint _e5 = encoding_words(_e4);
    uint _e8 = _group_0_binding_14_cs.irradiance_res;
    uint _e9 = atlas_texel(probe_7, _e8, t_1);
    uint base = (_e9 * _e5);
    bool loop_init_5 = true;
    while(true) {
        if (!loop_init_5) {
            uint _e25 = k_3;
            k_3 = (_e25 + 1u);
        }
        loop_init_5 = false;
        uint _e16 = k_3;
        if ((_e16 < _e5)) {
        } else {
            break;
        }
        {
            uint _e18 = k_3;
            uint _e21 = k_3;
            uint _e24 = _group_0_binding_15_cs[(base + _e21)];
            w_7[_e18] = _e24;
        }
    }
    uint _e30 = _group_0_binding_14_cs.irradiance_encoding;
    uvec3 _e31 = w_7;
    vec3 _e32 = decode_words(_e30, _e31);
    return _e32;
}

vec2 read_distance_texel(uint probe_8, uvec2 t_2) {
    uint _e4 = _group_0_binding_14_cs.distance_encoding;
    uint _e5 = distance_words(_e4);
    uint _e8 = _group_0_binding_14_cs.distance_res;
    uint _e9 = atlas_texel(probe_8, _e8, t_2);
    uint base_1 = (_e9 * _e5);
    if ((_e5 == 2u)) {
        uint _e15 = _group_0_binding_16_cs[base_1];
        uint _e21 = _group_0_binding_16_cs[(base_1 + 1u)];
        return vec2(uintBitsToFloat(_e15), uintBitsToFloat(_e21));
    }
    uint _e26 = _group_0_binding_16_cs[base_1];
    return unpackHalf2x16(_e26);
}

vec2 tile_position(vec3 d_4, uint res_1) {
    vec2 _e2 = oct_encode(d_4);
    return (clamp((((_e2 * 0.5) + vec2(0.5)) * float(res_1)), vec2(0.0), vec2(float(res_1))) + vec2(0.5));
}

vec3 bilinear_irradiance(uint probe_9, vec3 d_5) {
    uint _e4 = _group_0_binding_14_cs.irradiance_res;
    vec2 _e5 = tile_position(d_5, _e4);
    uvec2 i_1 = uvec2(floor(_e5));
    vec2 f = (_e5 - floor(_e5));
    vec3 _e10 = read_irradiance_texel(probe_9, i_1);
    vec3 _e15 = read_irradiance_texel(probe_9, (i_1 + uvec2(1u, 0u)));
    vec3 _e20 = read_irradiance_texel(probe_9, (i_1 + uvec2(0u, 1u)));
    vec3 _e25 = read_irradiance_texel(probe_9, (i_1 + uvec2(1u, 1u)));
    return mix(mix(_e10, _e15, f.x), mix(_e20, _e25, f.x), f.y);
}

vec2 bilinear_distance(uint probe_10, vec3 d_6) {
    uint _e4 = _group_0_binding_14_cs.distance_res;
    vec2 _e5 = tile_position(d_6, _e4);
    uvec2 i_2 = uvec2(floor(_e5));
    vec2 f_1 = (_e5 - floor(_e5));
    vec2 _e10 = read_distance_texel(probe_10, i_2);
    vec2 _e15 = read_distance_texel(probe_10, (i_2 + uvec2(1u, 0u)));
    vec2 _e20 = read_distance_texel(probe_10, (i_2 + uvec2(0u, 1u)));
    vec2 _e25 = read_distance_texel(probe_10, (i_2 + uvec2(1u, 1u)));
    return mix(mix(_e10, _e15, f_1.x), mix(_e20, _e25, f_1.x), f_1.y);
}

vec3 ddgi_biased_position(vec3 p_2, vec3 n_2, vec3 v_3) {
    uint _e5 = _group_0_binding_14_cs.bias_mode;
    if ((_e5 == 0u)) {
        vec3 s_3 = _group_0_binding_14_cs.spacing;
        float min_spacing = min(s_3.x, min(s_3.y, s_3.z));
        float _e25 = _group_0_binding_14_cs.self_shadow_bias;
        return (p_2 + (((0.2 * n_2) + (0.8 * v_3)) * ((0.75 * min_spacing) * _e25)));
    }
    float _e31 = _group_0_binding_14_cs.normal_bias;
    float _e36 = _group_0_binding_14_cs.view_bias;
    return ((p_2 + (n_2 * _e31)) + (v_3 * _e36));
}

vec3 ddgi_irradiance(vec3 p_3, vec3 n_3, vec3 v_4) {
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    vec3 plain_sum = vec3(0.0);
    uint corner = 0u;
    float trilinear = 0.0;
    bool local_21 = false;
    float weight = 0.0;
    bool local_22 = false;
    vec3 encoded = vec3(0.0);
    vec3 _e3 = ddgi_biased_position(p_3, n_3, v_4);
    uvec3 _e6 = _group_0_binding_14_cs.counts;
    vec3 last = vec3(max((ivec3(_e6) - ivec3(2)), ivec3(0)));
    vec3 _e17 = _group_0_binding_14_cs.origin;
    vec3 _e21 = _group_0_binding_14_cs.spacing;
    vec3 grid = ((_e3 - _e17) / _e21);
    vec3 base_2 = clamp(floor(grid), vec3(0.0), last);
    vec3 alpha = clamp((grid - base_2), vec3(0.0), vec3(1.0));
    bool loop_init_6 = true;
    while(true) {
        if (!loop_init_6) {
            uint _e173 = corner;
            corner = (_e173 + 1u);
        }
        loop_init_6 = false;
        uint _e43 = corner;
        if ((_e43 < 8u)) {
        } else {
            break;
        }
        {
            uint _e46 = corner;
            uint _e49 = corner;
            uint _e54 = corner;
            uvec3 offset = uvec3((_e46 & 1u), ((_e49 >> 1u) & 1u), (_e54 >> 2u));
            uvec3 _e62 = _group_0_binding_14_cs.counts;
            uvec3 index_2 = min((uvec3(base_2) + offset), (_e62 - uvec3(1u)));
            uint _e67 = volume_probe_slot(index_2);
            vec3 _e68 = ddgi_probe_position(_e67);
            vec3 tri3_ = mix((vec3(1.0) - alpha), alpha, equal(offset, uvec3(1u)));
            trilinear = ((tri3_.x * tri3_.y) * tri3_.z);
            bool _e82 = ddgi_probe_active(_e67);
            if (!(_e82)) {
                trilinear = 0.0;
            }
            float _e85 = trilinear;
            if ((_e85 == 0.0)) {
                local_21 = true;
            } else {
                local_21 = false;
            }
            bool _e95 = local_21;
            if (_e95) {
                continue;
            }
            vec3 _e96 = bilinear_irradiance(_e67, n_3);
            vec3 _e97 = plain_sum;
            float _e98 = trilinear;
            plain_sum = (_e97 + (_e96 * _e98));
            vec3 to_probe = (_e68 - p_3);
            float to_probe_len = length(to_probe);
            weight = 1.0;
            if ((to_probe_len > 0.0)) {
                float wrap = ((dot((to_probe / vec3(to_probe_len)), n_3) + 1.0) * 0.5);
                weight = ((wrap * wrap) + 0.2);
            }
            vec3 from_probe = (_e3 - _e68);
            float r = length(from_probe);
            if ((r > 0.0)) {
                uint _e125 = _group_0_binding_14_cs.visibility;
                local_22 = (_e125 != 0u);
            } else {
                local_22 = false;
            }
            bool _e129 = local_22;
            if (_e129) {
                vec2 _e132 = bilinear_distance(_e67, (from_probe / vec3(r)));
                float mean = _e132.x;
                if ((r > mean)) {
                    float variance = abs((_e132.y - (mean * mean)));
                    float excess = (r - mean);
                    float chebyshev = (variance / max((variance + (excess * excess)), 1e-30));
                    float _e145 = weight;
                    weight = (_e145 * max(((chebyshev * chebyshev) * chebyshev), 0.05));
                }
            }
            float _e151 = weight;
            if ((_e151 < 0.2)) {
                float _e154 = weight;
                float _e155 = weight;
                float _e157 = weight;
                weight = (((_e154 * _e155) * _e157) * 25.0);
            }
            float _e161 = weight;
            float _e164 = trilinear;
            weight = (max(_e161, 1e-6) * _e164);
            vec3 _e166 = sum;
            float _e167 = weight;
            sum = (_e166 + (_e96 * _e167));
            float _e170 = weight_sum;
            float _e171 = weight;
            weight_sum = (_e170 + _e171);
        }
    }
    vec3 _e176 = plain_sum;
    encoded = _e176;
    float _e178 = weight_sum;
    if ((_e178 > 1e-20)) {
        vec3 _e181 = sum;
        float _e182 = weight_sum;
        encoded = (_e181 / vec3(_e182));
    }
    vec3 _e185 = encoded;
    float _e191 = _group_0_binding_14_cs.gamma;
    return pow(max(_e185, vec3(0.0)), vec3(_e191));
}

vec3 sky_radiance(vec3 direction_5) {
    uint _e3 = _group_0_binding_13_cs.sky_gradient;
    if ((_e3 == 0u)) {
        vec3 _e8 = _group_0_binding_13_cs.sky_zenith;
        return _e8;
    }
    float t_4 = clamp(direction_5.y, 0.0, 1.0);
    vec3 _e15 = _group_0_binding_13_cs.sky_horizon;
    vec3 _e18 = _group_0_binding_13_cs.sky_zenith;
    vec3 _e21 = _group_0_binding_13_cs.sky_horizon;
    return (_e15 + ((_e18 - _e21) * t_4));
}

vec3 offset_ray_origin(vec3 p_4, vec3 n_4) {
    vec3 a_2 = abs(p_4);
    float scale_1 = max(max(a_2.x, a_2.y), max(a_2.z, 0.03125));
    return (p_4 + (n_4 * (scale_1 * 1.5258789e-5)));
}

float range_window(float distance_, float range) {
    float x_3 = (distance_ / range);
    float w_8 = clamp((1.0 - (((x_3 * x_3) * x_3) * x_3)), 0.0, 1.0);
    return (w_8 * w_8);
}

float spot_cone(float cos_angle, float cos_outer, float cos_inner) {
    if ((cos_inner <= cos_outer)) {
        return ((cos_angle >= cos_outer) ? 1.0 : 0.0);
    }
    float t_5 = clamp(((cos_angle - cos_outer) / (cos_inner - cos_outer)), 0.0, 1.0);
    return ((t_5 * t_5) * (3.0 - (2.0 * t_5)));
}

vec3 direct_irradiance(vec3 p_5, vec3 n_5) {
    vec3 total = vec3(0.0);
    uint i = 0u;
    bool local_23 = false;
    bool local_24 = false;
    float cone = 0.0;
    bool local_25 = false;
    vec3 _e2 = offset_ray_origin(p_5, n_5);
    bool loop_init_7 = true;
    while(true) {
        if (!loop_init_7) {
            uint _e91 = i;
            i = (_e91 + 1u);
        }
        loop_init_7 = false;
        uint _e8 = i;
        uint _e11 = _group_0_binding_13_cs.light_count;
        if ((_e8 < _e11)) {
        } else {
            break;
        }
        {
            uint _e14 = i;
            ShadeLight light = _group_0_binding_12_cs[_e14];
            if ((light.kind == LIGHT_SUN)) {
                vec3 l = -(light.vector);
                float cos_n = dot(n_5, l);
                if ((cos_n > 0.0)) {
                    Hit _e29 = bvh_trace(_e2, l, SUN_DISTANCE, true);
                    local_23 = (_e29.triangle == BVH_NO_HIT);
                } else {
                    local_23 = false;
                }
                bool _e34 = local_23;
                if (_e34) {
                    vec3 _e35 = total;
                    total = (_e35 + (light.power * cos_n));
                }
                continue;
            }
            vec3 to_light = (light.vector - _e2);
            float distance2_ = dot(to_light, to_light);
            float distance_1 = sqrt(distance2_);
            if (!((distance_1 == 0.0))) {
                local_24 = (distance_1 >= light.range);
            } else {
                local_24 = true;
            }
            bool _e51 = local_24;
            if (_e51) {
                continue;
            }
            vec3 l_1 = (to_light / vec3(distance_1));
            float cos_n_1 = dot(n_5, l_1);
            if ((cos_n_1 <= 0.0)) {
                continue;
            }
            cone = 1.0;
            if ((light.kind == LIGHT_SPOT)) {
                float _e67 = spot_cone(dot(-(l_1), light.spot_direction), light.cos_outer, light.cos_inner);
                cone = _e67;
            }
            float _e68 = cone;
            if ((_e68 > 0.0)) {
                Hit _e75 = bvh_trace(_e2, to_light, 0.9999, true);
                local_25 = (_e75.triangle == BVH_NO_HIT);
            } else {
                local_25 = false;
            }
            bool _e80 = local_25;
            if (_e80) {
                vec3 _e81 = total;
                float _e83 = cone;
                float _e86 = range_window(distance_1, light.range);
                total = (_e81 + (light.power * (((cos_n_1 * _e83) * _e86) / distance2_)));
            }
        }
    }
    vec3 _e94 = total;
    return _e94;
}

uint pcg_hash(uint x_2) {
    uint state_2 = ((x_2 * 747796405u) + 2891336453u);
    uint word = (((state_2 >> ((state_2 >> 28u) + 4u)) ^ state_2) * 277803737u);
    return ((word >> 22u) ^ word);
}

float next_uniform(inout uint state) {
    uint _e1 = state;
    uint _e2 = pcg_hash(_e1);
    state = _e2;
    uint _e3 = state;
    return (float((_e3 >> 8u)) * 5.9604645e-8);
}

uint pick_emitter(float u) {
    uint lo_1 = 0u;
    uint hi_1 = 0u;
    uint _e5 = _group_0_binding_13_cs.emitter_count;
    hi_1 = (_e5 - 1u);
    while(true) {
        uint _e9 = lo_1;
        uint _e10 = hi_1;
        if ((_e9 < _e10)) {
        } else {
            break;
        }
        {
            uint _e12 = lo_1;
            uint _e13 = hi_1;
            uint mid = ((_e12 + _e13) / 2u);
            float _e20 = _group_0_binding_18_cs[mid].cdf;
            if ((_e20 > u)) {
                hi_1 = mid;
            } else {
                lo_1 = (mid + 1u);
            }
        }
    }
    uint _e24 = lo_1;
    return _e24;
}

vec3 sampled_emitters(vec3 p_6, vec3 n_6, uint seed, uint strata) {
    bool local_26 = false;
    bool local_27 = false;
    uint state_1 = 0u;
    vec3 total_1 = vec3(0.0);
    uint s_1 = 0u;
    float low = 0.0;
    bool local_28 = false;
    bool local_29 = false;
    uint _e6 = _group_0_binding_13_cs.emitters_sampled;
    if (!((_e6 == 0u))) {
        uint _e14 = _group_0_binding_13_cs.emitter_count;
        local_26 = (_e14 == 0u);
    } else {
        local_26 = true;
    }
    bool _e18 = local_26;
    if (!(_e18)) {
        local_27 = (strata == 0u);
    } else {
        local_27 = true;
    }
    bool _e25 = local_27;
    if (_e25) {
        return vec3(0.0);
    }
    vec3 _e28 = offset_ray_origin(p_6, n_6);
    uint samples = (strata * strata);
    float cell = (1.0 / float(strata));
    state_1 = seed;
    bool loop_init_8 = true;
    while(true) {
        if (!loop_init_8) {
            uint _e131 = s_1;
            s_1 = (_e131 + 1u);
        }
        loop_init_8 = false;
        uint _e39 = s_1;
        if ((_e39 < samples)) {
        } else {
            break;
        }
        {
            uint _e41 = s_1;
            float _e44 = next_uniform(state_1);
            float a_3 = ((float((_e41 % strata)) + _e44) * cell);
            uint _e47 = s_1;
            float _e50 = next_uniform(state_1);
            float u2_ = ((float((_e47 / strata)) + _e50) * cell);
            uint _e53 = pick_emitter(a_3);
            ShadeEmitter e_1 = _group_0_binding_18_cs[_e53];
            low = 0.0;
            if ((_e53 > 0u)) {
                float _e66 = _group_0_binding_18_cs[(_e53 - 1u)].cdf;
                low = _e66;
            }
            float _e67 = low;
            float _e70 = low;
            float u1_ = clamp(((a_3 - _e67) / max((e_1.cdf - _e70), 1e-30)), 0.0, 1.0);
            float r_1 = sqrt(u1_);
            vec3 q_1 = ((e_1.corner + (e_1.edge1_ * (r_1 * (1.0 - u2_)))) + (e_1.edge2_ * (r_1 * u2_)));
            vec3 to_light_1 = (q_1 - _e28);
            float distance2_1 = dot(to_light_1, to_light_1);
            float cos_area = (-(dot(to_light_1, cross(e_1.edge1_, e_1.edge2_))) * 0.5);
            float cos_n_2 = dot(n_6, to_light_1);
            if (!((distance2_1 == 0.0))) {
                local_28 = (cos_area <= 0.0);
            } else {
                local_28 = true;
            }
            bool _e108 = local_28;
            if (!(_e108)) {
                local_29 = (cos_n_2 <= 0.0);
            } else {
                local_29 = true;
            }
            bool _e115 = local_29;
            if (_e115) {
                continue;
            }
            Hit _e118 = bvh_trace(_e28, to_light_1, 0.9999, true);
            if ((_e118.triangle == BVH_NO_HIT)) {
                float g = ((cos_n_2 / distance2_1) * (cos_area / distance2_1));
                vec3 _e125 = total_1;
                total_1 = (_e125 + (e_1.radiance * (g / e_1.probability)));
            }
        }
    }
    vec3 _e134 = total_1;
    return (_e134 * (1.0 / float(samples)));
}

float sphere_hit(vec3 origin_7, vec3 d_7, vec3 centre, float radius) {
    vec3 oc = (origin_7 - centre);
    float b_1 = dot(oc, d_7);
    vec3 h_1 = (oc - (b_1 * d_7));
    float disc = ((radius * radius) - dot(h_1, h_1));
    if ((disc < 0.0)) {
        return -1.0;
    }
    float t_6 = (-(b_1) - sqrt(disc));
    return ((t_6 > 0.0) ? t_6 : -1.0);
}

uint tone_map(vec3 radiance_1) {
    float _e3 = _group_0_binding_2_cs.exposure;
    vec3 x_4 = max((radiance_1 * _e3), vec3(0.0));
    vec3 y = (x_4 / (vec3(1.0) + x_4));
    vec3 srgb = mix(((1.055 * pow(y, vec3(0.41666666))) - vec3(0.055)), (12.92 * y), lessThanEqual(y, vec3(0.0031308)));
    uvec3 q_2 = uvec3(((clamp(srgb, vec3(0.0), vec3(1.0)) * 255.0) + vec3(0.5)));
    return (((q_2.x | (q_2.y << 8u)) | (q_2.z << 16u)) | 4278190080u);
}

void main() {
    uvec3 gid = gl_GlobalInvocationID;
    uvec3 groups = gl_NumWorkGroups;
    bool local = false;
    vec3 origin = vec3(0.0);
    bool local_1 = false;
    vec3 radiance = vec3(0.0);
    uint id = 0u;
    vec3 e = vec3(0.0);
    float nearest = 0.0;
    uint probe = 0u;
    bool local_2 = false;
    uint i_3 = (gid.x + ((gid.y * groups.x) * WORKGROUP_SIZE));
    uint _e11 = _group_0_binding_2_cs.width;
    uint _e14 = _group_0_binding_2_cs.height;
    if (!((i_3 >= (_e11 * _e14)))) {
        local = (i_3 >= (uint(_group_0_binding_0_cs.length()) / PIXEL_WORDS));
    } else {
        local = true;
    }
    bool _e26 = local;
    if (_e26) {
        return;
    }
    uint _e29 = _group_0_binding_2_cs.width;
    float px = (float((i_3 % _e29)) + 0.5);
    uint _e36 = _group_0_binding_2_cs.width;
    float py = (float((i_3 / _e36)) + 0.5);
    uint _e45 = _group_0_binding_2_cs.width;
    float u_1 = (((2.0 * px) / float(_e45)) - 1.0);
    uint _e54 = _group_0_binding_2_cs.height;
    float v_5 = (1.0 - ((2.0 * py) / float(_e54)));
    vec3 _e61 = _group_0_binding_2_cs.forward;
    vec3 _e64 = _group_0_binding_2_cs.right;
    vec3 _e69 = _group_0_binding_2_cs.up;
    vec3 d_9 = normalize(((_e61 + (u_1 * _e64)) + (v_5 * _e69)));
    vec3 _e75 = _group_0_binding_2_cs.origin;
    origin = _e75;
    vec3 _e79 = _group_0_binding_2_cs.clip_normal;
    vec3 _e80 = origin;
    float _e84 = _group_0_binding_2_cs.clip_offset;
    float above = (dot(_e79, _e80) - _e84);
    vec3 _e88 = _group_0_binding_2_cs.clip_normal;
    float toward = dot(_e88, d_9);
    if ((above > 0.0)) {
        local_1 = (toward < 0.0);
    } else {
        local_1 = false;
    }
    bool _e97 = local_1;
    if (_e97) {
        vec3 _e98 = origin;
        origin = (_e98 + (d_9 * (above / -(toward))));
    }
    vec3 _e103 = origin;
    Hit _e106 = bvh_trace(_e103, d_9, 1e30, false);
    id = _e106.triangle;
    if ((_e106.triangle == BVH_NO_HIT)) {
        vec3 _e115 = sky_radiance(d_9);
        radiance = _e115;
    } else {
        if (_e106.front) {
            vec3 _e117 = origin;
            vec3 p_8 = (_e117 + (d_9 * _e106.t));
            vec3 _e121 = bvh_hit_normal(_e106);
            uint _e127 = _group_0_binding_9_cs[_e106.triangle].material;
            ShadeMaterial m_2 = _group_0_binding_11_cs[_e127];
            vec3 _e130 = direct_irradiance(p_8, _e121);
            uint _e131 = pcg_hash(i_3);
            vec3 _e133 = sampled_emitters(p_8, _e121, _e131, CAMERA_EMITTER_STRATA);
            e = (_e130 + _e133);
            uint _e138 = _group_0_binding_2_cs.mode;
            if ((_e138 == MODE_FLAT)) {
                vec3 _e141 = e;
                vec3 _e144 = _group_0_binding_2_cs.ambient;
                e = (_e141 + _e144);
            } else {
                uint _e148 = _group_0_binding_2_cs.mode;
                if ((_e148 == MODE_PROBES)) {
                    vec3 _e151 = e;
                    vec3 _e153 = ddgi_irradiance(p_8, _e121, -(d_9));
                    e = (_e151 + _e153);
                }
            }
            vec3 _e159 = e;
            radiance = (m_2.emission + ((m_2.albedo * 0.31830987) * _e159));
        }
    }
    float _e164 = _group_0_binding_2_cs.probe_radius;
    if ((_e164 > 0.0)) {
        nearest = ((_e106.triangle != BVH_NO_HIT) ? _e106.t : 1e30);
        bool loop_init_9 = true;
        while(true) {
            if (!loop_init_9) {
                uint _e215 = probe;
                probe = (_e215 + 1u);
            }
            loop_init_9 = false;
            uint _e176 = probe;
            uint _e177 = volume_probe_count();
            if ((_e176 < _e177)) {
            } else {
                break;
            }
            {
                uint _e179 = probe;
                bool _e180 = ddgi_probe_active(_e179);
                if (!(_e180)) {
                    continue;
                }
                uint _e182 = probe;
                vec3 _e183 = ddgi_probe_position(_e182);
                vec3 _e184 = origin;
                float _e187 = _group_0_binding_2_cs.probe_radius;
                float _e188 = sphere_hit(_e184, d_9, _e183, _e187);
                if ((_e188 > 0.0)) {
                    float _e193 = nearest;
                    local_2 = (_e188 < _e193);
                } else {
                    local_2 = false;
                }
                bool _e196 = local_2;
                if (_e196) {
                    nearest = _e188;
                    vec3 _e197 = origin;
                    vec3 n_10 = normalize(((_e197 + (d_9 * _e188)) - _e183));
                    uint _e202 = probe;
                    vec3 _e203 = bilinear_irradiance(_e202, n_10);
                    float _e209 = _group_0_binding_14_cs.gamma;
                    vec3 e_2 = pow(max(_e203, vec3(0.0)), vec3(_e209));
                    radiance = (e_2 * 0.31830987);
                    id = PROBE_SPHERE;
                }
            }
        }
    }
    uint at = (i_3 * PIXEL_WORDS);
    float _e223 = radiance.x;
    _group_0_binding_0_cs[at] = floatBitsToUint(_e223);
    float _e230 = radiance.y;
    _group_0_binding_0_cs[(at + 1u)] = floatBitsToUint(_e230);
    float _e237 = radiance.z;
    _group_0_binding_0_cs[(at + 2u)] = floatBitsToUint(_e237);
    uint _e243 = id;
    _group_0_binding_0_cs[(at + 3u)] = _e243;
    vec3 _e248 = radiance;
    uint _e249 = tone_map(_e248);
    _group_0_binding_0_cs[(at + 4u)] = _e249;
    return;
}

