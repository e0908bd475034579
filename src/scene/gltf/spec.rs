//! The glTF 2.0 rules that gltf's own validation leaves to the importer:
//! the asset version, affine node matrices and unit quaternions, accessor
//! alignment, spot cone ranges, material factor ranges, and a node graph
//! without cycles. Each is an error naming the element and the rule; the
//! one leniency, a quaternion a little off unit length, is normalised
//! with a warning.

use super::{label, GltfError};
use glam::{Mat4, Quat, Vec3};

/// How far from unit length a rotation may be before a warning says so
/// (exporters write f32 quaternions rounded to a few digits).
const QUATERNION_SLACK: f32 = 1e-3;

fn spec(what: String, rule: &'static str) -> GltfError {
    GltfError::Spec { what, rule }
}

/// `asset.version` (and `minVersion`) must be 2.x; checked before gltf's
/// validation, so a newer file is not misread as a broken one.
pub(super) fn check_version(asset: &gltf::json::Asset) -> Result<(), GltfError> {
    let major = |v: &str| v.split('.').next().and_then(|m| m.parse::<u32>().ok());
    for (field, value) in [
        ("asset.version", Some(&asset.version)),
        ("asset.minVersion", asset.min_version.as_ref()),
    ] {
        let Some(value) = value else { continue };
        if major(value) != Some(2) {
            return Err(GltfError::Version {
                field,
                version: super::resources::shown(value),
            });
        }
    }
    Ok(())
}

/// A node's local matrix: glTF's, or T * R * S with R normalised.
pub(super) fn local_matrix(node: &gltf::Node) -> Mat4 {
    match node.transform() {
        gltf::scene::Transform::Matrix { matrix } => Mat4::from_cols_array_2d(&matrix),
        gltf::scene::Transform::Decomposed {
            translation,
            rotation,
            scale,
        } => Mat4::from_scale_rotation_translation(
            Vec3::from(scale),
            Quat::from_array(rotation).normalize(),
            Vec3::from(translation),
        ),
    }
}

fn check_nodes(doc: &gltf::Document, warnings: &mut Vec<String>) -> Result<(), GltfError> {
    for node in doc.nodes() {
        let what = || label("node", node.index(), node.name());
        match node.transform() {
            gltf::scene::Transform::Matrix { matrix } => {
                // Column-major: the bottom row is element 3 of each column.
                let bottom = matrix.map(|column| column[3]);
                if bottom != [0.0, 0.0, 0.0, 1.0] {
                    return Err(spec(
                        what(),
                        "its matrix is not affine: the bottom row must be 0, 0, 0, 1",
                    ));
                }
            }
            gltf::scene::Transform::Decomposed { rotation, .. } => {
                let length = rotation.iter().map(|c| c * c).sum::<f32>().sqrt();
                if !length.is_finite() || length < 1e-6 {
                    return Err(spec(
                        what(),
                        "its rotation is not a unit quaternion (zero or not finite)",
                    ));
                }
                if (length - 1.0).abs() > QUATERNION_SLACK {
                    warnings.push(format!(
                        "{}: rotation quaternion has length {length}; normalised",
                        what()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Accessor data must be aligned to its component size, in the buffer
/// and in the view's stride (glTF 2.0 section 3.6.2.4).
fn check_accessors(doc: &gltf::Document) -> Result<(), GltfError> {
    for acc in doc.accessors() {
        let Some(view) = acc.view() else { continue };
        let component = acc.data_type().size();
        let start = view.offset() as u64 + acc.offset() as u64;
        let stride = view.stride().unwrap_or(0);
        // Components are 1, 2 or 4 bytes: a mask tests the multiple.
        let mask = component - 1;
        if start & mask as u64 != 0 || stride & mask != 0 {
            return Err(GltfError::BadAccessor {
                accessor: acc.index(),
                reason: format!(
                    "its data starts at byte {start} of its buffer with stride {stride}: \
                     both must be multiples of its {component}-byte component"
                ),
            });
        }
    }
    Ok(())
}

/// 0 <= inner < outer <= pi/2 (KHR_lights_punctual).
fn check_lights(doc: &gltf::Document) -> Result<(), GltfError> {
    use gltf::khr_lights_punctual::Kind;
    for light in doc.lights().into_iter().flatten() {
        if let Kind::Spot {
            inner_cone_angle: inner,
            outer_cone_angle: outer,
        } = light.kind()
        {
            if !(0.0 <= inner && inner < outer && outer <= std::f32::consts::FRAC_PI_2) {
                return Err(spec(
                    format!(
                        "{}: spot cone inner {inner}, outer {outer}",
                        label("light", light.index(), light.name())
                    ),
                    "the cone angles must satisfy 0 <= inner < outer <= pi/2",
                ));
            }
        }
    }
    Ok(())
}

/// baseColorFactor and emissiveFactor in [0, 1] (emissive strength is
/// KHR_materials_emissive_strength's to raise).
fn check_materials(doc: &gltf::Document) -> Result<(), GltfError> {
    for m in doc.materials() {
        let what = |field| {
            format!(
                "{}: {field}",
                label("material", m.index().unwrap_or(0), m.name())
            )
        };
        let unit = |v: &[f32]| v.iter().all(|c| (0.0..=1.0).contains(c));
        if !unit(&m.pbr_metallic_roughness().base_color_factor()) {
            return Err(spec(
                what("baseColorFactor"),
                "each component must be in [0, 1]",
            ));
        }
        if !unit(&m.emissive_factor()) {
            return Err(spec(
                what("emissiveFactor"),
                "each component must be in [0, 1] (KHR_materials_emissive_strength scales it)",
            ));
        }
    }
    Ok(())
}

/// A node that is its own ancestor makes a cycle (glTF 2.0 section 3.5.1:
/// the hierarchy must be a set of disjoint trees).
fn check_cycles(doc: &gltf::Document) -> Result<(), GltfError> {
    // 0: not visited, 1: on the current path, 2: done.
    let mut state = vec![0u8; doc.nodes().len()];
    for root in doc.nodes() {
        if state[root.index()] != 0 {
            continue;
        }
        let mut path: Vec<(gltf::Node, Vec<gltf::Node>)> =
            vec![(root.clone(), root.children().collect())];
        state[root.index()] = 1;
        while let Some((node, children)) = path.last_mut() {
            let Some(child) = children.pop() else {
                state[node.index()] = 2;
                path.pop();
                continue;
            };
            match state[child.index()] {
                1 => {
                    return Err(GltfError::NodeCycle {
                        node: child.index(),
                    })
                }
                0 => {
                    state[child.index()] = 1;
                    let grandchildren = child.children().collect();
                    path.push((child, grandchildren));
                }
                _ => {}
            }
        }
    }
    Ok(())
}

/// Every check above, on a document gltf has validated.
pub(super) fn check_document(
    doc: &gltf::Document,
    warnings: &mut Vec<String>,
) -> Result<(), GltfError> {
    check_cycles(doc)?;
    check_nodes(doc, warnings)?;
    check_accessors(doc)?;
    check_lights(doc)?;
    check_materials(doc)
}

#[cfg(test)]
mod tests {
    use super::super::tests::document;
    use super::super::*;

    /// The spec checks gltf leaves open: each a named error, or a warning
    /// where the importer is lenient.
    #[test]
    fn spec_violations_are_named_errors() {
        let mesh = r#""meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}]"#;
        let with_nodes = |nodes: &str| {
            document(
                &[0, 1, 2],
                3,
                &format!(r#"{mesh}, "nodes": [{nodes}], "scenes": [{{"nodes": [0]}}]"#),
            )
        };
        let import = |json: &str| from_slice(json.as_bytes(), None);
        let version =
            with_nodes(r#"{"mesh": 0}"#).replace(r#""version": "2.0""#, r#""version": "3.0""#);
        assert!(matches!(
            import(&version),
            Err(GltfError::Version {
                field: "asset.version",
                ..
            })
        ));
        let min = with_nodes(r#"{"mesh": 0}"#).replace(
            r#""version": "2.0""#,
            r#""version": "2.0", "minVersion": "3.0""#,
        );
        assert!(matches!(
            import(&min),
            Err(GltfError::Version {
                field: "asset.minVersion",
                ..
            })
        ));
        let spec_rule = |json: &str, words: &str| match import(json) {
            Err(e @ GltfError::Spec { .. }) => {
                assert!(e.to_string().contains(words), "{e}");
            }
            other => panic!("{words}: {other:?}"),
        };
        spec_rule(
            &with_nodes(r#"{"mesh": 0, "matrix": [1,0,0,1, 0,1,0,0, 0,0,1,0, 0,0,0,1]}"#),
            "not affine",
        );
        spec_rule(
            &with_nodes(r#"{"mesh": 0, "rotation": [0, 0, 0, 0]}"#),
            "unit quaternion",
        );
        // Off unit length: normalised, with a warning.
        let long = import(&with_nodes(r#"{"mesh": 0, "rotation": [0, 0, 0, 2]}"#)).unwrap();
        assert!(
            long.warnings.iter().any(|w| w.contains("normalised")),
            "{:?}",
            long.warnings
        );
        assert_eq!(long.scene.instances[0].transform, crate::scene::IDENTITY);
        let spot = |inner: f32, outer: f32| {
            with_nodes(r#"{"mesh": 0, "extensions": {"KHR_lights_punctual": {"light": 0}}}"#).replacen(
                r#""asset""#,
                &format!(
                    r#""extensionsUsed": ["KHR_lights_punctual"],
                    "extensions": {{"KHR_lights_punctual": {{"lights": [{{"type": "spot", "intensity": 1,
                        "spot": {{"innerConeAngle": {inner}, "outerConeAngle": {outer}}}}}]}}}},
                    "asset""#
                ),
                1,
            )
        };
        assert!(import(&spot(0.1, 1.5)).is_ok());
        spec_rule(&spot(0.1, 2.0), "0 <= inner < outer <= pi/2");
        spec_rule(&spot(0.5, 0.5), "0 <= inner < outer <= pi/2");
        let material = |factors: &str| {
            document(
                &[0, 1, 2],
                3,
                &format!(
                    r#""materials": [{factors}], "meshes": [{{"primitives": [{{"attributes":
                    {{"POSITION": 0}}, "indices": 1, "material": 0}}]}}],
                    "nodes": [{{"mesh": 0}}], "scenes": [{{"nodes": [0]}}]"#
                ),
            )
        };
        spec_rule(
            &material(r#"{"pbrMetallicRoughness": {"baseColorFactor": [1.5, 0.5, 0.5, 1]}}"#),
            "baseColorFactor",
        );
        spec_rule(
            &material(r#"{"emissiveFactor": [2, 0, 0]}"#),
            "emissiveFactor",
        );
        // An F32 accessor starting 2 bytes into its view.
        let misaligned = with_nodes(r#"{"mesh": 0}"#).replacen(
            r#""componentType": 5126, "count": 4"#,
            r#""byteOffset": 2, "componentType": 5126, "count": 3"#,
            1,
        );
        match import(&misaligned) {
            Err(GltfError::BadAccessor {
                accessor: 0,
                reason,
            }) => {
                assert!(
                    reason.contains("multiples of its 4-byte component"),
                    "{reason}"
                )
            }
            other => panic!("misaligned: {other:?}"),
        }
        // No scene, and every node a child: a cycle with no root says so.
        let rootless = document(
            &[0, 1, 2],
            3,
            &format!(r#"{mesh}, "nodes": [{{"mesh": 0, "children": [1]}}, {{"children": [0]}}]"#),
        );
        assert!(matches!(
            import(&rootless),
            Err(GltfError::NodeCycle { .. })
        ));
    }
}
