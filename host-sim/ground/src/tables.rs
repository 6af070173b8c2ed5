//! The boundary tables on the ground: computed for a rotor, a model preset and an operating
//! envelope (or a C_T range) as firmware compiles them in ([`vrs_monitor::BoundaryTables`]),
//! written as a Rust or C constant with a provenance header (the command that rewrites the
//! file, rotor, preset, envelope, C_T range, generator, CRC-32) and each group of words
//! annotated with the values it holds, and read back from such a file. The CRC-32 is computed
//! here with the `crc` crate over the words' little-endian bytes and checked against the
//! crate's own ([`vrs_monitor::BoundaryTables::checksum`]) before anything is written, so the
//! two implementations vouch for each other.

use crate::presets::{ModelPreset, RotorPreset};
use std::fmt::Write as _;
use vrs_monitor::monitor::boundaries::REGION_WORDS;
use vrs_monitor::stability::boundary::ETA_UNIT;
use vrs_monitor::support::limits::{CT_MAX, CT_MIN};
use vrs_monitor::{
    BoundaryTables, MonitorConfig, OperatingRange, Rotor, RvmConstants, BOUNDARY_NODES, CT_NODES, TABLE_WORDS,
};

/// The language of an emitted constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// A `pub static` of `vrs_monitor::BoundaryTables`.
    Rust,
    /// A `const VrsBoundaryTables` initialiser for the C ABI (`ffi/include/vrs_monitor.h`),
    /// linkable from C and C++.
    C,
}

impl Language {
    /// `rust` or `c`.
    pub fn name(self) -> &'static str {
        match self {
            Language::Rust => "rust",
            Language::C => "c",
        }
    }

    /// The language `rust` or `c` names.
    pub fn parse(s: &str) -> Result<Language, String> {
        match s {
            "rust" => Ok(Language::Rust),
            "c" => Ok(Language::C),
            other => Err(format!("language `{other}`: accepted rust or c")),
        }
    }
}

/// What the tables span: an operating envelope (its C_T range, [`MonitorConfig::ct_range`]), or
/// a C_T range given as such.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Span {
    /// The envelope a monitor's configuration holds.
    Envelope(OperatingRange),
    /// A C_T range, LO < HI inside the model's.
    CtRange(f32, f32),
}

impl Span {
    /// The C_T range of this span for `rotor`.
    pub fn ct_range(&self, rotor: &RotorPreset) -> (f32, f32) {
        match *self {
            Span::Envelope(e) => {
                MonitorConfig { operating: e, ..rotor.monitor_config(RvmConstants::CALIBRATED) }.ct_range()
            }
            Span::CtRange(lo, hi) => (lo, hi),
        }
    }

    /// How the range was chosen, for file headers and messages.
    pub fn describe(&self, rotor: &RotorPreset) -> String {
        match self {
            Span::CtRange(..) => "given".into(),
            Span::Envelope(e) => format!(
                "from the envelope: mass {}..{} kg, density {}..{} kg/m3, load factor {}..{}, rotor speed {}..{} x {} rad/s",
                e.mass_kg.0,
                e.mass_kg.1,
                e.density_kg_m3.0,
                e.density_kg_m3.1,
                e.load_factor.0,
                e.load_factor.1,
                e.rotor_speed_fraction.0,
                e.rotor_speed_fraction.1,
                rotor.rotor.rotor_speed_rad_s
            ),
        }
    }
}

/// The envelope with `mass_kg`, `density_kg_m3`, `load_factor`, `rotor_speed_fraction` given
/// where they are, else `rotor`'s ([`RotorPreset::operating`]); each pair LO ≤ HI inside the
/// monitor's input ranges (checked by the monitor's configuration).
pub fn envelope(
    rotor: &RotorPreset,
    mass_kg: Option<(f32, f32)>,
    density_kg_m3: Option<(f32, f32)>,
    load_factor: Option<(f32, f32)>,
    rotor_speed_fraction: Option<(f32, f32)>,
) -> OperatingRange {
    let d = rotor.operating();
    OperatingRange {
        mass_kg: mass_kg.unwrap_or(d.mass_kg),
        density_kg_m3: density_kg_m3.unwrap_or(d.density_kg_m3),
        load_factor: load_factor.unwrap_or(d.load_factor),
        rotor_speed_fraction: rotor_speed_fraction.unwrap_or(d.rotor_speed_fraction),
    }
}

/// What the tables are made for: the rotor and preset (their specs as the user gave them, for
/// the command in the header) and the span.
#[derive(Clone, Debug)]
pub struct Request {
    /// `dauphin`, `castles-gray` or a rotor file, as given.
    pub rotor_spec: String,
    /// `paper`, `calibrated` or a preset file, as given.
    pub preset_spec: String,
    /// The rotor it names.
    pub rotor: RotorPreset,
    /// The preset it names.
    pub preset: ModelPreset,
    /// The span.
    pub span: Span,
}

impl Request {
    /// The rotor and preset `rotor_spec` and `preset_spec` name, over `span` (None: the rotor's
    /// default envelope).
    pub fn new(rotor_spec: &str, preset_spec: &str, span: Option<Span>) -> Result<Request, String> {
        let rotor = crate::presets::rotor(rotor_spec)?;
        let preset = crate::presets::model(preset_spec)?;
        let span = span.unwrap_or(Span::Envelope(rotor.operating()));
        Ok(Request { rotor_spec: rotor_spec.into(), preset_spec: preset_spec.into(), rotor, preset, span })
    }

    /// The checked C_T range.
    pub fn ct_range(&self) -> Result<(f32, f32), String> {
        let (lo, hi) = self.span.ct_range(&self.rotor);
        if !(lo >= CT_MIN && hi <= CT_MAX && lo < hi) {
            return Err(format!(
                "C_T range {lo}..{hi} ({}): the tables need {CT_MIN} <= LO < HI <= {CT_MAX}",
                self.span.describe(&self.rotor)
            ));
        }
        Ok((lo, hi))
    }

    /// The host-sim command that writes the file `lang`, `name` and `out` give for this request
    /// (every flag that shapes it).
    pub fn command(&self, lang: Language, name: &str, out: &str) -> String {
        let mut c = format!(
            "host-sim boundary --rotor {} --preset {} --emit {}",
            self.rotor_spec,
            self.preset_spec,
            lang.name()
        );
        let pair = |(lo, hi): (f32, f32)| format!("{lo:?},{hi:?}");
        match self.span {
            Span::CtRange(lo, hi) => c.push_str(&format!(" --ct-range {}", pair((lo, hi)))),
            Span::Envelope(e) => {
                let d = self.rotor.operating();
                for (flag, v, default) in [
                    ("--mass-kg", e.mass_kg, d.mass_kg),
                    ("--density-kg-m3", e.density_kg_m3, d.density_kg_m3),
                    ("--load-factor", e.load_factor, d.load_factor),
                    ("--rotor-speed-fraction", e.rotor_speed_fraction, d.rotor_speed_fraction),
                ] {
                    if v != default {
                        c.push_str(&format!(" {flag} {}", pair(v)));
                    }
                }
            }
        }
        c.push_str(&format!(" --name {name} --out {out}"));
        c
    }

    /// The tables and their file: `lang`, the constant `name` (checked: a C and Rust
    /// identifier), `out` the path the header's command names.
    pub fn emit(&self, lang: Language, name: &str, out: &str) -> Result<Emitted, String> {
        let name = crate::names::identifier(name).map_err(|e| format!("name: {e}"))?;
        let (lo, hi) = self.ct_range()?;
        let tables = compute(&self.rotor.rotor, self.preset.constants, (lo, hi))?;
        let envelope = match self.span {
            Span::Envelope(e) => envelope_line(&e),
            Span::CtRange(..) => "none (a C_T range given as such)".into(),
        };
        let provenance = [
            ("command", self.command(lang, &name, out)),
            ("rotor", self.rotor.name.clone()),
            ("preset", self.preset.name.clone()),
            ("envelope", envelope),
            (
                "C_T range",
                format!(
                    "{lo:?} .. {hi:?} ({}; {CT_NODES} nodes, uniform in sqrt(C_T))",
                    self.span.describe(&self.rotor)
                ),
            ),
            ("generator", format!("vrs-ground {}", env!("CARGO_PKG_VERSION"))),
        ];
        let text = emit(lang, &name, &tables, &provenance);
        Ok(Emitted { text, tables, ct_range: (lo, hi), how: self.span.describe(&self.rotor) })
    }
}

/// An emitted tables file and what it holds.
pub struct Emitted {
    /// The file's text.
    pub text: String,
    /// The tables in it.
    pub tables: BoundaryTables,
    /// Its C_T range.
    pub ct_range: (f32, f32),
    /// How the range was chosen.
    pub how: String,
}

/// The `envelope:` line of a file header (what [`read`] parses back).
fn envelope_line(e: &OperatingRange) -> String {
    format!(
        "mass_kg {:?}..{:?}, density_kg_m3 {:?}..{:?}, load_factor {:?}..{:?}, rotor_speed_fraction {:?}..{:?}",
        e.mass_kg.0,
        e.mass_kg.1,
        e.density_kg_m3.0,
        e.density_kg_m3.1,
        e.load_factor.0,
        e.load_factor.1,
        e.rotor_speed_fraction.0,
        e.rotor_speed_fraction.1
    )
}

/// Tables read back from an emitted file.
#[derive(Clone, Debug)]
pub struct ReadTables {
    /// The tables (their words checked: magic, layout, CRC-32, every field's range).
    pub tables: BoundaryTables,
    /// The rotor and preset names the header gives.
    pub rotor: Option<String>,
    /// The preset's name.
    pub preset: Option<String>,
    /// The envelope the header records (None: tables over a C_T range given as such).
    pub envelope: Option<OperatingRange>,
}

/// Reads the tables of a file [`Request::emit`] wrote (Rust or C; `name` the file's name for
/// messages): the words after the constant's opening, every `0x`-prefixed 32-bit word in
/// order, then the format checks of [`BoundaryTables::validate`]; the header's rotor, preset
/// and envelope lines.
pub fn read(name: &str, text: &str) -> Result<ReadTables, String> {
    let header =
        |key: &str| text.lines().find_map(|l| l.strip_prefix(&format!("// {key}: ")).map(|v| v.trim().to_string()));
    let start = text
        .find("BoundaryTables::from_words([")
        .or_else(|| text.find("const VrsBoundaryTables ").and_then(|i| text[i..].find('{').map(|j| i + j)))
        .ok_or_else(|| format!("{name}: no boundary tables (not a file `host-sim boundary --emit` writes)"))?;
    let mut words = Vec::with_capacity(TABLE_WORDS);
    for line in text[start..].lines() {
        let code = line.split("//").next().unwrap_or("");
        let code = code.split("/*").next().unwrap_or("");
        for token in code.split([',', ' ', '{', '}', '(', ')', '[', ']', ';']) {
            let t = token.trim().trim_end_matches('u');
            if let Some(hex) = t.strip_prefix("0x") {
                let w = u32::from_str_radix(hex, 16).map_err(|_| format!("{name}: `{token}` is not a 32-bit word"))?;
                words.push(w);
            }
        }
    }
    let words: [u32; TABLE_WORDS] = words
        .try_into()
        .map_err(|w: Vec<u32>| format!("{name}: {} words, boundary tables have {TABLE_WORDS}", w.len()))?;
    let tables = BoundaryTables::from_words(words);
    tables.validate().map_err(|e| format!("{name}: {e}"))?;
    let envelope = header("envelope").and_then(|e| parse_envelope(&e));
    Ok(ReadTables { tables, rotor: header("rotor"), preset: header("preset"), envelope })
}

/// The envelope of an `envelope:` line.
fn parse_envelope(s: &str) -> Option<OperatingRange> {
    let mut pairs = s.split(", ").map(|part| {
        let (_, range) = part.split_once(' ')?;
        let (lo, hi) = range.split_once("..")?;
        Some((lo.parse::<f32>().ok()?, hi.parse::<f32>().ok()?))
    });
    Some(OperatingRange {
        mass_kg: pairs.next()??,
        density_kg_m3: pairs.next()??,
        load_factor: pairs.next()??,
        rotor_speed_fraction: pairs.next()??,
    })
}

/// CRC-32 (IEEE) of every word but the last, as little-endian bytes, with the `crc` crate.
pub fn crc32(t: &BoundaryTables) -> u32 {
    let crc = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
    let mut d = crc.digest();
    for w in &t.words()[..TABLE_WORDS - 1] {
        d.update(&w.to_le_bytes());
    }
    d.finalize()
}

/// Computes the tables for `rotor` and `constants` over `ct_range`, checks both CRCs agree.
pub fn compute(rotor: &Rotor, constants: RvmConstants, ct_range: (f32, f32)) -> Result<BoundaryTables, String> {
    let t = BoundaryTables::compute(rotor, constants, ct_range).map_err(|e| e.to_string())?;
    let ours = crc32(&t);
    if ours != t.stored_crc32() {
        return Err(format!("CRC-32 disagree: crc crate {ours:#010x}, vrs-monitor {:#010x}", t.stored_crc32()));
    }
    Ok(t)
}

/// An f32 as Rust's shortest round-trip form.
fn f(v: f32) -> String {
    format!("{v:?}")
}

fn floats(v: &[u32]) -> String {
    v.iter().map(|w| f(f32::from_bits(*w))).collect::<Vec<_>>().join(", ")
}

/// The η of one half of the node words (low: entry, high: exit), to the stored resolution.
fn etas(v: &[u32], high: bool) -> String {
    v.iter()
        .map(|w| {
            let code = if high { (w >> 16) as u16 } else { *w as u16 };
            format!("{:.5}", f32::from(code as i16) * ETA_UNIT)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The file: provenance header, then the constant `name`, one commented group of words per
/// field group of the layout.
pub fn emit(lang: Language, name: &str, t: &BoundaryTables, provenance: &[(&str, String)]) -> String {
    let mut s = String::from("// Boundary tables generated on the ground by host-sim (do not edit).\n");
    for (k, v) in provenance {
        writeln!(s, "// {k}: {v}").ok();
    }
    writeln!(s, "// CRC-32 (IEEE) of the contents: {:#010x}", t.stored_crc32()).ok();
    let w = t.words();
    let region = REGION_WORDS;
    let (rotor_at, constants_at, ct_at) = (4, 10, 18);
    let regions_at = ct_at + CT_NODES;
    // (comment, words) groups in layout order.
    let mut groups: Vec<(String, &[u32])> = vec![
        (
            format!("header: magic \"VRSB\", layout version {}, {} C_T nodes, {} mu_bar nodes", w[1], w[2], w[3]),
            &w[..4],
        ),
        (
            format!(
                "rotor: radius_m {}, blades {}, solidity {}, lift_slope_per_rad {}, twist_rad {}, rotor_speed_rad_s {}",
                f(f32::from_bits(w[rotor_at])),
                w[rotor_at + 1],
                f(f32::from_bits(w[rotor_at + 2])),
                f(f32::from_bits(w[rotor_at + 3])),
                f(f32::from_bits(w[rotor_at + 4])),
                f(f32::from_bits(w[rotor_at + 5]))
            ),
            &w[rotor_at..constants_at],
        ),
        (
            format!(
                "constants: k_gamma, nu_peak, eta_peak, core_radius, spacing_factor, axial_strength, \
                 in_plane_age_offset, in_plane_transport = {}",
                floats(&w[constants_at..ct_at])
            ),
            &w[constants_at..ct_at],
        ),
        (format!("C_T at the nodes: {}", floats(&w[ct_at..regions_at])), &w[ct_at..regions_at]),
    ];
    let ct = t.ct_nodes();
    for (table, label) in ["Warning (N = 2)", "Caution (N = 3)"].iter().enumerate() {
        for (k, c) in ct.iter().enumerate().take(CT_NODES) {
            let at = regions_at + (table * CT_NODES + k) * region;
            let r = &w[at..at + region];
            let flags = match r[1] {
                0 => "open at its end".to_string(),
                1 => "closes".to_string(),
                2 | 3 => "no region".to_string(),
                other => format!("flags {other}"),
            };
            groups.push((
                format!(
                    "{label} at C_T {}: mu_bar_max {}, {flags}; (entry, exit) per mu_bar node, eta_entry {}; eta_exit {}",
                    f(*c),
                    f(f32::from_bits(r[0])),
                    etas(&r[2..2 + BOUNDARY_NODES], false),
                    etas(&r[2..2 + BOUNDARY_NODES], true)
                ),
                r,
            ));
        }
    }
    let johnson_at = regions_at + 2 * CT_NODES * region;
    let r = &w[johnson_at..johnson_at + region];
    groups.push((
        format!(
            "Johnson 2005 zero-damping region (published constants, every C_T): mu_bar_max {}; eta_entry {}; eta_exit {}",
            f(f32::from_bits(r[0])),
            etas(&r[2..2 + BOUNDARY_NODES], false),
            etas(&r[2..2 + BOUNDARY_NODES], true)
        ),
        r,
    ));
    groups.push(("CRC-32".to_string(), &w[TABLE_WORDS - 1..]));
    let mut body = String::new();
    for (comment, words) in &groups {
        match lang {
            Language::Rust => writeln!(body, "    // {comment}"),
            Language::C => writeln!(body, "    /* {comment} */"),
        }
        .ok();
        for row in words.chunks(8) {
            let items: Vec<String> = row
                .iter()
                .map(|v| match lang {
                    Language::Rust => format!("{v:#010x},"),
                    Language::C => format!("{v:#010x}u,"),
                })
                .collect();
            writeln!(body, "    {}", items.join(" ")).ok();
        }
    }
    match lang {
        Language::Rust => writeln!(
            s,
            "\nuse vrs_monitor::BoundaryTables;\n\n\
             /// The boundary tables (see the header; the layout: `vrs_monitor::BoundaryTables`).\n\
             #[rustfmt::skip]\npub static {name}: BoundaryTables = BoundaryTables::from_words([\n{body}]);"
        ),
        // The declaration first gives the definition external linkage in C++ too (a
        // namespace-scope `const` is internal there otherwise), and `extern "C"` its C name.
        Language::C => writeln!(
            s,
            "\n#include \"vrs_monitor.h\"\n\n#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n\
             /* The boundary tables (see the header; the layout: vrs_monitor.h). */\n\
             extern const VrsBoundaryTables {name};\n\
             const VrsBoundaryTables {name} = {{ {{\n{body}}} }};\n\n#ifdef __cplusplus\n}}\n#endif"
        ),
    }
    .ok();
    s
}
