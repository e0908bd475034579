//! `cargo xtask bench [--out DIR] [--block-order]`, `bench trace`, `bench probes [--out
//! DIR]`, `bench sweep ...`: the benchmarks. In a debug build each reruns
//! itself in release first (the CPU twin's numbers mean nothing
//! unoptimised). A benchmark reports; it never asserts.

mod anchor;
mod browser;
mod embree;
mod kernels;
mod probes;
mod scaling;
mod trace;
mod trace_workload;

use clap::{Args, Subcommand};
use std::path::PathBuf;

#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true, args_override_self = true)]
pub struct BenchArgs {
    #[command(subcommand)]
    command: Option<BenchCommand>,
    /// Where bench.json goes [default: <workspace>/target/ddgi]
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Time the backends one block after another instead of interleaved
    /// (to compare: a drift in load then reads as a backend difference)
    #[arg(long)]
    block_order: bool,
}

#[derive(Subcommand, Debug)]
enum BenchCommand {
    /// Probe-ray throughput per backend on cornell and the maze at three sizes, with Embree as the CPU anchor
    Trace,
    /// Trace time without and with probe classification on a maze, per grid height
    Probes {
        /// Where bench_probes.json goes [default: <workspace>/target/ddgi/bench]
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Speed against error vs the path-traced ground truth (target/ddgi/sweep.*)
    Sweep(crate::sweep::SweepArgs),
}

/// Run the benchmark `args` name; `raw` is the command line after `bench`,
/// handed as it is to the release build.
pub fn run(args: BenchArgs, raw: &[String]) -> anyhow::Result<()> {
    if cfg!(debug_assertions) {
        // The drivers first: without them every GPU row would be skipped.
        crate::test::ensure_packages()?;
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = std::process::Command::new(cargo)
            .args(["run", "--release", "--quiet", "-p", "xtask", "--", "bench"])
            .args(raw)
            .current_dir(crate::util::root())
            .status()
            .map_err(|e| anyhow::anyhow!("cargo run --release: {e}"))?;
        anyhow::ensure!(status.success(), "release bench failed");
        return Ok(());
    }
    let root = crate::util::root();
    match args.command {
        None => {
            let order = if args.block_order {
                crate::measure::Order::Block
            } else {
                crate::measure::Order::Interleaved
            };
            kernels::run(args.out.unwrap_or_else(|| root.join("target/ddgi")), order)
        }
        Some(BenchCommand::Trace) => trace::run(),
        Some(BenchCommand::Probes { out }) => {
            probes::run(out.unwrap_or_else(|| root.join("target/ddgi/bench")))
        }
        Some(BenchCommand::Sweep(a)) => crate::sweep::run(a),
    }
}
