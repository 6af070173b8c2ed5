//! Makes `VRS_BUILD_ID`: a hash of everything that decides the monitor's layout and code in
//! this build — the sources of vrs-monitor and of this library, their manifests and lock file,
//! the compiler's version, the target, the profile and the flags — so that storage another
//! build marked is refused (`vrs_monitor_update`, the mark's layout id).
use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

fn main() {
    let here = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default());
    let root = here.join("..");
    let mut inputs = vec![root.join("Cargo.toml"), here.join("Cargo.toml"), here.join("Cargo.lock")];
    files(&root.join("src"), &mut inputs);
    files(&root.join("tables/generated"), &mut inputs);
    files(&here.join("src"), &mut inputs);
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h = (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
        h = (h ^ 0xff).wrapping_mul(0x0000_0100_0000_01b3);
    };
    for p in &inputs {
        eat(p.strip_prefix(&root).unwrap_or(p).to_string_lossy().as_bytes());
        eat(&std::fs::read(p).unwrap_or_default());
    }
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let version = std::process::Command::new(rustc).arg("-vV").output().map(|o| o.stdout).unwrap_or_default();
    eat(&version);
    for var in ["TARGET", "PROFILE", "OPT_LEVEL", "DEBUG", "CARGO_ENCODED_RUSTFLAGS", "CARGO_CFG_TARGET_FEATURE"] {
        eat(std::env::var(var).unwrap_or_default().as_bytes());
    }
    let mut features: Vec<String> =
        std::env::vars().filter(|(k, _)| k.starts_with("CARGO_FEATURE_")).map(|(k, _)| k).collect();
    features.sort();
    eat(features.join(",").as_bytes());
    println!("cargo:rustc-env=VRS_BUILD_ID={h:016x}");
    println!("cargo:rerun-if-changed={}", root.join("src").display());
    println!("cargo:rerun-if-changed={}", root.join("tables/generated").display());
    println!("cargo:rerun-if-changed={}", here.join("src").display());
    for p in &inputs[..3] {
        println!("cargo:rerun-if-changed={}", p.display());
    }
}
