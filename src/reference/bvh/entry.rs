//! Twin of bvh.wgsl's `bvh_trace_entry` (BVH_TRAVERSAL = 1): entry
//! distances on the stacks, each child slab-tested once. Not the default
//! (slower on lavapipe), kept with the test that it visits the same nodes
//! in the same order as `trace`, so returns the same hit; and the flat
//! BVH's test against two levels.

use super::super::math::V3;
use super::{
    leaf_triangles, safe_direction, shear, slab, transform, Hit, LeafRay, NoCount, NO_HIT, STACK,
};
use crate::bvh::{BvhInstance, BvhNode, SceneBvh};

/// Stack entry: a node and the entry distance its slab test gave.
type Entry = (u32, f32);

/// At an interior node: both children slab-tested, the nearer (left on a
/// tie) returned to walk into and the farther pushed with its entry
/// distance; None when the ray misses both.
#[inline]
fn descend(
    bvh: &SceneBvh,
    first: u32,
    origin: V3,
    inv: V3,
    t_max: f32,
    stack: &mut [Entry; STACK],
    size: &mut usize,
) -> Option<BvhNode> {
    let (l, r) = (bvh.nodes[first as usize], bvh.nodes[first as usize + 1]);
    let tl = slab(l.lo, l.hi, origin, inv, t_max);
    let tr = slab(r.lo, r.hi, origin, inv, t_max);
    match (tl >= 0.0, tr >= 0.0) {
        (true, true) => {
            let (near, far) = if tl > tr {
                (r, (first, tl))
            } else {
                (l, (first + 1, tr))
            };
            if *size < STACK {
                stack[*size] = far;
                *size += 1;
            }
            Some(near)
        }
        (true, false) => Some(l),
        (false, true) => Some(r),
        (false, false) => None,
    }
}

/// The next pushed node still no farther than `t` (popping the others).
#[inline]
fn pop(bvh: &SceneBvh, stack: &[Entry; STACK], size: &mut usize, t: f32) -> Option<BvhNode> {
    while *size > 0 {
        *size -= 1;
        let (node, enter) = stack[*size];
        if enter <= t {
            return Some(bvh.nodes[node as usize]);
        }
    }
    None
}

/// bvh.wgsl's `bvh_trace_entry`: a popped node is skipped when its entry
/// lies beyond the hit found since, which is what slab-testing it again
/// would decide (its entry stayed below its exit).
#[inline]
pub fn trace_entry(bvh: &SceneBvh, origin: V3, direction: V3, t_max: f32, any_hit: bool) -> Hit {
    let mut hit = Hit::miss(t_max);
    if bvh.params.instance_count == 0 {
        return hit;
    }
    let world_inv = safe_direction(direction).map(|c| 1.0 / c);
    let mut top_stack = [(0u32, 0.0f32); STACK];
    let mut top = 0;
    let root = bvh.nodes[bvh.params.tlas_root as usize];
    let mut next = (slab(root.lo, root.hi, origin, world_inv, hit.t) >= 0.0).then_some(root);
    while let Some(node) = next {
        if node.count == 0 {
            next = descend(
                bvh,
                node.left_or_first,
                origin,
                world_inv,
                hit.t,
                &mut top_stack,
                &mut top,
            );
            if next.is_some() {
                continue;
            }
        } else {
            for k in 0..node.count {
                let instance_index = node.left_or_first + k;
                let instance: &BvhInstance = &bvh.instances[instance_index as usize];
                let o = transform(&instance.world_to_object, origin, 1.0);
                let d = transform(&instance.world_to_object, direction, 0.0);
                let inv = safe_direction(d).map(|c| 1.0 / c);
                let sh = shear(safe_direction(d));
                let mut stack = [(0u32, 0.0f32); STACK];
                let mut size = 0;
                let blas = bvh.nodes[instance.blas_root as usize];
                let mut inner = (slab(blas.lo, blas.hi, o, inv, hit.t) >= 0.0).then_some(blas);
                while let Some(n) = inner {
                    if n.count == 0 {
                        inner = descend(bvh, n.left_or_first, o, inv, hit.t, &mut stack, &mut size);
                        if inner.is_some() {
                            continue;
                        }
                    } else {
                        let ray = LeafRay {
                            o,
                            d,
                            sh,
                            instance: instance_index,
                        };
                        if leaf_triangles(bvh, &n, &ray, &mut hit, any_hit, &mut NoCount) {
                            return hit;
                        }
                    }
                    inner = pop(bvh, &stack, &mut size, hit.t);
                }
            }
        }
        next = pop(bvh, &top_stack, &mut top, hit.t);
    }
    hit
}

#[cfg(test)]
mod tests {
    use super::super::trace;
    use super::*;
    use crate::scene::builtin;

    /// Closest and any hit, bit for bit, on the maze and the Cornell box
    /// (several instances), from inside and outside, with finite t_max.
    #[test]
    fn entry_distance_traversal_returns_the_retesting_ones_hits() {
        let mut state = 99u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1u32 << 24) as f32
        };
        for scene in [builtin::maze(2_000), builtin::cornell()] {
            let (scene, _) = scene.validate().unwrap();
            let bvh = SceneBvh::build(&scene);
            let (lo, hi) = scene.bounds().unwrap();
            let mut hits = 0;
            for _ in 0..4000 {
                let o: V3 = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * (1.4 * next() - 0.2));
                let d: V3 = std::array::from_fn(|_| 2.0 * next() - 1.0);
                let t_max = if next() < 0.5 {
                    1e30
                } else {
                    0.5 * (hi[0] - lo[0]) * next()
                };
                for any in [false, true] {
                    let new = trace(&bvh, o, d, t_max, any);
                    assert_eq!(new, trace_entry(&bvh, o, d, t_max, any), "{o:?} {d:?}");
                    hits += usize::from(new.triangle != NO_HIT);
                }
            }
            assert!(hits > 2000, "{hits} hits: the rays must find geometry");
        }
    }

    /// The flat BVH (every instance in world space in one bottom level)
    /// against the two levels: the Cornell box's identity transforms make
    /// the same triangles, so hits lie at the same t (up to which triangle
    /// of a shared edge is found); the dynamic
    /// scene's moved cube is transformed once in world space instead of
    /// each ray into object space, so t agrees to the rounding of
    /// coordinates. At a shared
    /// edge either triangle is a right answer, so only the material is
    /// compared, and only off edges.
    #[test]
    fn flat_bvh_finds_the_two_level_hits() {
        let mut state = 7u32;
        let mut next = || {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            (state >> 8) as f32 / (1u32 << 24) as f32
        };
        let (moved, _) = builtin::dynamic_frame(&builtin::dynamic(), 30);
        let dynamic = crate::scene::Scene {
            instances: moved,
            ..builtin::dynamic()
        };
        for (name, scene, tolerance) in [
            ("cornell", builtin::cornell(), 1e-6),
            ("dynamic", dynamic, 1e-5),
        ] {
            let (scene, _) = scene.validate().unwrap();
            let two = SceneBvh::build(&scene);
            let flat = SceneBvh::build_flat(&scene);
            assert!(flat.is_flat() && flat.instances.len() == 1 && !two.is_flat());
            let (lo, hi) = scene.bounds().unwrap();
            let mut hits = 0;
            for _ in 0..4000 {
                let o: V3 = std::array::from_fn(|k| lo[k] + (hi[k] - lo[k]) * next());
                let d: V3 = std::array::from_fn(|_| 2.0 * next() - 1.0);
                let (a, b) = (
                    trace(&two, o, d, 1e30, false),
                    trace(&flat, o, d, 1e30, false),
                );
                assert_eq!(
                    a.triangle == NO_HIT,
                    b.triangle == NO_HIT,
                    "{name} {o:?} {d:?}"
                );
                if a.triangle == NO_HIT {
                    continue;
                }
                hits += 1;
                // Rounding follows the coordinates (~0.5 m), not t.
                assert!(
                    (a.t - b.t).abs() <= tolerance * (a.t + 1.0),
                    "{name}: t {} vs {}",
                    a.t,
                    b.t
                );
                let off_edge = a.u.min(a.v).min(1.0 - a.u - a.v) > 1e-3;
                if off_edge {
                    let material =
                        |bvh: &SceneBvh, h: &Hit| bvh.triangles[h.triangle as usize].material;
                    assert_eq!(material(&two, &a), material(&flat, &b), "{name}");
                    assert_eq!(a.front, b.front, "{name}");
                }
            }
            assert!(hits > 3000, "{name}: {hits} hits");
        }
    }
}
