// Test entry point for lib/sfib.wgsl. Case: tests/src/cases/sfib.rs.
// Spherical Fibonacci ray directions. Twin: src/reference/sfib.rs.
//
// Ray i of n: phi = 2 pi frac(i (sqrt5 - 1) / 2), cos(theta) = 1 - (2i + 1) / n.
// The fraction comes from integer arithmetic (the golden ratio in 0.32 fixed
// point) and sin/cos from our own polynomial, because Vulkan only promises
// 2^-11 absolute error for the driver's sin/cos. Valid for n <= 2^22.

const SFIB_GOLDEN_Q32: u32 = 0x9e3779b9u; // round(2^32 (sqrt5 - 1) / 2)
const SFIB_HALF_PI: f32 = 1.5707963267948966;
const SFIB_SQRT_HALF: f32 = 0.7071067811865476;

// (cos, sin) of 2 pi t for t = turns / 2^24, turns < 2^24.
fn sfib_cos_sin_turns(turns: u32) -> vec2f {
    let quadrant = turns >> 22u;
    let f = f32(turns & 0x3fffffu) * 0x1p-22f;
    // x in [-pi/4, pi/4): Taylor to x^9 / x^10 is below 2e-9 there.
    let x = (f - 0.5) * SFIB_HALF_PI;
    let x2 = x * x;
    let s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0)))));
    let c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
    // Angle within the quadrant is x + pi/4.
    let cos_a = (c - s) * SFIB_SQRT_HALF;
    let sin_a = (s + c) * SFIB_SQRT_HALF;
    switch quadrant {
        case 0u: { return vec2f(cos_a, sin_a); }
        case 1u: { return vec2f(-sin_a, cos_a); }
        case 2u: { return vec2f(-cos_a, -sin_a); }
        default: { return vec2f(sin_a, -cos_a); }
    }
}

// Unrotated direction i of an n-direction set, z up.
fn sfib_direction(i: u32, n: u32) -> vec3f {
    let turns = (i * SFIB_GOLDEN_Q32) >> 8u;
    let cs = sfib_cos_sin_turns(turns);
    let nf = f32(n);
    let cos_theta = f32(i32(n) - 2 * i32(i) - 1) / nf;
    // sin^2 = (2i + 1)(2n - 2i - 1) / n^2, free of the cancellation in 1 - cos^2.
    let sin_theta = sqrt(f32(2u * i + 1u) * f32(2u * n - 2u * i - 1u)) / nf;
    return vec3f(cs.x * sin_theta, cs.y * sin_theta, cos_theta);
}

// Ray i of a probe's n rays: the first `fixed` rays are their own unrotated
// Fibonacci set (relocation and classification read them every update), the
// other n - fixed a Fibonacci set turned by this update's rotation.
fn probe_ray_direction(i: u32, n: u32, fixed: u32, rotation: mat3x3f) -> vec3f {
    let fixed_count = min(fixed, n);
    if i < fixed_count {
        return sfib_direction(i, fixed_count);
    }
    return rotation * sfib_direction(i - fixed_count, n - fixed_count);
}
// #include "lib/sfib.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

struct SfibParams {
    rotation: mat3x3f,
    ray_count: u32,
    fixed_count: u32,
}

@group(0) @binding(0) var<uniform> params: SfibParams;
@group(0) @binding(1) var<storage, read_write> output: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn probe_rays(@builtin(global_invocation_id) id: vec3u) {
    if id.x < params.ray_count && id.x < arrayLength(&output) {
        let d = probe_ray_direction(id.x, params.ray_count, params.fixed_count, params.rotation);
        output[id.x] = vec4f(d, 0.0);
    }
}
