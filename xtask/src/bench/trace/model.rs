//! The counters of `bench trace` and a cost model over them.
//!
//! Counters: the CPU twin's traversal ([`ddgi::reference::bvh::trace_counted`],
//! the same walk as kernels/lib/bvh.wgsl) over every probe ray of one
//! update, closest hit with no distance limit, as the closest-hit kernel
//! traces them. Per ray: node visits, triangle tests, the deepest the two
//! stacks got together, and the bytes the kernel loads from the BVH buffers
//! in their GPU layout (32 per node, 48 per triangle, 64 per instance).
//!
//! The model, a MODEL and not a measurement. Per ray,
//!
//! ```text
//! time = max(dram_bytes / bandwidth,
//!            (node_loads * OPS_PER_NODE + triangle_tests * OPS_PER_TRIANGLE)
//!                / (units * lanes * clock))
//! dram_bytes = bytes_loaded * max(0, 1 - cache / footprint)
//! ```
//!
//! and rays/s = 1 / time. Its assumptions: rays fetch uniformly over the
//! BVH's footprint (nodes, triangles, instances), so the fraction of the
//! footprint that fits in the last cache is served from it and the rest
//! comes from DRAM at full bandwidth; no reuse between rays beyond that
//! (incoherent probe rays), no latency limits (enough rays in flight), every
//! lane busy (no divergence), and a node fetch (one slab test) and a
//! triangle test cost a fixed number of lane operations. So it is an upper
//! bound whose absolute value means little; what it can be checked on is
//! the ratio between scenes, which is what `bench trace` compares against
//! lavapipe.

use super::super::trace_workload::Workload;
use ddgi::bvh::SceneBvh;
use ddgi::reference::bvh::{trace_counted, INSTANCE_BYTES, NODE_BYTES, TRIANGLE_BYTES};
use serde::Serialize;

/// Lane operations of one node fetch and slab test (6 subtract-multiply,
/// 6 min/max, 4 compares and the push logic).
pub const OPS_PER_NODE: f64 = 20.0;
/// Lane operations of one watertight triangle test (3 translations, the
/// shear, 3 edge functions, the determinant and distance).
pub const OPS_PER_TRIANGLE: f64 = 45.0;

/// A machine as the model sees it.
#[derive(Clone, Debug, Serialize)]
pub struct Machine {
    pub name: String,
    pub bandwidth_bytes_per_second: f64,
    pub cache_bytes: f64,
    /// SMs, or CPU cores.
    pub units: f64,
    /// FP32 lanes per unit.
    pub lanes: f64,
    pub clock_hz: f64,
    /// Where the numbers come from.
    pub source: String,
}

impl Machine {
    /// H100 SXM: 3.35 TB/s HBM3, 50 MB L2, 132 SMs x 128 FP32 lanes at
    /// 1.98 GHz boost (NVIDIA's data sheet).
    pub fn h100_sxm() -> Self {
        Self {
            name: "H100 SXM".into(),
            bandwidth_bytes_per_second: 3.35e12,
            cache_bytes: 50e6,
            units: 132.0,
            lanes: 128.0,
            clock_hz: 1.98e9,
            source: "data sheet".into(),
        }
    }

    /// This machine as lavapipe uses it: every core, llvmpipe's 8-wide
    /// (256-bit) vectors, the clock of /proc/cpuinfo, the L2 of `lscpu`
    /// as the cache (the L3 of a shared VM host is not ours), and the
    /// bandwidth of a 256 MiB copy measured here, one thread.
    pub fn this_cpu() -> Self {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
        let mhz = std::fs::read_to_string("/proc/cpuinfo")
            .ok()
            .and_then(|s| {
                s.lines()
                    .find(|l| l.starts_with("cpu MHz"))
                    .and_then(|l| l.split(':').nth(1))
                    .and_then(|v| v.trim().parse::<f64>().ok())
            })
            .unwrap_or(2000.0);
        let l2 = std::process::Command::new("lscpu")
            .output()
            .ok()
            .and_then(|o| lscpu_cache(&String::from_utf8_lossy(&o.stdout), "L2 cache:"))
            .unwrap_or(1024.0 * 1024.0 * cores);
        let bandwidth = copy_bandwidth();
        Self {
            name: "this CPU (lavapipe)".into(),
            bandwidth_bytes_per_second: bandwidth,
            cache_bytes: l2,
            units: cores,
            lanes: 8.0,
            clock_hz: mhz * 1e6,
            source: format!(
                "{cores} cores, {mhz:.0} MHz (/proc/cpuinfo), L2 {:.1} MiB (lscpu), copy {:.1} GB/s (measured)",
                l2 / 1048576.0,
                bandwidth / 1e9
            ),
        }
    }
}

/// Bytes of an `lscpu` cache line such as "L2 cache: 4 MiB (2 instances)".
fn lscpu_cache(text: &str, key: &str) -> Option<f64> {
    let line = text.lines().find(|l| l.trim_start().starts_with(key))?;
    let mut words = line[line.find(key)? + key.len()..].split_whitespace();
    let value: f64 = words.next()?.parse().ok()?;
    let unit = match words.next()? {
        "KiB" | "K" => 1024.0,
        "MiB" | "M" => 1048576.0,
        "GiB" | "G" => 1073741824.0,
        _ => return None,
    };
    Some(value * unit)
}

/// Read + write bytes per second of copying 256 MiB, best of three.
fn copy_bandwidth() -> f64 {
    let n = 256 << 20;
    let src = vec![1u8; n];
    let mut dst = vec![0u8; n];
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let start = std::time::Instant::now();
        dst.copy_from_slice(std::hint::black_box(&src));
        std::hint::black_box(&dst);
        best = best.min(start.elapsed().as_secs_f64());
    }
    2.0 * n as f64 / best
}

#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Stat {
    pub mean: f64,
    pub p99: f64,
}

fn stat(mut v: Vec<f64>) -> Stat {
    if v.is_empty() {
        return Stat::default();
    }
    v.sort_by(f64::total_cmp);
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let p99 = v[((v.len() - 1) as f64 * 0.99).round() as usize];
    Stat { mean, p99 }
}

/// One scene's counters.
#[derive(Clone, Debug, Serialize)]
pub struct Counters {
    pub scene: String,
    pub rays: usize,
    pub node_visits: Stat,
    pub node_loads: Stat,
    pub triangle_tests: Stat,
    pub max_stack: Stat,
    pub bytes: Stat,
    /// Bytes of the nodes, triangles and instances buffers.
    pub footprint_bytes: u64,
}

/// The counters of `rays` through `bvh`.
pub fn count(name: &str, bvh: &SceneBvh, rays: &[([f32; 3], [f32; 3])]) -> Counters {
    let counts: Vec<_> = rays
        .iter()
        .map(|(o, d)| trace_counted(bvh, *o, *d, 1e30, false).1)
        .collect();
    let of =
        |f: &dyn Fn(&ddgi::reference::bvh::RayCounts) -> f64| stat(counts.iter().map(f).collect());
    Counters {
        scene: name.into(),
        rays: rays.len(),
        node_visits: of(&|c| f64::from(c.node_visits)),
        node_loads: of(&|c| f64::from(c.node_loads())),
        triangle_tests: of(&|c| f64::from(c.triangle_tests)),
        max_stack: of(&|c| f64::from(c.max_stack)),
        bytes: of(&|c| c.bytes() as f64),
        footprint_bytes: NODE_BYTES * bvh.nodes.len() as u64
            + TRIANGLE_BYTES * bvh.triangles.len() as u64
            + INSTANCE_BYTES * bvh.instances.len() as u64,
    }
}

/// The model's rays/s for `c` on `m`, and which term bounds it.
pub fn predict(c: &Counters, m: &Machine) -> (f64, &'static str) {
    let miss = (1.0 - m.cache_bytes / c.footprint_bytes as f64).max(0.0);
    let memory = c.bytes.mean * miss / m.bandwidth_bytes_per_second;
    let ops = c.node_loads.mean * OPS_PER_NODE + c.triangle_tests.mean * OPS_PER_TRIANGLE;
    let compute = ops / (m.units * m.lanes * m.clock_hz);
    if memory > compute {
        (1.0 / memory, "memory")
    } else {
        (1.0 / compute, "compute")
    }
}

/// The probe rays of one update of `w` (as the anchor traces them).
pub fn probe_rays(w: &Workload) -> Vec<([f32; 3], [f32; 3])> {
    use ddgi::reference::sfib;
    use ddgi::volume::{ray_rotation, VolumeParams};
    let params = VolumeParams::new(&w.grid, &w.settings, &ray_rotation(w.settings.seed, 1));
    let rotation = params.rotation();
    let mut rays = Vec::new();
    for probe in 0..params.probe_count() {
        let origin = params.probe_grid_position(probe);
        for i in 0..params.rays_per_probe {
            let d =
                sfib::probe_ray_direction(i, params.rays_per_probe, params.fixed_rays, &rotation);
            rays.push((origin, d));
        }
    }
    rays
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lscpu_cache_sizes_parse() {
        let text =
            "L1d cache:   96 KiB (2 instances)\nL2 cache:                4 MiB (2 instances)\n";
        assert_eq!(lscpu_cache(text, "L2 cache:"), Some(4.0 * 1048576.0));
        assert_eq!(lscpu_cache(text, "L1d cache:"), Some(96.0 * 1024.0));
        assert_eq!(lscpu_cache(text, "L3 cache:"), None);
    }

    fn counters(loads: f64, tris: f64, bytes: f64, footprint: u64) -> Counters {
        let s = |v| Stat { mean: v, p99: v };
        Counters {
            scene: "s".into(),
            rays: 1,
            node_visits: s(loads),
            node_loads: s(loads),
            triangle_tests: s(tris),
            max_stack: s(1.0),
            bytes: s(bytes),
            footprint_bytes: footprint,
        }
    }

    #[test]
    fn the_model_is_compute_bound_in_cache_and_memory_bound_beyond() {
        let m = Machine {
            name: "m".into(),
            bandwidth_bytes_per_second: 1e9,
            cache_bytes: 1e6,
            units: 1.0,
            lanes: 1.0,
            clock_hz: 1e9,
            source: String::new(),
        };
        // Fits in cache: 10 nodes x 20 + 2 triangles x 45 = 290 ops at 1e9/s.
        let (r, bound) = predict(&counters(10.0, 2.0, 1000.0, 1000), &m);
        assert_eq!(bound, "compute");
        assert!((r - 1e9 / 290.0).abs() < 1e-3 * r);
        // Footprint 4 MB, 1 MB cached: 3/4 of 1e6 bytes per ray from DRAM.
        let (r, bound) = predict(&counters(10.0, 2.0, 1e6, 4_000_000), &m);
        assert_eq!(bound, "memory");
        assert!((r - 1e9 / 0.75e6).abs() < 1e-6 * r);
    }
}
