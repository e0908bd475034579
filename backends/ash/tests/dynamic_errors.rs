//! Changing a volume's scene or place between updates: bad input is
//! refused with the offending value, and leaves the volume as it was.

use ddgi::probe_volume::{ProbeVolume, VolumeError};
use ddgi::scene::{builtin, Light, SceneError};
use ddgi::volume::{ProbeGrid, VolumeSettings};
use ddgi_ash::{AshBackend, AshOptions};

#[test]
fn bad_scene_changes_and_scroll_targets_are_refused() {
    let backend = AshBackend::new(&AshOptions::default()).expect("lavapipe");
    let (scene, _) = builtin::dynamic().validate().unwrap();
    // 32 rays (16 fixed, traced only with relocation or classification).
    let settings = VolumeSettings {
        rays_per_probe: 32,
        fixed_rays: 16,
        relocation: true,
        classification: true,
        ..Default::default()
    };
    let grid = ProbeGrid::covering([0.05; 3], [0.5; 3], [3; 3]);
    let mut volume = ProbeVolume::new(&backend, &scene, grid, settings).unwrap();
    volume.update(&backend).unwrap();

    // One instance fewer: the buffers were sized for the scene's count.
    let fewer = &scene.instances[1..];
    assert!(matches!(
        volume.set_instances(&backend, fewer),
        Err(VolumeError::SceneShape {
            what: "instances",
            built: 5,
            given: 4
        })
    ));
    let mut nan = scene.instances.clone();
    nan[4].transform[0][3] = f32::NAN;
    assert!(matches!(
        volume.set_instances(&backend, &nan),
        Err(VolumeError::Scene(SceneError::BadTransform {
            instance: 4,
            ..
        }))
    ));
    assert!(matches!(
        volume.set_lights(
            &backend,
            &[Light::Sun {
                direction: [0.0, -1.0, 0.0],
                irradiance: [1.0; 3]
            }]
        ),
        Err(VolumeError::SceneShape { what: "lights", .. })
    ));
    let mut dark = scene.materials.clone();
    dark[3].emission = [-1.0; 3];
    assert!(matches!(
        volume.set_materials(&backend, &dark),
        Err(VolumeError::Scene(SceneError::BadEmission {
            material: 3,
            ..
        }))
    ));
    assert!(matches!(
        volume.scroll_to([f32::INFINITY, 0.0, 0.0]),
        Err(VolumeError::BadPoint {
            what: "scroll target",
            ..
        })
    ));
    assert!(matches!(
        volume.scroll_to([0.0, 3e7, 0.0]),
        Err(VolumeError::Extent { .. })
    ));
    // Nothing was applied: the next update keeps the grid and the scene.
    let origin = volume.grid().origin;
    volume.update(&backend).unwrap();
    assert_eq!(volume.grid().origin, origin);
    assert_eq!(volume.scene().instances, scene.instances);
    // A good move still works afterwards.
    let (moved, _) = builtin::dynamic_frame(&scene, 30);
    volume.set_instances(&backend, &moved).unwrap();
    assert_eq!(volume.scroll_to([0.5, 0.275, 0.275]).unwrap(), [1, 0, 0]);
    volume.update(&backend).unwrap();
    assert!((volume.grid().origin[0] - (origin[0] + grid.spacing[0])).abs() < 1e-6);
}
