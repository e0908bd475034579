//! Twin of kernels/lib/bvh.wgsl: the same traversal order, slab test and
//! watertight triangle test over the same buffers.
//!
//! [`trace_counted`] walks the same code with a [`Counter`] that tallies
//! the work of one ray (node visits, triangle tests, stack depth, bytes
//! fetched in the GPU layout of [`crate::bvh`]); [`trace`] passes the no-op
//! [`NoCount`], which the compiler removes.

use super::math::{cross, dot, sub, V3};
use crate::bvh::{BvhInstance, BvhNode, SceneBvh};

#[cfg(test)]
mod entry;

pub const NO_HIT: u32 = u32::MAX;
const STACK: usize = 64;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub t: f32,
    pub triangle: u32,
    pub u: f32,
    pub v: f32,
    pub front: bool,
    pub instance: u32,
}

impl Hit {
    /// No hit yet, looking up to `t_max`.
    pub fn miss(t_max: f32) -> Self {
        Self {
            t: t_max,
            triangle: NO_HIT,
            u: 0.0,
            v: 0.0,
            front: false,
            instance: NO_HIT,
        }
    }
}

fn safe_direction(d: V3) -> V3 {
    d.map(|c| {
        if c.abs() < 1e-30 {
            if c >= 0.0 {
                1e-30
            } else {
                -1e-30
            }
        } else {
            c
        }
    })
}

fn slab(lo: V3, hi: V3, origin: V3, inv: V3, t_max: f32) -> f32 {
    let mut near = [0.0; 3];
    let mut far = [0.0; 3];
    for k in 0..3 {
        let t0 = (lo[k] - origin[k]) * inv[k];
        let t1 = (hi[k] - origin[k]) * inv[k];
        near[k] = t0.min(t1);
        far[k] = t0.max(t1);
    }
    let enter = near[0].max(near[1]).max(near[2].max(0.0));
    let exit = far[0].min(far[1]).min(far[2].min(t_max));
    if enter <= exit {
        enter
    } else {
        -1.0
    }
}

#[derive(Clone, Copy)]
pub struct Shear {
    kx: usize,
    ky: usize,
    kz: usize,
    s: V3,
}

pub fn shear(d: V3) -> Shear {
    let a = d.map(f32::abs);
    let kz = if a[0] > a[1] && a[0] > a[2] {
        0
    } else if a[1] > a[2] {
        1
    } else {
        2
    };
    let mut kx = (kz + 1) % 3;
    let mut ky = (kx + 1) % 3;
    if d[kz] < 0.0 {
        std::mem::swap(&mut kx, &mut ky);
    }
    Shear {
        kx,
        ky,
        kz,
        s: [d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]],
    }
}

fn edge(p: [f32; 2], q: [f32; 2]) -> f32 {
    if p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]) {
        p[0] * q[1] - p[1] * q[0]
    } else {
        -(q[0] * p[1] - q[1] * p[0])
    }
}

/// (t, b1, b2, det); t = -1 on a miss.
pub fn triangle(v0: V3, v1: V3, v2: V3, origin: V3, sh: Shear, t_max: f32) -> [f32; 4] {
    let (a, b, c) = (sub(v0, origin), sub(v1, origin), sub(v2, origin));
    let project = |p: V3| [p[sh.kx] - sh.s[0] * p[sh.kz], p[sh.ky] - sh.s[1] * p[sh.kz]];
    let (a2, b2, c2) = (project(a), project(b), project(c));
    let u = edge(c2, b2);
    let v = edge(a2, c2);
    let w = edge(b2, a2);
    let miss = [-1.0, 0.0, 0.0, 0.0];
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return miss;
    }
    let det = u + v + w;
    if det == 0.0 {
        return miss;
    }
    let t_scaled = u * (sh.s[2] * a[sh.kz]) + v * (sh.s[2] * b[sh.kz]) + w * (sh.s[2] * c[sh.kz]);
    let t = t_scaled / det;
    if !(t > 0.0 && t < t_max) {
        return miss;
    }
    [t, v / det, w / det, det]
}

fn transform(m: &[[f32; 4]; 3], p: V3, w: f32) -> V3 {
    std::array::from_fn(|r| m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] * w)
}

fn push_order(left: u32, t_left: f32, t_right: f32) -> ([u32; 2], usize) {
    match (t_left >= 0.0, t_right >= 0.0) {
        (true, true) if t_left <= t_right => ([left + 1, left], 2),
        (true, true) => ([left, left + 1], 2),
        (true, false) => ([left, 0], 1),
        (false, true) => ([left + 1, 0], 1),
        (false, false) => ([0, 0], 0),
    }
}

/// What the traversal tells a counter. Every method defaults to nothing.
pub trait Counter {
    /// A node popped from a stack and slab-tested (one 32-byte load).
    fn visit(&mut self) {}
    /// The two children of an interior node loaded (2 x 32 bytes).
    fn children(&mut self) {}
    /// An instance entered from a top-level leaf (one 64-byte load).
    fn instance(&mut self) {}
    /// A ray-triangle test (one 48-byte load).
    fn triangle(&mut self) {}
    /// Entries live on the top- and bottom-level stacks together.
    fn depth(&mut self, _entries: usize) {}
}

/// The counter of the plain [`trace`]: counts nothing.
pub struct NoCount;

impl Counter for NoCount {}

/// The work of one ray, as [`trace_counted`] counts it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayCounts {
    /// Nodes popped and slab-tested, both levels.
    pub node_visits: u32,
    /// Interior nodes whose two children were loaded and slab-tested.
    pub interior: u32,
    pub instances: u32,
    pub triangle_tests: u32,
    /// Most entries live on the two stacks at once.
    pub max_stack: u32,
}

/// `BvhNode`, `BvhTriangle`, `BvhInstance` in bvh.wgsl's layout.
pub const NODE_BYTES: u64 = std::mem::size_of::<crate::bvh::BvhNode>() as u64;
pub const TRIANGLE_BYTES: u64 = std::mem::size_of::<crate::bvh::BvhTriangle>() as u64;
pub const INSTANCE_BYTES: u64 = std::mem::size_of::<BvhInstance>() as u64;

impl RayCounts {
    /// Nodes fetched: each visit, and both children of each interior node.
    pub fn node_loads(&self) -> u32 {
        self.node_visits + 2 * self.interior
    }

    /// Bytes the GPU kernel loads from the BVH buffers for this ray (the
    /// hit's normal re-reads a triangle and an instance: not counted).
    pub fn bytes(&self) -> u64 {
        NODE_BYTES * u64::from(self.node_loads())
            + TRIANGLE_BYTES * u64::from(self.triangle_tests)
            + INSTANCE_BYTES * u64::from(self.instances)
    }
}

impl Counter for RayCounts {
    fn visit(&mut self) {
        self.node_visits += 1;
    }
    fn children(&mut self) {
        self.interior += 1;
    }
    fn instance(&mut self) {
        self.instances += 1;
    }
    fn triangle(&mut self) {
        self.triangle_tests += 1;
    }
    fn depth(&mut self, entries: usize) {
        self.max_stack = self.max_stack.max(entries as u32);
    }
}

/// Closest hit (or, with `any_hit`, the first found) for 0 < t < t_max.
#[inline]
pub fn trace(bvh: &SceneBvh, origin: V3, direction: V3, t_max: f32, any_hit: bool) -> Hit {
    trace_with(bvh, origin, direction, t_max, any_hit, &mut NoCount)
}

/// [`trace`], and the work it did.
pub fn trace_counted(
    bvh: &SceneBvh,
    origin: V3,
    direction: V3,
    t_max: f32,
    any_hit: bool,
) -> (Hit, RayCounts) {
    let mut counts = RayCounts::default();
    let hit = trace_with(bvh, origin, direction, t_max, any_hit, &mut counts);
    (hit, counts)
}

/// The traversal, telling `counter` what it does.
#[inline]
pub fn trace_with<C: Counter>(
    bvh: &SceneBvh,
    origin: V3,
    direction: V3,
    t_max: f32,
    any_hit: bool,
    counter: &mut C,
) -> Hit {
    let mut hit = Hit::miss(t_max);
    if bvh.params.instance_count == 0 {
        return hit;
    }
    let nodes = &bvh.nodes;
    let world_inv = safe_direction(direction).map(|c| 1.0 / c);
    let mut top_stack = [0u32; STACK];
    top_stack[0] = bvh.params.tlas_root;
    let mut top = 1;
    counter.depth(top);
    while top > 0 {
        top -= 1;
        let node = nodes[top_stack[top] as usize];
        counter.visit();
        if slab(node.lo, node.hi, origin, world_inv, hit.t) < 0.0 {
            continue;
        }
        if node.count == 0 {
            counter.children();
            let (l, r) = (
                nodes[node.left_or_first as usize],
                nodes[node.left_or_first as usize + 1],
            );
            let tl = slab(l.lo, l.hi, origin, world_inv, hit.t);
            let tr = slab(r.lo, r.hi, origin, world_inv, hit.t);
            let (order, n) = push_order(node.left_or_first, tl, tr);
            for &child in order.iter().take(n) {
                if top < STACK {
                    top_stack[top] = child;
                    top += 1;
                }
            }
            counter.depth(top);
            continue;
        }
        for k in 0..node.count {
            let instance_index = node.left_or_first + k;
            let instance: &BvhInstance = &bvh.instances[instance_index as usize];
            counter.instance();
            let o = transform(&instance.world_to_object, origin, 1.0);
            let d = transform(&instance.world_to_object, direction, 0.0);
            let inv = safe_direction(d).map(|c| 1.0 / c);
            let sh = shear(safe_direction(d));
            let mut stack = [0u32; STACK];
            stack[0] = instance.blas_root;
            let mut size = 1;
            counter.depth(top + size);
            while size > 0 {
                size -= 1;
                let n = nodes[stack[size] as usize];
                counter.visit();
                if slab(n.lo, n.hi, o, inv, hit.t) < 0.0 {
                    continue;
                }
                if n.count == 0 {
                    counter.children();
                    let (l, r) = (
                        nodes[n.left_or_first as usize],
                        nodes[n.left_or_first as usize + 1],
                    );
                    let tl = slab(l.lo, l.hi, o, inv, hit.t);
                    let tr = slab(r.lo, r.hi, o, inv, hit.t);
                    let (order, count) = push_order(n.left_or_first, tl, tr);
                    for &child in order.iter().take(count) {
                        if size < STACK {
                            stack[size] = child;
                            size += 1;
                        }
                    }
                    counter.depth(top + size);
                    continue;
                }
                let ray = LeafRay {
                    o,
                    d,
                    sh,
                    instance: instance_index,
                };
                if leaf_triangles(bvh, &n, &ray, &mut hit, any_hit, counter) {
                    return hit;
                }
            }
        }
    }
    hit
}

/// A ray in one instance's object space, as its bottom-level leaves test it.
pub(super) struct LeafRay {
    pub o: V3,
    pub d: V3,
    pub sh: Shear,
    pub instance: u32,
}

/// Tests a bottom-level leaf's triangles in order, keeping the nearest hit
/// in `hit`; true when `any_hit` found one and the traversal may stop.
/// Both traversals (this one and entry.rs) and trace.wgsl's leaf loop test
/// triangles in this order.
pub(super) fn leaf_triangles<C: Counter>(
    bvh: &SceneBvh,
    leaf: &BvhNode,
    ray: &LeafRay,
    hit: &mut Hit,
    any_hit: bool,
    counter: &mut C,
) -> bool {
    for j in 0..leaf.count {
        let index = leaf.left_or_first + j;
        let tri = &bvh.triangles[index as usize];
        counter.triangle();
        let r = triangle(tri.v0, tri.v1, tri.v2, ray.o, ray.sh, hit.t);
        if r[0] > 0.0 {
            let normal = cross(sub(tri.v1, tri.v0), sub(tri.v2, tri.v0));
            *hit = Hit {
                t: r[0],
                triangle: index,
                u: r[1],
                v: r[2],
                front: dot(normal, ray.d) < 0.0,
                instance: ray.instance,
            };
            if any_hit {
                return true;
            }
        }
    }
    false
}

/// World-space unit geometric normal of a hit's triangle.
pub fn hit_normal(bvh: &SceneBvh, hit: &Hit) -> V3 {
    let tri = &bvh.triangles[hit.triangle as usize];
    let m = &bvh.instances[hit.instance as usize].world_to_object;
    let n = cross(sub(tri.v1, tri.v0), sub(tri.v2, tri.v0));
    let world: V3 = std::array::from_fn(|c| m[0][c] * n[0] + m[1][c] * n[1] + m[2][c] * n[2]);
    super::octahedral::normalize(world)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Instance, Material, Mesh, Scene};

    fn cube_scene(size: f32, instances: &[[f32; 3]]) -> Scene {
        let mut scene = Scene::default();
        let white = scene.add_material(Material::diffuse([0.5; 3]));
        let mut mesh = Mesh::default();
        mesh.add_box([-size; 3], [size; 3], white);
        scene.meshes.push(mesh);
        for t in instances {
            scene.instances.push(Instance {
                mesh: 0,
                transform: [
                    [1.0, 0.0, 0.0, t[0]],
                    [0.0, 1.0, 0.0, t[1]],
                    [0.0, 0.0, 1.0, t[2]],
                ],
            });
        }
        scene
    }

    #[test]
    fn closest_hit_finds_the_nearer_of_two_boxes_and_its_face() {
        let scene = cube_scene(0.5, &[[3.0, 0.0, 0.0], [6.0, 0.0, 0.0]]);
        let bvh = SceneBvh::build(&scene);
        let hit = trace(&bvh, [0.0, 0.1, 0.2], [1.0, 0.0, 0.0], 100.0, false);
        assert!((hit.t - 2.5).abs() < 1e-6, "{hit:?}");
        assert!(hit.front);
        assert_eq!(bvh.instances[hit.instance as usize].source, 0);
        assert_eq!(hit_normal(&bvh, &hit), [-1.0, 0.0, 0.0]);
        let inside = trace(&bvh, [3.0, 0.0, 0.0], [0.0, 0.0, 1.0], 100.0, false);
        assert!(!inside.front && (inside.t - 0.5).abs() < 1e-6, "{inside:?}");
        let miss = trace(&bvh, [0.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 100.0, false);
        assert_eq!(miss.triangle, NO_HIT);
        assert!(trace(&bvh, [0.0, 0.1, 0.2], [1.0, 0.0, 0.0], 2.0, true).triangle == NO_HIT);
    }

    #[test]
    fn closed_cube_does_not_leak_through_edges_or_vertices() {
        let scene = cube_scene(1.0, &[[0.0; 3]]);
        let bvh = SceneBvh::build(&scene);
        let mut misses = 0;
        // Rays aimed at every vertex, edge midpoint and face centre, and
        // at points along the diagonals that split faces into triangles.
        let mut targets = Vec::new();
        for x in [-1.0f32, 0.0, 1.0] {
            for y in [-1.0f32, 0.0, 1.0] {
                for z in [-1.0f32, 0.0, 1.0] {
                    targets.push([x, y, z]);
                }
            }
        }
        for i in 0..=64 {
            let s = -1.0 + 2.0 * i as f32 / 64.0;
            targets.extend([
                [s, s, 1.0],
                [1.0, s, s],
                [s, 1.0, -s],
                [s, -1.0, s],
                [-1.0, s, -s],
                [s, -s, -1.0],
            ]);
        }
        for origin in [[0.0, 0.0, 0.0], [0.1, -0.2, 0.3], [0.9, 0.9, 0.9]] {
            for t in &targets {
                let d = sub(*t, origin);
                if d == [0.0; 3] {
                    continue;
                }
                if trace(&bvh, origin, d, 100.0, false).triangle == NO_HIT {
                    misses += 1;
                }
            }
        }
        assert_eq!(misses, 0);
    }

    /// One triangle in the plane x = 0 (facing -x), instanced at each x.
    fn triangle_scene(xs: &[f32]) -> Scene {
        let mut scene = cube_scene(0.5, &[]);
        scene.meshes[0] = Mesh::default();
        scene.meshes[0].add_polygon(&[[0.0, -1.0, -1.0], [0.0, -1.0, 2.0], [0.0, 2.0, -1.0]], 0);
        let at: Vec<[f32; 3]> = xs.iter().map(|&x| [x, 0.0, 0.0]).collect();
        scene.instances = cube_scene(0.5, &at).instances;
        scene
    }

    #[test]
    fn counts_on_one_triangle_are_the_hand_derived_ones() {
        let bvh = SceneBvh::build(&triangle_scene(&[3.0]));
        // Top-level leaf (visit, 32 B; popped, so the stack is empty), its
        // instance (64 B), bottom-level leaf (one entry: visit, 32 B), one
        // triangle test (48 B).
        let (hit, c) = trace_counted(&bvh, [0.0; 3], [1.0, 0.0, 0.0], 100.0, false);
        assert!((hit.t - 3.0).abs() < 1e-6, "{hit:?}");
        let want = RayCounts {
            node_visits: 2,
            interior: 0,
            instances: 1,
            triangle_tests: 1,
            max_stack: 1,
        };
        assert_eq!(c, want);
        assert_eq!(c.bytes(), 32 + 64 + 32 + 48);
        // Pointing away: the top-level leaf's slab test fails, nothing else.
        let (miss, c) = trace_counted(&bvh, [0.0; 3], [-1.0, 0.0, 0.0], 100.0, false);
        assert_eq!(miss.triangle, NO_HIT);
        let want = RayCounts {
            node_visits: 1,
            max_stack: 1,
            ..RayCounts::default()
        };
        assert_eq!((c, c.bytes()), (want, 32));
    }

    #[test]
    fn counts_on_two_triangles_cull_the_far_one_after_the_hit() {
        let bvh = SceneBvh::build(&triangle_scene(&[3.0, 6.0]));
        // SAH splits the two instances into two top-level leaves (two
        // flat boxes cost less than one box around both), near one first.
        let root = bvh.nodes[bvh.params.tlas_root as usize];
        assert_eq!(root.count, 0);
        let near = bvh.nodes[root.left_or_first as usize];
        assert_eq!((near.count, near.lo[0]), (1, 3.0));
        assert_eq!(bvh.instances[near.left_or_first as usize].source, 0);
        // The root (visit; both children loaded and slab-tested, the far
        // one pushed first, so two entries), the near leaf (visit), its
        // instance and bottom-level leaf (visit; triangle hit at t = 3,
        // with the far leaf still on the stack: two entries), the far leaf
        // (visit, culled by t = 3).
        let (hit, c) = trace_counted(&bvh, [0.0; 3], [1.0, 0.0, 0.0], 100.0, false);
        assert!((hit.t - 3.0).abs() < 1e-6, "{hit:?}");
        let want = RayCounts {
            node_visits: 4,
            interior: 1,
            instances: 1,
            triangle_tests: 1,
            max_stack: 2,
        };
        assert_eq!(c, want);
        assert_eq!(c.bytes(), (4 + 2) * 32 + 64 + 48);
    }

    #[test]
    fn counted_trace_returns_the_plain_traces_hits() {
        let scene = cube_scene(0.5, &[[3.0, 0.0, 0.0], [0.0, 2.0, 1.0], [-2.0, -1.0, 3.0]]);
        let bvh = SceneBvh::build(&scene);
        let mut state = 12345u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
        };
        for _ in 0..2000 {
            let o = [next() * 4.0, next() * 4.0, next() * 4.0];
            let d = [next(), next(), next()];
            for any in [false, true] {
                let plain = trace(&bvh, o, d, 50.0, any);
                let (counted, c) = trace_counted(&bvh, o, d, 50.0, any);
                assert_eq!(plain, counted);
                assert!(c.node_visits >= 1 && c.max_stack >= 1);
            }
        }
    }

    #[test]
    fn top_level_rebuild_moves_an_instance() {
        let mut scene = cube_scene(0.5, &[[3.0, 0.0, 0.0]]);
        let mut bvh = SceneBvh::build(&scene);
        let blas = bvh.nodes.len() - 1;
        scene.instances[0].transform[0][3] = 10.0;
        bvh.rebuild_tlas(&scene.instances);
        assert_eq!(bvh.nodes.len() - 1, blas, "bottom level kept");
        let hit = trace(&bvh, [0.0; 3], [1.0, 0.0, 0.0], 100.0, false);
        assert!((hit.t - 9.5).abs() < 1e-5, "{hit:?}");
    }
}
