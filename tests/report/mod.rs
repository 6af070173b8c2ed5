//! Shared by the integration tests: measured figures are printed and also appended to
//! `target/tmp/reports/<test file>.txt`, which CI prints after the run (the test harness
//! captures the output of passing tests).

use std::io::Write;

/// Prints `line` and appends it to the report file `name`.
pub fn report(name: &str, line: &str) {
    println!("{line}");
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("reports");
    if std::fs::create_dir_all(&dir).is_ok() {
        if let Ok(mut f) = std::fs::OpenOptions::new().create(true).append(true).open(dir.join(format!("{name}.txt"))) {
            let _ = writeln!(f, "{line}");
        }
    }
}
