//! Twin of kernels/budget.wgsl (`allocate_rays`) and kernels/lib/ray_span.wgsl:
//! each probe's share of an adaptive ray budget, and where its rays lie.

use crate::volume::{VolumeParams, PROBE_INACTIVE};

/// Steps of the search for the rays per unit weight, one bit of its f32
/// each (positive floats order as their bits): 31 find the largest.
pub const LAMBDA_STEPS: u32 = 31;

/// A probe's variability weighs in its share only once its statistics span
/// this many of the blend's windows (1 / (1 - h) updates each). Younger,
/// they hold the trend of a change every touched probe shares, and an
/// uneven share of a shared change costs lag (Jensen; kernels/README.md,
/// "Adaptive ray budgets"): at one window the budget's relit frames in the
/// moving world read 12% above the fixed count's.
pub const SETTLED_WINDOWS: f32 = 3.0;

/// Shares grow in steps of this many rays, so that where floors and full
/// counts are multiples of it (the defaults: 8 or 40 of 128) every span
/// starts on a multiple of it and a SIMD group of that width traces one
/// probe: at spans of 43 of 128 rays, most of lavapipe's 8-lane groups
/// straddled two probes, and a ray cost 15% more than at 40 or 48
/// (kernels/README.md, "Adaptive ray budgets").
pub const RAY_GRANULE: u32 = 8;

/// Words before the first ray slot: the header under an adaptive budget.
pub fn ray_header_words(params: &VolumeParams) -> usize {
    if params.ray_budget == 0 {
        0
    } else {
        2 * (params.probe_count() as usize + 1)
    }
}

/// (first slot, count) of `probe`'s rays; `rays` is the whole ray buffer.
pub fn probe_ray_span(params: &VolumeParams, rays: &[u32], probe: u32) -> [u32; 2] {
    if params.ray_budget == 0 {
        return [probe * params.rays_per_probe, params.rays_per_probe];
    }
    let at = |i: usize| rays.get(i).copied().unwrap_or(0);
    [at(2 * probe as usize), at(2 * probe as usize + 1)]
}

/// The first word of ray slot `slot`.
pub fn ray_slot_word(params: &VolumeParams, slot: u32, stride: usize) -> usize {
    ray_header_words(params) + slot as usize * stride
}

/// As ray_span.wgsl: the budget's rays per probe, at most rays_per_probe.
pub fn mean_budget_rays(params: &VolumeParams) -> f32 {
    let probes = params.probe_count().max(1);
    let whole = params.ray_budget / probes;
    if whole >= params.rays_per_probe {
        return params.rays_per_probe as f32;
    }
    whole as f32 + (params.ray_budget % probes) as f32 / probes as f32
}

/// As ray_span.wgsl: a probe's rotated rays over the budget's mean of
/// them (1 without a budget or a mean).
pub fn rays_over_mean(params: &VolumeParams, count: u32) -> f32 {
    let (rotated, mean) = rotated_rays_and_mean(params, count);
    if params.ray_budget == 0 || mean <= 0.0 {
        return 1.0;
    }
    rotated / mean
}

/// As ray_span.wgsl: a probe's rotated rays (its `count` less the fixed
/// ones, at least 0) and the budget's mean of them.
pub fn rotated_rays_and_mean(params: &VolumeParams, count: u32) -> (f32, f32) {
    let fixed = params.fixed_rays as f32;
    (
        (count as f32 - fixed).max(0.0),
        mean_budget_rays(params) - fixed,
    )
}

/// As ray_span.wgsl: h^((count - fixed) / (mean - fixed)) under a budget
/// (the rotated rays are the ones blended), h under none.
pub fn hysteresis_for_rays(params: &VolumeParams, h: f32, count: u32) -> f32 {
    let (rotated, mean) = rotated_rays_and_mean(params, count);
    if params.ray_budget == 0 || h <= 0.0 || mean <= 0.0 || rotated == mean {
        return h;
    }
    (h.log2() * rotated / mean).exp2()
}

/// As budget.wgsl's `probe_need`: sqrt(variance) / mean, 0 for a dark
/// probe (ProbeVariability reports the same).
pub fn coefficient_of_variation(mean: f32, variance: f32) -> f32 {
    if mean > 1e-30 {
        variance.sqrt() / mean
    } else {
        0.0
    }
}

/// What one probe asks of the budget: rays it always traces, and its weight
/// in the rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeNeed {
    pub floor: u32,
    pub weight: f32,
}

/// As `probe_need` in budget.wgsl. `state`: the probe's data w;
/// `stats`: its variability (mean, variance, irradiance updates, age);
/// `importance`: the caller's factor; `touched`: an event's flag.
pub fn probe_need(
    params: &VolumeParams,
    probe: u32,
    state: f32,
    stats: [f32; 4],
    importance: f32,
    touched: bool,
) -> ProbeNeed {
    let full = params.rays_per_probe;
    let fixed = params.fixed_rays.min(full);
    // A wrapped probe is traced as awake whatever its old state; an event
    // does not wake a sleeping probe (trace would skip its rotated rays).
    // Wrapped and touched probes weigh as new: their statistics belong to
    // what they were.
    let restarted = params.probe_restarted(probe);
    let young = restarted || touched;
    let stats = if young { [0.0; 4] } else { stats };
    if !restarted && state == PROBE_INACTIVE {
        // Sleeping probes trace only the fixed rays that may wake them.
        return ProbeNeed {
            floor: fixed,
            weight: 0.0,
        };
    }
    let usable = |x: f32| if x.is_finite() && x > 0.0 { x } else { 0.0 };
    let age = stats[3].max(0.0);
    // As budget.wgsl: a variability only once SETTLED_WINDOWS of the
    // blend's window have passed.
    // The age in blend windows: the age term fades over them too.
    let windows = age * (1.0 - params.hysteresis);
    let settled = windows >= SETTLED_WINDOWS;
    let cv = coefficient_of_variation(stats[0], stats[1]);
    let variability = if settled { usable(cv) } else { 0.0 };
    // At rest (untouched for rest_after_windows): only the floor.
    let at_rest = !young && resting(params, age);
    let weight = usable(importance) * (variability + params.age_priority / (1.0 + windows));
    ProbeNeed {
        floor: (fixed + params.min_rotated_rays).min(full),
        weight: if at_rest { 0.0 } else { usable(weight) },
    }
}

/// The header `allocate_rays` writes: (first slot, count) per probe, then
/// (total, 0). Each probe gets its floor plus min(RAY_GRANULE x
/// floor(lambda x weight), its full rays less its floor), with lambda the
/// largest f32 whose shares fit in what the floors leave of the budget:
/// water-filling, found by bisecting lambda's bits. What lambda leaves
/// (equal weights step all at once) goes as the step the next f32 would
/// add, to probes in probe order while the steps up to each one's fit.
/// Only products, floors and integer sums: the
/// kernel computes the same counts from the same weights. `probes`,
/// `variability`, `importance`, `events`: the kernel's bindings 17, 19, 20
/// and 21 (empty: all active, no statistics, importance 1, no events).
/// [`consume_events`] is the kernel's last step.
pub fn allocate_rays(
    params: &VolumeParams,
    probes: &[[f32; 4]],
    variability: &[[f32; 4]],
    importance: &[f32],
    events: &[u32],
) -> Vec<u32> {
    let count = params.probe_count();
    let needs: Vec<ProbeNeed> = (0..count as usize)
        .map(|p| {
            probe_need(
                params,
                p as u32,
                probes.get(p).map_or(0.0, |d| d[3]),
                variability.get(p).copied().unwrap_or([0.0; 4]),
                importance.get(p).copied().unwrap_or(1.0),
                events.get(p).is_some_and(|&e| e != 0),
            )
        })
        .collect();
    let floors: u32 = needs.iter().map(|n| n.floor).sum();
    let spare = params.ray_budget.saturating_sub(floors);
    let spent = |lambda: f32| -> u32 { needs.iter().map(|n| share(params, n, lambda)).sum() };
    let (mut lo, mut hi, mut spent_lo) = (0u32, f32::INFINITY.to_bits(), 0u32);
    for _ in 0..LAMBDA_STEPS {
        let mid = lo + (hi - lo) / 2;
        let sum = spent(f32::from_bits(mid));
        if sum <= spare {
            (lo, spent_lo) = (mid, sum);
        } else {
            hi = mid;
        }
    }
    let left = spare - spent_lo.min(spare);
    let (lo, hi) = (f32::from_bits(lo), f32::from_bits(hi));
    let mut header = Vec::with_capacity(2 * needs.len() + 2);
    let (mut total, mut steps) = (0u32, 0u32);
    for need in &needs {
        let low = share(params, need, lo);
        let step = share(params, need, hi) - low;
        steps += step;
        let rays = need.floor + low + if steps <= left { step } else { 0 };
        header.extend([total, rays]);
        total += rays;
    }
    header.extend([total, 0]);
    header
}

/// As ray_span.wgsl's probe_at_rest: whether an untouched probe whose
/// statistics are `age` updates old rests on its floor.
pub fn resting(params: &VolumeParams, age: f32) -> bool {
    params.ray_budget != 0
        && age > 0.0
        && age * (1.0 - params.hysteresis) >= params.rest_after_windows
}

/// As budget.wgsl: the event bit of a switched light (the host sets it,
/// src/probe_volume/budget.rs).
pub const EVENT_SWITCHED: u32 = 2;

/// As `allocate_rays`' binding 22: the trace's grid for the `total` rays
/// it allocated in workgroups of `workgroup` threads (the host's groups_2d).
pub fn trace_dispatch(total: u32, workgroup: u32) -> [u32; 3] {
    crate::backend::groups_2d(total.div_ceil(workgroup.max(1)))
}

/// allocate_rays' last step: a touched probe's statistics' age goes to 0
/// (the blend then starts them over), a switched light's probe's
/// irradiance updates too (it then warms up), and every flag is cleared.
pub fn consume_events(variability: &mut [[f32; 4]], events: &mut [u32]) {
    for (stats, event) in variability.iter_mut().zip(events) {
        if *event != 0 {
            stats[3] = 0.0;
        }
        if *event & EVENT_SWITCHED != 0 {
            stats[2] = 0.0;
        }
        *event = 0;
    }
}

/// As `probe_share` in budget.wgsl: lambda x weight granules rounded down,
/// at most the probe's full rays less its floor.
fn share(params: &VolumeParams, need: &ProbeNeed, lambda: f32) -> u32 {
    if need.weight == 0.0 {
        return 0;
    }
    let cap = params.rays_per_probe - need.floor;
    let granules = (lambda * need.weight)
        .floor()
        .min((cap / RAY_GRANULE + 1) as f32);
    (RAY_GRANULE * granules as u32).min(cap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::volume::{ray_rotation, ProbeGrid, VolumeSettings};

    /// Statistics of a coefficient of variation `cv` (mean 1) over `age`
    /// updates.
    fn stats(cv: f32, age: f32) -> [f32; 4] {
        [1.0, cv * cv, 0.0, age]
    }

    fn params(budget: u32) -> VolumeParams {
        let grid = ProbeGrid {
            origin: [0.0; 3],
            spacing: [1.0; 3],
            counts: [4, 3, 2],
        };
        // Classification reads (so traces) the fixed rays.
        let settings = VolumeSettings {
            rays_per_probe: 128,
            fixed_rays: 16,
            classification: true,
            ..Default::default()
        };
        let mut p = VolumeParams::new(&grid, &settings, &ray_rotation(1, 0));
        p.ray_budget = budget;
        p.min_rotated_rays = 8;
        p.age_priority = 0.5;
        p
    }

    #[test]
    fn counts_respect_floors_caps_and_the_budget() {
        let p = params(1500);
        let probes: Vec<[f32; 4]> = (0..24)
            .map(|i| [0.0, 0.0, 0.0, if i % 5 == 0 { PROBE_INACTIVE } else { 0.0 }])
            .collect();
        // One probe far noisier than the rest: it hits the cap. (Ages past
        // the blend's window, so the variability counts.)
        let variability: Vec<[f32; 4]> = (0..24)
            .map(|i| stats(if i == 7 { 50.0 } else { 0.05 }, 1000.0))
            .collect();
        let header = allocate_rays(&p, &probes, &variability, &[], &[]);
        let total = header[48];
        assert!(total <= 1500, "{total}");
        let mut next = 0;
        for probe in 0..24 {
            let [first, rays] = [header[2 * probe], header[2 * probe + 1]];
            assert_eq!(first, next, "spans are contiguous in probe order");
            next += rays;
            if probe % 5 == 0 {
                assert_eq!(rays, 16, "inactive: fixed rays only");
            } else {
                assert!((24..=128).contains(&rays), "probe {probe}: {rays}");
            }
        }
        assert_eq!(next, total);
        assert_eq!(header[15], 128, "the noisiest probe is capped");
        // The others split what the floors and the capped probe leave
        // equally (equal weights), in whole granules, each within one of
        // the exact share, and spend all of it but less than a granule.
        let floors = 5 * 16 + 19 * 24;
        let left = 1500 - floors - (128 - 24);
        let others: Vec<usize> = (0..24).filter(|&i| i % 5 != 0 && i != 7).collect();
        let exact = f64::from(left) / others.len() as f64;
        let mut spent = 0;
        for &probe in &others {
            let extra = header[2 * probe + 1] - 24;
            spent += extra;
            assert!(
                extra.is_multiple_of(RAY_GRANULE)
                    && (f64::from(extra) - exact).abs() < f64::from(RAY_GRANULE),
                "probe {probe}: {extra} vs {exact}"
            );
        }
        assert!(
            spent <= left && spent + RAY_GRANULE > left,
            "{spent} of {left}"
        );
    }

    /// Weights 1e-4 to 1 (dark old probes beside varying ones) and a budget
    /// of every probe's full rays: water-filling gives all of them the full
    /// count (proportional shares capped in rounds left 8% unspent on
    /// two_rooms), and at half the budget the light ones keep their floor
    /// plus a little while the heavy ones fill up.
    #[test]
    fn heavy_tailed_weights_still_spend_the_whole_budget() {
        let variability: Vec<[f32; 4]> =
            (0..24).map(|i| stats(10f32.powi(-(i % 5)), 1e6)).collect();
        let header = allocate_rays(&params(24 * 128), &[], &variability, &[], &[]);
        assert_eq!(header[48], 24 * 128, "{header:?}");
        let header = allocate_rays(&params(24 * 64), &[], &variability, &[], &[]);
        let total = header[48];
        assert!(total <= 24 * 64 && total + 24 >= 24 * 64, "{total}");
        assert_eq!(header[1], 128, "weight 1: full");
        assert!(header[2 * 4 + 1] < 30, "weight 1e-4: {}", header[2 * 4 + 1]);
    }

    #[test]
    fn equal_needs_share_equally_and_weights_order_the_rest() {
        let p = params(24 * 60);
        let header = allocate_rays(&p, &[], &[stats(0.1, 10.0); 24], &[], &[]);
        let counts: Vec<u32> = header.chunks(2).take(24).map(|c| c[1]).collect();
        // 36 spare a probe: 32 each, then the next granule to the first
        // twelve (4 x 24 / 8), so the spans still start on granules.
        let expected: Vec<u32> = (0..24).map(|p| if p < 12 { 64 } else { 56 }).collect();
        assert_eq!(counts, expected);
        assert!(header.chunks(2).take(24).all(|c| c[0] % RAY_GRANULE == 0));
        // Importance 3 on one probe: three times the extra rays of the others.
        let mut importance = vec![1.0; 24];
        importance[3] = 3.0;
        let header = allocate_rays(&p, &[], &[stats(0.1, 10.0); 24], &importance, &[]);
        let (loud, quiet) = (header[7] - 24, header[9] - 24);
        assert!(
            loud.abs_diff(3 * quiet) <= 3 * RAY_GRANULE,
            "{loud} vs 3 x {quiet}"
        );
    }

    /// A variability counts once the statistics span SETTLED_WINDOWS of the
    /// blend's window, 1 / (1 - h) updates (100 at the default h 0.97):
    /// before that it is the trend of a change, which every probe an event
    /// touched shares.
    #[test]
    fn variability_counts_only_past_the_blends_window() {
        let p = params(24 * 60);
        let window = SETTLED_WINDOWS / (1.0 - p.hysteresis);
        let uneven = |age: f32| -> Vec<u32> {
            let variability: Vec<[f32; 4]> = (0..24)
                .map(|i| stats(if i % 2 == 0 { 0.5 } else { 0.01 }, age))
                .collect();
            let header = allocate_rays(&p, &[], &variability, &[], &[]);
            header.chunks(2).take(24).map(|c| c[1]).collect()
        };
        let young = uneven((window - 1.0).floor());
        assert!(
            young.iter().all(|&c| c.abs_diff(young[0]) <= RAY_GRANULE),
            "even within the window (a granule apart at most): {young:?}"
        );
        let settled = uneven(window.ceil());
        assert!(
            settled[0] > 2 * settled[1],
            "past it the variable probe leads: {settled:?}"
        );
    }

    /// The age term fades over the blend's windows, not over updates: a
    /// probe one window past an event weighs half a just-touched one (the
    /// per-update 1 / (1 + age) gave 1 / 34 at h 0.97), so a moving
    /// object's probes, touched every update, do not starve a volume that
    /// a light's event relit as a whole (kernels/README.md).
    #[test]
    fn the_age_term_fades_over_the_blends_window() {
        let p = params(24 * 100);
        let window = (1.0 / (1.0 - p.hysteresis)).round();
        let variability: Vec<[f32; 4]> = (0..24)
            .map(|i| stats(0.0, if i % 2 == 0 { 0.0 } else { window }))
            .collect();
        let header = allocate_rays(&p, &[], &variability, &[], &[]);
        let floor = p.fixed_rays + p.min_rotated_rays;
        let extra = |probe: usize| f64::from(header[2 * probe + 1] - floor);
        let expected = 1.0 + f64::from(window * (1.0 - p.hysteresis));
        // Each count is within a granule of its exact share.
        let g = f64::from(RAY_GRANULE);
        let (young, old) = (extra(0), extra(1));
        assert!(
            ((young - g) / (old + g)..=(young + g) / (old - g)).contains(&expected),
            "young {young} vs old {old}: expected a ratio of {expected}"
        );
    }

    /// A probe untouched for rest_after_windows traces its floor, and the
    /// budget it leaves stays untraced; an event or a scroll wakes it.
    #[test]
    fn probes_at_rest_trace_their_floor_until_an_event() {
        let mut p = params(24 * 64);
        p.rest_after_windows = 4.0;
        let window = 1.0 / (1.0 - p.hysteresis);
        let floor = p.fixed_rays + p.min_rotated_rays;
        // Half the probes one update short of rest, half just at it.
        let variability: Vec<[f32; 4]> = (0..24)
            .map(|i| stats(0.1, 4.0 * window - if i % 2 == 0 { 1.0 } else { 0.0 }))
            .collect();
        let counts = |p: &VolumeParams, events: &[u32]| -> Vec<u32> {
            let header = allocate_rays(p, &[], &variability, &[], events);
            header.chunks(2).take(24).map(|c| c[1]).collect()
        };
        let split = counts(&p, &[]);
        for (probe, &rays) in split.iter().enumerate() {
            if probe % 2 == 1 {
                assert_eq!(rays, floor, "probe {probe} at rest");
            } else {
                assert!(rays > 2 * floor, "probe {probe} awake: {rays}");
            }
        }
        // Every probe at rest: the floors alone, the rest of the budget
        // left untraced.
        p.rest_after_windows = 0.5;
        let header = allocate_rays(&p, &[], &variability, &[], &[]);
        assert_eq!(header[48], 24 * floor);
        // An event wakes probe 3 (and only it): it takes the budget's
        // spare, up to its full rays.
        let mut events = vec![0u32; 24];
        events[3] = 1;
        let woken = counts(&p, &events);
        assert_eq!(woken[3], p.rays_per_probe);
        assert!(woken.iter().enumerate().all(|(i, &c)| i == 3 || c == floor));
        // Never at rest (f32::MAX, what infinity becomes): the whole
        // budget is spent.
        p.rest_after_windows = f32::MAX;
        let header = allocate_rays(&p, &[], &variability, &[], &[]);
        assert!(24 * 64 - header[48] < RAY_GRANULE, "{}", header[48]);
    }

    #[test]
    fn young_probes_and_scrolled_in_probes_come_first() {
        let mut p = params(24 * 40);
        // Old: 500 updates, 15 of the blend's windows at the default h 0.97.
        let mut variability = [stats(0.0, 500.0); 24];
        variability[2][3] = 1.0;
        let header = allocate_rays(&p, &[], &variability, &[], &[]);
        assert!(header[5] > 2 * header[7], "{} vs {}", header[5], header[7]);
        // A scroll by one cell along x: the last column wrapped and weighs
        // as new, as does a probe an event touched.
        p.scroll = [1, 0, 0];
        p.scroll_delta = [1, 0, 0];
        let mut events = vec![0u32; 24];
        events[5] = 1;
        // An event does not wake a sleeping probe (9: not wrapped).
        events[9] = 1;
        let mut probes = vec![[0.0f32; 4]; 24];
        probes[9][3] = PROBE_INACTIVE;
        let header = allocate_rays(&p, &probes, &variability, &[], &events);
        assert!(!p.probe_restarted(9));
        assert_eq!(
            header[2 * 9 + 1],
            16,
            "a touched sleeping probe: its fixed rays"
        );
        // Probe 6 (slot x 2, logical x 1) neither wrapped nor was touched.
        let old = header[2 * 6 + 1];
        assert!(!p.probe_restarted(5) && !p.probe_restarted(6));
        assert!(
            header[2 * 5 + 1] > 2 * old,
            "touched {} vs {old}",
            header[2 * 5 + 1]
        );
        for probe in (0..24u32).filter(|&q| p.probe_restarted(q)) {
            assert!(
                header[2 * probe as usize + 1] > 2 * old,
                "wrapped probe {probe}"
            );
        }
        // Any event restarts the statistics (w); a switched light also the
        // irradiance's updates (z), a plain change (9) not.
        events[5] = 1 | EVENT_SWITCHED;
        let mut stats = variability.to_vec();
        stats[5][2] = 40.0;
        stats[9][2] = 40.0;
        consume_events(&mut stats, &mut events);
        assert_eq!((stats[5][3], stats[6][3], events[5]), (0.0, 500.0, 0));
        assert_eq!(
            (stats[5][2], stats[9][2], stats[9][3], events[9]),
            (0.0, 40.0, 0.0, 0)
        );
    }

    #[test]
    fn hostile_statistics_and_importance_weigh_nothing() {
        let p = params(24 * 40);
        let mut variability = [stats(0.2, 1000.0); 24];
        // NaN, infinite and negative variances; a NaN mean.
        variability[0][1] = f32::NAN;
        variability[1][1] = f32::INFINITY;
        variability[2][1] = -3.0;
        variability[3][0] = f32::NAN;
        let mut importance = vec![1.0; 24];
        importance[4] = f32::NAN;
        importance[5] = -1.0;
        importance[6] = f32::INFINITY;
        let header = allocate_rays(&p, &[], &variability, &importance, &[]);
        assert!(header[48] <= 24 * 40);
        for probe in [4usize, 5, 6] {
            assert_eq!(header[2 * probe + 1], 24, "probe {probe}: the floor");
        }
        // Hostile statistics: the age term alone.
        for probe in 0..4 {
            assert!(
                header[2 * probe + 1] < header[2 * 10 + 1],
                "{probe}: {header:?}"
            );
        }
    }

    #[test]
    fn a_probe_moves_as_the_budgets_mean_would_over_more_or_fewer_updates() {
        let h = 0.9f32;
        // 24 probes, 64 rays each on average, 16 fixed (48 blended): 64
        // blends at h, 40 (24 blended) as two of its updates make one, 112
        // (96 blended) as one update makes two; the fixed rays alone hold.
        let p = params(24 * 64);
        assert_eq!(mean_budget_rays(&p), 64.0);
        assert_eq!(hysteresis_for_rays(&p, h, 64), h);
        let half = hysteresis_for_rays(&p, h, 40);
        assert!((half * half - h).abs() < 4.0 * f32::EPSILON, "{half}");
        let double = hysteresis_for_rays(&p, h, 112);
        assert!((double - h * h).abs() < 4.0 * f32::EPSILON, "{double}");
        assert_eq!(hysteresis_for_rays(&p, h, 16), 1.0);
        assert_eq!(hysteresis_for_rays(&p, 0.0, 32), 0.0);
        // A budget past every probe's rays: the full count blends at h.
        let rich = params(24 * 1000);
        assert_eq!(mean_budget_rays(&rich), 128.0);
        assert_eq!(hysteresis_for_rays(&rich, h, 128), h);
        // An uneven mean (1000 / 24 = 41.67) and a fixed budget.
        assert!((mean_budget_rays(&params(1000)) - 1000.0 / 24.0).abs() < 1e-5);
        assert_eq!(hysteresis_for_rays(&params(0), h, 7), h);
    }

    /// Two probes side by side with `rays` each at most, all rotated, for
    /// the blend: h 0.9, gamma 1 (a linear mean), no adaptive step.
    fn two_probes(rays: u32) -> (ProbeGrid, VolumeSettings) {
        let grid = ProbeGrid {
            origin: [0.0; 3],
            spacing: [1.0; 3],
            counts: [2, 1, 1],
        };
        let settings = VolumeSettings {
            rays_per_probe: rays,
            fixed_rays: 0,
            hysteresis: 0.9,
            gamma: 1.0,
            adaptive_threshold: f32::INFINITY,
            ..Default::default()
        };
        (grid, settings)
    }

    /// Two probes, 128 and 32 of 128 rays (a budget of 160: 80 on
    /// average), fed the same noisy radiance (0.5 + uniform[0, 1) per ray).
    /// The rule h^(n / mean) gives both the same noise, since an update's
    /// variance grows as 1 / n and its weight 1 - h^(n / mean) as about n:
    /// (1 - h^1.6)/(1 + h^1.6) / 128 against (1 - h^0.4)/(1 + h^0.4) / 32,
    /// 1.002 apart at h 0.9. A plain h for both would read 4x. Over 3000 updates (the slow probe's
    /// correlation time is ~38 updates) the sample variances' ratio is good
    /// to ~15%: [0.7, 1.4]. And a noise-free step from 1 to 2 takes 4x the
    /// updates to close to 1/e on the probe with a quarter of the rays.
    #[test]
    fn fewer_rays_keep_the_noise_and_move_slower() {
        use crate::reference::blend::blend_irradiance;
        let (grid, settings) = two_probes(128);
        let header = [0u32, 128, 128, 32, 160, 0];
        let mut state = 0x1234_5678u32;
        let mut uniform = move || {
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (state >> 8) as f32 / 16_777_216.0
        };
        let run = |updates: u32, radiance: &mut dyn FnMut(u32) -> f32| -> Vec<[f64; 2]> {
            let mut atlas = vec![0u32; 16 * 8 * 3];
            let mut means = Vec::new();
            for update in 0..updates {
                let mut params =
                    VolumeParams::new(&grid, &settings, &ray_rotation(3, u64::from(update)));
                params.ray_budget = 160;
                params.first_update = u32::from(update == 0);
                let mut rays = header.to_vec();
                for _ in 0..160 {
                    let l = radiance(update);
                    rays.extend([l.to_bits(), l.to_bits(), l.to_bits(), 1.0f32.to_bits()]);
                }
                blend_irradiance(&params, &rays, &[], &mut atlas, &mut []);
                let probe_mean = |probe: u32| {
                    let mut sum = 0.0f64;
                    for y in 1..=6 {
                        for x in 1..=6 {
                            let i = params.atlas_texel(probe, 6, [x, y]) as usize * 3;
                            sum += f64::from(f32::from_bits(atlas[i]));
                        }
                    }
                    sum / 36.0
                };
                means.push([probe_mean(0), probe_mean(1)]);
            }
            means
        };
        let series = run(3200, &mut |_| 0.5 + uniform());
        let variance = |k: usize| {
            let tail = &series[200..];
            let mean = tail.iter().map(|m| m[k]).sum::<f64>() / tail.len() as f64;
            let var = tail.iter().map(|m| (m[k] - mean).powi(2)).sum::<f64>() / tail.len() as f64;
            (mean, var)
        };
        let ((mean_full, var_full), (mean_few, var_few)) = (variance(0), variance(1));
        let expected = std::f64::consts::PI;
        for mean in [mean_full, mean_few] {
            assert!((mean / expected - 1.0).abs() < 0.01, "mean {mean} vs pi");
        }
        let ratio = var_few / var_full;
        println!("variance 32 / 128 rays: {ratio:.3}; means {mean_full:.4} {mean_few:.4}");
        assert!(
            (0.7..=1.4).contains(&ratio),
            "variance ratio {ratio}: {var_few} / {var_full}"
        );
        // The step: 1 for 5 updates (the first restarts), then 2.
        let step = run(80, &mut |update| if update < 5 { 1.0 } else { 2.0 });
        let closed = |k: usize| {
            let target = 2.0 * std::f64::consts::PI;
            let gap0 = std::f64::consts::PI;
            step[5..]
                .iter()
                .position(|m| target - m[k] <= gap0 / std::f64::consts::E)
                .map(|i| i + 1)
        };
        let (fast, slow) = (closed(0).unwrap(), closed(1).unwrap());
        println!("1/e after {fast} updates at 128 rays, {slow} at 32");
        assert!(
            (3.5..=4.5).contains(&(slow as f64 / fast as f64)),
            "{slow} vs {fast} updates"
        );
    }

    /// A switched light's event sets a probe's irradiance updates to 0
    /// (consume_events), and its irradiance warms up from there: after
    /// update j it is the mean of the j + 1 updates since, while
    /// j / (j + 1) < h, then the hysteresis takes over. Its twin, touched
    /// by a plain change (its statistics restart, its irradiance does
    /// not), still reads mostly its old light. 64 rays each (the mean:
    /// n / m = 1), gamma 1, no adaptive step, every ray the same radiance:
    /// exact means.
    #[test]
    fn a_switched_light_warms_the_irradiance_up_from_its_event() {
        use crate::reference::blend::blend_irradiance;
        let (grid, settings) = two_probes(64);
        let mut atlas = vec![0u32; 16 * 8 * 3];
        let mut stats = vec![[0.0f32; 4]; 2];
        let mut texel = |update: u32, l: f32, stats: &mut Vec<[f32; 4]>| -> [f32; 2] {
            let mut params =
                VolumeParams::new(&grid, &settings, &ray_rotation(3, u64::from(update)));
            params.ray_budget = 128;
            params.first_update = u32::from(update == 0);
            let mut rays = vec![0u32, 64, 64, 64, 128, 0];
            for _ in 0..128 {
                rays.extend([l.to_bits(), l.to_bits(), l.to_bits(), 1.0f32.to_bits()]);
            }
            blend_irradiance(&params, &rays, &[], &mut atlas, stats);
            let read = |probe: u32| {
                let i = params.atlas_texel(probe, 6, [3, 3]) as usize * 3;
                f32::from_bits(atlas[i]) / std::f32::consts::PI
            };
            [read(0), read(1)]
        };
        for update in 0..200 {
            texel(update, 1.0, &mut stats);
        }
        let mut events = vec![EVENT_SWITCHED, 1];
        consume_events(&mut stats, &mut events);
        // Both restart their statistics; only the switch its irradiance.
        assert_eq!((stats[0][2], stats[1][2]), (0.0, 200.0));
        assert_eq!((stats[0][3], stats[1][3]), (0.0, 0.0));
        // Then 2, 4, 2, 4, ...: the mean since reads 2, 3, 2.67, 3, ...
        let (mut sum, mut held) = (0.0f64, false);
        for j in 0..40u32 {
            let l = if j % 2 == 0 { 2.0 } else { 4.0 };
            sum += f64::from(l);
            let [warm, old] = texel(200 + j, l, &mut stats);
            let since = sum / f64::from(j + 1);
            if f64::from(j) / f64::from(j + 1) < 0.9 {
                assert!(
                    (f64::from(warm) / since - 1.0).abs() < 1e-5,
                    "update {j} after: {warm} against the mean since, {since}"
                );
            } else {
                held = true;
            }
            if j == 4 {
                assert!(old < 2.2, "the kept probe still lags: {old}");
            }
        }
        assert!(held, "the hysteresis takes over once j / (j + 1) >= h");
    }
}
