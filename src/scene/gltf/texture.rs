//! Texture averages: one linear-space mean per image.

use super::resources::{BudgetKind, Spent};
use super::GltfError;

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

/// Decode a PNG or JPEG (by mime type, else by its signature) and average
/// it, sRGB decoded (as baseColor and emissive are; float images are
/// linear). The texels are charged to the budget before decoding, from
/// the size the image's header declares, and the decoder is held to that
/// size. Ok(Err(why)) for an image that cannot be used (a warning).
pub(super) fn decode_mean(
    bytes: &[u8],
    mime: Option<&str>,
    spent: &mut Spent,
) -> Result<Result<[f32; 3], String>, GltfError> {
    use image::{ImageFormat, ImageReader};
    use std::io::Cursor;
    let format = match mime {
        Some("image/png") => Some(ImageFormat::Png),
        Some("image/jpeg") => Some(ImageFormat::Jpeg),
        _ => match image::guess_format(bytes) {
            Ok(f @ (ImageFormat::Png | ImageFormat::Jpeg)) => Some(f),
            _ => None,
        },
    };
    let Some(format) = format else {
        return Ok(Err("neither PNG nor JPEG".into()));
    };
    let reader = || ImageReader::with_format(Cursor::new(bytes), format);
    let (width, height) = match reader().into_dimensions() {
        Ok(size) => size,
        Err(e) => return Ok(Err(e.to_string())),
    };
    let texels = u64::from(width) * u64::from(height);
    spent.charge(BudgetKind::ImagePixels, texels)?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(width);
    limits.max_image_height = Some(height);
    // The widest decoded texel is RGBA f32 (16 bytes); 1 MiB of slack.
    limits.max_alloc = Some(texels.saturating_mul(16).saturating_add(1 << 20));
    let mut reader = reader();
    reader.limits(limits);
    let decoded = match reader.decode() {
        Ok(decoded) => decoded,
        Err(e) => return Ok(Err(e.to_string())),
    };
    Ok(linear_mean(&decoded).ok_or_else(|| "it has no texels".into()))
}

/// One average per decoded image.
fn linear_mean(image: &image::DynamicImage) -> Option<[f32; 3]> {
    let color = image.color();
    let channels = usize::from(color.channel_count());
    let size = usize::from(color.bytes_per_pixel()) / channels.max(1);
    let decode = |b: &[u8]| match *b {
        [v] => srgb_to_linear(f32::from(v) / 255.0),
        [a, b] => srgb_to_linear(f32::from(u16::from_ne_bytes([a, b])) / 65535.0),
        [a, b, c, d] => f32::from_ne_bytes([a, b, c, d]), // float images are linear
        _ => 0.0,
    };
    mean_of(image.as_bytes(), channels, size, &decode)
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
