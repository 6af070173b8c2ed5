//! `host-sim report` in a real browser: headless Chromium loads index.html and the page
//! reports how many of its images rendered. A machine without Chromium fails the test (so a
//! CI without it cannot pass silently); it is skipped only when `VRS_SKIP_CHROMIUM=1` says so
//! (`.ci/run` installs Debian's `chromium`; `CHROMIUM=PATH` names another browser).

use std::path::PathBuf;
use std::process::Command;

fn chromium() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    ["chromium", "chromium-browser", "google-chrome"].iter().find_map(|name| {
        std::env::var_os("PATH")
            .and_then(|paths| std::env::split_paths(&paths).map(|d| d.join(name)).find(|p| p.is_file()))
    })
}

#[test]
fn report_renders_every_image_in_chromium() {
    let Some(browser) = chromium() else {
        if std::env::var("VRS_SKIP_CHROMIUM").is_ok_and(|v| v == "1") {
            eprintln!("skipped: VRS_SKIP_CHROMIUM=1 and no Chromium on this machine");
            return;
        }
        panic!(
            "no Chromium on this machine: install Debian's `chromium` (apt-get install -y chromium), \
             set CHROMIUM=PATH, or skip this test explicitly with VRS_SKIP_CHROMIUM=1"
        );
    };
    let dir = std::env::temp_dir().join(format!("host-sim-report-{}", std::process::id()));
    let out =
        Command::new(env!("CARGO_BIN_EXE_host-sim")).args(["report", "--out", dir.to_str().unwrap()]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let index = dir.join("index.html");
    let profile = dir.join("chromium-profile");
    let dom = Command::new(&browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--allow-file-access-from-files",
            "--virtual-time-budget=10000",
            &format!("--user-data-dir={}", profile.display()),
            "--dump-dom",
            &format!("file://{}", index.display()),
        ])
        .output()
        .expect("chromium runs");
    let html = String::from_utf8_lossy(&dom.stdout);
    let attr = |name: &str| -> Option<usize> {
        let i = html.find(&format!("{name}=\""))? + name.len() + 2;
        html[i..].split('"').next()?.parse().ok()
    };
    let (rendered, total) = (attr("data-rendered"), attr("data-total"));
    assert_eq!(total, Some(7), "page did not report its images: {}", String::from_utf8_lossy(&dom.stderr));
    assert_eq!(rendered, total, "only {rendered:?} of {total:?} images rendered");
    std::fs::remove_dir_all(&dir).ok();
}
