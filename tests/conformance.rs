//! Every conformance case on every backend found, as one test each, named
//! `[backend/device] case` the way wgpu's harness names them. A backend that
//! is missing is reported with its reason and its tests are ignored, except
//! Vulkan (lavapipe here), whose absence fails the suite. The
//! `webgpu-chromium` trials judge one browser run of every case
//! (ddgi_conformance::webgpu); without a browser they are skipped, unless
//! `DDGI_WEBGPU_REQUIRED` is set (`cargo xtask test` sets it once it has
//! installed one).

use ddgi_conformance::targets::SAME_SPIRV;
use ddgi_conformance::webgpu::{self, BrowserRun};
use ddgi_conformance::{cases, Case, CaseReport, ExpectedFailure, Target};
use libtest_mimic::{Arguments, Failed, Trial};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// A trial that, with `DDGI_TRIAL_SECONDS` set, prints its wall time to
/// stderr when it ends: what to read when the suite's time must shrink.
fn timed(name: String, run: impl FnOnce() -> Result<(), Failed> + Send + 'static) -> Trial {
    if std::env::var_os("DDGI_TRIAL_SECONDS").is_none() {
        return Trial::test(name, run);
    }
    let label = name.clone();
    Trial::test(name, move || {
        let start = std::time::Instant::now();
        let outcome = run();
        eprintln!(
            "trial seconds {:8.2} {label}",
            start.elapsed().as_secs_f64()
        );
        outcome
    })
}

fn run_case(target: Target, case: &'static Case) -> Result<CaseReport, Failed> {
    let backend = target.open().map_err(|e| Failed::from(e.to_string()))?;
    case.run(&backend).map_err(Failed::from)
}

type Kept = Arc<OnceLock<Result<CaseReport, String>>>;

/// The reports of the backends a bit-identity trial compares, kept from
/// their own trials, so that the comparison runs no case a second time
/// (two whole rows of the suite). Whichever trial asks first runs the
/// case; one asking meanwhile waits for it. The comparison drops them.
static KEPT: OnceLock<Mutex<HashMap<(&'static str, &'static str), Kept>>> = OnceLock::new();

fn kept_slots() -> std::sync::MutexGuard<'static, HashMap<(&'static str, &'static str), Kept>> {
    let map = KEPT.get_or_init(Default::default);
    map.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// `run_case`, kept for a bit-identity trial where `target` has one.
fn case_report(target: Target, case: &'static Case) -> Result<CaseReport, Failed> {
    if !SAME_SPIRV.iter().any(|(a, b)| *a == target || *b == target) {
        return run_case(target, case);
    }
    let slot = kept_slots()
        .entry((target.name(), case.name))
        .or_default()
        .clone();
    let report = slot.get_or_init(|| {
        run_case(target, case).map_err(|e| e.message().unwrap_or_default().to_string())
    });
    report.clone().map_err(Failed::from)
}

/// A case's trial: a failure its declared expectations explain passes, and
/// a pass where one applies fails loudly (the declaration is stale).
fn trial(target: Target, device: &str, case: &'static Case) -> Result<(), Failed> {
    let outcome = case_report(target, case).and_then(|report| verdict(&report));
    let outcome = outcome.map_err(|e| e.message().unwrap_or_default().to_string());
    ExpectedFailure::judge(case, target.name(), device, outcome)
        .map(|_| ())
        .map_err(Failed::from)
}

fn verdict(report: &CaseReport) -> Result<(), Failed> {
    if report.passed() {
        Ok(())
    } else {
        Err(report.failures().into())
    }
}

/// One browser run for every webgpu-chromium trial: the first to ask
/// records the bundle and runs it, the others wait for it.
fn browser() -> &'static Result<BrowserRun, String> {
    static RUN: OnceLock<Result<BrowserRun, String>> = OnceLock::new();
    RUN.get_or_init(|| {
        let run = webgpu::run_all(&cases::all());
        if let Ok(run) = &run {
            eprintln!(
                "{}: the browser ran every case in {:.0} s",
                webgpu::ROW,
                run.seconds
            );
        }
        run
    })
}

fn browser_trial(case: &'static Case) -> Result<(), Failed> {
    let run = browser().as_ref().map_err(|e| Failed::from(e.as_str()))?;
    let device = format!("{} {}", run.info.device, run.info.driver);
    let outcome = run.judge(case).and_then(|report| {
        verdict(&report).map_err(|e| e.message().unwrap_or_default().to_string())
    });
    ExpectedFailure::judge(case, webgpu::ROW, &device, outcome)
        .map(|_| ())
        .map_err(Failed::from)
}

/// The live page (`cargo xtask demo` writes it) in check mode: it must
/// converge in the browser as on the recording backend, to the same
/// picture; without WebGPU it must say so and show the static pictures.
fn live_page_trial() -> Result<(), Failed> {
    let (check, fallback) = webgpu::live::check::cornell().map_err(Failed::from)?;
    eprintln!("{} live page: {}", webgpu::ROW, check.summary());
    eprintln!(
        "{} live page without WebGPU: {:?}, showing {:?}",
        webgpu::ROW,
        fallback.reason,
        fallback.images
    );
    check.verdict().map_err(Failed::from)?;
    fallback.verdict().map_err(Failed::from)
}

/// The browser row: a trial per case where Chromium and the harness are
/// here; skipped with the reason where not, unless required (CI).
fn browser_trials(trials: &mut Vec<Trial>) {
    let row = webgpu::ROW;
    match webgpu::find_tools() {
        Ok(_) => {
            for case in cases::all() {
                for x in case
                    .expected_failures
                    .iter()
                    .filter(|x| x.backend == Some(row))
                {
                    eprintln!("expected failure: [{row}] {}: {}", case.name, x.reason);
                }
                let name = format!("[{row}/chromium] {}", case.name);
                trials.push(timed(name, move || browser_trial(case)));
            }
            trials.push(timed(
                format!("[{row}/chromium] live_page"),
                live_page_trial,
            ));
        }
        Err(e) if webgpu::required() => {
            eprintln!(
                "error: {row} is required ({}) but {e}",
                webgpu::REQUIRED_ENV
            );
            let name = format!("[{row}] browser present");
            trials.push(timed(name, move || Err(e.clone().into())));
        }
        Err(e) => {
            eprintln!("skipped: every {row} test: {e}");
            for case in cases::all() {
                let name = format!("[{row}/missing] {}", case.name);
                trials.push(Trial::test(name, || Ok(())).with_ignored_flag(true));
            }
            let name = format!("[{row}/missing] live_page");
            trials.push(Trial::test(name, || Ok(())).with_ignored_flag(true));
        }
    }
}

fn same_bits(a: Target, b: Target, case: &'static Case) -> Result<(), Failed> {
    let (ra, rb) = (case_report(a, case), case_report(b, case));
    for t in [a, b] {
        kept_slots().remove(&(t.name(), case.name));
    }
    let (ra, rb) = (ra?, rb?);
    if ra.output_bits.is_empty() {
        return Err("no output".into());
    }
    match ra
        .output_bits
        .iter()
        .zip(&rb.output_bits)
        .position(|(x, y)| x != y)
    {
        None if ra.output_bits.len() == rb.output_bits.len() => Ok(()),
        None => Err(format!("{} vs {} words", ra.output_bits.len(), rb.output_bits.len()).into()),
        Some(i) => Err(format!(
            "word {i} differs: {:#010x} vs {:#010x}",
            ra.output_bits[i], rb.output_bits[i]
        )
        .into()),
    }
}

fn short_device(name: &str) -> &str {
    name.split(" (").next().unwrap_or(name).trim()
}

fn main() {
    // Before the trials' threads start: it may set an environment variable.
    ddgi_targets::quiet_display_probe();
    let args = Arguments::from_args();
    let mut trials = Vec::new();
    let mut present = Vec::new();
    for target in Target::ALL {
        match target.probe() {
            Ok(info) => {
                present.push(target);
                let device = short_device(&info.device).to_string();
                let driver = format!("{} {}", info.device, info.driver);
                for case in cases::all() {
                    let name = format!("[{}/{device}] {}", target.name(), case.name);
                    for x in case.expected_failures {
                        if x.applies(target.name(), &driver) {
                            eprintln!(
                                "expected failure: [{}] {}: {}",
                                target.name(),
                                case.name,
                                x.reason
                            );
                        }
                    }
                    let driver = driver.clone();
                    trials.push(timed(name, move || trial(target, &driver, case)));
                }
                let name = format!("[{}/{device}] determinism", target.name());
                trials.push(timed(name, move || {
                    ddgi_conformance::determinism::check(target).map_err(Failed::from)
                }));
                let name = format!("[{}/{device}] timestamps", target.name());
                trials.push(timed(name, move || {
                    let backend = target.open().map_err(|e| e.to_string())?;
                    let outcome = ddgi_conformance::timing::check_timestamps(&backend);
                    outcome.map(|_| ()).map_err(Failed::from)
                }));
            }
            Err(e) if target.required() => {
                let message = format!("required backend {} is missing: {e}", target.name());
                eprintln!("error: {message}");
                let name = format!("[{}] backend present", target.name());
                trials.push(timed(name, move || Err(message.clone().into())));
            }
            Err(e) => {
                eprintln!("skipped: every {} test: {e}", target.name());
                let names = cases::all()
                    .into_iter()
                    .map(|c| c.name)
                    .chain(["determinism"]);
                for case in names {
                    let name = format!("[{}/missing] {case}", target.name());
                    trials.push(Trial::test(name, || Ok(())).with_ignored_flag(true));
                }
            }
        }
    }
    browser_trials(&mut trials);
    for (a, b) in SAME_SPIRV {
        if present.contains(&a) && present.contains(&b) {
            for case in cases::all() {
                let name = format!("[{} == {}] {} bit-identical", a.name(), b.name(), case.name);
                trials.push(timed(name, move || same_bits(a, b, case)));
            }
        }
    }
    let conclusion = libtest_mimic::run(&args, trials);
    // Every verdict is printed by now. Leave without the drivers' exit-time
    // teardown: once in a fresh-clone CI run (empty Mesa cache) glibc
    // aborted on a double free in it after all tests had passed, and four
    // reruns, two of them cold, did not repeat it. A crash there says
    // nothing about the cases, so it must not fail them.
    use std::io::Write;
    let _ = std::io::stdout().flush();
    let _ = std::io::stderr().flush();
    // SAFETY: _exit ends the process at once; nothing of ours waits on it.
    unsafe { libc::_exit(i32::from(conclusion.has_failed())) }
}
