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
    encode_payload_append(value, out)
}

/// [`encode_payload`] appended to `out` (payloads back to back, as a batch of them); on an
/// error `out` is as it was.
pub fn encode_payload_append<T: Serialize>(value: &T, out: &mut Vec<u8>) -> Result<(), CdrError> {
    let start = out.len();
    out.extend_from_slice(&ENCAPSULATION_CDR_LE);
    cdr_encoding::to_writer::<T, LittleEndian, _>(&mut *out, value).map_err(|source| {
        out.truncate(start);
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

/// A little-endian CDR body read field by field (alignment counted from the start of the
/// body, as `cdr-encoding` counts), for the hand-written decoders of the message types a
/// replay reads at high rate ([`DecodeInto`]). Every read gives `None` on anything the serde
/// path might treat differently (short input, a string without its NUL, bad UTF-8, a bool
/// other than 0/1); the caller then decodes with serde, which gives the value or the error.
pub struct Reader<'a> {
    body: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub fn new(body: &'a [u8]) -> Reader<'a> {
        Reader { body, pos: 0 }
    }

    fn align(&mut self, n: usize) -> Option<()> {
        let pad = (n - self.pos % n) % n;
        self.take(pad).map(|_| ())
    }

    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let end = self.pos.checked_add(n)?;
        let b = self.body.get(self.pos..end)?;
        self.pos = end;
        Some(b)
    }

    fn array<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.align(N)?;
        self.take(N)?.try_into().ok()
    }

    pub fn u8(&mut self) -> Option<u8> {
        self.take(1)?.first().copied()
    }

    pub fn bool(&mut self) -> Option<bool> {
        match self.u8()? {
            0 => Some(false),
            1 => Some(true),
            _ => None,
        }
    }

    pub fn u32(&mut self) -> Option<u32> {
        self.array().map(u32::from_le_bytes)
    }

    pub fn i32(&mut self) -> Option<i32> {
        self.array().map(i32::from_le_bytes)
    }

    pub fn f32(&mut self) -> Option<f32> {
        self.array().map(f32::from_le_bytes)
    }

    pub fn f64(&mut self) -> Option<f64> {
        self.array().map(f64::from_le_bytes)
    }

    /// A sequence length that the rest of the body can hold at `min_size` bytes each.
    fn count(&mut self, min_size: usize) -> Option<usize> {
        let n = usize::try_from(self.u32()?).ok()?;
        let rest = self.body.len().saturating_sub(self.pos);
        (n.checked_mul(min_size)? <= rest).then_some(n)
    }

    /// A string into `out` (its buffer reused).
    pub fn string_into(&mut self, out: &mut String) -> Option<()> {
        let n = usize::try_from(self.u32()?).ok()?;
        let (nul, text) = self.take(n)?.split_last()?;
        if *nul != 0 {
            return None;
        }
        // The same text as before (a name, a frame) needs no copy and no UTF-8 check.
        if out.as_bytes() != text {
            out.clear();
            out.push_str(std::str::from_utf8(text).ok()?);
        }
        Some(())
    }

    /// A `string[]` into `out`, reusing its strings.
    pub fn strings_into(&mut self, out: &mut Vec<String>) -> Option<()> {
        let n = self.count(5)?;
        out.truncate(n);
        for i in 0..n {
            match out.get_mut(i) {
                Some(s) => self.string_into(s)?,
                None => {
                    let mut s = String::new();
                    self.string_into(&mut s)?;
                    out.push(s);
                }
            }
        }
        Some(())
    }

    /// A `float64[]` into `out` (its buffer reused).
    pub fn f64s_into(&mut self, out: &mut Vec<f64>) -> Option<()> {
        let n = self.count(8)?;
        out.clear();
        if n > 0 {
            self.align(8)?;
            let bytes = self.take(n.checked_mul(8)?)?;
            out.extend(
                bytes
                    .chunks_exact(8)
                    .filter_map(|c| c.try_into().ok().map(f64::from_le_bytes)),
            );
        }
        (out.len() == n).then_some(())
    }

    /// A `uint8[]` into `out` (its buffer reused).
    pub fn u8s_into(&mut self, out: &mut Vec<u8>) -> Option<()> {
        let n = self.count(1)?;
        out.clear();
        out.extend_from_slice(self.take(n)?);
        Some(())
    }

    /// The end of the message: at most the 3 bytes of padding [`decode`] allows.
    fn finish(&self) -> Option<()> {
        (self.body.len().saturating_sub(self.pos) <= 3).then_some(())
    }
}

/// A message type with a hand-written decoder of its little-endian CDR body into an existing
/// value (reusing its strings and arrays), giving what [`decode`] gives wherever it succeeds.
pub trait DecodeInto: DeserializeOwned {
    /// Reads the body into `out`; `None` (with `out` partly written) defers to serde.
    fn read_into(r: &mut Reader<'_>, out: &mut Self) -> Option<()>;
}

/// The hand-written decoder alone on a ROS 2 payload: `None` where it defers to serde
/// (big endian, anything unusual or malformed; `out` is then partly written).
pub fn read_payload_into<T: DecodeInto>(payload: &[u8], out: &mut T) -> Option<()> {
    let body = payload.strip_prefix(&ENCAPSULATION_CDR_LE)?;
    let mut r = Reader::new(body);
    T::read_into(&mut r, out)?;
    r.finish()
}

/// [`decode_payload`] into `out`, without allocating once `out` has held a message as large
/// (the hand-written decoder, [`DecodeInto`]); what it does not take, serde decodes, so the
/// value and every error are [`decode_payload`]'s. On an error `out` holds no message.
pub fn decode_payload_into<T: DecodeInto>(payload: &[u8], out: &mut T) -> Result<(), CdrError> {
    if read_payload_into(payload, out).is_some() {
        return Ok(());
    }
    *out = decode_payload::<T>(payload)?;
    Ok(())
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

    /// Payloads appended back to back after an odd number of bytes are each the payload
    /// encoded alone (their alignment counts from their own body, not from the buffer).
    #[test]
    fn appended_payloads_are_each_the_payload_alone() {
        let mut buf = vec![0xCD; 5];
        let mut want = buf.clone();
        for n in [1usize, 2, 5] {
            let m = WheelState {
                header: Header::at(7, "odd"),
                name: (0..n).map(|i| "x".repeat(i + 2)).collect(),
                radius_m: vec![0.125; n],
                ..WheelState::default()
            };
            encode_payload_append(&m, &mut buf).unwrap();
            want.extend(encode_payload(&m).unwrap());
        }
        assert_eq!(buf, want);
    }
}
