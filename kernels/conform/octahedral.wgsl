// Test entry points for lib/octahedral.wgsl. Case: tests/src/cases/octahedral.rs.
// #include "lib/octahedral.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

struct OctParams {
    resolution: u32,
}

@group(0) @binding(0) var<storage, read> input: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> output: array<vec4f>;
@group(0) @binding(2) var<uniform> params: OctParams;

@compute @workgroup_size(WORKGROUP_SIZE)
fn encode(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&input) {
        output[id.x] = vec4f(oct_encode(input[id.x].xyz), 0.0, 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn decode(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&input) {
        output[id.x] = vec4f(oct_decode(input[id.x].xy), 0.0);
    }
}

// One thread per interior texel of a params.resolution^2 map, row-major.
@compute @workgroup_size(WORKGROUP_SIZE)
fn texel_direction(@builtin(global_invocation_id) id: vec3u) {
    let n = params.resolution;
    if id.x < n * n && id.x < arrayLength(&output) {
        output[id.x] = vec4f(oct_texel_direction(vec2u(id.x % n, id.x / n), n), 0.0);
    }
}
