#version 310 es

precision highp float;
precision highp int;

layout(local_size_x = 256, local_size_y = 1, local_size_z = 1) in;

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
struct ProbeNeed {
    uint floor_;
    float weight;
};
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
const uint BUDGET_THREADS = 256u;
const uint LAMBDA_STEPS = 31u;
const float SETTLED_WINDOWS = 3.0;
const uint RAY_GRANULE = 8u;
const uint EVENT_SWITCHED = 2u;
const uint MAX_GROUPS_PER_AXIS = 65535u;
const float PROBE_INACTIVE = 1.0;
const float PROBE_REACTIVATED = 2.0;
const uint TRACE_WORKGROUP_SIZE = 64u;

layout(std140, binding = 0) uniform VolumeParams_block_0Compute { VolumeParams _group_0_binding_14_cs; };

layout(std430, binding = 0) buffer type_8_block_1Compute { uint _group_0_binding_1_cs[]; };

layout(std430, binding = 1) readonly buffer type_10_block_2Compute { vec4 _group_0_binding_17_cs[]; };

layout(std430, binding = 2) buffer type_10_block_3Compute { vec4 _group_0_binding_19_cs[]; };

layout(std430, binding = 3) readonly buffer type_11_block_4Compute { float _group_0_binding_20_cs[]; };

layout(std430, binding = 4) buffer type_8_block_5Compute { uint _group_0_binding_21_cs[]; };

layout(std430, binding = 5) buffer type_8_block_6Compute { uint _group_0_binding_22_cs[]; };

shared uint lane_rays[256];


bool f32_is_finite(float x) {
    return ((floatBitsToUint(x) & F32_EXPONENT) != F32_EXPONENT);
}

uint volume_probe_count() {
    uint _e3 = _group_0_binding_14_cs.counts.x;
    uint _e7 = _group_0_binding_14_cs.counts.y;
    uint _e12 = _group_0_binding_14_cs.counts.z;
    return ((_e3 * _e7) * _e12);
}

uvec3 volume_probe_index3_(uint probe) {
    uvec3 c = _group_0_binding_14_cs.counts;
    return uvec3((probe % c.x), ((probe / c.x) % c.y), (probe / (c.x * c.y)));
}

uvec3 volume_probe_logical(uint probe_1) {
    uvec3 c_1 = _group_0_binding_14_cs.counts;
    uvec3 _e4 = volume_probe_index3_(probe_1);
    uvec3 _e8 = _group_0_binding_14_cs.scroll;
    return (((_e4 + c_1) - _e8) % c_1);
}

bool volume_probe_restarted(uint probe_2) {
    uvec3 _e1 = volume_probe_logical(probe_2);
    ivec3 l = ivec3(_e1);
    uvec3 _e5 = _group_0_binding_14_cs.counts;
    ivec3 c_2 = ivec3(_e5);
    ivec3 d = _group_0_binding_14_cs.scroll_delta;
    bvec3 entered = bvec3(bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_2 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_2 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_2 - d)).z).x || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).x, bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_2 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_2 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_2 - d)).z).y || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).y, bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_2 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_2 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_2 - d)).z).z || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).z);
    return any(entered);
}

bool probe_at_rest(float age) {
    bool local_4 = false;
    bool local_5 = false;
    uint _e3 = _group_0_binding_14_cs.ray_budget;
    if ((_e3 != 0u)) {
        local_4 = (age > 0.0);
    } else {
        local_4 = false;
    }
    bool _e11 = local_4;
    if (_e11) {
        float _e16 = _group_0_binding_14_cs.hysteresis;
        float _e22 = _group_0_binding_14_cs.rest_after_windows;
        local_5 = ((age * (1.0 - _e16)) >= _e22);
    } else {
        local_5 = false;
    }
    bool _e25 = local_5;
    return _e25;
}

float usable(float x_1) {
    bool local_6 = false;
    bool _e1 = f32_is_finite(x_1);
    if (_e1) {
        local_6 = (x_1 > 0.0);
    } else {
        local_6 = false;
    }
    bool _e7 = local_6;
    return (_e7 ? x_1 : 0.0);
}

ProbeNeed probe_need(uint probe_3) {
    bool local_7 = false;
    bool local_8 = false;
    vec4 stats = vec4(0.0);
    bool local_9 = false;
    uint full = _group_0_binding_14_cs.rays_per_probe;
    uint _e6 = _group_0_binding_14_cs.fixed_rays;
    uint fixed_ = min(_e6, full);
    bool _e8 = volume_probe_restarted(probe_3);
    if (!(_e8)) {
        float _e15 = _group_0_binding_17_cs[probe_3].w;
        local_7 = (_e15 == PROBE_INACTIVE);
    } else {
        local_7 = false;
    }
    bool _e19 = local_7;
    if (_e19) {
        return ProbeNeed(fixed_, 0.0);
    }
    if (!(_e8)) {
        uint _e27 = _group_0_binding_21_cs[probe_3];
        local_8 = (_e27 != 0u);
    } else {
        local_8 = true;
    }
    bool young = local_8;
    vec4 _e34 = _group_0_binding_19_cs[probe_3];
    stats = _e34;
    if (young) {
        stats = vec4(0.0);
    }
    float _e39 = stats.w;
    float age_1 = max(_e39, 0.0);
    float _e44 = _group_0_binding_14_cs.hysteresis;
    float windows = (age_1 * (1.0 - _e44));
    bool settled = (windows >= SETTLED_WINDOWS);
    float _e51 = stats.y;
    float _e54 = stats.x;
    float _e57 = stats.x;
    float cv = ((_e57 > 1e-30) ? (sqrt(_e51) / _e54) : 0.0);
    float _e62 = usable(cv);
    float variability = (settled ? _e62 : 0.0);
    if (!(young)) {
        bool _e68 = probe_at_rest(age_1);
        local_9 = _e68;
    } else {
        local_9 = false;
    }
    bool at_rest = local_9;
    float _e73 = _group_0_binding_20_cs[probe_3];
    float _e74 = usable(_e73);
    float _e77 = _group_0_binding_14_cs.age_priority;
    float weight = (_e74 * (variability + (_e77 / (1.0 + windows))));
    uint _e85 = _group_0_binding_14_cs.min_rotated_rays;
    float _e88 = usable(weight);
    return ProbeNeed(min((fixed_ + _e85), full), (at_rest ? 0.0 : _e88));
}

uint probe_share(ProbeNeed need, float lambda) {
    if ((need.weight == 0.0)) {
        return 0u;
    }
    uint _e8 = _group_0_binding_14_cs.rays_per_probe;
    uint cap = (_e8 - need.floor_);
    float granules = min(floor((lambda * need.weight)), float(((cap / RAY_GRANULE) + 1u)));
    return min((RAY_GRANULE * uint(granules)), cap);
}

uint workgroup_sum(uint lane_1, uint rays) {
    uint stride = 128u;
    lane_rays[lane_1] = rays;
    memoryBarrierShared();
    barrier();
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e22 = stride;
            stride = (_e22 / 2u);
        }
        loop_init = false;
        uint _e6 = stride;
        if ((_e6 > 0u)) {
        } else {
            break;
        }
        {
            uint _e9 = stride;
            if ((lane_1 < _e9)) {
                uint _e15 = lane_rays[lane_1];
                uint _e17 = stride;
                uint _e20 = lane_rays[(lane_1 + _e17)];
                lane_rays[lane_1] = (_e15 + _e20);
            }
            memoryBarrierShared();
            barrier();
        }
    }
    uint sum = lane_rays[0];
    memoryBarrierShared();
    barrier();
    return sum;
}

uvec2 workgroup_scan(uint lane_2, uint value) {
    uint offset = 1u;
    uint add = 0u;
    lane_rays[lane_2] = value;
    memoryBarrierShared();
    barrier();
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            uint _e25 = offset;
            offset = (_e25 * 2u);
        }
        loop_init_1 = false;
        uint _e6 = offset;
        if ((_e6 < BUDGET_THREADS)) {
        } else {
            break;
        }
        {
            add = 0u;
            uint _e11 = offset;
            if ((lane_2 >= _e11)) {
                uint _e14 = offset;
                uint _e17 = lane_rays[(lane_2 - _e14)];
                add = _e17;
            }
            memoryBarrierShared();
            barrier();
            uint _e22 = lane_rays[lane_2];
            uint _e23 = add;
            lane_rays[lane_2] = (_e22 + _e23);
            memoryBarrierShared();
            barrier();
        }
    }
    uint _e30 = lane_rays[lane_2];
    uint _e33 = lane_rays[255];
    uvec2 scan = uvec2(_e30, _e33);
    memoryBarrierShared();
    barrier();
    return scan;
}

void main() {
    uint lane = gl_LocalInvocationIndex;
    bool local = false;
    bool local_1 = false;
    bool local_2 = false;
    bool local_3 = false;
    uint floors = 0u;
    uint p = 0u;
    uint lo = 0u;
    uint hi = 2139095040u;
    uint spent_lo = 0u;
    uint step_ = 0u;
    uint spent = 0u;
    uint p_1 = 0u;
    uint base = 0u;
    uint steps_before = 0u;
    uint start = 0u;
    uint count = 0u;
    uint step_1 = 0u;
    uvec3 grid = uvec3(0u);
    uint p_2 = 0u;
    uint _e1 = volume_probe_count();
    if (!((((2u * _e1) + 2u) > uint(_group_0_binding_1_cs.length())))) {
        local = (_e1 > uint(_group_0_binding_17_cs.length()));
    } else {
        local = true;
    }
    bool _e16 = local;
    if (!(_e16)) {
        local_1 = (_e1 > uint(_group_0_binding_19_cs.length()));
    } else {
        local_1 = true;
    }
    bool _e24 = local_1;
    if (!(_e24)) {
        local_2 = (_e1 > uint(_group_0_binding_20_cs.length()));
    } else {
        local_2 = true;
    }
    bool _e32 = local_2;
    if (!(_e32)) {
        local_3 = (_e1 > uint(_group_0_binding_21_cs.length()));
    } else {
        local_3 = true;
    }
    bool _e40 = local_3;
    if (_e40) {
        return;
    }
    p = lane;
    bool loop_init_2 = true;
    while(true) {
        if (!loop_init_2) {
            uint _e51 = p;
            p = (_e51 + BUDGET_THREADS);
        }
        loop_init_2 = false;
        uint _e44 = p;
        if ((_e44 < _e1)) {
        } else {
            break;
        }
        {
            uint _e46 = floors;
            uint _e47 = p;
            ProbeNeed _e48 = probe_need(_e47);
            floors = (_e46 + _e48.floor_);
        }
    }
    uint _e54 = floors;
    uint _e55 = workgroup_sum(lane, _e54);
    uint _e59 = _group_0_binding_14_cs.ray_budget;
    uint _e63 = _group_0_binding_14_cs.ray_budget;
    uint spare = ((_e63 > _e55) ? (_e59 - _e55) : 0u);
    bool loop_init_3 = true;
    while(true) {
        if (!loop_init_3) {
            uint _e101 = step_;
            step_ = (_e101 + 1u);
        }
        loop_init_3 = false;
        uint _e74 = step_;
        if ((_e74 < LAMBDA_STEPS)) {
        } else {
            break;
        }
        {
            uint _e77 = lo;
            uint _e78 = hi;
            uint _e79 = lo;
            uint mid = (_e77 + ((_e78 - _e79) / 2u));
            spent = 0u;
            p_1 = lane;
            bool loop_init_4 = true;
            while(true) {
                if (!loop_init_4) {
                    uint _e95 = p_1;
                    p_1 = (_e95 + BUDGET_THREADS);
                }
                loop_init_4 = false;
                uint _e87 = p_1;
                if ((_e87 < _e1)) {
                } else {
                    break;
                }
                {
                    uint _e89 = spent;
                    uint _e90 = p_1;
                    ProbeNeed _e91 = probe_need(_e90);
                    uint _e93 = probe_share(_e91, uintBitsToFloat(mid));
                    spent = (_e89 + _e93);
                }
            }
            uint _e98 = spent;
            uint _e99 = workgroup_sum(lane, _e98);
            if ((_e99 <= spare)) {
                lo = mid;
                spent_lo = _e99;
            } else {
                hi = mid;
            }
        }
    }
    uint _e104 = spent_lo;
    uint left = (spare - min(_e104, spare));
    bool loop_init_5 = true;
    while(true) {
        if (!loop_init_5) {
            uint _e166 = start;
            start = (_e166 + BUDGET_THREADS);
        }
        loop_init_5 = false;
        uint _e113 = start;
        if ((_e113 < _e1)) {
        } else {
            break;
        }
        {
            uint _e115 = start;
            uint p_3 = (_e115 + lane);
            count = 0u;
            step_1 = 0u;
            if ((p_3 < _e1)) {
                ProbeNeed _e122 = probe_need(p_3);
                uint _e123 = lo;
                uint _e125 = probe_share(_e122, uintBitsToFloat(_e123));
                count = (_e122.floor_ + _e125);
                uint _e128 = hi;
                uint _e130 = probe_share(_e122, uintBitsToFloat(_e128));
                step_1 = (_e130 - _e125);
            }
            uint _e132 = step_1;
            uvec2 _e133 = workgroup_scan(lane, _e132);
            uint _e134 = steps_before;
            if (((_e134 + _e133.x) <= left)) {
                uint _e138 = count;
                uint _e139 = step_1;
                count = (_e138 + _e139);
            }
            uint _e141 = steps_before;
            steps_before = (_e141 + _e133.y);
            uint _e144 = count;
            uvec2 _e145 = workgroup_scan(lane, _e144);
            if ((p_3 < _e1)) {
                uint _e151 = base;
                uint _e154 = count;
                _group_0_binding_1_cs[(2u * p_3)] = ((_e151 + _e145.x) - _e154);
                uint _e162 = count;
                _group_0_binding_1_cs[((2u * p_3) + 1u)] = _e162;
            }
            uint _e163 = base;
            base = (_e163 + _e145.y);
        }
    }
    if ((lane == 0u)) {
        uint _e175 = base;
        _group_0_binding_1_cs[(2u * _e1)] = _e175;
        _group_0_binding_1_cs[((2u * _e1) + 1u)] = 0u;
        uint _e187 = base;
        uint _e191 = base;
        uint groups = max(((_e187 / 64u) + (((_e191 % 64u) != 0u) ? 1u : 0u)), 1u);
        grid = uvec3(groups, 1u, 1u);
        if ((groups > MAX_GROUPS_PER_AXIS)) {
            uint rows = ((groups / MAX_GROUPS_PER_AXIS) + (((groups % MAX_GROUPS_PER_AXIS) != 0u) ? 1u : 0u));
            grid = uvec3(MAX_GROUPS_PER_AXIS, rows, 1u);
        }
        if ((uint(_group_0_binding_22_cs.length()) >= 3u)) {
            uint _e225 = grid.x;
            _group_0_binding_22_cs[0] = _e225;
            uint _e229 = grid.y;
            _group_0_binding_22_cs[1] = _e229;
            uint _e233 = grid.z;
            _group_0_binding_22_cs[2] = _e233;
        }
    }
    memoryBarrierShared();
    barrier();
    p_2 = lane;
    bool loop_init_6 = true;
    while(true) {
        if (!loop_init_6) {
            uint _e265 = p_2;
            p_2 = (_e265 + BUDGET_THREADS);
        }
        loop_init_6 = false;
        uint _e235 = p_2;
        if ((_e235 < _e1)) {
        } else {
            break;
        }
        {
            uint _e238 = p_2;
            uint _e240 = _group_0_binding_21_cs[_e238];
            if ((_e240 != 0u)) {
                uint _e244 = p_2;
                _group_0_binding_19_cs[_e244].w = 0.0;
            }
            uint _e249 = p_2;
            uint _e251 = _group_0_binding_21_cs[_e249];
            if (((_e251 & EVENT_SWITCHED) != 0u)) {
                uint _e257 = p_2;
                _group_0_binding_19_cs[_e257].z = 0.0;
            }
            uint _e262 = p_2;
            _group_0_binding_21_cs[_e262] = 0u;
        }
    }
    return;
}

