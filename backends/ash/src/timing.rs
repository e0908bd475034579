//! Timestamp queries, one pair bracketing each timed pass, and the host
//! time of the last run.

use crate::context::Context;
use crate::conversions::api;
use crate::AshBackend;
use ash::vk;
use ddgi::backend::BackendError;

impl Context {
    /// Each pass's device nanoseconds from its two timestamps in `queries`.
    pub fn read_timestamps(
        &self,
        queries: vk::QueryPool,
        passes: usize,
    ) -> Result<Vec<Option<f64>>, BackendError> {
        let mut ticks = vec![0u64; 2 * passes];
        // SAFETY: the submission that wrote these queries has completed.
        unsafe {
            self.device.get_query_pool_results(
                queries,
                0,
                &mut ticks,
                vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
            )
        }
        .map_err(api("timestamps"))?;
        let bits = self.timestamp_valid_bits;
        let mask = if bits >= 64 {
            u64::MAX
        } else {
            (1u64 << bits) - 1
        };
        let period = f64::from(self.properties.limits.timestamp_period);
        Ok(ticks
            .chunks_exact(2)
            .map(|t| Some(((t[1] & mask).wrapping_sub(t[0] & mask) & mask) as f64 * period))
            .collect())
    }
}

impl AshBackend {
    /// Record the host time from `started` to the last submission as the
    /// last run's.
    pub(crate) fn record_host_ns(&self, started: std::time::Instant) {
        let submitted = self.context.submitted_at.lock().ok().and_then(|at| *at);
        if let (Ok(mut host), Some(at)) = (self.last_host_ns.lock(), submitted) {
            *host = at
                .checked_duration_since(started)
                .map(|d| d.as_secs_f64() * 1e9);
        }
    }

    /// [`ddgi::backend::Backend::last_host_ns`].
    pub(crate) fn host_ns(&self) -> Option<f64> {
        let ns = *self.last_host_ns.lock().ok()?;
        ns
    }
}
