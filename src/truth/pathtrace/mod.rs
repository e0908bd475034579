//! Ground truth: irradiance by Monte Carlo path tracing on the scene model,
//! with no probes. Not a twin of any kernel; the probes are measured
//! against it.
//!
//! - Cosine-weighted hemisphere sampling (each sample of E is pi L_in).
//! - Next-event estimation for sun, point and spot lights at the point and
//!   at every bounce. Emissive triangles are found both ways: a shadow ray
//!   to a point picked by power ([`crate::scene::emitters`]) and the
//!   cosine-sampled path hitting their front, the two weighted by multiple
//!   importance sampling (power heuristic), so no light is counted twice.
//! - Russian roulette from the fourth bounce on.
//! - The first vertex stratified: path i of N takes its first direction
//!   and its first emitter sample from cell i of a jittered grid of N
//!   cells (`sampling.rs`), and the standard error is by collapsed
//!   strata, which credits the grid without understating the error.
//!   Later bounces take their directions by rejection from the square,
//!   with no trigonometry.
//! - Refinement ([`Refine`]): a first batch, then batches sized from the
//!   error so far until it meets a target share of the mean.
//! - f64 accumulation, a standard error per point and channel, and rayon
//!   over points. Each point's random stream depends only on the seed and
//!   the point's index, so results are bit-identical for any thread count.
//!
//! Surfaces reflect on both sides (the normal is turned toward the arriving
//! path); they emit only from their front. Rays are traced through obvhs's
//! compressed 8-wide BVH over the flat scene, or in a scene of at most 64
//! triangles against every triangle, 8 at a time (`rays.rs`, `packed.rs`,
//! both checked against brute force); not the kernels' BVH: independent
//! of what it measures, and a path costs 2.1-2.4x less than through the
//! kernels' twin traversal (the tree; packed, a further 0.68x).
//!
//! Tried and dropped (the Cornell eval points, 4096 paths; each measured as
//! the spread of the mean over 16 to 24 seeds, or as the paths refinement
//! needs): the hardest point (a block's face beside the floor, 3.6%) gets
//! 60% of its variance from 1% of its paths, and 40% of its paths score 0.
//! Its variance is the first bounce's shadow ray, jointly with where the
//! first direction lands (penumbrae seen from below), which no marginal
//! trick reached:
//! - the second vertex's pairs stratified too (padded: each its own
//!   permutation of the jittered grid), in 8 replicas for an honest error:
//!   3.4-3.9% against 3.5%;
//! - the first direction guided by a 16 x 16 density learned from a pilot
//!   batch (a fifth uniform): mean (se / 1%)^2 over 64 points 1.44 against
//!   1.42;
//! - 4 shadow rays at the first bounce: 21% fewer paths needed for 24%
//!   more time per path;
//! - refinement in top-ups of a quarter batch instead of whole batches: 3%
//!   fewer paths (8784 a point against 9024 at 1%); batches sized from
//!   the error so far replaced both (below).
//! - sized batches with no limit on their growth: from a first batch of
//!   1024 the noisy early errors asked for 2.3x what a point needed
//!   (33 024 paths for one that needs 14 573), so each batch now at most
//!   doubles the paths so far.
//!
//! What paid (same report, one run each, 2026-12-25): the MIS weight on
//! non-emitting hits skipped, and the shadow ray's cosines tested before
//! its square root and division, cut a path's time 15% (fixed 4096 paths
//! 0.137 s to 0.116 s); a first batch of 1024 and sized batches cut the
//! paths a point needs at 1% from 8768 to 7540 with the cap raised from
//! 65 536 to 131 072 (the hardest point needs some 85 000). Then (one
//! report, 3 alternating runs): packed triangles in the Cornell box
//! instead of the tree, 0.89x; the first direction's sine and cosine by
//! a short series instead of libm, and the emitter picked by a count
//! instead of a binary search, 0.95x more; the packet's nearest lane
//! found by halving in registers, 0.8x more (refined to 1%: 0.171 s to
//! 0.117 s in all).

use crate::bvh::SceneBvh;
use crate::math::V3;
use crate::reference::shade::{offset_ray_origin, spot_cone};
use crate::scene::emitters::Emitters;
use crate::scene::{Light, Scene};
use rayon::prelude::*;
use rays::{SurfaceHit, TruthRays};
use sampling::{cosine_direction, cosine_direction_from, Rng, Strata, StratifiedMean};
use std::f64::consts::PI;

mod packed;
mod rays;
mod sampling;

/// How much work the ground truth does per point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TruthSettings {
    /// Paths per point (the standard error falls as 1/sqrt(paths)).
    pub paths: u32,
    pub seed: u64,
    /// A hard cap on bounces; Russian roulette ends almost every path
    /// long before it (it only guards albedo-1 enclosures).
    pub max_bounces: u32,
    /// Shadow rays to emissive triangles, combined with the paths' hits by
    /// MIS; off: emitters count only when a path hits them (the truth
    /// before next-event estimation, kept to measure what it gains).
    pub emitter_sampling: bool,
    /// Adaptive: a first batch of `paths`, then more, sized from the
    /// error, where it is still high. None: exactly `paths` per point.
    pub refine: Option<Refine>,
}

/// Paths added to a point until its standard error is at most
/// `relative_error` of its mean in every channel, or it has `max_paths`.
/// The first batch is `TruthSettings::paths` (a pilot); each later one is
/// sized from the error so far to reach the target with a tenth to
/// spare. Every batch is a whole stratified set with its own random
/// stream, so batches are independent: the mean is theirs weighted by
/// paths, the error sqrt(sum n_b^2 se_b^2) / sum n_b. Stopping on the
/// estimated error biases the mean by far less than the error itself when
/// the pilot holds a thousand paths or more.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refine {
    pub relative_error: f64,
    pub max_paths: u32,
}

impl Refine {
    /// Whether `e` meets the target: a channel with no light and no error
    /// (a dark point) meets it too.
    pub fn met_by(&self, e: &Estimate) -> bool {
        self.error_ratio(e) <= 1.0
    }

    /// The worst channel's standard error over its target: at most 1
    /// meets it. A channel with error but no mean reads sqrt(2), which
    /// asks for as many paths again.
    pub fn error_ratio(&self, e: &Estimate) -> f64 {
        (0..3)
            .map(|c| {
                let want = self.relative_error * e.mean[c].abs();
                let se = e.std_error[c];
                if se == 0.0 {
                    0.0
                } else if want > 0.0 {
                    se / want
                } else {
                    std::f64::consts::SQRT_2
                }
            })
            .fold(0.0, f64::max)
    }
}

/// Paths to add to an estimate of `have` paths whose error is `ratio`
/// times its target (above 1), if the error falls as 1 / sqrt(paths):
/// (ratio^2 - 1) x `have`, a tenth more, at least 256 and at most as many
/// again (an early error is itself noisy: unbounded, it asked for 2.3x
/// what the Cornell eval points needed), in multiples of 256 (each
/// batch's grid has at least 16 rows), within `max_paths` in all.
fn paths_to_add(have: u32, ratio: f64, max_paths: u32) -> u32 {
    let have_f = f64::from(have);
    let more = (have_f * (ratio * ratio - 1.0) * 1.1).clamp(256.0, have_f.max(256.0));
    let more = (more / 256.0).ceil() as u32 * 256;
    more.min(max_paths.saturating_sub(have))
}

impl Default for TruthSettings {
    fn default() -> Self {
        Self {
            paths: 4096,
            seed: 0x7275_7468,
            max_bounces: 1000,
            emitter_sampling: true,
            refine: None,
        }
    }
}

/// Irradiance (W/m^2) at one point, with the standard error of the mean.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Estimate {
    pub mean: [f64; 3],
    pub std_error: [f64; 3],
    /// The part of `mean` straight from the punctual lights (exact, no
    /// variance): what a renderer adds to the probes' irradiance, which
    /// holds everything else.
    pub direct: [f64; 3],
    /// Paths traced for it (more than `TruthSettings::paths` when refined).
    pub paths: u32,
}

impl Estimate {
    /// The estimate of this batch and an independent one of the same
    /// point together: means weighted by paths, errors in quadrature.
    fn combined_with(&self, other: &Estimate) -> Estimate {
        let (a, b) = (f64::from(self.paths), f64::from(other.paths));
        let total = a + b;
        Estimate {
            mean: std::array::from_fn(|c| (a * self.mean[c] + b * other.mean[c]) / total),
            std_error: std::array::from_fn(|c| {
                (a * a * self.std_error[c].powi(2) + b * b * other.std_error[c].powi(2)).sqrt()
                    / total
            }),
            direct: self.direct,
            paths: self.paths + other.paths,
        }
    }
}

/// A scene ready for path tracing.
pub struct PathTracer<'a> {
    scene: &'a Scene,
    bvh: SceneBvh,
    emitters: Emitters,
    rays: TruthRays,
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn to64(v: V3) -> [f64; 3] {
    v.map(f64::from)
}

fn to32(v: [f64; 3]) -> V3 {
    v.map(|c| c as f32)
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let len = dot(v, v).sqrt();
    v.map(|c| c / len)
}

/// MIS weight of the technique with density `a` against one with `b`.
fn power_heuristic(a: f64, b: f64) -> f64 {
    a * a / (a * a + b * b)
}

/// glTF's recommended range falloff: smooth, 0 at the range.
fn range_window(distance: f64, range: f64) -> f64 {
    if !range.is_finite() {
        return 1.0;
    }
    let x = distance / range;
    (1.0 - x.powi(4)).clamp(0.0, 1.0).powi(2)
}

impl<'a> PathTracer<'a> {
    /// `scene` should be validated ([`Scene::validate`]).
    pub fn new(scene: &'a Scene) -> Self {
        let bvh = SceneBvh::build_flat(scene);
        let rays = TruthRays::new(&bvh);
        Self {
            scene,
            // One level: the truth's scene does not move, and a flat BVH
            // transforms no rays into instances (Cornell box, per ray: 9.9
            // node visits, 7.2 triangle tests; two levels: 10.3, 7.7 and 4
            // instance transforms).
            bvh,
            emitters: Emitters::from_scene(scene),
            rays,
        }
    }

    /// The BVH paths are traced through, for callers that trace their own
    /// primary rays (a camera) before asking for irradiance.
    pub fn bvh(&self) -> &SceneBvh {
        &self.bvh
    }

    fn occluded(&self, origin: V3, direction: V3, t_max: f32) -> bool {
        self.rays.occluded(origin, direction, t_max)
    }

    fn closest(&self, origin: V3, direction: V3) -> Option<SurfaceHit> {
        self.rays.closest(origin, direction, 1e30)
    }

    /// Irradiance from the punctual lights at `p` on unit normal `n`;
    /// shadow rays leave from `origin`, `p` moved off the surface.
    fn lights(&self, p: V3, origin: V3, n: [f64; 3]) -> [f64; 3] {
        let mut total = [0.0; 3];
        for light in &self.scene.lights {
            let (power, scale) = match *light {
                Light::Sun {
                    direction,
                    irradiance,
                } => {
                    let l = unit(to64(direction)).map(|c| -c);
                    let cos = dot(n, l);
                    if cos <= 0.0 || self.occluded(origin, to32(l), 1e30) {
                        continue;
                    }
                    (irradiance, cos)
                }
                Light::Point {
                    position,
                    intensity,
                    range,
                } => match self.punctual(p, origin, n, position, range, None) {
                    Some(scale) => (intensity, scale),
                    None => continue,
                },
                Light::Spot {
                    position,
                    direction,
                    intensity,
                    range,
                    inner_angle,
                    outer_angle,
                } => {
                    let cone = (direction, inner_angle, outer_angle);
                    match self.punctual(p, origin, n, position, range, Some(cone)) {
                        Some(scale) => (intensity, scale),
                        None => continue,
                    }
                }
            };
            for c in 0..3 {
                total[c] += f64::from(power[c]) * scale;
            }
        }
        total
    }

    /// cos / d^2 x falloff x cone for a point or spot light, if unshadowed.
    fn punctual(
        &self,
        p: V3,
        origin: V3,
        n: [f64; 3],
        position: V3,
        range: f32,
        cone: Option<(V3, f32, f32)>,
    ) -> Option<f64> {
        let to_light: [f64; 3] = std::array::from_fn(|k| f64::from(position[k]) - f64::from(p[k]));
        let d2 = dot(to_light, to_light);
        let d = d2.sqrt();
        if d == 0.0 || d >= f64::from(range) {
            return None;
        }
        let l = to_light.map(|c| c / d);
        let cos = dot(n, l);
        if cos <= 0.0 {
            return None;
        }
        let cone = match cone {
            Some((axis, inner, outer)) => {
                let axis = unit(to64(axis));
                let cos_axis = -dot(l, axis);
                f64::from(spot_cone(cos_axis as f32, outer.cos(), inner.cos()))
            }
            None => 1.0,
        };
        let shadow: V3 = std::array::from_fn(|k| position[k] - origin[k]);
        if cone <= 0.0 || self.occluded(origin, shadow, 1.0 - 1e-4) {
            return None;
        }
        Some(cos * cone * range_window(d, f64::from(range)) / d2)
    }

    /// One shadow ray to an emitter picked by power, as radiance reflected
    /// toward a cosine-weighted estimate: L cos / (pi p_light) x the MIS
    /// weight against cosine sampling (p_bsdf = cos / pi). Times the
    /// throughput and pi, it is the same unit as a path's hit.
    /// `u` (uniform in [0, 1)^2) picks the triangle and the point on it.
    fn emitter_sample(&self, x: V3, origin: V3, n: [f64; 3], u: [f64; 2]) -> [f64; 3] {
        if self.emitters.is_empty() {
            return [0.0; 3];
        }
        let (light, u0) = self.emitters.pick_reused(u[0]);
        let y = light.point(u0, u[1]);
        let to_light: [f64; 3] = std::array::from_fn(|k| y[k] - f64::from(x[k]));
        // Both cosines' signs before the square root and the division (a
        // third of this function's time): a sample behind either surface,
        // or a NaN one, costs no more.
        let (facing, facing_light) = (dot(n, to_light), -dot(light.normal, to_light));
        if !(facing > 0.0 && facing_light > 0.0) {
            return [0.0; 3];
        }
        let shadow: V3 = std::array::from_fn(|k| (y[k] - f64::from(origin[k])) as f32);
        if self.occluded(origin, shadow, 1.0 - 1e-4) {
            return [0.0; 3];
        }
        let d = dot(to_light, to_light).sqrt();
        let inv_d = 1.0 / d;
        let (cos, cos_light) = (facing * inv_d, facing_light * inv_d);
        let p_light = self.emitters.solid_angle_pdf(light.radiance, d, cos_light);
        let p_bsdf = cos / PI;
        // L cos / (pi p_light) x p_light^2 / (p_light^2 + p_bsdf^2): the
        // power heuristic's weight folded in, one division.
        let scale = p_bsdf * p_light / (p_light * p_light + p_bsdf * p_bsdf);
        to64(light.radiance).map(|l| l * scale)
    }

    /// The MIS weight of a path that hit an emitter's front at distance
    /// `t`, arriving at `cos_light`, after cosine sampling at `cos`.
    fn hit_weight(&self, radiance: V3, t: f64, cos: f64, cos_light: f64) -> f64 {
        let p_light = self.emitters.solid_angle_pdf(radiance, t, cos_light);
        power_heuristic(cos / PI, p_light)
    }

    /// One path's estimate of the irradiance arriving indirectly (sky,
    /// emitters and bounces) at `origin` around unit normal `n`. `first`
    /// (the path's stratum) takes both the first direction and the first
    /// shadow ray to an emitter: they score separate terms, so sharing it
    /// biases nothing.
    fn path(
        &self,
        origin: V3,
        n: [f64; 3],
        settings: &TruthSettings,
        first: [f64; 2],
        rng: &mut Rng,
    ) -> [f64; 3] {
        let mut radiance = [0.0; 3];
        let mut throughput = [1.0f64; 3];
        let (mut origin, mut n) = (origin, n);
        let sampled = settings.emitter_sampling && !self.emitters.is_empty();
        if sampled {
            let e = self.emitter_sample(origin, origin, n, first);
            (0..3).for_each(|c| radiance[c] += e[c]);
        }
        for bounce in 0..settings.max_bounces {
            let d = if bounce == 0 {
                cosine_direction(n, first)
            } else {
                cosine_direction_from(n, rng)
            };
            let Some(hit) = self.closest(origin, to32(d)) else {
                let sky = to64(self.scene.sky.radiance(to32(d)));
                for c in 0..3 {
                    radiance[c] += throughput[c] * sky[c];
                }
                break;
            };
            let triangle = &self.bvh.triangles[hit.triangle as usize];
            let material = &self.scene.materials[triangle.material as usize];
            let front_normal = to64(hit.normal);
            // The MIS weight only where there is light to weigh: most hits
            // emit nothing, and its divisions were a fifth of a path's
            // shading.
            if hit.front && material.emission != [0.0; 3] {
                let w = if sampled {
                    let cos_light = -dot(front_normal, d);
                    self.hit_weight(material.emission, f64::from(hit.t), dot(n, d), cos_light)
                } else {
                    1.0
                };
                for c in 0..3 {
                    radiance[c] += throughput[c] * f64::from(material.emission[c]) * w;
                }
            }
            let albedo = to64(material.albedo);
            if albedo == [0.0; 3] {
                break;
            }
            // Diffuse: f = albedo / pi; with cosine sampling the cosine and
            // the pdf cancel, leaving the albedo.
            for c in 0..3 {
                throughput[c] *= albedo[c];
            }
            n = if hit.front {
                front_normal
            } else {
                front_normal.map(|c| -c)
            };
            let x: V3 = std::array::from_fn(|k| origin[k] + to32(d)[k] * hit.t);
            origin = offset_ray_origin(x, to32(n));
            let direct = self.lights(x, origin, n);
            for c in 0..3 {
                radiance[c] += throughput[c] * direct[c] / PI;
            }
            if sampled {
                let e = self.emitter_sample(x, origin, n, rng.pair());
                (0..3).for_each(|c| radiance[c] += throughput[c] * e[c]);
            }
            if bounce >= 3 {
                let survive = throughput.iter().copied().fold(0.0, f64::max).min(0.95);
                if rng.next_f64() >= survive {
                    break;
                }
                throughput = throughput.map(|t| t / survive);
            }
        }
        radiance.map(|l| PI * l)
    }

    /// Irradiance at `p` on unit normal `n`; `stream` picks the random
    /// stream (the point's index).
    pub fn irradiance(&self, p: V3, n: V3, settings: &TruthSettings, stream: u64) -> Estimate {
        let n64 = unit(to64(n));
        let origin = offset_ray_origin(p, to32(n64));
        let direct = self.lights(p, origin, n64);
        let mut rng = Rng::new(settings.seed, stream);
        let paths = settings.paths.max(2);
        let strata = Strata::new(paths);
        let mut scores = StratifiedMean::default();
        for i in 0..paths {
            let first = strata.sample(i, &mut rng);
            scores.push(self.path(origin, n64, settings, first, &mut rng), paths);
        }
        let (mean, std_error) = scores.finish();
        Estimate {
            mean: std::array::from_fn(|c| direct[c] + mean[c]),
            std_error,
            direct,
            paths,
        }
    }

    /// Irradiance at `p`, refined as `settings.refine` asks.
    pub fn refined_irradiance(
        &self,
        p: V3,
        n: V3,
        settings: &TruthSettings,
        stream: u64,
    ) -> Estimate {
        match settings.refine {
            Some(refine) => self.irradiance_until(p, n, settings, stream, refine.max_paths, |e| {
                refine.error_ratio(e)
            }),
            None => self.irradiance(p, n, settings, stream),
        }
    }

    /// Irradiance at `p`: a first batch of `settings.paths`, then batches
    /// sized by `paths_to_add` while `error_ratio` (the estimate's error
    /// over its target, for any target: a share of the mean, the demo's
    /// display levels) is above 1, until `max_paths` are in. Batch b takes
    /// stream `stream + b * 2^32`, so no two points' batches share a
    /// stream while there are fewer than 2^32 points.
    pub fn irradiance_until(
        &self,
        p: V3,
        n: V3,
        settings: &TruthSettings,
        stream: u64,
        max_paths: u32,
        error_ratio: impl Fn(&Estimate) -> f64,
    ) -> Estimate {
        let mut estimate = self.irradiance(p, n, settings, stream);
        for batch in 1u64.. {
            let ratio = error_ratio(&estimate);
            // Met, or NaN: no count of paths mends that.
            if ratio <= 1.0 || ratio.is_nan() {
                break;
            }
            let more = paths_to_add(estimate.paths, ratio, max_paths);
            if more == 0 {
                break;
            }
            let top_up = TruthSettings {
                paths: more,
                ..*settings
            };
            let added = self.irradiance(p, n, &top_up, stream + (batch << 32));
            estimate = estimate.combined_with(&added);
        }
        estimate
    }

    /// Irradiance at every (position, normal), in parallel over points.
    pub fn irradiance_at(&self, points: &[(V3, V3)], settings: &TruthSettings) -> Vec<Estimate> {
        points
            .par_iter()
            .enumerate()
            .map(|(i, (p, n))| self.refined_irradiance(*p, *n, settings, i as u64))
            .collect()
    }
}

/// Lambert's formula: the irradiance at `p` on unit normal `n` from a
/// planar polygon of uniform radiance `radiance` wholly above the tangent
/// plane (either winding).
pub fn polygon_irradiance(p: [f64; 3], n: [f64; 3], polygon: &[[f64; 3]], radiance: f64) -> f64 {
    let r: Vec<[f64; 3]> = polygon
        .iter()
        .map(|v| unit(std::array::from_fn(|k| v[k] - p[k])))
        .collect();
    let mut sum = 0.0;
    for i in 0..r.len() {
        let (a, b) = (r[i], r[(i + 1) % r.len()]);
        let angle = dot(a, b).clamp(-1.0, 1.0).acos();
        let normal = unit([
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]);
        sum += angle * dot(normal, n);
    }
    0.5 * radiance * sum.abs()
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod convergence;
