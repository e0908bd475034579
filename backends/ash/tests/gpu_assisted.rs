//! GPU-assisted validation (DDGI_GPU_ASSISTED=1): a kernel that writes
//! past the end of its storage buffer, which only instrumented shaders can
//! see, must fail the run where the layer can check buffer bounds, i.e. on
//! a device with VK_EXT_descriptor_indexing. lavapipe 22.3 has no such
//! extension, and there the write goes unseen: a declared limitation, so
//! the test fails once lavapipe gains the extension or the layer stops
//! needing it, to have this note and xtask's wiring updated.
//!
//! ddgi's own kernels cannot do that (naga clamps every index, see
//! ddgi::toolchain's translate.rs), so the kernel here is translated with
//! naga's bounds checks off.

use ash::vk;
use ddgi::backend::{Backend, BackendError, BufferKind, Pass};
use ddgi::kernels::KernelId;
use ddgi::toolchain::{Binding, BindingKind, CompiledKernel};
use ddgi_ash::{AshBackend, AshOptions, GPU_ASSISTED_ENV};

/// Whether the first Vulkan device offers VK_EXT_descriptor_indexing.
fn descriptor_indexing() -> bool {
    // SAFETY: a bare instance for one query, destroyed before returning.
    unsafe {
        let entry = ash::Entry::load().unwrap();
        let app = vk::ApplicationInfo::default().api_version(vk::API_VERSION_1_1);
        let instance = entry
            .create_instance(
                &vk::InstanceCreateInfo::default().application_info(&app),
                None,
            )
            .unwrap();
        let physical = instance.enumerate_physical_devices().unwrap()[0];
        let found = instance
            .enumerate_device_extension_properties(physical)
            .unwrap()
            .iter()
            .any(|e| e.extension_name_as_c_str() == Ok(ash::ext::descriptor_indexing::NAME));
        instance.destroy_instance(None);
        found
    }
}

const WGSL: &str = "
@group(0) @binding(0) var<storage, read_write> data: array<u32>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    data[id.x] = id.x;
}
";

/// The kernel above as SPIR-V with plain (unchecked) accesses; the WGSL
/// group and binding become the descriptor set and binding.
fn unchecked_kernel() -> CompiledKernel {
    let module = naga::front::wgsl::parse_str(WGSL).unwrap();
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap();
    let options = naga::back::spv::Options {
        lang_version: (1, 3),
        flags: naga::back::spv::WriterFlags::empty(),
        ..Default::default()
    };
    let pipeline = naga::back::spv::PipelineOptions {
        shader_stage: naga::ShaderStage::Compute,
        entry_point: "main".into(),
    };
    let spirv = naga::back::spv::write_vec(&module, &info, &options, Some(&pipeline)).unwrap();
    CompiledKernel {
        id: KernelId::new("gpu_assisted.wgsl", "main"),
        wgsl: WGSL.into(),
        constants: Vec::new(),
        spirv,
        glsl: String::new(),
        glsl_es: String::new(),
        msl: String::new(),
        bindings: vec![Binding {
            group: 0,
            binding: 0,
            kind: BindingKind::StorageReadWrite,
            min_size: 4,
            slot: 0,
        }],
        workgroup_size: [64, 1, 1],
    }
}

#[test]
fn an_out_of_bounds_write_is_caught_where_the_layer_checks_bounds() {
    let kernel = unchecked_kernel();
    let checks_bounds = descriptor_indexing();
    // The test binary is its own process: setting the variable here
    // affects only the backends this test opens.
    std::env::set_var(GPU_ASSISTED_ENV, "1");
    let backend = AshBackend::new(&AshOptions {
        validation: true,
        device_filter: String::new(),
    })
    .expect("lavapipe and the validation layer with GPU-assisted checks");
    let k = backend.create_kernel(&kernel).unwrap();
    // 64 threads, 64 words: in bounds, no message.
    let fits = backend
        .create_buffer("fits", 256, BufferKind::Storage)
        .unwrap();
    let pass = |buffer| Pass {
        kernel: &k,
        bindings: vec![(0, buffer)],
        workgroups: [1, 1, 1],
        indirect: None,
    };
    backend.run(&[pass(&fits)]).expect("in bounds is clean");
    let words = backend.read_buffer(&fits).unwrap();
    assert_eq!(u32::from_le_bytes(words[252..].try_into().unwrap()), 63);
    // 64 threads, 4 words: 60 writes past the end.
    let short = backend
        .create_buffer("short", 16, BufferKind::Storage)
        .unwrap();
    match (backend.run(&[pass(&short)]), checks_bounds) {
        (Err(BackendError::Validation(messages)), true) => {
            assert!(
                messages.iter().any(|m| m.contains("out of bounds")),
                "{messages:?}"
            );
        }
        (Ok(_), false) => eprintln!(
            "declared limitation: no VK_EXT_descriptor_indexing, so GPU-assisted \
             validation checks no buffer bounds here"
        ),
        (other, true) => panic!("the out-of-bounds write went unseen: {other:?}"),
        (other, false) => panic!(
            "without descriptor indexing the layer now reports {other:?}: \
             update this test's note and run GPU-assisted cases in xtask test"
        ),
    }
}
