// #include "lib/bvh.wgsl"
// #include "lib/irradiance.wgsl"

// Shading of a probe ray's hit: the sky for misses, and for a front-face hit
// emission + albedo / pi * (direct light with shadow rays + the irradiance
// of the previous update). With emitters sampled (shade_params.
// emitters_sampled), emissive triangles are lights too, reached by shadow
// rays to points picked by power, and a hit adds no emission of its own.
// Twin: src/reference/shade.rs. Bindings 11..13 and 18.

const LIGHT_SUN: u32 = 0u;
const LIGHT_POINT: u32 = 1u;
const LIGHT_SPOT: u32 = 2u;
// Shadow rays toward the sun stop here (metres); far beyond any scene we accept.
const SUN_DISTANCE: f32 = 1.0e30;

struct ShadeMaterial {
    albedo: vec3f,
    pad0: u32,
    emission: vec3f,
    pad1: u32,
}

struct ShadeLight {
    // Sun: the direction light travels. Point and spot: the position.
    vector: vec3f,
    kind: u32,
    // Sun: irradiance (W/m^2). Point and spot: intensity (W/sr).
    power: vec3f,
    range: f32,
    spot_direction: vec3f,
    cos_outer: f32,
    cos_inner: f32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

// One emitting triangle in world space.
struct ShadeEmitter {
    corner: vec3f,
    // The summed pick probability of emitters 0..=this one; the last is 1.
    cdf: f32,
    edge1: vec3f,
    // The probability this one is picked (its power over the total).
    probability: f32,
    // cross(edge1, edge2) points out of the emitting side.
    edge2: vec3f,
    pad0: u32,
    radiance: vec3f,
    pad1: u32,
}

struct ShadeParams {
    sky_zenith: vec3f,
    light_count: u32,
    sky_horizon: vec3f,
    // 0: uniform sky_zenith; 1: gradient by the y component.
    sky_gradient: u32,
    emitter_count: u32,
    // 1: emitters are sampled lights; 0: only rays that hit them see them.
    emitters_sampled: u32,
    pad0: u32,
    pad1: u32,
}

@group(0) @binding(11) var<storage, read> shade_materials: array<ShadeMaterial>;
@group(0) @binding(12) var<storage, read> shade_lights: array<ShadeLight>;
@group(0) @binding(13) var<uniform> shade_params: ShadeParams;
@group(0) @binding(18) var<storage, read> shade_emitters: array<ShadeEmitter>;

fn sky_radiance(direction: vec3f) -> vec3f {
    if shade_params.sky_gradient == 0u {
        return shade_params.sky_zenith;
    }
    let t = clamp(direction.y, 0.0, 1.0);
    return shade_params.sky_horizon + (shade_params.sky_zenith - shade_params.sky_horizon) * t;
}

// Moves a hit point off its surface along n. A hit point o + t d carries
// rounding error relative to its largest coordinate, not to each one (a
// floor point at x = 5000 m has y off by ~5e-4 m where y should be 0, so
// per-coordinate steps as in Waechter and Binder's method, which assumes a
// point interpolated from the triangle's corners, leave it under the
// floor), so the step is 2^-16 of the largest coordinate (512 of its
// float steps), at least 2^-21 m.
fn offset_ray_origin(p: vec3f, n: vec3f) -> vec3f {
    let a = abs(p);
    let scale = max(max(a.x, a.y), max(a.z, 1.0 / 32.0));
    return p + n * (scale * (1.0 / 65536.0));
}

// Smooth range falloff, 1 at the light and 0 at `range`.
fn range_window(distance: f32, range: f32) -> f32 {
    let x = distance / range;
    let w = clamp(1.0 - x * x * x * x, 0.0, 1.0);
    return w * w;
}

// 1 inside the inner cone, 0 outside the outer one, smooth between; a hard
// edge when the two coincide (smoothstep is undefined there).
fn spot_cone(cos_angle: f32, cos_outer: f32, cos_inner: f32) -> f32 {
    if cos_inner <= cos_outer {
        return select(0.0, 1.0, cos_angle >= cos_outer);
    }
    let t = clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Irradiance at p (normal n, facing the side the light must be on) from
// every light, shadow rays included.
fn direct_irradiance(p: vec3f, n: vec3f) -> vec3f {
    let origin = offset_ray_origin(p, n);
    var total = vec3f(0.0);
    for (var i = 0u; i < shade_params.light_count; i = i + 1u) {
        let light = shade_lights[i];
        if light.kind == LIGHT_SUN {
            let l = -light.vector;
            let cos_n = dot(n, l);
            if cos_n > 0.0 && bvh_trace(origin, l, SUN_DISTANCE, true).triangle == BVH_NO_HIT {
                total = total + light.power * cos_n;
            }
            continue;
        }
        let to_light = light.vector - origin;
        let distance2 = dot(to_light, to_light);
        let distance = sqrt(distance2);
        if distance == 0.0 || distance >= light.range {
            continue;
        }
        let l = to_light / distance;
        let cos_n = dot(n, l);
        if cos_n <= 0.0 {
            continue;
        }
        var cone = 1.0;
        if light.kind == LIGHT_SPOT {
            cone = spot_cone(dot(-l, light.spot_direction), light.cos_outer, light.cos_inner);
        }
        // Stop just short of the light (t in units of to_light).
        if cone > 0.0 && bvh_trace(origin, to_light, 1.0 - 1e-4, true).triangle == BVH_NO_HIT {
            total = total + light.power * (cos_n * cone * range_window(distance, light.range) / distance2);
        }
    }
    return total;
}

// PCG's output permutation of an LCG step (Jarzynski and Olano, "Hash
// Functions for GPU Rendering", JCGT 2020): integer-only, so every device
// and the twin draw the same numbers.
fn pcg_hash(x: u32) -> u32 {
    let state = x * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// The next uniform number in [0, 1) of a stream, 24 bits exact.
fn next_uniform(state: ptr<function, u32>) -> f32 {
    *state = pcg_hash(*state);
    return f32(*state >> 8u) * (1.0 / 16777216.0);
}

// The first emitter whose cdf exceeds u.
fn pick_emitter(u: f32) -> u32 {
    var lo = 0u;
    var hi = shade_params.emitter_count - 1u;
    while lo < hi {
        let mid = (lo + hi) / 2u;
        if shade_emitters[mid].cdf > u {
            hi = mid;
        } else {
            lo = mid + 1u;
        }
    }
    return lo;
}

// Irradiance at p (normal n) from the emissive triangles, estimated with
// strata^2 shadow rays to points picked by power and spread over each
// triangle's area on a strata x strata jittered grid (any point of a
// triangle is equally likely, so the estimate is unbiased; the grid keeps
// a penumbra smooth: a pick drawn apart from the grid left speckle). The stream starts from `seed`. Zero unless emitters
// are sampled lights.
fn sampled_emitters(p: vec3f, n: vec3f, seed: u32, strata: u32) -> vec3f {
    if shade_params.emitters_sampled == 0u || shade_params.emitter_count == 0u || strata == 0u {
        return vec3f(0.0);
    }
    let origin = offset_ray_origin(p, n);
    let samples = strata * strata;
    let cell = 1.0 / f32(strata);
    var state = seed;
    var total = vec3f(0.0);
    for (var s = 0u; s < samples; s = s + 1u) {
        // One jittered cell (a, b) per sample: a picks the emitter through
        // the CDF and, stretched back to [0, 1) over that emitter's share,
        // is also its first area coordinate. So each emitter gets a whole
        // block of the grid, stratified, and no sample is spent on the pick.
        let a = (f32(s % strata) + next_uniform(&state)) * cell;
        let u2 = (f32(s / strata) + next_uniform(&state)) * cell;
        let index = pick_emitter(a);
        let e = shade_emitters[index];
        var low = 0.0;
        if index > 0u {
            low = shade_emitters[index - 1u].cdf;
        }
        let u1 = clamp((a - low) / max(e.cdf - low, 1e-30), 0.0, 1.0);
        let r = sqrt(u1);
        let q = e.corner + e.edge1 * (r * (1.0 - u2)) + e.edge2 * (r * u2);
        let to_light = q - origin;
        let distance2 = dot(to_light, to_light);
        // cos at the emitter times its area: -l . (edge1 x edge2) / 2.
        let cos_area = -dot(to_light, cross(e.edge1, e.edge2)) * 0.5;
        let cos_n = dot(n, to_light);
        if distance2 == 0.0 || cos_area <= 0.0 || cos_n <= 0.0 {
            continue;
        }
        // Stop just short of the emitter (t in units of to_light).
        if bvh_trace(origin, to_light, 1.0 - 1e-4, true).triangle == BVH_NO_HIT {
            // cos_n and cos_area each carry one distance: d^4 in all,
            // divided in two steps so a near emitter cannot underflow it.
            let g = (cos_n / distance2) * (cos_area / distance2);
            total = total + e.radiance * (g / e.probability);
        }
    }
    return total * (1.0 / f32(samples));
}

// The irradiance of the previous update's probe maps at p, seen from the
// probe along the ray (v points back to it): one more bounce per update.
fn previous_irradiance(p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    if volume.bounce == 0u {
        return vec3f(0.0);
    }
    return ddgi_irradiance(p, n, v);
}

// Outgoing radiance of a front-face hit of material `material` at p,
// normal n, reached along a ray whose reverse direction is v; `seed`
// starts the stream of its one emitter sample.
fn shade_hit(material: u32, p: vec3f, n: vec3f, v: vec3f, seed: u32) -> vec3f {
    let m = shade_materials[material];
    let irradiance = direct_irradiance(p, n) + sampled_emitters(p, n, seed, 1u)
        + previous_irradiance(p, n, v);
    let emission = select(m.emission, vec3f(0.0), shade_params.emitters_sampled != 0u);
    return emission + m.albedo * (1.0 / PI) * irradiance;
}
