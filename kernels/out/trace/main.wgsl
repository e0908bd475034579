// The probe trace kernel: one thread per (probe, ray). Each ray writes its
// radiance (in volume.ray_encoding) and its signed hit distance.
//
// Thread order (COHERENT_RAYS): every probe shares the update's rotation,
// so ray i points the same way from every probe. With COHERENT_RAYS = 1
// consecutive threads take ray i of consecutive probes (x fastest), so a
// SIMD group walks one direction from a row of neighbours; 0, the
// default, is probe-major (thread = probe * rays + ray): on lavapipe the
// coherent order measured 0.94-1.03x, no gain (kernels/README.md). Either way
// the ray buffer stays probe-major (blend and probes.wgsl read a probe's
// rays contiguously) and a ray's seed is its probe-major index, so both
// orders write the same words.
//
// Under an adaptive budget (lib/ray_span.wgsl) thread t traces slot t of
// the compacted buffer: the probe whose span holds t, found by bisection,
// so a dispatch of the budget's threads is all the trace costs.
// Twin: src/reference/trace.rs. Conformance: tests/src/cases/trace.rs.
// Spherical Fibonacci ray directions. Twin: src/reference/sfib.rs.
//
// Ray i of n: phi = 2 pi frac(i (sqrt5 - 1) / 2), cos(theta) = 1 - (2i + 1) / n.
// The fraction comes from integer arithmetic (the golden ratio in 0.32 fixed
// point) and sin/cos from our own polynomial, because Vulkan only promises
// 2^-11 absolute error for the driver's sin/cos. Valid for n <= 2^22.

const SFIB_GOLDEN_Q32: u32 = 0x9e3779b9u; // round(2^32 (sqrt5 - 1) / 2)
const SFIB_HALF_PI: f32 = 1.5707963267948966;
const SFIB_SQRT_HALF: f32 = 0.7071067811865476;

// (cos, sin) of 2 pi t for t = turns / 2^24, turns < 2^24.
fn sfib_cos_sin_turns(turns: u32) -> vec2f {
    let quadrant = turns >> 22u;
    let f = f32(turns & 0x3fffffu) * 0x1p-22f;
    // x in [-pi/4, pi/4): Taylor to x^9 / x^10 is below 2e-9 there.
    let x = (f - 0.5) * SFIB_HALF_PI;
    let x2 = x * x;
    let s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0)))));
    let c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0)))));
    // Angle within the quadrant is x + pi/4.
    let cos_a = (c - s) * SFIB_SQRT_HALF;
    let sin_a = (s + c) * SFIB_SQRT_HALF;
    switch quadrant {
        case 0u: { return vec2f(cos_a, sin_a); }
        case 1u: { return vec2f(-sin_a, cos_a); }
        case 2u: { return vec2f(-cos_a, -sin_a); }
        default: { return vec2f(sin_a, -cos_a); }
    }
}

// Unrotated direction i of an n-direction set, z up.
fn sfib_direction(i: u32, n: u32) -> vec3f {
    let turns = (i * SFIB_GOLDEN_Q32) >> 8u;
    let cs = sfib_cos_sin_turns(turns);
    let nf = f32(n);
    let cos_theta = f32(i32(n) - 2 * i32(i) - 1) / nf;
    // sin^2 = (2i + 1)(2n - 2i - 1) / n^2, free of the cancellation in 1 - cos^2.
    let sin_theta = sqrt(f32(2u * i + 1u) * f32(2u * n - 2u * i - 1u)) / nf;
    return vec3f(cs.x * sin_theta, cs.y * sin_theta, cos_theta);
}

// Ray i of a probe's n rays: the first `fixed` rays are their own unrotated
// Fibonacci set (relocation and classification read them every update), the
// other n - fixed a Fibonacci set turned by this update's rotation.
fn probe_ray_direction(i: u32, n: u32, fixed: u32, rotation: mat3x3f) -> vec3f {
    let fixed_count = min(fixed, n);
    if i < fixed_count {
        return sfib_direction(i, fixed_count);
    }
    return rotation * sfib_direction(i - fixed_count, n - fixed_count);
}
// #include "lib/sfib.wgsl"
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
// Two-level BVH traversal: a top level over instances, a bottom level per
// mesh, and a watertight ray-triangle test. Twin: src/reference/bvh.rs;
// host build and layout: src/bvh.rs.
//
// The scene buffers are bound by this module at fixed bindings 7..10 of
// group 0, so every kernel that includes it sees the same scene.

struct BvhNode {
    lo: vec3f,
    // Interior: index of the first child (the second follows it).
    // Leaf: index of the first primitive.
    left_or_first: u32,
    hi: vec3f,
    // 0 for an interior node, else the primitive count of the leaf.
    count: u32,
}

struct BvhTriangle {
    v0: vec3f,
    material: u32,
    v1: vec3f,
    // Index of the triangle in its mesh before the build reordered them.
    source: u32,
    v2: vec3f,
    mesh: u32,
}

struct BvhInstance {
    // Rows of the world-to-object 3x4 transform.
    world_to_object: array<vec4f, 3>,
    blas_root: u32,
    source: u32,
    pad0: u32,
    pad1: u32,
}

struct BvhParams {
    tlas_root: u32,
    instance_count: u32,
    pad0: u32,
    pad1: u32,
}

@group(0) @binding(7) var<uniform> bvh_params: BvhParams;
@group(0) @binding(8) var<storage, read> bvh_nodes: array<BvhNode>;
@group(0) @binding(9) var<storage, read> bvh_triangles: array<BvhTriangle>;
@group(0) @binding(10) var<storage, read> bvh_instances: array<BvhInstance>;

const BVH_NO_HIT: u32 = 0xffffffffu;
const BVH_STACK: u32 = 64u;
// The walk, each visiting the same nodes in the same order (so the same
// hits): 2, the default, bvh_trace_leaves (measured fastest on lavapipe);
// 1 entry distances on the stacks (bvh_trace_entry) and 0 one node a pass,
// for the benchmark.
override BVH_TRAVERSAL: u32 = 2u;

struct Hit {
    t: f32,
    // Index into bvh_triangles, or BVH_NO_HIT.
    triangle: u32,
    // Barycentric weights of v1 and v2.
    u: f32,
    v: f32,
    front: bool,
    instance: u32,
}

// Zero direction components become +-1e-30 so the slab test never meets
// 0 * Inf; 1e30 times any coordinate we accept stays finite.
fn bvh_safe_direction(d: vec3f) -> vec3f {
    let tiny = select(vec3f(-1e-30), vec3f(1e-30), d >= vec3f(0.0));
    return select(d, tiny, abs(d) < vec3f(1e-30));
}

// Entry distance (>= 0) of the ray into the box within t_max, or -1 on a miss.
fn bvh_slab(lo: vec3f, hi: vec3f, origin: vec3f, inv_dir: vec3f, t_max: f32) -> f32 {
    let t0 = (lo - origin) * inv_dir;
    let t1 = (hi - origin) * inv_dir;
    let near = min(t0, t1);
    let far = max(t0, t1);
    let enter = max(max(near.x, near.y), max(near.z, 0.0));
    let exit = min(min(far.x, far.y), min(far.z, t_max));
    return select(-1.0, enter, enter <= exit);
}

// Per-ray constants of the watertight test (Woop, Benthin, Wald 2013).
struct Shear {
    kx: u32,
    ky: u32,
    kz: u32,
    s: vec3f,
}

fn bvh_shear(d: vec3f) -> Shear {
    let a = abs(d);
    var kz = 2u;
    if a.x > a.y && a.x > a.z {
        kz = 0u;
    } else if a.y > a.z {
        kz = 1u;
    }
    var kx = (kz + 1u) % 3u;
    var ky = (kx + 1u) % 3u;
    if d[kz] < 0.0 {
        let swap = kx;
        kx = ky;
        ky = swap;
    }
    return Shear(kx, ky, kz, vec3f(d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]));
}

// px*qy - py*qx, evaluated in one canonical vertex order so that the two
// triangles sharing an edge get exactly opposite values even when the
// compiler fuses a product into an fma: that is what keeps shared edges
// watertight.
fn bvh_edge(p: vec2f, q: vec2f) -> f32 {
    if p.x < q.x || (p.x == q.x && p.y < q.y) {
        return p.x * q.y - p.y * q.x;
    }
    return -(q.x * p.y - q.y * p.x);
}

// Returns (t, b1, b2, det) with 0 < t < t_max on a hit, t = -1 on a miss.
fn bvh_triangle(v0: vec3f, v1: vec3f, v2: vec3f, origin: vec3f, sh: Shear, t_max: f32) -> vec4f {
    let a = v0 - origin;
    let b = v1 - origin;
    let c = v2 - origin;
    let a2 = vec2f(a[sh.kx] - sh.s.x * a[sh.kz], a[sh.ky] - sh.s.y * a[sh.kz]);
    let b2 = vec2f(b[sh.kx] - sh.s.x * b[sh.kz], b[sh.ky] - sh.s.y * b[sh.kz]);
    let c2 = vec2f(c[sh.kx] - sh.s.x * c[sh.kz], c[sh.ky] - sh.s.y * c[sh.kz]);
    let u = bvh_edge(c2, b2);
    let v = bvh_edge(a2, c2);
    let w = bvh_edge(b2, a2);
    let miss = vec4f(-1.0, 0.0, 0.0, 0.0);
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return miss;
    }
    let det = u + v + w;
    if det == 0.0 {
        return miss;
    }
    let t_scaled = u * (sh.s.z * a[sh.kz]) + v * (sh.s.z * b[sh.kz]) + w * (sh.s.z * c[sh.kz]);
    let t = t_scaled / det;
    if !(t > 0.0 && t < t_max) {
        return miss;
    }
    return vec4f(t, v / det, w / det, det);
}

// Children to push (far first, so the near one pops next), skipping the
// ones the ray misses: (first, second, how many).
fn bvh_push_order(left: u32, t_left: f32, t_right: f32) -> vec3u {
    let hit_left = t_left >= 0.0;
    let hit_right = t_right >= 0.0;
    if hit_left && hit_right {
        if t_left <= t_right {
            return vec3u(left + 1u, left, 2u);
        }
        return vec3u(left, left + 1u, 2u);
    }
    if hit_left {
        return vec3u(left, 0u, 1u);
    }
    if hit_right {
        return vec3u(left + 1u, 0u, 1u);
    }
    return vec3u(0u, 0u, 0u);
}

fn bvh_transform(m: array<vec4f, 3>, p: vec3f, w: f32) -> vec3f {
    let h = vec4f(p, w);
    return vec3f(dot(m[0], h), dot(m[1], h), dot(m[2], h));
}

// A bottom-level leaf's triangles in order (both walks, and the twin's
// leaf_triangles): the nearest hit below hit.t, or with `any_hit` the first.
// Any-hit walks return as soon as a hit exists, so one that enters a leaf
// has none yet and stops when the result has a triangle.
fn bvh_leaf_triangles(leaf: BvhNode, o: vec3f, d: vec3f, sh: Shear, instance_index: u32, hit_in: Hit, any_hit: bool) -> Hit {
    var hit = hit_in;
    for (var j = 0u; j < leaf.count; j = j + 1u) {
        let index = leaf.left_or_first + j;
        let tri = bvh_triangles[index];
        let r = bvh_triangle(tri.v0, tri.v1, tri.v2, o, sh, hit.t);
        if r.x > 0.0 {
            let normal = cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
            hit = Hit(r.x, index, r.y, r.z, dot(normal, d) < 0.0, instance_index);
            if any_hit {
                return hit;
            }
        }
    }
    return hit;
}

// A ray in an instance's object space, with its per-ray constants.
struct InstanceRay {
    o: vec3f,
    d: vec3f,
    inv: vec3f,
    sh: Shear,
}

fn bvh_instance_ray(instance: BvhInstance, origin: vec3f, direction: vec3f) -> InstanceRay {
    let o = bvh_transform(instance.world_to_object, origin, 1.0);
    let d = bvh_transform(instance.world_to_object, direction, 0.0);
    return InstanceRay(o, d, 1.0 / bvh_safe_direction(d), bvh_shear(bvh_safe_direction(d)));
}

// Interior node n's children that the ray (o, inv) meets below t_max onto
// the stack, the nearer on top (walks 0 and 2).
fn bvh_push_children(n: BvhNode, o: vec3f, inv: vec3f, t_max: f32,
                     stack: ptr<function, array<u32, BVH_STACK>>, size: ptr<function, u32>) {
    let left = bvh_nodes[n.left_or_first];
    let right = bvh_nodes[n.left_or_first + 1u];
    let tl = bvh_slab(left.lo, left.hi, o, inv, t_max);
    let tr = bvh_slab(right.lo, right.hi, o, inv, t_max);
    let order = bvh_push_order(n.left_or_first, tl, tr);
    for (var s = 0u; s < order.z && *size < BVH_STACK; s = s + 1u) {
        (*stack)[*size] = order[s];
        *size = *size + 1u;
    }
}

// Closest hit along origin + t * direction for 0 < t < t_max (direction
// need not be unit length; t is in its units). With `any_hit`, returns the
// first hit found instead (for shadow rays). BVH_TRAVERSAL picks the walk;
// walk 0, below, pops one node a pass, pushes both children (far first)
// and slab-tests every popped node again.
fn bvh_trace(origin: vec3f, direction: vec3f, t_max_in: f32, any_hit: bool) -> Hit {
    if BVH_TRAVERSAL == 1u {
        return bvh_trace_entry(origin, direction, t_max_in, any_hit);
    }
    if BVH_TRAVERSAL == 2u {
        return bvh_trace_leaves(origin, direction, t_max_in, any_hit);
    }
    var hit = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    if bvh_params.instance_count == 0u {
        return hit;
    }
    let world_inv = 1.0 / bvh_safe_direction(direction);
    var top_stack: array<u32, BVH_STACK>;
    top_stack[0] = bvh_params.tlas_root;
    var top = 1u;
    while top > 0u {
        top = top - 1u;
        let node = bvh_nodes[top_stack[top]];
        if bvh_slab(node.lo, node.hi, origin, world_inv, hit.t) < 0.0 {
            continue;
        }
        if node.count == 0u {
            bvh_push_children(node, origin, world_inv, hit.t, &top_stack, &top);
            continue;
        }
        for (var k = 0u; k < node.count; k = k + 1u) {
            let instance_index = node.left_or_first + k;
            let instance = bvh_instances[instance_index];
            let r = bvh_instance_ray(instance, origin, direction);
            var stack: array<u32, BVH_STACK>;
            var size = 1u;
            stack[0] = instance.blas_root;
            while size > 0u {
                size = size - 1u;
                let n = bvh_nodes[stack[size]];
                if bvh_slab(n.lo, n.hi, r.o, r.inv, hit.t) < 0.0 {
                    continue;
                }
                if n.count == 0u {
                    bvh_push_children(n, r.o, r.inv, hit.t, &stack, &size);
                    continue;
                }
                hit = bvh_leaf_triangles(n, r.o, r.d, r.sh, instance_index, hit, any_hit);
                if any_hit && hit.triangle != BVH_NO_HIT {
                    return hit;
                }
            }
        }
    }
    return hit;
}

// BVH_TRAVERSAL = 2: bvh_trace's walk, node for node, with the leaves
// gathered: an inner loop pops interior nodes until this lane pops a leaf
// its ray meets, and only then are triangles tested. Under lavapipe's
// masked SIMD an iteration pays for both an interior node's and a leaf's
// code whenever any lane needs either; here the lanes meet at the leaf
// test (Aila and Laine's while-while order).
fn bvh_trace_leaves(origin: vec3f, direction: vec3f, t_max_in: f32, any_hit: bool) -> Hit {
    var hit = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    if bvh_params.instance_count == 0u {
        return hit;
    }
    let world_inv = 1.0 / bvh_safe_direction(direction);
    var top_stack: array<u32, BVH_STACK>;
    top_stack[0] = bvh_params.tlas_root;
    var top = 1u;
    while top > 0u {
        var instances: BvhNode;
        var found_instances = false;
        while top > 0u {
            top = top - 1u;
            let node = bvh_nodes[top_stack[top]];
            if bvh_slab(node.lo, node.hi, origin, world_inv, hit.t) < 0.0 {
                continue;
            }
            if node.count != 0u {
                instances = node;
                found_instances = true;
                break;
            }
            bvh_push_children(node, origin, world_inv, hit.t, &top_stack, &top);
        }
        if !found_instances {
            continue;
        }
        for (var k = 0u; k < instances.count; k = k + 1u) {
            let instance_index = instances.left_or_first + k;
            let instance = bvh_instances[instance_index];
            let r = bvh_instance_ray(instance, origin, direction);
            var stack: array<u32, BVH_STACK>;
            var size = 1u;
            stack[0] = instance.blas_root;
            while size > 0u {
                var leaf: BvhNode;
                var found_leaf = false;
                while size > 0u {
                    size = size - 1u;
                    let n = bvh_nodes[stack[size]];
                    if bvh_slab(n.lo, n.hi, r.o, r.inv, hit.t) < 0.0 {
                        continue;
                    }
                    if n.count != 0u {
                        leaf = n;
                        found_leaf = true;
                        break;
                    }
                    bvh_push_children(n, r.o, r.inv, hit.t, &stack, &size);
                }
                if found_leaf {
                    hit = bvh_leaf_triangles(leaf, r.o, r.d, r.sh, instance_index, hit, any_hit);
                    if any_hit && hit.triangle != BVH_NO_HIT {
                        return hit;
                    }
                }
            }
        }
    }
    return hit;
}

// BVH_TRAVERSAL = 1: the same walk with entry distances on the stacks.
// At an interior node both children are slab-tested; the walk goes on into
// the nearer (the left one on a tie) and pushes the farther with its entry
// distance. A popped node is skipped when that distance exceeds the hit
// found since, the same test bvh_trace_retest makes by slab-testing it
// again (its entry stayed below its exit), so both visit the same nodes in
// the same order and return the same hit: this one loads and tests each
// child once. Stack entries: (node, entry distance bits).
// It loads and tests fewer nodes but measured slower on lavapipe (0.67x
// the trace on cornell, 0.82-0.88x on the maze: its stacks of vec2u cost
// more than the tests saved), so it is not the default.
fn bvh_trace_entry(origin: vec3f, direction: vec3f, t_max_in: f32, any_hit: bool) -> Hit {
    var hit = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    if bvh_params.instance_count == 0u {
        return hit;
    }
    let world_inv = 1.0 / bvh_safe_direction(direction);
    var top_stack: array<vec2u, BVH_STACK>;
    var top = 0u;
    var node = bvh_nodes[bvh_params.tlas_root];
    var live = bvh_slab(node.lo, node.hi, origin, world_inv, hit.t) >= 0.0;
    while live {
        if node.count == 0u {
            let first = node.left_or_first;
            let left = bvh_nodes[first];
            let right = bvh_nodes[first + 1u];
            let tl = bvh_slab(left.lo, left.hi, origin, world_inv, hit.t);
            let tr = bvh_slab(right.lo, right.hi, origin, world_inv, hit.t);
            if tl >= 0.0 && tr >= 0.0 {
                var far = vec2u(first + 1u, bitcast<u32>(tr));
                node = left;
                if tl > tr {
                    far = vec2u(first, bitcast<u32>(tl));
                    node = right;
                }
                if top < BVH_STACK {
                    top_stack[top] = far;
                    top = top + 1u;
                }
                continue;
            }
            if tl >= 0.0 {
                node = left;
                continue;
            }
            if tr >= 0.0 {
                node = right;
                continue;
            }
        } else {
            for (var k = 0u; k < node.count; k = k + 1u) {
                let instance_index = node.left_or_first + k;
                let instance = bvh_instances[instance_index];
                let r = bvh_instance_ray(instance, origin, direction);
                let o = r.o;
                let d = r.d;
                let inv = r.inv;
                let sh = r.sh;
                var stack: array<vec2u, BVH_STACK>;
                var size = 0u;
                var n = bvh_nodes[instance.blas_root];
                var inside = bvh_slab(n.lo, n.hi, o, inv, hit.t) >= 0.0;
                while inside {
                    if n.count == 0u {
                        let first = n.left_or_first;
                        let left = bvh_nodes[first];
                        let right = bvh_nodes[first + 1u];
                        let tl = bvh_slab(left.lo, left.hi, o, inv, hit.t);
                        let tr = bvh_slab(right.lo, right.hi, o, inv, hit.t);
                        if tl >= 0.0 && tr >= 0.0 {
                            var far = vec2u(first + 1u, bitcast<u32>(tr));
                            n = left;
                            if tl > tr {
                                far = vec2u(first, bitcast<u32>(tl));
                                n = right;
                            }
                            if size < BVH_STACK {
                                stack[size] = far;
                                size = size + 1u;
                            }
                            continue;
                        }
                        if tl >= 0.0 {
                            n = left;
                            continue;
                        }
                        if tr >= 0.0 {
                            n = right;
                            continue;
                        }
                    } else {
                        hit = bvh_leaf_triangles(n, o, d, sh, instance_index, hit, any_hit);
                        if any_hit && hit.triangle != BVH_NO_HIT {
                            return hit;
                        }
                    }
                    inside = false;
                    while size > 0u {
                        size = size - 1u;
                        if bitcast<f32>(stack[size].y) <= hit.t {
                            n = bvh_nodes[stack[size].x];
                            inside = true;
                            break;
                        }
                    }
                }
            }
        }
        live = false;
        while top > 0u {
            top = top - 1u;
            if bitcast<f32>(top_stack[top].y) <= hit.t {
                node = bvh_nodes[top_stack[top].x];
                live = true;
                break;
            }
        }
    }
    return hit;
}

// World-space geometric normal of a hit triangle, unit length, facing
// against the ray when the hit is a front face.
fn bvh_hit_normal(hit: Hit) -> vec3f {
    let tri = bvh_triangles[hit.triangle];
    let m = bvh_instances[hit.instance].world_to_object;
    let n = cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
    // Normals transform by the transpose of the world-to-object matrix.
    let world = vec3f(m[0].x * n.x + m[1].x * n.y + m[2].x * n.z,
                      m[0].y * n.x + m[1].y * n.y + m[2].y * n.z,
                      m[0].z * n.x + m[1].z * n.y + m[2].z * n.z);
    return normalize(world);
}
// #include "lib/bvh.wgsl"
// #include "lib/float.wgsl"

// Octahedral map between unit directions and the square [-1, 1]^2: +z maps
// to the centre, the equator to the diamond |u| + |v| = 1, and the lower
// hemisphere is folded onto the four corners. Twin: src/reference/octahedral.rs.

fn oct_sign_not_zero(v: vec2f) -> vec2f {
    return select(vec2f(-1.0), vec2f(1.0), v >= vec2f(0.0));
}

// Any nonzero finite vector is accepted (it need not be normalized). Zero,
// subnormal-only and non-finite input map to the centre (+z), never NaN.
fn oct_encode(direction: vec3f) -> vec2f {
    var d = f32_flush_subnormal3(direction);
    if !f32_all_finite3(d) {
        return vec2f(0.0);
    }
    var l1 = abs(d.x) + abs(d.y) + abs(d.z);
    if l1 == 0.0 {
        return vec2f(0.0);
    }
    if !f32_is_finite(l1) {
        // The L1 norm overflowed: an exact power-of-two scale keeps the ratios.
        d = d * 0x1p-64f;
        l1 = abs(d.x) + abs(d.y) + abs(d.z);
    }
    let p = d.xy / l1;
    if d.z < 0.0 {
        return (vec2f(1.0) - abs(p.yx)) * oct_sign_not_zero(p);
    }
    return p;
}

// uv is clamped to [-1, 1]^2; a non-finite uv decodes to +z.
fn oct_decode(uv_in: vec2f) -> vec3f {
    let finite = f32_is_finite(uv_in.x) && f32_is_finite(uv_in.y);
    let uv = select(vec2f(0.0), clamp(uv_in, vec2f(-1.0), vec2f(1.0)), finite);
    var d = vec3f(uv, 1.0 - abs(uv.x) - abs(uv.y));
    if d.z < 0.0 {
        d = vec3f((vec2f(1.0) - abs(d.yx)) * oct_sign_not_zero(d.xy), d.z);
    }
    return normalize(d);
}

// Centre of interior texel `texel` of a resolution x resolution map, in uv.
fn oct_texel_uv(texel: vec2u, resolution: u32) -> vec2f {
    return vec2f(2u * texel + 1u) / f32(resolution) - vec2f(1.0);
}

fn oct_texel_direction(texel: vec2u, resolution: u32) -> vec3f {
    return oct_decode(oct_texel_uv(texel, resolution));
}
// #include "lib/octahedral.wgsl"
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

// The sampling function: irradiance at a surface point from the 8 probes of
// the cell around it, with visibility. A user's shader imports this file
// (see kernels/README.md) and binds the volume at bindings 14..17.
// Twin: src/reference/irradiance.rs.

@group(0) @binding(15) var<storage, read> irradiance_atlas: array<u32>;
@group(0) @binding(16) var<storage, read> distance_atlas: array<u32>;
// Per probe (by storage slot): xyz the relocation offset from its grid
// place (metres), w its state: PROBE_ACTIVE, PROBE_INACTIVE (classified as
// inside geometry or seeing nothing: skipped) or PROBE_REACTIVATED (active
// again this update: its maps restart).
@group(0) @binding(17) var<storage, read> probe_data: array<vec4f>;

const PROBE_ACTIVE: f32 = 0.0;
// 0 reads every corner probe even at zero weight (the sampling before the
// skip, for the benchmark); the result is the same.
override DDGI_SKIP_ZERO_WEIGHT: u32 = 1u;
// The probe states that sleeping and waking test for: w of a probe's data
// (binding 17). Host side and twin: src/volume.rs. PROBE_ACTIVE (0.0) is
// declared by the two files that name it, next to this include: declared
// here it would add a constant to blend's translated outputs.

const PROBE_INACTIVE: f32 = 1.0;
const PROBE_REACTIVATED: f32 = 2.0;
// #include "lib/probe_state.wgsl"

fn ddgi_probe_active(probe: u32) -> bool {
    return probe_data[probe].w != PROBE_INACTIVE;
}

// Where the probe in storage slot `probe` stands: its grid place plus its
// relocation offset.
fn ddgi_probe_position(probe: u32) -> vec3f {
    return volume_probe_position(probe) + probe_data[probe].xyz;
}

fn read_irradiance_texel(probe: u32, t: vec2u) -> vec3f {
    let words = encoding_words(volume.irradiance_encoding);
    let base = atlas_texel(probe, volume.irradiance_res, t) * words;
    var w = vec3u(0u);
    for (var k = 0u; k < words; k = k + 1u) {
        w[k] = irradiance_atlas[base + k];
    }
    return decode_words(volume.irradiance_encoding, w);
}

fn read_distance_texel(probe: u32, t: vec2u) -> vec2f {
    let words = distance_words(volume.distance_encoding);
    let base = atlas_texel(probe, volume.distance_res, t) * words;
    if words == 2u {
        return vec2f(bitcast<f32>(distance_atlas[base]), bitcast<f32>(distance_atlas[base + 1u]));
    }
    return unpack2x16float(distance_atlas[base]);
}

// Texel-space position (in [1, res + 1) of the tile, border included) of
// direction d: bilinear taps at floor and floor + 1 stay inside the tile.
fn tile_position(d: vec3f, res: u32) -> vec2f {
    let uv = oct_encode(d);
    return clamp((uv * 0.5 + 0.5) * f32(res), vec2f(0.0), vec2f(f32(res))) + vec2f(0.5);
}

fn bilinear_irradiance(probe: u32, d: vec3f) -> vec3f {
    let p = tile_position(d, volume.irradiance_res);
    let i = vec2u(floor(p));
    let f = p - floor(p);
    let a = read_irradiance_texel(probe, i);
    let b = read_irradiance_texel(probe, i + vec2u(1u, 0u));
    let c = read_irradiance_texel(probe, i + vec2u(0u, 1u));
    let e = read_irradiance_texel(probe, i + vec2u(1u, 1u));
    return mix(mix(a, b, f.x), mix(c, e, f.x), f.y);
}

fn bilinear_distance(probe: u32, d: vec3f) -> vec2f {
    let p = tile_position(d, volume.distance_res);
    let i = vec2u(floor(p));
    let f = p - floor(p);
    let a = read_distance_texel(probe, i);
    let b = read_distance_texel(probe, i + vec2u(1u, 0u));
    let c = read_distance_texel(probe, i + vec2u(0u, 1u));
    let e = read_distance_texel(probe, i + vec2u(1u, 1u));
    return mix(mix(a, b, f.x), mix(c, e, f.x), f.y);
}

// The sample point moved off the surface: the 2021 self-shadow bias
// (0.2 n + 0.8 v) * 0.75 * min spacing * k, or separate normal and view biases.
fn ddgi_biased_position(p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    if volume.bias_mode == 0u {
        let s = volume.spacing;
        let min_spacing = min(s.x, min(s.y, s.z));
        return p + (0.2 * n + 0.8 * v) * (0.75 * min_spacing * volume.self_shadow_bias);
    }
    return p + n * volume.normal_bias + v * volume.view_bias;
}

// Irradiance (W/m^2, a uniform sky of radiance L gives pi L) at point p
// with unit normal n, seen along unit v (toward the viewer). What the
// probes hold, and so what a renderer adds to it: the punctual lights'
// direct light always (lib/shade.wgsl direct_irradiance); with the
// volume's emitters sampled (EmitterMode::Sampled, shade_params.
// emitters_sampled = 1, the default) also the emissive triangles' direct
// light (sampled_emitters, or the engine's own area lights), since probe
// rays that hit an emitter then return only what it reflects; with
// emitters seen by rays, nothing for emitters. Points outside
// the volume use the nearest cell, clamped. Inactive probes get no weight.
// When every weight vanishes the active probes are blended by trilinear
// weight alone, and with no active probe at all the result is 0: never NaN.
fn ddgi_irradiance(p: vec3f, n: vec3f, v: vec3f) -> vec3f {
    let biased = ddgi_biased_position(p, n, v);
    let last = vec3f(max(vec3i(volume.counts) - vec3i(2), vec3i(0)));
    let grid = (biased - volume.origin) / volume.spacing;
    let base = clamp(floor(grid), vec3f(0.0), last);
    let alpha = clamp(grid - base, vec3f(0.0), vec3f(1.0));
    var sum = vec3f(0.0);
    var weight_sum = 0.0;
    var plain_sum = vec3f(0.0);
    for (var corner = 0u; corner < 8u; corner = corner + 1u) {
        let offset = vec3u(corner & 1u, (corner >> 1u) & 1u, corner >> 2u);
        let index = min(vec3u(base) + offset, volume.counts - vec3u(1u));
        let probe = volume_probe_slot(index);
        let probe_pos = ddgi_probe_position(probe);
        let tri3 = select(vec3f(1.0) - alpha, alpha, offset == vec3u(1u));
        var trilinear = tri3.x * tri3.y * tri3.z;
        if !ddgi_probe_active(probe) {
            trilinear = 0.0;
        }
        // It would add exactly 0 (maps hold no Inf or NaN): skip its 8 or
        // 12 texel reads. Points outside the grid (most wall hits of an
        // inset volume) clamp alpha to 0 or 1, so half the corners go.
        if trilinear == 0.0 && DDGI_SKIP_ZERO_WEIGHT != 0u {
            continue;
        }
        let value = bilinear_irradiance(probe, n);
        plain_sum = plain_sum + value * trilinear;

        let to_probe = probe_pos - p;
        let to_probe_len = length(to_probe);
        var weight = 1.0;
        if to_probe_len > 0.0 {
            let wrap = (dot(to_probe / to_probe_len, n) + 1.0) * 0.5;
            weight = wrap * wrap + 0.2;
        }
        let from_probe = biased - probe_pos;
        let r = length(from_probe);
        if r > 0.0 && volume.visibility != 0u {
            let moments = bilinear_distance(probe, from_probe / r);
            let mean = moments.x;
            if r > mean {
                let variance = abs(moments.y - mean * mean);
                let excess = r - mean;
                let chebyshev = variance / max(variance + excess * excess, 1e-30);
                weight = weight * max(chebyshev * chebyshev * chebyshev, 0.05);
            }
        }
        if weight < 0.2 {
            weight = weight * weight * weight * 25.0; // w * w^2 / 0.2^2
        }
        weight = max(weight, 1e-6) * trilinear;
        sum = sum + value * weight;
        weight_sum = weight_sum + weight;
    }
    var encoded = plain_sum;
    if weight_sum > 1e-20 {
        encoded = sum / weight_sum;
    }
    return pow(max(encoded, vec3f(0.0)), vec3f(volume.gamma));
}

// The weight of this volume at p among nested cascades: 0 at the volume's
// outer probes, rising to 1 volume.cascade_band cells inside; 1 everywhere
// when the band is 0 (a single volume, or the coarsest cascade).
fn ddgi_cascade_weight(p: vec3f) -> f32 {
    if volume.cascade_band <= 0.0 {
        return 1.0;
    }
    let grid = (p - volume.origin) / volume.spacing;
    let inside = min(grid, vec3f(volume.counts - vec3u(1u)) - grid);
    return clamp(min(inside.x, min(inside.y, inside.z)) / volume.cascade_band, 0.0, 1.0);
}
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
// #include "lib/shade.wgsl"

override WORKGROUP_SIZE: u32 = 64u;
override COHERENT_RAYS: u32 = 0u;

// Per ray: encoding_words(volume.ray_encoding) words of radiance, then the
// signed distance as f32 bits.
@group(0) @binding(1) var<storage, read_write> ray_data: array<u32>;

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

// The probe whose span holds slot `slot` (spans are in probe order).
fn probe_of_slot(slot: u32, probes: u32) -> u32 {
    var lo = 0u;
    var hi = probes - 1u;
    while lo < hi {
        let mid = (lo + hi + 1u) / 2u;
        if ray_data[2u * mid] <= slot {
            lo = mid;
        } else {
            hi = mid - 1u;
        }
    }
    return lo;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) groups: vec3u) {
    // Large volumes dispatch a 2-D grid (at most 65535 groups per axis).
    let thread = gid.x + gid.y * groups.x * WORKGROUP_SIZE;
    var rays = volume.rays_per_probe;
    let probes = volume_probe_count();
    var probe = thread / rays;
    var ray = thread % rays;
    var total = probes * rays;
    var first = 0u;
    if volume.ray_budget != 0u {
        total = ray_data[2u * probes];
        if thread >= total {
            return;
        }
        probe = probe_of_slot(thread, probes);
        let span = probe_ray_span(probe);
        first = span.x;
        ray = thread - first;
        rays = span.y;
    } else {
        if COHERENT_RAYS != 0u {
            probe = thread % probes;
            ray = thread / probes;
        }
        first = probe * rays;
    }
    // The ray's slot in the probe-major buffer (and its seed).
    let index = first + ray;
    let stride = encoding_words(volume.ray_encoding) + 1u;
    let base = ray_slot_word(index, stride);
    if thread >= total || ray >= rays || base + stride > arrayLength(&ray_data) {
        return;
    }
    // Inactive probes trace only the fixed rays, which classification reads
    // to wake them. Probes that just wrapped around start afresh.
    let restarted = volume_probe_restarted(probe);
    if !restarted && !ddgi_probe_active(probe) && ray >= volume.fixed_rays {
        return;
    }
    var origin = volume_probe_position(probe);
    if !restarted {
        origin = ddgi_probe_position(probe);
    }
    let direction = probe_ray_direction(ray, rays, volume.fixed_rays, volume.rotation);
    let hit = bvh_trace(origin, direction, volume.max_distance, false);
    var radiance = vec3f(0.0);
    var distance = volume.max_distance;
    if hit.triangle == BVH_NO_HIT {
        radiance = sky_radiance(direction);
    } else if !hit.front {
        distance = -volume.backface_scale * hit.t;
    } else {
        let p = origin + direction * hit.t;
        // A stream per ray and update.
        let seed = pcg_hash(index ^ pcg_hash(volume.frame));
        radiance = shade_hit(bvh_triangles[hit.triangle].material, p, bvh_hit_normal(hit), -direction, seed);
        distance = hit.t;
    }
    let words = encode_words(volume.ray_encoding, radiance);
    for (var w = 0u; w + 1u < stride; w = w + 1u) {
        ray_data[base + w] = words[w];
    }
    ray_data[base + stride - 1u] = bitcast<u32>(distance);
}
