// Test entry point for lib/sfib.wgsl. Case: tests/src/cases/sfib.rs.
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
