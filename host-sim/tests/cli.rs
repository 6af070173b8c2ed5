//! host-sim's commands as a user runs them; references are closed forms and the f64 code.

use serde_json::Value;
use std::process::Command;

fn host_sim(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_host-sim")).args(args).output().expect("host-sim runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> Value {
    let (ok, stdout, stderr) = host_sim(args);
    assert!(ok, "host-sim {args:?} failed: {stderr}");
    serde_json::from_str(&stdout).expect("valid JSON")
}

/// Issue #2: ideal autorotation of (P13) at η = −sqrt(2.72) = −1.6492 (MODEL.md §2).
#[test]
fn inflow_ideal_autorotation() {
    let v = json(&["inflow", "--eta", "-1.6492", "--mu-bar", "0", "--rings", "0", "--json"]);
    let epn = v["eta_plus_nu"].as_f64().unwrap();
    assert!(epn.abs() <= 1e-3, "eta_plus_nu = {epn}");
    for key in ["eta", "mu_bar", "nu", "nu0", "eta_plus_nu", "rings", "iterations", "status", "nu_reference"] {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
}

/// The RVM with 2 rings: rings listed with x, z, k_ring; the crate within 3e-3 of the f64
/// reference (issue #2 budget).
#[test]
fn inflow_rvm_json_matches_reference() {
    let v = json(&["inflow", "--eta", "-1.2", "--mu-bar", "0.3", "--json"]);
    let rings = v["rings"].as_array().unwrap();
    assert_eq!(rings.len(), 2);
    for r in rings {
        assert!(r["x"].is_number() && r["z"].is_number() && r["k_ring"].is_number());
    }
    let (nu, reference) = (v["nu"].as_f64().unwrap(), v["nu_reference"].as_f64().unwrap());
    assert!((nu - reference).abs() <= 3e-3, "{nu} vs {reference}");
    assert_eq!(v["status"].as_array().unwrap().len(), 0);
}

/// Momentum theory at μ̄ = 0 is the closed form (P3).
#[test]
fn inflow_momentum_theory_is_p3() {
    let v = json(&["inflow", "--eta", "0.5", "--model", "mt", "--json"]);
    let p3 = (-0.5 + (0.25f64 + 4.0).sqrt()) / 2.0;
    assert!((v["nu"].as_f64().unwrap() - p3).abs() < 1e-6);
}

/// MODEL.md §3.1: k_ring(0, 0) = 0.750 with the paper's core.
#[test]
fn kring_json() {
    let v = json(&["kring", "--x", "0", "--z", "0", "--json"]);
    assert!((v["k_ring"].as_f64().unwrap() - 0.75).abs() <= 1e-3);
    assert!((v["k_ring_reference"].as_f64().unwrap() - 0.75).abs() <= 1e-3);
}

#[test]
fn bad_configuration_is_reported_with_field_and_range() {
    let (ok, _, stderr) = host_sim(&["inflow", "--eta", "-1", "--rings", "7"]);
    assert!(!ok);
    assert!(stderr.contains("rings = 7 is outside the accepted range [0, 4]"), "{stderr}");
}

/// `curve` writes a CSV with a column per ring count and an SVG.
#[test]
fn curve_writes_csv_and_svg() {
    let dir = std::env::temp_dir().join(format!("host-sim-curve-{}", std::process::id()));
    let (ok, _, stderr) = host_sim(&["curve", "--rings", "0,2", "--out", dir.to_str().unwrap()]);
    assert!(ok, "{stderr}");
    let csv = std::fs::read_to_string(dir.join("curve.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(header, "eta,nu_momentum,nu_windmill,nu_p13,nu_rvm_0_rings,nu_rvm_2_rings");
    assert_eq!(csv.lines().count(), 1 + 401);
    // The 0-ring RVM column is (P13) itself.
    for line in csv.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f[3], f[4]);
    }
    let svg = std::fs::read_to_string(dir.join("curve.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("ν = V_i / V_h"));
    std::fs::remove_dir_all(&dir).ok();
}
