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
    uint size6;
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
typedef uint type_8[1];
typedef metal::float4 type_10[1];
typedef float type_11[1];
struct type_12 {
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
constant uint MAX_GROUPS_PER_AXIS = 65535u;
constant float PROBE_INACTIVE = 1.0;
constant float PROBE_REACTIVATED = 2.0;
constant uint TRACE_WORKGROUP_SIZE = 64u;

bool f32_is_finite(
    float x
) {
    return (as_type<uint>(x) & F32_EXPONENT) != F32_EXPONENT;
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
    metal::uint3 c = volume.counts;
    return metal::uint3(naga_mod(probe, c.x), naga_mod(naga_div(probe, c.x), c.y), naga_div(probe, c.x * c.y));
}

metal::uint3 naga_mod(metal::uint3 lhs, metal::uint3 rhs) {
    return lhs % metal::select(rhs, 1u, rhs == 0u);
}

metal::uint3 volume_probe_logical(
    uint probe_1,
    constant VolumeParams& volume
) {
    metal::uint3 c_1 = volume.counts;
    metal::uint3 _e4 = volume_probe_index3_(probe_1, volume);
    metal::uint3 _e8 = volume.scroll;
    return naga_mod((_e4 + c_1) - _e8, c_1);
}

metal::int3 naga_neg(metal::int3 val) {
    return as_type<metal::int3>(-as_type<metal::uint3>(val));
}

bool volume_probe_restarted(
    uint probe_2,
    constant VolumeParams& volume
) {
    metal::uint3 _e1 = volume_probe_logical(probe_2, volume);
    metal::int3 l = static_cast<metal::int3>(_e1);
    metal::uint3 _e5 = volume.counts;
    metal::int3 c_2 = static_cast<metal::int3>(_e5);
    metal::int3 d = volume.scroll_delta;
    metal::bool3 entered = ((d > metal::int3(0)) & (l >= as_type<metal::int3>(as_type<metal::uint3>(c_2) - as_type<metal::uint3>(d)))) | ((d < metal::int3(0)) & (l < naga_neg(d)));
    return metal::any(entered);
}

bool probe_at_rest(
    float age,
    constant VolumeParams& volume
) {
    bool local_4 = {};
    bool local_5 = {};
    uint _e3 = volume.ray_budget;
    if (_e3 != 0u) {
        local_4 = age > 0.0;
    } else {
        local_4 = false;
    }
    bool _e11 = local_4;
    if (_e11) {
        float _e16 = volume.hysteresis;
        float _e22 = volume.rest_after_windows;
        local_5 = (age * (1.0 - _e16)) >= _e22;
    } else {
        local_5 = false;
    }
    bool _e25 = local_5;
    return _e25;
}

float usable(
    float x_1
) {
    bool local_6 = {};
    bool _e1 = f32_is_finite(x_1);
    if (_e1) {
        local_6 = x_1 > 0.0;
    } else {
        local_6 = false;
    }
    bool _e7 = local_6;
    return _e7 ? x_1 : 0.0;
}

ProbeNeed probe_need(
    uint probe_3,
    constant VolumeParams& volume,
    device type_10 const& probe_data,
    device type_10 const& probe_variability,
    device type_11 const& probe_importance,
    device type_8 const& probe_events,
    constant _mslBufferSizes& _buffer_sizes
) {
    bool local_7 = {};
    bool local_8 = {};
    metal::float4 stats = {};
    bool local_9 = {};
    uint full = volume.rays_per_probe;
    uint _e6 = volume.fixed_rays;
    uint fixed = metal::min(_e6, full);
    bool _e8 = volume_probe_restarted(probe_3, volume);
    if (!(_e8)) {
        float _e15 = probe_data[metal::min(unsigned(probe_3), (_buffer_sizes.size2 - 0 - 16) / 16)].w;
        local_7 = _e15 == PROBE_INACTIVE;
    } else {
        local_7 = false;
    }
    bool _e19 = local_7;
    if (_e19) {
        return ProbeNeed {fixed, 0.0};
    }
    if (!(_e8)) {
        uint _e27 = probe_events[metal::min(unsigned(probe_3), (_buffer_sizes.size5 - 0 - 4) / 4)];
        local_8 = _e27 != 0u;
    } else {
        local_8 = true;
    }
    bool young = local_8;
    metal::float4 _e34 = probe_variability[metal::min(unsigned(probe_3), (_buffer_sizes.size3 - 0 - 16) / 16)];
    stats = _e34;
    if (young) {
        stats = metal::float4(0.0);
    }
    float _e39 = stats.w;
    float age_1 = metal::max(_e39, 0.0);
    float _e44 = volume.hysteresis;
    float windows = age_1 * (1.0 - _e44);
    bool settled = windows >= SETTLED_WINDOWS;
    float _e51 = stats.y;
    float _e54 = stats.x;
    float _e57 = stats.x;
    float cv = (_e57 > 0.000000000000000000000000000001) ? (metal::sqrt(_e51) / _e54) : 0.0;
    float _e62 = usable(cv);
    float variability = settled ? _e62 : 0.0;
    if (!(young)) {
        bool _e68 = probe_at_rest(age_1, volume);
        local_9 = _e68;
    } else {
        local_9 = false;
    }
    bool at_rest = local_9;
    float _e73 = probe_importance[metal::min(unsigned(probe_3), (_buffer_sizes.size4 - 0 - 4) / 4)];
    float _e74 = usable(_e73);
    float _e77 = volume.age_priority;
    float weight = _e74 * (variability + (_e77 / (1.0 + windows)));
    uint _e85 = volume.min_rotated_rays;
    float _e88 = usable(weight);
    return ProbeNeed {metal::min(fixed + _e85, full), at_rest ? 0.0 : _e88};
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
    threadgroup type_12& lane_rays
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
    threadgroup type_12& lane_rays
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
, device type_8& ray_data_ [[buffer(0)]]
, device type_10 const& probe_data [[buffer(2)]]
, device type_10& probe_variability [[buffer(3)]]
, device type_11 const& probe_importance [[buffer(4)]]
, device type_8& probe_events [[buffer(5)]]
, device type_8& trace_dispatch [[buffer(6)]]
, threadgroup type_12& lane_rays
, constant _mslBufferSizes& _buffer_sizes [[buffer(7)]]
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
    metal::uint3 grid = {};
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
        uint _e187 = base;
        uint _e191 = base;
        uint groups = metal::max(naga_div(_e187, 64u) + ((naga_mod(_e191, 64u) != 0u) ? 1u : 0u), 1u);
        grid = metal::uint3(groups, 1u, 1u);
        if (groups > MAX_GROUPS_PER_AXIS) {
            uint rows = naga_div(groups, MAX_GROUPS_PER_AXIS) + ((naga_mod(groups, MAX_GROUPS_PER_AXIS) != 0u) ? 1u : 0u);
            grid = metal::uint3(MAX_GROUPS_PER_AXIS, rows, 1u);
        }
        if ((1 + (_buffer_sizes.size6 - 0 - 4) / 4) >= 3u) {
            uint _e225 = grid.x;
            trace_dispatch[metal::min(unsigned(0), (_buffer_sizes.size6 - 0 - 4) / 4)] = _e225;
            uint _e229 = grid.y;
            trace_dispatch[metal::min(unsigned(1), (_buffer_sizes.size6 - 0 - 4) / 4)] = _e229;
            uint _e233 = grid.z;
            trace_dispatch[metal::min(unsigned(2), (_buffer_sizes.size6 - 0 - 4) / 4)] = _e233;
        }
    }
    metal::threadgroup_barrier(metal::mem_flags::mem_threadgroup);
    p_2 = lane;
    uint2 loop_bound_6 = uint2(4294967295u);
    bool loop_init_6 = true;
    while(true) {
        if (metal::all(loop_bound_6 == uint2(0u))) { break; }
        loop_bound_6 -= uint2(loop_bound_6.y == 0u, 1u);
        if (!loop_init_6) {
            uint _e265 = p_2;
            p_2 = _e265 + BUDGET_THREADS;
        }
        loop_init_6 = false;
        uint _e235 = p_2;
        if (_e235 < _e1) {
        } else {
            break;
        }
        {
            uint _e238 = p_2;
            uint _e240 = probe_events[metal::min(unsigned(_e238), (_buffer_sizes.size5 - 0 - 4) / 4)];
            if (_e240 != 0u) {
                uint _e244 = p_2;
                probe_variability[metal::min(unsigned(_e244), (_buffer_sizes.size3 - 0 - 16) / 16)].w = 0.0;
            }
            uint _e249 = p_2;
            uint _e251 = probe_events[metal::min(unsigned(_e249), (_buffer_sizes.size5 - 0 - 4) / 4)];
            if ((_e251 & EVENT_SWITCHED) != 0u) {
                uint _e257 = p_2;
                probe_variability[metal::min(unsigned(_e257), (_buffer_sizes.size3 - 0 - 16) / 16)].z = 0.0;
            }
            uint _e262 = p_2;
            probe_events[metal::min(unsigned(_e262), (_buffer_sizes.size5 - 0 - 4) / 4)] = 0u;
        }
    }
    return;
}
