// The probe states that sleeping and waking test for: w of a probe's data
// (binding 17). Host side and twin: src/volume.rs. PROBE_ACTIVE (0.0) is
// declared by the two files that name it, next to this include: declared
// here it would add a constant to blend's translated outputs.

const PROBE_INACTIVE: f32 = 1.0;
const PROBE_REACTIVATED: f32 = 2.0;
