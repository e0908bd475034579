//! wgpu's validation errors come back as errors, not panics, and a missing
//! adapter names the fix.

use ddgi::backend::{groups_1d, Backend, BackendError, BufferKind, Pass};
use ddgi_wgpu::{wgpu, KernelPath, WgpuBackend};

/// A conformance kernel (their table lives in ddgi-conformance).
fn octahedral(entry: &'static str) -> ddgi::kernels::KernelId {
    let text = include_str!("../../../kernels/conform/octahedral.wgsl");
    ddgi::kernels::KernelId::embedded("conform/octahedral.wgsl", entry, text)
}

#[test]
fn no_matching_adapter_names_the_fix() {
    let err = WgpuBackend::new(wgpu::Backend::Vulkan, KernelPath::Wgsl, "no such adapter")
        .err()
        .expect("no adapter has this name");
    assert!(
        matches!(&err, BackendError::NoDevice(m) if m.contains("apt-get install")),
        "{err}"
    );
}

#[test]
fn binding_a_uniform_buffer_as_storage_is_a_validation_error() {
    let backend = WgpuBackend::new(wgpu::Backend::Vulkan, KernelPath::Wgsl, "").expect("lavapipe");
    let compiled = ddgi::compile(octahedral("encode"), &[]).unwrap();
    let kernel = backend.create_kernel(&compiled).unwrap();
    let input = backend
        .create_buffer("in", 64, BufferKind::Uniform)
        .unwrap();
    let output = backend
        .create_buffer("out", 64, BufferKind::Storage)
        .unwrap();
    let pass = Pass {
        kernel: &kernel,
        bindings: vec![(0, &input), (1, &output)],
        workgroups: groups_1d(4, &compiled),
        indirect: None,
    };
    let err = backend.run(&[pass]).expect_err("wrong buffer usage");
    assert!(matches!(err, BackendError::Validation(_)), "{err}");
    // The device is still usable afterwards.
    let pass = Pass {
        kernel: &kernel,
        bindings: vec![(0, &output), (1, &output)],
        workgroups: [0, 1, 1],
        indirect: None,
    };
    let again = backend.run(&[pass]);
    assert!(
        again.is_err(),
        "aliasing read-only and read-write is refused too"
    );
    let fine = backend.create_buffer("fine", 16, BufferKind::Storage);
    assert!(fine.is_ok());
}

#[test]
fn a_run_longer_than_a_query_set_goes_untimed_instead_of_failing() {
    let backend = WgpuBackend::new(wgpu::Backend::Vulkan, KernelPath::Wgsl, "").expect("lavapipe");
    let compiled = ddgi::compile(octahedral("decode"), &[]).unwrap();
    let kernel = backend.create_kernel(&compiled).unwrap();
    let a = backend.create_buffer("a", 64, BufferKind::Storage).unwrap();
    let b = backend.create_buffer("b", 64, BufferKind::Storage).unwrap();
    // Empty dispatches: the count is what matters, 2 timestamps each.
    let passes: Vec<_> = (0..2049)
        .map(|_| Pass {
            kernel: &kernel,
            bindings: vec![(0, &a), (1, &b)],
            workgroups: [0, 1, 1],
            indirect: None,
        })
        .collect();
    let times = backend
        .run(&passes)
        .expect("4098 timestamps exceed one query set");
    assert_eq!(times.len(), 2049);
    assert!(times.iter().all(Option::is_none));
}
