//! The C ABI's test (the header is written by the `ffi/header` package): `c-replay` builds the
//! static library, compiles `ffi/tests/replay.c` as C17 and `ffi/tests/replay.cpp` as C++17
//! with warnings as errors, runs the C program's contract checks (every single-byte corruption
//! of the tables refused, null pointers and bad fields refused by name, a NaN thrust flagged),
//! replays the canned profile through both and compares every output with the Rust monitor's,
//! bit for bit.

use clap::Args as ClapArgs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use vrs_canned as canned;
use vrs_monitor::MonitorConfig;

#[derive(ClapArgs, Debug)]
pub struct ReplayArgs {
    /// C compiler (default: $CC, else cc).
    #[arg(long)]
    pub cc: Option<String>,
    /// C++ compiler (default: $CXX, else c++).
    #[arg(long)]
    pub cxx: Option<String>,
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

/// Compiles one test program: `compiler` with `flags` on `sources`, linked with the library.
fn compile(compiler: &str, flags: &[&str], sources: &[PathBuf], exe: &Path) -> Result<(), String> {
    let ffi = repo().join("ffi");
    let mut c = Command::new(compiler);
    c.args(flags).arg("-O2").arg("-I").arg(ffi.join("include"));
    c.args(sources).arg(ffi.join("target/release/libvrs_monitor_ffi.a")).args(["-lm", "-o"]).arg(exe);
    run(&mut c, &format!("compiling {} with {compiler}", sources[0].display()))
}

/// Runs a test program on `input`; its stdout.
fn replay(exe: &Path, input: &str) -> Result<String, String> {
    let mut child = Command::new(exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    child.stdin.take().ok_or("no stdin")?.write_all(input.as_bytes()).map_err(|e| e.to_string())?;
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!("{} failed ({}): {}", exe.display(), out.status, String::from_utf8_lossy(&out.stderr)));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

pub fn replay_cmd(a: &ReplayArgs) -> Result<u8, String> {
    let root = repo();
    let ffi = root.join("ffi");
    run(Command::new("cargo").current_dir(&ffi).args(["build", "--release", "--quiet"]), "building the C ABI (ffi)")?;
    let out_dir = root.join("target/tmp/c-replay");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let cc = a.cc.clone().or_else(|| std::env::var("CC").ok()).unwrap_or_else(|| "cc".into());
    let cxx = a.cxx.clone().or_else(|| std::env::var("CXX").ok()).unwrap_or_else(|| "c++".into());
    let warnings = ["-Wall", "-Wextra", "-Werror", "-pedantic"];
    // The tables are C: compiled by the C compiler for both programs.
    let tables_o = out_dir.join("dauphin_tables.o");
    run(
        Command::new(&cc)
            .args(["-std=c17", "-c", "-O2"])
            .args(warnings)
            .arg("-I")
            .arg(ffi.join("include"))
            .arg(ffi.join("tests/dauphin_tables.c"))
            .arg("-o")
            .arg(&tables_o),
        &format!("compiling ffi/tests/dauphin_tables.c with {cc}"),
    )?;
    let (c_exe, cpp_exe) = (out_dir.join("replay-c"), out_dir.join("replay-cpp"));
    let c_flags: Vec<&str> = ["-std=c17"].into_iter().chain(warnings).collect();
    compile(&cc, &c_flags, &[ffi.join("tests/replay.c"), tables_o.clone()], &c_exe)?;
    let cpp_flags: Vec<&str> = ["-std=c++17"].into_iter().chain(warnings).collect();
    compile(&cxx, &cpp_flags, &[ffi.join("tests/replay.cpp"), tables_o], &cpp_exe)?;
    // The canned profile as hex bit patterns; a measured thrust is given as such, a weight
    // with thrust 0 ("not measured").
    let mut input = String::new();
    for i in 0..canned::LEN {
        input.push_str(&canned::c_abi_row(i).iter().map(|v| hex(*v)).collect::<Vec<_>>().join(" "));
        input.push('\n');
    }
    // The Rust monitor's lines.
    let mut m = crate::monitors::rvm(MonitorConfig::DAUPHIN)?;
    let want: Vec<String> = (0..canned::LEN)
        .map(|i| {
            let (_, dt, s) = canned::sample(i);
            let o = m.update(dt, &s);
            let none = f32::NAN;
            format!(
                "{} {} {} {} {} {} {} {} {}",
                o.level as u8,
                o.raw_level as u8,
                o.input_flags.bits(),
                hex(o.criteria.warning.nu),
                hex(o.criteria.caution.nu),
                hex(o.criteria.caution.descent_margin_m_s.unwrap_or(none)),
                hex(o.criteria.warning.descent_margin_m_s.unwrap_or(none)),
                hex(o.eta),
                u8::from(o.johnson_2005_inside)
            )
        })
        .collect();
    let mut failed = false;
    for (exe, what) in [
        (&c_exe, format!("C17 ({cc}, ffi/tests/replay.c)")),
        (&cpp_exe, format!("C++17 ({cxx}, ffi/tests/replay.cpp)")),
    ] {
        let text = replay(exe, &input)?;
        let mut lines = text.lines().peekable();
        // replay.c first reports the corruption test: every corrupted table refused.
        if let Some(c) = lines.peek().and_then(|l| l.strip_prefix("corruptions ")) {
            let n: Vec<u64> = c.split_whitespace().filter_map(|v| v.parse().ok()).collect();
            let expected = 9 * 4 * vrs_monitor::TABLE_WORDS as u64;
            let ok = n.len() == 2 && n[0] == expected && n[1] == n[0];
            println!(
                "c-replay: {} single-byte corruptions of the Dauphin tables through the C ABI: {} refused{}",
                n.first().copied().unwrap_or(0),
                n.get(1).copied().unwrap_or(0),
                if ok { "" } else { " (MISMATCH: every one must be refused)" }
            );
            failed |= !ok;
            lines.next();
        }
        let got: Vec<&str> = lines.collect();
        let mismatches: Vec<String> = want
            .iter()
            .zip(got.iter())
            .enumerate()
            .filter(|(_, (w, g))| g.trim() != w.as_str())
            .map(|(i, (w, g))| format!("sample {i}: got `{g}`, Rust `{w}`"))
            .collect();
        let ok = got.len() == canned::LEN && mismatches.is_empty();
        println!(
            "c-replay: {} samples through the C ABI from {what}: {}",
            got.len(),
            if ok { "every output bit-identical to the Rust monitor" } else { "MISMATCH" }
        );
        for m in mismatches.iter().take(10) {
            println!("  {m}");
        }
        failed |= !ok;
    }
    Ok(if failed { 1 } else { 0 })
}
