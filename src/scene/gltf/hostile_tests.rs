//! The hostile corpus: scene files written to hurt the importer, one
//! class at a time, each generated here and each asserting the error kind.
//! Real folders in the temp dir: symbolic links, a FIFO, a socket, a
//! sparse 100 GB file.

use super::tests::{base64, document};
use super::*;
use std::sync::mpsc;
use std::time::Duration;

/// A fresh folder `<tmp>/ddgi-hostile-<pid>-<n>/` holding `scene/`,
/// removed on drop.
struct Folder {
    root: PathBuf,
}

impl Folder {
    fn new() -> Self {
        use std::sync::atomic::{AtomicU32, Ordering};
        static NEXT: AtomicU32 = AtomicU32::new(0);
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let root = std::env::temp_dir().join(format!("ddgi-hostile-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        std::fs::create_dir_all(root.join("scene/sub")).unwrap();
        Self { root }
    }

    fn scene(&self) -> PathBuf {
        self.root.join("scene")
    }

    /// Write `scene/scene.gltf` and import it.
    fn load(&self, json: &str, options: &ImportOptions) -> Result<Imported, GltfError> {
        let path = self.scene().join("scene.gltf");
        std::fs::write(&path, json).unwrap();
        load_with(&path, options)
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

/// A quad's corners at x = 1234.5 (a value no message may quote) and
/// indices 0, 1, 2: 56 bytes, a valid buffer.
fn quad_bin() -> Vec<u8> {
    let corners = [
        [1234.5f32, 0.0, 0.0],
        [1235.5, 0.0, 0.0],
        [1234.5, 1.0, 0.0],
        [1235.5, 1.0, 0.0],
    ];
    let mut bytes: Vec<u8> = corners
        .iter()
        .flatten()
        .flat_map(|f| f.to_le_bytes())
        .collect();
    bytes.extend([0u16, 1, 2, 0].iter().flat_map(|i| i.to_le_bytes()));
    bytes
}

/// One triangle read from buffer `uri` (byteLength `length`), with `rest`
/// appended to the top level.
fn external(uri: &str, length: u64, rest: &str) -> String {
    let uri = json_string(uri);
    format!(
        r#"{{"asset": {{"version": "2.0"}},
        "buffers": [{{"byteLength": {length}, "uri": "{uri}"}}],
        "bufferViews": [{{"buffer": 0, "byteLength": 48}},
            {{"buffer": 0, "byteOffset": 48, "byteLength": 6}}],
        "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                "min": [1234.5, 0, 0], "max": [1235.5, 1, 0]}},
            {{"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}}],
        "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}}],
        "nodes": [{{"mesh": 0}}], "scenes": [{{"nodes": [0]}}]{rest}}}"#
    )
}

/// `s` as the inside of a JSON string.
fn json_string(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// A document whose one material's base colour is image `uri`.
fn textured(uri: &str) -> String {
    let uri = json_string(uri);
    document(
        &[0, 1, 2],
        3,
        &format!(
            r#""images": [{{"uri": "{uri}"}}], "textures": [{{"source": 0}}],
            "materials": [{{"pbrMetallicRoughness": {{"baseColorTexture": {{"index": 0}},
                "metallicFactor": 0}}}}],
            "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1,
                "material": 0}}]}}],
            "nodes": [{{"mesh": 0}}], "scenes": [{{"nodes": [0]}}]"#
        ),
    )
}

/// A `width` x `height` PNG: a real 1x1 image whose header claims the
/// size (its CRC fixed), so that only a decoder that trusts the header
/// would allocate for it.
fn png_claiming(width: u32, height: u32) -> Vec<u8> {
    use image::ImageEncoder;
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&[200, 100, 50], 1, 1, image::ExtendedColorType::Rgb8)
        .unwrap();
    // Signature (8), length (4), "IHDR" (4), then width and height.
    png[16..20].copy_from_slice(&width.to_be_bytes());
    png[20..24].copy_from_slice(&height.to_be_bytes());
    let crc = crc32(&png[12..29]);
    png[29..33].copy_from_slice(&crc.to_be_bytes());
    png
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                crc >> 1 ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// Run `f` on another thread; a hang fails the test instead of the suite.
fn within<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(20))
        .unwrap_or_else(|_| panic!("{what}: no answer in 20 s (a hang)"))
}

fn refused_with(result: Result<Imported, GltfError>, want: UriRule, what: &str) -> String {
    match result {
        Err(e @ GltfError::Refused { rule, .. }) if rule == want => e.to_string(),
        other => panic!("{what}: expected {want:?}, got {other:?}"),
    }
}

fn symlink(target: impl AsRef<Path>, link: impl AsRef<Path>) {
    std::os::unix::fs::symlink(target, link).unwrap();
}

#[test]
fn no_escape_route_reads_a_buffer_planted_above_the_scene() {
    let f = Folder::new();
    let secret = f.root.join("secret.bin");
    std::fs::write(&secret, quad_bin()).unwrap();
    std::fs::write(f.root.join("secret.png"), png_claiming(1, 1)).unwrap();
    let abs = secret.display().to_string();
    symlink("../secret.bin", f.scene().join("link.bin"));
    symlink(&secret, f.scene().join("abs-link.bin"));
    symlink("..", f.scene().join("up"));
    symlink("../secret.png", f.scene().join("link.png"));
    let default = ImportOptions::default();
    let routes = [
        ("../secret.bin", UriRule::Escapes),
        ("%2e%2e/secret.bin", UriRule::Escapes),
        ("%2E%2E%2Fsecret.bin", UriRule::Escapes),
        (".%2e/secret.bin", UriRule::Escapes),
        ("sub/../../secret.bin", UriRule::Escapes),
        ("./sub/.././../secret.bin", UriRule::Escapes),
        (&abs, UriRule::Absolute),
        (&format!("%2F{}", &abs[1..]), UriRule::Absolute),
        (&format!("file://{abs}"), UriRule::FileScheme),
        (&format!("file:{abs}"), UriRule::FileScheme),
        ("file:../secret.bin", UriRule::FileScheme),
        ("..\\secret.bin", UriRule::Backslash),
        ("link.bin", UriRule::OutsideRoots),
        ("abs-link.bin", UriRule::OutsideRoots),
        ("up/secret.bin", UriRule::OutsideRoots),
    ];
    for (uri, rule) in routes {
        let message = refused_with(f.load(&external(uri, 56, ""), &default), rule, uri);
        // The planted file's vertex (1234.5) and size (56) never show. The
        // folder's name (it holds the process id, which may hold either
        // number) is taken out first.
        let root = f.root.display().to_string();
        let shown = message
            .replace(&root, "<root>")
            .replace(&root[1..], "<root>");
        assert!(!shown.contains("1234"), "{uri}: {message}");
        assert!(!shown.contains("56"), "{uri}: {message}");
    }
    // Through an image too: a refused texture is an error, not a warning.
    for (uri, rule) in [
        ("../secret.png", UriRule::Escapes),
        ("link.png", UriRule::OutsideRoots),
    ] {
        refused_with(f.load(&textured(uri), &default), rule, uri);
    }
    // The same bytes inside the folder load: the routes, not the file, were refused.
    std::fs::write(f.scene().join("inside.bin"), quad_bin()).unwrap();
    let inside = f.load(&external("inside.bin", 56, ""), &default).unwrap();
    assert_eq!(inside.scene.meshes[0].positions[0], [1234.5, 0.0, 0.0]);
    std::fs::write(f.scene().join("sub/in sub.bin"), quad_bin()).unwrap();
    assert!(f
        .load(&external("sub/in%20sub.bin", 56, ""), &default)
        .is_ok());
    // A trusted caller opts in to the folder above: `..` and the links
    // into it then load; an absolute path or `file:` still does not.
    let trusted = ImportOptions {
        extra_roots: vec![f.root.clone()],
        ..Default::default()
    };
    for uri in ["../secret.bin", "link.bin", "up/secret.bin", "abs-link.bin"] {
        let imported = f.load(&external(uri, 56, ""), &trusted);
        assert!(imported.is_ok(), "{uri}: {imported:?}");
    }
    refused_with(
        f.load(&external(&abs, 56, ""), &trusted),
        UriRule::Absolute,
        "abs",
    );
}

#[test]
fn special_files_are_refused_without_blocking() {
    let f = Folder::new();
    let fifo = f.scene().join("fifo.bin");
    let c_path = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: a valid NUL-terminated path; mkfifo only creates a file.
    assert_eq!(unsafe { libc::mkfifo(c_path.as_ptr(), 0o600) }, 0);
    let _socket = std::os::unix::net::UnixListener::bind(f.scene().join("socket.bin")).unwrap();
    symlink("/dev/zero", f.scene().join("zero.bin"));
    let default = ImportOptions::default();
    let dev = ImportOptions {
        extra_roots: vec!["/dev".into()],
        ..Default::default()
    };
    let cases: [(&str, &ImportOptions, UriRule); 6] = [
        ("fifo.bin", &default, UriRule::NotRegular("FIFO")),
        ("socket.bin", &default, UriRule::NotRegular("socket")),
        ("sub", &default, UriRule::NotRegular("directory")),
        ("zero.bin", &default, UriRule::OutsideRoots),
        ("zero.bin", &dev, UriRule::NotRegular("device file")),
        ("missing.bin", &default, UriRule::NotFound),
    ];
    for (uri, options, rule) in cases {
        let (json, options) = (external(uri, 56, ""), options.clone());
        let scene = f.scene();
        let result = within(uri, move || {
            let path = scene.join(format!("{}.gltf", uri.replace('.', "_")));
            std::fs::write(&path, json).unwrap();
            load_with(&path, &options)
        });
        refused_with(result, rule, uri);
    }
    // The scene path itself: a FIFO, a device, a directory.
    for (path, kind) in [
        (fifo.clone(), "FIFO"),
        (PathBuf::from("/dev/zero"), "device file"),
        (f.scene(), "directory"),
    ] {
        let shown = path.clone();
        let result = within("scene path", move || load(&path));
        assert!(
            matches!(&result, Err(GltfError::NotAFile { kind: k, .. }) if *k == kind),
            "{}: {result:?}",
            shown.display()
        );
    }
}

#[test]
fn files_are_read_only_up_to_their_declared_length() {
    let f = Folder::new();
    // 100 GB, sparse: the quad, then holes.
    let huge = f.scene().join("huge.bin");
    std::fs::write(&huge, quad_bin()).unwrap();
    std::fs::File::options()
        .write(true)
        .open(&huge)
        .unwrap()
        .set_len(100 << 30)
        .unwrap();
    let default = ImportOptions::default();
    match f.load(&external("huge.bin", 100 << 30, ""), &default) {
        Err(GltfError::Budget {
            budget: BudgetKind::BytesRead,
            needed,
            limit,
        }) => assert!(needed > 100 << 30 && limit == default.budget.bytes_read),
        other => panic!("{other:?}"),
    }
    // Declared 56: only those are read, and the quad loads.
    let small = f.load(&external("huge.bin", 56, ""), &default).unwrap();
    assert_eq!(small.scene.meshes[0].triangles.len(), 1);
    std::fs::write(f.scene().join("short.bin"), &quad_bin()[..40]).unwrap();
    assert!(matches!(
        f.load(&external("short.bin", 56, ""), &default),
        Err(GltfError::ShortFile { declared: 56, .. })
    ));
    // Two buffers on one file: read once, so the budget sees it once.
    std::fs::write(f.scene().join("quad.bin"), quad_bin()).unwrap();
    let twice = external("quad.bin", 56, "").replacen(
        r#"}],"#,
        r#"}, {"byteLength": 56, "uri": "quad.bin"}],"#,
        1,
    );
    let bytes_read = |n: usize| ImportOptions {
        budget: ImportBudget {
            bytes_read: n as u64,
            ..Default::default()
        },
        ..Default::default()
    };
    assert!(f.load(&twice, &bytes_read(twice.len() + 56)).is_ok());
    assert!(matches!(
        f.load(&twice, &bytes_read(twice.len() + 55)),
        Err(GltfError::Budget {
            budget: BudgetKind::BytesRead,
            ..
        })
    ));
    let tight = ImportOptions {
        budget: ImportBudget {
            bytes_read: 100,
            ..Default::default()
        },
        ..Default::default()
    };
    // The scene file itself is over 100 bytes.
    assert!(matches!(
        f.load(&external("quad.bin", 56, ""), &tight),
        Err(GltfError::Budget {
            budget: BudgetKind::BytesRead,
            ..
        })
    ));
}

/// One quad's 4 vertices and a 1 MiB index accessor of 2^18 indices
/// (87 381 triangles), used by `primitives` primitives of one mesh placed
/// by `nodes` root nodes a metre apart: a 1.4-1.5 MB file that asks for
/// 87 381 x primitives x nodes triangles.
fn one_large_index_accessor(primitives: usize, nodes: usize) -> String {
    let indices: Vec<u32> = (0..1 << 18).map(|i| [0, 1, 2, 2, 1, 3][i % 6]).collect();
    let mut bytes: Vec<u8> = [
        0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0,
    ]
    .iter()
    .flat_map(|f| f.to_le_bytes())
    .collect();
    bytes.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    let primitive = r#"{"attributes": {"POSITION": 0}, "indices": 1}"#;
    let primitives = vec![primitive; primitives].join(",");
    let node_list = (0..nodes)
        .map(|i| format!(r#"{{"mesh": 0, "translation": [{i}, 0, 0]}}"#))
        .collect::<Vec<_>>()
        .join(",");
    let roots = (0..nodes)
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(",");
    format!(
        r#"{{"asset": {{"version": "2.0"}},
        "buffers": [{{"byteLength": {len}, "uri": "data:application/octet-stream;base64,{b64}"}}],
        "bufferViews": [{{"buffer": 0, "byteLength": 48}},
            {{"buffer": 0, "byteOffset": 48, "byteLength": {ilen}}}],
        "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}},
            {{"bufferView": 1, "componentType": 5125, "count": {count}, "type": "SCALAR"}}],
        "meshes": [{{"primitives": [{primitives}]}}],
        "nodes": [{node_list}], "scenes": [{{"nodes": [{roots}]}}]}}"#,
        len = bytes.len(),
        b64 = base64(&bytes),
        ilen = 4 * indices.len(),
        count = indices.len(),
    )
}

/// 1000 primitives on one 1 MiB index accessor: 87 million triangles
/// from a 1.4 MB file, refused at the triangle budget, after the accessor
/// was decoded once.
#[test]
fn shared_accessors_cannot_multiply_work() {
    let json = one_large_index_accessor(1000, 1);
    let result = within("1000 primitives", move || from_slice(json.as_bytes(), None));
    let limit = ImportBudget::default().triangles;
    assert!(
        matches!(result, Err(GltfError::Budget { budget: BudgetKind::Triangles, limit: l, .. }) if l == limit),
        "{result:?}"
    );
    // The same shape under budgets just big enough: the index accessor is
    // charged once (12 indices, not 24) and the mesh holds 4 vertices.
    let json = document(
        &[0, 1, 2, 2, 1, 3],
        6,
        r#""meshes": [{"primitives": [
            {"attributes": {"POSITION": 0}, "indices": 1},
            {"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]"#,
    );
    let budget = |indices, vertices, triangles| ImportOptions {
        budget: ImportBudget {
            indices,
            vertices,
            triangles,
            ..Default::default()
        },
        ..Default::default()
    };
    let ok = from_slice_with(json.as_bytes(), None, &budget(6, 4, 4)).unwrap();
    assert_eq!(ok.scene.meshes[0].positions.len(), 4);
    assert_eq!(ok.scene.meshes[0].triangles.len(), 4);
    for (options, want) in [
        (budget(5, 4, 4), BudgetKind::Indices),
        (budget(6, 3, 4), BudgetKind::Vertices),
        (budget(6, 4, 3), BudgetKind::Triangles),
    ] {
        let result = from_slice_with(json.as_bytes(), None, &options);
        assert!(
            matches!(&result, Err(GltfError::Budget { budget, .. }) if *budget == want),
            "{want}: {result:?}"
        );
    }
}

#[test]
fn images_are_decoded_once_and_within_the_pixel_budget() {
    let f = Folder::new();
    // A header claiming 11000 x 11000: refused from the header alone.
    std::fs::write(f.scene().join("huge.png"), png_claiming(11_000, 11_000)).unwrap();
    let result = f.load(&textured("huge.png"), &ImportOptions::default());
    assert!(
        matches!(
            result,
            Err(GltfError::Budget {
                budget: BudgetKind::ImagePixels,
                needed: 121_000_000,
                ..
            })
        ),
        "{result:?}"
    );
    // 16 images on one uri decode once: a 16-texel budget holds them.
    std::fs::write(f.scene().join("tile.png"), png_claiming(4, 4)).unwrap();
    let sixteen = |uris: &[&str]| {
        let images: Vec<String> = uris
            .iter()
            .map(|u| format!(r#"{{"uri": "{u}"}}"#))
            .collect();
        let textures: Vec<String> = (0..uris.len())
            .map(|i| format!(r#"{{"source": {i}}}"#))
            .collect();
        let materials: Vec<String> = (0..uris.len())
            .map(|i| {
                format!(
                    r#"{{"pbrMetallicRoughness": {{"baseColorTexture": {{"index": {i}}},
                    "metallicFactor": 0}}}}"#
                )
            })
            .collect();
        document(
            &[0, 1, 2],
            3,
            &format!(
                r#""images": [{}], "textures": [{}], "materials": [{}],
                "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}}],
                "nodes": [{{"mesh": 0}}], "scenes": [{{"nodes": [0]}}]"#,
                images.join(","),
                textures.join(","),
                materials.join(",")
            ),
        )
    };
    let pixels = ImportOptions {
        budget: ImportBudget {
            image_pixels: 16,
            ..Default::default()
        },
        ..Default::default()
    };
    let same = f.load(&sixteen(&["tile.png"; 16]), &pixels).unwrap();
    // 16 textured materials, then the primitive's default one.
    assert_eq!(same.scene.materials.len(), 17);
    // Two spellings of it are two sources: the second goes over.
    let result = f.load(&sixteen(&["tile.png", "./tile.png"]), &pixels);
    assert!(
        matches!(
            result,
            Err(GltfError::Budget {
                budget: BudgetKind::ImagePixels,
                needed: 32,
                ..
            })
        ),
        "{result:?}"
    );
    // A missing texture stays a warning: the factor stands alone.
    let missing = f
        .load(&textured("missing.png"), &ImportOptions::default())
        .unwrap();
    assert!(missing
        .warnings
        .iter()
        .any(|w| w.contains("`missing.png` is not there")));
}

#[test]
fn a_degenerate_mesh_is_dropped_beside_a_good_one() {
    // Mesh 0: triangle (0, 1, 2); mesh 1 (`flat`): (0, 0, 1), zero area.
    let mut bytes: Vec<u8> = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|f| f.to_le_bytes())
        .collect();
    bytes.extend([0u16, 1, 2, 0, 0, 1].iter().flat_map(|i| i.to_le_bytes()));
    let json = format!(
        r#"{{"asset": {{"version": "2.0"}},
        "buffers": [{{"byteLength": 48, "uri": "data:application/octet-stream;base64,{b64}"}}],
        "bufferViews": [{{"buffer": 0, "byteLength": 36}},
            {{"buffer": 0, "byteOffset": 36, "byteLength": 6}},
            {{"buffer": 0, "byteOffset": 42, "byteLength": 6}}],
        "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}},
            {{"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}},
            {{"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}}],
        "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}},
            {{"name": "flat", "primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 2}}]}}],
        "nodes": [{{"mesh": 1}}, {{"mesh": 0}}, {{"mesh": 1}}], "scenes": [{{"nodes": [0, 1, 2]}}]}}"#,
        b64 = base64(&bytes)
    );
    let imported = from_slice(json.as_bytes(), None).unwrap();
    let dropped: Vec<_> = imported
        .warnings
        .iter()
        .filter(|w| w.contains("only degenerate"))
        .collect();
    assert_eq!(dropped.len(), 1, "{:?}", imported.warnings);
    assert!(dropped[0].contains("mesh 1 (`flat`)"), "{dropped:?}");
    assert_eq!(imported.scene.meshes.len(), 1);
    assert_eq!(imported.scene.instances.len(), 1);
    let (scene, _) = imported.scene.validate().unwrap();
    assert_eq!(scene.triangle_count(), 1);
    // Alone, the degenerate mesh leaves nothing: the scene is empty.
    let alone = json.replace(r#""nodes": [0, 1, 2]"#, r#""nodes": [0]"#);
    let imported = from_slice(alone.as_bytes(), None).unwrap();
    assert!(imported.scene.meshes.is_empty());
}

/// gltf's `Image::source` unwraps both: found by the fuzzer.
#[test]
fn images_without_a_source_are_warnings_not_panics() {
    for image in [r#"{}"#, r#"{"bufferView": 0}"#] {
        let json = textured("x.png").replace(r#"{"uri": "x.png"}"#, image);
        let imported = from_slice(json.as_bytes(), None).unwrap();
        assert!(
            imported
                .warnings
                .iter()
                .any(|w| w.contains("cannot be used")),
            "{image}: {:?}",
            imported.warnings
        );
    }
}

/// 2000 nodes placing one mesh of 87 381 triangles: a 1.5 MB file whose
/// scene, flattened to world space (the truth's BVH, the surface points'
/// sampler), would hold 175 million triangles. Refused at the
/// instanced-triangle budget, fast; the same file under a budget just big
/// enough imports every node.
#[test]
fn many_nodes_cannot_multiply_one_mesh_past_the_budget() {
    let json = one_large_index_accessor(1, 2000);
    let triangles = (1u64 << 18) / 3;
    let json = std::sync::Arc::new(json);
    let file = json.clone();
    let result = within("2000 nodes", move || from_slice(file.as_bytes(), None));
    let limit = ImportBudget::default().instanced_triangles;
    match result {
        Err(GltfError::Budget {
            budget: BudgetKind::InstancedTriangles,
            needed,
            limit: l,
        }) => {
            assert_eq!(l, limit);
            // Refused at the first node past the limit.
            assert!(needed > limit && needed <= limit + triangles, "{needed}");
        }
        other => panic!("{other:?}"),
    }
    let enough = ImportOptions {
        budget: ImportBudget {
            instanced_triangles: 2000 * triangles,
            ..Default::default()
        },
        ..Default::default()
    };
    let ok = from_slice_with(json.as_bytes(), None, &enough).unwrap();
    assert_eq!(ok.scene.instances.len(), 2000);
}

/// 300 nodes each placing a point light, under the default budget of 256
/// (each light is a shadow ray at every hit of every update): refused at
/// the 257th; under a budget of 300 all import.
#[test]
fn lights_have_a_budget() {
    let nodes = (0..300)
        .map(|i| format!(r#"{{"extensions": {{"KHR_lights_punctual": {{"light": 0}}}}, "translation": [{i}, 1, 0]}}"#))
        .collect::<Vec<_>>()
        .join(",");
    let roots = (1..=300)
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(",");
    let json = super::tests::document(
        &[0, 1, 2],
        3,
        &format!(
            r#""extensionsUsed": ["KHR_lights_punctual"],
            "extensions": {{"KHR_lights_punctual": {{"lights": [{{"type": "point", "intensity": 1}}]}}}},
            "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}}],
            "nodes": [{{"mesh": 0}}, {nodes}], "scenes": [{{"nodes": [0, {roots}]}}]"#
        ),
    );
    let limit = ImportBudget::default().lights;
    assert_eq!(limit, 256);
    match from_slice(json.as_bytes(), None) {
        Err(GltfError::Budget {
            budget: BudgetKind::Lights,
            needed,
            limit: l,
        }) => assert_eq!((needed, l), (limit + 1, limit)),
        other => panic!("{other:?}"),
    }
    let enough = ImportOptions {
        budget: ImportBudget {
            lights: 300,
            ..Default::default()
        },
        ..Default::default()
    };
    let ok = from_slice_with(json.as_bytes(), None, &enough).unwrap();
    assert_eq!(ok.scene.lights.len(), 300);
}
