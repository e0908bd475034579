//! Texture averages: one linear-space mean per image.

/// sRGB transfer function, decoded.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Mean linear RGB of sRGB-encoded 8-bit texels with `channels` channels
/// (1: grey, 2: grey + alpha, 3: RGB, 4: RGBA; alpha is ignored).
pub fn srgb8_mean(texels: &[u8], channels: usize) -> Option<[f32; 3]> {
    mean_of(texels, channels, 1, &|b| {
        srgb_to_linear(f32::from(b[0]) / 255.0)
    })
}

/// One average per image, sRGB decoded (as baseColor and emissive are).
pub(super) fn linear_mean(data: &gltf::image::Data) -> Option<[f32; 3]> {
    use gltf::image::Format as F;
    let (channels, size) = match data.format {
        F::R8 => (1, 1),
        F::R8G8 => (2, 1),
        F::R8G8B8 => (3, 1),
        F::R8G8B8A8 => (4, 1),
        F::R16 => (1, 2),
        F::R16G16 => (2, 2),
        F::R16G16B16 => (3, 2),
        F::R16G16B16A16 => (4, 2),
        F::R32G32B32FLOAT => (3, 4),
        F::R32G32B32A32FLOAT => (4, 4),
    };
    let decode = |b: &[u8]| match *b {
        [v] => srgb_to_linear(f32::from(v) / 255.0),
        [a, b] => srgb_to_linear(f32::from(u16::from_ne_bytes([a, b])) / 65535.0),
        [a, b, c, d] => f32::from_ne_bytes([a, b, c, d]), // float images are linear
        _ => 0.0,
    };
    mean_of(&data.pixels, channels, size, &decode)
}

pub(super) fn mean_of(
    px: &[u8],
    channels: usize,
    size: usize,
    linear: &dyn Fn(&[u8]) -> f32,
) -> Option<[f32; 3]> {
    let texel = channels * size;
    if texel == 0 || px.len() < texel {
        return None;
    }
    let mut sum = [0.0f64; 3];
    let mut n = 0u64;
    for t in px.chunks_exact(texel) {
        let c = |k: usize| f64::from(linear(&t[k * size..(k + 1) * size]));
        let rgb = if channels < 3 {
            [c(0); 3]
        } else {
            [c(0), c(1), c(2)]
        };
        for k in 0..3 {
            sum[k] += rgb[k];
        }
        n += 1;
    }
    Some(sum.map(|s| (s / n as f64) as f32))
}
