//! Where the Rust image's instructions go: an instruction trace of the firmware under QEMU
//! (`-singlestep -d exec,nochain`, one line per executed instruction, filtered to the
//! library's and the update's code), cut into the updates and the start-up, each executed
//! address attributed to a stage of the update (or of the start-up) by its DWARF inline chain
//! (`arm-none-eabi-addr2line -i`), and costed in cycles by its mnemonic
//! (`arm-none-eabi-objdump`) with the Cortex-M4 TRM's timings. Exact in instructions (every
//! executed instruction is counted once, in the stage whose code it is); the cycles are an
//! estimate and a bound of the traced path (see [`cycles`]). Flash is broken down by symbol
//! (`arm-none-eabi-nm --size-sort`).

use serde::Serialize;
use std::collections::{BTreeMap, HashMap};
use std::io::{BufRead, Write as _};
use std::path::Path;
use std::process::{Command, Stdio};

/// One stage's share of an execution.
#[derive(Serialize, Clone, Debug)]
pub struct Share {
    pub stage: String,
    pub insns: u64,
    pub cycles_estimate: u64,
    pub cycles_bound: u64,
}

/// An execution (an update or the start-up) broken into stages.
#[derive(Serialize, Clone, Debug)]
pub struct Breakdown {
    /// Index of the update in the canned profile (the start-up: 0).
    pub index: usize,
    pub insns: u64,
    pub cycles_estimate: u64,
    pub cycles_bound: u64,
    /// In the order of [`UPDATE_STAGES`] or [`STARTUP_STAGES`], empty stages left out.
    pub stages: Vec<Share>,
}

/// One symbol's or group's flash.
#[derive(Serialize, Clone, Debug)]
pub struct FlashItem {
    pub what: String,
    pub bytes: u64,
}

#[derive(Serialize, Clone, Debug)]
pub struct Traced {
    /// The worst update (most instructions) of each tracking: staggered, every sample.
    pub staggered: Breakdown,
    pub every_sample: Breakdown,
    /// Each update's traced instructions, staggered then every sample.
    pub staggered_insns: Vec<u64>,
    pub startup: Breakdown,
    /// The library's flash by symbol: tables, the largest functions, the rest.
    pub flash: Vec<FlashItem>,
}

/// Stages of the update, with the functions (in the inline chain of an executed address)
/// that make them, most specific first: an address belongs to the first stage one of whose
/// names its chain contains. An out-of-line helper that names no stage (`sqrtf`, `memcpy`)
/// counts in the stage that called it.
pub const UPDATE_STAGES: [(&str, &[&str]); 17] = [
    ("unusable sample (outputs without a point)", &["Monitor::unusable"]),
    ("region lookups: Warning, Caution (interval and exit speed)", &["RegionTable::position"]),
    ("second criterion (Johnson 2005's region)", &["inside_johnson_2005"]),
    ("heave damping 1 + ν_η, Z_w (diagnostic)", &["heave_stability_with"]),
    ("tracker: k_ring lookup (bicubic Hermite)", &["HermiteTable"]),
    ("tracker: step evaluation (S, ∂S/∂ν, guard)", &["finish_step"]),
    ("tracker: ring added to the sum", &["add_ring"]),
    ("tracker: (P13) Newton step", &["track_checked"]),
    ("tracker: start, spacing, staleness", &["Tracker::evaluate", "RvmTracker"]),
    ("C_T blend of the region tables", &["Boundaries::step", "blend_stage", "BoundaryTables::interval"]),
    ("table re-verification (CRC slice)", &["reverify", "Crc32", "corrupted"]),
    ("input checks", &["inputs::check"]),
    ("velocity and vertical-acceleration filters", &["filter_velocity", "filter_vz"]),
    ("alert logic (persistence, hold)", &["alert::"]),
    ("flight point check", &["FlightPoint"]),
    ("V_h, C_T", &["hover_induced_velocity", "thrust_coefficient", "tip_speed"]),
    ("margins, time to Warning, outputs", &["Monitor::update"]),
];

/// Stages of the start-up (`Monitor::new`).
pub const STARTUP_STAGES: [(&str, &[&str]); 7] = [
    ("CRC-32 of the tables", &["Crc32", "checksum"]),
    ("region tables' format checks", &["check_region"]),
    ("hover clearance of each node's tables", &["check_clear_of_hover"]),
    ("ring-field bounds (the k_ring table's extremes)", &["RingVortexModel::new", "with_rings", "k_ring"]),
    ("decoding the node tables", &["node_table", "region_table", "node_codes", "blended", "blend"]),
    ("configuration and table-field checks", &["validate", "check", "ct_range"]),
    ("state set-up", &["Monitor::new"]),
];

fn run(cmd: &mut Command, what: &str) -> Result<String, String> {
    let out = cmd.output().map_err(|e| format!("{what}: cannot start: {e}"))?;
    if !out.status.success() {
        return Err(format!("{what} failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr)));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// (address, size, type, demangled name) of the symbols of `elf`.
fn symbols(elf: &Path) -> Result<Vec<(u32, u32, char, String)>, String> {
    let text = run(Command::new("arm-none-eabi-nm").args(["-S", "-C", "--defined-only"]).arg(elf), "arm-none-eabi-nm")?;
    Ok(text
        .lines()
        .filter_map(|l| {
            let mut f = l.splitn(4, ' ');
            let addr = u32::from_str_radix(f.next()?, 16).ok()?;
            let size = u32::from_str_radix(f.next()?, 16).ok()?;
            let kind = f.next()?.chars().next()?;
            Some((addr & !1, size, kind, f.next()?.to_string()))
        })
        .collect())
}

/// Whether a function is the harness's (not traced): formatting, semihosting, the stack
/// painting, the replay loop and `main` (those two are traced only to end a segment).
fn harness(name: &str) -> bool {
    (name.starts_with("vrs_firmware::") && name != "vrs_firmware::update")
        || name.contains("core::fmt")
        || name.contains("cortex_m_semihosting")
        || name.contains("vrs_firmware::Hex")
}

/// Per executed instruction: (mnemonic, size in bytes) from the disassembly.
fn disassembly(elf: &Path) -> Result<HashMap<u32, (String, String, u32)>, String> {
    let text = run(Command::new("arm-none-eabi-objdump").args(["-d", "--no-show-raw-insn"]).arg(elf), "objdump")?;
    let mut rows: Vec<(u32, String, String)> = Vec::new();
    for l in text.lines() {
        let Some((addr, rest)) = l.split_once(":\t") else { continue };
        let Ok(a) = u32::from_str_radix(addr.trim(), 16) else { continue };
        let mut f = rest.splitn(2, '\t');
        let (m, ops) = (f.next().unwrap_or("").trim().to_string(), f.next().unwrap_or("").trim().to_string());
        rows.push((a, m, ops));
    }
    rows.sort_by_key(|r| r.0);
    let mut map = HashMap::new();
    for (i, (a, m, ops)) in rows.iter().enumerate() {
        let size = rows.get(i + 1).map_or(2, |n| (n.0 - a).min(4));
        map.insert(*a, (m.clone(), ops.clone(), size));
    }
    Ok(map)
}

/// Cycles of one instruction on a Cortex-M4 with zero-wait-state memory (TRM r0p1, Table 3-1
/// and Table 7-1), `taken`: whether it changed the flow (the next executed address is not the
/// next instruction), `refill`: the pipeline refill P (1 to 3 in the TRM), `div`: cycles of an
/// integer division (2 to 12).
fn cycles(mnemonic: &str, ops: &str, taken: bool, refill: u64, div: u64) -> u64 {
    let m = mnemonic.split('.').next().unwrap_or(mnemonic);
    let regs = || {
        // Registers in a {list}, ranges counted ({s16-s23} is 8).
        let Some(list) = ops.split_once('{').and_then(|(_, r)| r.split_once('}')).map(|(l, _)| l) else { return 1 };
        list.split(',')
            .map(|r| match r.trim().split_once('-') {
                Some((a, b)) => {
                    let n = |s: &str| s.trim_start_matches(|c: char| c.is_alphabetic()).parse::<u64>().unwrap_or(0);
                    n(b).saturating_sub(n(a)) + 1
                }
                None => 1,
            })
            .sum::<u64>()
    };
    let writes_pc = ops.split(',').next().is_some_and(|d| d.trim() == "pc") || ops.contains("pc}");
    let branch = |base: u64| if taken { base + refill } else { base };
    let cond = |stem: &str| {
        m.len() == stem.len() + 2
            && m.starts_with(stem)
            && ["eq", "ne", "cs", "cc", "hs", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le"]
                .contains(&&m[stem.len()..])
    };
    match m {
        "vdiv" | "vsqrt" => 14,
        "vmla" | "vmls" | "vnmla" | "vnmls" | "vfma" | "vfms" | "vfnma" | "vfnms" => 3,
        "vldr" | "vstr" => 2,
        "vpush" | "vpop" | "vldmia" | "vstmia" | "vldmdb" | "vstmdb" => 1 + regs(),
        "vmov" if ops.split(',').count() >= 3 => 2,
        "push" | "stmdb" | "stmia" | "stm" => 1 + regs(),
        "pop" | "ldmia" | "ldm" | "ldmdb" => 1 + regs() + if writes_pc { refill } else { 0 },
        "ldrd" | "strd" => 3,
        "sdiv" | "udiv" => div,
        "mla" | "mls" => 2,
        "b" | "bl" | "blx" | "bx" => 1 + refill,
        "cbz" | "cbnz" => branch(1),
        "tbb" | "tbh" => 2 + refill,
        _ if cond("b") => branch(1),
        _ if m.starts_with("ldr") => 2 + if writes_pc { refill } else { 0 },
        _ if m.starts_with("str") => 2,
        _ if writes_pc && !m.starts_with("cmp") => 1 + refill,
        _ => 1,
    }
}

/// Each executed address's inline chain, innermost first.
fn chains(elf: &Path, pcs: &[u32]) -> Result<HashMap<u32, Vec<String>>, String> {
    let mut child = Command::new("arm-none-eabi-addr2line")
        .args(["-a", "-f", "-i", "-C", "-e"])
        .arg(elf)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("arm-none-eabi-addr2line: cannot start: {e}"))?;
    let mut input = String::new();
    for pc in pcs {
        input.push_str(&format!("0x{pc:x}\n"));
    }
    let mut stdin = child.stdin.take().ok_or("addr2line: no stdin")?;
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child.wait_with_output().map_err(|e| format!("addr2line: {e}"))?;
    writer.join().map_err(|_| "addr2line: writer panicked")?.map_err(|e| format!("addr2line: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let mut map: HashMap<u32, Vec<String>> = HashMap::new();
    let mut cur = None;
    let mut lines = text.lines();
    while let Some(l) = lines.next() {
        if let Some(hex) = l.strip_prefix("0x") {
            cur = u32::from_str_radix(hex, 16).ok();
            continue;
        }
        lines.next(); // the file:line
        if let Some(pc) = cur {
            map.entry(pc).or_default().push(l.to_string());
        }
    }
    Ok(map)
}

/// The first stage of `stages` one of whose names the chain contains (None: a helper).
fn stage_of(chain: &[String], stages: &[(&str, &[&str])]) -> Option<usize> {
    stages.iter().position(|(_, names)| chain.iter().any(|f| names.iter().any(|n| f.contains(n))))
}

/// Traces the Rust image `elf` under `qemu` and breaks down its updates, start-up and flash.
pub fn trace(qemu: &str, elf: &Path, baseline: &Path, tmp: &Path) -> Result<Traced, String> {
    let syms = symbols(elf)?;
    let harness_syms: std::collections::HashSet<String> = symbols(baseline)?.into_iter().map(|s| s.3).collect();
    let func = |name: &str| syms.iter().find(|s| s.3 == name).map(|s| (s.0, s.0 + s.1));
    let update = func("vrs_firmware::update").ok_or("no vrs_firmware::update in the image")?;
    let new = syms
        .iter()
        .find(|s| s.3 == "vrs_monitor::monitor::Monitor::new")
        .map(|s| s.0)
        .ok_or("no Monitor::new in the image")?;
    // Ends of segments: the callers.
    let ends: Vec<(u32, u32)> =
        ["vrs_firmware::replay", "vrs_firmware::__cortex_m_rt_main"].iter().filter_map(|n| func(n)).collect();
    let code: Vec<(u32, u32)> = syms
        .iter()
        .filter(|s| matches!(s.2, 't' | 'T') && s.1 > 0 && !harness(&s.3))
        .map(|s| (s.0, s.0 + s.1))
        .chain(ends.iter().copied())
        .collect();
    let filter: Vec<String> = code.iter().map(|(a, b)| format!("0x{a:x}..0x{:x}", b - 1)).collect();
    let log = tmp.join("trace.log");
    run(
        Command::new("timeout")
            .args(["600", qemu])
            .args(["-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic", "-monitor", "none", "-serial", "none"])
            .args(["-semihosting-config", "enable=on,target=native", "-singlestep", "-d", "exec,nochain"])
            .arg("-dfilter")
            .arg(filter.join(","))
            .arg("-D")
            .arg(&log)
            .arg("-kernel")
            .arg(elf),
        "QEMU trace of the Rust image",
    )?;
    // Segments: from an entry of `update` or `Monitor::new` to the next address in a caller.
    let file = std::fs::File::open(&log).map_err(|e| format!("{}: {e}", log.display()))?;
    let mut segments: Vec<(bool, Vec<u32>)> = Vec::new();
    let mut open = false;
    for line in std::io::BufReader::new(file).lines() {
        let line = line.map_err(|e| e.to_string())?;
        // "Trace 0: 0x... [00800408/000047fc/00000010/ff000201] symbol"
        let Some(pc) =
            line.split_once('[').and_then(|(_, r)| r.get(9..17)).and_then(|h| u32::from_str_radix(h, 16).ok())
        else {
            continue;
        };
        if pc == update.0 || pc == new {
            segments.push((pc == new, Vec::new()));
            open = true;
        } else if ends.iter().any(|(a, b)| (*a..*b).contains(&pc)) {
            open = false;
        }
        if open {
            if let Some(s) = segments.last_mut() {
                s.1.push(pc);
            }
        }
    }
    std::fs::remove_file(&log).ok();
    let updates: Vec<&Vec<u32>> = segments.iter().filter(|s| !s.0).map(|s| &s.1).collect();
    let startups: Vec<&Vec<u32>> = segments.iter().filter(|s| s.0).map(|s| &s.1).collect();
    let n = vrs_canned::LEN;
    if updates.len() != 2 * n || startups.is_empty() {
        return Err(format!(
            "the trace has {} updates and {} start-ups, not {} and 2",
            updates.len(),
            startups.len(),
            2 * n
        ));
    }
    let mut pcs: Vec<u32> = segments.iter().flat_map(|s| s.1.iter().copied()).collect();
    pcs.sort_unstable();
    pcs.dedup();
    let chains = chains(elf, &pcs)?;
    let dis = disassembly(elf)?;
    let breakdown = |index: usize, seg: &[u32], stages: &[(&str, &[&str])]| {
        let mut by: BTreeMap<usize, (u64, u64, u64)> = BTreeMap::new();
        let mut last = stages.len() - 1;
        for (k, pc) in seg.iter().enumerate() {
            let st = chains.get(pc).and_then(|c| stage_of(c, stages)).unwrap_or(last);
            last = st;
            let (m, ops, size) = dis.get(pc).cloned().unwrap_or_default();
            let taken = seg.get(k + 1).is_some_and(|next| *next != pc + size);
            let e = by.entry(st).or_default();
            e.0 += 1;
            e.1 += cycles(&m, &ops, taken, 2, 12);
            e.2 += cycles(&m, &ops, taken, 3, 12);
        }
        let shares: Vec<Share> = by
            .iter()
            .map(|(k, v)| Share {
                stage: stages[*k].0.to_string(),
                insns: v.0,
                cycles_estimate: v.1,
                cycles_bound: v.2,
            })
            .collect();
        Breakdown {
            index,
            insns: shares.iter().map(|s| s.insns).sum(),
            cycles_estimate: shares.iter().map(|s| s.cycles_estimate).sum(),
            cycles_bound: shares.iter().map(|s| s.cycles_bound).sum(),
            stages: shares,
        }
    };
    let worst = |segs: &[&Vec<u32>]| {
        let i = (0..segs.len()).max_by_key(|&i| (segs[i].len(), std::cmp::Reverse(i))).unwrap_or(0);
        breakdown(i, segs[i], &UPDATE_STAGES)
    };
    let flash = flash_by_symbol(&syms, &harness_syms);
    Ok(Traced {
        staggered: worst(&updates[..n]),
        every_sample: worst(&updates[n..]),
        staggered_insns: updates[..n].iter().map(|s| s.len() as u64).collect(),
        startup: breakdown(0, startups[0], &STARTUP_STAGES),
        flash,
    })
}

/// The library's symbols (those the image without the monitor lacks) by size: the tables,
/// the ten largest functions, the rest of the code and constants.
fn flash_by_symbol(syms: &[(u32, u32, char, String)], harness: &std::collections::HashSet<String>) -> Vec<FlashItem> {
    let lib = |n: &str| !harness.contains(n);
    let mut tables = BTreeMap::new();
    let (mut code, mut other_code, mut other_data) = (Vec::new(), 0u64, 0u64);
    for (_, size, kind, name) in syms.iter().filter(|s| s.1 > 0 && matches!(s.2, 't' | 'T' | 'r' | 'R') && lib(&s.3)) {
        let size = u64::from(*size);
        if name.contains("K_RING") {
            *tables.entry("ring-field table k_ring (f, ∂f/∂a, ∂f/∂b, ∂²f/∂a∂b, axes)").or_insert(0) += size;
        } else if name.contains("dauphin_tables") {
            *tables.entry("boundary tables (the integrator's, Dauphin)").or_insert(0) += size;
        } else if matches!(kind, 't' | 'T') {
            code.push((name.clone(), size));
        } else {
            other_data += size;
        }
    }
    code.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let mut items: Vec<FlashItem> =
        tables.into_iter().map(|(k, v)| FlashItem { what: k.to_string(), bytes: v }).collect();
    for (i, (name, size)) in code.iter().enumerate() {
        if i < 10 {
            items.push(FlashItem { what: format!("`{name}`"), bytes: *size });
        } else {
            other_code += size;
        }
    }
    items.push(FlashItem { what: format!("{} other functions", code.len().saturating_sub(10)), bytes: other_code });
    items
        .push(FlashItem { what: "other constants (libm's tables, the CRC table, literals)".into(), bytes: other_data });
    items
}

/// Core clock of the time figures (an STM32F4-class Cortex-M4F at its top speed), Hz.
pub const CLOCK_HZ: f64 = 168.0e6;

fn table(md: &mut String, b: &Breakdown) {
    use std::fmt::Write as _;
    md.push_str("| stage | instructions | share | cycles, estimate | cycles, bound |\n|---|---|---|---|---|\n");
    for s in &b.stages {
        let share = 100.0 * s.insns as f64 / b.insns.max(1) as f64;
        writeln!(md, "| {} | {} | {share:.1} % | {} | {} |", s.stage, s.insns, s.cycles_estimate, s.cycles_bound).ok();
    }
    writeln!(md, "| total | {} | 100 % | {} | {} |", b.insns, b.cycles_estimate, b.cycles_bound).ok();
}

fn time(b: &Breakdown) -> String {
    let us = |c: u64| c as f64 / CLOCK_HZ * 1e6;
    let (e, w) = (us(b.cycles_estimate), us(b.cycles_bound));
    format!(
        "at {:.0} MHz {e:.1} µs estimated, {w:.1} µs bound: {:.3} % (bound {:.3} %) of a 50 Hz control cycle, \
         {:.2} % (bound {:.2} %) of a 400 Hz one",
        CLOCK_HZ / 1e6,
        e / 200.0,
        w / 200.0,
        e / 25.0,
        w / 25.0
    )
}

/// The trace's figures as Markdown sections of TARGET.md.
pub fn figures_md(t: &Traced, sys_tick_worst: (u64, u64), flash_share: u64) -> String {
    use std::fmt::Write as _;
    let mut md = String::from(
        "\n## Rust image: where the update's instructions go\n\n\
         An instruction trace of the same image under QEMU (`-singlestep -d exec,nochain`, filtered to the\n\
         library's code and the out-of-line `update`), cut at each entry of the update and of\n\
         `Monitor::new`. Every executed instruction is attributed to the stage whose code it is, by\n\
         the DWARF inline chain of its address (`arm-none-eabi-addr2line -i`; an out-of-line helper\n\
         such as `sqrtf` or `memcpy` counts in the stage that called it): the instruction counts are\n\
         exact, not sampled. Cycles: each executed instruction costed by its mnemonic with the\n\
         Cortex-M4 TRM's timings (Table 3-1, and Table 7-1 for the FPU: VDIV and VSQRT 14, VMLA/VFMA 3,\n\
         loads and stores 2, LDRD/STRD 3, LDM/STM/PUSH/POP and their VFP forms 1 + N, a taken branch\n\
         1 + P, a not-taken conditional branch 1, SDIV/UDIV at their maximum of 12). The **estimate**\n\
         takes the pipeline refill P as 2; the **bound** takes it as 3, the TRM's maximum, and every\n\
         load and store at its unpipelined 2: an upper bound of the traced path on zero-wait-state\n\
         memory without interrupts (flash wait states, which an STM32F4's ART accelerator hides for\n\
         straight-line code, are outside it).\n",
    );
    writeln!(md, "\n### Staggered tracking, the worst update (update {} of the canned profile)\n", t.staggered.index)
        .ok();
    table(&mut md, &t.staggered);
    // The valid updates (the invalid path is the short one), and those after the first two
    // samples (the filters' and the tracker's first steps start from nothing).
    let valid = |from: usize| {
        let v: Vec<u64> = t.staggered_insns.iter().skip(from).copied().filter(|n| *n > 1000).collect();
        (v.iter().min().copied().unwrap_or(0), v.iter().max().copied().unwrap_or(0))
    };
    let ((lo, hi), (lo3, hi3)) = (valid(0), valid(2));
    writeln!(
        md,
        "\n- The trace counts {} instructions where SysTick counts {} (the difference is the call and the\n  \
         timer reads around it). Traced valid updates: {lo} to {hi} instructions; from the third sample on\n  \
         (the first two start the filters and the tracker) {lo3} to {hi3}, within {:.1} % of the worst.\n\
         - Worst update {}.",
        t.staggered.insns,
        sys_tick_worst.0,
        100.0 * (hi3 - lo3) as f64 / hi3.max(1) as f64,
        time(&t.staggered)
    )
    .ok();
    writeln!(md, "\n### Every-sample tracking, the worst update (update {})\n", t.every_sample.index).ok();
    table(&mut md, &t.every_sample);
    writeln!(
        md,
        "\n- The trace counts {} instructions where SysTick counts {}.\n- Worst update {}.",
        t.every_sample.insns,
        sys_tick_worst.1,
        time(&t.every_sample)
    )
    .ok();
    md.push_str("\n### Start-up (`Monitor::new`: the tables' checks and the tracker's bounds)\n\n");
    table(&mut md, &t.startup);
    // The stages that grow with the tables: the CRC with the words, the format checks with the
    // region tables (2 per C_T node and Johnson 2005's), the decoding and the hover clearance
    // with the node tables (2 per C_T node).
    let stage = |name: &str| t.startup.stages.iter().find(|s| s.stage.starts_with(name)).map_or(0, |s| s.insns) as f64;
    let (n, words) = (vrs_monitor::CT_NODES as f64, (vrs_monitor::TABLE_WORDS - 1) as f64);
    let region_words = vrs_monitor::monitor::boundaries::REGION_WORDS as f64;
    let per_node = stage("CRC") / words * (2.0 * region_words + 1.0)
        + stage("region") / (2.0 * n + 1.0) * 2.0
        + (stage("decoding") + stage("hover")) / n;
    let fixed = t.startup.insns as f64 - n * per_node;
    writeln!(
        md,
        "\nThe start-up grows linearly with the tables: the CRC costs {:.1} instructions a word, the format checks\n\
         {:.1} a region table, the decoding and the hover clearance {:.1} a node table; a C_T node (2 region\n\
         tables of {} words and its C_T word) therefore costs {per_node:.0} instructions, and the start-up is\n\
         {fixed:.0} + {per_node:.0} × C_T nodes ({} at {}; {:.0} at 8 and {:.0} at 32 nodes by the same fit).\n\
         The fit is from the per-word and per-table costs the trace measures at this table's size: the layout\n\
         fixes the node count, so no second size is built.",
        stage("CRC") / words,
        stage("region") / (2.0 * n + 1.0),
        (stage("decoding") + stage("hover")) / (2.0 * n),
        region_words,
        t.startup.insns,
        vrs_monitor::CT_NODES,
        fixed + 8.0 * per_node,
        fixed + 32.0 * per_node,
    )
    .ok();
    md.push_str("\n### The library's flash by symbol\n\n| symbol or group | bytes |\n|---|---|\n");
    for f in &t.flash {
        writeln!(md, "| {} | {} |", f.what, f.bytes).ok();
    }
    let sum: u64 = t.flash.iter().map(|f| f.bytes).sum();
    writeln!(
        md,
        "\nThe symbols the image without the monitor lacks (the harness's `replay` loop among them) total\n\
         {sum} B; the library's measured share is {flash_share} B (the difference: alignment)."
    )
    .ok();
    md
}
