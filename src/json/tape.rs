//! The tape: a JSON value as flat arrays for the JS boundary (written by
//! [`super::Writer`], rebuilt by `src/wasm/tape.js`).

use crate::fnv::FnvMap;

/// A JSON value as flat arrays, rebuilt into the same JS value by `www`'s decoder
/// (`src/wasm/tape.js`) without formatting or parsing numbers: `ops` holds one code per
/// value ([`Tape::NULL`] …), `nums` the numbers, `ints` array and object lengths, key
/// indices and string lengths (UTF-16 units), `text` the strings one after another;
/// object keys are interned in `keys` (joined, lengths in `key_lens`).
#[derive(Debug, Clone, PartialEq)]
pub struct Tape {
    pub ops: Vec<u8>,
    pub nums: Vec<f64>,
    pub ints: Vec<u32>,
    pub text: String,
    pub keys: String,
    pub key_lens: Vec<u32>,
    key_ids: FnvMap<String, usize>,
    /// Byte range of each interned key in `keys`.
    key_spans: Vec<(usize, usize)>,
    key_cache: [Option<(usize, usize, u32)>; KEY_CACHE],
}

/// Slots of the member-name cache.
const KEY_CACHE: usize = 64;

impl Default for Tape {
    #[cfg_attr(ship, optimize(size))]
    fn default() -> Self {
        Tape {
            ops: Vec::new(),
            nums: Vec::new(),
            ints: Vec::new(),
            text: String::new(),
            keys: String::new(),
            key_lens: Vec::new(),
            key_ids: FnvMap::default(),
            key_spans: Vec::new(),
            key_cache: [None; KEY_CACHE],
        }
    }
}

impl Tape {
    pub const NULL: u8 = 0;
    pub const TRUE: u8 = 1;
    pub const FALSE: u8 = 2;
    pub const NUMBER: u8 = 3;
    pub const STRING: u8 = 4;
    /// Followed in `ints` by the length, then the items.
    pub const ARRAY: u8 = 5;
    /// Followed in `ints` by the member count, then per member its key index in `ints`
    /// and its value.
    pub const OBJECT: u8 = 6;
    /// A `Float64Array`: its length in `ints`, its values (NaN where none) in `nums`.
    pub const FLOATS: u8 = 7;
    /// As [`Tape::ARRAY`], for a long list of records the decoder builds on demand (a
    /// list with `length`, `at(i)`, `slice`, `map`, `forEach`, `filter`, `some`,
    /// iteration and `toJSON`), so that a page showing 100 of them does not build all.
    pub const ROWS: u8 = 8;

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn utf16_len(s: &str) -> u32 {
        if s.is_ascii() {
            s.len() as u32
        } else {
            s.encode_utf16().count() as u32
        }
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn key(&mut self, key: &str) -> u32 {
        // Member names are mostly literals: a direct-mapped cache on the address (the
        // bytes are compared too, so a reused address cannot give a wrong key).
        let slot = (key.as_ptr() as usize >> 3) % KEY_CACHE;
        if let Some((ptr, len, id)) = self.key_cache[slot] {
            if ptr == key.as_ptr() as usize && len == key.len() && self.key_text(id) == Some(key) {
                return id;
            }
        }
        let id = self.intern(key);
        self.key_cache[slot] = Some((key.as_ptr() as usize, key.len(), id));
        id
    }

    /// The text of interned key `id`.
    #[cfg_attr(ship, optimize(size))]
    fn key_text(&self, id: u32) -> Option<&str> {
        let (start, end) = *self.key_spans.get(id as usize)?;
        self.keys.get(start..end)
    }

    #[cfg_attr(ship, optimize(size))]
    fn intern(&mut self, key: &str) -> u32 {
        let (id, added) = crate::fnv::slot_of(&mut self.key_ids, key, self.key_lens.len());
        if added {
            self.key_spans
                .push((self.keys.len(), self.keys.len() + key.len()));
            self.keys.push_str(key);
            self.key_lens.push(Self::utf16_len(key));
        }
        id as u32
    }
}
