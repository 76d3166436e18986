//! The input tape: a JS value as flat arrays, written by `encodeTape` in
//! `src/wasm/tape.js` (with `JSON.stringify`'s rules) and read here into a [`Value`]:
//! one boundary crossing for an argument of any size, and no numbers printed or parsed.
//!
//! `ints` holds per value its code ([`Tape::NULL`] … [`Tape::OBJECT`], as on the
//! output tape), then for a string its length, for an array its length and the items,
//! for an object its member count and per member the key's length, then the value;
//! `nums` the numbers in order; `text` the strings and keys one after another. Lengths
//! are in UTF-16 units (JS string lengths). A tape that does not follow this is an
//! `Err`, never a panic.

use super::{Tape, Value, MAX_DEPTH};

/// Reads one value that must use up the whole tape.
#[cfg_attr(ship, optimize(size))]
pub fn from_tape(ints: &[u32], nums: &[f64], text: &str) -> Result<Value, String> {
    let mut r = Reader {
        ints,
        nums,
        text,
        ascii: text.is_ascii(),
        i: 0,
        n: 0,
        t: 0,
    };
    let v = r.value(0)?;
    if r.i != ints.len() || r.n != nums.len() || r.t != text.len() {
        return Err(CORRUPT.into());
    }
    Ok(v)
}

const CORRUPT: &str = "corrupt argument tape";

struct Reader<'a> {
    ints: &'a [u32],
    nums: &'a [f64],
    text: &'a str,
    /// All of `text` is ASCII: UTF-16 lengths are byte lengths.
    ascii: bool,
    i: usize,
    n: usize,
    /// Byte position in `text`.
    t: usize,
}

impl Reader<'_> {
    #[cfg_attr(ship, optimize(size))]
    fn int(&mut self) -> Result<u32, String> {
        let v = *self.ints.get(self.i).ok_or(CORRUPT)?;
        self.i += 1;
        Ok(v)
    }

    /// A length, which cannot exceed what is left of `ints` (every item takes at least
    /// its code there): no allocation is ever sized beyond the tape.
    #[cfg_attr(ship, optimize(size))]
    fn len(&mut self) -> Result<usize, String> {
        let len = self.int()? as usize;
        if len > self.ints.len() - self.i {
            return Err(CORRUPT.into());
        }
        Ok(len)
    }

    #[cfg_attr(ship, optimize(size))]
    fn string(&mut self) -> Result<String, String> {
        let units = self.int()? as usize;
        let rest = self.text.get(self.t..).ok_or(CORRUPT)?;
        let bytes = if self.ascii {
            units
        } else {
            let mut seen = 0;
            let mut end = 0;
            for c in rest.chars() {
                if seen >= units {
                    break;
                }
                seen += c.len_utf16();
                end += c.len_utf8();
            }
            if seen != units {
                return Err(CORRUPT.into());
            }
            end
        };
        let s = rest.get(..bytes).ok_or(CORRUPT)?;
        self.t += bytes;
        Ok(s.to_string())
    }

    #[cfg_attr(ship, optimize(size))]
    fn value(&mut self, depth: usize) -> Result<Value, String> {
        if depth > MAX_DEPTH {
            return Err(CORRUPT.into());
        }
        let code = self.int()?;
        Ok(match u8::try_from(code).map_err(|_| CORRUPT)? {
            Tape::NULL => Value::Null,
            Tape::TRUE => Value::Bool(true),
            Tape::FALSE => Value::Bool(false),
            Tape::NUMBER => {
                let x = *self.nums.get(self.n).ok_or(CORRUPT)?;
                self.n += 1;
                Value::Num(x)
            }
            Tape::STRING => Value::Str(self.string()?),
            Tape::ARRAY => {
                let len = self.len()?;
                let mut items = Vec::with_capacity(len);
                for _ in 0..len {
                    items.push(self.value(depth + 1)?);
                }
                Value::Arr(items)
            }
            Tape::OBJECT => {
                let len = self.len()?;
                let mut members = Vec::with_capacity(len);
                for _ in 0..len {
                    let key = self.string()?;
                    members.push((key, self.value(depth + 1)?));
                }
                Value::Obj(members)
            }
            _ => return Err(CORRUPT.into()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What `encodeTape` writes for `v` (the same layout, written here independently).
    fn encode(v: &Value, ints: &mut Vec<u32>, nums: &mut Vec<f64>, text: &mut String) {
        let s = |s: &str, ints: &mut Vec<u32>, text: &mut String| {
            ints.push(s.encode_utf16().count() as u32);
            text.push_str(s);
        };
        match v {
            Value::Null => ints.push(0),
            Value::Bool(true) => ints.push(1),
            Value::Bool(false) => ints.push(2),
            Value::Num(x) => {
                ints.push(3);
                nums.push(*x);
            }
            Value::Str(x) => {
                ints.push(4);
                s(x, ints, text);
            }
            Value::Arr(items) => {
                ints.push(5);
                ints.push(items.len() as u32);
                for x in items {
                    encode(x, ints, nums, text);
                }
            }
            Value::Obj(members) => {
                ints.push(6);
                ints.push(members.len() as u32);
                for (k, x) in members {
                    s(k, ints, text);
                    encode(x, ints, nums, text);
                }
            }
        }
    }

    fn round_trip(v: &Value) -> Result<Value, String> {
        let (mut ints, mut nums, mut text) = (Vec::new(), Vec::new(), String::new());
        encode(v, &mut ints, &mut nums, &mut text);
        from_tape(&ints, &nums, &text)
    }

    #[test]
    fn values_come_back_as_written() {
        let cases = [
            r#"null"#,
            r#"[true, false, -0.5, 1e300, "", "αβ 𝛼 ∠", {}]"#,
            r#"{"excluded": ["3", "P-7"], "survey": {"station_enh": [1, 2, 3]}, "k": null}"#,
            r#"{"a": {"b": {"c": [[["deep"]]]}}, "ascii": "plain", "ψ": "π"}"#,
        ];
        for c in cases {
            let v = crate::json::parse(c).unwrap();
            assert_eq!(round_trip(&v), Ok(v.clone()), "{c}");
        }
    }

    #[test]
    fn nesting_is_bounded() {
        let mut v = Value::Null;
        for _ in 0..MAX_DEPTH {
            v = Value::Arr(vec![v]);
        }
        assert!(round_trip(&v).is_ok());
        assert!(round_trip(&Value::Arr(vec![v])).is_err());
    }

    /// Short, truncated, overlong or garbled tapes are refused without a panic (and
    /// without allocating by a garbled length).
    #[test]
    fn malformed_tapes_are_errors() {
        let bad: [(&[u32], &[f64], &str); 9] = [
            (&[], &[], ""),
            (&[3], &[], ""),
            (&[4, 3], &[], "ab"),
            (&[4, 1], &[], "ab"),
            (&[5, 2, 0], &[], ""),
            (&[5, u32::MAX], &[], ""),
            (&[6, 1, 2, 0], &[], "é"),
            (&[9], &[], ""),
            (&[0, 0], &[], ""),
        ];
        for (ints, nums, text) in bad {
            assert!(from_tape(ints, nums, text).is_err(), "{ints:?} {text:?}");
        }
        // Every prefix of a good tape, and random words, never panic.
        let v = crate::json::parse(r#"{"x": [1, "yé", {"z": false}], "w": "𝛼"}"#).unwrap();
        let (mut ints, mut nums, mut text) = (Vec::new(), Vec::new(), String::new());
        encode(&v, &mut ints, &mut nums, &mut text);
        for k in 0..ints.len() {
            assert!(from_tape(&ints[..k], &nums, &text).is_err());
        }
        let mut rng = crate::synth::Rng::new(3);
        for _ in 0..20_000 {
            let words: Vec<u32> = (0..(rng.uniform() * 12.0) as usize)
                .map(|_| (rng.uniform() * 9.0) as u32)
                .collect();
            let _ = from_tape(&words, &[1.0, 2.0], "abcé");
        }
    }
}
