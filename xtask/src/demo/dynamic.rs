//! The demo's moving world: the built-in `dynamic` scene (a cube crossing
//! the Cornell box, its light off for frames 60..90) with relocation and
//! classification on, one update per frame. Pictures at four moments, and
//! per frame the mean irradiance on the box's surfaces, which shows how
//! fast the probes follow the light going off (the volume restarts then)
//! and on.

use super::images::{side_by_side, write_png, Picture};
use super::report::{SceneReport, Shot};
use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi::camera::{CameraParams, Indirect};
use ddgi::metrics::surface_points;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin::{self, DYNAMIC_DARK, DYNAMIC_PERIOD};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use std::path::Path;

/// Frames pictured: cube on its way, just dark, dark for a while, relit.
const SHOTS: [u64; 4] = [40, 61, 89, 100];

pub struct Outcome {
    pub report: SceneReport,
    /// Mean surface irradiance per frame (all channels averaged).
    pub mean_irradiance: Vec<f32>,
}

/// The moving world on `backend`, seen by `camera`; pictures go to `out`.
pub fn run<B: Backend>(backend: &B, out: &Path, camera: CameraParams) -> anyhow::Result<Outcome> {
    let (scene, _) = builtin::dynamic().validate()?;
    let (lo, hi) = scene.bounds().context("no geometry")?;
    let probes = [6, 6, 6];
    let settings = VolumeSettings {
        rays_per_probe: 256,
        hysteresis: 0.9,
        relocation: true,
        classification: true,
        ..Default::default()
    };
    let grid = ProbeGrid::cell_centres(lo, hi, probes);
    let mut volume = ProbeVolume::new(backend, &scene, grid, settings)?;
    let points: Vec<_> = surface_points(&scene, 256, 9)
        .into_iter()
        .map(|(p, n)| (p, n, n))
        .collect();
    let (mut shots, mut pictures, mut mean, mut update_ns) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for frame in 0..DYNAMIC_PERIOD {
        let (instances, materials) = builtin::dynamic_frame(&scene, frame);
        volume.set_instances(backend, &instances)?;
        if materials != volume.scene().materials {
            volume.set_materials(backend, &materials)?;
        }
        if frame == DYNAMIC_DARK.start {
            // The light goes off: without this the old maps keep
            // re-lighting the box for tens of frames (ProbeVolume::restart).
            volume.restart();
        }
        let t = volume.update(backend)?;
        update_ns.extend(t.total_ns());
        let e = volume.gather(backend, &points)?;
        mean.push(e.iter().flatten().sum::<f32>() / (3 * e.len().max(1)) as f32);
        if SHOTS.contains(&frame) {
            let cam = camera.with_indirect(Indirect::Probes);
            let picture = Picture::from_image(&volume.render(backend, &cam)?);
            let file = format!("dynamic-{frame:03}.png");
            write_png(&out.join(&file), &picture)?;
            let dark = DYNAMIC_DARK.contains(&frame);
            shots.push(Shot {
                file,
                caption: format!(
                    "frame {frame}: light {}, mean surface irradiance {:.3} W/m^2",
                    if dark { "off" } else { "on" },
                    mean[frame as usize]
                ),
                relative_rmse: None,
                leak_ratio: None,
            });
            pictures.push(picture);
        }
    }
    let strip: Vec<&Picture> = pictures.iter().collect();
    write_png(&out.join("dynamic-strip.png"), &side_by_side(&strip))?;
    let c = volume.probe_census(backend)?;
    shots.push(Shot {
        file: "dynamic-strip.png".into(),
        caption: format!(
            "frames {SHOTS:?} side by side; {} of {} probes active, {} relocated",
            c.active, c.probes, c.relocated
        ),
        relative_rmse: None,
        leak_ratio: None,
    });
    let report = SceneReport {
        name: "dynamic".into(),
        probes,
        updates: DYNAMIC_PERIOD as u32,
        update_ms: crate::util::spread(update_ns).map(|s| s.median / 1e6),
        camera_ms: None,
        truth_seconds: None,
        shots,
    };
    Ok(Outcome {
        report,
        mean_irradiance: mean,
    })
}
