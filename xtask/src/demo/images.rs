//! The demo's pictures: radiance with what each pixel shows, their PNGs,
//! difference images, and the numbers read off them.

use anyhow::Context as _;
use ddgi::probe_volume::Image;
use ddgi::reference::camera::PROBE_SPHERE;
use std::path::Path;

pub struct Picture {
    pub width: u32,
    pub height: u32,
    pub radiance: Vec<[f32; 3]>,
    /// The triangle each pixel shows (u32::MAX: sky; PROBE_SPHERE).
    pub ids: Vec<u32>,
    pub rgba8: Vec<u32>,
    /// World x of each pixel's visible point (NaN where none); only the
    /// CPU-traced truth fills it, and the others share its rays.
    pub hit_x: Vec<f32>,
    /// Whether each pixel shows an emitter's front; only the truth fills
    /// it. Every picture shows the same emission there, and a lamp's few
    /// pixels, tens of times brighter than the walls, would otherwise hold
    /// most of the error's denominator.
    pub emits: Vec<bool>,
}

impl Picture {
    pub fn from_image(image: &Image) -> Self {
        Self {
            width: image.width,
            height: image.height,
            radiance: image.hdr.iter().map(|p| [p[0], p[1], p[2]]).collect(),
            ids: image.hdr.iter().map(|p| p[3].to_bits()).collect(),
            rgba8: image.rgba8.clone(),
            hit_x: Vec::new(),
            emits: Vec::new(),
        }
    }

    /// sqrt(sum |L - T|^2 / sum |T|^2) over the pixels where both show the
    /// same surface (edge ties and probe spheres left out) and it does not
    /// emit.
    pub fn relative_rmse(&self, truth: &Picture) -> f64 {
        let (mut num, mut den) = (0.0f64, 0.0f64);
        for i in 0..self.radiance.len().min(truth.radiance.len()) {
            if self.ids[i] != truth.ids[i]
                || self.ids[i] == PROBE_SPHERE
                || truth.emits.get(i) == Some(&true)
            {
                continue;
            }
            for c in 0..3 {
                let (l, t) = (
                    f64::from(self.radiance[i][c]),
                    f64::from(truth.radiance[i][c]),
                );
                num += (l - t) * (l - t);
                den += t * t;
            }
        }
        (num / den.max(f64::MIN_POSITIVE)).sqrt()
    }

    /// The share of the pixels where `truth` shows a surface that show the
    /// same triangle here: near 1 (edges differ) when both number the
    /// triangles alike, as the errors above need.
    pub fn same_surfaces(&self, truth: &Picture) -> f64 {
        let shown = truth.ids.iter().filter(|&&id| id != u32::MAX).count();
        let same = self
            .ids
            .iter()
            .zip(&truth.ids)
            .filter(|(a, b)| a == b && **b != u32::MAX)
            .count();
        same as f64 / shown.max(1) as f64
    }

    /// Mean radiance of the pixels showing x > split over those showing
    /// x < split (positions from `reference`, which traced the same rays).
    pub fn leak_ratio_with(&self, reference: &Picture, split: f32) -> f64 {
        let (mut closed, mut lit) = ((0.0f64, 0usize), (0.0f64, 0usize));
        for (i, x) in reference.hit_x.iter().enumerate() {
            if x.is_nan() || self.ids.get(i) != reference.ids.get(i) {
                continue;
            }
            let l = self.radiance[i].iter().map(|&c| f64::from(c)).sum::<f64>() / 3.0;
            let side = if *x > split { &mut closed } else { &mut lit };
            side.0 += l;
            side.1 += 1;
        }
        (closed.0 / closed.1.max(1) as f64) / (lit.0 / lit.1.max(1) as f64)
    }
}

/// |picture - truth| per pixel (channel mean), white at the truth's 99th
/// percentile of brightness.
pub fn difference(picture: &Picture, truth: &Picture) -> Picture {
    let mean = |l: &[f32; 3]| (l[0] + l[1] + l[2]) / 3.0;
    let mut levels: Vec<f32> = truth.radiance.iter().map(mean).collect();
    levels.sort_by(f32::total_cmp);
    let white = levels
        .get(levels.len() * 99 / 100)
        .copied()
        .unwrap_or(1.0)
        .max(1e-6);
    let radiance: Vec<[f32; 3]> = picture
        .radiance
        .iter()
        .zip(&truth.radiance)
        .map(|(a, b)| [(mean(a) - mean(b)).abs(); 3])
        .collect();
    let rgba8 = radiance
        .iter()
        .map(|d| {
            let v = ((d[0] / white).clamp(0.0, 1.0) * 255.0 + 0.5) as u32;
            v | (v << 8) | (v << 16) | (255 << 24)
        })
        .collect();
    Picture {
        width: picture.width,
        height: picture.height,
        radiance,
        ids: picture.ids.clone(),
        rgba8,
        hit_x: Vec::new(),
        emits: Vec::new(),
    }
}

/// Pictures of one height placed left to right (for the README's picture).
pub fn side_by_side(pictures: &[&Picture]) -> Picture {
    let height = pictures.iter().map(|p| p.height).max().unwrap_or(0);
    let width: u32 = pictures.iter().map(|p| p.width).sum();
    let mut rgba8 = vec![255u32 << 24; (width * height) as usize];
    let mut left = 0;
    for p in pictures {
        for y in 0..p.height {
            for x in 0..p.width {
                rgba8[(y * width + left + x) as usize] = p.rgba8[(y * p.width + x) as usize];
            }
        }
        left += p.width;
    }
    Picture {
        width,
        height,
        radiance: Vec::new(),
        ids: Vec::new(),
        rgba8,
        hit_x: Vec::new(),
        emits: Vec::new(),
    }
}

pub fn write_png(path: &Path, picture: &Picture) -> anyhow::Result<()> {
    let bytes: Vec<u8> = picture.rgba8.iter().flat_map(|p| p.to_le_bytes()).collect();
    let image = image::RgbaImage::from_raw(picture.width, picture.height, bytes)
        .context("picture size does not match its pixels")?;
    image
        .save(path)
        .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn picture(radiance: &[f32], ids: &[u32]) -> Picture {
        Picture {
            width: radiance.len() as u32,
            height: 1,
            radiance: radiance.iter().map(|&l| [l; 3]).collect(),
            ids: ids.to_vec(),
            rgba8: Vec::new(),
            hit_x: Vec::new(),
            emits: Vec::new(),
        }
    }

    /// A lamp pixel 50x the wall's, shown alike by both, would swamp the
    /// denominator: left out, the wall's 10% error reads 10%; a pixel on
    /// another triangle is left out too.
    #[test]
    fn the_error_leaves_out_emitters_and_other_surfaces() {
        let mut truth = picture(&[50.0, 1.0, 1.0], &[0, 1, 2]);
        let shot = picture(&[50.0, 1.1, 9.0], &[0, 1, 3]);
        let with_lamp = shot.relative_rmse(&truth);
        assert!((with_lamp - 0.1 / (2500.0f64 + 1.0).sqrt()).abs() < 1e-6);
        truth.emits = vec![true, false, false];
        assert!((shot.relative_rmse(&truth) - 0.1).abs() < 1e-6);
        assert!((shot.same_surfaces(&truth) - 2.0 / 3.0).abs() < 1e-12);
        let sky = picture(&[0.0, 1.0, 1.0], &[u32::MAX, 1, 2]);
        assert!((picture(&[0.0, 1.0, 1.0], &[7, 1, 2]).same_surfaces(&sky) - 1.0).abs() < 1e-12);
    }
}
