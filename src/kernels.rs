//! The WGSL sources under `kernels/`, embedded so that the library needs no
//! file system at run time, and the list of kernels (file, entry point).

/// Embeds `kernels/<path>` for each path given.
macro_rules! embed {
    ($($path:literal),* $(,)?) => {
        &[$(($path, include_str!(concat!("../kernels/", $path)))),*]
    };
}

/// Every WGSL file under `kernels/`, by its path relative to that folder.
pub const SOURCES: &[(&str, &str)] = embed![
    "lib/float.wgsl",
    "lib/octahedral.wgsl",
    "lib/sfib.wgsl",
    "lib/encode.wgsl",
    "lib/bvh.wgsl",
    "lib/shade.wgsl",
    "lib/volume.wgsl",
    "lib/irradiance.wgsl",
    "trace.wgsl",
    "blend.wgsl",
    "gather.wgsl",
    "camera.wgsl",
    "probes.wgsl",
    "conform/octahedral.wgsl",
    "conform/sfib.wgsl",
    "conform/encode.wgsl",
    "conform/bvh.wgsl",
];

/// One compute entry point of one file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct KernelId {
    pub file: &'static str,
    pub entry: &'static str,
}

impl KernelId {
    pub const fn new(file: &'static str, entry: &'static str) -> Self {
        Self { file, entry }
    }

    /// `conform/octahedral.wgsl` + `encode` -> `conform/octahedral/encode`,
    /// the stem that translated outputs are written under.
    pub fn stem(&self) -> String {
        format!("{}/{}", self.file.trim_end_matches(".wgsl"), self.entry)
    }
}

impl std::fmt::Display for KernelId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.stem())
    }
}

pub const OCT_ENCODE: KernelId = KernelId::new("conform/octahedral.wgsl", "encode");
pub const OCT_DECODE: KernelId = KernelId::new("conform/octahedral.wgsl", "decode");
pub const OCT_TEXEL_DIRECTION: KernelId =
    KernelId::new("conform/octahedral.wgsl", "texel_direction");
pub const SFIB_PROBE_RAYS: KernelId = KernelId::new("conform/sfib.wgsl", "probe_rays");
pub const ENCODE_F32: KernelId = KernelId::new("conform/encode.wgsl", "f32_roundtrip");
pub const ENCODE_F16: KernelId = KernelId::new("conform/encode.wgsl", "f16_roundtrip");
pub const ENCODE_R11G11B10F: KernelId =
    KernelId::new("conform/encode.wgsl", "r11g11b10f_roundtrip");
pub const ENCODE_RGB9E5: KernelId = KernelId::new("conform/encode.wgsl", "rgb9e5_roundtrip");
pub const BVH_CLOSEST_HIT: KernelId = KernelId::new("conform/bvh.wgsl", "closest_hit");
pub const BVH_ANY_HIT: KernelId = KernelId::new("conform/bvh.wgsl", "any_hit");
pub const TRACE: KernelId = KernelId::new("trace.wgsl", "main");
pub const BLEND_IRRADIANCE: KernelId = KernelId::new("blend.wgsl", "blend_irradiance");
pub const BLEND_DISTANCE: KernelId = KernelId::new("blend.wgsl", "blend_distance");
pub const GATHER: KernelId = KernelId::new("gather.wgsl", "main");
pub const CAMERA: KernelId = KernelId::new("camera.wgsl", "main");
pub const RELOCATE: KernelId = KernelId::new("probes.wgsl", "relocate");
pub const CLASSIFY: KernelId = KernelId::new("probes.wgsl", "classify");

/// Every kernel the toolchain translates and `kernels/out/` holds.
pub const ALL: &[KernelId] = &[
    OCT_ENCODE,
    OCT_DECODE,
    OCT_TEXEL_DIRECTION,
    SFIB_PROBE_RAYS,
    ENCODE_F32,
    ENCODE_F16,
    ENCODE_R11G11B10F,
    ENCODE_RGB9E5,
    BVH_CLOSEST_HIT,
    BVH_ANY_HIT,
    TRACE,
    BLEND_IRRADIANCE,
    BLEND_DISTANCE,
    GATHER,
    CAMERA,
    RELOCATE,
    CLASSIFY,
];

/// The embedded text of `kernels/<path>`.
pub fn source(path: &str) -> Option<&'static str> {
    SOURCES
        .iter()
        .find(|(p, _)| *p == path)
        .map(|(_, text)| *text)
}
