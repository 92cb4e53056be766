//! FMU state: a copy of an instance (`fmi2GetFMUstate`) and its byte form
//! (`fmi2SerializeFMUstate`).
//!
//! Byte layout, all integers little-endian:
//! `MAGIC (8) | format version u32 | GUID length u32 | GUID | payload length u64 | payload |
//! CRC-32 u32 of everything before it`. The payload is the snapshot in postcard's encoding.
//! The GUID makes a state from another model or another interface version a clear refusal;
//! the CRC catches corruption before any field is read; every length is checked against the
//! bytes actually there, so nothing is read out of bounds.

use super::lifecycle::Lifecycle;
use super::model::Model;
use serde::{Deserialize, Serialize};
use std::any::Any;

const MAGIC: &[u8; 8] = b"SMCFMUST";
const FORMAT_VERSION: u32 = 1;

/// Everything needed to continue a run exactly as it would have gone on.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct Snapshot<M> {
    pub lifecycle: Lifecycle,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub model: M,
}

/// What an `fmi2FMUstate` points to: a snapshot of some model, typed at run time so that a
/// state handed to the wrong model is refused rather than misread.
pub struct FmuState {
    model_identifier: &'static str,
    snapshot: Box<dyn Any>,
}

impl FmuState {
    pub fn new<M: Model>(snapshot: Snapshot<M>) -> Self {
        FmuState {
            model_identifier: M::MODEL_IDENTIFIER,
            snapshot: Box::new(snapshot),
        }
    }

    pub fn snapshot<M: Model>(&self) -> Option<&Snapshot<M>> {
        self.snapshot.downcast_ref()
    }

    pub fn model_identifier(&self) -> &str {
        self.model_identifier
    }
}

pub fn encode<M: Model>(snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let payload = postcard::to_allocvec(snapshot).map_err(|e| e.to_string())?;
    let guid = M::GUID.as_bytes();
    let mut bytes = Vec::with_capacity(8 + 4 + 4 + guid.len() + 8 + payload.len() + 4);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    bytes.extend_from_slice(guid);
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&payload);
    let crc = crc32fast::hash(&bytes);
    bytes.extend_from_slice(&crc.to_le_bytes());
    Ok(bytes)
}

fn take<'a>(bytes: &mut &'a [u8], count: usize, what: &str) -> Result<&'a [u8], String> {
    let (head, tail) = bytes.split_at_checked(count).ok_or_else(|| {
        format!(
            "it is truncated: {what} needs {count} bytes, {} remain",
            bytes.len()
        )
    })?;
    *bytes = tail;
    Ok(head)
}

fn take_u32(bytes: &mut &[u8], what: &str) -> Result<u32, String> {
    let field = take(bytes, 4, what)?;
    Ok(u32::from_le_bytes(field.try_into().map_err(|_| "length")?))
}

pub fn decode<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    if bytes.is_empty() {
        return Err("it is empty".into());
    }
    let mut rest = bytes;
    if take(&mut rest, MAGIC.len(), "the header")? != MAGIC {
        return Err("it is not an FMU state of this library (wrong magic bytes)".into());
    }
    let version = take_u32(&mut rest, "the format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "it has format version {version}; this binary reads version {FORMAT_VERSION}"
        ));
    }
    let (body, crc) = bytes
        .split_last_chunk::<4>()
        .ok_or("it is truncated: no checksum")?;
    if crc32fast::hash(body) != u32::from_le_bytes(*crc) {
        return Err("its checksum does not match: it is corrupted or truncated".into());
    }
    let mut rest = &body[MAGIC.len() + 4..];
    let guid_length = take_u32(&mut rest, "the GUID length")? as usize;
    let guid = take(&mut rest, guid_length, "the GUID")?;
    if guid != M::GUID.as_bytes() {
        return Err(format!(
            "it was saved by the model with GUID {}, not by {} ({})",
            String::from_utf8_lossy(guid),
            M::MODEL_IDENTIFIER,
            M::GUID
        ));
    }
    let length_field = take(&mut rest, 8, "the payload length")?;
    let payload_length = u64::from_le_bytes(length_field.try_into().map_err(|_| "length")?);
    if payload_length != rest.len() as u64 {
        return Err(format!(
            "its payload length {payload_length} does not match the {} bytes present",
            rest.len()
        ));
    }
    let (snapshot, unread) =
        postcard::take_from_bytes::<Snapshot<M>>(rest).map_err(|e| format!("its payload: {e}"))?;
    if !unread.is_empty() {
        return Err(format!("{} bytes after the payload", unread.len()));
    }
    Ok(snapshot)
}
