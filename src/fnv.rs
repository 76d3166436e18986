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

/// FNV-1a of `bytes`.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h = Fnv(0);
    h.write(bytes);
    h.finish()
}

/// For each id in order, whether it is the first with its text (`false` for a repeat of
/// an earlier one). An open-addressing set of indices of its own (FNV-1a, linear
/// probing, at most half full): linear time like a hash map, and neither hashbrown's
/// code for one more key type in the wasm nor an allocation per id.
pub fn first_occurrences(ids: &[&str]) -> Vec<bool> {
    let cap = (2 * ids.len()).max(2).next_power_of_two();
    let mask = cap - 1;
    // The index of the first id seen at each slot; usize::MAX where empty.
    let mut slots = vec![usize::MAX; cap];
    let mut first = Vec::with_capacity(ids.len());
    for (i, id) in ids.iter().enumerate() {
        let mut h = fnv1a(id.as_bytes()) as usize & mask;
        loop {
            match slots[h] {
                usize::MAX => {
                    slots[h] = i;
                    first.push(true);
                    break;
                }
                j if ids[j] == *id => {
                    first.push(false);
                    break;
                }
                _ => h = (h + 1) & mask,
            }
        }
    }
    first
}

#[cfg(test)]
mod tests {
    use super::first_occurrences;
    use std::collections::HashSet;

    /// Against std's `HashSet`: ids with many repeats, the empty id, and more ids than
    /// a small table would hold (the table grows with the input).
    #[test]
    fn first_occurrences_match_a_hash_set() {
        let ids: Vec<String> = (0..5000u64)
            .map(|i| match i % 7 {
                0 => String::new(),
                1 | 2 => format!("P{}", (i * 2_654_435_761) % 97),
                _ => format!("{i}"),
            })
            .collect();
        let refs: Vec<&str> = ids.iter().map(String::as_str).collect();
        let mut seen = HashSet::new();
        let want: Vec<bool> = refs.iter().map(|id| seen.insert(*id)).collect();
        assert_eq!(first_occurrences(&refs), want);
        assert_eq!(first_occurrences(&[]), Vec::<bool>::new());
        assert_eq!(
            first_occurrences(&["a", "a", "b", "a"]),
            [true, false, true, false]
        );
    }
}
