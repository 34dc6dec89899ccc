//! Raw bytes read as numbers: every bit pattern of an f64 (NaN, infinities, subnormals,
//! 1e308) reaches the code under test, as a careless or hostile caller could send it.

pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn byte(&mut self) -> u8 {
        let (b, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        b
    }

    /// Any f64, but mostly ordinary magnitudes, so the search also goes deep into valid inputs.
    pub fn real(&mut self) -> f64 {
        match self.byte() % 4 {
            0 => {
                let mut b = [0u8; 8];
                b.iter_mut().for_each(|x| *x = self.byte());
                f64::from_le_bytes(b)
            }
            k => {
                let x = f64::from(i16::from_le_bytes([self.byte(), self.byte()])) / 1024.0;
                x * [1.0, 1.0, 100.0, 0.01][k as usize]
            }
        }
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}
