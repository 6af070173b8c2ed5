"""Shared by the package's tests: the repository and the host-sim binary they compare against
(the one named by $HOST_SIM, or the repository's target/debug/host-sim, which
`cargo test --workspace` builds, or target/release/host-sim)."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def host_sim():
    candidates = [os.environ.get("HOST_SIM")] if os.environ.get("HOST_SIM") else []
    candidates += [REPO / "target/debug/host-sim", REPO / "target/release/host-sim"]
    for c in candidates:
        if c and pathlib.Path(c).is_file():
            return str(c)
    pytest.fail("no host-sim binary: build it (cargo build -p host-sim) or set HOST_SIM")
