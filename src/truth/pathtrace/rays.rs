//! The ground truth's ray queries: obvhs's compressed 8-wide BVH (CWBVH,
//! Ylitie et al. 2017) over the flat scene's world-space triangles, walked
//! by its CPU traversal (4 child boxes tested at a time), with a
//! precomputed Moller-Trumbore triangle test at the leaves; or, in a scene
//! of at most 64 triangles, no tree: every triangle, 8 at a time
//! (`packed.rs`, 0.68x the truth's time on the Cornell box).
//!
//! Not the kernels' BVH: the truth only needs correct hits, fast, and a
//! different tree and traversal keep it independent of the code it
//! measures. Hits are checked against brute force in this file's tests.
//! On the Cornell eval points the truth spent 82% of its time in the
//! kernels' twin traversal (`reference::bvh::trace`); through this one a
//! path costs 2.1-2.4x less (4096 paths a point: 0.12-0.14 s against
//! 0.29-0.31 s, `convergence.rs`'s report, interleaved, 2 cores). Tree
//! presets and leaf sizes (1 to 8 triangles) read the same within this
//! machine's noise; so did starting Russian roulette at bounce 0 to 2.

use super::packed::{Packed, PACKED_MAX_TRIANGLES};
use crate::bvh::SceneBvh;
use crate::math::V3;
use crate::reference::math::{cross, dot, sub};
use crate::reference::octahedral::normalize;
use glam::Vec3A;
use obvhs::cwbvh::CwBvh;
use obvhs::ray::{Ray, RayHit};

/// A surface hit: distance, the triangle (an index into `SceneBvh::triangles`),
/// its unit geometric normal and whether the ray met its front.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct SurfaceHit {
    pub t: f32,
    pub triangle: u32,
    pub normal: V3,
    pub front: bool,
}

/// A triangle in traversal order, precomputed for Moller-Trumbore (as
/// obvhs's `Triangle::intersect`, with its edges and normal kept), and its
/// `SceneBvh` index.
struct Leaf {
    v0: Vec3A,
    e1: Vec3A,
    e2: Vec3A,
    n: Vec3A,
    index: u32,
}

impl Leaf {
    fn new(v: [V3; 3], index: u32) -> Self {
        let (v0, v1, v2) = (vec3a(v[0]), vec3a(v[1]), vec3a(v[2]));
        let (e1, e2) = (v0 - v1, v2 - v0);
        Self {
            v0,
            e1,
            e2,
            n: e1.cross(e2),
            index,
        }
    }

    /// t of a hit with 0 < t < t_max, else infinity. Not watertight: a ray
    /// through a shared edge may pass between its triangles, with the odds
    /// of hitting a line (none in any test's measurable share of paths).
    #[inline(always)]
    fn intersect(&self, origin: Vec3A, direction: Vec3A, t_max: f32) -> f32 {
        let c = self.v0 - origin;
        let r = direction.cross(c);
        let inv_det = 1.0 / self.n.dot(direction);
        let u = r.dot(self.e2) * inv_det;
        let v = r.dot(self.e1) * inv_det;
        let w = 1.0 - u - v;
        if u >= 0.0 && v >= 0.0 && w >= 0.0 && inv_det.is_finite() {
            let t = self.n.dot(c) * inv_det;
            if t > 0.0 && t < t_max {
                return t;
            }
        }
        f32::INFINITY
    }
}

/// How the truth finds hits: a tree, or in a small scene every triangle.
enum Structure {
    Empty,
    /// Leaves in the tree's primitive order: one indirection less per test.
    Tree {
        tree: CwBvh,
        leaves: Vec<Leaf>,
    },
    Packed(Packed),
}

pub(super) struct TruthRays {
    structure: Structure,
    /// Unit geometric normals, by `SceneBvh` triangle index.
    normals: Vec<V3>,
}

fn vec3a(v: V3) -> Vec3A {
    Vec3A::new(v[0], v[1], v[2])
}

/// A ray for obvhs. Its slab test picks each axis's near plane by
/// `direction < 0` but inverts -0 to -1 / EPSILON, so a -0 component
/// missed every box (a sun direction with a zero x, negated): + 0 makes it
/// +0.
fn obvhs_ray(origin: V3, direction: V3, t_max: f32) -> Ray {
    Ray::new(vec3a(origin), vec3a(direction.map(|c| c + 0.0)), 0.0, t_max)
}

impl TruthRays {
    /// `bvh` must be flat: one instance, the identity (`SceneBvh::build_flat`).
    /// Scenes of at most `PACKED_MAX_TRIANGLES` are packed, larger ones
    /// get a tree.
    pub(super) fn new(bvh: &SceneBvh) -> Self {
        Self::with_tree(bvh, bvh.triangles.len() > PACKED_MAX_TRIANGLES)
    }

    pub(super) fn with_tree(bvh: &SceneBvh, tree: bool) -> Self {
        let normals = bvh
            .triangles
            .iter()
            .map(|t| normalize(cross(sub(t.v1, t.v0), sub(t.v2, t.v0))))
            .collect();
        let structure = if bvh.triangles.is_empty() {
            Structure::Empty
        } else if tree {
            Self::tree(bvh)
        } else {
            Structure::Packed(Packed::new(bvh))
        };
        Self { structure, normals }
    }

    fn tree(bvh: &SceneBvh) -> Structure {
        let triangles: Vec<obvhs::triangle::Triangle> = bvh
            .triangles
            .iter()
            .map(|t| obvhs::triangle::Triangle {
                v0: vec3a(t.v0),
                v1: vec3a(t.v1),
                v2: vec3a(t.v2),
            })
            .collect();
        let tree = obvhs::cwbvh::builder::build_cwbvh_from_tris(
            &triangles,
            obvhs::BvhBuildParams::medium_build(),
            &mut std::time::Duration::default(),
        );
        let leaves = tree
            .primitive_indices
            .iter()
            .map(|&i| {
                let t = &bvh.triangles[i as usize];
                Leaf::new([t.v0, t.v1, t.v2], i)
            })
            .collect();
        Structure::Tree { tree, leaves }
    }

    /// The nearest hit with 0 < t < t_max.
    pub(super) fn closest(&self, origin: V3, direction: V3, t_max: f32) -> Option<SurfaceHit> {
        let (t, triangle) = match &self.structure {
            Structure::Empty => return None,
            Structure::Packed(packed) => packed.closest(origin, direction, t_max)?,
            Structure::Tree { tree, leaves } => {
                let ray = obvhs_ray(origin, direction, t_max);
                let mut hit = RayHit::none();
                let found = tree.ray_traverse(ray, &mut hit, |ray, i| {
                    leaves[i].intersect(ray.origin, ray.direction, ray.tmax)
                });
                if !found {
                    return None;
                }
                (hit.t, leaves[hit.primitive_id as usize].index)
            }
        };
        let normal = self.normals[triangle as usize];
        Some(SurfaceHit {
            t,
            triangle,
            normal,
            front: dot(normal, direction) < 0.0,
        })
    }

    /// Whether anything lies on the ray with 0 < t < t_max.
    pub(super) fn occluded(&self, origin: V3, direction: V3, t_max: f32) -> bool {
        match &self.structure {
            Structure::Empty => false,
            Structure::Packed(packed) => packed.occluded(origin, direction, t_max),
            Structure::Tree { tree, leaves } => {
                let ray = obvhs_ray(origin, direction, t_max);
                !tree.ray_traverse_miss(ray, |ray, i| {
                    leaves[i].intersect(ray.origin, ray.direction, ray.tmax)
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::bvh::NO_HIT;
    use crate::scene::builtin;

    /// Brute force over every triangle, with the same triangle test.
    fn brute(bvh: &SceneBvh, origin: V3, direction: V3, t_max: f32) -> Option<(f32, u32)> {
        let mut best: Option<(f32, u32)> = None;
        for (i, t) in bvh.triangles.iter().enumerate() {
            let limit = best.map_or(t_max, |b| b.0);
            let t = Leaf::new([t.v0, t.v1, t.v2], i as u32).intersect(
                vec3a(origin),
                vec3a(direction),
                limit,
            );
            if t.is_finite() {
                best = Some((t, i as u32));
            }
        }
        best
    }

    /// The tree, the packed triangles and, where the CPU has AVX2, the
    /// packed test compiled without it, whatever the scene's size.
    fn every_structure(bvh: &SceneBvh) -> Vec<(&'static str, TruthRays)> {
        let packed = TruthRays::with_tree(bvh, false);
        let mut all = vec![("tree", TruthRays::with_tree(bvh, true))];
        if let Structure::Packed(p) = &packed.structure {
            if p.uses_avx2() {
                all.push((
                    "packed, portable",
                    TruthRays {
                        structure: Structure::Packed(Packed::new(bvh).portable()),
                        normals: packed.normals.clone(),
                    },
                ));
            }
        }
        all.push(("packed", packed));
        all
    }

    /// Scenes up to 64 triangles are packed, larger ones get a tree.
    #[test]
    fn small_scenes_are_packed_and_large_ones_get_a_tree() {
        let packed = |scene: &crate::scene::Scene| {
            let rays = TruthRays::new(&SceneBvh::build_flat(scene));
            matches!(rays.structure, Structure::Packed(_))
        };
        assert!(packed(&builtin::cornell()));
        assert!(packed(&builtin::two_rooms(0.2)));
        assert!(!packed(&builtin::maze(10_000)));
    }

    #[test]
    fn every_structure_hits_what_brute_force_and_the_watertight_test_hit() {
        let mut state = 0x1234_5678_u64;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 40) as f32) / (1u64 << 24) as f32
        };
        for scene in [
            builtin::cornell(),
            builtin::two_rooms(0.2),
            builtin::maze(10_000),
        ] {
            let bvh = SceneBvh::build_flat(&scene);
            let structures = every_structure(&bvh);
            let (lo, hi) = scene.bounds().unwrap();
            let extent = lo.iter().chain(&hi).fold(0.0f32, |m, c| m.max(c.abs()));
            let mut hits = 0;
            for _ in 0..4000 {
                let origin: V3 = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * next());
                let d: V3 = std::array::from_fn(|_| 2.0 * next() - 1.0);
                if dot(d, d) < 1e-4 {
                    continue;
                }
                let mut d = normalize(d);
                if next() < 0.25 {
                    // Axis-aligned or diagonal in a plane, zeros of either sign.
                    let keep = (next() * 6.0) as usize;
                    d = std::array::from_fn(|k| {
                        let zero = if next() < 0.5 { -0.0 } else { 0.0 };
                        if keep % 3 == k || (keep >= 3 && (keep + 1) % 3 == k) {
                            d[k].signum()
                        } else {
                            zero
                        }
                    });
                    d = normalize(d);
                }
                let mut origin = origin;
                let in_plane = next() < 0.1;
                if in_plane {
                    // On a vertex's plane, moving in it: triangles seen
                    // edge-on, and box faces the ray runs along.
                    let t = &bvh.triangles
                        [(next() * bvh.triangles.len() as f32) as usize % bvh.triangles.len()];
                    let k = (next() * 3.0) as usize % 3;
                    origin[k] = t.v1[k];
                    d[k] = 0.0;
                    if dot(d, d) < 1e-4 {
                        continue;
                    }
                    d = normalize(d);
                }
                let t_max = if next() < 0.3 { 0.5 } else { 1e30 };
                let expected = brute(&bvh, origin, d, t_max);
                for (name, rays) in &structures {
                    // The tree's slab test can lose a hit for a ray that
                    // moves within a box's face (a quantised plane through
                    // its origin): the truth's rays leave offset origins in
                    // random directions, so none does in any measurable
                    // share. The packed test has no boxes to lose it.
                    if in_plane && *name == "tree" {
                        continue;
                    }
                    // The nearest distance, bit for bit; where triangles
                    // tie at it (an edge or vertex they share), any of them.
                    let got = rays.closest(origin, d, t_max);
                    assert_eq!(
                        got.map(|h| h.t),
                        expected.map(|e| e.0),
                        "{name}: ray {origin:?} {d:?}"
                    );
                    if let Some(hit) = got {
                        let t = &bvh.triangles[hit.triangle as usize];
                        let leaf = Leaf::new([t.v0, t.v1, t.v2], hit.triangle);
                        let again = leaf.intersect(vec3a(origin), vec3a(d), t_max);
                        assert_eq!(again, hit.t, "{name}: triangle {}", hit.triangle);
                    }
                    assert_eq!(
                        rays.occluded(origin, d, t_max),
                        expected.is_some(),
                        "{name}"
                    );
                }
                hits += usize::from(expected.is_some());
                // The kernels' watertight test finds the same surface, at
                // the same distance to f32 rounding: both lose a few ULP of
                // the scene's coordinates to the ray's translation, so the
                // bound is relative to t plus a few ULP of the extent. Not
                // for rays in a vertex's plane: there an edge seen edge-on
                // is a hit to one test and a miss to the other.
                if in_plane {
                    continue;
                }
                let twin = crate::reference::bvh::trace(&bvh, origin, d, t_max, false);
                match expected {
                    Some((t, _)) => {
                        assert_ne!(twin.triangle, NO_HIT, "ray {origin:?} {d:?}");
                        let bound = 1e-4 * t + 8.0 * f32::EPSILON * extent;
                        assert!((twin.t - t).abs() <= bound, "{} vs {t}", twin.t);
                    }
                    None => assert_eq!(twin.triangle, NO_HIT, "ray {origin:?} {d:?}"),
                }
            }
            assert!(hits > 1000, "{hits} hits: the rays should mostly hit");
        }
    }
}
