//! Traceability of docs/requirements.md: every requirement has an ID of the form
//! `REQ-XX-n`, one "shall" sentence and at least one verification; every test it names exists
//! (a Rust `fn` or a pytest `def` of that name in that file); every bench or analysis it names
//! is a `host-sim` command or a step that `.ci/run` runs; and every requirement ID that a test
//! file carries is in the list.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// `REQ-` IDs in `text`.
fn ids(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("REQ-") {
        let tail = &rest[i..];
        let end = tail.find(|c: char| !(c.is_ascii_alphanumeric() || c == '-')).unwrap_or(tail.len());
        let id = tail[..end].trim_end_matches('-');
        let parts: Vec<&str> = id.split('-').collect();
        if parts.len() == 3 && parts[1].chars().all(|c| c.is_ascii_uppercase()) && parts[2].parse::<u32>().is_ok() {
            out.push(id.to_string());
        }
        rest = &tail[end.max(4)..];
    }
    out
}

/// The items in backticks of a table cell.
fn items(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

/// Why `item` does not name an existing verification (None: it does).
fn missing(item: &str, ci: &str) -> Option<String> {
    let root = repo();
    if let Some(step) = item.strip_prefix(".ci/run: ") {
        return (!ci.contains(step)).then(|| format!("`.ci/run` has no step `{step}`"));
    }
    if let Some(cmd) = item.strip_prefix("host-sim ") {
        let word = cmd.split_whitespace().next().unwrap_or("");
        let runs = ci.contains(&format!("\"$hs\" {word}")) || ci.contains(&format!("host-sim {word}"));
        return (!runs).then(|| format!("`.ci/run` does not run `host-sim {word}`"));
    }
    let (file, name) = item.split_once("::")?;
    let path = root.join(file);
    if !path.exists() {
        return Some(format!("no file {file}"));
    }
    let text = read(&path);
    let found = if file.ends_with(".py") {
        text.contains(&format!("def {name}("))
    } else {
        text.contains(&format!("fn {name}("))
    };
    (!found).then(|| format!("{file} has no test `{name}`"))
}

#[test]
fn every_requirement_names_existing_verifications_and_every_tagged_test_is_listed() {
    let root = repo();
    let doc = read(&root.join("docs/requirements.md"));
    let ci = read(&root.join(".ci/run"));
    let mut listed = BTreeSet::new();
    let mut problems = Vec::new();
    for line in doc.lines().filter(|l| l.starts_with("| REQ-")) {
        let cells: Vec<&str> = line.split(" | ").map(|c| c.trim_matches(|c| c == '|' || c == ' ')).collect();
        let [id, text, verification] = cells[..] else {
            problems.push(format!("not an ID | requirement | verification row: {line}"));
            continue;
        };
        if ids(id) != [id] {
            problems.push(format!("`{id}` is not an ID of the form REQ-XX-n"));
        }
        if !listed.insert(id.to_string()) {
            problems.push(format!("{id} is listed twice"));
        }
        if !text.contains(" shall ") {
            problems.push(format!("{id} says no \"shall\""));
        }
        let named = items(verification);
        // Backticked words inside a bench's parentheses (`--check-budgets`, a file it runs)
        // describe it; the verifications are the items that name a test, a command or a step.
        let verifications: Vec<&str> = named
            .iter()
            .copied()
            .filter(|i| i.contains("::") || i.starts_with("host-sim ") || i.starts_with(".ci/run: "))
            .collect();
        if verifications.is_empty() {
            problems.push(format!("{id} names no verification"));
        }
        for v in verifications {
            if let Some(why) = missing(v, &ci) {
                problems.push(format!("{id}: {why}"));
            }
        }
    }
    assert!(listed.len() >= 20, "only {} requirements found in docs/requirements.md", listed.len());
    // Requirement IDs carried by tests, in every test folder.
    let folders = ["tests", "host-sim/tests", "ffi/tests", "ffi/python/tests", "ffi/fmu/tests"];
    for folder in folders {
        let Ok(entries) = std::fs::read_dir(root.join(folder)) else { continue };
        for e in entries.flatten() {
            let path = e.path();
            if path.extension().is_none_or(|x| !["rs", "py", "c", "cpp"].contains(&x.to_str().unwrap_or(""))) {
                continue;
            }
            // This file names the form of an ID, not a requirement.
            if path.file_name().is_some_and(|n| n == "requirements.rs") {
                continue;
            }
            for id in ids(&read(&path)) {
                if !listed.contains(&id) {
                    problems.push(format!(
                        "{folder}/{} carries {id}, which docs/requirements.md does not list",
                        path.file_name().map(|n| n.to_string_lossy()).unwrap_or_default()
                    ));
                }
            }
        }
    }
    assert!(problems.is_empty(), "docs/requirements.md:\n{}", problems.join("\n"));
}

/// The checker's own cases: a missing test, an unknown command and a stray ID are caught.
#[test]
fn the_check_catches_what_it_should() {
    let ci = "\"$hs\" target-bench --check-budgets\nstep \"no_std release builds\"\n";
    assert!(missing("tests/monitor.rs::no_such_test", ci).is_some());
    assert!(missing("tests/monitor.rs::velocity_filter_is_the_first_order_low_pass", ci).is_none());
    assert!(missing("host-sim target-bench", ci).is_none());
    assert!(missing("host-sim no-such-command", ci).is_some());
    assert!(missing(".ci/run: no_std release builds", ci).is_none());
    assert!(missing(".ci/run: a step that is not there", ci).is_some());
    assert_eq!(ids("see REQ-AL-5 and REQ-TB-12, not REQ-x-1 or REQ-AL-"), ["REQ-AL-5", "REQ-TB-12"]);
}
