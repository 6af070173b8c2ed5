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

/// ideal autorotation of (P13) at η = −sqrt(2.72) = −1.6492 (MODEL.md §2).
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
/// reference (the budget).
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
    // The flag's range is checked by the parser...
    let (ok, _, stderr) = host_sim(&["inflow", "--eta", "-1", "--rings", "7"]);
    assert!(!ok);
    assert!(stderr.contains("--rings") && stderr.contains("7 is not in 0..=4"), "{stderr}");
    // ... and a model constant by the crate's validation, named with its range.
    let dir = std::env::temp_dir().join(format!("host-sim-badpreset-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let preset = dir.join("bad.toml");
    std::fs::write(
        &preset,
        "k_gamma = 2.0\nnu_peak = 2.5\neta_peak = -1.5\ncore_radius = 0.1034\nspacing_factor = 1.0\n",
    )
    .unwrap();
    let (ok, _, stderr) = host_sim(&["inflow", "--eta", "-1", "--preset", preset.to_str().unwrap()]);
    assert!(!ok);
    assert!(stderr.contains("k_gamma = 2 is outside the accepted range [0, 1]"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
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

/// `boundary --json` has the documented keys; the calibrated Dauphin regions are nested.
#[test]
fn boundary_json() {
    let v = json(&["boundary", "--json"]);
    assert_eq!(v["rotor"], "dauphin");
    assert!((v["ct"].as_f64().unwrap() - 0.00675).abs() < 5e-5, "MODEL.md §8: C_T ≈ 0.0068");
    let b = v["boundaries"].as_array().unwrap();
    assert_eq!(b.len(), 2);
    assert_eq!(b[0]["rings"], 2);
    assert_eq!(b[1]["rings"], 3);
    for bi in b {
        let pts = bi["points"].as_array().unwrap();
        assert_eq!(pts.len(), 12);
        for p in pts {
            assert!(p["mu_bar"].is_number() && p["eta_entry"].is_number() && p["eta_exit"].is_number());
        }
        assert!(bi["closes_at_mu_bar"].as_f64().unwrap() < 1.2);
    }
    let e2 = b[0]["points"][0]["eta_entry"].as_f64().unwrap();
    let e3 = b[1]["points"][0]["eta_entry"].as_f64().unwrap();
    assert!(e3 > e2, "N = 3 entry {e3} must lie nearer hover than N = 2's {e2}");
}

#[test]
fn boundary_paper_preset_is_empty_and_writes_svg() {
    let dir = std::env::temp_dir().join(format!("host-sim-boundary-{}", std::process::id()));
    let v = json(&["boundary", "--preset", "paper", "--rings", "2", "--json", "--out", dir.to_str().unwrap()]);
    assert_eq!(v["boundaries"][0]["empty"], true);
    assert!(v["boundaries"][0]["closes_at_mu_bar"].is_null());
    let svg = std::fs::read_to_string(dir.join("boundary.svg")).unwrap();
    assert!(svg.contains("V_x / V_h") && svg.contains("Johnson 2005"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rotor_and_preset_files_report_field_and_range() {
    let dir = std::env::temp_dir().join(format!("host-sim-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rotor = dir.join("rotor.toml");
    std::fs::write(
        &rotor,
        "radius_m = 5.0\nblades = 4\nsolidity = 0.5\nlift_slope_per_rad = 5.7\ntwist_deg = -8\nrotor_speed_rad_s = 30\nmass_kg = 3000\ndensity_kg_m3 = 1.2\n",
    )
    .unwrap();
    let (ok, _, err) = host_sim(&["boundary", "--rotor", rotor.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("solidity = 0.5 is outside the accepted range [0.01, 0.3]"), "{err}");
    let preset = dir.join("model.toml");
    std::fs::write(&preset, "k_gamma = 0.2\nnu_peak = 2.5\neta_peak = 1.5\ncore_radius = 0.1\nspacing_factor = 1\n")
        .unwrap();
    let (ok, _, err) = host_sim(&["inflow", "--eta", "-1", "--preset", preset.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("eta_peak = 1.5 is outside the accepted range [-3, -0.5]"), "{err}");
    std::fs::write(&preset, "k_gamma = 0.2\nnu_peak = 2.5\n").unwrap();
    let (ok, _, err) = host_sim(&["inflow", "--eta", "-1", "--preset", preset.to_str().unwrap()]);
    assert!(!ok && err.contains("missing field"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The shipped calibrated preset and the crate's constant (the monitor's default) agree.
#[test]
fn calibrated_preset_matches_the_crate_constant() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/calibrated.toml")).unwrap();
    let t: toml::Table = text.parse().unwrap();
    let c = vrs_monitor::inflow::params::RvmConstants::CALIBRATED;
    // The monitor's constants load from the file through the crate's serde feature.
    let loaded: vrs_monitor::inflow::params::RvmConstants = toml::from_str(&text).unwrap();
    assert_eq!(loaded, c);
    for (key, v) in [
        ("k_gamma", c.k_gamma),
        ("nu_peak", c.nu_peak),
        ("eta_peak", c.eta_peak),
        ("core_radius", c.core_radius),
        ("spacing_factor", c.spacing_factor),
    ] {
        assert_eq!(t[key].as_float().unwrap() as f32, v, "{key}");
    }
}

/// `validate castles-gray` over the shipped table: every row read, each model reported.
#[test]
fn validate_castles_gray_json() {
    let v = json(&["validate", "castles-gray", "--json"]);
    assert_eq!(v["data"]["n_points"], 144);
    let models = v["models"].as_array().unwrap();
    assert_eq!(models.len(), 8);
    for m in models {
        for key in ["name", "rms", "max_abs", "n_points", "peak_nu", "peak_eta"] {
            assert!(m.get(key).is_some(), "missing {key}");
        }
        assert_eq!(m["n_points"], 142);
    }
}

/// The RMS on a 3-point file against a hand computation with Young's closed form
/// (ν = 1 − η on [−1.5, 0], 7 + 3η below): λ2 = 0, 1.0, 1.75 give ν = 1, 2, 1.75 against
/// λ1 = 1.1, 1.9, 1.6, errors −0.1, 0.1, 0.15: RMS = sqrt((0.01 + 0.01 + 0.0225)/3) = 0.119024,
/// largest 0.15.
#[test]
fn validate_rms_matches_hand_computation() {
    let dir = std::env::temp_dir().join(format!("host-sim-val-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("three.csv");
    std::fs::write(
        &f,
        "run,ct,rpm,v_over_omega_r,theta_075_deg,delta_cq,lambda2_descent_over_vh,lambda1_thrust,lambda1_torque\n\
         1,0.004,1200,0,8.8,0.0003,0,1.10,\n1,0.004,1200,0.045,8.7,0.00025,1.0,1.90,\n1,0.004,1200,0.078,4.1,0.00001,1.75,1.60,\n",
    )
    .unwrap();
    let v = json(&["validate", "castles-gray", "--data", f.to_str().unwrap(), "--models", "young", "--json"]);
    let m = &v["models"][0];
    assert_eq!(m["n_points"], 3);
    assert!((m["rms"].as_f64().unwrap() - 0.119024).abs() < 1e-5, "{}", m["rms"]);
    assert!((m["max_abs"].as_f64().unwrap() - 0.15).abs() < 1e-5);
    std::fs::remove_dir_all(&dir).ok();
}

/// Replay: three kinds of rows that are not samples — a missing field, a value that is not a
/// number, time not increasing — and two samples the monitor finds unusable — an implausible
/// value, a non-finite value. The rows that are not samples are rejected with their line; the
/// unusable samples go to the monitor as firmware would receive them, are listed with their
/// line and the field's range, and are in the output (flagged); the exit status is 3.
#[test]
fn replay_reports_bad_rows_and_keeps_good_ones() {
    let dir = std::env::temp_dir().join(format!("host-sim-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("in.csv");
    let rows = [
        "time_s,vx_m_s,vz_m_s,mass_kg,density_kg_m3",
        "0.0,0,0,3500,1.225",    // 2 good
        "0.1,0,-1,3500,1.225",   // 3 good
        "0.2,0",                 // 4 fields missing
        "0.3,0,abc,3500,1.225",  // 5 not a number
        "0.4,0,-2,3500,1.225",   // 6 good
        "0.35,0,-2,3500,1.225",  // 7 time not increasing
        "0.5,0,-500,3500,1.225", // 8 implausible (|V_z| > 150 m/s): unusable
        "0.6,0,inf,3500,1.225",  // 9 not finite: unusable
        "0.7,0,-3,3500,1.225",   // 10 good
    ];
    std::fs::write(&input, rows.join("\n") + "\n").unwrap();
    let output = dir.join("out.csv");
    let out = Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(["replay", input.to_str().unwrap(), "-o", output.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3), "exit status says rows were rejected or unusable");
    let stderr = String::from_utf8_lossy(&out.stderr);
    for (line, kind, what) in [
        (4, "rejected", "2 fields, the header has 5"),
        (5, "rejected", "not a number"),
        (7, "rejected", "does not increase"),
        (8, "unusable", "vz_m_s = -500 m/s is outside -150 to 150 m/s"),
        (9, "unusable", "vz_m_s = inf is not finite"),
    ] {
        let tag = format!(":{line}: {kind}:");
        let l =
            stderr.lines().find(|l| l.contains(&tag)).unwrap_or_else(|| panic!("line {line} not reported: {stderr}"));
        assert!(l.contains(what), "line {line}: {l}");
    }
    let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["rows_read"], 9);
    assert_eq!(summary["rows_processed"], 6);
    assert_eq!(summary["rows_rejected"], 3);
    assert_eq!(summary["samples_unusable"], 2);
    assert_eq!(summary["bad_rows"].as_array().unwrap().len(), 3);
    assert_eq!(summary["unusable_by_flag"]["vz_out_of_range"], 1);
    assert_eq!(summary["unusable_by_flag"]["vz_not_finite"], 1);
    let csv = std::fs::read_to_string(&output).unwrap();
    let rows: Vec<Vec<&str>> = csv.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let lines: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(lines, ["2", "3", "6", "8", "9", "10"]);
    // The unusable samples' rows: raw level invalid (3), their flag (VZ_OUT_OF_RANGE 8,
    // VZ_NOT_FINITE 4) beside WARMING_UP (1 << 17: the file's first second), no value as NaN.
    let warming = vrs_monitor::InputFlags::WARMING_UP.bits();
    assert_eq!((rows[3][3], rows[3][4], rows[3][5]), ("3", (8 | warming).to_string().as_str(), "NaN"));
    assert_eq!((rows[4][3], rows[4][4]), ("3", (4 | warming).to_string().as_str()));
    std::fs::remove_dir_all(&dir).ok();
}

/// Alternating raw Caution and Warning through the CLI: V_z held at −5.5 and −6.3 m/s alternately every 0.5 s
/// at V_x = 2.74 m/s (raw Caution and Warning, never Clear) for 55 s: Caution must show 1 s
/// after the first row , and Warning never persisted 1 s. The
/// alert rules on the raw levels the rows place: without the velocity filter
/// (`--velocity-filter-s 0`), which would average the alternation.
#[test]
fn replay_alternating_caution_and_warning_shows_caution() {
    let dir = std::env::temp_dir().join(format!("host-sim-alternate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("alternate.csv");
    let mut rows = vec!["time_s,vx_m_s,vz_m_s,mass_kg,density_kg_m3".to_string()];
    rows.push("0.00,2.74,0,3500,1.225".into());
    for k in 1..=1100 {
        let t = 0.05 * k as f64;
        let vz = if ((t - 0.05) / 0.5).floor() as i64 % 2 == 0 { -5.5 } else { -6.3 };
        rows.push(format!("{t:.2},2.74,{vz},3500,1.225"));
    }
    std::fs::write(&input, rows.join("\n") + "\n").unwrap();
    let output = dir.join("out.csv");
    let (ok, _, err) =
        host_sim(&["replay", input.to_str().unwrap(), "-o", output.to_str().unwrap(), "--velocity-filter-s", "0"]);
    assert!(ok, "{err}");
    let csv = std::fs::read_to_string(&output).unwrap();
    let mut first_caution = None;
    for l in csv.lines().skip(2) {
        let f: Vec<&str> = l.split(',').collect();
        // Levels as their codes: 1 caution, 2 warning.
        let (t, level, raw): (f64, &str, &str) = (f[1].parse().unwrap(), f[2], f[3]);
        assert!(raw == "1" || raw == "2", "t = {t}: raw {raw}");
        assert_ne!(level, "2", "t = {t}: no Warning lasted 1 s");
        if level == "1" && first_caution.is_none() {
            first_caution = Some(t);
        }
    }
    // The run starts at t = 0.05 s; shown 1 s later.
    let t = first_caution.expect("Caution shown");
    assert!((t - 1.05).abs() < 1e-6, "first Caution at {t} s");
    std::fs::remove_dir_all(&dir).ok();
}

/// `profile constant-vx --vx-over-vh 0.23 --ramp-m-s2 3`, a ramp fast enough that the raw
/// level passes Caution on its way to Warning: each level shows 1 s after its own first raw
/// sample, Caution before Warning (never Clear in between).
#[test]
fn fast_ramp_shows_caution_then_warning_after_their_entry_times() {
    let dir = std::env::temp_dir().join(format!("host-sim-ramp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (p, r) = (dir.join("p.csv"), dir.join("r.csv"));
    let (ok, _, err) =
        host_sim(&["profile", "-o", p.to_str().unwrap(), "constant-vx", "--vx-over-vh", "0.23", "--ramp-m-s2", "3"]);
    assert!(ok, "{err}");
    let (ok, _, err) = host_sim(&["replay", p.to_str().unwrap(), "-o", r.to_str().unwrap()]);
    assert!(ok, "{err}");
    let csv = std::fs::read_to_string(&r).unwrap();
    let rows: Vec<(f64, String, String)> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[1].parse().unwrap(), f[2].to_string(), f[3].to_string())
        })
        .collect();
    let first = |col: usize, level: &str| {
        rows.iter().find(|r| if col == 1 { r.1 == level } else { r.2 == level }).map(|r| r.0).unwrap()
    };
    // Levels as their codes: 1 caution, 2 warning.
    let (raw_c, raw_w) = (first(2, "1"), first(2, "2"));
    let (shown_c, shown_w) = (first(1, "1"), first(1, "2"));
    // The ramp is monotonic (no noise): each raw level persists once reached.
    assert!((shown_c - raw_c - 1.0).abs() < 1e-6, "Caution shown at {shown_c}, raw from {raw_c}");
    assert!((shown_w - raw_w - 1.0).abs() < 1e-6, "Warning shown at {shown_w}, raw from {raw_w}");
    assert!(shown_c < shown_w);
    std::fs::remove_dir_all(&dir).ok();
}

/// A clean synthetic profile replays with exit status 0 and reaches Warning in the ramp.
#[test]
fn profile_then_replay() {
    let dir = std::env::temp_dir().join(format!("host-sim-profile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("p.csv");
    let (ok, _, err) = host_sim(&["profile", "constant-vx", "--vx-over-vh", "0", "-o", p.to_str().unwrap()]);
    assert!(ok, "{err}");
    let v = json(&["replay", p.to_str().unwrap(), "--json"]);
    assert_eq!(v["rows_rejected"], 0);
    assert!(v["first_warning_s"].as_f64().unwrap() > v["first_caution_s"].as_f64().unwrap());
    assert!(v["warning_lead_s"].as_f64().unwrap() > 0.0);
    // The second criterion beside the levels: the axial ramp passes through Johnson 2005's
    // zero-damping region (η −0.45 … −1.5 at μ̄ = 0) and so is inside it for a while, and the
    // rows say when (column johnson_2005_inside, 1 inside): as long as the summary's time.
    let inside = v["time_johnson_2005_s"].as_f64().unwrap();
    assert!(inside > 1.0, "{v}");
    let o = dir.join("o.csv");
    let (_, _, err) = host_sim(&["replay", p.to_str().unwrap(), "-o", o.to_str().unwrap()]);
    let mut r = csv::Reader::from_path(&o).unwrap_or_else(|e| panic!("{e}: {err}"));
    let col = r.headers().unwrap().iter().position(|h| h == "johnson_2005_inside").expect("the column");
    let rows: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    let n = rows.iter().filter(|x| &x[col] == "1").count();
    let dt = rows[1][1].parse::<f64>().unwrap() - rows[0][1].parse::<f64>().unwrap();
    // Each inside row carries one step (the first row's dt is 0): within one step of the sum.
    assert!((n as f64 * dt - inside).abs() <= dt + 1e-9, "{n} rows × {dt} s against {inside} s");
    std::fs::remove_dir_all(&dir).ok();
}

/// `dauphin --points` scores a hand-made file: with the calibrated tables (N = 2: −1.505 …
/// −0.538 and N = 3: −1.662 … −0.341 at μ̄ = 0; both closed by μ̄ = 0.93):
/// (0, −0.9) vrs: inside both → hit, hit; (0, −0.45) entry: inside N = 3 only → miss, hit;
/// (1.5, −1.0) vrs: outside → miss, miss; (0, 0) no_vrs: outside → correct, correct;
/// (0, −1.0) no_vrs: inside both → false alarm, false alarm; a bad row is rejected by line.
#[test]
fn dauphin_scores_points() {
    let dir = std::env::temp_dir().join(format!("host-sim-dauphin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("points.csv");
    std::fs::write(&f, "vx_over_vh,vz_over_vh,observed\n0,-0.9,vrs\n0,-0.45,entry\n1.5,-1.0,vrs\n0,0,no_vrs\n0,-1.0,no_vrs\n0.2,x,vrs\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(["dauphin", "--points", f.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3), "a rejected row gives exit status 3, as in replay");
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = &v["points"];
    assert_eq!(p["n_points"], 5);
    let w = &p["warning"];
    assert_eq!(
        (w["hits"].as_u64(), w["misses"].as_u64(), w["false_alarms"].as_u64(), w["correct_rejections"].as_u64()),
        (Some(1), Some(2), Some(1), Some(1))
    );
    let c = &p["caution"];
    assert_eq!(
        (c["hits"].as_u64(), c["misses"].as_u64(), c["false_alarms"].as_u64(), c["correct_rejections"].as_u64()),
        (Some(2), Some(1), Some(1), Some(1))
    );
    let rej = p["rejected"].as_array().unwrap();
    assert_eq!(rej.len(), 1);
    assert_eq!((rej[0]["line"].as_u64(), rej[0]["kind"].as_str()), (Some(7), Some("not_a_number")), "{rej:?}");
    assert!(rej[0]["reason"].as_str().unwrap().starts_with("vz_over_vh = `x` is not a number"), "{rej:?}");
    let pts = p["points"].as_array().unwrap();
    assert_eq!(pts.len(), 5);
    // Objects that name what they hold: (0, -0.9) observed VRS is inside Warning on the calibrated Dauphin.
    assert_eq!(
        (pts[0]["line"].as_u64(), pts[0]["observed"].as_str(), pts[0]["warning"].as_str()),
        (Some(2), Some("vrs"), Some("hit")),
        "{pts:?}"
    );
    // The second opinion, Johnson 2005's zero-damping region from its published constants
    // (N' −0.45 … X' −1.5 at μ̄ = 0, closed at μ̄ = 0.95): (0, −0.9) inside, a hit; (1.5, −1.0)
    // beyond its closure, a miss; (0, 0) outside, a correct rejection; (0, −1.0) inside, a false
    // alarm. (0, −0.45) lies on its entry edge, where f32 rounding decides.
    let j = &p["johnson_2005"];
    assert_eq!((j["false_alarms"].as_u64(), j["correct_rejections"].as_u64()), (Some(1), Some(1)), "{j}");
    assert_eq!(j["hits"].as_u64().unwrap() + j["misses"].as_u64().unwrap(), 3, "{j}");
    assert_eq!((pts[0]["johnson_2005"].as_str(), pts[2]["johnson_2005"].as_str()), (Some("hit"), Some("miss")));
    let a = &p["agreement"];
    let total: u64 = ["both", "monitor_only", "johnson_only", "neither"].iter().map(|k| a[k].as_u64().unwrap()).sum();
    assert_eq!(total, 5, "{a}");
    assert_eq!(v["no_vrs_beyond_1_warning"], true);
    assert_eq!(v["descents"].as_array().unwrap().len(), 6);
    for name in ["dauphin_inflow.svg", "dauphin_boundary.svg", "dauphin.json"] {
        assert!(dir.join("out").join(name).exists(), "{name}");
    }
    // The points are drawn, marked by outcome: 2 hits and 2 misses against Caution, one false alarm.
    let svg = std::fs::read_to_string(dir.join("out").join("dauphin_boundary.svg")).unwrap();
    for label in ["your points: VRS, inside Caution (hit)", "your points: VRS, outside Caution (miss)", "(false alarm)"]
    {
        assert!(svg.contains(label), "{label} not on the figure");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// after three −0.15° collective steps momentum theory settles in
/// a small descent while the calibrated RVM departs into a large one, with the Warning before
/// η passes −1; an early collective pull arrests the descent (the paper's late pull that does
/// not is no longer reproduced: see the comment below).
#[test]
fn simulate_reproduces_the_papers_qualitative_results() {
    let dir = std::env::temp_dir().join(format!("host-sim-sim-{}", std::process::id()));
    let v = json(&["simulate", "--scenario", "collective-steps", "--out", dir.to_str().unwrap(), "--json"]);
    assert_eq!(v["scenario"], "collective-steps");
    let runs = v["runs"].as_array().unwrap();
    let by = |case: &str| runs.iter().find(|r| r["case"] == case).unwrap_or_else(|| panic!("{case} missing"));
    for r in runs {
        for key in ["model", "preset", "final_eta", "t_eta_below_minus_1_s", "warning_lead_s"] {
            assert!(r.get(key).is_some(), "missing {key}");
        }
    }
    let mt = by("mt")["final_eta"].as_f64().unwrap();
    assert!(mt > -0.5 && mt < 0.0, "momentum theory settles near a small descent: {mt}");
    let cal = by("rvm-calibrated");
    assert!(cal["final_eta"].as_f64().unwrap() < -1.2, "{cal}");
    assert!(cal["warning_lead_s"].as_f64().unwrap() > 0.0, "{cal}");
    let v = json(&["simulate", "--scenario", "collective-pull", "--out", dir.to_str().unwrap(), "--json"]);
    let runs = v["runs"].as_array().unwrap();
    let run = |case: &str| runs.iter().find(|r| r["case"] == case).unwrap_or_else(|| panic!("{case} missing"));
    let by = |case: &str| run(case)["final_eta"].as_f64().unwrap();
    // The paper's Fig. 13 with the calibrated constants: +0.8° of collective at 0.2 s, while
    // the descent is still at η ≈ −0.6, arrests it (the rotor climbs out); the same pull made
    // once the descent has passed η = −1.0 does not (it keeps descending below η = −1).
    assert!(by("rvm-calibrated-pull-0.2s") > -0.6, "the early pull arrests the descent");
    let late = run("rvm-calibrated-pull-at-eta-1");
    assert!(late["steps_at_s"][0].as_f64().is_some_and(|t| t > 0.2), "the late pull fired by state: {late}");
    assert!(by("rvm-calibrated-pull-at-eta-1") < -1.0, "the late pull does not arrest the descent: {late}");
    std::fs::remove_dir_all(&dir).ok();
}

/// `power`: (M8) at hover for momentum theory is the closed form κ C_T sqrt(C_T/2) + σ C_d0/8
/// (ν = 1) = 1.15·0.004·sqrt(0.002) + 0.05·0.01/8 = 2.68223e-4; the Castles & Gray torque points
/// are compared by trend.
#[test]
fn power_matches_closed_form_at_hover() {
    let dir = std::env::temp_dir().join(format!("host-sim-power-{}", std::process::id()));
    let v = json(&["power", "--models", "mt,rvm-calibrated", "--out", dir.to_str().unwrap(), "--json"]);
    let want = 1.15 * 0.004 * 0.002f64.sqrt() + 0.05 * 0.01 / 8.0;
    let mt = v["models"][0]["cq_hover"].as_f64().unwrap();
    assert!((mt - want).abs() < 1e-9, "{mt} vs {want}");
    assert!(v["data_points"].as_u64().unwrap() > 40);
    assert!(dir.join("power_trend.svg").exists() && dir.join("power.csv").exists());
    std::fs::remove_dir_all(&dir).ok();
}

/// `scatter`: the same seed gives the same result; bins add up to the points; with one sample
/// per point the band has zero width, so (λ1 printed to two decimals) no point lies inside it,
/// while 20 samples cover most of the pre-transition data.
#[test]
fn scatter_is_reproducible_and_its_band_behaves() {
    let dir = std::env::temp_dir().join(format!("host-sim-scatter-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let a = json(&["scatter", "--seed", "7", "--out", out, "--json"]);
    let b = json(&["scatter", "--seed", "7", "--out", out, "--json"]);
    assert_eq!(a, b);
    let n: u64 = a["bins"].as_array().unwrap().iter().map(|b| b["n_points"].as_u64().unwrap()).sum();
    assert_eq!(n, a["n_points"].as_u64().unwrap());
    assert!(a["fraction_inside"].as_f64().unwrap() > 0.5);
    let one = json(&["scatter", "--seed", "7", "--n", "1", "--out", out, "--json"]);
    assert_eq!(one["fraction_inside"].as_f64().unwrap(), 0.0);
    let fl = a["thrust_fluctuation"].as_array().unwrap();
    assert_eq!(fl.len(), 25);
    assert!(fl.iter().all(|f| f["dt_over_t"].as_f64().unwrap() >= 0.0));
    std::fs::remove_dir_all(&dir).ok();
}

/// `validate castles-gray --models bemt-rvm-paper`: the blade-element RVM's collective against
/// the measured θ_0.75 at all 143 points with θ_0.75 and λ2 ≤ 2.4. The issue asks for the error
/// to be reported; this bounds regressions: RMS ≤ 1.5° (measured 1.22°) and |bias| ≤ 0.5°
/// (measured +0.04°).
#[test]
fn bemt_collective_against_castles_gray() {
    let v = json(&["validate", "castles-gray", "--models", "bemt-rvm-paper", "--json"]);
    let c = &v["collective"][0];
    assert_eq!(c["n_points"], 143);
    assert!(c["rms_deg"].as_f64().unwrap() <= 1.5, "{c}");
    assert!(c["bias_deg"].as_f64().unwrap().abs() <= 0.5, "{c}");
}

/// rotor speed and radius do not enter the non-dimensional blade-element RVM at all
/// (μ_z = V/ΩR, C_T, σ, the ring spacing (M1) from C_T and N_b), so their curves are identical
/// to the bit — the paper's "insignificant effect" in its strongest form; −12° twist raises the
/// peak and moves it to a faster descent (the direction both the test and the paper report).
#[test]
fn sensitivity_rotor_speed_is_exactly_nil_and_twist_raises_the_peak() {
    let dir = std::env::temp_dir().join("vrs-cli-sensitivity");
    let out = dir.to_str().unwrap();
    let v = json(&["sensitivity", "rotor-speed", "--out", out, "--json"]);
    let vars = v["variants"].as_array().unwrap();
    assert_eq!(vars.len(), 4);
    for x in vars {
        assert_eq!(x["max_abs_nu_difference"].as_f64().unwrap(), 0.0, "{}", x["name"]);
        assert_eq!(x["unconverged_points"].as_u64().unwrap(), 0);
    }
    let v = json(&["sensitivity", "twist", "--out", out, "--json"]);
    let t12 =
        v["variants"].as_array().unwrap().iter().find(|x| x["twist_deg"].as_f64().unwrap().round() == -12.0).unwrap();
    assert!(t12["peak_change"].as_f64().unwrap() > 0.0 && t12["peak_eta_change"].as_f64().unwrap() > 0.0, "{t12}");
    assert!(dir.join("sensitivity_twist.csv").exists() && dir.join("sensitivity_twist.svg").exists());
    let (ok, _, err) = host_sim(&["sensitivity", "taper", "--ct", "0.5", "--out", out]);
    assert!(!ok && err.contains("--ct") && err.contains("range"), "{err}");
}

/// the blade-element boundary at μ̄ = 0 (calibrated constants): every interval lies in
/// the scanned range with entry above exit, for both criteria and both ring counts, Johnson's
/// N', X' are reported, and `--out` writes the JSON and the plot.
#[test]
fn bemt_boundary_json() {
    let dir = std::env::temp_dir().join("vrs-cli-bemt-boundary");
    let v =
        json(&["bemt-boundary", "--preset", "calibrated", "--step", "0.1", "--out", dir.to_str().unwrap(), "--json"]);
    assert!(dir.join("bemt_boundary.svg").exists() && dir.join("bemt_boundary.json").exists());
    let rings = v["rings"].as_array().unwrap();
    assert_eq!(rings.len(), 2);
    for r in rings {
        for key in ["bemt_nu_eta", "bemt_dct", "reduced"] {
            let i = &r[key];
            assert!(i.is_object(), "{key} missing for N = {}: {r}", r["rings"]);
            let (e, x) = (i["entry"].as_f64().unwrap(), i["exit"].as_f64().unwrap());
            assert!(e <= 0.5 && x >= -3.0 && e > x, "{key}: {e} … {x}");
        }
    }
    assert!((v["johnson_2005"][0][1]["entry"].as_f64().unwrap() + 0.45).abs() < 1e-3);
}

/// `calibrate --target bemt-rvm` lowers the reduced model's RMS against the
/// blade-element curves below that of the blade-element model's own constants (the start
/// includes them), and writes a loadable preset.
#[test]
fn calibrate_to_the_blade_element_model() {
    let path = std::env::temp_dir().join("vrs-cli-bemt-fit.toml");
    let v =
        json(&["calibrate", "--target", "bemt-rvm", "--iterations", "60", "--out", path.to_str().unwrap(), "--json"]);
    let fitted = v["rms"].as_f64().unwrap();
    let own = v["rms_with_bemt_constants"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).fold(0.0, f64::max);
    assert!(fitted < own, "fitted {fitted} vs own constants {own}");
    let (ok, _, err) = host_sim(&["inflow", "--eta", "-1", "--preset", path.to_str().unwrap(), "--json"]);
    assert!(ok, "{err}");
}

/// negative numbers take a space (`--ct -0.006`); a value
/// outside a flag's range, NaN or infinite is refused with the flag and its range named (exit
/// 2, no panic), never passed on to the f64 reference or printed as NaN.
#[test]
fn numeric_flags_are_range_checked_and_take_negative_numbers() {
    let v = json(&["inflow", "--eta", "-1.5", "--mu-bar", "0.1", "--ct", "0.006", "--json"]);
    assert!((v["eta"].as_f64().unwrap() + 1.5).abs() < 1e-6);
    for (args, flag, why) in [
        (vec!["inflow", "--eta", "-1.5", "--ct", "-0.006"], "--ct", "outside the accepted range 0.0001 to 0.05"),
        (vec!["inflow", "--eta", "-1.5", "--ct=nan"], "--ct", "not finite"),
        (vec!["inflow", "--eta", "-1.5", "--mu-bar", "nan"], "--mu-bar", "not finite"),
        (vec!["inflow", "--eta", "inf"], "--eta", "not finite"),
        (vec!["inflow", "--eta", "1e39"], "--eta", "too large for single precision"),
        (vec!["inflow", "--eta", "-1", "--ct", "1"], "--ct", "outside the accepted range"),
        (vec!["curve", "--ct", "nan", "--out", "/nonexistent"], "--ct", "not finite"),
        (vec!["replay", "x.csv", "--descent-threshold-m-s", "nan"], "--descent-threshold-m-s", "not finite"),
        (vec!["profile", "constant-vx", "--vx-over-vh", "50"], "--vx-over-vh", "outside the accepted range 0 to 5"),
        (vec!["profile", "--noise-m-s=-1", "constant-vx", "--vx-over-vh", "0.2"], "--noise-m-s", "outside"),
        (vec!["profile", "constant-vx", "--vx-over-vh", "0.2", "--ramp-m-s2=-0.3"], "--ramp-m-s2", "outside"),
        (vec!["profile", "steep-approach", "--decel-m-s2", "0"], "--decel-m-s2", "outside"),
        (vec!["kring", "--x", "-0.5", "--z", "nan"], "--z", "not finite"),
        (vec!["power", "--ct", "inf"], "--ct", "not finite"),
        (vec!["sensitivity", "twist", "--ct", "0"], "--ct", "outside"),
        (vec!["bemt-boundary", "--mu-bar", "0,5"], "--mu-bar", "outside the accepted range 0 to 2"),
        (vec!["bemt-boundary", "--step", "nan"], "--step", "not finite"),
        (vec!["calibrate", "--boundary-weight", "nan"], "--boundary-weight", "not finite"),
        (vec!["calibrate", "--iterations", "0"], "--iterations", "1..=10000"),
        (vec!["scatter", "--n", "0"], "--n", "1..=10000"),
        (vec!["simulate", "--rings", "4"], "--rings", "0..=3"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_host-sim")).args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(flag) && err.contains(why), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// a closed pipe ends the program quietly (no panic in `println!`).
#[test]
fn a_closed_pipe_ends_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .arg("grid-dump")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 10];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap(); // then the pipe closes
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.is_empty(), "stderr after a closed pipe: {err}");
}

/// `replay same.csv -o same.csv` refuses and keeps the input; a missing input leaves no output
/// file (not even an empty one); an existing output is replaced only by a finished run.
#[test]
fn replay_never_destroys_data() {
    let dir = std::env::temp_dir().join(format!("host-sim-nodestroy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("same.csv");
    let text = "time_s,vx_m_s,vz_m_s,mass_kg,density_kg_m3\n0.0,0,0,3500,1.225\n0.1,0,-1,3500,1.225\n";
    std::fs::write(&input, text).unwrap();
    let (ok, _, err) = host_sim(&["replay", input.to_str().unwrap(), "-o", input.to_str().unwrap()]);
    assert!(!ok && err.contains("is the input file"), "{err}");
    assert_eq!(std::fs::read_to_string(&input).unwrap(), text, "the input was changed");
    let out = dir.join("out.csv");
    let (ok, _, err) = host_sim(&["replay", dir.join("missing.csv").to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(!ok && err.contains("cannot open"), "{err}");
    assert!(!out.exists(), "an output was created for a missing input");
    let header_only = dir.join("header.csv");
    std::fs::write(&header_only, "time_s,vx_m_s,vz_m_s\n\n").unwrap();
    let (ok, _, err) = host_sim(&["replay", header_only.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(!ok && err.contains("no data rows"), "a header-only file gave a summary: {err}");
    assert!(!out.exists(), "an output was created for a header-only input");
    std::fs::write(&out, "keep me").unwrap();
    let (ok, _, err) = host_sim(&["replay", input.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap().lines().count(), 3, "header and two rows");
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(".host-sim-"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// a 1 M-row replay file with known bad rows of every kind (decimal commas and one field too
/// many: more fields than the header; fields missing, not a number, a stray quote, a non-UTF-8
/// line, time going back, a one-row clock glitch of +9999 s, t = 1e300; and samples the
/// monitor finds unusable: not finite, implausible value), blank and comment lines, in LF, CRLF
/// and CR endings: every sample (good or unusable) reaches the output with its physical line;
/// the first 20 rejected rows and the first 20 unusable samples are listed on stderr and the
/// rest counted, every one is in the JSON at its physical line and in the counts by reason.
#[test]
fn a_million_rows_with_every_kind_of_bad_row_in_every_line_ending() {
    let dir = std::env::temp_dir().join(format!("host-sim-million-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad_kinds: [&dyn Fn(f64) -> Vec<u8>; 11] = [
        &|t| format!("{t:.2},2,0,5,-1,0,3500,1.225").into_bytes(), // decimal commas: more fields than the header
        &|t| format!("{t:.2},0,-1,3500,1.225,7").into_bytes(),     // one field too many
        &|t| format!("{t:.2},0").into_bytes(),
        &|t| format!("{t:.2},0,abc,3500,1.225").into_bytes(),
        &|t| format!("{t:.2},0,inf,3500,1.225").into_bytes(),
        &|t| format!("{t:.2},0,-500,3500,1.225").into_bytes(),
        &|t| format!("{t:.2},0,\"-1,3500,1.225").into_bytes(),
        &|t| [format!("{t:.2},0,").as_bytes(), b"\xff\xfe", b",3500,1.225"].concat(),
        &|t| format!("{:.2},0,-1,3500,1.225", t - 1.0).into_bytes(),
        &|t| format!("{:.2},0,-1,3500,1.225", t + 9999.0).into_bytes(),
        &|_| b"1e300,0,-1,3500,1.225".to_vec(),
    ];
    for (name, ending, rows) in [("lf", &b"\n"[..], 1_000_000usize), ("crlf", b"\r\n", 200_000), ("cr", b"\r", 200_000)]
    {
        let input = dir.join(format!("{name}.csv"));
        let (mut text, mut good, mut bad) = (Vec::with_capacity(rows * 24), Vec::new(), Vec::new());
        let mut unusable = Vec::new();
        let mut field_count = 0u64;
        text.extend_from_slice(b"time_s,vx_m_s,vz_m_s,mass_kg,density_kg_m3");
        text.extend_from_slice(ending);
        let mut line = 1u64;
        for k in 0..rows {
            let t = 0.05 * k as f64;
            if k % 5000 == 2500 {
                text.extend_from_slice(ending); // a blank line
                line += 1;
            }
            if k % 7000 == 3500 {
                text.extend_from_slice(b"# a comment line"); // skipped, counted
                text.extend_from_slice(ending);
                line += 1;
            }
            line += 1;
            if k % 997 == 500 {
                let kind = (k / 997) % bad_kinds.len();
                text.extend_from_slice(&bad_kinds[kind](t));
                // Kinds 4 and 5 (inf, -500) are samples: processed, flagged unusable.
                if kind == 4 || kind == 5 {
                    unusable.push(line);
                    good.push(line);
                } else {
                    bad.push(line);
                }
                field_count += u64::from(kind <= 2);
            } else {
                text.extend_from_slice(format!("{t:.2},2,{:.3},3500,1.225", -((k % 200) as f64) * 0.01).as_bytes());
                good.push(line);
            }
            text.extend_from_slice(ending);
        }
        std::fs::write(&input, &text).unwrap();
        let output = dir.join(format!("{name}.out.csv"));
        let out = Command::new(env!("CARGO_BIN_EXE_host-sim"))
            .args(["replay", input.to_str().unwrap(), "-o", output.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(3), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        let stderr = String::from_utf8_lossy(&out.stderr);
        // The first 20 are listed as they come, the rest counted; the JSON keeps every one.
        let reported: Vec<u64> =
            stderr.lines().filter_map(|l| l.split(": rejected:").next()?.rsplit(':').next()?.parse().ok()).collect();
        assert_eq!(reported, bad[..20], "{name}: listed rejected lines");
        assert!(stderr.contains(&format!("{} more rejected rows not listed", bad.len() - 20)), "{name}: {stderr}");
        let listed_unusable: Vec<u64> =
            stderr.lines().filter_map(|l| l.split(": unusable:").next()?.rsplit(':').next()?.parse().ok()).collect();
        assert_eq!(listed_unusable, unusable[..20], "{name}: listed unusable lines");
        assert!(
            stderr.contains(&format!("{} more unusable samples not listed", unusable.len() - 20)),
            "{name}: {stderr}"
        );
        assert!(stderr.lines().all(|l| l.len() < 300), "{name}: a message longer than 300 characters");
        let csv = std::fs::read_to_string(&output).unwrap();
        let lines: Vec<u64> = csv.lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
        assert_eq!(lines.len(), good.len(), "{name}: good rows in the output");
        assert!(lines == good, "{name}: output lines differ from the good input lines");
        let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(summary["rows_processed"], good.len() as u64);
        assert_eq!(summary["rows_rejected"], bad.len() as u64);
        let kept: Vec<u64> =
            summary["bad_rows"].as_array().unwrap().iter().map(|b| b["line"].as_u64().unwrap()).collect();
        assert_eq!(kept, bad, "{name}: every rejected line in the JSON");
        let kept: Vec<u64> =
            summary["unusable_rows"].as_array().unwrap().iter().map(|b| b["line"].as_u64().unwrap()).collect();
        assert_eq!(kept, unusable, "{name}: every unusable line in the JSON");
        assert_eq!(summary["samples_unusable"], unusable.len() as u64);
        let by_reason: u64 =
            summary["rejected_by_reason"].as_object().unwrap().values().map(|n| n.as_u64().unwrap()).sum();
        assert_eq!(by_reason, bad.len() as u64, "{name}: counts by reason");
        assert_eq!(summary["rejected_by_reason"]["field count"].as_u64(), Some(field_count), "{name}");
        assert_eq!(summary["blank_lines"], (rows as u64 + 2499) / 5000);
        assert_eq!(summary["comment_lines"], (rows as u64 + 3499) / 7000);
        assert_eq!(summary["time_segments"], 1);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// a real jump of the recording's clock (every row after it follows it)
/// starts a new time segment instead of rejecting the rest of the file.
#[test]
fn a_real_clock_jump_starts_a_new_segment() {
    let dir = std::env::temp_dir().join(format!("host-sim-jump-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("jump.csv");
    let mut rows = vec!["time_s,vx_m_s,vz_m_s".to_string()];
    for k in 0..100 {
        let t = if k < 50 { 0.05 * k as f64 } else { 500.0 + 0.05 * k as f64 };
        rows.push(format!("{t:.2},0,-1"));
    }
    std::fs::write(&input, rows.join("\n") + "\n").unwrap();
    let v = json(&["replay", input.to_str().unwrap(), "--json"]);
    assert_eq!(v["rows_processed"], 100);
    assert_eq!(v["rows_rejected"], 0);
    assert_eq!(v["time_segments"], 2);
    std::fs::remove_dir_all(&dir).ok();
}

/// unusable data is listed and skipped, and a file with no usable row is an error (not 0 points
/// scored with exit 0, a preset fitted to 0 points, or an RMS of NaN for every model from one
/// λ1 = NaN row).
#[test]
fn unusable_data_is_rejected_and_an_empty_file_is_an_error() {
    let dir = std::env::temp_dir().join(format!("host-sim-baddata-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let garbage = dir.join("garbage.txt");
    std::fs::write(&garbage, "garbage\nfoo\n").unwrap();
    let g = garbage.to_str().unwrap();
    let dauphin_out = dir.join("dauphin-out");
    for args in [
        vec!["dauphin", "--points", g, "--out", dauphin_out.to_str().unwrap(), "--json"],
        vec!["validate", "castles-gray", "--data", g, "--json"],
        vec!["calibrate", "--data", g, "--iterations", "1", "--out", dir.join("c.toml").to_str().unwrap()],
    ] {
        let (ok, _, err) = host_sim(&args);
        assert!(!ok, "{args:?} accepted a file with no usable row");
        assert!(err.contains("garbage.txt"), "{args:?}: {err}");
    }
    assert!(!dir.join("c.toml").exists(), "a preset was written from no data");
    assert!(!dauphin_out.exists(), "dauphin wrote its figures before refusing the points file");
    // One λ1 = NaN row (line 3 of the shipped table, behind a blank line: physical line 4).
    let shipped =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/castles_gray_1951_table1.csv")).unwrap();
    let mut lines: Vec<String> = shipped.lines().map(String::from).collect();
    lines[2] = lines[2].replace(",1.98,", ",NaN,");
    lines.insert(1, String::new());
    let nan = dir.join("nan.csv");
    std::fs::write(&nan, lines.join("\r\n") + "\r\n").unwrap();
    let (ok, stdout, err) = host_sim(&["validate", "castles-gray", "--data", nan.to_str().unwrap(), "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    let rejected = v["data"]["rejected"].as_array().unwrap();
    assert!(rejected.iter().any(|r| r.as_str().unwrap().starts_with("line 4: lambda1_thrust = NaN")), "{rejected:?}");
    for m in v["models"].as_array().unwrap() {
        assert!(m["rms"].as_f64().is_some_and(f64::is_finite), "{}: {}", m["name"], m["rms"]);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// every length has a stated bound: a profile beyond 10 M rows and a custom
/// simulation beyond 3 600 s are refused with the limit named (unbounded, they would exhaust
/// memory); a long profile streams (checked by its row count here, its
/// memory by the README's command).
#[test]
fn lengths_are_bounded_with_a_clear_error() {
    let (ok, _, err) = host_sim(&[
        "profile",
        "--rate-hz",
        "1000",
        "constant-vx",
        "--vx-over-vh",
        "0.2",
        "--ramp-m-s2",
        "0.01",
        "--max-descent-m-s",
        "100",
        "--hold-s",
        "600",
    ]);
    assert!(!ok && err.contains("more than the limit of 10000000"), "{err}");
    let dir = std::env::temp_dir().join(format!("host-sim-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("custom.csv");
    std::fs::write(&input, "time_s,collective_delta_deg\n0,0\n1e9,-0.5\n").unwrap();
    let (ok, _, err) = host_sim(&[
        "simulate",
        "--scenario",
        "custom",
        "--input",
        input.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert!(!ok && err.contains(":3: time_s = 1000000000 beyond the 3600 s"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

/// the help a user reads: `replay --help` lists the columns, ranges and
/// exit codes; the model names are listed where a model is chosen; every `--json` flag says
/// what it does; the `--rings` default shows as it is typed.
#[test]
fn help_lists_columns_names_and_exit_codes() {
    let help = |args: &[&str]| host_sim(args).1;
    let replay = help(&["replay", "--help"]);
    for want in [
        "time_s",
        "density_kg_m3",
        "rotor_rad_s",
        "0.3 to 1.5",
        "Exit status: 0",
        "3 some rows rejected",
        "forward_speed_to_exit_*_m_s",
    ] {
        assert!(replay.contains(want), "replay --help lacks {want}");
    }
    for cmd in ["replay", "validate"] {
        assert!(help(&[cmd, "--help"]).contains("johnson2005"), "{cmd} --help lists no model names");
    }
    for cmd in ["power", "scatter", "sensitivity", "bemt-boundary", "boundary", "inflow", "validate"] {
        let h = help(&[cmd, "--help"]);
        // The description is on the flag's line or, in clap's wide layout, on the next one.
        let lines: Vec<&str> = h.lines().collect();
        let i = lines.iter().position(|l| l.trim_start().starts_with("--json")).expect("--json listed");
        let text = format!("{} {}", lines[i].trim(), lines.get(i + 1).map_or("", |l| l.trim()));
        assert!(text.contains("Machine-readable"), "{cmd}: `{text}`");
    }
    for cmd in [["profile", "steep-approach"], ["profile", "segmented-approach"]] {
        let h = help(&[cmd[0], cmd[1], "--help"]);
        let lines: Vec<&str> = h.lines().collect();
        for (i, l) in
            lines.iter().enumerate().filter(|(_, l)| l.trim_start().starts_with("--") && !l.contains("--help"))
        {
            let next = lines.get(i + 1).map_or("", |n| n.trim());
            let described = l.split_whitespace().count() > 2 || (!next.is_empty() && !next.starts_with('-'));
            assert!(described, "{cmd:?}: option without a description: `{l}`");
        }
    }
    assert!(help(&["curve", "--help"]).contains("[default: 0,1,2,3,4]"));
    assert!(help(&["--help"]).contains("Exit status"));
}

/// what a user reads: an implausible value in exponent form, no stray space
/// before a closing parenthesis, an f32 overflow called that, the summary's V_z at the first
/// Caution and Warning, calibrate's closures without `Some(…)`, hyphens kept in file names.
#[test]
fn messages_read_well() {
    let dir = std::env::temp_dir().join(format!("host-sim-messages-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("in.csv");
    let mut rows = vec![
        "time_s,vx_m_s,vz_m_s,mass_kg,load_factor".to_string(),
        "0,0,-1e30,3500,1".into(),
        "0.05,0,0,3500,9".into(),
        "0.1,0,1e39,3500,1".into(),
    ];
    for k in 3..400 {
        rows.push(format!("{:.2},0,{:.3},3500,1", 0.05 * k as f64, -0.05 * k as f64));
    }
    std::fs::write(&input, rows.join("\n") + "\n").unwrap();
    let (_, stdout, stderr) = host_sim(&["replay", input.to_str().unwrap()]);
    assert!(stderr.contains("vz_m_s = -1e30 m/s is outside -150 to 150 m/s"), "{stderr}");
    assert!(stderr.contains("load_factor = 9 is outside 0.2 to 4"), "{stderr}");
    // 1e39 overflows single precision: the monitor receives it as firmware would, infinite.
    assert!(stderr.contains("vz_m_s = inf is not finite"), "{stderr}");
    assert!(stdout.contains("first caution: ") && stdout.contains("(V_z -"), "{stdout}");
    let (ok, stdout, err) =
        host_sim(&["calibrate", "--iterations", "1", "--out", dir.join("c.toml").to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(!stdout.contains("Some(") && !stdout.contains("None"), "{stdout}");
    let (ok, _, err) = host_sim(&["simulate", "--scenario", "collective-steps", "--out", dir.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(dir.join("collective-steps_eta.svg").exists(), "hyphen lost in the file name");
    // Plots: no "-0" tick, and the last time tick (120 s) is drawn.
    let svg = std::fs::read_to_string(dir.join("collective-steps_eta.svg")).unwrap();
    let texts: Vec<&str> = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| t.split_once('>').and_then(|(_, rest)| rest.split("</text>").next()))
        .map(str::trim)
        .collect();
    assert!(!texts.iter().any(|t| *t == "-0" || *t == "-0.0"), "a -0 tick label: {texts:?}");
    assert!(texts.contains(&"120"), "the last x tick label is missing: {texts:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The noise study's claims, on 20 seeds per row (the report runs 50): with white noise of
/// σ 1.0 m/s on V_x and V_z the first Caution of every descent into the VRS comes within 1 s
/// of the noise-free run (median), and normal flight (hover, level flight, approaches) raises
/// no alert at any noise level.
#[test]
fn noise_study_meets_its_claims() {
    let (ok, out, err) = host_sim(&["noise-study", "--seeds", "20", "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 64, "8 scenarios × 2 noises × 2 levels × 2 rates");
    for r in rows {
        let name = format!("{} {} σ {} at {} Hz", r["scenario"], r["noise"], r["sigma_m_s"], r["rate_hz"]);
        if r["normal"].as_bool().unwrap() {
            assert_eq!(r["false_alerts_per_h"].as_f64(), Some(0.0), "{name}");
        } else if r["noise"] == "white" && r["sigma_m_s"].as_f64() == Some(1.0) {
            let median = r["caution_delay"]["median_s"].as_f64().unwrap_or(f64::INFINITY);
            assert!(median <= 1.0, "{name}: median delay {median} s");
        }
    }
}

/// A scratch folder for one test.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("host-sim-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// host-sim with `args` and `stdin` as standard input: (exit code, stdout, stderr).
fn host_sim_io(args: &[&str], stdin: &[u8]) -> (Option<i32>, String, String) {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(args)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // A command that refuses its arguments exits without reading: a closed pipe is no error here.
    let _ = child.stdin.take().unwrap().write_all(stdin);
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A row with more fields than the header is rejected with its line, not read with its extra
/// fields dropped: the decimal-comma row `1,10,2,5,-6,0` (1.10 s, 2.5 m/s, −6.0 m/s) under
/// `time_s,vx_m_s,vz_m_s` would otherwise replay as V_x = 10, V_z = +2 m/s.
#[test]
fn a_row_with_more_fields_than_the_header_is_rejected() {
    let dir = scratch("extra-fields");
    let f = dir.join("in.csv");
    std::fs::write(&f, "time_s,vx_m_s,vz_m_s\n0,0,0\n1,10,2,5,-6,0\n1.2,0,-1\n").unwrap();
    let out = dir.join("out.csv");
    let (code, stdout, stderr) =
        host_sim_io(&["replay", f.to_str().unwrap(), "-o", out.to_str().unwrap(), "--json"], b"");
    assert_eq!(code, Some(3), "{stderr}");
    assert!(stderr.contains("in.csv:3: rejected: 6 fields, the header has 3 (decimal commas?"), "{stderr}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!((v["rows_processed"].as_u64(), v["rows_rejected"].as_u64()), (Some(2), Some(1)));
    let lines: Vec<String> =
        std::fs::read_to_string(&out).unwrap().lines().skip(1).map(|l| l[..2].to_string()).collect();
    assert_eq!(lines, ["2,", "4,"]);
    // The same rule in the points and wind-tunnel files.
    let pts = dir.join("points.csv");
    std::fs::write(&pts, "vx_over_vh,vz_over_vh,observed\n0,-0.9,vrs\n0,-0,9,vrs\n").unwrap();
    let (code, _, stderr) =
        host_sim_io(&["dauphin", "--points", pts.to_str().unwrap(), "--out", dir.join("d").to_str().unwrap()], b"");
    assert_eq!(code, Some(3));
    assert!(stderr.contains("points.csv:3: rejected: 4 fields, the header has 3"), "{stderr}");
    let shipped =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/castles_gray_1951_table1.csv")).unwrap();
    let mut lines: Vec<String> = shipped.lines().map(String::from).collect();
    lines[3].push_str(",1");
    let cg = dir.join("cg.csv");
    std::fs::write(&cg, lines.join("\n") + "\n").unwrap();
    let v = json(&["validate", "castles-gray", "--data", cg.to_str().unwrap(), "--json"]);
    let rejected: Vec<&str> = v["data"]["rejected"].as_array().unwrap().iter().map(|r| r.as_str().unwrap()).collect();
    assert!(rejected.iter().any(|r| r.starts_with("line 4: 10 fields, the header has 9")), "{rejected:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// `rotor_speed_rad_s`, the name of `Inputs` and `VrsInputs`, is read (a value outside 0.3–2 ×
/// nominal is flagged unusable by the monitor, which shows it was read; the replay format once
/// dropped it for `rotor_rad_s` and used the nominal speed); an unknown column is an error
/// naming it unless it is listed with --ignore-columns; a column given twice is an error naming
/// both fields.
#[test]
fn columns_are_read_by_their_api_names_and_none_is_dropped_in_silence() {
    let dir = scratch("columns");
    let f = dir.join("api.csv");
    std::fs::write(&f, "time_s,vx_m_s,vz_m_s,rotor_speed_rad_s\n0,0,0,36.65\n0.1,0,-1,5\n0.2,0,-1,36\n").unwrap();
    let (code, stdout, stderr) = host_sim_io(&["replay", f.to_str().unwrap(), "--json"], b"");
    assert_eq!(code, Some(3), "{stderr}");
    assert!(
        stderr.contains("api.csv:3: unusable: rotor_speed_rad_s = 5 rad/s is outside 10.995001 to 73.3 rad/s"),
        "{stderr}"
    );
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!((v["rows_processed"].as_u64(), v["samples_unusable"].as_u64()), (Some(3), Some(1)));
    // The former name is a documented alias, reported as such.
    std::fs::write(&f, "time_s,vx_m_s,vz_m_s,rotor_rad_s\n0,0,0,36.65\n").unwrap();
    let v = json(&["replay", f.to_str().unwrap(), "--json"]);
    assert_eq!(v["aliases_used"][0], "rotor_rad_s → rotor_speed_rad_s");
    let unknown = dir.join("unknown.csv");
    std::fs::write(&unknown, "time_s,vx_m_s,vz_m_s,rotor_speed\n0,0,0,36.65\n").unwrap();
    let (code, _, stderr) = host_sim_io(&["replay", unknown.to_str().unwrap()], b"");
    assert_eq!(code, Some(1));
    assert!(stderr.contains("unknown column `rotor_speed` (field 4)"), "{stderr}");
    assert!(stderr.contains("--ignore-columns"), "{stderr}");
    let v = json(&["replay", unknown.to_str().unwrap(), "--ignore-columns", "rotor_speed", "--json"]);
    assert_eq!(v["ignored_columns"][0], "rotor_speed");
    let twice = dir.join("twice.csv");
    std::fs::write(&twice, "time_s,vx_m_s,vz_m_s,vz_m_s\n0,0,0,-3\n").unwrap();
    let (code, _, stderr) = host_sim_io(&["replay", twice.to_str().unwrap()], b"");
    assert_eq!(code, Some(1));
    assert!(stderr.contains("column `vz_m_s` appears twice (fields 3 and 4)"), "{stderr}");
    // The wind-tunnel table too: a column of notes is an error until it is ignored.
    let shipped =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/castles_gray_1951_table1.csv")).unwrap();
    let noted: Vec<String> =
        shipped.lines().enumerate().map(|(i, l)| format!("{l},{}", if i == 0 { "note" } else { "" })).collect();
    let cg = dir.join("cg.csv");
    std::fs::write(&cg, noted.join("\n") + "\n").unwrap();
    let (code, _, stderr) = host_sim_io(&["validate", "castles-gray", "--data", cg.to_str().unwrap()], b"");
    assert_eq!(code, Some(1));
    assert!(stderr.contains("unknown column `note` (field 10)"), "{stderr}");
    let v = json(&["validate", "castles-gray", "--data", cg.to_str().unwrap(), "--ignore-columns", "note", "--json"]);
    assert_eq!(v["data"]["n_compared"], 142);
    // Thrust measured and weight given: which one is meant is not guessed.
    std::fs::write(&twice, "time_s,vx_m_s,vz_m_s,thrust_n,mass_kg\n0,0,0,34000,3500\n").unwrap();
    let (code, _, stderr) = host_sim_io(&["replay", twice.to_str().unwrap()], b"");
    assert_eq!(code, Some(1));
    assert!(stderr.contains("both thrust_n and mass_kg"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The usual export mistakes are named with what to do: `;` and tab separators, units in the
/// header, upper-case names, a gzip file; `#` comment lines and blank lines are skipped and
/// counted in the summary; a clock jump is listed there.
#[test]
fn export_mistakes_are_named_and_comments_are_read() {
    let dir = scratch("export");
    let cases: [(&str, &[u8], &str); 5] = [
        ("semicolon.csv", b"time_s;vx_m_s;vz_m_s\n0;0;0\n", "fields separated by `;`"),
        ("tab.csv", b"time_s\tvx_m_s\tvz_m_s\n0\t0\t0\n", "fields separated by tabs"),
        ("units.csv", b"time_s,vx (m/s),vz_m_s\n0,0,0\n", "units belong in the name, not in brackets: `vx_m_s`"),
        ("upper.csv", b"TIME_S,vx_m_s,vz_m_s\n0,0,0\n", "names are lower case: `time_s`"),
        ("log.csv.gz", &[0x1f, 0x8b, 8, 0, 0, 0, 0, 0], "is gzip-compressed: decompress it first"),
    ];
    for (name, bytes, want) in cases {
        let f = dir.join(name);
        std::fs::write(&f, bytes).unwrap();
        let (code, _, stderr) = host_sim_io(&["replay", f.to_str().unwrap()], b"");
        assert_eq!(code, Some(1), "{name}");
        assert!(stderr.contains(want), "{name}: {stderr}");
    }
    let f = dir.join("commented.csv");
    let mut rows = vec!["# exported by a flight-test logger".to_string(), "time_s,vx_m_s,vz_m_s".into()];
    for k in 0..40 {
        let t = if k < 20 { 0.1 * k as f64 } else { 600.0 + 0.1 * k as f64 };
        rows.push(format!("{t:.1},0,-1"));
        if k == 5 {
            rows.push(String::new());
            rows.push("  # a note in the middle".into());
        }
    }
    std::fs::write(&f, rows.join("\r\n") + "\r\n").unwrap();
    let v = json(&["replay", f.to_str().unwrap(), "--json"]);
    assert_eq!(
        (v["rows_processed"].as_u64(), v["blank_lines"].as_u64(), v["comment_lines"].as_u64()),
        (Some(40), Some(1), Some(2))
    );
    assert_eq!(v["clock_jumps"][0]["line"], 25, "{}", v["clock_jumps"]);
    let (_, stdout, _) = host_sim_io(&["replay", f.to_str().unwrap()], b"");
    assert!(stdout.contains("skipped: 1 blank lines, 2 comment lines"), "{stdout}");
    assert!(stdout.contains("clock jump at line 25"), "{stdout}");
    std::fs::remove_dir_all(&dir).ok();
}

/// `-` is standard input and standard output: `profile -o -` writes no file named `-`, and
/// `profile | replay - -o -` streams; the rows on stdout, the summary on stderr.
#[test]
fn a_dash_is_standard_input_and_output() {
    let dir = scratch("dash");
    let (ok, profile, err) = {
        let out = Command::new(env!("CARGO_BIN_EXE_host-sim"))
            .current_dir(&dir)
            .args(["profile", "constant-vx", "--vx-over-vh", "0.23", "-o", "-"])
            .output()
            .unwrap();
        (out.status.success(), out.stdout, String::from_utf8_lossy(&out.stderr).into_owned())
    };
    assert!(ok, "{err}");
    assert!(!dir.join("-").exists(), "profile -o - wrote a file named `-`");
    assert!(profile.starts_with(b"time_s,vx_m_s,vz_m_s,mass_kg,density_kg_m3,rotor_speed_rad_s"));
    let rows = profile.iter().filter(|&&b| b == b'\n').count() - 1;
    let (code, stdout, stderr) = host_sim_io(&["replay", "-", "-o", "-"], &profile);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(stdout.lines().count(), rows + 1, "a header and a row per input row on stdout");
    assert!(stdout.starts_with("line,time_s,level"), "{}", &stdout[..40]);
    assert!(stderr.contains(&format!("replay of standard input: {rows} rows read")), "{stderr}");
    // A usage error: exit status 2, as every bad command line.
    let (code, _, stderr) = host_sim_io(&["replay", "-", "-o", "-", "--json"], &profile);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("both write standard output"), "{stderr}");
    // The emitted tables and a preset to standard output.
    let (code, tables, _) = host_sim_io(&["boundary", "--emit", "c", "--out", "-"], b"");
    assert_eq!(code, Some(0));
    assert!(tables.starts_with("// Boundary tables generated") && tables.contains("const VrsBoundaryTables"));
    let (code, preset, _) = host_sim_io(&["calibrate", "--iterations", "1", "--out", "-"], b"");
    assert_eq!(code, Some(0));
    assert!(
        preset.starts_with("# Model preset written by") && preset.contains("\nname = \"calibrated\"\n"),
        "{preset}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// A monitor that cannot warn says so: `dauphin --preset paper` does not call "no VRS beyond
/// V_x/V_h = 1" held for a region that does not exist; `replay --model mt` and `boundary
/// --preset paper` name the empty regions (a line and a JSON field).
#[test]
fn a_monitor_that_cannot_warn_says_so() {
    let dir = scratch("cannot-warn");
    let d = dir.join("d");
    let (code, stdout, _) = host_sim_io(&["dauphin", "--preset", "paper", "--out", d.to_str().unwrap()], b"");
    assert_eq!(code, Some(0));
    assert!(!stdout.contains("Warning holds"), "{stdout}");
    assert!(stdout.contains("Warning not tested (no region)"), "{stdout}");
    assert!(stdout.contains("NOTE: this monitor cannot warn"), "{stdout}");
    let v = json(&["dauphin", "--preset", "paper", "--out", d.to_str().unwrap(), "--json"]);
    assert!(v["no_vrs_beyond_1_warning"].is_null());
    assert!(v["monitor_cannot_warn"].as_str().unwrap().contains("Warning (N = 2) region is empty"));
    let calibrated = json(&["dauphin", "--out", d.to_str().unwrap(), "--json"]);
    assert!(calibrated["monitor_cannot_warn"].is_null());
    let profile = dir.join("descent.csv");
    let (ok, _, err) = host_sim(&["profile", "constant-vx", "--vx-over-vh", "0", "-o", profile.to_str().unwrap()]);
    assert!(ok, "{err}");
    for model in ["mt", "rvm-paper"] {
        let v = json(&["replay", profile.to_str().unwrap(), "--model", model, "--json"]);
        assert!(v["first_warning_s"].is_null());
        assert!(v["monitor_cannot_warn"].as_str().is_some_and(|s| s.contains("empty")), "{model}: {v}");
        let (_, stdout, _) = host_sim_io(&["replay", profile.to_str().unwrap(), "--model", model], b"");
        assert!(stdout.contains("this monitor cannot warn"), "{model}: {stdout}");
    }
    let v = json(&["replay", profile.to_str().unwrap(), "--json"]);
    assert!(v["monitor_cannot_warn"].is_null(), "{v}");
    let v = json(&["boundary", "--preset", "paper", "--json"]);
    assert!(v["monitor_cannot_warn"].as_str().unwrap().contains("regions are empty"), "{v}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The command in an emitted file's header writes it again byte for byte: the ground tables
/// (with `--ct-range LO,HI`, which parses, an envelope and `--name`) and a calibrated preset
/// (with `--name`, written into the preset); the emitted C compiles.
#[test]
fn emitted_files_are_reproduced_by_their_own_header() {
    let dir = scratch("reproduce");
    let rerun = |file: &std::path::Path, prefix: &str| {
        let before = std::fs::read(file).unwrap();
        let text = String::from_utf8_lossy(&before).into_owned();
        let line =
            text.lines().find_map(|l| l.strip_prefix(prefix)).unwrap_or_else(|| panic!("no `{prefix}` in {text}"));
        let cmd = line.trim_end_matches(['`', '.']).trim();
        let args: Vec<&str> = cmd.strip_prefix("host-sim ").unwrap().split(' ').collect();
        std::fs::write(file, b"overwritten").unwrap();
        let (ok, _, err) = host_sim(&args);
        assert!(ok, "{cmd}: {err}");
        assert!(std::fs::read(file).unwrap() == before, "`{cmd}` does not write {} again", file.display());
        cmd.to_string()
    };
    let c = dir.join("tables.c");
    let (ok, stdout, err) = host_sim(&[
        "boundary",
        "--emit",
        "c",
        "--ct-range",
        "0.003,0.012",
        "--name",
        "MY_TABLES",
        "--out",
        c.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("C_T range 0.003 .. 0.012"), "{stdout}");
    let cmd = rerun(&c, "// command: ");
    assert!(cmd.contains("--ct-range 0.003,0.012") && cmd.contains("--name MY_TABLES"), "{cmd}");
    let include = concat!(env!("CARGO_MANIFEST_DIR"), "/../ffi/include");
    let cc = Command::new("cc")
        .args(["-std=c17", "-Wall", "-Werror", "-c", "-I", include, "-o"])
        .arg(dir.join("t.o"))
        .arg(&c)
        .output();
    if let Ok(out) = cc {
        assert!(out.status.success(), "the emitted C does not compile: {}", String::from_utf8_lossy(&out.stderr));
    }
    let rs = dir.join("tables.rs");
    let (ok, stdout, err) = host_sim(&[
        "boundary",
        "--emit",
        "rust",
        "--mass-kg",
        "2500,4000",
        "--load-factor",
        "1,1.2",
        "--name",
        "ENVELOPE",
        "--out",
        rs.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("from the envelope: mass 2500..4000 kg"), "{stdout}");
    let cmd = rerun(&rs, "// command: ");
    assert!(cmd.contains("--mass-kg 2500.0,4000.0"), "{cmd}");
    let preset = dir.join("mine.toml");
    let (ok, _, err) =
        host_sim(&["calibrate", "--iterations", "1", "--name", "my-fit", "--out", preset.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(std::fs::read_to_string(&preset).unwrap().contains("\nname = \"my-fit\"\n"));
    rerun(&preset, "# Model preset written by `");
    std::fs::remove_dir_all(&dir).ok();
}

/// Names that would not compile are refused before anything is written (exit 2), and so is a
/// C_T range that is not LO < HI.
#[test]
fn names_and_ranges_are_checked() {
    let dir = scratch("names");
    let out = dir.join("t.rs");
    for name in ["1bad-name", "foo bar", "static", "_", ""] {
        let o = Command::new(env!("CARGO_BIN_EXE_host-sim"))
            .args(["boundary", "--emit", "rust", "--name", name, "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "--name `{name}` accepted");
        assert!(!out.exists());
    }
    for name in ["foo bar", "a\nb"] {
        let o = Command::new(env!("CARGO_BIN_EXE_host-sim"))
            .args(["calibrate", "--iterations", "1", "--name", name, "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "calibrate --name `{name}` accepted");
    }
    for range in ["0.01,0.003", "0.003", "0.003,1"] {
        let o = Command::new(env!("CARGO_BIN_EXE_host-sim"))
            .args(["boundary", "--emit", "rust", "--ct-range", range, "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "--ct-range {range} accepted");
    }
    let o = Command::new(env!("CARGO_BIN_EXE_host-sim"))
        .args(["curve", "--rings", "7", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "curve --rings 7: a bad argument is exit 2 as everywhere");
    std::fs::remove_dir_all(&dir).ok();
}

/// docs/host-sim.md lists every command, and every flag whose default is a number states its
/// accepted range in `--help` (as "LO to HI", "LO–HI" or "any ...").
#[test]
fn docs_list_every_command_and_help_gives_every_range() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/host-sim.md")).unwrap();
    let help = host_sim(&["--help"]).1;
    let commands: Vec<String> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(String::from))
        .filter(|c| c != "help")
        .collect();
    assert!(commands.len() >= 20, "{commands:?}");
    let mut missing_ranges = Vec::new();
    for c in &commands {
        assert!(doc.contains(&format!("-p host-sim -- {c}")), "docs/host-sim.md does not list `{c}`");
        let h = host_sim(&[c, "--help"]).1;
        // One option per entry: its line and the description lines that follow it.
        let mut entries: Vec<String> = Vec::new();
        for l in h.lines() {
            let t = l.trim_start();
            if t.starts_with("--") || t.starts_with("-o") || t.starts_with("-h") {
                entries.push(t.to_string());
            } else if let Some(e) = entries.last_mut() {
                e.push(' ');
                e.push_str(t);
            }
        }
        for e in entries {
            let default = e.split("[default: ").nth(1).and_then(|d| d.split(']').next()).unwrap_or("");
            let numeric = !default.is_empty() && default.split(',').all(|v| v.trim().parse::<f64>().is_ok());
            let ranged = [" to ", "–", "any "].iter().any(|w| e.contains(w));
            if numeric && !ranged {
                missing_ranges.push(format!("{c}: {e}"));
            }
        }
    }
    assert!(missing_ranges.is_empty(), "flags without a range in --help:\n{}", missing_ranges.join("\n"));
}

/// Points typed with the descent rate positive (VRS observed "in climb") are scored as they
/// are, and a hint says what probably happened; points typed right get none.
#[test]
fn points_typed_with_descent_positive_get_a_hint() {
    let dir = scratch("sign-hint");
    let f = dir.join("points.csv");
    std::fs::write(&f, "vx_over_vh,vz_over_vh,observed\n0,0.9,vrs\n0.2,1.0,entry\n0,0.2,no_vrs\n").unwrap();
    let out = dir.join("d");
    let v = json(&["dauphin", "--points", f.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json"]);
    let hints = v["points"]["hints"].as_array().unwrap();
    assert_eq!(hints.len(), 1, "{hints:?}");
    let h = hints[0].as_str().unwrap();
    assert!(h.contains("in climb (vz_over_vh > 0): 2, e.g. line 2") && h.contains("typed positive"), "{h}");
    assert_eq!(v["points"]["caution"]["misses"], 2, "scored as typed");
    std::fs::write(&f, "vx_over_vh,vz_over_vh,observed\n0,-0.9,vrs\n0,0.2,no_vrs\n").unwrap();
    let v = json(&["dauphin", "--points", f.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json"]);
    assert!(v["points"]["hints"].as_array().unwrap().is_empty());
    std::fs::remove_dir_all(&dir).ok();
}

/// What a newcomer reads agrees with what the tools do: the README's command line for a
/// Cortex-M4F C program has the flags the C firmware image is built with; `boundary --help`
/// states the C_T range `--ct-range` accepts (the model's), and a value outside it is refused
/// with exit status 2; the replay summary reads as one sentence.
#[test]
fn documented_commands_and_ranges_are_the_tools() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md")).unwrap();
    let line = host_sim::target_bench::C_TARGET_FLAGS.join(" ");
    assert!(readme.contains(&format!("arm-none-eabi-gcc {line}")), "README lacks `arm-none-eabi-gcc {line}`");
    let help = host_sim(&["boundary", "--help"]).1;
    let (lo, hi) = (vrs_monitor::support::limits::CT_MIN, vrs_monitor::support::limits::CT_MAX);
    assert!(help.contains(&format!("within {lo} to {hi}")), "boundary --help: {help}");
    let dir = scratch("ct-range");
    let out = dir.join("t.rs");
    let (code, _, err) = host_sim_io(
        &["boundary", "--emit", "rust", "--ct-range", &format!("{},0.01", lo * 0.9), "--out", out.to_str().unwrap()],
        b"",
    );
    assert_eq!(code, Some(2), "{err}");
    let f = dir.join("in.csv");
    std::fs::write(&f, "time_s,vx_m_s,vz_m_s\n0,0,0\n0.1,0,-1\n").unwrap();
    let (_, stdout, _) = host_sim_io(&["replay", f.to_str().unwrap()], b"");
    assert!(stdout.contains("s of it with a caution or warning shown,"), "{stdout}");
    assert!(!stdout.contains("  caution"), "{stdout}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The AH-1S as JSBSim defines it (host-sim/data/jsbsim: its FGRotor file and the aircraft's
/// mass and rotor installation) is a rotor wherever one is accepted: the rotor file (whose
/// aircraft JSBSim's layout finds), the aircraft file and a rotor TOML naming either give the
/// same rotor; the nominal C_T is the closed form of the mapping; `boundary --emit` writes
/// tables that `replay --tables` then flies; what cannot be mapped is named by its element.
#[test]
fn jsbsim_rotor_and_aircraft_files_are_rotors() {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/data/jsbsim/ah1s");
    let rotor_xml = format!("{data}/Engines/ah1s_rotor.xml");
    let aircraft_xml = format!("{data}/ah1s.xml");
    let v = json(&["boundary", "--rotor", &rotor_xml, "--json"]);
    assert_eq!(v["rotor"], "ah1s");
    // C_T = W / (ρ π R² (Ω R)²): 8500 lb empty weight (tanks empty), ISA sea level, R = 22 ft,
    // Ω = 324 rpm; the monitor's f32 against this f64 within 1e-5 relative (f32 rounding of
    // the inputs and of five operations, a few 1e-7 each).
    let (r, omega) = (22.0 * 0.3048, 324.0 * std::f64::consts::PI / 30.0);
    let ct = 8500.0 * 0.453_592_37 * 9.806_65 / (1.225 * std::f64::consts::PI * r * r * (omega * r).powi(2));
    let got = v["ct"].as_f64().unwrap();
    assert!((got / ct - 1.0).abs() <= 1e-5, "C_T {got} against the closed form {ct}");
    let points =
        |v: &Value| [v["ct"].clone(), v["boundaries"][0]["points"].clone(), v["boundaries"][1]["points"].clone()];
    assert_eq!(points(&json(&["boundary", "--rotor", &aircraft_xml, "--json"])), points(&v));
    let dir = std::env::temp_dir().join(format!("host-sim-jsbsim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The mass given separately: C_T scales with it.
    let toml = dir.join("ah1s-light.toml");
    std::fs::write(&toml, format!("jsbsim = \"{rotor_xml}\"\nmass_kg = 3000\n")).unwrap();
    let light = json(&["boundary", "--rotor", toml.to_str().unwrap(), "--json"]);
    let expect = ct * 3000.0 / (8500.0 * 0.453_592_37);
    assert!((light["ct"].as_f64().unwrap() / expect - 1.0).abs() <= 1e-5, "{light}");
    // Tables for it, and a replay that uses them.
    let tables = dir.join("ah1s_tables.rs");
    let (ok, _, err) = host_sim(&[
        "boundary",
        "--rotor",
        &rotor_xml,
        "--emit",
        "rust",
        "--name",
        "AH1S_TABLES",
        "--out",
        tables.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&tables).unwrap();
    assert!(text.contains("// rotor: ah1s"), "{}", &text[..400]);
    let p = dir.join("p.csv");
    let (ok, _, err) =
        host_sim(&["profile", "constant-vx", "--rotor", &rotor_xml, "--vx-over-vh", "0", "-o", p.to_str().unwrap()]);
    assert!(ok, "{err}");
    let with_tables =
        json(&["replay", p.to_str().unwrap(), "--rotor", &rotor_xml, "--tables", tables.to_str().unwrap(), "--json"]);
    let computed = json(&["replay", p.to_str().unwrap(), "--rotor", &rotor_xml, "--json"]);
    assert_eq!(with_tables["rows_rejected"], 0);
    assert!(with_tables["first_warning_s"].as_f64().unwrap() > with_tables["first_caution_s"].as_f64().unwrap());
    assert_eq!(with_tables["first_warning_s"], computed["first_warning_s"], "the emitted tables are the computed ones");
    // What cannot be mapped, named by its element (and line).
    let original = std::fs::read_to_string(&rotor_xml).unwrap();
    for (edit, expect) in [
        (original.replace("</chord>", "</chrd>"), "expected 'chord' tag, not 'chrd'"),
        (original.replace("<chord unit=\"FT\"> 2.25 </chord>", ""), "<rotor>: no <chord> element"),
        (original.replace("2.25", "2.2x5"), "<rotor><chord>: \"2.2x5\" is not a finite number"),
        (original.replace("<twist>", "<twist unit=\"GRAD\">"), "<rotor><twist>: unit \"GRAD\" is not one of RAD, DEG"),
        (original.replace("324.0", "32400.0"), "<rotor><nominalrpm>: nominalrpm (as rad/s): rotor_speed_rad_s"),
    ] {
        let bad = dir.join("bad.xml");
        std::fs::write(&bad, edit).unwrap();
        let (ok, _, err) = host_sim(&["boundary", "--rotor", bad.to_str().unwrap()]);
        assert!(!ok && err.contains(expect), "{expect}: {err}");
    }
    // A rotor file alone (no aircraft in JSBSim's layout) has no mass: said, with the ways out.
    let alone = dir.join("ah1s_rotor.xml");
    std::fs::write(&alone, &original).unwrap();
    let (ok, _, err) = host_sim(&["boundary", "--rotor", alone.to_str().unwrap()]);
    assert!(!ok && err.contains("has no mass") && err.contains("mass_kg"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
