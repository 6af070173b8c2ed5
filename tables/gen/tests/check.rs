//! `vrs-tables-gen --check` passes on the checked-in file and fails once a table entry is
//! edited.

use std::process::Command;

const GENERATED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../generated/ring_tables.rs");

fn check(file: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_vrs-tables-gen"))
        .arg("--check")
        .arg("--file")
        .arg(file)
        .output()
        .expect("generator runs")
}

#[test]
fn check_detects_an_edited_entry() {
    let text = std::fs::read_to_string(GENERATED).expect("generated file is checked in");
    let dir = std::env::temp_dir().join(format!("vrs-tables-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();

    let same = dir.join("same.rs");
    std::fs::write(&same, &text).unwrap();
    let out = check(&same);
    assert!(out.status.success(), "unchanged copy must pass: {}", String::from_utf8_lossy(&out.stderr));

    // Edit the first value of the K_RING_F array by one bit.
    let start = text.find("static K_RING_F: ").expect("array present");
    let line_start = start + text[start..].find('\n').unwrap() + 1;
    let line_end = line_start + text[line_start..].find('\n').unwrap();
    let line = &text[line_start..line_end];
    let first: i32 = line.trim().split(',').next().unwrap().trim().parse().unwrap();
    let edited_line = line.replacen(&first.to_string(), &(first - 1).to_string(), 1);
    let edited = format!("{}{}{}", &text[..line_start], edited_line, &text[line_end..]);
    assert_ne!(edited, text);
    let bad = dir.join("edited.rs");
    std::fs::write(&bad, edited).unwrap();
    let out = check(&bad);
    assert!(!out.status.success(), "an edited table must fail --check");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("differs"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
