//! Out of memory when a buffer is created: an error, not an abort, and the
//! device works afterwards.
//!
//! lavapipe's device memory is host memory (malloc), and this machine has
//! far more of it than a storage binding may hold (128 MiB), so no honest
//! buffer size exhausts it. Instead the test lowers the process's
//! address-space limit (RLIMIT_AS) to a little above what it already uses:
//! the driver's allocations then really fail, and the machine's memory is
//! not touched. Alone in its file (its own process), one test running both
//! backends in turn: the limit would starve any test running beside it.

use ddgi::backend::{Backend, BackendError, BufferKind};
use ddgi_ash::{AshBackend, AshOptions};
use ddgi_wgpu::{wgpu, KernelPath, WgpuBackend};

/// The process's virtual size, from /proc/self/status.
fn vm_size() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let kb: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmSize:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap();
    kb * 1024
}

fn set_address_space_limit(bytes: libc::rlim_t) {
    let limit = libc::rlimit {
        rlim_cur: bytes,
        rlim_max: libc::RLIM_INFINITY,
    };
    // SAFETY: a plain setrlimit on this process.
    assert_eq!(unsafe { libc::setrlimit(libc::RLIMIT_AS, &limit) }, 0);
}

fn out_of_memory_then_recovers<B: Backend>(backend: &B) {
    let size = 128 << 20; // the storage binding limit on lavapipe
    set_address_space_limit(vm_size() + (768 << 20));
    let mut buffers = Vec::new();
    let failure = loop {
        match backend.create_buffer("big", size, BufferKind::Storage) {
            Ok(b) if buffers.len() < 32 => buffers.push(b),
            Ok(_) => break None,
            Err(e) => break Some(e),
        }
    };
    let made = buffers.len();
    eprintln!("{made} buffers of 128 MiB, then {failure:?}");
    drop(buffers);
    set_address_space_limit(libc::RLIM_INFINITY);
    match failure {
        Some(BackendError::OutOfMemory { label, bytes }) => {
            assert_eq!((label.as_str(), bytes), ("big", size));
        }
        other => panic!("after {made} buffers: expected OutOfMemory, got {other:?}"),
    }
    // The limit left room for some: the failure came from exhaustion.
    assert!(made >= 1, "no buffer fit at all");
    // Freed, the memory serves again, and the device still computes.
    let again = backend
        .create_buffer("again", size, BufferKind::Storage)
        .expect("memory freed");
    let data: Vec<u8> = (0..64u32).flat_map(|i| (i * 7).to_le_bytes()).collect();
    backend.write_buffer(&again, &data).unwrap();
    let back = backend.read_buffer(&again).unwrap();
    assert_eq!(&back[..data.len()], &data[..]);
}

#[test]
fn buffers_past_the_allocator_are_out_of_memory_and_the_device_survives() {
    out_of_memory_then_recovers(&AshBackend::new(&AshOptions::default()).expect("lavapipe"));
    let wgpu = WgpuBackend::new(wgpu::Backend::Vulkan, KernelPath::Wgsl, "").expect("lavapipe");
    out_of_memory_then_recovers(&wgpu);
}
