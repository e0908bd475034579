//! eval's flags: what each one means, its default and the rule that
//! bounds it (crate::args reads the values; a refusal names the flag, the
//! value and the rule).

use crate::args::{self, Real, FINITE, NON_NEGATIVE, POSITIVE};
use clap::Args;
use ddgi::probe_volume::{MAX_RAYS, MAX_RES, MAX_SELF_SHADOW_K, MIN_RES};
use ddgi::shade::EmitterMode;
use ddgi::volume::{VolumeSettings, MAX_HYSTERESIS};
use ddgi_targets::Target;

/// Each update traces every probe: 10 000 is minutes even on a GPU.
pub const MAX_UPDATES: u64 = 10_000;
/// Truth paths per point (the CPU path tracer's cost is points x paths).
pub const MAX_PATHS: u64 = 1 << 20;
/// Paths a refined truth point takes at most (its cost cap): the Cornell
/// box's hardest eval point needs some 85 000 for 1%.
pub const TRUTH_MAX_PATHS: u32 = 1 << 17;
/// A refined truth point's first batch, from which the next are sized:
/// small enough that an easy point stops early, large enough that its
/// error estimate is sound (`Refine`).
pub const TRUTH_FIRST_PATHS: u32 = 1024;
const SHARE: Real = Real {
    ok: |x| (0.0..=1.0).contains(&x),
    rule: "a number in [0, 1]",
};
/// Probes per axis: 128^3 is already two million probes.
pub const MAX_PROBES_PER_AXIS: u64 = 128;
/// Each cascade halves the spacing: 8 is 1/128 of the coarsest.
pub const MAX_CASCADES: u64 = 8;

/// `--ray-budget`'s floor of rotated rays and age priority.
pub const EVAL_MIN_ROTATED_RAYS: u32 = 8;
pub const EVAL_AGE_PRIORITY: f32 = 0.5;

const HYSTERESIS: Real = Real {
    ok: |h| (0.0..=MAX_HYSTERESIS).contains(&h),
    rule: "a number in [0, 0.9999] (ddgi::volume::MAX_HYSTERESIS)",
};

#[derive(Args, Debug)]
#[command(args_override_self = true)]
pub struct EvalArgs {
    /// A built-in scene (cornell, two_rooms, two_rooms:T with walls T m thick, ...) or a .gltf/.glb file
    #[arg(long, value_name = "SCENE")]
    pub(super) scene: String,
    /// A JSON list of {"p": [x,y,z], "n": [x,y,z]}, or surface:N (on the surfaces) or air:N (in the air)
    #[arg(long, value_name = "POINTS")]
    pub(super) points: String,
    /// Updates after --updates, each gathered: their mean splits bias from noise, the last is "E" (1..=10000)
    #[arg(long, value_name = "N", default_value = "32", allow_hyphen_values = true, value_parser = frames)]
    pub(super) frames: u32,
    /// Updates to converge (1..=10000)
    #[arg(long, value_name = "N", default_value = "48", allow_hyphen_values = true, value_parser = updates)]
    pub(super) updates: u32,
    /// The backend: wgpu-vulkan-wgsl, wgpu-vulkan-spirv, wgpu-gl-wgsl, wgpu-gl-glsl or ash-vulkan-spirv
    #[arg(long, value_name = "B", default_value = "wgpu-vulkan-wgsl", value_parser = backend)]
    pub(super) backend: Target,
    /// Probes per axis (each 1..=128), the cells spanning the scene's bounds
    #[arg(long, value_name = "nx,ny,nz", default_value = "6,6,6", allow_hyphen_values = true, value_parser = probes)]
    pub(super) probes: [u32; 3],
    /// Cube cells of this size (metres) over the scene's bounds, each axis at least 2 and at most 128 cells, instead of --probes
    #[arg(long, value_name = "s", allow_hyphen_values = true, value_parser = spacing, conflicts_with = "probes")]
    pub(super) spacing: Option<f32>,
    /// Rays per probe, at most 65536 (with --relocate or --classify, more than the 32 fixed ones)
    #[arg(long, value_name = "R", default_value = "128", allow_hyphen_values = true, value_parser = rays)]
    pub(super) rays: u32,
    /// Hysteresis of the blend, in [0, 0.9999]
    #[arg(long, value_name = "h", default_value = "0.85", allow_hyphen_values = true, value_parser = hysteresis)]
    pub(super) hysteresis: f32,
    /// Relative perceptual change above which the blend halves hysteresis (finite, >= 0), or off: the step reads right-skewed noise high (kernels/README.md)
    #[arg(long, value_name = "t|off", default_value = "0.25", allow_hyphen_values = true, value_parser = adaptive_threshold)]
    pub(super) adaptive_threshold: f32,
    /// Mean rays per probe under an adaptive budget (fixed + 8 ..= --rays); none: --rays each
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = ray_budget)]
    pub(super) ray_budget: Option<u32>,
    /// Under --ray-budget: blend windows (1 / (1 - h) updates) after which a probe no event touched rests on its floor (finite, >= 0), or never
    #[arg(long, value_name = "w|never", default_value = "never", allow_hyphen_values = true, value_parser = rest_after)]
    pub(super) rest_after: f32,
    /// The maps' encoding exponent: irradiance is stored, and interpolated, as E^(1/gamma) (finite, > 0)
    #[arg(long, value_name = "g", default_value_t = VolumeSettings::default().gamma, allow_hyphen_values = true, value_parser = gamma)]
    pub(super) gamma: f32,
    /// The distance maps' cosine power: how sharply a texel weighs the rays near its direction (finite, > 0)
    #[arg(long, value_name = "p", default_value_t = VolumeSettings::default().distance_exponent, allow_hyphen_values = true, value_parser = distance_exponent)]
    pub(super) distance_exponent: f32,
    /// Interior texels per side of each irradiance map (MIN_RES..=MAX_RES of ddgi::probe_volume)
    #[arg(long, value_name = "N", default_value_t = VolumeSettings::default().irradiance_res, allow_hyphen_values = true, value_parser = irradiance_res)]
    pub(super) irradiance_res: u32,
    /// The self-shadow bias's k: the sample point moves (0.2 n + 0.8 v) 0.75 k x the smallest spacing off the surface (in [0, 4/3])
    #[arg(long, value_name = "k", allow_hyphen_values = true, value_parser = bias_k)]
    pub(super) bias_k: Option<f32>,
    /// A uniform sky radiance, each >= 0 [default: black for files, a built-in scene's own]
    #[arg(long, value_name = "r,g,b", allow_hyphen_values = true, value_parser = sky)]
    pub(super) sky: Option<[f32; 3]>,
    /// Also path-trace each point on the CPU, add "truth" and report the error
    #[arg(long)]
    pub(super) truth: bool,
    /// Truth paths per point (1..=1048576), the first batch when refined [default: 4096; refined: 1024]
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = paths)]
    pub(super) paths: Option<u32>,
    /// Refine each truth point, in batches sized from its error so far (131072 paths at most), until its standard error is at most r of its mean; 0: exactly --paths (in [0, 1])
    #[arg(long, value_name = "r", default_value = "0.01", allow_hyphen_values = true, value_parser = truth_error)]
    pub(super) truth_error: f32,
    /// How emitters light the scene: sampled (shadow rays; E_direct adds their direct light) or seen-by-rays (the probes hold it)
    #[arg(long, value_name = "MODE", default_value = "sampled", value_parser = emitter_mode)]
    pub(super) emitters: EmitterMode,
    /// Play the built-in dynamic scene: --updates frames of warm-up, then --frames frames each against its own truth (with --ray-budget R: the budget and a fixed R, same mean cost)
    #[arg(long)]
    pub(super) dynamic: bool,
    /// Seeds the rays' rotation every update (VolumeSettings::seed): runs with different seeds show the probes' own run-to-run noise
    #[arg(long, value_name = "S", default_value_t = VolumeSettings::default().seed, allow_hyphen_values = true, value_parser = seed)]
    pub(super) seed: u64,
    /// With --dynamic: play each run with N seeds (--seed, --seed + 1, ...), each frame's error their mean, the budget against the fixed count judged by the paired difference over seeds (1..=16)
    #[arg(long, value_name = "N", default_value = "1", allow_hyphen_values = true, value_parser = seeds, requires = "dynamic")]
    pub(super) seeds: u32,
    /// Turn on probe relocation
    #[arg(long)]
    pub(super) relocate: bool,
    /// Turn on probe classification
    #[arg(long)]
    pub(super) classify: bool,
    /// Nested cascades (1..=8), each finer one halving the spacing
    #[arg(long, value_name = "N", default_value = "1", allow_hyphen_values = true, value_parser = cascades)]
    pub(super) cascades: usize,
    /// Centre the cascades here; on a single volume, converge, scroll it here and converge again
    #[arg(long, value_name = "x,y,z", allow_hyphen_values = true, value_parser = scroll_to)]
    pub(super) scroll_to: Option<[f32; 3]>,
}

// The readers of each flag's value: args.rs's, so each refusal names the
// flag, the value and the rule.
fn updates(v: &str) -> Result<u32, String> {
    args::count("--updates", v, 1, MAX_UPDATES)
}
fn frames(v: &str) -> Result<u32, String> {
    args::count("--frames", v, 1, MAX_UPDATES)
}
fn backend(v: &str) -> Result<Target, String> {
    Target::from_name(v).ok_or_else(|| {
        let names: Vec<_> = Target::ALL.iter().map(|t| t.name()).collect();
        format!("unknown backend {v:?}: one of {}", names.join(", "))
    })
}
fn probes(v: &str) -> Result<[u32; 3], String> {
    args::counts3("--probes", v, 1, MAX_PROBES_PER_AXIS)
}
// Fixed rays are traced only where relocation or classification reads
// them (VolumeSettings::traced_fixed_rays); with either flag the volume's
// own validation refuses a count that leaves no ray to rotate.
fn rays(v: &str) -> Result<u32, String> {
    args::count("--rays", v, 1, u64::from(MAX_RAYS))
}
fn seed(v: &str) -> Result<u64, String> {
    args::count("--seed", v, 0, u64::MAX)
}
fn seeds(v: &str) -> Result<u32, String> {
    args::count("--seeds", v, 1, 16)
}
fn ray_budget(v: &str) -> Result<u32, String> {
    args::count("--ray-budget", v, 1, u64::from(MAX_RAYS))
}
fn rest_after(v: &str) -> Result<f32, String> {
    if v == "never" {
        return Ok(f32::INFINITY);
    }
    args::number("--rest-after", v, NON_NEGATIVE).map_err(|e| format!("{e}, or never"))
}
fn emitter_mode(v: &str) -> Result<EmitterMode, String> {
    EmitterMode::from_name(v).ok_or_else(|| {
        let names: Vec<_> = EmitterMode::ALL.iter().map(|m| m.name()).collect();
        format!("--emitters {v:?}: must be one of {}", names.join(", "))
    })
}
fn adaptive_threshold(v: &str) -> Result<f32, String> {
    if v == "off" {
        return Ok(f32::INFINITY);
    }
    args::number("--adaptive-threshold", v, NON_NEGATIVE).map_err(|e| format!("{e}, or off"))
}
fn irradiance_res(v: &str) -> Result<u32, String> {
    args::count(
        "--irradiance-res",
        v,
        u64::from(MIN_RES),
        u64::from(MAX_RES),
    )
}
fn bias_k(v: &str) -> Result<f32, String> {
    args::number("--bias-k", v, BIAS_K)
}
const BIAS_K: Real = Real {
    ok: |k| (0.0..=MAX_SELF_SHADOW_K).contains(&k),
    rule: "a number in [0, 4/3]",
};
fn gamma(v: &str) -> Result<f32, String> {
    args::number("--gamma", v, POSITIVE)
}
fn distance_exponent(v: &str) -> Result<f32, String> {
    args::number("--distance-exponent", v, POSITIVE)
}
fn spacing(v: &str) -> Result<f32, String> {
    args::number("--spacing", v, POSITIVE)
}
fn hysteresis(v: &str) -> Result<f32, String> {
    args::number("--hysteresis", v, HYSTERESIS)
}
fn sky(v: &str) -> Result<[f32; 3], String> {
    args::numbers3("--sky", v, NON_NEGATIVE)
}
fn paths(v: &str) -> Result<u32, String> {
    args::count("--paths", v, 1, MAX_PATHS)
}
fn truth_error(v: &str) -> Result<f32, String> {
    args::number("--truth-error", v, SHARE)
}
fn cascades(v: &str) -> Result<usize, String> {
    args::count("--cascades", v, 1, MAX_CASCADES)
}
fn scroll_to(v: &str) -> Result<[f32; 3], String> {
    args::numbers3("--scroll-to", v, FINITE)
}
