//! ROS 2 CDR payloads: the 4-byte encapsulation header `00 01 00 00` (CDR, little endian)
//! followed by the little-endian CDR body written by `cdr-encoding` (alignment counted from
//! the end of the header, as in ROS 2).

use byteorder::LittleEndian;
use serde::{de::DeserializeOwned, Serialize};

/// Encapsulation header of a little-endian plain-CDR payload.
pub const ENCAPSULATION_CDR_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];
/// Encapsulation header of a big-endian plain-CDR payload.
const ENCAPSULATION_CDR_BE: [u8; 4] = [0x00, 0x00, 0x00, 0x00];

/// Why a CDR payload could not be encoded or decoded.
#[derive(Debug, thiserror::Error)]
pub enum CdrError {
    /// Fewer than 4 bytes: no encapsulation header.
    #[error("CDR payload of {0} bytes is too short for the 4-byte encapsulation header")]
    TooShort(usize),
    /// Header other than CDR little/big endian.
    #[error("unsupported CDR encapsulation {0:02x?} (expected 00 01 00 00)")]
    Encapsulation([u8; 4]),
    /// The body does not decode as this type (truncated, bad length, bad UTF-8, …).
    #[error("{ros_type}: malformed CDR body: {source}")]
    Body {
        ros_type: String,
        #[source]
        source: cdr_encoding::Error,
    },
    /// Bytes left over after the message: the type does not match the data.
    #[error("{ros_type}: {extra} bytes left after the message (wrong type?)")]
    Trailing { ros_type: String, extra: usize },
}

/// Encodes `value` as a CDR body without encapsulation header.
pub fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, CdrError> {
    cdr_encoding::to_vec::<T, LittleEndian>(value).map_err(|source| CdrError::Body {
        ros_type: std::any::type_name::<T>().to_string(),
        source,
    })
}

/// Decodes a CDR body without encapsulation header; errors on truncated or malformed bytes.
pub fn decode<T: DeserializeOwned>(body: &[u8]) -> Result<T, CdrError> {
    decode_body::<T, LittleEndian>(body)
}

fn decode_body<T: DeserializeOwned, BO: byteorder::ByteOrder>(body: &[u8]) -> Result<T, CdrError> {
    let ros_type = || std::any::type_name::<T>().to_string();
    let (value, used) =
        cdr_encoding::from_bytes::<T, BO>(body).map_err(|source| CdrError::Body {
            ros_type: ros_type(),
            source,
        })?;
    // CDR bodies may be padded to a multiple of 4 bytes; more is a type mismatch.
    let extra = body.len().saturating_sub(used);
    if extra > 3 {
        return Err(CdrError::Trailing {
            ros_type: ros_type(),
            extra,
        });
    }
    Ok(value)
}

/// Encodes `value` as a ROS 2 payload: `00 01 00 00` + little-endian CDR body.
pub fn encode_payload<T: Serialize>(value: &T) -> Result<Vec<u8>, CdrError> {
    let body = encode(value)?;
    let mut out = Vec::with_capacity(body.len() + 4);
    out.extend_from_slice(&ENCAPSULATION_CDR_LE);
    out.extend_from_slice(&body);
    Ok(out)
}

/// Decodes a ROS 2 payload (little- or big-endian plain CDR); never panics on bad bytes.
pub fn decode_payload<T: DeserializeOwned>(payload: &[u8]) -> Result<T, CdrError> {
    let (header, body) = payload
        .split_first_chunk::<4>()
        .ok_or(CdrError::TooShort(payload.len()))?;
    match *header {
        ENCAPSULATION_CDR_LE => decode_body::<T, LittleEndian>(body),
        ENCAPSULATION_CDR_BE => decode_body::<T, byteorder::BigEndian>(body),
        other => Err(CdrError::Encapsulation(other)),
    }
}
