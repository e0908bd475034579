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
struct type_12 {
    metal::uint2 inner[64];
};
struct type_13 {
    uint inner[64];
};
struct Ray {
    metal::float4 origin;
    metal::float4 direction;
};
typedef Ray type_14[1];
typedef metal::uint4 type_16[1];
constant uint BVH_NO_HIT = 4294967295u;
constant uint BVH_STACK = 64u;
constant uint BVH_TRAVERSAL = 2u;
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
    metal::float3 origin,
    metal::float3 inv_dir,
    float t_max
) {
    metal::float3 t0_ = (lo - origin) * inv_dir;
    metal::float3 t1_ = (hi - origin) * inv_dir;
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
    bool local_1 = {};
    uint kx = {};
    uint ky = {};
    metal::float3 a = metal::abs(d_1);
    if (a.x > a.y) {
        local_1 = a.x > a.z;
    } else {
        local_1 = false;
    }
    bool _e13 = local_1;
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
    bool local_2 = {};
    bool local_3 = {};
    if (!((p.x < q.x))) {
        if (p.x == q.x) {
            local_3 = p.y < q.y;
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
    bool local_4 = {};
    bool local_5 = {};
    bool local_6 = {};
    bool local_7 = {};
    bool local_8 = {};
    bool local_9 = {};
    metal::float3 a_1 = v0_ - origin_1;
    metal::float3 b = v1_ - origin_1;
    metal::float3 c = v2_ - origin_1;
    metal::float2 a2_ = metal::float2(a_1[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * a_1[metal::min(unsigned(sh.kz), 2u)]), a_1[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * a_1[metal::min(unsigned(sh.kz), 2u)]));
    metal::float2 b2_ = metal::float2(b[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * b[metal::min(unsigned(sh.kz), 2u)]), b[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * b[metal::min(unsigned(sh.kz), 2u)]));
    metal::float2 c2_ = metal::float2(c[metal::min(unsigned(sh.kx), 2u)] - (sh.s.x * c[metal::min(unsigned(sh.kz), 2u)]), c[metal::min(unsigned(sh.ky), 2u)] - (sh.s.y * c[metal::min(unsigned(sh.kz), 2u)]));
    float _e60 = bvh_edge(c2_, b2_);
    float _e61 = bvh_edge(a2_, c2_);
    float _e62 = bvh_edge(b2_, a2_);
    metal::float4 miss = metal::float4(-1.0, 0.0, 0.0, 0.0);
    if (!((_e60 < 0.0))) {
        local_4 = _e61 < 0.0;
    } else {
        local_4 = true;
    }
    bool _e76 = local_4;
    if (!(_e76)) {
        local_5 = _e62 < 0.0;
    } else {
        local_5 = true;
    }
    bool _e83 = local_5;
    if (_e83) {
        if (!((_e60 > 0.0))) {
            local_7 = _e61 > 0.0;
        } else {
            local_7 = true;
        }
        bool _e94 = local_7;
        if (!(_e94)) {
            local_8 = _e62 > 0.0;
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
    float det = (_e60 + _e61) + _e62;
    if (det == 0.0) {
        return miss;
    }
    float t_scaled = ((_e60 * (sh.s.z * a_1[metal::min(unsigned(sh.kz), 2u)])) + (_e61 * (sh.s.z * b[metal::min(unsigned(sh.kz), 2u)]))) + (_e62 * (sh.s.z * c[metal::min(unsigned(sh.kz), 2u)]));
    float t = t_scaled / det;
    if (t > 0.0) {
        local_9 = t < t_max_1;
    } else {
        local_9 = false;
    }
    bool _e135 = local_9;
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
    bool local_10 = {};
    bool hit_left = t_left >= 0.0;
    bool hit_right = t_right >= 0.0;
    if (hit_left) {
        local_10 = hit_right;
    } else {
        local_10 = false;
    }
    bool _e10 = local_10;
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
    bool any_hit_1,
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
            uint index = leaf.left_or_first + _e14;
            BvhTriangle tri = bvh_triangles[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 48) / 48)];
            float _e23 = hit.t;
            metal::float4 _e24 = bvh_triangle(tri.v0_, tri.v1_, tri.v2_, o, sh_1, _e23);
            if (_e24.x > 0.0) {
                metal::float3 normal = metal::cross(tri.v1_ - tri.v0_, tri.v2_ - tri.v0_);
                hit = Hit {_e24.x, index, _e24.y, _e24.z, metal::dot(normal, d_2) < 0.0, {}, instance_index};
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

Hit bvh_trace_entry(
    metal::float3 origin_2,
    metal::float3 direction,
    float t_max_in,
    bool any_hit_2,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit_1 = {};
    type_12 top_stack = {};
    uint top = 0u;
    BvhNode node = {};
    bool live = {};
    bool local_11 = {};
    metal::uint2 far = {};
    uint k = {};
    type_12 stack = {};
    uint size = {};
    BvhNode n = {};
    bool inside = {};
    bool local_12 = {};
    metal::uint2 far_1 = {};
    bool local_13 = {};
    hit_1 = Hit {t_max_in, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e13 = bvh_params.instance_count;
    if (_e13 == 0u) {
        Hit _e16 = hit_1;
        return _e16;
    }
    metal::float3 _e17 = bvh_safe_direction(direction);
    metal::float3 world_inv = metal::float3(1.0) / _e17;
    uint _e27 = bvh_params.tlas_root;
    BvhNode _e29 = bvh_nodes[metal::min(unsigned(_e27), (_buffer_sizes.size1 - 0 - 32) / 32)];
    node = _e29;
    metal::float3 _e32 = node.lo;
    metal::float3 _e34 = node.hi;
    float _e36 = hit_1.t;
    float _e37 = bvh_slab(_e32, _e34, origin_2, world_inv, _e36);
    live = _e37 >= 0.0;
    uint2 loop_bound_1 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_1 == uint2(0u))) { break; }
        loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
        bool _e41 = live;
        if (_e41) {
        } else {
            break;
        }
        {
            uint _e43 = node.count;
            if (_e43 == 0u) {
                uint first = node.left_or_first;
                BvhNode left_1 = bvh_nodes[metal::min(unsigned(first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                BvhNode right = bvh_nodes[metal::min(unsigned(first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                float _e59 = hit_1.t;
                float _e60 = bvh_slab(left_1.lo, left_1.hi, origin_2, world_inv, _e59);
                float _e64 = hit_1.t;
                float _e65 = bvh_slab(right.lo, right.hi, origin_2, world_inv, _e64);
                if (_e60 >= 0.0) {
                    local_11 = _e65 >= 0.0;
                } else {
                    local_11 = false;
                }
                bool _e73 = local_11;
                if (_e73) {
                    far = metal::uint2(first + 1u, as_type<uint>(_e65));
                    node = left_1;
                    if (_e60 > _e65) {
                        far = metal::uint2(first, as_type<uint>(_e60));
                        node = right;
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
                    node = left_1;
                    continue;
                }
                if (_e65 >= 0.0) {
                    node = right;
                    continue;
                }
            } else {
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
                    uint _e99 = node.count;
                    if (_e97 < _e99) {
                    } else {
                        break;
                    }
                    {
                        uint _e102 = node.left_or_first;
                        uint _e103 = k;
                        uint instance_index_1 = _e102 + _e103;
                        BvhInstance instance = bvh_instances[metal::min(unsigned(instance_index_1), (_buffer_sizes.size3 - 0 - 64) / 64)];
                        metal::float3 _e110 = bvh_transform(instance.world_to_object, origin_2, 1.0);
                        metal::float3 _e113 = bvh_transform(instance.world_to_object, direction, 0.0);
                        metal::float3 _e114 = bvh_safe_direction(_e113);
                        metal::float3 inv = metal::float3(1.0) / _e114;
                        metal::float3 _e118 = bvh_safe_direction(_e113);
                        Shear _e119 = bvh_shear(_e118);
                        stack = type_12 {};
                        size = 0u;
                        BvhNode _e127 = bvh_nodes[metal::min(unsigned(instance.blas_root), (_buffer_sizes.size1 - 0 - 32) / 32)];
                        n = _e127;
                        metal::float3 _e130 = n.lo;
                        metal::float3 _e132 = n.hi;
                        float _e134 = hit_1.t;
                        float _e135 = bvh_slab(_e130, _e132, _e110, inv, _e134);
                        inside = _e135 >= 0.0;
                        uint2 loop_bound_3 = uint2(4294967295u);
                        while(true) {
                            if (metal::all(loop_bound_3 == uint2(0u))) { break; }
                            loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
                            bool _e139 = inside;
                            if (_e139) {
                            } else {
                                break;
                            }
                            {
                                uint _e141 = n.count;
                                if (_e141 == 0u) {
                                    uint first_1 = n.left_or_first;
                                    BvhNode left_2 = bvh_nodes[metal::min(unsigned(first_1), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    BvhNode right_1 = bvh_nodes[metal::min(unsigned(first_1 + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    float _e157 = hit_1.t;
                                    float _e158 = bvh_slab(left_2.lo, left_2.hi, _e110, inv, _e157);
                                    float _e162 = hit_1.t;
                                    float _e163 = bvh_slab(right_1.lo, right_1.hi, _e110, inv, _e162);
                                    if (_e158 >= 0.0) {
                                        local_12 = _e163 >= 0.0;
                                    } else {
                                        local_12 = false;
                                    }
                                    bool _e171 = local_12;
                                    if (_e171) {
                                        far_1 = metal::uint2(first_1 + 1u, as_type<uint>(_e163));
                                        n = left_2;
                                        if (_e158 > _e163) {
                                            far_1 = metal::uint2(first_1, as_type<uint>(_e158));
                                            n = right_1;
                                        }
                                        uint _e180 = size;
                                        if (_e180 < BVH_STACK) {
                                            uint _e183 = size;
                                            metal::uint2 _e185 = far_1;
                                            stack.inner[metal::min(unsigned(_e183), 63u)] = _e185;
                                            uint _e186 = size;
                                            size = _e186 + 1u;
                                        }
                                        continue;
                                    }
                                    if (_e158 >= 0.0) {
                                        n = left_2;
                                        continue;
                                    }
                                    if (_e163 >= 0.0) {
                                        n = right_1;
                                        continue;
                                    }
                                } else {
                                    BvhNode _e193 = n;
                                    Hit _e194 = hit_1;
                                    Hit _e195 = bvh_leaf_triangles(_e193, _e110, _e113, _e119, instance_index_1, _e194, any_hit_2, bvh_triangles, _buffer_sizes);
                                    hit_1 = _e195;
                                    if (any_hit_2) {
                                        uint _e199 = hit_1.triangle;
                                        local_13 = _e199 != BVH_NO_HIT;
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
                                uint2 loop_bound_4 = uint2(4294967295u);
                                while(true) {
                                    if (metal::all(loop_bound_4 == uint2(0u))) { break; }
                                    loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
                                    uint _e206 = size;
                                    if (_e206 > 0u) {
                                    } else {
                                        break;
                                    }
                                    {
                                        uint _e209 = size;
                                        size = _e209 - 1u;
                                        uint _e212 = size;
                                        uint _e215 = stack.inner[metal::min(unsigned(_e212), 63u)].y;
                                        float _e218 = hit_1.t;
                                        if (as_type<float>(_e215) <= _e218) {
                                            uint _e221 = size;
                                            uint _e224 = stack.inner[metal::min(unsigned(_e221), 63u)].x;
                                            BvhNode _e226 = bvh_nodes[metal::min(unsigned(_e224), (_buffer_sizes.size1 - 0 - 32) / 32)];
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
            uint2 loop_bound_5 = uint2(4294967295u);
            while(true) {
                if (metal::all(loop_bound_5 == uint2(0u))) { break; }
                loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
                uint _e232 = top;
                if (_e232 > 0u) {
                } else {
                    break;
                }
                {
                    uint _e235 = top;
                    top = _e235 - 1u;
                    uint _e238 = top;
                    uint _e241 = top_stack.inner[metal::min(unsigned(_e238), 63u)].y;
                    float _e244 = hit_1.t;
                    if (as_type<float>(_e241) <= _e244) {
                        uint _e247 = top;
                        uint _e250 = top_stack.inner[metal::min(unsigned(_e247), 63u)].x;
                        BvhNode _e252 = bvh_nodes[metal::min(unsigned(_e250), (_buffer_sizes.size1 - 0 - 32) / 32)];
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

Hit bvh_trace_leaves(
    metal::float3 origin_3,
    metal::float3 direction_1,
    float t_max_in_1,
    bool any_hit_3,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit_2 = {};
    type_13 top_stack_1 = {};
    uint top_1 = 0u;
    BvhNode instances = {};
    bool found_instances = {};
    uint s = {};
    bool local_14 = {};
    uint k_1 = {};
    type_13 stack_1 = {};
    uint size_1 = {};
    BvhNode leaf_1 = {};
    bool found_leaf = {};
    uint s_1 = {};
    bool local_15 = {};
    bool local_16 = {};
    hit_2 = Hit {t_max_in_1, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e13 = bvh_params.instance_count;
    if (_e13 == 0u) {
        Hit _e16 = hit_2;
        return _e16;
    }
    metal::float3 _e17 = bvh_safe_direction(direction_1);
    metal::float3 world_inv_1 = metal::float3(1.0) / _e17;
    uint _e27 = bvh_params.tlas_root;
    top_stack_1.inner[0] = _e27;
    top_1 = 1u;
    uint2 loop_bound_6 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_6 == uint2(0u))) { break; }
        loop_bound_6 -= uint2(loop_bound_6.y == 0u, 1u);
        uint _e29 = top_1;
        if (_e29 > 0u) {
        } else {
            break;
        }
        {
            instances = BvhNode {};
            found_instances = false;
            uint2 loop_bound_7 = uint2(4294967295u);
            while(true) {
                if (metal::all(loop_bound_7 == uint2(0u))) { break; }
                loop_bound_7 -= uint2(loop_bound_7.y == 0u, 1u);
                uint _e36 = top_1;
                if (_e36 > 0u) {
                } else {
                    break;
                }
                {
                    uint _e39 = top_1;
                    top_1 = _e39 - 1u;
                    uint _e43 = top_1;
                    uint _e45 = top_stack_1.inner[metal::min(unsigned(_e43), 63u)];
                    BvhNode node_1 = bvh_nodes[metal::min(unsigned(_e45), (_buffer_sizes.size1 - 0 - 32) / 32)];
                    float _e51 = hit_2.t;
                    float _e52 = bvh_slab(node_1.lo, node_1.hi, origin_3, world_inv_1, _e51);
                    if (_e52 < 0.0) {
                        continue;
                    }
                    if (node_1.count != 0u) {
                        instances = node_1;
                        found_instances = true;
                        break;
                    }
                    BvhNode left_3 = bvh_nodes[metal::min(unsigned(node_1.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                    BvhNode right_2 = bvh_nodes[metal::min(unsigned(node_1.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                    float _e72 = hit_2.t;
                    float _e73 = bvh_slab(left_3.lo, left_3.hi, origin_3, world_inv_1, _e72);
                    float _e77 = hit_2.t;
                    float _e78 = bvh_slab(right_2.lo, right_2.hi, origin_3, world_inv_1, _e77);
                    metal::uint3 _e80 = bvh_push_order(node_1.left_or_first, _e73, _e78);
                    s = 0u;
                    uint2 loop_bound_8 = uint2(4294967295u);
                    bool loop_init_2 = true;
                    while(true) {
                        if (metal::all(loop_bound_8 == uint2(0u))) { break; }
                        loop_bound_8 -= uint2(loop_bound_8.y == 0u, 1u);
                        if (!loop_init_2) {
                            uint _e100 = s;
                            s = _e100 + 1u;
                        }
                        loop_init_2 = false;
                        uint _e83 = s;
                        if (_e83 < _e80.z) {
                            uint _e88 = top_1;
                            local_14 = _e88 < BVH_STACK;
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
                            top_stack_1.inner[metal::min(unsigned(_e93), 63u)] = _e80[metal::min(unsigned(_e95), 2u)];
                            uint _e97 = top_1;
                            top_1 = _e97 + 1u;
                        }
                    }
                }
            }
            bool _e103 = found_instances;
            if (!(_e103)) {
                continue;
            }
            k_1 = 0u;
            uint2 loop_bound_9 = uint2(4294967295u);
            bool loop_init_3 = true;
            while(true) {
                if (metal::all(loop_bound_9 == uint2(0u))) { break; }
                loop_bound_9 -= uint2(loop_bound_9.y == 0u, 1u);
                if (!loop_init_3) {
                    uint _e223 = k_1;
                    k_1 = _e223 + 1u;
                }
                loop_init_3 = false;
                uint _e107 = k_1;
                uint _e109 = instances.count;
                if (_e107 < _e109) {
                } else {
                    break;
                }
                {
                    uint _e112 = instances.left_or_first;
                    uint _e113 = k_1;
                    uint instance_index_2 = _e112 + _e113;
                    BvhInstance instance_1 = bvh_instances[metal::min(unsigned(instance_index_2), (_buffer_sizes.size3 - 0 - 64) / 64)];
                    metal::float3 _e120 = bvh_transform(instance_1.world_to_object, origin_3, 1.0);
                    metal::float3 _e123 = bvh_transform(instance_1.world_to_object, direction_1, 0.0);
                    metal::float3 _e124 = bvh_safe_direction(_e123);
                    metal::float3 inv_1 = metal::float3(1.0) / _e124;
                    metal::float3 _e128 = bvh_safe_direction(_e123);
                    Shear _e129 = bvh_shear(_e128);
                    stack_1 = type_13 {};
                    size_1 = 1u;
                    stack_1.inner[0] = instance_1.blas_root;
                    uint2 loop_bound_10 = uint2(4294967295u);
                    while(true) {
                        if (metal::all(loop_bound_10 == uint2(0u))) { break; }
                        loop_bound_10 -= uint2(loop_bound_10.y == 0u, 1u);
                        uint _e136 = size_1;
                        if (_e136 > 0u) {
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
                                uint _e143 = size_1;
                                if (_e143 > 0u) {
                                } else {
                                    break;
                                }
                                {
                                    uint _e146 = size_1;
                                    size_1 = _e146 - 1u;
                                    uint _e150 = size_1;
                                    uint _e152 = stack_1.inner[metal::min(unsigned(_e150), 63u)];
                                    BvhNode n_1 = bvh_nodes[metal::min(unsigned(_e152), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    float _e158 = hit_2.t;
                                    float _e159 = bvh_slab(n_1.lo, n_1.hi, _e120, inv_1, _e158);
                                    if (_e159 < 0.0) {
                                        continue;
                                    }
                                    if (n_1.count != 0u) {
                                        leaf_1 = n_1;
                                        found_leaf = true;
                                        break;
                                    }
                                    BvhNode left_4 = bvh_nodes[metal::min(unsigned(n_1.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    BvhNode right_3 = bvh_nodes[metal::min(unsigned(n_1.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    float _e179 = hit_2.t;
                                    float _e180 = bvh_slab(left_4.lo, left_4.hi, _e120, inv_1, _e179);
                                    float _e184 = hit_2.t;
                                    float _e185 = bvh_slab(right_3.lo, right_3.hi, _e120, inv_1, _e184);
                                    metal::uint3 _e187 = bvh_push_order(n_1.left_or_first, _e180, _e185);
                                    s_1 = 0u;
                                    uint2 loop_bound_12 = uint2(4294967295u);
                                    bool loop_init_4 = true;
                                    while(true) {
                                        if (metal::all(loop_bound_12 == uint2(0u))) { break; }
                                        loop_bound_12 -= uint2(loop_bound_12.y == 0u, 1u);
                                        if (!loop_init_4) {
                                            uint _e207 = s_1;
                                            s_1 = _e207 + 1u;
                                        }
                                        loop_init_4 = false;
                                        uint _e190 = s_1;
                                        if (_e190 < _e187.z) {
                                            uint _e195 = size_1;
                                            local_15 = _e195 < BVH_STACK;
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
                                            stack_1.inner[metal::min(unsigned(_e200), 63u)] = _e187[metal::min(unsigned(_e202), 2u)];
                                            uint _e204 = size_1;
                                            size_1 = _e204 + 1u;
                                        }
                                    }
                                }
                            }
                            bool _e210 = found_leaf;
                            if (_e210) {
                                BvhNode _e211 = leaf_1;
                                Hit _e212 = hit_2;
                                Hit _e213 = bvh_leaf_triangles(_e211, _e120, _e123, _e129, instance_index_2, _e212, any_hit_3, bvh_triangles, _buffer_sizes);
                                hit_2 = _e213;
                                if (any_hit_3) {
                                    uint _e217 = hit_2.triangle;
                                    local_16 = _e217 != BVH_NO_HIT;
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

Hit bvh_trace(
    metal::float3 origin_4,
    metal::float3 direction_2,
    float t_max_in_2,
    bool any_hit_4,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit hit_3 = {};
    type_13 top_stack_2 = {};
    uint top_2 = 0u;
    uint s_2 = {};
    bool local_17 = {};
    uint k_2 = {};
    type_13 stack_2 = {};
    uint size_2 = {};
    uint s_3 = {};
    bool local_18 = {};
    bool local_19 = {};
    if (false) {
        Hit _e8 = bvh_trace_entry(origin_4, direction_2, t_max_in_2, any_hit_4, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
        return _e8;
    }
    if (true) {
        Hit _e13 = bvh_trace_leaves(origin_4, direction_2, t_max_in_2, any_hit_4, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
        return _e13;
    }
    hit_3 = Hit {t_max_in_2, BVH_NO_HIT, 0.0, 0.0, false, {}, BVH_NO_HIT};
    uint _e23 = bvh_params.instance_count;
    if (_e23 == 0u) {
        Hit _e26 = hit_3;
        return _e26;
    }
    metal::float3 _e27 = bvh_safe_direction(direction_2);
    metal::float3 world_inv_2 = metal::float3(1.0) / _e27;
    uint _e37 = bvh_params.tlas_root;
    top_stack_2.inner[0] = _e37;
    top_2 = 1u;
    uint2 loop_bound_13 = uint2(4294967295u);
    while(true) {
        if (metal::all(loop_bound_13 == uint2(0u))) { break; }
        loop_bound_13 -= uint2(loop_bound_13.y == 0u, 1u);
        uint _e39 = top_2;
        if (_e39 > 0u) {
        } else {
            break;
        }
        {
            uint _e42 = top_2;
            top_2 = _e42 - 1u;
            uint _e46 = top_2;
            uint _e48 = top_stack_2.inner[metal::min(unsigned(_e46), 63u)];
            BvhNode node_2 = bvh_nodes[metal::min(unsigned(_e48), (_buffer_sizes.size1 - 0 - 32) / 32)];
            float _e54 = hit_3.t;
            float _e55 = bvh_slab(node_2.lo, node_2.hi, origin_4, world_inv_2, _e54);
            if (_e55 < 0.0) {
                continue;
            }
            if (node_2.count == 0u) {
                BvhNode left_5 = bvh_nodes[metal::min(unsigned(node_2.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                BvhNode right_4 = bvh_nodes[metal::min(unsigned(node_2.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                float _e74 = hit_3.t;
                float _e75 = bvh_slab(left_5.lo, left_5.hi, origin_4, world_inv_2, _e74);
                float _e79 = hit_3.t;
                float _e80 = bvh_slab(right_4.lo, right_4.hi, origin_4, world_inv_2, _e79);
                metal::uint3 _e82 = bvh_push_order(node_2.left_or_first, _e75, _e80);
                s_2 = 0u;
                uint2 loop_bound_14 = uint2(4294967295u);
                bool loop_init_5 = true;
                while(true) {
                    if (metal::all(loop_bound_14 == uint2(0u))) { break; }
                    loop_bound_14 -= uint2(loop_bound_14.y == 0u, 1u);
                    if (!loop_init_5) {
                        uint _e102 = s_2;
                        s_2 = _e102 + 1u;
                    }
                    loop_init_5 = false;
                    uint _e85 = s_2;
                    if (_e85 < _e82.z) {
                        uint _e90 = top_2;
                        local_17 = _e90 < BVH_STACK;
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
                        top_stack_2.inner[metal::min(unsigned(_e95), 63u)] = _e82[metal::min(unsigned(_e97), 2u)];
                        uint _e99 = top_2;
                        top_2 = _e99 + 1u;
                    }
                }
                continue;
            }
            k_2 = 0u;
            uint2 loop_bound_15 = uint2(4294967295u);
            bool loop_init_6 = true;
            while(true) {
                if (metal::all(loop_bound_15 == uint2(0u))) { break; }
                loop_bound_15 -= uint2(loop_bound_15.y == 0u, 1u);
                if (!loop_init_6) {
                    uint _e211 = k_2;
                    k_2 = _e211 + 1u;
                }
                loop_init_6 = false;
                uint _e107 = k_2;
                if (_e107 < node_2.count) {
                } else {
                    break;
                }
                {
                    uint _e111 = k_2;
                    uint instance_index_3 = node_2.left_or_first + _e111;
                    BvhInstance instance_2 = bvh_instances[metal::min(unsigned(instance_index_3), (_buffer_sizes.size3 - 0 - 64) / 64)];
                    metal::float3 _e118 = bvh_transform(instance_2.world_to_object, origin_4, 1.0);
                    metal::float3 _e121 = bvh_transform(instance_2.world_to_object, direction_2, 0.0);
                    metal::float3 _e122 = bvh_safe_direction(_e121);
                    metal::float3 inv_2 = metal::float3(1.0) / _e122;
                    metal::float3 _e126 = bvh_safe_direction(_e121);
                    Shear _e127 = bvh_shear(_e126);
                    stack_2 = type_13 {};
                    size_2 = 1u;
                    stack_2.inner[0] = instance_2.blas_root;
                    uint2 loop_bound_16 = uint2(4294967295u);
                    while(true) {
                        if (metal::all(loop_bound_16 == uint2(0u))) { break; }
                        loop_bound_16 -= uint2(loop_bound_16.y == 0u, 1u);
                        uint _e134 = size_2;
                        if (_e134 > 0u) {
                        } else {
                            break;
                        }
                        {
                            uint _e137 = size_2;
                            size_2 = _e137 - 1u;
                            uint _e141 = size_2;
                            uint _e143 = stack_2.inner[metal::min(unsigned(_e141), 63u)];
                            BvhNode n_2 = bvh_nodes[metal::min(unsigned(_e143), (_buffer_sizes.size1 - 0 - 32) / 32)];
                            float _e149 = hit_3.t;
                            float _e150 = bvh_slab(n_2.lo, n_2.hi, _e118, inv_2, _e149);
                            if (_e150 < 0.0) {
                                continue;
                            }
                            if (n_2.count == 0u) {
                                BvhNode left_6 = bvh_nodes[metal::min(unsigned(n_2.left_or_first), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                BvhNode right_5 = bvh_nodes[metal::min(unsigned(n_2.left_or_first + 1u), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                float _e169 = hit_3.t;
                                float _e170 = bvh_slab(left_6.lo, left_6.hi, _e118, inv_2, _e169);
                                float _e174 = hit_3.t;
                                float _e175 = bvh_slab(right_5.lo, right_5.hi, _e118, inv_2, _e174);
                                metal::uint3 _e177 = bvh_push_order(n_2.left_or_first, _e170, _e175);
                                s_3 = 0u;
                                uint2 loop_bound_17 = uint2(4294967295u);
                                bool loop_init_7 = true;
                                while(true) {
                                    if (metal::all(loop_bound_17 == uint2(0u))) { break; }
                                    loop_bound_17 -= uint2(loop_bound_17.y == 0u, 1u);
                                    if (!loop_init_7) {
                                        uint _e197 = s_3;
                                        s_3 = _e197 + 1u;
                                    }
                                    loop_init_7 = false;
                                    uint _e180 = s_3;
                                    if (_e180 < _e177.z) {
                                        uint _e185 = size_2;
                                        local_18 = _e185 < BVH_STACK;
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
                                        stack_2.inner[metal::min(unsigned(_e190), 63u)] = _e177[metal::min(unsigned(_e192), 2u)];
                                        uint _e194 = size_2;
                                        size_2 = _e194 + 1u;
                                    }
                                }
                                continue;
                            }
                            Hit _e200 = hit_3;
                            Hit _e201 = bvh_leaf_triangles(n_2, _e118, _e121, _e127, instance_index_3, _e200, any_hit_4, bvh_triangles, _buffer_sizes);
                            hit_3 = _e201;
                            if (any_hit_4) {
                                uint _e205 = hit_3.triangle;
                                local_19 = _e205 != BVH_NO_HIT;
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

void write_hit(
    uint i,
    Ray ray,
    bool any_hit_5,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    device type_16& hits,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit _e9 = bvh_trace(ray.origin.xyz, ray.direction.xyz, ray.origin.w, any_hit_5, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
    hits[metal::min(unsigned(2u * i), (_buffer_sizes.size5 - 0 - 16) / 16)] = metal::uint4(as_type<uint>(_e9.t), as_type<uint>(_e9.u), as_type<uint>(_e9.v), _e9.front ? 1u : 0u);
    hits[metal::min(unsigned((2u * i) + 1u), (_buffer_sizes.size5 - 0 - 16) / 16)] = metal::uint4(_e9.triangle, _e9.instance, 0u, 0u);
    return;
}

struct any_hitInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void any_hit(
  metal::uint3 id [[thread_position_in_grid]]
, constant BvhParams& bvh_params [[buffer(2)]]
, device type_4 const& bvh_nodes [[buffer(3)]]
, device type_5 const& bvh_triangles [[buffer(4)]]
, device type_6 const& bvh_instances [[buffer(5)]]
, device type_14 const& rays [[buffer(0)]]
, device type_16& hits [[buffer(1)]]
, constant _mslBufferSizes& _buffer_sizes [[buffer(6)]]
) {
    bool local = {};
    if (id.x < (1 + (_buffer_sizes.size4 - 0 - 32) / 32)) {
        local = ((2u * id.x) + 1u) < (1 + (_buffer_sizes.size5 - 0 - 16) / 16);
    } else {
        local = false;
    }
    bool _e16 = local;
    if (_e16) {
        Ray _e21 = rays[metal::min(unsigned(id.x), (_buffer_sizes.size4 - 0 - 32) / 32)];
        write_hit(id.x, _e21, true, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, hits, _buffer_sizes);
        return;
    } else {
        return;
    }
}
