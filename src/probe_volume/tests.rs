//! `ProbeVolume::new` runs `validate` before it touches the backend, so
//! its refusals are tested here without a device; backends/ash's
//! volume_errors test goes through `new` itself.
use super::validate::validate;
use super::*;
use crate::volume::Bias;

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

/// The setting a bound refused, its relation and its limit; None if the
/// settings passed (anything else fails the test).
fn bound_refused(grid: ProbeGrid, s: VolumeSettings) -> Option<(&'static str, &'static str, f32)> {
    match validate(&grid, &s) {
        Ok(()) => None,
        Err(VolumeError::SettingBound {
            what,
            relation,
            limit,
            ..
        }) => Some((what, relation, limit)),
        Err(other) => panic!("expected SettingBound, got {other:?}"),
    }
}

#[test]
fn every_ray_fixed_is_refused_one_rotated_ray_is_not() {
    // Fixed rays are traced only where classification (or relocation)
    // reads them.
    let ok = VolumeSettings {
        classification: true,
        ..Default::default()
    };
    for (rays, fixed) in [(32, 32), (16, 32), (1, 1)] {
        let s = VolumeSettings {
            rays_per_probe: rays,
            fixed_rays: fixed,
            ..ok
        };
        assert_eq!(
            bound_refused(grid([2; 3]), s),
            Some(("fixed rays", "<", rays as f32)),
            "{rays} rays, {fixed} fixed"
        );
    }
    let e = validate(
        &grid([2; 3]),
        &VolumeSettings {
            rays_per_probe: 32,
            ..ok
        },
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("fixed rays = 32: must be < rays per probe = 32 (with no rotated ray"),
        "{e}"
    );
    let s = VolumeSettings {
        rays_per_probe: 33,
        ..ok
    };
    assert_eq!(bound_refused(grid([2; 3]), s), None);
    // Without a reader none is traced: 16 rays under the default 32 fixed,
    // or 1 ray and none fixed, all rotate, and the params say so.
    let one = VolumeSettings {
        rays_per_probe: 1,
        fixed_rays: 0,
        ..Default::default()
    };
    assert_eq!(bound_refused(grid([2; 3]), one), None);
    let unread = VolumeSettings {
        rays_per_probe: 16,
        ..Default::default()
    };
    assert_eq!(bound_refused(grid([2; 3]), unread), None);
    assert_eq!(unread.traced_fixed_rays(), 0);
    let params = crate::volume::VolumeParams::new(
        &grid([2; 3]),
        &unread,
        &crate::volume::ray_rotation(0, 0),
    );
    assert_eq!(params.fixed_rays, 0);
    for (relocation, classification) in [(true, false), (false, true)] {
        let read = VolumeSettings {
            relocation,
            classification,
            ..unread
        };
        assert_eq!(read.traced_fixed_rays(), 32);
    }
}

#[test]
fn distances_shorter_than_a_cell_are_refused() {
    // Spacing 0.1 on every axis: the cell diagonal is 0.1 sqrt 3.
    let g = grid([2; 3]);
    let diagonal = g.cell_diagonal();
    let ok = VolumeSettings::default();
    let short = VolumeSettings {
        max_distance: Some(0.1),
        ..ok
    };
    assert_eq!(
        bound_refused(g, short),
        Some(("max distance", ">=", diagonal))
    );
    let clamp = VolumeSettings {
        distance_clamp: Some(0.1),
        ..ok
    };
    assert_eq!(
        bound_refused(g, clamp),
        Some(("distance clamp", ">=", diagonal))
    );
    // Without visibility the distance maps are not read: the clamp is free.
    let classic = VolumeSettings {
        visibility: false,
        ..clamp
    };
    assert_eq!(bound_refused(g, classic), None);
    let reach = VolumeSettings {
        max_distance: Some(diagonal),
        distance_clamp: Some(diagonal),
        ..ok
    };
    assert_eq!(bound_refused(g, reach), None);
}

#[test]
fn f16_distance_maps_refuse_a_clamp_whose_square_overflows() {
    let ok = VolumeSettings::default();
    let f16 = VolumeSettings {
        distance_encoding: Encoding::F16,
        distance_clamp: Some(300.0),
        ..ok
    };
    let limit = 65504f32.sqrt();
    assert_eq!(
        bound_refused(grid([2; 3]), f16),
        Some(("distance clamp", "<=", limit))
    );
    let f32_maps = VolumeSettings {
        distance_encoding: Encoding::F32,
        ..f16
    };
    assert_eq!(bound_refused(grid([2; 3]), f32_maps), None);
    // The default clamp, 1.5 cell diagonals, counts too: 200 m cells.
    let wide = ProbeGrid {
        spacing: [200.0; 3],
        ..grid([2; 3])
    };
    let default_clamp = VolumeSettings {
        distance_clamp: None,
        ..f16
    };
    assert_eq!(
        bound_refused(wide, default_clamp),
        Some(("distance clamp", "<=", limit))
    );
}

#[test]
fn a_frontface_distance_relocation_cannot_reach_is_refused() {
    let ok = VolumeSettings {
        relocation: true,
        ..Default::default()
    };
    let far = VolumeSettings {
        min_frontface_distance: Some(0.05),
        ..ok
    };
    // Relocation moves a probe at most 0.45 x 0.1 m per axis.
    assert_eq!(
        bound_refused(grid([2; 3]), far),
        Some(("min frontface distance", "<=", 0.45 * 0.1))
    );
    let near = VolumeSettings {
        min_frontface_distance: Some(0.04),
        ..ok
    };
    assert_eq!(bound_refused(grid([2; 3]), near), None);
    let off = VolumeSettings {
        relocation: false,
        ..far
    };
    assert_eq!(bound_refused(grid([2; 3]), off), None);
}

#[test]
fn biases_that_leave_the_cell_or_are_not_numbers_are_refused() {
    let ok = VolumeSettings::default();
    let with = |bias| VolumeSettings { bias, ..ok };
    let wide = with(Bias::NormalView {
        normal: 0.06,
        view: 0.05,
    });
    assert_eq!(
        bound_refused(grid([2; 3]), wide),
        Some(("normal + view bias", "<=", 0.1))
    );
    let one_cell = with(Bias::NormalView {
        normal: 0.05,
        view: 0.05,
    });
    assert!(validate(&grid([2; 3]), &one_cell).is_ok());
    let plain = |s: VolumeSettings| match validate(&grid([2; 3]), &s) {
        Err(VolumeError::Setting { what, .. }) => Some(what),
        Ok(()) => None,
        Err(other) => panic!("expected Setting, got {other:?}"),
    };
    for (bias, what) in [
        (
            Bias::NormalView {
                normal: -0.01,
                view: 0.0,
            },
            "normal bias",
        ),
        (
            Bias::NormalView {
                normal: 0.0,
                view: f32::NAN,
            },
            "view bias",
        ),
        (Bias::SelfShadow { k: -0.1 }, "self-shadow bias k"),
        (Bias::SelfShadow { k: 1.5 }, "self-shadow bias k"),
        (Bias::SelfShadow { k: f32::NAN }, "self-shadow bias k"),
    ] {
        assert_eq!(plain(with(bias)), Some(what), "{bias:?}");
    }
    assert_eq!(plain(with(Bias::SelfShadow { k: 4.0 / 3.0 })), None);
    assert_eq!(plain(with(Bias::SelfShadow { k: 0.0 })), None);
}

#[test]
fn hysteresis_near_one_and_a_nan_adaptive_threshold_are_refused() {
    let ok = VolumeSettings::default();
    let what = |s: VolumeSettings| match validate(&grid([2; 3]), &s) {
        Err(VolumeError::Setting { what, rule, .. }) => Some((what, rule)),
        Ok(()) => None,
        Err(other) => panic!("expected Setting, got {other:?}"),
    };
    for h in [0.99995, 1.0 - f32::EPSILON, 1.0] {
        let s = VolumeSettings {
            hysteresis: h,
            ..ok
        };
        let (name, rule) = what(s).unwrap_or_else(|| panic!("{h} accepted"));
        assert_eq!(name, "hysteresis");
        assert!(rule.starts_with("must be in [0, 0.9999]"), "{rule}");
    }
    for h in [0.0, 0.9999] {
        assert_eq!(
            what(VolumeSettings {
                hysteresis: h,
                ..ok
            }),
            None,
            "{h}"
        );
    }
    for t in [f32::NAN, -0.5] {
        let s = VolumeSettings {
            adaptive_threshold: t,
            ..ok
        };
        assert_eq!(what(s).map(|w| w.0), Some("adaptive threshold"), "{t}");
    }
    let off = VolumeSettings {
        adaptive_threshold: f32::INFINITY,
        ..ok
    };
    assert_eq!(what(off), None);
}

#[test]
fn resolutions_below_three_are_refused() {
    let ok = VolumeSettings::default();
    for res in [1, 2] {
        for (what, s) in [
            (
                "irradiance",
                VolumeSettings {
                    irradiance_res: res,
                    ..ok
                },
            ),
            (
                "distance",
                VolumeSettings {
                    distance_res: res,
                    ..ok
                },
            ),
        ] {
            let e = validate(&grid([2; 3]), &s).unwrap_err();
            assert!(
                matches!(e, VolumeError::Resolution { what: w, value } if w == what && value == res),
                "{e:?}"
            );
            assert_eq!(
                e.to_string(),
                format!("{what} resolution {res}: must be in 3..=14")
            );
        }
    }
    let three = VolumeSettings {
        irradiance_res: 3,
        distance_res: 3,
        ..ok
    };
    assert!(validate(&grid([2; 3]), &three).is_ok());
}

#[test]
fn ray_budgets_outside_the_floors_and_the_full_rays_are_refused() {
    use crate::volume::RayBudget;
    // 8 probes x 64 rays, 32 fixed (classification reads them): floors of
    // 32 + 8 = 40 each.
    let with = |total: u32, min_rotated_rays: u32, age_priority: f32| VolumeSettings {
        rays_per_probe: 64,
        classification: true,
        ray_budget: Some(RayBudget {
            total,
            min_rotated_rays,
            age_priority,
            event_reach: 0.5,
            light_reach: f32::INFINITY,
            rest_after_windows: f32::INFINITY,
        }),
        ..Default::default()
    };
    let g = grid([2; 3]);
    assert_eq!(bound_refused(g, with(8 * 40, 8, 0.5)), None);
    assert_eq!(bound_refused(g, with(8 * 64, 8, 0.5)), None);
    assert_eq!(
        bound_refused(g, with(8 * 40 - 1, 8, 0.5)),
        Some(("ray budget", ">=", 320.0))
    );
    assert_eq!(
        bound_refused(g, with(8 * 64 + 1, 8, 0.5)),
        Some(("ray budget", "<=", 512.0))
    );
    // A floor past the full rays is the full rays.
    assert_eq!(bound_refused(g, with(8 * 64, 40, 0.5)), None);
    // A valid budget with one field changed.
    let edited = |change: fn(RayBudget) -> RayBudget| VolumeSettings {
        ray_budget: with(400, 8, 0.5).ray_budget.map(change),
        ..with(400, 8, 0.5)
    };
    for (s, what) in [
        (with(400, 0, 0.5), "ray budget min rotated rays"),
        (with(400, 8, f32::NAN), "ray budget age priority"),
        (with(400, 8, -1.0), "ray budget age priority"),
        (with(400, 8, f32::INFINITY), "ray budget age priority"),
        (
            edited(|b| RayBudget {
                event_reach: f32::NAN,
                ..b
            }),
            "ray budget event reach",
        ),
        (
            edited(|b| RayBudget {
                light_reach: -1.0,
                ..b
            }),
            "ray budget light reach",
        ),
        (
            edited(|b| RayBudget {
                rest_after_windows: f32::NAN,
                ..b
            }),
            "ray budget rest after windows",
        ),
    ] {
        match validate(&g, &s) {
            Err(VolumeError::Setting { what: got, .. }) => assert_eq!(got, what),
            other => panic!("{what}: {other:?}"),
        }
    }
}
