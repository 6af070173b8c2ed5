//! `host-sim c-replay`: the monitor's contract checked across its foreign interfaces.
//!
//! It builds the C ABI's static library (ffi) and the FMU's shared library (ffi/fmu), compiles
//! with warnings as errors `ffi/tests/replay.c` (C17), `ffi/tests/replay.cpp` (C++17, linked
//! with the emitted tables compiled as C++), `ffi/tests/storage.c` and
//! `ffi/fmu/tests/importer.c`, and runs:
//! - replay.c's contract checks (every single-byte corruption of the tables refused, null
//!   pointers and bad fields refused by name, mismatched tables named with both values, the
//!   thrust source explicit);
//! - the canned profile and the two contract descents (`vrs_canned::contract`: every kind of
//!   unusable sample) through C, C++ and the FMU, every output compared bit for bit with the
//!   Rust monitor's (the crate itself), and the contract descents through `host-sim replay`
//!   (this program) against the same;
//! - a monitor configured with a wide envelope and the tables emitted for it, in C, against
//!   `host-sim replay --tables` of that file (the ground reproduces the firmware it configured);
//! - storage.c (init never reads its storage; update refuses storage no init of this build
//!   wrote; tables corrupted after init flagged within 2 × TABLE_WORDS updates) and the FMU
//!   importer's probes (out-of-order calls, double free, null, overlapping and unknown
//!   references), each under valgrind memcheck with `--valgrind` (CI), zero errors required.

use clap::Args as ClapArgs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use vrs_canned as canned;
use vrs_monitor::schema::Value;
use vrs_monitor::{Inputs, MonitorConfig};

#[derive(ClapArgs, Debug)]
pub struct ReplayArgs {
    /// C compiler (default: $CC, else cc).
    #[arg(long)]
    pub cc: Option<String>,
    /// C++ compiler (default: $CXX, else c++).
    #[arg(long)]
    pub cxx: Option<String>,
    /// Run the storage test and the FMU importer under valgrind memcheck (it must report no
    /// error).
    #[arg(long)]
    pub valgrind: bool,
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn run(cmd: &mut Command, what: &str) -> Result<String, String> {
    let out = cmd.output().map_err(|e| format!("{what}: cannot start: {e}"))?;
    if out.status.success() {
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    } else {
        Err(format!(
            "{what} failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

/// Runs `exe` (under valgrind when `valgrind`) with `args` on `input`; its stdout.
fn run_with_input(exe: &Path, args: &[&str], input: &str, valgrind: bool) -> Result<String, String> {
    let mut cmd = if valgrind {
        let mut c = Command::new("valgrind");
        c.args([
            "--tool=memcheck",
            "--error-exitcode=99",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "-q",
        ])
        .arg(exe);
        c
    } else {
        Command::new(exe)
    };
    let mut child = cmd
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    // Written from a thread while the output is read: neither pipe fills and blocks the other.
    let mut stdin = child.stdin.take().ok_or("no stdin")?;
    let text = input.to_string();
    let writer = std::thread::spawn(move || stdin.write_all(text.as_bytes()));
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    writer.join().map_err(|_| "the input writer panicked".to_string())?.map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "{}{} failed ({}): {}",
            exe.display(),
            if valgrind { " under valgrind" } else { "" },
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// One sample as the test programs read it (ffi/tests/outputs.h): dt and the `VrsInputs`
/// fields as hex words.
fn input_line(dt: f32, x: &Inputs) -> String {
    let (source, thrust, mass, load) = x.thrust.to_source();
    let words = [
        dt.to_bits(),
        x.vx_m_s.to_bits(),
        x.vz_m_s.to_bits(),
        source,
        thrust.to_bits(),
        mass.to_bits(),
        load.to_bits(),
        x.density_kg_m3.to_bits(),
        x.rotor_speed_rad_s.to_bits(),
    ];
    words.iter().map(|w| format!("{w:x}")).collect::<Vec<_>>().join(" ")
}

/// The outputs as the test programs print them (outputs.h): levels, flags and booleans in
/// decimal, floats as their bits in hex, in the schema's order.
pub fn output_line(o: &vrs_monitor::Outputs) -> String {
    o.values()
        .iter()
        .map(|v| match *v {
            Value::Level(c) => c.to_string(),
            Value::Real(x) => format!("{:08x}", x.to_bits()),
            Value::Bool(b) => u8::from(b).to_string(),
            Value::Flags(f) => f.to_string(),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// A descent: its name, and (dt, inputs) per sample.
struct Descent {
    name: String,
    samples: Vec<(f32, Inputs)>,
}

/// The canned profile and the two contract descents (dt the f32 of the f64 time difference,
/// 0 first: as replay and the FMU compute it).
fn descents() -> Vec<Descent> {
    let canned = Descent {
        name: "the canned profile".into(),
        samples: (0..canned::LEN).map(|i| (canned::sample(i).1, canned::sample(i).2)).collect(),
    };
    let contract = |thrust: canned::ContractThrust, name: &str| {
        let mut prev = None;
        let samples = (0..canned::CONTRACT_LEN)
            .map(|i| {
                let (t, x) = canned::contract(thrust, i);
                let dt = prev.map_or(0.0, |p: f64| (t - p) as f32);
                prev = Some(t);
                (dt, x)
            })
            .collect();
        Descent { name: name.into(), samples }
    };
    vec![
        canned,
        contract(canned::ContractThrust::Measured, "the contract descent, measured thrust"),
        contract(canned::ContractThrust::Weight, "the contract descent, weight"),
    ]
}

/// The Rust monitor's output lines over `d` (`config`'s monitor, as firmware builds it).
fn rust_lines(d: &Descent, config: MonitorConfig) -> Result<Vec<String>, String> {
    let mut m = crate::monitors::rvm(config)?;
    Ok(d.samples.iter().map(|(dt, x)| output_line(&m.update(*dt, x))).collect())
}

/// Compares `got` with `want` (the Rust monitor's) line by line; prints the verdict and the first
/// mismatches.
fn compare(what: &str, got: &[&str], want: &[String]) -> bool {
    compare_with(what, got, want, "the Rust monitor")
}

/// [`compare`] against `reference`.
fn compare_with(what: &str, got: &[&str], want: &[String], reference: &str) -> bool {
    let mismatches: Vec<String> = want
        .iter()
        .zip(got)
        .enumerate()
        .filter(|(_, (w, g))| g.trim() != w.as_str())
        .map(|(i, (w, g))| format!("sample {i}: got `{g}`, {reference} `{w}`"))
        .collect();
    let ok = got.len() == want.len() && mismatches.is_empty();
    println!(
        "c-replay: {what}: {} samples, {}",
        got.len(),
        if ok { format!("every output bit-identical to {reference}") } else { "MISMATCH".to_string() }
    );
    for m in mismatches.iter().take(10) {
        println!("  {m}");
    }
    ok
}

/// The wide envelope of the newcomer's run (1500–6500 kg, 0.6–1.5 kg/m³, n 0.6–1.5, Ω ±10 %).
fn wide_envelope() -> vrs_monitor::OperatingRange {
    vrs_monitor::OperatingRange {
        mass_kg: (1500.0, 6500.0),
        density_kg_m3: (0.6, 1.5),
        load_factor: (0.6, 1.5),
        rotor_speed_fraction: (0.9, 1.1),
    }
}

/// `host-sim replay` (this program) of `csv` with `extra` flags: its output CSV's rows in the
/// test programs' form (the CSV's text values read back: exact, shortest round-trip).
fn replay_cli(csv: &Path, extra: &[&str], out: &Path) -> Result<Vec<String>, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let status = Command::new(exe)
        .arg("replay")
        .arg(csv)
        .args(extra)
        .arg("-o")
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map_err(|e| e.to_string())?;
    // 3: unusable samples listed (the contract descents have them).
    if !matches!(status.code(), Some(0 | 3)) {
        return Err(format!("host-sim replay {} failed ({status})", csv.display()));
    }
    let text = std::fs::read_to_string(out).map_err(|e| e.to_string())?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let kinds: Vec<vrs_monitor::schema::Kind> = vrs_monitor::schema::OUTPUTS.iter().map(|f| f.kind).collect();
    if header.len() != 2 + kinds.len() {
        return Err(format!("replay's CSV has {} columns, the schema {} (+ line, time_s)", header.len(), kinds.len()));
    }
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').skip(2).collect();
            f.iter()
                .zip(&kinds)
                .map(|(v, k)| match k {
                    vrs_monitor::schema::Kind::Real => {
                        v.parse::<f32>().map(|x| format!("{:08x}", x.to_bits())).map_err(|e| format!("`{v}`: {e}"))
                    }
                    _ => Ok(v.to_string()),
                })
                .collect::<Result<Vec<_>, _>>()
                .map(|v| v.join(" "))
        })
        .collect()
}

/// NaN is NaN: a CSV carries no NaN payload, so a NaN read back is compared as "NaN".
fn canonical_nan(line: &str) -> String {
    let nan = format!("{:08x}", f32::NAN.to_bits());
    line.split(' ')
        .map(|w| match u32::from_str_radix(w, 16) {
            Ok(b) if w.len() == 8 && f32::from_bits(b).is_nan() => nan.clone(),
            _ => w.to_string(),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

pub fn replay_cmd(a: &ReplayArgs) -> Result<u8, String> {
    let root = repo();
    let ffi = root.join("ffi");
    eprintln!("c-replay: building the C ABI (ffi) and the FMU (ffi/fmu)");
    run(Command::new("cargo").current_dir(&ffi).args(["build", "--release", "--quiet"]), "building the C ABI (ffi)")?;
    run(
        Command::new("cargo").current_dir(ffi.join("fmu")).args(["build", "--release", "--quiet"]),
        "building the FMU (ffi/fmu)",
    )?;
    let out_dir = root.join("target/tmp/c-replay");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let cc = a.cc.clone().or_else(|| std::env::var("CC").ok()).unwrap_or_else(|| "cc".into());
    let cxx = a.cxx.clone().or_else(|| std::env::var("CXX").ok()).unwrap_or_else(|| "c++".into());
    let warnings = ["-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-g"];
    let include = ffi.join("include");
    let lib = ffi.join("target/release/libvrs_monitor_ffi.a");
    let compile = |compiler: &str, std: &str, sources: &[PathBuf], extra: &[&str], exe: &Path| {
        let mut c = Command::new(compiler);
        c.arg(std).args(warnings).arg("-I").arg(&include).arg("-I").arg(ffi.join("tests"));
        c.args(sources).args(extra).arg("-o").arg(exe);
        run(&mut c, &format!("compiling {} with {compiler}", sources[0].display())).map(|_| ())
    };
    let object = |compiler: &str, std: &str, source: &Path, o: &Path| {
        let mut c = Command::new(compiler);
        c.arg(std).args(warnings).arg("-I").arg(&include).arg("-c").arg(source).arg("-o").arg(o);
        run(&mut c, &format!("compiling {} with {compiler}", source.display())).map(|_| ())
    };
    eprintln!("c-replay: compiling the test programs");
    // The emitted tables: as C for the C programs, as C++ for the C++ one (their linkage must
    // hold in both languages).
    let tables = ffi.join("tests/dauphin_tables.c");
    let (tables_c, tables_cpp) = (out_dir.join("dauphin_tables.o"), out_dir.join("dauphin_tables_cpp.o"));
    object(&cc, "-std=c17", &tables, &tables_c)?;
    object(&cxx, "-std=c++17", &tables, &tables_cpp).map_err(|e| format!("{e}\n(the emitted C tables as C++)"))?;
    // Tables for the wide envelope, emitted as the ground emits them.
    let wide = vrs_ground::tables::Request::new(
        "dauphin",
        "calibrated",
        Some(vrs_ground::tables::Span::Envelope(wide_envelope())),
    )?;
    let wide_file = out_dir.join("wide_tables.c");
    let emitted =
        wide.emit(vrs_ground::tables::Language::C, "VRS_BOUNDARY_TABLES", &wide_file.display().to_string())?;
    std::fs::write(&wide_file, &emitted.text).map_err(|e| e.to_string())?;
    let tables_wide = out_dir.join("wide_tables.o");
    object(&cc, "-std=c17", &wide_file, &tables_wide)?;
    let libs = [lib.to_string_lossy().into_owned(), "-lm".into()];
    let libs: Vec<&str> = libs.iter().map(String::as_str).collect();
    let (c_exe, cpp_exe, wide_exe, storage_exe) =
        (out_dir.join("replay-c"), out_dir.join("replay-cpp"), out_dir.join("replay-wide"), out_dir.join("storage"));
    compile(&cc, "-std=c17", &[ffi.join("tests/replay.c"), tables_c.clone()], &libs, &c_exe)?;
    compile(&cxx, "-std=c++17", &[ffi.join("tests/replay.cpp"), tables_cpp], &libs, &cpp_exe)?;
    compile(&cc, "-std=c17", &[ffi.join("tests/replay.c"), tables_wide], &libs, &wide_exe)?;
    compile(&cc, "-std=c17", &[ffi.join("tests/storage.c"), tables_c], &libs, &storage_exe)?;
    let importer_exe = out_dir.join("fmu-importer");
    compile(&cc, "-std=c17", &[ffi.join("fmu/tests/importer.c")], &["-ldl"], &importer_exe)?;
    let fmu_lib = ffi.join("fmu/target/release/libvrs_monitor_fmu.so");

    let mut failed = false;
    let descents = descents();
    let input = |d: &Descent| d.samples.iter().map(|(dt, x)| input_line(*dt, x) + "\n").collect::<String>();
    for (k, d) in descents.iter().enumerate() {
        let want = rust_lines(d, MonitorConfig::DAUPHIN)?;
        let period = canned::CONTRACT_DT_S.to_string();
        for (exe, what, args) in [
            (&c_exe, format!("C17 ({cc}, ffi/tests/replay.c)"), vec![]),
            (&cpp_exe, format!("C++17 ({cxx}, ffi/tests/replay.cpp)"), vec![]),
            (
                &importer_exe,
                "the FMU (ffi/fmu/tests/importer.c)".to_string(),
                vec![fmu_lib.to_str().unwrap_or(""), &period],
            ),
        ] {
            // The FMU steps at k · period from k = 0 (first dt 0): the contract descents' times.
            if exe == &importer_exe && k == 0 {
                continue;
            }
            // The FMU under valgrind once (the importer's probes and a descent), natively after.
            let under = a.valgrind && exe == &importer_exe && k == 1;
            let text = run_with_input(exe, &args, &input(d), under)?;
            let mut lines: Vec<&str> = text.lines().collect();
            // replay.c reports its corruption test first, the importer its probes.
            if let Some(c) = lines.first().and_then(|l| l.strip_prefix("corruptions ")) {
                let n: Vec<u64> = c.split_whitespace().filter_map(|v| v.parse().ok()).collect();
                let expected = 9 * 4 * vrs_monitor::TABLE_WORDS as u64;
                let ok = n.len() == 2 && n[0] == expected && n[1] == n[0];
                if k == 0 {
                    println!(
                        "c-replay: {} single-byte corruptions of the Dauphin tables through the C ABI: {} refused{}",
                        n.first().copied().unwrap_or(0),
                        n.get(1).copied().unwrap_or(0),
                        if ok { "" } else { " (MISMATCH: every one must be refused)" }
                    );
                }
                failed |= !ok;
                lines.remove(0);
            }
            let probes: Vec<&str> = lines.iter().copied().filter(|l| l.starts_with("probe ")).collect();
            if under || (k == 1 && !a.valgrind && !probes.is_empty()) {
                println!(
                    "c-replay: the FMU importer: {} probes answered as documented{}",
                    probes.len(),
                    if under { " (under valgrind memcheck: no error)" } else { "" }
                );
            }
            lines.retain(|l| !l.starts_with("probe "));
            failed |= !compare(&format!("{} through {what}", d.name), &lines, &want);
        }
    }
    // The contract descents through host-sim replay.
    for (thrust, d) in [("measured", &descents[1]), ("weight", &descents[2])] {
        let csv = out_dir.join(format!("contract_{thrust}.csv"));
        let exe = std::env::current_exe().map_err(|e| e.to_string())?;
        run(
            Command::new(exe).args(["profile", "contract", "--thrust", thrust, "-o"]).arg(&csv),
            "host-sim profile contract",
        )?;
        let got = replay_cli(&csv, &[], &out_dir.join(format!("contract_{thrust}_replay.csv")))?;
        let want: Vec<String> = rust_lines(d, MonitorConfig::DAUPHIN)?.iter().map(|l| canonical_nan(l)).collect();
        let got: Vec<String> = got.iter().map(|l| canonical_nan(l)).collect();
        let got: Vec<&str> = got.iter().map(String::as_str).collect();
        failed |= !compare(&format!("{} through host-sim replay", d.name), &got, &want);
    }
    // The wide envelope: C with its tables against replay --tables of the same file.
    let d = &descents[1];
    let c_text = run_with_input(&wide_exe, &["wide"], &input(d), false)?;
    let c_lines: Vec<String> = c_text.lines().map(canonical_nan).collect();
    let csv = out_dir.join("contract_measured.csv");
    let replayed = replay_cli(&csv, &["--tables", &wide_file.display().to_string()], &out_dir.join("wide_replay.csv"))?;
    let replayed: Vec<&str> = replayed.iter().map(String::as_str).collect();
    let replayed: Vec<String> = replayed.iter().map(|l| canonical_nan(l)).collect();
    let replayed: Vec<&str> = replayed.iter().map(String::as_str).collect();
    failed |= !compare_with(
        &format!("{} with the wide envelope's tables, host-sim replay --tables", d.name),
        &replayed,
        &c_lines,
        "the C run that used them",
    );
    // The storage contract.
    let text = run_with_input(&storage_exe, &[], "", a.valgrind)?;
    for l in text.lines() {
        println!("c-replay: storage: {l}{}", if a.valgrind { " (valgrind memcheck: no error)" } else { "" });
    }
    let found: Option<u64> =
        text.lines().find_map(|l| l.strip_prefix("corrupted ")).and_then(|l| l.split(" after ").nth(1)?.parse().ok());
    let bound = 2 * vrs_monitor::TABLE_WORDS as u64;
    if found.is_none_or(|n| n > bound) {
        println!("c-replay: storage: a corruption after init was not flagged within {bound} updates");
        failed = true;
    }
    Ok(if failed { 1 } else { 0 })
}
