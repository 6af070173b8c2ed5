//! The Castles & Gray (1951) wind-tunnel table (`host-sim/data/`, copied from the project's
//! shared data with its SOURCES note): loading with line-numbered errors.

use serde::Deserialize;
use std::path::Path;

/// The shipped table (NACA TN 2474, Table I).
pub const SHIPPED_CSV: &str = include_str!("../data/castles_gray_1951_table1.csv");
/// Its name for reports.
pub const SHIPPED_NAME: &str = "host-sim/data/castles_gray_1951_table1.csv";

#[derive(Deserialize)]
struct Row {
    run: u32,
    ct: f64,
    rpm: f64,
    v_over_omega_r: Option<f64>,
    theta_075_deg: Option<f64>,
    delta_cq: Option<f64>,
    lambda2_descent_over_vh: Option<f64>,
    lambda1_thrust: Option<f64>,
    lambda1_torque: Option<f64>,
}

/// One test point.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Line in the file (1 = header).
    pub line: usize,
    pub run: u32,
    pub ct: f64,
    pub rpm: f64,
    /// V/ΩR as printed (not usable for Run 34, see SOURCES.md).
    pub v_over_omega_r: Option<f64>,
    pub theta_075_deg: Option<f64>,
    pub delta_cq: Option<f64>,
    /// λ2 = descent rate / V_h (η = −λ2). A hover row printed with a dash for λ2 (V/ΩR = 0)
    /// has λ2 = 0 by definition.
    pub lambda2: f64,
    /// λ1 from thrust: ν.
    pub lambda1_thrust: Option<f64>,
    pub lambda1_torque: Option<f64>,
}

/// A rejected line.
#[derive(Clone, Debug, PartialEq)]
pub struct BadLine {
    pub line: usize,
    pub reason: String,
}

/// Parses the table; every good row is kept, every bad one reported with its line.
pub fn parse(text: &str) -> (Vec<Point>, Vec<BadLine>) {
    let mut rdr = csv::ReaderBuilder::new().flexible(false).from_reader(text.as_bytes());
    let mut good = Vec::new();
    let mut bad = Vec::new();
    for (i, rec) in rdr.deserialize::<Row>().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| e.to_string()).and_then(|r| {
            let l2 = match (r.lambda2_descent_over_vh, r.v_over_omega_r) {
                (Some(l2), _) => l2,
                (None, Some(0.0)) => 0.0,
                _ => return Err("lambda2_descent_over_vh is empty and V/ΩR is not 0".to_string()),
            };
            Ok((r, l2))
        });
        match rec {
            Ok((_, l2)) if !(0.0..=5.0).contains(&l2) => {
                bad.push(BadLine { line, reason: format!("lambda2_descent_over_vh = {l2} outside [0, 5]") })
            }
            Ok((r, _)) if !(1e-4..=0.05).contains(&r.ct) => {
                bad.push(BadLine { line, reason: format!("ct = {} outside [0.0001, 0.05]", r.ct) })
            }
            Ok((r, l2)) => good.push(Point {
                line,
                run: r.run,
                ct: r.ct,
                rpm: r.rpm,
                v_over_omega_r: r.v_over_omega_r,
                theta_075_deg: r.theta_075_deg,
                delta_cq: r.delta_cq,
                lambda2: l2,
                lambda1_thrust: r.lambda1_thrust,
                lambda1_torque: r.lambda1_torque,
            }),
            Err(reason) => bad.push(BadLine { line, reason }),
        }
    }
    (good, bad)
}

/// The shipped table, or the file at `path`.
pub fn load(path: Option<&Path>) -> Result<(String, Vec<Point>, Vec<BadLine>), String> {
    match path {
        None => {
            let (g, b) = parse(SHIPPED_CSV);
            Ok((SHIPPED_NAME.to_string(), g, b))
        }
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            let (g, b) = parse(&text);
            Ok((p.display().to_string(), g, b))
        }
    }
}
