//! How fast the truth converges where it is hardest: on the points
//! `cargo xtask eval --scene cornell --points surface:10` uses.

use super::*;

/// The eval points of `--points surface:N` on the Cornell box, and it.
fn cornell_points(n: usize) -> (Scene, Vec<(V3, V3)>) {
    let (scene, _) = crate::scene::builtin::cornell()
        .validate()
        .expect("the Cornell box is valid");
    let bvh = SceneBvh::build(&scene);
    let points = crate::metrics::surface_points_in(&scene, &bvh, n, 1);
    (scene, points)
}

/// The standard error over the mean, the largest of the three channels.
fn relative_error(e: &Estimate) -> f64 {
    (0..3)
        .map(|c| e.std_error[c] / e.mean[c])
        .fold(0.0, f64::max)
}

/// Per-point relative standard error and the fastest of five timings:
/// a report to run by hand (`--ignored --nocapture`; DDGI_REPORT_PATHS
/// and DDGI_REPORT_POINTS change the defaults), not a check.
#[test]
#[ignore]
fn report_cornell_eval_points() {
    let env = |k: &str, d: usize| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (scene, points) = cornell_points(env("DDGI_REPORT_POINTS", 10));
    let tracer = PathTracer::new(&scene);
    let settings = TruthSettings {
        paths: env("DDGI_REPORT_PATHS", 4096) as u32,
        ..Default::default()
    };
    let mut fastest = f64::INFINITY;
    let mut estimates = Vec::new();
    for _ in 0..5 {
        let start = std::time::Instant::now();
        estimates = tracer.irradiance_at(&points, &settings);
        fastest = fastest.min(start.elapsed().as_secs_f64());
    }
    for (i, (e, (p, n))) in estimates.iter().zip(&points).enumerate() {
        let per: Vec<String> = (0..3)
            .map(|c| format!("{:.3}", 100.0 * e.std_error[c] / e.mean[c]))
            .collect();
        eprintln!(
            "{i}: p {p:?} n {n:?} E {:?} rel se {:.3}% (r g b {})",
            e.mean,
            100.0 * relative_error(e),
            per.join(" ")
        );
    }
    let worst = estimates.iter().map(relative_error).fold(0.0, f64::max);
    eprintln!("worst {:.3}%, time {fastest:.4} s", 100.0 * worst);
}

/// The target, se <= 1% of the mean in every channel at the
/// default 4096 paths, on the eval points that meet it: the ceiling
/// (point 3, 2.2% before the first vertex was stratified) and the green
/// wall near it (point 2, 1.3%) among them. Points 5, 6 and 7 do not meet
/// it yet (they are lit only through two or more bounces, and their error
/// is the variance after the first direction, which stratifying it cannot
/// reach): they are held to what they reach now, so that a change that
/// loses it fails here.
#[test]
fn cornell_eval_points_converge_at_the_default_paths() {
    let (scene, points) = cornell_points(10);
    let estimates = PathTracer::new(&scene).irradiance_at(&points, &TruthSettings::default());
    // Today (se/mean, worst channel, %): 0.53 0.51 0.81 0.90 0.50 1.97
    // 0.95 4.43 0.55 0.60. Point 7's reported error is itself noisy: over
    // 24 seeds it averages 3.6% (in blue), and this seed reads 4.43%
    // (3.69% before the later bounces' directions changed to rejection
    // sampling, which draws other random numbers: the mean over seeds
    // stayed within 4%).
    let bounds = [1.0, 1.0, 1.0, 1.0, 1.0, 2.2, 1.2, 4.8, 1.0, 1.0];
    for (i, (e, bound)) in estimates.iter().zip(bounds).enumerate() {
        let rel = 100.0 * relative_error(e);
        assert!(
            rel <= bound,
            "point {i} {:?}: se {rel:.3}% of the mean, more than {bound}%",
            points[i]
        );
    }
}

/// `settings` at (p, n) played with seeds 0..seeds, each refined as it
/// asks, on stream `stream`.
fn seeded_runs(
    tracer: &PathTracer,
    (p, n): (V3, V3),
    stream: u64,
    seeds: u64,
    settings: TruthSettings,
) -> Vec<Estimate> {
    (0..seeds)
        .map(|seed| tracer.refined_irradiance(p, n, &TruthSettings { seed, ..settings }, stream))
        .collect()
}

/// Per channel, over runs with different seeds: the mean of their means
/// and the means' spread (sample standard deviation), after checking that
/// the spread is no more than 1.5x the mean of the errors the runs report
/// (within the noise of a few dozen runs).
fn honest_over_seeds(runs: &[Estimate], point: usize) -> [(f64, f64); 3] {
    let k = runs.len() as f64;
    std::array::from_fn(|c| {
        let mean = runs.iter().map(|e| e.mean[c]).sum::<f64>() / k;
        let spread =
            (runs.iter().map(|e| (e.mean[c] - mean).powi(2)).sum::<f64>() / (k - 1.0)).sqrt();
        let reported = runs.iter().map(|e| e.std_error[c]).sum::<f64>() / k;
        eprintln!("point {point} channel {c}: spread {spread:.3e}, reported {reported:.3e}");
        assert!(
            spread <= 1.5 * reported,
            "point {point} channel {c}: the means spread {spread:.3e}, the runs report {reported:.3e}"
        );
        (mean, spread)
    })
}

/// The collapsed-strata error is honest: over independent seeds the means
/// spread no more than the error each run reports (within the noise of 24
/// runs), at the ceiling point and at the hardest point.
#[test]
fn the_reported_error_matches_the_spread_over_seeds() {
    let (scene, points) = cornell_points(10);
    let tracer = PathTracer::new(&scene);
    for i in [3, 7] {
        let runs = seeded_runs(&tracer, points[i], i as u64, 24, TruthSettings::default());
        honest_over_seeds(&runs, i);
    }
}

/// Time and worst error of the truths on the eval points: the one before
/// next-event estimation (through today's rays; kernels/README.md times
/// it as it was, built from its own commit), today's fixed 4096 paths,
/// and refined to 1% from a first batch of 4096 and of 1024 paths (a
/// report to run by hand, as above). Five rounds, the order reversed
/// every other one, so that a drift in the machine's speed reads on all
/// alike; each time is the fastest.
#[test]
#[ignore]
fn report_refined_against_the_truth_without_emitter_sampling() {
    let points = std::env::var("DDGI_REPORT_POINTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64);
    let (scene, points) = cornell_points(points);
    let tracer = PathTracer::new(&scene);
    let old = TruthSettings {
        emitter_sampling: false,
        ..Default::default()
    };
    let refined = |pilot: u32| TruthSettings {
        paths: pilot,
        refine: Some(Refine {
            relative_error: 0.01,
            max_paths: 32 * 4096,
        }),
        ..Default::default()
    };
    let truths = [
        ("old (no emitter sampling)", old),
        ("fixed", TruthSettings::default()),
        ("refined, first batch 4096", refined(4096)),
        ("refined, first batch 1024 (eval's default)", refined(1024)),
    ];
    let mut fastest = [f64::INFINITY; 4];
    let mut results = vec![Vec::new(); 4];
    for round in 0..5 {
        let mut order = [0, 1, 2, 3];
        if round % 2 == 1 {
            order.reverse();
        }
        for i in order {
            let settings = &truths[i].1;
            let start = std::time::Instant::now();
            results[i] = tracer.irradiance_at(&points, settings);
            fastest[i] = fastest[i].min(start.elapsed().as_secs_f64());
        }
    }
    for (((name, _), estimates), seconds) in truths.iter().zip(&results).zip(fastest) {
        let mut errors: Vec<f64> = estimates.iter().map(relative_error).collect();
        errors.sort_by(f64::total_cmp);
        let over = errors.iter().filter(|e| **e > 0.01).count();
        let paths: u64 = estimates.iter().map(|e| u64::from(e.paths)).sum();
        eprintln!(
            "{name}: {seconds:.3} s, {:.0} paths a point, median {:.2}%, worst {:.2}%, {over} of {} over 1%",
            paths as f64 / estimates.len() as f64,
            100.0 * errors[errors.len() / 2],
            100.0 * errors[errors.len() - 1],
            errors.len()
        );
    }
}

/// Refining adds paths only where the target is not met: a point that
/// meets it at once is the unrefined estimate, bit for bit; the hardest
/// eval point (3.7% at 4096 paths) reaches 1% from a first batch of 1024
/// in batches of whole multiples of 256, and its mean stays within the
/// joint error of the unrefined one.
#[test]
fn refining_adds_batches_until_the_error_meets_the_target() {
    let (scene, points) = cornell_points(10);
    let tracer = PathTracer::new(&scene);
    let refine = Refine {
        relative_error: 0.01,
        max_paths: 32 * 4096,
    };
    let refined = |paths| TruthSettings {
        paths,
        refine: Some(refine),
        ..Default::default()
    };
    let (p, n) = points[0];
    let once = tracer.irradiance(p, n, &TruthSettings::default(), 0);
    assert!(refine.met_by(&once), "point 0 meets 1% at 4096 paths");
    assert_eq!(tracer.refined_irradiance(p, n, &refined(4096), 0), once);
    let (p, n) = points[7];
    let once = tracer.irradiance(p, n, &TruthSettings::default(), 7);
    assert!(!refine.met_by(&once), "point 7 misses 1% at 4096 paths");
    let more = tracer.refined_irradiance(p, n, &refined(1024), 7);
    assert!(refine.met_by(&more), "refined: {more:?}");
    assert!(
        more.paths > 4096
            && more.paths < refine.max_paths
            && (more.paths - 1024).is_multiple_of(256),
        "{} paths",
        more.paths
    );
    // Any error ratio: one that is never met stops at the cap, each
    // batch at most doubling the paths (1024, 2048, then the 952 left);
    // a NaN one (no count of paths mends it) after the first batch.
    let capped = tracer.irradiance_until(p, n, &refined(1024), 7, 3000, |_| 10.0);
    assert_eq!(capped.paths, 3000);
    let nan = tracer.irradiance_until(p, n, &refined(1024), 7, 3000, |_| f64::NAN);
    assert_eq!(nan.paths, 1024);
    for c in 0..3 {
        let gap = (more.mean[c] - once.mean[c]).abs();
        let joint = (more.std_error[c].powi(2) + once.std_error[c].powi(2)).sqrt();
        assert!(
            gap <= 4.0 * joint,
            "channel {c}: {gap:.3e} apart, joint se {joint:.3e}"
        );
    }
}

/// Stopping on an estimated error from a small first batch keeps the
/// error honest: at the ceiling point (which stops after a few thousand
/// paths) and at the hardest one, refined to 1% from 1024 paths over 16
/// seeds, the means spread no more than the error each run reports
/// (within the noise of 16 runs), and their mean sits within three of
/// its own standard errors of one run of 2^20 paths.
#[test]
fn refined_errors_match_the_spread_over_seeds() {
    let (scene, points) = cornell_points(10);
    let tracer = PathTracer::new(&scene);
    let seeds = 16;
    let refined = TruthSettings {
        paths: 1024,
        refine: Some(Refine {
            relative_error: 0.01,
            max_paths: 32 * 4096,
        }),
        ..Default::default()
    };
    for i in [3, 7] {
        let runs = seeded_runs(&tracer, points[i], i as u64, seeds, refined);
        let long = TruthSettings {
            paths: 1 << 20,
            seed: 99,
            ..Default::default()
        };
        let (p, n) = points[i];
        let long = tracer.irradiance(p, n, &long, i as u64);
        for (c, (mean, spread)) in honest_over_seeds(&runs, i).into_iter().enumerate() {
            let gap = (mean - long.mean[c]).abs();
            let joint =
                ((spread / (seeds as f64).sqrt()).powi(2) + long.std_error[c].powi(2)).sqrt();
            assert!(
                gap <= 3.0 * joint,
                "point {i} channel {c}: mean of the refined runs {mean:.5e}, long run {:.5e}, joint se {joint:.3e}",
                long.mean[c]
            );
        }
    }
}
