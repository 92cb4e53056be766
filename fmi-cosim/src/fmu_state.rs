//! FMU state: a copy of an instance (`fmi2GetFMUstate`, `fmi3GetFMUState`), its byte form
//! (`fmi2SerializeFMUstate`, `fmi3SerializeFMUState`), and the checks a decoded one passes
//! before it can be restored.
//!
//! Byte layout, all integers little-endian:
//! `MAGIC (8) | format version u32 | token length u32 | token | payload length u64 | payload |
//! CRC-32 u32 of everything before it`. The payload is the snapshot in postcard's encoding.
//! The token (the FMI 2.0 GUID or the FMI 3.0 instantiationToken) makes a state from another
//! model, another interface version or the other standard a clear refusal; the CRC catches
//! corruption before any field is read; every length is checked against the bytes actually
//! there, so nothing is read out of bounds.

use crate::model::Model;
use crate::parameters;
use crate::sample_clock::Sampling;
use crate::standard::{InterfaceType, Phase};
use crate::variables::{Causality, Variable, VariableValue};
use serde::{Deserialize, Serialize};
use std::any::Any;

const MAGIC: &[u8; 8] = b"SMCFMUST";
const FORMAT_VERSION: u32 = 1;

/// Everything needed to continue a run exactly as it would have gone on.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct Snapshot<M> {
    pub interface: InterfaceType,
    pub phase: Phase,
    pub time: f64,
    /// Model Exchange: the instant of the last event, before which time cannot be set.
    pub event_time: f64,
    /// Model Exchange of a sampled-data model: the samples taken so far.
    pub sampling: Option<Sampling<M>>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub model: M,
}

/// What an FMU state handle points to: a snapshot of some model through some standard, typed
/// at run time so that a state handed to the wrong instance is refused rather than misread.
pub struct FmuState {
    model_identifier: &'static str,
    /// The token of the model and standard that took it.
    token: &'static str,
    snapshot: Box<dyn Any>,
}

impl FmuState {
    pub fn new<M: Model>(token: &'static str, snapshot: Snapshot<M>) -> Self {
        FmuState {
            model_identifier: M::MODEL_IDENTIFIER,
            token,
            snapshot: Box::new(snapshot),
        }
    }

    /// The snapshot, if this state was taken by an instance with this token.
    pub fn snapshot<M: Model>(&self, token: &str) -> Option<&Snapshot<M>> {
        if self.token == token {
            self.snapshot.downcast_ref()
        } else {
            None
        }
    }

    pub fn model_identifier(&self) -> &str {
        self.model_identifier
    }

    pub fn token(&self) -> &str {
        self.token
    }
}

/// The byte form of a snapshot taken by the instance with this token.
pub fn encode<M: Model>(token: &str, snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let payload = postcard::to_allocvec(snapshot).map_err(|e| e.to_string())?;
    Ok(frame(token, &payload))
}

/// `payload` in the frame described above: what [`encode`] writes around a snapshot, public
/// so that the fuzz targets forge payloads inside frames this very code makes.
pub fn frame(token: &str, payload: &[u8]) -> Vec<u8> {
    let token_bytes = token.as_bytes();
    let mut bytes = Vec::with_capacity(8 + 4 + 4 + token_bytes.len() + 8 + payload.len() + 4);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(token_bytes.len() as u32).to_le_bytes());
    bytes.extend_from_slice(token_bytes);
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(payload);
    let crc = crc32fast::hash(&bytes);
    bytes.extend_from_slice(&crc.to_le_bytes());
    bytes
}

/// The payload of a frame, unchecked beyond its bounds: for the fuzz targets, which alter a
/// real state's payload and frame it again.
pub fn payload(bytes: &[u8]) -> Option<&[u8]> {
    let token_length = u32::from_le_bytes(bytes.get(12..16)?.try_into().ok()?) as usize;
    let start = 16 + token_length + 8;
    bytes.get(start..bytes.len().checked_sub(4)?)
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

/// The snapshot in `bytes`, if they are a whole, uncorrupted state saved by the instance
/// with this token.
pub fn decode<M: Model>(token: &str, bytes: &[u8]) -> Result<Snapshot<M>, String> {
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
    let token_length = take_u32(&mut rest, "the token length")? as usize;
    let saved_by = take(&mut rest, token_length, "the token")?;
    if saved_by != token.as_bytes() {
        return Err(format!(
            "it was saved by another model, interface version or standard (token {}), not \
             by {} ({token})",
            String::from_utf8_lossy(saved_by),
            M::MODEL_IDENTIFIER,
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

/// Why a decoded snapshot could not have been produced by this model, if it could not.
pub fn snapshot_problem<M: Model>(snapshot: &Snapshot<M>) -> Option<String> {
    if snapshot.phase == Phase::Fatal {
        return Some("it was taken in state Fatal".into());
    }
    let model_exchange_phase =
        matches!(snapshot.phase, Phase::EventMode | Phase::ContinuousTimeMode);
    let co_simulation_phase = snapshot.phase == Phase::StepMode;
    if (snapshot.interface == InterfaceType::CoSimulation && model_exchange_phase)
        || (snapshot.interface == InterfaceType::ModelExchange && co_simulation_phase)
    {
        return Some(format!(
            "its state {:?} is not one of {}'s",
            snapshot.phase,
            snapshot.interface.name()
        ));
    }
    let times_finite = snapshot.time.is_finite()
        && snapshot.event_time.is_finite()
        && snapshot.start_time.is_finite()
        && snapshot.stop_time.is_none_or(f64::is_finite);
    if !times_finite {
        return Some("its time is not finite".into());
    }
    // what could have been set must be admissible; outputs are recomputed on restore
    let model = &snapshot.model;
    let settable = |causality| !matches!(causality, Causality::Output | Causality::Local);
    for &v in M::Integer::ALL {
        let info = v.info();
        if settable(info.causality) {
            if let Some(problem) = model.integer_value(v).refusal(info) {
                return Some(problem);
            }
        }
    }
    for &v in M::Real::ALL {
        let info = v.info();
        if settable(info.causality) {
            if let Some(problem) = model.real_value(v).refusal(info) {
                return Some(problem);
            }
        }
    }
    if let Err(problem) = model.check_states() {
        return Some(problem);
    }
    if let Some(sampling) = &snapshot.sampling {
        if let Some(problem) = sampling.problem() {
            return Some(problem);
        }
    }
    let initialized = !matches!(
        snapshot.phase,
        Phase::Instantiated | Phase::InitializationMode
    );
    if initialized {
        return parameters::problem(&snapshot.model);
    }
    None
}
