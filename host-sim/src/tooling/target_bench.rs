//! `host-sim target-bench`: builds the two firmware images — the Rust one (host-sim/firmware)
//! and the C one (ffi/firmware: a C `main` built with Debian's gcc-arm-none-eabi and newlib,
//! linking the C ABI's static library) — runs each under QEMU (mps2-an386, Cortex-M4F,
//! `-icount shift=10`), parses the per-update instruction counts and outputs, replays the same
//! canned profile on the host and compares them update by update, and reports instructions
//! per input class, stack, flash and RAM against the budgets.

use clap::Args as ClapArgs;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use vrs_canned as canned;
use vrs_monitor::{Monitor, MonitorConfig, Outputs, Tracking};

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
    /// Exit non-zero when a budgeted figure exceeds host-sim/firmware/budgets.toml.
    #[arg(long)]
    pub check_budgets: bool,
    /// Also write the figures as Markdown to this file (CI writes host-sim/figures/TARGET.md
    /// and checks it is unchanged: the counts are deterministic under -icount).
    #[arg(long)]
    pub figures: Option<PathBuf>,
    /// C cross-compiler for the C image.
    #[arg(long, default_value = "arm-none-eabi-gcc")]
    pub arm_cc: String,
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
    pub init_insns_max: u64,
    pub init_stack_bytes: u64,
}

impl Budgets {
    /// host-sim/firmware/budgets.toml, checked against the budgets the C header states (its
    /// `VRS_*_BUDGET` constants: an integrator sizes a task from them).
    pub fn read() -> Result<Budgets, String> {
        let b: Budgets = toml::from_str(
            &std::fs::read_to_string(repo().join("host-sim/firmware/budgets.toml"))
                .map_err(|e| format!("cannot read budgets.toml: {e}"))?,
        )
        .map_err(|e| format!("budgets.toml: {e}"))?;
        let header = std::fs::read_to_string(repo().join("ffi/include/vrs_monitor.h"))
            .map_err(|e| format!("cannot read ffi/include/vrs_monitor.h: {e}"))?;
        for (name, want) in [
            ("VRS_UPDATE_INSTRUCTIONS_BUDGET", b.insns_max),
            ("VRS_UPDATE_STACK_BUDGET_BYTES", b.stack_bytes),
            ("VRS_INIT_INSTRUCTIONS_BUDGET", b.init_insns_max),
            ("VRS_INIT_STACK_BUDGET_BYTES", b.init_stack_bytes),
        ] {
            let got = header
                .lines()
                .find_map(|l| l.strip_prefix(&format!("#define {name} ")))
                .and_then(|v| v.trim().parse::<u64>().ok());
            if got != Some(want) {
                return Err(format!(
                    "ffi/include/vrs_monitor.h: {name} is {got:?}, budgets.toml's is {want} (the header states the \
                     budgets: change ffi/src/lib.rs and regenerate it)"
                ));
            }
        }
        Ok(b)
    }
}

#[derive(Serialize, Clone, Debug)]
pub struct ClassStats {
    pub min: u64,
    pub median: u64,
    pub max: u64,
    pub updates: usize,
}

/// One replay of the canned profile on the target.
#[derive(Serialize, Debug)]
pub struct Run {
    /// The monitor's tracking.
    pub tracking: String,
    pub insns_max: u64,
    pub insns_median: u64,
    pub insns_by_class: BTreeMap<String, ClassStats>,
    /// Stack used by `update` below its caller's SP, bytes.
    pub stack_bytes: u64,
    pub outputs_match: bool,
    pub mismatches: Vec<String>,
    pub updates: usize,
}

/// One firmware image.
#[derive(Serialize, Debug)]
pub struct Image {
    pub name: String,
    /// Instructions of the start-up (once at configuration: the tables' checks).
    pub insns_init: u64,
    /// Stack used by the start-up below its caller's SP, bytes.
    pub stack_init_bytes: u64,
    /// The library's share of the image (the image minus the same image without the monitor).
    pub flash_bytes: u64,
    /// The library's static RAM plus the monitor's state, bytes.
    pub ram_bytes: u64,
    pub runs: Vec<Run>,
    /// Whether the budgeted run (staggered tracking) and the image's sizes are inside the
    /// budgets.
    pub within_budgets: bool,
}

#[derive(Serialize, Debug)]
pub struct Out {
    pub images: Vec<Image>,
    pub budgets: Budgets,
    /// How outputs compare.
    pub comparison: String,
    pub within_budgets: bool,
    pub outputs_match: bool,
    /// The Rust image's instruction trace: stages, cycles, start-up, flash by symbol.
    pub traced: super::target_trace::Traced,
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

/// (flash = code, constants, vectors and the load image of .data; ram = .data + .bss) of an
/// ELF, bytes.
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
            ".vector_table" | ".vectors" | ".text" | ".rodata" | ".ARM.exidx" => flash += size,
            ".data" => {
                flash += size;
                ram += size;
            }
            ".bss" | ".uninit" => ram += size,
            _ => {}
        }
    }
    Ok((flash, ram))
}

/// Builds the Rust image (host-sim/firmware), full or baseline.
fn build_rust(baseline: bool) -> Result<PathBuf, String> {
    let firmware = repo().join("host-sim/firmware");
    let mut c = Command::new("cargo");
    c.current_dir(&firmware).args(["build", "--release", "--quiet"]);
    let fast = cfg!(feature = "fast-math");
    let sub = format!("{}{}", if baseline { "baseline" } else { "full" }, if fast { "-fast-math" } else { "" });
    c.args(["--target-dir", &format!("target/{sub}")]);
    let features: Vec<&str> =
        [(baseline, "baseline"), (fast, "fast-math")].iter().filter(|f| f.0).map(|f| f.1).collect();
    if !features.is_empty() {
        c.args(["--features", &features.join(",")]);
    }
    run(&mut c, &format!("building the Rust firmware ({sub})"))?;
    Ok(firmware.join(format!("target/{sub}/thumbv7em-none-eabihf/release/vrs-firmware")))
}

/// The canned profile as a C header for the C image: per sample the class and the words of
/// `vrs_canned::c_abi_row` (dt, vx, vz, thrust source, thrust, mass, load factor, density,
/// rotor speed).
fn canned_header() -> String {
    let mut s = String::from(
        "/* The canned profile (crate vrs-canned), written by host-sim target-bench; do not edit. */\n\
         #include <stdint.h>\n",
    );
    writeln!(s, "#define VRS_CANNED_LEN {}", canned::LEN).ok();
    s.push_str("static const struct {\n    uint32_t cls;\n    uint32_t words[9];\n} vrs_canned[VRS_CANNED_LEN] = {\n");
    for i in 0..canned::LEN {
        let class = canned::sample(i).0;
        let words: Vec<String> = canned::c_abi_row(i).iter().map(|v| format!("0x{v:08x}u")).collect();
        writeln!(s, "    {{{class}u, {{{}}}}},", words.join(", ")).ok();
    }
    s.push_str("};\n");
    s
}

/// The flags a C program for a Cortex-M4F compiles with beside `libvrs_monitor_ffi.a` (built for
/// thumbv7em-none-eabihf: hard-float ABI, single-precision FPU): the C image's, and the README's
/// command line (a CLI test checks it quotes these).
pub const C_TARGET_FLAGS: [&str; 6] =
    ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", "-std=c17", "-O2"];

/// Builds the C image (ffi/firmware) with `cc`, full or baseline.
fn build_c(cc: &str, baseline: bool) -> Result<PathBuf, String> {
    let root = repo();
    let ffi = root.join("ffi");
    let out = root.join("target/tmp/c-firmware");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    std::fs::write(out.join("canned_profile.h"), canned_header()).map_err(|e| e.to_string())?;
    let elf = out.join(if baseline { "baseline.elf" } else { "image.elf" });
    let mut c = Command::new(cc);
    c.args(C_TARGET_FLAGS)
        .args(["-g", "-Wall", "-Wextra", "-Werror", "-pedantic", "-ffunction-sections", "-fdata-sections"])
        .arg("-I")
        .arg(ffi.join("include"))
        .arg("-I")
        .arg(&out)
        .arg(ffi.join("firmware/main.c"))
        .arg(ffi.join("firmware/startup.c"));
    if baseline {
        c.arg("-DVRS_BASELINE");
    } else {
        c.arg(ffi.join("tests/dauphin_tables.c"))
            .arg(ffi.join("target/thumbv7em-none-eabihf/release/libvrs_monitor_ffi.a"));
    }
    c.arg("-T")
        .arg(ffi.join("firmware/mps2-an386.ld"))
        .args(["-nostartfiles", "--specs=nano.specs", "--specs=rdimon.specs", "-Wl,--gc-sections", "-lm", "-o"])
        .arg(&elf);
    run(&mut c, &format!("building the C firmware with {cc}{}", if baseline { " (baseline)" } else { "" }))?;
    Ok(elf)
}

/// Runs an image under QEMU; its semihosting output.
fn qemu_run(q: &str, elf: &Path) -> Result<String, String> {
    run(
        Command::new("timeout")
            .args(["300", q])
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
            .arg(elf),
        &format!("QEMU run of {}", elf.display()),
    )
}

fn median(v: &mut [u64]) -> u64 {
    v.sort_unstable();
    v.get(v.len() / 2).copied().unwrap_or(0)
}

fn to_insns(ticks: u64) -> u64 {
    (ticks as f64 * TICK_NS / INSN_NS).round() as u64
}

/// The Dauphin monitor on the host, with `tracking`.
fn host(tracking: Tracking) -> Result<Monitor<'static>, String> {
    crate::monitors::rvm(MonitorConfig { tracking, ..MonitorConfig::DAUPHIN })
}

/// The `tag` lines of `text` (one per update) against the host's monitor.
fn parse_run(text: &str, tag: &str, tracking: Tracking, stack_bytes: u64) -> Result<Run, String> {
    let mut m = host(tracking)?;
    let mut by_class: BTreeMap<usize, Vec<u64>> = BTreeMap::new();
    let (mut all, mut mismatches, mut seen) = (Vec::new(), Vec::new(), 0usize);
    let hex = |v: Option<f32>| v.map_or("none".to_string(), |x| format!("{:08x}", x.to_bits()));
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.first() != Some(&tag) || f.len() != 10 {
            continue;
        }
        let i: usize = f[1].parse().map_err(|_| format!("bad line `{line}`"))?;
        let class: usize = f[2].parse().map_err(|_| format!("bad line `{line}`"))?;
        let insns = to_insns(f[3].parse().map_err(|_| format!("bad line `{line}`"))?);
        by_class.entry(class).or_default().push(insns);
        all.push(insns);
        let (_, dt, inputs) = canned::sample(i);
        let o: Outputs = m.update(dt, &inputs);
        let want = [
            (o.level as u8).to_string(),
            u8::from(o.johnson_2005_inside).to_string(),
            format!("{:08x}", o.criteria.warning.nu.to_bits()),
            format!("{:08x}", o.criteria.caution.nu.to_bits()),
            hex(o.criteria.caution.descent_margin_m_s),
            hex(o.criteria.warning.descent_margin_m_s),
        ];
        for (k, (got, w)) in f[4..].iter().zip(want.iter()).enumerate() {
            if *got != w {
                let name = ["level", "johnson_2005", "nu_2", "nu_3", "margin_caution", "margin_warning"][k];
                mismatches.push(format!("update {i} ({}): {name} target {got}, host {w}", canned::CLASSES[class]));
            }
        }
        seen += 1;
    }
    if seen != canned::LEN {
        return Err(format!("the firmware printed {seen} of {} `{tag}` updates:\n{text}", canned::LEN));
    }
    let insns_max = all.iter().copied().max().unwrap_or(0);
    let insns_median = median(&mut all);
    Ok(Run {
        tracking: format!("{tracking:?}"),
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
        stack_bytes,
        outputs_match: mismatches.is_empty(),
        mismatches,
        updates: seen,
    })
}

/// The value of the line `KEY <n>`.
fn value(text: &str, key: &str) -> u64 {
    text.lines()
        .find_map(|l| l.strip_prefix(key).and_then(|v| v.strip_prefix(' ')).and_then(|v| v.trim().parse().ok()))
        .unwrap_or(0)
}

/// An image's figures from its full and baseline ELFs and its output.
fn image(name: &str, full: &Path, base: &Path, text: &str, runs: Vec<Run>, budgets: &Budgets) -> Result<Image, String> {
    if !text.lines().any(|l| l.trim() == "E") {
        return Err(format!("the {name} image did not finish:\n{text}"));
    }
    let (flash_full, ram_full) = sizes(full)?;
    let (flash_base, ram_base) = sizes(base)?;
    let flash_bytes = flash_full.saturating_sub(flash_base);
    // The Rust image's monitor is a local of its `main`: its size as the target build has it
    // (the `M` line); the C image's storage is the static `monitor`, counted in .bss.
    let ram_bytes = ram_full.saturating_sub(ram_base) + if name == "Rust" { value(text, "M") } else { 0 };
    let budgeted = &runs[0];
    let (insns_init, stack_init_bytes) = (to_insns(value(text, "N")), value(text, "SN"));
    let within_budgets = budgeted.insns_max <= budgets.insns_max
        && budgeted.stack_bytes <= budgets.stack_bytes
        && flash_bytes <= budgets.flash_bytes
        && ram_bytes <= budgets.ram_bytes
        && insns_init <= budgets.init_insns_max
        && stack_init_bytes <= budgets.init_stack_bytes;
    Ok(Image { name: name.to_string(), insns_init, stack_init_bytes, flash_bytes, ram_bytes, runs, within_budgets })
}

pub fn bench(arm_cc: &str) -> Result<Out, String> {
    let budgets = Budgets::read()?;
    let q = qemu()?;
    // The Rust image: staggered (budgeted), then every sample.
    eprintln!("target-bench: building the Rust image (host-sim/firmware, with and without the monitor)");
    let (full, base) = (build_rust(false)?, build_rust(true)?);
    eprintln!("target-bench: running the Rust image under QEMU");
    let text = qemu_run(&q, &full)?;
    let runs = vec![
        parse_run(&text, "U", Tracking::Staggered, value(&text, "S"))?,
        parse_run(&text, "V", Tracking::EverySample, value(&text, "SV"))?,
    ];
    let rust = image("Rust", &full, &base, &text, runs, &budgets)?;
    eprintln!("target-bench: tracing the Rust image under QEMU (every executed instruction)");
    let tmp = repo().join("target/tmp");
    std::fs::create_dir_all(&tmp).map_err(|e| e.to_string())?;
    let traced = super::target_trace::trace(&q, &full, &base, &tmp)?;
    // The C image: the C ABI's library for the target, then the C program.
    let mut lib = Command::new("cargo");
    lib.current_dir(repo().join("ffi")).args(["build", "--release", "--quiet", "--target", "thumbv7em-none-eabihf"]);
    if cfg!(feature = "fast-math") {
        lib.args(["--features", "fast-math"]);
    }
    eprintln!("target-bench: building the C ABI for thumbv7em-none-eabihf and the C image (ffi/firmware)");
    run(&mut lib, "building the C ABI for thumbv7em-none-eabihf")?;
    let (full, base) = (build_c(arm_cc, false)?, build_c(arm_cc, true)?);
    eprintln!("target-bench: running the C image under QEMU");
    let text = qemu_run(&q, &full)?;
    let runs = vec![parse_run(&text, "U", Tracking::Staggered, value(&text, "S"))?];
    let c = image("C", &full, &base, &text, runs, &budgets)?;
    let images = vec![rust, c];
    let within_budgets = images.iter().all(|i| i.within_budgets);
    let outputs_match = images.iter().flat_map(|i| &i.runs).all(|r| r.outputs_match);
    Ok(Out {
        images,
        budgets,
        comparison: "levels equal; ν and descent margins bit-identical (both sides are IEEE-754 single precision \
                     with the same operation order; libm's sqrtf is correctly rounded on both)"
            .into(),
        within_budgets,
        outputs_match,
        traced,
    })
}

/// The figures as Markdown (`--figures`).
fn figures_md(out: &Out) -> String {
    let mut md = String::from(
        "# Emulated Cortex-M4F figures\n\n\
         Generated by `host-sim target-bench --figures host-sim/figures/TARGET.md` (do not edit; CI\n\
         checks that the command reproduces this file). QEMU mps2-an386, `-icount shift=10`; two\n\
         firmware images of the Dauphin monitor (`vrs_monitor::Monitor`, `MonitorConfig::DAUPHIN`,\n\
         calibrated constants, started with `Monitor::new` from the ground-generated tables)\n\
         replaying the canned profile: the Rust image `host-sim/firmware` (built with\n\
         `-C target-cpu=cortex-m4`), and the C image `ffi/firmware` (a C `main` built with\n\
         gcc-arm-none-eabi and newlib, linking `libvrs_monitor_ffi.a`, built for any\n\
         `thumbv7em-none-eabihf` core, and `ffi/tests/dauphin_tables.c`). Each update is an\n\
         out-of-line call, timed by SysTick reads around it. The budgets\n\
         (`host-sim/firmware/budgets.toml`) hold for the staggered tracking, the configuration's.\n",
    );
    for img in &out.images {
        for r in &img.runs {
            writeln!(
                md,
                "\n## {} image, {} tracking\n\n| class | min | median | max |\n|---|---|---|---|",
                img.name,
                r.tracking.to_lowercase().replace("everysample", "every-sample")
            )
            .ok();
            for (c, s) in &r.insns_by_class {
                writeln!(md, "| {c} | {} | {} | {} |", s.min, s.median, s.max).ok();
            }
            let valid: Vec<&ClassStats> =
                r.insns_by_class.iter().filter(|(c, _)| *c != "invalid").map(|(_, s)| s).collect();
            let least = valid.iter().map(|s| s.min).min().unwrap_or(0);
            let spread = if r.insns_max > 0 { 100.0 * (r.insns_max - least) as f64 / r.insns_max as f64 } else { 0.0 };
            writeln!(
                md,
                "\n- Instructions per update: median {}, worst {}{}; every valid class within {spread:.1} % of the \
                 worst (least valid {least}).\n- Stack: update {} B below its caller's SP{}.\n\
                 - Outputs against the x86 host over {} updates: {}.",
                r.insns_median,
                r.insns_max,
                if r.tracking == "Staggered" { format!(" (budget {})", out.budgets.insns_max) } else { String::new() },
                r.stack_bytes,
                if r.tracking == "Staggered" {
                    format!(" (budget {})", out.budgets.stack_bytes)
                } else {
                    String::new()
                },
                r.updates,
                if r.outputs_match { "match" } else { "DIFFER" }
            )
            .ok();
        }
        writeln!(
            md,
            "\n{} image: start-up (once, the tables' checks) {} instructions (budget {}), {} B of stack (budget \
             {}); the library's share of the image {} B of flash (budget {}), {} B of RAM (budget {}{}).",
            img.name,
            img.insns_init,
            out.budgets.init_insns_max,
            img.stack_init_bytes,
            out.budgets.init_stack_bytes,
            img.flash_bytes,
            out.budgets.flash_bytes,
            img.ram_bytes,
            out.budgets.ram_bytes,
            if img.name == "Rust" {
                ": static data and the monitor's state"
            } else {
                ": static data and the caller's `VrsMonitor` storage"
            }
        )
        .ok();
    }
    writeln!(md, "\nComparison: {}.", out.comparison).ok();
    let rust = &out.images[0];
    let worst = |k: usize| rust.runs.get(k).map_or(0, |r| r.insns_max);
    md.push_str(&super::target_trace::figures_md(&out.traced, (worst(0), worst(1)), rust.flash_bytes));
    md
}

pub fn run_cmd(a: &Args) -> Result<u8, String> {
    let out = bench(&a.arm_cc)?;
    if let Some(path) = &a.figures {
        std::fs::write(path, figures_md(&out)).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
    } else {
        print!("{}", figures_md(&out));
        for m in out.images.iter().flat_map(|i| &i.runs).flat_map(|r| &r.mismatches).take(10) {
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
