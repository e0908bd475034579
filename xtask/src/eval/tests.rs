//! eval's flag parsing, its leak-ratio refusals and `--dynamic`'s, and a tiny
//! moving world played on lavapipe over one seed and two.

use super::*;
use ddgi_targets::Target;

fn parse(args: &[&str]) -> Result<EvalArgs, String> {
    crate::args::parse_flags("eval", args)
}

fn refused(extra: &[&str]) -> String {
    let mut args = vec!["--scene", "cornell", "--points", "surface:8"];
    args.extend_from_slice(extra);
    parse(&args).unwrap_err().to_string()
}

#[test]
fn every_count_and_number_is_bounded_and_the_refusal_names_it() {
    let whole = |flag: &str, v: &str, range: &str| {
        format!("{flag} {v:?}: must be a whole number in {range}")
    };
    let cases = [
        ("--updates", "0", whole("--updates", "0", "1..=10000")),
        ("--updates", "10001", whole("--updates", "10001", "1..=10000")),
        ("--paths", "0", whole("--paths", "0", "1..=1048576")),
        ("--frames", "0", whole("--frames", "0", "1..=10000")),
        (
            "--spacing",
            "0",
            "--spacing \"0\": must be a finite number > 0".into(),
        ),
        (
            "--distance-exponent",
            "0",
            "--distance-exponent \"0\": must be a finite number > 0".into(),
        ),
        (
            "--gamma",
            "-1",
            "--gamma \"-1\": must be a finite number > 0".into(),
        ),
        (
            "--adaptive-threshold",
            "inf",
            "--adaptive-threshold \"inf\": must be a finite number >= 0, or off".into(),
        ),
        (
            "--adaptive-threshold",
            "-0.1",
            "--adaptive-threshold \"-0.1\": must be a finite number >= 0, or off".into(),
        ),
        (
            "--truth-error",
            "1.5",
            "--truth-error \"1.5\": must be a number in [0, 1]".into(),
        ),
        (
            "--truth-error",
            "NaN",
            "--truth-error \"NaN\": must be a number in [0, 1]".into(),
        ),
        (
            "--emitters",
            "both",
            "--emitters \"both\": must be one of sampled, seen-by-rays".into(),
        ),
        ("--cascades", "0", whole("--cascades", "0", "1..=8")),
        ("--cascades", "100", whole("--cascades", "100", "1..=8")),
        (
            "--cascades",
            "2147483648",
            whole("--cascades", "2147483648", "1..=8"),
        ),
        ("--rays", "0", whole("--rays", "0", "1..=65536")),
        (
            "--seed",
            "18446744073709551616",
            whole("--seed", "18446744073709551616", "0..=18446744073709551615"),
        ),
        ("--seed", "-1", whole("--seed", "-1", "0..=18446744073709551615")),
        (
            "--rays",
            "4294967296",
            whole("--rays", "4294967296", "1..=65536"),
        ),
        (
            "--probes",
            "6,0,6",
            "--probes \"6,0,6\": must be three comma-separated values, each a whole number in 1..=128".into(),
        ),
        (
            "--probes",
            "6,6",
            "--probes \"6,6\": must be three comma-separated values, each a whole number in 1..=128".into(),
        ),
        (
            "--hysteresis",
            "1",
            "--hysteresis \"1\": must be a number in [0, 0.9999] (ddgi::volume::MAX_HYSTERESIS)".into(),
        ),
        (
            "--hysteresis",
            "NaN",
            "--hysteresis \"NaN\": must be a number in [0, 0.9999] (ddgi::volume::MAX_HYSTERESIS)".into(),
        ),
        (
            "--sky",
            "1,-1,1",
            "--sky \"1,-1,1\": must be three comma-separated values, each a finite number >= 0".into(),
        ),
        (
            "--sky",
            "inf,0,0",
            "--sky \"inf,0,0\": must be three comma-separated values, each a finite number >= 0".into(),
        ),
        ("--irradiance-res", "2", whole("--irradiance-res", "2", "3..=14")),
        ("--irradiance-res", "15", whole("--irradiance-res", "15", "3..=14")),
        (
            "--bias-k",
            "1.5",
            "--bias-k \"1.5\": must be a number in [0, 4/3]".into(),
        ),
        (
            "--bias-k",
            "NaN",
            "--bias-k \"NaN\": must be a number in [0, 4/3]".into(),
        ),
        (
            "--scroll-to",
            "0,NaN,0",
            "--scroll-to \"0,NaN,0\": must be three comma-separated values, each a finite number".into(),
        ),
    ];
    for (flag, value, want) in cases {
        assert_eq!(refused(&[flag, value]), want, "{flag} {value}");
    }
    let e = refused(&["--updates"]);
    assert!(e.contains("a value is required for '--updates <N>'"), "{e}");
    let e = refused(&["--frobnicate"]);
    assert!(e.contains("unexpected argument '--frobnicate'"), "{e}");
    assert!(refused(&["--backend", "nope"]).starts_with("unknown backend \"nope\""));
}

#[test]
fn the_bounds_themselves_are_accepted() {
    let o = parse(&[
        "--scene",
        "cornell",
        "--points",
        "p.json",
        "--updates",
        "1",
        "--rays",
        "33",
        "--cascades",
        "8",
        "--hysteresis",
        "0.9999",
        "--probes",
        "1,128,1",
        "--sky",
        "0,0,0",
        "--scroll-to",
        "-1e6,0,1e6",
        "--paths",
        "1048576",
        "--truth-error",
        "0",
        "--irradiance-res",
        "14",
        "--bias-k",
        "0",
        "--seed",
        "18446744073709551615",
    ])
    .unwrap();
    assert_eq!(o.seed, u64::MAX);
    assert_eq!((o.irradiance_res, o.bias_k), (14, Some(0.0)));
    assert_eq!((o.updates, o.rays, o.cascades), (1, 33, 8));
    assert_eq!(o.probes, [1, 128, 1]);
    assert_eq!((o.paths, o.truth_error), (Some(1 << 20), 0.0));
}

/// The truth refines from a small first batch by default; with
/// `--truth-error 0` it is exactly --paths, 4096 unless given.
#[test]
fn the_truth_refines_from_1024_paths_or_takes_exactly_paths() {
    let base = ["--scene", "cornell", "--points", "surface:8"];
    let settings = |extra: &[&str]| {
        let args: Vec<&str> = base.iter().chain(extra).copied().collect();
        truth_settings(&parse(&args).unwrap())
    };
    let refined = settings(&[]);
    assert_eq!(refined.paths, TRUTH_FIRST_PATHS);
    assert_eq!(
        refined.refine,
        Some(Refine {
            relative_error: f64::from(0.01f32),
            max_paths: TRUTH_MAX_PATHS
        })
    );
    assert_eq!(settings(&["--paths", "2048"]).paths, 2048);
    let exact = settings(&["--truth-error", "0"]);
    assert_eq!((exact.paths, exact.refine), (4096, None));
    assert_eq!(settings(&["--truth-error", "0", "--paths", "77"]).paths, 77);
}

#[test]
fn the_defaults_are_the_ones_before_clap() {
    let o = parse(&["--scene", "cornell", "--points", "surface:8"]).unwrap();
    assert_eq!((o.updates, o.rays, o.cascades), (48, 128, 1));
    assert_eq!((o.probes, o.hysteresis), ([6, 6, 6], 0.85));
    assert_eq!(o.backend, Target::WgpuVulkanWgsl);
    assert_eq!((o.emitters, o.frames), (EmitterMode::Sampled, 32));
    assert_eq!(o.paths, None);
    assert_eq!(o.truth_error, 0.01);
    assert!(o.sky.is_none() && o.scroll_to.is_none());
    assert!(!(o.truth || o.relocate || o.classify));
    assert_eq!(o.irradiance_res, VolumeSettings::default().irradiance_res);
    assert!(o.bias_k.is_none());
    assert_eq!(o.seed, VolumeSettings::default().seed);
    // A value that starts with a hyphen is the flag's, to be refused by its rule.
    let e = refused(&["--sky", "-1,0,0"]);
    assert!(e.starts_with("--sky \"-1,0,0\": must be three"), "{e}");
}

#[test]
fn the_budget_is_judged_over_seeds_by_the_paired_difference() {
    use ddgi::metrics::Interval;
    use dynamic::{compare, Verdict};
    let at = |value: f64, half: f64| Interval {
        value,
        lo: value - half,
        hi: value + half,
    };
    // One seed: the truth's intervals, worse only outside both.
    let a = vec![vec![at(0.12, 0.01), at(0.105, 0.01)]];
    let b = vec![vec![at(0.10, 0.005), at(0.10, 0.005)]];
    assert_eq!(compare(&a, &b, 0), (Verdict::Worse, None));
    assert_eq!(compare(&a, &b, 1).0, Verdict::Even);
    // Four seeds, frame 0: higher in every seed, by 0.02 +- 0.002, worse;
    // frame 1: higher in one seed only, and by its noise, even.
    let seeds = |d0: [f64; 4], d1: [f64; 4]| -> Vec<Vec<Interval>> {
        (0..4)
            .map(|k| vec![at(0.1 + d0[k], 0.001), at(0.1 + d1[k], 0.001)])
            .collect()
    };
    let a = seeds([0.022, 0.018, 0.020, 0.021], [0.03, -0.01, -0.005, -0.01]);
    let b = seeds([0.0; 4], [0.0; 4]);
    let (verdict, d) = compare(&a, &b, 0);
    assert_eq!(verdict, Verdict::Worse);
    assert!((d.unwrap().value - 0.02025).abs() < 1e-12);
    assert_eq!(compare(&a, &b, 1).0, Verdict::Even);
    assert_eq!(compare(&b, &a, 0).0, Verdict::Better);
}

fn at(x: f32) -> Point {
    ([x, 1.0, 2.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])
}

#[test]
fn a_leak_ratio_that_is_not_a_number_is_an_error() {
    let points = [at(2.0), at(-2.0)];
    let (ratio, closed, lit) = room_leak(&points, &[[1.0; 3], [4.0; 3]], 0.2).unwrap();
    assert_eq!((ratio, closed, lit), (0.25, 1, 1));
    let e = room_leak(&points, &[[0.0; 3], [0.0; 3]], 0.2)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "leak ratio (closed / lit: 1 / 1 points) is NaN: the lit room reads no light"
    );
    let e = room_leak(&points[..1], &[[1.0; 3]], 0.2)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "leak ratio needs points in both rooms (closed / lit: 1 / 0 points)"
    );
}

#[test]
fn the_adaptive_step_turns_off_by_name() {
    let base = ["--scene", "cornell", "--points", "surface:8"];
    let default = parse(&base).expect("defaults");
    assert_eq!(
        default.adaptive_threshold,
        VolumeSettings::default().adaptive_threshold
    );
    let off = parse(&[&base[..], &["--adaptive-threshold", "off"]].concat()).expect("off");
    assert_eq!(off.adaptive_threshold, f32::INFINITY);
}

#[test]
fn a_ray_budget_is_a_mean_between_the_floor_and_the_rays() {
    let plain = VolumeSettings {
        rays_per_probe: 128,
        ..Default::default()
    };
    let b = budget_of(64, &plain, 216).unwrap();
    assert_eq!(
        (b.total, b.min_rotated_rays, b.age_priority),
        (64 * 216, EVAL_MIN_ROTATED_RAYS, EVAL_AGE_PRIORITY)
    );
    // Without relocation or classification no fixed ray is traced.
    assert!(budget_of(8, &plain, 216).is_ok());
    assert_eq!(
        budget_of(7, &plain, 216).unwrap_err(),
        "--ray-budget 7: must be from the floor 8 (0 fixed + 8 rotated rays) to --rays 128"
    );
    let relocated = VolumeSettings {
        relocation: true,
        ..plain
    };
    assert!(budget_of(40, &relocated, 216).is_ok());
    assert_eq!(
        budget_of(39, &relocated, 216).unwrap_err(),
        "--ray-budget 39: must be from the floor 40 (32 fixed + 8 rotated rays) to --rays 128"
    );
    assert!(budget_of(129, &plain, 216).is_err());
    assert!(budget_of(128, &plain, 1 << 30)
        .unwrap_err()
        .contains("past u32"));
    let o = parse(&[
        "--scene",
        "cornell",
        "--points",
        "surface:8",
        "--ray-budget",
        "64",
    ])
    .unwrap();
    assert_eq!(o.ray_budget, Some(64));
    let e = refused(&["--ray-budget", "-3"]);
    assert!(e.starts_with("--ray-budget \"-3\""), "{e}");
}

#[test]
fn dynamic_plays_only_the_dynamic_scene_and_keeps_its_points_off_the_cube() {
    let o = parse(&["--scene", "cornell", "--points", "surface:8", "--dynamic"]).unwrap();
    let e = run(o).unwrap_err().to_string();
    assert!(
        e.contains("--dynamic plays the built-in scene `dynamic` only"),
        "{e}"
    );
    let e = refused(&["--seeds", "2"]);
    assert!(e.contains("--dynamic"), "{e}");
    let dynamic = |seeds: &str| {
        parse(&[
            "--scene",
            "dynamic",
            "--points",
            "surface:8",
            "--dynamic",
            "--seeds",
            seeds,
        ])
    };
    assert_eq!(dynamic("16").unwrap().seeds, 16);
    let e = dynamic("17").unwrap_err();
    assert!(
        e.contains("--seeds \"17\": must be a whole number in 1..=16"),
        "{e}"
    );
    let scene = ddgi::scene::builtin::dynamic();
    // The cube's centre at frame 0 is (0.1, 0.3, 0.12), 6 cm each way.
    let on_cube = ([0.1, 0.36, 0.12], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    let on_floor = ([0.3, 0.0, 0.3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    assert_eq!(
        dynamic::static_points(&scene, vec![on_cube, on_floor]),
        vec![on_floor]
    );
}

/// The moving world end to end on lavapipe (ash), kept tiny: 2^3 probes,
/// 4 points, 2 warm-up and 6 measured frames, a 256-path truth.
#[test]
fn dynamic_seeds_replay_the_first_seed_and_judge_by_their_differences() {
    let scene = ddgi::scene::builtin::dynamic();
    let (lo, hi) = scene.bounds().unwrap();
    let grid = ProbeGrid::cell_centres(lo, hi, [2, 2, 2]);
    let mut settings = VolumeSettings {
        rays_per_probe: 64,
        ..Default::default()
    };
    let mut budget = budget_of(32, &settings, grid.probe_count()).unwrap();
    budget.event_reach = grid.spacing.iter().copied().fold(0.0, f32::max);
    settings.ray_budget = Some(budget);
    let up = [0.0, 1.0, 0.0];
    let down = [0.0, -1.0, 0.0];
    let points: Vec<Point> = vec![
        ([0.3, 0.0, 0.3], up, up),
        ([0.45, 0.0, 0.1], up, up),
        ([0.2, hi[1], 0.3], down, down),
        ([0.3, 0.25, lo[2]], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
    ];
    let backend = Target::AshVulkanSpirv
        .open()
        .expect("lavapipe (ash) is required");
    let play = |seeds: u32| {
        dynamic::Dynamic {
            scene: &scene,
            grid,
            settings,
            fixed_rays: Some(32),
            points: &points,
            warmup: 2,
            measured: 6,
            truth: TruthSettings {
                paths: 256,
                ..Default::default()
            },
            emitters: EmitterMode::Sampled,
            seeds,
        }
        .run(&backend)
        .unwrap()
    };
    let (one, two) = (play(1), play(2));
    let frames = |v: &Value| v.as_array().unwrap().clone();
    assert_eq!((frames(&one).len(), frames(&two).len()), (6, 6));
    let mut seeds_differ = false;
    for (a, b) in frames(&one).iter().zip(&frames(&two)) {
        for method in ["budget 32 of 64", "fixed 32"] {
            let seeds = b["methods"][method]["seeds"].as_array().unwrap();
            let values: Vec<f64> = seeds.iter().map(|s| s.as_f64().unwrap()).collect();
            assert_eq!(values.len(), 2, "{method}");
            // The first seed is the default one, played the same way again.
            assert_eq!(a["methods"][method]["error"].as_f64(), Some(values[0]));
            let mean = b["methods"][method]["error"].as_f64().unwrap();
            assert!((mean - (values[0] + values[1]) / 2.0).abs() < 1e-12);
            seeds_differ |= values[0] != values[1];
        }
        // One seed: no difference, the truth's intervals decide.
        assert!(a["comparison"]["difference"].is_null());
        let d = &b["comparison"]["difference"];
        let (lo, hi) = (d["lo"].as_f64().unwrap(), d["hi"].as_f64().unwrap());
        let want = if lo > 0.0 {
            "worse"
        } else if hi < 0.0 {
            "better"
        } else {
            "even"
        };
        assert_eq!(b["comparison"]["verdict"], want);
    }
    assert!(seeds_differ, "a second seed must rotate the rays otherwise");
}
