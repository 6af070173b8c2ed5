//! Physical lines of a text file, whatever the line ending (LF, CRLF or a lone CR), numbered
//! from 1 as an editor numbers them, in bounded memory. The replay format has no
//! quoting: a line is one record, its fields split at commas, so a stray `"` spoils only its
//! own line.

use std::io::{self, BufRead};

/// Longest line kept, bytes; a longer line is reported as such (its bytes are skipped, not
/// stored).
pub const MAX_LINE_BYTES: usize = 64 * 1024;

/// Longest part of a bad line quoted in an error message, characters.
pub const QUOTE_CHARS: usize = 80;

/// One physical line.
pub enum Line<'a> {
    /// Line number and its text.
    Text(u64, &'a str),
    /// Line number of a line that is not UTF-8 or is longer than [`MAX_LINE_BYTES`], and why.
    Bad(u64, String),
}

/// The lines of `inner`, one at a time (the buffer is reused).
pub struct PhysicalLines<R> {
    inner: R,
    line: u64,
    buf: Vec<u8>,
}

impl<R: BufRead> PhysicalLines<R> {
    pub fn new(inner: R) -> PhysicalLines<R> {
        PhysicalLines { inner, line: 0, buf: Vec::new() }
    }

    /// The next line (None at the end of the input).
    pub fn next_line(&mut self) -> io::Result<Option<Line<'_>>> {
        self.buf.clear();
        let (mut any, mut too_long) = (false, false);
        loop {
            let chunk = self.inner.fill_buf()?;
            if chunk.is_empty() {
                if !any {
                    return Ok(None);
                }
                break;
            }
            any = true;
            let end = chunk.iter().position(|&b| b == b'\n' || b == b'\r');
            let take = end.unwrap_or(chunk.len());
            if self.buf.len() + take <= MAX_LINE_BYTES {
                self.buf.extend_from_slice(&chunk[..take]);
            } else {
                too_long = true;
            }
            let Some(i) = end else {
                let n = chunk.len();
                self.inner.consume(n);
                continue;
            };
            let cr = chunk[i] == b'\r';
            self.inner.consume(i + 1);
            if cr && self.inner.fill_buf()?.first() == Some(&b'\n') {
                self.inner.consume(1);
            }
            break;
        }
        self.line += 1;
        if too_long {
            return Ok(Some(Line::Bad(self.line, format!("line longer than {MAX_LINE_BYTES} bytes"))));
        }
        match std::str::from_utf8(&self.buf) {
            // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first line's text.
            Ok(s) if self.line == 1 => Ok(Some(Line::Text(self.line, s.strip_prefix('\u{feff}').unwrap_or(s)))),
            Ok(s) => Ok(Some(Line::Text(self.line, s))),
            Err(_) => Ok(Some(Line::Bad(self.line, "not UTF-8 text".into()))),
        }
    }
}

/// `s` cut to [`QUOTE_CHARS`] characters for a message (with "…" when cut).
pub fn quote(s: &str) -> String {
    let mut out: String = s.chars().take(QUOTE_CHARS).collect();
    if s.chars().nth(QUOTE_CHARS).is_some() {
        out.push('…');
    }
    out
}

/// Fills `rec` with the comma-separated fields of `line`.
pub fn split_fields(line: &str, rec: &mut csv::StringRecord) {
    rec.clear();
    for f in line.split(',') {
        rec.push_field(f);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(text: &[u8]) -> Vec<(u64, String)> {
        let mut p = PhysicalLines::new(io::BufReader::with_capacity(3, text));
        let mut out = Vec::new();
        while let Some(l) = p.next_line().unwrap() {
            out.push(match l {
                Line::Text(n, s) => (n, s.to_string()),
                Line::Bad(n, why) => (n, format!("BAD {why}")),
            });
        }
        out
    }

    /// LF, CRLF (also split across the 3-byte buffer), lone CR, blank lines and a last line
    /// without an ending all give the physical line numbers an editor shows.
    #[test]
    fn line_endings_and_numbers() {
        let want: Vec<(u64, String)> =
            [(1, "a,b"), (2, ""), (3, "c"), (4, "d,e"), (5, "f")].iter().map(|(n, s)| (*n, s.to_string())).collect();
        assert_eq!(lines(b"a,b\n\nc\nd,e\nf"), want);
        assert_eq!(lines(b"a,b\r\n\r\nc\r\nd,e\r\nf\r\n"), want);
        assert_eq!(lines(b"a,b\r\rc\rd,e\rf"), want);
        assert_eq!(lines(b"a,b\n\r\nc\rd,e\r\nf\n"), want);
        assert!(lines(b"").is_empty());
        assert_eq!(lines(b"\xff\n"), vec![(1, "BAD not UTF-8 text".to_string())]);
        assert_eq!(lines(b"\xef\xbb\xbftime_s\n1"), vec![(1, "time_s".to_string()), (2, "1".to_string())]);
    }

    #[test]
    fn a_long_line_is_reported_not_kept() {
        let mut text = vec![b'x'; MAX_LINE_BYTES + 10];
        text.extend_from_slice(b"\nok\n");
        let l = lines(&text);
        assert_eq!(l[0], (1, format!("BAD line longer than {MAX_LINE_BYTES} bytes")));
        assert_eq!(l[1], (2, "ok".to_string()));
    }
}
