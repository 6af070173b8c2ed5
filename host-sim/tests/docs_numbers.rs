//! Numbers in the docs cannot drift: every number of README.md and docs/*.md prose (code blocks
//! and inline code aside: they are compiled, run or quoted commands) is one of
//! - a figure of a generated file the page links — FIGURES.md (`host-sim report`), TARGET.md
//!   (`host-sim target-bench --figures`), CALLGRIND.md (`host-sim callgrind --figures`),
//!   TESTS.md (`host-sim test-report`, the tests' report lines), docs/jsbsim/JSBSIM.md
//!   (docs/examples/jsbsim_ah1s.py), CI rewrites each and fails on a change; CLOSURE.md (`host-sim closure-study --figures`, too slow for CI, its command in its
//!   header) — found in that file as written, or rounded when four significant digits are
//!   written; or a value of the data `report` writes beside FIGURES.md, in a file the page
//!   names;
//! - a constant of the code (a range, a default, a budget, a published model constant, a node
//!   count), read here from the code itself, so a change there fails here;
//! - a small count (0 to 12), an equation or section number, a year, a version, or part of a
//!   name or a citation (`TP-2005-213477`, `I3F13`);
//! - a value a source publishes and the page cites (the data files' own numbers: the Castles &
//!   Gray table in host-sim/data, MODEL.md's reference values).
//!
//! A number that is none of these is a hand copy of a measurement: the test names its page,
//! line and text.

use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A number as the page writes it, and its value.
#[derive(Debug, Clone)]
struct Token {
    text: String,
    value: f64,
    line: usize,
}

/// The prose of a Markdown page: fenced code blocks, inline code, link targets and HTML
/// comments removed (each replaced by a space, lines kept).
fn prose(md: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut fenced = false;
    for line in md.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            out.push(String::new());
            continue;
        }
        if fenced {
            out.push(String::new());
            continue;
        }
        let mut s = String::new();
        let mut chars = line.chars().peekable();
        let (mut code, mut comment) = (false, false);
        let mut prev = ' ';
        while let Some(c) = chars.next() {
            if comment {
                if c == '-' && line.contains("-->") {
                    // skip to the end of the comment
                    let rest: String = chars.clone().collect();
                    if rest.starts_with("->") {
                        chars.next();
                        chars.next();
                        comment = false;
                    }
                }
                continue;
            }
            if c == '<' && chars.clone().take(3).collect::<String>() == "!--" {
                comment = true;
                continue;
            }
            if c == '`' {
                code = !code;
                s.push(' ');
                continue;
            }
            if code {
                continue;
            }
            // A link target: `](...)`.
            if c == '(' && prev == ']' {
                for d in chars.by_ref() {
                    if d == ')' {
                        break;
                    }
                }
                s.push(' ');
                prev = ' ';
                continue;
            }
            s.push(c);
            prev = c;
        }
        out.push(s);
    }
    out
}

/// The numbers of one prose line: digits with an optional decimal part and exponent, thousands
/// grouped by single spaces ("2 892"), not part of a word (a letter, `_`, `-`, `§` or `.`
/// before it, a letter or digit after it: names, equation labels, sections, versions).
fn numbers(line: &str, n: usize) -> Vec<Token> {
    let b: Vec<char> = line.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if !b[i].is_ascii_digit() {
            i += 1;
            continue;
        }
        let before = if i > 0 { b[i - 1] } else { ' ' };
        let start = i;
        let mut j = i;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        // Thousands groups: " ddd" not followed by a digit.
        while j + 4 <= b.len()
            && b[j] == ' '
            && b[j + 1..j + 4].iter().all(|c| c.is_ascii_digit())
            && (j + 4 == b.len() || !b[j + 4].is_ascii_digit())
            && j - start <= 3
            && !b[start..j].contains(&' ')
        {
            j += 4;
        }
        let mut k = j;
        if k + 1 < b.len() && b[k] == '.' && b[k + 1].is_ascii_digit() {
            k += 1;
            while k < b.len() && b[k].is_ascii_digit() {
                k += 1;
            }
        }
        if k + 1 < b.len() && (b[k] == 'e' || b[k] == 'E') && (b[k + 1].is_ascii_digit() || b[k + 1] == '-') {
            let mut e = k + 1;
            if b[e] == '-' {
                e += 1;
            }
            if e < b.len() && b[e].is_ascii_digit() {
                while e < b.len() && b[e].is_ascii_digit() {
                    e += 1;
                }
                k = e;
            }
        }
        let after = if k < b.len() { b[k] } else { ' ' };
        let text: String = b[start..k].iter().collect();
        let part_of_word = before.is_alphanumeric()
            || matches!(before, '_' | '§' | '.' | '/' | '#' | '^' | '×' | 'ˆ')
            || (before == '-' && start >= 2 && b[start - 2].is_alphanumeric())
            || after.is_alphabetic() && !matches!(after, 'e' | 'E' | 'x' | 's' | '°' | '%')
            || after == '_'
            || (after == '.' && k + 1 < b.len() && b[k + 1].is_ascii_digit());
        if !part_of_word {
            let value: f64 = text.replace(' ', "").parse().unwrap_or(f64::NAN);
            out.push(Token { text, value, line: n });
        }
        i = k.max(i + 1);
    }
    out
}

/// Whether `t` (as written, so its precision) equals `v` to its last written digit.
fn matches(t: &Token, v: f64) -> bool {
    let s = t.text.replace(' ', "");
    let mantissa = s.split(['e', 'E']).next().unwrap_or(&s);
    let decimals = mantissa.split('.').nth(1).map_or(0, str::len) as i32;
    let exp: i32 = s.split(['e', 'E']).nth(1).and_then(|e| e.parse().ok()).unwrap_or(0);
    let half = 0.5 * 10f64.powi(exp - decimals);
    (t.value - v.abs()).abs() <= half * (1.0 + 1e-9) || (t.value - v).abs() <= half * (1.0 + 1e-9)
}

/// The constants of the code the docs may state, read from the code.
fn constants() -> Vec<f64> {
    use vrs_monitor::inflow::params::range;
    use vrs_monitor::{input_range, MonitorConfig, RvmConstants};
    let d = MonitorConfig::DAUPHIN;
    let mut v: Vec<f64> = Vec::new();
    let mut push = |x: &[f32]| v.extend(x.iter().map(|&x| f64::from(x)));
    let pair = |p: (f32, f32)| [p.0, p.1];
    push(&[input_range::SPEED_MAX_M_S]);
    push(&pair(input_range::THRUST_N));
    push(&pair(input_range::MASS_KG));
    push(&pair(input_range::LOAD_FACTOR));
    push(&pair(input_range::DENSITY_KG_M3));
    push(&pair(input_range::ROTOR_SPEED_FRACTION));
    push(&pair(input_range::DT_S));
    push(&[d.nominal_mass_kg, d.nominal_density_kg_m3, d.velocity_filter_s, d.accel_filter_s]);
    push(&[d.hysteresis.entry_s, d.hysteresis.exit_s, d.hysteresis.invalid_hold_s]);
    push(&pair(d.operating.mass_kg));
    push(&pair(d.operating.density_kg_m3));
    push(&pair(d.operating.load_factor));
    push(&pair(d.operating.rotor_speed_fraction));
    let (lo, hi) = d.ct_range();
    push(&[lo, hi]);
    let r = d.rotor;
    push(&[r.radius_m, r.solidity, r.lift_slope_per_rad, r.twist_rad, r.rotor_speed_rad_s, r.twist_rad.to_degrees()]);
    for (_, lo, hi) in vrs_monitor::Rotor::RANGES {
        push(&[lo, hi]);
    }
    push(&[vrs_monitor::inflow::rvm::RESIDUAL_TOLERANCE]);
    for a in [vrs_monitor::bemt::Airfoil::NACA0012, vrs_monitor::bemt::Airfoil::NACA0015] {
        push(&a.cd);
        push(&[a.lift_slope_per_rad, a.stall_rad.to_degrees()]);
    }
    let c = vrs_monitor::Rotor::CASTLES_GRAY;
    push(&[c.radius_m, c.solidity, c.rotor_speed_rad_s, c.radius_m * 2.0]);
    for k in [RvmConstants::CALIBRATED, RvmConstants::PAPER] {
        push(&[k.k_gamma, k.nu_peak, k.eta_peak, k.core_radius, k.spacing_factor, k.axial_strength]);
        push(&[k.in_plane_age_offset, k.in_plane_transport]);
    }
    push(&pair(range::K_GAMMA));
    push(&pair(range::NU_PEAK));
    push(&pair(range::ETA_PEAK));
    push(&pair(range::CORE_RADIUS));
    push(&pair(range::SPACING_FACTOR));
    push(&pair(range::AXIAL_STRENGTH));
    push(&pair(range::IN_PLANE_AGE_OFFSET));
    push(&pair(range::IN_PLANE_TRANSPORT));
    push(&pair(range::KAPPA));
    push(&pair(range::INCREMENT_SCALE));
    push(&[range::MAX_LOOP_GAIN]);
    use vrs_monitor::support::limits;
    push(&[limits::CT_MIN, limits::CT_MAX, limits::ETA_MIN, limits::ETA_MAX, limits::MU_BAR_MAX]);
    use vrs_monitor::inflow::johnson2005::{V_XM, V_ZN, V_ZX};
    push(&[V_XM, V_ZN, V_ZX]);
    push(&[vrs_monitor::HOVER_CLEARANCE_ETA, vrs_monitor::G]);
    use vrs_monitor::monitor::tracker::{STALE_CT, STALE_NU, STALE_POINT};
    push(&[STALE_NU, STALE_POINT, STALE_CT, STALE_CT * 100.0]);
    use vrs_monitor::stability::boundary::{ETA_BOTTOM, ETA_TOP, MU_BAR_SCAN_MAX};
    push(&[ETA_BOTTOM, ETA_TOP, MU_BAR_SCAN_MAX]);
    use vrs_monitor::stability::boundary::{BISECTION_STEPS, ETA_SCAN_STEPS, MU_BAR_SCAN_STEPS};
    v.extend([ETA_SCAN_STEPS, BISECTION_STEPS, MU_BAR_SCAN_STEPS].map(|n| n as f64));
    // calibrate's search ranges.
    v.extend(host_sim::calibrate::LOWER.iter().chain(host_sim::calibrate::UPPER.iter()));
    for n in [
        vrs_monitor::CT_NODES,
        vrs_monitor::BOUNDARY_NODES,
        vrs_monitor::TABLE_WORDS,
        vrs_monitor::STATE_BUDGET_BYTES,
        8192,
        vrs_monitor::monitor::boundaries::REGION_WORDS,
        vrs_ground::replay::ROWS_KEPT,
        vrs_monitor::inflow::rvm::StepGuard::MAX_BRACKETED_STEPS as usize,
    ] {
        v.push(n as f64);
    }
    v.extend([vrs_ground::replay::MAX_GAP_S, vrs_ground::replay::TIME_LIMIT_S]);
    v.extend([(host_sim::lines::MAX_LINE_BYTES / 1024) as f64, host_sim::lines::QUOTE_CHARS as f64]);
    v.push(host_sim::profile::MAX_ROWS as f64);
    v.push(vrs_canned::PER_CLASS as f64);
    // A preset's name: 1 to 64 characters (vrs_ground::names::label).
    v.push(64.0);
    // The budgets, as budgets.toml states them.
    let budgets = std::fs::read_to_string(repo().join("host-sim/firmware/budgets.toml")).unwrap();
    for l in budgets.lines().filter(|l| !l.starts_with('#')) {
        if let Some((_, n)) = l.split_once('=') {
            if let Ok(x) = n.trim().parse::<f64>() {
                v.push(x);
            }
        }
    }
    v
}

/// Every number of the files `host-sim` or its data cite: the Castles & Gray table and the
/// data notes (published values), MODEL.md (the model's stated reference values), the shipped
/// presets (host-sim/presets: the calibrated one rewritten and checked by CI from the command
/// in its header) and the generated tables' header (tables/generated/ring_tables.rs, rewritten
/// and checked by the generator's `--check` in CI).
fn published() -> Vec<Token> {
    let mut out = Vec::new();
    let header: String = std::fs::read_to_string(repo().join("tables/generated/ring_tables.rs"))
        .unwrap()
        .lines()
        .take_while(|l| l.starts_with("//") || l.is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    for (n, l) in header.lines().enumerate() {
        out.extend(numbers(&l.replace([',', '(', ')'], " , "), n));
    }
    for f in [
        "host-sim/data/castles_gray_1951_table1.csv",
        "host-sim/data/SOURCES.md",
        "src/MODEL.md",
        "host-sim/presets/calibrated.toml",
        "host-sim/presets/calibrated-p8-m1.toml",
    ] {
        let text = std::fs::read_to_string(repo().join(f)).unwrap();
        for (n, l) in text.lines().enumerate() {
            out.extend(numbers(&l.replace(',', " , "), n));
        }
    }
    out
}

/// The numeric literals of a test file (its budgets, tolerances and parameters): a page that
/// cites the test may state them, since the test asserts them.
fn literals(path: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let mut out = Vec::new();
    for w in text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '_' || c == '-')) {
        let w = w.trim_start_matches('-').replace('_', "");
        let w = w.trim_end_matches("f32").trim_end_matches("f64").trim_end_matches("usize").trim_end_matches("u64");
        let w = w.trim_end_matches("u32").trim_end_matches("u8").trim_end_matches("i32");
        if w.chars().next().is_some_and(|c| c.is_ascii_digit()) {
            if let Ok(x) = w.parse::<f64>() {
                out.push(x);
            }
        }
    }
    out
}

/// The test files a page cites (`tests/NAME.rs`, `host-sim/tests/NAME.rs`, Python tests).
fn cited_tests(page: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in ["tests", "host-sim/tests", "ffi/python/tests", "ffi/tests", "ffi/fmu/tests"] {
        if let Ok(entries) = std::fs::read_dir(repo().join(dir)) {
            for e in entries.filter_map(|e| e.ok()) {
                let p = e.path();
                let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
                if (name.ends_with(".rs") || name.ends_with(".py")) && page.contains(&name) {
                    out.push(p);
                }
            }
        }
    }
    out
}

#[test]
fn every_number_in_the_docs_is_generated_or_checked() {
    let generated = ["FIGURES.md", "TARGET.md", "CALLGRIND.md", "TESTS.md", "CLOSURE.md", "JSBSIM.md"];
    let figures: Vec<(&str, Vec<Token>)> = generated
        .iter()
        .map(|g| {
            // JSBSIM.md is docs/jsbsim's (docs/examples/jsbsim_ah1s.py, rerun by CI).
            let dir = if *g == "JSBSIM.md" { "docs/jsbsim" } else { "host-sim/figures" };
            let text = std::fs::read_to_string(repo().join(dir).join(g)).unwrap();
            let toks = text.lines().enumerate().flat_map(|(n, l)| numbers(&l.replace('|', " | "), n)).collect();
            (*g, toks)
        })
        .collect();
    // The data `host-sim report` writes beside FIGURES.md (JSON and CSV, checked by CI with it):
    // a page that names a data file (its name, or its folder with a `/`) may quote its values,
    // rounded as it writes them (three significant digits at least).
    let mut data: Vec<(Vec<String>, Vec<f64>)> = Vec::new();
    let mut dirs = vec![repo().join("host-sim/figures")];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).unwrap().filter_map(|e| e.ok()) {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "json" || x == "csv") {
                let text = std::fs::read_to_string(&p).unwrap();
                let mut values: Vec<f64> = text
                    .replace([',', ':', '[', ']', '{', '}', '"'], " ")
                    .split_whitespace()
                    .filter_map(|w| w.parse::<f64>().ok().map(f64::abs))
                    .collect();
                values.sort_by(f64::total_cmp);
                values.dedup();
                let name = p.file_name().unwrap().to_string_lossy().into_owned();
                let mut names = vec![name];
                if p.parent() != Some(repo().join("host-sim/figures").as_path()) {
                    let folder = p.parent().and_then(|f| f.file_name()).unwrap().to_string_lossy().into_owned();
                    names.push(format!("{folder}/"));
                }
                data.push((names, values));
            }
        }
    }
    let constants = constants();
    let published = published();
    let mut pages: Vec<PathBuf> = vec![repo().join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(repo().join("docs"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    let mut unexplained = Vec::new();
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        let links: Vec<&str> = generated.iter().copied().filter(|g| text.contains(g)).collect();
        let tested: Vec<f64> = cited_tests(&text).iter().flat_map(|p| literals(p)).collect();
        for (n, line) in prose(&text).iter().enumerate() {
            for t in numbers(line, n + 1) {
                let v = t.value;
                let small = v.fract() == 0.0 && v <= 12.0 && !t.text.contains('.');
                let year = v.fract() == 0.0 && (1900.0..=2100.0).contains(&v) && !t.text.contains(' ');
                let in_generated = figures
                    .iter()
                    .filter(|(g, _)| links.contains(g))
                    .any(|(_, toks)| toks.iter().any(|f| f.text.replace(' ', "") == t.text.replace(' ', "")));
                let significant =
                    t.text.trim_start_matches(['0', '.', ' ']).chars().filter(char::is_ascii_digit).count();
                let in_data = significant >= 3
                    && data.iter().filter(|(names, _)| names.iter().any(|n| text.contains(n.as_str()))).any(
                        |(_, d)| {
                            let i = d.partition_point(|&x| x < t.value - 1.0);
                            d[i..].iter().take_while(|&&x| x <= t.value + 1.0).any(|&x| matches(&t, x))
                        },
                    );
                let constant = constants.iter().any(|&c| matches(&t, c));
                let cited = published.iter().any(|p| p.text == t.text) || tested.iter().any(|&x| matches(&t, x));
                if !(small || year || in_generated || in_data || constant || cited) {
                    let name = page.strip_prefix(repo()).unwrap_or(page).display().to_string();
                    unexplained.push(format!("{name}:{}: `{}` in \"{}\"", t.line, t.text, line.trim()));
                }
            }
        }
    }
    assert!(
        unexplained.is_empty(),
        "{} numbers in the docs are neither a figure of a generated file the page links, a constant \
         of the code, nor a cited value:\n{}",
        unexplained.len(),
        unexplained.join("\n")
    );
}

/// The reader finds what a page writes: thousands grouped by spaces, exponents, ranges, and not
/// the digits of names, equation labels, versions or inline code.
#[test]
fn the_reader_finds_every_number_of_the_prose() {
    let lines = prose(
        "worst 2 892 instructions, 1.86e-3 at η −1.5; (P13), M7, I3F13, v1.95, `--rate-hz 1000` and 0.3–1.5 kg/m³",
    );
    let got: Vec<String> = lines.iter().flat_map(|l| numbers(l, 1)).map(|t| t.text).collect();
    assert_eq!(got, ["2 892", "1.86e-3", "1.5", "0.3", "1.5"]);
    let t = &numbers("0.390", 1)[0];
    assert!(matches(t, 0.39036) && !matches(t, 0.3906));
    let fenced = prose("a\n```\n12345\n```\nb 0.1234 <!-- 999 --> [x](y 777)");
    let got: Vec<String> = fenced.iter().flat_map(|l| numbers(l, 1)).map(|t| t.text).collect();
    assert_eq!(got, ["0.1234"]);
}
