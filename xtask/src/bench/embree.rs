//! Embree 3 as a CPU anchor for trace throughput, loaded at run time from
//! Debian's libembree3-3 (apt-get install libembree3-3): nothing to build,
//! and nothing in the library's dependencies. Only what the anchor needs:
//! one flattened triangle mesh and rtcIntersect1.

use libloading::{Library, Symbol};
use std::ffi::{c_char, c_uint, c_void};

type Handle = *mut c_void;

const GEOMETRY_TRIANGLE: c_uint = 0;
const BUFFER_INDEX: c_uint = 0;
const BUFFER_VERTEX: c_uint = 1;
const FORMAT_UINT3: c_uint = 0x5003;
const FORMAT_FLOAT3: c_uint = 0x9003;
const INVALID_ID: u32 = u32::MAX;

/// The library Embree is loaded from, and the Debian package with it.
const LIBRARY: &str = "libembree3.so.3";
const PACKAGE: &str = "libembree3-3";

/// Install Embree with apt-get when it is missing and we are root, as
/// `cargo xtask test` installs Mesa; otherwise (or when that fails) the
/// one line that would, as the error.
pub fn ensure_installed() -> Result<(), String> {
    use crate::test::{is_root, library, on_path};
    if library(LIBRARY) {
        return Ok(());
    }
    let line = format!("{LIBRARY} missing: run `sudo apt-get install -y {PACKAGE}`");
    if !is_root() || !on_path("apt-get") {
        return Err(line);
    }
    println!("tools: installing {PACKAGE} with apt-get");
    let ok = |c: &mut std::process::Command| c.status().map(|s| s.success()).unwrap_or(false);
    let env = [("DEBIAN_FRONTEND", "noninteractive")];
    let installed = ok(std::process::Command::new("apt-get")
        .args(["install", "-y", "-q", PACKAGE])
        .envs(env))
        || (ok(std::process::Command::new("apt-get")
            .args(["update", "-q"])
            .envs(env))
            && ok(std::process::Command::new("apt-get")
                .args(["install", "-y", "-q", PACKAGE])
                .envs(env)));
    if installed && library(LIBRARY) {
        Ok(())
    } else {
        Err(format!("apt-get could not install it; {line}"))
    }
}

/// rtcore_common.h's RTCIntersectContext with RTC_MAX_INSTANCE_LEVEL_COUNT
/// 1 and RTC_MIN_WIDTH 0, as Debian's 3.13.5 is configured.
#[repr(C)]
struct IntersectContext {
    flags: c_uint,
    filter: *const c_void,
    inst_id: [c_uint; 1],
}

/// rtcore_ray.h's RTCRayHit: RTCRay then RTCHit, each 16-byte aligned.
#[repr(C, align(16))]
#[derive(Clone, Copy)]
pub struct RayHit {
    org: [f32; 3],
    tnear: f32,
    dir: [f32; 3],
    time: f32,
    tfar: f32,
    mask: u32,
    id: u32,
    flags: u32,
    ng: [f32; 3],
    u: f32,
    v: f32,
    prim_id: u32,
    geom_id: u32,
    inst_id: [u32; 1],
}

impl RayHit {
    pub fn new(origin: [f32; 3], direction: [f32; 3], t_max: f32) -> Self {
        Self {
            org: origin,
            tnear: 0.0,
            dir: direction,
            time: 0.0,
            tfar: t_max,
            mask: u32::MAX,
            id: 0,
            flags: 0,
            ng: [0.0; 3],
            u: 0.0,
            v: 0.0,
            prim_id: INVALID_ID,
            geom_id: INVALID_ID,
            inst_id: [INVALID_ID],
        }
    }

    /// The hit distance, or None for a miss.
    pub fn hit_t(&self) -> Option<f32> {
        (self.geom_id != INVALID_ID).then_some(self.tfar)
    }
}

pub struct Embree {
    /// Never unloaded: Embree's TBB worker threads outlive rtcReleaseDevice,
    /// and unloading the library would pull code from under them.
    lib: std::mem::ManuallyDrop<Library>,
    device: Handle,
    scene: Handle,
}

// SAFETY: Embree scenes are safe to intersect from many threads once
// committed (Embree's documented threading model); nothing mutates after.
unsafe impl Sync for Embree {}

type Intersect1 = unsafe extern "C" fn(Handle, *mut IntersectContext, *mut RayHit);

impl Embree {
    /// A committed scene of world-space triangles (`vertices`, `indices`).
    pub fn new(vertices: &[[f32; 3]], indices: &[[u32; 3]]) -> anyhow::Result<Self> {
        // SAFETY: loading Debian's libembree3 runs only its initialisers.
        let lib = unsafe { Library::new(LIBRARY) }
            .map_err(|e| anyhow::anyhow!("{e}: apt-get install {PACKAGE}"))?;
        // SAFETY: each symbol is declared with its signature in rtcore_*.h;
        // the buffers Embree copies from outlive the calls.
        unsafe {
            let new_device: Symbol<unsafe extern "C" fn(*const c_char) -> Handle> =
                lib.get(b"rtcNewDevice")?;
            let new_scene: Symbol<unsafe extern "C" fn(Handle) -> Handle> =
                lib.get(b"rtcNewScene")?;
            let new_geometry: Symbol<unsafe extern "C" fn(Handle, c_uint) -> Handle> =
                lib.get(b"rtcNewGeometry")?;
            let set_new_buffer: Symbol<
                unsafe extern "C" fn(Handle, c_uint, c_uint, c_uint, usize, usize) -> *mut c_void,
            > = lib.get(b"rtcSetNewGeometryBuffer")?;
            let commit_geometry: Symbol<unsafe extern "C" fn(Handle)> =
                lib.get(b"rtcCommitGeometry")?;
            let attach: Symbol<unsafe extern "C" fn(Handle, Handle) -> c_uint> =
                lib.get(b"rtcAttachGeometry")?;
            let release_geometry: Symbol<unsafe extern "C" fn(Handle)> =
                lib.get(b"rtcReleaseGeometry")?;
            let commit_scene: Symbol<unsafe extern "C" fn(Handle)> = lib.get(b"rtcCommitScene")?;
            let device = new_device(std::ptr::null());
            if device.is_null() {
                return Err(anyhow::anyhow!("rtcNewDevice failed"));
            }
            let scene = new_scene(device);
            let geometry = new_geometry(device, GEOMETRY_TRIANGLE);
            // Embree reads vertices as 16-byte-padded float3 at the end.
            let v = set_new_buffer(
                geometry,
                BUFFER_VERTEX,
                0,
                FORMAT_FLOAT3,
                12,
                vertices.len() + 1,
            )
            .cast::<f32>();
            let i = set_new_buffer(geometry, BUFFER_INDEX, 0, FORMAT_UINT3, 12, indices.len())
                .cast::<u32>();
            if v.is_null() || i.is_null() {
                return Err(anyhow::anyhow!("rtcSetNewGeometryBuffer failed"));
            }
            std::ptr::copy_nonoverlapping(vertices.as_ptr().cast::<f32>(), v, 3 * vertices.len());
            std::ptr::copy_nonoverlapping(indices.as_ptr().cast::<u32>(), i, 3 * indices.len());
            commit_geometry(geometry);
            attach(scene, geometry);
            release_geometry(geometry);
            commit_scene(scene);
            Ok(Self {
                lib: std::mem::ManuallyDrop::new(lib),
                device,
                scene,
            })
        }
    }

    /// Closest hits for `rays`, split over `threads` threads.
    pub fn intersect(&self, rays: &mut [RayHit], threads: usize) -> anyhow::Result<()> {
        // SAFETY: declared as in rtcore_scene.h.
        let intersect: Symbol<Intersect1> = unsafe { self.lib.get(b"rtcIntersect1") }?;
        let intersect: Intersect1 = *intersect;
        let chunk = rays.len().div_ceil(threads.max(1)).max(1);
        std::thread::scope(|s| {
            for part in rays.chunks_mut(chunk) {
                s.spawn(move || {
                    let mut context = IntersectContext {
                        flags: 0, // RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT
                        filter: std::ptr::null(),
                        inst_id: [INVALID_ID],
                    };
                    for ray in part {
                        // SAFETY: a committed scene, a valid context and ray.
                        unsafe { intersect(self.scene, &mut context, ray) };
                    }
                });
            }
        });
        Ok(())
    }
}

impl Drop for Embree {
    fn drop(&mut self) {
        // SAFETY: the handles came from this library and are released once.
        unsafe {
            if let Ok(release) = self
                .lib
                .get::<unsafe extern "C" fn(Handle)>(b"rtcReleaseScene")
            {
                release(self.scene);
            }
            if let Ok(release) = self
                .lib
                .get::<unsafe extern "C" fn(Handle)>(b"rtcReleaseDevice")
            {
                release(self.device);
            }
        }
    }
}
