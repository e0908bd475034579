// The gather kernel: irradiance at a list of surface points. Tests, metrics
// and the demo read the volume through it. Twin: src/reference/gather.rs.
// Over nested cascades it runs once per cascade, finest first, each pass
// adding its share of what the finer ones left (see ddgi_cascade_weight).
// #include "lib/irradiance.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

// Three vec4 per point: position, unit normal, unit view direction (xyz).
@group(0) @binding(0) var<storage, read> points: array<vec4f>;
// Per point: rgb the irradiance so far, w the weight still unassigned
// (the host starts it at (0, 0, 0, 1)).
@group(0) @binding(1) var<storage, read_write> irradiance_out: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let i = gid.x + gid.y * groups.x * WORKGROUP_SIZE;
    if 3u * i + 2u < arrayLength(&points) && i < arrayLength(&irradiance_out) {
        let p = points[3u * i].xyz;
        let n = points[3u * i + 1u].xyz;
        let v = points[3u * i + 2u].xyz;
        let so_far = irradiance_out[i];
        let share = so_far.w * ddgi_cascade_weight(p);
        if share > 0.0 {
            irradiance_out[i] = vec4f(so_far.xyz + share * ddgi_irradiance(p, n, v), so_far.w - share);
        }
    }
}
