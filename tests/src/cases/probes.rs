//! kernels/probes.wgsl: relocation and classification against their twin
//! (src/reference/probes.rs) on synthetic fixed rays, then end to end on a
//! wall: probes inside it move out, or go inactive.

use super::{f32_bytes, Gpu, Io, Lcg};
use crate::compare::{compare_f32, rule, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::probe_volume::ProbeVolume;
use ddgi::reference::probes as twin;
use ddgi::volume::PROBE_INACTIVE;
use ddgi::scene::builtin;
use ddgi::volume::{ray_rotation, ProbeGrid, VolumeParams, VolumeSettings};

cases! {
    probes_relocate: kernel(ddgi::kernels::probes::relocate) => |gpu| kernel(gpu, false);
    probes_classify: kernel(ddgi::kernels::probes::classify) => |gpu| kernel(gpu, true);
    probes_leave_wall: volume("ProbeVolume::update") => |backend| leaves_wall(backend);
    probes_inactive_in_wall: volume("ProbeVolume::update") => |backend| inactive_in_wall(backend);
}

const FIXED: u32 = 16;
const RAYS: u32 = 40;

fn params() -> VolumeParams {
    let grid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0, 0.8, 1.2],
        counts: [4, 3, 2],
    };
    let settings = VolumeSettings {
        rays_per_probe: RAYS,
        fixed_rays: FIXED,
        max_distance: Some(10.0),
        ..Default::default()
    };
    VolumeParams::new(&grid, &settings, &ray_rotation(3, 0))
}

/// F32 rays (radiance, signed distance) whose fixed rays see, by probe:
/// mostly backfaces; one near front face; nothing; a random mix; exactly
/// the backface threshold (not inside); only surfaces beyond its cells.
fn rays(params: &VolumeParams, rng: &mut Lcg) -> Vec<f32> {
    let mut out = Vec::new();
    for probe in 0..params.probe_count() {
        for ray in 0..RAYS {
            let u = 0.5 * (rng.next_signed() + 1.0);
            let back = |t: f32| -params.backface_scale * t;
            let t = match (probe % 6, ray) {
                (0, r) if r < 12 => back(0.05 + 0.4 * u),
                (1, 3) => 0.05,
                (2, _) => params.max_distance,
                (3, _) if u < 0.3 => back(0.1 + u),
                (3, _) => 0.02 + 2.0 * u,
                (4, r) if r < 4 => back(0.3),
                (5, _) => 3.0 + u,
                _ => 2.0 + u,
            };
            out.extend([u, u, u, t]);
        }
    }
    out
}

/// Offsets within 0.3 of a cell, every third probe inactive before.
pub(crate) fn probe_data(params: &VolumeParams, rng: &mut Lcg) -> Vec<[f32; 4]> {
    (0..params.probe_count())
        .map(|p| {
            let o: [f32; 3] = std::array::from_fn(|k| 0.3 * params.spacing[k] * rng.next_signed());
            let state = if p % 3 == 0 { PROBE_INACTIVE } else { 0.0 };
            [o[0], o[1], o[2], state]
        })
        .collect()
}

/// `relocate` (classify: false) or `classify` on every probe, plain and
/// right after a scroll (wrapped probes start from their grid place).
pub(crate) fn kernel<B: Backend>(
    gpu: &mut Gpu<'_, B>,
    classify: bool,
) -> Result<Vec<Check>, String> {
    let mut rng = Lcg::new(if classify { 41 } else { 43 });
    let mut checks = Vec::new();
    for scrolled in [false, true] {
        let mut params = params();
        if scrolled {
            params.scroll = [1, 0, 1];
            params.scroll_delta = [-1, 0, 1];
        }
        let rays = rays(&params, &mut rng);
        let data = probe_data(&params, &mut rng);
        let io = vec![
            (1, Io::Input(BufferKind::Storage, f32_bytes(&rays))),
            (
                14,
                Io::Input(BufferKind::Uniform, bytemuck::bytes_of(&params).to_vec()),
            ),
            (17, Io::InOut(bytemuck::cast_slice(&data).to_vec())),
        ];
        let out = gpu.run(&io, params.probe_count())?;
        let got: Vec<f32> = out[0].iter().map(|w| f32::from_bits(*w)).collect();
        let words: Vec<u32> = rays.iter().map(|r| r.to_bits()).collect();
        let kernel = if classify {
            twin::classify
        } else {
            twin::relocate
        };
        let want: Vec<f32> = twin::run_all(&params, &words, &data, kernel)
            .into_iter()
            .flatten()
            .collect();
        let tolerance = Tolerance {
            ulp: 4,
            abs: 1e-6,
            reason: "offset + d (t + reach): one multiply-add the device may fuse",
        };
        let label = if scrolled {
            "after a scroll"
        } else {
            "in place"
        };
        checks.push(compare_f32(
            &format!("{label}: offsets and states"),
            &got,
            &want,
            tolerance,
            |i| format!("probe {} component {}", i / 4, i % 4),
        ));
    }
    Ok(checks)
}

/// two_rooms with a probe plane at x = 0, inside the 0.2 m wall between
/// the rooms; the other planes stand in the rooms.
fn wall_volume<B: Backend>(
    backend: &B,
    relocation: bool,
    classification: bool,
) -> Result<ProbeVolume<B>, String> {
    let (scene, _) = builtin::two_rooms(0.2)
        .validate()
        .map_err(|e| e.to_string())?;
    let grid = ProbeGrid {
        origin: [-1.4, 0.5, 0.5],
        spacing: [0.7, 1.0, 1.0],
        counts: [5, 3, 4],
    };
    let settings = VolumeSettings {
        rays_per_probe: 64,
        relocation,
        classification,
        ..Default::default()
    };
    ProbeVolume::new(backend, &scene, grid, settings).map_err(|e| e.to_string())
}

/// After 3 updates with relocation, every probe that stood inside the wall
/// (|x| < 0.1) stands outside it, and every offset is within 0.45 cell.
pub(crate) fn leaves_wall<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let mut volume = wall_volume(backend, true, false)?;
    for _ in 0..3 {
        volume.update(backend).map_err(|e| e.to_string())?;
    }
    let probes = volume.read_probes(backend).map_err(|e| e.to_string())?;
    let params = *volume.params();
    let (mut outside, mut limit, mut in_wall) = (Vec::new(), Vec::new(), 0);
    for (p, d) in probes.iter().enumerate() {
        let grid = params.probe_grid_position(p as u32);
        let x = grid[0] + d[0];
        if grid[0].abs() < 0.1 {
            in_wall += 1;
            if x.abs() <= 0.1 {
                outside.push(format!("probe {p} still at x = {x}"));
            }
        }
        if (0..3).any(|k| d[k].abs() > 0.45 * params.spacing[k] * (1.0 + 1e-6)) {
            limit.push(format!("probe {p} offset {:?}", &d[..3]));
        }
    }
    if in_wall == 0 {
        return Err("no probe started inside the wall".into());
    }
    let bits = probes.iter().flatten().map(|v| v.to_bits()).collect();
    Ok((
        vec![
            rule(
                &format!("{in_wall} probes inside the wall end outside it"),
                "geometry: the wall spans |x| <= 0.1 m",
                in_wall,
                outside,
            ),
            rule(
                "offsets within 0.45 cell",
                "DESIGN.md section 1",
                probes.len(),
                limit,
            ),
        ],
        bits,
    ))
}

/// With classification (no relocation), probes inside the wall go
/// inactive, probes within a cell of the floor stay active, and inactive
/// probes trace only their fixed rays: their other ray words stay put.
pub(crate) fn inactive_in_wall<B: Backend>(backend: &B) -> Result<(Vec<Check>, Vec<u32>), String> {
    let mut volume = wall_volume(backend, false, true)?;
    volume.update(backend).map_err(|e| e.to_string())?;
    let before = volume.read_maps(backend).map_err(|e| e.to_string())?.rays;
    let was = volume.read_probes(backend).map_err(|e| e.to_string())?;
    volume.update(backend).map_err(|e| e.to_string())?;
    let after = volume.read_maps(backend).map_err(|e| e.to_string())?.rays;
    let probes = volume.read_probes(backend).map_err(|e| e.to_string())?;
    let params = *volume.params();
    let stride = 4;
    let (mut wall, mut floor, mut kept) = (Vec::new(), Vec::new(), Vec::new());
    let (mut walls, mut floors, mut inactive) = (0, 0, 0);
    for (p, d) in probes.iter().enumerate() {
        let grid = params.probe_grid_position(p as u32);
        let is_inactive = d[3] == PROBE_INACTIVE;
        if grid[0].abs() < 0.1 {
            walls += 1;
            if !is_inactive {
                wall.push(format!("probe {p} in the wall has state {}", d[3]));
            }
        } else if grid[1] < 1.0 {
            floors += 1;
            if is_inactive {
                floor.push(format!("probe {p} at y = {} went inactive", grid[1]));
            }
        }
        // Inactive through the second update: it traced only fixed rays.
        if is_inactive && was[p][3] == PROBE_INACTIVE {
            inactive += 1;
            let span = |b: &[u32]| {
                let first = (p as u32 * params.rays_per_probe + params.fixed_rays) as usize;
                let end = ((p as u32 + 1) * params.rays_per_probe) as usize;
                b[first * stride..end * stride].to_vec()
            };
            if span(&before) != span(&after) {
                kept.push(format!("inactive probe {p} traced its rotated rays"));
            }
        }
    }
    Ok((
        vec![
            rule(
                &format!("{walls} probes inside the wall inactive"),
                "every fixed ray hits a backface there",
                walls,
                wall,
            ),
            rule(
                &format!("{floors} probes within a cell of the floor active"),
                "the floor lies inside the cells they shade",
                floors,
                floor,
            ),
            rule(
                &format!("{inactive} inactive probes trace only the fixed rays"),
                "trace.wgsl returns early for their other rays",
                inactive,
                kept,
            ),
        ],
        after,
    ))
}
