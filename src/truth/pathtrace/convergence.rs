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
