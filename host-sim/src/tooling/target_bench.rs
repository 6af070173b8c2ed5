//! `host-sim target-bench`: builds the firmware image (host-sim/firmware), runs it under QEMU
//! (mps2-an386, Cortex-M4F, `-icount shift=10`), parses its per-update instruction counts and
//! outputs, replays the same canned profile on the host and compares them update by update,
//! and reports instructions per input class, stack, flash and RAM against the budgets.

use clap::Args as ClapArgs;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use vrs_canned as canned;
use vrs_monitor::monitor::{BoundaryTables, CyclicMonitor, MonitorConfig, RvmMonitor};

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Exit non-zero when a figure exceeds host-sim/firmware/budgets.toml.
    #[arg(long)]
    pub check_budgets: bool,
    /// The firmware's monitor: `ground` (`CyclicMonitor::from_tables` with the generated
    /// `host-sim/firmware/src/dauphin_tables.rs`: the 3 000-instruction update, the default) or
    /// `search` (`RvmMonitor::new_rvm`: the boundary search at start-up, criteria every sample).
    #[arg(long, value_enum, default_value = "ground")]
    pub image: Image,
    /// Also write the figures as Markdown to this file (CI writes host-sim/figures/TARGET.md
    /// and checks it is unchanged: the counts are deterministic under -icount).
    #[arg(long)]
    pub figures: Option<PathBuf>,
}

/// Which start-up the firmware image uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Image {
    /// Ground-generated tables (`from_tables`).
    Ground,
    /// The boundary search at start-up (`new_rvm`).
    Search,
}

/// SysTick period (25 MHz core clock) and the virtual time of one instruction under
/// `-icount shift=10`, ns.
const TICK_NS: f64 = 40.0;
const INSN_NS: f64 = 1024.0;

#[derive(Deserialize, Serialize, Clone, Debug)]
pub struct Budgets {
    pub insns_max: u64,
    pub stack_bytes: u64,
    pub flash_bytes: u64,
    pub ram_bytes: u64,
}

#[derive(Serialize, Clone, Debug)]
pub struct ClassStats {
    pub min: u64,
    pub median: u64,
    pub max: u64,
    pub updates: usize,
}

#[derive(Serialize, Debug)]
pub struct Out {
    pub insns_max: u64,
    pub insns_median: u64,
    pub insns_by_class: BTreeMap<String, ClassStats>,
    /// The image's start-up (`from_tables` or `new_rvm`).
    pub image: Image,
    /// Instructions of the start-up (once at configuration): `from_tables` (the CRC and
    /// checks) or `new_rvm` (the boundary search).
    pub insns_new: u64,
    /// Stack used by `update` below its caller's SP, bytes (the budgeted figure).
    pub stack_bytes: u64,
    /// Stack used by the start-up (once, at configuration) below its caller's SP, bytes.
    pub stack_new_bytes: u64,
    pub flash_bytes: u64,
    pub ram_bytes: u64,
    pub outputs_match: bool,
    /// How outputs compare: levels equal, ν and margins bit-identical.
    pub comparison: String,
    pub mismatches: Vec<String>,
    pub budgets: Budgets,
    pub within_budgets: bool,
    pub updates: usize,
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn run(cmd: &mut Command, what: &str) -> Result<String, String> {
    let out = cmd.output().map_err(|e| format!("{what}: cannot start: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{what} failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The QEMU binary: $QEMU, else the cache of .ci/fetch-qemu.sh (fetched on first use).
fn qemu() -> Result<String, String> {
    if let Ok(q) = std::env::var("QEMU") {
        return Ok(q);
    }
    let script = repo().join(".ci/fetch-qemu.sh");
    Ok(run(Command::new("bash").arg(script), "fetching qemu-system-arm")?.trim().to_string())
}

fn tool(name: &str) -> Result<PathBuf, String> {
    let sysroot = run(Command::new("rustc").args(["--print", "sysroot"]), "rustc --print sysroot")?;
    let dir = Path::new(sysroot.trim()).join("lib/rustlib/x86_64-unknown-linux-gnu/bin").join(name);
    if dir.exists() {
        Ok(dir)
    } else {
        Err(format!("{name} not found (rustup component add llvm-tools)"))
    }
}

/// (flash = .text + .rodata + .vector_table, ram = .data + .bss) of an ELF, bytes.
fn sizes(elf: &Path) -> Result<(u64, u64), String> {
    let out = run(Command::new(tool("llvm-size")?).arg("-A").arg(elf), "llvm-size")?;
    let (mut flash, mut ram) = (0, 0);
    for line in out.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 2 {
            continue;
        }
        let size: u64 = f[1].parse().unwrap_or(0);
        match f[0] {
            ".vector_table" | ".text" | ".rodata" => flash += size,
            ".data" | ".bss" | ".uninit" => ram += size,
            _ => {}
        }
    }
    Ok((flash, ram))
}

fn build(firmware: &Path, baseline: bool, image: Image) -> Result<PathBuf, String> {
    let mut c = Command::new("cargo");
    c.current_dir(firmware).args(["build", "--release", "--quiet"]);
    let fast = cfg!(feature = "fast-math");
    let search = image == Image::Search && !baseline;
    let sub = format!(
        "{}{}{}",
        if baseline { "baseline" } else { "full" },
        if search { "-search" } else { "" },
        if fast { "-fast-math" } else { "" }
    );
    c.args(["--target-dir", &format!("target/{sub}")]);
    let features: Vec<&str> =
        [(baseline, "baseline"), (search, "search"), (fast, "fast-math")].iter().filter(|f| f.0).map(|f| f.1).collect();
    if !features.is_empty() {
        c.args(["--features", &features.join(",")]);
    }
    run(&mut c, &format!("building the firmware ({sub})"))?;
    Ok(firmware.join(format!("target/{sub}/thumbv7em-none-eabihf/release/vrs-firmware")))
}

/// The host's monitor of the same type as the image's, as an update function.
type HostMonitor = Box<dyn FnMut(f32, &vrs_monitor::Inputs) -> vrs_monitor::Outputs>;

/// The firmware's ground tables, recomputed here as `host-sim boundary --emit` computes them
/// (the freshness check in CI makes the file agree).
fn ground_tables() -> Result<&'static BoundaryTables, String> {
    let c = MonitorConfig::DAUPHIN;
    let model = c.model.rvm().copied().ok_or("the Dauphin configuration's model is the RVM")?;
    let t = crate::science::emit_tables::compute(&c.rotor, model, c.ct_range())?;
    Ok(Box::leak(Box::new(t)))
}

fn median(v: &mut [u64]) -> u64 {
    v.sort_unstable();
    v.get(v.len() / 2).copied().unwrap_or(0)
}

fn to_insns(ticks: u64) -> u64 {
    (ticks as f64 * TICK_NS / INSN_NS).round() as u64
}

pub fn bench(image: Image) -> Result<Out, String> {
    let firmware = repo().join("host-sim/firmware");
    let budgets: Budgets = toml::from_str(
        &std::fs::read_to_string(firmware.join("budgets.toml"))
            .map_err(|e| format!("cannot read budgets.toml: {e}"))?,
    )
    .map_err(|e| format!("budgets.toml: {e}"))?;
    let elf = build(&firmware, false, image)?;
    let base = build(&firmware, true, image)?;
    let q = qemu()?;
    let text = run(
        Command::new("timeout")
            .args(["300", &q])
            .args([
                "-machine",
                "mps2-an386",
                "-cpu",
                "cortex-m4",
                "-nographic",
                "-monitor",
                "none",
                "-serial",
                "none",
                "-semihosting-config",
                "enable=on,target=native",
                "-icount",
                "shift=10",
                "-kernel",
            ])
            .arg(&elf),
        "QEMU run of the firmware",
    )?;
    // Host replay of the same profile, with the same start-up.
    let mut host: HostMonitor = match image {
        Image::Ground => {
            let mut m =
                CyclicMonitor::from_tables(MonitorConfig::DAUPHIN, ground_tables()?).map_err(|e| e.to_string())?;
            Box::new(move |dt, i| m.update(dt, i))
        }
        Image::Search => {
            let mut m = RvmMonitor::new_rvm(MonitorConfig::DAUPHIN).map_err(|e| e.to_string())?;
            Box::new(move |dt, i| m.update(dt, i))
        }
    };
    let mut by_class: BTreeMap<usize, Vec<u64>> = BTreeMap::new();
    let mut all = Vec::new();
    let mut mismatches = Vec::new();
    let (mut new_ticks, mut stack, mut stack_new, mut seen, mut ended) = (0u64, 0u64, 0u64, 0usize, false);
    let hex = |v: Option<f32>| v.map_or("none".to_string(), |x| format!("{:08x}", x.to_bits()));
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        match f.first().copied() {
            Some("N") => new_ticks = f.get(1).and_then(|v| v.parse().ok()).unwrap_or(0),
            Some("S") => stack = f.get(1).and_then(|v| v.parse().ok()).unwrap_or(0),
            Some("SN") => stack_new = f.get(1).and_then(|v| v.parse().ok()).unwrap_or(0),
            Some("E") => ended = true,
            Some("U") if f.len() == 9 => {
                let i: usize = f[1].parse().map_err(|_| format!("bad line `{line}`"))?;
                let class: usize = f[2].parse().map_err(|_| format!("bad line `{line}`"))?;
                let insns = to_insns(f[3].parse().map_err(|_| format!("bad line `{line}`"))?);
                by_class.entry(class).or_default().push(insns);
                all.push(insns);
                let (_, dt, inputs) = canned::sample(i);
                let o = host(dt, &inputs);
                let want = [
                    (o.level as u8).to_string(),
                    format!("{:08x}", o.criteria.warning.nu.to_bits()),
                    format!("{:08x}", o.criteria.caution.nu.to_bits()),
                    hex(o.criteria.caution.descent_margin_m_s),
                    hex(o.criteria.warning.descent_margin_m_s),
                ];
                for (k, (got, w)) in f[4..].iter().zip(want.iter()).enumerate() {
                    if *got != w {
                        let name = ["level", "nu_2", "nu_3", "margin_caution", "margin_warning"][k];
                        mismatches
                            .push(format!("update {i} ({}): {name} target {got}, host {w}", canned::CLASSES[class]));
                    }
                }
                seen += 1;
            }
            _ => {}
        }
    }
    if !ended || seen != canned::LEN {
        return Err(format!("the firmware printed {seen} of {} updates (ended: {ended}):\n{text}", canned::LEN));
    }
    let (flash_full, ram_full) = sizes(&elf)?;
    let (flash_base, ram_base) = sizes(&base)?;
    let flash_bytes = flash_full.saturating_sub(flash_base);
    let state = match image {
        Image::Ground => std::mem::size_of::<CyclicMonitor>(),
        Image::Search => std::mem::size_of::<RvmMonitor>(),
    };
    let ram_bytes = ram_full.saturating_sub(ram_base) + state as u64;
    let insns_max = all.iter().copied().max().unwrap_or(0);
    let insns_median = median(&mut all.clone());
    let within_budgets = insns_max <= budgets.insns_max
        && stack <= budgets.stack_bytes
        && flash_bytes <= budgets.flash_bytes
        && ram_bytes <= budgets.ram_bytes;
    Ok(Out {
        insns_max,
        insns_median,
        insns_by_class: by_class
            .into_iter()
            .map(|(c, mut v)| {
                let n = v.len();
                let med = median(&mut v);
                (canned::CLASSES[c].to_string(), ClassStats { min: v[0], median: med, max: v[n - 1], updates: n })
            })
            .collect(),
        image,
        insns_new: to_insns(new_ticks),
        stack_bytes: stack,
        stack_new_bytes: stack_new,
        flash_bytes,
        ram_bytes,
        outputs_match: mismatches.is_empty(),
        comparison: "levels equal; ν and descent margins bit-identical (both sides are IEEE-754 single precision with the same operation order; libm's sqrtf is correctly rounded on both)".into(),
        mismatches,
        budgets,
        within_budgets,
        updates: seen,
    })
}

/// The figures as Markdown (`--figures`).
fn figures_md(out: &Out) -> String {
    let valid: Vec<&ClassStats> = out.insns_by_class.iter().filter(|(c, _)| *c != "invalid").map(|(_, s)| s).collect();
    let least = valid.iter().map(|s| s.min).min().unwrap_or(0);
    let spread = if out.insns_max > 0 { 100.0 * (out.insns_max - least) as f64 / out.insns_max as f64 } else { 0.0 };
    let mut md = String::from(
        "# Emulated Cortex-M4F figures\n\n\
         Generated by `host-sim target-bench --figures host-sim/figures/TARGET.md` (do not edit; CI\n\
         checks that the command reproduces this file). QEMU mps2-an386, `-icount shift=10`, the\n\
         firmware image `host-sim/firmware` (`RvmMonitor`, Dauphin, calibrated constants; its\n\
         start-up below) replaying the canned profile.\n\n| class | min | median | max |\n|---|---|---|---|\n",
    );
    for (c, s) in &out.insns_by_class {
        md.push_str(&format!("| {c} | {} | {} | {} |\n", s.min, s.median, s.max));
    }
    md.push_str(&format!(
        "\n- Instructions per `update`: median {}, worst {} (budget {}); every valid class within {:.1} % \
         of the worst (least valid {}).\n\
         - Start-up (once), {}: {} instructions.\n\
         - Stack: `update` {} B below its caller's SP (budget {}), start-up {} B.\n\
         - Library share of the image: {} B of flash (budget {}), {} B of RAM (budget {}).\n\
         - Outputs against the x86 host over {} updates: {} ({}).\n",
        out.insns_median,
        out.insns_max,
        out.budgets.insns_max,
        spread,
        least,
        match out.image {
            Image::Ground => "`CyclicMonitor::from_tables` (CRC-32 and checks of the ground tables)",
            Image::Search => "`RvmMonitor::new_rvm` (the boundary search)",
        },
        out.insns_new,
        out.stack_bytes,
        out.budgets.stack_bytes,
        out.stack_new_bytes,
        out.flash_bytes,
        out.budgets.flash_bytes,
        out.ram_bytes,
        out.budgets.ram_bytes,
        out.updates,
        if out.outputs_match { "match" } else { "DIFFER" },
        out.comparison
    ));
    md
}

pub fn run_cmd(a: &Args) -> Result<u8, String> {
    let out = bench(a.image)?;
    if let Some(path) = &a.figures {
        std::fs::write(path, figures_md(&out)).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
    } else {
        print!("{}", figures_md(&out));
        for m in out.mismatches.iter().take(10) {
            println!("    {m}");
        }
    }
    let fail = (a.check_budgets && !out.within_budgets) || !out.outputs_match;
    if fail {
        eprintln!(
            "target-bench: {}",
            if out.outputs_match { "a budget is exceeded" } else { "target and host outputs differ" }
        );
    }
    Ok(if fail { 1 } else { 0 })
}
