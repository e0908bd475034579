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
    /// On the probe-major ray order (today's); None when Embree could not
    /// be loaded.
    pub embree_rays_per_second: Option<f64>,
    pub embree_coherent_rays_per_second: Option<f64>,
    /// Today's kernel (probe-major rays).
    pub closest_hit_rays_per_second: Option<f64>,
    /// Every variant of VARIANTS.
    pub closest_hit_variants: Vec<(String, Option<f64>)>,
    pub trace_rays_per_second: Option<f64>,
    pub trace_previous_rays_per_second: Option<f64>,
    /// Rays where both miss, or both hit within 1e-4 relative (None
    /// without both sides).
    pub agreement: Option<f64>,
}

type Ray = ([f32; 3], [f32; 3]);

/// Median rays/s per variant, and today's hit t per ray.
type ClosestHits = (Vec<Option<f64>>, Vec<Option<f32>>);

/// The closest-hit test kernel over one ray list, ready to time.
struct ClosestHit<B: Backend> {
    kernel: B::Kernel,
    groups: [u32; 3],
    /// Rays, hits, BVH params, nodes, triangles, instances.
    buffers: [B::Buffer; 6],
}

impl<B: Backend> ClosestHit<B> {
    fn new(backend: &B, bvh: &SceneBvh, rays: &[Ray], traversal: u32) -> anyhow::Result<Self> {
        let compiled = ddgi::compile(
            ddgi_conformance::kernels::bvh::closest_hit,
            &[("BVH_TRAVERSAL", f64::from(traversal))],
        )?;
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
        let buffers = [
            upload("rays", bytemuck::cast_slice(&words), BufferKind::Storage)?,
            backend.create_buffer("hits", 32 * rays.len() as u64, BufferKind::Storage)?,
            upload(
                "bvh params",
                bytemuck::bytes_of(&bvh.params),
                BufferKind::Uniform,
            )?,
            upload(
                "nodes",
                bytemuck::cast_slice(&bvh.nodes),
                BufferKind::Storage,
            )?,
            upload(
                "triangles",
                bytemuck::cast_slice(&bvh.triangles),
                BufferKind::Storage,
            )?,
            upload(
                "instances",
                bytemuck::cast_slice(&bvh.instances),
                BufferKind::Storage,
            )?,
        ];
        Ok(Self {
            kernel,
            groups: groups_1d(rays.len() as u32, &compiled),
            buffers,
        })
    }

    /// Device seconds of one run.
    fn time(&self, backend: &B) -> anyhow::Result<Option<f64>> {
        let b = &self.buffers;
        let pass = Pass {
            kernel: &self.kernel,
            bindings: vec![
                (0, &b[0]),
                (1, &b[1]),
                (7, &b[2]),
                (8, &b[3]),
                (9, &b[4]),
                (10, &b[5]),
            ],
            workgroups: self.groups,
            indirect: None,
        };
        Ok(backend
            .run(&[pass])?
            .first()
            .copied()
            .flatten()
            .map(|ns| ns / 1e9))
    }

    /// Hit t per ray of the last run.
    fn hits(&self, backend: &B) -> anyhow::Result<Vec<Option<f32>>> {
        let out = backend.read_buffer(&self.buffers[1])?;
        Ok(out
            .chunks_exact(32)
            .map(|h| {
                let t = f32::from_le_bytes([h[0], h[1], h[2], h[3]]);
                let triangle = u32::from_le_bytes([h[16], h[17], h[18], h[19]]);
                (triangle != u32::MAX).then_some(t)
            })
            .collect())
    }
}

/// The closest-hit kernel's variants: (name, coherent ray order,
/// bvh.wgsl's BVH_TRAVERSAL, flat BVH). The first is the previous kernel
/// on probe-major rays; today's default adds the flat BVH and the gathered
/// leaves (`TraceOptions::default`).
const VARIANTS: [(&str, bool, u32, bool); 6] = [
    ("previous", false, 0, false),
    ("coherent rays", true, 0, false),
    ("entry distances", false, 1, false),
    ("flat BVH", false, 0, true),
    ("gathered = today", false, 2, true),
    ("all on", true, 1, true),
];
/// The variant today's kernel runs, and its ray order's Embree column.
const TODAY: usize = 4;

/// Median rays/s of each variant, timed interleaved (one run of each a
/// round, the order reversed every other round), and today's hits.
fn closest_hits<B: Backend>(
    backend: &B,
    bvhs: [&SceneBvh; 2],
    orders: [&[Ray]; 2],
) -> anyhow::Result<ClosestHits> {
    let kernels = VARIANTS
        .iter()
        .map(|&(_, coherent, entry, flat)| {
            ClosestHit::new(
                backend,
                bvhs[usize::from(flat)],
                orders[usize::from(coherent)],
                entry,
            )
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    for k in &kernels {
        k.time(backend)?; // warm-up
    }
    let mut times = vec![Vec::new(); kernels.len()];
    for round in 0..RUNS {
        let mut order: Vec<usize> = (0..kernels.len()).collect();
        if round % 2 == 1 {
            order.reverse();
        }
        for i in order {
            if let Some(s) = kernels[i].time(backend)? {
                times[i].push(s);
            }
        }
    }
    let rays = orders[0].len() as f64;
    let rates = times
        .into_iter()
        .map(|t| spread(t).map(|s| rays / s.median))
        .collect();
    kernels[TODAY].time(backend)?;
    let hits = kernels[TODAY].hits(backend)?;
    Ok((rates, hits))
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

/// Rays of `probe_rays` (probe-major) in the coherent order: ray i of
/// every probe, then ray i + 1 (the trace kernel's COHERENT_RAYS order).
fn coherent(w: &Workload, rays: &[Ray]) -> Vec<Ray> {
    let per_probe = w.settings.rays_per_probe as usize;
    let probes = rays.len() / per_probe;
    (0..rays.len())
        .map(|i| rays[(i % probes) * per_probe + i / probes])
        .collect()
}

/// `trace_rays_per_second(scene)`: the trace kernel's rays/s on ash,
/// (previous kernel, today's), where measured.
pub fn run(
    workloads: &[Workload],
    trace_rays_per_second: &dyn Fn(&str) -> [Option<f64>; 2],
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
        "\nCPU anchor: Embree 3 on {threads} threads vs ash-vulkan-spirv, the same probe rays (% of Embree on the same ray order; previous = probe-major rays, the traversal that re-tests popped nodes):"
    );
    for w in workloads {
        let probe_major = super::trace::model::probe_rays(w);
        let ray_major = coherent(w, &probe_major);
        let mut anchor = None;
        if have_embree {
            match embree(w, &probe_major, threads)
                .and_then(|pm| Ok((pm, embree(w, &ray_major, threads)?.0)))
            {
                Ok(e) => anchor = Some(e),
                Err(e) => {
                    println!("  Embree failed, anchor left out: {e:#}");
                    have_embree = false;
                }
            }
        }
        let (bvh, flat) = (SceneBvh::build(&w.scene), SceneBvh::build_flat(&w.scene));
        let ours = Target::AshVulkanSpirv
            .open_for_timing()
            .map_err(anyhow::Error::from)
            .and_then(|backend| closest_hits(&backend, [&bvh, &flat], [&probe_major, &ray_major]));
        let (rates, gpu_t) = match ours {
            Ok(x) => x,
            Err(e) => {
                println!("  {}: closest-hit on ash skipped: {e:#}", w.name);
                (vec![None; VARIANTS.len()], Vec::new())
            }
        };
        // Today's variant traced the probe-major order: compare ray by ray.
        let agree = anchor
            .as_ref()
            .filter(|_| !gpu_t.is_empty())
            .map(|((_, hits), _)| {
                hits.iter()
                    .zip(&gpu_t)
                    .filter(|(e, g)| match (**e, **g) {
                        (None, None) => true,
                        (Some(a), Some(b)) => (a - b).abs() <= 1e-4 * a.abs().max(1.0),
                        _ => false,
                    })
                    .count() as f64
                    / probe_major.len() as f64
            });
        let embree_rates = anchor.as_ref().map(|((r, _), c)| [*r, *c]);
        let [trace_previous, trace] = trace_rays_per_second(&w.name);
        let mrays = |x: Option<f64>| x.map_or("-".into(), |r| format!("{:.3}", r / 1e6));
        // Against Embree on the probe-major (0) or coherent (1) order.
        let pct = |x: Option<f64>, order: usize| match (x, embree_rates) {
            (Some(x), Some(e)) => format!("{:.1}%", 100.0 * x / e[order]),
            _ => "-".into(),
        };
        println!(
            "  {:<9} {:>7} rays: Embree {}{} Mrays/s (probe-major / coherent)",
            w.name,
            probe_major.len(),
            embree_rates.map_or("-".into(), |e| format!(
                "{:.2} / {:.2}",
                e[0] / 1e6,
                e[1] / 1e6
            )),
            if embree_rates.is_none() {
                " (not loaded)"
            } else {
                ""
            },
        );
        for (i, (name, coherent, _, _)) in VARIANTS.iter().enumerate() {
            println!(
                "    closest-hit {:<16} {:>8} Mrays/s ({})",
                name,
                mrays(rates[i]),
                pct(rates[i], usize::from(*coherent))
            );
        }
        println!(
            "    trace kernel previous {} ({}), today {} ({}); hits agree {}",
            mrays(trace_previous),
            pct(trace_previous, 0),
            mrays(trace),
            pct(trace, 0),
            agree.map_or("-".into(), |a| format!("{a:.4}")),
        );
        rows.push(AnchorRow {
            scene: w.name.clone(),
            rays: probe_major.len(),
            threads,
            embree_rays_per_second: embree_rates.map(|e| e[0]),
            embree_coherent_rays_per_second: embree_rates.map(|e| e[1]),
            closest_hit_rays_per_second: rates[TODAY],
            closest_hit_variants: VARIANTS
                .iter()
                .zip(&rates)
                .map(|((name, _, _, _), r)| ((*name).to_string(), *r))
                .collect(),
            trace_rays_per_second: trace,
            trace_previous_rays_per_second: trace_previous,
            agreement: agree,
        });
    }
    let met = |f: &dyn Fn(&AnchorRow) -> Option<f64>, target: f64| {
        let fractions: Vec<f64> = rows.iter().filter_map(f).collect();
        if fractions.is_empty() {
            "not checked (no Embree)"
        } else if fractions.iter().all(|x| *x >= target) {
            "met"
        } else {
            "missed"
        }
    };
    println!(
        "  targets (today's kernel): closest-hit >= 25% of Embree: {}; trace kernel >= 15%: {}",
        met(
            &|r| Some(r.closest_hit_rays_per_second? / r.embree_rays_per_second?),
            0.25
        ),
        met(
            &|r| Some(r.trace_rays_per_second? / r.embree_rays_per_second?),
            0.15
        ),
    );
    Ok(rows)
}
