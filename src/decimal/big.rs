//! The big integers of the float reader's exact comparisons: just what they need
//! (from digits, multiply by a small number or a power of ten, add a small number,
//! shift left, compare).

/// An unsigned big integer, 32-bit limbs, least significant first, no high zero limbs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Big(Vec<u32>);

impl Big {
    #[cfg_attr(ship, optimize(size))]
    pub(super) fn from_u64(v: u64) -> Big {
        let mut b = Big(vec![v as u32, (v >> 32) as u32]);
        b.trim();
        b
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn from_digits(digits: impl Iterator<Item = u8>) -> Big {
        let mut b = Big(Vec::new());
        let (mut v, mut n) = (0u32, 0u32);
        for d in digits {
            v = v * 10 + d as u32;
            n += 1;
            if n == 9 {
                b.mul_small(1_000_000_000);
                b.add_small(v);
                (v, n) = (0, 0);
            }
        }
        b.mul_small(10u32.pow(n));
        b.add_small(v);
        b
    }

    #[cfg_attr(ship, optimize(size))]
    fn trim(&mut self) {
        while self.0.last() == Some(&0) {
            self.0.pop();
        }
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn mul_small(&mut self, k: u32) {
        self.mul_u64(k as u64);
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn mul_u64(&mut self, k: u64) {
        let mut carry = 0u128;
        for limb in &mut self.0 {
            let v = *limb as u128 * k as u128 + carry;
            *limb = v as u32;
            carry = v >> 32;
        }
        while carry > 0 {
            self.0.push(carry as u32);
            carry >>= 32;
        }
        self.trim();
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn add_small(&mut self, k: u32) {
        let mut carry = k as u64;
        for limb in &mut self.0 {
            if carry == 0 {
                return;
            }
            let v = *limb as u64 + carry;
            *limb = v as u32;
            carry = v >> 32;
        }
        if carry > 0 {
            self.0.push(carry as u32);
        }
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn mul_pow10(&mut self, mut n: u32) {
        while n >= 9 {
            self.mul_small(1_000_000_000);
            n -= 9;
        }
        self.mul_small(10u32.pow(n));
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn shl(&mut self, bits: u32) {
        if self.0.is_empty() {
            return;
        }
        let limbs = (bits / 32) as usize;
        let bits = bits % 32;
        if bits > 0 {
            let mut carry = 0u32;
            for limb in &mut self.0 {
                let v = (*limb as u64) << bits | carry as u64;
                *limb = v as u32;
                carry = (v >> 32) as u32;
            }
            if carry > 0 {
                self.0.push(carry);
            }
        }
        self.0.splice(0..0, std::iter::repeat_n(0, limbs));
    }

    #[cfg_attr(ship, optimize(size))]
    pub(super) fn cmp(&self, other: &Big) -> std::cmp::Ordering {
        self.0
            .len()
            .cmp(&other.0.len())
            .then_with(|| self.0.iter().rev().cmp(other.0.iter().rev()))
    }
}
