#version 310 es

precision highp float;
precision highp int;

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

struct SfibParams {
    mat3x3 rotation;
    uint ray_count;
    uint fixed_count;
};
const uint SFIB_GOLDEN_Q32_ = 2654435769u;
const float SFIB_HALF_PI = 1.5707964;
const float SFIB_SQRT_HALF = 0.70710677;
const uint WORKGROUP_SIZE = 64u;

layout(std140, binding = 0) uniform SfibParams_block_0Compute { SfibParams _group_0_binding_0_cs; };

layout(std430, binding = 0) buffer type_6_block_1Compute { vec4 _group_0_binding_1_cs[]; };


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

vec3 probe_ray_direction(uint i_1, uint n_1, uint fixed_, mat3x3 rotation) {
    uint fixed_count = min(fixed_, n_1);
    if ((i_1 < fixed_count)) {
        vec3 _e6 = sfib_direction(i_1, fixed_count);
        return _e6;
    }
    vec3 _e9 = sfib_direction((i_1 - fixed_count), (n_1 - fixed_count));
    return (rotation * _e9);
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    bool local = false;
    uint _e4 = _group_0_binding_0_cs.ray_count;
    if ((id.x < _e4)) {
        local = (id.x < uint(_group_0_binding_1_cs.length()));
    } else {
        local = false;
    }
    bool _e13 = local;
    if (_e13) {
        uint _e17 = _group_0_binding_0_cs.ray_count;
        uint _e20 = _group_0_binding_0_cs.fixed_count;
        mat3x3 _e23 = _group_0_binding_0_cs.rotation;
        vec3 _e24 = probe_ray_direction(id.x, _e17, _e20, _e23);
        _group_0_binding_1_cs[id.x] = vec4(_e24, 0.0);
        return;
    } else {
        return;
    }
}

