#version 450 core
#extension GL_ARB_compute_shader : require
#extension GL_ARB_shader_storage_buffer_object : require
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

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
struct FixedRays {
    uint count;
    uint backfaces;
    vec4 nearest_back;
    vec4 nearest_front;
    bool surface_nearby;
};
const uint SFIB_GOLDEN_Q32_ = 2654435769u;
const float SFIB_HALF_PI = 1.5707964;
const float SFIB_SQRT_HALF = 0.70710677;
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
const uint WORKGROUP_SIZE = 64u;

layout(std140, binding = 0) uniform VolumeParams_block_0Compute { VolumeParams _group_0_binding_14_cs; };

layout(std430, binding = 0) readonly buffer type_9_block_1Compute { uint _group_0_binding_1_cs[]; };

layout(std430, binding = 1) buffer type_11_block_2Compute { vec4 _group_0_binding_17_cs[]; };


vec2 sfib_cos_sin_turns(uint turns) {
    uint quadrant = (turns >> 22u);
    float f = (float((turns & 4194303u)) * 2.3841858e-7);
    float x = ((f - 0.5) * SFIB_HALF_PI);
    float x2_ = (x * x);
    float s = (x * (1.0 + (x2_ * (-0.16666667 + (x2_ * (0.008333334 + (x2_ * (-0.0001984127 + (x2_ * 2.7557319e-6)))))))));
    float c = (1.0 + (x2_ * (-0.5 + (x2_ * (0.041666668 + (x2_ * (-0.0013888889 + (x2_ * (2.4801588e-5 + (x2_ * -2.755732e-7))))))))));
    float cos_a = ((c - s) * SFIB_SQRT_HALF);
    float sin_a = ((s + c) * SFIB_SQRT_HALF);
    switch(quadrant) {
        case 0u: {
            return vec2(cos_a, sin_a);
        }
        case 1u: {
            return vec2(-(sin_a), cos_a);
        }
        case 2u: {
            return vec2(-(cos_a), -(sin_a));
        }
        default: {
            return vec2(sin_a, -(cos_a));
        }
    }
}

vec3 sfib_direction(uint i, uint n) {
    uint turns_1 = ((i * SFIB_GOLDEN_Q32_) >> 8u);
    vec2 _e6 = sfib_cos_sin_turns(turns_1);
    float nf = float(n);
    float cos_theta = (float(((int(n) - (2 * int(i))) - 1)) / nf);
    float sin_theta = (sqrt((float(((2u * i) + 1u)) * float((((2u * n) - (2u * i)) - 1u)))) / nf);
    return vec3((_e6.x * sin_theta), (_e6.y * sin_theta), cos_theta);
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

uint volume_probe_count() {
    uint _e3 = _group_0_binding_14_cs.counts.x;
    uint _e7 = _group_0_binding_14_cs.counts.y;
    uint _e12 = _group_0_binding_14_cs.counts.z;
    return ((_e3 * _e7) * _e12);
}

uvec3 volume_probe_index3_(uint probe) {
    uvec3 c_1 = _group_0_binding_14_cs.counts;
    return uvec3((probe % c_1.x), ((probe / c_1.x) % c_1.y), (probe / (c_1.x * c_1.y)));
}

uvec3 volume_probe_logical(uint probe_1) {
    uvec3 c_2 = _group_0_binding_14_cs.counts;
    uvec3 _e4 = volume_probe_index3_(probe_1);
    uvec3 _e8 = _group_0_binding_14_cs.scroll;
    return (((_e4 + c_2) - _e8) % c_2);
}

bool volume_probe_restarted(uint probe_2) {
    uvec3 _e1 = volume_probe_logical(probe_2);
    ivec3 l = ivec3(_e1);
    uvec3 _e5 = _group_0_binding_14_cs.counts;
    ivec3 c_3 = ivec3(_e5);
    ivec3 d = _group_0_binding_14_cs.scroll_delta;
    bvec3 entered = bvec3(bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_3 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_3 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_3 - d)).z).x || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).x, bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_3 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_3 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_3 - d)).z).y || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).y, bvec3(greaterThan(d, ivec3(0)).x && greaterThanEqual(l, (c_3 - d)).x, greaterThan(d, ivec3(0)).y && greaterThanEqual(l, (c_3 - d)).y, greaterThan(d, ivec3(0)).z && greaterThanEqual(l, (c_3 - d)).z).z || bvec3(lessThan(d, ivec3(0)).x && lessThan(l, -(d)).x, lessThan(d, ivec3(0)).y && lessThan(l, -(d)).y, lessThan(d, ivec3(0)).z && lessThan(l, -(d)).z).z);
    return any(entered);
}

uint ray_header_words() {
    uint _e2 = volume_probe_count();
    uint _e8 = _group_0_binding_14_cs.ray_budget;
    return ((_e8 != 0u) ? (2u * (_e2 + 1u)) : 0u);
}

uvec2 probe_ray_span(uint probe_3) {
    uint _e3 = _group_0_binding_14_cs.ray_budget;
    if ((_e3 == 0u)) {
        uint _e8 = _group_0_binding_14_cs.rays_per_probe;
        uint _e12 = _group_0_binding_14_cs.rays_per_probe;
        return uvec2((probe_3 * _e8), _e12);
    }
    uint _e18 = _group_0_binding_1_cs[(2u * probe_3)];
    uint _e25 = _group_0_binding_1_cs[((2u * probe_3) + 1u)];
    return uvec2(_e18, _e25);
}

uint ray_slot_word(uint slot, uint stride) {
    uint _e2 = ray_header_words();
    return (_e2 + (slot * stride));
}

FixedRays fixed_rays_of(uint probe_4) {
    FixedRays out_ = FixedRays(0u, 0u, vec4(0.0), vec4(0.0), false);
    uint ray = 0u;
    float t = 0.0;
    bool local_1 = false;
    bool local_2 = false;
    uvec2 _e1 = probe_ray_span(probe_4);
    uint _e4 = _group_0_binding_14_cs.fixed_rays;
    uint count = min(_e4, _e1.y);
    uint _e9 = _group_0_binding_14_cs.ray_encoding;
    uint _e10 = encoding_words(_e9);
    uint stride_1 = (_e10 + 1u);
    out_ = FixedRays(count, 0u, vec4(0.0, 0.0, 0.0, 1e30), vec4(0.0, 0.0, 0.0, 1e30), false);
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e101 = ray;
            ray = (_e101 + 1u);
        }
        loop_init = false;
        uint _e29 = ray;
        if ((_e29 < count)) {
        } else {
            break;
        }
        {
            uint _e33 = ray;
            uint _e35 = ray_slot_word((_e1.x + _e33), stride_1);
            uint _e40 = _group_0_binding_1_cs[((_e35 + stride_1) - 1u)];
            float stored = uintBitsToFloat(_e40);
            uint _e42 = ray;
            vec3 _e43 = sfib_direction(_e42, count);
            bool back = (stored < 0.0);
            t = stored;
            if (back) {
                float _e50 = _group_0_binding_14_cs.backface_scale;
                t = (-(stored) / _e50);
                uint _e54 = out_.backfaces;
                out_.backfaces = (_e54 + 1u);
                float _e57 = t;
                float _e60 = out_.nearest_back.w;
                if ((_e57 < _e60)) {
                    float _e63 = t;
                    out_.nearest_back = vec4(_e43, _e63);
                }
            } else {
                float _e65 = t;
                float _e68 = _group_0_binding_14_cs.max_distance;
                if ((_e65 < _e68)) {
                    float _e72 = t;
                    float _e75 = out_.nearest_front.w;
                    local_1 = (_e72 < _e75);
                } else {
                    local_1 = false;
                }
                bool _e78 = local_1;
                if (_e78) {
                    float _e80 = t;
                    out_.nearest_front = vec4(_e43, _e80);
                }
            }
            float _e82 = t;
            float _e85 = _group_0_binding_14_cs.max_distance;
            if ((_e82 < _e85)) {
                float _e89 = t;
                vec3 _e94 = _group_0_binding_14_cs.spacing;
                local_2 = all(lessThanEqual(abs((_e43 * _e89)), _e94));
            } else {
                local_2 = false;
            }
            bool _e98 = local_2;
            if (_e98) {
                out_.surface_nearby = true;
            }
        }
    }
    FixedRays _e104 = out_;
    return _e104;
}

bool inside_geometry(FixedRays seen) {
    float _e5 = _group_0_binding_14_cs.backface_threshold;
    return (float(seen.backfaces) > (_e5 * float(seen.count)));
}

uint probe_thread(uvec3 gid_1, uvec3 groups_1) {
    return (gid_1.x + ((gid_1.y * groups_1.x) * WORKGROUP_SIZE));
}

void main() {
    uvec3 gid = gl_GlobalInvocationID;
    uvec3 groups = gl_NumWorkGroups;
    bool local = false;
    vec3 offset = vec3(0.0);
    uint _e2 = probe_thread(gid, groups);
    uint _e3 = volume_probe_count();
    if (!((_e2 >= _e3))) {
        local = (_e2 >= uint(_group_0_binding_17_cs.length()));
    } else {
        local = true;
    }
    bool _e12 = local;
    if (_e12) {
        return;
    }
    FixedRays _e13 = fixed_rays_of(_e2);
    vec4 _e16 = _group_0_binding_17_cs[_e2];
    offset = _e16.xyz;
    bool _e19 = volume_probe_restarted(_e2);
    if (_e19) {
        offset = vec3(0.0);
    }
    float reach = _group_0_binding_14_cs.min_frontface_distance;
    bool _e25 = inside_geometry(_e13);
    if (_e25) {
        vec3 _e26 = offset;
        offset = (_e26 + (_e13.nearest_back.xyz * (_e13.nearest_back.w + reach)));
    } else {
        if ((_e13.nearest_front.w < reach)) {
            vec3 _e37 = offset;
            offset = (_e37 - (_e13.nearest_front.xyz * (reach - _e13.nearest_front.w)));
        }
    }
    vec3 _e47 = _group_0_binding_14_cs.spacing;
    vec3 limit = (0.45 * _e47);
    vec3 _e52 = offset;
    float _e58 = _group_0_binding_17_cs[_e2].w;
    _group_0_binding_17_cs[_e2] = vec4(clamp(_e52, -(limit), limit), _e58);
    return;
}

