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
    let mut out = Vec::new();
    encode_payload_into(value, &mut out)?;
    Ok(out)
}

/// [`encode_payload`] into `out` (cleared first), so a caller that keeps `out` encodes
/// without allocating once it has grown to the largest message. The body's alignment counts
/// from the end of the header, as the serializer counts its own bytes.
pub fn encode_payload_into<T: Serialize>(value: &T, out: &mut Vec<u8>) -> Result<(), CdrError> {
    out.clear();
    out.extend_from_slice(&ENCAPSULATION_CDR_LE);
    cdr_encoding::to_writer::<T, LittleEndian, _>(&mut *out, value).map_err(|source| {
        CdrError::Body {
            ros_type: std::any::type_name::<T>().to_string(),
            source,
        }
    })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msgs::{Header, WheelState};

    /// The reused-buffer encoder gives the header + the body `cdr-encoding` writes alone
    /// (alignment counted from the body, not the buffer), whatever the buffer held before.
    #[test]
    fn encoding_into_a_reused_buffer_is_header_plus_body() {
        let mut buf = vec![0xAB; 1000];
        for n in [0usize, 1, 3, 6, 13] {
            let m = WheelState {
                header: Header::at(123_456_789, "base_link"),
                name: (0..n).map(|i| "w".repeat(i + 1)).collect(),
                radius_m: vec![0.15; n],
                width_m: vec![0.2; n],
                angular_velocity_rad_s: vec![0.7; n],
                motor_current_a: vec![1.0; n],
                duty_cycle: vec![50.0; n],
                actuator_status: vec![1; n],
            };
            encode_payload_into(&m, &mut buf).unwrap();
            let mut want = ENCAPSULATION_CDR_LE.to_vec();
            want.extend(encode(&m).unwrap());
            assert_eq!(buf, want, "{n} wheels");
            assert_eq!(decode_payload::<WheelState>(&buf).unwrap(), m);
        }
    }
}
