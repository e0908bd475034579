//! What `ProbeVolume::new` refuses before it touches the backend: counts,
//! spacing, rays, resolutions, encodings, settings, and sizes that would
//! overflow an index.

use super::{VolumeError, MAX_RAYS, MAX_RES};
use crate::reference::encode::Encoding;
use crate::scene::MAX_COORDINATE;
use crate::volume::{distance_words, ProbeGrid, VolumeSettings};

pub(super) fn validate(grid: &ProbeGrid, s: &VolumeSettings) -> Result<(), VolumeError> {
    if grid.counts.contains(&0) {
        return Err(VolumeError::Counts(grid.counts));
    }
    if !grid.spacing.iter().all(|v| v.is_finite() && *v > 0.0) {
        return Err(VolumeError::Spacing(grid.spacing));
    }
    if !grid.origin.iter().all(|v| v.is_finite()) {
        return Err(VolumeError::Origin(grid.origin));
    }
    // The origin, then the far corner in f64 (a huge spacing cannot
    // overflow there): the first beyond the limit is reported.
    let far: [f64; 3] = std::array::from_fn(|k| {
        let last = f64::from(grid.counts[k]) - 1.0;
        f64::from(grid.origin[k]) + f64::from(grid.spacing[k]) * last
    });
    for corner in [grid.origin.map(f64::from), far] {
        if corner.iter().any(|v| v.abs() > f64::from(MAX_COORDINATE)) {
            return Err(VolumeError::Extent { corner });
        }
    }
    if s.rays_per_probe == 0 || s.rays_per_probe > MAX_RAYS {
        return Err(VolumeError::Rays(s.rays_per_probe));
    }
    // In u128: three u32 counts and the rays cannot overflow it.
    let threads =
        grid.counts.iter().map(|&c| u128::from(c)).product::<u128>() * u128::from(s.rays_per_probe);
    if threads > u128::from(u32::MAX) {
        return Err(VolumeError::Threads {
            counts: grid.counts,
            rays: s.rays_per_probe,
        });
    }
    for (what, value) in [
        ("irradiance", s.irradiance_res),
        ("distance", s.distance_res),
    ] {
        if value == 0 || value > MAX_RES {
            return Err(VolumeError::Resolution { what, value });
        }
    }
    // volume.wgsl's atlas_texel, times the words per texel, in u32.
    for (what, res, words) in [
        (
            "irradiance",
            s.irradiance_res,
            s.irradiance_encoding.words(),
        ),
        (
            "distance",
            s.distance_res,
            distance_words(s.distance_encoding),
        ),
    ] {
        let [cx, cy, cz] = grid.counts.map(u64::from);
        let tile = u64::from(res) + 2;
        let (width, height, words) = (tile * cx * cz, tile * cy, words as u64);
        if u128::from(width) * u128::from(height) * u128::from(words) > u128::from(u32::MAX) {
            return Err(VolumeError::Atlas {
                what,
                width,
                height,
                words,
            });
        }
    }
    if !matches!(s.distance_encoding, Encoding::F32 | Encoding::F16) {
        return Err(VolumeError::DistanceEncoding(s.distance_encoding));
    }
    let positive = |d: Option<f32>| d.is_none_or(|d| d.is_finite() && d > 0.0);
    let probe_kernels = s.relocation || s.classification;
    let checks: [(&'static str, f32, bool, &'static str); 9] = [
        (
            "hysteresis",
            s.hysteresis,
            (0.0..1.0).contains(&s.hysteresis),
            "must be in [0, 1)",
        ),
        (
            "gamma",
            s.gamma,
            s.gamma.is_finite() && s.gamma > 0.0,
            "must be finite and > 0",
        ),
        (
            "distance exponent",
            s.distance_exponent,
            s.distance_exponent.is_finite() && s.distance_exponent > 0.0,
            "must be finite and > 0",
        ),
        (
            "backface scale",
            s.backface_scale,
            s.backface_scale.is_finite() && s.backface_scale > 0.0,
            "must be finite and > 0",
        ),
        (
            "max distance",
            s.max_distance.unwrap_or(1.0),
            positive(s.max_distance),
            "must be finite and > 0",
        ),
        (
            "distance clamp",
            s.distance_clamp.unwrap_or(1.0),
            positive(s.distance_clamp),
            "must be finite and > 0",
        ),
        (
            "backface threshold",
            s.backface_threshold,
            (0.0..=1.0).contains(&s.backface_threshold),
            "must be in [0, 1]",
        ),
        (
            "min frontface distance",
            s.min_frontface_distance.unwrap_or(1.0),
            s.min_frontface_distance
                .is_none_or(|d| d.is_finite() && d >= 0.0),
            "must be finite and >= 0",
        ),
        (
            "fixed rays",
            s.fixed_rays as f32,
            !probe_kernels || s.fixed_rays >= 1,
            "relocation and classification read the fixed rays: at least 1",
        ),
    ];
    for (what, value, ok, rule) in checks {
        if !ok {
            return Err(VolumeError::Setting { what, value, rule });
        }
    }
    Ok(())
}
