//! kernels/budget.wgsl (`allocate_rays`) against its twin
//! (src/reference/budget.rs), then adaptive budgets end to end: a volume
//! that spends a budget traces and blends only the rays it allocated, and
//! still converges to the analytic truth (sky, furnace).

use super::physics::{texels, updated, FURNACE_GRID, SKY_GRID};
use super::{u32_bytes, Gpu, Io, Lcg};
use crate::compare::{compare_f32, compare_words, rule, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::probe_volume::{ProbeVolume, VolumeError};
use ddgi::reference::budget as twin;
use ddgi::scene::builtin;
use ddgi::volume::{
    ray_rotation, ProbeGrid, RayBudget, VolumeParams, VolumeSettings, PROBE_INACTIVE,
};
use std::f32::consts::PI;

cases! {
    budget_allocate_rays: kernel(ddgi::kernels::budget::allocate_rays) => |gpu| allocate(gpu);
    budget_sky_only: volume("ProbeVolume::update") => |backend| sky(backend);
    budget_furnace: volume("ProbeVolume::update") => |backend| furnace(backend);
    budget_events: volume("ProbeVolume::set_instances + update") => |backend| events(backend);
}

/// Every budget here: 8 rotated rays at least, age priority 0.5, events
/// and lights reach 0.1 m.
fn ray_budget(total: u32) -> RayBudget {
    RayBudget {
        total,
        min_rotated_rays: 8,
        age_priority: 0.5,
        event_reach: 0.1,
        light_reach: 0.1,
        rest_after_windows: f32::INFINITY,
    }
}

const RAYS: u32 = 96;
const FIXED: u32 = 16;

fn params(counts: [u32; 3], budget: u32) -> VolumeParams {
    let grid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0; 3],
        counts,
    };
    // Classification reads the fixed rays, so they are traced (and its
    // sleeping probes, below, trace only them).
    let settings = VolumeSettings {
        rays_per_probe: RAYS,
        fixed_rays: FIXED,
        classification: true,
        ray_budget: Some(ray_budget(budget)),
        ..Default::default()
    };
    VolumeParams::new(&grid, &settings, &ray_rotation(9, 0))
}

/// Statistics as the blend leaves them (mean, variance, irradiance
/// updates, age), with hostile entries: NaN, Inf and negative variances, a
/// huge one (the cap), a NaN mean; ages from fresh to past the three
/// windows (100 updates at h 0.97) after which the variability counts.
fn inputs(params: &VolumeParams, rng: &mut Lcg) -> (Vec<[f32; 4]>, Vec<[f32; 4]>, Vec<f32>) {
    let n = params.probe_count() as usize;
    let probes = (0..n)
        .map(|p| [0.0, 0.0, 0.0, if p % 7 == 3 { PROBE_INACTIVE } else { 0.0 }])
        .collect();
    let variability = (0..n)
        .map(|p| {
            let variance = match p % 53 {
                0 => f32::NAN,
                1 => f32::INFINITY,
                2 => -1.0,
                3 => 1e12,
                _ => (0.3 * (rng.next_signed() + 1.0)).powi(2),
            };
            let mean = if p % 59 == 5 { f32::NAN } else { 1.0 };
            [mean, variance, (p % 13) as f32, (p % 40) as f32 * 5.0]
        })
        .collect();
    let importance = (0..n)
        .map(|p| match p % 61 {
            0 => f32::NAN,
            1 => -2.0,
            _ => 1.0 + rng.next_signed(),
        })
        .collect();
    (probes, variability, importance)
}

/// The GPU's header against the twin's, and against its own rules. The
/// shares are products and floors (exact on both sides), but the weights
/// divide (age_priority / (1 + age): 2.5 ULP on the GPU), so a share that
/// lies on a step may land a granule (twin::RAY_GRANULE rays) lower or
/// higher, and the leftover steps then pass to the next probe in order:
/// counts agree within a granule. Offsets are exact scans of the GPU's own
/// counts.
fn allocate<B: Backend>(gpu: &mut Gpu<'_, B>) -> Result<Vec<Check>, String> {
    let mut rng = Lcg::new(71);
    let mut checks = Vec::new();
    // Fewer probes than threads; several chunks of the scan (700 probes);
    // a scroll (the wrapped column weighs as new); a budget below the
    // floors (the floors win); one above all the rays (all capped). Every
    // run has events on every 9th probe, which weigh as new too and are
    // consumed (age 0, flag cleared).
    // The last run puts the probes past 3 windows (the older half) at
    // rest: they take their floors and leave the budget unspent.
    let never = f32::MAX;
    let runs: [(&str, [u32; 3], u32, bool, f32); 6] = [
        ("24 probes", [4, 3, 2], 24 * 40, false, never),
        ("700 probes", [10, 7, 10], 700 * 50, false, never),
        // Nearly every ray: past 65535 of them, so a grid of one-thread
        // groups goes 2-D.
        ("700 probes scrolled", [10, 7, 10], 700 * 95, true, never),
        ("budget below the floors", [4, 3, 2], 100, false, never),
        ("budget above every ray", [4, 3, 2], 24 * RAYS, false, never),
        ("700 probes, the older at rest", [10, 7, 10], 700 * 50, true, 3.0),
    ];
    for (label, counts, budget, scrolled, rest_after_windows) in runs {
        let mut params = params(counts, budget);
        params.rest_after_windows = rest_after_windows;
        if scrolled {
            params.scroll = [1, 0, 0];
            params.scroll_delta = [1, 0, 0];
        }
        let (probes, variability, importance) = inputs(&params, &mut rng);
        let n = params.probe_count() as usize;
        // A change (1) and a switched light (3) on every 9th probe.
        let events: Vec<u32> = (0..n)
            .map(|p| match p % 9 {
                4 => 1,
                7 => 3,
                _ => 0,
            })
            .collect();
        let io = vec![
            (1, Io::InOut(vec![0u8; 4 * (2 * n + 2)])),
            (
                14,
                Io::Input(BufferKind::Uniform, bytemuck::bytes_of(&params).to_vec()),
            ),
            (
                17,
                Io::Input(BufferKind::Storage, bytemuck::cast_slice(&probes).to_vec()),
            ),
            (19, Io::InOut(bytemuck::cast_slice(&variability).to_vec())),
            (
                20,
                Io::Input(BufferKind::Storage, bytemuck::cast_slice(&importance).to_vec()),
            ),
            (21, Io::InOut(u32_bytes(&events))),
            (22, Io::InOut(vec![0u8; 16])),
        ];
        // The 700-probe runs compile the trace's workgroup as 1 thread: a
        // group a ray, so the scrolled run's grid goes 2-D.
        let workgroup = if n > 65 { 1 } else { 64 };
        gpu.recompile(&[("TRACE_WORKGROUP_SIZE", f64::from(workgroup))])?;
        let out = gpu.run_groups(&io, [1, 1, 1], 1)?;
        let got = &out[0];
        let want = twin::allocate_rays(&params, &probes, &variability, &importance, &events);
        checks.push(compare_words(
            &format!("{label}: the trace's grid for the rays allocated"),
            &out[3][..3],
            &twin::trace_dispatch(got[2 * n], workgroup),
            0,
            Tolerance::EXACT,
            |i| format!("word {i}"),
        ));
        let (mut stats, mut flags) = (variability.clone(), events.clone());
        twin::consume_events(&mut stats, &mut flags);
        let stats: Vec<u32> = stats.iter().flatten().map(|v| v.to_bits()).collect();
        checks.push(compare_words(
            &format!("{label}: statistics after the events"),
            &out[1],
            &stats,
            0,
            Tolerance::EXACT,
            |i| format!("probe {} component {}", i / 4, i % 4),
        ));
        checks.push(compare_words(
            &format!("{label}: events consumed"),
            &out[2],
            &flags,
            0,
            Tolerance::EXACT,
            |i| format!("probe {i}"),
        ));
        checks.push(rule(
            &format!("{label}: counts within a granule of the twin"),
            "the weights' f32 division (2.5 ULP on the GPU) may tip a share across a step",
            n,
            (0..n)
                .filter(|&p| got[2 * p + 1].abs_diff(want[2 * p + 1]) > twin::RAY_GRANULE)
                .map(|p| format!("probe {p}: {} rays, twin {}", got[2 * p + 1], want[2 * p + 1])),
        ));
        checks.push(header_rules(label, &params, &probes, got));
    }
    Ok(checks)
}

/// Spans contiguous from 0 in probe order, the total their sum, each count
/// between the probe's floor and the full rays, and (when the floors fit)
/// the total within the budget.
fn header_rules(label: &str, params: &VolumeParams, probes: &[[f32; 4]], header: &[u32]) -> Check {
    let n = params.probe_count() as usize;
    let mut failures = Vec::new();
    let mut next = 0u32;
    let mut floors = 0u32;
    for p in 0..n {
        let (first, count) = (header[2 * p], header[2 * p + 1]);
        let floor = if !params.probe_restarted(p as u32) && probes[p][3] == PROBE_INACTIVE {
            FIXED
        } else {
            FIXED + params.min_rotated_rays
        };
        floors += floor;
        if first != next {
            failures.push(format!("probe {p}: first slot {first}, expected {next}"));
        }
        if !(floor..=RAYS).contains(&count) {
            failures.push(format!("probe {p}: {count} rays, outside {floor}..={RAYS}"));
        }
        next = next.wrapping_add(count);
    }
    if header[2 * n] != next {
        failures.push(format!("total {}, counts sum to {next}", header[2 * n]));
    }
    if floors <= params.ray_budget && next > params.ray_budget {
        failures.push(format!("{next} rays spent of a budget of {}", params.ray_budget));
    }
    rule(
        &format!("{label}: spans, floors and the budget"),
        "integer bookkeeping",
        n,
        failures,
    )
}

/// A volume under half the full rays, with importances from 0.2 to 2.2 so
/// that the probes' counts differ, after `updates` updates; and the checks
/// on what it spent.
fn budgeted<B: Backend>(
    backend: &B,
    scene: &ddgi::scene::Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: usize,
) -> Result<(ProbeVolume<B>, Vec<Check>), String> {
    let e = |e: ddgi::probe_volume::VolumeError| e.to_string();
    let probes = grid.probe_count();
    let budget = probes * settings.rays_per_probe / 2;
    let settings = VolumeSettings {
        ray_budget: Some(ray_budget(budget)),
        ..settings
    };
    let mut volume = updated(backend, scene, grid, settings, 0)?;
    let importance: Vec<f32> = (0..probes).map(|p| 0.2 + (p % 11) as f32 * 0.2).collect();
    // Refused, and nothing written: a short list, a NaN, a negative.
    let mut hostile = vec![importance[..importance.len() - 1].to_vec()];
    for bad in [f32::NAN, -1.0] {
        let mut list = importance.clone();
        list[1] = bad;
        hostile.push(list);
    }
    let accepted: Vec<String> = hostile
        .iter()
        .filter(|list| volume.set_importance(backend, list).is_ok())
        .map(|list| format!("accepted {} values", list.len()))
        .collect();
    // Without a budget there is nothing to weigh: refused by name.
    let plain = VolumeSettings {
        ray_budget: None,
        ..settings
    };
    let mut plain = updated(backend, scene, grid, plain, 0)?;
    let unbudgeted = match plain.set_importance(backend, &importance) {
        Err(VolumeError::NoBudget {
            what: "probe importance",
        }) => None,
        other => Some(format!("without a budget: {other:?}")),
    };
    let refusals = rule(
        "set_importance refuses a wrong length, NaN, negatives and a volume without a budget",
        "input rules",
        hostile.len() + 1,
        accepted.into_iter().chain(unbudgeted),
    );
    volume.set_importance(backend, &importance).map_err(e)?;
    for _ in 0..updates {
        volume.update(backend).map_err(e)?;
    }
    let counts = volume.ray_counts(backend).map_err(e)?;
    let spent: u32 = counts.iter().sum();
    let floor = settings.traced_fixed_rays() + 8;
    let full = settings.rays_per_probe;
    let mut failures = Vec::new();
    if spent > budget {
        failures.push(format!("{spent} rays spent of {budget}"));
    }
    if spent + probes < budget {
        failures.push(format!("{spent} rays spent: more than a ray per probe of {budget} unspent"));
    }
    let (least, most) = (counts.iter().min(), counts.iter().max());
    if least == most {
        failures.push(format!("every probe traced {least:?} rays: importance moved none"));
    }
    failures.extend(
        counts
            .iter()
            .enumerate()
            .filter(|&(_, c)| !(floor..=full).contains(c))
            .map(|(p, c)| format!("probe {p}: {c} rays outside {floor}..={full}")),
    );
    let check = rule(
        "rays spent: within the budget, all of it but rounding, uneven by importance",
        "integer bookkeeping",
        counts.len(),
        failures,
    );
    Ok((volume, vec![refusals, check]))
}

/// A budgeted volume's every texel against pi, after `updates` updates.
fn every_texel_pi<B: Backend>(
    backend: &B,
    scene: &ddgi::scene::Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: usize,
    tolerance: Tolerance,
) -> Result<(Vec<Check>, Vec<u32>), String> {
    let (volume, mut checks) = budgeted(backend, scene, grid, settings, updates)?;
    let maps = volume.read_maps(backend).map_err(|e| e.to_string())?;
    let got = texels(volume.params(), &maps.irradiance, None);
    checks.push(compare_f32(
        "every texel -> pi under a budget",
        &got,
        &vec![PI; got.len()],
        tolerance,
        |i| format!("texel {}", i / 3),
    ));
    Ok((checks, maps.irradiance))
}

/// physics_sky_only under a budget: one update (hysteresis 0) reads
/// exactly pi L in every texel whatever a probe's count, to the 1e-5 that
/// pow to 1/5 and back allows.
fn sky<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let settings = VolumeSettings {
        rays_per_probe: 96,
        ..Default::default()
    };
    let tolerance = Tolerance {
        ulp: 0,
        abs: PI * 1e-5,
        reason: "analytic pi L, to 1e-5 relative",
    };
    every_texel_pi(backend, &builtin::sky_only(), SKY_GRID, settings, 1, tolerance)
}

/// physics_furnace under a budget: every texel still converges to pi
/// (1%). A probe with n of the 128 rays blends at 0.7^(n / 128), so it
/// needs up to 128 / n times the updates: 90 instead of 30 for the probes
/// at the floor, 40 of 128.
fn furnace<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let settings = VolumeSettings {
        rays_per_probe: 128,
        hysteresis: 0.7,
        ..Default::default()
    };
    let tolerance = Tolerance {
        ulp: 0,
        abs: PI * 0.01,
        reason: "analytic pi with all bounces, 1%",
    };
    every_texel_pi(backend, &builtin::furnace(), FURNACE_GRID, settings, 90, tolerance)
}

/// The dynamic box: 20 updates under a budget, then an event, then one
/// update. The probes within 0.1 m of what changed are touched (by the
/// host's rule, recomputed here from the scene): their statistics start
/// over (1 update, or 0 for one no front face reaches, against 21 for the
/// rest) and they take more rays than the untouched ones on average,
/// within the same budget. Two events: the cube moves (frame 30 of
/// builtin::dynamic_frame: where it was and where it is), which leaves the
/// irradiance's updates as they were (20 or 21); and the ceiling lamp's
/// material goes dark (frame 70: a switch; only the top layer of probes
/// lies within 0.1 m of it), which restarts them too (1 or 0).
fn events<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let e = |e: ddgi::probe_volume::VolumeError| e.to_string();
    let (scene, _) = builtin::dynamic().validate().map_err(|e| e.to_string())?;
    let grid = ProbeGrid::cell_centres([0.0; 3], [0.556, 0.5488, 0.5592], [4, 4, 4]);
    let budget = 64 * 48;
    let settings = VolumeSettings {
        rays_per_probe: 64,
        hysteresis: 0.8,
        ray_budget: Some(ray_budget(budget)),
        ..Default::default()
    };
    let (moved, _) = builtin::dynamic_frame(&scene, 30);
    let (_, dark) = builtin::dynamic_frame(&scene, 70);
    let params = VolumeParams::new(&grid, &settings, &ray_rotation(1, 0));
    let reach = ray_budget(0).event_reach;
    // The probes within `reach` of any of `boxes`.
    let near_boxes = |boxes: &[([f32; 3], [f32; 3])]| -> Vec<bool> {
        (0..grid.probe_count())
            .map(|p| {
                let q = params.probe_grid_position(p);
                boxes.iter().any(|(lo, hi)| {
                    let d2: f32 = (0..3)
                        .map(|k| (lo[k] - q[k]).max(q[k] - hi[k]).max(0.0).powi(2))
                        .sum();
                    d2 <= reach * reach
                })
            })
            .collect()
    };
    let cube = scene.instances.len() - 1;
    let cube_boxes: Vec<_> = [&scene.instances[cube], &moved[cube]]
        .iter()
        .filter_map(|i| scene.instance_bounds(i, |_| true))
        .collect();
    let lamp_boxes: Vec<_> = scene
        .instances
        .iter()
        .filter_map(|i| scene.instance_bounds(i, |m| m == 3))
        .collect();
    let mut checks = Vec::new();
    let mut bits = Vec::new();
    for lamp in [false, true] {
        let mut volume = updated(backend, &scene, grid, settings, 20)?;
        // Probes no front face reaches (inside a block) never count an
        // update: they say nothing here.
        let before = volume.variability(backend).map_err(e)?;
        let seen: Vec<usize> = (0..before.len()).filter(|&p| before[p].updates == 20).collect();
        if lamp {
            volume.set_materials(backend, &dark).map_err(e)?;
        } else {
            volume.set_instances(backend, &moved).map_err(e)?;
        }
        volume.update(backend).map_err(e)?;
        let after = volume.variability(backend).map_err(e)?;
        let ages: Vec<u32> = after.iter().map(|v| v.updates).collect();
        let warm: Vec<u32> = after.iter().map(|v| v.irradiance_updates).collect();
        let counts = volume.ray_counts(backend).map_err(e)?;
        let near = near_boxes(if lamp { &lamp_boxes } else { &cube_boxes });
        let touched: Vec<usize> = seen.iter().copied().filter(|&p| near[p]).collect();
        let untouched: Vec<usize> = seen.iter().copied().filter(|&p| !near[p]).collect();
        let mean = |set: &[usize]| {
            set.iter().map(|&p| f64::from(counts[p])).sum::<f64>() / set.len().max(1) as f64
        };
        let mut failures = Vec::new();
        if touched.is_empty() || untouched.is_empty() {
            failures.push(format!(
                "{} touched, {} untouched of {} seen: the event must touch some, not all",
                touched.len(),
                untouched.len(),
                seen.len()
            ));
        }
        let restarted = |p: usize| ages[p] <= 1 && (warm[p] <= 1) == lamp;
        failures.extend(touched.iter().filter(|&&p| !restarted(p)).map(|&p| {
            format!("touched probe {p}: age {}, irradiance updates {}", ages[p], warm[p])
        }));
        failures.extend(
            untouched
                .iter()
                .filter(|&&p| ages[p] != 21 || warm[p] != 21)
                .map(|&p| format!("untouched probe {p}: age {}, irradiance updates {}, not 21", ages[p], warm[p])),
        );
        // Probe p's grid layer is (p / 4) % 4; the top one is 3.
        if lamp {
            failures.extend(
                touched
                    .iter()
                    .filter(|&&p| (p / 4) % 4 != 3)
                    .map(|p| format!("probe {p} touched, below the top layer")),
            );
        }
        let (near, far) = (mean(&touched), mean(&untouched));
        if near <= far {
            failures.push(format!("touched probes took {near:.1} rays on average, the rest {far:.1}"));
        }
        let spent: u32 = counts.iter().sum();
        if spent > budget {
            failures.push(format!("{spent} rays spent of {budget}"));
        }
        let what = if lamp {
            "the lamp switched off: the probes near it start over, their irradiance too"
        } else {
            "a moved instance: the probes near it start their statistics over"
        };
        checks.push(rule(
            &format!("{what} and take more rays"),
            "event bookkeeping",
            ages.len(),
            failures,
        ));
        bits.extend(volume.read_maps(backend).map_err(e)?.irradiance);
    }
    Ok((checks, bits))
}
