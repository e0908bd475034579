// The probe volume: its parameters (one uniform shared by trace, blend,
// gather and the sampling function) and the atlas layout. Host side and twin in one: src/volume.rs (VolumeParams's methods
// mirror these functions; the host needs them to lay out the atlases).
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
    // Cascades: a point's weight in this volume rises from 0 at the volume's
    // edge to 1 this many cells inside; 0: weight 1 everywhere.
    cascade_band: f32,
    // Relocation and classification: a probe whose fixed rays hit more than
    // this fraction of backfaces is inside geometry.
    backface_threshold: f32,
    // Scrolling: the probe stored at grid slot c stands at logical index
    // (c - scroll) mod counts, so probes keep their slot (and maps) when
    // the volume moves by whole cells.
    scroll: vec3u,
    // Relocation keeps probes at least this far from front faces (metres).
    min_frontface_distance: f32,
    // Cells the volume moved at its last scroll: in the update right after
    // it, the probes that wrapped around restart.
    scroll_delta: vec3i,
    // The update's index (mod 2^32): seeds the per-ray random streams.
    frame: u32,
    // Adaptive ray budgets (budget.wgsl, lib/ray_span.wgsl): rays per
    // update, 0 for a fixed rays_per_probe each; an awake probe's floor of
    // rotated rays; the weight of a probe that just started over; the blend
    // windows after which an untouched probe rests on its floor (f32 max:
    // never).
    ray_budget: u32,
    min_rotated_rays: u32,
    age_priority: f32,
    rest_after_windows: f32,
}

@group(0) @binding(14) var<uniform> volume: VolumeParams;

fn volume_probe_count() -> u32 {
    return volume.counts.x * volume.counts.y * volume.counts.z;
}

fn volume_probe_index3(probe: u32) -> vec3u {
    let c = volume.counts;
    return vec3u(probe % c.x, (probe / c.x) % c.y, probe / (c.x * c.y));
}

// The logical grid index of the probe stored in slot `probe`.
fn volume_probe_logical(probe: u32) -> vec3u {
    let c = volume.counts;
    return (volume_probe_index3(probe) + c - volume.scroll) % c;
}

// The storage slot of the probe at logical grid index `index`.
fn volume_probe_slot(index: vec3u) -> u32 {
    let c = volume.counts;
    let s = (index + volume.scroll) % c;
    return s.x + c.x * (s.y + c.y * s.z);
}

// The probe's place on the grid, before any relocation offset.
fn volume_probe_position(probe: u32) -> vec3f {
    return volume.origin + volume.spacing * vec3f(volume_probe_logical(probe));
}

// True in the update after a scroll for probes that wrapped around: their
// maps, offset and state belong to the place they left.
fn volume_probe_restarted(probe: u32) -> bool {
    let l = vec3i(volume_probe_logical(probe));
    let c = vec3i(volume.counts);
    let d = volume.scroll_delta;
    let entered = ((d > vec3i(0)) & (l >= c - d)) | ((d < vec3i(0)) & (l < -d));
    return any(entered);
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
