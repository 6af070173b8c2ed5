/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/vrs_link_check-fcab38ee706fa2cc.d: src/lib.rs

/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/libvrs_link_check-fcab38ee706fa2cc.a: src/lib.rs

src/lib.rs:
