//! What an update reports of its device time, pass by pass.

/// Timings of one update, in device nanoseconds where the backend has them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UpdateTimings {
    /// The adaptive budget's allocation (zero under a fixed budget).
    pub budget_ns: Option<f64>,
    pub trace_ns: Option<f64>,
    /// Relocation and classification together (zero when both are off).
    pub probes_ns: Option<f64>,
    pub blend_irradiance_ns: Option<f64>,
    pub blend_distance_ns: Option<f64>,
}

impl UpdateTimings {
    /// The whole update's device time, when every pass has one.
    pub fn total_ns(&self) -> Option<f64> {
        Some(
            self.budget_ns?
                + self.trace_ns?
                + self.probes_ns?
                + self.blend_irradiance_ns?
                + self.blend_distance_ns?,
        )
    }
}
