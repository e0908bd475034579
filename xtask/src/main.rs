//! `cargo xtask <command>`: the project's tasks. `cargo xtask --help`
//! lists them, `cargo xtask <command> --help` their flags and defaults.
//!
//! One folder per command (bench/, conform/, demo/, eval/, fuzz/, scene/,
//! serve/, sweep/ for `bench sweep`, test/, translate/); util.rs holds what several
//! share, measure.rs the timing harness of bench/ and sweep/, args.rs the
//! bounded readers every flag's value goes through.
//!
//! Arguments are read as UTF-8 first: one that is not exits 2 naming its
//! position, without its bytes. clap then parses them: an unknown command
//! or flag exits 2 with the usage; a value a flag refuses (args.rs: each
//! refusal names the flag, the value and the rule) exits 1, as a failed
//! command does.

mod args;
mod bench;
mod conform;
mod demo;
mod eval;
mod fuzz;
mod measure;
mod scene;
mod serve;
mod sweep;
mod test;
mod translate;
mod util;

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};
use std::error::Error as _;
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(
    name = "xtask",
    bin_name = "cargo xtask",
    about = "The project's tasks: kernel snapshots, conformance, benchmarks, evaluation, demo",
    disable_help_subcommand = true
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Write kernels/out/ (every kernel's WGSL, SPIR-V, GLSL, MSL) and validate it
    Translate {
        /// Check that kernels/out/ is fresh instead of writing it
        #[arg(long)]
        check: bool,
    },
    /// Every kernel x every backend (and WebGPU in headless Chromium) against its CPU twin, as a table (target/ddgi/conform.json)
    Conform,
    /// Kernels x backends with ratios, scaling and spirv-opt; trace, probes and sweep below (release build)
    Bench(bench::BenchArgs),
    /// Converged irradiance at points, as JSON on stdout
    Eval(eval::EvalArgs),
    /// Install/check tools, then the whole suite (fmt, clippy, every test, fuzz)
    Test,
    /// Every fuzz target, bounded (DDGI_FUZZ=stable|nightly, DDGI_FUZZ_SECONDS per target, default 30)
    Fuzz,
    /// The main job: converged pictures against the truth and a report (target/ddgi/demo/)
    Demo,
    /// A built-in scene's or a glTF file's contents; or the scene as JSON
    Scene(scene::SceneArgs),
    /// Serve the demo's folder on 127.0.0.1 for the live WebGPU page (target/ddgi/demo/live/)
    Serve(serve::ServeArgs),
}

fn main() -> ExitCode {
    let args = match args::utf8(std::env::args_os().skip(1)) {
        Ok(args) => args,
        Err(e) => {
            eprintln!("xtask: {e}\nusage: cargo xtask <command> (cargo xtask --help lists them)");
            return ExitCode::from(2);
        }
    };
    let cli = match Cli::try_parse_from(
        std::iter::once("xtask").chain(args.iter().map(String::as_str)),
    ) {
        Ok(cli) => cli,
        // A value our readers refused: their message, as before clap.
        Err(e) if e.kind() == ErrorKind::ValueValidation && e.source().is_some() => {
            let why = e.source().map(|s| s.to_string()).unwrap_or_default();
            eprintln!("xtask: {why}");
            return ExitCode::FAILURE;
        }
        // --help (exit 0), or a usage error (exit 2, with the usage).
        Err(e) => e.exit(),
    };
    // Before any thread of ours starts: see ddgi_targets::quiet_display_probe.
    ddgi_targets::quiet_display_probe();
    let result = match cli.command {
        Command::Translate { check } => translate::run(check).map_err(anyhow::Error::msg),
        Command::Conform => conform::run(),
        Command::Bench(a) => bench::run(a, &args[1..]),
        Command::Eval(a) => eval::run(a),
        Command::Test => test::run(),
        Command::Fuzz => fuzz::run().and_then(|r| {
            anyhow::ensure!(!r.crashed, "a fuzz target crashed");
            Ok(())
        }),
        Command::Demo => demo::run(),
        Command::Scene(a) => scene::run(a),
        Command::Serve(a) => serve::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e:#}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_well_formed() {
        Cli::command().debug_assert();
    }
}
