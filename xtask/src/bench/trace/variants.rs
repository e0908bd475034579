//! Each candidate speed-up of the trace kernel alone against the kernel before it
//! (`TraceOptions::PREVIOUS`), and all together, on one backend: one volume
//! per variant over the same scene, their updates interleaved (one sample
//! per variant a round, the order reversed every other round), so a change
//! in machine load lands on all of them alike. Every variant traces the
//! same rays (the rotation follows the update count, which they share).
//!
//! Two more volumes of today's kernel, each with one shading term left
//! out, measure that term's share of the trace (issue 15's "the trace's
//! shading"): emitters seen by rays (no shadow ray to an emissive
//! triangle at a hit) and no bounce lookup (the volume restarts before
//! each update, so the trace reads no previous maps). They change the
//! result, so they are measurements, not candidates.

use super::super::trace_workload::Workload;
use crate::util::spread;
use ddgi::backend::Backend;
use ddgi::probe_volume::ProbeVolume;
use ddgi::shade::EmitterMode;
use ddgi::volume::TraceOptions;
use serde::Serialize;

const ROUNDS: usize = 9;

/// The variants: the previous kernel, each change alone, all of them,
/// and the default.
pub fn variants() -> [(&'static str, TraceOptions); 8] {
    let p = TraceOptions::PREVIOUS;
    [
        ("previous", p),
        (
            "coherent rays",
            TraceOptions {
                coherent_rays: true,
                ..p
            },
        ),
        (
            "entry distances",
            TraceOptions {
                entry_distances: true,
                ..p
            },
        ),
        (
            "gathered leaves",
            TraceOptions {
                gathered_leaves: true,
                ..p
            },
        ),
        (
            "skip zero weights",
            TraceOptions {
                skip_zero_weights: true,
                ..p
            },
        ),
        (
            "flat BVH",
            TraceOptions {
                flatten_static: true,
                ..p
            },
        ),
        ("all on", TraceOptions::ALL),
        ("today (default)", TraceOptions::default()),
    ]
}

/// The shading terms measured: a row's name and what it leaves out.
const SHADING: [(&str, Leaves); 2] = [
    ("no emitter shadow ray", Leaves::EmitterShadowRay),
    ("no bounce lookup", Leaves::BounceLookup),
];

#[derive(Clone, Copy, PartialEq)]
enum Leaves {
    EmitterShadowRay,
    BounceLookup,
}

#[derive(Serialize)]
pub struct VariantRow {
    pub scene: String,
    pub variant: String,
    /// Median device time of the trace pass (GPU timestamps).
    pub trace_ms: f64,
    /// Median device time of the whole update (trace, blends).
    pub update_ms: f64,
    /// Median over rounds of previous / this variant's trace time, p10, p90.
    pub trace_speedup: [f64; 3],
    pub update_speedup: [f64; 3],
    /// Shading rows only: the share of today's trace time the left-out
    /// term costs, 1 - variant / today per round (median, p10, p90).
    pub share_of_today: Option<[f64; 3]>,
}

pub fn run<B: Backend>(backend: &B, workloads: &[&Workload]) -> anyhow::Result<Vec<VariantRow>> {
    let mut rows = Vec::new();
    for w in workloads {
        let mut volumes = Vec::new();
        for (_, options) in variants() {
            let mut settings = w.settings;
            settings.trace = options;
            volumes.push(ProbeVolume::new(backend, &w.scene, w.grid, settings)?);
        }
        for (_, leaves) in SHADING {
            let mut settings = w.settings;
            settings.trace = TraceOptions::default();
            if leaves == Leaves::EmitterShadowRay {
                settings.emitters = EmitterMode::SeenByRays;
            }
            volumes.push(ProbeVolume::new(backend, &w.scene, w.grid, settings)?);
        }
        let today = variants().len() - 1;
        let no_bounce = variants().len()
            + SHADING
                .iter()
                .position(|(_, leaves)| *leaves == Leaves::BounceLookup)
                .unwrap_or(SHADING.len());
        eprintln!("  {}: {} volumes built", w.name, volumes.len());
        // Two warm-ups: the first update has no bounce term, the rest do.
        for v in &mut volumes {
            v.update(backend)?;
            v.update(backend)?;
        }
        let n = volumes.len();
        let mut trace = vec![Vec::new(); n];
        let mut total = vec![Vec::new(); n];
        for round in 0..ROUNDS {
            let order: Vec<usize> = if round % 2 == 0 {
                (0..n).collect()
            } else {
                (0..n).rev().collect()
            };
            let mut t = vec![None; n];
            for i in order {
                if i == no_bounce {
                    volumes[i].restart();
                }
                let timing = volumes[i].update(backend)?;
                t[i] = timing.trace_ns.zip(timing.total_ns());
            }
            eprintln!(
                "  {} round {round}: trace ms {:?}",
                w.name,
                t.iter()
                    .map(|x| x.map_or(f64::NAN, |(tr, _)| (tr / 1e4).round() / 1e2))
                    .collect::<Vec<_>>()
            );
            if t.iter().all(Option::is_some) {
                for i in 0..n {
                    let (tr, to) = t[i].unwrap_or_default();
                    trace[i].push(tr);
                    total[i].push(to);
                }
            }
        }
        // Per round, f(series[base], series[i]); its median, p10, p90.
        let per_round = |series: &[Vec<f64>], base: usize, i: usize, f: fn(f64, f64) -> f64| {
            let r: Vec<f64> = series[base]
                .iter()
                .zip(&series[i])
                .map(|(a, b)| f(*a, *b))
                .collect();
            spread(r).map_or([f64::NAN; 3], |s| [s.median, s.p10, s.p90])
        };
        let speedup = |a: f64, b: f64| a / b;
        let share = |today: f64, without: f64| 1.0 - without / today;
        let median = |v: &[f64]| spread(v.to_vec()).map_or(f64::NAN, |s| s.median / 1e6);
        let names = variants()
            .map(|(name, _)| (name, false))
            .into_iter()
            .chain(SHADING.map(|(name, _)| (name, true)));
        for (i, (name, shading)) in names.enumerate() {
            rows.push(VariantRow {
                scene: w.name.clone(),
                variant: name.into(),
                trace_ms: median(&trace[i]),
                update_ms: median(&total[i]),
                trace_speedup: per_round(&trace, 0, i, speedup),
                update_speedup: per_round(&total, 0, i, speedup),
                share_of_today: shading.then(|| per_round(&trace, today, i, share)),
            });
        }
    }
    println!(
        "\nEach change alone vs the previous kernel (ash-vulkan-spirv, {ROUNDS} interleaved rounds; speed-up = median of per-round previous/variant, [p10-p90]):"
    );
    println!(
        "{:<10} {:<18} {:>9} {:>22} {:>10} {:>22}",
        "scene", "variant", "trace ms", "trace speed-up", "update ms", "update speed-up"
    );
    let show = |r: &[f64; 3]| format!("{:.2} [{:.2}-{:.2}]", r[0], r[1], r[2]);
    for r in rows.iter().filter(|r| r.share_of_today.is_none()) {
        println!(
            "{:<10} {:<18} {:>9.2} {:>22} {:>10.2} {:>22}",
            r.scene,
            r.variant,
            r.trace_ms,
            show(&r.trace_speedup),
            r.update_ms,
            show(&r.update_speedup)
        );
    }
    println!(
        "\nThe trace's shading: today's kernel with one term left out (a measurement, not a candidate: it changes the result); share of today's trace time = median of per-round 1 - without / today, [p10-p90]:"
    );
    for r in &rows {
        if let Some(share) = &r.share_of_today {
            println!(
                "{:<10} {:<22} {:>9.2} ms   {:>5.0}% [{:.0}-{:.0}%]",
                r.scene,
                r.variant,
                r.trace_ms,
                100.0 * share[0],
                100.0 * share[1],
                100.0 * share[2]
            );
        }
    }
    Ok(rows)
}
