//! GLB framing (glTF 2.0 section 4.4), checked before gltf parses it, so
//! that a truncated or padded file says where it ends and what was
//! expected there.

use super::GltfError;

const JSON: u32 = 0x4E4F_534A;
const BIN: u32 = 0x004E_4942;

fn word(bytes: &[u8], at: usize) -> Option<u32> {
    let b = bytes.get(at..at.checked_add(4)?)?;
    Some(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

fn framing(at: usize, problem: String) -> GltfError {
    GltfError::Glb { at, problem }
}

/// Check a GLB's header and chunks; anything not starting with the GLB
/// magic passes through (it is JSON, or gltf's parser says what it is).
pub(super) fn check(bytes: &[u8]) -> Result<(), GltfError> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let end = bytes.len();
    if end < 12 {
        return Err(framing(
            end,
            "the file ends inside the 12-byte GLB header".into(),
        ));
    }
    let version = word(bytes, 4).unwrap_or(0);
    if version != 2 {
        return Err(framing(
            4,
            format!("GLB container version {version}; this importer reads version 2"),
        ));
    }
    let declared = word(bytes, 8).unwrap_or(0) as usize;
    if declared != end {
        let how = if declared < end {
            "trailing bytes follow it"
        } else {
            "the file ends first"
        };
        return Err(framing(
            8,
            format!("the header declares {declared} bytes, the file has {end}: {how}"),
        ));
    }
    let mut at = 12;
    let mut index = 0;
    while at < end {
        let name = match index {
            0 => "the JSON chunk",
            1 => "the second chunk",
            _ => "a chunk",
        };
        let (Some(length), Some(kind)) = (word(bytes, at), word(bytes, at + 4)) else {
            return Err(framing(
                at,
                format!("the file ends inside the 8-byte header of {name}"),
            ));
        };
        let length = length as usize;
        if length & 3 != 0 {
            // (is_multiple_of is newer than our MSRV)
            return Err(framing(
                at,
                format!("{name} is {length} bytes long, not a multiple of 4"),
            ));
        }
        match (index, kind) {
            (0, JSON) | (1, BIN) => {}
            (0, _) => {
                return Err(framing(
                    at + 4,
                    format!("the first chunk has type {kind:#010x}, not JSON"),
                ))
            }
            (_, JSON) | (_, BIN) => {
                return Err(framing(
                    at + 4,
                    format!(
                        "a second {} chunk",
                        if kind == JSON { "JSON" } else { "BIN" }
                    ),
                ))
            }
            // Unknown chunk types are skipped, as the spec asks.
            _ => {}
        }
        let data_end = at + 8 + length;
        if data_end > end {
            return Err(framing(
                at,
                format!(
                    "{name} declares {length} bytes from byte {}, past the end of the file at {end}",
                    at + 8
                ),
            ));
        }
        at = data_end;
        index += 1;
    }
    if index == 0 {
        return Err(framing(
            12,
            "the file ends where the JSON chunk begins".into(),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn glb(chunks: &[(u32, &[u8])], declared: Option<u32>) -> Vec<u8> {
        let mut body = Vec::new();
        for (kind, data) in chunks {
            body.extend((data.len() as u32).to_le_bytes());
            body.extend(kind.to_le_bytes());
            body.extend(*data);
        }
        let length = declared.unwrap_or(12 + body.len() as u32);
        let mut out = b"glTF".to_vec();
        out.extend(2u32.to_le_bytes());
        out.extend(length.to_le_bytes());
        out.extend(body);
        out
    }

    fn problem(bytes: &[u8]) -> (usize, String) {
        match check(bytes) {
            Err(GltfError::Glb { at, problem }) => (at, problem),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn framing_errors_say_where_and_what() {
        let json: &[u8] = b"{}  ";
        assert!(check(&glb(&[(JSON, json)], None)).is_ok());
        assert!(check(&glb(&[(JSON, json), (BIN, &[0; 8])], None)).is_ok());
        assert!(check(&glb(&[(JSON, json), (BIN, &[0; 8]), (7, &[0; 4])], None)).is_ok());
        assert!(check(b"{\"asset\": {}}").is_ok());

        let good = glb(&[(JSON, json), (BIN, &[0; 8])], None);
        let (at, p) = problem(&good[..6]);
        assert_eq!(at, 6);
        assert!(p.contains("12-byte GLB header"), "{p}");
        // Truncated: the header still declares the whole length.
        let (at, p) = problem(&good[..good.len() - 4]);
        assert_eq!(at, 8);
        assert!(p.contains("the file ends first"), "{p}");
        let mut padded = good.clone();
        padded.extend([0; 4]);
        assert!(problem(&padded).1.contains("trailing bytes"));
        let short_header = glb(&[(JSON, json)], Some(4));
        assert!(problem(&short_header).1.contains("declares 4 bytes"));
        let mut v1 = good.clone();
        v1[4] = 1;
        assert!(problem(&v1).1.contains("version 1"));
        let (at, p) = problem(&glb(&[], None));
        assert_eq!(at, 12);
        assert!(p.contains("JSON chunk begins"), "{p}");
        assert!(problem(&glb(&[(BIN, json)], None)).1.contains("not JSON"));
        assert!(problem(&glb(&[(JSON, b"{} ")], None))
            .1
            .contains("not a multiple of 4"));
        assert!(problem(&glb(&[(JSON, json), (JSON, json)], None))
            .1
            .contains("a second JSON"));
        // A chunk longer than the file: its own header says so.
        let mut long = glb(&[(JSON, json)], None);
        long[12] = 64;
        let (at, p) = problem(&long);
        assert_eq!(at, 12);
        assert!(p.contains("declares 64 bytes from byte 20"), "{p}");
        let mut cut = glb(&[(JSON, json)], None);
        cut.extend([0; 4]);
        cut[8] = cut.len() as u8;
        let (at, p) = problem(&cut);
        assert_eq!(at, 24);
        assert!(p.contains("8-byte header of the second chunk"), "{p}");
    }
}
