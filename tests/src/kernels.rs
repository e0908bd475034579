//! The conformance crate's kernel table: test-only entry points
//! (`kernels/conform/`) over the library's lib modules, and `ALL`, every
//! kernel the toolchain translates (these, then the library's).

use ddgi::kernels::KernelId;

mod conform {
    ddgi::kernel_table! {
        root "../../kernels/"; dir "conform/";
        lib [];
        kernels [
            octahedral [encode, decode, texel_direction],
            sfib [probe_rays],
            encode [f32_roundtrip, f16_roundtrip, r11g11b10f_roundtrip, rgb9e5_roundtrip],
            bvh [closest_hit, any_hit],
        ];
    }
}

// Each row's module and ROWS; the `ALL` below shadows the rows' own.
pub use conform::*;

/// Every kernel `kernels/out/` holds: this crate's rows, then the library's.
pub const ALL: &[KernelId] = &chain::<{ conform::ALL.len() + ddgi::kernels::ALL.len() }>();

const fn chain<const N: usize>() -> [KernelId; N] {
    let (a, b) = (conform::ALL, ddgi::kernels::ALL);
    let mut out = [a[0]; N];
    let mut i = 0;
    while i < N {
        out[i] = if i < a.len() { a[i] } else { b[i - a.len()] };
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_row_has_its_files() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let missing = ddgi::kernels::missing_files(super::ROWS, &root);
        assert_eq!(missing, Vec::<String>::new());
    }

    /// As ddgi's test of its own rows (toolchain), for these.
    #[test]
    fn every_kernel_compiles_and_reflects() {
        for id in super::conform::ALL {
            let k = ddgi::compile(*id, &[]).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(k.workgroup_size, [64, 1, 1], "{id}");
            assert!(!k.bindings.is_empty(), "{id}");
            assert_eq!(k.spirv[0], 0x0723_0203, "{id}: SPIR-V magic");
        }
    }

    /// kernels/out/ holds exactly what the toolchain writes today, for
    /// every kernel (the library's and the test-only ones).
    #[test]
    fn kernels_out_is_fresh() {
        use ddgi::toolchain::snapshot;
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("..")
            .join(snapshot::SNAPSHOT_DIR);
        let all = snapshot::all_snapshot_files(super::ALL).unwrap_or_else(|e| panic!("{e}"));
        let expected: Vec<_> = all.into_iter().flat_map(|(_, files)| files).collect();
        let stale = snapshot::compare(&dir, &expected);
        assert!(stale.is_empty(), "{}", snapshot::stale_report(&stale));
    }
}
