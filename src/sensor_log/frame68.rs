//! The binary "68" protocol of RION / Jewell-type dual-axis inclinometers.
//!
//! A frame: `68`, a length byte (the bytes after `68`, this one and the checksum
//! included), an address, a command, the data, and a checksum: the low byte of the sum
//! of the bytes from the length byte to the last data byte. The reply to "read X and Y"
//! (command `04`, sent as `68 04 00 04 08`) has command `84` and nine data bytes: X, Y
//! and a third value (temperature or heading, by model), each three bytes of BCD with
//! the sign in the high nibble of the first (1 = negative) and five digits, the decimal
//! point placed by the model: `SXXX.XX` (2 decimals) or `SXX.XXX` (3). Worked example:
//! `68 0D 00 84 10 00 07 10 00 25 00 31 10 1E` → X = −0.07°, Y = −0.25° (2 decimals).

/// Command byte of the reply that carries X and Y.
pub const READ_XY_REPLY: u8 = 0x84;

/// One frame found in the bytes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub address: u8,
    pub command: u8,
    /// X and Y, degrees, for a read-X-and-Y reply; `None` for any other frame.
    pub values: Option<[f64; 2]>,
}

/// Why bytes were not a 68-protocol frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame68Error {
    Checksum {
        expected: u8,
        found: u8,
    },
    Truncated {
        missing: usize,
    },
    NotBcd,
    /// Bytes before (or between) frames that do not start one.
    Garbage {
        bytes: usize,
    },
}

/// A signed BCD triplet, `decimals` digits after the point; `None` if a digit is above 9.
pub fn bcd_value(b: [u8; 3], decimals: u8) -> Option<f64> {
    let sign = match b[0] >> 4 {
        0 => 1.0,
        1 => -1.0,
        _ => return None,
    };
    let nibbles = [b[0] & 0xF, b[1] >> 4, b[1] & 0xF, b[2] >> 4, b[2] & 0xF];
    if nibbles.iter().any(|&d| d > 9) {
        return None;
    }
    let digits = nibbles.iter().fold(0u32, |acc, &d| acc * 10 + u32::from(d));
    Some(sign * f64::from(digits) / 10f64.powi(i32::from(decimals)))
}

/// Every frame in `bytes` (a line of a hex dump may hold several), and what was wrong
/// with the bytes that were not one.
pub fn decode_frames(bytes: &[u8], decimals: u8) -> (Vec<Frame>, Vec<Frame68Error>) {
    let mut frames = Vec::new();
    let mut errors = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        let Some(start) = bytes[at..].iter().position(|&b| b == 0x68).map(|k| at + k) else {
            errors.push(Frame68Error::Garbage {
                bytes: bytes.len() - at,
            });
            break;
        };
        if start > at {
            errors.push(Frame68Error::Garbage { bytes: start - at });
        }
        let Some(&len) = bytes.get(start + 1) else {
            errors.push(Frame68Error::Truncated { missing: 1 });
            break;
        };
        let len = usize::from(len);
        // The shortest frame: length, address, command, checksum.
        if len < 4 {
            errors.push(Frame68Error::Garbage { bytes: 2 });
            at = start + 2;
            continue;
        }
        let end = start + 1 + len;
        let Some(frame) = bytes.get(start + 1..end) else {
            errors.push(Frame68Error::Truncated {
                missing: end - bytes.len(),
            });
            break;
        };
        at = end;
        let (body, cs) = frame.split_at(len - 1);
        let sum = body.iter().fold(0u8, |s, &b| s.wrapping_add(b));
        if sum != cs[0] {
            errors.push(Frame68Error::Checksum {
                expected: sum,
                found: cs[0],
            });
            continue;
        }
        let (address, command, data) = (body[1], body[2], &body[3..]);
        let values = if command == READ_XY_REPLY && data.len() >= 6 {
            let x = bcd_value([data[0], data[1], data[2]], decimals);
            let y = bcd_value([data[3], data[4], data[5]], decimals);
            match (x, y) {
                (Some(x), Some(y)) => Some([x, y]),
                _ => {
                    errors.push(Frame68Error::NotBcd);
                    continue;
                }
            }
        } else {
            None
        };
        frames.push(Frame {
            address,
            command,
            values,
        });
    }
    (frames, errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_manuals_worked_example() {
        let bytes = [
            0x68, 0x0D, 0x00, 0x84, 0x10, 0x00, 0x07, 0x10, 0x00, 0x25, 0x00, 0x31, 0x10, 0x1E,
        ];
        let (f, e) = decode_frames(&bytes, 2);
        assert!(e.is_empty());
        assert_eq!(f[0].values, Some([-0.07, -0.25]));
        // The same bytes in a SXX.XXX model.
        assert_eq!(decode_frames(&bytes, 3).0[0].values, Some([-0.007, -0.025]));
        // The third value is the model's (31.10 here), not read.
        assert_eq!(bcd_value([0x00, 0x31, 0x10], 2), Some(31.1));
    }

    #[test]
    fn requests_garbage_and_bad_frames() {
        let (f, e) = decode_frames(&[0x68, 0x04, 0x00, 0x04, 0x08], 2);
        assert_eq!((f.len(), f[0].values, e.len()), (1, None, 0));
        let (f, e) = decode_frames(&[0xFF, 0x00, 0x68, 0x04, 0x00, 0x04, 0x08], 2);
        assert_eq!((f.len(), e), (1, vec![Frame68Error::Garbage { bytes: 2 }]));
        let (_, e) = decode_frames(&[0x68, 0x0D, 0x00, 0x84, 0x10], 2);
        assert_eq!(e, vec![Frame68Error::Truncated { missing: 9 }]);
        let bad = [
            0x68, 0x0D, 0x00, 0x84, 0x1A, 0x00, 0x07, 0x10, 0x00, 0x25, 0x00, 0x31, 0x10, 0x28,
        ];
        assert_eq!(decode_frames(&bad, 2).1, vec![Frame68Error::NotBcd]);
        assert_eq!(bcd_value([0x20, 0, 0], 2), None);
    }
}
