//! The importer's resource policy: which files a glTF may read, and how
//! much an import may cost.
//!
//! A scene file is hostile until checked. External uris resolve, after
//! percent-decoding and symbolic links, only to regular files inside the
//! glTF file's own folder (or a root the caller trusts); everything else
//! is refused before it is opened, so no error can quote a refused file.
//! A file is read only up to what the glTF declares, after its size on
//! disk has been checked against that and against the budget, and each
//! file is read once however many buffers or images name it.

use super::GltfError;
use std::collections::HashMap;
use std::fmt;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// What an import may read and decode. Every figure is a total over the
/// whole import; going over one is [`GltfError::Budget`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImportBudget {
    /// Bytes read from disk (the glTF file and its external files) and
    /// decoded from data uris.
    pub bytes_read: u64,
    /// Vertex positions held by the scene's meshes.
    pub vertices: u64,
    /// Index elements decoded (each accessor once).
    pub indices: u64,
    /// Triangles in the scene's meshes, after strips and fans are
    /// expanded.
    pub triangles: u64,
    /// Texels of the images decoded (each image source once).
    pub image_pixels: u64,
    /// Triangles summed over every node that places a mesh: what a scene
    /// flattened to world space holds (the ground truth's BVH, the
    /// surface points' sampler). A mesh is decoded once however many
    /// nodes place it, so without this a small file placing one large
    /// mesh on many nodes asked for gigabytes.
    pub instanced_triangles: u64,
    /// Punctual lights placed by nodes. Each costs a shadow ray at every
    /// probe ray's hit in every update (and at every path vertex of the
    /// truth), so a file of a few megabytes naming 100 000 lights made an
    /// update take minutes.
    pub lights: u64,
}

impl Default for ImportBudget {
    /// Sized for a 2-core, 24 GiB machine: a scene at every limit holds
    /// about 1 GiB, and a hostile file is refused in well under a second.
    fn default() -> Self {
        Self {
            bytes_read: 512 << 20,
            vertices: 16 << 20,
            indices: 48 << 20,
            triangles: 16 << 20,
            image_pixels: 64 << 20,
            instanced_triangles: 16 << 20,
            lights: 256,
        }
    }
}

/// How an import may reach beyond the file's own bytes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ImportOptions {
    /// Folders besides the glTF file's own that external uris may resolve
    /// into (after symbolic links). For trusted callers only: a scene
    /// file can then read anything under them.
    pub extra_roots: Vec<PathBuf>,
    pub budget: ImportBudget,
}

/// One of [`ImportBudget`]'s figures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BudgetKind {
    BytesRead,
    Vertices,
    Indices,
    Triangles,
    ImagePixels,
    InstancedTriangles,
    Lights,
}

impl fmt::Display for BudgetKind {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            BudgetKind::BytesRead => "bytes_read",
            BudgetKind::Vertices => "vertices",
            BudgetKind::Indices => "indices",
            BudgetKind::Triangles => "triangles",
            BudgetKind::ImagePixels => "image_pixels",
            BudgetKind::InstancedTriangles => "instanced_triangles",
            BudgetKind::Lights => "lights",
        })
    }
}

/// Why a uri was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UriRule {
    Absolute,
    FileScheme,
    OtherScheme,
    Backslash,
    Nul,
    Escapes,
    OutsideRoots,
    NotFound,
    NotRegular(&'static str),
    NeedsFolder,
    DataNotBase64,
    BadBase64,
}

impl fmt::Display for UriRule {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            UriRule::Absolute => f.write_str(
                "absolute paths are refused: external files are named relative to the glTF file",
            ),
            UriRule::FileScheme => f.write_str(
                "`file:` uris are refused: external files are named relative to the glTF file",
            ),
            UriRule::OtherScheme => f.write_str("only `data:` uris and relative paths are read"),
            UriRule::Backslash => f.write_str("a uri separates folders with `/`, not `\\`"),
            UriRule::Nul => f.write_str("a uri cannot contain a NUL byte"),
            UriRule::Escapes => {
                f.write_str("`..` leads out of the glTF file's folder and the allowed roots")
            }
            UriRule::OutsideRoots => f.write_str(
                "it resolves (through a symbolic link) outside the glTF file's folder \
                 and the allowed roots",
            ),
            UriRule::NotFound => f.write_str("no such file in the glTF file's folder"),
            UriRule::NotRegular(kind) => write!(f, "it names a {kind}, not a regular file"),
            UriRule::NeedsFolder => f.write_str(
                "an external file needs the glTF file's folder: import with `load`, \
                 or give `from_slice` a base folder",
            ),
            UriRule::DataNotBase64 => {
                f.write_str("a data uri must be base64 (`data:<type>;base64,...`)")
            }
            UriRule::BadBase64 => f.write_str("its base64 does not decode"),
        }
    }
}

/// A uri as an error may show it: 60 characters at most, control
/// characters escaped (it comes from the file, and a terminal reads it).
pub(super) fn shown(uri: &str) -> String {
    let cut: String = uri.chars().take(60).collect();
    let more = if cut.len() < uri.len() { "..." } else { "" };
    format!("{}{more}", cut.escape_debug())
}

/// Percent-decode a uri reference; None when it is not UTF-8 after.
pub(super) fn percent_decode(uri: &str) -> Option<String> {
    let hex = |b: Option<&u8>| b.and_then(|&b| (b as char).to_digit(16));
    let (raw, mut decoded, mut i) = (uri.as_bytes(), Vec::new(), 0);
    while let Some(&b) = raw.get(i) {
        match (b, hex(raw.get(i + 1)), hex(raw.get(i + 2))) {
            (b'%', Some(h), Some(l)) => (decoded.push((h * 16 + l) as u8), i += 3),
            _ => (decoded.push(b), i += 1),
        };
    }
    String::from_utf8(decoded).ok()
}

/// The uri's scheme, when it has one (RFC 3986: a letter, then letters,
/// digits, `+`, `-` or `.`, before the first `:` and any `/`).
fn scheme(uri: &str) -> Option<&str> {
    let (head, _) = uri.split_once(':')?;
    let mut chars = head.chars();
    let first = chars.next()?;
    let rest_ok = chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c));
    (first.is_ascii_alphabetic() && rest_ok).then_some(head)
}

/// A relative uri's path segments, percent-decoded, `.` and empty ones
/// dropped (`..` kept: [`lexical_join`] decides where it leads).
fn relative_parts(uri: &str) -> Result<Vec<String>, GltfError> {
    let refuse = |rule| GltfError::refused(uri, rule);
    match scheme(uri).map(str::to_ascii_lowercase).as_deref() {
        Some("file") => return Err(refuse(UriRule::FileScheme)),
        Some(_) => return Err(refuse(UriRule::OtherScheme)),
        None => {}
    }
    let decoded = percent_decode(uri).ok_or(GltfError::BadUri { uri: shown(uri) })?;
    if decoded.contains('\0') {
        return Err(refuse(UriRule::Nul));
    }
    if decoded.contains('\\') {
        return Err(refuse(UriRule::Backslash));
    }
    if decoded.starts_with('/') {
        return Err(refuse(UriRule::Absolute));
    }
    let parts: Vec<String> = decoded
        .split('/')
        .filter(|p| !p.is_empty() && *p != ".")
        .map(str::to_owned)
        .collect();
    if parts.iter().all(|p| p == "..") {
        return Err(refuse(UriRule::NotRegular("directory")));
    }
    Ok(parts)
}

/// `base` followed by `parts`, `..` taken lexically (before any symbolic
/// link is looked at; the root's parent is the root).
fn lexical_join(base: &Path, parts: &[String]) -> PathBuf {
    let mut path = base.to_path_buf();
    for part in parts {
        if part == ".." {
            path.pop();
        } else {
            path.push(part);
        }
    }
    path
}

/// What a file's type is called in an error, when it is not regular.
fn irregular_kind(file_type: std::fs::FileType) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    if file_type.is_file() {
        None
    } else if file_type.is_dir() {
        Some("directory")
    } else if file_type.is_fifo() {
        Some("FIFO")
    } else if file_type.is_socket() {
        Some("socket")
    } else if file_type.is_char_device() || file_type.is_block_device() {
        Some("device file")
    } else {
        Some("special file")
    }
}

/// Open a file that must be regular, without blocking (a FIFO swapped in
/// after the check must not hang the import), and check again what was
/// opened.
fn open_regular(path: &Path) -> std::io::Result<(std::fs::File, u64, Option<&'static str>)> {
    use std::os::unix::fs::OpenOptionsExt;
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK | libc::O_NOFOLLOW)
        .open(path)?;
    let meta = file.metadata()?;
    Ok((file, meta.len(), irregular_kind(meta.file_type())))
}

/// Read up to `n` bytes of an open file, reserving room for `expected`.
fn read_prefix(file: std::fs::File, n: u64, expected: u64) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::with_capacity(n.min(expected) as usize);
    file.take(n).read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// Running totals against the budget.
#[derive(Debug)]
pub(super) struct Spent {
    budget: ImportBudget,
    spent: [u64; 7],
}

impl Spent {
    pub(super) fn new(budget: ImportBudget) -> Self {
        Self {
            budget,
            spent: [0; 7],
        }
    }

    fn slot(&self, kind: BudgetKind) -> (usize, u64) {
        let b = &self.budget;
        match kind {
            BudgetKind::BytesRead => (0, b.bytes_read),
            BudgetKind::Vertices => (1, b.vertices),
            BudgetKind::Indices => (2, b.indices),
            BudgetKind::Triangles => (3, b.triangles),
            BudgetKind::ImagePixels => (4, b.image_pixels),
            BudgetKind::InstancedTriangles => (5, b.instanced_triangles),
            BudgetKind::Lights => (6, b.lights),
        }
    }

    /// Whether `n` more fit, without spending them.
    pub(super) fn check(&self, kind: BudgetKind, n: u64) -> Result<(), GltfError> {
        let (slot, limit) = self.slot(kind);
        let needed = self.spent[slot].saturating_add(n);
        if needed > limit {
            return Err(GltfError::Budget {
                budget: kind,
                needed,
                limit,
            });
        }
        Ok(())
    }

    pub(super) fn charge(&mut self, kind: BudgetKind, n: u64) -> Result<(), GltfError> {
        self.check(kind, n)?;
        let (slot, _) = self.slot(kind);
        self.spent[slot] += n;
        Ok(())
    }
}

/// Decode standard base64 (padding optional); None on a bad digit.
fn base64_decode(text: &str) -> Option<Vec<u8>> {
    let digit = |c: u8| match c {
        b'A'..=b'Z' => Some(c - b'A'),
        b'a'..=b'z' => Some(c - b'a' + 26),
        b'0'..=b'9' => Some(c - b'0' + 52),
        b'+' | b'-' => Some(62),
        b'/' | b'_' => Some(63),
        _ => None,
    };
    let body = text.trim_end_matches('=').as_bytes();
    let mut out = Vec::with_capacity(body.len() / 4 * 3 + 3);
    for chunk in body.chunks(4) {
        let n = chunk
            .iter()
            .try_fold(0u32, |n, &c| Some(n << 6 | u32::from(digit(c)?)))?;
        let n = n << (6 * (4 - chunk.len()));
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        match chunk.len() {
            1 => return None,
            len => out.extend_from_slice(&bytes[..len - 1]),
        }
    }
    Some(out)
}

/// Every external byte an import reads passes through here.
pub(super) struct Resources {
    /// The glTF file's folder, then the extra roots, all canonical; None
    /// when importing bytes with no folder.
    roots: Option<Vec<PathBuf>>,
    /// (canonical path, bytes read) -> the bytes: each file read once.
    files: HashMap<(PathBuf, u64), Rc<Vec<u8>>>,
    pub(super) spent: Spent,
}

impl Resources {
    pub(super) fn new(base: Option<&Path>, options: &ImportOptions) -> Result<Self, GltfError> {
        let canonical = |p: &Path| {
            p.canonicalize().map_err(|source| GltfError::Io {
                path: p.to_path_buf(),
                source,
            })
        };
        let roots = match base {
            None => None,
            Some(base) => {
                let mut roots = vec![canonical(base)?];
                for root in &options.extra_roots {
                    roots.push(canonical(root)?);
                }
                Some(roots)
            }
        };
        Ok(Self {
            roots,
            files: HashMap::new(),
            spent: Spent::new(options.budget),
        })
    }

    /// The bytes a uri names: a data uri's decoded bytes, or an external
    /// file's first `declared` bytes (the whole file when None).
    pub(super) fn fetch(
        &mut self,
        uri: &str,
        declared: Option<u64>,
    ) -> Result<Rc<Vec<u8>>, GltfError> {
        if scheme(uri).is_some_and(|s| s.eq_ignore_ascii_case("data")) {
            let (_, payload) = uri
                .split_once(";base64,")
                .ok_or_else(|| GltfError::refused(uri, UriRule::DataNotBase64))?;
            // Three bytes per four digits: charge before decoding.
            self.spent
                .charge(BudgetKind::BytesRead, payload.len() as u64 / 4 * 3)?;
            let bytes = base64_decode(payload)
                .ok_or_else(|| GltfError::refused(uri, UriRule::BadBase64))?;
            return Ok(Rc::new(bytes));
        }
        let parts = relative_parts(uri)?;
        let Some(roots) = &self.roots else {
            return Err(GltfError::refused(uri, UriRule::NeedsFolder));
        };
        let lexical = lexical_join(&roots[0], &parts);
        if !roots.iter().any(|root| lexical.starts_with(root)) {
            return Err(GltfError::refused(uri, UriRule::Escapes));
        }
        // Errors name the path as the uri spells it, not where it lives.
        let relative: PathBuf = parts.iter().collect();
        let path = match lexical.canonicalize() {
            Ok(path) => path,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(GltfError::refused(uri, UriRule::NotFound))
            }
            Err(source) => {
                return Err(GltfError::Io {
                    path: relative,
                    source,
                })
            }
        };
        if !roots.iter().any(|root| path.starts_with(root)) {
            return Err(GltfError::refused(uri, UriRule::OutsideRoots));
        }
        let io = |source| GltfError::Io {
            path: relative.clone(),
            source,
        };
        let meta = std::fs::metadata(&path).map_err(io)?;
        if let Some(kind) = irregular_kind(meta.file_type()) {
            return Err(GltfError::refused(uri, UriRule::NotRegular(kind)));
        }
        let n = declared.unwrap_or(meta.len());
        if let Some(bytes) = self.files.get(&(path.clone(), n)) {
            return Ok(bytes.clone());
        }
        let short = || GltfError::ShortFile {
            uri: shown(uri),
            declared: n,
        };
        if meta.len() < n {
            return Err(short());
        }
        self.spent.charge(BudgetKind::BytesRead, n)?;
        let (file, len, kind) = open_regular(&path).map_err(io)?;
        if let Some(kind) = kind {
            return Err(GltfError::refused(uri, UriRule::NotRegular(kind)));
        }
        if len < n {
            return Err(short());
        }
        let bytes = read_prefix(file, n, n).map_err(io)?;
        if (bytes.len() as u64) < n {
            return Err(short());
        }
        let bytes = Rc::new(bytes);
        self.files.insert((path, n), bytes.clone());
        Ok(bytes)
    }
}

/// The glTF file itself: a regular file within the byte budget.
pub(super) fn read_scene_file(path: &Path, budget: &ImportBudget) -> Result<Vec<u8>, GltfError> {
    let io = |source| GltfError::Io {
        path: path.to_path_buf(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    let not_regular = |kind| GltfError::NotAFile {
        path: path.to_path_buf(),
        kind,
    };
    if let Some(kind) = irregular_kind(meta.file_type()) {
        return Err(not_regular(kind));
    }
    let over = |len| GltfError::Budget {
        budget: BudgetKind::BytesRead,
        needed: len,
        limit: budget.bytes_read,
    };
    if meta.len() > budget.bytes_read {
        return Err(over(meta.len()));
    }
    // The user named this path: follow a symbolic link to it, unlike uris.
    let file = std::fs::File::open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if let Some(kind) = irregular_kind(meta.file_type()) {
        return Err(not_regular(kind));
    }
    // One byte past the budget tells a file that grew since the check.
    let bytes = read_prefix(file, budget.bytes_read + 1, meta.len()).map_err(io)?;
    if bytes.len() as u64 > budget.bytes_read {
        return Err(over(bytes.len() as u64));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uris_are_checked_before_any_file_is_touched() {
        let base = Path::new("/scenes/a");
        let join = |uri: &str| lexical_join(base, &relative_parts(uri).unwrap());
        assert_eq!(join("x.bin"), Path::new("/scenes/a/x.bin"));
        assert_eq!(join("./sub/../x%20y.bin"), Path::new("/scenes/a/x y.bin"));
        assert_eq!(join("sub/x:y.bin"), Path::new("/scenes/a/sub/x:y.bin"));
        assert_eq!(join("%2e%2e/x.bin"), Path::new("/scenes/x.bin"));
        assert_eq!(join("../../../../x.bin"), Path::new("/x.bin"));
        let refused = |uri: &str, want: UriRule| match relative_parts(uri) {
            Err(GltfError::Refused { rule, .. }) => assert_eq!(rule, want, "{uri}"),
            other => panic!("{uri}: {other:?}"),
        };
        refused("/etc/passwd", UriRule::Absolute);
        refused("%2fetc/passwd", UriRule::Absolute);
        refused("file:///etc/passwd", UriRule::FileScheme);
        refused("FILE:x.bin", UriRule::FileScheme);
        refused("https://example.invalid/x.bin", UriRule::OtherScheme);
        refused("..\\x.bin", UriRule::Backslash);
        refused("x%00.bin", UriRule::Nul);
        refused("./..", UriRule::NotRegular("directory"));
        assert!(matches!(
            relative_parts("%FF.bin"),
            Err(GltfError::BadUri { .. })
        ));
    }

    #[test]
    fn base64_round_trips_and_refuses_bad_digits() {
        assert_eq!(base64_decode("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(base64_decode("aGVsbG8").unwrap(), b"hello");
        assert_eq!(base64_decode("").unwrap(), b"");
        assert_eq!(base64_decode("AAEC/w==").unwrap(), [0, 1, 2, 255]);
        assert_eq!(base64_decode("aGV*"), None);
        assert_eq!(base64_decode("a"), None);
    }

    #[test]
    fn budgets_refuse_past_their_limit_and_name_it() {
        let mut spent = Spent::new(ImportBudget {
            triangles: 10,
            ..Default::default()
        });
        spent.charge(BudgetKind::Triangles, 6).unwrap();
        spent.check(BudgetKind::Triangles, 4).unwrap();
        let e = spent.charge(BudgetKind::Triangles, 5).unwrap_err();
        assert!(matches!(
            e,
            GltfError::Budget {
                budget: BudgetKind::Triangles,
                needed: 11,
                limit: 10
            }
        ));
        assert!(e.to_string().contains("ImportBudget::triangles"), "{e}");
        // u64::MAX more saturates instead of wrapping past the check.
        assert!(spent.check(BudgetKind::Triangles, u64::MAX).is_err());
    }
}
