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
