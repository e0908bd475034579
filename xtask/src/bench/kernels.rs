//! `cargo xtask bench [--out DIR] [--block-order]`: every kernel of the
//! update, the whole update and the gather kernel on every backend
//! present, timed by GPU timestamps (warm-up, then SAMPLES samples: median
//! and the 10th..90th percentile spread), with the host time to record and
//! submit a frame. Every backend and its volume is opened first, then the
//! samples are interleaved (round i takes one sample of each backend, the
//! order reversed every other round), so a drift in machine load lands on
//! all alike; `--block-order` takes them backend after backend instead, as
//! before, to compare. Each ratio column is the median of the per-round
//! ratios with their p10-p90, flagged `?` when that spread holds 1.0 (wider
//! than the effect it claims). Also: update time against probes x rays (a
//! linear fit and its R^2) and against triangles, and every kernel from
//! `spirv-opt -O`, interleaved with the plain kernels on the same backend
//! and checked bit-identical. Writes bench.json (with each adapter's name
//! and driver) to DIR, by default target/ddgi. Where Chromium is installed,
//! a browser column (browser.rs): the same workload through WebGPU, timed
//! by its timestamp queries. A benchmark: the targets are reported, never
//! asserted.

use crate::measure::{samples, Measure, Order, Ratio, Samples, Workload, WARM_UP};
use crate::util::{spread, Spread};
use anyhow::Context as _;
use ddgi::backend::BackendInfo;
use ddgi::probe_volume::PrepareKernel;
use ddgi::scene::builtin;
use ddgi_targets::{AnyBackend, Target};
use serde::Serialize;
use std::path::PathBuf;

const KERNELS: [&str; 5] = [
    "trace",
    "blend_irradiance",
    "blend_distance",
    "update",
    "gather",
];

/// The ratio columns: a name, the numerator, the denominator.
const RATIOS: [(&str, Target, Target); 3] = [
    ("ash/pass", Target::AshVulkanSpirv, Target::WgpuVulkanSpirv),
    ("wgsl/pass", Target::WgpuVulkanWgsl, Target::WgpuVulkanSpirv),
    ("GL/Vk", Target::WgpuGlGlsl, Target::WgpuVulkanSpirv),
];

const FLAG_LEGEND: &str =
    "?: spread wider than the effect (p10-p90 of the per-round ratios holds 1.0)";

/// Replace a kernel's SPIR-V with `spirv-opt -O`'s output.
fn spirv_opt(kernel: &mut ddgi::CompiledKernel) -> Result<(), String> {
    spirv_opt_with_context(kernel).map_err(|e| format!("{e:#}"))
}

fn spirv_opt_with_context(kernel: &mut ddgi::CompiledKernel) -> anyhow::Result<()> {
    let dir = std::env::temp_dir().join(format!("ddgi-spirv-opt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let (input, output) = (dir.join("in.spv"), dir.join("out.spv"));
    std::fs::write(&input, bytemuck::cast_slice::<u32, u8>(&kernel.spirv))
        .with_context(|| format!("writing {}", input.display()))?;
    let status = std::process::Command::new("spirv-opt")
        .args(["-O", "--target-env=vulkan1.1"])
        .arg(&input)
        .arg("-o")
        .arg(&output)
        .status()
        .map_err(|e| anyhow::anyhow!("spirv-opt: {e} (apt-get install spirv-tools)"))?;
    if !status.success() {
        return Err(anyhow::anyhow!("spirv-opt failed on {}", kernel.id));
    }
    let bytes = std::fs::read(&output).with_context(|| format!("reading {}", output.display()))?;
    kernel.spirv = bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    Ok(())
}

#[derive(Serialize)]
struct KernelRow {
    kernel: &'static str,
    backend: String,
    device_ms: Option<Spread>,
}

#[derive(Serialize)]
struct RatioRow {
    kernel: &'static str,
    column: &'static str,
    numerator: String,
    denominator: String,
    /// Of the per-round ratios; none when either backend lacks the kernel's
    /// timestamps.
    ratio: Option<Ratio>,
}

#[derive(Serialize)]
struct HostRow {
    backend: String,
    record_submit_ms: Option<Spread>,
    wall_ms_per_update: Option<Spread>,
}

#[derive(Serialize)]
struct OptRow {
    kernel: &'static str,
    backend: String,
    plain_ms: Option<f64>,
    optimised_ms: Option<f64>,
    /// Plain over optimised, per round (the two interleaved on one backend).
    speedup: Option<Ratio>,
    identical: bool,
    /// Over every map word and gathered value, read as f32: LLVM fuses
    /// multiply-adds by the code's shape, so reshaped SPIR-V may round
    /// differently without either being wrong.
    max_relative_difference: f64,
}

fn max_relative_difference(a: &[u32], b: &[u32]) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    a.iter()
        .zip(b)
        .filter(|(x, y)| x != y)
        .map(|(x, y)| {
            let (x, y) = (f64::from(f32::from_bits(*x)), f64::from(f32::from_bits(*y)));
            (x - y).abs() / x.abs().max(y.abs()).max(1e-30)
        })
        .filter(|d| !d.is_nan())
        .fold(0.0, f64::max)
}

#[derive(Serialize)]
struct Adapter {
    backend: String,
    device: String,
    driver: String,
    timestamps: bool,
}

impl From<&BackendInfo> for Adapter {
    fn from(i: &BackendInfo) -> Self {
        Self {
            backend: i.backend.clone(),
            device: i.device.clone(),
            driver: i.driver.clone(),
            timestamps: i.timestamps,
        }
    }
}

#[derive(Serialize)]
struct Report {
    workload: String,
    /// "interleaved" or "block": the order the backends' samples were taken in.
    order: String,
    samples: usize,
    adapters: Vec<Adapter>,
    kernels: Vec<KernelRow>,
    ratios: Vec<RatioRow>,
    host: Vec<HostRow>,
    spirv_opt: Vec<OptRow>,
    scaling: super::scaling::Scaling,
    /// The same workload in headless Chromium's WebGPU.
    browser: super::browser::BrowserReport,
}

fn median_of(s: &Samples, k: usize) -> Option<f64> {
    spread(s.device[k].clone()).map(|s| s.median)
}

fn samples_of(results: &[(Target, Samples)], t: Target) -> Option<&Samples> {
    results.iter().find(|(x, _)| *x == t).map(|(_, s)| s)
}

/// Column `(_, a, b)` of [`RATIOS`] for kernel `k`, from paired samples.
fn ratio_of(results: &[(Target, Samples)], k: usize, a: Target, b: Target) -> Option<Ratio> {
    let (a, b) = (samples_of(results, a)?, samples_of(results, b)?);
    Ratio::paired(&a.device[k], &b.device[k])
}

pub fn run(out_dir: PathBuf, order: Order) -> anyhow::Result<()> {
    let samples = samples();
    let workload = Workload::new(builtin::cornell(), 6, 256)?.with_gather(4096);
    let label = "cornell, 6x6x6 probes, 256 rays, defaults otherwise; gather of 4096 points";
    let order_name = match order {
        Order::Interleaved => "interleaved",
        Order::Block => "block",
    };
    println!("bench: {label}; {samples} samples after {WARM_UP} warm-up, {order_name} order");
    let mut adapters = Vec::new();
    let mut opened: Vec<(Target, AnyBackend)> = Vec::new();
    for target in Target::ALL {
        match target.probe() {
            Ok(info) => adapters.push(info),
            Err(e) => {
                println!("skipped {}: {e}", target.name());
                continue;
            }
        }
        opened.push((target, target.open_for_timing()?));
    }
    let plain: &PrepareKernel = &|_| Ok(());
    let subjects: Vec<_> = opened.iter().map(|(_, b)| (b, plain)).collect();
    let measured = Measure::of(&workload, samples).run_all(&subjects, order)?;
    let results: Vec<(Target, Samples)> = opened.iter().map(|(t, _)| *t).zip(measured).collect();
    let mut kernels = Vec::new();
    let mut ratios = Vec::new();
    for (k, name) in KERNELS.iter().enumerate() {
        for (t, s) in &results {
            kernels.push(KernelRow {
                kernel: name,
                backend: t.name().into(),
                device_ms: spread(s.device[k].clone()),
            });
        }
        for (column, a, b) in RATIOS {
            ratios.push(RatioRow {
                kernel: name,
                column,
                numerator: a.name().into(),
                denominator: b.name().into(),
                ratio: ratio_of(&results, k, a, b),
            });
        }
    }
    print_table(&results, &adapters);
    let wgsl: [Option<f64>; 5] = std::array::from_fn(|k| {
        samples_of(&results, Target::WgpuVulkanWgsl).and_then(|s| median_of(s, k))
    });
    let browser = super::browser::report(super::browser::run(&workload, samples), &KERNELS, &wgsl);
    let host: Vec<HostRow> = results
        .iter()
        .map(|(t, s)| HostRow {
            backend: t.name().into(),
            record_submit_ms: spread(s.host_ms.clone()),
            wall_ms_per_update: spread(s.wall_ms.clone()),
        })
        .collect();
    println!("\nhost ms to record and submit one update (median), and wall ms per update:");
    for h in &host {
        println!(
            "  {:<20} {:>9} {:>11}",
            h.backend,
            h.record_submit_ms
                .map_or("-".into(), |s| format!("{:.3}", s.median)),
            h.wall_ms_per_update
                .map_or("-".into(), |s| format!("{:.1}", s.median)),
        );
    }
    // spirv-opt -O, on the SPIR-V rows: plain and optimised interleaved on
    // one backend.
    let mut spirv_opt_rows = Vec::new();
    println!("\nspirv-opt -O (median device ms, plain -> optimised; speedup per round [p10-p90]):");
    for target in [Target::AshVulkanSpirv, Target::WgpuVulkanSpirv] {
        let Some((_, backend)) = opened.iter().find(|(t, _)| *t == target) else {
            continue;
        };
        let pair = [(backend, plain), (backend, &spirv_opt as &PrepareKernel)];
        let [plain_s, opt] =
            <[Samples; 2]>::try_from(Measure::of(&workload, samples).run_all(&pair, order)?)
                .map_err(|_| anyhow::anyhow!("two subjects, two results"))?;
        let identical = opt.fingerprint == plain_s.fingerprint;
        let max_diff = max_relative_difference(&plain_s.fingerprint, &opt.fingerprint);
        for (k, name) in KERNELS.iter().enumerate() {
            let (a, b) = (median_of(&plain_s, k), median_of(&opt, k));
            let speedup = Ratio::paired(&plain_s.device[k], &opt.device[k]);
            println!(
                "  {:<18} {:<17} {:>9} -> {:>9}  x{:<21}  {}",
                target.name(),
                name,
                a.map_or("-".into(), |v| format!("{v:.3}")),
                b.map_or("-".into(), |v| format!("{v:.3}")),
                speedup.map_or("-".into(), |r| r.to_string()),
                if identical {
                    "identical maps and gather".to_string()
                } else {
                    format!("maps and gather differ, at most {max_diff:.1e} relative")
                },
            );
            spirv_opt_rows.push(OptRow {
                kernel: name,
                backend: target.name().into(),
                plain_ms: a,
                optimised_ms: b,
                speedup,
                identical,
                max_relative_difference: max_diff,
            });
        }
    }
    println!("  ({FLAG_LEGEND})");
    let scaling = super::scaling::run()?;
    report_targets(&results, &host);
    let report = Report {
        workload: label.into(),
        order: order_name.into(),
        samples,
        adapters: adapters.iter().map(Adapter::from).collect(),
        kernels,
        ratios,
        host,
        spirv_opt: spirv_opt_rows,
        scaling,
        browser,
    };
    std::fs::create_dir_all(&out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let path = out_dir.join("bench.json");
    let json = serde_json::to_string_pretty(&report)?;
    std::fs::write(&path, json).with_context(|| format!("writing {}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn print_table(results: &[(Target, Samples)], adapters: &[BackendInfo]) {
    for a in adapters {
        println!("  {}: {} ({})", a.backend, a.device, a.driver);
    }
    print!("\n{:<17}", "kernel (ms)");
    for (t, _) in results {
        print!(" {:>22}", t.name());
    }
    println!();
    for (k, name) in KERNELS.iter().enumerate() {
        print!("{name:<17}");
        for (_, s) in results {
            let cell = spread(s.device[k].clone()).map_or("-".into(), |s| {
                format!("{:.2} [{:.2}-{:.2}]", s.median, s.p10, s.p90)
            });
            print!(" {cell:>22}");
        }
        println!();
    }
    println!("(median [p10-p90] of GPU timestamps)");
    print!("\n{:<17}", "ratio");
    for (column, _, _) in RATIOS {
        print!(" {column:>22}");
    }
    println!();
    for (k, name) in KERNELS.iter().enumerate() {
        print!("{name:<17}");
        for (_, a, b) in RATIOS {
            let cell = ratio_of(results, k, a, b).map_or("-".into(), |r| r.to_string());
            print!(" {cell:>22}");
        }
        println!();
    }
    println!(
        "(median [p10-p90] of the per-round ratios, sample i over sample i; \
         ash/pass: ash-vulkan-spirv / wgpu-vulkan-spirv, wgsl/pass: wgpu-vulkan-wgsl / \
         wgpu-vulkan-spirv, GL/Vk: wgpu-gl-glsl / wgpu-vulkan-spirv)\n({FLAG_LEGEND})"
    );
}

fn report_targets(results: &[(Target, Samples)], host: &[HostRow]) {
    println!("\ntargets (benchmarks, not tests):");
    for (k, name) in KERNELS.iter().enumerate() {
        let (ash, pass) = (Target::AshVulkanSpirv, Target::WgpuVulkanSpirv);
        if let Some(r) = ratio_of(results, k, ash, pass) {
            let met = if (0.95..=1.05).contains(&r.median) {
                "met"
            } else {
                "missed"
            };
            let note = if r.flagged {
                ", spread wider than the effect"
            } else {
                ""
            };
            println!(
                "  ash within 5% of wgpu-passthrough, {name}: x{:.3} [{:.3}-{:.3}] ({met}{note})",
                r.median, r.lo, r.hi
            );
        }
    }
    let host_of = |name: &str| {
        host.iter()
            .find(|h| h.backend == name)
            .and_then(|h| h.record_submit_ms)
            .map(|s| s.median)
    };
    if let Some((a, w)) = host_of("ash-vulkan-spirv").zip(host_of("wgpu-vulkan-spirv")) {
        let met = if a <= w { "met" } else { "missed" };
        println!("  ash host time <= wgpu's: {a:.3} ms vs {w:.3} ms ({met})");
    }
}
