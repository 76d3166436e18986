//! FNV-1a hashing for the tool's own short keys (pose ids, JSON member names): faster
//! than std's SipHash, whose protection against adversarial keys the user's own data
//! does not need (measured: ~1 % of a 100,000-pose report, ~15 % of writing a result).

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// The FNV-1a hasher.
#[derive(Default)]
pub struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 {
            0xcbf2_9ce4_8422_2325
        } else {
            self.0
        };
        for b in bytes {
            h = (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3);
        }
        self.0 = h;
    }
}

/// A `HashMap` hashed with [`Fnv`].
pub type FnvMap<K, V> = HashMap<K, V, BuildHasherDefault<Fnv>>;

/// Insertion-ordered grouping by string key: `index` maps a key to its slot in the
/// caller's vector of groups. The slot of `key`, adding it as slot `len` when new:
/// `(slot, added)`. (The tool keeps one map type, `String → usize`, for all its string
/// keys: every other key or value type would be another copy of the hash table's code
/// in the wasm.)
pub fn slot_of(index: &mut FnvMap<String, usize>, key: &str, len: usize) -> (usize, bool) {
    if let Some(slot) = index.get(key) {
        return (*slot, false);
    }
    index.insert(key.to_string(), len);
    (len, true)
}

/// An empty [`FnvMap`] with room for `n` entries.
pub fn map_with_capacity<K, V>(n: usize) -> FnvMap<K, V> {
    HashMap::with_capacity_and_hasher(n, BuildHasherDefault::default())
}
