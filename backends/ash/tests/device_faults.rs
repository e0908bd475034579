//! Device faults on raw Vulkan.
//!
//! The device-loss test is FAULT INJECTION, not a real loss: Vulkan has no
//! call that loses a device, and lavapipe, which runs shaders on CPU
//! threads, has no GPU to hang or reset. `AshBackend::inject_device_loss`
//! (feature `fault-injection`, on only for these tests) makes the next
//! submission run and then report `VK_ERROR_DEVICE_LOST`, which tests what
//! ddgi does with that result: the error, the refusal of later calls, and a
//! working new device. wgpu's tests (backends/wgpu/tests/device_lost.rs)
//! lose a device for real.

use ddgi::backend::{Backend, BackendError, BufferKind};
use ddgi::probe_volume::{ProbeVolume, VolumeError};
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_ash::{AshBackend, AshOptions};

fn validated() -> AshBackend {
    AshBackend::new(&AshOptions {
        validation: true,
        device_filter: String::new(),
    })
    .expect("lavapipe and the validation layer")
}

const POINT: [([f32; 3], [f32; 3], [f32; 3]); 1] = [([1.5; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])];

/// The loss, as itself: a buffer creation that fails on a lost device is
/// not reported as `TooLarge`.
fn lost<T>(r: &Result<T, VolumeError>) -> bool {
    matches!(r, Err(VolumeError::Backend(BackendError::DeviceLost(_))))
}

#[test]
fn fault_injection_device_lost_mid_update_then_a_new_device_works() {
    let (scene, _) = builtin::sky_only().validate().unwrap();
    let grid = ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0; 3],
        counts: [4, 4, 4],
    };
    let settings = VolumeSettings {
        rays_per_probe: 64,
        ..Default::default()
    };
    let backend = validated();
    let mut volume = ProbeVolume::new(&backend, &scene, grid, settings).unwrap();
    volume.update(&backend).unwrap();
    // The update's first submission (its parameter upload) reports the loss.
    backend.inject_device_loss();
    let during = volume.update(&backend);
    assert!(lost(&during), "{:?}", during.err());
    // Sticky: later calls fail at once, naming the same loss.
    let next = volume.update(&backend);
    assert!(lost(&next), "{:?}", next.err());
    let gathered = volume.gather(&backend, &POINT);
    assert!(lost(&gathered), "{gathered:?}");
    match backend.create_buffer("after", 16, BufferKind::Storage) {
        Err(BackendError::DeviceLost(why)) => assert!(why.contains("injected"), "{why}"),
        other => panic!("expected DeviceLost, got {:?}", other.err()),
    }
    drop(volume);
    drop(backend);
    // A new device: a new volume runs and gets the uniform sky's pi.
    let fresh = validated();
    let mut volume = ProbeVolume::new(&fresh, &scene, grid, settings).unwrap();
    volume.update(&fresh).unwrap();
    let e = volume.gather(&fresh, &POINT).unwrap();
    let pi = std::f32::consts::PI;
    assert!(e[0].iter().all(|c| (c - pi).abs() < 1e-4 * pi), "{e:?}");
}

#[test]
fn no_matching_device_names_the_fix() {
    let err = AshBackend::new(&AshOptions {
        validation: false,
        device_filter: "no such device".into(),
    })
    .err()
    .expect("no device has this name");
    assert!(
        matches!(&err, BackendError::NoDevice(m) if m.contains("apt-get install")),
        "{err}"
    );
}
