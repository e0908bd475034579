//! The browser column of `cargo xtask bench`: the same workload recorded
//! on wgpu-vulkan-wgsl and timed in headless Chromium (Tint, Dawn,
//! SwiftShader here) by WebGPU timestamp queries, through the live page's
//! bench mode (ddgi_conformance::webgpu::live). A browser is a process of
//! its own that cannot take turns with the Rust backends, so its samples
//! are one block after theirs: its ratios are of medians, block order, not
//! paired per round.

use crate::measure::{Workload, WARM_UP};
use crate::util::{spread, Spread};
use ddgi_conformance::webgpu::live::{self, LiveSetup};
use serde::Serialize;

/// As the Rust backends' `Samples::device`: ms per sample of trace, the two
/// blends, the whole update (its dispatches summed) and the gather.
pub struct BrowserSamples {
    pub device: [Vec<f64>; 5],
    /// e.g. `SwiftShader Device (Subzero), Chromium 156.0.8078.73`.
    pub adapter: String,
}

#[derive(Serialize)]
pub struct BrowserRow {
    pub kernel: &'static str,
    pub device_ms: Option<Spread>,
    /// Browser median over wgpu-vulkan-wgsl's (the recording backend, the
    /// same WGSL through naga), block order.
    pub over_wgpu_wgsl: Option<f64>,
}

#[derive(Serialize)]
pub struct BrowserReport {
    pub adapter: Option<String>,
    /// Why there is no column, where there is none.
    pub skipped: Option<String>,
    pub kernels: Vec<BrowserRow>,
}

pub fn run(workload: &Workload, samples: usize) -> Result<BrowserSamples, String> {
    let setup = LiveSetup {
        name: "cornell".into(),
        scene: workload.scene.clone(),
        grid: workload.grid,
        settings: workload.settings,
        // The pack always records a picture; the bench never draws it.
        view: live::cornell_view(16),
        probe_radius: 0.0,
        check_updates: 1,
        gather: workload.points.clone(),
    };
    let site = crate::util::root().join("target/ddgi/bench-webgpu");
    let times = live::bench(&site, &setup, samples, WARM_UP)?;
    let find = |names: &[String], want: &str| {
        names
            .iter()
            .position(|n| n.ends_with(want))
            .ok_or(format!("the browser timed no {want} dispatch"))
    };
    let trace = find(&times.update, "trace/main")?;
    let irradiance = find(&times.update, "blend_irradiance")?;
    let distance = find(&times.update, "blend_distance")?;
    let gather = find(&times.gather, "gather/main")?;
    let ms = |ns: f64| ns / 1e6;
    let column = |i: usize| times.update_ns.iter().map(|s| ms(s[i])).collect::<Vec<_>>();
    Ok(BrowserSamples {
        device: [
            column(trace),
            column(irradiance),
            column(distance),
            times.update_ns.iter().map(|s| ms(s.iter().sum())).collect(),
            times.gather_ns.iter().map(|s| ms(s[gather])).collect(),
        ],
        adapter: format!("{}, {}", times.adapter, times.browser),
    })
}

/// The column beside `wgsl`'s medians (wgpu-vulkan-wgsl, per kernel).
pub fn report(
    result: Result<BrowserSamples, String>,
    kernels: &[&'static str; 5],
    wgsl: &[Option<f64>; 5],
) -> BrowserReport {
    let samples = match result {
        Ok(s) => s,
        Err(why) => {
            println!("\nwebgpu-chromium: skipped: {why}");
            return BrowserReport {
                adapter: None,
                skipped: Some(why),
                kernels: Vec::new(),
            };
        }
    };
    println!(
        "\nwebgpu-chromium on {} (WebGPU timestamps; one block after the others):",
        samples.adapter
    );
    println!(
        "{:<17} {:>22} {:>16}",
        "kernel (ms)", "browser", "/ wgpu-vk-wgsl"
    );
    let rows: Vec<BrowserRow> = kernels
        .iter()
        .zip(&samples.device)
        .zip(wgsl)
        .map(|((kernel, ms), wgsl)| {
            let device_ms = spread(ms.clone());
            let over = device_ms.zip(*wgsl).map(|(b, w)| b.median / w);
            println!(
                "{kernel:<17} {:>22} {:>16}",
                device_ms.map_or("-".into(), |s| format!(
                    "{:.2} [{:.2}-{:.2}]",
                    s.median, s.p10, s.p90
                )),
                over.map_or("-".into(), |r| format!("x{r:.2}")),
            );
            BrowserRow {
                kernel,
                device_ms,
                over_wgpu_wgsl: over,
            }
        })
        .collect();
    println!("(median [p10-p90]; the ratio is of medians, block order, not paired)");
    BrowserReport {
        adapter: Some(samples.adapter),
        skipped: None,
        kernels: rows,
    }
}
