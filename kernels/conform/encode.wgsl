// Test entry points for lib/encode.wgsl: each packs the input colours and
// unpacks its own words again. Case: tests/src/cases/encode.rs.
// #include "lib/encode.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

@group(0) @binding(0) var<storage, read> input: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> packed: array<vec4u>;
@group(0) @binding(2) var<storage, read_write> decoded: array<vec4f>;

fn in_range(i: u32) -> bool {
    return i < arrayLength(&input) && i < arrayLength(&packed) && i < arrayLength(&decoded);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn f32_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_f32(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u);
        decoded[id.x] = vec4f(decode_f32(w), 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn f16_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_f16(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u, 0u);
        decoded[id.x] = vec4f(decode_f16(w), 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn r11g11b10f_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_r11g11b10f(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u, 0u, 0u);
        decoded[id.x] = vec4f(decode_r11g11b10f(w), 0.0);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn rgb9e5_roundtrip(@builtin(global_invocation_id) id: vec3u) {
    if in_range(id.x) {
        let w = encode_rgb9e5(input[id.x].xyz);
        packed[id.x] = vec4u(w, 0u, 0u, 0u);
        decoded[id.x] = vec4f(decode_rgb9e5(w), 0.0);
    }
}
