//! An engine that owns its wgpu device lends it to ddgi, updates a probe
//! volume every frame, and samples the volume in its own compute shader,
//! which imports ddgi's lib/irradiance.wgsl.
//!
//!     cargo run -p ddgi-wgpu --example engine
//!
//! It checks its own shader against ddgi's gather kernel and against the
//! analytic answer (a uniform sky L gives pi L), and exits nonzero if
//! either disagrees: `cargo xtask test` runs it.

use ddgi::probe_volume::ProbeVolume;
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_wgpu::{KernelPath, WgpuBackend};
use wgpu::util::DeviceExt;

/// The engine's shader: one point per thread, shaded with the volume.
const ENGINE_SHADER: &str = r#"
// #include "lib/irradiance.wgsl"

struct Point { p: vec4f, n: vec4f }
@group(0) @binding(0) var<storage, read> points: array<Point>;
@group(0) @binding(1) var<storage, read_write> shaded: array<vec4f>;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&points) {
        let pt = points[id.x];
        // The viewer looks along the normal here.
        shaded[id.x] = vec4f(ddgi_irradiance(pt.p.xyz, pt.n.xyz, pt.n.xyz), 1.0);
    }
}
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The engine's own device. ddgi's trace kernel binds 12 storage
    // buffers: ask for the adapter's limits, not WebGPU's defaults.
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::VULKAN,
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))?;
    let info = adapter.get_info();
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("engine"),
        required_limits: adapter.limits(),
        ..Default::default()
    }))?;
    println!("engine device: {} ({:?})", info.name, info.backend);

    // ddgi on that device (it clones the handles; the engine keeps its own).
    let backend = WgpuBackend::from_device(device.clone(), queue.clone(), &info, KernelPath::Wgsl);
    let (scene, _) = builtin::sky_only().validate()?;
    let grid = ProbeGrid::cell_centres([-2.0; 3], [2.0; 3], [3, 3, 3]);
    let settings = VolumeSettings {
        rays_per_probe: 64,
        ..Default::default()
    };
    let mut volume = ProbeVolume::new(&backend, &scene, grid, settings)?;
    for _frame in 0..8 {
        volume.update(&backend)?;
        // ... the engine renders its frame here ...
    }

    // The engine's pipeline: its shader with ddgi's library spliced in,
    // binding its own buffers at 0 and 1 and the volume's at 14..17.
    let source = ddgi::toolchain::compose_user_wgsl(ENGINE_SHADER)?;
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("engine shading"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("engine shading"),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let points: Vec<([f32; 3], [f32; 3])> = vec![
        ([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.7, -0.3, 1.1], [0.6, 0.0, 0.8]),
        ([-1.5, 1.0, 0.2], [0.0, 0.0, -1.0]),
    ];
    let words: Vec<f32> = points
        .iter()
        .flat_map(|(p, n)| [p[0], p[1], p[2], 0.0, n[0], n[1], n[2], 0.0])
        .collect();
    let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("engine points"),
        contents: bytemuck::cast_slice(&words),
        usage: wgpu::BufferUsages::STORAGE,
    });
    let size = 16 * points.len() as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("engine shaded"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("engine readback"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let [params, irradiance, distance, probes] = volume.map_buffers();
    let mut entries = vec![
        wgpu::BindGroupEntry {
            binding: 0,
            resource: input.as_entire_binding(),
        },
        wgpu::BindGroupEntry {
            binding: 1,
            resource: output.as_entire_binding(),
        },
    ];
    for (binding, buffer) in [(14, params), (15, irradiance), (16, distance), (17, probes)] {
        entries.push(wgpu::BindGroupEntry {
            binding,
            resource: buffer.raw().as_entire_binding(),
        });
    }
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("engine shading"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(1, 1, 1);
    }
    encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
    queue.submit([encoder.finish()]);
    readback.slice(..).map_async(wgpu::MapMode::Read, |_| ());
    device.poll(wgpu::PollType::wait_indefinitely())?;
    let view = readback.slice(..).get_mapped_range()?;
    let mine: Vec<f32> = bytemuck::cast_slice(&view).to_vec();
    drop(view);

    // The same points through ddgi's own gather kernel.
    let at: Vec<_> = points.iter().map(|&(p, n)| (p, n, n)).collect();
    let theirs = volume.gather(&backend, &at)?;
    let want = std::f32::consts::PI; // sky_only: uniform radiance 1
    let mut ok = true;
    for (i, e) in theirs.iter().enumerate() {
        let got = &mine[4 * i..4 * i + 3];
        println!("point {i}: engine shader {got:?}, ddgi gather {e:?}, analytic pi");
        for c in 0..3 {
            // Same WGSL on the same device: the same bits. Against pi: the
            // blend's f32 rounding and x^5 encoding, far inside 1e-4.
            ok &= got[c].to_bits() == e[c].to_bits() && (got[c] - want).abs() <= 1e-4 * want;
        }
    }
    if !ok {
        return Err("the engine's shader disagrees with ddgi's gather or with pi".into());
    }
    println!("engine example: ok");
    Ok(())
}
