//! lavapipe compiles a variant of a kernel for each value of a uniform it
//! chooses to inline, and caches each on disk. A kernel that reads a value
//! new every update (the rays' rotation) at constant offsets is compiled
//! again every update: LLVM time and about 1.3 MB held per update
//! (kernels/README.md, Traps). This counts the cache's entries on a cold
//! cache of its own: the updates after the first few must add none. Alone
//! in its file (its own process), since the cache directory is set for the
//! whole process before the driver loads.

use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, RayBudget, VolumeSettings};
use ddgi_targets::Target;
use std::path::Path;

fn entries(dir: &Path) -> usize {
    let Ok(read) = std::fs::read_dir(dir) else {
        return 0;
    };
    read.flatten()
        .map(|e| {
            let path = e.path();
            if path.is_dir() {
                entries(&path)
            } else {
                1
            }
        })
        .sum()
}

/// `updates` updates of two small lit Cornell volumes on a device of
/// `target`'s own, one plain and one with every per-update kernel (an adaptive
/// budget, relocation, classification), then the device goes (so the
/// cache has written what it compiled).
fn play(target: Target, updates: u32) {
    let backend = target
        .open()
        .unwrap_or_else(|e| panic!("lavapipe ({target}) is required: {e}"));
    let scene = builtin::cornell();
    let (lo, hi) = scene.bounds().unwrap();
    let grid = ProbeGrid::cell_centres(lo, hi, [2, 2, 2]);
    let plain = VolumeSettings {
        rays_per_probe: 64,
        ..Default::default()
    };
    let every_kernel = VolumeSettings {
        relocation: true,
        classification: true,
        ray_budget: Some(RayBudget {
            total: 48 * grid.probe_count(),
            min_rotated_rays: 8,
            age_priority: 1.0,
            event_reach: 0.0,
            light_reach: f32::INFINITY,
            rest_after_windows: f32::INFINITY,
        }),
        ..plain
    };
    for settings in [plain, every_kernel] {
        let mut volume = ProbeVolume::new(&backend, &scene, grid, settings).unwrap();
        for _ in 0..updates {
            volume.update(&backend).unwrap();
        }
    }
}

#[test]
fn later_updates_compile_no_new_kernel_variants() {
    let dir = std::env::temp_dir().join(format!("ddgi-shader-variants-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::env::set_var("MESA_SHADER_CACHE_DIR", &dir);
    // Both Vulkan paths: ash on naga's SPIR-V, wgpu on its own.
    let targets = [Target::AshVulkanSpirv, Target::WgpuVulkanWgsl];
    for target in targets {
        play(target, 3);
    }
    let first = entries(&dir);
    // The same first 3 updates (cached now), then 12 with new rotations.
    for target in targets {
        play(target, 15);
    }
    let after = entries(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        first > 0,
        "Mesa wrote no shader cache to {dir:?} (MESA_SHADER_CACHE_DISABLE set?): nothing to count"
    );
    assert_eq!(
        after,
        first,
        "12 more updates added {} shader cache entries: some kernel is compiled again per update",
        after as i64 - first as i64
    );
}
