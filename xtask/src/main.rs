//! `cargo xtask <command>`: the project's tasks.
//!
//!   translate [--check]   write (or check) kernels/out/ and validate it
//!   conform               every kernel x every backend vs the CPU twin
//!   test                  install/check tools, then the whole suite
//!   demo                  the main job (arrives with the demo issue)

mod conform;
mod tools;
mod translate;

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest: Vec<&str> = args.iter().skip(1).map(String::as_str).collect();
    let result = match args.first().map(String::as_str) {
        Some("translate") => translate::run(rest.contains(&"--check")),
        Some("conform") => conform::run(),
        Some("test") => tools::test(),
        Some("demo") => demo(),
        _ => {
            eprintln!("usage: cargo xtask <translate [--check] | conform | test | demo>");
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

fn demo() -> Result<(), String> {
    tools::ensure_packages()?;
    println!(
        "ddgi demo: the rendered comparison (direct, flat ambient, classic probes, DDGI, \
         path-traced truth) arrives with the demo issue. What runs today: \
         `cargo xtask conform` (every kernel on every backend) and `cargo xtask translate`."
    );
    conform::run()
}

/// The workspace root (xtask lives one level below it).
pub fn root() -> std::path::PathBuf {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}
