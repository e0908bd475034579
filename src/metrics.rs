//! Accuracy metrics against the ground truth ([`crate::truth::pathtrace`]):
//! point sets to measure on, and each metric with a 95% confidence
//! interval that carries the ground truth's own Monte Carlo error.

use crate::bvh::SceneBvh;
use crate::math::{cross, sub, V3};
use crate::reference::bvh::{self as rbvh, NO_HIT};
use crate::scene::{transform_point, Scene};
use crate::truth::pathtrace::Estimate;

/// Two standard errors either side: 95% for a normal error.
const Z95: f64 = 1.96;

/// A value with its 95% confidence interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub value: f64,
    pub lo: f64,
    pub hi: f64,
}

/// Knuth's MMIX LCG, for reproducible point sets.
struct Lcg(u64);

impl Lcg {
    fn next_f32(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

fn length(a: V3) -> f32 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// True when rays along all six axes from `p` either escape or first meet
/// a front face: a back face first means `p` is inside something solid.
fn in_air(bvh: &SceneBvh, p: V3) -> bool {
    (0..6).all(|axis| {
        let mut d = [0.0f32; 3];
        d[axis / 2] = if axis % 2 == 0 { 1.0 } else { -1.0 };
        let hit = rbvh::trace(bvh, p, d, 1e30, false);
        hit.triangle == NO_HIT || hit.front
    })
}

/// Whether a surface within 1 mm faces the point along its normal (the
/// ray starts 1e-5 m off its own surface).
fn covered(bvh: &SceneBvh, p: V3, n: V3) -> bool {
    let origin = std::array::from_fn(|k| p[k] + 1e-5 * n[k]);
    rbvh::trace(bvh, origin, n, 1e-3, true).triangle != NO_HIT
}

/// Whether p lies on a face of the scene's bounds and faces out through it
/// (the underside of a ground slab): no probe of a volume over the bounds
/// stands in front of such a surface, so it measures extrapolation, not
/// the method.
fn faces_out((lo, hi): (V3, V3), p: V3, n: V3) -> bool {
    (0..3).any(|k| {
        let slack = 1e-3 * (hi[k] - lo[k]).max(1e-3);
        (p[k] - lo[k] < slack && n[k] < -0.5) || (hi[k] - p[k] < slack && n[k] > 0.5)
    })
}

/// Up to `count` points uniform by area over every instanced triangle,
/// each with its front-face normal (the side that looks into the air).
/// Points covered by other geometry (a floor under a box standing on it,
/// the ceiling behind a lamp hung 0.5 mm below it) are dropped: 1 mm
/// above them is not air, or something lies within 1 mm along the normal.
pub fn surface_points(scene: &Scene, count: usize, seed: u64) -> Vec<(V3, V3)> {
    surface_points_in(scene, &SceneBvh::build(scene), count, seed)
}

/// [`surface_points`] with the scene's BVH already built (`bvh` must be
/// `scene`'s): a caller that also traces the scene builds it once.
pub fn surface_points_in(scene: &Scene, bvh: &SceneBvh, count: usize, seed: u64) -> Vec<(V3, V3)> {
    sample_surfaces(scene, bvh, count, seed, false)
}

/// [`surface_points_in`] less the points that face out of the scene's
/// bounds (`faces_out`): what a volume spanning the bounds can light
/// (eval's and the sweep's points).
pub fn surface_points_in_bounds(
    scene: &Scene,
    bvh: &SceneBvh,
    count: usize,
    seed: u64,
) -> Vec<(V3, V3)> {
    sample_surfaces(scene, bvh, count, seed, true)
}

fn sample_surfaces(
    scene: &Scene,
    bvh: &SceneBvh,
    count: usize,
    seed: u64,
    in_bounds: bool,
) -> Vec<(V3, V3)> {
    let mut triangles = Vec::new();
    for instance in &scene.instances {
        let mesh = &scene.meshes[instance.mesh as usize];
        for t in &mesh.triangles {
            let v = t.map(|i| transform_point(&instance.transform, mesh.positions[i as usize]));
            let n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
            let area = 0.5 * length(n);
            if area > 0.0 && area.is_finite() {
                triangles.push((v, n.map(|c| c / (2.0 * area)), area));
            }
        }
    }
    let total: f64 = triangles.iter().map(|t| f64::from(t.2)).sum();
    if triangles.is_empty() || total <= 0.0 {
        return Vec::new();
    }
    let mut cumulative = Vec::with_capacity(triangles.len());
    let mut running = 0.0f64;
    for t in &triangles {
        running += f64::from(t.2);
        cumulative.push(running / total);
    }
    let bounds = scene.bounds().filter(|_| in_bounds);
    let mut rng = Lcg(seed);
    (0..count * 4)
        .map(|_| {
            let pick = f64::from(rng.next_f32());
            let i = cumulative
                .partition_point(|&c| c < pick)
                .min(triangles.len() - 1);
            let (v, n, _) = triangles[i];
            // Uniform on the triangle: reflect (u, v) into it.
            let (mut a, mut b) = (rng.next_f32(), rng.next_f32());
            if a + b > 1.0 {
                (a, b) = (1.0 - a, 1.0 - b);
            }
            let p: V3 = std::array::from_fn(|k| {
                v[0][k] + a * (v[1][k] - v[0][k]) + b * (v[2][k] - v[0][k])
            });
            (p, n)
        })
        .filter(|(p, n)| {
            in_air(bvh, std::array::from_fn(|k| p[k] + 1e-3 * n[k]))
                && !covered(bvh, *p, *n)
                && !bounds.is_some_and(|b| faces_out(b, *p, *n))
        })
        .take(count)
        .collect()
}

/// Up to `count` points in the air inside `lo..hi` (see `in_air`), each
/// with a random unit normal along which nothing lies closer than
/// `clearance`. A point stands for a small surface facing its normal: one
/// that faced a wall from nearer than the sampling bias (about a quarter
/// of the probe spacing) would be sampled from behind that wall, which no
/// real surface is, so such points are dropped.
pub fn free_points(
    scene: &Scene,
    lo: V3,
    hi: V3,
    count: usize,
    seed: u64,
    clearance: f32,
) -> Vec<(V3, V3)> {
    free_points_in(&SceneBvh::build(scene), lo, hi, count, seed, clearance)
}

/// [`free_points`] with the scene's BVH already built.
pub fn free_points_in(
    bvh: &SceneBvh,
    lo: V3,
    hi: V3,
    count: usize,
    seed: u64,
    clearance: f32,
) -> Vec<(V3, V3)> {
    let mut rng = Lcg(seed ^ 0xf7ee);
    let mut out = Vec::new();
    for _ in 0..count * 4 {
        if out.len() == count {
            break;
        }
        let p: V3 = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * rng.next_f32());
        // A normal uniform on the sphere.
        let z = 2.0 * rng.next_f32() - 1.0;
        let phi = std::f32::consts::TAU * rng.next_f32();
        let r = (1.0 - z * z).max(0.0).sqrt();
        let n = [r * phi.cos(), r * phi.sin(), z];
        let clear = clearance <= 0.0 || rbvh::trace(bvh, p, n, clearance, true).triangle == NO_HIT;
        if clear && in_air(bvh, p) {
            out.push((p, n));
        }
    }
    out
}

/// Relative RMSE over a point set, summed over the three channels:
/// sqrt(sum |E - T|^2 / sum |T|^2), so dark points do not dominate.
///
/// The truth T' = T + e carries noise of standard error s, which inflates
/// the measured squared error D = sum (E - T')^2 by sum s^2 on average; the
/// value subtracts that, and the interval is D - sum s^2 +- 1.96 sd(D) with
/// var(D) ~ sum (4 (E - T')^2 s^2 + 2 s^4), clamped at 0.
pub fn relative_rmse(estimates: &[[f32; 3]], truth: &[Estimate]) -> Interval {
    let energy = truth
        .iter()
        .flat_map(|t| t.mean)
        .map(|m| m * m)
        .sum::<f64>();
    rmse_relative_to(estimates, truth, energy)
}

/// [`relative_rmse`] on a given scale: `energy` stands for the truth's sum
/// of squares, so the frames of a changing scene (a dark one, whose truth
/// is 0, included) read on one scale. NaN when `energy` is not positive.
pub fn rmse_relative_to(estimates: &[[f32; 3]], truth: &[Estimate], energy: f64) -> Interval {
    let (mut d, mut noise, mut var_d) = (0.0f64, 0.0, 0.0);
    for (e, t) in estimates.iter().zip(truth) {
        for ((&e, &mean), &se) in e.iter().zip(&t.mean).zip(&t.std_error) {
            let diff = f64::from(e) - mean;
            let s2 = se * se;
            d += diff * diff;
            noise += s2;
            var_d += 4.0 * diff * diff * s2 + 2.0 * s2 * s2;
        }
    }
    if energy.is_nan() || energy <= 0.0 {
        return Interval {
            value: f64::NAN,
            lo: f64::NAN,
            hi: f64::NAN,
        };
    }
    let spread = Z95 * var_d.sqrt();
    let rel = |x: f64| (x.max(0.0) / energy).sqrt();
    Interval {
        value: rel(d - noise),
        lo: rel(d - noise - spread),
        hi: rel(d - noise + spread),
    }
}

/// The mean of `a[i] - b[i]` over paired runs (the same frame played with
/// several seeds, say) with its 95% interval by Student's t on n - 1
/// degrees of freedom; None for fewer than two pairs. Pairing cancels what
/// both share (the same truth, the same scene), so it sees the runs' own
/// noise, which a single run's interval does not.
pub fn paired_difference(a: &[f64], b: &[f64]) -> Option<Interval> {
    // t at 0.975 for 1..=15 degrees of freedom; past them 1.96 is within 8%.
    const T975: [f64; 15] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131,
    ];
    let n = a.len().min(b.len());
    if n < 2 {
        return None;
    }
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    let mean = d.iter().sum::<f64>() / n as f64;
    let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let half = T975.get(n - 2).copied().unwrap_or(Z95) * (var / n as f64).sqrt();
    Some(Interval {
        value: mean,
        lo: mean - half,
        hi: mean + half,
    })
}

/// Mean irradiance of a point set, averaged over the three channels.
fn mean_irradiance(values: &[[f64; 3]]) -> f64 {
    let n = values.len().max(1) as f64;
    values
        .iter()
        .map(|v| (v[0] + v[1] + v[2]) / 3.0)
        .sum::<f64>()
        / n
}

/// Light leak: mean irradiance over the points in the closed room divided
/// by the mean over the points in the lit room (channel means). For the
/// estimates the interval is the value itself; use
/// [`leak_ratio_of_truth`] for the ground truth's own ratio.
pub fn leak_ratio(closed: &[[f32; 3]], lit: &[[f32; 3]]) -> f64 {
    let widen = |v: &[[f32; 3]]| -> Vec<[f64; 3]> { v.iter().map(|e| e.map(f64::from)).collect() };
    mean_irradiance(&widen(closed)) / mean_irradiance(&widen(lit))
}

/// The ground truth's leak ratio, with an interval by the delta method
/// from the standard errors of both means.
pub fn leak_ratio_of_truth(closed: &[Estimate], lit: &[Estimate]) -> Interval {
    let stats = |set: &[Estimate]| {
        let n = set.len().max(1) as f64;
        let mean = mean_irradiance(&set.iter().map(|e| e.mean).collect::<Vec<_>>());
        // Channel mean of independent points: var = sum(se_c^2) / 9 / n^2.
        let var: f64 = set
            .iter()
            .map(|e| e.std_error.iter().map(|s| s * s).sum::<f64>() / 9.0)
            .sum::<f64>()
            / (n * n);
        (mean, var)
    };
    let ((a, va), (b, vb)) = (stats(closed), stats(lit));
    let ratio = a / b;
    let sd = (va / (b * b) + vb * a * a / (b * b * b * b)).sqrt();
    Interval {
        value: ratio,
        lo: (ratio - Z95 * sd).max(0.0),
        hi: ratio + Z95 * sd,
    }
}

/// The error of a run split in two: `bias`, the relative RMSE of the mean
/// over frames (what more frames of the same method never remove), and
/// `noise`, the frame-to-frame spread relative to the truth's energy, on
/// the same scale (a single frame's squared RMSE is about bias^2 + noise^2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BiasNoise {
    pub bias: Interval,
    pub noise: f64,
}

/// Each point's irradiance averaged over the frames (`frames[frame][point]`),
/// in f64: against the truth, its error is the point's bias.
pub fn frame_means(frames: &[Vec<[f32; 3]>]) -> Vec<[f64; 3]> {
    let count = frames.len().max(1) as f64;
    let points = frames.first().map_or(0, Vec::len);
    (0..points)
        .map(|i| {
            std::array::from_fn(|c| frames.iter().map(|f| f64::from(f[i][c])).sum::<f64>() / count)
        })
        .collect()
}

/// Bias and noise over `frames[frame][point]` against `truth`. Blending
/// makes frames an exponential moving average of independent updates with
/// coefficient `hysteresis`, so they are correlated: the mean's own noise
/// is var x (1 + h) / (1 - h) / frames, and it is subtracted as the
/// truth's is (see [`relative_rmse`]), so a noisy method does not read as
/// biased. Meaningful when frames are well past (1 + h) / (1 - h).
pub fn bias_and_noise(frames: &[Vec<[f32; 3]>], truth: &[Estimate], hysteresis: f32) -> BiasNoise {
    let count = frames.len().max(1) as f64;
    let h = f64::from(hysteresis).clamp(0.0, 0.9999);
    let correlation = (1.0 + h) / (1.0 - h);
    let (mut spread, mut energy) = (0.0, 0.0);
    let all_means = frame_means(frames);
    let mut means = Vec::with_capacity(truth.len());
    let mut widened = Vec::with_capacity(truth.len());
    for (point, t) in truth.iter().enumerate() {
        // No frames: every mean reads 0, as the sums over none did.
        let mean = all_means.get(point).copied().unwrap_or([0.0; 3]);
        let mut var = [0.0f64; 3];
        for c in 0..3 {
            let values = frames.iter().map(|f| f64::from(f[point][c]));
            var[c] = values.map(|v| (v - mean[c]) * (v - mean[c])).sum::<f64>() / count;
            spread += var[c];
            energy += t.mean[c] * t.mean[c];
        }
        means.push(mean.map(|m| m as f32));
        widened.push(Estimate {
            std_error: std::array::from_fn(|c| {
                (t.std_error[c] * t.std_error[c] + var[c] * correlation / count).sqrt()
            }),
            ..*t
        });
    }
    BiasNoise {
        bias: relative_rmse(&means, &widened),
        noise: if energy > 0.0 {
            (spread / energy).sqrt()
        } else {
            f64::NAN
        },
    }
}

/// Below this share of the brightest point's mean a point is dark: its
/// relative spread measures float noise, not flicker. two_rooms' closed
/// room reads 1e-19 to 1e-15 W/m^2 (its truth is 0), where a budget of 32
/// rays read a flicker of 1.08 against 0.11 for the fixed 32, all of it
/// from such points' CV of 3 to 4.7.
pub const FLICKER_DARK: f64 = 1e-6;

/// Temporal coefficient of variation: for each point the standard
/// deviation over updates of its channel-mean irradiance divided by its
/// mean, averaged over the points that are not dark (a mean at most
/// FLICKER_DARK of the brightest one's). `series[update][point]`.
pub fn flicker(series: &[Vec<[f32; 3]>]) -> f64 {
    let Some(first) = series.first() else {
        return 0.0;
    };
    let frames = series.len() as f64;
    // Each point's channel-mean values over the updates, and their mean.
    let points: Vec<(Vec<f64>, f64)> = (0..first.len())
        .map(|point| {
            let values: Vec<f64> = series
                .iter()
                .map(|frame| frame[point].iter().map(|&c| f64::from(c)).sum::<f64>() / 3.0)
                .collect();
            let mean = values.iter().sum::<f64>() / frames;
            (values, mean)
        })
        .collect();
    let brightest = points.iter().map(|p| p.1).fold(0.0, f64::max);
    let mut total = 0.0;
    let mut counted = 0usize;
    for &(ref values, mean) in &points {
        if mean <= FLICKER_DARK * brightest {
            continue;
        }
        let var = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / frames;
        total += var.sqrt() / mean;
        counted += 1;
    }
    if counted == 0 {
        0.0
    } else {
        total / counted as f64
    }
}

/// The first update (1-based) from which the value stays within
/// `tolerance` (relative) of `steady`; None if it never settles.
pub fn updates_to_converge(values: &[f64], steady: f64, tolerance: f64) -> Option<usize> {
    let within = |v: &f64| (v - steady).abs() <= tolerance * steady.abs();
    let last_outside = values.iter().rposition(|v| !within(v));
    match last_outside {
        None => Some(1).filter(|_| !values.is_empty()),
        Some(i) if i + 1 < values.len() => Some(i + 2),
        Some(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Material, Mesh};

    fn estimate(mean: f64, se: f64) -> Estimate {
        Estimate {
            mean: [mean; 3],
            std_error: [se; 3],
            direct: [0.0; 3],
            paths: 0,
        }
    }

    #[test]
    fn a_paired_difference_takes_students_t_on_the_pairs() {
        // Differences 1, 2, 3, 4: mean 2.5, sd sqrt(5/3), t(3) 3.182.
        let d = paired_difference(&[1.0, 2.0, 3.0, 4.0], &[0.0; 4]).unwrap();
        let half = 3.182 * (5.0f64 / 3.0 / 4.0).sqrt();
        assert!((d.value - 2.5).abs() < 1e-12, "{d:?}");
        assert!((d.lo - (2.5 - half)).abs() < 1e-9 && (d.hi - (2.5 + half)).abs() < 1e-9);
        // What both share cancels: a constant offset has no spread.
        let d = paired_difference(&[5.0, 7.0, 6.0], &[4.0, 6.0, 5.0]).unwrap();
        assert!((d.value - 1.0).abs() < 1e-12 && (d.hi - d.lo).abs() < 1e-12);
        assert!(paired_difference(&[1.0], &[0.0]).is_none());
        // Past the table, the normal's 1.96.
        let a: Vec<f64> = (0..40).map(|i| f64::from(i % 2)).collect();
        let d = paired_difference(&a, &[0.0; 40]).unwrap();
        let half = 1.96 * (0.25 * 40.0 / 39.0 / 40.0f64).sqrt();
        assert!((d.hi - d.value - half).abs() < 1e-9, "{d:?}");
    }

    #[test]
    fn bias_and_noise_are_told_apart() {
        let truth: Vec<_> = (0..200).map(|_| estimate(1.0, 0.0)).collect();
        // Frames that alternate 1.1 +- 0.2 around a mean 10% high: bias
        // 0.1, noise 0.2 (uncorrelated, h = 0, so little is subtracted).
        let frames: Vec<Vec<[f32; 3]>> = (0..400)
            .map(|f| vec![[if f % 2 == 0 { 1.3 } else { 0.9 }; 3]; 200])
            .collect();
        let split = bias_and_noise(&frames, &truth, 0.0);
        assert!((split.noise - 0.2).abs() < 1e-6, "{split:?}");
        assert!((split.bias.value - 0.1).abs() < 0.005, "{split:?}");
        assert!(
            split.bias.lo <= 0.1 && 0.1 <= split.bias.hi + 1e-9,
            "{split:?}"
        );
        // An unbiased method with the same noise reads no bias.
        let centred: Vec<Vec<[f32; 3]>> = (0..400)
            .map(|f| vec![[if f % 2 == 0 { 1.2 } else { 0.8 }; 3]; 200])
            .collect();
        let split = bias_and_noise(&centred, &truth, 0.0);
        assert!(split.bias.value < 1e-3, "{split:?}");
    }

    #[test]
    fn relative_rmse_of_a_known_error_and_its_noise_correction() {
        let truth: Vec<_> = (0..100).map(|_| estimate(1.0, 0.0)).collect();
        let exact = relative_rmse(&vec![[1.1; 3]; 100], &truth);
        assert!((exact.value - 0.1).abs() < 1e-6, "{exact:?}");
        assert_eq!((exact.lo, exact.hi), (exact.value, exact.value));
        // A truth with real noise of sd 0.05 (Box-Muller): noise alone must
        // not read as a 5% error, and the interval must hold the true 10%.
        let mut rng = Lcg(5);
        let noisy: Vec<_> = (0..400)
            .map(|_| {
                let (u, v) = (rng.next_f32().max(1e-7) as f64, rng.next_f32() as f64);
                let g = (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos();
                estimate(1.0 + 0.05 * g, 0.05)
            })
            .collect();
        let r = relative_rmse(&vec![[1.0; 3]; 400], &noisy);
        assert!(r.value < 0.02 && r.lo == 0.0, "{r:?}");
        let r = relative_rmse(&vec![[1.1; 3]; 400], &noisy);
        assert!(r.lo < 0.1 && 0.1 < r.hi, "{r:?}");
    }

    #[test]
    fn an_error_on_a_given_scale_reads_a_dark_frame() {
        // A dark frame (truth 0) read 0.05 high everywhere, on the scale
        // of a lit frame of 1: 0.05, where relative_rmse has no scale.
        let dark: Vec<_> = (0..10).map(|_| estimate(0.0, 0.0)).collect();
        let lit_energy = 10.0 * 3.0;
        let r = rmse_relative_to(&[[0.05; 3]; 10], &dark, lit_energy);
        assert!((r.value - 0.05).abs() < 1e-6, "{r:?}");
        assert!(relative_rmse(&[[0.05; 3]; 10], &dark).value.is_nan());
        assert!(rmse_relative_to(&[[0.05; 3]; 10], &dark, 0.0)
            .value
            .is_nan());
        // On the truth's own scale it is relative_rmse.
        let lit: Vec<_> = (0..10).map(|_| estimate(1.0, 0.0)).collect();
        let own = rmse_relative_to(&[[1.1; 3]; 10], &lit, lit_energy);
        assert_eq!(own, relative_rmse(&[[1.1; 3]; 10], &lit));
    }

    #[test]
    fn leak_flicker_and_convergence() {
        assert!((leak_ratio(&[[0.01; 3]], &[[1.0; 3], [3.0; 3]]) - 0.005).abs() < 1e-9);
        let t = leak_ratio_of_truth(&[estimate(0.0, 0.001)], &[estimate(2.0, 0.01)]);
        assert_eq!(t.value, 0.0);
        assert!(t.hi > 0.0 && t.hi < 0.01, "{t:?}");
        let steady = vec![vec![[2.0f32; 3]; 4]; 10];
        assert_eq!(flicker(&steady), 0.0);
        let blinking: Vec<_> = (0..10).map(|i| vec![[1.0 + (i % 2) as f32; 3]]).collect();
        assert!((flicker(&blinking) - 1.0 / 3.0).abs() < 1e-6);
        // A dark point (1e-16, swinging by 4x its mean) beside it is float
        // noise: it counts for nothing. A dim one (1e-3) still counts.
        let dark: Vec<_> = (0..10)
            .map(|i| {
                let spike = if i % 5 == 0 { 5e-16 } else { 0.0 };
                vec![[1.0 + (i % 2) as f32; 3], [spike; 3]]
            })
            .collect();
        assert!(
            (flicker(&dark) - 1.0 / 3.0).abs() < 1e-6,
            "{}",
            flicker(&dark)
        );
        let dim: Vec<_> = (0..10)
            .map(|i| {
                vec![
                    [1.0 + (i % 2) as f32; 3],
                    [1e-3 * (1.0 + (i % 2) as f32); 3],
                ]
            })
            .collect();
        assert!(
            (flicker(&dim) - 1.0 / 3.0).abs() < 1e-6,
            "{}",
            flicker(&dim)
        );
        let ramp = [0.5, 0.8, 0.9, 0.96, 1.01, 0.99];
        assert_eq!(updates_to_converge(&ramp, 1.0, 0.05), Some(4));
        assert_eq!(updates_to_converge(&[0.5, 0.6], 1.0, 0.05), None);
    }

    #[test]
    fn point_sets_land_on_surfaces_and_in_air() {
        let mut scene = Scene::default();
        let white = scene.add_material(Material::diffuse([0.5; 3]));
        let mut mesh = Mesh::default();
        mesh.add_box([0.0; 3], [1.0; 3], white); // a solid cube, facing out
        scene.add_mesh(mesh);
        let surface = surface_points(&scene, 600, 1);
        assert_eq!(surface.len(), 600);
        // Every face of a lone cube faces out of its bounds.
        let bvh = SceneBvh::build(&scene);
        assert!(surface_points_in_bounds(&scene, &bvh, 600, 1).is_empty());
        for (p, n) in &surface {
            let on_face =
                (0..3).any(|k| (p[k] == 0.0 && n[k] == -1.0) || (p[k] == 1.0 && n[k] == 1.0));
            assert!(on_face, "{p:?} {n:?}");
        }
        // Equal areas: each face gets about 100 (binomial sd ~9).
        let up = surface.iter().filter(|(_, n)| n[1] == 1.0).count();
        assert!((64..=136).contains(&up), "{up}");
        let air = free_points(&scene, [-1.0; 3], [2.0; 3], 200, 2, 0.0);
        assert!(air.len() > 150);
        for (p, n) in &air {
            assert!(
                !p.iter().all(|c| (0.0..=1.0).contains(c)),
                "{p:?} is inside the cube"
            );
            assert!((length(*n) - 1.0).abs() < 1e-5);
        }
        // With clearance, no point faces the cube from nearer than 0.5.
        let bvh = SceneBvh::build(&scene);
        let clear = free_points(&scene, [-1.0; 3], [2.0; 3], 200, 2, 0.5);
        assert!(clear.len() > 100, "{}", clear.len());
        for (p, n) in &clear {
            assert_eq!(
                rbvh::trace(&bvh, *p, *n, 0.5, true).triangle,
                NO_HIT,
                "{p:?} {n:?}"
            );
        }
    }
}
