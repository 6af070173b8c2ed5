"""The FMU with FMPy, its reference client: built by build_fmu.py, validated by FMPy's checker,
simulated over the canned descent and compared with `host-sim replay` of the same rows, bit
for bit.

The canned descent is `host-sim profile constant-vx --vx-over-vh 0.23` (20 Hz: a 5 s hold, then
the descent-rate ramp through Caution and Warning). FMPy steps at 0.05 s, setting the inputs of
each communication point from the profile (its own times, start + k h, which host-sim's file
rounds to 4 decimals: the replay is given FMPy's times, so both compute the same dt). The FMU
samples at the start of a step and answers at its end, so FMPy's row k + 1 is the replay's
row k.

host-sim is run as a program: $HOST_SIM, else target/debug/host-sim or target/release/host-sim.
"""

import csv
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

REPO = pathlib.Path(__file__).resolve().parents[3]
STEP = 0.05


@pytest.fixture(scope="session")
def host_sim():
    candidates = [os.environ["HOST_SIM"]] if os.environ.get("HOST_SIM") else []
    candidates += [REPO / "target/debug/host-sim", REPO / "target/release/host-sim"]
    for c in candidates:
        if pathlib.Path(c).is_file():
            return str(c)
    pytest.fail("no host-sim binary: build it (cargo build -p host-sim) or set HOST_SIM")


@pytest.fixture(scope="session")
def fmu(tmp_path_factory):
    out = tmp_path_factory.mktemp("fmu") / "vrs_monitor.fmu"
    subprocess.run([sys.executable, str(REPO / "ffi/fmu/build_fmu.py"), "--out", str(out)], check=True)
    return str(out)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def bits(values):
    """f32 bits, every NaN as one NaN (a CSV carries no payload)."""
    a = np.asarray(values, dtype=np.float64).astype(np.float32)
    return np.where(np.isnan(a), np.float32("nan"), a).view(np.uint32)


def test_fmpy_validates_the_fmu(fmu):
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu, validate=True)
    assert md.fmiVersion == "2.0" and md.coSimulation.modelIdentifier == "vrs_monitor"
    names = {v.name: v for v in md.modelVariables}
    for name in ["vx_m_s", "vz_m_s", "thrust_source", "thrust_n", "mass_kg", "load_factor", "density_kg_m3", "rotor_speed_rad_s"]:
        assert names[name].causality == "input"
    assert names["thrust_source"].type == "Integer" and int(names["thrust_source"].start) == 2
    for name in ["level", "raw_level", "eta", "mu_bar", "descent_margin_warning_m_s", "nu_caution", "input_flags", "johnson_2005_inside"]:
        assert names[name].causality == "output"
    assert names["radius_m"].causality == "parameter" and float(names["radius_m"].start) == pytest.approx(5.6)


def test_fmpy_simulates_the_canned_descent_as_host_sim_replays_it(fmu, host_sim, tmp_path):
    profile = tmp_path / "descent.csv"
    subprocess.run([host_sim, "profile", "-o", str(profile), "constant-vx", "--vx-over-vh", "0.23"], check=True)
    p = read_csv(profile)
    t = np.array(p["time_s"], dtype=np.float64)
    n = len(t)
    # FMPy's communication points: start + k h.
    t_fmpy = np.arange(n) * STEP
    assert np.allclose(t_fmpy, t, atol=1e-9)
    names = ["vx_m_s", "vz_m_s", "mass_kg", "density_kg_m3", "rotor_speed_rad_s"]
    signals = np.zeros(n, dtype=[("time", np.float64)] + [(k, np.float64) for k in names])
    signals["time"] = t_fmpy
    for k in names:
        signals[k] = np.array(p[k], dtype=np.float32)
    import vrs_monitor as vm  # the schema's names and kinds

    fields = vm.OUTPUT_FIELDS
    outputs = [f["name"] for f in fields]
    r = simulate_fmu(fmu, start_time=0.0, stop_time=t_fmpy[-1] + STEP, output_interval=STEP, input=signals, output=outputs)
    # The replay of the same rows at FMPy's times (each written so that it reads back exactly).
    rows = tmp_path / "rows.csv"
    with open(rows, "w") as f:
        f.write("time_s," + ",".join(names) + "\n")
        for i in range(n):
            f.write(",".join([repr(float(r["time"][i]))] + [repr(float(np.float32(p[k][i]))) for k in names]) + "\n")
    out = tmp_path / "out.csv"
    done = subprocess.run([host_sim, "replay", str(rows), "-o", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    want = read_csv(out)
    assert len(want["line"]) == n and len(r) == n + 1
    got = r[1:]
    assert {1, 2} <= set(got["level"]), "the descent reaches Caution and Warning"
    # Every output of the schema, by its name in both.
    for f in fields:
        name = f["name"]
        if f["kind"] == "real":
            assert np.array_equal(bits(got[name]), bits([float(x) for x in want[name]])), name
        else:
            assert [int(x) for x in got[name]] == [int(x) for x in want[name]], name
    # Before the first step: the unusable sample's outputs.
    assert r[0]["level"] == 3 and np.isnan(r[0]["eta"])


def test_refused_parameters_are_named(fmu):
    """A parameter outside its range stops the initialisation with an error naming it."""
    messages = []
    with pytest.raises(Exception):
        simulate_fmu(
            fmu,
            stop_time=1.0,
            output_interval=STEP,
            start_values={"core_radius": 7.0},
            logger=lambda *a: messages.append(a[-1]),
            debug_logging=False,
        )
    text = " ".join(m.decode() if isinstance(m, bytes) else str(m) for m in messages)
    assert "core_radius" in text, text
