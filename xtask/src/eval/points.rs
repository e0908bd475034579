//! eval's `--points`: a points file, strictly read, or `surface:N` /
//! `air:N`, sampled from the scene. Either way at least one point, each
//! with a finite place within the scene's coordinate limit and a normal
//! that can be normalised, so that nothing downstream sees NaN.

use crate::scene::Resolved;
use ddgi::metrics::{free_points_in, surface_points_in, surface_points_in_bounds};
use ddgi::scene::MAX_COORDINATE;
use serde_json::{json, Value};
use std::io::Read;

/// (position, normal, view): the gather's point.
pub type Point = ([f32; 3], [f32; 3], [f32; 3]);

/// Most points eval takes, from a file or sampled: the truth path-traces
/// each, and the samplers try 4 N places.
pub const MAX_POINTS: u64 = 1_000_000;

/// Largest points file read: 1e6 points at ~100 bytes each, with room.
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// The points a `--points` value names, as JSON items (returned with "E"
/// added) and as gather points. `lo..hi` and `clearance` bound air points.
pub fn points(
    spec: &str,
    scene: &Resolved,
    (lo, hi): ([f32; 3], [f32; 3]),
    clearance: f32,
) -> anyhow::Result<(Vec<Value>, Vec<Point>)> {
    let sampled = match spec.split_once(':') {
        Some(("surface", n)) => {
            let n = crate::args::count("--points surface:N", n, 1, MAX_POINTS)
                .map_err(anyhow::Error::msg)?;
            let inside = surface_points_in_bounds(&scene.scene, &scene.bvh, n, 1);
            if inside.is_empty() {
                // A lone object: every surface faces out of the bounds.
                (n, surface_points_in(&scene.scene, &scene.bvh, n, 1))
            } else {
                (n, inside)
            }
        }
        Some(("air", n)) => {
            let n = crate::args::count("--points air:N", n, 1, MAX_POINTS)
                .map_err(anyhow::Error::msg)?;
            // Facing nothing nearer than half a cell: see free_points.
            (n, free_points_in(&scene.bvh, lo, hi, n, 1, clearance))
        }
        _ => return read(spec),
    };
    let (asked, found) = sampled;
    if found.is_empty() {
        return Err(anyhow::anyhow!(
            "--points {spec}: no point found (no surface to sample, or no free air inside the bounds)"
        ));
    }
    if found.len() < asked {
        eprintln!(
            "warning: --points {spec}: {} of {asked} points found",
            found.len()
        );
    }
    let list = found
        .iter()
        .map(|(p, n)| json!({ "p": p, "n": n }))
        .collect();
    Ok((list, found.iter().map(|&(p, n)| (p, n, n)).collect()))
}

/// Exactly three finite f32 numbers at `item[key]`.
fn vector(item: &Value, key: &str) -> Option<[f32; 3]> {
    let a = item.get(key)?.as_array()?;
    if a.len() != 3 {
        return None;
    }
    let mut out = [0.0f32; 3];
    for (o, v) in out.iter_mut().zip(a) {
        // A finite f64 past f32's range turns infinite here: refused.
        *o = v.as_f64().map(|x| x as f32).filter(|x| x.is_finite())?;
    }
    Some(out)
}

/// One file item as a point, or the rule it breaks.
fn point(item: &Value) -> anyhow::Result<Point> {
    if !item.is_object() {
        return Err(anyhow::anyhow!(
            "must be an object {{\"p\": [x, y, z], \"n\": [x, y, z]}}"
        ));
    }
    let three = |key| format!("\"{key}\" must be exactly three finite numbers");
    let p = vector(item, "p").ok_or_else(|| anyhow::Error::msg(three("p")))?;
    if p.iter().any(|c| c.abs() > MAX_COORDINATE) {
        return Err(anyhow::anyhow!(
            "\"p\" must lie within {MAX_COORDINATE} m of the origin, as scene vertices do"
        ));
    }
    let n = vector(item, "n").ok_or_else(|| anyhow::Error::msg(three("n")))?;
    let n = unit(n).ok_or_else(|| anyhow::anyhow!("\"n\" must have a non-zero length"))?;
    // The view direction (toward the viewer) moves the point off the
    // surface with the self-shadow bias; without one, eval looks along n.
    let v = match item.get("v") {
        None => n,
        Some(_) => {
            let v = vector(item, "v").ok_or_else(|| anyhow::Error::msg(three("v")))?;
            unit(v).ok_or_else(|| anyhow::anyhow!("\"v\" must have a non-zero length"))?
        }
    };
    Ok((p, n, v))
}

/// `v` scaled to length 1, in f64 (finite f32 components can neither
/// overflow nor underflow there); None at length 0.
fn unit(v: [f32; 3]) -> Option<[f32; 3]> {
    let length = v.iter().map(|&c| f64::from(c).powi(2)).sum::<f64>().sqrt();
    (length > 0.0).then(|| v.map(|c| (f64::from(c) / length) as f32))
}

/// A points file: a non-empty JSON list of at most MAX_POINTS items, each
/// an object with "p" and "n", and "v" (toward the viewer) if the view is
/// not along n (other keys are kept in the output).
pub fn read(path: &str) -> anyhow::Result<(Vec<Value>, Vec<Point>)> {
    let meta = std::fs::metadata(path).map_err(|e| anyhow::anyhow!("{path}: {e}"))?;
    // A device or a pipe could block or never end.
    if !meta.is_file() {
        return Err(anyhow::anyhow!("{path}: not a regular file"));
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_string(&mut text))
        .map_err(|e| anyhow::anyhow!("{path}: {e}"))?;
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(anyhow::anyhow!(
            "{path}: larger than {MAX_FILE_BYTES} bytes"
        ));
    }
    parse(path, &text)
}

fn parse(path: &str, text: &str) -> anyhow::Result<(Vec<Value>, Vec<Point>)> {
    let value: Value = serde_json::from_str(text).map_err(|e| anyhow::anyhow!("{path}: {e}"))?;
    let Value::Array(list) = value else {
        return Err(anyhow::anyhow!("{path}: must be a JSON list of points"));
    };
    if list.is_empty() || list.len() as u64 > MAX_POINTS {
        return Err(anyhow::anyhow!(
            "{path}: {} points: must be 1..={MAX_POINTS}",
            list.len()
        ));
    }
    let points = list
        .iter()
        .enumerate()
        .map(|(i, item)| point(item).map_err(|rule| anyhow::anyhow!("{path}: point {i}: {rule}")))
        .collect::<Result<_, _>>()?;
    Ok((list, points))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refused(text: &str) -> String {
        parse("p.json", text).unwrap_err().to_string()
    }

    #[test]
    fn a_good_file_normalises_its_normals_and_keeps_extra_keys() {
        let (list, points) = parse(
            "p.json",
            r#"[{"p": [0, 1, 2], "n": [0, 0, 1e-30], "name": "a"}]"#,
        )
        .unwrap();
        assert_eq!(
            points,
            vec![([0.0, 1.0, 2.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0])]
        );
        assert_eq!(list[0]["name"], "a");
        let (_, big) = parse("p.json", r#"[{"p": [0, 0, 0], "n": [3e38, 3e38, 0]}]"#).unwrap();
        let n = big[0].1;
        assert!(
            (n[0] - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6,
            "{n:?}"
        );
    }

    #[test]
    fn a_view_direction_is_optional_normalised_and_checked() {
        let (_, points) = parse(
            "p.json",
            r#"[{"p": [0, 0, 0], "n": [0, 2, 0], "v": [3, 0, 4]}, {"p": [0, 0, 0], "n": [0, 2, 0]}]"#,
        )
        .unwrap();
        assert_eq!(points[0].2, [0.6, 0.0, 0.8]);
        assert_eq!(points[1].2, [0.0, 1.0, 0.0], "no v: along the normal");
        let with_v = |v: &str| format!(r#"[{{"p": [0, 0, 0], "n": [0, 1, 0], "v": {v}}}]"#);
        assert_eq!(
            refused(&with_v("[0, 0, 0]")),
            "p.json: point 0: \"v\" must have a non-zero length"
        );
        for v in ["[1, 2]", "null", "[0, 1e39, 0]"] {
            assert_eq!(
                refused(&with_v(v)),
                "p.json: point 0: \"v\" must be exactly three finite numbers",
                "{v}"
            );
        }
    }

    #[test]
    fn the_list_itself_must_be_a_non_empty_json_list() {
        assert_eq!(refused("[]"), "p.json: 0 points: must be 1..=1000000");
        assert_eq!(
            refused(r#"{"p": [0, 0, 0]}"#),
            "p.json: must be a JSON list of points"
        );
        assert!(refused("[1, 2").starts_with("p.json: "));
        // Nesting past serde_json's recursion limit is an error, not a stack overflow.
        assert!(refused(&"[".repeat(100_000)).starts_with("p.json: "));
    }

    #[test]
    fn each_item_needs_exactly_three_finite_numbers_per_vector() {
        let item = |p: &str, n: &str| {
            format!(r#"[{{"p": [0, 0, 0], "n": [0, 1, 0]}}, {{"p": {p}, "n": {n}}}]"#)
        };
        let p_rule = "p.json: point 1: \"p\" must be exactly three finite numbers";
        let n_rule = "p.json: point 1: \"n\" must be exactly three finite numbers";
        for p in [
            "[1, null, 2, 3]",
            "[1, 2]",
            "[1, 2, 3, 4]",
            "[1, \"2\", 3]",
            "[1e39, 0, 0]",
            "null",
        ] {
            assert_eq!(refused(&item(p, "[0, 1, 0]")), p_rule, "{p}");
        }
        for n in ["[0, null, 1, 0]", "[0, 1]", "[0, 1, -1e300]", "{}"] {
            assert_eq!(refused(&item("[0, 0, 0]", n)), n_rule, "{n}");
        }
        assert_eq!(
            refused(&item("[0, 0, 0]", "[0, 0, 0]")),
            "p.json: point 1: \"n\" must have a non-zero length"
        );
        assert_eq!(
            refused(&item("[2e7, 0, 0]", "[0, 1, 0]")),
            "p.json: point 1: \"p\" must lie within 10000000 m of the origin, as scene vertices do"
        );
        assert_eq!(
            refused(r#"[[0, 0, 0]]"#),
            "p.json: point 0: must be an object {\"p\": [x, y, z], \"n\": [x, y, z]}"
        );
        assert_eq!(
            refused(r#"[{"n": [0, 1, 0]}]"#),
            "p.json: point 0: \"p\" must be exactly three finite numbers"
        );
    }

    #[test]
    fn sample_counts_are_bounded_and_an_empty_sample_is_an_error() {
        let scene = Resolved::of(ddgi::scene::Scene::default(), None);
        let bounds = ([-1.0; 3], [1.0; 3]);
        for spec in [
            "surface:0",
            "surface:4611686018427387904",
            "air:-1",
            "air:1000001",
            "air:x",
        ] {
            let (kind, n) = spec.split_once(':').unwrap();
            assert_eq!(
                points(spec, &scene, bounds, 0.1).unwrap_err().to_string(),
                format!("--points {kind}:N {n:?}: must be a whole number in 1..=1000000")
            );
        }
        // No geometry: nothing to sample on a surface.
        assert!(points("surface:4", &scene, bounds, 0.1)
            .unwrap_err()
            .to_string()
            .contains("no point found"));
    }

    #[test]
    fn devices_and_missing_files_are_refused_without_reading() {
        assert!(read("/nonexistent/points.json")
            .unwrap_err()
            .to_string()
            .starts_with("/nonexistent/points.json: "));
        if std::path::Path::new("/dev/zero").exists() {
            assert_eq!(
                read("/dev/zero").unwrap_err().to_string(),
                "/dev/zero: not a regular file"
            );
        }
    }
}
