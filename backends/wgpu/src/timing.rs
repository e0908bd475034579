//! Timestamp queries, one pair bracketing each timed pass, and the host
//! time of the last run.

use crate::WgpuBackend;
use ddgi::backend::BackendError;

impl WgpuBackend {
    /// Whether a run of `passes` passes is timed.
    pub(crate) fn timed(&self, passes: usize) -> bool {
        // A query set holds at most QUERY_SET_MAX_QUERIES timestamps: longer
        // runs go untimed rather than failing.
        self.info.timestamps
            && passes != 0
            && 2 * passes as u64 <= u64::from(wgpu::QUERY_SET_MAX_QUERIES)
    }

    /// A query set of `count` timestamps.
    pub(crate) fn query_set(&self, count: u32) -> wgpu::QuerySet {
        self.device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("ddgi timestamps"),
            ty: wgpu::QueryType::Timestamp,
            count,
        })
    }

    /// Resolve the `count` timestamps of `query_set` into a new buffer of
    /// `size` bytes, in `encoder`.
    pub(crate) fn resolve_queries(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        query_set: &wgpu::QuerySet,
        count: u32,
        size: u64,
    ) -> wgpu::Buffer {
        let resolve = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ddgi timestamp resolve"),
            size,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        encoder.resolve_query_set(query_set, 0..count, &resolve, 0);
        resolve
    }

    /// Each pass's device nanoseconds from its two resolved timestamps.
    pub(crate) fn read_timestamps(
        &self,
        resolve: &wgpu::Buffer,
        size: u64,
    ) -> Result<Vec<Option<f64>>, BackendError> {
        let ticks: Vec<u64> = self
            .read_raw(resolve, size)?
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().unwrap_or_default()))
            .collect();
        let period = f64::from(self.queue.get_timestamp_period());
        Ok(ticks
            .chunks_exact(2)
            .map(|t| Some(t[1].saturating_sub(t[0]) as f64 * period))
            .collect())
    }

    /// Record the host time from `started` to now as the last run's.
    pub(crate) fn store_host_ns(&self, started: std::time::Instant) {
        let host_ns = started.elapsed().as_secs_f64() * 1e9;
        self.last_host_ns
            .store(host_ns.to_bits(), std::sync::atomic::Ordering::Relaxed);
    }

    /// [`ddgi::backend::Backend::last_host_ns`].
    pub(crate) fn host_ns(&self) -> Option<f64> {
        let bits = self.last_host_ns.load(std::sync::atomic::Ordering::Relaxed);
        (bits != 0).then(|| f64::from_bits(bits))
    }
}
