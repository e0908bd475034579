//! The BVH, built on the host: a binned-SAH builder (our own, ~150 lines,
//! so the node layout and build order are ours and the CPU twin can walk the
//! exact GPU layout), flattened into the storage buffers that
//! kernels/lib/bvh.wgsl reads. Two levels: a bottom level per mesh, built
//! once, and a top level over instances, rebuilt when instances move. A
//! static scene's volume starts from one level instead (`build_flat`:
//! every instance's triangles in world space under one identity instance),
//! where flattening keeps the scene's size (`flattening_fits`).

use crate::scene::{Affine, Instance, Scene};
use bytemuck::{Pod, Zeroable};

/// 32 bytes, as `BvhNode` in bvh.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct BvhNode {
    pub lo: [f32; 3],
    /// Interior: first child (the second follows). Leaf: first primitive.
    pub left_or_first: u32,
    pub hi: [f32; 3],
    /// 0 for interior nodes, else the leaf's primitive count.
    pub count: u32,
}

/// 48 bytes, as `BvhTriangle` in bvh.wgsl: object-space vertices.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct BvhTriangle {
    pub v0: [f32; 3],
    pub material: u32,
    pub v1: [f32; 3],
    /// The triangle's index in its mesh.
    pub source: u32,
    pub v2: [f32; 3],
    pub mesh: u32,
}

/// 64 bytes, as `BvhInstance` in bvh.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct BvhInstance {
    pub world_to_object: [[f32; 4]; 3],
    pub blas_root: u32,
    /// The instance's index in the scene.
    pub source: u32,
    pub pad: [u32; 2],
}

/// 16 bytes, as `BvhParams` in bvh.wgsl (a uniform).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct BvhParams {
    pub tlas_root: u32,
    pub instance_count: u32,
    pub pad: [u32; 2],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub lo: [f32; 3],
    pub hi: [f32; 3],
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        lo: [f32::INFINITY; 3],
        hi: [f32::NEG_INFINITY; 3],
    };

    pub fn grow(&mut self, p: [f32; 3]) {
        self.lo = [0, 1, 2].map(|k| self.lo[k].min(p[k]));
        self.hi = [0, 1, 2].map(|k| self.hi[k].max(p[k]));
    }

    /// The smallest box around `points` (EMPTY for none).
    pub fn around(points: &[[f32; 3]]) -> Aabb {
        let mut b = Aabb::EMPTY;
        points.iter().for_each(|p| b.grow(*p));
        b
    }

    /// Componentwise, so that an empty `other` leaves `self` as it is
    /// (growing by its corners would make the box infinite).
    pub fn union(&mut self, other: &Aabb) {
        self.lo = [0, 1, 2].map(|k| self.lo[k].min(other.lo[k]));
        self.hi = [0, 1, 2].map(|k| self.hi[k].max(other.hi[k]));
    }

    fn centre(&self, axis: usize) -> f32 {
        0.5 * (self.lo[axis] + self.hi[axis])
    }

    fn half_area(&self) -> f32 {
        let d = [0, 1, 2].map(|k| (self.hi[k] - self.lo[k]).max(0.0));
        d[0] * d[1] + d[1] * d[2] + d[2] * d[0]
    }
}

/// Deeper trees could overflow the traversal's 64-entry stack.
const MAX_DEPTH: usize = 48;
const BINS: usize = 16;

/// Binned SAH over primitive boxes. Returns nodes (root at 0, child
/// indices relative to this array) and the primitive order of the leaves.
pub fn build(prims: &[Aabb], max_leaf: usize) -> (Vec<BvhNode>, Vec<u32>) {
    let mut order: Vec<u32> = (0..prims.len() as u32).collect();
    let mut nodes = vec![BvhNode::default()];
    // (node, first, count, depth)
    let mut work = vec![(0usize, 0usize, prims.len(), 0usize)];
    while let Some((node, first, count, depth)) = work.pop() {
        let range = &mut order[first..first + count];
        let mut bounds = Aabb::EMPTY;
        let mut centres = Aabb::EMPTY;
        for &p in range.iter() {
            let b = &prims[p as usize];
            bounds.union(b);
            centres.grow([0, 1, 2].map(|k| b.centre(k)));
        }
        nodes[node].lo = bounds.lo;
        nodes[node].hi = bounds.hi;
        let leaf = |nodes: &mut Vec<BvhNode>| {
            nodes[node].left_or_first = first as u32;
            nodes[node].count = count as u32;
        };
        if count <= max_leaf || depth >= MAX_DEPTH {
            leaf(&mut nodes);
            continue;
        }
        let extent = [0, 1, 2].map(|k| centres.hi[k] - centres.lo[k]);
        let axis = (0..3).fold(0, |a, k| if extent[k] > extent[a] { k } else { a });
        let split = if extent[axis] > 0.0 {
            best_split(prims, range, axis, &centres, &bounds, count)
        } else {
            None
        };
        let mid = match split {
            Some(bin) => {
                let scale = BINS as f32 / extent[axis];
                let bin_of = |p: u32| {
                    (((prims[p as usize].centre(axis) - centres.lo[axis]) * scale) as usize)
                        .min(BINS - 1)
                };
                partition(range, |p| bin_of(p) <= bin)
            }
            None if count > 4 * max_leaf => count / 2, // all centres equal: split by index
            None => {
                leaf(&mut nodes);
                continue;
            }
        };
        let mid = if mid == 0 || mid == count {
            count / 2
        } else {
            mid
        };
        let left = nodes.len();
        nodes.push(BvhNode::default());
        nodes.push(BvhNode::default());
        nodes[node].left_or_first = left as u32;
        nodes[node].count = 0;
        work.push((left + 1, first + mid, count - mid, depth + 1));
        work.push((left, first, mid, depth + 1));
    }
    (nodes, order)
}

/// The bin after which to split, if splitting beats a leaf.
fn best_split(
    prims: &[Aabb],
    range: &[u32],
    axis: usize,
    centres: &Aabb,
    bounds: &Aabb,
    count: usize,
) -> Option<usize> {
    let scale = BINS as f32 / (centres.hi[axis] - centres.lo[axis]);
    let mut bins = [(Aabb::EMPTY, 0usize); BINS];
    for &p in range {
        let b = &prims[p as usize];
        let i = (((b.centre(axis) - centres.lo[axis]) * scale) as usize).min(BINS - 1);
        bins[i].0.union(b);
        bins[i].1 += 1;
    }
    let mut right_cost = [0.0f32; BINS];
    let (mut acc, mut n) = (Aabb::EMPTY, 0);
    for i in (1..BINS).rev() {
        acc.union(&bins[i].0);
        n += bins[i].1;
        right_cost[i] = acc.half_area() * n as f32;
    }
    let (mut acc, mut n) = (Aabb::EMPTY, 0);
    let mut best: Option<(usize, f32)> = None;
    for i in 0..BINS - 1 {
        acc.union(&bins[i].0);
        n += bins[i].1;
        if n == 0 || n == count {
            continue;
        }
        let cost = acc.half_area() * n as f32 + right_cost[i + 1];
        if best.is_none_or(|(_, c)| cost < c) {
            best = Some((i, cost));
        }
    }
    // A leaf costs one test per primitive; an interior node one box test
    // plus its children's expected tests.
    let leaf_cost = bounds.half_area() * count as f32;
    best.filter(|(_, c)| *c < leaf_cost || count > 16)
        .map(|(i, _)| i)
}

/// Stable-enough in-place partition; returns the count on the left.
fn partition(range: &mut [u32], left: impl Fn(u32) -> bool) -> usize {
    let mut i = 0;
    for j in 0..range.len() {
        if left(range[j]) {
            range.swap(i, j);
            i += 1;
        }
    }
    i
}

/// Inverse of an affine transform, computed in f64.
pub fn invert(m: &Affine) -> Affine {
    let a = |r: usize, c: usize| f64::from(m[r][c]);
    let det = a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1))
        - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0))
        + a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
    let inv = [
        [
            a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1),
            a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2),
            a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1),
        ],
        [
            a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2),
            a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0),
            a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2),
        ],
        [
            a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0),
            a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1),
            a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0),
        ],
    ];
    let mut out = [[0.0f32; 4]; 3];
    for r in 0..3 {
        let mut t = 0.0;
        for c in 0..3 {
            let v = inv[r][c] / det;
            out[r][c] = v as f32;
            t -= v * a(c, 3);
        }
        out[r][3] = t as f32;
    }
    out
}

/// The scene as the GPU reads it.
#[derive(Clone, Debug)]
pub struct SceneBvh {
    /// Every mesh's bottom level, then the top level.
    pub nodes: Vec<BvhNode>,
    pub triangles: Vec<BvhTriangle>,
    /// In top-level leaf order.
    pub instances: Vec<BvhInstance>,
    pub params: BvhParams,
    blas_roots: Vec<u32>,
    blas_bounds: Vec<Aabb>,
    blas_node_count: usize,
    /// Built by [`SceneBvh::build_flat`]: one bottom level in world space.
    flat: bool,
}

impl SceneBvh {
    /// Build both levels for a validated scene.
    pub fn build(scene: &Scene) -> Self {
        let mut nodes = Vec::new();
        let mut triangles = Vec::new();
        let mut blas_roots = Vec::new();
        let mut blas_bounds = Vec::new();
        for (mesh_index, mesh) in scene.meshes.iter().enumerate() {
            let corners: Vec<[[f32; 3]; 3]> = mesh
                .triangles
                .iter()
                .map(|t| t.map(|i| mesh.positions.get(i as usize).copied().unwrap_or_default()))
                .collect();
            let boxes: Vec<Aabb> = corners.iter().map(|c| Aabb::around(c)).collect();
            let (mut blas, order) = build(&boxes, 4);
            let node_base = nodes.len() as u32;
            let triangle_base = triangles.len() as u32;
            for n in &mut blas {
                n.left_or_first += if n.count == 0 {
                    node_base
                } else {
                    triangle_base
                };
            }
            let mut bounds = Aabb::EMPTY;
            for b in &boxes {
                bounds.union(b);
            }
            blas_roots.push(node_base);
            blas_bounds.push(bounds);
            nodes.extend(blas);
            for &t in &order {
                let [v0, v1, v2] = corners[t as usize];
                triangles.push(BvhTriangle {
                    v0,
                    material: mesh.materials.get(t as usize).copied().unwrap_or(0),
                    v1,
                    source: t,
                    v2,
                    mesh: mesh_index as u32,
                });
            }
        }
        let blas_node_count = nodes.len();
        let mut bvh = Self {
            nodes,
            triangles,
            instances: Vec::new(),
            params: BvhParams::default(),
            blas_roots,
            blas_bounds,
            blas_node_count,
            flat: false,
        };
        bvh.rebuild_tlas(&scene.instances);
        bvh
    }

    /// Every instance's triangles in world space in one bottom level under
    /// one identity instance: a static scene pays no walk over instances
    /// and no per-instance ray transform. The triangles keep their
    /// materials; `mesh` and `source` then number the merged mesh. Moving
    /// an instance needs the two levels of [`SceneBvh::build`] (the volume
    /// switches to them at its first `set_instances`).
    pub fn build_flat(scene: &Scene) -> Self {
        if scene.instances.is_empty() {
            return Self::build(scene);
        }
        let mut merged = crate::scene::Mesh {
            name: "static instances".into(),
            ..Default::default()
        };
        for instance in &scene.instances {
            let mesh = &scene.meshes[instance.mesh as usize];
            let base = merged.positions.len() as u32;
            merged.positions.extend(
                mesh.positions
                    .iter()
                    .map(|p| crate::scene::transform_point(&instance.transform, *p)),
            );
            merged
                .triangles
                .extend(mesh.triangles.iter().map(|t| t.map(|i| base + i)));
            merged.materials.extend_from_slice(&mesh.materials);
        }
        let flat_scene = Scene {
            meshes: vec![merged],
            instances: vec![Instance {
                mesh: 0,
                transform: [
                    [1.0, 0.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0, 0.0],
                    [0.0, 0.0, 1.0, 0.0],
                ],
            }],
            ..Scene::default()
        };
        let mut bvh = Self::build(&flat_scene);
        bvh.flat = true;
        bvh
    }

    /// Whether flattening `scene` keeps its size: its instances place at
    /// most twice the triangles its meshes hold (or 65 536 in all). A
    /// scene that places one mesh many times stays in two levels, which
    /// hold each mesh once.
    pub fn flattening_fits(scene: &Scene) -> bool {
        let held: usize = scene.meshes.iter().map(|m| m.triangles.len()).sum();
        let placed: usize = scene
            .instances
            .iter()
            .filter_map(|i| scene.meshes.get(i.mesh as usize))
            .map(|m| m.triangles.len())
            .sum();
        placed <= (2 * held).max(1 << 16)
    }

    /// Whether this is [`SceneBvh::build_flat`]'s one-level BVH.
    pub fn is_flat(&self) -> bool {
        self.flat
    }

    /// Nodes of the top level (after every bottom level in `nodes`).
    pub fn tlas_node_count(&self) -> usize {
        self.nodes.len() - self.blas_node_count
    }

    /// Rebuild only the top level, for instances that moved. Meshes must be
    /// those the bottom levels were built from; not for a flat BVH.
    pub fn rebuild_tlas(&mut self, instances: &[Instance]) {
        debug_assert!(!self.flat || self.params.instance_count == 0, "flat BVH");
        self.nodes.truncate(self.blas_node_count);
        let boxes: Vec<Aabb> = instances
            .iter()
            .map(|i| world_bounds(&self.blas_bounds[i.mesh as usize], &i.transform))
            .collect();
        self.instances.clear();
        self.params = BvhParams {
            tlas_root: self.nodes.len() as u32,
            instance_count: instances.len() as u32,
            pad: [0; 2],
        };
        if instances.is_empty() {
            // Never read: traversal returns before the root when there are no instances.
            self.nodes.push(BvhNode {
                lo: [1.0; 3],
                hi: [-1.0; 3],
                left_or_first: 0,
                count: 0,
            });
            return;
        }
        let (mut tlas, order) = build(&boxes, 1);
        let base = self.nodes.len() as u32;
        for n in &mut tlas {
            if n.count == 0 {
                n.left_or_first += base;
            }
        }
        self.nodes.extend(tlas);
        for &i in &order {
            let instance = &instances[i as usize];
            self.instances.push(BvhInstance {
                world_to_object: invert(&instance.transform),
                blas_root: self.blas_roots[instance.mesh as usize],
                source: i,
                pad: [0; 2],
            });
        }
    }
}

fn world_bounds(b: &Aabb, m: &Affine) -> Aabb {
    let mut out = Aabb::EMPTY;
    for corner in 0..8 {
        let p = [0, 1, 2].map(|k| {
            if corner >> k & 1 == 0 {
                b.lo[k]
            } else {
                b.hi[k]
            }
        });
        out.grow(crate::scene::transform_point(m, p));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Scenes whose instances place each mesh about once flatten; one
    /// that places a 12-triangle mesh 6000 times (72 000 triangles from
    /// 12) does not: `ProbeVolume::new` then builds two levels.
    #[test]
    fn flattening_fits_only_where_it_keeps_the_size() {
        use crate::scene::builtin;
        assert!(SceneBvh::flattening_fits(&builtin::cornell()));
        assert!(SceneBvh::flattening_fits(&builtin::maze(10_000)));
        let mut scene = builtin::furnace();
        let instance = scene.instances[0];
        scene.instances = (0..6000)
            .map(|i| {
                let mut placed = instance;
                placed.transform[0][3] += i as f32;
                placed
            })
            .collect();
        let placed: usize = scene
            .instances
            .iter()
            .map(|i| scene.meshes[i.mesh as usize].triangles.len())
            .sum();
        assert!(placed > 1 << 16, "{placed}");
        assert!(!SceneBvh::flattening_fits(&scene));
        scene.instances.truncate(100);
        assert!(SceneBvh::flattening_fits(&scene), "within 65 536 in all");
    }

    #[test]
    fn union_with_an_empty_box_changes_nothing() {
        let mut b = Aabb {
            lo: [0.0, 1.0, 2.0],
            hi: [1.0, 2.0, 3.0],
        };
        let before = b;
        b.union(&Aabb::EMPTY);
        assert_eq!(b, before);
        let mut e = Aabb::EMPTY;
        e.union(&before);
        assert_eq!(e, before);
    }

    /// The Cornell room's five walls: ten flat boxes whose centres leave
    /// most of the 16 bins empty. SAH must still split them (a wall's flat
    /// box costs far less than the room's), down to leaves of at most 4;
    /// before empty bins were skipped it kept one leaf of all ten.
    #[test]
    fn sah_splits_across_empty_bins() {
        let scene = crate::scene::builtin::cornell();
        let room = &scene.meshes[0];
        let boxes: Vec<Aabb> = room
            .triangles
            .iter()
            .map(|t| Aabb::around(&t.map(|i| room.positions[i as usize])))
            .collect();
        assert_eq!(boxes.len(), 10);
        let (nodes, order) = build(&boxes, 4);
        let leaves: Vec<u32> = nodes
            .iter()
            .filter(|n| n.count > 0)
            .map(|n| n.count)
            .collect();
        assert!(leaves.len() >= 3, "{nodes:?}");
        assert!(leaves.iter().all(|&c| c <= 4), "{leaves:?}");
        assert_eq!(leaves.iter().sum::<u32>(), 10);
        let mut sorted = order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..10).collect::<Vec<u32>>());
    }
}
