//! Per-probe variability: the running statistics blend_irradiance keeps of
//! each probe's fresh mean luminance (kernels/blend.wgsl binding 19,
//! `update_variability`), read back for adaptive ray budgets and reports.

use super::{ProbeVolume, VolumeError};
use crate::backend::Backend;
use crate::reference::budget::coefficient_of_variation;

/// One probe's statistics over its updates since it last started over,
/// each update weighted by the volume's hysteresis as the maps are.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProbeVariability {
    /// Mean luminance (W/m^2, Rec. 709 weights) of the fresh irradiance.
    pub mean: f32,
    pub variance: f32,
    /// sqrt(variance) / mean; 0 for a dark probe (what the allocation
    /// weighs, computed the same way).
    pub coefficient_of_variation: f32,
    /// Updates folded in since the statistics (re)started: with the probe,
    /// or at an event near it; 0: none yet (an inactive probe, or one no
    /// ray has reached).
    pub updates: u32,
    /// Updates since the probe's irradiance (re)started: with the probe,
    /// or at a switched light's event; under a budget its warm-up reads it.
    pub irradiance_updates: u32,
}

impl<B: Backend> ProbeVolume<B> {
    /// Every probe's variability, in probe order.
    pub fn variability(&self, backend: &B) -> Result<Vec<ProbeVariability>, VolumeError> {
        let bytes = backend.read_buffer(&self.variability)?;
        let words: Vec<f32> = bytemuck::pod_collect_to_vec(&bytes);
        Ok(words
            .chunks_exact(4)
            .map(|v| ProbeVariability {
                mean: v[0],
                variance: v[1],
                coefficient_of_variation: coefficient_of_variation(v[0], v[1]),
                updates: v[3] as u32,
                irradiance_updates: v[2] as u32,
            })
            .collect())
    }
}
