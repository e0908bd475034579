// The gather kernel: irradiance at a list of surface points. Tests, metrics
// and the demo read the volume through it. Twin: src/reference/irradiance.rs.
// #include "lib/irradiance.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

// Three vec4 per point: position, unit normal, unit view direction (xyz).
@group(0) @binding(0) var<storage, read> points: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> irradiance_out: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let i = gid.x + gid.y * groups.x * WORKGROUP_SIZE;
    if 3u * i + 2u < arrayLength(&points) && i < arrayLength(&irradiance_out) {
        let p = points[3u * i].xyz;
        let n = points[3u * i + 1u].xyz;
        let v = points[3u * i + 2u].xyz;
        irradiance_out[i] = vec4f(ddgi_irradiance(p, n, v), 0.0);
    }
}
