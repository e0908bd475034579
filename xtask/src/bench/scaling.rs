//! How update time grows: against probes x rays on cornell (a least-squares
//! line and its R^2), and against scene triangles on the maze, on
//! ash-vulkan-spirv (GPU timestamps, median of 10 after warm-up).

use crate::measure::{Measure, Workload};
use crate::util::spread;
use anyhow::Context as _;
use ddgi::scene::builtin;
use ddgi_targets::Target;
use serde::Serialize;

const SIZES: [(u32, u32); 6] = [(3, 64), (4, 128), (6, 128), (6, 256), (8, 256), (8, 512)];
const MAZES: [usize; 3] = [1_000, 10_000, 100_000];
const SAMPLES: usize = 10;

#[derive(Serialize)]
pub struct WorkPoint {
    pub probes: u32,
    pub rays_per_probe: u32,
    pub rays: u32,
    pub device_ms: f64,
}

#[derive(Serialize)]
pub struct TrianglePoint {
    pub triangles: usize,
    pub rays: u32,
    pub device_ms: f64,
}

#[derive(Serialize)]
pub struct Fit {
    pub slope_ms_per_million_rays: f64,
    pub intercept_ms: f64,
    pub r2: f64,
}

#[derive(Serialize)]
pub struct Scaling {
    pub backend: String,
    pub by_rays: Vec<WorkPoint>,
    pub fit: Option<Fit>,
    pub by_triangles: Vec<TrianglePoint>,
}

/// Least squares y = a + b x, with R^2.
pub fn fit(points: &[(f64, f64)]) -> Option<Fit> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / n, sy / n);
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = points.iter().map(|p| (p.1 - my).powi(2)).sum();
    if sxx == 0.0 || syy == 0.0 {
        return None;
    }
    let slope = sxy / sxx;
    Some(Fit {
        slope_ms_per_million_rays: slope * 1e6,
        intercept_ms: my - slope * mx,
        r2: sxy * sxy / (sxx * syy),
    })
}

fn update_ms(target: Target, w: &Workload) -> anyhow::Result<f64> {
    let s = Measure::of(w, SAMPLES).time_on(target)?;
    spread(s.device[3].clone())
        .map(|s| s.median)
        .with_context(|| format!("{} has no timestamps", target.name()))
}

pub fn run() -> anyhow::Result<Scaling> {
    let target = Target::AshVulkanSpirv;
    println!(
        "\nscaling on {} (update device ms, median of {SAMPLES}):",
        target.name()
    );
    let mut by_rays = Vec::new();
    for (probes, rays) in SIZES {
        let w = Workload::new(builtin::cornell(), probes, rays)?;
        let ms = update_ms(target, &w)?;
        let total = w.grid.probe_count() * rays;
        println!("  cornell {probes}^3 probes x {rays:>4} rays = {total:>7} rays: {ms:>9.2} ms");
        by_rays.push(WorkPoint {
            probes: w.grid.probe_count(),
            rays_per_probe: rays,
            rays: total,
            device_ms: ms,
        });
    }
    let line = fit(&by_rays
        .iter()
        .map(|p| (f64::from(p.rays), p.device_ms))
        .collect::<Vec<_>>());
    if let Some(f) = &line {
        let met = if f.r2 >= 0.99 { "met" } else { "missed" };
        println!(
            "  fit: {:.2} ms + {:.1} ms per million rays, R^2 = {:.4} (target >= 0.99: {met})",
            f.intercept_ms, f.slope_ms_per_million_rays, f.r2
        );
    }
    let mut by_triangles = Vec::new();
    for target_triangles in MAZES {
        let w = Workload::new(builtin::maze(target_triangles), 6, 128)?;
        let ms = update_ms(target, &w)?;
        let triangles = w.scene.triangle_count();
        println!("  maze {triangles:>7} triangles, 6^3 x 128 rays: {ms:>9.2} ms");
        by_triangles.push(TrianglePoint {
            triangles,
            rays: w.grid.probe_count() * 128,
            device_ms: ms,
        });
    }
    Ok(Scaling {
        backend: target.name().into(),
        by_rays,
        fit: line,
        by_triangles,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn fit_recovers_a_line_and_its_r2() {
        let exact: Vec<_> = (0..5)
            .map(|i| (f64::from(i), 2.0 + 3.0 * f64::from(i)))
            .collect();
        let f = super::fit(&exact).expect("a fit");
        assert!((f.slope_ms_per_million_rays - 3e6).abs() < 1e-6);
        assert!((f.intercept_ms - 2.0).abs() < 1e-9);
        assert!((f.r2 - 1.0).abs() < 1e-12);
        let noisy = [(0.0, 0.0), (1.0, 2.0), (2.0, 1.0), (3.0, 3.0)];
        assert!(super::fit(&noisy).expect("a fit").r2 < 0.9);
    }
}
