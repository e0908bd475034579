//! The `webgpu-chromium` row: every case recorded on a Rust backend
//! ([`bundle::Recorder`]), replayed through WebGPU in headless Chromium
//! (Tint, Dawn, SwiftShader; tests/webgpu/), and judged by running the case
//! again against the browser's reads ([`replay::Replay`]), so its checks,
//! tolerances and expected failures are the ones every other row has.

pub mod bundle;
pub mod live;
pub mod replay;

use crate::cases::{Case, CaseReport};
use bundle::{Blobs, CaseOps, Manifest, Recorder};
use ddgi::backend::{Backend, BackendInfo};
use serde::Deserialize;
use std::collections::HashMap;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The row's name in test names, tables and `ExpectedFailure::on_row`.
pub const ROW: &str = "webgpu-chromium";

/// Set (by `cargo xtask test` once it installed the tools): a missing
/// browser fails the row instead of skipping it.
pub const REQUIRED_ENV: &str = "DDGI_WEBGPU_REQUIRED";

/// Set: judge the last run's bundle and results again (target/ddgi/webgpu/)
/// instead of recording and running; for work on the judging side.
pub const REUSE_ENV: &str = "DDGI_WEBGPU_REUSE";

/// Overrides the browser binary (default: Debian's /usr/bin/chromium).
pub const CHROMIUM_ENV: &str = "DDGI_CHROMIUM";

/// The Rust backend the bundle is recorded on: its reads are the
/// expected bits the harness compares with (naga's translation of the same
/// WGSL), and it is the suite's required backend.
pub const RECORDED_ON: crate::Target = crate::Target::WgpuVulkanWgsl;

/// The longest a whole browser run may take before it is abandoned.
const TIMEOUT_S: u32 = 900;

pub(crate) fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The harness folder (package.json, lockfile, run.mjs, harness.js).
pub fn harness_dir() -> PathBuf {
    repo_root().join("tests/webgpu")
}

pub struct Tools {
    pub chromium: PathBuf,
    pub node: PathBuf,
}

fn on_path(program: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(program))
        .find(|p| p.is_file())
}

/// The browser, node and the harness's npm package, or what is missing and
/// the command that installs it.
pub fn find_tools() -> Result<Tools, String> {
    let chromium = match std::env::var_os(CHROMIUM_ENV) {
        Some(path) => Some(PathBuf::from(path)).filter(|p| p.is_file()),
        None => Some(PathBuf::from("/usr/bin/chromium"))
            .filter(|p| p.is_file())
            .or_else(|| on_path("chromium")),
    };
    let node = on_path("node");
    let playwright = harness_dir().join("node_modules/playwright-core/package.json");
    let mut missing = Vec::new();
    if chromium.is_none() {
        missing.push(match std::env::var(CHROMIUM_ENV) {
            Ok(path) => format!("chromium at {path} ({CHROMIUM_ENV})"),
            Err(_) => "chromium (apt-get install chromium)".to_string(),
        });
    }
    if node.is_none() {
        missing.push("node (apt-get install nodejs npm)".to_string());
    }
    if !playwright.is_file() {
        missing.push("playwright-core (npm ci --prefix tests/webgpu)".to_string());
    }
    match (chromium, node) {
        (Some(chromium), Some(node)) if missing.is_empty() => Ok(Tools { chromium, node }),
        _ => Err(format!(
            "missing {}; `cargo xtask test` installs them as root",
            missing.join(", ")
        )),
    }
}

pub fn required() -> bool {
    std::env::var_os(REQUIRED_ENV).is_some_and(|v| v != "0")
}

/// A recorded bundle: every case's ops and the bytes they name.
pub struct Bundle {
    pub manifest: Manifest,
    pub bin: Vec<u8>,
}

/// Runs `cases` on `backend` through a [`Recorder`]: the reports (as any
/// run of the cases on that backend gives them) and the bundle.
pub fn record<B: Backend>(
    backend: &B,
    cases: &[&'static Case],
) -> (Vec<Result<CaseReport, String>>, Bundle) {
    let recorder = Recorder::new(backend);
    let mut manifest = Manifest {
        recorded_on: format!("{} on {}", backend.info().backend, backend.info().device),
        ..Default::default()
    };
    let mut reports = Vec::new();
    for case in cases {
        let report = case.run(&recorder);
        let checks = report.as_ref().map(|r| r.checks.as_slice()).unwrap_or(&[]);
        manifest.cases.push(recorder.take_case(case.name, checks));
        reports.push(report);
    }
    let Blobs { bytes, spans, .. } = recorder.into_blobs();
    manifest.blobs = spans;
    (
        reports,
        Bundle {
            manifest,
            bin: bytes,
        },
    )
}

#[derive(Debug, Deserialize)]
pub struct BrowserError {
    pub op: usize,
    pub message: String,
}

/// What the harness posted for one case.
#[derive(Debug, Deserialize)]
pub struct BrowserCase {
    pub error: Option<BrowserError>,
    /// The length of each read; the bytes come from `<case>.bin`.
    #[serde(rename = "reads")]
    read_lengths: Vec<usize>,
    #[serde(skip)]
    pub reads: Vec<Vec<u8>>,
    /// Per read: whether its bytes differ from the recording backend's.
    pub naga_differs: Vec<bool>,
    /// Tint's warnings and notes on the case's kernels.
    pub notes: Vec<String>,
    pub ms: f64,
}

#[derive(Debug, Deserialize)]
pub(crate) struct Adapter {
    vendor: String,
    architecture: String,
    device: String,
    description: String,
    user_agent: String,
}

impl Adapter {
    /// The first of its description, device and vendor that is not empty.
    pub(crate) fn name(&self) -> String {
        [&self.description, &self.device, &self.vendor]
            .into_iter()
            .find(|s| !s.is_empty())
            .cloned()
            .unwrap_or_else(|| "unnamed adapter".into())
    }
}

/// One browser run over a bundle.
pub struct BrowserRun {
    pub bundle: Bundle,
    pub cases: HashMap<String, BrowserCase>,
    /// As the row's reports name the device and driver.
    pub info: BackendInfo,
    /// Wall time of the browser run (launch to the last case).
    pub seconds: f64,
}

/// Writes the bundle under `dir` (bundle/, results/), runs the harness in
/// Chromium and loads what it posted.
pub fn run_browser(bundle: Bundle, dir: &Path, tools: &Tools) -> Result<BrowserRun, String> {
    let io = |what: &str, e: std::io::Error| format!("{what}: {e}");
    let (bundle_dir, results) = (dir.join("bundle"), dir.join("results"));
    let _ = std::fs::remove_dir_all(&results);
    std::fs::create_dir_all(&bundle_dir).map_err(|e| io("bundle folder", e))?;
    std::fs::create_dir_all(&results).map_err(|e| io("results folder", e))?;
    let json = serde_json::to_vec(&bundle.manifest).map_err(|e| e.to_string())?;
    std::fs::write(bundle_dir.join("bundle.json"), json).map_err(|e| io("bundle.json", e))?;
    std::fs::write(bundle_dir.join("bundle.bin"), &bundle.bin).map_err(|e| io("bundle.bin", e))?;
    let start = std::time::Instant::now();
    let mut child = Command::new(&tools.node)
        .arg(harness_dir().join("run.mjs"))
        .arg("--root")
        .arg(repo_root())
        .arg("--bundle")
        .arg(&bundle_dir)
        .arg("--out")
        .arg(&results)
        .arg("--chromium")
        .arg(&tools.chromium)
        .args(["--timeout", &TIMEOUT_S.to_string()])
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| io("starting node", e))?;
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            eprintln!("{ROW}: {line}");
        }
    }
    let status = child.wait().map_err(|e| io("node", e))?;
    let seconds = start.elapsed().as_secs_f64();
    if !status.success() {
        return Err(format!(
            "the browser harness failed ({status}); see the lines above"
        ));
    }
    load_results(bundle, &results, seconds)
}

/// The last run's bundle and results under `dir`, judged again without
/// recording or a browser ([`REUSE_ENV`]).
pub fn load_last(dir: &Path) -> Result<BrowserRun, String> {
    let read = |name: &str| {
        std::fs::read(dir.join("bundle").join(name)).map_err(|e| format!("{name}: {e}"))
    };
    let manifest =
        serde_json::from_slice(&read("bundle.json")?).map_err(|e| format!("bundle.json: {e}"))?;
    let bundle = Bundle {
        manifest,
        bin: read("bundle.bin")?,
    };
    load_results(bundle, &dir.join("results"), 0.0)
}

fn load_results(bundle: Bundle, results: &Path, seconds: f64) -> Result<BrowserRun, String> {
    let io = |what: &str, e: std::io::Error| format!("{what}: {e}");
    let read = |name: &str| std::fs::read(results.join(name)).map_err(|e| io(name, e));
    let adapter: Adapter =
        serde_json::from_slice(&read("adapter.json")?).map_err(|e| format!("adapter.json: {e}"))?;
    let browser: serde_json::Value =
        serde_json::from_slice(&read("browser.json")?).map_err(|e| format!("browser.json: {e}"))?;
    let mut cases = HashMap::new();
    for c in &bundle.manifest.cases {
        let mut case: BrowserCase = serde_json::from_slice(&read(&format!("{}.json", c.name))?)
            .map_err(|e| format!("{}.json: {e}", c.name))?;
        let bin = read(&format!("{}.bin", c.name))?;
        let mut at = 0;
        for &len in &case.read_lengths {
            let bytes = bin
                .get(at..at + len)
                .ok_or(format!("{}.bin is short", c.name))?;
            case.reads.push(bytes.to_vec());
            at += len;
        }
        cases.insert(c.name.clone(), case);
    }
    let device = adapter.name();
    let info = BackendInfo {
        backend: ROW.to_string(),
        device: format!("{device} ({}, {})", adapter.vendor, adapter.architecture),
        driver: format!(
            "Chromium {} (Tint, Dawn); {}",
            browser["version"].as_str().unwrap_or("?"),
            adapter.user_agent
        ),
        timestamps: false,
    };
    Ok(BrowserRun {
        bundle,
        cases,
        info,
        seconds,
    })
}

impl BrowserRun {
    fn ops(&self, name: &str) -> Option<&CaseOps> {
        self.bundle.manifest.cases.iter().find(|c| c.name == name)
    }

    /// The case run again against the browser's reads: its own checks
    /// judge them.
    pub fn judge(&self, case: &Case) -> Result<CaseReport, String> {
        let ops = self.ops(case.name).ok_or("not in the bundle")?;
        let result = self
            .cases
            .get(case.name)
            .ok_or("the browser posted no result")?;
        let blob = |i: u32| -> &[u8] {
            let (at, len) = self.bundle.manifest.blobs[i as usize];
            &self.bundle.bin[at as usize..(at + len) as usize]
        };
        let replay = replay::Replay::new(self.info.clone(), ops, result, &blob);
        let report = case.run(&replay)?;
        replay.finish()?;
        Ok(report)
    }

    /// Reads of a case whose bytes differ from the recording backend's
    /// (naga's path), and how many reads it had.
    pub fn differing_reads(&self, name: &str) -> Option<(usize, usize)> {
        let c = self.cases.get(name)?;
        Some((
            c.naga_differs.iter().filter(|d| **d).count(),
            c.naga_differs.len(),
        ))
    }
}

/// Records every case on [`RECORDED_ON`] and runs the bundle in Chromium;
/// `Err` says why the row cannot run here.
pub fn run_all(cases: &[&'static Case]) -> Result<BrowserRun, String> {
    if std::env::var_os(REUSE_ENV).is_some() {
        eprintln!(
            "{ROW}: judging the last run in {} ({REUSE_ENV})",
            output_dir().display()
        );
        return load_last(&output_dir());
    }
    let tools = find_tools()?;
    let backend = RECORDED_ON.open().map_err(|e| e.to_string())?;
    let (_, bundle) = record(&backend, cases);
    drop(backend);
    run_browser(bundle, &output_dir(), &tools)
}

/// target/ddgi/webgpu/: the bundle and the browser's results.
pub fn output_dir() -> PathBuf {
    repo_root().join("target/ddgi/webgpu")
}

impl BrowserCase {
    /// A result as if the browser had read `reads` and met no error.
    pub fn from_reads(reads: Vec<Vec<u8>>) -> Self {
        Self {
            error: None,
            read_lengths: reads.iter().map(Vec::len).collect(),
            naga_differs: vec![false; reads.len()],
            reads,
            notes: Vec::new(),
            ms: 0.0,
        }
    }
}

#[cfg(test)]
mod tests;
