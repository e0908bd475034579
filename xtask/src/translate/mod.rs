//! `cargo xtask translate`: every kernel's SPIR-V (binary and disassembly),
//! GLSL and MSL under kernels/out/, checked in like naga's snapshots, then
//! validated by the external validators. `--check` compares instead of
//! writing; the files and the comparison are ddgi::toolchain::snapshot's,
//! which a unit test also runs under plain `cargo test`.

use ddgi::toolchain::snapshot::{self, Stale};
use std::path::PathBuf;
use std::process::Command;

fn out_dir() -> PathBuf {
    crate::util::root().join(snapshot::SNAPSHOT_DIR)
}

enum Status {
    Ok,
    Failed(String),
    Written,
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(match self {
            Status::Ok => "ok",
            Status::Written => "written",
            Status::Failed(_) => "FAILED",
        })
    }
}

fn tool(program: &str, args: &[&str]) -> Status {
    match Command::new(program).args(args).output() {
        Ok(o) if o.status.success() => Status::Ok,
        Ok(o) => Status::Failed(format!(
            "{program} {}: {}{}",
            args.join(" "),
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )),
        Err(e) => Status::Failed(format!(
            "{program}: {e} (run `cargo xtask test` to install it)"
        )),
    }
}

pub fn run(check: bool) -> Result<(), String> {
    let dir = out_dir();
    let all =
        snapshot::all_snapshot_files(ddgi_conformance::kernels::ALL).map_err(|e| e.to_string())?;
    let expected: Vec<_> = all.iter().flat_map(|(_, files)| files.clone()).collect();
    // One comparison for `--check`, the write and the unit test
    // (ddgi::toolchain::snapshot's kernels_out_is_fresh).
    let stale = snapshot::compare(&dir, &expected);
    if !check {
        let bytes = |rel: &str| expected.iter().find(|(p, _)| p == rel).map(|(_, b)| b);
        for entry in &stale {
            let rel = entry.path();
            let path = dir.join(rel);
            match entry {
                Stale::Missing(_) | Stale::Differs(_) => {
                    if let Some(parent) = path.parent() {
                        std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
                    }
                    let contents = bytes(rel).ok_or_else(|| format!("{rel}: not expected"))?;
                    std::fs::write(&path, contents).map_err(|e| format!("{rel}: {e}"))?;
                }
                Stale::Stray(_) => {
                    let _ = std::fs::remove_file(&path);
                }
            }
        }
    }
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    for (kernel, _) in &all {
        let id = kernel.id;
        let stem = dir.join(id.stem());
        let file = |ext: &str| format!("{}.{ext}", stem.display());
        let missing = |ext: &str| check && !std::path::Path::new(&file(ext)).exists();
        let spv = if missing("spv") {
            Status::Failed("missing".into())
        } else {
            tool("spirv-val", &["--target-env", "vulkan1.1", &file("spv")])
        };
        let glsl = tool("glslangValidator", &[&file("450.comp")]);
        let glsl_es = tool("glslangValidator", &[&file("310es.comp")]);
        for status in [&spv, &glsl, &glsl_es] {
            if let Status::Failed(why) = status {
                failures.push(format!("{id}: {why}"));
            }
        }
        rows.push((id.to_string(), spv, glsl, glsl_es, Status::Written));
    }
    println!(
        "{:<42} {:<6} {:<10} {:<10} {:<10} {:<8}",
        "kernel", "naga", "SPIR-V 1.3", "GLSL 450", "GLSL ES", "MSL 2.1"
    );
    for (name, spv, glsl, es, msl) in &rows {
        println!(
            "{name:<42} {:<6} {spv:<10} {glsl:<10} {es:<10} {msl:<8}",
            "ok"
        );
    }
    println!("(SPIR-V: spirv-val --target-env vulkan1.1 on .spv, disassembly in .spvasm; GLSL: glslangValidator; MSL: written, no validator on this machine)");
    if check && !stale.is_empty() {
        failures.push(snapshot::stale_report(&stale));
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("\n"))
    }
}
