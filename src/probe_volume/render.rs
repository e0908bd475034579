//! The camera kernel over a volume's scene and maps: what the demo and an
//! engine's debug view draw. Kernel: kernels/camera.wgsl.

use super::{Kernel, ProbeVolume, VolumeError};
use crate::backend::{groups_2d, Backend, BufferKind, Pass};
use crate::camera::CameraParams;
use crate::kernels;

/// One rendered image.
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// Per pixel: linear radiance, and in `w` the bits of what the pixel
    /// shows (a triangle index, u32::MAX for the sky, u32::MAX - 1 for a
    /// probe sphere).
    pub hdr: Vec<[f32; 4]>,
    /// Per pixel: tone-mapped sRGB, RGBA8.
    pub rgba8: Vec<u32>,
    /// Device nanoseconds of the camera kernel, where timestamps exist.
    pub device_ns: Option<f64>,
}

impl<B: Backend> ProbeVolume<B> {
    /// Render `camera` through the volume's scene, shading with its maps
    /// (the camera's mode says whether they are used). The camera kernel
    /// is compiled on first use.
    pub fn render(&mut self, backend: &B, camera: &CameraParams) -> Result<Image, VolumeError> {
        let pixels = camera.pixel_count() as u64;
        if pixels == 0 {
            return Err(VolumeError::Setting {
                what: "camera pixels",
                value: 0.0,
                rule: "an image needs at least one pixel",
            });
        }
        if self.camera.is_none() {
            self.camera = Some(Kernel::new(backend, kernels::camera::main, &[], &|_| {
                Ok(())
            })?);
        }
        let kernel = self.camera.as_ref().ok_or(VolumeError::Setting {
            what: "camera kernel",
            value: 0.0,
            rule: "was just built",
        })?;
        let output = |what, bytes| super::storage_buffer(backend, what, bytes);
        // Five words a pixel: radiance, hit id, RGBA8 (kernels/camera.wgsl).
        let out = output("camera pixels", 20 * pixels)?;
        let uniform = backend.create_buffer("camera", 96, BufferKind::Uniform)?;
        backend.write_buffer(&uniform, bytemuck::bytes_of(camera))?;
        let mut bindings = self.scene_bindings();
        bindings.extend([
            (0, &out),
            (2, &uniform),
            (14, &self.params_buffer),
            (15, &self.irradiance),
            (16, &self.distance),
            (17, &self.probes),
        ]);
        let groups = (pixels as u32).div_ceil(kernel.compiled.workgroup_size[0]);
        let pass = Pass {
            kernel: &kernel.pipeline,
            bindings,
            workgroups: groups_2d(groups),
            indirect: None,
        };
        let device_ns = backend.run(&[pass])?.first().copied().flatten();
        let words: Vec<u32> = bytemuck::pod_collect_to_vec(&backend.read_buffer(&out)?);
        let pixel = words.chunks_exact(5);
        Ok(Image {
            width: camera.width,
            height: camera.height,
            hdr: pixel
                .clone()
                .map(|c| [0, 1, 2, 3].map(|k| f32::from_bits(c[k])))
                .collect(),
            rgba8: pixel.map(|c| c[4]).collect(),
            device_ns,
        })
    }
}
