//! The live page in headless Chromium: opened through tests/webgpu/run.mjs
//! (which serves the page's folder and keeps what it posts), for a
//! screenshot, or in its bench mode for `cargo xtask bench`'s browser
//! column. The check mode's judging is check.rs.

use super::{write_page, LiveSetup};
use crate::webgpu::{harness_dir, Adapter, Tools, ROW};
use serde::Deserialize;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};

/// Opens `page` (a path under `site`, query included) in headless Chromium
/// through tests/webgpu/run.mjs, which serves `site` and writes what the
/// page posts under `out`; `extra`: more of run.mjs's flags.
pub fn open_page(
    site: &Path,
    page: &str,
    out: &Path,
    tools: &Tools,
    extra: &[&str],
) -> Result<(), String> {
    let _ = std::fs::remove_dir_all(out);
    let mut child = Command::new(&tools.node)
        .arg(harness_dir().join("run.mjs"))
        .arg("--site")
        .arg(site)
        .args(["--page", page])
        .arg("--out")
        .arg(out)
        .arg("--chromium")
        .arg(&tools.chromium)
        .args(["--timeout", "600"])
        .args(extra)
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("starting node: {e}"))?;
    if let Some(lines) = child.stdout.take() {
        for line in BufReader::new(lines).lines().map_while(Result::ok) {
            eprintln!("{ROW} live: {line}");
        }
    }
    let status = child.wait().map_err(|e| format!("node: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        let verdict = std::fs::read_to_string(out.join("browser.json")).unwrap_or_default();
        Err(format!("the live page failed ({status}): {verdict}"))
    }
}

/// A PNG of `page` under `site` after it ran `seconds` in live mode.
pub fn screenshot(
    site: &Path,
    page: &str,
    file: &Path,
    seconds: u32,
    tools: &Tools,
) -> Result<(), String> {
    let file = file.to_str().ok_or("the screenshot path is not UTF-8")?;
    let after = seconds.to_string();
    let out = site.join("results");
    open_page(
        site,
        page,
        &out,
        tools,
        &["--screenshot", file, "--after", &after],
    )?;
    let _ = std::fs::remove_dir_all(&out);
    Ok(())
}

/// What the bench mode timed: per sample, the nanoseconds of each of the
/// update's dispatches (named by kernel stem, in order) and of the gather's.
#[derive(Debug, Deserialize)]
pub struct PageTimes {
    pub update: Vec<String>,
    pub gather: Vec<String>,
    pub update_ns: Vec<Vec<f64>>,
    pub gather_ns: Vec<Vec<f64>>,
    #[serde(rename = "adapter")]
    posted_adapter: Adapter,
    #[serde(skip)]
    pub browser: String,
    #[serde(skip)]
    pub adapter: String,
}

/// Records `setup` (with gather points), writes its page under
/// `site`/live and times `samples` updates and gathers there after
/// `warm_up` untimed ones.
pub fn bench(
    site: &Path,
    setup: &LiveSetup,
    samples: usize,
    warm_up: usize,
) -> Result<PageTimes, String> {
    let tools = crate::webgpu::find_tools()?;
    write_page(&site.join("live"), setup)?;
    let results = site.join("results");
    let page = format!("live/index.html?bench={samples}&warmup={warm_up}");
    open_page(site, &page, &results, &tools, &[])?;
    let read = |name: &str| std::fs::read(results.join(name)).map_err(|e| format!("{name}: {e}"));
    let mut times: PageTimes =
        serde_json::from_slice(&read("bench.json")?).map_err(|e| format!("bench.json: {e}"))?;
    let browser: serde_json::Value =
        serde_json::from_slice(&read("browser.json")?).map_err(|e| format!("browser.json: {e}"))?;
    times.browser = format!("Chromium {}", browser["version"].as_str().unwrap_or("?"));
    times.adapter = times.posted_adapter.name();
    Ok(times)
}
