//! Twin of kernels/gather.wgsl: the sampling function (reference::irradiance)
//! at each point, over nested cascades.

use super::irradiance::{cascade_weight, irradiance, Maps};
use super::math::V3;

/// Twin of the gather kernel's passes over nested cascades, finest first:
/// each adds its weight's share of what the finer ones left.
pub fn cascade_irradiance(cascades: &[Maps], p: V3, n: V3, v: V3) -> V3 {
    let (mut sum, mut left) = ([0.0f32; 3], 1.0f32);
    for maps in cascades {
        let share = left * cascade_weight(maps.params, p);
        if share > 0.0 {
            let e = irradiance(maps, p, n, v);
            sum = std::array::from_fn(|c| sum[c] + share * e[c]);
            left -= share;
        }
    }
    sum
}
