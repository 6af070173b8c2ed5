//! `host-sim callgrind`: instructions per `Monitor::update` on the host, per input class of the
//! canned profile, counted by `valgrind --tool=callgrind` (deterministic, unlike wall time):
//! the difference between a run of 1 + `COUNT` updates and a run of 1 update, divided by
//! `COUNT`, so configuration and process start-up cancel out. `bench-loop` is the workload.

use clap::Args as ClapArgs;
use serde::Serialize;
use std::collections::BTreeMap;
use std::process::Command;
use vrs_canned as canned;
use vrs_monitor::inflow::models::Model;

/// Updates in the long run.
pub const COUNT: u32 = 50;

#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

#[derive(ClapArgs, Debug)]
pub struct LoopArgs {
    /// Class index of the canned profile.
    #[arg(long)]
    pub class: usize,
    /// Updates to run (after one warm-up update).
    #[arg(long)]
    pub count: u32,
    /// Use the momentum-theory monitor (the cheapest possible) instead of the RVM.
    #[arg(long)]
    pub momentum: bool,
}

/// The workload: configure, one update, then `count` more of the same class sample.
pub fn bench_loop(a: &LoopArgs) -> Result<(), String> {
    let model = if a.momentum { Model::MomentumTheory } else { Model::Rvm(vrs_monitor::RvmConstants::CALIBRATED) };
    let mut m = crate::monitors::for_model(&crate::presets::rotor("dauphin")?, &model)?;
    let (_, dt, inputs) = canned::sample(a.class * canned::PER_CLASS + canned::PER_CLASS / 2);
    let mut acc = m.update(dt, &inputs).level as u32;
    for _ in 0..a.count {
        acc = acc.wrapping_add(
            std::hint::black_box(m.update(std::hint::black_box(dt), std::hint::black_box(&inputs))).level as u32,
        );
    }
    std::hint::black_box(acc);
    Ok(())
}

fn instructions(args: &[String]) -> Result<u64, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let out = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
        .arg(exe)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run valgrind (apt-get install valgrind): {e}"))?;
    let err = String::from_utf8_lossy(&out.stderr);
    err.lines()
        .find_map(|l| l.split("Collected :").nth(1).and_then(|v| v.trim().parse().ok()))
        .ok_or_else(|| format!("no instruction count in valgrind's output:\n{err}"))
}

#[derive(Serialize)]
pub struct Out {
    /// Instructions per update, RVM monitor, per class.
    pub rvm: BTreeMap<String, u64>,
    /// The same with the momentum-theory monitor.
    pub momentum_theory: BTreeMap<String, u64>,
}

pub fn run(a: &Args) -> Result<(), String> {
    let mut out = Out { rvm: BTreeMap::new(), momentum_theory: BTreeMap::new() };
    for (k, class) in canned::CLASSES.iter().enumerate() {
        for momentum in [false, true] {
            let run = |count: u32| {
                let mut v = vec![
                    "bench-loop".to_string(),
                    "--class".into(),
                    k.to_string(),
                    "--count".into(),
                    count.to_string(),
                ];
                if momentum {
                    v.push("--momentum".into());
                }
                instructions(&v)
            };
            let per = run(COUNT)?.saturating_sub(run(0)?) / u64::from(COUNT);
            if momentum { &mut out.momentum_theory } else { &mut out.rvm }.insert(class.to_string(), per);
        }
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?);
    } else {
        println!("host instructions per update (callgrind, x86-64, release):");
        println!("  {:<16} {:>10} {:>16} {:>7}", "class", "RVM", "momentum theory", "ratio");
        for (c, r) in &out.rvm {
            let m = out.momentum_theory.get(c).copied().unwrap_or(0).max(1);
            println!("  {:<16} {:>10} {:>16} {:>7.1}", c, r, m, *r as f64 / m as f64);
        }
    }
    Ok(())
}
