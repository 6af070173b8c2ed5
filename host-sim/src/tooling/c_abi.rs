//! The C ABI's replay test (issue #15; the header is written by the `ffi/header` package):
//! `c-replay` builds the static library, compiles `ffi/tests/replay.c` with the host's C compiler, replays
//! the canned profile through it and compares every output with the Rust monitor's, bit for bit.

use clap::Args as ClapArgs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use vrs_canned as canned;
use vrs_monitor::monitor::CyclicMonitor;
use vrs_monitor::monitor::{MonitorConfig, Thrust};

#[derive(ClapArgs, Debug)]
pub struct ReplayArgs {
    /// C compiler (default: $CC, else cc).
    #[arg(long)]
    pub cc: Option<String>,
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn run(cmd: &mut Command, what: &str) -> Result<(), String> {
    let out = cmd.output().map_err(|e| format!("{what}: cannot start: {e}"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{what} failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

fn hex(v: f32) -> String {
    format!("{:08x}", v.to_bits())
}

pub fn replay_cmd(a: &ReplayArgs) -> Result<u8, String> {
    let root = repo();
    let ffi = root.join("ffi");
    run(Command::new("cargo").current_dir(&ffi).args(["build", "--release", "--quiet"]), "building the C ABI (ffi)")?;
    let out_dir = root.join("target/tmp/c-replay");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let exe = out_dir.join("replay");
    let cc = a.cc.clone().or_else(|| std::env::var("CC").ok()).unwrap_or_else(|| "cc".into());
    run(
        Command::new(&cc)
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"])
            .arg("-I")
            .arg(ffi.join("include"))
            .arg(ffi.join("tests/replay.c"))
            .arg(ffi.join("tests/dauphin_tables.c"))
            .arg(ffi.join("target/release/libvrs_monitor_ffi.a"))
            .args(["-lm", "-o"])
            .arg(&exe),
        &format!("compiling ffi/tests/replay.c with {cc}"),
    )?;
    // The canned profile as hex bit patterns.
    let mut input = String::new();
    for i in 0..canned::LEN {
        let (_, dt, s) = canned::sample(i);
        let (thrust, mass, lf) = match s.thrust {
            Thrust::Newtons(t) => (t, 0.0, 0.0),
            Thrust::Weight { mass_kg, load_factor } => (0.0, mass_kg, load_factor),
        };
        let row = [dt, s.vx_m_s, s.vz_m_s, thrust, mass, lf, s.density_kg_m3, s.rotor_speed_rad_s];
        input.push_str(&row.iter().map(|v| hex(*v)).collect::<Vec<_>>().join(" "));
        input.push('\n');
    }
    let mut child = Command::new(&exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    child.stdin.take().ok_or("no stdin")?.write_all(input.as_bytes()).map_err(|e| e.to_string())?;
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!("the C replay failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    // The Rust monitor with the same configuration and tables.
    let c = MonitorConfig::DAUPHIN;
    let model = c.model.rvm().copied().ok_or("RVM")?;
    let tables: &'static _ = Box::leak(Box::new(crate::science::emit_tables::compute(&c.rotor, model, c.ct_range())?));
    let mut m = CyclicMonitor::from_tables(c, tables).map_err(|e| e.to_string())?;
    let (mut lines, mut mismatches) = (0usize, Vec::new());
    for (i, line) in text.lines().enumerate() {
        let (_, dt, s) = canned::sample(i);
        let o = m.update(dt, &s);
        let none = f32::NAN;
        let want = format!(
            "{} {} {} {} {} {} {} {}",
            o.level as u8,
            o.raw_level as u8,
            o.input_flags.bits(),
            hex(o.criteria.warning.nu),
            hex(o.criteria.caution.nu),
            hex(o.criteria.caution.descent_margin_m_s.unwrap_or(none)),
            hex(o.criteria.warning.descent_margin_m_s.unwrap_or(none)),
            hex(o.eta)
        );
        if line.trim() != want {
            mismatches.push(format!("sample {i}: C `{line}`, Rust `{want}`"));
        }
        lines += 1;
    }
    if lines != canned::LEN {
        return Err(format!("the C replay printed {lines} of {} samples", canned::LEN));
    }
    println!(
        "c-replay: {} samples through the C ABI ({cc}, ffi/tests/replay.c): {}",
        lines,
        if mismatches.is_empty() { "every output bit-identical to the Rust monitor" } else { "MISMATCH" }
    );
    for m in mismatches.iter().take(10) {
        println!("  {m}");
    }
    Ok(if mismatches.is_empty() { 0 } else { 1 })
}
