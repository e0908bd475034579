//! Built-in scenes, by name (see [`NAMES`]). Metres, y up. Every surface's
//! front face looks into the air it bounds: walls of a room face into the
//! room, solid objects face outward.

use super::{Instance, Light, Material, Mesh, Scene, Sky, IDENTITY};

type P = [f32; 3];

/// Every built-in scene name `by_name` knows.
pub const NAMES: &[&str] = &[
    "cornell",
    "furnace",
    "two_rooms",
    "sky_only",
    "maze",
    "dynamic",
];

/// Default wall thickness of [`two_rooms`], metres.
pub const TWO_ROOMS_WALL: f32 = 0.2;
/// Default triangle budget of [`maze`].
pub const MAZE_TRIANGLES: usize = 10_000;

/// A built-in scene at its default parameters.
pub fn by_name(name: &str) -> Option<Scene> {
    match name {
        "cornell" => Some(cornell()),
        "furnace" => Some(furnace()),
        "two_rooms" => Some(two_rooms(TWO_ROOMS_WALL)),
        "sky_only" => Some(sky_only()),
        "maze" => Some(maze(MAZE_TRIANGLES)),
        "dynamic" => Some(dynamic()),
        _ => None,
    }
}

fn mesh(name: &str) -> Mesh {
    Mesh {
        name: name.into(),
        ..Mesh::default()
    }
}

// Index of each face in `box_faces`.
const NEG_Z: usize = 4;

/// The six outward faces of an axis-aligned box, in `Mesh::add_box`'s order
/// (-x, +x, -y, +y, -z, +z), each counter-clockwise seen from outside.
fn box_faces(min: P, max: P) -> [[P; 4]; 6] {
    let [x0, y0, z0] = min;
    let [x1, y1, z1] = max;
    [
        [[x0, y0, z0], [x0, y0, z1], [x0, y1, z1], [x0, y1, z0]],
        [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]],
        [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]],
        [[x0, y1, z0], [x0, y1, z1], [x1, y1, z1], [x1, y1, z0]],
        [[x0, y0, z0], [x0, y1, z0], [x1, y1, z0], [x1, y0, z0]],
        [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]],
    ]
}

/// The same quad seen from its back (keeps corner 0 and the 0-2 diagonal).
fn flip(q: [P; 4]) -> [P; 4] {
    [q[0], q[3], q[2], q[1]]
}

/// A quad with a quad hole as four trapezoids `outer[i], outer[i+1],
/// hole[i+1], hole[i]`: no vertex lands on another edge (no T-junctions),
/// so the hole's edges can be shared exactly with a tunnel. Both quads are
/// counter-clockwise from the front, with `hole[i]` nearest `outer[i]`.
fn add_with_hole(mesh: &mut Mesh, outer: [P; 4], hole: [P; 4], material: u32) {
    for i in 0..4 {
        let j = (i + 1) % 4;
        mesh.add_polygon(&[outer[i], outer[j], hole[j], hole[i]], material);
    }
}

fn normalize(v: P) -> P {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / len)
}

/// The measured Cornell box (shared/data/cornell_box.md), millimetres
/// scaled to metres: x in [0, 0.556], y in [0, 0.5488], z in [0, 0.5592],
/// open at z = 0, black sky, lit only by the emissive ceiling quad.
pub fn cornell() -> Scene {
    let mut scene = Scene::default();
    let white = scene.add_material(Material::diffuse([0.725, 0.71, 0.68]));
    let red = scene.add_material(Material::diffuse([0.63, 0.065, 0.05]));
    let green = scene.add_material(Material::diffuse([0.14, 0.45, 0.091]));
    let light = scene.add_material(Material::emitter([17.0, 12.0, 4.0]));
    // Flat millimetre quads (x, y, z per corner) to metres.
    let m = |q: [f32; 12]| -> [P; 4] {
        std::array::from_fn(|i| std::array::from_fn(|k| q[3 * i + k] * 0.001))
    };

    // The data lists each quad counter-clockwise from inside, so the walls
    // face inward as given. The red wall is 3 mm off planar in the data;
    // its two triangles follow it, as every renderer of this box does.
    let mut room = mesh("cornell_room");
    #[rustfmt::skip]
    let walls = [
        ([552.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 559.2, 549.6, 0.0, 559.2], white), // floor
        ([556.0, 548.8, 0.0, 556.0, 548.8, 559.2, 0.0, 548.8, 559.2, 0.0, 548.8, 0.0], white), // ceiling
        ([549.6, 0.0, 559.2, 0.0, 0.0, 559.2, 0.0, 548.8, 559.2, 556.0, 548.8, 559.2], white), // back
        ([0.0, 0.0, 559.2, 0.0, 0.0, 0.0, 0.0, 548.8, 0.0, 0.0, 548.8, 559.2], green), // right
        ([552.8, 0.0, 0.0, 549.6, 0.0, 559.2, 556.0, 548.8, 559.2, 556.0, 548.8, 0.0], red), // left
    ];
    for (quad, material) in walls {
        room.add_polygon(&m(quad), material);
    }
    scene.add_mesh(room);

    // 0.5 mm below the ceiling, so that no triangle is coplanar with it;
    // counter-clockwise from below, so it emits downward.
    let y = 548.3;
    let mut lamp = mesh("cornell_light");
    let quad = [
        343.0, y, 227.0, 343.0, y, 332.0, 213.0, y, 332.0, 213.0, y, 227.0,
    ];
    lamp.add_polygon(&m(quad), light);
    scene.add_mesh(lamp);

    // Tops are counter-clockwise from above; sides drop to the floor. No
    // bottom face: it would lie on the floor, coplanar with it.
    #[rustfmt::skip]
    let blocks = [
        ("short_block", [130.0, 165.0, 65.0, 82.0, 165.0, 225.0, 240.0, 165.0, 272.0, 290.0, 165.0, 114.0]),
        ("tall_block", [423.0, 330.0, 247.0, 265.0, 330.0, 296.0, 314.0, 330.0, 456.0, 472.0, 330.0, 406.0]),
    ];
    for (name, top) in blocks {
        let top = m(top);
        let mut block = mesh(name);
        block.add_polygon(&top, white);
        for i in 0..4 {
            let (a, b) = (top[i], top[(i + 1) % 4]);
            let ground = |p: P| [p[0], 0.0, p[2]];
            block.add_polygon(&[a, ground(a), ground(b), b], white);
        }
        scene.add_mesh(block);
    }
    scene
}

/// Frames in one cycle of [`dynamic`]: the cube crosses the box and back.
pub const DYNAMIC_PERIOD: u64 = 120;
/// The ceiling light of [`dynamic`] is off for frames in this part of each
/// cycle.
pub const DYNAMIC_DARK: std::ops::Range<u64> = 60..90;
const DYNAMIC_CUBE: f32 = 0.12;

/// The Cornell box with a 12 cm white cube (the last instance) that
/// travels across it in front of the blocks, and a ceiling light that
/// switches off and back on; [`dynamic_frame`] says where things are.
pub fn dynamic() -> Scene {
    let mut scene = cornell();
    let white = 0;
    let mut cube = mesh("moving_cube");
    let h = 0.5 * DYNAMIC_CUBE;
    cube.add_box([-h; 3], [h; 3], white);
    scene.add_mesh(cube);
    let (instances, materials) = dynamic_frame(&scene, 0);
    scene.instances = instances;
    scene.materials = materials;
    scene
}

/// The instances and materials of [`dynamic`] (passed as `scene`) at
/// `frame`: the cube's x goes 0.1 -> 0.45 -> 0.1 m over a cycle, and the
/// light's emission is zero during [`DYNAMIC_DARK`].
pub fn dynamic_frame(scene: &Scene, frame: u64) -> (Vec<Instance>, Vec<Material>) {
    let phase = (frame % DYNAMIC_PERIOD) as f32 / DYNAMIC_PERIOD as f32;
    let along = 1.0 - (2.0 * phase - 1.0).abs();
    let mut instances = scene.instances.clone();
    if let Some(cube) = instances.last_mut() {
        let mut t = IDENTITY;
        t[0][3] = 0.1 + 0.35 * along;
        t[1][3] = 0.3;
        t[2][3] = 0.12;
        cube.transform = t;
    }
    let mut materials = scene.materials.clone();
    let dark = DYNAMIC_DARK.contains(&(frame % DYNAMIC_PERIOD));
    if let Some(lamp) = materials.get_mut(3) {
        *lamp = Material::emitter(if dark { [0.0; 3] } else { [17.0, 12.0, 4.0] });
    }
    (instances, materials)
}

/// A 2 x 0.2 x 2 m slab centred at the origin, albedo exactly 1, under a
/// uniform sky of radiance 1: every unoccluded probe reads E = pi.
pub fn furnace() -> Scene {
    let mut scene = Scene {
        sky: Sky::Uniform([1.0; 3]),
        ..Scene::default()
    };
    let white = scene.add_material(Material::diffuse([1.0; 3]));
    let mut slab = mesh("furnace_slab");
    slab.add_box([-1.0, -0.1, -1.0], [1.0, 0.1, 1.0], white);
    scene.add_mesh(slab);
    scene
}

/// The light-leak test. Two 4 x 3 x 4 m rooms side by side along x, floors
/// at y = 0, z in [0, 4]; the interior wall is the slab |x| < t/2 with no
/// opening; floor, ceiling and outer walls are t thick too. The lit room
/// (x < 0) has a 1.6 x 1.4 m window in its -z outer wall (x centred on the
/// room, y in [0.8, 2.2]); the sun comes down at 45 degrees through it,
/// direction (0, -1, 1)/sqrt 2. The sky is black, so that the sun is the
/// only source and any light in the closed room is a leak.
///
/// The building is one closed surface with a handle: outer shell (facing
/// out), lit room (facing in) and the window's reveal (facing into the
/// opening) join edge to edge; the closed room is a separate closed box.
///
/// `wall_thickness` is clamped to [1 mm, 10 m]; a non-finite one reads as
/// the default.
pub fn two_rooms(wall_thickness: f32) -> Scene {
    let t = if wall_thickness.is_finite() {
        wall_thickness.clamp(1e-3, 10.0)
    } else {
        TWO_ROOMS_WALL
    };
    let h = 0.5 * t;
    let (rx, ry, rz) = (4.0, 3.0, 4.0);
    let mut scene = Scene::default();
    let white = scene.add_material(Material::diffuse([0.7; 3]));
    scene.lights.push(Light::Sun {
        direction: normalize([0.0, -1.0, 1.0]),
        irradiance: [3.0; 3],
    });

    let (outer_lo, outer_hi) = ([-rx - h - t, -t, -t], [rx + h + t, ry + t, rz + t]);
    let (lit_lo, lit_hi) = ([-rx - h, 0.0, 0.0], [-h, ry, rz]);
    let (dark_lo, dark_hi) = ([h, 0.0, 0.0], [rx + h, ry, rz]);
    let xc = -0.5 * rx - h;
    // The window box spans the outer wall exactly (z from -t to 0), so its
    // corners are bit-identical to the holes cut in both wall faces.
    let (win_lo, win_hi) = ([xc - 0.8, 0.8, -t], [xc + 0.8, 2.2, 0.0]);
    let hole = |z: f32| box_faces([win_lo[0], win_lo[1], z], [win_hi[0], win_hi[1], z])[NEG_Z];

    let mut building = mesh("building");
    for (i, face) in box_faces(outer_lo, outer_hi).into_iter().enumerate() {
        if i == NEG_Z {
            add_with_hole(&mut building, face, hole(-t), white);
        } else {
            building.add_polygon(&face, white);
        }
    }
    for (i, face) in box_faces(lit_lo, lit_hi).into_iter().enumerate() {
        if i == NEG_Z {
            add_with_hole(&mut building, flip(face), flip(hole(0.0)), white);
        } else {
            building.add_polygon(&flip(face), white);
        }
    }
    for face in box_faces(dark_lo, dark_hi) {
        building.add_polygon(&flip(face), white);
    }
    // The window's reveal: the window box's four sides, facing inward.
    for face in &box_faces(win_lo, win_hi)[..4] {
        building.add_polygon(&flip(*face), white);
    }
    scene.add_mesh(building);
    scene
}

/// Nothing but a uniform sky of radiance 1 (E = pi everywhere).
pub fn sky_only() -> Scene {
    Scene {
        sky: Sky::Uniform([1.0; 3]),
        ..Scene::default()
    }
}

// Maze dimensions, metres.
const CELL: f32 = 2.0;
const WALL: f32 = 0.2; // wall thickness
const POST: f32 = 0.3; // pillar side, > WALL so wall ends hide inside
const WALL_TOP: f32 = 2.5;
const POST_TOP: f32 = 2.6; // != WALL_TOP: no coplanar tops
const FLOOR: f32 = 0.2; // floor slab thickness, top at y = 0

/// Cells (nx, nz) for a triangle budget. A perfect maze of nx x nz cells
/// keeps (nx+1)(nz+1) walls (its walls form a spanning tree of the grid's
/// dual), with as many pillars, 12 triangles each, plus the floor's 12.
fn maze_grid(target_triangles: usize) -> (usize, usize) {
    let k = (target_triangles.saturating_sub(12) as f64 / 24.0).max(4.0);
    let a = k.sqrt().round().max(2.0);
    let b = (k / a).round().max(2.0);
    (a as usize - 1, b as usize - 1)
}

/// Knuth's MMIX LCG: deterministic without a rand dependency.
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) as usize) % n
    }
}

/// A perfect maze (recursive backtracker, fixed seed) of 2 m cells with
/// 0.2 m walls 2.5 m high on a floor slab, about `target_triangles`
/// triangles (within 1.5x from 1e3 to 1e6), a sun and a blue sky.
///
/// No faces coincide: pillars at every grid vertex are wider and taller
/// than the walls, whose ends stop inside them at different offsets, and
/// walls and pillars sink into the floor to different depths.
pub fn maze(target_triangles: usize) -> Scene {
    let (nx, nz) = maze_grid(target_triangles);
    // wall_x[i + j*(nx+1)]: on the line x = i*CELL, beside cell row j.
    // wall_z[i + j*nx]: on the line z = j*CELL, beside cell column i.
    let mut wall_x = vec![true; (nx + 1) * nz];
    let mut wall_z = vec![true; nx * (nz + 1)];
    let mut visited = vec![false; nx * nz];
    let mut rng = Lcg(0x0dd9_1a2e);
    let mut stack = vec![(0usize, 0usize)];
    visited[0] = true;
    while let Some(&(i, j)) = stack.last() {
        // (neighbour, is an x wall, wall index)
        let mut next = [((0, 0), false, 0); 4];
        let mut n = 0;
        let mut offer = |cell: (usize, usize), x: bool, wall: usize| {
            if !visited[cell.0 + cell.1 * nx] {
                next[n] = (cell, x, wall);
                n += 1;
            }
        };
        if i > 0 {
            offer((i - 1, j), true, i + j * (nx + 1));
        }
        if i + 1 < nx {
            offer((i + 1, j), true, i + 1 + j * (nx + 1));
        }
        if j > 0 {
            offer((i, j - 1), false, i + j * nx);
        }
        if j + 1 < nz {
            offer((i, j + 1), false, i + (j + 1) * nx);
        }
        if n == 0 {
            stack.pop();
            continue;
        }
        let (cell, x, wall) = next[rng.below(n)];
        if x {
            wall_x[wall] = false;
        } else {
            wall_z[wall] = false;
        }
        visited[cell.0 + cell.1 * nx] = true;
        stack.push(cell);
    }

    let mut scene = Scene {
        sky: Sky::Gradient {
            zenith: [0.15, 0.3, 0.6],
            horizon: [0.5, 0.55, 0.6],
        },
        ..Scene::default()
    };
    let floor_m = scene.add_material(Material::diffuse([0.5; 3]));
    let wall_m = scene.add_material(Material::diffuse([0.75, 0.72, 0.68]));
    scene.lights.push(Light::Sun {
        direction: normalize([0.35, -0.8, 0.25]),
        irradiance: [3.0; 3],
    });

    let boxes = 1 + (nx + 1) * (nz + 1) + wall_x.len() + wall_z.len();
    let mut m = mesh("maze");
    m.positions.reserve(boxes * 24);
    m.triangles.reserve(boxes * 12);
    m.materials.reserve(boxes * 12);
    let (sx, sz) = (nx as f32 * CELL, nz as f32 * CELL);
    m.add_box([-CELL, -FLOOR, -CELL], [sx + CELL, 0.0, sz + CELL], floor_m);
    let (w, p, end) = (0.5 * WALL, 0.5 * POST, 0.25 * POST);
    for j in 0..=nz {
        for i in 0..=nx {
            let (x, z) = (i as f32 * CELL, j as f32 * CELL);
            m.add_box([x - p, -0.1, z - p], [x + p, POST_TOP, z + p], wall_m);
            if j < nz && wall_x[i + j * (nx + 1)] {
                let (lo, hi) = ([x - w, -0.05, z + end], [x + w, WALL_TOP, z + CELL - end]);
                m.add_box(lo, hi, wall_m);
            }
            if i < nx && wall_z[i + j * nx] {
                let (lo, hi) = ([x + end, -0.05, z - w], [x + CELL - end, WALL_TOP, z + w]);
                m.add_box(lo, hi, wall_m);
            }
        }
    }
    scene.add_mesh(m);
    scene
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn sub(a: P, b: P) -> P {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }
    fn dot(a: P, b: P) -> f32 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    fn tris(mesh: &Mesh) -> impl Iterator<Item = [P; 3]> + '_ {
        mesh.triangles
            .iter()
            .map(|t| t.map(|i| mesh.positions[i as usize]))
    }
    /// (unnormalised front normal, centroid)
    fn normal_centroid([a, b, c]: [P; 3]) -> (P, P) {
        let (u, v) = (sub(b, a), sub(c, a));
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        (n, std::array::from_fn(|k| (a[k] + b[k] + c[k]) / 3.0))
    }

    type Key = [u32; 3];
    fn key(p: P) -> Key {
        p.map(f32::to_bits)
    }

    /// Directed edges, vertices welded by exact position.
    fn edges(mesh: &Mesh) -> HashMap<(Key, Key), usize> {
        let mut count = HashMap::new();
        for t in tris(mesh) {
            for k in 0..3 {
                *count.entry((key(t[k]), key(t[(k + 1) % 3]))).or_insert(0) += 1;
            }
        }
        count
    }

    /// Directed edges that are not matched by exactly one opposite edge:
    /// boundary edges, T-junctions, non-manifold or mis-oriented edges.
    fn open_edges(mesh: &Mesh) -> usize {
        let e = edges(mesh);
        e.iter()
            .filter(|((a, b), n)| **n != 1 || e.get(&(*b, *a)) != Some(&1))
            .count()
    }

    /// Connected component of each triangle, joined through welded edges.
    fn components(mesh: &Mesh) -> Vec<usize> {
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let mut parent: Vec<usize> = (0..mesh.triangles.len()).collect();
        let mut owner: HashMap<(Key, Key), usize> = HashMap::new();
        for (ti, t) in tris(mesh).enumerate() {
            for k in 0..3 {
                let (a, b) = (key(t[k]), key(t[(k + 1) % 3]));
                let edge = if a < b { (a, b) } else { (b, a) };
                let other = *owner.entry(edge).or_insert(ti);
                let (ra, rb) = (root(&mut parent, ti), root(&mut parent, other));
                parent[ra] = rb;
            }
        }
        (0..parent.len()).map(|i| root(&mut parent, i)).collect()
    }

    #[test]
    fn every_name_validates_without_dropping_triangles() {
        for name in NAMES {
            let scene = by_name(name).unwrap_or_else(|| panic!("{name} missing"));
            let (_, report) = scene.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(report.degenerate_triangles_dropped, 0, "{name}");
        }
        assert!(by_name("nope").is_none());
        for t in [0.01, 0.05, 1.0] {
            let (_, r) = two_rooms(t).validate().unwrap();
            assert_eq!(r.degenerate_triangles_dropped, 0);
        }
    }

    #[test]
    fn cornell_dimensions_light_and_orientation() {
        let s = cornell();
        let (lo, hi) = s.bounds().unwrap();
        for (got, want) in lo
            .iter()
            .chain(&hi)
            .zip([0.0, 0.0, 0.0, 0.556, 0.5488, 0.5592])
        {
            assert!((got - want).abs() < 1e-6, "{lo:?} {hi:?}");
        }
        let emissive: Vec<_> = s
            .materials
            .iter()
            .filter(|m| m.emission != [0.0; 3])
            .collect();
        assert_eq!(emissive.len(), 1);
        assert_eq!(emissive[0].emission, [17.0, 12.0, 4.0]);
        assert_eq!(emissive[0].albedo, [0.0; 3]);
        assert_eq!(s.lights.len(), 0);
        assert_eq!(s.sky, Sky::BLACK);
        let centre = [0.278, 0.274, 0.28];
        for mesh in &s.meshes {
            let top: Vec<P> = tris(mesh).flatten().filter(|p| p[1] > 0.0).collect();
            let mid: P =
                std::array::from_fn(|k| top.iter().map(|p| p[k]).sum::<f32>() / top.len() as f32);
            for t in tris(mesh) {
                let (n, c) = normal_centroid(t);
                match mesh.name.as_str() {
                    "cornell_room" => assert!(dot(n, sub(centre, c)) > 0.0, "wall faces out"),
                    "cornell_light" => {
                        assert!(n[0] == 0.0 && n[2] == 0.0 && n[1] < 0.0);
                        assert!(t.iter().all(|p| (p[1] - 0.5483).abs() < 1e-6));
                    }
                    _ => {
                        let block_centre = [mid[0], 0.5 * mid[1], mid[2]];
                        assert!(dot(n, sub(c, block_centre)) > 0.0, "{} faces in", mesh.name);
                    }
                }
            }
        }
        assert_eq!(s.triangle_count(), 10 + 2 + 2 * 10);
    }

    #[test]
    fn furnace_is_a_white_outward_slab_under_a_unit_sky() {
        let s = furnace();
        assert!(s
            .materials
            .iter()
            .all(|m| m.albedo == [1.0; 3] && m.emission == [0.0; 3]));
        assert_eq!(s.sky, Sky::Uniform([1.0; 3]));
        assert_eq!(s.bounds(), Some(([-1.0, -0.1, -1.0], [1.0, 0.1, 1.0])));
        for t in tris(&s.meshes[0]) {
            let (n, c) = normal_centroid(t);
            assert!(dot(n, c) > 0.0);
        }
        assert_eq!(open_edges(&s.meshes[0]), 0);
    }

    /// x of each plane perpendicular to x that carries a triangle.
    fn x_planes(mesh: &Mesh) -> Vec<f32> {
        let mut xs: Vec<f32> = tris(mesh)
            .filter(|t| t[0][0] == t[1][0] && t[1][0] == t[2][0])
            .map(|t| t[0][0])
            .collect();
        xs.sort_by(f32::total_cmp);
        xs.dedup();
        xs
    }

    #[test]
    fn two_rooms_interior_wall_follows_the_parameter() {
        for t in [0.05f32, 0.2, 0.7] {
            let s = two_rooms(t);
            let xs = x_planes(&s.meshes[0]);
            // The two faces of the interior wall are the planes nearest x = 0.
            let left = xs
                .iter()
                .copied()
                .filter(|x| *x < 0.0)
                .fold(f32::MIN, f32::max);
            let right = xs
                .iter()
                .copied()
                .filter(|x| *x > 0.0)
                .fold(f32::MAX, f32::min);
            assert!((right - left - t).abs() < 1e-6, "t {t}: {left} {right}");
            assert!((left + 0.5 * t).abs() < 1e-6);
            let (lo, hi) = s.bounds().unwrap();
            assert!((hi[0] - lo[0] - (8.0 + 3.0 * t)).abs() < 1e-5);
            assert!((hi[1] - lo[1] - (3.0 + 2.0 * t)).abs() < 1e-5);
            assert!((hi[2] - lo[2] - (4.0 + 2.0 * t)).abs() < 1e-5);
        }
    }

    /// Closedness: with vertices welded by position, every directed edge
    /// meets exactly one opposite edge, so the surface has no boundary at
    /// all (the window's reveal seals the wall's thickness around the
    /// opening). The opening shows up in the topology instead: the outside
    /// and the lit room are one connected surface, the closed room another
    /// that touches nothing else. Removing the reveal, cutting the interior
    /// wall, or a T-junction anywhere makes this fail (checked below).
    #[test]
    fn two_rooms_is_closed_except_through_the_window() {
        let s = two_rooms(TWO_ROOMS_WALL);
        let b = &s.meshes[0];
        assert_eq!(open_edges(b), 0);
        let comp = components(b);
        let of = |pred: &dyn Fn(P) -> bool| {
            let i = tris(b).position(|t| pred(normal_centroid(t).1)).unwrap();
            comp[i]
        };
        let outside = of(&|c| c[0] < -4.2);
        let lit_floor = of(&|c| c[1] == 0.0 && c[0] < 0.0);
        let dark_floor = of(&|c| c[1] == 0.0 && c[0] > 0.0);
        assert_eq!(outside, lit_floor, "no opening into the lit room");
        assert_ne!(outside, dark_floor, "the closed room is open");
        let mut roots = comp.clone();
        roots.sort();
        roots.dedup();
        assert_eq!(roots.len(), 2);
        // The dark room's surface is exactly its own 12 inward triangles.
        let dark: Vec<_> = tris(b)
            .zip(&comp)
            .filter(|(_, c)| **c == dark_floor)
            .collect();
        assert_eq!(dark.len(), 12);
        for (t, _) in dark {
            assert!(t.iter().flatten().all(|v| (-1e-6..=4.1 + 1e-6).contains(v)));
        }
        // Without the reveal (the last 4 quads), the window's rims are open.
        let mut cut = b.clone();
        cut.triangles.truncate(cut.triangles.len() - 8);
        assert_eq!(open_edges(&cut), 8); // 4 rim edges on each wall face
    }

    #[test]
    fn two_rooms_sun_reaches_the_lit_floor_through_the_window() {
        let t = TWO_ROOMS_WALL;
        let s = two_rooms(t);
        let Light::Sun { direction: d, .. } = s.lights[0] else {
            panic!("no sun")
        };
        // Follow a sun ray that lands on the lit floor at (-2.1, 0, 1.5),
        // back toward the sun: it must cross both faces of the outer wall
        // inside the window (x in [-2.9, -1.3], y in [0.8, 2.2]).
        let p = [-2.0 - 0.5 * t, 0.0, 1.5];
        for z in [0.0, -t] {
            let s = (z - p[2]) / -d[2];
            let q = [p[0] - s * d[0], p[1] - s * d[1]];
            assert!(s > 0.0 && (-2.9..=-1.3).contains(&q[0]));
            assert!((0.8..=2.2).contains(&q[1]), "{q:?}");
        }
        assert_eq!(s.sky, Sky::BLACK);
        assert_eq!(s.triangle_count(), 56);
    }

    #[test]
    fn sky_only_has_no_geometry() {
        let s = sky_only();
        assert_eq!(s.triangle_count(), 0);
        assert!(s.lights.is_empty());
        assert_eq!(s.sky, Sky::Uniform([1.0; 3]));
    }

    #[test]
    fn maze_triangle_counts_track_the_target() {
        for target in [1_000, 10_000, 100_000, 1_000_000] {
            let s = maze(target);
            let n = s.triangle_count();
            let ratio = n as f64 / target as f64;
            assert!((1.0 / 1.5..=1.5).contains(&ratio), "{target}: {n}");
            // A perfect maze keeps exactly (nx+1)(nz+1) walls.
            let (nx, nz) = maze_grid(target);
            assert_eq!(n, 12 + 24 * (nx + 1) * (nz + 1), "{target}");
        }
        assert_eq!(maze(5_000), maze(5_000));
        assert!(maze(0).validate().is_ok());
    }
}
