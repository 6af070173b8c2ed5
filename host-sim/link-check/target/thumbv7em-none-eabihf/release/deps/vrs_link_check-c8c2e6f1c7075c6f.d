/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/vrs_link_check-c8c2e6f1c7075c6f.d: src/lib.rs

/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/release/deps/libvrs_link_check-c8c2e6f1c7075c6f.a: src/lib.rs

src/lib.rs:
