//! Determinism: the same seed and inputs give bit-identical maps on the
//! same backend, run after run. Each run opens the backend afresh, builds a
//! `ProbeVolume` on cornell from scratch and runs a few updates; the two
//! runs' ray buffers and atlases must agree word for word.

use crate::targets::Target;
use ddgi::backend::Backend;
use ddgi::probe_volume::{MapWords, ProbeVolume};
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};

/// Updates per run: the first writes the maps, later ones blend into them,
/// read them back for the bounce and turn the rays by a new rotation, so
/// every stage of the loop feeds into what is compared.
pub const UPDATES: usize = 3;

/// One run from scratch on `backend`: the maps after [`UPDATES`] updates.
fn run<B: Backend>(backend: &B) -> Result<MapWords, String> {
    let (scene, _) = builtin::cornell().validate().map_err(|e| e.to_string())?;
    let (lo, hi) = scene.bounds().ok_or("cornell has no geometry")?;
    let grid = ProbeGrid::cell_centres(lo, hi, [3, 3, 3]);
    let settings = VolumeSettings {
        rays_per_probe: 64,
        seed: 0x5eed,
        ..Default::default()
    };
    let mut volume =
        ProbeVolume::new(backend, &scene, grid, settings).map_err(|e| e.to_string())?;
    for _ in 0..UPDATES {
        volume.update(backend).map_err(|e| e.to_string())?;
    }
    volume.read_maps(backend).map_err(|e| e.to_string())
}

/// The first word that differs between two runs' buffer, if any.
fn first_difference(what: &str, a: &[u32], b: &[u32]) -> Result<(), String> {
    if a.len() != b.len() {
        return Err(format!("{what}: {} vs {} words", a.len(), b.len()));
    }
    match a.iter().zip(b).position(|(x, y)| x != y) {
        None => Ok(()),
        Some(i) => Err(format!(
            "{what} word {i} differs between runs: {:#010x} vs {:#010x}",
            a[i], b[i]
        )),
    }
}

/// Two runs from scratch on `target`; Ok when every word agrees.
pub fn check(target: Target) -> Result<(), String> {
    let open = || run(&target.open().map_err(|e| e.to_string())?);
    let (first, second) = (open()?, open()?);
    // All-zero maps would agree trivially: the lit box must have lit texels.
    if first.irradiance.iter().all(|w| *w == 0) {
        return Err("irradiance atlas is all zeros: nothing was computed".into());
    }
    first_difference("ray buffer", &first.rays, &second.rays)?;
    first_difference("irradiance atlas", &first.irradiance, &second.irradiance)?;
    first_difference("distance atlas", &first.distance, &second.distance)
}
