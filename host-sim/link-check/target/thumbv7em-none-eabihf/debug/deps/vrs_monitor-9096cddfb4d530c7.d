/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/debug/deps/vrs_monitor-9096cddfb4d530c7.d: /work/main/src/lib.rs /work/main/src/limits.rs /work/main/src/momentum.rs /work/main/src/params.rs /work/main/src/ring_tables.rs /work/main/src/rings.rs /work/main/src/rvm.rs /work/main/src/status.rs /work/main/src/table.rs /work/main/tables/generated/ring_tables.rs

/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/debug/deps/libvrs_monitor-9096cddfb4d530c7.rmeta: /work/main/src/lib.rs /work/main/src/limits.rs /work/main/src/momentum.rs /work/main/src/params.rs /work/main/src/ring_tables.rs /work/main/src/rings.rs /work/main/src/rvm.rs /work/main/src/status.rs /work/main/src/table.rs /work/main/tables/generated/ring_tables.rs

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
