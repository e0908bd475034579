//! Small vector algebra shared by the library and the CPU twins, declared
//! once. Plain f32 arithmetic in a fixed order: the twins depend on it
//! matching the kernels operation for operation.

pub type V3 = [f32; 3];

/// A rotation, rows first, as `mat3x3f` uploads.
pub type Mat3 = [[f32; 3]; 3];

#[inline]
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub fn dot(a: V3, b: V3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
