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

// A probe with `count` of the full rays_per_probe rays blends with
// hysteresis h^(count / rays_per_probe): as if its rays were the full
// count's updates spread over rays_per_probe / count updates, so every
// probe keeps the same noise and a probe with fewer rays moves less per
// update (kernels/README.md, "Adaptive ray budgets").
fn hysteresis_for_rays(h: f32, count: u32) -> f32 {
    if count >= volume.rays_per_probe || h <= 0.0 {
        return h;
    }
    return exp2(log2(h) * f32(count) / f32(volume.rays_per_probe));
}
