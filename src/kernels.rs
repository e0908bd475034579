//! THE kernel table: one row per WGSL file, from which everything else is
//! derived (the embedded sources, the `KernelId` of every entry point, `ALL`,
//! and the paths of each row's twin, case and snapshots). The library's rows
//! are its production kernels; the conformance crate adds the test-only ones
//! (`kernels/conform/`) with the same macro. The naming rule the paths
//! follow is worded once, in kernels/README.md.

/// One compute entry point of one file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct KernelId {
    pub file: &'static str,
    pub entry: &'static str,
    /// The file's text when a table outside this crate embedded it (the
    /// conformance kernels); `None`: looked up in the library's table ([`ROWS`]).
    pub text: Option<&'static str>,
}

impl KernelId {
    pub const fn new(file: &'static str, entry: &'static str) -> Self {
        Self {
            file,
            entry,
            text: None,
        }
    }

    /// A kernel whose file's text comes with it (see [`crate::kernel_table!`]).
    pub const fn embedded(file: &'static str, entry: &'static str, text: &'static str) -> Self {
        Self {
            file,
            entry,
            text: Some(text),
        }
    }

    /// `conform/octahedral.wgsl` + `encode` -> `conform/octahedral/encode`,
    /// the stem that translated outputs are written under.
    pub fn stem(&self) -> String {
        format!("{}/{}", self.file.trim_end_matches(".wgsl"), self.entry)
    }
}

impl std::fmt::Display for KernelId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.stem())
    }
}

/// One row of a kernel table: a WGSL file and what its stem names.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// `octahedral` for `kernels/conform/octahedral.wgsl`.
    pub stem: &'static str,
    /// Relative to `kernels/`: `conform/octahedral.wgsl`.
    pub file: &'static str,
    pub text: &'static str,
    /// Compute entry points; empty for a lib module.
    pub entries: &'static [&'static str],
    /// The CPU twin, relative to the workspace root.
    pub twin: &'static str,
}

impl Row {
    /// The conformance case, relative to the workspace root (kernels only).
    pub fn case(&self) -> String {
        format!("tests/src/cases/{}.rs", self.stem)
    }

    /// Translated outputs of one entry point: `kernels/out/<this>.{spv,...}`.
    pub fn snapshot(&self, entry: &str) -> String {
        format!("{}/{entry}", self.file.trim_end_matches(".wgsl"))
    }
}

/// The last of `paths`: the default twin unless a row names another.
#[doc(hidden)]
pub const fn last(paths: &[&'static str]) -> &'static str {
    paths[paths.len() - 1]
}

/// Declares a kernel table in the invoking module. `root` is `kernels/`
/// relative to the invoking file, `dir` the rows' folder inside it; `lib`
/// rows are modules without entry points (twin `src/reference/<stem>.rs`
/// unless `=> "path"` names another). Each kernel row `stem [entry, ...]`
/// yields `stem::entry: KernelId`, and the module gets `ROWS`, `SOURCES`
/// and `ALL` (every entry point, in row order).
#[macro_export]
macro_rules! kernel_table {
    (
        root $root:literal; dir $dir:literal;
        lib [$($lib:ident $(=> $lib_twin:literal)?),* $(,)?];
        kernels [$($stem:ident [$($entry:ident),* $(,)?]),* $(,)?] $(;)?
    ) => {
        $(
            #[allow(non_upper_case_globals)]
            pub mod $stem {
                use $crate::kernels::KernelId;
                pub const FILE: &str = concat!($dir, stringify!($stem), ".wgsl");
                pub const TEXT: &str =
                    include_str!(concat!($root, $dir, stringify!($stem), ".wgsl"));
                $(pub const $entry: KernelId = KernelId::embedded(FILE, stringify!($entry), TEXT);)*
            }
        )*

        /// Every row: lib modules first, then kernels.
        pub const ROWS: &[$crate::kernels::Row] = &[
            $($crate::kernels::Row {
                stem: stringify!($lib),
                file: concat!("lib/", stringify!($lib), ".wgsl"),
                text: include_str!(concat!($root, "lib/", stringify!($lib), ".wgsl")),
                entries: &[],
                twin: $crate::kernels::last(&[
                    concat!("src/reference/", stringify!($lib), ".rs") $(, $lib_twin)?
                ]),
            },)*
            $($crate::kernels::Row {
                stem: stringify!($stem),
                file: $stem::FILE,
                text: $stem::TEXT,
                entries: &[$(stringify!($entry)),*],
                twin: concat!("src/reference/", stringify!($stem), ".rs"),
            },)*
        ];

        /// Every entry point of the kernel rows.
        pub const ALL: &[$crate::kernels::KernelId] = &[$($($stem::$entry,)*)*];
    };
}

kernel_table! {
    root "../kernels/"; dir "";
    lib [
        float, octahedral, sfib, encode, bvh, shade, volume => "src/volume.rs",
        probe_state => "src/volume.rs", irradiance, ray_span => "src/reference/budget.rs",
    ];
    kernels [
        budget [allocate_rays],
        trace [main],
        blend [blend_irradiance, blend_distance],
        gather [main],
        camera [main],
        probes [relocate, classify],
    ];
}

/// The embedded text of `kernels/<path>`, for this crate's rows.
pub fn source(path: &str) -> Option<&'static str> {
    ROWS.iter().find(|r| r.file == path).map(|r| r.text)
}

/// The files `rows` name that are missing under the workspace `root`: each
/// row's WGSL file and twin, and a kernel row's case.
pub fn missing_files(rows: &[Row], root: &std::path::Path) -> Vec<String> {
    let mut missing = Vec::new();
    for row in rows {
        let mut paths = vec![format!("kernels/{}", row.file), row.twin.to_string()];
        if !row.entries.is_empty() {
            paths.push(row.case());
        }
        missing.extend(paths.into_iter().filter(|p| !root.join(p).is_file()));
    }
    missing
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_row_has_its_files() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        assert_eq!(
            super::missing_files(super::ROWS, root),
            Vec::<String>::new()
        );
    }
}
