//! The whole update (trace, relocate, classify, both blends), gather and
//! the camera kernel through wgpu's Vulkan backend with the Khronos
//! validation layer on (WGPU_VALIDATION=1): the layer must say nothing
//! above info. wgpu-hal forwards the layer's messages to the `log` crate;
//! this test's logger keeps them. Positive control: the one declared
//! message (below, about wgpu's own debug tagging on the WGSL path) must
//! arrive, so a layer that is not loaded, or a logger that hears nothing,
//! cannot pass. The passthrough path runs our SPIR-V untagged, where the
//! layer checks it whole. Alone in its file: it sets the environment and
//! the process-wide logger.

use ddgi::camera::CameraParams;
use ddgi::metrics::surface_points;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_wgpu::{wgpu, KernelPath, WgpuBackend};
use std::sync::Mutex;

static MESSAGES: Mutex<Vec<(log::Level, String)>> = Mutex::new(Vec::new());

struct Keep;

impl log::Log for Keep {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.target().starts_with("wgpu_hal")
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            if let Ok(mut m) = MESSAGES.lock() {
                m.push((r.level(), r.args().to_string()));
            }
        }
    }
    fn flush(&self) {}
}

/// Messages known not to be ours, each with its reason.
const DECLARED: &[(&str, &str)] = &[(
    "Invalid source language operand: 10",
    "WGPU_DEBUG makes naga tag its SPIR-V with OpSource WGSL (language 10), \
     newer than the SPIR-V validator inside layer 1.3.239",
)];

/// A declared message, or the "objects:" line wgpu-hal logs after one.
fn declared(message: &str) -> bool {
    DECLARED.iter().any(|(text, _)| message.contains(text)) || message.starts_with("\tobjects:")
}

#[test]
fn the_update_is_silent_under_the_vulkan_validation_layer() {
    // SAFETY: set before any thread that could read the environment.
    unsafe {
        std::env::set_var("WGPU_VALIDATION", "1");
        std::env::set_var("WGPU_DEBUG", "1");
    }
    log::set_logger(&Keep).unwrap();
    log::set_max_level(log::LevelFilter::Info);
    let (scene, _) = builtin::dynamic().validate().unwrap();
    let (lo, hi) = scene.bounds().unwrap();
    for path in [KernelPath::Wgsl, KernelPath::Passthrough] {
        let backend = WgpuBackend::new(wgpu::Backend::Vulkan, path, "").expect("lavapipe");
        let settings = VolumeSettings {
            rays_per_probe: 64,
            relocation: true,
            classification: true,
            ..Default::default()
        };
        let grid = ProbeGrid::cell_centres(lo, hi, [3, 3, 3]);
        let mut volume = ProbeVolume::new(&backend, &scene, grid, settings).unwrap();
        for frame in 0..3 {
            let (instances, materials) = builtin::dynamic_frame(&scene, 20 * frame);
            volume.set_instances(&backend, &instances).unwrap();
            volume.set_materials(&backend, &materials).unwrap();
            volume.update(&backend).unwrap();
        }
        let points: Vec<_> = surface_points(&scene, 32, 3)
            .into_iter()
            .map(|(p, n)| (p, n, n))
            .collect();
        volume.gather(&backend, &points).unwrap();
        let camera = CameraParams::look_at(
            [0.278, 0.273, -0.8],
            [0.278, 0.273, 0.28],
            [0.0, 1.0, 0.0],
            40.0,
            32,
            24,
        )
        .unwrap();
        volume.render(&backend, &camera).unwrap();
    }
    let messages = MESSAGES.lock().unwrap();
    let heard = messages.iter().filter(|(_, m)| declared(m)).count();
    assert!(heard > 0, "the validation layer never spoke");
    let loud: Vec<_> = messages
        .iter()
        .filter(|(level, m)| *level <= log::Level::Warn && !declared(m))
        .collect();
    assert!(loud.is_empty(), "validation messages: {loud:#?}");
}
