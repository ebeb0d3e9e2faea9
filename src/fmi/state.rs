//! Serialized FMU states (docs/fmi.md §7).
//!
//! ```text
//!   b"SPHBFMU2" | u16 version | u16 guid length | guid | u64 payload length
//!   | u64 FNV-1a hash of the payload | payload = postcard(Core)
//! ```
//!
//! postcard stores every f64 bit for bit, so a restored state continues bitwise identically.
//! The GUID rejects states saved by another build of the model; the hash rejects corrupted
//! buffers (a flipped bit in a float would otherwise decode to a different but plausible
//! state). Everything is checked before anything is applied.

use super::instance::Core;

/// Magic bytes of a serialized state.
pub const MAGIC: &[u8; 8] = b"SPHBFMU2";
/// Format version.
pub const VERSION: u16 = 3;

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Serialize a core with the given GUID.
pub fn serialize(core: &Core, guid: &str) -> Result<Vec<u8>, String> {
    let payload = postcard::to_stdvec(core).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    let g = guid.as_bytes();
    let mut out = Vec::with_capacity(8 + 2 + 2 + g.len() + 16 + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(g.len() as u16).to_le_bytes());
    out.extend_from_slice(g);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// Deserialize, checking magic, version, GUID, length and hash.
pub fn deserialize(bytes: &[u8], guid: &str) -> Result<Core, String> {
    let bad = |what: &str| Err(format!("serialized FMU state refused: {what}"));
    let mut r = bytes;
    let mut take = |n: usize| -> Option<&[u8]> {
        if r.len() < n {
            return None;
        }
        let (a, b) = r.split_at(n);
        r = b;
        Some(a)
    };
    if take(8) != Some(MAGIC.as_slice()) {
        return bad("not an SphBlast FMU state (magic bytes differ)");
    }
    let Some(v) = take(2) else { return bad("truncated") };
    let v = u16::from_le_bytes([v[0], v[1]]);
    if v != VERSION {
        return bad(&format!("format version {v}, this build reads version {VERSION}"));
    }
    let Some(gl) = take(2) else { return bad("truncated") };
    let gl = u16::from_le_bytes([gl[0], gl[1]]) as usize;
    let Some(g) = take(gl) else { return bad("truncated") };
    if g != guid.as_bytes() {
        return bad(&format!("saved by a model with GUID {}, this is {guid}", String::from_utf8_lossy(g)));
    }
    let Some(n) = take(8) else { return bad("truncated") };
    let n = u64::from_le_bytes(n.try_into().expect("8 bytes"));
    let Some(h) = take(8) else { return bad("truncated") };
    let h = u64::from_le_bytes(h.try_into().expect("8 bytes"));
    if r.len() as u64 != n {
        return bad(&format!("payload has {} bytes, the header says {n}", r.len()));
    }
    if fnv1a64(r) != h {
        return bad("payload hash mismatch (corrupted buffer)");
    }
    postcard::from_bytes::<Core>(r).map_err(|e| format!("serialized FMU state refused: cannot decode the payload: {e}"))
}
