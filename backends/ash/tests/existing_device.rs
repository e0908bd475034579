//! An engine lends ddgi its own Vulkan device: a volume runs on it, and the
//! device outlives ddgi, destroyed by its owner.

use ash::vk;
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_ash::{AshBackend, ExistingDevice};

#[test]
fn a_volume_runs_on_a_lent_device() {
    // The engine's side: plain ash, no ddgi.
    // SAFETY: standard instance and device creation; destroyed below.
    let (entry, instance, physical, device, family) = unsafe {
        let entry = ash::Entry::load().expect("Vulkan loader");
        let app = vk::ApplicationInfo::default().api_version(vk::API_VERSION_1_1);
        let instance = entry
            .create_instance(
                &vk::InstanceCreateInfo::default().application_info(&app),
                None,
            )
            .unwrap();
        let physical = instance.enumerate_physical_devices().unwrap()[0];
        let family = instance
            .get_physical_device_queue_family_properties(physical)
            .iter()
            .position(|f| f.queue_flags.contains(vk::QueueFlags::COMPUTE))
            .unwrap() as u32;
        let queues = [vk::DeviceQueueCreateInfo::default()
            .queue_family_index(family)
            .queue_priorities(&[1.0])];
        let device = instance
            .create_device(
                physical,
                &vk::DeviceCreateInfo::default().queue_create_infos(&queues),
                None,
            )
            .unwrap();
        (entry, instance, physical, device, family)
    };
    {
        let lent = ExistingDevice {
            entry: entry.clone(),
            instance: instance.clone(),
            physical,
            device: device.clone(),
            queue_family: family,
        };
        let backend = AshBackend::from_existing(lent).expect("lent device");
        let (scene, _) = builtin::sky_only().validate().unwrap();
        let grid = ProbeGrid {
            origin: [0.0; 3],
            spacing: [1.0; 3],
            counts: [2, 2, 2],
        };
        let settings = VolumeSettings {
            rays_per_probe: 64,
            ..Default::default()
        };
        let mut volume = ProbeVolume::new(&backend, &scene, grid, settings).unwrap();
        volume.update(&backend).unwrap();
        let e = volume
            .gather(&backend, &[([0.5; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])])
            .unwrap();
        // A uniform sky of 1: pi, to the sky_only test's 1e-5.
        assert!(
            e[0].iter()
                .all(|c| (c - std::f32::consts::PI).abs() < 1e-5 * std::f32::consts::PI),
            "{e:?}"
        );
    }
    // ddgi is gone; the device is still the engine's, and still valid.
    // SAFETY: no ddgi object remains.
    unsafe {
        device.device_wait_idle().unwrap();
        device.destroy_device(None);
        instance.destroy_instance(None);
    }
    // The engine's own Entry kept the loader loaded until here.
    drop(entry);
}
