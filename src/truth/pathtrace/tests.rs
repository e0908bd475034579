//! The path tracer against analytic irradiance. Monte Carlo checks allow
//! 4 standard errors (a false failure once in ~16000 checks; the seeds are
//! fixed, so a pass stays a pass), plus 1e-12 relative for the f64 running
//! mean (each of its <= 2^14 steps rounds by at most 2^-53).

use super::*;
use crate::scene::{Material, Mesh};

const FOUR_SIGMA: f64 = 4.0;

fn settings(paths: u32) -> TruthSettings {
    TruthSettings {
        paths,
        ..Default::default()
    }
}

fn scene_with(mesh: Mesh, materials: &[Material]) -> Scene {
    let mut scene = Scene::default();
    for m in materials {
        scene.add_material(*m);
    }
    scene.add_mesh(mesh);
    scene.validate().expect("a valid test scene").0
}

fn mesh() -> Mesh {
    Mesh {
        name: "test".into(),
        ..Mesh::default()
    }
}

fn assert_within(label: &str, e: &Estimate, want: f64, extra: f64) {
    for c in 0..3 {
        let bound = FOUR_SIGMA * e.std_error[c] + extra + 1e-12 * want.abs();
        let err = (e.mean[c] - want).abs();
        assert!(
            err <= bound,
            "{label}: channel {c}: {} vs analytic {want} (error {err}, bound {bound}, se {})",
            e.mean[c],
            e.std_error[c]
        );
    }
}

#[test]
fn uniform_sky_gives_pi_l_exactly() {
    let scene = crate::scene::builtin::sky_only();
    let tracer = PathTracer::new(&scene);
    let e = tracer.irradiance([0.3, -2.0, 5.0], [0.0, 0.6, 0.8], &settings(256), 0);
    // Every path misses and scores pi * 1: no variance at all.
    assert_within("sky_only", &e, PI, 1e-12);
    assert_eq!(e.std_error, [0.0; 3]);
}

fn closed_box(rho: f32, le: f32) -> Scene {
    let mut m = mesh();
    m.add_box([-1.0; 3], [1.0; 3], 0);
    for t in &mut m.triangles {
        t.swap(1, 2); // facing in
    }
    scene_with(
        m,
        &[Material {
            albedo: [rho; 3],
            emission: [le; 3],
        }],
    )
}

#[test]
fn closed_enclosure_gives_pi_le_over_one_minus_rho() {
    for rho in [0.0f32, 0.5, 0.8] {
        let scene = closed_box(rho, 1.0);
        let tracer = PathTracer::new(&scene);
        let want = PI / (1.0 - f64::from(rho));
        for (p, n) in [
            ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0]),
            ([0.2, 0.1, -0.3], [0.6, 0.0, 0.8]),
            ([1.0, 0.5, 0.5], [-1.0, 0.0, 0.0]),
        ] {
            let e = tracer.irradiance(p, n, &settings(4096), 1);
            assert_within(&format!("rho {rho} at {p:?}"), &e, want, 0.0);
            if rho > 0.0 {
                assert!(e.std_error[0] > 0.0, "bounces must show variance");
            }
        }
    }
}

/// A regular n-gon of radius `radius` at height `h` above the origin,
/// facing down (counter-clockwise seen from below).
fn disk(sides: usize, radius: f64, h: f64) -> Vec<[f64; 3]> {
    (0..sides)
        .map(|i| {
            let a = 2.0 * PI * i as f64 / sides as f64;
            [radius * a.cos(), h, radius * a.sin()]
        })
        .collect()
}

fn emitter_scene(polygon: &[[f64; 3]], radiance: f32) -> Scene {
    let mut m = mesh();
    let corners: Vec<V3> = polygon.iter().map(|v| to32(*v)).collect();
    m.add_polygon(&corners, 0);
    scene_with(m, &[Material::emitter([radiance; 3])])
}

fn disk_formula(l: f64, r: f64, h: f64) -> f64 {
    PI * l * r * r / (r * r + h * h)
}

#[test]
fn disk_light_on_its_axis() {
    let (sides, r, h, l) = (256, 0.5, 1.0, 2.0);
    let polygon = disk(sides, r, h);
    // The 256-gon lies between the disk and the disk of its inscribed
    // circle, so Lambert's value must too: this checks Lambert's formula.
    let lambert = polygon_irradiance([0.0; 3], [0.0, 1.0, 0.0], &polygon, l);
    let inner = disk_formula(l, r * (PI / sides as f64).cos(), h);
    let outer = disk_formula(l, r, h);
    assert!(
        (inner..=outer).contains(&lambert),
        "{inner} <= {lambert} <= {outer}"
    );
    let scene = emitter_scene(&polygon, l as f32);
    let tracer = PathTracer::new(&scene);
    let e = tracer.irradiance([0.0; 3], [0.0, 1.0, 0.0], &settings(16384), 2);
    assert_within("disk on axis", &e, outer, outer - inner);
}

#[test]
fn polygon_light_matches_lamberts_formula() {
    // A tilted quad off to one side of a tilted receiver.
    let quad = [
        [0.5, 1.0, -0.2],
        [0.9, 1.3, -0.2],
        [0.9, 1.3, 0.6],
        [0.5, 1.0, 0.6],
    ];
    let n = unit([0.3, 1.0, 0.1]);
    let p = [0.1, 0.0, 0.05];
    let lambert = polygon_irradiance(p, n, &quad, 3.0);
    assert!(lambert > 0.05, "the quad must be well in view: {lambert}");
    // Both windings: one of them faces the receiver, and only it emits.
    let mut scene = emitter_scene(&quad, 3.0);
    let tracer = PathTracer::new(&scene);
    let front = tracer.irradiance(to32(p), to32(n), &settings(16384), 3);
    scene.meshes[0]
        .triangles
        .iter_mut()
        .for_each(|t| t.swap(1, 2));
    let tracer = PathTracer::new(&scene);
    let back = tracer.irradiance(to32(p), to32(n), &settings(16384), 3);
    let (lit, dark) = if front.mean[0] > back.mean[0] {
        (front, back)
    } else {
        (back, front)
    };
    assert_within("polygon light", &lit, lambert, 0.0);
    assert_eq!(dark.mean, [0.0; 3], "a back face emits nothing");
}

#[test]
fn point_spot_and_sun_lights_by_inverse_square_and_cosine() {
    // A black floor; nothing bounces, so the direct term is exact.
    let mut m = mesh();
    m.add_polygon(
        &[
            [-5.0, 0.0, -5.0],
            [-5.0, 0.0, 5.0],
            [5.0, 0.0, 5.0],
            [5.0, 0.0, -5.0],
        ],
        0,
    );
    let mut scene = scene_with(m, &[Material::diffuse([0.0; 3])]);
    scene.lights = vec![Light::Point {
        position: [1.0, 2.0, 0.0],
        intensity: [4.0; 3],
        range: f32::INFINITY,
    }];
    let tracer = PathTracer::new(&scene);
    let e = tracer.irradiance([0.0; 3], [0.0, 1.0, 0.0], &settings(16), 0);
    // I cos / d^2 with d^2 = 5, cos = 2 / sqrt 5.
    assert_within("point", &e, 4.0 * 2.0 / 5f64.powf(1.5), 1e-6);

    scene.lights = vec![Light::Sun {
        direction: [0.0, -1.0, -1.0],
        irradiance: [2.0; 3],
    }];
    let tracer = PathTracer::new(&scene);
    let e = tracer.irradiance([0.0; 3], [0.0, 1.0, 0.0], &settings(16), 0);
    assert_within("sun", &e, 2.0 / 2f64.sqrt(), 1e-6);
    // From below the floor the sun is shadowed.
    let e = tracer.irradiance([0.0, -1.0, 0.0], [0.0, 1.0, 0.0], &settings(16), 0);
    assert_within("shadowed sun", &e, 0.0, 0.0);

    let spot = |inner: f32, outer: f32| Light::Spot {
        position: [0.0, 2.0, 0.0],
        direction: [0.0, -1.0, 0.0],
        intensity: [8.0; 3],
        range: 10.0,
        inner_angle: inner,
        outer_angle: outer,
    };
    // Straight below, inside the inner cone: I / d^2 x the range window.
    scene.lights = vec![spot(0.3, 0.5)];
    let tracer = PathTracer::new(&scene);
    let e = tracer.irradiance([0.0; 3], [0.0, 1.0, 0.0], &settings(16), 0);
    let window = (1.0 - 0.2f64.powi(4)).powi(2);
    assert_within("spot", &e, 8.0 / 4.0 * window, 1e-5);
    // 45 degrees off the axis: outside the outer cone.
    let e = tracer.irradiance([2.0, 0.0, 0.0], [0.0, 1.0, 0.0], &settings(16), 0);
    assert_within("outside the cone", &e, 0.0, 0.0);
}

#[test]
fn deterministic_for_a_seed_and_any_thread_count() {
    let scene = closed_box(0.6, 1.0);
    let tracer = PathTracer::new(&scene);
    let points: Vec<(V3, V3)> = (0..16)
        .map(|i| ([0.1 * i as f32 - 0.8, -1.0, 0.0], [0.0, 1.0, 0.0]))
        .collect();
    let s = settings(64);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool")
            .install(|| tracer.irradiance_at(&points, &s))
    };
    let one = run(1);
    assert_eq!(one, run(3));
    assert_eq!(one, tracer.irradiance_at(&points, &s));
    let other = tracer.irradiance_at(&points, &TruthSettings { seed: 1, ..s });
    assert_ne!(one, other, "the seed must matter");
}

/// Next-event estimation against the same paths without it: unbiased
/// both ways (each within its own 4 sigma of Lambert's value), and on the
/// analytic emitter cases at least 3x lower standard error. (It was 10x
/// before the first direction was stratified: stratifying covers the
/// light's solid angle evenly, which cut the hits' error 4.5x on the disk.)
#[test]
fn emitter_sampling_cuts_the_standard_error_threefold() {
    let without = |paths| TruthSettings {
        emitter_sampling: false,
        ..settings(paths)
    };
    // Both ways within 4 sigma of `want`; the standard error ratio.
    let compare = |label: &str, scene: &Scene, p: [f64; 3], n: [f64; 3], want: f64, stream| {
        let tracer = PathTracer::new(scene);
        let on = tracer.irradiance(to32(p), to32(n), &settings(4096), stream);
        let off = tracer.irradiance(to32(p), to32(n), &without(4096), stream);
        assert_within(&format!("{label}, sampled"), &on, want, 0.0);
        assert_within(&format!("{label}, hit only"), &off, want, 0.0);
        let ratio = off.std_error[0] / on.std_error[0];
        eprintln!(
            "{label}: se {:.2e} sampled, {:.2e} hit only ({ratio:.0}x)",
            on.std_error[0], off.std_error[0]
        );
        ratio
    };
    let (r, h, l) = (0.5, 1.0, 2.0);
    let polygon = disk(256, r, h);
    let (p, n) = ([0.0; 3], [0.0, 1.0, 0.0]);
    let lambert = polygon_irradiance(p, n, &polygon, l);
    let ratio = compare("disk", &emitter_scene(&polygon, l as f32), p, n, lambert, 5);
    assert!(ratio >= 3.0, "disk: standard error only {ratio:.1}x lower");

    let quad = [
        [0.5, 1.0, -0.2],
        [0.9, 1.3, -0.2],
        [0.9, 1.3, 0.6],
        [0.5, 1.0, 0.6],
    ];
    let (p, n) = ([0.1, 0.0, 0.05], unit([0.3, 1.0, 0.1]));
    let mut scene = emitter_scene(&quad, 3.0);
    // Face the receiver (the windings of polygon_light_matches_...).
    if PathTracer::new(&scene)
        .irradiance(to32(p), to32(n), &settings(64), 0)
        .mean[0]
        == 0.0
    {
        scene.meshes[0]
            .triangles
            .iter_mut()
            .for_each(|t| t.swap(1, 2));
    }
    let lambert = polygon_irradiance(p, n, &quad, 3.0);
    let ratio = compare("quad", &scene, p, n, lambert, 6);
    assert!(ratio >= 3.0, "quad: standard error only {ratio:.1}x lower");

    // The closed emitting box: every direction hits an emitter, so the
    // hits alone have no variance to find; sampling must stay unbiased.
    let scene = closed_box(0.5, 1.0);
    let tracer = PathTracer::new(&scene);
    let on = tracer.irradiance([0.0, -1.0, 0.0], [0.0, 1.0, 0.0], &settings(4096), 7);
    assert_within("closed box, sampled", &on, PI / 0.5, 0.0);
    let off = tracer.irradiance([0.0, -1.0, 0.0], [0.0, 1.0, 0.0], &without(4096), 7);
    assert_within("closed box, hit only", &off, PI / 0.5, 0.0);
    eprintln!(
        "closed box rho 0.5: se {:.2e} sampled, {:.2e} hit only",
        on.std_error[0], off.std_error[0]
    );
}
