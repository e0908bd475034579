//! The checked-in translations under kernels/out/, like naga's snapshot
//! tests: which files a kernel translates to, and how a folder differs from
//! them. `cargo xtask translate` writes them (and `--check` compares);
//! the conformance crate's `kernels_out_is_fresh` checks the folder under
//! plain `cargo test` (it alone sees every kernel, the test-only ones too).

use super::{compile, spvasm, CompiledKernel, KernelError};
use crate::kernels::KernelId;
use std::collections::BTreeMap;
use std::path::Path;

/// The snapshot folder, relative to the repository root.
pub const SNAPSHOT_DIR: &str = "kernels/out";

/// The command that rewrites the snapshot folder.
pub const FIX_COMMAND: &str = "cargo xtask translate";

/// One snapshot file: its path relative to [`SNAPSHOT_DIR`] (`/`
/// separated) and its contents.
pub type SnapshotFile = (String, Vec<u8>);

/// The files one kernel translates to, relative to [`SNAPSHOT_DIR`]:
/// `<stem>.wgsl` (the composed source, includes spliced: what a WebGPU
/// implementation must be given, overrides as pipeline constants),
/// `<stem>.spv` (the binary, for spirv-val and other tools),
/// `<stem>.spvasm` (its disassembly, for review), `<stem>.450.comp`,
/// `<stem>.310es.comp` and `<stem>.metal`.
pub fn snapshot_files(kernel: &CompiledKernel) -> Vec<SnapshotFile> {
    let stem = kernel.id.stem();
    let spv: Vec<u8> = kernel.spirv.iter().flat_map(|w| w.to_le_bytes()).collect();
    vec![
        (format!("{stem}.wgsl"), kernel.wgsl.clone().into_bytes()),
        (format!("{stem}.spv"), spv),
        (
            format!("{stem}.spvasm"),
            spvasm::disassemble(&kernel.spirv).into_bytes(),
        ),
        (format!("{stem}.450.comp"), kernel.glsl.clone().into_bytes()),
        (
            format!("{stem}.310es.comp"),
            kernel.glsl_es.clone().into_bytes(),
        ),
        (format!("{stem}.metal"), kernel.msl.clone().into_bytes()),
    ]
}

/// Every kernel of `ids` compiled with no overrides, and the snapshot
/// files of all of them (the whole folder: `ddgi_conformance::kernels::ALL`,
/// the library's [`crate::kernels::ALL`] and the test-only kernels).
pub fn all_snapshot_files(
    ids: &[KernelId],
) -> Result<Vec<(CompiledKernel, Vec<SnapshotFile>)>, KernelError> {
    ids.iter()
        .map(|id| {
            let kernel = compile(*id, &[])?;
            let files = snapshot_files(&kernel);
            Ok((kernel, files))
        })
        .collect()
}

/// How one file of the snapshot folder differs from the translation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Stale {
    /// A file the translation writes is not there (path relative to the folder).
    Missing(String),
    /// It is there with other contents.
    Differs(String),
    /// A file is there that no kernel writes.
    Stray(String),
}

impl Stale {
    pub fn path(&self) -> &str {
        match self {
            Stale::Missing(p) | Stale::Differs(p) | Stale::Stray(p) => p,
        }
    }
}

impl std::fmt::Display for Stale {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stale::Missing(p) => write!(f, "{p} (missing)"),
            Stale::Differs(p) => write!(f, "{p} (differs from the translation)"),
            Stale::Stray(p) => write!(f, "{p} (no kernel writes it)"),
        }
    }
}

/// Compare `dir` with the expected files (paths relative to `dir`, `/`
/// separated): each missing or different file, then each stray one, in
/// path order. An empty list means the folder is fresh.
pub fn compare(dir: &Path, expected: &[SnapshotFile]) -> Vec<Stale> {
    let expected: BTreeMap<&str, &[u8]> = expected
        .iter()
        .map(|(p, b)| (p.as_str(), b.as_slice()))
        .collect();
    let mut stale = Vec::new();
    for (rel, bytes) in &expected {
        match std::fs::read(dir.join(rel)) {
            Ok(current) if current == *bytes => {}
            Ok(_) => stale.push(Stale::Differs(rel.to_string())),
            Err(_) => stale.push(Stale::Missing(rel.to_string())),
        }
    }
    let mut on_disk = Vec::new();
    files_under(dir, "", &mut on_disk);
    on_disk.sort();
    for rel in on_disk {
        if !expected.contains_key(rel.as_str()) {
            stale.push(Stale::Stray(rel));
        }
    }
    stale
}

/// The report for a stale folder: each file and the command that fixes it.
pub fn stale_report(stale: &[Stale]) -> String {
    let lines: Vec<String> = stale
        .iter()
        .map(|s| format!("  {SNAPSHOT_DIR}/{s}"))
        .collect();
    format!(
        "{SNAPSHOT_DIR}/ is stale, run `{FIX_COMMAND}`:\n{}",
        lines.join("\n")
    )
}

fn files_under(dir: &Path, prefix: &str, found: &mut Vec<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let rel = if prefix.is_empty() {
            name
        } else {
            format!("{prefix}/{name}")
        };
        if entry.file_type().is_ok_and(|t| t.is_dir()) {
            files_under(&entry.path(), &rel, found);
        } else {
            found.push(rel);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every instruction naga writes for our kernels is decoded in full.
    #[test]
    fn every_kernel_disassembles_without_raw_words() {
        for (kernel, _) in all_snapshot_files(crate::kernels::ALL).unwrap_or_else(|e| panic!("{e}"))
        {
            let text = spvasm::disassemble(&kernel.spirv);
            let raw: Vec<&str> = text
                .lines()
                .filter(|l| l.ends_with(spvasm::UNDECODED) || l.starts_with("; truncated"))
                .collect();
            assert!(raw.is_empty(), "{}: {raw:#?}", kernel.id);
        }
    }

    #[test]
    fn compare_names_missing_different_and_stray_files() {
        let dir = std::env::temp_dir().join(format!("ddgi-snapshot-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        std::fs::write(dir.join("sub/same.txt"), "a").unwrap();
        std::fs::write(dir.join("sub/changed.txt"), "old").unwrap();
        std::fs::write(dir.join("stray.txt"), "x").unwrap();
        let expected = [
            ("sub/same.txt".to_string(), b"a".to_vec()),
            ("sub/changed.txt".to_string(), b"new".to_vec()),
            ("sub/gone.txt".to_string(), b"g".to_vec()),
        ];
        let stale = compare(&dir, &expected);
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(
            stale,
            [
                Stale::Differs("sub/changed.txt".into()),
                Stale::Missing("sub/gone.txt".into()),
                Stale::Stray("stray.txt".into()),
            ]
        );
        let report = stale_report(&stale);
        assert!(report.contains("kernels/out/sub/changed.txt"), "{report}");
        assert!(report.contains("run `cargo xtask translate`"), "{report}");
    }
}
