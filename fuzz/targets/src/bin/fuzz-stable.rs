//! The fuzz targets on the stable toolchain (see the driver's module doc
//! for what it does and does not do), for `cargo xtask test` on machines
//! without nightly:
//!
//!   fuzz-stable [--seconds N] [--seed S] [--runs N] [target ...]
//!
//! Seeds come from fuzz/seeds/<target>/ and, when present, cargo-fuzz's
//! fuzz/corpus/<target>/. Prints one `fuzz: <target>: ...` line per target
//! with its execution count; a panic writes the input to
//! fuzz/artifacts/<target>/ and exits 1, an input running past 20 s exits 1
//! naming the seed and run count that replay it.

use ddgi_fuzz_targets::driver::{self, Config, Progress};
use ddgi_fuzz_targets::{Target, TARGETS};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

const HANG: Duration = Duration::from_secs(20);

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("fuzz"), Path::to_path_buf)
}

/// Every file of the target's seed and corpus folders, in name order so a
/// run replays.
fn seeds(target: &str) -> Vec<Vec<u8>> {
    let mut files = Vec::new();
    for dir in ["seeds", "corpus"] {
        if let Ok(entries) = std::fs::read_dir(fuzz_dir().join(dir).join(target)) {
            files.extend(entries.flatten().map(|e| e.path()).filter(|p| p.is_file()));
        }
    }
    files.sort();
    files.iter().filter_map(|p| std::fs::read(p).ok()).collect()
}

/// Exit the process when one execution runs past [`HANG`]: a loop that
/// never returns cannot be caught like a panic.
fn watchdog(name: &'static str, seed: u64, progress: Arc<Progress>) {
    let started = std::time::Instant::now();
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_millis(500));
        let since = progress
            .busy_since_ms
            .load(std::sync::atomic::Ordering::Relaxed);
        let now = started.elapsed().as_millis() as u64;
        if since != u64::MAX && now.saturating_sub(since) > HANG.as_millis() as u64 {
            let run = progress
                .executions
                .load(std::sync::atomic::Ordering::Relaxed)
                + 1;
            eprintln!(
                "fuzz: {name}: HANG: execution {run} ran past {} s; replay with \
                 fuzz-stable --seed {seed} --runs {run} {name}",
                HANG.as_secs()
            );
            std::process::exit(1);
        }
    });
}

fn parse(args: &[String]) -> Result<(Config, Vec<Target>), String> {
    let mut config = Config {
        time: Duration::from_secs(30),
        runs: None,
        // A new sequence each run unless asked for one: over many CI runs
        // that covers more ground; the seed is printed for replay.
        seed: std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64),
    };
    let mut targets = Vec::new();
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |what: &str| {
            it.next()
                .and_then(|v| v.parse::<u64>().ok())
                .ok_or_else(|| format!("{what} needs a number"))
        };
        match arg.as_str() {
            "--seconds" => config.time = Duration::from_secs(value("--seconds")?),
            "--seed" => config.seed = value("--seed")?,
            "--runs" => config.runs = Some(value("--runs")?),
            name => targets.push(
                *TARGETS
                    .iter()
                    .find(|t| t.name == name)
                    .ok_or_else(|| format!("no fuzz target `{name}`"))?,
            ),
        }
    }
    if targets.is_empty() {
        targets = TARGETS.to_vec();
    }
    Ok((config, targets))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (config, targets) = match parse(&args) {
        Ok(parsed) => parsed,
        Err(e) => {
            eprintln!("fuzz-stable: {e}");
            return ExitCode::from(2);
        }
    };
    let mut failed = false;
    for target in targets {
        let seeds = seeds(target.name);
        let progress = Arc::new(Progress::default());
        watchdog(target.name, config.seed, progress.clone());
        let report = driver::run(&target, seeds.clone(), &config, &progress);
        let secs = report.elapsed.as_secs_f64();
        println!(
            "fuzz: {}: {} executions in {secs:.1} s ({:.0}/s); {} refused early, {} refused by \
             validation, {} accepted; {} seeds, {} kept, {} outcomes; seed {}",
            target.name,
            report.executions,
            report.executions as f64 / secs.max(1e-9),
            report.depths[0],
            report.depths[1],
            report.depths[2],
            seeds.len(),
            report.corpus,
            report.outcomes,
            config.seed,
        );
        if let Some(crash) = report.crash {
            failed = true;
            let dir = fuzz_dir().join("artifacts").join(target.name);
            let file = dir.join(format!("crash-stable-{}-{}", config.seed, crash.execution));
            let saved = std::fs::create_dir_all(&dir)
                .and_then(|()| std::fs::write(&file, &crash.input))
                .map_or_else(
                    |e| format!("(not saved: {e})"),
                    |()| file.display().to_string(),
                );
            println!(
                "fuzz: {}: CRASH at execution {}: {}; input {saved}; replay with \
                 fuzz-stable --seed {} --runs {} {}",
                target.name,
                crash.execution,
                crash.message,
                config.seed,
                crash.execution,
                target.name
            );
        }
    }
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
