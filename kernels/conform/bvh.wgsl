// Test entry points for lib/bvh.wgsl: one ray per thread, its hit written
// out. Case: tests/src/cases/bvh.rs.
// #include "lib/bvh.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

// origin.w = t_max; direction.w unused.
struct Ray {
    origin: vec4f,
    direction: vec4f,
}

@group(0) @binding(0) var<storage, read> rays: array<Ray>;
// Two words-quads per ray: (t, u, v, front) and (triangle, instance, 0, 0).
@group(0) @binding(1) var<storage, read_write> hits: array<vec4u>;

fn write_hit(i: u32, ray: Ray, any_hit: bool) {
    let h = bvh_trace(ray.origin.xyz, ray.direction.xyz, ray.origin.w, any_hit);
    hits[2u * i] = vec4u(bitcast<u32>(h.t), bitcast<u32>(h.u), bitcast<u32>(h.v), select(0u, 1u, h.front));
    hits[2u * i + 1u] = vec4u(h.triangle, h.instance, 0u, 0u);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn closest_hit(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&rays) && 2u * id.x + 1u < arrayLength(&hits) {
        write_hit(id.x, rays[id.x], false);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn any_hit(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&rays) && 2u * id.x + 1u < arrayLength(&hits) {
        write_hit(id.x, rays[id.x], true);
    }
}
