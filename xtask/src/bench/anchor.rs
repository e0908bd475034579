//! The CPU anchor of `cargo xtask bench trace`: Embree traces the very
//! probe rays of one update on the same scene, on every core of this
//! machine, against the same rays through our BVH on ash (the closest-hit
//! test kernel: traversal only) and the trace kernel (traversal, shading,
//! shadow rays and the bounce term). Hit distances are compared so that
//! both sides are seen to do the same work.
//!
//! Embree is optional: when libembree3.so.3 is missing it is installed with
//! apt-get where we are root, else the one command that would is printed;
//! either way our own rows are reported and the anchor's column reads `-`.

use super::embree::{Embree, RayHit};
use super::trace_workload::Workload;
use crate::util::spread;
use ddgi::backend::{groups_1d, Backend, BufferKind, Pass};
use ddgi::bvh::SceneBvh;
use ddgi::scene::transform_point;
use ddgi_targets::Target;
use serde::Serialize;
use std::time::Instant;

const RUNS: usize = 5;

#[derive(Serialize)]
pub struct AnchorRow {
    pub scene: String,
    pub rays: usize,
    pub threads: usize,
    /// None when Embree could not be loaded.
    pub embree_rays_per_second: Option<f64>,
    pub closest_hit_rays_per_second: Option<f64>,
    pub trace_rays_per_second: Option<f64>,
    /// Rays where both miss, or both hit within 1e-4 relative (None
    /// without both sides).
    pub agreement: Option<f64>,
}

type Ray = ([f32; 3], [f32; 3]);

/// Median device seconds, hit t per ray.
type ClosestHits = (Option<f64>, Vec<Option<f32>>);

/// Closest hits through our BVH.
fn closest_hit<B: Backend>(
    backend: &B,
    bvh: &SceneBvh,
    rays: &[Ray],
) -> anyhow::Result<ClosestHits> {
    let compiled = ddgi::compile(ddgi_conformance::kernels::bvh::closest_hit, &[])?;
    let kernel = backend.create_kernel(&compiled)?;
    let mut words: Vec<f32> = Vec::with_capacity(8 * rays.len());
    for (o, d) in rays {
        words.extend_from_slice(&[o[0], o[1], o[2], 1e30, d[0], d[1], d[2], 0.0]);
    }
    let upload = |label: &str, bytes: &[u8], kind| -> anyhow::Result<B::Buffer> {
        let b = backend.create_buffer(label, bytes.len().max(16) as u64, kind)?;
        backend.write_buffer(&b, bytes)?;
        Ok(b)
    };
    let ray_buffer = upload("rays", bytemuck::cast_slice(&words), BufferKind::Storage)?;
    let hits = backend.create_buffer("hits", 32 * rays.len() as u64, BufferKind::Storage)?;
    let params = upload(
        "bvh params",
        bytemuck::bytes_of(&bvh.params),
        BufferKind::Uniform,
    )?;
    let nodes = upload(
        "nodes",
        bytemuck::cast_slice(&bvh.nodes),
        BufferKind::Storage,
    )?;
    let tris = upload(
        "triangles",
        bytemuck::cast_slice(&bvh.triangles),
        BufferKind::Storage,
    )?;
    let inst = upload(
        "instances",
        bytemuck::cast_slice(&bvh.instances),
        BufferKind::Storage,
    )?;
    let pass = || Pass {
        kernel: &kernel,
        bindings: vec![
            (0, &ray_buffer),
            (1, &hits),
            (7, &params),
            (8, &nodes),
            (9, &tris),
            (10, &inst),
        ],
        workgroups: groups_1d(rays.len() as u32, &compiled),
    };
    backend.run(&[pass()])?; // warm-up
    let mut times = Vec::new();
    for _ in 0..RUNS {
        if let Some(ns) = backend.run(&[pass()])?.first().copied().flatten() {
            times.push(ns / 1e9);
        }
    }
    let out = backend.read_buffer(&hits)?;
    let t: Vec<Option<f32>> = out
        .chunks_exact(32)
        .map(|h| {
            let t = f32::from_le_bytes([h[0], h[1], h[2], h[3]]);
            let triangle = u32::from_le_bytes([h[16], h[17], h[18], h[19]]);
            (triangle != u32::MAX).then_some(t)
        })
        .collect();
    Ok((spread(times).map(|s| s.median), t))
}

/// Embree's median rays/s and hit t per ray on `rays`.
fn embree(w: &Workload, rays: &[Ray], threads: usize) -> anyhow::Result<(f64, Vec<Option<f32>>)> {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for instance in &w.scene.instances {
        let mesh = &w.scene.meshes[instance.mesh as usize];
        let base = vertices.len() as u32;
        vertices.extend(
            mesh.positions
                .iter()
                .map(|p| transform_point(&instance.transform, *p)),
        );
        indices.extend(mesh.triangles.iter().map(|t| t.map(|i| base + i)));
    }
    let embree = Embree::new(&vertices, &indices)?;
    let fresh = || -> Vec<RayHit> {
        rays.iter()
            .map(|(o, d)| RayHit::new(*o, *d, 1e30))
            .collect()
    };
    let mut hits = fresh();
    embree.intersect(&mut hits, threads)?; // warm-up
    let mut times = Vec::new();
    for _ in 0..RUNS {
        let mut batch = fresh();
        let start = Instant::now();
        embree.intersect(&mut batch, threads)?;
        times.push(start.elapsed().as_secs_f64());
        hits = batch;
    }
    let rate = rays.len() as f64 / spread(times).map_or(f64::NAN, |s| s.median);
    Ok((rate, hits.iter().map(RayHit::hit_t).collect()))
}

pub fn run(
    workloads: &[Workload],
    trace_rays_per_second: &dyn Fn(&str) -> Option<f64>,
) -> anyhow::Result<Vec<AnchorRow>> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut rows = Vec::new();
    let mut have_embree = match super::embree::ensure_installed() {
        Ok(()) => true,
        Err(line) => {
            println!("\nEmbree anchor unavailable: {line}");
            false
        }
    };
    println!(
        "\nCPU anchor: Embree 3 on {threads} threads vs ash-vulkan-spirv, the same probe rays:"
    );
    for w in workloads {
        let rays = super::trace::model::probe_rays(w);
        let anchor = if have_embree {
            match embree(w, &rays, threads) {
                Ok(e) => Some(e),
                Err(e) => {
                    println!("  Embree failed, anchor left out: {e:#}");
                    have_embree = false;
                    None
                }
            }
        } else {
            None
        };
        let bvh = SceneBvh::build(&w.scene);
        let ours = Target::AshVulkanSpirv
            .open_for_timing()
            .map_err(anyhow::Error::from)
            .and_then(|backend| closest_hit(&backend, &bvh, &rays));
        let (gpu_seconds, gpu_t) = match ours {
            Ok(x) => x,
            Err(e) => {
                println!("  {}: closest-hit on ash skipped: {e:#}", w.name);
                (None, Vec::new())
            }
        };
        let agree = anchor
            .as_ref()
            .filter(|_| !gpu_t.is_empty())
            .map(|(_, hits)| {
                hits.iter()
                    .zip(&gpu_t)
                    .filter(|(e, g)| match (**e, **g) {
                        (None, None) => true,
                        (Some(a), Some(b)) => (a - b).abs() <= 1e-4 * a.abs().max(1.0),
                        _ => false,
                    })
                    .count() as f64
                    / rays.len() as f64
            });
        let embree_rate = anchor.as_ref().map(|(r, _)| *r);
        let closest = gpu_seconds.map(|s| rays.len() as f64 / s);
        let trace = trace_rays_per_second(&w.name);
        let mrays = |x: Option<f64>| x.map_or("-".into(), |r| format!("{:.3}", r / 1e6));
        let pct = |x: Option<f64>| match (x, embree_rate) {
            (Some(x), Some(e)) => format!("{:.1}%", 100.0 * x / e),
            _ => "-".into(),
        };
        println!(
            "  {:<9} {:>7} rays: Embree {:>7}{} Mrays/s; ours closest-hit {} ({}), trace kernel {} ({}); hits agree {}",
            w.name,
            rays.len(),
            embree_rate.map_or("-".into(), |e| format!("{:.2}", e / 1e6)),
            if embree_rate.is_none() { " (not loaded)" } else { "" },
            mrays(closest),
            pct(closest),
            mrays(trace),
            pct(trace),
            agree.map_or("-".into(), |a| format!("{a:.4}")),
        );
        rows.push(AnchorRow {
            scene: w.name.clone(),
            rays: rays.len(),
            threads,
            embree_rays_per_second: embree_rate,
            closest_hit_rays_per_second: closest,
            trace_rays_per_second: trace,
            agreement: agree,
        });
    }
    let fractions: Vec<f64> = rows
        .iter()
        .filter_map(|r| Some(r.trace_rays_per_second? / r.embree_rays_per_second?))
        .collect();
    println!(
        "  target: trace on lavapipe >= 25% of Embree's rays/s: {}",
        if fractions.is_empty() {
            "not checked (no Embree)"
        } else if fractions.iter().all(|f| *f >= 0.25) {
            "met"
        } else {
            "missed"
        }
    );
    Ok(rows)
}
