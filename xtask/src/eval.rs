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

use ddgi::backend::Backend;
use ddgi::bvh::SceneBvh;
use ddgi::cascades::{CascadeSettings, Cascades};
use ddgi::metrics::{free_points, leak_ratio, relative_rmse, surface_points};
use ddgi::probe_volume::ProbeVolume;
use ddgi::reference::pathtrace::{PathTracer, TruthSettings};
use ddgi::reference::shade::direct_irradiance;
use ddgi::scene::{Scene, Sky};
use ddgi::shade::ShadeBuffers;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_conformance::{OnBackend, Target};
use serde_json::{json, Value};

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

pub fn triple<T: std::str::FromStr>(s: &str) -> Result<[T; 3], String> {
    let parts: Vec<T> = s
        .split(',')
        .map(|p| p.trim().parse().map_err(|_| format!("bad number in `{s}`")))
        .collect::<Result<_, _>>()?;
    <[T; 3]>::try_from(parts).map_err(|_| format!("`{s}`: expected three comma-separated numbers"))
}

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
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut value = || {
            it.next()
                .copied()
                .ok_or_else(|| format!("{flag} needs a value\n{USAGE}"))
        };
        match *flag {
            "--scene" => o.scene = value()?.into(),
            "--points" => o.points = value()?.into(),
            "--updates" => o.updates = value()?.parse().map_err(|_| "bad --updates")?,
            "--rays" => o.rays = value()?.parse().map_err(|_| "bad --rays")?,
            "--hysteresis" => o.hysteresis = value()?.parse().map_err(|_| "bad --hysteresis")?,
            "--probes" => o.probes = triple(value()?)?,
            "--sky" => o.sky = Some(triple(value()?)?),
            "--truth" => o.truth = true,
            "--paths" => o.paths = value()?.parse().map_err(|_| "bad --paths")?,
            "--relocate" => o.relocate = true,
            "--classify" => o.classify = true,
            "--cascades" => o.cascades = value()?.parse().map_err(|_| "bad --cascades")?,
            "--scroll-to" => o.scroll_to = Some(triple(value()?)?),
            "--backend" => {
                let name = value()?;
                o.backend = *Target::ALL
                    .iter()
                    .find(|t| t.name() == name)
                    .ok_or_else(|| {
                        let names: Vec<_> = Target::ALL.iter().map(|t| t.name()).collect();
                        format!("unknown backend `{name}`: one of {}", names.join(", "))
                    })?;
            }
            other => return Err(format!("unknown option `{other}`\n{USAGE}")),
        }
    }
    if o.scene.is_empty() || o.points.is_empty() {
        return Err(USAGE.into());
    }
    Ok(o)
}

pub type Point = ([f32; 3], [f32; 3], [f32; 3]);

fn read_points(path: &str) -> Result<(Vec<Value>, Vec<Point>), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let list: Vec<Value> = serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
    let mut points = Vec::new();
    for (i, item) in list.iter().enumerate() {
        let get = |key: &str| -> Result<[f32; 3], String> {
            let v: Vec<f32> = item
                .get(key)
                .and_then(Value::as_array)
                .map(|a| {
                    a.iter()
                        .filter_map(Value::as_f64)
                        .map(|x| x as f32)
                        .collect()
                })
                .unwrap_or_default();
            <[f32; 3]>::try_from(v)
                .map_err(|_| format!("{path}: point {i}: \"{key}\" must be three numbers"))
        };
        let (p, n) = (get("p")?, get("n")?);
        let length = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if length.is_nan() || length <= 0.0 {
            return Err(format!("{path}: point {i}: normal {n:?} has no direction"));
        }
        let n = n.map(|c| c / length);
        points.push((p, n, n));
    }
    Ok((list, points))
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
    let (list, points) = match o.points.split_once(':') {
        Some(("surface", n)) | Some(("air", n)) => {
            let n: usize = n
                .parse()
                .map_err(|_| format!("bad point count in `{}`", o.points))?;
            let sampled = if o.points.starts_with("surface") {
                surface_points(&scene, n, 1)
            } else {
                // Facing nothing nearer than half a cell: see free_points.
                let clearance = 0.5 * grid.spacing.iter().copied().fold(f32::MAX, f32::min);
                free_points(&scene, lo, hi, n, 1, clearance)
            };
            let list = sampled
                .iter()
                .map(|(p, n)| json!({ "p": p, "n": n }))
                .collect();
            (list, sampled.iter().map(|&(p, n)| (p, n, n)).collect())
        }
        _ => read_points(&o.points)?,
    };
    let job = Eval {
        scene: &scene,
        grid,
        settings,
        updates: o.updates,
        points: &points,
        cascades: o.cascades.max(1),
        scroll_to: o.scroll_to,
    };
    let probes = o.backend.open(job).map_err(|e| e.to_string())??;
    let direct = direct_at(&scene, &points);
    let irradiance = shaded(&probes, &direct);
    if let Some(Ok(wall)) = crate::scene::two_rooms_wall(&o.scene) {
        let h = 0.5 * wall;
        // A room's own surfaces count: 1 mm of slack around each room.
        let inside = |p: &[f32; 3], lo: [f32; 3], hi: [f32; 3]| {
            (0..3).all(|k| lo[k] - 1e-3 < p[k] && p[k] < hi[k] + 1e-3)
        };
        let (mut closed, mut lit) = (Vec::new(), Vec::new());
        for ((p, _, _), e) in points.iter().zip(&irradiance) {
            if inside(p, [h, 0.0, 0.0], [4.0 + h, 3.0, 4.0]) {
                closed.push(*e);
            } else if inside(p, [-4.0 - h, 0.0, 0.0], [-h, 3.0, 4.0]) {
                lit.push(*e);
            }
        }
        eprintln!(
            "leak ratio (closed / lit room, {} / {} points): {:.5}",
            closed.len(),
            lit.len(),
            leak_ratio(&closed, &lit)
        );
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
        let r = relative_rmse(&irradiance, truth);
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
