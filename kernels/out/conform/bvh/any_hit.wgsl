// Test entry points for lib/bvh.wgsl: one ray per thread, its hit written
// out. Case: tests/src/cases/bvh.rs.
// Two-level BVH traversal: a top level over instances, a bottom level per
// mesh, and a watertight ray-triangle test. Twin: src/reference/bvh.rs;
// host build and layout: src/bvh.rs.
//
// The scene buffers are bound by this module at fixed bindings 7..10 of
// group 0, so every kernel that includes it sees the same scene.

struct BvhNode {
    lo: vec3f,
    // Interior: index of the first child (the second follows it).
    // Leaf: index of the first primitive.
    left_or_first: u32,
    hi: vec3f,
    // 0 for an interior node, else the primitive count of the leaf.
    count: u32,
}

struct BvhTriangle {
    v0: vec3f,
    material: u32,
    v1: vec3f,
    // Index of the triangle in its mesh before the build reordered them.
    source: u32,
    v2: vec3f,
    mesh: u32,
}

struct BvhInstance {
    // Rows of the world-to-object 3x4 transform.
    world_to_object: array<vec4f, 3>,
    blas_root: u32,
    source: u32,
    pad0: u32,
    pad1: u32,
}

struct BvhParams {
    tlas_root: u32,
    instance_count: u32,
    pad0: u32,
    pad1: u32,
}

@group(0) @binding(7) var<uniform> bvh_params: BvhParams;
@group(0) @binding(8) var<storage, read> bvh_nodes: array<BvhNode>;
@group(0) @binding(9) var<storage, read> bvh_triangles: array<BvhTriangle>;
@group(0) @binding(10) var<storage, read> bvh_instances: array<BvhInstance>;

const BVH_NO_HIT: u32 = 0xffffffffu;
const BVH_STACK: u32 = 64u;
// The walk, each visiting the same nodes in the same order (so the same
// hits): 2, the default, bvh_trace_leaves (measured fastest on lavapipe);
// 1 entry distances on the stacks (bvh_trace_entry) and 0 one node a pass,
// for the benchmark.
override BVH_TRAVERSAL: u32 = 2u;

struct Hit {
    t: f32,
    // Index into bvh_triangles, or BVH_NO_HIT.
    triangle: u32,
    // Barycentric weights of v1 and v2.
    u: f32,
    v: f32,
    front: bool,
    instance: u32,
}

// Zero direction components become +-1e-30 so the slab test never meets
// 0 * Inf; 1e30 times any coordinate we accept stays finite.
fn bvh_safe_direction(d: vec3f) -> vec3f {
    let tiny = select(vec3f(-1e-30), vec3f(1e-30), d >= vec3f(0.0));
    return select(d, tiny, abs(d) < vec3f(1e-30));
}

// Entry distance (>= 0) of the ray into the box within t_max, or -1 on a miss.
fn bvh_slab(lo: vec3f, hi: vec3f, origin: vec3f, inv_dir: vec3f, t_max: f32) -> f32 {
    let t0 = (lo - origin) * inv_dir;
    let t1 = (hi - origin) * inv_dir;
    let near = min(t0, t1);
    let far = max(t0, t1);
    let enter = max(max(near.x, near.y), max(near.z, 0.0));
    let exit = min(min(far.x, far.y), min(far.z, t_max));
    return select(-1.0, enter, enter <= exit);
}

// Per-ray constants of the watertight test (Woop, Benthin, Wald 2013).
struct Shear {
    kx: u32,
    ky: u32,
    kz: u32,
    s: vec3f,
}

fn bvh_shear(d: vec3f) -> Shear {
    let a = abs(d);
    var kz = 2u;
    if a.x > a.y && a.x > a.z {
        kz = 0u;
    } else if a.y > a.z {
        kz = 1u;
    }
    var kx = (kz + 1u) % 3u;
    var ky = (kx + 1u) % 3u;
    if d[kz] < 0.0 {
        let swap = kx;
        kx = ky;
        ky = swap;
    }
    return Shear(kx, ky, kz, vec3f(d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]));
}

// px*qy - py*qx, evaluated in one canonical vertex order so that the two
// triangles sharing an edge get exactly opposite values even when the
// compiler fuses a product into an fma: that is what keeps shared edges
// watertight.
fn bvh_edge(p: vec2f, q: vec2f) -> f32 {
    if p.x < q.x || (p.x == q.x && p.y < q.y) {
        return p.x * q.y - p.y * q.x;
    }
    return -(q.x * p.y - q.y * p.x);
}

// Returns (t, b1, b2, det) with 0 < t < t_max on a hit, t = -1 on a miss.
fn bvh_triangle(v0: vec3f, v1: vec3f, v2: vec3f, origin: vec3f, sh: Shear, t_max: f32) -> vec4f {
    let a = v0 - origin;
    let b = v1 - origin;
    let c = v2 - origin;
    let a2 = vec2f(a[sh.kx] - sh.s.x * a[sh.kz], a[sh.ky] - sh.s.y * a[sh.kz]);
    let b2 = vec2f(b[sh.kx] - sh.s.x * b[sh.kz], b[sh.ky] - sh.s.y * b[sh.kz]);
    let c2 = vec2f(c[sh.kx] - sh.s.x * c[sh.kz], c[sh.ky] - sh.s.y * c[sh.kz]);
    let u = bvh_edge(c2, b2);
    let v = bvh_edge(a2, c2);
    let w = bvh_edge(b2, a2);
    let miss = vec4f(-1.0, 0.0, 0.0, 0.0);
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return miss;
    }
    let det = u + v + w;
    if det == 0.0 {
        return miss;
    }
    let t_scaled = u * (sh.s.z * a[sh.kz]) + v * (sh.s.z * b[sh.kz]) + w * (sh.s.z * c[sh.kz]);
    let t = t_scaled / det;
    if !(t > 0.0 && t < t_max) {
        return miss;
    }
    return vec4f(t, v / det, w / det, det);
}

// Children to push (far first, so the near one pops next), skipping the
// ones the ray misses: (first, second, how many).
fn bvh_push_order(left: u32, t_left: f32, t_right: f32) -> vec3u {
    let hit_left = t_left >= 0.0;
    let hit_right = t_right >= 0.0;
    if hit_left && hit_right {
        if t_left <= t_right {
            return vec3u(left + 1u, left, 2u);
        }
        return vec3u(left, left + 1u, 2u);
    }
    if hit_left {
        return vec3u(left, 0u, 1u);
    }
    if hit_right {
        return vec3u(left + 1u, 0u, 1u);
    }
    return vec3u(0u, 0u, 0u);
}

fn bvh_transform(m: array<vec4f, 3>, p: vec3f, w: f32) -> vec3f {
    let h = vec4f(p, w);
    return vec3f(dot(m[0], h), dot(m[1], h), dot(m[2], h));
}

// A bottom-level leaf's triangles in order (both walks, and the twin's
// leaf_triangles): the nearest hit below hit.t, or with `any_hit` the first.
// Any-hit walks return as soon as a hit exists, so one that enters a leaf
// has none yet and stops when the result has a triangle.
fn bvh_leaf_triangles(leaf: BvhNode, o: vec3f, d: vec3f, sh: Shear, instance_index: u32, hit_in: Hit, any_hit: bool) -> Hit {
    var hit = hit_in;
    for (var j = 0u; j < leaf.count; j = j + 1u) {
        let index = leaf.left_or_first + j;
        let tri = bvh_triangles[index];
        let r = bvh_triangle(tri.v0, tri.v1, tri.v2, o, sh, hit.t);
        if r.x > 0.0 {
            let normal = cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
            hit = Hit(r.x, index, r.y, r.z, dot(normal, d) < 0.0, instance_index);
            if any_hit {
                return hit;
            }
        }
    }
    return hit;
}

// A ray in an instance's object space, with its per-ray constants.
struct InstanceRay {
    o: vec3f,
    d: vec3f,
    inv: vec3f,
    sh: Shear,
}

fn bvh_instance_ray(instance: BvhInstance, origin: vec3f, direction: vec3f) -> InstanceRay {
    let o = bvh_transform(instance.world_to_object, origin, 1.0);
    let d = bvh_transform(instance.world_to_object, direction, 0.0);
    return InstanceRay(o, d, 1.0 / bvh_safe_direction(d), bvh_shear(bvh_safe_direction(d)));
}

// Interior node n's children that the ray (o, inv) meets below t_max onto
// the stack, the nearer on top (walks 0 and 2).
fn bvh_push_children(n: BvhNode, o: vec3f, inv: vec3f, t_max: f32,
                     stack: ptr<function, array<u32, BVH_STACK>>, size: ptr<function, u32>) {
    let left = bvh_nodes[n.left_or_first];
    let right = bvh_nodes[n.left_or_first + 1u];
    let tl = bvh_slab(left.lo, left.hi, o, inv, t_max);
    let tr = bvh_slab(right.lo, right.hi, o, inv, t_max);
    let order = bvh_push_order(n.left_or_first, tl, tr);
    for (var s = 0u; s < order.z && *size < BVH_STACK; s = s + 1u) {
        (*stack)[*size] = order[s];
        *size = *size + 1u;
    }
}

// Closest hit along origin + t * direction for 0 < t < t_max (direction
// need not be unit length; t is in its units). With `any_hit`, returns the
// first hit found instead (for shadow rays). BVH_TRAVERSAL picks the walk;
// walk 0, below, pops one node a pass, pushes both children (far first)
// and slab-tests every popped node again.
fn bvh_trace(origin: vec3f, direction: vec3f, t_max_in: f32, any_hit: bool) -> Hit {
    if BVH_TRAVERSAL == 1u {
        return bvh_trace_entry(origin, direction, t_max_in, any_hit);
    }
    if BVH_TRAVERSAL == 2u {
        return bvh_trace_leaves(origin, direction, t_max_in, any_hit);
    }
    var hit = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    if bvh_params.instance_count == 0u {
        return hit;
    }
    let world_inv = 1.0 / bvh_safe_direction(direction);
    var top_stack: array<u32, BVH_STACK>;
    top_stack[0] = bvh_params.tlas_root;
    var top = 1u;
    while top > 0u {
        top = top - 1u;
        let node = bvh_nodes[top_stack[top]];
        if bvh_slab(node.lo, node.hi, origin, world_inv, hit.t) < 0.0 {
            continue;
        }
        if node.count == 0u {
            bvh_push_children(node, origin, world_inv, hit.t, &top_stack, &top);
            continue;
        }
        for (var k = 0u; k < node.count; k = k + 1u) {
            let instance_index = node.left_or_first + k;
            let instance = bvh_instances[instance_index];
            let r = bvh_instance_ray(instance, origin, direction);
            var stack: array<u32, BVH_STACK>;
            var size = 1u;
            stack[0] = instance.blas_root;
            while size > 0u {
                size = size - 1u;
                let n = bvh_nodes[stack[size]];
                if bvh_slab(n.lo, n.hi, r.o, r.inv, hit.t) < 0.0 {
                    continue;
                }
                if n.count == 0u {
                    bvh_push_children(n, r.o, r.inv, hit.t, &stack, &size);
                    continue;
                }
                hit = bvh_leaf_triangles(n, r.o, r.d, r.sh, instance_index, hit, any_hit);
                if any_hit && hit.triangle != BVH_NO_HIT {
                    return hit;
                }
            }
        }
    }
    return hit;
}

// BVH_TRAVERSAL = 2: bvh_trace's walk, node for node, with the leaves
// gathered: an inner loop pops interior nodes until this lane pops a leaf
// its ray meets, and only then are triangles tested. Under lavapipe's
// masked SIMD an iteration pays for both an interior node's and a leaf's
// code whenever any lane needs either; here the lanes meet at the leaf
// test (Aila and Laine's while-while order).
fn bvh_trace_leaves(origin: vec3f, direction: vec3f, t_max_in: f32, any_hit: bool) -> Hit {
    var hit = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    if bvh_params.instance_count == 0u {
        return hit;
    }
    let world_inv = 1.0 / bvh_safe_direction(direction);
    var top_stack: array<u32, BVH_STACK>;
    top_stack[0] = bvh_params.tlas_root;
    var top = 1u;
    while top > 0u {
        var instances: BvhNode;
        var found_instances = false;
        while top > 0u {
            top = top - 1u;
            let node = bvh_nodes[top_stack[top]];
            if bvh_slab(node.lo, node.hi, origin, world_inv, hit.t) < 0.0 {
                continue;
            }
            if node.count != 0u {
                instances = node;
                found_instances = true;
                break;
            }
            bvh_push_children(node, origin, world_inv, hit.t, &top_stack, &top);
        }
        if !found_instances {
            continue;
        }
        for (var k = 0u; k < instances.count; k = k + 1u) {
            let instance_index = instances.left_or_first + k;
            let instance = bvh_instances[instance_index];
            let r = bvh_instance_ray(instance, origin, direction);
            var stack: array<u32, BVH_STACK>;
            var size = 1u;
            stack[0] = instance.blas_root;
            while size > 0u {
                var leaf: BvhNode;
                var found_leaf = false;
                while size > 0u {
                    size = size - 1u;
                    let n = bvh_nodes[stack[size]];
                    if bvh_slab(n.lo, n.hi, r.o, r.inv, hit.t) < 0.0 {
                        continue;
                    }
                    if n.count != 0u {
                        leaf = n;
                        found_leaf = true;
                        break;
                    }
                    bvh_push_children(n, r.o, r.inv, hit.t, &stack, &size);
                }
                if found_leaf {
                    hit = bvh_leaf_triangles(leaf, r.o, r.d, r.sh, instance_index, hit, any_hit);
                    if any_hit && hit.triangle != BVH_NO_HIT {
                        return hit;
                    }
                }
            }
        }
    }
    return hit;
}

// BVH_TRAVERSAL = 1: the same walk with entry distances on the stacks.
// At an interior node both children are slab-tested; the walk goes on into
// the nearer (the left one on a tie) and pushes the farther with its entry
// distance. A popped node is skipped when that distance exceeds the hit
// found since, the same test bvh_trace_retest makes by slab-testing it
// again (its entry stayed below its exit), so both visit the same nodes in
// the same order and return the same hit: this one loads and tests each
// child once. Stack entries: (node, entry distance bits).
// It loads and tests fewer nodes but measured slower on lavapipe (0.67x
// the trace on cornell, 0.82-0.88x on the maze: its stacks of vec2u cost
// more than the tests saved), so it is not the default.
fn bvh_trace_entry(origin: vec3f, direction: vec3f, t_max_in: f32, any_hit: bool) -> Hit {
    var hit = Hit(t_max_in, BVH_NO_HIT, 0.0, 0.0, false, BVH_NO_HIT);
    if bvh_params.instance_count == 0u {
        return hit;
    }
    let world_inv = 1.0 / bvh_safe_direction(direction);
    var top_stack: array<vec2u, BVH_STACK>;
    var top = 0u;
    var node = bvh_nodes[bvh_params.tlas_root];
    var live = bvh_slab(node.lo, node.hi, origin, world_inv, hit.t) >= 0.0;
    while live {
        if node.count == 0u {
            let first = node.left_or_first;
            let left = bvh_nodes[first];
            let right = bvh_nodes[first + 1u];
            let tl = bvh_slab(left.lo, left.hi, origin, world_inv, hit.t);
            let tr = bvh_slab(right.lo, right.hi, origin, world_inv, hit.t);
            if tl >= 0.0 && tr >= 0.0 {
                var far = vec2u(first + 1u, bitcast<u32>(tr));
                node = left;
                if tl > tr {
                    far = vec2u(first, bitcast<u32>(tl));
                    node = right;
                }
                if top < BVH_STACK {
                    top_stack[top] = far;
                    top = top + 1u;
                }
                continue;
            }
            if tl >= 0.0 {
                node = left;
                continue;
            }
            if tr >= 0.0 {
                node = right;
                continue;
            }
        } else {
            for (var k = 0u; k < node.count; k = k + 1u) {
                let instance_index = node.left_or_first + k;
                let instance = bvh_instances[instance_index];
                let r = bvh_instance_ray(instance, origin, direction);
                let o = r.o;
                let d = r.d;
                let inv = r.inv;
                let sh = r.sh;
                var stack: array<vec2u, BVH_STACK>;
                var size = 0u;
                var n = bvh_nodes[instance.blas_root];
                var inside = bvh_slab(n.lo, n.hi, o, inv, hit.t) >= 0.0;
                while inside {
                    if n.count == 0u {
                        let first = n.left_or_first;
                        let left = bvh_nodes[first];
                        let right = bvh_nodes[first + 1u];
                        let tl = bvh_slab(left.lo, left.hi, o, inv, hit.t);
                        let tr = bvh_slab(right.lo, right.hi, o, inv, hit.t);
                        if tl >= 0.0 && tr >= 0.0 {
                            var far = vec2u(first + 1u, bitcast<u32>(tr));
                            n = left;
                            if tl > tr {
                                far = vec2u(first, bitcast<u32>(tl));
                                n = right;
                            }
                            if size < BVH_STACK {
                                stack[size] = far;
                                size = size + 1u;
                            }
                            continue;
                        }
                        if tl >= 0.0 {
                            n = left;
                            continue;
                        }
                        if tr >= 0.0 {
                            n = right;
                            continue;
                        }
                    } else {
                        hit = bvh_leaf_triangles(n, o, d, sh, instance_index, hit, any_hit);
                        if any_hit && hit.triangle != BVH_NO_HIT {
                            return hit;
                        }
                    }
                    inside = false;
                    while size > 0u {
                        size = size - 1u;
                        if bitcast<f32>(stack[size].y) <= hit.t {
                            n = bvh_nodes[stack[size].x];
                            inside = true;
                            break;
                        }
                    }
                }
            }
        }
        live = false;
        while top > 0u {
            top = top - 1u;
            if bitcast<f32>(top_stack[top].y) <= hit.t {
                node = bvh_nodes[top_stack[top].x];
                live = true;
                break;
            }
        }
    }
    return hit;
}

// World-space geometric normal of a hit triangle, unit length, facing
// against the ray when the hit is a front face.
fn bvh_hit_normal(hit: Hit) -> vec3f {
    let tri = bvh_triangles[hit.triangle];
    let m = bvh_instances[hit.instance].world_to_object;
    let n = cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
    // Normals transform by the transpose of the world-to-object matrix.
    let world = vec3f(m[0].x * n.x + m[1].x * n.y + m[2].x * n.z,
                      m[0].y * n.x + m[1].y * n.y + m[2].y * n.z,
                      m[0].z * n.x + m[1].z * n.y + m[2].z * n.z);
    return normalize(world);
}
// #include "lib/bvh.wgsl"

override WORKGROUP_SIZE: u32 = 64u;

// origin.w = t_max; direction.w unused.
struct Ray {
    origin: vec4f,
    direction: vec4f,
}

@group(0) @binding(0) var<storage, read> rays: array<Ray>;
// Two words-quads per ray: (t, u, v, front) and (triangle, instance, 0, 0).
@group(0) @binding(1) var<storage, read_write> hits: array<vec4u>;

fn write_hit(i: u32, ray: Ray, any_hit: bool) {
    let h = bvh_trace(ray.origin.xyz, ray.direction.xyz, ray.origin.w, any_hit);
    hits[2u * i] = vec4u(bitcast<u32>(h.t), bitcast<u32>(h.u), bitcast<u32>(h.v), select(0u, 1u, h.front));
    hits[2u * i + 1u] = vec4u(h.triangle, h.instance, 0u, 0u);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn closest_hit(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&rays) && 2u * id.x + 1u < arrayLength(&hits) {
        write_hit(id.x, rays[id.x], false);
    }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn any_hit(@builtin(global_invocation_id) id: vec3u) {
    if id.x < arrayLength(&rays) && 2u * id.x + 1u < arrayLength(&hits) {
        write_hit(id.x, rays[id.x], true);
    }
}
