//! Dynamic scenes on the full update: an instance that moves (only the top
//! level is rebuilt) traces as the twin traces the moved scene, and after
//! the light switches off the irradiance falls below 1% within a stated
//! number of updates (ground truth: the box is black without its light).

use super::trace::compare_rays;
use crate::compare::{rule, Check};
use ddgi::backend::Backend;
use ddgi::bvh::SceneBvh;
use ddgi::metrics::surface_points;
use ddgi::probe_volume::ProbeVolume;
use ddgi::encoding::Encoding;
use ddgi::reference::irradiance::Maps;
use ddgi::reference::trace as twin;
use ddgi::scene::builtin::{self, DYNAMIC_DARK};
use ddgi::scene::{Light, Scene};
use ddgi::shade::ShadeBuffers;
use ddgi::volume::{ProbeGrid, TraceOptions, VolumeSettings};

cases! {
    dynamic_moving_instance: volume("ProbeVolume::update") => |backend| moving_instance(backend);
    dynamic_light_off: volume("ProbeVolume::update + gather") => |backend| light_off(backend);
}

/// Updates after the switch within which every point must read below 1%
/// of its lit irradiance, at hysteresis LIGHT_OFF_HYSTERESIS. Each dark
/// update re-lights the box from the previous maps (one bounce per
/// update), so irradiance falls only by about (h + (1 - h) rho^(1/gamma))^gamma
/// per update, far slower than the light itself. Measured on lavapipe
/// (ash): 25 updates at h = 0.5, 41 at 0.7, 83 at 0.85, over 150 at the
/// default 0.97. The bound is the measured 25 plus 20% for sampling noise.
pub const LIGHT_OFF_UPDATES: usize = 30;
pub const LIGHT_OFF_HYSTERESIS: f32 = 0.5;

fn dynamic_volume<B: Backend>(
    backend: &B,
    scene: Scene,
    rays: u32,
    hysteresis: f32,
) -> Result<(Scene, ProbeVolume<B>), String> {
    let (scene, _) = scene.validate().map_err(|e| e.to_string())?;
    let grid = ProbeGrid::cell_centres([0.0; 3], [0.556, 0.5488, 0.5592], [4, 4, 4]);
    // Every trace candidate on: the first update traces the flat BVH, the
    // first set_instances switches to two levels (moving_instance checks
    // the rays after it against the twin's two-level trace).
    let settings = VolumeSettings {
        rays_per_probe: rays,
        hysteresis,
        trace: TraceOptions::ALL,
        ..Default::default()
    };
    let volume = ProbeVolume::new(backend, &scene, grid, settings).map_err(|e| e.to_string())?;
    Ok((scene, volume))
}

fn point_light(position: [f32; 3]) -> Light {
    Light::Point {
        position,
        intensity: [0.05, 0.04, 0.03],
        range: 2.0,
    }
}

/// The dynamic scene with a point light added, at frame 0; then the cube
/// moved to frame 30's place and the light moved across the box: the
/// second update's rays match the twin's trace of the moved scene, and
/// differ from a trace of the unmoved one (so the move was seen).
pub(crate) fn moving_instance<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let e = |e: ddgi::probe_volume::VolumeError| e.to_string();
    let mut start = builtin::dynamic();
    start.lights.push(point_light([0.15, 0.4, 0.2]));
    let (scene, mut volume) = dynamic_volume(backend, start, 64, 0.97)?;
    volume.update(backend).map_err(e)?;
    let maps = volume.read_maps(backend).map_err(e)?;
    let (instances, _) = builtin::dynamic_frame(&scene, 30);
    let lights = vec![point_light([0.4, 0.35, 0.3])];
    volume.set_instances(backend, &instances).map_err(e)?;
    volume.set_lights(backend, &lights).map_err(e)?;
    volume.update(backend).map_err(e)?;
    let got = volume.read_maps(backend).map_err(e)?.rays;
    let moved = Scene {
        instances,
        lights,
        ..scene.clone()
    };
    let params = *volume.params();
    let twin_maps = Maps {
        params: &params,
        irradiance: &maps.irradiance,
        distance: &maps.distance,
        probes: &[],
    };
    let trace = |s: &Scene| {
        let shade = ShadeBuffers::from_scene(s, volume.settings().emitters);
        twin::trace_all(&SceneBvh::build(s), &shade, &twin_maps)
    };
    let rays = trace(&moved);
    let want = twin::ray_buffer(&rays, Encoding::F32);
    let mut checks = compare_rays(
        "cube and point light moved",
        &got,
        &want,
        &rays,
        Encoding::F32,
        0.5,
        params.bounce != 0,
    );
    let unmoved = twin::ray_buffer(&trace(&scene), Encoding::F32);
    let changed = want.iter().zip(&unmoved).filter(|(a, b)| a != b).count();
    let seen = rule(
        "the move changes some rays",
        "the cube crosses probe rays; the light moves",
        1,
        (changed == 0).then(|| "no ray word differs between the two placements".to_string()),
    );
    checks.push(seen);
    Ok((checks, got))
}

/// Lit for `lit_updates` updates at `hysteresis`, then the light off (and
/// the volume restarted, if `restart`): the number of updates (at most
/// `limit`) until every sampled point reads below 1% of its lit irradiance.
pub fn updates_to_dark<B: Backend>(
    backend: &B,
    hysteresis: f32,
    lit_updates: usize,
    limit: usize,
    restart: bool,
) -> Result<(usize, Vec<u32>), String> {
    let e = |e: ddgi::probe_volume::VolumeError| e.to_string();
    let (scene, mut volume) = dynamic_volume(backend, builtin::dynamic(), 128, hysteresis)?;
    let points: Vec<_> = surface_points(&scene, 64, 5)
        .into_iter()
        .map(|(p, n)| (p, n, n))
        .collect();
    for _ in 0..lit_updates {
        volume.update(backend).map_err(e)?;
    }
    let lit = volume.gather(backend, &points).map_err(e)?;
    let (_, dark) = builtin::dynamic_frame(&scene, DYNAMIC_DARK.start);
    volume.set_materials(backend, &dark).map_err(e)?;
    if restart {
        volume.restart();
    }
    for n in 1..=limit {
        volume.update(backend).map_err(e)?;
        let now = volume.gather(backend, &points).map_err(e)?;
        let below = now
            .iter()
            .zip(&lit)
            .all(|(a, l)| (0..3).all(|c| a[c] <= 0.01 * l[c] || l[c] <= 0.0));
        if below {
            let bits = now.iter().flatten().map(|v| v.to_bits()).collect();
            return Ok((n, bits));
        }
    }
    Err(format!("still above 1% after {limit} dark updates"))
}

pub(crate) fn light_off<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    // Lit to convergence (40 updates at h = 0.5), so that the count is the
    // decay's, from the lit state LIGHT_OFF_UPDATES was measured from.
    let (n, mut bits) =
        updates_to_dark(backend, LIGHT_OFF_HYSTERESIS, 40, 4 * LIGHT_OFF_UPDATES, false)?;
    // With a restart the box is black at once: no light is left to bounce.
    // Any lit state shows it, so 4 lit updates do.
    let (restarted, more) = updates_to_dark(backend, 0.97, 4, 4, true)?;
    bits.extend(more);
    let at_once = rule(
        &format!("after restart(), below 1% in 1 update at h = 0.97 (took {restarted})"),
        "a restarted update reads no old maps; the lights are all off",
        1,
        (restarted != 1).then(|| format!("took {restarted} updates")),
    );
    let c = rule(
        &format!("below 1% of lit within {LIGHT_OFF_UPDATES} updates (took {n})"),
        "truth: 0 without the light; bound: LIGHT_OFF_UPDATES (measured, see there)",
        1,
        (n > LIGHT_OFF_UPDATES).then(|| format!("took {n} updates")),
    );
    Ok((vec![c, at_once], bits))
}
