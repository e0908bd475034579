//! The texel encodings a volume's maps and ray buffer may use. Their bits
//! are defined by kernels/lib/encode.wgsl (twin: reference::encode, which
//! adds `Encoding::encode` and `decode`).

/// Largest finite f16.
pub const F16_MAX: f32 = 65504.0;

/// A texel encoding of an RGB triple.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Encoding {
    F32,
    F16,
    R11G11B10F,
    Rgb9e5,
}

impl Encoding {
    pub const ALL: [Encoding; 4] = [Self::F32, Self::F16, Self::R11G11B10F, Self::Rgb9e5];

    /// u32 words per texel.
    pub fn words(self) -> usize {
        match self {
            Self::F32 => 3,
            Self::F16 => 2,
            Self::R11G11B10F | Self::Rgb9e5 => 1,
        }
    }

    /// Largest finite value of each channel.
    pub fn max_values(self) -> [f32; 3] {
        match self {
            Self::F32 => [f32::MAX; 3],
            Self::F16 => [F16_MAX; 3],
            // 6-bit mantissas for red and green, 5 bits for blue.
            Self::R11G11B10F => [65024.0, 65024.0, 64512.0],
            Self::Rgb9e5 => [65408.0; 3],
        }
    }
}
