//! What the `webgpu-chromium` row needs: Debian's chromium, node 20+
//! (playwright-core 1.66 asks for it) and the harness's npm package,
//! installed into tests/webgpu/node_modules from the committed lockfile.

use super::{is_root, on_path};
use ddgi_conformance::webgpu;
use std::process::Command;

fn ok(c: &mut Command) -> bool {
    c.status().map(|s| s.success()).unwrap_or(false)
}

fn apt_install(packages: &[&str]) -> Result<(), String> {
    let line = format!("apt-get install -y {}", packages.join(" "));
    if !is_root() || !on_path("apt-get") {
        return Err(format!("not root with apt-get: run `sudo {line}`"));
    }
    println!("tools: installing {} with apt-get", packages.join(", "));
    let env = [("DEBIAN_FRONTEND", "noninteractive")];
    if ok(Command::new("apt-get").args(["update", "-q"]).envs(env))
        && ok(Command::new("apt-get")
            .args(["install", "-y", "-q"])
            .args(packages)
            .envs(env))
    {
        Ok(())
    } else {
        Err(format!("apt-get failed: run `{line}` by hand"))
    }
}

/// node's major version, if node runs.
fn node_major() -> Option<u32> {
    let out = Command::new("node").arg("--version").output().ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    text.trim()
        .trim_start_matches('v')
        .split('.')
        .next()?
        .parse()
        .ok()
}

fn ensure_all() -> Result<(), String> {
    let chromium = std::path::Path::new("/usr/bin/chromium").is_file() || on_path("chromium");
    if !chromium && std::env::var_os(webgpu::CHROMIUM_ENV).is_none() {
        apt_install(&["chromium"])?;
    }
    if !on_path("node") || !on_path("npm") {
        apt_install(&["nodejs", "npm"])?;
    }
    match node_major() {
        Some(v) if v >= 20 => {}
        v => {
            return Err(format!(
                "node {v:?} is older than 20, which playwright-core 1.66 needs"
            ))
        }
    }
    let dir = webgpu::harness_dir();
    if !dir
        .join("node_modules/playwright-core/package.json")
        .is_file()
    {
        println!("tools: npm ci in {} (playwright-core)", dir.display());
        let mut npm = Command::new("npm");
        npm.args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&dir);
        if !ok(&mut npm) {
            return Err(format!("npm ci failed in {}", dir.display()));
        }
    }
    webgpu::find_tools().map(|_| ())
}

/// Installs what is missing where it can. `Ok(true)`: the row can run, and
/// the suite requires it to; `Ok(false)`: it will be skipped, reason printed.
pub fn ensure() -> bool {
    match ensure_all() {
        Ok(()) => {
            println!(
                "tools: chromium, node and playwright-core present ({} runs)",
                webgpu::ROW
            );
            true
        }
        Err(e) => {
            println!("tools: {} will be skipped: {e}", webgpu::ROW);
            false
        }
    }
}
