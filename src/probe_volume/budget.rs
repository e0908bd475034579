//! Adaptive ray budgets on the host: the ray buffer's size, the allocation
//! pass (kernels/budget.wgsl) and what a caller reads or sets.

use super::{ProbeVolume, VolumeError};
use crate::backend::{Backend, Pass};
use crate::reference::budget::ray_header_words;
use crate::volume::{ray_stride, ProbeGrid, VolumeParams, VolumeSettings};

/// The ray buffer's words: every probe's full rays, or under a budget the
/// header and the budget's slots.
pub(super) fn ray_buffer_words(grid: &ProbeGrid, s: &VolumeSettings) -> u64 {
    let stride = ray_stride(s.ray_encoding) as u64;
    let probes = u64::from(grid.probe_count());
    match s.ray_budget {
        None => probes * u64::from(s.rays_per_probe) * stride,
        Some(b) => 2 * (probes + 1) + u64::from(b.total) * stride,
    }
}

/// Threads the trace dispatches: one per ray slot (validate keeps the
/// budget at most probes x rays per probe).
pub(super) fn trace_threads(params: &VolumeParams) -> u32 {
    if params.ray_budget == 0 {
        params.probe_count() * params.rays_per_probe
    } else {
        params.ray_budget
    }
}

impl<B: Backend> ProbeVolume<B> {
    /// The allocation pass, first in an update under a budget.
    pub(super) fn allocate_pass(&self) -> Option<Pass<'_, B>> {
        let kernel = self.allocate.as_ref()?;
        Some(Pass {
            kernel: &kernel.pipeline,
            bindings: vec![
                (1, &self.rays),
                (14, &self.params_buffer),
                (17, &self.probes),
                (19, &self.variability),
                (20, &self.importance),
            ],
            workgroups: [1, 1, 1],
        })
    }

    /// Each probe's factor in the ray budget from the next update on (view
    /// distance, frustum): finite and >= 0, one per probe in probe order.
    /// Without a budget it is stored and unread.
    pub fn set_importance(&mut self, backend: &B, importance: &[f32]) -> Result<(), VolumeError> {
        let probes = self.grid.probe_count() as usize;
        if importance.len() != probes {
            return Err(VolumeError::SceneShape {
                what: "probe importance",
                built: probes,
                given: importance.len(),
            });
        }
        if let Some(bad) = importance
            .iter()
            .position(|v| !(v.is_finite() && *v >= 0.0))
        {
            return Err(VolumeError::Setting {
                what: "probe importance",
                value: importance[bad],
                rule: "each must be finite and >= 0",
            });
        }
        backend.write_buffer(&self.importance, bytemuck::cast_slice(importance))?;
        Ok(())
    }

    /// The rays each probe traced in the last update, in probe order:
    /// rays_per_probe each under a fixed budget (inactive probes trace
    /// only their fixed rays either way).
    pub fn ray_counts(&self, backend: &B) -> Result<Vec<u32>, VolumeError> {
        let probes = self.grid.probe_count() as usize;
        if self.params.ray_budget == 0 {
            return Ok(vec![self.params.rays_per_probe; probes]);
        }
        let bytes = backend.read_buffer(&self.rays)?;
        let header: Vec<u32> =
            bytemuck::pod_collect_to_vec(&bytes[..4 * ray_header_words(&self.params)]);
        Ok(header.chunks_exact(2).take(probes).map(|c| c[1]).collect())
    }
}
