//! Emissive triangles as lights: every triangle of every instance whose
//! material emits, in world space, picked by power (a CDF) and sampled
//! uniformly over its area. A path tracer then finds the emitters with
//! shadow rays instead of by chance.

use super::validate::determinant;
use super::{transform_point, Scene};

/// One emitting triangle, in world space. It emits from its front only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EmissiveTriangle {
    /// Wound counter-clockwise seen from the emitting side:
    /// (b - a) x (c - a) points along `normal`.
    pub corners: [[f64; 3]; 3],
    /// Unit, on the emitting (front) side.
    pub normal: [f64; 3],
    pub area: f64,
    /// W/(m^2 sr).
    pub radiance: [f32; 3],
}

/// Every emitting triangle and the CDF that picks one by power.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Emitters {
    pub triangles: Vec<EmissiveTriangle>,
    /// cdf[i]: the summed weight of triangles 0..=i.
    cdf: Vec<f64>,
    /// 1 / triangle i's own weight, and 1 / the total: the path tracer
    /// picks an emitter at every vertex, and these divisions were a tenth
    /// of its shading time.
    inverse_weight: Vec<f64>,
    inverse_total: f64,
}

/// What a triangle is picked by: its power per unit area, pi L, with L
/// the mean over channels. Any positive weight keeps the estimate
/// unbiased; power keeps the variance low.
pub fn weight(radiance: [f32; 3]) -> f64 {
    radiance.iter().map(|&c| f64::from(c)).sum::<f64>() * (std::f64::consts::PI / 3.0)
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| a[k] - b[k])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Emitters {
    /// The emitters of a validated scene.
    pub fn from_scene(scene: &Scene) -> Self {
        let mut out = Self::default();
        // Moving instances rebuild the list every update: a scene with no
        // emitting material skips the walk over every triangle.
        if scene.materials.iter().all(|m| weight(m.emission) <= 0.0) {
            return out;
        }
        let mut total = 0.0;
        for instance in &scene.instances {
            let mesh = &scene.meshes[instance.mesh as usize];
            // A mirroring transform swaps which side the corners' winding
            // calls front: cross(M u, M v) = det(M) M^-T (u x v).
            let flip = determinant(&instance.transform).signum();
            for (t, &m) in mesh.triangles.iter().zip(&mesh.materials) {
                let radiance = scene.materials[m as usize].emission;
                if weight(radiance) <= 0.0 {
                    continue;
                }
                let mut corners = t.map(|i| {
                    transform_point(&instance.transform, mesh.positions[i as usize]).map(f64::from)
                });
                if flip < 0.0 {
                    corners.swap(1, 2);
                }
                let c = cross(sub(corners[1], corners[0]), sub(corners[2], corners[0]));
                let length = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
                if length.is_nan() || length <= 0.0 {
                    continue;
                }
                let area = 0.5 * length;
                total += weight(radiance) * area;
                out.cdf.push(total);
                out.inverse_weight.push(1.0 / (weight(radiance) * area));
                out.triangles.push(EmissiveTriangle {
                    corners,
                    normal: c.map(|v| v / length),
                    area,
                    radiance,
                });
            }
        }
        if total > 0.0 {
            out.inverse_total = 1.0 / total;
        }
        out
    }

    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The summed power weight (`weight` x area) of every triangle.
    pub fn total(&self) -> f64 {
        self.cdf.last().copied().unwrap_or(0.0)
    }

    /// The triangle for `u` in [0, 1), picked with probability
    /// proportional to its power.
    pub fn pick(&self, u: f64) -> &EmissiveTriangle {
        let i = self.entry_at(u * self.total());
        &self.triangles[i.min(self.triangles.len() - 1)]
    }

    /// How many CDF entries are at most `target`: a binary search, or for
    /// a few emitters a count with no branch to mispredict (a lamp's two
    /// triangles: a random coin flip for the search's one branch).
    fn entry_at(&self, target: f64) -> usize {
        if self.cdf.len() <= 16 {
            self.cdf.iter().map(|&c| usize::from(c <= target)).sum()
        } else {
            self.cdf.partition_point(|&c| c <= target)
        }
    }

    /// [`Self::pick`], and `u` rescaled to [0, 1) within the picked
    /// triangle's share of the CDF: uniform again, and independent of the
    /// pick, so one stratified number picks and places the sample.
    pub fn pick_reused(&self, u: f64) -> (&EmissiveTriangle, f64) {
        let target = u * self.total();
        let i = self.entry_at(target).min(self.triangles.len() - 1);
        let lo = if i == 0 { 0.0 } else { self.cdf[i - 1] };
        let rescaled = (target - lo) * self.inverse_weight[i];
        (
            &self.triangles[i],
            rescaled.clamp(0.0, 1.0 - f64::EPSILON / 2.0),
        )
    }

    /// The density, per unit solid angle at the receiver, of a direction
    /// that reaches an emitter of `radiance` at `distance`, arriving at
    /// `cos_light` to its normal: pick (w A / W) x area (1 / A) x the
    /// Jacobian d^2 / cos. The area cancels, so a BSDF-sampled hit needs
    /// no lookup of which triangle it was.
    pub fn solid_angle_pdf(&self, radiance: [f32; 3], distance: f64, cos_light: f64) -> f64 {
        if cos_light <= 0.0 || self.total() <= 0.0 {
            return 0.0;
        }
        weight(radiance) * distance * distance * self.inverse_total / cos_light
    }
}

impl EmissiveTriangle {
    /// A point uniform over the triangle for (u1, u2) uniform in [0, 1)^2.
    pub fn point(&self, u1: f64, u2: f64) -> [f64; 3] {
        let s = u1.sqrt();
        let (wb, wc) = (s * (1.0 - u2), s * u2);
        let [a, b, c] = self.corners;
        std::array::from_fn(|k| a[k] + wb * (b[k] - a[k]) + wc * (c[k] - a[k]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Instance, Material, Mesh};

    fn scene(transform: super::super::Affine) -> Scene {
        let mut scene = Scene::default();
        let dim = scene.add_material(Material::emitter([1.0; 3]));
        let bright = scene.add_material(Material::emitter([3.0; 3]));
        let grey = scene.add_material(Material::diffuse([0.5; 3]));
        let mut mesh = Mesh::default();
        // Unit right triangles in z = 0, counter-clockwise seen from +z.
        mesh.add_polygon(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], dim);
        mesh.add_polygon(&[[2.0, 0.0, 0.0], [3.0, 0.0, 0.0], [2.0, 1.0, 0.0]], bright);
        mesh.add_polygon(&[[4.0, 0.0, 0.0], [5.0, 0.0, 0.0], [4.0, 1.0, 0.0]], grey);
        scene.meshes.push(mesh);
        scene.instances.push(Instance { mesh: 0, transform });
        scene
    }

    #[test]
    fn emitters_are_picked_by_power_and_sampled_over_their_area() {
        let e = Emitters::from_scene(&scene(crate::scene::IDENTITY));
        assert_eq!(e.triangles.len(), 2, "the grey triangle does not emit");
        assert_eq!(e.triangles[0].normal, [0.0, 0.0, 1.0]);
        assert_eq!(e.triangles[0].area, 0.5);
        // Weights pi x 1 x 0.5 and pi x 3 x 0.5: a quarter and three quarters.
        let n = 10_000;
        let bright = (0..n)
            .filter(|i| e.pick((*i as f64 + 0.5) / n as f64).radiance[0] == 3.0)
            .count();
        assert_eq!(bright, 7500);
        // The reused number: 0.25 starts the bright triangle's share.
        let (t, u) = e.pick_reused(0.625);
        assert_eq!((t.radiance[0], u), (3.0, 0.5));
        assert_eq!(e.pick_reused(0.125).1, 0.5);
        assert_eq!(e.pick_reused(0.25).1, 0.0);
        // The solid-angle density integrates to 1 over the emitters: at
        // d = 1, cos = 1, a triangle of weight w has w / W per steradian.
        let w = weight([3.0; 3]);
        assert!((e.solid_angle_pdf([3.0; 3], 1.0, 1.0) - w / e.total()).abs() < 1e-15);
        assert_eq!(e.solid_angle_pdf([3.0; 3], 1.0, -0.5), 0.0);
        // Points: inside the triangle, with the centroid as their mean.
        let t = &e.triangles[1];
        let (mut mean, k) = ([0.0; 3], 64);
        for i in 0..k {
            for j in 0..k {
                let p = t.point((i as f64 + 0.5) / k as f64, (j as f64 + 0.5) / k as f64);
                assert!(
                    p[0] >= 2.0 && p[1] >= 0.0 && p[0] - 2.0 + p[1] <= 1.0 + 1e-12,
                    "{p:?}"
                );
                (0..3).for_each(|c| mean[c] += p[c] / (k * k) as f64);
            }
        }
        assert!(
            (mean[0] - 7.0 / 3.0).abs() < 1e-3 && (mean[1] - 1.0 / 3.0).abs() < 1e-3,
            "{mean:?}"
        );
    }

    #[test]
    fn a_mirroring_instance_keeps_the_front_side() {
        // z -> -z: the triangles now emit toward -z, as the BVH's front says.
        let mirror = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0, 0.0],
        ];
        let e = Emitters::from_scene(&scene(mirror));
        assert_eq!(e.triangles[0].normal, [0.0, 0.0, -1.0]);
    }
}
