//! The live page's check mode, opened in headless Chromium and judged
//! against the recording: the browser must converge the way the Rust
//! backend did, and end on the same picture.

use super::LivePack;
use crate::webgpu::Tools;
use serde::Deserialize;
use std::path::Path;

/// Relative L1 change of the atlas per update below which a volume counts
/// as converged: at hysteresis h each update moves a texel by (1 - h) of its
/// ray estimate's error, which for the Cornell box at 256 rays is a few per
/// cent; 1% means the first-bounce transient (tens of per cent) is over.
pub const CONVERGED_CHANGE: f64 = 0.01;

/// The change at the second update must be at least this many times the
/// last: the volume moved (light bouncing in) and then settled, rather
/// than standing still from the start.
pub const MOVED: f64 = 4.0;

/// Relative L1 difference of the browser's final atlas from the recording's.
/// Tint and naga round the same f32 expressions differently in the last
/// bits (fma contraction, pow and exp lowering); fed back over the updates
/// this stays near f32's epsilon (1.2e-7), far below the noise of one
/// update (about 1e-2), which is what a wrong kernel would show.
/// Measured: 1.4e-7 (Chromium 148, SwiftShader) and an identical picture.
pub const ATLAS_TOLERANCE: f64 = 1e-5;

/// Of the picture's 8-bit channels, the share that may differ by more than
/// one level (a 1-level step is a rounding boundary crossed by last-bit
/// differences; more is a silhouette pixel whose ray grazed an edge).
pub const IMAGE_OVER_ONE_LEVEL: f64 = 0.005;

/// The check the suite runs: the Cornell page at 128 x 96 pixels and 256
/// rays, 24 updates (2.4 time constants at hysteresis 0.9), under
/// target/ddgi/webgpu/live/.
/// Then the same page in a Chromium without WebGPU ([`fallback`]).
pub fn cornell() -> Result<(LiveCheck, Fallback), String> {
    let tools = crate::webgpu::find_tools()?;
    let site = crate::webgpu::output_dir().join("live");
    let setup = super::cornell(128, 256, 24)?;
    let pack = super::write_page(&site.join("live"), &setup)?;
    let check = run(&site, "live/index.html", &pack, &tools)?;
    Ok((check, fallback(&site, "live/index.html", &tools)?))
}

/// What the page showed a browser without WebGPU.
#[derive(Debug, Deserialize)]
pub struct Fallback {
    pub reason: String,
    pub images: Vec<String>,
    pub visible: bool,
}

/// The demo's pictures the fallback must show (index.html).
const FALLBACK_IMAGES: [&str; 3] = [
    "../cornell-ddgi.png",
    "../cornell-probes.png",
    "../cornell-truth.png",
];

/// The page's check mode in a Chromium started without WebGPU
/// (`--disable-webgpu`): what it showed instead.
pub fn fallback(site: &Path, page: &str, tools: &Tools) -> Result<Fallback, String> {
    let results = site.join("results-no-webgpu");
    // Without WebGPU the check itself fails, so run.mjs exits 1: expected.
    let ran = super::open_page(
        site,
        &format!("{page}?check"),
        &results,
        tools,
        &["--no-webgpu"],
    );
    let bytes = std::fs::read(results.join("fallback.json")).map_err(|e| {
        format!("without WebGPU the page posted no fallback ({e}); the run: {ran:?}")
    })?;
    serde_json::from_slice(&bytes).map_err(|e| format!("fallback.json: {e}"))
}

impl Fallback {
    /// Shown, with a reason that names WebGPU, and the demo's pictures.
    pub fn verdict(&self) -> Result<(), String> {
        let mut failures = Vec::new();
        if !self.visible {
            failures.push("the fallback is not visible".to_string());
        }
        if !self.reason.contains("WebGPU") {
            failures.push(format!(
                "its reason does not name WebGPU: {:?}",
                self.reason
            ));
        }
        if self.images != FALLBACK_IMAGES {
            failures.push(format!(
                "it shows {:?}, not the demo's pictures",
                self.images
            ));
        }
        if failures.is_empty() {
            Ok(())
        } else {
            Err(failures.join("; "))
        }
    }
}

#[derive(Debug, Deserialize)]
struct Summary {
    ms_per_update: f64,
    notes: Vec<String>,
}

/// What the check measured.
#[derive(Debug)]
pub struct LiveCheck {
    /// Per update from the second: relative L1 change of the atlas, in the
    /// browser and in the recording.
    pub browser_change: Vec<f64>,
    pub recorded_change: Vec<f64>,
    /// Relative L1 difference of the browser's atlas from the recording's,
    /// per update.
    pub atlas_difference: Vec<f64>,
    pub channels: usize,
    pub over_one_level: usize,
    pub max_level: u8,
    pub mean_level: f64,
    /// The browser's median wall time per update (SwiftShader: the CPU).
    pub ms_per_update: f64,
    pub notes: Vec<String>,
    pub seconds: f64,
}

fn floats(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

/// sum |a - b| / sum |b|.
fn relative_l1(a: &[f32], b: &[f32]) -> f64 {
    let (diff, sum) = a.iter().zip(b).fold((0.0, 0.0), |(d, s), (x, y)| {
        (d + f64::from((x - y).abs()), s + f64::from(y.abs()))
    });
    if sum > 0.0 {
        diff / sum
    } else {
        diff
    }
}

fn changes(atlases: &[Vec<f32>]) -> Vec<f64> {
    atlases
        .windows(2)
        .map(|w| relative_l1(&w[1], &w[0]))
        .collect()
}

/// Runs the page under `site` (`page`: its path there) in check mode and
/// compares what it posted with `pack`'s recording.
pub fn run(site: &Path, page: &str, pack: &LivePack, tools: &Tools) -> Result<LiveCheck, String> {
    let results = site.join("results");
    let start = std::time::Instant::now();
    super::open_page(site, &format!("{page}?check"), &results, tools, &[])?;
    let seconds = start.elapsed().as_secs_f64();
    let read = |name: &str| std::fs::read(results.join(name)).map_err(|e| format!("{name}: {e}"));
    let summary: Summary =
        serde_json::from_slice(&read("live.json")?).map_err(|e| format!("live.json: {e}"))?;
    let check = &pack.manifest.check;
    let mut browser = Vec::new();
    let mut recorded = Vec::new();
    for (u, &blob) in check.atlases.iter().enumerate() {
        browser.push(floats(&read(&format!("atlas-{u}.bin"))?));
        recorded.push(floats(pack.blob(blob)));
        if browser[u].len() != recorded[u].len() {
            return Err(format!(
                "atlas {u}: the browser read {} words, the recording {}",
                browser[u].len(),
                recorded[u].len()
            ));
        }
    }
    let image = read("image.bin")?;
    let expected = pack.blob(check.image);
    if image.len() != expected.len() {
        return Err(format!(
            "picture: {} bytes, the recording's {}",
            image.len(),
            expected.len()
        ));
    }
    // The RGBA8 word of each five-word pixel, alpha left out.
    let levels = |bytes: &[u8]| -> Vec<u8> {
        bytes
            .chunks_exact(20)
            .flat_map(|p| p[16..19].to_vec())
            .collect()
    };
    let (ours, theirs) = (levels(&image), levels(expected));
    let steps: Vec<u8> = ours
        .iter()
        .zip(&theirs)
        .map(|(a, b)| a.abs_diff(*b))
        .collect();
    Ok(LiveCheck {
        browser_change: changes(&browser),
        recorded_change: changes(&recorded),
        atlas_difference: browser
            .iter()
            .zip(&recorded)
            .map(|(a, b)| relative_l1(a, b))
            .collect(),
        channels: steps.len(),
        over_one_level: steps.iter().filter(|&&s| s > 1).count(),
        max_level: steps.iter().copied().max().unwrap_or(0),
        mean_level: steps.iter().map(|&s| f64::from(s)).sum::<f64>() / steps.len().max(1) as f64,
        ms_per_update: summary.ms_per_update,
        notes: summary.notes,
        seconds,
    })
}

impl LiveCheck {
    /// The check's rules: converged, the same atlas and the same picture
    /// as the recording within the tolerances above.
    pub fn verdict(&self) -> Result<(), String> {
        let mut failures = Vec::new();
        // False for NaN: a missing value fails.
        let within = |x: f64, most: f64| x <= most;
        let last = |v: &[f64]| v.last().copied().unwrap_or(f64::NAN);
        let change = last(&self.browser_change);
        if !within(change, CONVERGED_CHANGE) {
            failures.push(format!(
                "not converged: the last update changed the atlas by {:.3}% (at most {:.1}%)",
                100.0 * change,
                100.0 * CONVERGED_CHANGE
            ));
        }
        let first = self.browser_change.first().copied().unwrap_or(0.0);
        if !within(MOVED * change, first) {
            failures.push(format!(
                "the atlas did not settle: it changed by {:.3}% at the second update and {:.3}% at the last",
                100.0 * first,
                100.0 * change
            ));
        }
        let difference = last(&self.atlas_difference);
        if !within(difference, ATLAS_TOLERANCE) {
            failures.push(format!(
                "the final atlas differs from the recording's by {difference:.2e} (at most {ATLAS_TOLERANCE:.0e})"
            ));
        }
        let share = self.over_one_level as f64 / self.channels.max(1) as f64;
        if !within(share, IMAGE_OVER_ONE_LEVEL) {
            failures.push(format!(
                "{} of {} channels differ from the recording's picture by more than one level (at most {:.1}%)",
                self.over_one_level,
                self.channels,
                100.0 * IMAGE_OVER_ONE_LEVEL
            ));
        }
        if failures.is_empty() {
            Ok(())
        } else {
            Err(failures.join("; "))
        }
    }

    pub fn summary(&self) -> String {
        let last = |v: &[f64]| v.last().copied().unwrap_or(f64::NAN);
        format!(
            "{} updates, {:.0} ms each; atlas change at the second update {:.3}%, at the last {:.3}% (recording {:.3}%), \
             atlas vs recording {:.1e}; picture: {} of {} channels over one level, max {}, mean {:.3}; {:.0} s",
            self.atlas_difference.len(),
            self.ms_per_update,
            100.0 * self.browser_change.first().copied().unwrap_or(f64::NAN),
            100.0 * last(&self.browser_change),
            100.0 * last(&self.recorded_change),
            last(&self.atlas_difference),
            self.over_one_level,
            self.channels,
            self.max_level,
            self.mean_level,
            self.seconds
        )
    }
}
