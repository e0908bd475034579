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
// #include "lib/float.wgsl"
// #include "lib/encode.wgsl"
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

// #include "lib/probe_state.wgsl"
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
