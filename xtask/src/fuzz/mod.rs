//! `cargo xtask fuzz`, and the fuzz step of `cargo xtask test`: every fuzz
//! target for a bounded time, by one of two drivers over the same bodies
//! (fuzz/targets):
//!
//! - nightly: cargo-fuzz (libFuzzer, coverage-guided, AddressSanitizer),
//!   through fuzz/run-ci.sh;
//! - stable: fuzz/targets' mutation driver (no coverage, no sanitizer),
//!   built in the dev profile the tests already built.
//!
//! `DDGI_FUZZ` picks: `stable`, `nightly`, or `auto` (the default): nightly
//! when `cargo +nightly fuzz` works and its build is already on disk, else
//! stable. The nightly build is not free: about 4 min cold on two cores
//! (fuzz/README.md), which would take a fresh CI run near its 25-minute
//! budget; `DDGI_FUZZ=nightly` builds it (once) and uses it. `DDGI_FUZZ_SECONDS` sets the time
//! per target (default 30, 1..=86400).

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

pub const TARGETS: [&str; 2] = ["gltf", "scene_validate"];

/// Which driver ran, why, and what it did.
pub struct FuzzReport {
    pub mode: &'static str,
    pub executions: u64,
    pub crashed: bool,
}

fn succeeds(command: &mut Command) -> bool {
    command
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Whether cargo-fuzz's release build of every target is on disk.
fn nightly_build_cached() -> bool {
    let dir = crate::util::root().join("fuzz/target");
    let Ok(triples) = std::fs::read_dir(&dir) else {
        return false;
    };
    triples.flatten().any(|t| {
        TARGETS
            .iter()
            .all(|name| t.path().join("release").join(name).is_file())
    })
}

/// The driver to use, and the reason, in words.
fn choose() -> anyhow::Result<(&'static str, String)> {
    let asked = crate::args::env("DDGI_FUZZ", "auto").map_err(anyhow::Error::msg)?;
    let nightly = succeeds(Command::new("cargo").args(["+nightly", "--version"]));
    let cargo_fuzz =
        nightly && succeeds(Command::new("cargo").args(["+nightly", "fuzz", "--version"]));
    match asked.as_str() {
        "stable" => Ok(("stable", "DDGI_FUZZ=stable".into())),
        "nightly" if nightly => Ok(("nightly", "DDGI_FUZZ=nightly".into())),
        "nightly" => Err(anyhow::anyhow!("DDGI_FUZZ=nightly, but there is no nightly toolchain: rustup toolchain install nightly")),
        "auto" if !nightly => Ok(("stable", "no nightly toolchain (`cargo +nightly --version` failed)".into())),
        "auto" if !cargo_fuzz => Ok(("stable", "nightly is here but cargo-fuzz is not (`cargo +nightly fuzz --version` failed)".into())),
        "auto" if nightly_build_cached() => Ok((
            "nightly",
            "cargo +nightly fuzz works and its build is cached".into(),
        )),
        "auto" => Ok((
            "stable",
            "cargo +nightly fuzz works but is not built yet (about 4 min cold); \
             DDGI_FUZZ=nightly builds and uses it"
                .into(),
        )),
        other => Err(anyhow::anyhow!("DDGI_FUZZ={other}: use auto, stable or nightly")),
    }
}

/// Run `command`, echo its stdout and stderr, and sum the executions in the
/// `fuzz: <target>: <n> executions` lines that both drivers print.
fn run_counting(mut command: Command) -> anyhow::Result<(bool, u64)> {
    let mut child = command
        .current_dir(crate::util::root())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()?;
    let mut executions = 0u64;
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            println!("{line}");
            if let Some(rest) = line.strip_prefix("fuzz: ") {
                let mut words = rest.split_whitespace();
                if let (Some(_target), Some(n), Some("executions")) =
                    (words.next(), words.next(), words.next())
                {
                    executions = executions.saturating_add(n.parse::<u64>().unwrap_or(0));
                }
            }
        }
    }
    let status = child.wait()?;
    Ok((status.success(), executions))
}

/// Fuzz every target; a crash, a hang or a driver that fails to build is
/// `crashed` (so the suite fails), a bad `DDGI_FUZZ` an error.
pub fn run() -> anyhow::Result<FuzzReport> {
    let seconds = crate::args::env("DDGI_FUZZ_SECONDS", "30").map_err(anyhow::Error::msg)?;
    // At least a second per target, at most a day.
    let seconds: u64 =
        crate::args::count("DDGI_FUZZ_SECONDS", &seconds, 1, 86_400).map_err(anyhow::Error::msg)?;
    let seconds = seconds.to_string();
    let (mode, why) = choose()?;
    println!(
        "\n==> fuzz: {mode} driver, {seconds} s per target ({})\n    because {why}",
        TARGETS.join(", ")
    );
    let command = if mode == "nightly" {
        let mut c = Command::new("bash");
        c.arg("fuzz/run-ci.sh").arg(&seconds);
        c
    } else {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut c = Command::new(cargo);
        c.args([
            "run",
            "-q",
            "-p",
            "ddgi-fuzz-targets",
            "--bin",
            "fuzz-stable",
            "--",
            "--seconds",
            &seconds,
        ]);
        c
    };
    let (ok, executions) = run_counting(command)?;
    println!(
        "fuzz ({mode}): {executions} executions over {} targets, {}",
        TARGETS.len(),
        if ok { "no crash" } else { "FAILED" }
    );
    Ok(FuzzReport {
        mode,
        executions,
        crashed: !ok,
    })
}
