// The probe volume: its parameters (one uniform shared by trace, blend,
// gather and the sampling function) and the atlas layout. Host side:
// src/volume.rs; twin: src/reference/volume.rs.
//
// Atlas layout, as the texture atlases of the literature: each probe owns a
// tile of (res + 2)^2 texels, its res^2 octahedral interior framed by a
// one-texel border that repeats the octahedral neighbours, so bilinear
// filtering needs no wrap logic. Probe (x, y, z) has tile column x + nx * z
// and row y; texels are stored row-major over the whole atlas, each as
// encoding_words(...) u32 words.

const PI: f32 = 3.14159265358979;

struct VolumeParams {
    rotation: mat3x3f,
    origin: vec3f,
    rays_per_probe: u32,
    spacing: vec3f,
    fixed_rays: u32,
    counts: vec3u,
    max_distance: f32,
    irradiance_res: u32,
    distance_res: u32,
    irradiance_encoding: u32,
    distance_encoding: u32,
    hysteresis: f32,
    gamma: f32,
    distance_exponent: f32,
    backface_scale: f32,
    // 0: the 2021 self-shadow bias; 1: separate normal and view biases.
    bias_mode: u32,
    self_shadow_bias: f32,
    normal_bias: f32,
    view_bias: f32,
    // 1 on the first update: hysteresis 0.
    first_update: u32,
    // Perceptual change above which hysteresis drops (adaptive hysteresis).
    adaptive_threshold: f32,
    // 1 when the previous maps hold an update (the bounce term samples them).
    bounce: u32,
    // Encoding of the radiance in the ray buffer.
    ray_encoding: u32,
    // Hit distances are clamped to this in the distance maps.
    distance_clamp: f32,
    // 1: Chebyshev visibility weights the probes; 0: classic probes.
    visibility: u32,
    pad1: u32,
    pad2: u32,
}

@group(0) @binding(14) var<uniform> volume: VolumeParams;

fn volume_probe_count() -> u32 {
    return volume.counts.x * volume.counts.y * volume.counts.z;
}

fn volume_probe_index3(probe: u32) -> vec3u {
    let c = volume.counts;
    return vec3u(probe % c.x, (probe / c.x) % c.y, probe / (c.x * c.y));
}

fn volume_probe_position(probe: u32) -> vec3f {
    return volume.origin + volume.spacing * vec3f(volume_probe_index3(probe));
}

// Index of texel (tx, ty) of `probe`'s tile, tiles of res + 2 texels.
fn atlas_texel(probe: u32, res: u32, t: vec2u) -> u32 {
    let tile = res + 2u;
    let index = volume_probe_index3(probe);
    let column = index.x + volume.counts.x * index.z;
    let width = tile * volume.counts.x * volume.counts.z;
    return (index.y * tile + t.y) * width + column * tile + t.x;
}

// Distance maps hold (mean, mean square): two f32 words, or one f16 pair.
fn distance_words(encoding: u32) -> u32 {
    return select(1u, 2u, encoding == ENCODING_F32);
}
