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
struct Ray {
    metal::float4 origin;
    metal::float4 direction;
};
typedef Ray type_16[1];
typedef metal::uint4 type_18[1];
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
            uint index = leaf.left_or_first + _e14;
            BvhTriangle tri = bvh_triangles[metal::min(unsigned(index), (_buffer_sizes.size2 - 0 - 48) / 48)];
            float _e23 = hit.t;
            metal::float4 _e24 = bvh_triangle(tri.v0_, tri.v1_, tri.v2_, o, sh_1, _e23);
            if (_e24.x > 0.0) {
                metal::float3 normal = metal::cross(tri.v1_ - tri.v0_, tri.v2_ - tri.v0_);
                hit = Hit {_e24.x, index, _e24.y, _e24.z, metal::dot(normal, d_2) < 0.0, {}, instance_index};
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
    metal::float3 origin_2,
    metal::float3 direction
) {
    metal::float3 _e5 = bvh_transform(instance.world_to_object, origin_2, 1.0);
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
    bool local_11 = {};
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
            local_11 = _e31 < BVH_STACK;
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
            stack.inner[metal::min(unsigned(_e36), 63u)] = _e23[metal::min(unsigned(_e38), 2u)];
            uint _e40 = size;
            size = _e40 + 1u;
        }
    }
    return;
}

Hit bvh_trace_entry(
    metal::float3 origin_3,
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
    bool local_12 = {};
    metal::uint2 far = {};
    uint k = {};
    type_15 stack_1 = {};
    uint size_1 = {};
    BvhNode n_1 = {};
    bool inside = {};
    bool local_13 = {};
    metal::uint2 far_1 = {};
    bool local_14 = {};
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
    float _e37 = bvh_slab(_e32, _e34, origin_3, world_inv, _e36);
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
                float _e60 = bvh_slab(left_2.lo, left_2.hi, origin_3, world_inv, _e59);
                float _e64 = hit_1.t;
                float _e65 = bvh_slab(right_1.lo, right_1.hi, origin_3, world_inv, _e64);
                if (_e60 >= 0.0) {
                    local_12 = _e65 >= 0.0;
                } else {
                    local_12 = false;
                }
                bool _e73 = local_12;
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
                        InstanceRay _e108 = bvh_instance_ray(instance_1, origin_3, direction_1);
                        metal::float3 o_2 = _e108.o;
                        metal::float3 d_3 = _e108.d;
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
                                        local_13 = _e156 >= 0.0;
                                    } else {
                                        local_13 = false;
                                    }
                                    bool _e164 = local_13;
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
                                    Hit _e188 = bvh_leaf_triangles(_e186, o_2, d_3, sh_2, instance_index_1, _e187, any_hit_1, bvh_triangles, _buffer_sizes);
                                    hit_1 = _e188;
                                    if (any_hit_1) {
                                        uint _e192 = hit_1.triangle;
                                        local_14 = _e192 != BVH_NO_HIT;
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
    metal::float3 origin_4,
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
    bool local_15 = {};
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
                    float _e51 = bvh_slab(node_1.lo, node_1.hi, origin_4, world_inv_1, _e50);
                    if (_e51 < 0.0) {
                        continue;
                    }
                    if (node_1.count != 0u) {
                        instances = node_1;
                        found_instances = true;
                        break;
                    }
                    float _e59 = hit_2.t;
                    bvh_push_children(node_1, origin_4, world_inv_1, _e59, top_stack_1, top_1, bvh_nodes, _buffer_sizes);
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
                    InstanceRay _e75 = bvh_instance_ray(instance_2, origin_4, direction_2);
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
                                    BvhNode n_2 = bvh_nodes[metal::min(unsigned(_e98), (_buffer_sizes.size1 - 0 - 32) / 32)];
                                    float _e106 = hit_2.t;
                                    float _e107 = bvh_slab(n_2.lo, n_2.hi, _e75.o, _e75.inv, _e106);
                                    if (_e107 < 0.0) {
                                        continue;
                                    }
                                    if (n_2.count != 0u) {
                                        leaf_1 = n_2;
                                        found_leaf = true;
                                        break;
                                    }
                                    float _e117 = hit_2.t;
                                    bvh_push_children(n_2, _e75.o, _e75.inv, _e117, stack_2, size_2, bvh_nodes, _buffer_sizes);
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
                                    local_15 = _e128 != BVH_NO_HIT;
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

Hit bvh_trace(
    metal::float3 origin_5,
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
    bool local_16 = {};
    if (false) {
        Hit _e8 = bvh_trace_entry(origin_5, direction_3, t_max_in_2, any_hit_3, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
        return _e8;
    }
    if (true) {
        Hit _e13 = bvh_trace_leaves(origin_5, direction_3, t_max_in_2, any_hit_3, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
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
            float _e54 = bvh_slab(node_2.lo, node_2.hi, origin_5, world_inv_2, _e53);
            if (_e54 < 0.0) {
                continue;
            }
            if (node_2.count == 0u) {
                float _e61 = hit_3.t;
                bvh_push_children(node_2, origin_5, world_inv_2, _e61, top_stack_2, top_2, bvh_nodes, _buffer_sizes);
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
                    InstanceRay _e73 = bvh_instance_ray(instance_3, origin_5, direction_3);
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
                            BvhNode n_3 = bvh_nodes[metal::min(unsigned(_e89), (_buffer_sizes.size1 - 0 - 32) / 32)];
                            float _e97 = hit_3.t;
                            float _e98 = bvh_slab(n_3.lo, n_3.hi, _e73.o, _e73.inv, _e97);
                            if (_e98 < 0.0) {
                                continue;
                            }
                            if (n_3.count == 0u) {
                                float _e107 = hit_3.t;
                                bvh_push_children(n_3, _e73.o, _e73.inv, _e107, stack_3, size_3, bvh_nodes, _buffer_sizes);
                                continue;
                            }
                            Hit _e111 = hit_3;
                            Hit _e112 = bvh_leaf_triangles(n_3, _e73.o, _e73.d, _e73.sh, instance_index_3, _e111, any_hit_3, bvh_triangles, _buffer_sizes);
                            hit_3 = _e112;
                            if (any_hit_3) {
                                uint _e116 = hit_3.triangle;
                                local_16 = _e116 != BVH_NO_HIT;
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

void write_hit(
    uint i,
    Ray ray,
    bool any_hit_4,
    constant BvhParams& bvh_params,
    device type_4 const& bvh_nodes,
    device type_5 const& bvh_triangles,
    device type_6 const& bvh_instances,
    device type_18& hits,
    constant _mslBufferSizes& _buffer_sizes
) {
    Hit _e9 = bvh_trace(ray.origin.xyz, ray.direction.xyz, ray.origin.w, any_hit_4, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, _buffer_sizes);
    hits[metal::min(unsigned(2u * i), (_buffer_sizes.size5 - 0 - 16) / 16)] = metal::uint4(as_type<uint>(_e9.t), as_type<uint>(_e9.u), as_type<uint>(_e9.v), _e9.front ? 1u : 0u);
    hits[metal::min(unsigned((2u * i) + 1u), (_buffer_sizes.size5 - 0 - 16) / 16)] = metal::uint4(_e9.triangle, _e9.instance, 0u, 0u);
    return;
}

struct closest_hitInput {
};
[[max_total_threads_per_threadgroup(64)]] kernel void closest_hit(
  metal::uint3 id [[thread_position_in_grid]]
, constant BvhParams& bvh_params [[buffer(2)]]
, device type_4 const& bvh_nodes [[buffer(3)]]
, device type_5 const& bvh_triangles [[buffer(4)]]
, device type_6 const& bvh_instances [[buffer(5)]]
, device type_16 const& rays [[buffer(0)]]
, device type_18& hits [[buffer(1)]]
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
        write_hit(id.x, _e21, false, bvh_params, bvh_nodes, bvh_triangles, bvh_instances, hits, _buffer_sizes);
        return;
    } else {
        return;
    }
}
