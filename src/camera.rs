//! Host side of kernels/camera.wgsl: a pinhole camera and what to shade
//! with, in the uniform layout the kernel reads (binding 2).

use crate::math::cross;
use bytemuck::{Pod, Zeroable};

/// What a visible surface's indirect light is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Indirect {
    /// Direct light only.
    None,
    /// A constant irradiance (W/m^2) everywhere: the flat ambient term.
    Flat([f32; 3]),
    /// The probe volume's irradiance (bindings 14..17).
    Probes,
}

/// 96 bytes, as `Camera` in camera.wgsl (a uniform).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct CameraParams {
    pub origin: [f32; 3],
    pub width: u32,
    pub right: [f32; 3],
    pub height: u32,
    pub up: [f32; 3],
    pub mode: u32,
    pub forward: [f32; 3],
    pub exposure: f32,
    pub ambient: [f32; 3],
    pub probe_radius: f32,
    pub clip_normal: [f32; 3],
    pub clip_offset: f32,
}

fn normalize(v: [f32; 3]) -> [f32; 3] {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / len)
}

impl CameraParams {
    /// A camera at `eye` looking at `target`, `up` roughly up, with a
    /// vertical field of view of `fov_degrees`, for a `width` x `height`
    /// image. None when the view is degenerate (eye == target, up along
    /// the view, an empty image or a field of view outside (0, 180)).
    pub fn look_at(
        eye: [f32; 3],
        target: [f32; 3],
        up: [f32; 3],
        fov_degrees: f32,
        width: u32,
        height: u32,
    ) -> Option<Self> {
        let forward = normalize(std::array::from_fn(|k| target[k] - eye[k]));
        let right = normalize(cross(forward, up));
        let ok = forward.iter().chain(&right).all(|c| c.is_finite())
            && width > 0
            && height > 0
            && fov_degrees > 0.0
            && fov_degrees < 180.0;
        if !ok {
            return None;
        }
        let true_up = cross(right, forward);
        let half = (0.5 * fov_degrees.to_radians()).tan();
        let aspect = width as f32 / height as f32;
        Some(Self {
            origin: eye,
            width,
            right: right.map(|c| c * half * aspect),
            height,
            up: true_up.map(|c| c * half),
            mode: 0,
            forward,
            exposure: 1.0,
            ..Default::default()
        })
    }

    pub fn with_indirect(mut self, indirect: Indirect) -> Self {
        (self.mode, self.ambient) = match indirect {
            Indirect::None => (0, [0.0; 3]),
            Indirect::Flat(e) => (1, e),
            Indirect::Probes => (2, [0.0; 3]),
        };
        self
    }

    /// Rays start where they enter dot(normal, x) <= offset.
    pub fn with_clip(mut self, normal: [f32; 3], offset: f32) -> Self {
        self.clip_normal = normal;
        self.clip_offset = offset;
        self
    }

    pub fn pixel_count(&self) -> usize {
        self.width as usize * self.height as usize
    }
}
