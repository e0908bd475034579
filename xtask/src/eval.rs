//! `cargo xtask eval --scene <builtin | file.gltf> --points points.json
//! [--updates N] [--backend B] [--probes nx,ny,nz] [--rays R]
//! [--hysteresis h] [--sky r,g,b] [--truth [--paths N]] [--relocate]
//! [--classify] [--cascades N] [--scroll-to x,y,z]`: converge a volume
//! over the scene and print, as JSON, the irradiance (W/m^2, pi convention)
//! at each point.
//!
//! `--relocate` / `--classify` turn on probe relocation / classification;
//! stderr then reports the active fraction and the trace's device time.
//! `--cascades N` converges N nested cascades (the coarsest spans the
//! scene like the single volume would, each finer one halves the spacing)
//! centred on the scene, or on `--scroll-to`'s point; `--scroll-to` on a
//! single volume converges it, scrolls it toward the point and converges
//! it again. A scene `two_rooms:T` is two_rooms with walls T metres thick;
//! for two_rooms stderr also reports the leak ratio (points in the closed
//! room over points in the lit one).
//!
//! `--truth` also path-traces each point on the CPU (src/reference/
//! pathtrace.rs, N paths, default 4096) and adds "truth": {"E", "se",
//! "direct"} (the mean, its standard error, and the punctual lights' exact
//! part of the mean) and "rel_diff" ((E - truth) / truth per
//! channel, null where the truth is 0); the relative RMSE over all points,
//! with its 95% interval, goes to stderr.
//!
//! points.json is a list of {"p": [x, y, z], "n": [x, y, z]}, or
//! `surface:N` (N points uniform by area on the scene's surfaces) or
//! `air:N` (N points in the air inside the bounds); the output is
//! the same list with "E": [r, g, b] added: the punctual lights' direct
//! irradiance ("E_direct", shadow rays on the CPU, as a renderer adds it)
//! plus the probes' (the gather kernel: sky, emitters and every bounce).
//! The viewer is taken along the
//! normal (v = n). By default the volume's cells span the scene bounds
//! (probes at cell centres), the sky is black for files and the built-in
//! scene's own for built-ins. glTF units: a directional light gives
//! irradiance = color x intensity, a point light intensity = color x
//! intensity (W/sr), emission is emissiveFactor x strength (radiance).
//!
//! Every value is bounded (crate::args reads them; a refusal names the
//! flag, the value and the rule): --updates 1..=MAX_UPDATES, --rays from
//! one past the fixed rays to MAX_RAYS, --paths 1..=MAX_PATHS, --probes
//! 1..=MAX_PROBES_PER_AXIS each, --cascades 1..=MAX_CASCADES, N in
//! surface:N / air:N and the points in a file 1..=MAX_POINTS,
//! --hysteresis in [0, ddgi::volume::MAX_HYSTERESIS], --sky finite and
//! at least 0, --scroll-to finite. A result that is not finite (an
//! irradiance, a leak ratio, an RMSE) fails the run rather than print NaN.

use crate::args::{self, Real, FINITE, NON_NEGATIVE};
use crate::eval_points::Point;
use ddgi::backend::Backend;
use ddgi::bvh::SceneBvh;
use ddgi::cascades::{CascadeSettings, Cascades};
use ddgi::metrics::{leak_ratio, relative_rmse};
use ddgi::probe_volume::{ProbeVolume, MAX_RAYS};
use ddgi::reference::shade::direct_irradiance;
use ddgi::scene::{Scene, Sky};
use ddgi::shade::ShadeBuffers;
use ddgi::truth::pathtrace::{PathTracer, TruthSettings};
use ddgi::volume::{ProbeGrid, VolumeSettings, MAX_HYSTERESIS};
use ddgi_conformance::{OnBackend, Target};
use serde_json::{json, Value};

#[derive(Debug)]
struct Options {
    scene: String,
    points: String,
    updates: u32,
    backend: Target,
    probes: [u32; 3],
    rays: u32,
    hysteresis: f32,
    sky: Option<[f32; 3]>,
    truth: bool,
    paths: u32,
    relocate: bool,
    classify: bool,
    cascades: usize,
    scroll_to: Option<[f32; 3]>,
}

const USAGE: &str = "usage: cargo xtask eval --scene <builtin | file.gltf> --points points.json \
    [--updates N] [--backend B] [--probes nx,ny,nz] [--rays R] [--hysteresis h] [--sky r,g,b] [--truth [--paths N]] \
    [--relocate] [--classify] [--cascades N] [--scroll-to x,y,z]";

/// Each update traces every probe: 10 000 is minutes even on a GPU.
pub const MAX_UPDATES: u64 = 10_000;
/// Truth paths per point (the CPU path tracer's cost is points x paths).
pub const MAX_PATHS: u64 = 1 << 20;
/// Probes per axis: 128^3 is already two million probes.
pub const MAX_PROBES_PER_AXIS: u64 = 128;
/// Each cascade halves the spacing: 8 is 1/128 of the coarsest.
pub const MAX_CASCADES: u64 = 8;

const HYSTERESIS: Real = Real {
    ok: |h| (0.0..=MAX_HYSTERESIS).contains(&h),
    rule: "a number in [0, 0.9999] (ddgi::volume::MAX_HYSTERESIS)",
};

fn parse(args: &[&str]) -> Result<Options, String> {
    let mut o = Options {
        scene: String::new(),
        points: String::new(),
        updates: 48,
        backend: Target::WgpuVulkanWgsl,
        probes: [6, 6, 6],
        rays: 128,
        hysteresis: 0.85,
        sky: None,
        truth: false,
        paths: TruthSettings::default().paths,
        relocate: false,
        classify: false,
        cascades: 1,
        scroll_to: None,
    };
    // eval keeps the default fixed rays: --rays must leave one to rotate.
    let fixed = u64::from(VolumeSettings::default().fixed_rays);
    let mut it = args.iter();
    while let Some(&flag) = it.next() {
        let mut value = || {
            it.next()
                .copied()
                .ok_or_else(|| format!("{flag} needs a value\n{USAGE}"))
        };
        match flag {
            "--scene" => o.scene = value()?.into(),
            "--points" => o.points = value()?.into(),
            "--updates" => o.updates = args::count(flag, value()?, 1, MAX_UPDATES)?,
            "--rays" => {
                o.rays =
                    args::count(flag, value()?, fixed + 1, u64::from(MAX_RAYS)).map_err(|e| {
                        format!("{e} (the first {fixed} rays are fixed: one more must turn)")
                    })?
            }
            "--hysteresis" => o.hysteresis = args::number(flag, value()?, HYSTERESIS)?,
            "--probes" => o.probes = args::counts3(flag, value()?, 1, MAX_PROBES_PER_AXIS)?,
            "--sky" => o.sky = Some(args::numbers3(flag, value()?, NON_NEGATIVE)?),
            "--truth" => o.truth = true,
            "--paths" => o.paths = args::count(flag, value()?, 1, MAX_PATHS)?,
            "--relocate" => o.relocate = true,
            "--classify" => o.classify = true,
            "--cascades" => o.cascades = args::count(flag, value()?, 1, MAX_CASCADES)?,
            "--scroll-to" => o.scroll_to = Some(args::numbers3(flag, value()?, FINITE)?),
            "--backend" => {
                let name = value()?;
                o.backend = *Target::ALL
                    .iter()
                    .find(|t| t.name() == name)
                    .ok_or_else(|| {
                        let names: Vec<_> = Target::ALL.iter().map(|t| t.name()).collect();
                        format!("unknown backend {name:?}: one of {}", names.join(", "))
                    })?;
            }
            other => return Err(format!("unknown option {other:?}\n{USAGE}")),
        }
    }
    if o.scene.is_empty() || o.points.is_empty() {
        return Err(USAGE.into());
    }
    Ok(o)
}

struct Eval<'a> {
    scene: &'a Scene,
    grid: ProbeGrid,
    settings: VolumeSettings,
    updates: u32,
    points: &'a [Point],
    cascades: usize,
    scroll_to: Option<[f32; 3]>,
}

/// Direct irradiance from the punctual lights at each point, with shadow
/// rays (lib/shade.wgsl's CPU twin). Probes hold everything else (sky,
/// emitters, bounces); a renderer adds this term itself, as DDGI does.
pub fn direct_at(scene: &Scene, points: &[Point]) -> Vec<[f32; 3]> {
    if scene.lights.is_empty() {
        return vec![[0.0; 3]; points.len()];
    }
    let bvh = SceneBvh::build(scene);
    let shade = ShadeBuffers::from_scene(scene);
    points
        .iter()
        .map(|(p, n, _)| direct_irradiance(&bvh, &shade, *p, *n))
        .collect()
}

/// What a renderer shades with: the probes' irradiance plus direct light.
pub fn shaded(probes: &[[f32; 3]], direct: &[[f32; 3]]) -> Vec<[f32; 3]> {
    probes
        .iter()
        .zip(direct)
        .map(|(a, b)| std::array::from_fn(|c| a[c] + b[c]))
        .collect()
}

impl OnBackend for Eval<'_> {
    type Output = Result<Vec<[f32; 3]>, String>;
    fn run<B: Backend>(self, backend: &B) -> Self::Output {
        let e = |e: ddgi::probe_volume::VolumeError| e.to_string();
        if self.cascades > 1 {
            let g = &self.grid;
            let centre = self.scroll_to.unwrap_or(std::array::from_fn(|k| {
                g.origin[k] + 0.5 * g.spacing[k] * (g.counts[k] - 1) as f32
            }));
            // cascades <= MAX_CASCADES (parse): the power cannot overflow.
            let finest = g.spacing.map(|s| s / 2f32.powi(self.cascades as i32 - 1));
            let settings = CascadeSettings {
                levels: self.cascades,
                ..Default::default()
            };
            let mut c = Cascades::new(
                backend,
                self.scene,
                centre,
                g.counts,
                finest,
                self.settings,
                settings,
            )
            .map_err(e)?;
            for _ in 0..self.updates {
                c.update(backend).map_err(e)?;
            }
            eprintln!(
                "{} cascades around {centre:?}, finest spacing {finest:?}",
                self.cascades
            );
            return c.gather(backend, self.points).map_err(e);
        }
        let mut volume =
            ProbeVolume::new(backend, self.scene, self.grid, self.settings).map_err(e)?;
        let mut last = Default::default();
        for _ in 0..self.updates {
            last = volume.update(backend).map_err(e)?;
        }
        if let Some(point) = self.scroll_to {
            let cells = volume.scroll_to(point).map_err(e)?;
            for _ in 0..self.updates {
                last = volume.update(backend).map_err(e)?;
            }
            eprintln!(
                "scrolled {cells:?} cells: origin now {:?}",
                volume.grid().origin
            );
        }
        if self.settings.relocation || self.settings.classification {
            let c = volume.probe_census(backend).map_err(e)?;
            eprintln!(
                "probes: {} of {} active ({:.1}%), {} relocated",
                c.active,
                c.probes,
                100.0 * c.active_fraction(),
                c.relocated
            );
        }
        if let Some(ns) = last.trace_ns {
            eprintln!("last update: trace {:.3} ms on the device", ns * 1e-6);
        }
        volume.gather(backend, self.points).map_err(e)
    }
}

pub fn run(args: &[&str]) -> Result<(), String> {
    let o = parse(args)?;
    let (mut scene, warnings) = crate::scene::resolve(&o.scene)?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if let Some(l) = o.sky {
        scene.sky = Sky::Uniform(l);
    } else if !crate::scene::is_builtin(&o.scene) {
        scene.sky = Sky::BLACK;
    }
    let (scene, _) = scene.validate().map_err(|e| format!("{}: {e}", o.scene))?;
    let (lo, hi) = scene.bounds().unwrap_or(([-1.0; 3], [1.0; 3]));
    let grid = ProbeGrid::cell_centres(lo, hi, o.probes);
    let settings = VolumeSettings {
        rays_per_probe: o.rays,
        hysteresis: o.hysteresis,
        relocation: o.relocate,
        classification: o.classify,
        ..Default::default()
    };
    // Air points face nothing nearer than half a cell: see free_points.
    let clearance = 0.5 * grid.spacing.iter().copied().fold(f32::MAX, f32::min);
    let (list, points) = crate::eval_points::points(&o.points, &scene, (lo, hi), clearance)?;
    let job = Eval {
        scene: &scene,
        grid,
        settings,
        updates: o.updates,
        points: &points,
        cascades: o.cascades,
        scroll_to: o.scroll_to,
    };
    let probes = o.backend.open(job).map_err(|e| e.to_string())??;
    let direct = direct_at(&scene, &points);
    let irradiance = shaded(&probes, &direct);
    for (i, (e, d)) in irradiance.iter().zip(&direct).enumerate() {
        if !e.iter().chain(d).all(|c| c.is_finite()) {
            return Err(format!(
                "point {i}: irradiance {e:?} (direct {d:?}) is not finite"
            ));
        }
    }
    if let Some(Ok(wall)) = crate::scene::two_rooms_wall(&o.scene) {
        let (ratio, closed, lit) = room_leak(&points, &irradiance, wall)?;
        eprintln!("leak ratio (closed / lit room, {closed} / {lit} points): {ratio:.5}");
    }
    let truth = o.truth.then(|| {
        let settings = TruthSettings {
            paths: o.paths,
            ..Default::default()
        };
        let at: Vec<_> = points.iter().map(|(p, n, _)| (*p, *n)).collect();
        PathTracer::new(&scene).irradiance_at(&at, &settings)
    });
    if let Some(truth) = &truth {
        if let Some(i) = truth
            .iter()
            .position(|t| !t.mean.iter().chain(&t.std_error).all(|c| c.is_finite()))
        {
            return Err(format!("point {i}: the path-traced truth is not finite"));
        }
        let r = relative_rmse(&irradiance, truth);
        if ![r.value, r.lo, r.hi].iter().all(|v| v.is_finite()) {
            return Err(format!(
                "relative RMSE vs the truth is not finite over {} points: the truth is 0 at every point",
                points.len()
            ));
        }
        eprintln!(
            "relative RMSE vs the path-traced truth over {} points: {:.4} (95%: {:.4}..{:.4})",
            points.len(),
            r.value,
            r.lo,
            r.hi
        );
    }
    let out: Vec<Value> = list
        .into_iter()
        .zip(irradiance)
        .enumerate()
        .map(|(i, (mut item, e))| {
            item["E"] = json!(e);
            item["E_direct"] = json!(direct[i]);
            if let Some(t) = truth.as_ref().map(|t| t[i]) {
                item["truth"] = json!({ "E": t.mean, "se": t.std_error, "direct": t.direct });
                let rel: Vec<Value> = (0..3)
                    .map(|c| {
                        let diff = (f64::from(e[c]) - t.mean[c]) / t.mean[c];
                        if diff.is_finite() {
                            json!(diff)
                        } else {
                            Value::Null
                        }
                    })
                    .collect();
                item["rel_diff"] = Value::Array(rel);
            }
            item
        })
        .collect();
    println!(
        "{}",
        serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
    );
    Ok(())
}

/// two_rooms' leak ratio (closed over lit room) and the points in each;
/// refused when a room has no point or the ratio is not finite (a dark
/// lit room), rather than printed as NaN.
fn room_leak(
    points: &[Point],
    irradiance: &[[f32; 3]],
    wall: f32,
) -> Result<(f64, usize, usize), String> {
    let h = 0.5 * wall;
    // A room's own surfaces count: 1 mm of slack around each room.
    let inside = |p: &[f32; 3], lo: [f32; 3], hi: [f32; 3]| {
        (0..3).all(|k| lo[k] - 1e-3 < p[k] && p[k] < hi[k] + 1e-3)
    };
    let (mut closed, mut lit) = (Vec::new(), Vec::new());
    for ((p, _, _), e) in points.iter().zip(irradiance) {
        if inside(p, [h, 0.0, 0.0], [4.0 + h, 3.0, 4.0]) {
            closed.push(*e);
        } else if inside(p, [-4.0 - h, 0.0, 0.0], [-h, 3.0, 4.0]) {
            lit.push(*e);
        }
    }
    let counts = format!("{} / {} points", closed.len(), lit.len());
    if closed.is_empty() || lit.is_empty() {
        return Err(format!(
            "leak ratio needs points in both rooms (closed / lit: {counts})"
        ));
    }
    let ratio = leak_ratio(&closed, &lit);
    if !ratio.is_finite() {
        return Err(format!(
            "leak ratio (closed / lit: {counts}) is {ratio}: the lit room reads no light"
        ));
    }
    Ok((ratio, closed.len(), lit.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(extra: &[&str]) -> String {
        let mut args = vec!["--scene", "cornell", "--points", "surface:8"];
        args.extend_from_slice(extra);
        parse(&args).unwrap_err()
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
            ("--cascades", "0", whole("--cascades", "0", "1..=8")),
            ("--cascades", "100", whole("--cascades", "100", "1..=8")),
            (
                "--cascades",
                "2147483648",
                whole("--cascades", "2147483648", "1..=8"),
            ),
            (
                "--rays",
                "32",
                whole("--rays", "32", "33..=65536")
                    + " (the first 32 rays are fixed: one more must turn)",
            ),
            (
                "--rays",
                "4294967296",
                whole("--rays", "4294967296", "33..=65536")
                    + " (the first 32 rays are fixed: one more must turn)",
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
            (
                "--scroll-to",
                "0,NaN,0",
                "--scroll-to \"0,NaN,0\": must be three comma-separated values, each a finite number".into(),
            ),
        ];
        for (flag, value, want) in cases {
            assert_eq!(refused(&[flag, value]), want, "{flag} {value}");
        }
        assert!(refused(&["--updates"]).starts_with("--updates needs a value"));
        assert!(refused(&["--frobnicate"]).starts_with("unknown option \"--frobnicate\""));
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
        ])
        .unwrap();
        assert_eq!((o.updates, o.rays, o.cascades), (1, 33, 8));
        assert_eq!(o.probes, [1, 128, 1]);
        assert_eq!(o.paths, 1 << 20);
    }

    fn at(x: f32) -> Point {
        ([x, 1.0, 2.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])
    }

    #[test]
    fn a_leak_ratio_that_is_not_a_number_is_an_error() {
        let points = [at(2.0), at(-2.0)];
        let (ratio, closed, lit) = room_leak(&points, &[[1.0; 3], [4.0; 3]], 0.2).unwrap();
        assert_eq!((ratio, closed, lit), (0.25, 1, 1));
        let e = room_leak(&points, &[[0.0; 3], [0.0; 3]], 0.2).unwrap_err();
        assert_eq!(
            e,
            "leak ratio (closed / lit: 1 / 1 points) is NaN: the lit room reads no light"
        );
        let e = room_leak(&points[..1], &[[1.0; 3]], 0.2).unwrap_err();
        assert_eq!(
            e,
            "leak ratio needs points in both rooms (closed / lit: 1 / 0 points)"
        );
    }
}
