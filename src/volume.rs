//! A probe volume's description: the grid, the settings a user picks, and
//! `VolumeParams`, the one uniform that trace, blend, gather and the
//! sampling function all read (kernels/lib/volume.wgsl).

use crate::encoding::Encoding;
use crate::math::Mat3;
pub use crate::shade::EmitterMode;
use bytemuck::{Pod, Zeroable};

// A probe's state (w of its probe data), as kernels/lib/volume.wgsl names them.
pub const PROBE_ACTIVE: f32 = 0.0;
pub const PROBE_INACTIVE: f32 = 1.0;
/// Active again this update: its maps restart.
pub const PROBE_REACTIVATED: f32 = 2.0;

/// A regular grid of probes: probe (x, y, z) sits at origin + spacing * (x, y, z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeGrid {
    pub origin: [f32; 3],
    pub spacing: [f32; 3],
    pub counts: [u32; 3],
}

impl ProbeGrid {
    pub fn probe_count(&self) -> u32 {
        self.counts.iter().product()
    }

    /// A grid of `counts` probes spanning the box lo..hi, corners included.
    pub fn covering(lo: [f32; 3], hi: [f32; 3], counts: [u32; 3]) -> Self {
        let spacing = std::array::from_fn(|k| {
            let gaps = counts[k].saturating_sub(1).max(1) as f32;
            ((hi[k] - lo[k]) / gaps).max(1e-6)
        });
        Self {
            origin: lo,
            spacing,
            counts,
        }
    }

    /// The box lo..hi cut into `counts` cells with a probe at each cell's
    /// centre: probes stay half a cell off the bounding walls.
    pub fn cell_centres(lo: [f32; 3], hi: [f32; 3], counts: [u32; 3]) -> Self {
        let spacing: [f32; 3] =
            std::array::from_fn(|k| ((hi[k] - lo[k]) / counts[k].max(1) as f32).max(1e-3));
        Self {
            origin: std::array::from_fn(|k| lo[k] + 0.5 * spacing[k]),
            spacing,
            counts,
        }
    }

    pub fn cell_diagonal(&self) -> f32 {
        self.spacing.iter().map(|s| s * s).sum::<f32>().sqrt()
    }
}

/// How the sample point is moved off the surface before the probes are read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bias {
    /// The 2021 self-shadow bias: (0.2 n + 0.8 v) * 0.75 * min spacing * k.
    SelfShadow { k: f32 },
    /// Separate biases along the normal and the view direction, in metres
    /// (the reference SDK uses 0.1 * spacing for both).
    NormalView { normal: f32, view: f32 },
}

/// Largest accepted hysteresis: at 1 - h near f32's epsilon an update
/// rounds away (at 1 - 2^-23 a texel stops up to half short of its value);
/// at 0.9999 the rounding stalls it by under 0.1%.
pub const MAX_HYSTERESIS: f32 = 0.9999;

/// What a user chooses for a volume (DESIGN.md section 1 defaults).
///
/// `ProbeVolume::new` refuses, with the setting, its value and the rule,
/// any value or combination below that would not converge to the right
/// answer: each field says its rule. "The cell diagonal" is the grid's
/// [`ProbeGrid::cell_diagonal`], the farthest a shaded point lies from the
/// probes of its cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VolumeSettings {
    /// 1..=MAX_RAYS (probe_volume), and more than `fixed_rays`.
    pub rays_per_probe: u32,
    /// The first rays of each probe: an unrotated set that relocation and
    /// classification read. They see the same directions every update, so
    /// they never blend (their quadrature error would stay in the maps, a
    /// bias of about fixed / rays_per_probe); fewer than `rays_per_probe`,
    /// so that some rays do. At least 1 with relocation or classification.
    /// Without either nothing reads them, so none is traced: every ray
    /// rotates and blends (`traced_fixed_rays`), as in RTXGI.
    pub fixed_rays: u32,
    /// How far probe rays trace (misses report this distance); None:
    /// unbounded (1e30 m), so every probe that can see the sky does.
    /// Finite, and at least the cell diagonal: a miss reads as sky, so a
    /// shorter ray lets the sky into the cells a probe shades.
    pub max_distance: Option<f32>,
    /// Hit distances are clamped to this in the distance maps, so far
    /// surfaces do not swamp the variance; None: 1.5 x the cell diagonal.
    /// With visibility: at least the cell diagonal (a visible point beyond
    /// the clamp reads as occluded) and, with F16 distance maps, at most
    /// sqrt(F16_MAX) ~ 256 m (the maps store its square).
    pub distance_clamp: Option<f32>,
    pub ray_encoding: Encoding,
    /// MIN_RES..=MAX_RES (probe_volume): below 3 every texel centre lies on
    /// the octahedral equator, so up and down normals read the same.
    pub irradiance_res: u32,
    /// As `irradiance_res`.
    pub distance_res: u32,
    pub irradiance_encoding: Encoding,
    /// F32 or F16 only: the moments need their sign and range.
    pub distance_encoding: Encoding,
    /// In [0, MAX_HYSTERESIS].
    pub hysteresis: f32,
    /// Irradiance is blended as E^(1 / gamma). Finite and > 0.
    pub gamma: f32,
    /// Finite and > 0.
    pub distance_exponent: f32,
    /// Backface hits store -backface_scale * t (the reference SDK: 0.2).
    /// Finite and > 0.
    pub backface_scale: f32,
    /// Self-shadow k in [0, 4/3]; normal and view biases finite, >= 0 and
    /// together at most the smallest spacing: either way the point moves
    /// at most one cell, past which it reads another cell's probes. The
    /// point then reads the irradiance that far off the surface: where it
    /// rises into the room, surfaces (and the bounces from them) read high.
    /// k 0.1 took two_rooms' bias from 0.018 to 0.007, but reads worse
    /// than 0.3 at the finest spacings of the Cornell box and the maze, so
    /// the default stays 0.3 (kernels/README.md, "The second bias").
    pub bias: Bias,
    /// Relative perceptual change above which hysteresis halves. >= 0 (not
    /// NaN); +inf turns the halving off. The halving weighs a texel's large
    /// deviations more, so it reads right-skewed noise (rare bright hits)
    /// high, ~1% (kernels/README.md): +inf for an unbiased mean where
    /// nothing changes.
    pub adaptive_threshold: f32,
    /// Seeds the per-update ray rotation.
    pub seed: u64,
    /// Blend from rays cached in workgroup memory (the CACHE_RAYS override)
    /// rather than read by every thread from the ray buffer: it pays on
    /// lavapipe (blend.wgsl has the numbers).
    pub cache_rays: bool,
    /// How the trace kernel does its work; every choice returns the same
    /// rays, so this is for benchmarks (`bench trace` times each against
    /// the previous kernel in one run).
    pub trace: TraceOptions,
    /// Weight probes by Chebyshev visibility from the distance maps; off:
    /// classic irradiance probes (trilinear and wrap weights only), the
    /// baseline that leaks through walls.
    pub visibility: bool,
    /// Move probes out of geometry and away from surfaces every update
    /// (kernels/probes.wgsl `relocate`), from the fixed rays.
    pub relocation: bool,
    /// Mark probes inside geometry, or with no surface in the cells they
    /// shade, inactive every update (kernels/probes.wgsl `classify`):
    /// they trace only the fixed rays and are neither blended nor sampled.
    pub classification: bool,
    /// How emissive surfaces light the scene: sampled as lights (the
    /// probes then hold indirect light only, and a renderer adds the
    /// emitters' direct light, see `EmitterMode`) or seen by rays.
    pub emitters: EmitterMode,
    /// A probe whose fixed rays hit more backfaces than this fraction is
    /// inside geometry (relocation and classification). In [0, 1].
    pub backface_threshold: f32,
    /// Relocation keeps probes this far from front faces; None: 0.2 x the
    /// smallest spacing. Finite, >= 0 and, with relocation, at most 0.45 x
    /// the smallest spacing: relocation moves a probe at most that far per
    /// axis, so a larger distance is never reached.
    pub min_frontface_distance: Option<f32>,
    /// Adaptive ray budgets (kernels/budget.wgsl); None: every probe
    /// traces `rays_per_probe` rays every update.
    pub ray_budget: Option<RayBudget>,
}

/// Each update spends `total` rays over the probes, `rays_per_probe` at
/// most each: every probe its fixed rays (the traced ones,
/// `VolumeSettings::traced_fixed_rays`), awake ones `min_rotated_rays`
/// more, and the rest by weight, importance x (variability + age_priority
/// / (1 + a (1 - h))), a the updates since the probe started over, so the
/// age term fades over the blend's window 1 / (1 - h), and the variability
/// counted once a reaches three windows. A probe with n rays
/// blends its n - fixed rotated ones (the fixed rays never blend) with
/// hysteresis h^((n - fixed) / (mean - fixed)), mean the budget's rays per
/// probe, so it keeps the noise of a fixed budget of the mean and moves
/// less per update with fewer rays, more with more (kernels/README.md,
/// "Adaptive ray budgets"). A probe untouched for `rest_after_windows`
/// rests on its floor, and the trace runs only the rays allocated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayBudget {
    /// Rays per update: at least every probe's floor, probes times
    /// min(traced fixed rays + min_rotated_rays, rays_per_probe), and at most
    /// probes times rays_per_probe.
    pub total: u32,
    /// At least 1: an awake probe's rotated rays are what average it over
    /// the sphere.
    pub min_rotated_rays: u32,
    /// Finite and >= 0: the weight of a probe that just started over,
    /// fading as 1 / (1 + age (1 - h)); beside it the variability (the
    /// coefficient of variation of the probe's mean luminance) weighs 1.
    pub age_priority: f32,
    /// Finite and >= 0, metres: a moved instance (where it was and where
    /// it is) or a changed material that emits nothing (the instances that
    /// carry it) touches the probes this close, and they weigh as new at
    /// the next update (`ProbeVolume::touch_probes_near`).
    pub event_reach: f32,
    /// At least 0 metres, infinity allowed: how far a light's change is
    /// felt. A point or spot light that changed (its old and new place, no
    /// further than its range) and an emissive material that changed (the
    /// instances that carry it) touch the probes this close; a sun touches
    /// all. A light switching relights everything it reaches, not only
    /// what is near it, so infinity (every probe) is the safe value for a
    /// light without a range. A switch (on, off, more than 2x, a colour
    /// swap) also restarts those probes' irradiance, which then warms up
    /// as the mean of the updates since instead of lagging the old light
    /// (kernels/README.md, "Adaptive ray budgets").
    pub light_reach: f32,
    /// At least 0 blend windows (1 / (1 - h) updates each), infinity
    /// allowed: a probe that no event, scroll or wake-up has touched for
    /// this long is at rest and traces only its floor, the rest of the
    /// budget staying untraced. Under the blend's rule it keeps the
    /// budget's noise with a longer memory: in a static scene nothing is
    /// lost, but a change no event reports (a bounce still building up
    /// from a dark start) reaches it slowly. Infinity: never at rest, the
    /// whole budget spent every update (kernels/README.md, "Probes at rest").
    pub rest_after_windows: f32,
}

/// The trace kernel's candidate speed-ups, each selectable so `bench trace`
/// can time it alone against the kernel before it (`PREVIOUS`) in one run.
/// The default holds what paid on lavapipe: `skip_zero_weights`,
/// `flatten_static` and `gathered_leaves` (kernels/README.md, "Trace
/// order", has the numbers).
/// None changes a result beyond the rounding `flatten_static` states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TraceOptions {
    /// Ray i of neighbouring probes on neighbouring threads (trace.wgsl
    /// COHERENT_RAYS); off: a probe's rays on neighbouring threads.
    pub coherent_rays: bool,
    /// Entry distances on the traversal stacks, each child slab-tested
    /// once (bvh.wgsl BVH_TRAVERSAL = 1; over `gathered_leaves` when both
    /// are on); off: every popped node tested again.
    pub entry_distances: bool,
    /// Interior nodes walked in an inner loop until a leaf is met, then
    /// its triangles tested (bvh.wgsl BVH_TRAVERSAL = 2): the same nodes
    /// in the same order, so the same hits; off: one node a pass. Entry
    /// distances, when also on, take its place (one walk at a time).
    pub gathered_leaves: bool,
    /// The bounce lookup skips probes of zero trilinear weight
    /// (irradiance.wgsl DDGI_SKIP_ZERO_WEIGHT); off: reads all 8.
    pub skip_zero_weights: bool,
    /// Build the BVH with every instance's triangles in world space in one
    /// bottom level (`SceneBvh::build_flat`) until an instance moves;
    /// off: two levels from the start. Hits agree up to the rounding of
    /// the instance transform (none for identity transforms), and the
    /// triangle found at a shared edge may be the other one. A scene whose
    /// instances place a mesh many times stays in two levels
    /// (`SceneBvh::flattening_fits`).
    pub flatten_static: bool,
}

impl TraceOptions {
    /// The kernel before any of these (for benchmarks).
    pub const PREVIOUS: TraceOptions = TraceOptions {
        coherent_rays: false,
        entry_distances: false,
        gathered_leaves: false,
        skip_zero_weights: false,
        flatten_static: false,
    };

    /// Every candidate on (for benchmarks and the conformance case).
    pub const ALL: TraceOptions = TraceOptions {
        coherent_rays: true,
        entry_distances: true,
        gathered_leaves: true,
        skip_zero_weights: true,
        flatten_static: true,
    };

    /// bvh.wgsl's BVH_TRAVERSAL: 1 entry distances, 2 gathered leaves, 0
    /// the walk before either.
    fn bvh_traversal(&self) -> f64 {
        if self.entry_distances {
            1.0
        } else if self.gathered_leaves {
            2.0
        } else {
            0.0
        }
    }

    /// The pipeline overrides of the trace kernel.
    pub fn overrides(&self) -> [(&'static str, f64); 3] {
        let on = |b: bool| f64::from(u8::from(b));
        [
            ("COHERENT_RAYS", on(self.coherent_rays)),
            ("BVH_TRAVERSAL", self.bvh_traversal()),
            ("DDGI_SKIP_ZERO_WEIGHT", on(self.skip_zero_weights)),
        ]
    }
}

/// The kernels' override defaults: what measured faster on lavapipe.
impl Default for TraceOptions {
    fn default() -> Self {
        Self {
            skip_zero_weights: true,
            flatten_static: true,
            gathered_leaves: true,
            ..Self::PREVIOUS
        }
    }
}

impl VolumeSettings {
    /// The fixed rays each probe traces: `fixed_rays` where relocation or
    /// classification reads them, else 0 (a fixed ray nothing reads would
    /// only take a rotated ray's place in the blend).
    pub fn traced_fixed_rays(&self) -> u32 {
        if self.relocation || self.classification {
            self.fixed_rays
        } else {
            0
        }
    }
}

impl Default for VolumeSettings {
    fn default() -> Self {
        Self {
            rays_per_probe: 256,
            fixed_rays: 32,
            max_distance: None,
            distance_clamp: None,
            ray_encoding: Encoding::F32,
            irradiance_res: 6,
            distance_res: 14,
            irradiance_encoding: Encoding::F32,
            distance_encoding: Encoding::F32,
            hysteresis: 0.97,
            gamma: 5.0,
            distance_exponent: 50.0,
            backface_scale: 0.2,
            bias: Bias::SelfShadow { k: 0.3 },
            adaptive_threshold: 0.25,
            seed: 0xdd91,
            cache_rays: true,
            trace: TraceOptions::default(),
            visibility: true,
            relocation: false,
            classification: false,
            emitters: EmitterMode::Sampled,
            backface_threshold: 0.25,
            min_frontface_distance: None,
            ray_budget: None,
        }
    }
}

/// 224 bytes, as `VolumeParams` in lib/volume.wgsl (a uniform).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct VolumeParams {
    /// Columns of this update's ray rotation, each padded to 16 bytes.
    pub rotation: [[f32; 4]; 3],
    pub origin: [f32; 3],
    pub rays_per_probe: u32,
    pub spacing: [f32; 3],
    pub fixed_rays: u32,
    pub counts: [u32; 3],
    pub max_distance: f32,
    pub irradiance_res: u32,
    pub distance_res: u32,
    pub irradiance_encoding: u32,
    pub distance_encoding: u32,
    pub hysteresis: f32,
    pub gamma: f32,
    pub distance_exponent: f32,
    pub backface_scale: f32,
    pub bias_mode: u32,
    pub self_shadow_bias: f32,
    pub normal_bias: f32,
    pub view_bias: f32,
    pub first_update: u32,
    pub adaptive_threshold: f32,
    pub bounce: u32,
    pub ray_encoding: u32,
    pub distance_clamp: f32,
    pub visibility: u32,
    /// Cascades: cells over which this volume's weight rises from its edge;
    /// 0: weight 1 everywhere.
    pub cascade_band: f32,
    pub backface_threshold: f32,
    /// Scrolling: slot c holds the probe at logical index (c - scroll) mod counts.
    pub scroll: [u32; 3],
    pub min_frontface_distance: f32,
    /// Cells moved at the last scroll (nonzero only in the update after it).
    pub scroll_delta: [i32; 3],
    /// The update's index (mod 2^32): seeds the per-ray random streams.
    pub frame: u32,
    /// Rays per update under an adaptive budget; 0: fixed, rays_per_probe each.
    pub ray_budget: u32,
    pub min_rotated_rays: u32,
    pub age_priority: f32,
    /// Blend windows after which an untouched probe rests on its floor
    /// (`RayBudget::rest_after_windows`), f32::MAX for never: the kernels
    /// may assume no Inf.
    pub rest_after_windows: f32,
}

impl VolumeParams {
    pub fn new(grid: &ProbeGrid, s: &VolumeSettings, rotation: &Mat3) -> Self {
        let (bias_mode, self_shadow_bias, normal_bias, view_bias) = match s.bias {
            Bias::SelfShadow { k } => (0, k, 0.0, 0.0),
            Bias::NormalView { normal, view } => (1, 0.0, normal, view),
        };
        Self {
            rotation: rotation.map(|c| [c[0], c[1], c[2], 0.0]),
            origin: grid.origin,
            rays_per_probe: s.rays_per_probe,
            spacing: grid.spacing,
            fixed_rays: s.traced_fixed_rays(),
            counts: grid.counts,
            max_distance: s.max_distance.unwrap_or(1e30),
            irradiance_res: s.irradiance_res,
            distance_res: s.distance_res,
            irradiance_encoding: encoding_id(s.irradiance_encoding),
            distance_encoding: encoding_id(s.distance_encoding),
            hysteresis: s.hysteresis,
            gamma: s.gamma,
            distance_exponent: s.distance_exponent,
            backface_scale: s.backface_scale,
            bias_mode,
            self_shadow_bias,
            normal_bias,
            view_bias,
            first_update: 1,
            adaptive_threshold: s.adaptive_threshold,
            bounce: 0,
            ray_encoding: encoding_id(s.ray_encoding),
            distance_clamp: s.distance_clamp.unwrap_or(1.5 * grid.cell_diagonal()),
            visibility: u32::from(s.visibility),
            cascade_band: 0.0,
            backface_threshold: s.backface_threshold,
            scroll: [0; 3],
            min_frontface_distance: s
                .min_frontface_distance
                .unwrap_or(0.2 * grid.spacing.iter().fold(f32::INFINITY, |a, b| a.min(*b))),
            scroll_delta: [0; 3],
            frame: 0,
            ray_budget: s.ray_budget.map_or(0, |b| b.total),
            min_rotated_rays: s.ray_budget.map_or(0, |b| b.min_rotated_rays),
            age_priority: s.ray_budget.map_or(0.0, |b| b.age_priority),
            rest_after_windows: s
                .ray_budget
                .map_or(f32::MAX, |b| b.rest_after_windows.min(f32::MAX)),
        }
    }

    pub fn rotation(&self) -> Mat3 {
        self.rotation.map(|c| [c[0], c[1], c[2]])
    }

    pub fn probe_count(&self) -> u32 {
        self.counts.iter().product()
    }

    pub fn ray_encoding(&self) -> Encoding {
        encoding_from_id(self.ray_encoding)
    }

    pub fn irradiance_encoding(&self) -> Encoding {
        encoding_from_id(self.irradiance_encoding)
    }

    pub fn distance_encoding(&self) -> Encoding {
        encoding_from_id(self.distance_encoding)
    }

    /// Atlas width and height in texels for a tile interior of `res`.
    pub fn atlas_size(&self, res: u32) -> (u32, u32) {
        let tile = res + 2;
        (
            tile * self.counts[0] * self.counts[2],
            tile * self.counts[1],
        )
    }

    /// As `volume_probe_logical` in volume.wgsl: the logical grid index of
    /// the probe in storage slot `probe`.
    pub fn probe_logical(&self, probe: u32) -> [u32; 3] {
        let c = self.counts;
        let slot = [probe % c[0], (probe / c[0]) % c[1], probe / (c[0] * c[1])];
        std::array::from_fn(|k| (slot[k] + c[k] - self.scroll[k]) % c[k])
    }

    /// As `volume_probe_slot`: the storage slot of logical index `index`.
    pub fn probe_slot(&self, index: [u32; 3]) -> u32 {
        let c = self.counts;
        let s: [u32; 3] = std::array::from_fn(|k| (index[k] + self.scroll[k]) % c[k]);
        s[0] + c[0] * (s[1] + c[1] * s[2])
    }

    /// As `volume_probe_position`: the grid place of slot `probe`.
    pub fn probe_grid_position(&self, probe: u32) -> [f32; 3] {
        let l = self.probe_logical(probe);
        std::array::from_fn(|k| self.origin[k] + self.spacing[k] * l[k] as f32)
    }

    /// As `volume_probe_restarted`: whether slot `probe` wrapped around in
    /// the scroll just before this update.
    pub fn probe_restarted(&self, probe: u32) -> bool {
        let l = self.probe_logical(probe);
        (0..3).any(|k| {
            let (l, c, d) = (
                l[k] as i64,
                self.counts[k] as i64,
                self.scroll_delta[k] as i64,
            );
            (d > 0 && l >= c - d) || (d < 0 && l < -d)
        })
    }

    /// As `atlas_texel` in volume.wgsl.
    pub fn atlas_texel(&self, probe: u32, res: u32, t: [u32; 2]) -> u32 {
        let c = self.counts;
        let (x, y, z) = (probe % c[0], (probe / c[0]) % c[1], probe / (c[0] * c[1]));
        let tile = res + 2;
        let column = x + c[0] * z;
        let width = tile * c[0] * c[2];
        (y * tile + t[1]) * width + column * tile + t[0]
    }
}

/// The encoding's id in lib/encode.wgsl.
pub fn encoding_id(encoding: Encoding) -> u32 {
    match encoding {
        Encoding::F32 => 0,
        Encoding::F16 => 1,
        Encoding::R11G11B10F => 2,
        Encoding::Rgb9e5 => 3,
    }
}

pub fn encoding_from_id(id: u32) -> Encoding {
    match id {
        0 => Encoding::F32,
        1 => Encoding::F16,
        2 => Encoding::R11G11B10F,
        _ => Encoding::Rgb9e5,
    }
}

/// u32 words per ray in the ray buffer: the radiance, then the distance.
pub fn ray_stride(encoding: Encoding) -> usize {
    encoding.words() + 1
}

/// u32 words per distance texel: (mean, mean square) as f32, or an f16 pair.
pub fn distance_words(encoding: Encoding) -> usize {
    if encoding == Encoding::F32 {
        2
    } else {
        1
    }
}

/// SplitMix64: a tiny, well-mixed generator, so runs are reproducible
/// from a seed without an RNG dependency.
fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The rotation of update `update` for a run seeded with `seed`: uniform
/// over rotations (Shoemake's quaternion from three uniforms).
pub fn ray_rotation(seed: u64, update: u64) -> Mat3 {
    let mut state = seed ^ update.wrapping_mul(0xd1b5_4a32_d192_ed03);
    let mut uniform = || (splitmix(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
    let (u1, u2, u3) = (uniform(), uniform(), uniform());
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let q = [
        a * (tau * u2).sin(),
        a * (tau * u2).cos(),
        b * (tau * u3).sin(),
        b * (tau * u3).cos(),
    ];
    rotation_from_quaternion(q.map(|c| c as f32))
}

/// The rotation matrix (column-major) of a unit quaternion (x, y, z, w).
pub fn rotation_from_quaternion([x, y, z, w]: [f32; 4]) -> Mat3 {
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y + w * z),
            2.0 * (x * z - w * y),
        ],
        [
            2.0 * (x * y - w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z + w * x),
        ],
        [
            2.0 * (x * z + w * y),
            2.0 * (y * z - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_are_orthonormal_reproducible_and_vary() {
        let r = ray_rotation(7, 3);
        assert_eq!(r, ray_rotation(7, 3));
        assert_ne!(r, ray_rotation(7, 4));
        for i in 0..3 {
            for j in 0..3 {
                let d: f32 = (0..3).map(|k| r[i][k] * r[j][k]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn params_match_the_wgsl_layout() {
        assert_eq!(std::mem::size_of::<VolumeParams>(), 224);
    }

    #[test]
    fn atlas_tiles_do_not_overlap() {
        let grid = ProbeGrid {
            origin: [0.0; 3],
            spacing: [1.0; 3],
            counts: [3, 2, 4],
        };
        let p = VolumeParams::new(&grid, &VolumeSettings::default(), &ray_rotation(0, 0));
        let (w, h) = p.atlas_size(6);
        let mut seen = vec![false; (w * h) as usize];
        for probe in 0..p.probe_count() {
            for y in 0..8 {
                for x in 0..8 {
                    let i = p.atlas_texel(probe, 6, [x, y]) as usize;
                    assert!(!seen[i], "texel {i} twice");
                    seen[i] = true;
                }
            }
        }
        assert!(seen.iter().all(|s| *s));
    }
}
