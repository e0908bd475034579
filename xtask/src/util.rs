//! What several commands share: the workspace root and the spread of a
//! sample. Nothing here imports a command's module.

use serde::Serialize;

/// The workspace root (xtask lives one level below it).
pub fn root() -> std::path::PathBuf {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

/// Median and the 10th and 90th percentiles of a sample, in ms.
#[derive(Serialize, Clone, Copy, Debug)]
pub struct Spread {
    pub median: f64,
    pub p10: f64,
    pub p90: f64,
    pub samples: usize,
}

pub fn spread(mut ms: Vec<f64>) -> Option<Spread> {
    if ms.is_empty() {
        return None;
    }
    ms.sort_by(f64::total_cmp);
    let at = |q: f64| ms[((ms.len() - 1) as f64 * q).round() as usize];
    Some(Spread {
        median: at(0.5),
        p10: at(0.1),
        p90: at(0.9),
        samples: ms.len(),
    })
}
