//! ProbeVolume refuses bad configurations with an error that names the
//! value, and a volume too large for the device with one that names the
//! buffer and the device's limit.

use ddgi::encoding::Encoding;
use ddgi::probe_volume::{ProbeVolume, VolumeError};
use ddgi::scene::builtin;
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_ash::{AshBackend, AshOptions};

fn grid(counts: [u32; 3]) -> ProbeGrid {
    ProbeGrid {
        origin: [0.0; 3],
        spacing: [0.1; 3],
        counts,
    }
}

#[test]
fn bad_volumes_are_refused_with_the_offending_value() {
    let backend = AshBackend::new(&AshOptions::default()).expect("lavapipe");
    let (scene, _) = builtin::cornell().validate().unwrap();
    let new = |grid: ProbeGrid, settings: VolumeSettings| {
        ProbeVolume::new(&backend, &scene, grid, settings).err()
    };
    let ok = VolumeSettings::default();
    assert!(matches!(
        new(grid([0, 2, 2]), ok),
        Some(VolumeError::Counts([0, 2, 2]))
    ));
    let mut nan = grid([2; 3]);
    nan.spacing[1] = f32::NAN;
    assert!(matches!(new(nan, ok), Some(VolumeError::Spacing(_))));
    assert!(matches!(
        new(
            grid([2; 3]),
            VolumeSettings {
                rays_per_probe: 0,
                ..ok
            }
        ),
        Some(VolumeError::Rays(0))
    ));
    assert!(matches!(
        new(
            grid([2; 3]),
            VolumeSettings {
                rays_per_probe: 1 << 20,
                ..ok
            }
        ),
        Some(VolumeError::Rays(0x10_0000))
    ));
    // 2^16 x 2^16 probes x 1 ray: one thread more than u32 indices hold.
    let tight = ProbeGrid {
        spacing: [1e-4; 3],
        ..grid([1 << 16, 1 << 16, 1])
    };
    assert!(matches!(
        new(
            tight,
            VolumeSettings {
                rays_per_probe: 1,
                ..ok
            }
        ),
        Some(VolumeError::Threads {
            counts: [0x1_0000, 0x1_0000, 1],
            rays: 1
        })
    ));
    assert!(matches!(
        new(
            grid([2; 3]),
            VolumeSettings {
                distance_res: 20,
                ..ok
            }
        ),
        Some(VolumeError::Resolution {
            what: "distance",
            value: 20
        })
    ));
    assert!(matches!(
        new(
            grid([2; 3]),
            VolumeSettings {
                distance_encoding: Encoding::Rgb9e5,
                ..ok
            }
        ),
        Some(VolumeError::DistanceEncoding(Encoding::Rgb9e5))
    ));
    assert!(matches!(
        new(
            grid([2; 3]),
            VolumeSettings {
                hysteresis: 1.0,
                ..ok
            }
        ),
        Some(VolumeError::Setting {
            what: "hysteresis",
            ..
        })
    ));
    // 4M probes x 256 rays x 16 bytes: far past any storage binding limit.
    match new(grid([256, 128, 128]), ok) {
        Some(VolumeError::TooLarge {
            what: "ray buffer",
            source,
            ..
        }) => {
            assert!(source.to_string().contains("at most"), "{source}");
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
}

#[test]
fn gather_refuses_a_zero_normal() {
    let backend = AshBackend::new(&AshOptions::default()).expect("lavapipe");
    let (scene, _) = builtin::cornell().validate().unwrap();
    // 32 rays (16 fixed, traced only with relocation or classification).
    let settings = VolumeSettings {
        rays_per_probe: 32,
        fixed_rays: 16,
        ..Default::default()
    };
    let volume = ProbeVolume::new(
        &backend,
        &scene,
        ProbeGrid::covering([0.05; 3], [0.5; 3], [2; 3]),
        settings,
    )
    .unwrap();
    let bad = [([0.2, 0.2, 0.2], [0.0; 3], [0.0, 1.0, 0.0])];
    assert!(matches!(
        volume.gather(&backend, &bad),
        Err(VolumeError::BadPoint {
            index: 0,
            what: "normal",
            ..
        })
    ));
    let good = [([0.2, 0.2, 0.2], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0])];
    let e = volume.gather(&backend, &good).unwrap();
    assert!(e[0].iter().all(|c| c.is_finite()));
}
