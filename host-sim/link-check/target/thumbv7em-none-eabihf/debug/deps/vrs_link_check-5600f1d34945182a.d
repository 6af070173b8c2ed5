/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/debug/deps/vrs_link_check-5600f1d34945182a.d: src/lib.rs Cargo.toml

/work/main/host-sim/link-check/target/thumbv7em-none-eabihf/debug/deps/libvrs_link_check-5600f1d34945182a.rmeta: src/lib.rs Cargo.toml

src/lib.rs:
Cargo.toml:

# env-dep:CLIPPY_ARGS=-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__
# env-dep:CLIPPY_CONF_DIR
