//! `cargo xtask bench probes [--out DIR]`: trace cost against the active
//! fraction of probes. On the maze (walls 2 m high), grids that reach ever
//! higher above the walls hold more probes that see nothing within their
//! cells; with classification those go inactive and trace only their fixed
//! rays. Per grid: the active fraction, and the trace's device time per
//! update (median of 10) with classification off and on. A benchmark, not
//! a test: nothing here asserts a speed.

use crate::util::spread;
use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::{builtin, Scene};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_targets::Target;
use serde_json::json;

struct Row {
    height: f32,
    probes: u32,
    active: f64,
    off_ms: f64,
    on_ms: f64,
}

fn trace_ms<B: Backend>(
    backend: &B,
    scene: &Scene,
    grid: ProbeGrid,
    classification: bool,
) -> anyhow::Result<(f64, f64)> {
    let settings = VolumeSettings {
        rays_per_probe: 256,
        classification,
        ..Default::default()
    };
    let mut v = ProbeVolume::new(backend, scene, grid, settings)?;
    // Two updates to classify, one more to warm up.
    for _ in 0..3 {
        v.update(backend)?;
    }
    let mut samples = Vec::with_capacity(10);
    for _ in 0..10 {
        let t = v.update(backend)?;
        samples.push(t.trace_ns.context("no timestamps")? * 1e-6);
    }
    let census = v.probe_census(backend)?;
    let median = spread(samples).map_or(f64::NAN, |s| s.median);
    Ok((median, census.active_fraction()))
}

/// Trace time without and with classification, per height of the grid.
fn rows<B: Backend>(backend: &B, scene: &Scene, heights: &[f32]) -> anyhow::Result<Vec<Row>> {
    let (lo, hi) = scene.bounds().context("empty scene")?;
    let mut rows = Vec::new();
    for &height in heights {
        let top = [hi[0], lo[1] + height, hi[2]];
        let grid = ProbeGrid::cell_centres(lo, top, [12, (height / 0.5) as u32, 12]);
        let (off_ms, _) = trace_ms(backend, scene, grid, false)?;
        let (on_ms, active) = trace_ms(backend, scene, grid, true)?;
        rows.push(Row {
            height,
            probes: grid.probe_count(),
            active,
            off_ms,
            on_ms,
        });
    }
    Ok(rows)
}

pub fn run(out: std::path::PathBuf) -> anyhow::Result<()> {
    let scene = builtin::maze(2000).validate()?.0;
    let heights = [2.0, 4.0, 8.0];
    let target = Target::AshVulkanSpirv;
    let rows = target
        .open_for_timing()
        .map_err(anyhow::Error::from)
        .and_then(|backend| rows(&backend, &scene, &heights))?;
    println!(
        "maze (2000 triangles), 12 x n x 12 probes, 256 rays, {}:",
        target.name()
    );
    println!(
        "{:>8} {:>7} {:>8} {:>12} {:>12} {:>7}",
        "height", "probes", "active", "trace off", "trace on", "on/off"
    );
    let mut json_rows = Vec::new();
    for r in &rows {
        println!(
            "{:>6} m {:>7} {:>7.1}% {:>9.2} ms {:>9.2} ms {:>7.3}",
            r.height,
            r.probes,
            100.0 * r.active,
            r.off_ms,
            r.on_ms,
            r.on_ms / r.off_ms
        );
        json_rows.push(json!({
            "height_m": r.height, "probes": r.probes, "active_fraction": r.active,
            "trace_ms_classification_off": r.off_ms, "trace_ms_classification_on": r.on_ms,
        }));
    }
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let path = out.join("bench_probes.json");
    std::fs::write(&path, serde_json::to_string_pretty(&json_rows)?)
        .with_context(|| format!("writing {}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}
