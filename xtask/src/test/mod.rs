//! What `cargo xtask test` (and demo) need on the machine, and the suite.

mod browser;

use std::path::Path;
use std::process::Command;

/// Debian packages: lavapipe and the Vulkan loader, the validation layer,
/// the SPIR-V and GLSL validators, and Mesa's EGL/GL for the GL backend.
const PACKAGES: &[&str] = &[
    "mesa-vulkan-drivers",
    "libvulkan1",
    "vulkan-validationlayers",
    "spirv-tools",
    "glslang-tools",
    "libegl1",
    "libegl-mesa0",
    "libgl1-mesa-dri",
];

fn any_file(dir: &str, prefix: &str) -> bool {
    std::fs::read_dir(dir)
        .map(|d| {
            d.flatten()
                .any(|e| e.file_name().to_string_lossy().starts_with(prefix))
        })
        .unwrap_or(false)
}

pub(crate) fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .map(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
        .unwrap_or(false)
}

pub(crate) fn library(name: &str) -> bool {
    [
        "/usr/lib/x86_64-linux-gnu",
        "/usr/lib/aarch64-linux-gnu",
        "/usr/lib",
        "/usr/lib64",
    ]
    .iter()
    .any(|d| Path::new(d).join(name).exists())
}

/// What is missing, by the package that provides it.
fn missing() -> Vec<&'static str> {
    let checks: [(&str, bool); 8] = [
        (
            "mesa-vulkan-drivers",
            any_file("/usr/share/vulkan/icd.d", "lvp_icd"),
        ),
        ("libvulkan1", library("libvulkan.so.1")),
        (
            "vulkan-validationlayers",
            Path::new("/usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json")
                .exists(),
        ),
        ("spirv-tools", on_path("spirv-val")),
        ("glslang-tools", on_path("glslangValidator")),
        ("libegl1", library("libEGL.so.1")),
        ("libegl-mesa0", library("libEGL_mesa.so.0")),
        ("libgl1-mesa-dri", library("dri/swrast_dri.so")),
    ];
    checks
        .iter()
        .filter(|(_, ok)| !ok)
        .map(|(p, _)| *p)
        .collect()
}

pub(crate) fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
        .unwrap_or(false)
}

/// Install the packages when missing and we are root with apt-get;
/// otherwise say the one command that would.
pub fn ensure_packages() -> anyhow::Result<()> {
    let missing = missing();
    if missing.is_empty() {
        println!("tools: lavapipe, Vulkan loader, validation layer, spirv-val, glslangValidator, EGL present");
        return Ok(());
    }
    let command = format!("apt-get install -y {}", PACKAGES.join(" "));
    if !is_root() || !on_path("apt-get") {
        return Err(anyhow::anyhow!(
            "missing {}: run `sudo {command}`",
            missing.join(", ")
        ));
    }
    println!("tools: installing {} with apt-get", missing.join(", "));
    let ok = |c: &mut Command| c.status().map(|s| s.success()).unwrap_or(false);
    let env = [("DEBIAN_FRONTEND", "noninteractive")];
    if !ok(Command::new("apt-get").args(["update", "-q"]).envs(env))
        || !ok(Command::new("apt-get")
            .args(["install", "-y", "-q"])
            .args(PACKAGES)
            .envs(env))
    {
        return Err(anyhow::anyhow!("apt-get failed: run `{command}` by hand"));
    }
    let still = self::missing();
    if still.is_empty() {
        Ok(())
    } else {
        Err(anyhow::anyhow!(
            "still missing after apt-get: {}",
            still.join(", ")
        ))
    }
}

fn cargo(args: &[&str]) -> anyhow::Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    println!("\n==> cargo {}", args.join(" "));
    let status = Command::new(cargo)
        .args(args)
        .current_dir(crate::util::root())
        .status()?;
    if status.success() {
        Ok(())
    } else {
        Err(anyhow::anyhow!("cargo {} failed", args.join(" ")))
    }
}

/// The whole suite: tools, snapshot freshness and validators, formatting,
/// lints, then every test (unit, conformance on every backend).
pub fn run() -> anyhow::Result<()> {
    ensure_packages()?;
    // Installed, the browser row must run (a missing browser then fails
    // the suite); not installable here, it is skipped with the reason.
    if browser::ensure() {
        std::env::set_var(ddgi_conformance::webgpu::REQUIRED_ENV, "1");
    }
    // libwayland (asked by Mesa's Vulkan device-select layer for the
    // compositor's GPU) complains on stderr without it; give the tests a
    // private one. ddgi_targets quiets this for what it opens, but the
    // backends' own tests open wgpu directly.
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let dir = std::env::temp_dir().join("ddgi-xdg-runtime");
        let _ = std::fs::create_dir_all(&dir);
        std::env::set_var("XDG_RUNTIME_DIR", &dir);
    }
    println!("\n==> kernels/out/ fresh and valid");
    crate::translate::run(true).map_err(anyhow::Error::msg)?;
    cargo(&["fmt", "--all", "--", "--check"])?;
    cargo(&[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ])?;
    // The library's rustdoc, with broken links as errors.
    std::env::set_var("RUSTDOCFLAGS", "-D warnings");
    cargo(&[
        "doc",
        "--no-deps",
        "-p",
        "ddgi",
        "-p",
        "ddgi-wgpu",
        "-p",
        "ddgi-ash",
        "-p",
        "ddgi-targets",
    ])?;
    std::env::remove_var("RUSTDOCFLAGS");
    let mut totals = cargo_test(&["--workspace"], &[])?;
    // The engine examples check their own answers and exit nonzero when
    // wrong: each counts as one test.
    for backend in ["ddgi-wgpu", "ddgi-ash"] {
        match cargo(&["run", "-q", "-p", backend, "--example", "engine"]) {
            Ok(()) => totals[0] += 1,
            Err(e) => {
                println!("example engine of {backend} failed: {e}");
                totals[1] += 1;
            }
        }
    }
    // Bounded fuzzing of every target; the run counts as one test.
    let fuzz = crate::fuzz::run()?;
    totals[usize::from(fuzz.crashed)] += 1;
    // The closing line CI reads, summed over every test binary.
    println!(
        "\nxtask test: {} passed, {} failed, {} skipped; fuzz ({} driver): {} executions{}",
        totals[0],
        totals[1],
        totals[2],
        fuzz.mode,
        fuzz.executions,
        if fuzz.crashed { ", FAILED" } else { "" }
    );
    if totals[1] > 0 || totals[0] == 0 {
        return Err(anyhow::anyhow!("the suite failed"));
    }
    Ok(())
}

/// `cargo test <args>` with `env` set, echoed as it runs, with libtest's
/// per-binary `test result:` lines summed into [passed, failed, ignored].
fn cargo_test(args: &[&str], env: &[(&str, &str)]) -> anyhow::Result<[u64; 3]> {
    use std::io::{BufRead, BufReader};
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let shown: Vec<String> = env.iter().map(|(k, v)| format!("{k}={v} ")).collect();
    println!("\n==> {}cargo test {}", shown.concat(), args.join(" "));
    let mut child = Command::new(cargo)
        .arg("test")
        .args(args)
        .arg("--no-fail-fast")
        .envs(env.iter().copied())
        .current_dir(crate::util::root())
        .stdout(std::process::Stdio::piped())
        .spawn()?;
    let mut totals = [0u64; 3];
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            println!("{line}");
            if let Some(rest) = line.strip_prefix("test result: ") {
                for (i, word) in ["passed", "failed", "ignored"].iter().enumerate() {
                    totals[i] += count_before(rest, word);
                }
            }
        }
    }
    let status = child.wait()?;
    if !status.success() && totals[1] == 0 {
        totals[1] = 1; // a build failure or crash counts as a failure
    }
    Ok(totals)
}

/// In "ok. 12 passed; 0 failed; ...", the number before `word`.
fn count_before(text: &str, word: &str) -> u64 {
    text.split(';')
        .filter_map(|part| {
            part.trim()
                .trim_start_matches("ok.")
                .trim_start_matches("FAILED.")
                .trim()
                .strip_suffix(word)
        })
        .filter_map(|n| n.trim().parse::<u64>().ok())
        .sum()
}
