//! What the sweep writes per configuration (sweep.json's rows) and the
//! Pareto front over them.

use ddgi::metrics::Interval;
use serde::Serialize;

/// A metric with its 95% interval, as written to sweep.json.
#[derive(Serialize, Clone, Copy, Debug)]
pub struct Ci {
    pub value: f64,
    pub lo: f64,
    pub hi: f64,
}

impl From<Interval> for Ci {
    fn from(i: Interval) -> Self {
        Self {
            value: i.value,
            lo: i.lo,
            hi: i.hi,
        }
    }
}

#[derive(Serialize, Clone)]
pub struct Timing {
    pub backend: String,
    /// The whole update, from GPU timestamps.
    pub device_ms: Option<f64>,
    /// Recording and submitting it on the host.
    pub host_ms: Option<f64>,
    /// The update call, waiting included.
    pub wall_ms: Option<f64>,
}

#[derive(Serialize, Clone)]
pub struct Row {
    pub scene: String,
    pub config: String,
    pub probes: u32,
    pub rays_per_probe: u32,
    pub updates: u32,
    /// Of the irradiance a renderer shades with: direct light + probes.
    pub relative_rmse: Option<Ci>,
    /// Of the probes' part alone, against the truth less its direct part.
    pub relative_rmse_indirect: Option<Ci>,
    pub leak_ratio: Option<f64>,
    /// The relative RMSE of the mean over the frames after convergence,
    /// and their frame-to-frame spread (`ddgi::metrics::bias_and_noise`).
    pub bias: Option<Ci>,
    pub noise: Option<f64>,
    pub flicker: Option<f64>,
    /// Device time per update on the error backend (the plot's x axis).
    pub device_ms: Option<f64>,
    pub timings: Vec<Timing>,
    pub pareto: bool,
}

#[derive(Serialize)]
pub struct Report {
    pub error_backend: String,
    pub truth_paths: u32,
    pub truth_leak_ratio: Option<Ci>,
    pub convergence: Vec<(String, Option<usize>)>,
    pub rows: Vec<Row>,
    /// The rays axis timed interleaved on the error backend (`interleaved.rs`).
    pub rays_axis: Vec<super::interleaved::RaysTiming>,
    /// Each budget against each fixed point of the rays axis (`dominance.rs`).
    pub dominance: Vec<super::dominance::Pair>,
}

impl Row {
    /// A row with nothing measured yet, for the caller to fill in.
    pub fn unmeasured(scene: &str, config: String) -> Row {
        Row {
            scene: scene.into(),
            config,
            probes: 0,
            rays_per_probe: 0,
            updates: 0,
            relative_rmse: None,
            relative_rmse_indirect: None,
            leak_ratio: None,
            bias: None,
            noise: None,
            flicker: None,
            device_ms: None,
            timings: Vec::new(),
            pareto: false,
        }
    }
}

/// A row of scene "s" with nothing measured, for tests to fill in.
#[cfg(test)]
pub fn test_row(config: &str) -> Row {
    Row {
        probes: 216,
        rays_per_probe: 128,
        updates: 1,
        ..Row::unmeasured("s", config.into())
    }
}

/// Mark the rows of each scene that no other row of it beats on both
/// device time and error.
pub fn mark_pareto(rows: &mut [Row]) {
    let key = |r: &Row| Some((r.device_ms?, r.relative_rmse?.value));
    let all: Vec<_> = rows.iter().map(|r| (r.scene.clone(), key(r))).collect();
    for (i, row) in rows.iter_mut().enumerate() {
        let Some((t, e)) = all[i].1 else { continue };
        row.pareto = !all.iter().enumerate().any(|(j, (scene, other))| {
            j != i
                && *scene == row.scene
                && other.is_some_and(|(t2, e2)| t2 <= t && e2 <= e && (t2 < t || e2 < e))
        });
    }
}
