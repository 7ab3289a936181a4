//! Checkpoint file format and atomic writing.
//!
//! Layout (little-endian): magic `LUNARCK1` (8 bytes), format version u32, payload length
//! u64, checksum u64 (FNV-1a over the payload's 8-byte words, then its tail bytes), payload.
//! The payload is a sequence of length-prefixed fields written by [`Writer`]. Files are
//! written to `NAME.tmp`, flushed and fsynced, then renamed over `NAME`, so a crash leaves
//! either the old or the new checkpoint, never a torn one.

use crate::error::RlError;
use crate::rng::RngState;
use std::io::Write;
use std::path::Path;

const MAGIC: &[u8; 8] = b"LUNARCK1";
/// Version of the payload layout.
pub const FORMAT_VERSION: u32 = 1;
const HEADER: usize = 8 + 4 + 8 + 8;

/// FNV-1a over 8-byte little-endian words, then the remaining bytes.
pub fn checksum(data: &[u8]) -> u64 {
    const PRIME: u64 = 0x0000_0100_0000_01B3;
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    let mut chunks = data.chunks_exact(8);
    for c in &mut chunks {
        h = (h ^ u64::from_le_bytes(c.try_into().unwrap())).wrapping_mul(PRIME);
    }
    for &b in chunks.remainder() {
        h = (h ^ b as u64).wrapping_mul(PRIME);
    }
    h
}

/// Appends fields to a payload.
#[derive(Debug, Default)]
pub struct Writer {
    /// The payload so far.
    pub buf: Vec<u8>,
}

impl Writer {
    /// u64 field.
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// f64 field (bit pattern).
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    /// Optional f64 field: a presence flag (u64), then the value (0 when absent).
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.u64(x.is_some() as u64);
        self.f64(x.unwrap_or(0.0));
    }
    /// f32 field (bit pattern).
    pub fn f32(&mut self, x: f32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// Length-prefixed bytes.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
    /// Length-prefixed f32 slice.
    pub fn f32s(&mut self, xs: &[f32]) {
        self.u64(xs.len() as u64);
        self.buf.reserve(xs.len() * 4);
        for x in xs {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }
    /// Length-prefixed u32 slice.
    pub fn u32s(&mut self, xs: &[u32]) {
        self.u64(xs.len() as u64);
        for x in xs {
            self.buf.extend_from_slice(&x.to_le_bytes());
        }
    }
    /// A generator state.
    pub fn rng(&mut self, s: &RngState) {
        self.buf.extend_from_slice(&s.seed);
        self.u64(s.stream);
        self.buf.extend_from_slice(&s.word_pos.to_le_bytes());
    }
}

/// Reads fields back; every read checks bounds and reports a reason on failure.
#[derive(Debug)]
pub struct Reader<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    /// Reader over a payload.
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, at: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.data.len() - self.at < n {
            return Err(format!("truncated payload at byte {}", self.at));
        }
        let s = &self.data[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    /// u64 field.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    /// f64 field.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// Optional f64 field (see `Writer::opt_f64`).
    pub fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        let some = self.u64()? != 0;
        let v = self.f64()?;
        Ok(some.then_some(v))
    }
    /// f32 field.
    pub fn f32(&mut self) -> Result<f32, String> {
        Ok(f32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    /// Length-prefixed bytes.
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u64()? as usize;
        self.take(n)
    }
    fn len_of(&mut self, expected: usize) -> Result<(), String> {
        let n = self.u64()? as usize;
        if n != expected {
            return Err(format!(
                "array of {n} values where {expected} were expected"
            ));
        }
        Ok(())
    }
    /// Length-prefixed f32 slice of exactly `out.len()` values.
    pub fn f32s_into(&mut self, out: &mut [f32]) -> Result<(), String> {
        self.len_of(out.len())?;
        let b = self.take(out.len() * 4)?;
        for (x, c) in out.iter_mut().zip(b.chunks_exact(4)) {
            *x = f32::from_le_bytes(c.try_into().unwrap());
        }
        Ok(())
    }
    /// Length-prefixed u32 slice of exactly `out.len()` values.
    pub fn u32s_into(&mut self, out: &mut [u32]) -> Result<(), String> {
        self.len_of(out.len())?;
        let b = self.take(out.len() * 4)?;
        for (x, c) in out.iter_mut().zip(b.chunks_exact(4)) {
            *x = u32::from_le_bytes(c.try_into().unwrap());
        }
        Ok(())
    }
    /// Length-prefixed f32 vector of any length.
    pub fn f32_vec(&mut self) -> Result<Vec<f32>, String> {
        let n = self.u64()? as usize;
        let b = self.take(n.checked_mul(4).ok_or("bad length")?)?;
        Ok(b.chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect())
    }
    /// A generator state.
    pub fn rng(&mut self) -> Result<RngState, String> {
        let seed: [u8; 32] = self.take(32)?.try_into().unwrap();
        let stream = self.u64()?;
        let word_pos = u128::from_le_bytes(self.take(16)?.try_into().unwrap());
        Ok(RngState {
            seed,
            stream,
            word_pos,
        })
    }
    /// True when everything was read.
    pub fn finished(&self) -> bool {
        self.at == self.data.len()
    }
}

/// Write `data` to `path` atomically (temp file + fsync + rename).
pub fn write_atomic(path: &Path, data: &[u8]) -> Result<(), RlError> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    {
        let mut f = std::fs::File::create(&tmp).map_err(|e| RlError::io(&tmp, e))?;
        f.write_all(data).map_err(|e| RlError::io(&tmp, e))?;
        f.sync_all().map_err(|e| RlError::io(&tmp, e))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| RlError::io(path, e))
}

/// Frame `payload` (header + checksum) and write it atomically to `path`.
pub fn save_file(path: &Path, payload: &[u8]) -> Result<(), RlError> {
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&checksum(payload).to_le_bytes());
    out.extend_from_slice(payload);
    write_atomic(path, &out)
}

/// Read `path`, check magic, version, length and checksum; return the payload.
pub fn load_file(path: &Path) -> Result<Vec<u8>, RlError> {
    if !path.exists() {
        return Err(RlError::MissingCheckpoint(path.display().to_string()));
    }
    let data = std::fs::read(path).map_err(|e| RlError::io(path, e))?;
    let corrupt = |reason: String| RlError::CorruptCheckpoint {
        path: path.display().to_string(),
        reason,
    };
    if data.len() < HEADER || &data[..8] != MAGIC {
        return Err(corrupt("not a lunar-rl checkpoint (bad magic)".into()));
    }
    let version = u32::from_le_bytes(data[8..12].try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(corrupt(format!(
            "format version {version}, this build reads {FORMAT_VERSION}"
        )));
    }
    let len = u64::from_le_bytes(data[12..20].try_into().unwrap()) as usize;
    let sum = u64::from_le_bytes(data[20..28].try_into().unwrap());
    if data.len() - HEADER != len {
        return Err(corrupt(format!(
            "payload is {} bytes, header says {len}",
            data.len() - HEADER
        )));
    }
    let mut data = data;
    let payload = data.split_off(HEADER);
    if checksum(&payload) != sum {
        return Err(corrupt("checksum mismatch".into()));
    }
    Ok(payload)
}
