//! Adaptive ray budgets on the host: the ray buffer's size, the allocation
//! pass (kernels/budget.wgsl), the caller's importance, and the events
//! that raise the probes near a change.

use super::{upload, Kernel, PrepareKernel, ProbeVolume, VolumeError};
use crate::backend::{Backend, BufferKind, Pass};
use crate::kernels;
use crate::reference::budget::ray_header_words;
use crate::scene::{Instance, Light, Material, Scene};
use crate::volume::{ray_stride, RayBudget, VolumeParams};

/// What the scene setters change, as it was.
pub(super) struct SceneParts {
    pub instances: Vec<Instance>,
    pub lights: Vec<Light>,
    pub materials: Vec<Material>,
}

impl SceneParts {
    fn of(scene: &Scene) -> Self {
        Self {
            instances: scene.instances.clone(),
            lights: scene.lights.clone(),
            materials: scene.materials.clone(),
        }
    }
}

/// A world-space box, (lo, hi), as Scene::instance_bounds gives it.
type Bounds = ([f32; 3], [f32; 3]);

/// An event's flag bits (binding 21). Any bit weighs the probe as new at
/// the next update and starts its statistics over: something near it
/// changed.
pub const EVENT_CHANGED: u32 = 1;
/// A light switched (on, off, or to another power or colour): the
/// allocation also sets the probe's irradiance updates (binding 19's z)
/// to 0, so under a budget its irradiance warms up as the mean of the
/// updates since (blend.wgsl, `warm_up`) instead of lagging the old light.
/// The kernel's value, as its twin holds it.
pub use crate::reference::budget::EVENT_SWITCHED;

/// Whether power `a` became `b` by a switch rather than a drift: some
/// channel moved by more than half the larger of the two (on, off, a
/// colour swap, more than 2x), not a flicker within it.
fn switched(a: [f32; 3], b: [f32; 3]) -> bool {
    (0..3).any(|c| (a[c] - b[c]).abs() > 0.5 * a[c].max(b[c]))
}

fn light_power(light: &Light) -> [f32; 3] {
    match *light {
        Light::Sun { irradiance, .. } => irradiance,
        Light::Point { intensity, .. } | Light::Spot { intensity, .. } => intensity,
    }
}

/// Where a light's change is felt, with `far` (light_reach): around a
/// point or spot light's place, no further than its range (its direct
/// light stops there); a sun reaches every probe.
fn light_box(light: &Light, far: f32) -> (Bounds, f32) {
    match *light {
        Light::Sun { .. } => (([f32::NEG_INFINITY; 3], [f32::INFINITY; 3]), far),
        Light::Point {
            position, range, ..
        }
        | Light::Spot {
            position, range, ..
        } => ((position, position), far.min(range)),
    }
}

/// A box where something changed, how far it reaches, its flag bits.
type Event = (Bounds, f32, u32);

/// What changed from `old` to `scene`, as boxes with the reach of each:
/// every instance that moved (where it was and where it is) and the
/// instances that carry a changed material that emits nothing at `near`
/// (event_reach); every light that changed (old and new; a point or spot
/// light no further than its range) and the instances that carry a
/// changed emissive material at `far` (light_reach). A light or emission
/// that switched (`switched`) also flags EVENT_SWITCHED.
fn event_boxes(old: &SceneParts, scene: &Scene, (near, far): (f32, f32)) -> Vec<Event> {
    let mut boxes = Vec::new();
    for (was, is) in old.instances.iter().zip(&scene.instances) {
        if was != is {
            for b in [was, is].map(|i| scene.instance_bounds(i, |_| true)) {
                boxes.extend(b.map(|b| (b, near, EVENT_CHANGED)));
            }
        }
    }
    for (was, is) in old.lights.iter().zip(&scene.lights) {
        if was != is {
            let flags = if switched(light_power(was), light_power(is)) {
                EVENT_CHANGED | EVENT_SWITCHED
            } else {
                EVENT_CHANGED
            };
            for (b, reach) in [light_box(was, far), light_box(is, far)] {
                boxes.push((b, reach, flags));
            }
        }
    }
    // Only a changed material is worth a pass over every triangle.
    if old.materials != scene.materials {
        let (before, after) = (&old.materials, &scene.materials);
        let emission = |x: Option<&Material>| x.map_or([0.0; 3], |x| x.emission);
        // 0: emits nothing either side; 1: emits, 2: emits and switched.
        let kind = |m: u32| {
            let (a, b) = (before.get(m as usize), after.get(m as usize));
            let (ea, eb) = (emission(a), emission(b));
            match (a == b, ea == [0.0; 3] && eb == [0.0; 3]) {
                (true, _) => None,
                (false, true) => Some(0),
                (false, false) => Some(1 + u32::from(switched(ea, eb))),
            }
        };
        let kinds = [
            (0, near, EVENT_CHANGED),
            (1, far, EVENT_CHANGED),
            (2, far, EVENT_CHANGED | EVENT_SWITCHED),
        ];
        for instance in &scene.instances {
            for (k, reach, flags) in kinds {
                let b = scene.instance_bounds(instance, |m| kind(m) == Some(k));
                boxes.extend(b.map(|b| (b, reach, flags)));
            }
        }
    }
    boxes
}

/// The ray buffer's words: the header (under a budget) and one slot per
/// thread the trace dispatches.
pub(super) fn ray_buffer_words(params: &VolumeParams) -> u64 {
    let stride = ray_stride(params.ray_encoding()) as u64;
    ray_header_words(params) as u64 + u64::from(trace_threads(params)) * stride
}

/// Ray slots, one per thread the trace may dispatch: under a budget the
/// most it allocates (validate keeps every floor within it); the trace
/// then runs the allocation's own count, indirectly.
pub(super) fn trace_threads(params: &VolumeParams) -> u32 {
    if params.ray_budget == 0 {
        params.probe_count() * params.rays_per_probe
    } else {
        params.ray_budget
    }
}

/// What a volume with a budget adds: the kernel and its two inputs.
pub(super) struct BudgetState<B: Backend> {
    settings: RayBudget,
    allocate: Kernel<B>,
    /// Per probe the caller's f32 factor (1 until set; binding 20).
    importance: B::Buffer,
    /// Per probe 1 where an event touched it since the last update
    /// (binding 21; the allocation clears it).
    events: B::Buffer,
    /// The host's flags not yet uploaded; None when there are none.
    pending: Option<Vec<u32>>,
    /// The trace's group counts (x, y, z, and a spare word), which the
    /// allocation writes (binding 22) and the trace dispatches indirectly.
    pub(super) trace_dispatch: B::Buffer,
}

impl<B: Backend> BudgetState<B> {
    pub(super) fn new(
        backend: &B,
        settings: RayBudget,
        probes: u32,
        trace_workgroup: u32,
        prepare: &PrepareKernel,
    ) -> Result<Self, VolumeError> {
        let n = probes as usize;
        Ok(Self {
            settings,
            allocate: Kernel::new(
                backend,
                kernels::budget::allocate_rays,
                &[("TRACE_WORKGROUP_SIZE", f64::from(trace_workgroup))],
                prepare,
            )?,
            trace_dispatch: upload(
                backend,
                "trace dispatch",
                bytemuck::cast_slice(&[0u32; 4]),
                BufferKind::Storage,
            )?,
            importance: upload(
                backend,
                "probe importance",
                bytemuck::cast_slice(&vec![1.0f32; n]),
                BufferKind::Storage,
            )?,
            events: upload(
                backend,
                "probe events",
                bytemuck::cast_slice(&vec![0u32; n]),
                BufferKind::Storage,
            )?,
            pending: None,
        })
    }

    /// Before an update: the events since the last one.
    pub(super) fn upload_events(&mut self, backend: &B) -> Result<(), VolumeError> {
        if let Some(flags) = self.pending.take() {
            backend.write_buffer(&self.events, bytemuck::cast_slice(&flags))?;
        }
        Ok(())
    }
}

impl<B: Backend> ProbeVolume<B> {
    /// The allocation pass, first in an update under a budget.
    pub(super) fn allocate_pass(&self) -> Option<Pass<'_, B>> {
        let budget = self.budget.as_ref()?;
        Some(Pass {
            kernel: &budget.allocate.pipeline,
            bindings: vec![
                (1, &self.rays),
                (14, &self.params_buffer),
                (17, &self.probes),
                (19, &self.variability),
                (20, &budget.importance),
                (21, &budget.events),
                (22, &budget.trace_dispatch),
            ],
            workgroups: [1, 1, 1],
            indirect: None,
        })
    }

    fn budget_state(&mut self, what: &'static str) -> Result<&mut BudgetState<B>, VolumeError> {
        self.budget.as_mut().ok_or(VolumeError::NoBudget { what })
    }

    /// Each probe's factor in the ray budget from the next update on (view
    /// distance, frustum): finite and >= 0, one per probe in probe order.
    pub fn set_importance(&mut self, backend: &B, importance: &[f32]) -> Result<(), VolumeError> {
        let probes = self.grid.probe_count() as usize;
        let budget = self.budget_state("probe importance")?;
        if importance.len() != probes {
            return Err(VolumeError::SceneShape {
                what: "probe importance",
                built: probes,
                given: importance.len(),
            });
        }
        if let Some(bad) = importance
            .iter()
            .position(|v| !(v.is_finite() && *v >= 0.0))
        {
            return Err(VolumeError::Setting {
                what: "probe importance",
                value: importance[bad],
                rule: "each must be finite and >= 0",
            });
        }
        backend.write_buffer(&budget.importance, bytemuck::cast_slice(importance))?;
        Ok(())
    }

    /// Mark the probes within the budget's `event_reach` of the box
    /// `lo..=hi` (world space): at the next update they start their
    /// statistics over and weigh as just woken. The scene setters call it
    /// for what they change; a caller may for its own events (a door).
    /// Without a budget it does nothing. Returns how many it marked.
    pub fn touch_probes_near(&mut self, lo: [f32; 3], hi: [f32; 3]) -> usize {
        match &self.budget {
            Some(budget) => self.touch_within(lo, hi, budget.settings.event_reach, EVENT_CHANGED),
            None => 0,
        }
    }

    /// Mark the probes within `reach` (infinity: all) of `lo..=hi` with
    /// the event bits `flags`.
    fn touch_within(&mut self, lo: [f32; 3], hi: [f32; 3], reach: f32, flags: u32) -> usize {
        let probes = self.grid.probe_count();
        let params = self.params;
        let Some(budget) = self.budget.as_mut() else {
            return 0;
        };
        let pending = budget
            .pending
            .get_or_insert_with(|| vec![0; probes as usize]);
        let mut marked = 0;
        for probe in 0..probes {
            let p = params.probe_grid_position(probe);
            // Distance from the probe's grid place to the box, squared.
            let d2: f32 = (0..3)
                .map(|k| (lo[k] - p[k]).max(p[k] - hi[k]).max(0.0).powi(2))
                .sum();
            if d2 <= reach * reach || reach == f32::INFINITY {
                pending[probe as usize] |= flags;
                marked += 1;
            }
        }
        marked
    }

    /// What a scene setter is about to change, kept for `touch_changes`;
    /// None without a budget (nothing reads it).
    pub(super) fn scene_before_change(&self) -> Option<SceneParts> {
        self.budget.as_ref().map(|_| SceneParts::of(&self.model))
    }

    /// Events from the scene setters (`event_boxes`). `old`: the model's
    /// instances, lights and materials before the change (meshes never
    /// change); None: no budget, nothing to mark.
    pub(super) fn touch_changes(&mut self, old: Option<SceneParts>) {
        let Some(old) = old else {
            return;
        };
        let Some(budget) = &self.budget else {
            return;
        };
        let reach = (budget.settings.event_reach, budget.settings.light_reach);
        let boxes = event_boxes(&old, &self.model, reach);
        for ((lo, hi), reach, flags) in boxes {
            self.touch_within(lo, hi, reach, flags);
        }
    }

    /// The rays each probe traced in the last update, in probe order:
    /// rays_per_probe each under a fixed budget (inactive probes trace
    /// only their fixed rays either way).
    pub fn ray_counts(&self, backend: &B) -> Result<Vec<u32>, VolumeError> {
        let probes = self.grid.probe_count() as usize;
        if self.params.ray_budget == 0 {
            return Ok(vec![self.params.rays_per_probe; probes]);
        }
        let bytes = backend.read_buffer(&self.rays)?;
        let header: Vec<u32> =
            bytemuck::pod_collect_to_vec(&bytes[..4 * ray_header_words(&self.params)]);
        Ok(header.chunks_exact(2).take(probes).map(|c| c[1]).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::builtin;

    /// The moving world's events: the cube's move reaches `near`, the lamp
    /// going dark and a point light reach `far`, a wall's new albedo `near`.
    #[test]
    fn instances_and_albedos_reach_near_lights_and_emitters_far() {
        let scene = builtin::dynamic();
        let old = SceneParts::of(&scene);
        let reach = (0.1, f32::INFINITY);
        let mut now = scene.clone();
        now.instances = builtin::dynamic_frame(&scene, 30).0;
        let moved = event_boxes(&old, &now, reach);
        assert_eq!(moved.len(), 2, "where the cube was and where it is");
        assert!(moved
            .iter()
            .all(|&(_, r, f)| r == 0.1 && f == EVENT_CHANGED));
        let mut now = scene.clone();
        now.materials = builtin::dynamic_frame(&scene, 70).1;
        let dark = event_boxes(&old, &now, reach);
        assert_eq!(dark.len(), 1, "the lamp's quad: {dark:?}");
        assert_eq!(dark[0].1, f32::INFINITY);
        assert_eq!(dark[0].2, EVENT_CHANGED | EVENT_SWITCHED, "it switched off");
        assert!(dark[0].0 .0[1] > 0.5, "the lamp hangs under the ceiling");
        let mut now = scene.clone();
        now.materials[1] = Material::diffuse([0.5; 3]);
        let albedo = event_boxes(&old, &now, reach);
        assert!(
            !albedo.is_empty()
                && albedo
                    .iter()
                    .all(|&(_, r, f)| r == 0.1 && f == EVENT_CHANGED)
        );
        // The lamp at 1.5x and at 2.5x its power: a drift, then a switch.
        for (scale, flags) in [(1.5, EVENT_CHANGED), (2.5, EVENT_CHANGED | EVENT_SWITCHED)] {
            let mut now = scene.clone();
            now.materials[3].emission = scene.materials[3].emission.map(|e| e * scale);
            let lamp = event_boxes(&old, &now, reach);
            assert_eq!(lamp.len(), 1, "{lamp:?}");
            assert_eq!((lamp[0].1, lamp[0].2), (f32::INFINITY, flags), "x {scale}");
        }
        let mut now = scene.clone();
        now.lights.push(Light::Point {
            position: [0.2; 3],
            intensity: [1.0; 3],
            range: 2.0,
        });
        // A light added is not a change of an old one (zip): none.
        assert!(event_boxes(&old, &now, reach).is_empty());
        let with_light = SceneParts::of(&now);
        let mut moved_light = now.clone();
        moved_light.lights[0] = Light::Point {
            position: [0.3; 3],
            intensity: [1.0; 3],
            range: 2.0,
        };
        // Its light stops at its range: no further. Moved, not switched.
        let light = event_boxes(&with_light, &moved_light, reach);
        assert_eq!(
            light,
            vec![
                (([0.2; 3], [0.2; 3]), 2.0, EVENT_CHANGED),
                (([0.3; 3], [0.3; 3]), 2.0, EVENT_CHANGED)
            ]
        );
        // Switched off where it stands.
        let mut off = now.clone();
        off.lights[0] = Light::Point {
            position: [0.2; 3],
            intensity: [0.0; 3],
            range: 2.0,
        };
        let switched_off = event_boxes(&with_light, &off, reach);
        assert!(switched_off
            .iter()
            .all(|e| e.2 == EVENT_CHANGED | EVENT_SWITCHED));
    }
}
