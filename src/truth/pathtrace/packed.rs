//! The truth's rays in a small scene: every triangle tested, 8 at a time,
//! with no tree. Below a few dozen triangles a tree's node tests cost more
//! than the triangle tests they skip. Random rays inside each scene (one
//! core, AVX2, before the halving minimum below): the Cornell box's 32
//! triangles read 1.4x the closest-hit rays/s of obvhs's CWBVH, two_rooms'
//! 56 1.1x, a small maze's 108 0.6x; so `TruthRays` packs scenes of at
//! most [`PACKED_MAX_TRIANGLES`]. On the Cornell eval points the truth
//! refined to 1% took 0.68x the time it took through the tree (0.117 s
//! against 0.171-0.173 s, 3 alternating runs, 2026-12-25).
//!
//! Measured and dropped: a bounding box per packet, tested first (1.1x the
//! time of testing every packet: the Cornell box's packets overlap, and
//! the test's branch costs what it saves), and 16 lanes with AVX-512 (the
//! same time as 8 with AVX2).
//!
//! Each lane repeats `Leaf::intersect`'s arithmetic in the same order, so
//! a hit's distance is the same bits as the tree's leaf test gives it, and
//! ties go to the lowest triangle index. Where the CPU has AVX2 (checked at
//! run time) the same code is compiled for it; it does not fuse multiplies
//! and adds, so both read the same bits.

use crate::bvh::SceneBvh;
use crate::math::{cross, dot, sub, V3};

/// The most triangles a scene may have for the truth to test them all.
pub(super) const PACKED_MAX_TRIANGLES: usize = 64;

const LANES: usize = 8;

/// 8 triangles, by component: the first vertex, the edges v0 - v1 and
/// v2 - v0, and their cross product (unnormalised). Padding lanes are all
/// zero: their determinant is 0, so they never hit.
#[derive(Clone, Copy, Default)]
struct Packet {
    v0: [[f32; LANES]; 3],
    e1: [[f32; LANES]; 3],
    e2: [[f32; LANES]; 3],
    n: [[f32; LANES]; 3],
}

pub(super) struct Packed {
    packets: Vec<Packet>,
    avx2: bool,
}

impl Packed {
    pub(super) fn new(bvh: &SceneBvh) -> Self {
        let mut packets = vec![Packet::default(); bvh.triangles.len().div_ceil(LANES)];
        for (i, t) in bvh.triangles.iter().enumerate() {
            let (e1, e2) = (sub(t.v0, t.v1), sub(t.v2, t.v0));
            let n = cross(e1, e2);
            let (packet, lane) = (&mut packets[i / LANES], i % LANES);
            for k in 0..3 {
                packet.v0[k][lane] = t.v0[k];
                packet.e1[k][lane] = e1[k];
                packet.e2[k][lane] = e2[k];
                packet.n[k][lane] = n[k];
            }
        }
        Self {
            packets,
            avx2: avx2_detected(),
        }
    }

    /// The same tests compiled without AVX2, for the tests to compare.
    #[cfg(test)]
    pub(super) fn portable(mut self) -> Self {
        self.avx2 = false;
        self
    }

    #[cfg(test)]
    pub(super) fn uses_avx2(&self) -> bool {
        self.avx2
    }

    /// The nearest hit with 0 < t < t_max: its distance and triangle index.
    pub(super) fn closest(&self, origin: V3, direction: V3, t_max: f32) -> Option<(f32, u32)> {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: `avx2` is set only where the CPU reports AVX2.
            return unsafe { self.closest_avx2(origin, direction, t_max) };
        }
        self.closest_any_cpu(origin, direction, t_max)
    }

    /// Whether anything lies on the ray with 0 < t < t_max.
    pub(super) fn occluded(&self, origin: V3, direction: V3, t_max: f32) -> bool {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: as in `closest`.
            return unsafe { self.occluded_avx2(origin, direction, t_max) };
        }
        self.occluded_any_cpu(origin, direction, t_max)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn closest_avx2(&self, origin: V3, direction: V3, t_max: f32) -> Option<(f32, u32)> {
        self.closest_any_cpu(origin, direction, t_max)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn occluded_avx2(&self, origin: V3, direction: V3, t_max: f32) -> bool {
        self.occluded_any_cpu(origin, direction, t_max)
    }

    #[inline(always)]
    fn closest_any_cpu(&self, origin: V3, direction: V3, t_max: f32) -> Option<(f32, u32)> {
        let mut best: Option<(f32, u32)> = None;
        let mut limit = t_max;
        for (p, packet) in self.packets.iter().enumerate() {
            let ts = packet.distances(origin, direction, limit);
            let nearest = nearest(ts);
            if nearest < limit {
                let lane = ts.iter().position(|&t| t == nearest).unwrap_or(0);
                best = Some((nearest, (p * LANES + lane) as u32));
                limit = nearest;
            }
        }
        best
    }

    #[inline(always)]
    fn occluded_any_cpu(&self, origin: V3, direction: V3, t_max: f32) -> bool {
        // Loops, not iterator adaptors: a closure that is not inlined would
        // be compiled without AVX2.
        for packet in &self.packets {
            if nearest(packet.distances(origin, direction, t_max)) < f32::INFINITY {
                return true;
            }
        }
        false
    }
}

impl Packet {
    /// Each lane's t with 0 < t < t_max, or infinity: `Leaf::intersect`,
    /// operation for operation (glam's dot is (x + y) + z, as
    /// `crate::math::dot`).
    #[inline(always)]
    fn distances(&self, o: V3, d: V3, t_max: f32) -> [f32; LANES] {
        let mut ts = [0.0; LANES];
        for (j, out) in ts.iter_mut().enumerate() {
            let c = [
                self.v0[0][j] - o[0],
                self.v0[1][j] - o[1],
                self.v0[2][j] - o[2],
            ];
            let r = cross(d, c);
            let lane = |a: &[[f32; LANES]; 3]| [a[0][j], a[1][j], a[2][j]];
            let n = lane(&self.n);
            let inv_det = 1.0 / dot(n, d);
            let u = dot(r, lane(&self.e2)) * inv_det;
            let v = dot(r, lane(&self.e1)) * inv_det;
            let w = 1.0 - u - v;
            let t = dot(n, c) * inv_det;
            let inside = (u >= 0.0) & (v >= 0.0) & (w >= 0.0) & (inv_det.abs() < f32::INFINITY);
            *out = if inside & (t > 0.0) & (t < t_max) {
                t
            } else {
                f32::INFINITY
            };
        }
        ts
    }
}

/// The least lane, halving: kept in registers (a lane-by-lane minimum
/// read the lanes back from memory). No lane is NaN.
#[inline(always)]
fn nearest(ts: [f32; LANES]) -> f32 {
    let mut m = ts;
    let mut width = LANES / 2;
    while width > 0 {
        for j in 0..width {
            m[j] = if m[j + width] < m[j] {
                m[j + width]
            } else {
                m[j]
            };
        }
        width /= 2;
    }
    m[0]
}

fn avx2_detected() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
