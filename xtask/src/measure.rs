//! Volumes timed kernel by kernel, on one backend or several with their
//! samples interleaved ([`sample`], [`Order`]) and compared pair by pair
//! ([`Ratio`]): what `bench`, `bench`'s scaling fits and `bench sweep` all
//! measure (shared by bench/ and sweep/, so neither folder imports the
//! other's internals).

use crate::util::spread;
use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi::metrics::surface_points;
use ddgi::probe_volume::{PrepareKernel, ProbeVolume};
use ddgi::scene::Scene;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_targets::Target;
use serde::Serialize;
use std::time::Instant;

/// Timed updates per measurement.
pub const SAMPLES: usize = 20;
/// Overrides [`SAMPLES`] for `cargo xtask bench` (fewer: a quicker,
/// noisier run).
pub const SAMPLES_ENV: &str = "DDGI_BENCH_SAMPLES";

/// [`SAMPLES`], or a positive count from [`SAMPLES_ENV`].
pub fn samples() -> usize {
    std::env::var(SAMPLES_ENV)
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(SAMPLES)
}

/// Untimed updates first.
pub const WARM_UP: usize = 3;

/// One volume on cornell, at the defaults but for its size.
pub struct Workload {
    pub scene: Scene,
    pub grid: ProbeGrid,
    pub settings: VolumeSettings,
    pub points: Vec<([f32; 3], [f32; 3], [f32; 3])>,
}

impl Workload {
    /// No gather points: see [`Workload::with_gather`].
    pub fn new(scene: Scene, probes: u32, rays: u32) -> anyhow::Result<Self> {
        let (scene, _) = scene.validate()?;
        let (lo, hi) = scene.bounds().context("no geometry")?;
        Ok(Self {
            grid: ProbeGrid::cell_centres(lo, hi, [probes; 3]),
            settings: VolumeSettings {
                rays_per_probe: rays,
                ..Default::default()
            },
            scene,
            points: Vec::new(),
        })
    }

    /// Also gather at `count` surface points.
    pub fn with_gather(mut self, count: usize) -> Self {
        self.points = surface_points(&self.scene, count, 3)
            .into_iter()
            .map(|(p, n)| (p, n, n))
            .collect();
        self
    }
}

/// Device ms per kernel, host ms to record and submit, wall ms per update.
#[derive(Default)]
pub struct Samples {
    pub device: [Vec<f64>; 5],
    pub host_ms: Vec<f64>,
    pub wall_ms: Vec<f64>,
    /// The maps after the run's first 4 updates, and a gather: compared
    /// word for word between the plain and the spirv-opt kernels.
    pub fingerprint: Vec<u32>,
}

/// One volume timed: WARM_UP updates, then `samples` of each kernel and of
/// the whole update, then (with points) as many gathers.
pub struct Measure<'a> {
    pub scene: &'a Scene,
    pub grid: ProbeGrid,
    pub settings: VolumeSettings,
    /// Gather these too; none: no gather.
    pub points: &'a [([f32; 3], [f32; 3], [f32; 3])],
    pub samples: usize,
    /// Untimed updates first (WARM_UP at least): a budget's probes at
    /// rest only after their windows.
    pub warm_up: usize,
    pub prepare: &'a PrepareKernel,
}

impl<'a> Measure<'a> {
    /// The update (and the gather, if `w` has points), plain kernels.
    pub fn of(w: &'a Workload, samples: usize) -> Self {
        Self {
            scene: &w.scene,
            grid: w.grid,
            settings: w.settings,
            points: &w.points,
            samples,
            warm_up: WARM_UP,
            prepare: &|_| Ok(()),
        }
    }
}

impl Measure<'_> {
    /// Open `target` for timing (no validation layer) and measure on it.
    pub fn time_on(self, target: Target) -> anyhow::Result<Samples> {
        self.run(&target.open_for_timing()?)
    }

    pub fn run<B: Backend>(self, backend: &B) -> anyhow::Result<Samples> {
        let mut all = self.run_all(&[(backend, self.prepare)], Order::Interleaved)?;
        Ok(all.remove(0))
    }

    /// Every subject (a backend and how its kernels are prepared; `self.
    /// prepare` is not used) gets its own volume, all built before the
    /// first timed update; then the updates, and then the gathers, are
    /// taken in `order`. One [`Samples`] per subject, in order.
    pub fn run_all<B: Backend>(
        &self,
        subjects: &[(&B, &PrepareKernel)],
        order: Order,
    ) -> anyhow::Result<Vec<Samples>> {
        let mut state = Vec::with_capacity(subjects.len());
        for &(backend, prepare) in subjects {
            let volume =
                ProbeVolume::new_with(backend, self.scene, self.grid, self.settings, prepare)?;
            state.push((backend, volume, Samples::default()));
        }
        let warm_up = self.warm_up.max(WARM_UP);
        sample(&mut state, warm_up + self.samples, order, |i, s| {
            let (backend, volume, out) = s;
            let start = Instant::now();
            let t = volume.update(*backend)?;
            let wall = start.elapsed().as_secs_f64() * 1e3;
            if i == 3 {
                let maps = volume.read_maps(*backend)?;
                out.fingerprint = [maps.irradiance, maps.distance].concat();
            }
            if i < warm_up {
                return Ok(());
            }
            out.wall_ms.push(wall);
            if let Some(ns) = backend.last_host_ns() {
                out.host_ms.push(ns / 1e6);
            }
            let parts = [t.trace_ns, t.blend_irradiance_ns, t.blend_distance_ns];
            for (k, ns) in parts.iter().enumerate() {
                if let Some(ns) = ns {
                    out.device[k].push(ns / 1e6);
                }
            }
            if let Some(ns) = t.total_ns() {
                out.device[3].push(ns / 1e6);
            }
            Ok(())
        })?;
        if !self.points.is_empty() {
            sample(&mut state, WARM_UP + self.samples, order, |i, s| {
                let (backend, volume, out) = s;
                let (values, ns) = volume.gather_timed(*backend, self.points)?;
                if i == 0 {
                    out.fingerprint
                        .extend(values.iter().flatten().map(|v| v.to_bits()));
                }
                if let (true, Some(ns)) = (i >= WARM_UP, ns) {
                    out.device[4].push(ns / 1e6);
                }
                Ok(())
            })?;
        }
        Ok(state.into_iter().map(|(_, _, s)| s).collect())
    }
}

/// The order several subjects' samples are taken in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Order {
    /// Round by round, each subject once a round, the order reversed every
    /// other round (A B, B A, A B, ...): a drift in machine load lands on
    /// every subject alike, and no subject always goes first.
    #[default]
    Interleaved,
    /// Every sample of the first subject, then every sample of the next:
    /// a drift in load between the blocks reads as a difference.
    Block,
}

/// Call `take(round, subject)` for `rounds` rounds on every subject, in
/// `order`; per subject, what `take` returned, round by round.
pub fn sample<S, T>(
    subjects: &mut [S],
    rounds: usize,
    order: Order,
    mut take: impl FnMut(usize, &mut S) -> anyhow::Result<T>,
) -> anyhow::Result<Vec<Vec<T>>> {
    let mut out: Vec<Vec<T>> = subjects
        .iter()
        .map(|_| Vec::with_capacity(rounds))
        .collect();
    let n = subjects.len();
    match order {
        Order::Interleaved => {
            for i in 0..rounds {
                for j in 0..n {
                    let j = if i % 2 == 0 { j } else { n - 1 - j };
                    out[j].push(take(i, &mut subjects[j])?);
                }
            }
        }
        Order::Block => {
            for (j, s) in subjects.iter_mut().enumerate() {
                for i in 0..rounds {
                    out[j].push(take(i, s)?);
                }
            }
        }
    }
    Ok(out)
}

/// A ratio of two subjects' times from their paired samples (sample i of
/// one over sample i of the other, taken in the same round).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Ratio {
    /// Median of the per-pair ratios.
    pub median: f64,
    /// Their 10th percentile.
    pub lo: f64,
    /// Their 90th percentile.
    pub hi: f64,
    pub pairs: usize,
    /// The spread is wider than the effect: lo..hi holds 1.0, so the
    /// pairs do not agree on which side is faster.
    pub flagged: bool,
}

impl Ratio {
    /// `a[i] / b[i]` for every i; none when the two differ in length or
    /// are empty (a backend without timestamps).
    pub fn paired(a: &[f64], b: &[f64]) -> Option<Ratio> {
        if a.len() != b.len() {
            return None;
        }
        let r: Vec<f64> = a.iter().zip(b).map(|(a, b)| a / b).collect();
        let s = spread(r)?;
        Some(Ratio {
            median: s.median,
            lo: s.p10,
            hi: s.p90,
            pairs: s.samples,
            flagged: s.p10 <= 1.0 && 1.0 <= s.p90,
        })
    }
}

impl std::fmt::Display for Ratio {
    /// `1.032 [0.981-1.090]?`: the median, p10-p90, `?` when flagged.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mark = if self.flagged { "?" } else { " " };
        let s = format!("{:.3} [{:.3}-{:.3}]{mark}", self.median, self.lo, self.hi);
        f.pad(&s)
    }
}

#[cfg(test)]
mod tests {
    use super::{sample, Order, Ratio};

    /// A fake machine whose load rises steadily: every sample costs its
    /// subject's `base` times `1 + 0.02 t`, where the clock t counts the
    /// samples taken so far, on any subject.
    fn drifting(order: Order, base: [f64; 2]) -> Option<Ratio> {
        let mut clock = 0.0;
        let mut subjects = base;
        let ms = sample(&mut subjects, 20, order, |_, base| {
            let load = 1.0 + 0.02 * clock;
            clock += 1.0;
            Ok(*base * load)
        })
        .expect("fake timings");
        Ratio::paired(&ms[0], &ms[1])
    }

    #[test]
    fn block_order_misreads_a_drift_and_interleaving_does_not() {
        // Equal subjects: block order reads the second one a third slower,
        // with a narrow spread; interleaved reads 1.0 and flags it.
        let block = drifting(Order::Block, [1.0, 1.0]).expect("a ratio");
        assert!(block.median < 0.8 && !block.flagged, "{block}");
        let fair = drifting(Order::Interleaved, [1.0, 1.0]).expect("a ratio");
        assert!((fair.median - 1.0).abs() < 0.025 && fair.flagged, "{fair}");
        // The first subject 20% slower: block order even reads it faster.
        let block = drifting(Order::Block, [1.2, 1.0]).expect("a ratio");
        assert!(block.median < 1.0, "{block}");
        let fair = drifting(Order::Interleaved, [1.2, 1.0]).expect("a ratio");
        assert!((fair.median - 1.2).abs() < 0.03 && !fair.flagged, "{fair}");
    }

    #[test]
    fn interleaving_alternates_and_block_order_does_not() {
        let calls = |order| {
            let mut seen = Vec::new();
            let mut subjects = [0, 1, 2];
            let out = sample(&mut subjects, 2, order, |i, s| {
                seen.push(*s);
                Ok(i)
            })
            .expect("no failures");
            assert_eq!(out, vec![vec![0, 1]; 3]);
            seen
        };
        assert_eq!(calls(Order::Interleaved), [0, 1, 2, 2, 1, 0]);
        assert_eq!(calls(Order::Block), [0, 0, 1, 1, 2, 2]);
    }

    #[test]
    fn ratios_pair_samples_and_print_their_flag() {
        assert!(Ratio::paired(&[1.0, 2.0], &[1.0]).is_none());
        assert!(Ratio::paired(&[], &[]).is_none());
        let r = Ratio::paired(&[2.0, 2.2, 1.8], &[1.0, 1.0, 1.0]).expect("a ratio");
        assert_eq!(r.to_string(), "2.000 [1.800-2.200] ");
        let r = Ratio::paired(&[0.9, 1.0, 1.1], &[1.0, 1.0, 1.0]).expect("a ratio");
        assert_eq!(r.to_string(), "1.000 [0.900-1.100]?");
    }
}
