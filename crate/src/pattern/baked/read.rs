//! Reading untrusted bytes: little-endian numbers and arrays whose lengths are checked
//! against the bytes that remain before anything is allocated, every failure an error that
//! names the byte where it happened.

use glam::DVec2;

use crate::error::Error;

/// A refusal of the bytes at `offset`.
pub(super) fn bad(offset: usize, reason: String) -> Error {
    Error::BadPatternBytes { offset, reason }
}

/// A cursor over the bytes.
pub(super) struct Reader<'a> {
    bytes: &'a [u8],
    /// Where the next read starts.
    pub at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Reader<'a> {
        Reader { bytes, at: 0 }
    }

    /// How many bytes are left.
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }

    /// The next `len` bytes; `what` names them if the bytes end first.
    pub fn take(&mut self, len: usize, what: &str) -> Result<&'a [u8], Error> {
        if len > self.remaining() {
            return Err(bad(
                self.at,
                format!(
                    "the bytes end in {what}: {len} bytes are needed, {} remain",
                    self.remaining()
                ),
            ));
        }
        let taken = &self.bytes[self.at..self.at + len];
        self.at += len;
        Ok(taken)
    }

    pub fn u32(&mut self, what: &str) -> Result<u32, Error> {
        let b = self.take(4, what)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    pub fn u64(&mut self, what: &str) -> Result<u64, Error> {
        Ok(u64::from_le_bytes(eight(self.take(8, what)?)))
    }

    pub fn f64(&mut self, what: &str) -> Result<f64, Error> {
        Ok(f64::from_le_bytes(eight(self.take(8, what)?)))
    }

    /// A count of items of `size` bytes each (at least; `size` > 0) that must fit in what
    /// remains after it, so that no count can ask for more memory than the bytes justify.
    pub fn count(&mut self, what: &str, size: usize) -> Result<usize, Error> {
        let at = self.at;
        let n = self.u32(&format!("the number of {what}"))? as usize;
        let needed = n as u64 * size as u64;
        if needed > self.remaining() as u64 {
            return Err(bad(
                at,
                format!(
                    "{n} {what} need at least {needed} bytes, {} remain",
                    self.remaining()
                ),
            ));
        }
        Ok(n)
    }

    /// `n` little-endian `u32`s.
    pub fn u32s(&mut self, n: usize, what: &str) -> Result<impl Iterator<Item = u32> + 'a, Error> {
        let b = self.take(n.saturating_mul(4), what)?;
        Ok(b.chunks_exact(4).map(|c| u32_at(c, 0)))
    }

    /// `n` points, each two little-endian `f64`s (x, y).
    pub fn points(
        &mut self,
        n: usize,
        what: &str,
    ) -> Result<impl Iterator<Item = DVec2> + 'a, Error> {
        let b = self.take(n.saturating_mul(16), what)?;
        Ok(b.chunks_exact(16).map(|c| {
            DVec2::new(
                f64::from_le_bytes(eight(&c[..8])),
                f64::from_le_bytes(eight(&c[8..])),
            )
        }))
    }
}

/// The `k`-th little-endian `u32` of `b`.
pub(super) fn u32_at(b: &[u8], k: usize) -> u32 {
    u32::from_le_bytes([b[4 * k], b[4 * k + 1], b[4 * k + 2], b[4 * k + 3]])
}

fn eight(b: &[u8]) -> [u8; 8] {
    [b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]
}
