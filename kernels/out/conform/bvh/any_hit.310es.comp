#version 310 es

precision highp float;
precision highp int;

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

layout(std430, binding = 0) readonly buffer type_14_block_4Compute { Ray _group_0_binding_0_cs[]; };

layout(std430, binding = 1) buffer type_16_block_5Compute { uvec4 _group_0_binding_1_cs[]; };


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

Hit bvh_trace_entry(vec3 origin_2, vec3 direction, float t_max_in, bool any_hit_2) {
    Hit hit_1 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uvec2 top_stack[64] = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
    uint top = 0u;
    BvhNode node = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool live = false;
    bool local_11 = false;
    uvec2 far = uvec2(0u);
    uint k = 0u;
    uvec2 stack[64] = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
    uint size = 0u;
    BvhNode n = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool inside = false;
    bool local_12 = false;
    uvec2 far_1 = uvec2(0u);
    bool local_13 = false;
    hit_1 = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    uint _e13 = _group_0_binding_7_cs.instance_count;
    if ((_e13 == 0u)) {
        Hit _e16 = hit_1;
        return _e16;
    }
    vec3 _e17 = bvh_safe_direction(direction);
    vec3 world_inv = (vec3(1.0) / _e17);
    uint _e27 = _group_0_binding_7_cs.tlas_root;
    BvhNode _e29 = _group_0_binding_8_cs[_e27];
    node = _e29;
    vec3 _e32 = node.lo;
    vec3 _e34 = node.hi;
    float _e36 = hit_1.t;
    float _e37 = bvh_slab(_e32, _e34, origin_2, world_inv, _e36);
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
                BvhNode left_1 = _group_0_binding_8_cs[first];
                BvhNode right = _group_0_binding_8_cs[(first + 1u)];
                float _e59 = hit_1.t;
                float _e60 = bvh_slab(left_1.lo, left_1.hi, origin_2, world_inv, _e59);
                float _e64 = hit_1.t;
                float _e65 = bvh_slab(right.lo, right.hi, origin_2, world_inv, _e64);
                if ((_e60 >= 0.0)) {
                    local_11 = (_e65 >= 0.0);
                } else {
                    local_11 = false;
                }
                bool _e73 = local_11;
                if (_e73) {
                    far = uvec2((first + 1u), floatBitsToUint(_e65));
                    node = left_1;
                    if ((_e60 > _e65)) {
                        far = uvec2(first, floatBitsToUint(_e60));
                        node = right;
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
                    node = left_1;
                    continue;
                }
                if ((_e65 >= 0.0)) {
                    node = right;
                    continue;
                }
            } else {
                k = 0u;
                bool loop_init_1 = true;
                while(true) {
                    if (!loop_init_1) {
                        uint _e228 = k;
                        k = (_e228 + 1u);
                    }
                    loop_init_1 = false;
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
                        BvhInstance instance = _group_0_binding_10_cs[instance_index_1];
                        vec3 _e110 = bvh_transform(instance.world_to_object, origin_2, 1.0);
                        vec3 _e113 = bvh_transform(instance.world_to_object, direction, 0.0);
                        vec3 _e114 = bvh_safe_direction(_e113);
                        vec3 inv = (vec3(1.0) / _e114);
                        vec3 _e118 = bvh_safe_direction(_e113);
                        Shear _e119 = bvh_shear(_e118);
                        stack = uvec2[64](uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u), uvec2(0u));
                        size = 0u;
                        BvhNode _e127 = _group_0_binding_8_cs[instance.blas_root];
                        n = _e127;
                        vec3 _e130 = n.lo;
                        vec3 _e132 = n.hi;
                        float _e134 = hit_1.t;
                        float _e135 = bvh_slab(_e130, _e132, _e110, inv, _e134);
                        inside = (_e135 >= 0.0);
                        while(true) {
                            bool _e139 = inside;
                            if (_e139) {
                            } else {
                                break;
                            }
                            {
                                uint _e141 = n.count;
                                if ((_e141 == 0u)) {
                                    uint first_1 = n.left_or_first;
                                    BvhNode left_2 = _group_0_binding_8_cs[first_1];
                                    BvhNode right_1 = _group_0_binding_8_cs[(first_1 + 1u)];
                                    float _e157 = hit_1.t;
                                    float _e158 = bvh_slab(left_2.lo, left_2.hi, _e110, inv, _e157);
                                    float _e162 = hit_1.t;
                                    float _e163 = bvh_slab(right_1.lo, right_1.hi, _e110, inv, _e162);
                                    if ((_e158 >= 0.0)) {
                                        local_12 = (_e163 >= 0.0);
                                    } else {
                                        local_12 = false;
                                    }
                                    bool _e171 = local_12;
                                    if (_e171) {
                                        far_1 = uvec2((first_1 + 1u), floatBitsToUint(_e163));
                                        n = left_2;
                                        if ((_e158 > _e163)) {
                                            far_1 = uvec2(first_1, floatBitsToUint(_e158));
                                            n = right_1;
                                        }
                                        uint _e180 = size;
                                        if ((_e180 < BVH_STACK)) {
                                            uint _e183 = size;
                                            uvec2 _e185 = far_1;
                                            stack[_e183] = _e185;
                                            uint _e186 = size;
                                            size = (_e186 + 1u);
                                        }
                                        continue;
                                    }
                                    if ((_e158 >= 0.0)) {
                                        n = left_2;
                                        continue;
                                    }
                                    if ((_e163 >= 0.0)) {
                                        n = right_1;
                                        continue;
                                    }
                                } else {
                                    BvhNode _e193 = n;
                                    Hit _e194 = hit_1;
                                    Hit _e195 = bvh_leaf_triangles(_e193, _e110, _e113, _e119, instance_index_1, _e194, any_hit_2);
                                    hit_1 = _e195;
                                    if (any_hit_2) {
                                        uint _e199 = hit_1.triangle;
                                        local_13 = (_e199 != BVH_NO_HIT);
                                    } else {
                                        local_13 = false;
                                    }
                                    bool _e203 = local_13;
                                    if (_e203) {
                                        Hit _e204 = hit_1;
                                        return _e204;
                                    }
                                }
                                inside = false;
                                while(true) {
                                    uint _e206 = size;
                                    if ((_e206 > 0u)) {
                                    } else {
                                        break;
                                    }
                                    {
                                        uint _e209 = size;
                                        size = (_e209 - 1u);
                                        uint _e212 = size;
                                        uint _e215 = stack[_e212].y;
                                        float _e218 = hit_1.t;
                                        if ((uintBitsToFloat(_e215) <= _e218)) {
                                            uint _e221 = size;
                                            uint _e224 = stack[_e221].x;
                                            BvhNode _e226 = _group_0_binding_8_cs[_e224];
                                            n = _e226;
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
                uint _e232 = top;
                if ((_e232 > 0u)) {
                } else {
                    break;
                }
                {
                    uint _e235 = top;
                    top = (_e235 - 1u);
                    uint _e238 = top;
                    uint _e241 = top_stack[_e238].y;
                    float _e244 = hit_1.t;
                    if ((uintBitsToFloat(_e241) <= _e244)) {
                        uint _e247 = top;
                        uint _e250 = top_stack[_e247].x;
                        BvhNode _e252 = _group_0_binding_8_cs[_e250];
                        node = _e252;
                        live = true;
                        break;
                    }
                }
            }
        }
    }
    Hit _e254 = hit_1;
    return _e254;
}

Hit bvh_trace_leaves(vec3 origin_3, vec3 direction_1, float t_max_in_1, bool any_hit_3) {
    Hit hit_2 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uint top_stack_1[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint top_1 = 0u;
    BvhNode instances = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool found_instances = false;
    uint s = 0u;
    bool local_14 = false;
    uint k_1 = 0u;
    uint stack_1[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint size_1 = 0u;
    BvhNode leaf_1 = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
    bool found_leaf = false;
    uint s_1 = 0u;
    bool local_15 = false;
    bool local_16 = false;
    hit_2 = Hit(t_max_in_1, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    uint _e13 = _group_0_binding_7_cs.instance_count;
    if ((_e13 == 0u)) {
        Hit _e16 = hit_2;
        return _e16;
    }
    vec3 _e17 = bvh_safe_direction(direction_1);
    vec3 world_inv_1 = (vec3(1.0) / _e17);
    uint _e27 = _group_0_binding_7_cs.tlas_root;
    top_stack_1[0] = _e27;
    top_1 = 1u;
    while(true) {
        uint _e29 = top_1;
        if ((_e29 > 0u)) {
        } else {
            break;
        }
        {
            instances = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
            found_instances = false;
            while(true) {
                uint _e36 = top_1;
                if ((_e36 > 0u)) {
                } else {
                    break;
                }
                {
                    uint _e39 = top_1;
                    top_1 = (_e39 - 1u);
                    uint _e43 = top_1;
                    uint _e45 = top_stack_1[_e43];
                    BvhNode node_1 = _group_0_binding_8_cs[_e45];
                    float _e51 = hit_2.t;
                    float _e52 = bvh_slab(node_1.lo, node_1.hi, origin_3, world_inv_1, _e51);
                    if ((_e52 < 0.0)) {
                        continue;
                    }
                    if ((node_1.count != 0u)) {
                        instances = node_1;
                        found_instances = true;
                        break;
                    }
                    BvhNode left_3 = _group_0_binding_8_cs[node_1.left_or_first];
                    BvhNode right_2 = _group_0_binding_8_cs[(node_1.left_or_first + 1u)];
                    float _e72 = hit_2.t;
                    float _e73 = bvh_slab(left_3.lo, left_3.hi, origin_3, world_inv_1, _e72);
                    float _e77 = hit_2.t;
                    float _e78 = bvh_slab(right_2.lo, right_2.hi, origin_3, world_inv_1, _e77);
                    uvec3 _e80 = bvh_push_order(node_1.left_or_first, _e73, _e78);
                    s = 0u;
                    bool loop_init_2 = true;
                    while(true) {
                        if (!loop_init_2) {
                            uint _e100 = s;
                            s = (_e100 + 1u);
                        }
                        loop_init_2 = false;
                        uint _e83 = s;
                        if ((_e83 < _e80.z)) {
                            uint _e88 = top_1;
                            local_14 = (_e88 < BVH_STACK);
                        } else {
                            local_14 = false;
                        }
                        bool _e92 = local_14;
                        if (_e92) {
                        } else {
                            break;
                        }
                        {
                            uint _e93 = top_1;
                            uint _e95 = s;
                            top_stack_1[_e93] = _e80[_e95];
                            uint _e97 = top_1;
                            top_1 = (_e97 + 1u);
                        }
                    }
                }
            }
            bool _e103 = found_instances;
            if (!(_e103)) {
                continue;
            }
            k_1 = 0u;
            bool loop_init_3 = true;
            while(true) {
                if (!loop_init_3) {
                    uint _e223 = k_1;
                    k_1 = (_e223 + 1u);
                }
                loop_init_3 = false;
                uint _e107 = k_1;
                uint _e109 = instances.count;
                if ((_e107 < _e109)) {
                } else {
                    break;
                }
                {
                    uint _e112 = instances.left_or_first;
                    uint _e113 = k_1;
                    uint instance_index_2 = (_e112 + _e113);
                    BvhInstance instance_1 = _group_0_binding_10_cs[instance_index_2];
                    vec3 _e120 = bvh_transform(instance_1.world_to_object, origin_3, 1.0);
                    vec3 _e123 = bvh_transform(instance_1.world_to_object, direction_1, 0.0);
                    vec3 _e124 = bvh_safe_direction(_e123);
                    vec3 inv_1 = (vec3(1.0) / _e124);
                    vec3 _e128 = bvh_safe_direction(_e123);
                    Shear _e129 = bvh_shear(_e128);
                    stack_1 = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
                    size_1 = 1u;
                    stack_1[0] = instance_1.blas_root;
                    while(true) {
                        uint _e136 = size_1;
                        if ((_e136 > 0u)) {
                        } else {
                            break;
                        }
                        {
                            leaf_1 = BvhNode(vec3(0.0), 0u, vec3(0.0), 0u);
                            found_leaf = false;
                            while(true) {
                                uint _e143 = size_1;
                                if ((_e143 > 0u)) {
                                } else {
                                    break;
                                }
                                {
                                    uint _e146 = size_1;
                                    size_1 = (_e146 - 1u);
                                    uint _e150 = size_1;
                                    uint _e152 = stack_1[_e150];
                                    BvhNode n_1 = _group_0_binding_8_cs[_e152];
                                    float _e158 = hit_2.t;
                                    float _e159 = bvh_slab(n_1.lo, n_1.hi, _e120, inv_1, _e158);
                                    if ((_e159 < 0.0)) {
                                        continue;
                                    }
                                    if ((n_1.count != 0u)) {
                                        leaf_1 = n_1;
                                        found_leaf = true;
                                        break;
                                    }
                                    BvhNode left_4 = _group_0_binding_8_cs[n_1.left_or_first];
                                    BvhNode right_3 = _group_0_binding_8_cs[(n_1.left_or_first + 1u)];
                                    float _e179 = hit_2.t;
                                    float _e180 = bvh_slab(left_4.lo, left_4.hi, _e120, inv_1, _e179);
                                    float _e184 = hit_2.t;
                                    float _e185 = bvh_slab(right_3.lo, right_3.hi, _e120, inv_1, _e184);
                                    uvec3 _e187 = bvh_push_order(n_1.left_or_first, _e180, _e185);
                                    s_1 = 0u;
                                    bool loop_init_4 = true;
                                    while(true) {
                                        if (!loop_init_4) {
                                            uint _e207 = s_1;
                                            s_1 = (_e207 + 1u);
                                        }
                                        loop_init_4 = false;
                                        uint _e190 = s_1;
                                        if ((_e190 < _e187.z)) {
                                            uint _e195 = size_1;
                                            local_15 = (_e195 < BVH_STACK);
                                        } else {
                                            local_15 = false;
                                        }
                                        bool _e199 = local_15;
                                        if (_e199) {
                                        } else {
                                            break;
                                        }
                                        {
                                            uint _e200 = size_1;
                                            uint _e202 = s_1;
                                            stack_1[_e200] = _e187[_e202];
                                            uint _e204 = size_1;
                                            size_1 = (_e204 + 1u);
                                        }
                                    }
                                }
                            }
                            bool _e210 = found_leaf;
                            if (_e210) {
                                BvhNode _e211 = leaf_1;
                                Hit _e212 = hit_2;
                                Hit _e213 = bvh_leaf_triangles(_e211, _e120, _e123, _e129, instance_index_2, _e212, any_hit_3);
                                hit_2 = _e213;
                                if (any_hit_3) {
                                    uint _e217 = hit_2.triangle;
                                    local_16 = (_e217 != BVH_NO_HIT);
                                } else {
                                    local_16 = false;
                                }
                                bool _e221 = local_16;
                                if (_e221) {
                                    Hit _e222 = hit_2;
                                    return _e222;
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    Hit _e226 = hit_2;
    return _e226;
}

Hit bvh_trace(vec3 origin_4, vec3 direction_2, float t_max_in_2, bool any_hit_4) {
    Hit hit_3 = Hit(0.0, 0u, 0.0, 0.0, false, 0u);
    uint top_stack_2[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint top_2 = 0u;
    uint s_2 = 0u;
    bool local_17 = false;
    uint k_2 = 0u;
    uint stack_2[64] = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    uint size_2 = 0u;
    uint s_3 = 0u;
    bool local_18 = false;
    bool local_19 = false;
    if (false) {
        Hit _e8 = bvh_trace_entry(origin_4, direction_2, t_max_in_2, any_hit_4);
        return _e8;
    }
    if (true) {
        Hit _e13 = bvh_trace_leaves(origin_4, direction_2, t_max_in_2, any_hit_4);
        return _e13;
    }
    hit_3 = Hit(t_max_in_2, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    uint _e23 = _group_0_binding_7_cs.instance_count;
    if ((_e23 == 0u)) {
        Hit _e26 = hit_3;
        return _e26;
    }
    vec3 _e27 = bvh_safe_direction(direction_2);
    vec3 world_inv_2 = (vec3(1.0) / _e27);
    uint _e37 = _group_0_binding_7_cs.tlas_root;
    top_stack_2[0] = _e37;
    top_2 = 1u;
    while(true) {
        uint _e39 = top_2;
        if ((_e39 > 0u)) {
        } else {
            break;
        }
        {
            uint _e42 = top_2;
            top_2 = (_e42 - 1u);
            uint _e46 = top_2;
            uint _e48 = top_stack_2[_e46];
            BvhNode node_2 = _group_0_binding_8_cs[_e48];
            float _e54 = hit_3.t;
            float _e55 = bvh_slab(node_2.lo, node_2.hi, origin_4, world_inv_2, _e54);
            if ((_e55 < 0.0)) {
                continue;
            }
            if ((node_2.count == 0u)) {
                BvhNode left_5 = _group_0_binding_8_cs[node_2.left_or_first];
                BvhNode right_4 = _group_0_binding_8_cs[(node_2.left_or_first + 1u)];
                float _e74 = hit_3.t;
                float _e75 = bvh_slab(left_5.lo, left_5.hi, origin_4, world_inv_2, _e74);
                float _e79 = hit_3.t;
                float _e80 = bvh_slab(right_4.lo, right_4.hi, origin_4, world_inv_2, _e79);
                uvec3 _e82 = bvh_push_order(node_2.left_or_first, _e75, _e80);
                s_2 = 0u;
                bool loop_init_5 = true;
                while(true) {
                    if (!loop_init_5) {
                        uint _e102 = s_2;
                        s_2 = (_e102 + 1u);
                    }
                    loop_init_5 = false;
                    uint _e85 = s_2;
                    if ((_e85 < _e82.z)) {
                        uint _e90 = top_2;
                        local_17 = (_e90 < BVH_STACK);
                    } else {
                        local_17 = false;
                    }
                    bool _e94 = local_17;
                    if (_e94) {
                    } else {
                        break;
                    }
                    {
                        uint _e95 = top_2;
                        uint _e97 = s_2;
                        top_stack_2[_e95] = _e82[_e97];
                        uint _e99 = top_2;
                        top_2 = (_e99 + 1u);
                    }
                }
                continue;
            }
            k_2 = 0u;
            bool loop_init_6 = true;
            while(true) {
                if (!loop_init_6) {
                    uint _e211 = k_2;
                    k_2 = (_e211 + 1u);
                }
                loop_init_6 = false;
                uint _e107 = k_2;
                if ((_e107 < node_2.count)) {
                } else {
                    break;
                }
                {
                    uint _e111 = k_2;
                    uint instance_index_3 = (node_2.left_or_first + _e111);
                    BvhInstance instance_2 = _group_0_binding_10_cs[instance_index_3];
                    vec3 _e118 = bvh_transform(instance_2.world_to_object, origin_4, 1.0);
                    vec3 _e121 = bvh_transform(instance_2.world_to_object, direction_2, 0.0);
                    vec3 _e122 = bvh_safe_direction(_e121);
                    vec3 inv_2 = (vec3(1.0) / _e122);
                    vec3 _e126 = bvh_safe_direction(_e121);
                    Shear _e127 = bvh_shear(_e126);
                    stack_2 = uint[64](0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
                    size_2 = 1u;
                    stack_2[0] = instance_2.blas_root;
                    while(true) {
                        uint _e134 = size_2;
                        if ((_e134 > 0u)) {
                        } else {
                            break;
                        }
                        {
                            uint _e137 = size_2;
                            size_2 = (_e137 - 1u);
                            uint _e141 = size_2;
                            uint _e143 = stack_2[_e141];
                            BvhNode n_2 = _group_0_binding_8_cs[_e143];
                            float _e149 = hit_3.t;
                            float _e150 = bvh_slab(n_2.lo, n_2.hi, _e118, inv_2, _e149);
                            if ((_e150 < 0.0)) {
                                continue;
                            }
                            if ((n_2.count == 0u)) {
                                BvhNode left_6 = _group_0_binding_8_cs[n_2.left_or_first];
                                BvhNode right_5 = _group_0_binding_8_cs[(n_2.left_or_first + 1u)];
                                float _e169 = hit_3.t;
                                float _e170 = bvh_slab(left_6.lo, left_6.hi, _e118, inv_2, _e169);
                                float _e174 = hit_3.t;
                                float _e175 = bvh_slab(right_5.lo, right_5.hi, _e118, inv_2, _e174);
                                uvec3 _e177 = bvh_push_order(n_2.left_or_first, _e170, _e175);
                                s_3 = 0u;
                                bool loop_init_7 = true;
                                while(true) {
                                    if (!loop_init_7) {
                                        uint _e197 = s_3;
                                        s_3 = (_e197 + 1u);
                                    }
                                    loop_init_7 = false;
                                    uint _e180 = s_3;
                                    if ((_e180 < _e177.z)) {
                                        uint _e185 = size_2;
                                        local_18 = (_e185 < BVH_STACK);
                                    } else {
                                        local_18 = false;
                                    }
                                    bool _e189 = local_18;
                                    if (_e189) {
                                    } else {
                                        break;
                                    }
                                    {
                                        uint _e190 = size_2;
                                        uint _e192 = s_3;
                                        stack_2[_e190] = _e177[_e192];
                                        uint _e194 = size_2;
                                        size_2 = (_e194 + 1u);
                                    }
                                }
                                continue;
                            }
                            Hit _e200 = hit_3;
                            Hit _e201 = bvh_leaf_triangles(n_2, _e118, _e121, _e127, instance_index_3, _e200, any_hit_4);
                            hit_3 = _e201;
                            if (any_hit_4) {
                                uint _e205 = hit_3.triangle;
                                local_19 = (_e205 != BVH_NO_HIT);
                            } else {
                                local_19 = false;
                            }
                            bool _e209 = local_19;
                            if (_e209) {
                                Hit _e210 = hit_3;
                                return _e210;
                            }
                        }
                    }
                }
            }
        }
    }
    Hit _e214 = hit_3;
    return _e214;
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

