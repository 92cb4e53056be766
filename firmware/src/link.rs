//! Frames over semihosting's console (`:tt`), which QEMU connects to its own standard input
//! and output: the one module that makes semihosting calls.

use crate::protocol::{refusal, ErrorCode, Refusal, CHECKSUM, MAGIC, MAX_PAYLOAD};
use cortex_m_semihosting::{debug, syscall};

pub struct Link {
    input: usize,
    output: usize,
    payload: [u8; MAX_PAYLOAD],
}

/// A frame received whole and checked.
pub struct Frame<'a> {
    pub kind: u8,
    pub payload: &'a [u8],
}

impl Link {
    pub fn open() -> Link {
        Link {
            input: open(b":tt\0", 0),
            output: open(b":tt\0", 4),
            payload: [0; MAX_PAYLOAD],
        }
    }

    /// The next frame. Bytes before a frame's marker are skipped, so that after a refused
    /// frame the link finds the next one.
    pub fn receive(&mut self) -> Result<Frame<'_>, Refusal> {
        let mut byte = [0];
        loop {
            self.read(&mut byte);
            if byte[0] == MAGIC {
                break;
            }
        }
        let mut header = [0; 3];
        self.read(&mut header);
        let length = usize::from(u16::from_le_bytes([header[1], header[2]]));
        if length > MAX_PAYLOAD {
            return Err(refusal(
                ErrorCode::Length,
                "the frame is longer than 512 bytes",
            ));
        }
        let mut trailer = [0; 4];
        let (input, payload) = (self.input, &mut self.payload[..length]);
        read(input, payload);
        read(input, &mut trailer);
        let mut digest = CHECKSUM.digest();
        digest.update(&header);
        digest.update(payload);
        if digest.finalize() != u32::from_le_bytes(trailer) {
            return Err(refusal(
                ErrorCode::Checksum,
                "the frame's checksum does not match",
            ));
        }
        Ok(Frame {
            kind: header[0],
            payload: &self.payload[..length],
        })
    }

    pub fn send(&mut self, kind: u8, parts: &[&[u8]]) {
        let length: usize = parts.iter().map(|part| part.len()).sum();
        let length = u16::try_from(length).unwrap_or(u16::MAX).to_le_bytes();
        let header = [kind, length[0], length[1]];
        let mut digest = CHECKSUM.digest();
        digest.update(&header);
        parts.iter().for_each(|part| digest.update(part));
        self.write(&[MAGIC]);
        self.write(&header);
        parts.iter().for_each(|part| self.write(part));
        self.write(&digest.finalize().to_le_bytes());
    }

    pub fn send_doubles(&mut self, kind: u8, values: &[f64]) {
        let mut bytes = [0; MAX_PAYLOAD];
        for (chunk, value) in bytes.chunks_exact_mut(8).zip(values) {
            chunk.copy_from_slice(&value.to_le_bytes());
        }
        self.send(kind, &[&bytes[..8 * values.len()]]);
    }

    pub fn refuse(&mut self, refusal: &Refusal) {
        let code = [refusal.code as u8];
        self.send(crate::protocol::ERROR, &[&code, refusal.message.as_bytes()]);
    }

    fn read(&mut self, buffer: &mut [u8]) {
        read(self.input, buffer);
    }

    fn write(&mut self, bytes: &[u8]) {
        let mut rest = bytes;
        while !rest.is_empty() {
            // SAFETY: SYS_WRITE reads `rest.len()` bytes from a live slice; it returns the
            // number of bytes not written.
            let left = unsafe { syscall!(WRITE, self.output, rest.as_ptr(), rest.len()) };
            rest = &rest[rest.len() - left.min(rest.len())..];
        }
    }
}

/// Fills `buffer`: SYS_READ may return fewer bytes than asked for. The host closing the link
/// (nothing read) ends the program.
fn read(input: usize, buffer: &mut [u8]) {
    let mut filled = 0;
    while filled < buffer.len() {
        let rest = &mut buffer[filled..];
        // SAFETY: SYS_READ writes at most `rest.len()` bytes into a live, exclusive slice;
        // it returns the number of bytes not read.
        let left = unsafe { syscall!(READ, input, rest.as_mut_ptr(), rest.len()) };
        if left >= rest.len() {
            debug::exit(debug::EXIT_SUCCESS);
        }
        filled += rest.len() - left;
    }
}

/// A semihosting file handle; `mode` 0 reads, 4 writes. `name` ends in a NUL.
fn open(name: &[u8], mode: usize) -> usize {
    // SAFETY: SYS_OPEN reads the NUL-terminated name, whose length without the NUL is the
    // third argument.
    unsafe { syscall!(OPEN, name.as_ptr(), mode, name.len() - 1) }
}
