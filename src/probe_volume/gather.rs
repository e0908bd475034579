//! The gather kernel's buffers: validated points in, irradiance out, each
//! point starting with its whole weight unassigned (see lib/irradiance.wgsl
//! ddgi_cascade_weight).

use super::{upload, VolumeError};
use crate::backend::{Backend, BufferKind};

/// The gather kernel's input (validated points) and its output, every
/// point starting with nothing gathered and its whole weight unassigned.
pub(crate) fn gather_buffers<B: Backend>(
    backend: &B,
    points: &[([f32; 3], [f32; 3], [f32; 3])],
) -> Result<(B::Buffer, B::Buffer), VolumeError> {
    // The shader stays finite for a zero normal; the host refuses one.
    for (index, (p, n, v)) in points.iter().enumerate() {
        let length = |x: &[f32; 3]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        for (what, value, unit) in [
            ("position", p, false),
            ("normal", n, true),
            ("view direction", v, true),
        ] {
            let finite = value.iter().all(|c| c.is_finite());
            if !finite || (unit && (length(value) - 1.0).abs() > 1e-3) {
                let unit = if unit { " and of unit length" } else { "" };
                return Err(VolumeError::BadPoint {
                    index,
                    what,
                    value: *value,
                    unit,
                });
            }
        }
    }
    let mut bytes = Vec::with_capacity(48 * points.len());
    for (p, n, v) in points {
        for x in [p, n, v] {
            for c in x.iter().chain(&[0.0]) {
                bytes.extend_from_slice(&c.to_le_bytes());
            }
        }
    }
    let input = upload(backend, "gather points", &bytes, BufferKind::Storage)?;
    let start: Vec<f32> = points.iter().flat_map(|_| [0.0, 0.0, 0.0, 1.0]).collect();
    let output = upload(
        backend,
        "gather output",
        bytemuck::cast_slice(&start),
        BufferKind::Storage,
    )?;
    Ok((input, output))
}

/// The irradiance the gather passes wrote, per point.
pub(crate) fn read_gathered<B: Backend>(
    backend: &B,
    output: &B::Buffer,
) -> Result<Vec<[f32; 3]>, VolumeError> {
    let words: Vec<f32> = backend
        .read_buffer(output)?
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    Ok(words.chunks_exact(4).map(|c| [c[0], c[1], c[2]]).collect())
}
