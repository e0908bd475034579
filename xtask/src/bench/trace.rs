//! `cargo xtask bench trace`: probe-ray throughput per backend on cornell
//! and on the maze at three sizes, with the CPU twin's for scale. Device
//! time comes from GPU timestamps; absolute numbers on lavapipe are noise,
//! ratios within one run are what to read. No assertions: a benchmark.
//!
//! Then per scene the CPU twin's traversal counters over the same probe
//! rays (mean and p99) and a cost model's rays/s (model.rs: a model, not a
//! measurement), whose one prediction checkable here, the ratio of rays/s
//! between scenes, is printed beside lavapipe's measured ratio.

pub(super) mod model;
mod variants;

use super::trace_workload::Workload;
use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi::bvh::SceneBvh;
use ddgi::probe_volume::ProbeVolume;
use ddgi::reference::irradiance::Maps;
use ddgi::scene::builtin;
use ddgi::shade::ShadeBuffers;
use ddgi::volume::{ray_rotation, VolumeParams};
use ddgi_targets::Target;
use serde::Serialize;
use std::time::Instant;

const SAMPLES: usize = 5;

#[derive(Serialize)]
struct Row {
    scene: String,
    triangles: usize,
    backend: String,
    device: String,
    rays: u32,
    /// Median device time of the trace pass of one update (GPU timestamps).
    device_ms: Option<f64>,
    rays_per_second: Option<f64>,
}

/// Each workload's median trace time on `backend`.
fn bench<B: Backend>(
    backend: &B,
    workloads: &[Workload],
) -> anyhow::Result<Vec<(String, Option<f64>)>> {
    let mut out = Vec::new();
    for w in workloads {
        let mut volume = ProbeVolume::new(backend, &w.scene, w.grid, w.settings)?;
        volume.update(backend)?; // warm-up
        let mut times = Vec::new();
        for _ in 0..SAMPLES {
            if let Some(ns) = volume.update(backend)?.trace_ns {
                times.push(ns);
            }
        }
        times.sort_by(f64::total_cmp);
        out.push((w.name.clone(), times.get(times.len() / 2).copied()));
    }
    Ok(out)
}

pub fn run() -> anyhow::Result<()> {
    // DDGI_BENCH_PROBES=n: n^3 probes instead of 8^3 (a loaded machine
    // gets more rounds in the same time; ratios, not rays/s, carry over).
    let n: u32 = std::env::var("DDGI_BENCH_PROBES")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|n| (2..=64).contains(n))
        .unwrap_or(8);
    let mut workloads = vec![
        Workload::new("cornell", builtin::cornell(), n, 256)?,
        Workload::new("maze 1e4", builtin::maze(10_000), n, 256)?,
        Workload::new("maze 1e5", builtin::maze(100_000), n, 256)?,
    ];
    // DDGI_BENCH_QUICK=1 leaves out the million-triangle maze (minutes on
    // lavapipe); the model's checked ratios need only the first three.
    if std::env::var_os("DDGI_BENCH_QUICK").is_none_or(|v| v != "1") {
        workloads.push(Workload::new("maze 1e6", builtin::maze(1_000_000), n, 256)?);
    } else {
        println!("DDGI_BENCH_QUICK=1: maze 1e6 left out");
    }
    let mut rows = Vec::new();
    // DDGI_BENCH_BACKENDS=a,b times only those backends' rows (the
    // variants and the anchor run on ash regardless).
    let only = std::env::var("DDGI_BENCH_BACKENDS").ok();
    for target in Target::ALL {
        if only
            .as_deref()
            .is_some_and(|list| !list.split(',').any(|n| n == target.name()))
        {
            continue;
        }
        let info = match target.probe() {
            Ok(info) => info,
            Err(e) => {
                println!("skipped {}: {e}", target.name());
                continue;
            }
        };
        let backend = target.open_for_timing()?;
        for (name, ns) in bench(&backend, &workloads)? {
            let w = workloads
                .iter()
                .find(|w| w.name == name)
                .context("workload")?;
            rows.push(Row {
                scene: name,
                triangles: w.scene.triangle_count(),
                backend: target.name().into(),
                device: info.device.clone(),
                rays: w.rays(),
                device_ms: ns.map(|t| t / 1e6),
                rays_per_second: ns.map(|t| f64::from(w.rays()) / (t / 1e9)),
            });
        }
    }
    for w in &workloads {
        // The twin, single-threaded, on every ray of 8 probes spread
        // through the grid (first update: no bounce term, as timed above
        // after the first).
        let bvh = SceneBvh::build(&w.scene);
        let shade = ShadeBuffers::from_scene(&w.scene, w.settings.emitters);
        let params = VolumeParams::new(&w.grid, &w.settings, &ray_rotation(1, 0));
        let maps = Maps {
            params: &params,
            irradiance: &[],
            distance: &[],
            probes: &[],
        };
        let total = params.probe_count();
        let start = Instant::now();
        let mut traced = 0u32;
        for probe in (0..total).step_by((total as usize / 8).max(1)) {
            for ray in 0..params.rays_per_probe {
                std::hint::black_box(ddgi::reference::trace::trace_ray(
                    &bvh, &shade, &maps, probe, ray,
                ));
                traced += 1;
            }
        }
        let seconds = start.elapsed().as_secs_f64();
        rows.push(Row {
            scene: w.name.clone(),
            triangles: w.scene.triangle_count(),
            backend: "cpu-twin (1 thread)".into(),
            device: "host".into(),
            rays: traced,
            device_ms: Some(seconds * 1e3),
            rays_per_second: Some(f64::from(traced) / seconds),
        });
    }
    println!(
        "{:<10} {:>9} {:<22} {:>8} {:>11} {:>12}",
        "scene", "triangles", "backend", "rays", "device ms", "Mrays/s"
    );
    for r in &rows {
        let ms = r.device_ms.map_or("-".into(), |v| format!("{v:.2}"));
        let mrays = r
            .rays_per_second
            .map_or("-".into(), |v| format!("{:.3}", v / 1e6));
        println!(
            "{:<10} {:>9} {:<22} {:>8} {:>11} {:>12}",
            r.scene, r.triangles, r.backend, r.rays, ms, mrays
        );
    }
    let ash_trace = |scene: &str| {
        rows.iter()
            .find(|r| r.scene == scene && r.backend == Target::AshVulkanSpirv.name())
            .and_then(|r| r.rays_per_second)
    };
    // Each change alone against the previous kernel, up to 10^5 triangles
    // (the million-triangle maze takes minutes per variant on lavapipe).
    let small: Vec<&Workload> = workloads
        .iter()
        .filter(|w| w.scene.triangle_count() <= 200_000)
        .collect();
    let variant_rows = match Target::AshVulkanSpirv.open_for_timing() {
        Ok(backend) => variants::run(&backend, &small)?,
        Err(e) => {
            println!("variants skipped: {e}");
            Vec::new()
        }
    };
    // The trace kernel's rays/s on ash, previous and today's, from the
    // interleaved variants (today's from the table above past 10^5).
    let trace_pair = |scene: &str| {
        let rate = |variant: &str| {
            variant_rows
                .iter()
                .find(|r| r.scene == scene && r.variant == variant)
                .zip(workloads.iter().find(|w| w.name == scene))
                .map(|(r, w)| f64::from(w.rays()) / (r.trace_ms / 1e3))
        };
        [
            rate("previous"),
            rate("today (default)").or(ash_trace(scene)),
        ]
    };
    let counters: Vec<model::Counters> = workloads
        .iter()
        .map(|w| model::count(&w.name, &SceneBvh::build(&w.scene), &model::probe_rays(w)))
        .collect();
    let anchor = super::anchor::run(&workloads, &trace_pair)?;
    let closest = |scene: &str| {
        anchor
            .iter()
            .find(|a| a.scene == scene)
            .and_then(|a| a.closest_hit_rays_per_second)
    };
    let models = print_counters(&counters, &closest, &ash_trace);
    let dir = crate::util::root().join("target/ddgi");
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let path = dir.join("bench-trace.json");
    let json = serde_json::json!({
        "trace": rows,
        "embree_anchor": anchor,
        "counters": counters,
        "variants": variant_rows,
        "model": models,
    });
    std::fs::write(&path, serde_json::to_string_pretty(&json)?)
        .with_context(|| format!("writing {}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

/// The counters table, the model's rays/s on an H100 and on this CPU, and
/// the model's ratio between scenes against lavapipe's; the model's part
/// of bench-trace.json.
fn print_counters(
    counters: &[model::Counters],
    closest: &dyn Fn(&str) -> Option<f64>,
    trace: &dyn Fn(&str) -> Option<f64>,
) -> serde_json::Value {
    let h100 = model::Machine::h100_sxm();
    let cpu = model::Machine::this_cpu();
    println!(
        "\nPer probe ray (CPU twin's counters, closest hit; mean/p99), measured closest-hit on lavapipe (ash), and the MODEL (model.rs; not a measurement):"
    );
    println!(
        "{:<10} {:>9} {:>13} {:>13} {:>11} {:>15} {:>11} {:>20} {:>20}",
        "scene",
        "BVH MB",
        "node visits",
        "tri tests",
        "stack",
        "bytes loaded",
        "meas Mr/s",
        "model H100 Mr/s",
        "model CPU Mr/s"
    );
    let pair = |s: &model::Stat| format!("{:.1}/{:.0}", s.mean, s.p99);
    let mut scenes = Vec::new();
    for c in counters {
        let (h, hb) = model::predict(c, &h100);
        let (p, pb) = model::predict(c, &cpu);
        println!(
            "{:<10} {:>9.2} {:>13} {:>13} {:>11} {:>15} {:>11} {:>20} {:>20}",
            c.scene,
            c.footprint_bytes as f64 / 1e6,
            pair(&c.node_visits),
            pair(&c.triangle_tests),
            pair(&c.max_stack),
            pair(&c.bytes),
            closest(&c.scene).map_or("-".into(), |r| format!("{:.3}", r / 1e6)),
            format!("{:.0} ({hb})", h / 1e6),
            format!("{:.1} ({pb})", p / 1e6),
        );
        scenes.push(serde_json::json!({
            "scene": c.scene,
            "h100_rays_per_second": h,
            "h100_bound": hb,
            "cpu_rays_per_second": p,
            "cpu_bound": pb,
        }));
    }
    println!(
        "  model machines: {} ({}); {}",
        h100.name, h100.source, cpu.source
    );
    println!("Scene ratio, rays/s of cornell over each maze: model (this CPU) vs measured on lavapipe (ash):");
    let mut ratios = Vec::new();
    if let Some(base) = counters.first() {
        let (base_model, _) = model::predict(base, &cpu);
        for c in &counters[1..] {
            let predicted = base_model / model::predict(c, &cpu).0;
            let over = |f: &dyn Fn(&str) -> Option<f64>| Some(f(&base.scene)? / f(&c.scene)?);
            let (measured, measured_trace) = (over(closest), over(trace));
            let show = |x: Option<f64>| x.map_or("-".into(), |x| format!("{x:.2}"));
            println!(
                "  {} / {:<9} model {:>6.2}   measured closest-hit {:>6}   (trace kernel {})",
                base.scene,
                c.scene,
                predicted,
                show(measured),
                show(measured_trace)
            );
            ratios.push(serde_json::json!({
                "scenes": [base.scene, c.scene],
                "model": predicted,
                "measured_closest_hit": measured,
                "measured_trace_kernel": measured_trace,
            }));
        }
    }
    serde_json::json!({
        "note": "a cost model, not a measurement: see xtask/src/bench/trace/model.rs",
        "ops_per_node": model::OPS_PER_NODE,
        "ops_per_triangle": model::OPS_PER_TRIANGLE,
        "machines": [h100, cpu],
        "scenes": scenes,
        "scene_ratios": ratios,
    })
}
