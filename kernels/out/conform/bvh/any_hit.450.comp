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
struct Ray {
    vec4 origin;
    vec4 direction;
};
const uint BVH_NO_HIT = 4294967295u;
const uint BVH_STACK = 64u;
const uint BVH_TRAVERSAL = 2u;
const uint WORKGROUP_SIZE = 64u;

layout(std140, binding = 0) uniform BvhParams_block_0Compute { BvhParams _group_0_binding_7_cs; };

layout(std430, binding = 2) readonly buffer type_4_block_1Compute { BvhNode _group_0_binding_8_cs[]; };

layout(std430, binding = 3) readonly buffer type_5_block_2Compute { BvhTriangle _group_0_binding_9_cs[]; };

layout(std430, binding = 4) readonly buffer type_6_block_3Compute { BvhInstance _group_0_binding_10_cs[]; };

layout(std430, binding = 0) readonly buffer type_16_block_4Compute { Ray _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_18_block_5Compute { uvec4 _group_0_binding_1_cs[]; };


vec3 bvh_safe_direction(vec3 d) {
    vec3 tiny = mix(vec3(-1e-30), vec3(1e-30), greaterThanEqual(d, vec3(0.0)));
    return mix(d, tiny, lessThan(abs(d), vec3(1e-30)));
}

float bvh_slab(vec3 lo, vec3 hi, vec3 origin, vec3 inv_dir, float t_max) {
    vec3 t0_ = ((lo - origin) * inv_dir);
    vec3 t1_ = ((hi - origin) * inv_dir);
    vec3 near = min(t0_, t1_);
    vec3 far_2 = max(t0_, t1_);
    float enter = max(max(near.x, near.y), max(near.z, 0.0));
    float exit = min(min(far_2.x, far_2.y), min(far_2.z, t_max));
    return ((enter <= exit) ? enter : -1.0);
}

Shear bvh_shear(vec3 d_1) {
    uint kz = 2u;
    bool local_1 = false;
    uint kx = 0u;
    uint ky = 0u;
    vec3 a = abs(d_1);
    if ((a.x > a.y)) {
        local_1 = (a.x > a.z);
    } else {
        local_1 = false;
    }
    bool _e13 = local_1;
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
    bool local_2 = false;
    bool local_3 = false;
    if (!((p.x < q.x))) {
        if ((p.x == q.x)) {
            local_3 = (p.y < q.y);
        } else {
            local_3 = false;
        }
        bool _e17 = local_3;
        local_2 = _e17;
    } else {
        local_2 = true;
    }
    bool _e19 = local_2;
    if (_e19) {
        return ((p.x * q.y) - (p.y * q.x));
    }
    return -(((q.x * p.y) - (q.y * p.x)));
}

vec4 bvh_triangle(vec3 v0_, vec3 v1_, vec3 v2_, vec3 origin_1, Shear sh, float t_max_1) {
    bool local_4 = false;
    bool local_5 = false;
    bool local_6 = false;
    bool local_7 = false;
    bool local_8 = false;
    bool local_9 = false;
    vec3 a_1 = (v0_ - origin_1);
    vec3 b = (v1_ - origin_1);
    vec3 c = (v2_ - origin_1);
    vec2 a2_ = vec2((a_1[sh.kx] - (sh.s.x * a_1[sh.kz])), (a_1[sh.ky] - (sh.s.y * a_1[sh.kz])));
    vec2 b2_ = vec2((b[sh.kx] - (sh.s.x * b[sh.kz])), (b[sh.ky] - (sh.s.y * b[sh.kz])));
    vec2 c2_ = vec2((c[sh.kx] - (sh.s.x * c[sh.kz])), (c[sh.ky] - (sh.s.y * c[sh.kz])));
    float _e60 = bvh_edge(c2_, b2_);
    float _e61 = bvh_edge(a2_, c2_);
    float _e62 = bvh_edge(b2_, a2_);
    vec4 miss = vec4(-1.0, 0.0, 0.0, 0.0);
    if (!((_e60 < 0.0))) {
        local_4 = (_e61 < 0.0);
    } else {
        local_4 = true;
    }
    bool _e76 = local_4;
    if (!(_e76)) {
        local_5 = (_e62 < 0.0);
    } else {
        local_5 = true;
    }
    bool _e83 = local_5;
    if (_e83) {
        if (!((_e60 > 0.0))) {
            local_7 = (_e61 > 0.0);
        } else {
            local_7 = true;
        }
        bool _e94 = local_7;
        if (!(_e94)) {
            local_8 = (_e62 > 0.0);
        } else {
            local_8 = true;
        }
        bool _e101 = local_8;
        local_6 = _e101;
    } else {
        local_6 = false;
    }
    bool _e103 = local_6;
    if (_e103) {
        return miss;
    }
    float det = ((_e60 + _e61) + _e62);
    if ((det == 0.0)) {
        return miss;
    }
    float t_scaled = (((_e60 * (sh.s.z * a_1[sh.kz])) + (_e61 * (sh.s.z * b[sh.kz]))) + (_e62 * (sh.s.z * c[sh.kz])));
    float t = (t_scaled / det);
    if ((t > 0.0)) {
        local_9 = (t < t_max_1);
    } else {
        local_9 = false;
    }
    bool _e135 = local_9;
    if (!(_e135)) {
        return miss;
    }
    return vec4(t, (_e61 / det), (_e62 / det), det);
}

uvec3 bvh_push_order(uint left, float t_left, float t_right) {
    bool local_10 = false;
    bool hit_left = (t_left >= 0.0);
    bool hit_right = (t_right >= 0.0);
    if (hit_left) {
        local_10 = hit_right;
    } else {
        local_10 = false;
    }
    bool _e10 = local_10;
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

Hit bvh_leaf_triangles(BvhNode leaf, vec3 o, vec3 d_2, Shear sh_1, uint instance_index, Hit hit_in, bool any_hit_1) {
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
            uint index = (leaf.left_or_first + _e14);
            BvhTriangle tri = _group_0_binding_9_cs[index];
            float _e23 = hit.t;
            vec4 _e24 = bvh_triangle(tri.v0_, tri.v1_, tri.v2_, o, sh_1, _e23);
            if ((_e24.x > 0.0)) {
                vec3 normal = cross((tri.v1_ - tri.v0_), (tri.v2_ - tri.v0_));
                hit = Hit(_e24.x, index, _e24.y, _e24.z, (dot(normal, d_2) < 0.0), instance_index);
                if (any_hit_1) {
                    Hit _e42 = hit;
                    return _e42;
                }
            }
        }
    }
    Hit _e46 = hit;
    return _e46;
}

InstanceRay bvh_instance_ray(BvhInstance instance, vec3 origin_2, vec3 direction) {
    vec3 _e5 = bvh_transform(instance.world_to_object, origin_2, 1.0);
    vec3 _e8 = bvh_transform(instance.world_to_object, direction, 0.0);
    vec3 _e9 = bvh_safe_direction(_e8);
    vec3 _e13 = bvh_safe_direction(_e8);
    Shear _e14 = bvh_shear(_e13);
    return InstanceRay(_e5, _e8, (vec3(1.0) / _e9), _e14);
}

void bvh_push_children(BvhNode n, vec3 o_1, vec3 inv, float t_max_2, inout uint stack[64], inout uint size) {
    uint s = 0u;
    bool local_11 = false;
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
            local_11 = (_e31 < BVH_STACK);
        } else {
            local_11 = false;
        }
        bool _e35 = local_11;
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

Hit bvh_trace_entry(vec3 origin_3, vec3 direction_1, float t_max_in, bool any_hit_2) {
    Hit hit_1 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uvec2 top_stack[64] = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
    uint top = 0u;
    BvhNode node = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool live = false;
    bool local_12 = false;
    uvec2 far = uvec2(0u);
    uint k = 0u;
    uvec2 stack_1[64] = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
    uint size_1 = 0u;
    BvhNode n_1 = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool inside = false;
    bool local_13 = false;
    uvec2 far_1 = uvec2(0u);
    bool local_14 = false;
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
    float _e37 = bvh_slab(_e32, _e34, origin_3, world_inv, _e36);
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
                float _e60 = bvh_slab(left_2.lo, left_2.hi, origin_3, world_inv, _e59);
                float _e64 = hit_1.t;
                float _e65 = bvh_slab(right_1.lo, right_1.hi, origin_3, world_inv, _e64);
                if ((_e60 >= 0.0)) {
                    local_12 = (_e65 >= 0.0);
                } else {
                    local_12 = false;
                }
                bool _e73 = local_12;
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
                        InstanceRay _e108 = bvh_instance_ray(instance_1, origin_3, direction_1);
                        vec3 o_2 = _e108.o;
                        vec3 d_3 = _e108.d;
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
                                        local_13 = (_e156 >= 0.0);
                                    } else {
                                        local_13 = false;
                                    }
                                    bool _e164 = local_13;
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
                                    Hit _e188 = bvh_leaf_triangles(_e186, o_2, d_3, sh_2, instance_index_1, _e187, any_hit_2);
                                    hit_1 = _e188;
                                    if (any_hit_2) {
                                        uint _e192 = hit_1.triangle;
                                        local_14 = (_e192 != BVH_NO_HIT);
                                    } else {
                                        local_14 = false;
                                    }
                                    bool _e196 = local_14;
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

Hit bvh_trace_leaves(vec3 origin_4, vec3 direction_2, float t_max_in_1, bool any_hit_3) {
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
    bool local_15 = false;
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
                    float _e51 = bvh_slab(node_1.lo, node_1.hi, origin_4, world_inv_1, _e50);
                    if ((_e51 < 0.0)) {
                        continue;
                    }
                    if ((node_1.count != 0u)) {
                        instances = node_1;
                        found_instances = true;
                        break;
                    }
                    float _e59 = hit_2.t;
                    bvh_push_children(node_1, origin_4, world_inv_1, _e59, top_stack_1, top_1);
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
                    InstanceRay _e75 = bvh_instance_ray(instance_2, origin_4, direction_2);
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
                                    BvhNode n_2 = _group_0_binding_8_cs[_e98];
                                    float _e106 = hit_2.t;
                                    float _e107 = bvh_slab(n_2.lo, n_2.hi, _e75.o, _e75.inv, _e106);
                                    if ((_e107 < 0.0)) {
                                        continue;
                                    }
                                    if ((n_2.count != 0u)) {
                                        leaf_1 = n_2;
                                        found_leaf = true;
                                        break;
                                    }
                                    float _e117 = hit_2.t;
                                    bvh_push_children(n_2, _e75.o, _e75.inv, _e117, stack_2, size_2);
                                }
                            }
                            bool _e118 = found_leaf;
                            if (_e118) {
                                BvhNode _e119 = leaf_1;
                                Hit _e123 = hit_2;
                                Hit _e124 = bvh_leaf_triangles(_e119, _e75.o, _e75.d, _e75.sh, instance_index_2, _e123, any_hit_3);
                                hit_2 = _e124;
                                if (any_hit_3) {
                                    uint _e128 = hit_2.triangle;
                                    local_15 = (_e128 != BVH_NO_HIT);
                                } else {
                                    local_15 = false;
                                }
                                bool _e132 = local_15;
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

Hit bvh_trace(vec3 origin_5, vec3 direction_3, float t_max_in_2, bool any_hit_4) {
    Hit hit_3 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uint top_stack_2[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint top_2 = 1u;
    uint k_2 = 0u;
    uint stack_3[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint size_3 = 0u;
    bool local_16 = false;
    if (false) {
        Hit _e8 = bvh_trace_entry(origin_5, direction_3, t_max_in_2, any_hit_4);
        return _e8;
    }
    if (true) {
        Hit _e13 = bvh_trace_leaves(origin_5, direction_3, t_max_in_2, any_hit_4);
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
            float _e54 = bvh_slab(node_2.lo, node_2.hi, origin_5, world_inv_2, _e53);
            if ((_e54 < 0.0)) {
                continue;
            }
            if ((node_2.count == 0u)) {
                float _e61 = hit_3.t;
                bvh_push_children(node_2, origin_5, world_inv_2, _e61, top_stack_2, top_2);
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
                    InstanceRay _e73 = bvh_instance_ray(instance_3, origin_5, direction_3);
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
                            BvhNode n_3 = _group_0_binding_8_cs[_e89];
                            float _e97 = hit_3.t;
                            float _e98 = bvh_slab(n_3.lo, n_3.hi, _e73.o, _e73.inv, _e97);
                            if ((_e98 < 0.0)) {
                                continue;
                            }
                            if ((n_3.count == 0u)) {
                                float _e107 = hit_3.t;
                                bvh_push_children(n_3, _e73.o, _e73.inv, _e107, stack_3, size_3);
                                continue;
                            }
                            Hit _e111 = hit_3;
                            Hit _e112 = bvh_leaf_triangles(n_3, _e73.o, _e73.d, _e73.sh, instance_index_3, _e111, any_hit_4);
                            hit_3 = _e112;
                            if (any_hit_4) {
                                uint _e116 = hit_3.triangle;
                                local_16 = (_e116 != BVH_NO_HIT);
                            } else {
                                local_16 = false;
                            }
                            bool _e120 = local_16;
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

void write_hit(uint i, Ray ray, bool any_hit_5) {
    Hit _e9 = bvh_trace(ray.origin.xyz, ray.direction.xyz, ray.origin.w, any_hit_5);
    _group_0_binding_1_cs[(2u * i)] = uvec4(floatBitsToUint(_e9.t), floatBitsToUint(_e9.u), floatBitsToUint(_e9.v), (_e9.front ? 1u : 0u));
    _group_0_binding_1_cs[((2u * i) + 1u)] = uvec4(_e9.triangle, _e9.instance, 0u, 0u);
    return;
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    bool local = false;
    if ((id.x < uint(_group_0_binding_0_cs.length()))) {
        local = (((2u * id.x) + 1u) < uint(_group_0_binding_1_cs.length()));
    } else {
        local = false;
    }
    bool _e16 = local;
    if (_e16) {
        Ray _e21 = _group_0_binding_0_cs[id.x];
        write_hit(id.x, _e21, true);
        return;
    } else {
        return;
    }
}

