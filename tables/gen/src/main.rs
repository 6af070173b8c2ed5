//! `vrs-tables-gen`: writes `tables/generated/ring_tables.rs`, or with `--check` regenerates it
//! in memory and exits non-zero when the checked-in file differs.
//!
//! Usage: `vrs-tables-gen [--check] [--file PATH]` (PATH defaults to the workspace's file).

use clap::Parser;
use std::path::PathBuf;
use std::process::ExitCode;
use vrs_tables_gen::emit::{render, OUTPUT_PATH};
use vrs_tables_gen::tables::{GeneratedTable, TableId};

/// Writes the generated ring tables (tables/generated/ring_tables.rs), or checks them.
#[derive(Parser)]
#[command(version, about)]
struct Args {
    /// Regenerate in memory and exit 1 if the file differs (CI's freshness check).
    #[arg(long)]
    check: bool,
    /// The table file (default: the workspace's tables/generated/ring_tables.rs).
    #[arg(long)]
    file: Option<PathBuf>,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let check = args.check;
    let file = args.file.unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..").join(OUTPUT_PATH));
    let tables: Vec<GeneratedTable> = TableId::ALL.iter().map(|&id| GeneratedTable::generate(id)).collect();
    for t in &tables {
        let r = &t.report;
        println!(
            "{}: {} × {} nodes, {} bytes, worst error {:.2e} (interpolation alone {:.2e}) over {} points, CRC-32 {:#010x}",
            t.id.ident(),
            t.exact_nodes.a.len(),
            t.exact_nodes.b.len(),
            t.data_bytes(),
            r.max_error,
            r.max_error_unquantised,
            r.check_points,
            t.crc32()
        );
    }
    let text = render(&tables);
    if check {
        match std::fs::read_to_string(&file) {
            Ok(current) if current == text => {
                println!("{} is up to date", file.display());
                ExitCode::SUCCESS
            }
            Ok(current) => {
                let line = current.lines().zip(text.lines()).position(|(a, b)| a != b).map(|i| i + 1);
                eprintln!(
                    "error: {} differs from the generator's output (first differing line: {}); regenerate with `cargo run --release -p vrs-tables-gen`",
                    file.display(),
                    line.map_or("length".to_string(), |l| l.to_string())
                );
                ExitCode::FAILURE
            }
            Err(e) => {
                eprintln!("error: cannot read {}: {e}", file.display());
                ExitCode::FAILURE
            }
        }
    } else {
        if let Err(e) = std::fs::write(&file, &text) {
            eprintln!("error: cannot write {}: {e}", file.display());
            return ExitCode::FAILURE;
        }
        println!("wrote {}", file.display());
        ExitCode::SUCCESS
    }
}
