//! The twins' math: the library's vector algebra (crate::math) and the
//! WGSL built-ins the twins spell out, each declared once.

pub use crate::math::{cross, dot, sub, Mat3, V3};

/// WGSL `mix`.
pub fn mix(a: f32, b: f32, t: f32) -> f32 {
    a * (1.0 - t) + b * t
}

/// WGSL `normalize`, as the kernels compute it: each component over the length.
pub fn normalize(v: V3) -> V3 {
    let len = dot(v, v).sqrt();
    v.map(|c| c / len)
}
