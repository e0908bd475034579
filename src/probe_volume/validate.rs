//! What `ProbeVolume::new` refuses before it touches the backend: counts,
//! spacing, rays, resolutions, encodings, settings, sizes that would
//! overflow an index, and combinations that would converge, without an
//! error, to a wrong answer (the rules are on `VolumeSettings`' fields).

use super::{VolumeError, MAX_RAYS, MAX_RES, MIN_RES};
use crate::encoding::{Encoding, F16_MAX};
use crate::scene::MAX_COORDINATE;
use crate::volume::{distance_words, Bias, ProbeGrid, VolumeSettings, MAX_HYSTERESIS};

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
        if !(MIN_RES..=MAX_RES).contains(&value) {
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
    for (what, value, ok, rule) in plain_checks(s) {
        if !ok {
            return Err(VolumeError::Setting { what, value, rule });
        }
    }
    bounds(grid, s)?;
    budget_bounds(grid, s)
}

/// An adaptive budget's own rules, and its total against the grid.
fn budget_bounds(grid: &ProbeGrid, s: &VolumeSettings) -> Result<(), VolumeError> {
    let Some(budget) = s.ray_budget else {
        return Ok(());
    };
    if budget.min_rotated_rays == 0 {
        return Err(VolumeError::Setting {
            what: "ray budget min rotated rays",
            value: 0.0,
            rule: "must be at least 1: an awake probe's rotated rays average it over the sphere",
        });
    }
    if budget.rest_after_windows.is_nan() || budget.rest_after_windows < 0.0 {
        return Err(VolumeError::Setting {
            what: "ray budget rest after windows",
            value: budget.rest_after_windows,
            rule: "must be >= 0 (infinity: never at rest)",
        });
    }
    if budget.light_reach.is_nan() || budget.light_reach < 0.0 {
        return Err(VolumeError::Setting {
            what: "ray budget light reach",
            value: budget.light_reach,
            rule: "must be >= 0 (infinity: every probe)",
        });
    }
    for (what, value) in [
        ("ray budget age priority", budget.age_priority),
        ("ray budget event reach", budget.event_reach),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(VolumeError::Setting {
                what,
                value,
                rule: "must be finite and >= 0",
            });
        }
    }
    let probes = u64::from(grid.probe_count());
    let full = u64::from(s.rays_per_probe);
    let floor =
        probes * (u64::from(s.traced_fixed_rays()) + u64::from(budget.min_rotated_rays)).min(full);
    let total = u64::from(budget.total);
    let (ok, relation, bound, limit, why) = if total < floor {
        (
            false,
            ">=",
            "probes x min(traced fixed + min rotated rays, rays per probe)",
            floor,
            "every awake probe traces its floor",
        )
    } else {
        (
            total <= probes * full,
            "<=",
            "probes x rays per probe",
            probes * full,
            "no probe traces more than rays per probe",
        )
    };
    if !ok {
        return Err(VolumeError::SettingBound {
            what: "ray budget",
            value: total as f32,
            relation,
            bound,
            limit: limit as f32,
            why,
        });
    }
    Ok(())
}

/// Each setting on its own: (name, value, accepted, rule).
fn plain_checks(s: &VolumeSettings) -> Vec<(&'static str, f32, bool, &'static str)> {
    let positive = |d: Option<f32>| d.is_none_or(|d| d.is_finite() && d > 0.0);
    let finite_positive = |v: f32| v.is_finite() && v > 0.0;
    let probe_kernels = s.relocation || s.classification;
    let mut checks = vec![
        (
            "hysteresis",
            s.hysteresis,
            (0.0..=MAX_HYSTERESIS).contains(&s.hysteresis),
            "must be in [0, 0.9999]: closer to 1, f32 rounding freezes texels short of their value",
        ),
        (
            "gamma",
            s.gamma,
            finite_positive(s.gamma),
            "must be finite and > 0",
        ),
        (
            "distance exponent",
            s.distance_exponent,
            finite_positive(s.distance_exponent),
            "must be finite and > 0",
        ),
        (
            "backface scale",
            s.backface_scale,
            finite_positive(s.backface_scale),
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
        (
            "adaptive threshold",
            s.adaptive_threshold,
            s.adaptive_threshold >= 0.0,
            "must be >= 0 (+inf turns the adaptive step off; NaN is no threshold)",
        ),
    ];
    match s.bias {
        Bias::SelfShadow { k } => checks.push((
            "self-shadow bias k",
            k,
            (0.0..=MAX_SELF_SHADOW_K).contains(&k),
            "must be in [0, 4/3]: the offset, up to 0.75 k x the smallest spacing, \
             stays within one cell",
        )),
        Bias::NormalView { normal, view } => {
            for (what, v) in [("normal bias", normal), ("view bias", view)] {
                checks.push((
                    what,
                    v,
                    v.is_finite() && v >= 0.0,
                    "must be finite and >= 0",
                ));
            }
        }
    }
    checks
}

/// Relocation moves a probe at most this fraction of a cell per axis
/// (kernels/probes.wgsl `relocate`).
const RELOCATION_REACH: f32 = 0.45;

/// The self-shadow bias moves a point by at most 0.75 k x the smallest
/// spacing: 4/3 is one cell.
pub const MAX_SELF_SHADOW_K: f32 = 4.0 / 3.0;

/// Settings bounded by the grid or by another setting.
fn bounds(grid: &ProbeGrid, s: &VolumeSettings) -> Result<(), VolumeError> {
    let diagonal = grid.cell_diagonal();
    let min_spacing = grid.spacing.iter().copied().fold(f32::INFINITY, f32::min);
    // The clamp the kernels use (VolumeParams::new's default included).
    let clamp = s.distance_clamp.unwrap_or(1.5 * diagonal);
    let f16_clamp = F16_MAX.sqrt();
    let bias_offset = match s.bias {
        Bias::SelfShadow { .. } => 0.0,
        Bias::NormalView { normal, view } => normal + view,
    };
    let rules: [(
        bool,
        &'static str,
        f32,
        &'static str,
        &'static str,
        f32,
        &'static str,
    ); 6] = [
        (
            s.traced_fixed_rays() < s.rays_per_probe,
            "fixed rays",
            s.traced_fixed_rays() as f32,
            "<",
            "rays per probe",
            s.rays_per_probe as f32,
            "with no rotated ray every update traces the same directions, \
             so the probes never average over the sphere",
        ),
        (
            s.max_distance.is_none_or(|d| d >= diagonal),
            "max distance",
            s.max_distance.unwrap_or(0.0),
            ">=",
            "the cell diagonal",
            diagonal,
            "points a probe shades lie up to a cell diagonal away, \
             and rays that stop short read as sky",
        ),
        (
            !s.visibility || clamp >= diagonal,
            "distance clamp",
            clamp,
            ">=",
            "the cell diagonal",
            diagonal,
            "visible points farther than the clamp read as occluded",
        ),
        (
            !s.visibility || s.distance_encoding != Encoding::F16 || clamp <= f16_clamp,
            "distance clamp",
            clamp,
            "<=",
            "sqrt(f16 max)",
            f16_clamp,
            "F16 distance maps store the clamped distance squared, which overflows past it",
        ),
        (
            !s.relocation
                || s.min_frontface_distance
                    .is_none_or(|d| d <= RELOCATION_REACH * min_spacing),
            "min frontface distance",
            s.min_frontface_distance.unwrap_or(0.0),
            "<=",
            "0.45 x the smallest spacing",
            RELOCATION_REACH * min_spacing,
            "relocation moves a probe at most that far, so a larger distance is never reached",
        ),
        (
            bias_offset <= min_spacing,
            "normal + view bias",
            bias_offset,
            "<=",
            "the smallest spacing",
            min_spacing,
            "a larger offset moves the point past the probes of its own cell",
        ),
    ];
    for (ok, what, value, relation, bound, limit, why) in rules {
        if !ok {
            return Err(VolumeError::SettingBound {
                what,
                value,
                relation,
                bound,
                limit,
                why,
            });
        }
    }
    Ok(())
}
