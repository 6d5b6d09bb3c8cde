//! Line and word splitting shared by the text readers (ASCII STL, ASCII PLY, OFF): `\n` or
//! `\r\n` line ends, white-space separated words, numbers parsed with Rust's exact
//! (correctly rounded) float parser.

/// The lines of a text, with their 1-based numbers and byte offsets.
pub(crate) struct Lines<'a> {
    rest: &'a [u8],
    line: u32,
    offset: usize,
}

impl<'a> Lines<'a> {
    pub(crate) fn new(bytes: &'a [u8]) -> Lines<'a> {
        Lines {
            rest: bytes,
            line: 0,
            offset: 0,
        }
    }

    /// The number of the line returned last (0 before the first).
    pub(crate) fn line(&self) -> u32 {
        self.line
    }

    /// Byte offset of the start of what has not been returned yet.
    pub(crate) fn offset(&self) -> usize {
        self.offset
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = (u32, &'a [u8]);

    fn next(&mut self) -> Option<(u32, &'a [u8])> {
        if self.rest.is_empty() {
            return None;
        }
        let end = self.rest.iter().position(|&b| b == b'\n');
        let (raw, used) = match end {
            Some(i) => (&self.rest[..i], i + 1),
            None => (self.rest, self.rest.len()),
        };
        self.rest = &self.rest[used..];
        self.offset += used;
        self.line = self.line.saturating_add(1);
        Some((self.line, raw.strip_suffix(b"\r").unwrap_or(raw)))
    }
}

/// The white-space separated words of a line.
pub(crate) fn words(line: &[u8]) -> impl Iterator<Item = &[u8]> {
    line.split(|b| b.is_ascii_whitespace())
        .filter(|w| !w.is_empty())
}

/// `word` as a float, or a message naming it.
pub(crate) fn float(word: &[u8], what: &str) -> Result<f64, String> {
    std::str::from_utf8(word)
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .ok_or_else(|| format!("bad number {:?} in {what}", shown(word)))
}

/// `word` as an integer, or a message naming it.
pub(crate) fn integer(word: &[u8], what: &str) -> Result<i64, String> {
    std::str::from_utf8(word)
        .ok()
        .and_then(|s| s.parse::<i64>().ok())
        .ok_or_else(|| format!("bad integer {:?} in {what}", shown(word)))
}

/// A word for a message: lossy UTF-8, at most 40 characters.
pub(crate) fn shown(word: &[u8]) -> String {
    String::from_utf8_lossy(word).chars().take(40).collect()
}
