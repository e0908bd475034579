//! The points of one scene's rays axis (the base, a fixed count below it,
//! the adaptive budgets) timed against each other on one backend: a volume
//! per point at the base spacing, their updates interleaved round by round
//! (`measure::sample`), so each ratio to the base pairs two samples of the
//! same round and a drift in machine load lands on all alike. The sweep's
//! own device ms time each point in its own block, minutes apart, which
//! moved the same point up to 30% between runs. The trace pass is timed
//! apart from the whole update: a budget spends fewer rays in the trace,
//! while the blends' per-texel work and the allocation do not shrink.
//! The volumes are fresh (two warm-up updates), so every probe has the
//! same age and a budget's shares are even: this times its cost per ray,
//! not the uneven shares of a converged volume. A budget whose probes rest
//! is first run until they all do (its steady cost in a still scene).

use super::Config;
use crate::measure::{sample, Order, Ratio};
use crate::util::spread;
use ddgi::backend::Backend;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::Scene;
use ddgi::volume::ProbeGrid;
use serde::Serialize;

/// Updates before the first sample: the first has no bounce term.
const WARM_UP: usize = 2;
const ROUNDS: usize = 9;

/// One point's interleaved times (medians, ms) and its speed-up over the
/// base (base / this point per round: above 1 is faster).
#[derive(Serialize, Clone)]
pub struct RaysTiming {
    pub scene: String,
    pub config: String,
    pub trace_ms: Option<f64>,
    pub update_ms: Option<f64>,
    pub trace_speedup: Option<Ratio>,
    pub update_speedup: Option<Ratio>,
    /// The update's speed-up over the axis's fixed count below the base
    /// (`FIXED`: its time / this point's, per round), what the budgets'
    /// front must beat (`dominance.rs`).
    pub update_speedup_over_fixed: Option<Ratio>,
}

/// The fixed count below the base on the rays axis.
pub const FIXED: &str = "rays 32";

/// Whether `label` is a point of the rays axis that is timed against the
/// base (512 rays a probe is left out: seconds per update on the maze).
pub fn on_rays_axis(label: &str) -> bool {
    label == "base" || label == FIXED || label.starts_with("ray budget")
}

/// Time `configs` (the base first) on `grid`, interleaved.
pub fn time<B: Backend>(
    backend: &B,
    scene_name: &str,
    scene: &Scene,
    grid: ProbeGrid,
    configs: &[&Config],
) -> anyhow::Result<Vec<RaysTiming>> {
    let mut volumes = Vec::new();
    for c in configs {
        let mut volume = ProbeVolume::new(backend, scene, grid, c.settings_on(&grid)?)?;
        for _ in 0..c.updates_to_rest() {
            volume.update(backend)?;
        }
        volumes.push(volume);
    }
    let taken = sample(
        &mut volumes,
        WARM_UP + ROUNDS,
        Order::Interleaved,
        |_, volume| {
            let t = volume.update(backend)?;
            Ok([t.trace_ns, t.total_ns()])
        },
    )?;
    // ms per round, past the warm-up; None where a sample had no timestamp.
    let series = |i: usize, part: usize| -> Option<Vec<f64>> {
        taken[i][WARM_UP..]
            .iter()
            .map(|s| s[part].map(|ns| ns / 1e6))
            .collect()
    };
    let median = |v: &Option<Vec<f64>>| v.clone().and_then(spread).map(|s| s.median);
    let fixed = configs.iter().position(|c| c.label == FIXED);
    let mut out = Vec::new();
    for (i, c) in configs.iter().enumerate() {
        let (trace, update) = (series(i, 0), series(i, 1));
        // This point's speed-up over point `to` in `part` (0 trace, 1 update).
        let over = |to: usize, part: usize, own: &Option<Vec<f64>>| {
            series(to, part)
                .zip(own.as_ref())
                .and_then(|(them, own)| Ratio::paired(&them, own))
        };
        out.push(RaysTiming {
            scene: scene_name.into(),
            config: c.label.clone(),
            trace_ms: median(&trace),
            update_ms: median(&update),
            trace_speedup: over(0, 0, &trace),
            update_speedup: over(0, 1, &update),
            update_speedup_over_fixed: fixed.and_then(|f| over(f, 1, &update)),
        });
    }
    Ok(out)
}

/// The markdown section: one row per point, its times and speed-ups.
pub fn markdown(backend: &str, rows: &[RaysTiming]) -> String {
    if rows.is_empty() {
        return String::new();
    }
    let mut s = format!(
        "\n## The rays axis, interleaved\n\nOn {backend}: one volume per point at the base \
         spacing, {ROUNDS} rounds of updates interleaved (the order reversed every other \
         round); median ms, and the speed-up over the base as the median of the per-round \
         ratios base / point [p10-p90], `?` where that spread holds 1.\n\n\
         | scene | config | trace ms | trace speed-up | update ms | update speed-up |\n\
         |---|---|---|---|---|---|\n"
    );
    let ms = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.2}"));
    let ratio = |r: Option<Ratio>| r.map_or("-".into(), |r| r.to_string());
    for r in rows {
        s += &format!(
            "| {} | {} | {} | {} | {} | {} |\n",
            r.scene,
            r.config,
            ms(r.trace_ms),
            ratio(r.trace_speedup),
            ms(r.update_ms),
            ratio(r.update_speedup)
        );
    }
    s
}
