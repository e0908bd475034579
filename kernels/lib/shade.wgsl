// #include "lib/bvh.wgsl"
// #include "lib/irradiance.wgsl"

// Shading of a probe ray's hit: the sky for misses, and for a front-face hit
// emission + albedo / pi * (direct light with shadow rays + the irradiance
// of the previous update). Twin: src/reference/shade.rs. Bindings 11..13.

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

struct ShadeParams {
    sky_zenith: vec3f,
    light_count: u32,
    sky_horizon: vec3f,
    // 0: uniform sky_zenith; 1: gradient by the y component.
    sky_gradient: u32,
}

@group(0) @binding(11) var<storage, read> shade_materials: array<ShadeMaterial>;
@group(0) @binding(12) var<storage, read> shade_lights: array<ShadeLight>;
@group(0) @binding(13) var<uniform> shade_params: ShadeParams;

fn sky_radiance(direction: vec3f) -> vec3f {
    if shade_params.sky_gradient == 0u {
        return shade_params.sky_zenith;
    }
    let t = clamp(direction.y, 0.0, 1.0);
    return shade_params.sky_horizon + (shade_params.sky_zenith - shade_params.sky_horizon) * t;
}

// Moves a hit point off its surface along n by a few float steps (scaled
// to the coordinate, so it works at 1e-3 m and at 1e4 m alike), following
// Waechter and Binder, "A Fast and Robust Method for Avoiding
// Self-Intersection" (Ray Tracing Gems, 2019).
fn offset_ray_origin(p: vec3f, n: vec3f) -> vec3f {
    let steps = vec3i(256.0 * n);
    let moved = bitcast<vec3f>(bitcast<vec3i>(p) + select(steps, -steps, p < vec3f(0.0)));
    return select(moved, p + n * (1.0 / 65536.0), abs(p) < vec3f(1.0 / 32.0));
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

// The irradiance of the previous update's probe maps at p, seen from the
// probe along the ray (v points back to it): one more bounce per update.
fn previous_irradiance(p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    if volume.bounce == 0u {
        return vec3f(0.0);
    }
    return ddgi_irradiance(p, n, v);
}

// Outgoing radiance of a front-face hit of material `material` at p,
// normal n, reached along a ray whose reverse direction is v.
fn shade_hit(material: u32, p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    let m = shade_materials[material];
    let irradiance = direct_irradiance(p, n) + previous_irradiance(p, n, v);
    return m.emission + m.albedo * (1.0 / PI) * irradiance;
}
