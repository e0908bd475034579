// The camera kernel: one primary ray per pixel through the scene's BVH. A
// visible front face is shaded as emission + albedo / pi * (direct light
// with shadow rays, sampled emitters included + indirect irradiance), where the indirect term is the
// probes' (DDGI, or classic probes when the volume's visibility is off), a
// flat ambient constant, or nothing; then tone mapped to sRGB8.
// Twin: src/reference/camera.rs. Conformance: tests/src/cases/camera.rs.
// #include "lib/shade.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

const MODE_DIRECT: u32 = 0u;
const MODE_FLAT: u32 = 1u;
const MODE_PROBES: u32 = 2u;

struct Camera {
    origin: vec3f,
    width: u32,
    // right and up are scaled to the image plane at distance 1.
    right: vec3f,
    height: u32,
    up: vec3f,
    mode: u32,
    forward: vec3f,
    exposure: f32,
    // MODE_FLAT's irradiance.
    ambient: vec3f,
    // > 0: draw every active probe as a sphere of this radius showing its
    // irradiance toward the sphere's normal.
    probe_radius: f32,
    // A clip plane: rays begin where they enter dot(clip_normal, x) <=
    // clip_offset (a cut-away view); clip_normal = 0 turns it off.
    clip_normal: vec3f,
    clip_offset: f32,
}

// Per pixel, PIXEL_WORDS words: linear radiance (three f32 bit patterns),
// the hit triangle (BVH_NO_HIT for the sky, BVH_NO_HIT - 1 for a probe
// sphere), then tone-mapped sRGB, RGBA8 packed little-endian. One buffer,
// not two: with the scene's six and the volume's three storage buffers the
// kernel binds 10, which fits the adapters WebGPU browsers offer (Dawn on
// SwiftShader grants 10 per stage and refused the 11 of two outputs).
@group(0) @binding(0) var<storage, read_write> pixels_out: array<u32>;
const PIXEL_WORDS: u32 = 5u;
@group(0) @binding(2) var<uniform> camera: Camera;

const PROBE_SPHERE: u32 = 0xfffffffeu;
// Sampled emitters: 6 x 6 = 36 shadow rays per pixel on a jittered grid,
// which keeps a soft shadow's penumbra within about 3% (one sRGB8 step at
// mid grey) where a plain 36 would give 8%.
const CAMERA_EMITTER_STRATA: u32 = 6u;

// Nearest front intersection of the ray with a sphere, or -1. The
// discriminant comes from the centre's distance to the ray's line, not
// b^2 - c, which cancels badly for a small sphere far away (Haines et al.,
// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems).
fn sphere_hit(origin: vec3f, d: vec3f, centre: vec3f, radius: f32) -> f32 {
    let oc = origin - centre;
    let b = dot(oc, d);
    let h = oc - b * d;
    let disc = radius * radius - dot(h, h);
    if disc < 0.0 {
        return -1.0;
    }
    let t = -b - sqrt(disc);
    return select(-1.0, t, t > 0.0);
}

// x / (1 + x) per channel, then the sRGB transfer curve, to 8 bits.
fn tone_map(radiance: vec3f) -> u32 {
    let x = max(radiance * camera.exposure, vec3f(0.0));
    let y = x / (vec3f(1.0) + x);
    let srgb = select(1.055 * pow(y, vec3f(1.0 / 2.4)) - 0.055, 12.92 * y, y <= vec3f(0.0031308));
    let q = vec3u(clamp(srgb, vec3f(0.0), vec3f(1.0)) * 255.0 + 0.5);
    return q.x | (q.y << 8u) | (q.z << 16u) | (255u << 24u);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    let i = gid.x + gid.y * groups.x * WORKGROUP_SIZE;
    if i >= camera.width * camera.height || i >= arrayLength(&pixels_out) / PIXEL_WORDS {
        return;
    }
    let px = f32(i % camera.width) + 0.5;
    let py = f32(i / camera.width) + 0.5;
    let u = 2.0 * px / f32(camera.width) - 1.0;
    let v = 1.0 - 2.0 * py / f32(camera.height);
    let d = normalize(camera.forward + u * camera.right + v * camera.up);
    var origin = camera.origin;
    let above = dot(camera.clip_normal, origin) - camera.clip_offset;
    let toward = dot(camera.clip_normal, d);
    if above > 0.0 && toward < 0.0 {
        origin = origin + d * (above / -toward);
    }
    let hit = bvh_trace(origin, d, 1e30, false);
    var radiance = vec3f(0.0);
    var id = hit.triangle;
    if hit.triangle == BVH_NO_HIT {
        radiance = sky_radiance(d);
    } else if hit.front {
        let p = origin + d * hit.t;
        let n = bvh_hit_normal(hit);
        let m = shade_materials[bvh_triangles[hit.triangle].material];
        var e = direct_irradiance(p, n) + sampled_emitters(p, n, pcg_hash(i), CAMERA_EMITTER_STRATA);
        if camera.mode == MODE_FLAT {
            e = e + camera.ambient;
        } else if camera.mode == MODE_PROBES {
            e = e + ddgi_irradiance(p, n, -d);
        }
        radiance = m.emission + m.albedo * (1.0 / PI) * e;
    }
    if camera.probe_radius > 0.0 {
        var nearest = select(1e30, hit.t, hit.triangle != BVH_NO_HIT);
        for (var probe = 0u; probe < volume_probe_count(); probe = probe + 1u) {
            if !ddgi_probe_active(probe) {
                continue;
            }
            let centre = ddgi_probe_position(probe);
            let t = sphere_hit(origin, d, centre, camera.probe_radius);
            if t > 0.0 && t < nearest {
                nearest = t;
                let n = normalize(origin + d * t - centre);
                let e = pow(max(bilinear_irradiance(probe, n), vec3f(0.0)), vec3f(volume.gamma));
                // A white diffuse sphere lit by the probe's irradiance.
                radiance = e * (1.0 / PI);
                id = PROBE_SPHERE;
            }
        }
    }
    let at = i * PIXEL_WORDS;
    pixels_out[at] = bitcast<u32>(radiance.x);
    pixels_out[at + 1u] = bitcast<u32>(radiance.y);
    pixels_out[at + 2u] = bitcast<u32>(radiance.z);
    pixels_out[at + 3u] = id;
    pixels_out[at + 4u] = tone_map(radiance);
}
