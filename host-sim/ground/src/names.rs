//! Names the ground library writes into files: identifiers of emitted constants and names of
//! presets, validated with an error that says what is accepted.

/// Words that C or Rust reserve, refused as names of emitted constants.
const RESERVED: [&str; 89] = [
    "as",
    "async",
    "await",
    "break",
    "const",
    "continue",
    "crate",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "Self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "macro",
    "override",
    "priv",
    "typeof",
    "unsized",
    "virtual",
    "yield",
    "try",
    "gen",
    "auto",
    "case",
    "char",
    "default",
    "double",
    "float",
    "goto",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "short",
    "signed",
    "sizeof",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "bool",
    "alignas",
    "alignof",
    "constexpr",
    "nullptr",
    "static_assert",
    "thread_local",
    "_Alignas",
    "_Alignof",
    "_Atomic",
    "_Bool",
    "_Complex",
    "_Generic",
    "_Imaginary",
    "_Noreturn",
    "_Static_assert",
];

/// A value parser for a name that is an identifier in both C and Rust: an ASCII letter or `_`
/// first, then letters, digits and `_`, at most 63 characters, not a keyword of either language
/// and not `_` alone.
pub fn identifier(s: &str) -> Result<String, String> {
    let ok_first = s.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    let ok_rest = s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ok_first || !ok_rest || s == "_" || s.len() > 63 {
        return Err(format!(
            "`{s}` is not a C and Rust identifier (an ASCII letter or `_`, then letters, digits or `_`, at most 63 characters)"
        ));
    }
    if RESERVED.contains(&s) {
        return Err(format!("`{s}` is a keyword of C or Rust"));
    }
    Ok(s.to_string())
}

/// A value parser for a preset's name: 1 to 64 ASCII letters, digits, `-`, `_` or `.` (it is
/// written into file headers and figure labels).
pub fn label(s: &str) -> Result<String, String> {
    if s.is_empty() || s.len() > 64 || !s.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)) {
        return Err(format!("`{s}`: a name is 1 to 64 ASCII letters, digits, `-`, `_` or `.`"));
    }
    Ok(s.to_string())
}
