//! `cargo xtask translate`: every kernel's SPIR-V, GLSL and MSL under
//! kernels/out/, checked in like naga's snapshots, then validated by the
//! external validators. `--check` compares instead of writing.

use ddgi_conformance::kernels;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The files one kernel translates to, relative to kernels/out/.
fn outputs(kernel: &ddgi::CompiledKernel) -> Vec<(String, Vec<u8>)> {
    let stem = kernel.id.stem();
    vec![
        (format!("{stem}.spv"), bytemuck_bytes(&kernel.spirv)),
        (format!("{stem}.450.comp"), kernel.glsl.clone().into_bytes()),
        (
            format!("{stem}.310es.comp"),
            kernel.glsl_es.clone().into_bytes(),
        ),
        (format!("{stem}.metal"), kernel.msl.clone().into_bytes()),
    ]
}

fn bytemuck_bytes(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

fn out_dir() -> PathBuf {
    crate::root().join("kernels/out")
}

fn existing_files(dir: &Path, base: &Path, found: &mut BTreeSet<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            existing_files(&path, base, found);
        } else if let Ok(rel) = path.strip_prefix(base) {
            found.insert(rel.to_string_lossy().into_owned());
        }
    }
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
    let mut expected = BTreeSet::new();
    let mut stale = Vec::new();
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    for id in kernels::ALL {
        let kernel = ddgi::compile(*id, &[]).map_err(|e| e.to_string())?;
        for (rel, bytes) in outputs(&kernel) {
            let path = dir.join(&rel);
            expected.insert(rel.clone());
            let current = std::fs::read(&path).ok();
            if current.as_deref() != Some(bytes.as_slice()) {
                if check {
                    stale.push(rel);
                } else {
                    if let Some(parent) = path.parent() {
                        std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
                    }
                    std::fs::write(&path, &bytes).map_err(|e| format!("{rel}: {e}"))?;
                }
            }
        }
        let stem = dir.join(id.stem());
        let file = |ext: &str| format!("{}.{ext}", stem.display());
        let spv = if check && !Path::new(&file("spv")).exists() {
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
    let mut on_disk = BTreeSet::new();
    existing_files(&dir, &dir, &mut on_disk);
    for orphan in on_disk.difference(&expected) {
        if check {
            stale.push(format!("{orphan} (no kernel writes it)"));
        } else {
            let _ = std::fs::remove_file(dir.join(orphan));
        }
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
    println!("(SPIR-V: spirv-val --target-env vulkan1.1; GLSL: glslangValidator; MSL: written, no validator on this machine)");
    if !stale.is_empty() {
        failures.push(format!(
            "kernels/out/ is stale, run `cargo xtask translate`:\n  {}",
            stale.join("\n  ")
        ));
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("\n"))
    }
}
