//! `cargo xtask <command>`: the project's tasks.
//!
//!   translate [--check]   write (or check) kernels/out/ and validate it
//!   conform               every kernel x every backend vs the CPU twin
//!   bench [--out DIR]     kernels x backends with ratios, scaling, spirv-opt (release)
//!   bench trace           probe-ray throughput per backend (release build)
//!   bench sweep           speed against error vs the ground truth (release build)
//!   eval --scene S --points P.json   converged irradiance at points, as JSON
//!   test                  install/check tools, then the whole suite
//!   fuzz                  every fuzz target, bounded (DDGI_FUZZ, DDGI_FUZZ_SECONDS)
//!   demo                  the main job: converged pictures and a report
//!   scene info <target>   a built-in scene's or a glTF file's contents
//!
//! Arguments are read as UTF-8: one that is not exits 2 naming its
//! position; so does an unknown command or an argument a command does not
//! take. Values are bounded where they are read (args.rs).

mod args;
mod bench;
mod bench_anchor;
mod bench_kernels;
mod bench_probes;
mod bench_scaling;
mod conform;
mod demo;
mod demo_dynamic;
mod demo_images;
mod demo_report;
mod embree;
mod eval;
mod eval_points;
mod fuzz;
mod scene;
mod sweep;
mod sweep_args;
mod sweep_plot;
mod sweep_report;
mod tools;
mod translate;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask <translate [--check] | conform | bench trace | fuzz | \
    eval --scene S --points P | test | demo | scene info <builtin name | file.gltf | file.glb>>";

fn main() -> ExitCode {
    let args = match args::utf8(std::env::args_os().skip(1)) {
        Ok(args) => args,
        Err(e) => {
            eprintln!("xtask: {e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    let rest: Vec<&str> = args.iter().skip(1).map(String::as_str).collect();
    let result = match (args.first().map(String::as_str), rest.as_slice()) {
        (Some("translate"), []) => translate::run(false),
        (Some("translate"), ["--check"]) => translate::run(true),
        (Some("conform"), []) => conform::run(),
        (Some("bench"), _) => bench::run(&rest),
        (Some("eval"), _) => eval::run(&rest),
        (Some("test"), []) => tools::test(),
        (Some("fuzz"), []) => fuzz::run().and_then(|r| {
            if r.crashed {
                Err("a fuzz target crashed".into())
            } else {
                Ok(())
            }
        }),
        (Some("demo"), []) => demo::run(),
        (Some("scene"), _) => scene::run(&rest),
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (xtask lives one level below it).
pub fn root() -> std::path::PathBuf {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}
