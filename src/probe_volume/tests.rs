//! `ProbeVolume::new` runs `validate` before it touches the backend, so
//! its refusals are tested here without a device; backends/ash's
//! volume_errors test goes through `new` itself.
use super::validate::validate;
use super::*;

fn grid(counts: [u32; 3]) -> ProbeGrid {
    ProbeGrid {
        origin: [0.0; 3],
        spacing: [0.1; 3],
        counts,
    }
}

fn refused(grid: ProbeGrid, settings: VolumeSettings) -> String {
    match validate(&grid, &settings) {
        Err(e) => format!("{e:?}"),
        Ok(()) => "accepted".into(),
    }
}

#[test]
fn rays_per_probe_zero_or_past_the_limit_carry_the_value() {
    let ok = VolumeSettings::default();
    for rays in [0, MAX_RAYS + 1, u32::MAX] {
        let s = VolumeSettings {
            rays_per_probe: rays,
            ..ok
        };
        assert!(matches!(validate(&grid([2; 3]), &s), Err(VolumeError::Rays(r)) if r == rays));
    }
    let at_limit = VolumeSettings {
        rays_per_probe: MAX_RAYS,
        ..ok
    };
    assert!(validate(&grid([2; 3]), &at_limit).is_ok());
}

#[test]
fn more_trace_threads_than_u32_indices_are_refused() {
    // 2^16 x 2^16 probes x 1 ray = 2^32 threads, one past u32::MAX; the
    // probe count itself would overflow u32 in `probe_count`.
    let s = VolumeSettings {
        rays_per_probe: 1,
        ..Default::default()
    };
    let counts = [1 << 16, 1 << 16, 1];
    assert!(matches!(
        validate(&grid(counts), &s),
        Err(VolumeError::Threads { counts: c, rays: 1 }) if c == counts
    ));
    // Counts whose product overflows u64 as well (2^96), spaced closely
    // enough (4 km across) to pass the extent check before it.
    let counts = [u32::MAX; 3];
    let close = ProbeGrid {
        spacing: [1e-6; 3],
        ..grid(counts)
    };
    assert!(matches!(
        validate(&close, &s),
        Err(VolumeError::Threads { counts: c, .. }) if c == counts
    ));
    // 2^16 x 2^15 probes x 2 rays = 2^32: refused by the rays, not the grid.
    let s2 = VolumeSettings {
        rays_per_probe: 2,
        ..Default::default()
    };
    assert!(matches!(
        validate(&grid([1 << 16, 1 << 15, 1]), &s2),
        Err(VolumeError::Threads { rays: 2, .. })
    ));
}

#[test]
fn atlases_past_u32_texel_indices_are_refused() {
    // 2^24 probes and 1 ray each pass the thread limit, but a 16 x 16
    // distance tile of 2 words each needs 2^24 x 256 x 2 = 2^33 words.
    let s = VolumeSettings {
        rays_per_probe: 1,
        ..Default::default()
    };
    assert!(matches!(
        validate(&grid([4096, 4096, 1]), &s),
        Err(VolumeError::Atlas {
            what: "distance",
            width: 65536,
            height: 65536,
            words: 2,
        })
    ));
}

#[test]
fn non_finite_or_far_grids_carry_the_value() {
    let ok = VolumeSettings::default();
    let mut g = grid([2; 3]);
    g.origin = [0.0, f32::INFINITY, 0.0];
    assert_eq!(
        refused(g, ok),
        format!("{:?}", VolumeError::Origin([0.0, f32::INFINITY, 0.0]))
    );
    let mut g = grid([2; 3]);
    g.origin = [2e7, 0.0, 0.0];
    assert!(matches!(
        validate(&g, &ok),
        Err(VolumeError::Extent { corner }) if corner == [2e7, 0.0, 0.0]
    ));
    // Origin and spacing fine on their own; 101 probes 1e5 m apart reach 1e7 + 1.
    let g = ProbeGrid {
        origin: [1.0, 0.0, 0.0],
        spacing: [1e5, 1.0, 1.0],
        counts: [101, 1, 1],
    };
    assert!(matches!(
        validate(&g, &ok),
        Err(VolumeError::Extent { corner }) if corner == [1e7 + 1.0, 0.0, 0.0]
    ));
    // f32::MAX spacing would overflow f32 arithmetic; f64 reports it.
    let mut g = grid([2; 3]);
    g.spacing[2] = f32::MAX;
    assert!(matches!(
        validate(&g, &ok),
        Err(VolumeError::Extent { corner }) if corner[2] == f64::from(f32::MAX)
    ));
    let mut g = grid([2; 3]);
    g.spacing[0] = -1.0;
    assert!(matches!(
        validate(&g, &ok),
        Err(VolumeError::Spacing(s)) if s == [-1.0, 0.1, 0.1]
    ));
}

#[test]
fn distance_encodings_other_than_f32_f16_are_refused() {
    for e in Encoding::ALL {
        let s = VolumeSettings {
            distance_encoding: e,
            ..Default::default()
        };
        let result = validate(&grid([2; 3]), &s);
        match e {
            Encoding::F32 | Encoding::F16 => assert!(result.is_ok(), "{e:?}: {result:?}"),
            _ => assert!(
                matches!(result, Err(VolumeError::DistanceEncoding(got)) if got == e),
                "{e:?}: {result:?}"
            ),
        }
    }
}

#[test]
fn non_finite_settings_carry_the_value() {
    let ok = VolumeSettings::default();
    let cases = [
        (
            "gamma",
            VolumeSettings {
                gamma: f32::INFINITY,
                ..ok
            },
            f32::INFINITY,
        ),
        (
            "max distance",
            VolumeSettings {
                max_distance: Some(-3.0),
                ..ok
            },
            -3.0,
        ),
        (
            "distance clamp",
            VolumeSettings {
                distance_clamp: Some(f32::NEG_INFINITY),
                ..ok
            },
            f32::NEG_INFINITY,
        ),
    ];
    for (name, s, bad) in cases {
        assert!(
            matches!(
                validate(&grid([2; 3]), &s),
                Err(VolumeError::Setting { what, value, .. }) if what == name && value == bad
            ),
            "{name}"
        );
    }
    // NaN compares unequal to itself: check that the carried value is NaN.
    let s = VolumeSettings {
        hysteresis: f32::NAN,
        ..ok
    };
    assert!(matches!(
        validate(&grid([2; 3]), &s),
        Err(VolumeError::Setting { what: "hysteresis", value, .. }) if value.is_nan()
    ));
}
