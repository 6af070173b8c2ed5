//! host-sim: the std harness of vrs-monitor. Evaluates the no_std model, compares it with the
//! f64 reference, and writes curves and plots. `host-sim --help` lists the commands.

use host_sim::{
    bemt_boundary, boundary_cmd, c_abi, calibrate, callgrind, closure_study, curve, dauphin, grid_dump, inflow, kring,
    noise_study, power, profile, replay, report, scatter, sensitivity, simulate, target_bench, test_report, validate,
};

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "host-sim",
    version,
    about = "Ring-vortex-model harness for the vrs-monitor crate",
    after_help = "Exit status: 0 success; 1 an error (the message on stderr names the file, line or flag); \
                  2 bad command-line arguments; replay and dauphin --points: 3 some rows were rejected or (replay) samples \
                  unusable (listed on stderr)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// One inflow evaluation (crate f32 and f64 reference) at a normalised flight condition.
    Inflow(inflow::Args),
    /// The k_ring table lookup (M2 with core M5) and its f64 reference.
    Kring(kring::Args),
    /// ν(η) for η ∈ [−3, 1] per ring count, with momentum theory and (P13), as CSV and SVG.
    Curve(curve::Args),
    /// The Dauphin study (main job): inflow at the test speeds, boundaries, test descents, scoring.
    Dauphin(dauphin::Args),
    /// Build the firmware, run it under QEMU (Cortex-M4F), compare with the host, report counts.
    TargetBench(target_bench::Args),
    /// Host instructions per update by input class (valgrind callgrind), RVM vs momentum theory.
    Callgrind(callgrind::Args),
    /// ν, boundaries and margins as JSON, or their largest change against another build's dump.
    GridDump(grid_dump::Args),
    TestReport(test_report::Args),
    /// Build the C ABI, compile ffi/tests/replay.c, replay the canned profile, compare with Rust.
    CReplay(c_abi::ReplayArgs),
    /// The callgrind workload (internal).
    #[command(hide = true)]
    BenchLoop(callgrind::LoopArgs),
    /// Write every plot and an index.html that shows them together.
    Report(report::Args),
    /// Heave simulation of the paper's scenarios (MODEL.md §6), with the monitor riding along.
    Simulate(simulate::Args),
    /// Torque coefficient (M8) against η per model; over the Castles & Gray torque trend.
    Power(power::Args),
    /// Ring-count scatter (N drawn from 0..4) against the Castles & Gray spread; thrust fluctuation.
    Scatter(scatter::Args),
    /// Twist, taper, rotor-speed and radius studies with the blade-element RVM (three-state inflow)
    Sensitivity(sensitivity::Args),
    /// Write a synthetic descent profile in the replay format.
    Profile(profile::Args),
    /// The alert under sensor noise: detection delay, chatter and false alerts per scenario.
    NoiseStudy(noise_study::Args),
    /// Stream a descent profile (CSV) through the monitor; bad rows are listed, good rows kept.
    Replay(replay::Args),
    /// Every model against wind-tunnel data (RMS, largest error, peak), table, JSON, SVG.
    Validate(validate::Args),
    /// The VRS (heave-stability) boundary of a rotor per ring count: table, JSON, SVG.
    Boundary(boundary_cmd::Args),
    /// Heave-stability boundary of the blade-element RVM (axial) beside the reduced model's and Johnson's
    BemtBoundary(bemt_boundary::Args),
    /// Fit the RVM constants to the Castles & Gray data and to Johnson's zero-damping region.
    Calibrate(calibrate::Args),
    /// Why the reduced model's VRS regions close where they do in forward flight, mechanism by mechanism
    ClosureStudy(closure_study::Args),
}

/// The command line with negative numbers accepted as values everywhere (`--ct -0.006`), in
/// every subcommand.
fn command_line() -> clap::Command {
    fn allow_negative(c: clap::Command) -> clap::Command {
        c.allow_negative_numbers(true).mut_subcommands(allow_negative)
    }
    allow_negative(Cli::command())
}

fn main() -> ExitCode {
    // A closed pipe (`host-sim grid-dump | head -c 10`) ends the program quietly, as it does
    // any Unix filter, instead of a panic in `println!`.
    #[cfg(unix)]
    // SAFETY: called first, before any thread exists; restores the default disposition of one
    // signal and touches no Rust state.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::from_arg_matches(&command_line().get_matches()).unwrap_or_else(|e| e.exit());
    let code = match &cli.command {
        Command::Replay(a) => Some(replay::run(a)),
        Command::Dauphin(a) => Some(dauphin::run(a)),
        Command::TargetBench(a) => Some(target_bench::run_cmd(a)),
        Command::CReplay(a) => Some(c_abi::replay_cmd(a)),
        _ => None,
    };
    if let Some(code) = code {
        return match code {
            Ok(code) => ExitCode::from(code),
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        };
    }
    let result = match cli.command {
        Command::Inflow(a) => inflow::run(&a),
        Command::Kring(a) => kring::run(&a),
        Command::Curve(a) => curve::run(&a),
        Command::Calibrate(a) => calibrate::run(&a),
        Command::ClosureStudy(a) => closure_study::run(&a),
        Command::Boundary(a) => boundary_cmd::run(&a),
        Command::BemtBoundary(a) => bemt_boundary::run(&a),
        Command::Validate(a) => validate::run(&a),
        Command::Replay(_) | Command::Dauphin(_) | Command::TargetBench(_) | Command::CReplay(_) => Ok(()),
        Command::Profile(a) => profile::run(&a),
        Command::NoiseStudy(a) => noise_study::run(&a),
        Command::Report(a) => report::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Power(a) => power::run(&a),
        Command::Scatter(a) => scatter::run(&a),
        Command::Sensitivity(a) => sensitivity::run(&a),
        Command::Callgrind(a) => callgrind::run(&a),
        Command::BenchLoop(a) => callgrind::bench_loop(&a),
        Command::GridDump(a) => grid_dump::run(&a),
        Command::TestReport(a) => test_report::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
