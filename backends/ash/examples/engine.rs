//! An engine with its own Vulkan device (plain ash) lends it to ddgi,
//! updates a probe volume every frame, and shades points with its own
//! compute shader, which imports ddgi's lib/irradiance.wgsl and runs on the
//! same device through the backend.
//!
//!     cargo run -p ddgi-ash --example engine
//!
//! It checks its shader against ddgi's gather kernel and against the
//! analytic answer (a uniform sky L gives pi L), and exits nonzero if
//! either disagrees: `cargo xtask test` runs it.

use ash::vk;
use ddgi::backend::{groups_1d, Backend, BufferKind, Pass};
use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_ash::{AshBackend, ExistingDevice};

const ENGINE_SHADER: &str = r#"
// #include "lib/irradiance.wgsl"

struct Point { p: vec4f, n: vec4f }
@group(0) @binding(0) var<storage, read> points: array<Point>;
@group(0) @binding(1) var<storage, read_write> shaded: array<vec4f>;

@compute @workgroup_size(64)
fn shade(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&points) {
        let pt = points[id.x];
        shaded[id.x] = vec4f(ddgi_irradiance(pt.p.xyz, pt.n.xyz, pt.n.xyz), 1.0);
    }
}
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The engine's side: plain ash, no ddgi.
    // SAFETY: standard instance and device creation; destroyed at the end,
    // after everything ddgi made on the device is gone.
    let (entry, instance, physical, device, family) = unsafe {
        let entry = ash::Entry::load()?;
        let app = vk::ApplicationInfo::default().api_version(vk::API_VERSION_1_1);
        let instance = entry.create_instance(
            &vk::InstanceCreateInfo::default().application_info(&app),
            None,
        )?;
        let physical = *instance
            .enumerate_physical_devices()?
            .first()
            .ok_or("no Vulkan device")?;
        let family = instance
            .get_physical_device_queue_family_properties(physical)
            .iter()
            .position(|f| f.queue_flags.contains(vk::QueueFlags::COMPUTE))
            .ok_or("no compute queue")? as u32;
        let queues = [vk::DeviceQueueCreateInfo::default()
            .queue_family_index(family)
            .queue_priorities(&[1.0])];
        let device = instance.create_device(
            physical,
            &vk::DeviceCreateInfo::default().queue_create_infos(&queues),
            None,
        )?;
        (entry, instance, physical, device, family)
    };
    let result = run(ExistingDevice {
        entry: entry.clone(),
        instance: instance.clone(),
        physical,
        device: device.clone(),
        queue_family: family,
    });
    // SAFETY: ddgi's backend and everything it made were dropped in run().
    unsafe {
        device.destroy_device(None);
        instance.destroy_instance(None);
    }
    result
}

fn run(lent: ExistingDevice) -> Result<(), Box<dyn std::error::Error>> {
    let backend = AshBackend::from_existing(lent)?;
    println!("engine device: {}", backend.info().device);
    let (scene, _) = builtin::sky_only().validate()?;
    let grid = ProbeGrid::cell_centres([-2.0; 3], [2.0; 3], [3, 3, 3]);
    let settings = VolumeSettings {
        rays_per_probe: 64,
        ..Default::default()
    };
    let mut volume = ProbeVolume::new(&backend, &scene, grid, settings)?;
    for _frame in 0..8 {
        volume.update(&backend)?;
        // ... the engine records its frame here ...
    }
    // The engine's shader, compiled to SPIR-V with ddgi's library spliced in.
    let compiled = ddgi::toolchain::compile_user_wgsl(ENGINE_SHADER, "shade", &[])?;
    let kernel = backend.create_kernel(&compiled)?;
    let points: Vec<([f32; 3], [f32; 3])> = vec![
        ([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.7, -0.3, 1.1], [0.6, 0.0, 0.8]),
        ([-1.5, 1.0, 0.2], [0.0, 0.0, -1.0]),
    ];
    let words: Vec<f32> = points
        .iter()
        .flat_map(|(p, n)| [p[0], p[1], p[2], 0.0, n[0], n[1], n[2], 0.0])
        .collect();
    let input =
        backend.create_buffer("engine points", 4 * words.len() as u64, BufferKind::Storage)?;
    backend.write_buffer(&input, bytemuck::cast_slice(&words))?;
    let output = backend.create_buffer(
        "engine shaded",
        16 * points.len() as u64,
        BufferKind::Storage,
    )?;
    let [params, irradiance, distance, probes] = volume.map_buffers();
    // The raw handles are what an engine would write into its own sets.
    println!(
        "volume maps as vk::Buffer: {:?}",
        [irradiance.raw(), distance.raw()]
    );
    backend.run(&[Pass {
        kernel: &kernel,
        bindings: vec![
            (0, &input),
            (1, &output),
            (14, params),
            (15, irradiance),
            (16, distance),
            (17, probes),
        ],
        workgroups: groups_1d(points.len() as u32, &compiled),
        indirect: None,
    }])?;
    let mine: Vec<f32> = bytemuck::pod_collect_to_vec(&backend.read_buffer(&output)?);
    let at: Vec<_> = points.iter().map(|&(p, n)| (p, n, n)).collect();
    let theirs = volume.gather(&backend, &at)?;
    let want = std::f32::consts::PI;
    let mut ok = true;
    for (i, e) in theirs.iter().enumerate() {
        let got = &mine[4 * i..4 * i + 3];
        println!("point {i}: engine shader {got:?}, ddgi gather {e:?}, analytic pi");
        for c in 0..3 {
            // Same sampling code on the same device: the same bits. Against
            // pi: the blend's f32 rounding and x^5 encoding, inside 1e-4.
            ok &= got[c].to_bits() == e[c].to_bits() && (got[c] - want).abs() <= 1e-4 * want;
        }
    }
    if !ok {
        return Err("the engine's shader disagrees with ddgi's gather or with pi".into());
    }
    println!("engine example: ok");
    Ok(())
}
