//! `cargo xtask conform`: every conformance case on every backend, as a
//! table of kernel x backend with the error against the CPU twin, the
//! agreement between backends, and a verdict; saved to target/ddgi/conform.json.
//! The `webgpu-chromium` row replays the cases as recorded on
//! wgpu-vulkan-wgsl through WebGPU in headless Chromium
//! (ddgi_conformance::webgpu), judged by the same checks.

use anyhow::Context as _;
use ddgi::backend::Backend;
use ddgi_conformance::webgpu;
use ddgi_conformance::{cases, CaseReport, ExpectedFailure};
use ddgi_targets::Target;
use serde::Serialize;

/// Every case on `backend`, in [`cases::all`]'s order.
fn all_cases<B: Backend>(backend: &B) -> Vec<Result<CaseReport, String>> {
    cases::all().iter().map(|case| case.run(backend)).collect()
}

#[derive(Serialize)]
struct Row {
    case: &'static str,
    kernel: String,
    backend: &'static str,
    device: String,
    max_abs: f64,
    max_ulp: u64,
    /// Output words that differ from ash's run of the case (the reference:
    /// our SPIR-V through raw Vulkan).
    words_differing_from_ash: Option<usize>,
    bit_identical_to_ash: bool,
    /// `pass`, `declared` (an expected failure, `declared` says why) or `FAIL`.
    verdict: &'static str,
    declared: Option<&'static str>,
    error: Option<String>,
    report: Option<CaseReport>,
}

#[derive(Serialize)]
struct Output {
    backends: Vec<(String, String)>,
    skipped: Vec<(String, String)>,
    rows: Vec<Row>,
}

/// A row's results: its name, the device text expectations match, and
/// every case's report in [`cases::all`]'s order.
type Results = (&'static str, String, Vec<Result<CaseReport, String>>);

pub fn run() -> anyhow::Result<()> {
    let mut results: Vec<Results> = Vec::new();
    let mut backends = Vec::new();
    let mut skipped = Vec::new();
    let mut bundle = None;
    for target in Target::ALL {
        match target.probe() {
            Ok(info) => {
                let timestamps = if info.timestamps {
                    "timestamps"
                } else {
                    "no timestamps"
                };
                let about = format!("{} / {} / {timestamps}", info.device, info.driver);
                backends.push((target.name().to_string(), about));
                let backend = target.open()?;
                let device = format!("{} {}", info.device, info.driver);
                // The browser row replays what this backend's run did.
                let reports = if target == webgpu::RECORDED_ON {
                    let (reports, recorded) = webgpu::record(&backend, &cases::all());
                    bundle = Some(recorded);
                    reports
                } else {
                    all_cases(&backend)
                };
                results.push((target.name(), device, reports));
            }
            Err(e) if target.required() => {
                return Err(anyhow::anyhow!(
                    "required backend {} is missing: {e}",
                    target.name()
                ))
            }
            Err(e) => skipped.push((target.name().to_string(), e.to_string())),
        }
    }
    match (bundle, webgpu::find_tools()) {
        (None, _) => skipped.push((
            webgpu::ROW.into(),
            "its recording backend is missing".into(),
        )),
        (Some(bundle), Ok(tools)) => {
            match webgpu::run_browser(bundle, &webgpu::output_dir(), &tools) {
                Ok(run) => {
                    let about = format!(
                        "{} / {} / browser run {:.0} s",
                        run.info.device, run.info.driver, run.seconds
                    );
                    backends.push((webgpu::ROW.to_string(), about));
                    let device = format!("{} {}", run.info.device, run.info.driver);
                    let reports = cases::all().iter().map(|c| run.judge(c)).collect();
                    results.push((webgpu::ROW, device, reports));
                }
                // Every case fails with the reason, as a backend that
                // cannot open fails its cases.
                Err(e) => {
                    backends.push((webgpu::ROW.to_string(), format!("browser run failed: {e}")));
                    let reports = cases::all().iter().map(|_| Err(e.clone())).collect();
                    results.push((webgpu::ROW, String::new(), reports));
                }
            }
        }
        (Some(_), Err(e)) if webgpu::required() => {
            return Err(anyhow::anyhow!("{} is required: {e}", webgpu::ROW))
        }
        (Some(_), Err(e)) => skipped.push((webgpu::ROW.into(), e)),
    }
    let mut rows = Vec::new();
    for (index, case) in cases::all().iter().enumerate() {
        let first_bits = results
            .iter()
            .filter(|(name, ..)| *name == Target::AshVulkanSpirv.name())
            .find_map(|(_, _, r)| r[index].as_ref().ok().map(|r| r.output_bits.clone()));
        for (target, device, reports) in &results {
            let outcome = match &reports[index] {
                Ok(report) if report.passed() => Ok(()),
                Ok(report) => Err(report.failures()),
                Err(e) => Err(e.clone()),
            };
            let judged = ExpectedFailure::judge(case, target, device, outcome);
            let (verdict, declared) = match &judged {
                Ok(None) => ("pass", None),
                Ok(Some(reason)) => ("declared", Some(*reason)),
                Err(_) => ("FAIL", None),
            };
            let row = match &reports[index] {
                Ok(report) => {
                    let differing = first_bits.as_ref().map(|first| {
                        let mismatched = report
                            .output_bits
                            .iter()
                            .zip(first)
                            .filter(|(a, b)| a != b)
                            .count();
                        mismatched + report.output_bits.len().abs_diff(first.len())
                    });
                    Row {
                        case: case.name,
                        kernel: report.kernel.clone(),
                        backend: target,
                        device: report.device.clone(),
                        max_abs: report.checks.iter().map(|c| c.max_abs).fold(0.0, f64::max),
                        max_ulp: report.checks.iter().map(|c| c.max_ulp).max().unwrap_or(0),
                        words_differing_from_ash: differing,
                        bit_identical_to_ash: differing == Some(0),
                        verdict,
                        declared,
                        error: judged
                            .err()
                            .or((!report.passed()).then(|| report.failures())),
                        report: Some(report.clone()),
                    }
                }
                Err(e) => Row {
                    case: case.name,
                    kernel: case.subject.to_string(),
                    backend: target,
                    device: String::new(),
                    max_abs: f64::NAN,
                    max_ulp: 0,
                    words_differing_from_ash: None,
                    bit_identical_to_ash: false,
                    verdict,
                    declared,
                    error: Some(e.clone()),
                    report: None,
                },
            };
            rows.push(row);
        }
    }
    print_table(&rows, &backends, &skipped);
    let out_dir = crate::util::root().join("target/ddgi");
    std::fs::create_dir_all(&out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let path = out_dir.join("conform.json");
    let output = Output {
        backends,
        skipped,
        rows,
    };
    let json = serde_json::to_string_pretty(&output)?;
    std::fs::write(&path, json)
        .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
        .with_context(|| format!("writing {}", path.display()))?;
    println!("wrote {}", path.display());
    let failed: Vec<_> = output.rows.iter().filter(|r| r.verdict == "FAIL").collect();
    if failed.is_empty() {
        Ok(())
    } else {
        for r in &failed {
            eprintln!(
                "[{}] {}: {}",
                r.backend,
                r.case,
                r.error.as_deref().unwrap_or("")
            );
        }
        Err(anyhow::anyhow!("{} rows failed", failed.len()))
    }
}

fn print_table(rows: &[Row], backends: &[(String, String)], skipped: &[(String, String)]) {
    for (name, device) in backends {
        println!("backend {name:<18} {device}");
    }
    for (name, why) in skipped {
        println!("skipped {name:<18} {why}");
    }
    println!();
    println!(
        "{:<28} {:<18} {:>11} {:>8} {:<26} verdict",
        "kernel case", "backend", "max abs", "max ulp", "agreement (vs ash)"
    );
    for r in rows {
        let agreement = match r.words_differing_from_ash {
            Some(0) => "bit-identical".to_string(),
            Some(n) => format!("{n} words differ"),
            None => "-".to_string(),
        };
        let declared = r.declared.map(|d| format!(": {d}")).unwrap_or_default();
        println!(
            "{:<28} {:<18} {:>11.3e} {:>8} {:<26} {}{declared}",
            r.case, r.backend, r.max_abs, r.max_ulp, agreement, r.verdict
        );
    }
}
