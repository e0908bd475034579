//! What the enum dispatch costs: the same volume updated through the
//! backend itself and through [`AnyBackend`], interleaved update by update
//! in one process so that machine noise hits both alike. Prints the median
//! trace device time (GPU timestamps) and host time to record and submit,
//! per backend kind. `cargo run -p ddgi-targets --example dispatch_cost
//! [UPDATES]` (the dev profile already optimises ddgi and every dependency).

use ddgi::backend::Backend;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_targets::{AnyBackend, Target};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// (trace device ms, host ms) per update, `updates` of them after a warm-up.
struct Series {
    trace: Vec<f64>,
    host: Vec<f64>,
}

fn step<B: Backend>(backend: &B, volume: &mut ProbeVolume<B>, into: &mut Series) {
    let t = volume.update(backend).expect("update");
    into.trace.extend(t.trace_ns.map(|ns| ns * 1e-6));
    into.host.extend(backend.last_host_ns().map(|ns| ns * 1e-6));
}

fn compare<B: Backend>(name: &str, direct: &B, any: &AnyBackend, updates: usize) {
    let (scene, _) = builtin::cornell().validate().expect("cornell");
    let (lo, hi) = scene.bounds().expect("bounds");
    let grid = ProbeGrid::cell_centres(lo, hi, [6, 6, 6]);
    let settings = VolumeSettings {
        rays_per_probe: 256,
        ..Default::default()
    };
    let mut a = ProbeVolume::new(direct, &scene, grid, settings).expect("volume");
    let mut b = ProbeVolume::new(any, &scene, grid, settings).expect("volume");
    let (mut sa, mut sb) = (
        Series {
            trace: vec![],
            host: vec![],
        },
        Series {
            trace: vec![],
            host: vec![],
        },
    );
    for _ in 0..3 {
        a.update(direct).expect("warm-up");
        b.update(any).expect("warm-up");
    }
    // Alternate which goes first, so neither always runs on a warmer cache.
    for i in 0..updates {
        if i % 2 == 0 {
            step(direct, &mut a, &mut sa);
            step(any, &mut b, &mut sb);
        } else {
            step(any, &mut b, &mut sb);
            step(direct, &mut a, &mut sa);
        }
    }
    println!(
        "{name:<18} trace ms: direct {:.3}, AnyBackend {:.3};  host record+submit ms: direct {:.4}, AnyBackend {:.4}  ({updates} updates each)",
        median(sa.trace),
        median(sb.trace),
        median(sa.host),
        median(sb.host)
    );
}

fn main() {
    let updates: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20);
    for target in [Target::WgpuVulkanSpirv, Target::AshVulkanSpirv] {
        let (Ok(one), Ok(two)) = (target.open_for_timing(), target.open_for_timing()) else {
            println!("{}: not present", target.name());
            continue;
        };
        match &one {
            AnyBackend::Wgpu(direct) => compare(target.name(), direct, &two, updates),
            AnyBackend::Ash(direct) => compare(target.name(), direct, &two, updates),
        }
    }
}
