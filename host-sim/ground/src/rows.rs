//! A row of a file or a sample of an array that was not processed, and why: what every reader
//! of the ground library and host-sim reports, with its line (or element) and a reason that
//! names the field and its accepted range.

use serde::Serialize;

/// Why a row was rejected, for counting by reason.
#[derive(Serialize, Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Reason {
    /// More or fewer fields than the header.
    FieldCount,
    /// An empty field where a value is needed.
    EmptyField,
    /// A field that does not parse as a number.
    NotANumber,
    /// NaN, an infinity, or beyond single precision.
    NotFinite,
    /// A number outside the accepted range.
    OutOfRange,
    /// A time that does not follow the previous good row.
    Time,
    /// A text value outside its accepted set.
    BadValue,
    /// Not UTF-8 text.
    NotText,
    /// A line longer than the readers accept.
    TooLong,
}

impl Reason {
    /// The reason as the summaries count it.
    pub fn name(self) -> &'static str {
        match self {
            Reason::FieldCount => "field count",
            Reason::EmptyField => "empty field",
            Reason::NotANumber => "not a number",
            Reason::NotFinite => "not finite",
            Reason::OutOfRange => "out of range",
            Reason::Time => "time",
            Reason::BadValue => "bad value",
            Reason::NotText => "not UTF-8 text",
            Reason::TooLong => "too long",
        }
    }
}

/// One rejected row: its physical line, the reason's kind and the message.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct BadRow {
    /// Its physical line (an array's element: its index plus 2, as if the header were line 1).
    pub line: u64,
    pub kind: Reason,
    pub reason: String,
}

impl BadRow {
    pub fn new(line: u64, kind: Reason, reason: impl Into<String>) -> BadRow {
        BadRow { line, kind, reason: reason.into() }
    }
}
