// Adaptive ray budgets: how many rays each probe traces this update, out
// of a total the caller sets (volume.ray_budget), and where they lie in
// the ray buffer (the header of lib/ray_span.wgsl). One workgroup does it
// all, before trace: each probe's floor (its fixed rays, plus
// min_rotated_rays when awake), then the rest of the budget in proportion
// to a weight, importance * (variability + age_priority / (1 + age (1 - h))),
// age in updates so the age term fades over the blend's window 1 / (1 - h),
// the variability counted only once age passes SETTLED_WINDOWS windows,
// and 0 for a probe at rest (untouched for rest_after_windows windows),
// water-filled under each probe's full rays_per_probe in granules of
// RAY_GRANULE rays: share min(RAY_GRANULE * floor(lambda * weight), cap),
// lambda the largest f32 whose shares fit, found by bisecting its bits;
// what that leaves (ties: equal weights all step at once) goes as one more
// step to the probes that would take one at the next lambda, in probe
// order, while it lasts; an exclusive scan of the counts gives each
// probe's first slot, and the trace's grid for that many rays goes to
// binding 22 for an indirect dispatch. A probe that wrapped in a scroll, or that an event
// touched (the host's flags), weighs as age 0 with no variability this
// update, and its statistics start over. The counts
// never pass the budget (the host keeps every floor within it).
// Twin: src/reference/budget.rs. Conformance: tests/src/cases/budget.rs.
// Float sanitation done on the bit pattern, never with float compares: WGSL
// lets an implementation assume that no NaN or Inf exists, and Vulkan lets a
// device flush subnormals, so only integer tests give the same answer
// everywhere. Twin: src/reference/float.rs.

const F32_SIGN: u32 = 0x80000000u;
const F32_EXPONENT: u32 = 0x7f800000u;
const F32_MAX_BITS: u32 = 0x7f7fffffu;

fn f32_is_finite(x: f32) -> bool {
    return (bitcast<u32>(x) & F32_EXPONENT) != F32_EXPONENT;
}

fn f32_all_finite3(v: vec3f) -> bool {
    return f32_is_finite(v.x) && f32_is_finite(v.y) && f32_is_finite(v.z);
}

// Subnormals become a zero of the same sign, so flushing devices and
// preserving devices agree.
fn f32_flush_subnormal(x: f32) -> f32 {
    let bits = bitcast<u32>(x);
    return select(x, bitcast<f32>(bits & F32_SIGN), (bits & F32_EXPONENT) == 0u);
}

fn f32_flush_subnormal3(v: vec3f) -> vec3f {
    return vec3f(f32_flush_subnormal(v.x), f32_flush_subnormal(v.y), f32_flush_subnormal(v.z));
}

// NaN -> +0, +-Inf -> +-f32::MAX, subnormal -> signed zero, the rest as is.
fn f32_sanitized_bits(x: f32) -> u32 {
    let bits = bitcast<u32>(x);
    let magnitude = bits & ~F32_SIGN;
    if magnitude > F32_EXPONENT {
        return 0u;
    }
    if magnitude == F32_EXPONENT {
        return (bits & F32_SIGN) | F32_MAX_BITS;
    }
    if magnitude < 0x00800000u {
        return bits & F32_SIGN;
    }
    return bits;
}
// #include "lib/float.wgsl"
// #include "lib/float.wgsl"

// Texel encodings of an RGB triple: the speed/error knob of every map.
// Twin: src/reference/encode.rs. Common rules, for every encoding:
//   NaN -> 0; f32 subnormals -> 0; above the format's largest finite value
//   (Inf included) -> that value; negatives -> 0 in the unsigned formats
//   (R11G11B10F, RGB9E5). Nothing encodes to Inf or NaN.
// R11G11B10F and RGB9E5 are packed with integer arithmetic only, so their
// words are bit-identical on every device.

const F16_MAX: f32 = 65504.0;

// f32: three words, the sanitized bit patterns.
fn encode_f32(c: vec3f) -> vec3u {
    return vec3u(f32_sanitized_bits(c.x), f32_sanitized_bits(c.y), f32_sanitized_bits(c.z));
}

fn decode_f32(w: vec3u) -> vec3f {
    return bitcast<vec3f>(w);
}

// f16: two words, (r | g << 16) and (b | 0 << 16), through pack2x16float.
fn encode_f16(c: vec3f) -> vec2u {
    let s = clamp(bitcast<vec3f>(encode_f32(c)), vec3f(-F16_MAX), vec3f(F16_MAX));
    return vec2u(pack2x16float(s.xy), pack2x16float(vec2f(s.z, 0.0)));
}

fn decode_f16(w: vec2u) -> vec3f {
    return vec3f(unpack2x16float(w.x), unpack2x16float(w.y).x);
}

// Round-to-nearest-even right shift of a value with at most 24 significant
// bits; shifts past 24 give 0.
fn shift_round_even(full: u32, shift: u32) -> u32 {
    if shift == 0u {
        return full;
    }
    if shift > 24u {
        return 0u;
    }
    let half = 1u << (shift - 1u);
    return (full + half - 1u + ((full >> shift) & 1u)) >> shift;
}

// Unsigned float with a 5-bit exponent (bias 15) and `mantissa_bits` of
// mantissa, rounded to nearest even and saturated at its largest finite value.
fn ufloat_from_f32(x: f32, mantissa_bits: u32) -> u32 {
    let max_finite = (30u << mantissa_bits) | ((1u << mantissa_bits) - 1u);
    let bits = f32_sanitized_bits(x);
    if (bits & F32_SIGN) != 0u {
        return 0u;
    }
    let exponent = bits >> 23u;
    if exponent == 0u {
        return 0u;
    }
    let mantissa = bits & 0x7fffffu;
    var encoded: u32;
    if exponent >= 113u {
        // Normal in the target: rebias the exponent, round the mantissa; a
        // carry out of the mantissa bumps the exponent as it should.
        let rebiased = ((exponent - 112u) << 23u) | mantissa;
        let shift = 23u - mantissa_bits;
        let half = 1u << (shift - 1u);
        encoded = (rebiased + half - 1u + ((rebiased >> shift) & 1u)) >> shift;
    } else {
        // Subnormal in the target: m * 2^(-14 - mantissa_bits).
        encoded = shift_round_even(mantissa | 0x800000u, 136u - mantissa_bits - exponent);
    }
    return min(encoded, max_finite);
}

fn ufloat_to_f32(w: u32, mantissa_bits: u32) -> f32 {
    let exponent = w >> mantissa_bits;
    let mantissa = w & ((1u << mantissa_bits) - 1u);
    if exponent == 0u {
        // 2^(-14 - mantissa_bits) built from its bits: exact, and a normal f32.
        return f32(mantissa) * bitcast<f32>((113u - mantissa_bits) << 23u);
    }
    if exponent == 31u {
        // Inf/NaN codes are never written; read them as the largest finite value.
        return bitcast<f32>((142u << 23u) | (((1u << mantissa_bits) - 1u) << (23u - mantissa_bits)));
    }
    return bitcast<f32>(((exponent + 112u) << 23u) | (mantissa << (23u - mantissa_bits)));
}

// R11G11B10F: r in bits 0..10, g in 11..21, b in 22..31 (the DXGI layout).
fn encode_r11g11b10f(c: vec3f) -> u32 {
    return ufloat_from_f32(c.x, 6u) | (ufloat_from_f32(c.y, 6u) << 11u) | (ufloat_from_f32(c.z, 5u) << 22u);
}

fn decode_r11g11b10f(w: u32) -> vec3f {
    return vec3f(ufloat_to_f32(w & 0x7ffu, 6u), ufloat_to_f32((w >> 11u) & 0x7ffu, 6u), ufloat_to_f32(w >> 22u, 5u));
}

// RGB9E5 (EXT_texture_shared_exponent: 9-bit mantissas, bias 15, rounding
// half up): r in bits 0..8, g 9..17, b 18..26, the shared_exponent exponent in 27..31.
const RGB9E5_MAX_BITS: u32 = 0x477f8000u; // 65408 = 511 / 512 * 2^16

fn rgb9e5_channel_bits(x: f32) -> u32 {
    let bits = f32_sanitized_bits(x);
    if (bits & F32_SIGN) != 0u || (bits >> 23u) == 0u {
        return 0u;
    }
    return min(bits, RGB9E5_MAX_BITS);
}

// Mantissa of one channel under shared exponent `shared_exponent`: round half up of
// (1.m * 2^(e - 127)) / 2^(shared_exponent - 24).
fn rgb9e5_mantissa(bits: u32, shared_exponent: u32) -> u32 {
    if bits == 0u {
        return 0u;
    }
    let shift = 126u + shared_exponent - (bits >> 23u);
    if shift > 24u {
        return 0u;
    }
    return (((bits & 0x7fffffu) | 0x800000u) + (1u << (shift - 1u))) >> shift;
}

fn encode_rgb9e5(c: vec3f) -> u32 {
    let r = rgb9e5_channel_bits(c.x);
    let g = rgb9e5_channel_bits(c.y);
    let b = rgb9e5_channel_bits(c.z);
    // Positive f32 bit patterns order like their values.
    let largest = max(r, max(g, b));
    if largest == 0u {
        return 0u;
    }
    // floor(log2(largest)) + 1 + bias, at least 0.
    var shared_exponent = max(i32(largest >> 23u) - 127, -16) + 16;
    if rgb9e5_mantissa(largest, u32(shared_exponent)) == 512u {
        shared_exponent = shared_exponent + 1;
    }
    let e = u32(shared_exponent);
    return rgb9e5_mantissa(r, e) | (rgb9e5_mantissa(g, e) << 9u) | (rgb9e5_mantissa(b, e) << 18u) | (e << 27u);
}

fn decode_rgb9e5(w: u32) -> vec3f {
    // 2^(e - 24) is a normal f32 for every e in 0..31: the products are exact.
    let scale = bitcast<f32>(((w >> 27u) + 103u) << 23u);
    return vec3f(f32(w & 0x1ffu), f32((w >> 9u) & 0x1ffu), f32((w >> 18u) & 0x1ffu)) * scale;
}

// Encoding ids, as `Encoding` in src/reference/encode.rs.
const ENCODING_F32: u32 = 0u;
const ENCODING_F16: u32 = 1u;
const ENCODING_R11G11B10F: u32 = 2u;
const ENCODING_RGB9E5: u32 = 3u;

fn encoding_words(encoding: u32) -> u32 {
    switch encoding {
        case 0u: { return 3u; }
        case 1u: { return 2u; }
        default: { return 1u; }
    }
}

// The first encoding_words(encoding) words are meaningful.
fn encode_words(encoding: u32, c: vec3f) -> vec3u {
    switch encoding {
        case 0u: { return encode_f32(c); }
        case 1u: { return vec3u(encode_f16(c), 0u); }
        case 2u: { return vec3u(encode_r11g11b10f(c), 0u, 0u); }
        default: { return vec3u(encode_rgb9e5(c), 0u, 0u); }
    }
}

fn decode_words(encoding: u32, w: vec3u) -> vec3f {
    switch encoding {
        case 0u: { return decode_f32(w); }
        case 1u: { return decode_f16(w.xy); }
        case 2u: { return decode_r11g11b10f(w.x); }
        default: { return decode_rgb9e5(w.x); }
    }
}
// #include "lib/encode.wgsl"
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
// #include "lib/volume.wgsl"

const BUDGET_THREADS: u32 = 256u;
// See the twin (LAMBDA_STEPS).
const LAMBDA_STEPS: u32 = 31u;
// See the twin (SETTLED_WINDOWS).
const SETTLED_WINDOWS: f32 = 3.0;
// See the twin (RAY_GRANULE).
const RAY_GRANULE: u32 = 8u;
// The host's event bit for a switched light (EVENT_SWITCHED in
// src/probe_volume/budget.rs); any bit weighs the probe as new.
const EVENT_SWITCHED: u32 = 2u;
// The trace's threads per workgroup (its WORKGROUP_SIZE; the host passes it).
override TRACE_WORKGROUP_SIZE: u32 = 64u;
// As the host's groups_2d (src/backend.rs).
const MAX_GROUPS_PER_AXIS: u32 = 65535u;

@group(0) @binding(1) var<storage, read_write> ray_data: array<u32>;
@group(0) @binding(17) var<storage, read> probe_data: array<vec4f>;
// Read; where an event touched a probe, its age (w) is set to 0 at the
// end, so that the blend starts its statistics over, and where a switched
// light's did, its irradiance's updates (z) too, so that it warms up.
@group(0) @binding(19) var<storage, read_write> probe_variability: array<vec4f>;
// The caller's factor per probe (1 by default; view distance, frustum).
@group(0) @binding(20) var<storage, read> probe_importance: array<f32>;
// 1 where an event touched the probe since the last update; cleared here.
@group(0) @binding(21) var<storage, read_write> probe_events: array<u32>;
// The trace's workgroups for the rays allocated (x, y, z), read by its
// indirect dispatch: slots never allocated cost no thread.
@group(0) @binding(22) var<storage, read_write> trace_dispatch: array<u32>;

// The probe states that sleeping and waking test for: w of a probe's data
// (binding 17). Host side and twin: src/volume.rs. PROBE_ACTIVE (0.0) is
// declared by the two files that name it, next to this include: declared
// here it would add a constant to blend's translated outputs.

const PROBE_INACTIVE: f32 = 1.0;
const PROBE_REACTIVATED: f32 = 2.0;
// #include "lib/probe_state.wgsl"
// Where each probe's rays lie in the ray buffer. Under a fixed budget probe
// p owns rays_per_probe slots from p * rays_per_probe. Under an adaptive
// budget (volume.ray_budget != 0) the buffer opens with a header that
// budget.wgsl's allocate_rays writes: (first slot, ray count) per probe,
// then (total, 0); the rays follow it, compacted in probe order, so rays
// never allocated are neither dispatched nor stored. The header lives in
// the ray buffer because trace already binds as many storage buffers as
// WebGPU allows (10). The kernel that includes this declares ray_data.
// Twin: src/reference/budget.rs.

fn ray_header_words() -> u32 {
    return select(0u, 2u * (volume_probe_count() + 1u), volume.ray_budget != 0u);
}

// (first slot, count) of `probe`'s rays.
fn probe_ray_span(probe: u32) -> vec2u {
    if volume.ray_budget == 0u {
        return vec2u(probe * volume.rays_per_probe, volume.rays_per_probe);
    }
    return vec2u(ray_data[2u * probe], ray_data[2u * probe + 1u]);
}

// The first word of ray slot `slot`, slots of `stride` words.
fn ray_slot_word(slot: u32, stride: u32) -> u32 {
    return ray_header_words() + slot * stride;
}

// The rays a probe gets on average under an adaptive budget: the budget
// over the probes, at most rays_per_probe (a budget past every ray leaves
// each probe its full count). The integer division goes first, so a budget
// that divides evenly reads exactly on every device.
fn mean_budget_rays() -> f32 {
    let probes = max(volume_probe_count(), 1u);
    let whole = volume.ray_budget / probes;
    if whole >= volume.rays_per_probe {
        return f32(volume.rays_per_probe);
    }
    return f32(whole) + f32(volume.ray_budget % probes) / f32(probes);
}

// A probe's rotated rays (its `count` less the fixed ones, at least 0) and
// the budget's mean of them, as (n, m): only the rotated rays blend.
fn rotated_rays_and_mean(count: u32) -> vec2f {
    let fixed = f32(volume.fixed_rays);
    return vec2f(max(f32(count) - fixed, 0.0), mean_budget_rays() - fixed);
}

// n / m: the updates' worth a probe's `count` rays carry (1 without a
// budget or a mean).
fn rays_over_mean(count: u32) -> f32 {
    let rays = rotated_rays_and_mean(count);
    if volume.ray_budget == 0u || rays.y <= 0.0 {
        return 1.0;
    }
    return rays.x / rays.y;
}

// Under an adaptive budget a probe with `count` rays blends its count -
// fixed rotated ones with hysteresis h^((count - fixed) / (mean - fixed)),
// mean the budget's rays per probe: as if a probe at the mean spread its
// rays over more or fewer updates, so every probe keeps the noise of a
// fixed budget of the mean at h, a probe with fewer rays moves less per
// update and one with more moves more (kernels/README.md, "Adaptive ray
// budgets"). A fixed budget blends at h.
fn hysteresis_for_rays(h: f32, count: u32) -> f32 {
    let rays = rotated_rays_and_mean(count);
    if volume.ray_budget == 0u || h <= 0.0 || rays.y <= 0.0 || rays.x == rays.y {
        return h;
    }
    return exp2(log2(h) * rays.x / rays.y);
}

// Under a budget, whether a probe whose statistics are `age` updates old
// rests (budget.wgsl's probe_need, for a probe no event touched this
// update: an event has set its age to 0 by the time the blend reads it).
fn probe_at_rest(age: f32) -> bool {
    return volume.ray_budget != 0u && age > 0.0 && age * (1.0 - volume.hysteresis) >= volume.rest_after_windows;
}
// #include "lib/ray_span.wgsl"

var<workgroup> lane_rays: array<u32, BUDGET_THREADS>;

struct ProbeNeed {
    floor: u32,
    weight: f32,
}

// Finite and positive, else 0.
fn usable(x: f32) -> f32 {
    return select(0.0, x, f32_is_finite(x) && x > 0.0);
}

fn probe_need(probe: u32) -> ProbeNeed {
    let full = volume.rays_per_probe;
    let fixed = min(volume.fixed_rays, full);
    // A wrapped probe is traced as awake whatever its old state; an event
    // does not wake a sleeping probe (trace would skip its rotated rays).
    let restarted = volume_probe_restarted(probe);
    if !restarted && probe_data[probe].w == PROBE_INACTIVE {
        // Sleeping probes trace only the fixed rays that may wake them.
        return ProbeNeed(fixed, 0.0);
    }
    let young = restarted || probe_events[probe] != 0u;
    var stats = probe_variability[probe];
    if young {
        stats = vec4f(0.0);
    }
    let age = max(stats.w, 0.0);
    // Statistics younger than SETTLED_WINDOWS of the blend's window
    // (1 / (1 - h) updates) measure a trend, not a variability: probes an
    // event touched together share evenly until it has passed.
    // The age in blend windows: the age term fades over them too.
    let windows = age * (1.0 - volume.hysteresis);
    let settled = windows >= SETTLED_WINDOWS;
    // The coefficient of variation (the twin's coefficient_of_variation).
    let cv = select(0.0, sqrt(stats.y) / stats.x, stats.x > 1e-30);
    let variability = select(0.0, usable(cv), settled);
    // A probe untouched for rest_after_windows traces only its floor: in a
    // still scene the blend's rule keeps its noise with fewer rays.
    let at_rest = !young && probe_at_rest(age);
    let weight = usable(probe_importance[probe]) * (variability + volume.age_priority / (1.0 + windows));
    return ProbeNeed(min(fixed + volume.min_rotated_rays, full), select(usable(weight), 0.0, at_rest));
}

// lambda * weight granules rounded down, at most the probe's full rays
// less its floor: only a product and a floor, so every device rounds it
// alike.
fn probe_share(need: ProbeNeed, lambda: f32) -> u32 {
    if need.weight == 0.0 {
        return 0u;
    }
    let cap = volume.rays_per_probe - need.floor;
    let granules = min(floor(lambda * need.weight), f32(cap / RAY_GRANULE + 1u));
    return min(RAY_GRANULE * u32(granules), cap);
}

// The workgroup's sum of each lane's `rays`: lanes halve until lane 0
// holds it. Called in uniform control flow.
fn workgroup_sum(lane: u32, rays: u32) -> u32 {
    lane_rays[lane] = rays;
    workgroupBarrier();
    for (var stride = BUDGET_THREADS / 2u; stride > 0u; stride = stride / 2u) {
        if lane < stride {
            lane_rays[lane] = lane_rays[lane] + lane_rays[lane + stride];
        }
        workgroupBarrier();
    }
    let sum = lane_rays[0];
    workgroupBarrier();
    return sum;
}

// Each lane's inclusive prefix of `value` over the lanes (Hillis-Steele)
// in x, the workgroup's total in y. Called in uniform control flow.
fn workgroup_scan(lane: u32, value: u32) -> vec2u {
    lane_rays[lane] = value;
    workgroupBarrier();
    for (var offset = 1u; offset < BUDGET_THREADS; offset = offset * 2u) {
        var add = 0u;
        if lane >= offset {
            add = lane_rays[lane - offset];
        }
        workgroupBarrier();
        lane_rays[lane] = lane_rays[lane] + add;
        workgroupBarrier();
    }
    let scan = vec2u(lane_rays[lane], lane_rays[BUDGET_THREADS - 1u]);
    workgroupBarrier();
    return scan;
}

@compute @workgroup_size(BUDGET_THREADS)
fn allocate_rays(@builtin(local_invocation_index) lane: u32) {
    let probes = volume_probe_count();
    if 2u * probes + 2u > arrayLength(&ray_data) || probes > arrayLength(&probe_data)
        || probes > arrayLength(&probe_variability) || probes > arrayLength(&probe_importance)
        || probes > arrayLength(&probe_events) {
        return;
    }
    var floors = 0u;
    for (var p = lane; p < probes; p = p + BUDGET_THREADS) {
        floors = floors + probe_need(p).floor;
    }
    let floor_total = workgroup_sum(lane, floors);
    let spare = select(0u, volume.ray_budget - floor_total, volume.ray_budget > floor_total);
    // lambda's bits: 0 up to +inf's; what lo's shares spend.
    var lo = 0u;
    var hi = 0x7f800000u;
    var spent_lo = 0u;
    for (var step = 0u; step < LAMBDA_STEPS; step = step + 1u) {
        let mid = lo + (hi - lo) / 2u;
        var spent = 0u;
        for (var p = lane; p < probes; p = p + BUDGET_THREADS) {
            spent = spent + probe_share(probe_need(p), bitcast<f32>(mid));
        }
        let sum = workgroup_sum(lane, spent);
        if sum <= spare {
            lo = mid;
            spent_lo = sum;
        } else {
            hi = mid;
        }
    }
    let left = spare - min(spent_lo, spare);
    // Counts in chunks of one probe per lane, each chunk scanned in place,
    // offset by the chunks before it: first the steps the next lambda
    // would add (a probe takes its step while the steps up to its own fit
    // in what is left), then the counts.
    var base = 0u;
    var steps_before = 0u;
    for (var start = 0u; start < probes; start = start + BUDGET_THREADS) {
        let p = start + lane;
        var count = 0u;
        var step = 0u;
        if p < probes {
            let need = probe_need(p);
            let share = probe_share(need, bitcast<f32>(lo));
            count = need.floor + share;
            step = probe_share(need, bitcast<f32>(hi)) - share;
        }
        let steps = workgroup_scan(lane, step);
        if steps_before + steps.x <= left {
            count = count + step;
        }
        steps_before = steps_before + steps.y;
        let counts = workgroup_scan(lane, count);
        if p < probes {
            ray_data[2u * p] = base + counts.x - count;
            ray_data[2u * p + 1u] = count;
        }
        base = base + counts.y;
    }
    if lane == 0u {
        ray_data[2u * probes] = base;
        ray_data[2u * probes + 1u] = 0u;
        let w = max(TRACE_WORKGROUP_SIZE, 1u);
        let groups = max(base / w + select(0u, 1u, base % w != 0u), 1u);
        var grid = vec3u(groups, 1u, 1u);
        if groups > MAX_GROUPS_PER_AXIS {
            let rows = groups / MAX_GROUPS_PER_AXIS + select(0u, 1u, groups % MAX_GROUPS_PER_AXIS != 0u);
            grid = vec3u(MAX_GROUPS_PER_AXIS, rows, 1u);
        }
        if arrayLength(&trace_dispatch) >= 3u {
            trace_dispatch[0] = grid.x;
            trace_dispatch[1] = grid.y;
            trace_dispatch[2] = grid.z;
        }
    }
    // Every read of the events and statistics is done: consume the events.
    // Any event sets the statistics' age (w) to 0, so the blend starts them
    // over; a switched light (bit 2) also sets the irradiance's updates (z)
    // to 0, so it warms up from there.
    workgroupBarrier();
    for (var p = lane; p < probes; p = p + BUDGET_THREADS) {
        if probe_events[p] != 0u {
            probe_variability[p].w = 0.0;
        }
        if (probe_events[p] & EVENT_SWITCHED) != 0u {
            probe_variability[p].z = 0.0;
        }
        probe_events[p] = 0u;
    }
}
