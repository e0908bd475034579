//! Conformance of kernels/lib/bvh.wgsl against src/reference/bvh.rs, on
//! scenes built to break a ray tracer.

use super::{ExpectedFailure, Gpu, Io, Lcg};
use crate::compare::{compare_f32, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::bvh::SceneBvh;
use ddgi::reference::bvh::{self as twin, NO_HIT};
use ddgi::reference::sfib;
use ddgi::scene::{Instance, Material, Mesh, Scene};

cases! {
    bvh_closest_hit: kernel(crate::kernels::bvh::closest_hit) expect [IN_PLANE_CLOSEST]
        => |gpu| closest_hit(gpu, false);
    bvh_any_hit: kernel(crate::kernels::bvh::any_hit) expect [IN_PLANE_ANY]
        => |gpu| closest_hit(gpu, true);
}

/// t = T / det: T and det are sums of three products (each may be fused
/// into an fma on the GPU, ~1 ULP apiece) and the division adds 2.5 ULP.
/// Rays lying in the plane of the cube's +y face (origin on it, direction
/// (1, 0, 0) or (1, 0, 1)). bvh_safe_direction turns the zero components
/// into 1e-30, so the edge functions and det of that face are products
/// near 1e-30 and the twin (and naga on lavapipe, bit for bit) finds the
/// face at t ~ 1e-9; Tint's SPIR-V on SwiftShader rounds those products
/// otherwise and misses it. A ray in a triangle's plane has no defined hit
/// and WGSL lets an implementation fuse a*b - c, so both answers are legal;
/// the closed-cube scenarios (watertightness) pass there. Declared where
/// the row shows it, with the count, so any other miss still fails.
const IN_PLANE: &str = "in-plane rays of the +y face: the twin's hit at t ~ 1e-9 rests on \
    products near 1e-30 (zero direction components stand in as 1e-30); SwiftShader rounds \
    them otherwise and misses, as WGSL allows";
const IN_PLANE_CLOSEST: ExpectedFailure = ExpectedFailure::because(IN_PLANE)
    .on_row(crate::webgpu::ROW)
    .message("faces: in-plane, on-surface, grazing: triangle ids (0 documented ties): 6 of 1280 outside");
const IN_PLANE_ANY: ExpectedFailure = IN_PLANE_CLOSEST;

/// When det is tiny (grazing rays) the relative error grows, so an absolute
/// floor of 2^-20 of the scene's size covers those.
fn t_tolerance(scale: f32) -> Tolerance {
    Tolerance {
        ulp: 8,
        abs: scale * 9.536_743e-7,
        reason: "sums of products (fma) then one division (2.5 ULP); grazing rays absolute",
    }
}

struct Rays {
    origin_tmax: Vec<[f32; 4]>,
    direction: Vec<[f32; 3]>,
}

impl Rays {
    fn new() -> Self {
        Self {
            origin_tmax: Vec::new(),
            direction: Vec::new(),
        }
    }

    fn push(&mut self, origin: [f32; 3], direction: [f32; 3], t_max: f32) {
        if direction != [0.0; 3] {
            self.origin_tmax
                .push([origin[0], origin[1], origin[2], t_max]);
            self.direction.push(direction);
        }
    }

    fn bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(32 * self.direction.len());
        for (o, d) in self.origin_tmax.iter().zip(&self.direction) {
            for v in o.iter().chain(d).chain(&[0.0]) {
                out.extend_from_slice(&v.to_le_bytes());
            }
        }
        out
    }
}

fn cube(scene: &mut Scene, half: f32, transform: ddgi::scene::Affine) {
    let white = scene.add_material(Material::diffuse([0.5; 3]));
    let mut mesh = Mesh::default();
    mesh.add_box([-half; 3], [half; 3], white);
    scene.meshes.push(mesh);
    scene.instances.push(Instance {
        mesh: scene.meshes.len() as u32 - 1,
        transform,
    });
}

fn scaled(s: f32, t: [f32; 3]) -> ddgi::scene::Affine {
    [
        [s, 0.0, 0.0, t[0]],
        [0.0, s, 0.0, t[1]],
        [0.0, 0.0, s, t[2]],
    ]
}

/// Rays from inside a closed cube of half-size `half`: a spherical
/// Fibonacci set and rays aimed at every vertex, edge and face diagonal.
fn cube_rays(half: f32, fibonacci: u32) -> Rays {
    let mut rays = Rays::new();
    let far = 10.0 * half;
    for i in 0..fibonacci {
        rays.push([0.0; 3], sfib::direction(i, fibonacci), far);
    }
    let mut targets = Vec::new();
    for x in [-1.0f32, 0.0, 1.0] {
        for y in [-1.0f32, 0.0, 1.0] {
            for z in [-1.0f32, 0.0, 1.0] {
                targets.push([x, y, z]);
            }
        }
    }
    for i in 0..=32 {
        let s = -1.0 + i as f32 / 16.0;
        targets.extend([
            [s, s, 1.0],
            [1.0, s, s],
            [s, 1.0, -s],
            [s, -1.0, s],
            [-1.0, s, -s],
            [s, -s, -1.0],
        ]);
        targets.extend([[s, 1.0, 1.0], [1.0, s, -1.0], [-1.0, -1.0, s]]);
    }
    for origin in [
        [0.0, 0.0, 0.0],
        [0.1, -0.2, 0.3],
        [0.9, 0.9, 0.9],
        [-0.5, 0.999, 0.0],
    ] {
        let origin = origin.map(|c: f32| c * half);
        for t in &targets {
            // Unnormalized: the target is at t = 1.
            let d = [0, 1, 2].map(|k| t[k] * half - origin[k]);
            rays.push(origin, d, 10.0);
        }
    }
    rays
}

/// Rays that lie in a face's plane, start on a face, or leave one.
fn edge_case_rays() -> Rays {
    let mut rays = Rays::new();
    let mut rng = Lcg::new(5);
    for _ in 0..256 {
        let (a, b) = (rng.next_signed(), rng.next_signed());
        // In the plane of the +y face, along x and along a diagonal.
        rays.push([a, 1.0, b], [1.0, 0.0, 0.0], 10.0);
        rays.push([a, 1.0, b], [1.0, 0.0, 1.0], 10.0);
        // Starting on the +z face, going in, out and along.
        rays.push([a, b, 1.0], [0.1, 0.2, -1.0], 10.0);
        rays.push([a, b, 1.0], [0.1, 0.2, 1.0], 10.0);
        // From outside, grazing the box.
        rays.push([-3.0, 1.0, b], [1.0, 0.0, 0.0], 10.0);
    }
    rays
}

/// A closed cube, a set of transformed instances, and two cubes at huge
/// and tiny scale: (name, scene, rays, scale, closed).
fn scenarios() -> Vec<(&'static str, SceneBvh, Rays, f32, bool)> {
    let mut out = Vec::new();
    for (name, half) in [
        ("closed cube", 1.0f32),
        ("closed cube at 1e4 m", 1e4),
        ("closed cube at 1e-3 m", 1e-3),
    ] {
        let mut scene = Scene::default();
        cube(&mut scene, half, scaled(1.0, [0.0; 3]));
        let fibonacci = if half == 1.0 { 100_000 } else { 4096 };
        out.push((
            name,
            SceneBvh::build(&scene),
            cube_rays(half, fibonacci),
            half,
            true,
        ));
    }
    let mut scene = Scene::default();
    cube(&mut scene, 1.0, scaled(1.0, [0.0; 3]));
    out.push((
        "faces: in-plane, on-surface, grazing",
        SceneBvh::build(&scene),
        edge_case_rays(),
        1.0,
        false,
    ));

    let mut scene = Scene::default();
    let mut rng = Lcg::new(6);
    for i in 0..12 {
        let (c, s) = ((i as f32).cos(), (i as f32).sin());
        let scale = 0.2 + 0.1 * rng.next_signed().abs();
        let t = [
            rng.next_signed() * 3.0,
            rng.next_signed() * 3.0,
            rng.next_signed() * 3.0,
        ];
        cube(
            &mut scene,
            1.0,
            [
                [c * scale, 0.0, s * scale, t[0]],
                [0.0, scale, 0.0, t[1]],
                [-s * scale, 0.0, c * scale, t[2]],
            ],
        );
    }
    // Degenerate triangles, built without validation (which would drop them).
    let mesh = Mesh {
        positions: vec![[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.5, 0.5, 0.5]],
        triangles: vec![[0, 1, 2], [3, 3, 3], [0, 1, 3]],
        materials: vec![0, 0, 0],
        ..Mesh::default()
    };
    scene.meshes.push(mesh);
    scene.instances.push(Instance {
        mesh: scene.meshes.len() as u32 - 1,
        transform: scaled(1.0, [0.0; 3]),
    });
    let mut rays = Rays::new();
    for i in 0..4096 {
        let o = [
            rng.next_signed() * 4.0,
            rng.next_signed() * 4.0,
            rng.next_signed() * 4.0,
        ];
        rays.push(o, sfib::direction(i, 4096), 20.0);
    }
    out.push((
        "instances and degenerate triangles",
        SceneBvh::build(&scene),
        rays,
        4.0,
        false,
    ));
    out
}

fn io(bvh: &SceneBvh, rays: &Rays) -> Vec<(u32, Io)> {
    let bytes = |b: &[u8]| {
        if b.is_empty() {
            vec![0; 16]
        } else {
            b.to_vec()
        }
    };
    vec![
        (0, Io::Input(BufferKind::Storage, rays.bytes())),
        (1, Io::Output(32 * rays.direction.len())),
        (
            7,
            Io::Input(
                BufferKind::Uniform,
                bytemuck::bytes_of(&bvh.params).to_vec(),
            ),
        ),
        (
            8,
            Io::Input(BufferKind::Storage, bytes(bytemuck::cast_slice(&bvh.nodes))),
        ),
        (
            9,
            Io::Input(
                BufferKind::Storage,
                bytes(bytemuck::cast_slice(&bvh.triangles)),
            ),
        ),
        (
            10,
            Io::Input(
                BufferKind::Storage,
                bytes(bytemuck::cast_slice(&bvh.instances)),
            ),
        ),
    ]
}

pub(crate) fn closest_hit<B: Backend>(
    gpu: &mut Gpu<'_, B>,
    any_hit: bool,
) -> Result<Vec<Check>, String> {
    let mut checks = Vec::new();
    for (name, bvh, rays, scale, closed) in scenarios() {
        let out = gpu.run(&io(&bvh, &rays), rays.direction.len() as u32)?;
        let words = &out[0];
        let (mut got_t, mut want_t) = (Vec::new(), Vec::new());
        let mut ids = Check::new(
            &format!("{name}: triangle ids"),
            Tolerance::EXACT,
            rays.direction.len(),
        );
        ids.tolerance.reason = "same traversal; a differing id must be a tie the twin confirms";
        let (mut misses, mut ties) = (0, 0);
        for (i, (o, d)) in rays.origin_tmax.iter().zip(&rays.direction).enumerate() {
            let origin = [o[0], o[1], o[2]];
            let want = twin::trace(&bvh, origin, *d, o[3], any_hit);
            let (t, triangle, front) = (
                f32::from_bits(words[8 * i]),
                words[8 * i + 4],
                words[8 * i + 3] == 1,
            );
            if triangle == NO_HIT {
                misses += 1;
            }
            if any_hit {
                // Any hit promises a hit, not which one.
                if (triangle == NO_HIT) != (want.triangle == NO_HIT) {
                    ids.fail(format!(
                        "[{i}] {origin:?} -> {d:?}: gpu {triangle}, twin {}",
                        want.triangle
                    ));
                }
                continue;
            }
            if triangle == want.triangle {
                if triangle != NO_HIT {
                    got_t.push(t);
                    want_t.push(want.t);
                    if front != want.front {
                        ids.fail(format!("[{i}] front face differs on triangle {triangle}"));
                    }
                }
            } else if is_tie(&bvh, (triangle, instance_of(words, i), t), &want, scale) {
                ties += 1;
            } else {
                ids.fail(format!(
                    "[{i}] {origin:?} -> {d:?}: gpu {triangle} at {t}, twin {} at {}",
                    want.triangle, want.t
                ));
            }
        }
        ids.what = format!("{} ({ties} documented ties)", ids.what);
        checks.push(ids);
        if !got_t.is_empty() {
            checks.push(compare_f32(
                &format!("{name}: t"),
                &got_t,
                &want_t,
                t_tolerance(scale),
                |i| i.to_string(),
            ));
        }
        if closed {
            let mut leak = Check::new(
                &format!("{name}: no misses from inside"),
                Tolerance::EXACT,
                rays.direction.len(),
            );
            leak.tolerance.reason = "watertight test: a closed mesh has no gaps at shared edges";
            if misses > 0 {
                leak.fail(format!("{misses} rays escaped"));
                leak.failures = misses;
            }
            checks.push(leak);
        }
    }
    Ok(checks)
}

fn instance_of(words: &[u32], i: usize) -> u32 {
    words[8 * i + 5]
}

/// A documented tie: at a shared edge or vertex either triangle may be
/// reported (the sign of an edge function that is zero in exact arithmetic
/// depends on rounding). The GPU's triangle must share a vertex with the
/// twin's, in the same instance, at the same distance within tolerance.
fn is_tie(
    bvh: &SceneBvh,
    (triangle, instance, t): (u32, u32, f32),
    want: &twin::Hit,
    scale: f32,
) -> bool {
    let (Some(a), Some(b)) = (
        bvh.triangles.get(triangle as usize),
        bvh.triangles.get(want.triangle as usize),
    ) else {
        return false;
    };
    let shares_vertex = [a.v0, a.v1, a.v2]
        .iter()
        .any(|p| [b.v0, b.v1, b.v2].contains(p));
    let tol = t_tolerance(scale);
    let close = (t - want.t).abs() <= tol.abs
        || crate::compare::ulp_distance(t, want.t) <= u64::from(tol.ulp);
    instance == want.instance && shares_vertex && close
}
