//! The folder the glTF target imports in: real files for its uris to
//! name, so the fuzzer reaches the resource policy and the budgets. Made
//! once per process under the temp dir:
//!
//! - `scene/quad.bin`: the quad seed's buffer; `scene/tile.png`: a 1x1 PNG;
//! - `scene/sub/`: a directory; `scene/fifo.bin`: a FIFO (it must never
//!   block an import);
//! - `secret.bin`, one folder up, reached by `scene/link.bin` and
//!   `scene/up/` (symbolic links) or `..`: its vertices carry a NaN
//!   payload no data uri in the dictionary spells, so a scene holding one
//!   proves a read outside the folder.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The secret's vertex bits: a quiet NaN with a payload.
pub const SECRET_BITS: u32 = 0x7fc0_dd91;

/// The quad seed's buffer: 4 corners, then u16 indices 0 1 2 2 1 3.
pub fn quad_buffer() -> Vec<u8> {
    let corners = [
        0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0,
    ];
    let mut bytes: Vec<u8> = corners.iter().flat_map(|f| f.to_le_bytes()).collect();
    bytes.extend([0u16, 1, 2, 2, 1, 3].iter().flat_map(|i| i.to_le_bytes()));
    bytes
}

/// A 1x1 RGB PNG (200, 100, 50).
const TILE_PNG: [u8; 69] = [
    137, 80, 78, 71, 13, 10, 26, 10, 0, 0, 0, 13, 73, 72, 68, 82, 0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0,
    0, 0, 144, 119, 83, 222, 0, 0, 0, 12, 73, 68, 65, 84, 120, 156, 99, 56, 145, 98, 4, 0, 3, 86,
    1, 95, 232, 23, 132, 82, 0, 0, 0, 0, 73, 69, 78, 68, 174, 66, 96, 130,
];

fn make(root: &Path) -> std::io::Result<PathBuf> {
    let scene = root.join("scene");
    std::fs::create_dir_all(scene.join("sub"))?;
    std::fs::write(scene.join("quad.bin"), quad_buffer())?;
    std::fs::write(scene.join("tile.png"), TILE_PNG)?;
    let mut secret = quad_buffer();
    for v in secret[..48].chunks_exact_mut(4) {
        v.copy_from_slice(&SECRET_BITS.to_le_bytes());
    }
    std::fs::write(root.join("secret.bin"), secret)?;
    std::os::unix::fs::symlink("../secret.bin", scene.join("link.bin"))?;
    std::os::unix::fs::symlink("..", scene.join("up"))?;
    let fifo = std::ffi::CString::new(scene.join("fifo.bin").into_os_string().into_encoded_bytes())
        .map_err(std::io::Error::other)?;
    // SAFETY: a valid NUL-terminated path; mkfifo only creates a file.
    if unsafe { libc::mkfifo(fifo.as_ptr(), 0o600) } != 0 {
        return Err(std::io::Error::last_os_error());
    }
    Ok(scene)
}

/// The scene folder, made on first use (a fresh one per process).
pub fn scene_folder() -> &'static Path {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| {
        let root = std::env::temp_dir().join(format!("ddgi-fuzz-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        make(&root).unwrap_or_else(|e| panic!("fuzz folder {}: {e}", root.display()))
    })
}
