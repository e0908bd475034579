//! Scrolling and cascades on the full update (src/cascades.rs and
//! ProbeVolume::scroll_to): a volume scrolled by one cell matches one
//! converged from scratch at the new place, and cascades blend without a
//! seam beyond the bound their weights imply.

use crate::compare::{compare_f32, rule, Check, Tolerance};
use ddgi::backend::Backend;
use ddgi::cascades::{CascadeSettings, Cascades};
use ddgi::probe_volume::{ProbeVolume, VolumeError};
use ddgi::reference::irradiance::{self as twin, Maps};
use ddgi::scene::{builtin, Scene};
use ddgi::volume::{ProbeGrid, VolumeSettings};

cases! {
    cascades_scroll: volume("ProbeVolume::scroll_to + update + gather")
        => |backend| scroll(backend);
    cascades_seam: volume("Cascades::update + gather") => |backend| seam(backend);
}

type Point = ([f32; 3], [f32; 3], [f32; 3]);

fn err(e: VolumeError) -> String {
    e.to_string()
}

fn cornell() -> Result<Scene, String> {
    Ok(builtin::cornell().validate().map_err(|e| e.to_string())?.0)
}

/// Points in the air of the box region lo..hi, facing the six axes.
fn air_points(lo: [f32; 3], hi: [f32; 3], per_axis: usize) -> Vec<Point> {
    let mut out = Vec::new();
    let at = |k: usize, i: usize| lo[k] + (hi[k] - lo[k]) * (i as f32 + 0.5) / per_axis as f32;
    for i in 0..per_axis.pow(3) {
        let p = [
            at(0, i % per_axis),
            at(1, (i / per_axis) % per_axis),
            at(2, i / per_axis.pow(2)),
        ];
        let mut n = [0.0; 3];
        n[i % 3] = if i % 2 == 0 { 1.0 } else { -1.0 };
        out.push((p, n, n));
    }
    out
}

fn relative_difference(a: &[[f32; 3]], b: &[[f32; 3]]) -> f64 {
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for (x, y) in a.iter().zip(b) {
        for c in 0..3 {
            d += (f64::from(x[c]) - f64::from(y[c])).powi(2);
            e += f64::from(y[c]).powi(2);
        }
    }
    (d / e.max(1e-30)).sqrt()
}

const UPDATES: usize = 30;

fn converged<B: Backend>(
    backend: &B,
    scene: &Scene,
    origin: [f32; 3],
    seed: u64,
    updates: usize,
) -> Result<ProbeVolume<B>, String> {
    let grid = ProbeGrid {
        origin,
        spacing: [0.1; 3],
        counts: [4, 4, 4],
    };
    let settings = VolumeSettings {
        rays_per_probe: 64,
        hysteresis: 0.85,
        seed,
        ..Default::default()
    };
    let mut v = ProbeVolume::new(backend, scene, grid, settings).map_err(err)?;
    for _ in 0..updates {
        v.update(backend).map_err(err)?;
    }
    Ok(v)
}

/// Converge at x = 0.1, scroll one cell along +x and converge again: the
/// result matches a volume converged from scratch at x = 0.2 as closely
/// as two from-scratch volumes with different seeds match each other
/// (their difference is the Monte Carlo noise): at most 1.5x that, + 1%.
pub(crate) fn scroll<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let scene = cornell()?;
    let mut scrolled = converged(backend, &scene, [0.1; 3], 1, UPDATES)?;
    let c = scrolled.grid().origin.map(|o| o + 0.15);
    let moved = scrolled.scroll_to([c[0] + 0.1, c[1], c[2]]).map_err(err)?;
    for _ in 0..UPDATES {
        scrolled.update(backend).map_err(err)?;
    }
    // As many updates as the scrolled volume had in all: at 30 a volume is
    // still a few % short of its steady state (each update adds a
    // bounce), a lag two fresh volumes share and the scrolled one has not.
    let fresh = converged(backend, &scene, [0.2, 0.1, 0.1], 1, 2 * UPDATES)?;
    let other_seed = converged(backend, &scene, [0.2, 0.1, 0.1], 2, 2 * UPDATES)?;
    let points = air_points([0.2, 0.1, 0.1], [0.5, 0.4, 0.4], 5);
    let gather = |v: &ProbeVolume<B>| v.gather(backend, &points).map_err(err);
    let (s, f, o) = (gather(&scrolled)?, gather(&fresh)?, gather(&other_seed)?);
    let (diff, noise) = (relative_difference(&s, &f), relative_difference(&o, &f));
    let mut checks = vec![compare_f32(
        &format!("scrolled by {moved:?}: origin as the fresh volume's"),
        &scrolled.grid().origin,
        &fresh.grid().origin,
        Tolerance {
            ulp: 1,
            abs: 0.0,
            reason: "origin + spacing in f32, one rounding",
        },
        |k| format!("axis {k}"),
    )];
    let close = rule(
        &format!("scrolled vs fresh {diff:.4} <= 1.5 x seed noise {noise:.4} + 0.01"),
        "the noise between two fresh volumes bounds what converging can settle",
        points.len(),
        (diff > 1.5 * noise + 0.01).then(|| format!("relative difference {diff}")),
    );
    checks.push(close);
    let bits = s.iter().flatten().map(|v| v.to_bits()).collect();
    Ok((checks, bits))
}

/// Three cascades over the Cornell box (spacing 0.06, 0.12, 0.24 m, one
/// cell of blending), sampled along a line from the centre through both
/// inner boundaries. The GPU's blend matches the twin's, and no step
/// between neighbouring samples exceeds what a seamless blend allows: with
/// R_c = w_c E_c + (1 - w_c) R_{c+1} and w_c rising over `band` cells,
/// |dR_c| <= dx / (band s_c) |E_c - R_{c+1}| + max(|dE_c|, |dR_{c+1}|)
/// (dx the sample step, s_c the cascade's spacing). A hard switch between
/// cascades jumps by the whole |E_c - R_{c+1}| and fails.
pub(crate) fn seam<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let scene = cornell()?;
    let centre = [0.278, 0.274, 0.28];
    let settings = VolumeSettings {
        rays_per_probe: 64,
        hysteresis: 0.85,
        ..Default::default()
    };
    let mut cascades = Cascades::new(
        backend,
        &scene,
        centre,
        [4, 4, 4],
        [0.06; 3],
        settings,
        CascadeSettings::default(),
    )
    .map_err(err)?;
    let frames = 40;
    for _ in 0..frames {
        cascades.update(backend).map_err(err)?;
    }
    // The finest every frame; coarser ones on their first frame and then
    // every coarse_every-th, staggered.
    let every = cascades.settings().coarse_every as u64;
    let updates: Vec<u64> = cascades.volumes().iter().map(|v| v.updates()).collect();
    let expected: Vec<u64> = (0..updates.len() as u64)
        .map(|l| {
            if l == 0 {
                frames
            } else {
                (0..frames)
                    .filter(|f| *f == 0 || (f + l) % every == 0)
                    .count() as u64
            }
        })
        .collect();
    let mut schedule = Check::new(
        &format!("updates per cascade {updates:?}"),
        Tolerance::EXACT,
        updates.len(),
    );
    if updates != expected || updates[1] >= updates[0] {
        schedule.fail(format!("expected {expected:?}"));
    }
    let samples = 160;
    let points: Vec<Point> = (0..samples)
        .map(|i| {
            let x = centre[0] + 0.25 * i as f32 / (samples - 1) as f32;
            ([x, centre[1], centre[2]], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])
        })
        .collect();
    let got = cascades.gather(backend, &points).map_err(err)?;
    let mut words = Vec::new();
    for v in cascades.volumes() {
        words.push((
            v.read_maps(backend).map_err(err)?,
            v.read_probes(backend).map_err(err)?,
        ));
    }
    let maps: Vec<Maps> = cascades
        .volumes()
        .iter()
        .zip(&words)
        .map(|(v, (m, p))| Maps {
            params: v.params(),
            irradiance: &m.irradiance,
            distance: &m.distance,
            probes: p,
        })
        .collect();
    let want: Vec<[f32; 3]> = points
        .iter()
        .map(|(p, n, v)| ddgi::reference::gather::cascade_irradiance(&maps, *p, *n, *v))
        .collect();
    let peak = want.iter().flatten().copied().fold(0.0f32, f32::max);
    let flat = |v: &[[f32; 3]]| v.iter().flatten().copied().collect::<Vec<f32>>();
    let tolerance = Tolerance {
        ulp: 64,
        abs: 1e-5 * peak,
        reason: "the gather case's bound, summed over three passes",
    };
    let mut checks = vec![schedule];
    checks.push(compare_f32(
        "blended = twin",
        &flat(&got),
        &flat(&want),
        tolerance,
        |i| format!("sample {}", i / 3),
    ));
    // Each cascade alone (weights aside), and the blend's bound per step.
    let alone: Vec<Vec<[f32; 3]>> = maps
        .iter()
        .map(|m| {
            points
                .iter()
                .map(|(p, n, v)| twin::irradiance(m, *p, *n, *v))
                .collect()
        })
        .collect();
    let weights: Vec<Vec<f32>> = maps
        .iter()
        .map(|m| {
            points
                .iter()
                .map(|(p, _, _)| twin::cascade_weight(m.params, *p))
                .collect()
        })
        .collect();
    let dx = 0.25 / (samples - 1) as f32;
    let band = cascades.settings().band;
    let (mut worst_step, mut worst_jump) = (0.0f32, 0.0f32);
    let mut seam = Check::new("no step beyond the blend's bound", tolerance, samples - 1);
    for i in 0..samples - 1 {
        for c in 0..3 {
            // From the coarsest inward: (R at i, R at i + 1, bound on dR).
            let last = maps.len() - 1;
            let mut r = (alone[last][i][c], alone[last][i + 1][c]);
            let mut bound = (r.1 - r.0).abs();
            for l in (0..last).rev() {
                let (w0, w1) = (weights[l][i], weights[l][i + 1]);
                let e = (alone[l][i][c], alone[l][i + 1][c]);
                let slope = dx / (band * maps[l].params.spacing[0]);
                bound = slope * (e.1 - r.1).abs() + (e.1 - e.0).abs().max(bound);
                worst_jump = worst_jump.max((e.1 - r.1).abs() * f32::from(u8::from(w0 != w1)));
                r = (w0 * e.0 + (1.0 - w0) * r.0, w1 * e.1 + (1.0 - w1) * r.1);
            }
            let step = (got[i + 1][c] - got[i][c]).abs();
            worst_step = worst_step.max(step);
            if step > bound + 2.0 * tolerance.abs {
                seam.fail(format!("step {i} channel {c}: {step} > {bound}"));
            }
        }
    }
    seam.what = format!(
        "{}: largest step {worst_step:.3e}, largest cascade difference {worst_jump:.3e}",
        seam.what
    );
    checks.push(seam);
    Ok((checks, flat(&got).iter().map(|v| v.to_bits()).collect()))
}
