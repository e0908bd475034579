//! The ground truth's ray queries: obvhs's compressed 8-wide BVH (CWBVH,
//! Ylitie et al. 2017) over the flat scene's world-space triangles, walked
//! by its CPU traversal (4 child boxes tested at a time), with a
//! precomputed Moller-Trumbore triangle test at the leaves.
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

pub(super) struct TruthRays {
    tree: Option<CwBvh>,
    leaves: Vec<Leaf>,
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
    pub(super) fn new(bvh: &SceneBvh) -> Self {
        let triangles: Vec<obvhs::triangle::Triangle> = bvh
            .triangles
            .iter()
            .map(|t| obvhs::triangle::Triangle {
                v0: vec3a(t.v0),
                v1: vec3a(t.v1),
                v2: vec3a(t.v2),
            })
            .collect();
        let normals = bvh
            .triangles
            .iter()
            .map(|t| normalize(cross(sub(t.v1, t.v0), sub(t.v2, t.v0))))
            .collect();
        if triangles.is_empty() {
            return Self {
                tree: None,
                leaves: Vec::new(),
                normals,
            };
        }
        let tree = obvhs::cwbvh::builder::build_cwbvh_from_tris(
            &triangles,
            obvhs::BvhBuildParams::medium_build(),
            &mut std::time::Duration::default(),
        );
        // Leaves in the tree's primitive order: one indirection less per test.
        let leaves = tree
            .primitive_indices
            .iter()
            .map(|&i| {
                let t = &bvh.triangles[i as usize];
                Leaf::new([t.v0, t.v1, t.v2], i)
            })
            .collect();
        Self {
            tree: Some(tree),
            leaves,
            normals,
        }
    }

    /// The nearest hit with 0 < t < t_max.
    pub(super) fn closest(&self, origin: V3, direction: V3, t_max: f32) -> Option<SurfaceHit> {
        let tree = self.tree.as_ref()?;
        let ray = obvhs_ray(origin, direction, t_max);
        let mut hit = RayHit::none();
        let found = tree.ray_traverse(ray, &mut hit, |ray, i| {
            self.leaves[i].intersect(ray.origin, ray.direction, ray.tmax)
        });
        if !found {
            return None;
        }
        let triangle = self.leaves[hit.primitive_id as usize].index;
        let normal = self.normals[triangle as usize];
        Some(SurfaceHit {
            t: hit.t,
            triangle,
            normal,
            front: dot(normal, direction) < 0.0,
        })
    }

    /// Whether anything lies on the ray with 0 < t < t_max.
    pub(super) fn occluded(&self, origin: V3, direction: V3, t_max: f32) -> bool {
        let Some(tree) = self.tree.as_ref() else {
            return false;
        };
        let ray = obvhs_ray(origin, direction, t_max);
        !tree.ray_traverse_miss(ray, |ray, i| {
            self.leaves[i].intersect(ray.origin, ray.direction, ray.tmax)
        })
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

    #[test]
    fn hits_match_brute_force_and_the_watertight_test_on_the_builtin_scenes() {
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
            let rays = TruthRays::new(&bvh);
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
                let t_max = if next() < 0.3 { 0.5 } else { 1e30 };
                let expected = brute(&bvh, origin, d, t_max);
                let got = rays.closest(origin, d, t_max);
                assert_eq!(
                    got.map(|h| (h.t, h.triangle)),
                    expected,
                    "ray {origin:?} {d:?}"
                );
                assert_eq!(rays.occluded(origin, d, t_max), expected.is_some());
                hits += usize::from(expected.is_some());
                // The kernels' watertight test finds the same surface, at
                // the same distance to f32 rounding: both lose a few ULP of
                // the scene's coordinates to the ray's translation, so the
                // bound is relative to t plus a few ULP of the extent.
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
