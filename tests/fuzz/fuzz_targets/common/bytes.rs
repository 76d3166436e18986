//! Numbers from a fuzz input's bytes: NaN, infinities, huge and tiny values all reachable.

pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn u8(&mut self) -> u8 {
        let Some((&b, rest)) = self.0.split_first() else {
            return 0;
        };
        self.0 = rest;
        b
    }
    pub fn f64(&mut self) -> f64 {
        let kind = self.u8();
        match kind % 4 {
            // Small values around typical magnitudes.
            0 | 1 => (self.u8() as i8 as f64) * 0.05 + (self.u8() as f64) * 1e-4,
            2 => (self.u8() as i8 as f64) * 1e5,
            _ => {
                let mut b = [0u8; 8];
                for x in &mut b {
                    *x = self.u8();
                }
                f64::from_le_bytes(b)
            }
        }
    }
    pub fn p3(&mut self) -> [f64; 3] {
        [self.f64(), self.f64(), self.f64()]
    }
}
