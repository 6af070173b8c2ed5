//! Strict reading of the CSV files host-sim reads (replay inputs, flight-test points, wind-tunnel
//! tables): a header checked against the file's [`Schema`], then rows with exactly the header's
//! number of fields. Nothing is dropped in silence: an unknown or repeated column is an error
//! naming it (unless the user lists it to ignore), a row with more or fewer fields than the
//! header is rejected with its physical line, and the usual mistakes of an export (`;` or tab
//! separators, units or capitals in the header, a gzip file) are named with what to do.
//!
//! The format: UTF-8 text, LF, CRLF or CR line endings, fields separated by `,`, no quoting,
//! `.` as the decimal mark; a line whose first non-blank character is `#` is a comment; blank
//! lines are skipped. Both are counted. `-` as the path reads standard input.

use crate::lines::{quote, split_fields, Line, PhysicalLines};
use std::collections::BTreeMap;
use std::io::{self, BufRead, Read};
use std::path::Path;

/// One column of a format.
pub struct Column {
    /// The name (the public API's: `rotor_speed_rad_s`, ...).
    pub name: &'static str,
    /// Other accepted names (documented in the command's help).
    pub aliases: &'static [&'static str],
    /// Must the header have it?
    pub required: bool,
}

/// The columns of a file format.
pub struct Schema {
    /// What the file is, for messages ("replay input").
    pub what: &'static str,
    pub columns: &'static [Column],
}

impl Schema {
    /// The names a header may use, `a, b, c`.
    fn names(&self) -> String {
        self.columns.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")
    }

    fn find(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.name == name || c.aliases.contains(&name))
    }
}

/// A checked header: where each of the schema's columns is, and the field count every row
/// must have.
#[derive(Debug)]
pub struct Header {
    /// Field index of each schema column (None: absent).
    at: Vec<Option<usize>>,
    /// Fields per row.
    pub fields: usize,
    /// Aliases the header used, as `alias → name`.
    pub aliases_used: Vec<String>,
}

impl Header {
    /// Field index of schema column `k`.
    pub fn get(&self, k: usize) -> Option<usize> {
        self.at.get(k).copied().flatten()
    }
}

pub use vrs_ground::rows::{BadRow, Reason};

/// Opens `path` (`-`: standard input), refusing compressed and UTF-16 files with a message
/// that says what they are.
pub fn open(path: &Path) -> Result<Box<dyn BufRead>, String> {
    let inner: Box<dyn Read> = if path == Path::new("-") {
        Box::new(io::stdin())
    } else {
        Box::new(std::fs::File::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?)
    };
    let mut r = io::BufReader::with_capacity(1 << 16, inner);
    let head = r.fill_buf().map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let name = display(path);
    let what = match head {
        [0x1f, 0x8b, ..] => Some(format!(
            "{name} is gzip-compressed: decompress it first (`gunzip -k {name}`, or `gunzip -c {name} | host-sim ... -`)"
        )),
        [b'P', b'K', 3, 4, ..] => Some(format!("{name} is a zip archive (a spreadsheet?): export it as CSV text")),
        [b'B', b'Z', b'h', ..] => Some(format!("{name} is bzip2-compressed: decompress it first (`bunzip2 -k {name}`)")),
        [0xfd, b'7', b'z', b'X', b'Z', ..] => Some(format!("{name} is xz-compressed: decompress it first (`unxz -k {name}`)")),
        [0xff, 0xfe, ..] | [0xfe, 0xff, ..] => {
            Some(format!("{name} is UTF-16 text: save it as UTF-8 (e.g. `iconv -f UTF-16 -t UTF-8 {name}`)"))
        }
        _ => None,
    };
    match what {
        Some(w) => Err(w),
        None => Ok(Box::new(r)),
    }
}

/// `path` as messages name it (`-` is standard input).
pub fn display(path: &Path) -> String {
    if path == Path::new("-") {
        "standard input".into()
    } else {
        path.display().to_string()
    }
}

/// Checks a header line against `schema`; `ignore` lists columns the user wants skipped.
pub fn parse_header(line: &str, schema: &Schema, ignore: &[String]) -> Result<Header, String> {
    let names: Vec<&str> = line.split(',').map(str::trim).collect();
    if names.len() == 1 {
        for (sep, what, fix) in [(';', "`;`", "sed -e 's/,/./g' -e 's/;/,/g'"), ('\t', "tabs", "tr '\\t' ','")] {
            if line.contains(sep) {
                return Err(format!(
                    "line 1 (header): fields separated by {what}; this format separates fields with `,` and \
                     writes numbers with `.` as the decimal mark (convert, e.g. `{fix} < IN > OUT`)"
                ));
            }
        }
    }
    let mut at = vec![None; schema.columns.len()];
    let mut aliases_used = Vec::new();
    let mut errors = Vec::new();
    let mut unknown = Vec::new();
    for (i, &n) in names.iter().enumerate() {
        if ignore.iter().any(|g| g == n) {
            continue;
        }
        let Some(k) = schema.find(n) else {
            unknown.push((i, n));
            continue;
        };
        if let Some(j) = at[k] {
            let first: &str = names[j];
            errors.push(if first == n {
                format!("column `{n}` appears twice (fields {} and {})", j + 1, i + 1)
            } else {
                format!("columns `{first}` (field {}) and `{n}` (field {}) are the same column", j + 1, i + 1)
            });
            continue;
        }
        at[k] = Some(i);
        if schema.columns[k].name != n {
            aliases_used.push(format!("{n} → {}", schema.columns[k].name));
        }
    }
    for (i, n) in unknown {
        let lower = n.to_ascii_lowercase();
        let stem = lower.split(['(', '[', ' ']).next().unwrap_or("").trim_end_matches('_');
        let hint = if n.is_empty() {
            " (an empty name: a trailing comma?)".to_string()
        } else if schema.find(&lower).is_some() {
            format!(" (names are lower case: `{lower}`)")
        } else if n.contains(['(', '[']) || n.contains(' ') {
            let near = schema.columns.iter().find(|c| c.name.starts_with(stem) && !stem.is_empty());
            format!(
                " (units belong in the name, not in brackets{})",
                near.map_or(String::new(), |c| format!(": `{}`", c.name))
            )
        } else {
            String::new()
        };
        errors.push(format!("unknown column `{}` (field {}){hint}", quote(n), i + 1));
    }
    for (k, c) in schema.columns.iter().enumerate() {
        if c.required && at[k].is_none() && !errors.iter().any(|e| e.contains(&format!("`{}`", c.name))) {
            errors.push(format!("required column `{}` missing", c.name));
        }
    }
    if !errors.is_empty() {
        return Err(format!(
            "line 1 (header): {}; the {} columns are {} (skip others with --ignore-columns NAME,...)",
            errors.join("; "),
            schema.what,
            schema.names()
        ));
    }
    Ok(Header { at, fields: names.len(), aliases_used })
}

/// One item of a table: a row with the header's field count, or a line rejected as it was read.
pub enum Item<'a> {
    Row(u64, &'a csv::StringRecord),
    Bad(BadRow),
}

/// A table being read: its header, then its rows one at a time.
pub struct Table<R> {
    lines: PhysicalLines<R>,
    pub header: Header,
    /// The physical line of the header.
    pub header_line: u64,
    rec: csv::StringRecord,
    pub blank_lines: u64,
    pub comment_lines: u64,
    /// Bytes of text read so far.
    pub bytes: u64,
}

fn is_comment(t: &str) -> bool {
    t.trim_start().starts_with('#')
}

impl<R: BufRead> Table<R> {
    /// Reads the header (after any comment and blank lines) of `inner` and checks it.
    pub fn new(inner: R, schema: &Schema, ignore: &[String]) -> Result<Table<R>, String> {
        let mut lines = PhysicalLines::new(inner);
        let (mut blank, mut comments) = (0, 0);
        let (header, header_line, bytes) = loop {
            match lines.next_line().map_err(|e| format!("cannot read: {e}"))? {
                None => return Err("empty file (no header line)".into()),
                Some(Line::Bad(n, why)) => return Err(format!("line {n} (header): {why}")),
                Some(Line::Text(_, t)) if t.trim().is_empty() => blank += 1,
                Some(Line::Text(_, t)) if is_comment(t) => comments += 1,
                Some(Line::Text(n, t)) => {
                    let header = parse_header(t, schema, ignore).map_err(|e| {
                        if n == 1 {
                            e
                        } else {
                            e.replacen("line 1", &format!("line {n}"), 1)
                        }
                    })?;
                    break (header, n, t.len() as u64 + 1);
                }
            }
        };
        Ok(Table {
            lines,
            header,
            header_line,
            rec: csv::StringRecord::new(),
            blank_lines: blank,
            comment_lines: comments,
            bytes,
        })
    }

    /// The next row or rejected line (None at the end).
    pub fn next_item(&mut self) -> io::Result<Option<Item<'_>>> {
        loop {
            let (line, text) = match self.lines.next_line()? {
                None => return Ok(None),
                Some(Line::Bad(n, why)) => {
                    let kind = if why.starts_with("line longer") { Reason::TooLong } else { Reason::NotText };
                    return Ok(Some(Item::Bad(BadRow::new(n, kind, why))));
                }
                Some(Line::Text(n, t)) => (n, t),
            };
            self.bytes += text.len() as u64 + 1;
            if text.trim().is_empty() {
                self.blank_lines += 1;
                continue;
            }
            if is_comment(text) {
                self.comment_lines += 1;
                continue;
            }
            split_fields(text, &mut self.rec);
            let (got, want) = (self.rec.len(), self.header.fields);
            if got != want {
                let hint = if got > want && text.contains(['"', '\'']) {
                    " (quoting is not part of this format)"
                } else if got > want {
                    " (decimal commas? numbers use `.`, fields `,`)"
                } else {
                    ""
                };
                let why = format!("{got} fields, the header has {want}{hint}");
                return Ok(Some(Item::Bad(BadRow::new(line, Reason::FieldCount, why))));
            }
            return Ok(Some(Item::Row(line, &self.rec)));
        }
    }
}

/// Rejected rows as the user sees them: the first `limit` listed as they come, then a count
/// by reason at the end ([`Rejections::finish`]).
pub struct Rejections {
    file: String,
    limit: u64,
    pub total: u64,
    pub by_reason: BTreeMap<Reason, u64>,
}

impl Rejections {
    pub fn new(file: &str, limit: u64) -> Rejections {
        Rejections { file: file.to_string(), limit, total: 0, by_reason: BTreeMap::new() }
    }

    /// Counts `b`; the line to print for it while under the limit.
    pub fn add(&mut self, b: &BadRow) -> Option<String> {
        self.total += 1;
        *self.by_reason.entry(b.kind).or_default() += 1;
        (self.total <= self.limit).then(|| format!("{}:{}: rejected: {}", self.file, b.line, b.reason))
    }

    /// The closing lines: how many were not listed, and the count by reason.
    pub fn finish(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.total > self.limit {
            out.push(format!(
                "{}: {} more rejected rows not listed (the first {} are; --list-rejected N lists more)",
                self.file,
                self.total - self.limit,
                self.limit
            ));
        }
        if self.total > 0 {
            out.push(format!("{}: {} rejected rows by reason: {}", self.file, self.total, self.counts()));
        }
        out
    }

    /// `3 field count, 1 not a number`.
    pub fn counts(&self) -> String {
        self.by_reason.iter().map(|(k, n)| format!("{n} {}", k.name())).collect::<Vec<_>>().join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const S: Schema = Schema {
        what: "test",
        columns: &[
            Column { name: "time_s", aliases: &[], required: true },
            Column { name: "vx_m_s", aliases: &[], required: true },
            Column { name: "rotor_speed_rad_s", aliases: &["rotor_rad_s"], required: false },
        ],
    };

    #[test]
    fn header_errors_name_the_column_and_say_what_to_do() {
        let e = |h: &str| parse_header(h, &S, &[]).unwrap_err();
        assert!(e("time_s;vx_m_s").contains("`;`"));
        assert!(e("time_s\tvx_m_s").contains("tabs"));
        assert!(e("Time_s,vx_m_s").contains("lower case: `time_s`"), "{}", e("Time_s,vx_m_s"));
        assert!(e("time_s,vx (m/s)").contains("units belong in the name"));
        assert!(e("time_s,vx_m_s,foo").contains("unknown column `foo` (field 3)"));
        assert!(e("time_s,vx_m_s,vx_m_s").contains("appears twice (fields 2 and 3)"));
        assert!(e("time_s,vx_m_s,rotor_rad_s,rotor_speed_rad_s").contains("are the same column"));
        assert!(e("time_s").contains("required column `vx_m_s` missing"));
        let h = parse_header("time_s,vx_m_s,foo,rotor_rad_s", &S, &["foo".into()]).unwrap();
        assert_eq!((h.get(0), h.get(1), h.get(2), h.fields), (Some(0), Some(1), Some(3), 4));
        assert_eq!(h.aliases_used, ["rotor_rad_s → rotor_speed_rad_s"]);
    }

    #[test]
    fn rows_must_have_the_header_field_count() {
        let text = "# a comment\ntime_s,vx_m_s\n1,2\n\n# another\n1,10,2\n3\n4,5\n";
        let mut t = Table::new(text.as_bytes(), &S, &[]).unwrap();
        let mut got = Vec::new();
        while let Some(i) = t.next_item().unwrap() {
            got.push(match i {
                Item::Row(n, r) => format!("{n} row {}", r.len()),
                Item::Bad(b) => format!("{} bad {:?}", b.line, b.kind),
            });
        }
        assert_eq!(got, ["3 row 2", "6 bad FieldCount", "7 bad FieldCount", "8 row 2"]);
        assert_eq!((t.blank_lines, t.comment_lines, t.header_line), (1, 2, 2));
    }
}
