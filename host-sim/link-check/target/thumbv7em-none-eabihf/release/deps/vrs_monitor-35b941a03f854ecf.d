/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/vrs_monitor-35b941a03f854ecf.d: /work/main/src/lib.rs /work/main/src/limits.rs /work/main/src/momentum.rs /work/main/src/params.rs /work/main/src/ring_tables.rs /work/main/src/rings.rs /work/main/src/rvm.rs /work/main/src/status.rs /work/main/src/table.rs /work/main/tables/generated/ring_tables.rs

/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/libvrs_monitor-35b941a03f854ecf.rlib: /work/main/src/lib.rs /work/main/src/limits.rs /work/main/src/momentum.rs /work/main/src/params.rs /work/main/src/ring_tables.rs /work/main/src/rings.rs /work/main/src/rvm.rs /work/main/src/status.rs /work/main/src/table.rs /work/main/tables/generated/ring_tables.rs

/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/libvrs_monitor-35b941a03f854ecf.rmeta: /work/main/src/lib.rs /work/main/src/limits.rs /work/main/src/momentum.rs /work/main/src/params.rs /work/main/src/ring_tables.rs /work/main/src/rings.rs /work/main/src/rvm.rs /work/main/src/status.rs /work/main/src/table.rs /work/main/tables/generated/ring_tables.rs

/work/main/src/lib.rs:
/work/main/src/limits.rs:
/work/main/src/momentum.rs:
/work/main/src/params.rs:
/work/main/src/ring_tables.rs:
/work/main/src/rings.rs:
/work/main/src/rvm.rs:
/work/main/src/status.rs:
/work/main/src/table.rs:
/work/main/tables/generated/ring_tables.rs:

# env-dep:CARGO_MANIFEST_DIR=/work/main
