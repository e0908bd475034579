//! Every conformance case on every backend found, as one test each, named
//! `[backend/device] case` the way wgpu's harness names them. A backend that
//! is missing is reported with its reason and its tests are ignored, except
//! Vulkan (lavapipe here), whose absence fails the suite.

use ddgi_conformance::targets::SAME_SPIRV;
use ddgi_conformance::{CaseId, CaseReport, Target};
use libtest_mimic::{Arguments, Failed, Trial};

/// Known failures, declared so they are visible: the trial passes only
/// while the case still fails, and fails loudly once it starts passing.
const EXPECTED_FAILURES: &[(Target, CaseId, &str)] = &[];

fn run_case(target: Target, case: CaseId) -> Result<CaseReport, Failed> {
    let backend = target.open().map_err(|e| Failed::from(e.to_string()))?;
    case.run(&backend).map_err(Failed::from)
}

fn trial(target: Target, case: CaseId) -> Result<(), Failed> {
    let expected = EXPECTED_FAILURES
        .iter()
        .find(|(t, c, _)| *t == target && *c == case);
    let outcome = run_case(target, case).and_then(|report| {
        if report.passed() {
            Ok(())
        } else {
            Err(report.failures().into())
        }
    });
    match (outcome, expected) {
        (Ok(()), None) => Ok(()),
        (Err(e), None) => Err(e),
        (Err(_), Some(_)) => Ok(()),
        (Ok(()), Some((_, _, why))) => Err(format!(
            "unexpected pass (declared failing: {why}): remove it from EXPECTED_FAILURES"
        )
        .into()),
    }
}

fn same_bits(a: Target, b: Target, case: CaseId) -> Result<(), Failed> {
    let (ra, rb) = (run_case(a, case)?, run_case(b, case)?);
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
    let args = Arguments::from_args();
    let mut trials = Vec::new();
    let mut present = Vec::new();
    for target in Target::ALL {
        match target.probe() {
            Ok(info) => {
                present.push(target);
                let device = short_device(&info.device).to_string();
                for case in CaseId::ALL {
                    let name = format!("[{}/{device}] {}", target.name(), case.name());
                    trials.push(Trial::test(name, move || trial(target, case)));
                }
                let name = format!("[{}/{device}] determinism", target.name());
                trials.push(Trial::test(name, move || {
                    ddgi_conformance::determinism::check(target).map_err(Failed::from)
                }));
                let name = format!("[{}/{device}] timestamps", target.name());
                trials.push(Trial::test(name, move || {
                    let backend = target.open().map_err(|e| e.to_string())?;
                    let outcome = ddgi_conformance::timing::check_timestamps(&backend);
                    outcome.map(|_| ()).map_err(Failed::from)
                }));
            }
            Err(e) if target.required() => {
                let message = format!("required backend {} is missing: {e}", target.name());
                eprintln!("error: {message}");
                let name = format!("[{}] backend present", target.name());
                trials.push(Trial::test(name, move || Err(message.clone().into())));
            }
            Err(e) => {
                eprintln!("skipped: every {} test: {e}", target.name());
                let names = CaseId::ALL.iter().map(|c| c.name()).chain(["determinism"]);
                for case in names {
                    let name = format!("[{}/missing] {case}", target.name());
                    trials.push(Trial::test(name, || Ok(())).with_ignored_flag(true));
                }
            }
        }
    }
    for (a, b) in SAME_SPIRV {
        if present.contains(&a) && present.contains(&b) {
            for case in CaseId::ALL {
                let name = format!(
                    "[{} == {}] {} bit-identical",
                    a.name(),
                    b.name(),
                    case.name()
                );
                trials.push(Trial::test(name, move || same_bits(a, b, case)));
            }
        }
    }
    for (target, case, why) in EXPECTED_FAILURES {
        eprintln!(
            "expected failure: [{}] {}: {why}",
            target.name(),
            case.name()
        );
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
