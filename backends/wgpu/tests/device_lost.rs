//! A device lost in the middle of an update: the update returns
//! `DeviceLost` (no panic, no hang), every later call on that device does
//! too, and a volume on a new device works. The loss is real:
//! `wgpu::Device::destroy` invalidates the device inside wgpu-core, which
//! then drops all work and calls the device-lost callback, as it does when
//! a driver loses a device.

use ddgi::backend::{Backend, BackendError, BackendInfo, BufferKind, Pass};
use ddgi::probe_volume::{ProbeVolume, VolumeError};
use ddgi::scene::{builtin, Scene};
use ddgi::toolchain::CompiledKernel;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_wgpu::{wgpu, KernelPath, WgpuBackend, WgpuBuffer, WgpuKernel};
use std::cell::Cell;
use std::sync::mpsc;
use std::time::Duration;

/// When the wrapped backend destroys its device.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Arm {
    Never,
    /// Right after the next buffer write: between the update's upload of
    /// its parameters and its run.
    AfterWrite,
    /// From another thread, 10 ms into the next run, while the device
    /// traces.
    DuringRun,
}

/// The real backend, with a trigger that destroys its device mid-update.
struct Losing {
    inner: WgpuBackend,
    arm: Cell<Arm>,
}

impl Backend for Losing {
    type Buffer = WgpuBuffer;
    type Kernel = WgpuKernel;

    fn info(&self) -> &BackendInfo {
        self.inner.info()
    }

    fn create_buffer(
        &self,
        label: &str,
        size: u64,
        kind: BufferKind,
    ) -> Result<WgpuBuffer, BackendError> {
        self.inner.create_buffer(label, size, kind)
    }

    fn write_buffer(&self, buffer: &WgpuBuffer, data: &[u8]) -> Result<(), BackendError> {
        let written = self.inner.write_buffer(buffer, data);
        if self.arm.get() == Arm::AfterWrite {
            self.arm.set(Arm::Never);
            self.inner.device().destroy();
        }
        written
    }

    fn read_buffer(&self, buffer: &WgpuBuffer) -> Result<Vec<u8>, BackendError> {
        self.inner.read_buffer(buffer)
    }

    fn create_kernel(&self, kernel: &CompiledKernel) -> Result<WgpuKernel, BackendError> {
        self.inner.create_kernel(kernel)
    }

    fn run(&self, passes: &[Pass<'_, Self>]) -> Result<Vec<Option<f64>>, BackendError> {
        let passes: Vec<Pass<'_, WgpuBackend>> = passes
            .iter()
            .map(|p| Pass {
                kernel: p.kernel,
                bindings: p.bindings.clone(),
                workgroups: p.workgroups,
                indirect: p.indirect,
            })
            .collect();
        if self.arm.get() != Arm::DuringRun {
            return self.inner.run(&passes);
        }
        self.arm.set(Arm::Never);
        let device = self.inner.device().clone();
        std::thread::scope(|s| {
            s.spawn(move || {
                std::thread::sleep(Duration::from_millis(10));
                device.destroy();
            });
            self.inner.run(&passes)
        })
    }
}

fn grid() -> ProbeGrid {
    ProbeGrid {
        origin: [0.0; 3],
        spacing: [1.0; 3],
        counts: [4, 4, 4],
    }
}

fn settings() -> VolumeSettings {
    VolumeSettings {
        rays_per_probe: 256,
        ..Default::default()
    }
}

fn sky() -> Scene {
    builtin::sky_only().validate().unwrap().0
}

const POINT: [([f32; 3], [f32; 3], [f32; 3]); 1] = [([1.5; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])];

/// The loss, as itself: a buffer creation that fails on a lost device is
/// not reported as `TooLarge`.
fn device_lost<T>(r: &Result<T, VolumeError>) -> bool {
    matches!(r, Err(VolumeError::Backend(BackendError::DeviceLost(_))))
}

/// Lose the device per `arm` during the second update, then check the old
/// device refuses work and a new device runs a volume. On a thread, so a
/// hang fails the test instead of stalling the suite.
fn lose_and_recover(api: wgpu::Backend, arm: Arm) {
    let (done, result) = mpsc::channel();
    std::thread::spawn(move || {
        let losing = Losing {
            inner: WgpuBackend::new(api, KernelPath::Wgsl, "").expect("adapter"),
            arm: Cell::new(Arm::Never),
        };
        let mut volume = ProbeVolume::new(&losing, &sky(), grid(), settings()).unwrap();
        volume
            .update(&losing)
            .expect("the first update, before the loss");
        losing.arm.set(arm);
        let during = volume.update(&losing);
        match arm {
            // The run came after the loss: it cannot have succeeded.
            Arm::AfterWrite => assert!(device_lost(&during), "{:?}", during.err()),
            // The run may finish before the destroy lands; if not, lost.
            _ => {
                eprintln!("the update during the destroy: {:?}", during.as_ref().err());
                assert!(during.is_ok() || device_lost(&during), "{:?}", during.err());
            }
        }
        // From now on, every call on the lost device says so.
        let next = volume.update(&losing);
        assert!(device_lost(&next), "{:?}", next.err());
        let gathered = volume.gather(&losing, &POINT);
        assert!(device_lost(&gathered), "{gathered:?}");
        let buffer = losing.create_buffer("after", 16, BufferKind::Storage);
        assert!(
            matches!(buffer, Err(BackendError::DeviceLost(_))),
            "{:?}",
            buffer.err()
        );
        // A new device: a new volume works, and gets the sky's pi.
        let fresh = WgpuBackend::new(api, KernelPath::Wgsl, "").expect("a second device");
        let mut volume = ProbeVolume::new(&fresh, &sky(), grid(), settings()).unwrap();
        volume.update(&fresh).unwrap();
        let e = volume.gather(&fresh, &POINT).unwrap();
        let pi = std::f32::consts::PI;
        assert!(e[0].iter().all(|c| (c - pi).abs() < 1e-4 * pi), "{e:?}");
        let _ = done.send(());
    });
    match result.recv_timeout(Duration::from_secs(120)) {
        Ok(()) => {}
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("the check failed (see above)"),
        Err(mpsc::RecvTimeoutError::Timeout) => panic!("hung for 120 s after the device loss"),
    }
}

#[test]
fn vulkan_device_destroyed_between_upload_and_run() {
    lose_and_recover(wgpu::Backend::Vulkan, Arm::AfterWrite);
}

#[test]
fn vulkan_device_destroyed_while_the_trace_runs() {
    lose_and_recover(wgpu::Backend::Vulkan, Arm::DuringRun);
}

#[test]
fn gl_device_destroyed_between_upload_and_run() {
    if ddgi_wgpu::adapters(wgpu::Backend::Gl).is_empty() {
        eprintln!("no GL adapter: skipped (Vulkan's tests still ran)");
        return;
    }
    lose_and_recover(wgpu::Backend::Gl, Arm::AfterWrite);
}
